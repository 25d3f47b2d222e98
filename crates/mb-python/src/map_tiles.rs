//! `meshbench.VoxelMap`'s bytes, pickling, merging and tiles: what a distributed build needs
//! to move maps between processes and cut them into tiles (`mb_voxel_planes::partition`).

use std::path::Path;

use mb_core::{MeshOutput, MesherSettings};
use mb_voxel_planes::compact::{CompactMap, CompactParams};
use mb_voxel_planes::{TileId, Tiling, VoxelMap};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyTuple};

use crate::errors::map_error;
use crate::interrupt::detached;
use crate::mesh_arrays::{mesh_result_to_py, MeshResult};
use crate::voxel_map::{PyVoxelMap, PREFIX};

/// The tiling of `tile_blocks` blocks per edge, or a `ValueError` saying what is allowed.
pub fn tiling(tile_blocks: u32) -> PyResult<Tiling> {
    Tiling::new(tile_blocks).ok_or_else(|| {
        PyValueError::new_err(format!(
            "tile_blocks must lie in 1..=1048576 (blocks of 8 voxels per tile edge), not {tile_blocks}"
        ))
    })
}

/// A tile id from a Python `(i, j, k)`.
pub fn tile_id(tile: (i32, i32, i32)) -> TileId {
    TileId::new(tile.0, tile.1, tile.2)
}

/// The map's bytes as a Python `bytes` (the map-file format), GIL released while serialising.
pub fn to_bytes<'py>(py: Python<'py>, map: &VoxelMap) -> PyResult<Bound<'py, PyBytes>> {
    let bytes = detached(py, || map.to_bytes())?;
    Ok(PyBytes::new(py, &bytes))
}

/// Parse map bytes (`what` names their source in errors).
pub fn from_bytes(py: Python<'_>, bytes: &[u8], what: &str) -> PyResult<VoxelMap> {
    detached(py, || VoxelMap::from_bytes(bytes, Path::new(what)))?.map_err(|e| map_error(e, PREFIX))
}

/// `__reduce__`: rebuild through `meshbench._native._voxel_map_from_state(bytes, params)` with
/// the given meshing parameters (kept scans are not pickled, as `save` does not keep them).
pub fn reduce<'py>(py: Python<'py>, m: &PyVoxelMap) -> PyResult<Bound<'py, PyTuple>> {
    let f = py
        .import("meshbench._native")?
        .getattr("_voxel_map_from_state")?;
    let params = PyDict::new(py);
    for (k, v) in &m.settings.values {
        params.set_item(k, v)?;
    }
    let state = PyTuple::new(
        py,
        [to_bytes(py, m.map.map())?.into_any(), params.into_any()],
    )?;
    PyTuple::new(py, [f, state.into_any()])
}

/// Rebuild a pickled map: its bytes and its meshing parameters (the constructor's keywords).
#[pyfunction]
pub fn _voxel_map_from_state(
    py: Python<'_>,
    bytes: &[u8],
    params: &Bound<'_, PyDict>,
) -> PyResult<PyVoxelMap> {
    let map = from_bytes(py, bytes, "<pickled VoxelMap>")?;
    PyVoxelMap::from_map_with(map, Some(params))
}

/// Merge `other` into `m`, refusing maps meshed with other parameters.
pub fn merge(py: Python<'_>, m: &mut PyVoxelMap, other: &PyVoxelMap) -> PyResult<()> {
    check_mergeable("merge", m, other)?;
    let (map, from) = (&mut m.map, other.map.map());
    detached(py, || map.merge(from))?.map_err(|e| map_error(e, PREFIX))
}

/// `merged`: a new map of both maps' statistics, neither changed (a copy of `m`'s statistics
/// with `other`'s added, GIL released).
pub fn merged(py: Python<'_>, m: &PyVoxelMap, other: &PyVoxelMap) -> PyResult<PyVoxelMap> {
    check_mergeable("merged", m, other)?;
    let (a, b) = (m.map.map(), other.map.map());
    let out = detached(py, || {
        let mut out = a.clone();
        out.merge(b).map(|()| out)
    })?
    .map_err(|e| map_error(e, PREFIX))?;
    like(m, out)
}

/// The maps can be merged: the same voxel size and meshing parameters (`what` names the call
/// in the error).
fn check_mergeable(what: &str, m: &PyVoxelMap, other: &PyVoxelMap) -> PyResult<()> {
    if other.map.map().voxel_size().to_bits() != m.map.map().voxel_size().to_bits() {
        return Err(PyValueError::new_err(format!(
            "VoxelMap.{what}: the other map's voxel size is {} m, this map's {} m: build both \
             parts at the same voxel size",
            other.map.map().voxel_size(),
            m.map.map().voxel_size()
        )));
    }
    if other.params != m.params {
        return Err(PyValueError::new_err(format!(
            "VoxelMap.{what}: the other map's meshing parameters differ from this map's \
             ({} vs {}): give both maps the same parameters",
            other.resolved_params(),
            m.resolved_params()
        )));
    }
    Ok(())
}

/// A new Python map of `map` with `like`'s meshing parameters.
pub fn like(like: &PyVoxelMap, map: VoxelMap) -> PyResult<PyVoxelMap> {
    let settings = MesherSettings {
        voxel_size: map.voxel_size(),
        values: like.settings.values.clone(),
    };
    PyVoxelMap::with_settings(map, settings)
}

/// The halo `m`'s parameters need, or the caller's.
pub fn halo(m: &PyVoxelMap, halo: Option<u32>) -> u32 {
    halo.unwrap_or_else(|| mb_voxel_planes::halo_blocks(&m.params))
}

/// `split_tiles`: a dict `{(i, j, k): VoxelMap}` of the pieces.
pub fn split<'py>(
    py: Python<'py>,
    m: &PyVoxelMap,
    tile_blocks: u32,
    halo_blocks: Option<u32>,
) -> PyResult<Bound<'py, PyDict>> {
    let (t, h) = (tiling(tile_blocks)?, halo(m, halo_blocks));
    let map = m.map.map();
    let pieces = detached(py, || map.split_tiles(t, h))?.map_err(|e| map_error(e, PREFIX))?;
    let out = PyDict::new(py);
    for (tile, piece) in pieces {
        out.set_item((tile.i, tile.j, tile.k), Py::new(py, like(m, piece)?)?)?;
    }
    Ok(out)
}

/// `mesh_tile`: the tile's polygons as a `meshbench.Mesh`.
pub fn mesh_tile<'py>(
    py: Python<'py>,
    m: &PyVoxelMap,
    tile: (i32, i32, i32),
    tile_blocks: u32,
) -> PyResult<Bound<'py, PyAny>> {
    let t = tiling(tile_blocks)?;
    let (map, params) = (m.map.map(), &m.params);
    let mut out = MeshOutput::default();
    let polygons = detached(py, || map.mesh_tile(t, tile_id(tile), params))?
        .map_err(|e| map_error(e, PREFIX))?;
    out.counters
        .insert("polygons".into(), polygons.polygons.len() as f64);
    out.mesh = detached(py, || polygons.to_triangle_mesh())?;
    mesh_result_to_py(
        py,
        MeshResult {
            out,
            method: mb_voxel_planes::mesher::NAME.to_string(),
            params: m.resolved_params(),
            georef_offset: nalgebra::Vector3::zeros(),
        },
    )
}

/// `compact_tile`: the `.vpz` bytes (`mb_voxel_planes::compact`, the default's fixed bits) of the
/// planes of the voxels in `tile`, solved as `mesh_tile` solves them (tile and halo), with
/// `georef_offset` as the file's offset to the world frame.
pub fn compact_tile<'py>(
    py: Python<'py>,
    m: &PyVoxelMap,
    tile: (i32, i32, i32),
    tile_blocks: u32,
    georef_offset: [f64; 3],
) -> PyResult<Bound<'py, PyBytes>> {
    let t = tiling(tile_blocks)?;
    let (map, params, id) = (m.map.map(), &m.params, tile_id(tile));
    let bytes = detached(py, || {
        let sub = map.restrict(t, id, mb_voxel_planes::halo_blocks(params))?;
        // Fixed bits: every tile of the map is quantised alike, so the tiles join seamlessly.
        let quant = CompactParams::default().fixed_bits();
        let mut compact = CompactMap::from_map(&sub, params, &quant);
        // The halo's planes were solved without their own halos: only the tile's are kept.
        compact.voxels.retain(|v| t.tile_of(v.key) == id);
        compact.georef_offset = georef_offset;
        Ok::<_, mb_voxel_planes::VoxelMapError>(compact.to_bytes(quant.zstd_level))
    })?
    .map_err(|e| map_error(e, PREFIX))?;
    Ok(PyBytes::new(py, &bytes))
}

/// `tiles`: one dict per tile with a voxel (`tile`, `voxels`, `points`, `blocks`, `bounds`
/// as `((min x, y, z), (max x, y, z))` in metres).
pub fn tiles<'py>(
    py: Python<'py>,
    m: &PyVoxelMap,
    tile_blocks: u32,
) -> PyResult<Vec<Bound<'py, PyDict>>> {
    let t = tiling(tile_blocks)?;
    let map = m.map.map();
    let summaries = detached(py, || map.tiles(t))?;
    let s = m.map.map().voxel_size();
    summaries
        .into_iter()
        .map(|ts| {
            let d = PyDict::new(py);
            d.set_item("tile", (ts.tile.i, ts.tile.j, ts.tile.k))?;
            d.set_item("voxels", ts.voxels)?;
            d.set_item("points", ts.points)?;
            d.set_item("blocks", ts.blocks)?;
            let (lo, hi) = t.world_bounds(ts.tile, s);
            d.set_item("bounds", (lo.to_vec(), hi.to_vec()))?;
            Ok(d)
        })
        .collect()
}
