//! Metrics against an exact ground-truth surface (simulated data).

use mb_core::TriangleMesh;
use nalgebra::Point3;
use rayon::prelude::*;
use serde::Serialize;

use super::distance::MeshDistance;
use super::sampling::sample_mesh_area_uniform;
use super::stats::{coverage, DistanceStats};
use crate::error::EvalError;

/// Accuracy, completeness, Chamfer-L1 and precision / recall / F-score at `tau`.
///
/// The protocol of recent LiDAR mapping papers (e.g. SHINE-Mapping, Zhong et al. ICRA 2023;
/// PIN-SLAM, Pan et al. T-RO 2024; after Knapitsch et al.'s Tanks and Temples F-score):
/// accuracy = distances of area-uniform mesh samples to the true surface, completeness =
/// distances of true-surface samples to the mesh, Chamfer-L1 = mean of the two means,
/// precision = fraction of mesh samples within `tau` of the truth, recall = fraction of truth
/// samples within `tau` of the mesh, F-score = their harmonic mean (0 when both are 0).
/// "Within" is inclusive (`<= tau`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct GtMetrics {
    /// Mesh samples → true surface (metres).
    pub accuracy: DistanceStats,
    /// True-surface samples → mesh (metres).
    pub completeness: DistanceStats,
    /// `(accuracy.mean + completeness.mean) / 2` (metres).
    pub chamfer_l1: f64,
    /// Fraction of mesh samples within `tau` of the truth.
    pub precision: f64,
    /// Fraction of truth samples within `tau` of the mesh.
    pub recall: f64,
    /// `2 P R / (P + R)`.
    pub fscore: f64,
    /// The threshold used (metres).
    pub tau: f64,
}

/// Compute [`GtMetrics`].
///
/// `surface_distance` is the exact unsigned distance to the true surface (e.g. the simulator's
/// scene); `gt_surface_samples` are points on the true surface (area-uniform, visible part
/// only if completeness should ignore what no scan could see). `n_mesh_samples` area-uniform
/// samples of `mesh` are drawn with `seed`; `mesh_distance` must be built from `mesh`.
///
/// # Errors
/// [`EvalError::InvalidParameter`] for `tau` not positive and finite or `n_mesh_samples == 0`;
/// [`EvalError::EmptyPoints`] without ground-truth samples; sampling errors of
/// [`sample_mesh_area_uniform`].
pub fn ground_truth_metrics(
    mesh: &TriangleMesh,
    mesh_distance: &MeshDistance,
    surface_distance: &(dyn Fn(&Point3<f64>) -> f64 + Sync),
    gt_surface_samples: &[Point3<f64>],
    tau: f64,
    n_mesh_samples: usize,
    seed: u64,
) -> Result<GtMetrics, EvalError> {
    if !(tau.is_finite() && tau > 0.0) {
        return Err(EvalError::InvalidParameter {
            name: "tau",
            value: tau.to_string(),
            reason: "the F-score threshold must be positive and finite (default: the voxel size)",
        });
    }
    if n_mesh_samples == 0 {
        return Err(EvalError::InvalidParameter {
            name: "n_mesh_samples",
            value: "0".into(),
            reason: "need at least one mesh sample",
        });
    }
    if gt_surface_samples.is_empty() {
        return Err(EvalError::EmptyPoints {
            what: "ground-truth surface",
        });
    }
    let mesh_samples = sample_mesh_area_uniform(mesh, n_mesh_samples, seed)?;
    let acc: Vec<f64> = mesh_samples
        .par_iter()
        .with_min_len(256)
        .map(surface_distance)
        .collect();
    let comp = mesh_distance.distances(gt_surface_samples);
    let precision = coverage(&acc, tau);
    let recall = coverage(&comp, tau);
    let fscore = if precision + recall > 0.0 {
        2.0 * precision * recall / (precision + recall)
    } else {
        0.0
    };
    let accuracy = DistanceStats::from_distances(acc);
    let completeness = DistanceStats::from_distances(comp);
    Ok(GtMetrics {
        accuracy,
        completeness,
        chamfer_l1: 0.5 * (accuracy.mean + completeness.mean),
        precision,
        recall,
        fscore,
        tau,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(z: f64, x0: f64, x1: f64) -> TriangleMesh {
        TriangleMesh {
            vertices: vec![
                Point3::new(x0, 0.0, z),
                Point3::new(x1, 0.0, z),
                Point3::new(x1, 1.0, z),
                Point3::new(x0, 1.0, z),
            ],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
            ..TriangleMesh::default()
        }
    }

    fn truth_samples() -> Vec<Point3<f64>> {
        let mut v = Vec::new();
        for i in 0..100 {
            for j in 0..100 {
                v.push(Point3::new(
                    (i as f64 + 0.5) / 100.0,
                    (j as f64 + 0.5) / 100.0,
                    0.0,
                ));
            }
        }
        v
    }

    #[test]
    fn offset_half_plane() {
        // Truth: the unit square at z = 0. Mesh: its left half, lifted by 0.01.
        let truth = |p: &Point3<f64>| {
            let dx = (p.x.clamp(0.0, 1.0) - p.x).abs();
            let dy = (p.y.clamp(0.0, 1.0) - p.y).abs();
            (dx * dx + dy * dy + p.z * p.z).sqrt()
        };
        let mesh = square(0.01, 0.0, 0.5);
        let md = MeshDistance::new(&mesh).unwrap();
        let gt = truth_samples();
        let m = ground_truth_metrics(&mesh, &md, &truth, &gt, 0.02, 5000, 3).unwrap();
        assert!((m.accuracy.mean - 0.01).abs() < 1e-12 && m.precision == 1.0);
        // Recall: the left half plus a sliver within sqrt(0.02² - 0.01²) of the edge.
        let sliver = (0.02f64.powi(2) - 0.01f64.powi(2)).sqrt();
        assert!((m.recall - (0.5 + sliver)).abs() < 0.011, "{}", m.recall);
        assert!((m.fscore - 2.0 * m.recall / (1.0 + m.recall)).abs() < 1e-12);
        assert!((m.chamfer_l1 - 0.5 * (m.accuracy.mean + m.completeness.mean)).abs() < 1e-15);
        assert_eq!(
            m,
            ground_truth_metrics(&mesh, &md, &truth, &gt, 0.02, 5000, 3).unwrap()
        );
        assert!(matches!(
            ground_truth_metrics(&mesh, &md, &truth, &gt, 0.0, 10, 3),
            Err(EvalError::InvalidParameter { name: "tau", .. })
        ));
        assert!(matches!(
            ground_truth_metrics(&mesh, &md, &truth, &[], 0.1, 10, 3),
            Err(EvalError::EmptyPoints { .. })
        ));
    }
}
