//! Tests of the plane–cube cut against a clipping oracle.
#![allow(clippy::unwrap_used)]

use mb_core::synth::SplitMix64;

use crate::mesh::cut::{
    close, cut_unit_cube_general, cut_unit_cube_plane, plane_basis, plane_offset,
};
use crate::mesh::cut_table::CUT_TABLE;
use crate::mesh::polygon::{MAX_CUT_VERTICES, MAX_POLYGON_VERTICES};

/// Cut the unit cube `[0,1]³` with the plane through `c` (voxel units) of unit normal `n`:
/// intersections with the cube's 12 edges, ordered by angle around `n`. Returns the vertices
/// counter-clockwise around `n` and their count (0 when fewer than 3). A plane lying in a cube
/// face yields that face.
pub(crate) fn cut_unit_cube(c: [f64; 3], n: [f64; 3]) -> ([[f64; 3]; MAX_POLYGON_VERTICES], usize) {
    cut_unit_cube_plane(n, plane_offset(n, c))
}

/// Reference cut (test oracle): Sutherland–Hodgman clipping of a large square of the plane
/// against the cube's six faces.
fn cut_unit_cube_clip(c: [f64; 3], n: [f64; 3]) -> ([[f64; 3]; MAX_POLYGON_VERTICES], usize) {
    let (e1, e2) = plane_basis(n);
    const R: f64 = 2.0;
    let corner = |a: f64, b: f64| {
        [
            c[0] + a * e1[0] + b * e2[0],
            c[1] + a * e1[1] + b * e2[1],
            c[2] + a * e1[2] + b * e2[2],
        ]
    };
    let mut buf_a = [[0.0f64; 3]; 16];
    let mut buf_b = [[0.0f64; 3]; 16];
    buf_a[0] = corner(-R, -R);
    buf_a[1] = corner(R, -R);
    buf_a[2] = corner(R, R);
    buf_a[3] = corner(-R, R);
    let mut len = 4;
    for axis in 0..3 {
        for (bound, keep_greater) in [(0.0, true), (1.0, false)] {
            let mut out = 0;
            for i in 0..len {
                let p = buf_a[i];
                let q = buf_a[(i + 1) % len];
                let dp = if keep_greater {
                    p[axis] - bound
                } else {
                    bound - p[axis]
                };
                let dq = if keep_greater {
                    q[axis] - bound
                } else {
                    bound - q[axis]
                };
                if dp >= 0.0 {
                    buf_b[out] = p;
                    out += 1;
                }
                if (dp >= 0.0) != (dq >= 0.0) {
                    let t = dp / (dp - dq);
                    let mut x = [
                        p[0] + t * (q[0] - p[0]),
                        p[1] + t * (q[1] - p[1]),
                        p[2] + t * (q[2] - p[2]),
                    ];
                    x[axis] = bound;
                    buf_b[out] = x;
                    out += 1;
                }
            }
            std::mem::swap(&mut buf_a, &mut buf_b);
            len = out;
            if len == 0 {
                return ([[0.0; 3]; MAX_POLYGON_VERTICES], 0);
            }
        }
    }
    // Drop (near-)duplicate consecutive vertices (plane through a cube corner or edge).
    let mut uniq = [[0.0f64; 3]; 16];
    let mut m = 0;
    for &p in &buf_a[..len] {
        if m > 0 && close(uniq[m - 1], p) {
            continue;
        }
        uniq[m] = p;
        m += 1;
    }
    while m > 1 && close(uniq[m - 1], uniq[0]) {
        m -= 1;
    }
    // More than 6 can only come from rounding near a corner: drop the shortest edges.
    while m > MAX_CUT_VERTICES {
        let mut best = 0;
        let mut best_d = f64::INFINITY;
        for i in 0..m {
            let a = uniq[i];
            let b = uniq[(i + 1) % m];
            let d = (a[0] - b[0]).abs() + (a[1] - b[1]).abs() + (a[2] - b[2]).abs();
            if d < best_d {
                best_d = d;
                best = (i + 1) % m;
            }
        }
        for j in best..m - 1 {
            uniq[j] = uniq[j + 1];
        }
        m -= 1;
    }
    let mut out = [[0.0; 3]; MAX_POLYGON_VERTICES];
    if m < 3 {
        return (out, 0);
    }
    out[..m].copy_from_slice(&uniq[..m]);
    (out, m)
}

fn same_cycle(a: &[[f64; 3]], b: &[[f64; 3]]) -> bool {
    if a.len() != b.len() {
        return false;
    }
    if a.is_empty() {
        return true;
    }
    (0..a.len()).any(|r| {
        (0..a.len()).all(|i| {
            let (p, q) = (a[i], b[(i + r) % b.len()]);
            (0..3).all(|j| (p[j] - q[j]).abs() < 1e-9)
        })
    })
}

#[test]
fn edge_cut_matches_clipping_oracle() {
    let mut rng = SplitMix64::new(1);
    let mut cases = Vec::new();
    for _ in 0..20000 {
        let c = [rng.uniform(), rng.uniform(), rng.uniform()];
        let v = rng.unit_vector();
        cases.push((c, [v.x, v.y, v.z]));
    }
    // Faces, edges, corners, axis-aligned and diagonal planes.
    for c in [
        [0.0, 0.5, 0.5],
        [0.5, 0.5, 0.0],
        [0.3, 0.7, 1.0],
        [0.0, 0.0, 0.0],
        [0.5, 0.5, 0.5],
        [1.0, 1.0, 0.2],
    ] {
        for n in [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]] {
            cases.push((c, n));
        }
        let d = 1.0 / 3f64.sqrt();
        cases.push((c, [d, d, d]));
        cases.push((c, [-d, d, d]));
    }
    for (c, n) in cases {
        let (a, la) = cut_unit_cube(c, n);
        let (b, lb) = cut_unit_cube_clip(c, n);
        assert!(
            same_cycle(&a[..la], &b[..lb]),
            "c {c:?} n {n:?}: {:?} vs {:?}",
            &a[..la],
            &b[..lb]
        );
        let interior = c.iter().all(|v| *v > 1e-9 && *v < 1.0 - 1e-9);
        assert!(
            la >= 3 || !interior,
            "plane through an interior point must cut: {c:?} {n:?}"
        );
    }
}

#[test]
fn cut_table_matches_the_general_cut() {
    let mut rng = SplitMix64::new(11);
    let mut fast = 0;
    for _ in 0..50000 {
        let c = [
            rng.range(-0.2, 1.2),
            rng.range(-0.2, 1.2),
            rng.range(-0.2, 1.2),
        ];
        let v = rng.unit_vector();
        let n = [v.x, v.y, v.z];
        let d = n[0] * c[0] + n[1] * c[1] + n[2] * c[2];
        let mut f = [0.0f64; 8];
        for (i, fi) in f.iter_mut().enumerate() {
            let p = [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64];
            *fi = n[0] * p[0] + n[1] * p[1] + n[2] * p[2] - d;
        }
        let (a, la) = cut_unit_cube(c, n);
        let (b, lb) = cut_unit_cube_general(&f, n);
        assert!(same_cycle(&a[..la], &b[..lb]), "{c:?} {n:?}");
        let mask = f
            .iter()
            .enumerate()
            .fold(0, |m, (i, v)| m | (usize::from(*v > 0.0) << i));
        if lb >= 3 && f.iter().all(|v| v.abs() >= 1e-9) {
            assert!(
                CUT_TABLE[mask].len as usize == lb,
                "mask {mask:#010b} not in the table"
            );
            fast += 1;
        }
    }
    assert!(fast > 20000);
    // The table holds exactly the configurations planes produce: the 104 threshold functions
    // of three variables minus the two constants.
    let cases = CUT_TABLE.iter().filter(|c| c.len >= 3).count();
    assert_eq!(cases, 102);
}
