//! The plane of a window: smallest-eigenvalue normal, planarity class, orientation.

use crate::eigen::sym3_min_eigen;
use crate::mesh::params::{MeshParams, PlanarityClass};
use crate::stats::VoxelStats;

/// The plane of a voxel: oriented unit normal (voxel units = world directions) and class.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Fit {
    pub(crate) normal: [f64; 3],
    pub(crate) planarity: f32,
    pub(crate) class: PlanarityClass,
    pub(crate) window_points: u32,
}

/// Fit the plane to a window; `None` when guarded (too few points, degenerate, skipped).
#[inline]
pub(crate) fn fit(w: &VoxelStats, params: &MeshParams) -> Option<Fit> {
    if w.n < params.min_points.max(1) {
        return None;
    }
    let cov = w.covariance()?;
    let e = sym3_min_eigen(&cov)?;
    let [l0, l1, l2] = e.values;
    let l0 = l0.max(0.0);
    if l2.is_nan() || l2 <= 1e-24 || l1 <= 1e-10 * l2 {
        return None; // identical points, or collinear: the plane is undefined
    }
    let inv_l2 = 1.0 / l2;
    let planarity = ((l1 - l0) * inv_l2).clamp(0.0, 1.0);
    let linearity = (l2 - l1) * inv_l2;
    let scattering = l0 * inv_l2;
    let class = if planarity >= params.planarity_min {
        PlanarityClass::Planar
    } else if linearity >= scattering {
        PlanarityClass::Linear
    } else {
        PlanarityClass::Scattered
    };
    if params.skip_nonplanar && class != PlanarityClass::Planar {
        return None;
    }
    let mut n = e.min_vector;
    let d = [w.sensor[0] as f64, w.sensor[1] as f64, w.sensor[2] as f64];
    let dn = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
    let dl2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    let flip = if dl2 > 0.0 && dn * dn > 1e-12 * dl2 {
        dn < 0.0
    } else if n[2].abs() > 1e-9 {
        n[2] < 0.0
    } else if n[1].abs() > 1e-9 {
        n[1] < 0.0
    } else {
        n[0] < 0.0
    };
    if flip {
        n = n.map(|v| -v);
    }
    Some(Fit {
        normal: n,
        planarity: planarity as f32,
        class,
        window_points: w.n,
    })
}
