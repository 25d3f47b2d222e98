//! Closed-form eigen-decomposition of a symmetric 3x3 matrix (f64).
//!
//! Eigenvalues by the trigonometric solution of the characteristic cubic (Smith 1961, "Eigenvalues
//! of a symmetric 3×3 matrix", CACM 4(4)); the eigenvector of the smallest eigenvalue as the
//! largest cross product of two rows of `A − λ₀I` (its null space). Repeated eigenvalues are
//! handled explicitly: when `A − λ₀I` has rank ≤ 1 any unit vector of the eigenspace is
//! returned. Tested against nalgebra's `SymmetricEigen` (tests/eigen.rs).

/// Eigenvalues (ascending) and the unit eigenvector of the smallest one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SymEigen3 {
    /// `λ₀ ≤ λ₁ ≤ λ₂`.
    pub values: [f64; 3],
    /// Unit eigenvector of `λ₀` (sign arbitrary).
    pub min_vector: [f64; 3],
}

#[inline(always)]
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[inline(always)]
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Trigonometric roots of the characteristic cubic (Smith 1961), ascending.
fn trig_values(a: &[f64; 6]) -> [f64; 3] {
    let [xx, xy, xz, yy, yz, zz] = *a;
    let p1 = xy * xy + xz * xz + yz * yz;
    let q = (xx + yy + zz) / 3.0;
    let (dxx, dyy, dzz) = (xx - q, yy - q, zz - q);
    let p2 = dxx * dxx + dyy * dyy + dzz * dzz + 2.0 * p1;
    if p2 <= 0.0 {
        return [q, q, q];
    }
    let p = (p2 / 6.0).sqrt();
    let ip = 1.0 / p;
    let (b00, b11, b22) = (dxx * ip, dyy * ip, dzz * ip);
    let (b01, b02, b12) = (xy * ip, xz * ip, yz * ip);
    let det = b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02)
        + b02 * (b01 * b12 - b11 * b02);
    let r = (det * 0.5).clamp(-1.0, 1.0);
    let phi = r.acos() / 3.0;
    let l2 = q + 2.0 * p * phi.cos();
    let l0 = q + 2.0 * p * (phi + 2.0 * std::f64::consts::FRAC_PI_3).cos();
    let l1 = 3.0 * q - l2 - l0;
    sort3([l0, l1, l2])
}

#[inline(always)]
fn sort3(mut v: [f64; 3]) -> [f64; 3] {
    if v[0] > v[1] {
        v.swap(0, 1);
    }
    if v[1] > v[2] {
        v.swap(1, 2);
    }
    if v[0] > v[1] {
        v.swap(0, 1);
    }
    v
}

/// Eigen-decomposition of the symmetric matrix with upper triangle `[xx, xy, xz, yy, yz, zz]`.
/// Returns `None` only for non-finite input.
///
/// The smallest eigenvalue comes from Newton's method on the characteristic cubic, started at
/// the Gershgorin lower bound (the cubic is concave left of its smallest root, so the iterates
/// rise monotonically onto it); near a triple root, where Newton slows down, the trigonometric
/// solution is used instead.
pub fn sym3_eigen(a: &[f64; 6]) -> Option<SymEigen3> {
    if !a.iter().all(|v| v.is_finite()) {
        return None;
    }
    let [xx, xy, xz, yy, yz, zz] = *a;
    let off = xy * xy + xz * xz + yz * yz;
    if off == 0.0 {
        let values = sort3([xx, yy, zz]);
        let min_vector = if xx <= yy && xx <= zz {
            [1.0, 0.0, 0.0]
        } else if yy <= zz {
            [0.0, 1.0, 0.0]
        } else {
            [0.0, 0.0, 1.0]
        };
        return Some(SymEigen3 { values, min_vector });
    }
    let c2 = xx + yy + zz;
    let c1 = xx * yy + xx * zz + yy * zz - off;
    let c0 = xx * (yy * zz - yz * yz) - xy * (xy * zz - yz * xz) + xz * (xy * yz - yy * xz);
    let scale = xx.abs().max(yy.abs()).max(zz.abs()).max(off.sqrt());
    let g = (xx - xy.abs() - xz.abs())
        .min(yy - xy.abs() - yz.abs())
        .min(zz - xz.abs() - yz.abs());
    // All coefficients non-negative ⟺ no negative root (Descartes): then 0 is a lower bound,
    // and for a covariance of a near-plane Newton from 0 lands on λ₀ in one or two steps.
    let mut x = if c0 >= 0.0 && c1 >= 0.0 && c2 >= 0.0 {
        0.0
    } else {
        g
    };
    let mut converged = false;
    for _ in 0..48 {
        let p = ((x - c2) * x + c1) * x - c0;
        let dp = (3.0 * x - 2.0 * c2) * x + c1;
        if p >= 0.0 || dp <= 0.0 {
            converged = true;
            break;
        }
        let step = p / dp;
        let nx = x - step;
        if nx <= x {
            converged = true;
            break;
        }
        x = nx;
        if -step <= 1e-15 * scale {
            converged = true;
            break;
        }
    }
    // Accept the Newton root only if it is a simple root (a double root does not change sign,
    // so the iteration may have stepped past it) and lies below every diagonal entry.
    let dpx = (3.0 * x - 2.0 * c2) * x + c1;
    let min_diag = xx.min(yy).min(zz);
    let converged = converged && dpx > 1e-8 * scale * scale && x <= min_diag + 1e-15 * scale;
    let values = if converged {
        let l0 = x;
        let s = c2 - l0;
        let p = c1 - l0 * s;
        let sq = (s * s - 4.0 * p).max(0.0).sqrt();
        [l0, 0.5 * (s - sq), 0.5 * (s + sq)]
    } else {
        trig_values(a)
    };
    Some(vectors_for(a, values))
}

/// The eigenvectors for eigenvalues `values` (ascending) of `a`: the most isolated eigenvalue's
/// vector from the null space of `A − λI` (well conditioned: its gap is at least half the
/// spread), the other two from the exact 2x2 problem in the orthogonal plane.
fn vectors_for(a: &[f64; 6], values: [f64; 3]) -> SymEigen3 {
    let [xx, xy, xz, yy, yz, zz] = *a;
    let off = xy * xy + xz * xz + yz * yz;
    let c2 = xx + yy + zz;
    let q = c2 / 3.0;
    let p2 = (xx - q).powi(2) + (yy - q).powi(2) + (zz - q).powi(2) + 2.0 * off;
    // The trigonometric roots lose accuracy (to ~sqrt(eps)) at a repeated root, so only the
    // most isolated one is used: its eigenvector comes from the null space of A − λI (well
    // conditioned because the gap is at least half the spread), and the other two eigenpairs
    // from the exact 2x2 problem in the orthogonal plane. All eigenvalues end up accurate to
    // ~eps·‖A‖, as with an iterative solver.
    if p2 <= 0.0 {
        return SymEigen3 {
            values,
            min_vector: [0.0, 0.0, 1.0],
        };
    }
    let low_isolated = values[1] - values[0] >= values[2] - values[1];
    let li = if low_isolated { values[0] } else { values[2] };
    let r0 = [xx - li, xy, xz];
    let r1 = [xy, yy - li, yz];
    let r2 = [xz, yz, zz - li];
    let c = [cross(r0, r1), cross(r0, r2), cross(r1, r2)];
    let norms = [dot(c[0], c[0]), dot(c[1], c[1]), dot(c[2], c[2])];
    let mut best = 0;
    for i in 1..3 {
        if norms[i] > norms[best] {
            best = i;
        }
    }
    let v = if norms[best] > 0.0 {
        let inv = 1.0 / norms[best].sqrt();
        c[best].map(|x| x * inv)
    } else {
        // Rank ≤ 1 (cannot happen for an isolated root unless A is a multiple of I).
        [0.0, 0.0, 1.0]
    };
    let av = |w: [f64; 3]| {
        [
            xx * w[0] + xy * w[1] + xz * w[2],
            xy * w[0] + yy * w[1] + yz * w[2],
            xz * w[0] + yz * w[1] + zz * w[2],
        ]
    };
    let l_iso = dot(v, av(v));
    // Orthonormal basis (e1, e2) of the plane orthogonal to v.
    let axis = if v[0].abs() <= v[1].abs() && v[0].abs() <= v[2].abs() {
        [1.0, 0.0, 0.0]
    } else if v[1].abs() <= v[2].abs() {
        [0.0, 1.0, 0.0]
    } else {
        [0.0, 0.0, 1.0]
    };
    let e1 = {
        let w = cross(v, axis);
        let inv = 1.0 / dot(w, w).sqrt();
        w.map(|x| x * inv)
    };
    let e2 = cross(v, e1);
    let (ae1, ae2) = (av(e1), av(e2));
    let (b11, b12, b22) = (dot(e1, ae1), dot(e1, ae2), dot(e2, ae2));
    // Exact symmetric 2x2: eigenvalues m ± h, rotation angle θ.
    let m = 0.5 * (b11 + b22);
    let d = 0.5 * (b11 - b22);
    let h = (d * d + b12 * b12).sqrt();
    let (lo, hi) = (m - h, m + h);
    // Eigenvector of the smaller 2x2 eigenvalue: (cos θ, sin θ) with tan 2θ = 2 b12 / (b11 − b22),
    // rotated by 90° (the smaller one is orthogonal to the larger).
    let w_small = if h > 0.0 {
        // Larger eigenvector direction (d + h, b12) or (b12, h − d), whichever is better scaled.
        let (x, y) = if d >= 0.0 { (d + h, b12) } else { (b12, h - d) };
        let l = (x * x + y * y).sqrt();
        let (cx, cy) = (x / l, y / l);
        // smaller = perpendicular
        [-cy, cx]
    } else {
        [1.0, 0.0]
    };
    let (values, min_vector) = if low_isolated {
        ([l_iso, lo, hi], v)
    } else {
        let u = [
            w_small[0] * e1[0] + w_small[1] * e2[0],
            w_small[0] * e1[1] + w_small[1] * e2[1],
            w_small[0] * e1[2] + w_small[1] * e2[2],
        ];
        ([lo, hi, l_iso], u)
    };
    let values = sort3(values);
    SymEigen3 { values, min_vector }
}

/// Fast variant for plane fitting: the smallest eigenvalue and its unit eigenvector to full
/// accuracy, the other two eigenvalues from the deflated quadratic (accurate to ~1e-8·‖A‖ when
/// they nearly coincide — enough for planarity scores). When the smallest eigenvalue is not the
/// isolated one (line-like or isotropic input), falls back to [`sym3_eigen`].
pub fn sym3_min_eigen(a: &[f64; 6]) -> Option<SymEigen3> {
    if !a.iter().all(|v| v.is_finite()) {
        return None;
    }
    let [xx, xy, xz, yy, yz, zz] = *a;
    let off = xy * xy + xz * xz + yz * yz;
    let c2 = xx + yy + zz;
    let c1 = xx * yy + xx * zz + yy * zz - off;
    let c0 = xx * (yy * zz - yz * yz) - xy * (xy * zz - yz * xz) + xz * (xy * yz - yy * xz);
    if off == 0.0 || !(c0 >= 0.0 && c1 >= 0.0 && c2 >= 0.0) {
        return sym3_eigen(a);
    }
    let scale = xx.abs().max(yy.abs()).max(zz.abs()).max(off.sqrt());
    // A is positive semi-definite (all coefficients non-negative), so 0 bounds λ₀ from below.
    // Newton runs on the characteristic cubic of B = A − qI (q the mean eigenvalue), whose
    // coefficients scale with the spread of the eigenvalues rather than their size: with
    // clustered eigenvalues the cubic of A itself cancels to ~eps·‖A‖³ and would place λ₀
    // only to ~1e-10·‖A‖.
    let q = c2 / 3.0;
    let (xx, yy, zz) = (xx - q, yy - q, zz - q);
    let c2 = xx + yy + zz;
    let c1 = xx * yy + xx * zz + yy * zz - off;
    let c0 = xx * (yy * zz - yz * yz) - xy * (xy * zz - yz * xz) + xz * (xy * yz - yy * xz);
    let mut x = -q;
    let mut ok = false;
    for _ in 0..24 {
        let p = ((x - c2) * x + c1) * x - c0;
        let dp = (3.0 * x - 2.0 * c2) * x + c1;
        if p >= 0.0 || dp <= 0.0 {
            ok = true;
            break;
        }
        let step = p / dp;
        x -= step;
        // Quadratic convergence: once the step is this small the root is exact to rounding.
        if -step <= 1e-9 * scale {
            ok = true;
            break;
        }
    }
    let dpx = (3.0 * x - 2.0 * c2) * x + c1;
    if !(ok && dpx > 1e-8 * scale * scale && x <= xx.min(yy).min(zz) + 1e-15 * scale) {
        return sym3_eigen(a);
    }
    // Back from B's eigenvalues to A's at the end; the eigenvector is the same.
    let s = c2 - x;
    let p = c1 - x * s;
    let sq = (s * s - 4.0 * p).max(0.0).sqrt();
    let (l1, l2) = (0.5 * (s - sq), 0.5 * (s + sq));
    if l1 - x < l2 - l1 {
        // λ₂ is the isolated one (a strip of a plane, or a line): its vector first, then the
        // 2x2 problem, whose norm is ~λ₁, keeps λ₀'s vector accurate to ~eps·λ₁/(λ₁−λ₀).
        return Some(vectors_for(a, [(x + q).max(0.0), l1 + q, l2 + q]));
    }
    let r0 = [xx - x, xy, xz];
    let r1 = [xy, yy - x, yz];
    let r2 = [xz, yz, zz - x];
    let c = [cross(r0, r1), cross(r0, r2), cross(r1, r2)];
    let norms = [dot(c[0], c[0]), dot(c[1], c[1]), dot(c[2], c[2])];
    let best = if norms[0] >= norms[1] && norms[0] >= norms[2] {
        0
    } else if norms[1] >= norms[2] {
        1
    } else {
        2
    };
    if norms[best].partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return sym3_eigen(a);
    }
    let inv = 1.0 / norms[best].sqrt();
    Some(SymEigen3 {
        values: [(x + q).max(0.0), l1 + q, l2 + q],
        min_vector: c[best].map(|v| v * inv),
    })
}
