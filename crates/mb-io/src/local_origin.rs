//! The local-origin shift of large (georeferenced) coordinates.
//!
//! The shift is decided by the first point read, so a reader that streams an input chunk by
//! chunk ([`crate::PointStream`]) can apply it from the first chunk on and get the points, and
//! every mesh built from them, exactly as the whole-file read does.

use std::path::Path;

use mb_core::Ensemble;
use nalgebra::{Point3, Translation3, Vector3};

/// Coordinates beyond this magnitude (metres) trigger the local-origin shift.
pub const LARGE_COORDINATE: f64 = 1e5;

/// The shift for an input whose first point is `first`: its coordinates floored when one of
/// them exceeds [`LARGE_COORDINATE`] in magnitude (UTM-scale LAS, georeferenced PLY), else
/// `None`. Subtracting it keeps the points near the origin, where float32 output and voxel
/// keys keep their precision.
pub fn local_origin_for(first: &Point3<f64>) -> Option<Vector3<f64>> {
    (first.coords.abs().max() > LARGE_COORDINATE).then(|| first.coords.map(f64::floor))
}

/// The shift [`local_origin_for`] the ensemble's first point, subtracted from every point,
/// pose and sensor origin and added to [`Ensemble::georef_offset`]; returns it.
pub fn shift_to_local_origin(ensemble: &mut Ensemble) -> Option<Vector3<f64>> {
    use rayon::prelude::*;
    let first = ensemble
        .scans
        .iter()
        .find_map(|s| s.cloud.positions.first())?;
    let off = local_origin_for(first)?;
    for s in &mut ensemble.scans {
        s.cloud.positions.par_iter_mut().for_each(|p| *p -= off);
        s.world_from_scan = Translation3::from(-off) * s.world_from_scan;
        if let Some(o) = s.sensor_origin_in_world.as_mut() {
            *o -= off;
        }
    }
    ensemble.georef_offset += off;
    Some(off)
}

/// The warning a read gives when it shifted `path`'s points by `off`.
pub fn shift_warning(path: &Path, off: &Vector3<f64>) -> String {
    format!(
        "{}: coordinates exceed {LARGE_COORDINATE} m; shifted to a local origin by ({}, {}, {}) \
         (recorded as georef_offset)",
        path.display(),
        off.x,
        off.y,
        off.z
    )
}
