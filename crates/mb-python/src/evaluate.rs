//! `meshbench.evaluate`: the harness's metrics of one mesh against its input points.
//!
//! The measurements `meshbench eval` makes per mesh (its `results.csv` columns, same names):
//! compression in bytes and counts; exact point-to-surface distance of at most
//! `max_error_points` input points (a seeded subsample) to the nearest triangle; coverage
//! (share within `voxel_size / 2`); the reverse distance of `mesh_samples` area-uniform mesh
//! samples to the nearest input point; and, given a true surface as a mesh, accuracy,
//! completeness, Chamfer-L1 and precision / recall / F-score at `tau = voxel_size`.

use mb_core::TriangleMesh;
use mb_eval::metrics::{self, Compression, DistanceStats, MeshDistance, PointIndex};
use nalgebra::Point3;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::{first_nonfinite, keep_finite, points_arg, warn_dropped};
use crate::cloud::Cloud;
use crate::errors::eval_error;
use crate::interrupt::interruptible;
use crate::mesh_arrays::mesh_from_py;

/// What one evaluation measured, as `(column, value)` pairs in `results.csv` order.
type Row = Vec<(&'static str, f64)>;

fn distance_columns(row: &mut Row, prefix: [&'static str; 5], s: &DistanceStats) {
    let values = [s.mean, s.rms, s.median, s.p95, s.max];
    row.extend(prefix.into_iter().zip(values));
}

/// The settings of one evaluation.
struct EvalSettings {
    voxel_size: Option<f64>,
    max_error_points: usize,
    mesh_samples: usize,
    seed: u64,
}

fn measure(
    mesh: &TriangleMesh,
    points: &[Point3<f64>],
    truth: Option<&TriangleMesh>,
    settings: &EvalSettings,
) -> Result<Row, mb_eval::EvalError> {
    let c = Compression::of(points.len(), mesh);
    let mut row: Row = vec![
        ("vertices", mesh.vertex_count() as f64),
        ("triangles", mesh.triangle_count() as f64),
        ("input_bytes", c.input_bytes as f64),
        ("output_bytes", c.output_bytes as f64),
        ("compression_bytes", c.ratio_bytes),
        ("points_per_vertex", c.points_per_vertex),
        ("points_per_triangle", c.points_per_triangle),
    ];
    if mesh.is_empty() {
        return Ok(row);
    }
    let md = MeshDistance::new(mesh)?;
    let d =
        metrics::point_to_surface_distances(points, &md, settings.max_error_points, settings.seed);
    let p2s = DistanceStats::from_distances(d.clone());
    distance_columns(
        &mut row,
        ["p2s_mean", "p2s_rms", "p2s_median", "p2s_p95", "p2s_max"],
        &p2s,
    );
    row.push(("p2s_points", p2s.count as f64));
    if let Some(s) = settings.voxel_size {
        row.push(("coverage", metrics::coverage(&d, s / 2.0)));
    }
    let index = PointIndex::new(points)?;
    let rev = metrics::reverse_distance(mesh, &index, settings.mesh_samples, settings.seed)?;
    distance_columns(
        &mut row,
        ["s2p_mean", "s2p_rms", "s2p_median", "s2p_p95", "s2p_max"],
        &rev,
    );
    if let Some(truth) = truth {
        let tau = settings.voxel_size.unwrap_or(f64::NAN);
        let truth_distance = MeshDistance::new(truth)?;
        let truth_samples =
            metrics::sample_mesh_area_uniform(truth, settings.mesh_samples, settings.seed)?;
        let dist = |p: &Point3<f64>| truth_distance.distance(p);
        let g = metrics::ground_truth_metrics(
            mesh,
            &md,
            &dist,
            &truth_samples,
            tau,
            settings.mesh_samples,
            settings.seed,
        )?;
        row.extend([
            ("gt_tau", tau),
            ("gt_accuracy_mean", g.accuracy.mean),
            ("gt_completeness_mean", g.completeness.mean),
            ("gt_chamfer_l1", g.chamfer_l1),
            ("gt_precision", g.precision),
            ("gt_recall", g.recall),
            ("gt_fscore", g.fscore),
        ]);
    }
    Ok(row)
}

/// Measure `mesh` against the `points` it was made from, as `meshbench eval` does.
///
/// `points` is an N×3 array or a `Cloud`; NaN/Inf points are dropped with a warning.
/// `voxel_size` (metres) sets the coverage threshold (`voxel_size / 2`) and the F-score's
/// `tau`; `truth` (a mesh of the true surface) adds the ground-truth columns. Returns a dict
/// keyed by the `results.csv` column names.
#[pyfunction]
#[pyo3(signature = (mesh, points, voxel_size=None, *, max_error_points=500_000, mesh_samples=200_000, seed=1, truth=None))]
#[allow(clippy::too_many_arguments)]
pub fn evaluate<'py>(
    py: Python<'py>,
    mesh: &Bound<'py, PyAny>,
    points: &Bound<'py, PyAny>,
    voxel_size: Option<f64>,
    max_error_points: usize,
    mesh_samples: usize,
    seed: u64,
    truth: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let (mesh, _) = mesh_from_py(mesh)?;
    let truth = match truth.filter(|t| !t.is_none()) {
        None => None,
        Some(t) => {
            if voxel_size.is_none() {
                return Err(PyValueError::new_err(
                    "evaluate(truth=...) needs voxel_size: the F-score threshold tau",
                ));
            }
            Some(mesh_from_py(t)?.0)
        }
    };
    let points: Vec<Point3<f64>> = if let Ok(cloud) = points.cast::<Cloud>() {
        cloud
            .get()
            .ensemble
            .scans
            .iter()
            .flat_map(|s| s.cloud.positions.iter().copied())
            .collect()
    } else {
        let array = points_arg(points, "points")?;
        let slice = array.as_slice()?;
        match first_nonfinite(slice) {
            None => slice.to_vec(),
            Some(_) => {
                let finite = keep_finite(slice, None, None, None);
                warn_dropped(py, "points", finite.dropped)?;
                finite.points
            }
        }
    };
    let settings = EvalSettings {
        voxel_size,
        max_error_points,
        mesh_samples,
        seed,
    };
    let row = interruptible(py, move || {
        measure(&mesh, &points, truth.as_ref(), &settings)
    })?
    .map_err(eval_error)?;
    let d = PyDict::new(py);
    for (k, v) in row {
        if matches!(
            k,
            "vertices" | "triangles" | "input_bytes" | "output_bytes" | "p2s_points"
        ) {
            d.set_item(k, v as u64)?;
        } else {
            d.set_item(k, v)?;
        }
    }
    Ok(d)
}
