//! Points per occupied voxel and per-voxel planarity on the world-aligned grid of edge `s`
//! (voxel `floor(p / s)`, the grid the meshers use).

use nalgebra::{Matrix3, Point3, SymmetricEigen, Vector3};
use rayon::prelude::*;

/// Fewest points a voxel needs for a plane fit (and for a planarity value).
pub const MIN_PLANE_POINTS: usize = 4;

/// What the voxel grid of a cloud looks like.
#[derive(Debug, Clone, PartialEq)]
pub struct VoxelSummary {
    /// Points in each occupied voxel, in voxel-key order.
    pub points_per_voxel: Vec<u32>,
    /// Planarity `1 − λ0/λ1` (eigenvalues of the points' covariance, ascending) of each voxel
    /// with at least [`MIN_PLANE_POINTS`] points, in voxel-key order; 0 when `λ1` vanishes (all
    /// points on one line or one spot: no plane).
    pub planarity: Vec<f64>,
}

type VoxelKey = (i64, i64, i64);

fn voxel_of(p: &Point3<f64>, voxel_size: f64) -> VoxelKey {
    (
        (p.x / voxel_size).floor() as i64,
        (p.y / voxel_size).floor() as i64,
        (p.z / voxel_size).floor() as i64,
    )
}

/// Planarity of a set of points (see [`VoxelSummary::planarity`]); coordinates should be small
/// (relative to the voxel) for precision.
pub fn planarity(points: &[Vector3<f64>]) -> f64 {
    let n = points.len() as f64;
    let mean = points.iter().sum::<Vector3<f64>>() / n;
    let mut cov = Matrix3::zeros();
    for p in points {
        let d = p - mean;
        cov += d * d.transpose();
    }
    cov /= n;
    let mut ev: Vec<f64> = SymmetricEigen::new(cov)
        .eigenvalues
        .iter()
        .copied()
        .collect();
    ev.sort_by(f64::total_cmp);
    let (l0, l1) = (ev[0].max(0.0), ev[1]);
    // λ1 below rounding noise of the voxel's own scale: no second direction, no plane.
    let scale = cov.trace().abs().max(f64::MIN_POSITIVE);
    if l1 <= scale * 1e-12 {
        0.0
    } else {
        (1.0 - l0 / l1).clamp(0.0, 1.0)
    }
}

/// Count the points of every occupied voxel of edge `voxel_size` and fit the planarity of those
/// with enough points. Non-finite points are skipped. Deterministic for any thread count.
pub fn voxel_summary(points: &[Point3<f64>], voxel_size: f64) -> VoxelSummary {
    let mut keyed: Vec<(VoxelKey, u32)> = points
        .par_iter()
        .enumerate()
        .filter(|(_, p)| p.x.is_finite() && p.y.is_finite() && p.z.is_finite())
        .map(|(i, p)| (voxel_of(p, voxel_size), i as u32))
        .collect();
    keyed.par_sort_unstable();
    let mut runs = Vec::new();
    let mut start = 0usize;
    while start < keyed.len() {
        let mut end = start + 1;
        while end < keyed.len() && keyed[end].0 == keyed[start].0 {
            end += 1;
        }
        runs.push((start, end));
        start = end;
    }
    let points_per_voxel = runs.iter().map(|&(s, e)| (e - s) as u32).collect();
    let planarity = runs
        .par_iter()
        .filter(|&&(s, e)| e - s >= MIN_PLANE_POINTS)
        .map(|&(s, e)| {
            let (kx, ky, kz) = keyed[s].0;
            let corner = Vector3::new(kx as f64, ky as f64, kz as f64) * voxel_size;
            let local: Vec<Vector3<f64>> = keyed[s..e]
                .iter()
                .map(|&(_, i)| points[i as usize].coords - corner)
                .collect();
            planarity(&local)
        })
        .collect();
    VoxelSummary {
        points_per_voxel,
        planarity,
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use mb_core::synth::SplitMix64;

    #[test]
    fn planarity_of_known_shapes() {
        // A square of points in a plane: λ0 = 0, planarity 1.
        let plane: Vec<Vector3<f64>> = (0..25)
            .map(|i| Vector3::new((i % 5) as f64 * 0.01, (i / 5) as f64 * 0.01, 0.003))
            .collect();
        assert!((planarity(&plane) - 1.0).abs() < 1e-12);
        // The corners of a cube: isotropic, λ0 = λ1, planarity 0.
        let cube: Vec<Vector3<f64>> = (0..8)
            .map(|i| Vector3::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64))
            .collect();
        assert!(planarity(&cube).abs() < 1e-12);
        // Points on a line and one repeated point: no plane.
        let line: Vec<Vector3<f64>> = (0..6).map(|i| Vector3::new(i as f64, 0.0, 0.0)).collect();
        assert_eq!(planarity(&line), 0.0);
        assert_eq!(planarity(&[Vector3::new(0.1, 0.1, 0.1); 5]), 0.0);
        // A box of 1 × 1 × 0.2 corners: variances 1/4, 1/4, 1/100 → 1 − 0.04 = 0.96.
        let slab: Vec<Vector3<f64>> = cube
            .iter()
            .map(|v| Vector3::new(v.x, v.y, v.z * 0.2))
            .collect();
        assert!((planarity(&slab) - 0.96).abs() < 1e-12);
    }

    #[test]
    fn counts_per_voxel_and_order() {
        let s = 0.5;
        let pts = vec![
            Point3::new(0.1, 0.1, 0.1),
            Point3::new(0.2, 0.1, 0.1),
            Point3::new(-0.1, 0.1, 0.1),
            Point3::new(0.4, 0.4, 0.4),
            Point3::new(f64::NAN, 0.0, 0.0),
            Point3::new(0.3, 0.2, 0.1),
            Point3::new(0.3, 0.25, 0.1),
        ];
        let v = voxel_summary(&pts, s);
        // Voxel (-1,0,0) holds 1 point, voxel (0,0,0) 5.
        assert_eq!(v.points_per_voxel, vec![1, 5]);
        assert_eq!(v.planarity.len(), 1);
        let mut rng = SplitMix64::new(5);
        let cloud: Vec<Point3<f64>> = (0..20_000)
            .map(|_| {
                Point3::new(
                    rng.range(-3.0, 3.0),
                    rng.range(-3.0, 3.0),
                    rng.range(-0.02, 0.02),
                )
            })
            .collect();
        let run = |n| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .unwrap()
                .install(|| voxel_summary(&cloud, 0.25))
        };
        let one = run(1);
        assert_eq!(one, run(2));
        assert_eq!(one, run(8));
        // A thin noisy slab: nearly every voxel is planar (a few sparse ones are not, by chance).
        let planar = one.planarity.iter().filter(|&&p| p > 0.97).count();
        assert!(
            planar * 100 >= one.planarity.len() * 95,
            "{planar} of {}",
            one.planarity.len()
        );
        assert_eq!(one.points_per_voxel.iter().sum::<u32>(), 20_000);
    }
}
