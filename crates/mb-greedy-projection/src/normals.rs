//! Normal estimation: PCA over the k nearest neighbours, oriented towards the sensor.
//!
//! Like PCL's `NormalEstimation` with `setKSearch(k)`: the neighbourhood is the k nearest points
//! (the point itself included), the normal is the eigenvector of the smallest eigenvalue of their
//! covariance, and it is flipped so that it points towards the viewpoint
//! (`(viewpoint - p) · n >= 0`). Points whose neighbourhood has no spread (fewer than three
//! points, or all coincident) get no normal (`None`) and are left out of the triangulation, as
//! PCL's NaN normals are.

use nalgebra::{Matrix3, Point3, Vector3};
use rayon::prelude::*;

use crate::knn::{Neighbor, NeighborIndex, NeighborTable};

/// Unit normals (or `None`) for every point, computed in parallel.
///
/// `viewpoint_of(i)` gives the point towards which normal `i` is oriented.
pub fn estimate_normals(
    index: &NeighborIndex,
    points_in_world: &[Point3<f64>],
    k: usize,
    viewpoint_of: &(dyn Fn(usize) -> Point3<f64> + Sync),
) -> Vec<Option<Vector3<f64>>> {
    let k = k.max(3);
    (0..points_in_world.len())
        .into_par_iter()
        .map_init(
            || (Vec::new(), f64::INFINITY),
            |(nn, hint): &mut (Vec<Neighbor>, f64), i| {
                index.knn_of_point_hinted(i as u32, k, nn, hint);
                let p = points_in_world[i];
                let n = pca_normal(nn.iter().map(|n| points_in_world[n.index as usize] - p))?;
                let towards = viewpoint_of(i) - p;
                Some(if towards.dot(&n) < 0.0 { -n } else { n })
            },
        )
        .collect()
}

/// As [`estimate_normals`], reading the neighbourhoods from a precomputed table (the first `k`
/// entries of each row; identical result, no tree queries). Falls back to tree queries when the
/// table's rows are shorter than `k`.
pub fn estimate_normals_from_table(
    index: &NeighborIndex,
    table: &NeighborTable,
    points_in_world: &[Point3<f64>],
    k: usize,
    viewpoint_of: &(dyn Fn(usize) -> Point3<f64> + Sync),
) -> Vec<Option<Vector3<f64>>> {
    let k = k.max(3);
    if table.k() < k.min(index.len()) {
        return estimate_normals(index, points_in_world, k, viewpoint_of);
    }
    (0..points_in_world.len())
        .into_par_iter()
        .map_init(Vec::new, |nn: &mut Vec<Neighbor>, i| {
            table.neighbors(index, i as u32, k, nn);
            let p = points_in_world[i];
            let n = pca_normal(nn.iter().map(|n| points_in_world[n.index as usize] - p))?;
            let towards = viewpoint_of(i) - p;
            Some(if towards.dot(&n) < 0.0 { -n } else { n })
        })
        .collect()
}

/// Normal of a neighbourhood given as offsets from the query point (offsets keep the covariance
/// exact far from the origin). `None` without spread.
pub fn pca_normal(offsets: impl Iterator<Item = Vector3<f64>>) -> Option<Vector3<f64>> {
    let mut n = 0usize;
    let mut sum = Vector3::zeros();
    let mut sq = Matrix3::zeros();
    for d in offsets {
        n += 1;
        sum += d;
        sq += d * d.transpose();
    }
    if n < 3 {
        return None;
    }
    let mean = sum / n as f64;
    let cov = sq / n as f64 - mean * mean.transpose();
    smallest_eigenvector(&cov)
}

/// Unit eigenvector of the smallest eigenvalue of a symmetric 3x3 matrix (closed form:
/// trigonometric eigenvalues, then the best-conditioned cross product of two rows of
/// `A - λI`). `None` when the matrix is (numerically) zero or not finite.
pub fn smallest_eigenvector(a: &Matrix3<f64>) -> Option<Vector3<f64>> {
    let scale = a.abs().max();
    if !(scale.is_finite() && scale > 0.0) {
        return None;
    }
    let m = a / scale;
    // Eigenvalues of a symmetric 3x3 (Smith 1961).
    let q = m.trace() / 3.0;
    let p1 = m[(0, 1)].powi(2) + m[(0, 2)].powi(2) + m[(1, 2)].powi(2);
    let p2 = (m[(0, 0)] - q).powi(2) + (m[(1, 1)] - q).powi(2) + (m[(2, 2)] - q).powi(2) + 2.0 * p1;
    let p = (p2 / 6.0).sqrt();
    if p < 1e-15 {
        // A multiple of the identity: every direction is an eigenvector; no preferred normal.
        return None;
    }
    let b = (m - Matrix3::identity() * q) / p;
    let r = (b.determinant() / 2.0).clamp(-1.0, 1.0);
    let phi = r.acos() / 3.0;
    // Smallest eigenvalue.
    let lambda = q + 2.0 * p * (phi + 2.0 * std::f64::consts::PI / 3.0).cos();
    let s = m - Matrix3::identity() * lambda;
    let r0 = s.row(0).transpose();
    let r1 = s.row(1).transpose();
    let r2 = s.row(2).transpose();
    let c = [r0.cross(&r1), r0.cross(&r2), r1.cross(&r2)];
    let best = c
        .iter()
        .copied()
        .max_by(|x, y| x.norm_squared().total_cmp(&y.norm_squared()))?;
    let len = best.norm();
    if len > 1e-30 && len.is_finite() {
        return Some(best / len);
    }
    // Repeated smallest eigenvalue (a line-like neighbourhood): any vector orthogonal to the
    // dominant eigenvector works; take one orthogonal to the largest row of `s`.
    let row = [r0, r1, r2]
        .into_iter()
        .max_by(|x, y| x.norm_squared().total_cmp(&y.norm_squared()))?;
    let ortho = unit_orthogonal(&row)?;
    Some(ortho)
}

/// A unit vector orthogonal to `v`, chosen like Eigen's `unitOrthogonal()` (so the tangent
/// frames, hence the angle origin of the projected neighbourhoods, match PCL's).
pub fn unit_orthogonal(v: &Vector3<f64>) -> Option<Vector3<f64>> {
    // Eigen's isMuchSmallerThan with float precision (PCL works in f32).
    const PREC: f64 = 1e-5;
    let much_smaller = |a: f64, b: f64| a.abs() <= b.abs() * PREC;
    if !much_smaller(v.x, v.z) || !much_smaller(v.y, v.z) {
        let inv = 1.0 / (v.x * v.x + v.y * v.y).sqrt();
        let o = Vector3::new(-v.y * inv, v.x * inv, 0.0);
        o.iter().all(|c| c.is_finite()).then_some(o)
    } else {
        let inv = 1.0 / (v.y * v.y + v.z * v.z).sqrt();
        let o = Vector3::new(0.0, -v.z * inv, v.y * inv);
        o.iter().all(|c| c.is_finite()).then_some(o)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn nalgebra_smallest(a: &Matrix3<f64>) -> (f64, Vector3<f64>) {
        let e = a.symmetric_eigen();
        let i = e.eigenvalues.imin();
        (e.eigenvalues[i], e.eigenvectors.column(i).into_owned())
    }

    proptest! {
        #[test]
        fn smallest_eigenvector_matches_nalgebra(
            v in proptest::collection::vec(-1.0f64..1.0, 9),
            scale in 1e-6f64..1e3,
        ) {
            // Covariance-like (positive semi-definite) matrix with distinct eigenvalues.
            let m = Matrix3::from_column_slice(&v);
            let a = (m * m.transpose()) * scale;
            let (lam, ev) = nalgebra_smallest(&a);
            let e = a.symmetric_eigen();
            let mut ls: Vec<f64> = e.eigenvalues.iter().copied().collect();
            ls.sort_by(f64::total_cmp);
            prop_assume!((ls[1] - ls[0]) > 1e-3 * ls[2]);
            let ours = smallest_eigenvector(&a).unwrap();
            prop_assert!((ours.norm() - 1.0).abs() < 1e-9);
            prop_assert!(ours.dot(&ev).abs() > 1.0 - 1e-6, "{ours:?} vs {ev:?}");
            prop_assert!(((a * ours).norm() - lam.abs()).abs() < 1e-6 * ls[2]);
        }
    }

    #[test]
    fn plane_normal_and_orientation() {
        let offsets = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0), (0.5, 0.2)]
            .map(|(x, y)| Vector3::new(x, y, 0.0));
        let n = pca_normal(offsets.into_iter()).unwrap();
        assert!(n.z.abs() > 1.0 - 1e-12);
        assert!(pca_normal([Vector3::zeros(); 5].into_iter()).is_none());
        assert!(pca_normal([Vector3::x(), Vector3::y()].into_iter()).is_none());
        // A line: some unit normal perpendicular to it.
        let line = (0..5).map(|i| Vector3::new(i as f64, 0.0, 0.0));
        let n = pca_normal(line).unwrap();
        assert!(n.x.abs() < 1e-12 && (n.norm() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn unit_orthogonal_follows_eigen() {
        let o = unit_orthogonal(&Vector3::new(0.0, 0.0, 1.0)).unwrap();
        assert_eq!(o, Vector3::new(0.0, -1.0, 0.0));
        let o = unit_orthogonal(&Vector3::new(0.6, 0.0, 0.8)).unwrap();
        assert!((o - Vector3::new(0.0, 1.0, 0.0)).norm() < 1e-12);
    }
}
