//! The plane–cube cut: a plane through a voxel as a convex polygon of 3 to 6 vertices.

use crate::mesh::cut_table::{CORNERS, CUT_TABLE, EDGES};
use crate::mesh::polygon::{MAX_CUT_VERTICES, MAX_POLYGON_VERTICES};

/// The offset `d = n·c` of the plane through `c` of normal `n` (voxel units).
#[inline(always)]
pub(crate) fn plane_offset(n: [f64; 3], c: [f64; 3]) -> f64 {
    n[0] * c[0] + n[1] * c[1] + n[2] * c[2]
}

/// [`cut_unit_cube`] for the plane `n·u = d`.
#[inline]
pub(crate) fn cut_unit_cube_plane(
    n: [f64; 3],
    d: f64,
) -> ([[f64; 3]; MAX_POLYGON_VERTICES], usize) {
    // f_i = n·corner_i − d, summed in the order (x·n₀ + y·n₁) + z·n₂ − d with the products
    // exact (0 or n): the same values as the dot product, without the multiplications.
    let xy = [0.0, n[0], n[1], n[0] + n[1]];
    let mut f = [0.0f64; 8];
    for (i, fi) in f.iter_mut().enumerate() {
        let z = if i & 4 == 0 { 0.0 } else { n[2] };
        *fi = (xy[i & 3] + z) - d;
    }
    // Fast path: no corner within 1e-9 of the plane, so no two cut points can coincide and the
    // corner signs alone fix the cut edges and their order (table).
    let mut mask = 0usize;
    let mut clear = true;
    for (i, fi) in f.iter().enumerate() {
        mask |= usize::from(*fi > 0.0) << i;
        clear &= fi.abs() >= 1e-9;
    }
    let case = &CUT_TABLE[mask];
    if clear && case.len >= 3 {
        let mut out = [[0.0; 3]; MAX_POLYGON_VERTICES];
        for (o, &e) in out.iter_mut().zip(&case.edges[..case.len as usize]) {
            let (a, b, axis) = EDGES[e as usize];
            let t = (f[a] / (f[a] - f[b])).clamp(0.0, 1.0);
            let mut p = CORNERS[a];
            p[axis] = t;
            *o = p;
        }
        return (out, case.len as usize);
    }
    cut_unit_cube_general(&f, n)
}

/// An orthonormal basis `(e1, e2)` of the plane of unit normal `n`, with `e1 × e2 = n`.
pub(crate) fn plane_basis(n: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let helper = if n[0].abs() < 0.6 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let e1 = {
        let v = [
            n[1] * helper[2] - n[2] * helper[1],
            n[2] * helper[0] - n[0] * helper[2],
            n[0] * helper[1] - n[1] * helper[0],
        ];
        let l = 1.0 / (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        v.map(|x| x * l)
    };
    let e2 = [
        n[1] * e1[2] - n[2] * e1[1],
        n[2] * e1[0] - n[0] * e1[2],
        n[0] * e1[1] - n[1] * e1[0],
    ];
    (e1, e2)
}

/// The general cut (planes through or near a corner): all cut points, ordered by angle
/// around `n`, near-duplicates removed.
pub(crate) fn cut_unit_cube_general(
    f: &[f64; 8],
    n: [f64; 3],
) -> ([[f64; 3]; MAX_POLYGON_VERTICES], usize) {
    let mut pts = [[0.0f64; 3]; 12];
    let mut m = 0;
    for pass in 0..2 {
        m = 0;
        for &(a, b, axis) in &EDGES {
            let (pa, pb) = if pass == 0 {
                (f[a] > 0.0, f[b] > 0.0)
            } else {
                (f[a] >= 0.0, f[b] >= 0.0)
            };
            if pa != pb {
                let t = (f[a] / (f[a] - f[b])).clamp(0.0, 1.0);
                let mut p = [(a & 1) as f64, ((a >> 1) & 1) as f64, ((a >> 2) & 1) as f64];
                p[axis] = t;
                pts[m] = p;
                m += 1;
            }
        }
        if m >= 3 {
            break;
        }
    }
    let mut out = [[0.0; 3]; MAX_POLYGON_VERTICES];
    if m < 3 {
        return (out, 0);
    }
    // Order by pseudo-angle around n in the basis (e1, e2), e1 × e2 = n.
    let (e1, e2) = plane_basis(n);
    let mut mean = [0.0; 3];
    for p in &pts[..m] {
        for a in 0..3 {
            mean[a] += p[a];
        }
    }
    let im = 1.0 / m as f64;
    let mean = mean.map(|v| v * im);
    let mut ang = [0.0f64; 12];
    for i in 0..m {
        let r = [
            pts[i][0] - mean[0],
            pts[i][1] - mean[1],
            pts[i][2] - mean[2],
        ];
        let x = r[0] * e1[0] + r[1] * e1[1] + r[2] * e1[2];
        let y = r[0] * e2[0] + r[1] * e2[1] + r[2] * e2[2];
        let l = x.abs() + y.abs();
        ang[i] = if l > 0.0 {
            let p = x / l;
            if y < 0.0 {
                3.0 + p
            } else {
                1.0 - p
            }
        } else {
            0.0
        };
    }
    // Insertion sort (≤ 12 items).
    for i in 1..m {
        let (a, p) = (ang[i], pts[i]);
        let mut j = i;
        while j > 0 && ang[j - 1] > a {
            ang[j] = ang[j - 1];
            pts[j] = pts[j - 1];
            j -= 1;
        }
        ang[j] = a;
        pts[j] = p;
    }
    let mut k = 0;
    for i in 0..m {
        if k > 0 && close(out_get(&pts, k - 1), pts[i]) {
            continue;
        }
        if k == MAX_CUT_VERTICES {
            break;
        }
        pts[k] = pts[i];
        k += 1;
    }
    while k > 1 && close(pts[k - 1], pts[0]) {
        k -= 1;
    }
    if k < 3 {
        return (out, 0);
    }
    out[..k].copy_from_slice(&pts[..k]);
    (out, k)
}

#[inline(always)]
pub(crate) fn out_get(p: &[[f64; 3]; 12], i: usize) -> [f64; 3] {
    p[i]
}

#[inline(always)]
pub(crate) fn close(a: [f64; 3], b: [f64; 3]) -> bool {
    (a[0] - b[0]).abs() <= 1e-12 && (a[1] - b[1]).abs() <= 1e-12 && (a[2] - b[2]).abs() <= 1e-12
}
