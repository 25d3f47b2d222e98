//! A test and benchmark helper: sweeps of the simulated building of `mb_voxel_planes::scene`,
//! so a Python benchmark feeds the map the very points of the Rust `incremental` example.

use mb_voxel_planes::scene::{building_scene, SweepScanner};
use nalgebra::Point3;
use pyo3::prelude::*;

use crate::arrays::rows3;
use crate::interrupt::detached;

/// Points of a simulated 360° sweep of about `points` points from `origin` over the building
/// scene (2 mm range noise, seeded), N×3 float64 in scan order. With `sector_points`, only
/// the first columns holding about that many points, cut as the `incremental` example of
/// mb-voxel-planes cuts its 100k-point sector (starting at azimuth 1 rad). For tests and
/// benchmarks.
#[pyfunction]
#[pyo3(signature = (origin, points, seed, sector_points=None))]
pub fn _scene_sweep<'py>(
    py: Python<'py>,
    origin: [f64; 3],
    points: usize,
    seed: u64,
    sector_points: Option<usize>,
) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
    let mut scanner =
        SweepScanner::full(Point3::new(origin[0], origin[1], origin[2]), points, seed);
    if let Some(n) = sector_points {
        // The example's `sector_scan`: whole columns over the matching azimuth span.
        let full = scanner.columns;
        scanner.columns = n.div_ceil(scanner.rows);
        scanner.azimuth = (
            1.0,
            1.0 + std::f64::consts::TAU * scanner.columns as f64 / full as f64,
        );
    }
    let pts = detached(py, || scanner.scan_points(&building_scene()))?;
    rows3::<_, f64>(py, pts)
}
