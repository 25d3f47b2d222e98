//! The mesh-evaluation protocol of SHINE-Mapping (Zhong, Pan et al., ICRA 2023) and PIN-SLAM
//! (Pan et al., T-RO 2024), their `eval_mesh`, so that figures can be set beside the published
//! tables (Mai City, Newer College).
//!
//! Steps, as those papers' evaluation script applies them:
//! 1. Crop the mesh to the reference cloud's axis-aligned box, widened in z only by the
//!    down-sampling size: a triangle stays when all three corners are inside (bounds
//!    inclusive).
//! 2. Draw `mesh_samples` area-uniform samples of the cropped mesh (10⁷ in the papers).
//! 3. Voxel-down-sample the samples and the reference at `downsample_m`: the grid starts half a
//!    voxel below each set's minimum corner, and each occupied voxel becomes the centroid of its
//!    points.
//! 4. Accuracy: each sample's distance to the nearest reference point; distances of at least
//!    `truncation_accuracy_m` are dropped (not counted at all).
//! 5. Completeness: each reference point's distance to the nearest sample, clamped at
//!    `truncation_completeness_m`.
//! 6. Chamfer-L1 = mean of the two means; Chamfer-L2 = √(mean of the two mean squares);
//!    precision = share of the kept accuracy distances below τ, recall = share of the
//!    completeness distances below τ (both strict), F-score = 2PR/(P + R).
//!
//! It differs from [`super::ground_truth_metrics`] in the truncations, the strict thresholds,
//! the down-sampling and in measuring against reference *points* rather than the exact surface.

use mb_core::TriangleMesh;
use nalgebra::{Point3, Vector3};
use rustc_hash::FxHashMap;
use serde::Serialize;

use super::sampling::{sample_mesh_area_uniform, PointIndex};
use crate::error::EvalError;

/// The settings of one published evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ProtocolParams {
    /// Name for reports, e.g. `"mai-city"`.
    pub name: &'static str,
    /// Voxel size of the down-sampling of both point sets (metres); 0 = none.
    pub downsample_m: f64,
    /// Inlier threshold τ of precision / recall (metres).
    pub threshold_m: f64,
    /// Accuracy distances at or beyond this are dropped (metres).
    pub truncation_accuracy_m: f64,
    /// Completeness distances are clamped to this (metres).
    pub truncation_completeness_m: f64,
    /// Area-uniform samples drawn from the cropped mesh.
    pub mesh_samples: usize,
    /// Crop the mesh to the reference's box first.
    pub crop_to_reference_box: bool,
    /// Seed of the mesh samples.
    pub seed: u64,
}

impl ProtocolParams {
    /// Mai City as SHINE-Mapping and PIN-SLAM evaluate it: down-sampling 0.01 m, τ 0.1 m,
    /// accuracy truncation 0.2 m, completeness truncation 2.0 m, 10⁷ samples, cropped.
    pub fn mai_city() -> Self {
        Self {
            name: "mai-city",
            downsample_m: 0.01,
            threshold_m: 0.1,
            truncation_accuracy_m: 0.2,
            truncation_completeness_m: 2.0,
            mesh_samples: 10_000_000,
            crop_to_reference_box: true,
            seed: 1,
        }
    }

    /// Newer College: down-sampling 0.04 m, τ 0.2 m, truncations 0.4 m and 2.0 m.
    pub fn newer_college() -> Self {
        Self {
            name: "newer-college",
            downsample_m: 0.04,
            threshold_m: 0.2,
            truncation_accuracy_m: 0.4,
            truncation_completeness_m: 2.0,
            ..Self::mai_city()
        }
    }
}

/// The figures of [`published_protocol`]. Shares are fractions in `[0, 1]` (the papers print
/// percent).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ProtocolMetrics {
    /// The settings used.
    pub params: ProtocolParams,
    /// Mean of the kept accuracy distances (metres); NaN when none is kept.
    pub accuracy_mean: f64,
    /// Mean of the clamped completeness distances (metres).
    pub completeness_mean: f64,
    /// `(accuracy_mean + completeness_mean) / 2`.
    pub chamfer_l1: f64,
    /// `√((mean acc² + mean comp²) / 2)`.
    pub chamfer_l2: f64,
    /// Share of the kept accuracy distances below τ.
    pub precision: f64,
    /// Share of the completeness distances below τ.
    pub recall: f64,
    /// `2PR / (P + R)`, 0 when both are 0.
    pub fscore: f64,
    /// Triangles left after the crop.
    pub cropped_triangles: usize,
    /// Mesh samples after down-sampling.
    pub mesh_points: usize,
    /// Reference points after down-sampling.
    pub reference_points: usize,
    /// Mesh samples whose accuracy distance was dropped by the truncation.
    pub accuracy_dropped: usize,
}

/// The triangles of `mesh` whose three corners lie in `[min, max]` (inclusive), with all
/// vertices kept (step 1).
pub fn crop_to_box(mesh: &TriangleMesh, min: &Point3<f64>, max: &Point3<f64>) -> TriangleMesh {
    let inside = |p: &Point3<f64>| (0..3).all(|k| p[k] >= min[k] && p[k] <= max[k]);
    let keep: Vec<bool> = mesh.vertices.iter().map(inside).collect();
    TriangleMesh {
        vertices: mesh.vertices.clone(),
        triangles: mesh
            .triangles
            .iter()
            .filter(|t| {
                t.iter()
                    .all(|&i| keep.get(i as usize).copied().unwrap_or(false))
            })
            .copied()
            .collect(),
        ..TriangleMesh::default()
    }
}

/// Voxel down-sampling (step 3): the grid's origin is half a voxel below the set's minimum
/// corner; each occupied voxel gives the centroid of its points, in voxel order. `voxel_m <= 0`
/// returns the points unchanged.
pub fn voxel_downsample(points: &[Point3<f64>], voxel_m: f64) -> Vec<Point3<f64>> {
    if voxel_m <= 0.0 || points.is_empty() {
        return points.to_vec();
    }
    let mut min = points[0];
    for p in points {
        min = min.inf(p);
    }
    let origin = min.coords - Vector3::repeat(voxel_m * 0.5);
    let mut sums: FxHashMap<(i64, i64, i64), (Vector3<f64>, usize)> = FxHashMap::default();
    for p in points {
        let r = (p.coords - origin) / voxel_m;
        let key = (r.x.floor() as i64, r.y.floor() as i64, r.z.floor() as i64);
        let e = sums.entry(key).or_insert((Vector3::zeros(), 0));
        e.0 += p.coords;
        e.1 += 1;
    }
    let mut cells: Vec<_> = sums.into_iter().collect();
    cells.sort_unstable_by_key(|(k, _)| *k);
    cells
        .into_iter()
        .map(|(_, (sum, n))| Point3::from(sum / n as f64))
        .collect()
}

/// Steps 4–6 on given nearest-neighbour distances: `accuracy` from mesh samples to the
/// reference, `completeness` from the reference to the samples.
pub fn protocol_scores(
    accuracy: &[f64],
    completeness: &[f64],
    params: &ProtocolParams,
) -> ProtocolMetrics {
    let kept: Vec<f64> = accuracy
        .iter()
        .copied()
        .filter(|d| *d < params.truncation_accuracy_m)
        .collect();
    let comp: Vec<f64> = completeness
        .iter()
        .map(|d| d.min(params.truncation_completeness_m))
        .collect();
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let mean_sq = |v: &[f64]| v.iter().map(|d| d * d).sum::<f64>() / v.len() as f64;
    let below =
        |v: &[f64]| v.iter().filter(|d| **d < params.threshold_m).count() as f64 / v.len() as f64;
    let (acc, com) = (mean(&kept), mean(&comp));
    let (precision, recall) = (below(&kept), below(&comp));
    let fscore = if precision + recall > 0.0 {
        2.0 * precision * recall / (precision + recall)
    } else {
        0.0
    };
    ProtocolMetrics {
        params: *params,
        accuracy_mean: acc,
        completeness_mean: com,
        chamfer_l1: 0.5 * (acc + com),
        chamfer_l2: (0.5 * (mean_sq(&kept) + mean_sq(&comp))).sqrt(),
        precision,
        recall,
        fscore,
        cropped_triangles: 0,
        mesh_points: accuracy.len(),
        reference_points: completeness.len(),
        accuracy_dropped: accuracy.len() - kept.len(),
    }
}

/// Evaluate `mesh` against the `reference` cloud (e.g. a simulated set's noise-free surface
/// samples, or a ground-truth map) with a published protocol (steps 1–6 above).
///
/// # Errors
/// [`EvalError::InvalidParameter`] for a non-positive threshold or truncation or zero samples;
/// [`EvalError::EmptyPoints`] / [`EvalError::NonFinitePoint`] for the reference;
/// [`EvalError::EmptyMesh`] when no triangle survives the crop; the sampling errors of
/// [`sample_mesh_area_uniform`].
pub fn published_protocol(
    mesh: &TriangleMesh,
    reference: &[Point3<f64>],
    params: &ProtocolParams,
) -> Result<ProtocolMetrics, EvalError> {
    for (name, v) in [
        ("threshold_m", params.threshold_m),
        ("truncation_accuracy_m", params.truncation_accuracy_m),
        (
            "truncation_completeness_m",
            params.truncation_completeness_m,
        ),
    ] {
        if !(v > 0.0 && v.is_finite()) {
            return Err(EvalError::InvalidParameter {
                name,
                value: v.to_string(),
                reason: "thresholds and truncations must be positive and finite (metres)",
            });
        }
    }
    if params.mesh_samples == 0 || !(params.downsample_m >= 0.0 && params.downsample_m.is_finite())
    {
        return Err(EvalError::InvalidParameter {
            name: "mesh_samples / downsample_m",
            value: format!("{} / {}", params.mesh_samples, params.downsample_m),
            reason: "need at least one mesh sample and a down-sampling size >= 0",
        });
    }
    // Validates the reference (non-empty, finite) before any work.
    PointIndex::new(reference)?;
    let cropped = if params.crop_to_reference_box {
        let mut min = reference[0];
        let mut max = reference[0];
        for p in reference {
            min = min.inf(p);
            max = max.sup(p);
        }
        min.z -= params.downsample_m;
        max.z += params.downsample_m;
        crop_to_box(mesh, &min, &max)
    } else {
        mesh.clone()
    };
    if cropped.triangles.is_empty() {
        return Err(EvalError::EmptyMesh);
    }
    let samples = sample_mesh_area_uniform(&cropped, params.mesh_samples, params.seed)?;
    let samples = voxel_downsample(&samples, params.downsample_m);
    let reference = voxel_downsample(reference, params.downsample_m);
    let accuracy = PointIndex::new(&reference)?.nearest_distances(&samples);
    let completeness = PointIndex::new(&samples)?.nearest_distances(&reference);
    let mut metrics = protocol_scores(&accuracy, &completeness, params);
    metrics.cropped_triangles = cropped.triangles.len();
    Ok(metrics)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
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

    fn grid(z: f64, step: f64) -> Vec<Point3<f64>> {
        let n = (1.0 / step).round() as usize;
        let mut v = Vec::new();
        for i in 0..=n {
            for j in 0..=n {
                v.push(Point3::new(i as f64 * step, j as f64 * step, z));
            }
        }
        v
    }

    fn params(tau: f64) -> ProtocolParams {
        ProtocolParams {
            name: "test",
            downsample_m: 0.0,
            threshold_m: tau,
            truncation_accuracy_m: 0.2,
            truncation_completeness_m: 2.0,
            mesh_samples: 40_000,
            crop_to_reference_box: true,
            seed: 3,
        }
    }

    #[test]
    fn scores_by_hand() {
        // Accuracy 0.3 is dropped (>= 0.2); completeness 3.0 is clamped to 2.0.
        let m = protocol_scores(&[0.05, 0.15, 0.3], &[0.02, 0.5, 3.0], &params(0.1));
        assert_eq!(m.accuracy_dropped, 1);
        assert!((m.accuracy_mean - 0.1).abs() < 1e-15);
        assert!((m.completeness_mean - 2.52 / 3.0).abs() < 1e-15);
        assert!((m.chamfer_l1 - 0.5 * (0.1 + 0.84)).abs() < 1e-12);
        let l2 = (0.5f64 * ((0.0025 + 0.0225) / 2.0 + (0.0004 + 0.25 + 4.0) / 3.0)).sqrt();
        assert!((m.chamfer_l2 - l2).abs() < 1e-12);
        assert_eq!(m.precision, 0.5);
        assert!((m.recall - 1.0 / 3.0).abs() < 1e-15);
        assert!((m.fscore - 0.4).abs() < 1e-12);
        // Strict thresholds: exactly τ is not an inlier, exactly the truncation is dropped.
        let m = protocol_scores(&[0.1, 0.2], &[0.1], &params(0.1));
        assert_eq!((m.precision, m.recall, m.accuracy_dropped), (0.0, 0.0, 1));
        assert_eq!(m.fscore, 0.0);
    }

    #[test]
    fn crop_and_downsample_by_hand() {
        let mesh = TriangleMesh {
            vertices: vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(1.0, 0.0, 0.0),
                Point3::new(0.0, 1.0, 0.0),
                Point3::new(2.0, 2.0, 0.0),
                Point3::new(0.5, 0.5, 0.0),
            ],
            triangles: vec![[0, 1, 2], [1, 3, 2], [0, 1, 4]],
            ..TriangleMesh::default()
        };
        let c = crop_to_box(
            &mesh,
            &Point3::new(-0.1, -0.1, -0.1),
            &Point3::new(1.0, 1.0, 0.1),
        );
        // The triangle with the corner (2, 2) goes; corners on the box's face stay.
        assert_eq!(c.triangles, vec![[0, 1, 2], [0, 1, 4]]);
        // Grid origin at min − s/2 = −0.005: 0 and 0.004 share a voxel, 0.006 and 0.011 the next.
        let pts = [0.0, 0.004, 0.006, 0.011].map(|x| Point3::new(x, 0.0, 0.0));
        let d = voxel_downsample(&pts, 0.01);
        assert_eq!(d.len(), 2);
        assert!((d[0].x - 0.002).abs() < 1e-15 && (d[1].x - 0.0085).abs() < 1e-15);
        assert_eq!(voxel_downsample(&pts, 0.0), pts.to_vec());
    }

    #[test]
    fn offset_square_and_missing_parts() {
        // Mesh: the unit square at z = 0 plus a far patch outside the reference's box (cropped
        // away). Reference: a 1 cm grid on the square 5 cm above it, and 10 points 3 m away
        // that no mesh covers (completeness clamped at 2 m), 5 cm below it so that the box spans
        // the mesh in z.
        let mut mesh = square(0.0, 0.0, 1.0);
        let far = square(0.0, 5.0, 6.0);
        let base = mesh.vertices.len() as u32;
        mesh.vertices.extend(far.vertices);
        mesh.triangles
            .extend(far.triangles.iter().map(|t| t.map(|i| i + base)));
        let mut reference = grid(0.05, 0.01);
        let n_grid = reference.len();
        for i in 0..10 {
            reference.push(Point3::new(0.5, 4.0 + 0.01 * i as f64, -0.05));
        }
        let m = published_protocol(&mesh, &reference, &params(0.1)).unwrap();
        assert_eq!(m.cropped_triangles, 2);
        assert_eq!(m.accuracy_dropped, 0);
        // Every sample is 5 cm (up to half the grid's diagonal step) below a reference point.
        assert!(
            m.accuracy_mean > 0.05 && m.accuracy_mean < 0.0502,
            "{}",
            m.accuracy_mean
        );
        assert_eq!(m.precision, 1.0);
        let expected_recall = n_grid as f64 / reference.len() as f64;
        assert!((m.recall - expected_recall).abs() < 1e-12);
        // Completeness: the grid points ≈ 5 cm, the 10 far ones exactly 2 m.
        let comp = (n_grid as f64 * 0.05 + 10.0 * 2.0) / reference.len() as f64;
        assert!(
            (m.completeness_mean - comp).abs() < 2e-4,
            "{}",
            m.completeness_mean
        );
        // τ below the offset: nothing is an inlier.
        let m = published_protocol(&mesh, &reference, &params(0.04)).unwrap();
        assert_eq!((m.precision, m.recall, m.fscore), (0.0, 0.0, 0.0));
        // Accuracy truncation below the offset: every accuracy distance is dropped.
        let mut p = params(0.1);
        p.truncation_accuracy_m = 0.04;
        let m = published_protocol(&mesh, &reference, &p).unwrap();
        assert_eq!(m.accuracy_dropped, m.mesh_points);
        assert!(m.accuracy_mean.is_nan());
    }

    #[test]
    fn matches_a_brute_force_evaluation() {
        // A tilted, bent mesh (its corner (1, 1) 0.22 m off the reference's plane) and a noisy
        // reference; the oracle repeats steps 1–6 with
        // brute-force nearest neighbours on the same samples.
        let mesh = TriangleMesh {
            vertices: vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(1.0, 0.0, 0.2),
                Point3::new(1.0, 1.0, 0.62),
                Point3::new(0.0, 1.0, 0.1),
                Point3::new(2.0, 0.5, 0.9),
            ],
            triangles: vec![[0, 1, 2], [0, 2, 3], [1, 4, 2]],
            ..TriangleMesh::default()
        };
        let mut rng = mb_core::synth::SplitMix64::new(11);
        let reference: Vec<Point3<f64>> = (0..1500)
            .map(|_| {
                let (x, y) = (rng.range(-0.05, 1.6), rng.range(-0.05, 1.05));
                Point3::new(x, y, 0.3 * x + 0.1 * y + rng.range(-0.08, 0.08))
            })
            .collect();
        let mut p = params(0.05);
        p.downsample_m = 0.03;
        p.mesh_samples = 3000;
        p.truncation_accuracy_m = 0.1;
        p.truncation_completeness_m = 0.3;
        let got = published_protocol(&mesh, &reference, &p).unwrap();
        let mut min = reference[0];
        let mut max = reference[0];
        for q in &reference {
            min = min.inf(q);
            max = max.sup(q);
        }
        min.z -= p.downsample_m;
        max.z += p.downsample_m;
        let cropped = crop_to_box(&mesh, &min, &max);
        let samples = voxel_downsample(
            &sample_mesh_area_uniform(&cropped, p.mesh_samples, p.seed).unwrap(),
            p.downsample_m,
        );
        let refd = voxel_downsample(&reference, p.downsample_m);
        let nearest = |q: &Point3<f64>, set: &[Point3<f64>]| {
            set.iter()
                .map(|s| (s - q).norm())
                .fold(f64::INFINITY, f64::min)
        };
        let acc: Vec<f64> = samples.iter().map(|q| nearest(q, &refd)).collect();
        let com: Vec<f64> = refd.iter().map(|q| nearest(q, &samples)).collect();
        let mut want = protocol_scores(&acc, &com, &p);
        want.cropped_triangles = cropped.triangles.len();
        assert_eq!(
            got.cropped_triangles, 2,
            "the triangle reaching x = 2 is cropped"
        );
        for (a, b) in [
            (got.accuracy_mean, want.accuracy_mean),
            (got.completeness_mean, want.completeness_mean),
            (got.chamfer_l2, want.chamfer_l2),
            (got.precision, want.precision),
            (got.recall, want.recall),
            (got.fscore, want.fscore),
        ] {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
        assert_eq!(got.accuracy_dropped, want.accuracy_dropped);
        assert!(got.accuracy_dropped > 0 && got.recall < 1.0 && got.precision < 1.0);
    }

    #[test]
    fn bad_parameters_are_errors() {
        let mesh = square(0.0, 0.0, 1.0);
        let reference = grid(0.0, 0.1);
        let mut p = params(0.0);
        assert!(matches!(
            published_protocol(&mesh, &reference, &p),
            Err(EvalError::InvalidParameter { .. })
        ));
        p = params(0.1);
        p.mesh_samples = 0;
        assert!(published_protocol(&mesh, &reference, &p).is_err());
        assert!(matches!(
            published_protocol(&mesh, &[], &params(0.1)),
            Err(EvalError::EmptyPoints { .. })
        ));
        // The mesh lies wholly outside the reference's box.
        assert!(matches!(
            published_protocol(&square(0.0, 5.0, 6.0), &reference, &params(0.1)),
            Err(EvalError::EmptyMesh)
        ));
        let m = ProtocolParams::newer_college();
        assert_eq!(
            (
                m.downsample_m,
                m.threshold_m,
                m.truncation_accuracy_m,
                m.truncation_completeness_m
            ),
            (0.04, 0.2, 0.4, 2.0)
        );
    }
}
