//! The plane of a window: smallest-eigenvalue normal, planarity class, orientation.

use crate::eigen::sym3_min_eigen;
use crate::mesh::params::{MeshParams, PlanarityClass};
use crate::mesh::polygon::PlaneSource;
use crate::stats::VoxelStats;

/// A window whose second eigenvalue (voxel units²) is at most this holds points on a line:
/// fifty times the variance that rounding coordinates to s/65536 adds.
pub(crate) const COLLINEAR_VARIANCE: f64 = 1e-9;

/// The plane of a voxel: oriented unit normal (voxel units = world directions) and class.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Fit {
    pub(crate) normal: [f64; 3],
    pub(crate) planarity: f32,
    pub(crate) class: PlanarityClass,
    pub(crate) window_points: u32,
    /// The level of the window fitted.
    pub(crate) source: PlaneSource,
}

/// Fit the plane to a window; `None` when guarded (too few points, identical or collinear
/// points). Whether a non-planar voxel keeps its polygon is the caller's decision
/// ([`MeshParams::skip_nonplanar`]).
///
/// The normal is oriented towards the window's sensor-direction sum; where that is zero (no
/// sensor saw these points) or perpendicular to the plane, along `away()` (the direction from
/// the centroid of the points inserted without a sensor to the voxel, when there are such
/// points); where that is ambiguous too, towards +z (then +y, +x).
#[inline]
pub(crate) fn fit(
    w: &VoxelStats,
    params: &MeshParams,
    away: impl FnOnce() -> Option<[f64; 3]>,
) -> Option<Fit> {
    if w.n < params.min_points.max(1) {
        return None;
    }
    let cov = w.covariance()?;
    let e = sym3_min_eigen(&cov)?;
    let [l0, l1, l2] = e.values;
    let l0 = l0.max(0.0);
    // Identical points, or collinear ones (also when only the rounding of coordinates to
    // s/65536, a variance of ~2e-11 in voxel units², moves them off their line): the plane is
    // undefined.
    if l2.is_nan() || l2 <= 1e-24 || l1 <= 1e-10 * l2 || l1 <= COLLINEAR_VARIANCE {
        return None;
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
    let mut n = e.min_vector;
    let d = [w.sensor[0] as f64, w.sensor[1] as f64, w.sensor[2] as f64];
    let decided_by = |a: [f64; 3]| {
        let an = n[0] * a[0] + n[1] * a[1] + n[2] * a[2];
        let al2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
        (al2 > 0.0 && an * an > 1e-12 * al2).then_some(an < 0.0)
    };
    let flip = if let Some(f) = decided_by(d) {
        f
    } else if let Some(f) = away().and_then(decided_by) {
        f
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
        source: PlaneSource::Window,
    })
}

/// The direction from `unseen` (the centroid of the points inserted without a sensor, voxel
/// units) to the point `corner + local` (a voxel's corner and a position inside it): what
/// orients the normal of a voxel no sensor saw.
#[inline]
pub(crate) fn away_from(
    unseen: Option<[f64; 3]>,
    corner: [f64; 3],
    local: Option<[f64; 3]>,
) -> Option<[f64; 3]> {
    let c = unseen?;
    let m = local?;
    Some([0, 1, 2].map(|a| (corner[a] - c[a]) + m[a]))
}
