//! Mesh checks shared by the tests and the comparison example.
#![allow(dead_code)]

use std::collections::{HashMap, HashSet};

use nalgebra::Point3;

/// Defect and quality statistics of a triangle mesh.
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct MeshStats {
    pub triangles: usize,
    pub duplicates: usize,
    pub nonmanifold_edges: usize,
    pub boundary_edges: usize,
    pub folded_pairs: usize,
    pub longest_edge: f64,
    pub edges_over: usize,
    pub max_corner_angle_deg: f64,
    pub share_min_angle_below: f64,
    pub share_max_angle_above: f64,
}

/// Interior angles of a triangle, degrees.
pub fn corner_angles(p: [Point3<f64>; 3]) -> [f64; 3] {
    let ang = |a: Point3<f64>, b: Point3<f64>, c: Point3<f64>| {
        let (u, v) = (b - a, c - a);
        (u.dot(&v) / (u.norm() * v.norm()))
            .clamp(-1.0, 1.0)
            .acos()
            .to_degrees()
    };
    [
        ang(p[0], p[1], p[2]),
        ang(p[1], p[2], p[0]),
        ang(p[2], p[0], p[1]),
    ]
}

pub fn stats(v: &[Point3<f64>], t: &[[u32; 3]], radius: f64, min_a: f64, max_a: f64) -> MeshStats {
    let mut s = MeshStats {
        triangles: t.len(),
        ..Default::default()
    };
    let mut seen = HashSet::new();
    let mut edges: HashMap<(u32, u32), Vec<u32>> = HashMap::new();
    let mut below = 0usize;
    let mut above = 0usize;
    for tri in t {
        let mut k = *tri;
        k.sort_unstable();
        if !seen.insert(k) {
            s.duplicates += 1;
        }
        for (a, b, c) in [
            (tri[0], tri[1], tri[2]),
            (tri[1], tri[2], tri[0]),
            (tri[2], tri[0], tri[1]),
        ] {
            edges.entry((a.min(b), a.max(b))).or_default().push(c);
            let l = (v[a as usize] - v[b as usize]).norm();
            s.longest_edge = s.longest_edge.max(l);
            if l > radius * (1.0 + 1e-6) {
                s.edges_over += 1;
            }
        }
        let ang = corner_angles([v[tri[0] as usize], v[tri[1] as usize], v[tri[2] as usize]]);
        let mx = ang.iter().cloned().fold(0.0, f64::max);
        let mn = ang.iter().cloned().fold(180.0, f64::min);
        s.max_corner_angle_deg = s.max_corner_angle_deg.max(mx);
        if mn < min_a {
            below += 1;
        }
        if mx > max_a {
            above += 1;
        }
    }
    for ((a, b), apexes) in &edges {
        match apexes.len() {
            1 => s.boundary_edges += 1,
            2 => {
                let (pa, pb) = (v[*a as usize], v[*b as usize]);
                let e = pb - pa;
                let n1 = e.cross(&(v[apexes[0] as usize] - pa));
                let n2 = e.cross(&(v[apexes[1] as usize] - pa));
                if n1.dot(&n2) > 0.0 {
                    s.folded_pairs += 1;
                }
            }
            _ => s.nonmanifold_edges += 1,
        }
    }
    s.share_min_angle_below = below as f64 / t.len().max(1) as f64;
    s.share_max_angle_above = above as f64 / t.len().max(1) as f64;
    s
}
