//! `meshbench.read`, `meshbench.read_mesh` and `Mesh.write`: the command line's readers and
//! writers.

use std::ffi::CString;
use std::path::{Path, PathBuf};

use pyo3::exceptions::{PyUserWarning, PyValueError};
use pyo3::prelude::*;

use crate::arrays::origin_arg;
use crate::cloud::Cloud;
use mb_voxel_planes::compact::CompactMap;

use crate::errors::{compact_error, gltf_error, io_error};
use crate::interrupt::interruptible;
use crate::mesh_arrays::{mesh_dict, mesh_from_py, wrap_mesh};

/// Read a point-cloud file (PLY, PCD, XYZ/TXT/CSV, LAS/LAZ) or a 3DTK scan folder.
///
/// Points come back in metres, right-handed, z up; NaN/Inf points are dropped (and counted)
/// unless `strict_nonfinite`. The options are the command line's `--format`, `--columns`,
/// `--start`, `--end`, `--strict-nonfinite`, `--reflectance-is-temperature` and
/// `--sensor-origin` (where the sensor was, `(x, y, z)` in the file's frame, for a single-scan
/// file without one, e.g. `(0, 0, 0)` for a KITTI sweep). The reader's warnings are issued as
/// `UserWarning`s and kept in `Cloud.warnings`.
#[pyfunction]
#[pyo3(signature = (path, *, format=None, columns=None, start=None, end=None, strict_nonfinite=false, reflectance_is_temperature=false, sensor_origin=None))]
#[allow(clippy::too_many_arguments)]
pub fn read(
    py: Python<'_>,
    path: PathBuf,
    format: Option<&str>,
    columns: Option<String>,
    start: Option<usize>,
    end: Option<usize>,
    strict_nonfinite: bool,
    reflectance_is_temperature: bool,
    sensor_origin: Option<&Bound<'_, PyAny>>,
) -> PyResult<Cloud> {
    let options = mb_io::ReadOptions {
        format: input_format(format)?,
        columns,
        start,
        end,
        strict_nonfinite,
        reflectance_is_temperature,
        sensor_origin: origin_arg(sensor_origin)?,
    };
    let loaded =
        interruptible(py, move || mb_io::read_input(&path, &options))?.map_err(io_error)?;
    for w in &loaded.warnings {
        let message = CString::new(w.as_str()).map_err(|e| PyValueError::new_err(e.to_string()))?;
        PyErr::warn(py, &py.get_type::<PyUserWarning>(), &message, 1)?;
    }
    Ok(Cloud::new(loaded))
}

/// The input format a `format=` keyword names (`None`: decided by the path).
pub fn input_format(format: Option<&str>) -> PyResult<Option<mb_io::InputFormat>> {
    format
        .map(|name| {
            mb_io::InputFormat::from_name(name).ok_or_else(|| {
                PyValueError::new_err(format!(
                    "unknown format `{name}`: give one of ply, pcd, xyz (txt, csv, pts), las (laz), raw, 3dtk"
                ))
            })
        })
        .transpose()
}

/// The lower-cased extension of `path`.
fn extension(path: &Path) -> Option<String> {
    path.extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
}

/// Read a triangle mesh from a PLY file (meshbench's own, or PCL's, VTK's, Open3D's): polygons
/// are fan-triangulated; face normals, colours and scalar face properties are kept. A `.glb`
/// (glTF binary) is read by mb-gltf, in world coordinates (node transforms applied); a `.vpz`
/// (compact voxel-planes map) is decoded to its polygons' triangles.
#[pyfunction]
pub fn read_mesh(py: Python<'_>, path: PathBuf) -> PyResult<Bound<'_, PyAny>> {
    let mesh = match extension(&path).as_deref() {
        Some("glb") => interruptible(py, move || mb_gltf::read_glb(&path))?.map_err(gltf_error)?,
        Some("vpz") => {
            let shown = path.display().to_string();
            interruptible(py, move || {
                CompactMap::load(&path).map(|c| c.to_triangle_mesh())
            })?
            .map_err(|e| compact_error(e, &shown))?
        }
        _ => interruptible(py, move || mb_io::read_mesh_ply(&path))?.map_err(io_error)?,
    };
    wrap_mesh(py, mesh_dict(py, mesh)?)
}

/// Write `mesh` (anything with `vertices` and `triangles`) to `path`: `.ply` (binary, or ASCII
/// with `ascii=True`), `.obj` or `.glb` (glTF binary, face colours exact; `compression=
/// "meshopt"` codes it with EXT_meshopt_compression, lossless), atomically (a complete file or
/// none). Returns the bytes written.
#[pyfunction]
#[pyo3(signature = (mesh, path, ascii=false, compression=None))]
pub fn write_mesh(
    py: Python<'_>,
    mesh: &Bound<'_, PyAny>,
    path: PathBuf,
    ascii: bool,
    compression: Option<String>,
) -> PyResult<u64> {
    let (mesh, georef_offset) = mesh_from_py(mesh)?;
    let ext = extension(&path);
    let compression = match (compression.as_deref(), ext.as_deref()) {
        (None | Some("none"), _) => mb_gltf::GlbCompression::None,
        (Some("meshopt"), Some("glb")) => mb_gltf::GlbCompression::Meshopt,
        (Some("meshopt"), _) => {
            return Err(PyValueError::new_err(format!(
                "{}: compression='meshopt' is for .glb files",
                path.display()
            )))
        }
        (Some(other), _) => {
            return Err(PyValueError::new_err(format!(
                "compression={other:?}: give 'meshopt' or None"
            )))
        }
    };
    let format = match ext.as_deref() {
        Some("glb") if !ascii => {
            let options = mb_gltf::GlbOptions {
                georef_offset,
                compression,
                ..mb_gltf::GlbOptions::default()
            };
            return interruptible(py, move || mb_gltf::write_glb(&path, &mesh, &options))?
                .map_err(gltf_error);
        }
        Some("ply") if ascii => mb_io::MeshFormat::PlyAscii,
        Some("ply") => mb_io::MeshFormat::PlyBinary,
        Some("obj") => mb_io::MeshFormat::Obj,
        _ => {
            return Err(PyValueError::new_err(format!(
                "{}: output must end in .ply, .obj or .glb (ascii=True: .ply only)",
                path.display()
            )))
        }
    };
    let options = mb_io::WriteOptions { georef_offset };
    let bytes = interruptible(py, move || {
        mb_io::write_mesh_with(&path, &mesh, format, &options)
    })?
    .map_err(io_error)?;
    Ok(bytes)
}
