//! The extent of a voxel's points in its plane: the rectangle a polygon is clipped to.
//!
//! A plane cut of the whole cube spans the voxel's full cross-section even where the points
//! occupy only a corner, an edge or a thin strip of it. Points spread uniformly over a
//! rectangle of half-extents `h₁, h₂` have standard deviations `hᵢ/√3` along its axes, so the
//! rectangle centred on the points' centroid, along the principal axes of their in-plane
//! covariance, with half-extents `k·σᵢ` (`k = √3` by default) reproduces the full
//! cross-section of an evenly covered voxel and shrinks to the patch the points occupy
//! otherwise. A floor `f/√n` (voxel units, `n` points) keeps sparse voxels visible: a lone
//! return gets a square of half-side `f`, and the floor falls as the points get denser (their
//! spacing falls as `1/√n` over a voxel's cross-section).
//!
//! The rectangle is a pure function of the voxel's statistics and its plane, which are exact
//! under any order of insertions, removals and merges; so is the clipped polygon.

use crate::mesh::cut::plane_basis;
use crate::mesh::polygon::MAX_POLYGON_VERTICES;
use crate::stats::VoxelStats;

/// A rectangle in a voxel's plane (voxel units, relative to the voxel's corner).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Rect {
    /// The centre: the points' centroid (on the plane).
    pub(crate) centre: [f64; 3],
    /// The unit major axis (in the plane); the minor axis is `normal × major`.
    pub(crate) major: [f64; 3],
    /// Half-extents along the major and the minor axis.
    pub(crate) half: [f64; 2],
}

/// The rectangle of the points of `own` in the plane of unit normal `normal` through
/// `centre`: half-extents `max(k·σᵢ, floor/√n)` along the principal axes of their in-plane
/// covariance. `None` for an empty voxel.
pub(crate) fn points_rect(
    own: &VoxelStats,
    normal: [f64; 3],
    centre: [f64; 3],
    k: f64,
    floor: f64,
) -> Option<Rect> {
    let cov = own.covariance()?;
    let (e1, e2) = plane_basis(normal);
    let q = |a: [f64; 3], b: [f64; 3]| {
        let [xx, xy, xz, yy, yz, zz] = cov;
        a[0] * (xx * b[0] + xy * b[1] + xz * b[2])
            + a[1] * (xy * b[0] + yy * b[1] + yz * b[2])
            + a[2] * (xz * b[0] + yz * b[1] + zz * b[2])
    };
    // The in-plane covariance [[a, b], [b, c]] in the basis (e1, e2), its eigenvalues
    // λ± = (a+c)/2 ± √(((a−c)/2)² + b²) and the major eigenvector, taken from the row of
    // (M − λ₊I) with the larger diagonal gap so it never divides by a vanishing number.
    let (a, b, c) = (q(e1, e1), q(e1, e2), q(e2, e2));
    let mid = 0.5 * (a + c);
    let r = (0.25 * (a - c) * (a - c) + b * b).sqrt();
    let (lmax, lmin) = ((mid + r).max(0.0), (mid - r).max(0.0));
    let (x, y) = if r <= 1e-300 {
        (1.0, 0.0) // isotropic: any axis
    } else if a >= c {
        (lmax - c, b)
    } else {
        (b, lmax - a)
    };
    let l = (x * x + y * y).sqrt();
    let (x, y) = (x / l, y / l);
    let major = [0, 1, 2].map(|i| x * e1[i] + y * e2[i]);
    let lo = floor / f64::from(own.n.max(1)).sqrt();
    Some(Rect {
        centre,
        major,
        half: [(k * lmax.sqrt()).max(lo), (k * lmin.sqrt()).max(lo)],
    })
}

/// A vertex being clipped: its position and its coordinates along the rectangle's axes
/// relative to the centre.
#[derive(Clone, Copy, Default)]
struct Clipped {
    p: [f64; 3],
    along_major: f64,
    along_minor: f64,
}

/// Clip the convex polygon `v[..len]` (in the plane of unit normal `normal`, counter-clockwise
/// around it) to the rectangle `rect`; returns the new length (convex, counter-clockwise, at
/// most `len + 4` ≤ [`MAX_POLYGON_VERTICES`] vertices). Sutherland–Hodgman against the four
/// sides in turn; a vertex exactly on a side is kept and never duplicated. Each vertex's
/// coordinates along the two axes are found once, when it is made; a side's signed distance
/// is then one of them, negated or not, less the half-extent.
pub(crate) fn clip_to_rect(
    v: &mut [[f64; 3]; MAX_POLYGON_VERTICES],
    len: usize,
    normal: [f64; 3],
    rect: &Rect,
) -> usize {
    let minor = cross(normal, rect.major);
    let c = rect.centre;
    let at = |p: [f64; 3]| {
        let along =
            |d: [f64; 3]| (p[0] - c[0]) * d[0] + (p[1] - c[1]) * d[1] + (p[2] - c[2]) * d[2];
        Clipped {
            p,
            along_major: along(rect.major),
            along_minor: along(minor),
        }
    };
    let mut first = [Clipped::default(); MAX_POLYGON_VERTICES];
    let mut second = [Clipped::default(); MAX_POLYGON_VERTICES];
    let (mut from, mut to) = (&mut first, &mut second);
    for (dst, src) in from.iter_mut().zip(&v[..len]) {
        *dst = at(*src);
    }
    let mut len = len;
    for side in 0..4 {
        if len < 3 {
            return 0;
        }
        // Signed distance past the side (inside where ≤ 0). Negation is exact, so the far
        // sides' distances equal the dot products with the negated axes bit for bit.
        let past = |q: &Clipped| match side {
            0 => q.along_major - rect.half[0],
            1 => -q.along_major - rect.half[0],
            2 => q.along_minor - rect.half[1],
            _ => -q.along_minor - rect.half[1],
        };
        let mut m = 0;
        let mut push = |q: Clipped, m: &mut usize| {
            if let Some(slot) = to.get_mut(*m) {
                *slot = q;
                *m += 1;
            }
        };
        for i in 0..len {
            let (a, b) = (from[i], from[(i + 1) % len]);
            let (fa, fb) = (past(&a), past(&b));
            // The crossing of edge a→b with the side, only when strictly crossing (so a
            // vertex on the side is not doubled).
            let cross_at = || {
                let t = fa / (fa - fb);
                at([0, 1, 2].map(|j| a.p[j] + t * (b.p[j] - a.p[j])))
            };
            match (fa <= 0.0, fb <= 0.0) {
                (true, true) => push(b, &mut m),
                (true, false) => {
                    if fa < 0.0 {
                        push(cross_at(), &mut m);
                    }
                }
                (false, true) => {
                    if fb < 0.0 {
                        push(cross_at(), &mut m);
                    }
                    push(b, &mut m);
                }
                (false, false) => {}
            }
        }
        std::mem::swap(&mut from, &mut to);
        len = m;
    }
    for (dst, src) in v.iter_mut().zip(&from[..len]) {
        *dst = src.p;
    }
    len
}

/// `a × b`.
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
