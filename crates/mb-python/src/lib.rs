//! # mb-python: the `meshbench` Python package
//!
//! The workspace's meshers, its incremental voxel-planes map, its readers and its metrics for
//! Python and numpy, built by maturin into an abi3 wheel (CPython ≥ 3.9). This crate is the
//! native module `meshbench._native`; the pure-Python package in `python/meshbench` wraps it
//! (the `Mesh` class, `to_open3d` / `to_trimesh`, type stubs).
//!
//! | Python | Rust |
//! | --- | --- |
//! | `meshbench.mesh(points, method, voxel_size, **params)` | [`meshbench::registry`] factories; voxel planes through `VoxelPlanesBatch` on the caller's buffer |
//! | `meshbench.VoxelMap` | [`mb_voxel_planes::IncrementalMap`] (insert, remove, update → delta, polygons, mesh, coarsen, save / load) |
//! | `meshbench.VoxelMap` bytes, pickling, `merge`, tiles | `VoxelMap::to_bytes` / `from_bytes` / `merge`, [`mb_voxel_planes::partition`] |
//! | `meshbench.read_chunks` | [`mb_io::PointStream`] |
//! | `meshbench.read`, `read_mesh`, `Mesh.write` | [`mb_io::read_input`], [`mb_io::read_mesh_ply`] / [`mb_gltf::read_glb`], [`mb_io::write_mesh_with`] / [`mb_gltf::write_glb`] |
//! | `meshbench.evaluate` | [`mb_eval::metrics`], the measurements of `meshbench eval` |
//!
//! ## Conventions
//! * **Arrays in**: an N×3 C-contiguous float64 array is read in place (no copy); float32 is
//!   widened to float64 once (the meshers compute in float64); anything else numpy can convert is converted once; wrong shapes and
//!   non-numeric dtypes raise with what was given. NaN/Inf points are dropped with a
//!   `UserWarning`, as the command line's readers drop them (`strict_nonfinite=True` raises).
//! * **Arrays out**: the meshers' vectors are handed to numpy without a copy.
//! * **Errors**: the command line's messages; `ValueError` for parameters and data,
//!   `OSError` subclasses for files.
//! * **Threads**: every call runs on one rayon pool (`meshbench.set_threads(n)`); the GIL is
//!   released while it computes. Results do not depend on the thread count.
//! * **Ctrl-C**: raises `KeyboardInterrupt` within 50 ms for the readers, the metrics and every
//!   mesher but voxel planes (whose computation, abandoned, ends on its helper thread); voxel
//!   planes and the map's calls read the caller's buffer in place, so they finish their step
//!   (a voxel-planes mesh checks between scans) and the interrupt is raised right after.
//!
//! ## Performance
//! On a 2-core x86-64 VM, quiet, one and two worker threads: `meshbench.mesh` with voxel planes
//! on a 1 M-point simulated sweep takes 0.88–0.96× the time of `VoxelPlanesMesher::mesh` on the
//! same points (the binding reads the array in place), and inserting a 100k-point sector into a
//! 3 M-point map and fetching its delta as arrays about 1.1× the same Rust steps
//! (`python crates/mb-python/benches/bench_overhead.py` and `bench_incremental.py` after
//! `cargo build --release -p mb-python --examples`; every run in `benches/README.md`).
//!
//! ## Example (Python)
//! ```python
//! import numpy as np, meshbench
//! xy = np.random.default_rng(1).uniform(0, 2, size=(20_000, 2))
//! points = np.column_stack([xy, 0.1 * xy[:, 0]])          # a tilted plane, float64, N x 3
//! mesh = meshbench.mesh(points, voxel_size=0.1, sensor_origin=(1, 1, 3))
//! assert mesh.triangles.shape[1] == 3 and mesh.vertices.dtype == np.float64
//! assert (mesh.face_normals[:, 2] > 0).all()                # oriented towards the sensor
//! ```
//! The example is run by the pytest suite (`python/tests/test_readme.py`).

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

mod arrays;
mod chunks;
mod cloud;
mod errors;
mod evaluate;
mod insert_file;
mod interrupt;
mod map_tiles;
mod mesh_arrays;
mod mesh_fn;
mod params;
mod polygons;
mod read;
mod scan_ref;
mod scene;
mod threads;
mod voxel_map;

/// Every registered mesher: a list of dicts with `name`, `summary` and `params` (each a dict
/// with `name`, `kind`, `default`, `help`), as `meshbench methods` prints them.
#[pyfunction]
fn methods(py: Python<'_>) -> PyResult<Bound<'_, PyList>> {
    let out = PyList::empty(py);
    for f in meshbench::registry::FACTORIES {
        let params = PyList::empty(py);
        for p in f.params() {
            let kind = match p.kind {
                mb_core::ParamKind::Float => "float".to_string(),
                mb_core::ParamKind::Integer => "int".to_string(),
                mb_core::ParamKind::Bool => "bool".to_string(),
                mb_core::ParamKind::Choice(c) => c.join("|"),
            };
            let d = PyDict::new(py);
            d.set_item("name", p.name)?;
            d.set_item("kind", kind)?;
            d.set_item("default", p.default)?;
            d.set_item("help", p.help)?;
            params.append(d)?;
        }
        let d = PyDict::new(py);
        d.set_item("name", f.name())?;
        d.set_item("summary", f.summary())?;
        d.set_item("params", params)?;
        out.append(d)?;
    }
    Ok(out)
}

/// The native module `meshbench._native`.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(mesh_fn::mesh, m)?)?;
    m.add_function(wrap_pyfunction!(methods, m)?)?;
    m.add_function(wrap_pyfunction!(read::read, m)?)?;
    m.add_function(wrap_pyfunction!(read::read_mesh, m)?)?;
    m.add_function(wrap_pyfunction!(chunks::read_chunks, m)?)?;
    m.add_function(wrap_pyfunction!(map_tiles::_voxel_map_from_state, m)?)?;
    m.add_function(wrap_pyfunction!(read::write_mesh, m)?)?;
    m.add_function(wrap_pyfunction!(evaluate::evaluate, m)?)?;
    m.add_function(wrap_pyfunction!(threads::set_threads, m)?)?;
    m.add_function(wrap_pyfunction!(threads::get_threads, m)?)?;
    m.add_function(wrap_pyfunction!(scene::_scene_sweep, m)?)?;
    m.add_class::<cloud::Cloud>()?;
    m.add_class::<cloud::Scan>()?;
    m.add_class::<voxel_map::PyVoxelMap>()?;
    m.add_class::<chunks::ChunkReader>()?;
    m.add_class::<polygons::Polygons>()?;
    m.add_class::<polygons::MapDelta>()?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
