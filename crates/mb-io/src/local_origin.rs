//! The local-origin shift of large (georeferenced) coordinates.

use mb_core::Ensemble;
use nalgebra::{Translation3, Vector3};

/// Coordinates beyond this magnitude (metres) trigger the local-origin shift.
pub const LARGE_COORDINATE: f64 = 1e5;

/// When any coordinate's magnitude exceeds [`LARGE_COORDINATE`], subtract the floored minimum
/// of the bounds from every point, pose and sensor origin, add it to
/// [`Ensemble::georef_offset`] and return it.
pub fn shift_to_local_origin(ensemble: &mut Ensemble) -> Option<Vector3<f64>> {
    use rayon::prelude::*;
    // Largest coordinate magnitude, in parallel (this runs on every read).
    let m = ensemble
        .scans
        .iter()
        .map(|s| {
            s.cloud
                .positions
                .par_iter()
                .map(|p| p.coords.abs().max())
                .reduce(|| 0.0, f64::max)
        })
        .fold(0.0, f64::max);
    if m <= LARGE_COORDINATE {
        return None;
    }
    let b = ensemble.bounds()?;
    let off = b.min.coords.map(f64::floor);
    for s in &mut ensemble.scans {
        for p in &mut s.cloud.positions {
            *p -= off;
        }
        s.world_from_scan = Translation3::from(-off) * s.world_from_scan;
        if let Some(o) = s.sensor_origin_in_world.as_mut() {
            *o -= off;
        }
    }
    ensemble.georef_offset += off;
    Some(off)
}
