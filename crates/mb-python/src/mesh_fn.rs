//! `meshbench.mesh`: any registered mesher on a numpy cloud or a `Cloud` read from a file.
//!
//! Parameters are checked by the mesher's factory before any point is touched, as the command
//! line does. Voxel planes reads the caller's float64 buffer in place through
//! [`VoxelPlanesBatch`], the path the batch mesher itself runs, so its result is the command
//! line's to the byte; the other meshers take an owned [`Ensemble`] (one copy of the points, or none for a
//! `Cloud`) and run on a helper thread that Ctrl-C abandons.

use std::sync::Arc;

use mb_core::{Ensemble, MeshError, MeshOutput, MesherSettings, PointCloud, Scan};
use mb_voxel_planes::VoxelPlanesBatch;
use nalgebra::Isometry3;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::{first_nonfinite, keep_finite, nonfinite_error, warn_dropped};
use crate::cloud::Cloud;
use crate::errors::mesh_error;
use crate::interrupt::{detached, interruptible};
use crate::mesh_arrays::{mesh_result_to_py, MeshResult};
use crate::params;
use crate::scan_ref::{insert_finite, ScanArrays, ScanRef};

/// The name voxel planes is registered under.
const VOXEL_PLANES: &str = mb_voxel_planes::mesher::NAME;

/// Voxel planes on borrowed scans: [`VoxelPlanesBatch`] (the path of `VoxelPlanesMesher::mesh`)
/// with the points read in place, the GIL released, and Ctrl-C checked between scans;
/// non-finite points as [`insert_finite`] handles them.
fn voxel_planes(
    py: Python<'_>,
    scans: &[ScanRef<'_>],
    settings: &MesherSettings,
    strict_nonfinite: bool,
) -> PyResult<MeshOutput> {
    let mut batch = VoxelPlanesBatch::from_settings(settings).map_err(mesh_error)?;
    for scan in scans {
        insert_finite(py, scan, strict_nonfinite, nonfinite_at, |s| {
            batch.insert(s.slices())
        })?
        .map_err(mesh_error)?;
        py.check_signals()?;
    }
    detached(py, || batch.finish())?.map_err(mesh_error)
}

/// A one-scan ensemble of the given points, non-finite points dropped (with a warning) or
/// refused.
fn ensemble_of(py: Python<'_>, scan: &ScanRef<'_>, strict_nonfinite: bool) -> PyResult<Ensemble> {
    let cloud = match first_nonfinite(scan.points) {
        Some(index) if strict_nonfinite => return Err(nonfinite_error(scan.name, index)),
        Some(_) => {
            let finite = keep_finite(scan.points, scan.intensity, scan.temperature, scan.colour);
            warn_dropped(py, scan.name, finite.dropped)?;
            PointCloud {
                positions: finite.points,
                intensity: finite.intensity,
                temperature: finite.temperature,
                color: finite.colour,
                ..PointCloud::default()
            }
        }
        None => PointCloud {
            positions: scan.points.to_vec(),
            intensity: scan.intensity.map(<[f32]>::to_vec),
            temperature: scan.temperature.map(<[f32]>::to_vec),
            color: scan.colour.map(<[mb_core::Rgb]>::to_vec),
            ..PointCloud::default()
        },
    };
    let mut s = Scan::from_world_cloud(scan.name, cloud);
    if let Some(o) = scan.origin {
        s.world_from_scan = Isometry3::translation(o.x, o.y, o.z);
        s.sensor_origin_in_world = Some(o);
    }
    Ok(Ensemble::single(s))
}

/// Mesh a point cloud with a registered method.
///
/// `points` is an N×3 array (float64 read in place; float32 or anything else converted once)
/// or a `Cloud` from `meshbench.read`, with optional per-point `intensity`, `temperature` and
/// `colors` (N×3 uint8, or floats in [0, 1]) for an array. `voxel_size` (metres) is the common
/// scale of every method; further keyword arguments are the method's parameters by their command-line names
/// (`window="octant"`, `min_points=4`, `mu=2.5`, ...; see `meshbench.methods()`). Unknown names
/// and bad values raise `ValueError` with the command line's message. Returns the fields of a
/// `meshbench.Mesh`.
#[pyfunction]
#[pyo3(signature = (points, method="voxel-planes", voxel_size=None, sensor_origin=None, *, intensity=None, temperature=None, colors=None, strict_nonfinite=false, **params))]
#[allow(clippy::too_many_arguments)]
pub fn mesh<'py>(
    py: Python<'py>,
    points: &Bound<'py, PyAny>,
    method: &str,
    voxel_size: Option<f64>,
    sensor_origin: Option<&Bound<'py, PyAny>>,
    intensity: Option<&Bound<'py, PyAny>>,
    temperature: Option<&Bound<'py, PyAny>>,
    colors: Option<&Bound<'py, PyAny>>,
    strict_nonfinite: bool,
    params: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let Some(factory) = meshbench::registry::find(method) else {
        return Err(PyValueError::new_err(format!(
            "unknown method `{method}`; registered methods: {}",
            meshbench::registry::names()
        )));
    };
    let Some(voxel_size) = voxel_size else {
        return Err(PyTypeError::new_err(
            "mesh() needs voxel_size: the voxel size / grid spacing in metres (the command line's --voxel-size)",
        ));
    };
    let settings = params::settings(voxel_size, params)?;
    // Build the mesher before touching the points, so a bad parameter fails fast.
    let mesher = factory.create(&settings).map_err(mesh_error)?;
    let method_name = mesher.name().to_string();
    let resolved = mesher.params();
    let (out, georef_offset) = if let Ok(cloud) = points.cast::<Cloud>() {
        if sensor_origin.is_some_and(|o| !o.is_none())
            || intensity.is_some_and(|o| !o.is_none())
            || temperature.is_some_and(|o| !o.is_none())
            || colors.is_some_and(|o| !o.is_none())
        {
            return Err(PyValueError::new_err(
                "a Cloud carries its own sensor origins and attributes: pass sensor_origin, intensity, temperature and colors only with an array",
            ));
        }
        let ensemble = Arc::clone(&cloud.get().ensemble);
        let georef = ensemble.georef_offset;
        let out = if method_name == VOXEL_PLANES {
            let scans: Vec<ScanRef<'_>> = ensemble.scans.iter().map(ScanRef::of_scan).collect();
            voxel_planes(py, &scans, &settings, strict_nonfinite)?
        } else {
            interruptible(py, move || mesher.mesh(&ensemble))?.map_err(mesh_error)?
        };
        (out, georef)
    } else {
        let arrays = ScanArrays::from_py(points, sensor_origin, intensity, temperature, colors)?;
        let scan = arrays.scan_ref()?;
        let out = if method_name == VOXEL_PLANES {
            voxel_planes(py, &[scan], &settings, strict_nonfinite)?
        } else {
            let ensemble = ensemble_of(py, &scan, strict_nonfinite)?;
            interruptible(py, move || mesher.mesh(&ensemble))?.map_err(mesh_error)?
        };
        (out, nalgebra::Vector3::zeros())
    };
    mesh_result_to_py(
        py,
        MeshResult {
            out,
            method: method_name,
            params: resolved,
            georef_offset,
        },
    )
}

/// The index of the point the batch refused as non-finite.
fn nonfinite_at(e: &MeshError) -> Option<usize> {
    match e {
        MeshError::NonFiniteInput { index, .. } => Some(*index),
        _ => None,
    }
}
