//! Guarded triangle sink: every triangle the front emits passes through here.
//!
//! PCL's greedy projection emits triangles from local, heuristic bookkeeping and does not check
//! them; on real scans it occasionally produces a duplicate, an edge shared by three triangles, a
//! triangle folded back over its neighbour or an over-long edge (its connect-two-fronts step does
//! not test edge length). This sink refuses duplicates, third triangles on an edge, over-long
//! edges and zero-area triangles as they arrive; folds are resolved after the front has finished
//! ([`TriangleSink::finish`]: of two triangles on the same side of their shared edge the smaller
//! is dropped), because refusing them on arrival would desynchronise the front from the mesh and
//! open far larger holes. The output is an edge-manifold mesh without folds, every edge at most
//! `search_radius` long; refusals are counted (`rejected_triangles`).

use nalgebra::{Point3, Vector3};
use rustc_hash::FxHashMap;

/// Why a triangle was refused.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Rejections {
    /// Same three vertices as an earlier triangle.
    pub duplicate: usize,
    /// An edge would have been shared by a third triangle.
    pub non_manifold: usize,
    /// It would lie on the same side of a shared edge as the existing triangle (a fold).
    pub folded: usize,
    /// An edge is longer than the search radius.
    pub too_long: usize,
    /// Zero area (collinear or coincident corners).
    pub degenerate: usize,
}

impl Rejections {
    /// Total number of refused triangles.
    pub fn total(&self) -> usize {
        self.duplicate + self.non_manifold + self.folded + self.too_long + self.degenerate
    }
}

/// Collects triangles, oriented counter-clockwise around the normal of their first corner.
pub struct TriangleSink<'a> {
    points: &'a [Point3<f64>],
    normals: &'a [Vector3<f64>],
    sqr_max_edge: f64,
    /// Edge (lo, hi) → the (up to two) triangles using it.
    edges: FxHashMap<(u32, u32), [u32; 2]>,
    /// Accepted triangles.
    pub triangles: Vec<[u32; 3]>,
    /// Per accepted triangle: the fringe point whose fan made it (its angle there is below
    /// `maximum_angle`), or `u32::MAX` for seed and stitching triangles, which have no such bound.
    pub apex: Vec<u32>,
    /// Refusal counts.
    pub rejected: Rejections,
}

impl<'a> TriangleSink<'a> {
    /// A sink for triangles over `points` with edges of at most `max_edge` metres.
    pub fn new(points: &'a [Point3<f64>], normals: &'a [Vector3<f64>], max_edge: f64) -> Self {
        Self {
            points,
            normals,
            // A hair of slack for the rounding of squared distances.
            sqr_max_edge: max_edge * max_edge * (1.0 + 1e-9),
            // About 3 edges per point on a surface mesh (2 triangles per point), reserved so
            // that the map does not rehash as it grows.
            edges: FxHashMap::with_capacity_and_hasher(3 * points.len() + 16, Default::default()),
            triangles: Vec::new(),
            apex: Vec::new(),
            rejected: Rejections::default(),
        }
    }

    fn p(&self, i: u32) -> Point3<f64> {
        self.points[i as usize]
    }

    /// Offer a triangle made by the fan of `apex` (`u32::MAX`: none); returns whether it was kept.
    pub fn add(&mut self, a: u32, b: u32, c: u32, apex: u32) -> bool {
        if a == b || b == c || a == c {
            self.rejected.degenerate += 1;
            return false;
        }
        let (pa, pb, pc) = (self.p(a), self.p(b), self.p(c));
        let (lab, lbc, lca) = (
            (pb - pa).norm_squared(),
            (pc - pb).norm_squared(),
            (pa - pc).norm_squared(),
        );
        if lab > self.sqr_max_edge || lbc > self.sqr_max_edge || lca > self.sqr_max_edge {
            self.rejected.too_long += 1;
            return false;
        }
        let cross = (pb - pa).cross(&(pc - pa));
        let longest = lab.max(lbc).max(lca);
        if cross.norm_squared() <= 1e-24 * longest * longest {
            self.rejected.degenerate += 1;
            return false;
        }
        // An earlier triangle on the same three vertices is one of the (at most two) kept
        // triangles on edge a–b.
        let mut key = [a, b, c];
        key.sort_unstable();
        if let Some(on_ab) = self.edges.get(&edge_key(a, b)) {
            let same = |t: u32| {
                t != NONE && {
                    let mut v = self.triangles[t as usize];
                    v.sort_unstable();
                    v == key
                }
            };
            if same(on_ab[0]) || same(on_ab[1]) {
                self.rejected.duplicate += 1;
                return false;
            }
        }
        let tri_edges = [(a, b), (b, c), (c, a)];
        if tri_edges.iter().any(|&(u, v)| {
            self.edges
                .get(&edge_key(u, v))
                .is_some_and(|t| t[1] != NONE)
        }) {
            self.rejected.non_manifold += 1;
            return false;
        }
        let id = self.triangles.len() as u32;
        for &(u, v) in &tri_edges {
            self.edges
                .entry(edge_key(u, v))
                .and_modify(|t| t[1] = id)
                .or_insert([id, NONE]);
        }
        let n = self.normals[a as usize];
        self.triangles.push(if n.dot(&cross) >= 0.0 {
            [a, b, c]
        } else {
            [a, c, b]
        });
        self.apex.push(apex);
        true
    }

    /// Resolve folds and return the triangles: wherever two triangles lie on the same side of
    /// their shared edge (they overlap), the one with the smaller area is dropped.
    pub fn finish(mut self) -> (Vec<[u32; 3]>, Vec<u32>, Rejections) {
        let area2 = |t: &[u32; 3], p: &[Point3<f64>]| {
            let (a, b, c) = (p[t[0] as usize], p[t[1] as usize], p[t[2] as usize]);
            (b - a).cross(&(c - a)).norm_squared()
        };
        let apex = |t: &[u32; 3], u: u32, v: u32| {
            t.iter().copied().find(|&x| x != u && x != v).unwrap_or(u)
        };
        let mut drop = vec![false; self.triangles.len()];
        let mut keys: Vec<(&(u32, u32), &[u32; 2])> =
            self.edges.iter().filter(|(_, t)| t[1] != NONE).collect();
        keys.sort_unstable_by_key(|(k, _)| **k);
        for (&(u, v), &[t0, t1]) in keys {
            let (ta, tb) = (&self.triangles[t0 as usize], &self.triangles[t1 as usize]);
            let pu = self.points[u as usize];
            let e = self.points[v as usize] - pu;
            // Sides of the edge in the local tangent plane (the endpoints' normals, sign-aligned):
            // a 3-D test would flag noisy slivers whose planes tilt without overlapping.
            let (n_u, n_v) = (self.normals[u as usize], self.normals[v as usize]);
            let n = n_u + if n_u.dot(&n_v) < 0.0 { -n_v } else { n_v };
            let na = n.dot(&e.cross(&(self.points[apex(ta, u, v) as usize] - pu)));
            let nb = n.dot(&e.cross(&(self.points[apex(tb, u, v) as usize] - pu)));
            if na * nb > 0.0 && !drop[t0 as usize] && !drop[t1 as usize] {
                let smaller = if area2(ta, self.points) < area2(tb, self.points) {
                    t0
                } else {
                    t1
                };
                drop[smaller as usize] = true;
                self.rejected.folded += 1;
            }
        }
        let mut i = 0;
        self.triangles.retain(|_| {
            i += 1;
            !drop[i - 1]
        });
        let mut i = 0;
        self.apex.retain(|_| {
            i += 1;
            !drop[i - 1]
        });
        (self.triangles, self.apex, self.rejected)
    }
}

const NONE: u32 = u32::MAX;

fn edge_key(u: u32, v: u32) -> (u32, u32) {
    if u < v {
        (u, v)
    } else {
        (v, u)
    }
}
