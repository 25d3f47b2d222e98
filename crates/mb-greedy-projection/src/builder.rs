//! Guarded triangle sink: every triangle the front emits passes through here.
//!
//! PCL's greedy projection emits triangles from local, heuristic bookkeeping and does not check
//! them; on real scans it occasionally produces a duplicate, an edge shared by three triangles, a
//! triangle folded back over its neighbour or an over-long edge (its connect-two-fronts step does
//! not test edge length), and on depth images, whose quantised depths put whole rows of points
//! on exact lines, many zero-area triangles: a fan corner straight behind another, seen from the
//! fan centre. This sink refuses duplicates, third triangles on an edge, over-long edges and
//! triangles with a repeated corner as they arrive. Zero-area triangles and folds are resolved
//! after the front has finished ([`TriangleSink::finish`]), because refusing them on arrival
//! would desynchronise the front from the mesh and open far larger holes (the front goes on as
//! if they existed): a zero-area triangle is flipped away with its neighbour across its longest
//! edge (two proper triangles covering the neighbour's area, the count unchanged); of two
//! triangles on the same side of their shared edge the smaller is dropped. The output is an
//! edge-manifold mesh without folds or zero-area triangles, every edge at most `search_radius`
//! long; refusals are counted (`rejected_triangles`).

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
    /// A repeated corner, or zero area (collinear or coincident corners) that no flip could
    /// resolve.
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
    /// Accepted zero-area triangles, resolved in [`TriangleSink::finish`].
    zero_area: Vec<u32>,
}

/// What the sink hands back.
#[derive(Debug, Clone, Default)]
pub struct SinkOutput {
    /// The triangles.
    pub triangles: Vec<[u32; 3]>,
    /// Per triangle: the fringe point whose fan made it, or `u32::MAX` (see
    /// [`TriangleSink::apex`]).
    pub apex: Vec<u32>,
    /// Refusal counts.
    pub rejected: Rejections,
    /// Zero-area triangles removed by flipping an edge (the triangle count is unchanged).
    pub zero_area_flipped: usize,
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
            zero_area: Vec::new(),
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
        let zero_area = has_zero_area(&pa, &pb, &pc);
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
        if zero_area {
            self.zero_area.push(id);
        }
        true
    }

    /// The kept triangle on edge `e` other than `t` ([`NONE`] if none).
    fn across(&self, e: (u32, u32), t: u32) -> u32 {
        match self.edges.get(&e) {
            Some(&[t0, t1]) if t0 == t => t1,
            Some(&[t0, _]) => t0,
            None => NONE,
        }
    }

    /// Forget that triangle `t` uses edge `e`.
    fn unlink(&mut self, e: (u32, u32), t: u32) {
        if let Some(slot) = self.edges.get_mut(&e) {
            if slot[0] == t {
                *slot = [slot[1], NONE];
            } else if slot[1] == t {
                slot[1] = NONE;
            }
            if slot[0] == NONE {
                self.edges.remove(&e);
            }
        }
    }

    /// Record that edge `e` is used by `new` where it was used by `old`.
    fn relink(&mut self, e: (u32, u32), old: u32, new: u32) {
        if let Some(slot) = self.edges.get_mut(&e) {
            for id in slot.iter_mut() {
                if *id == old {
                    *id = new;
                }
            }
        }
    }

    /// Remove zero-area triangle `t` by flipping its longest edge, if that makes two proper
    /// triangles without creating an existing edge. With `m` the middle corner of `t` (on its
    /// longest edge `u`–`w`) and `x` the far corner of the triangle across that edge, `t`
    /// becomes (`u`, `m`, `x`) and its neighbour (`m`, `w`, `x`), each wound like the neighbour:
    /// together they cover exactly the neighbour's area. Nothing across the edge (a boundary)
    /// means `t` covers nothing and is dropped.
    fn flip_zero_area(&mut self, t: u32, dropped: &mut [bool]) -> Flip {
        let corners = self.triangles[t as usize];
        let sqr_len = |i: usize| {
            let (p, q) = (corners[(i + 1) % 3], corners[(i + 2) % 3]);
            (self.p(p) - self.p(q)).norm_squared()
        };
        // The middle corner is opposite the longest edge.
        let mid = (1..3).fold(
            0,
            |best, i| if sqr_len(i) > sqr_len(best) { i } else { best },
        );
        let (m, u, w) = (corners[mid], corners[(mid + 1) % 3], corners[(mid + 2) % 3]);
        let long_edge = edge_key(u, w);
        let neighbor = self.across(long_edge, t);
        if neighbor == NONE {
            for (p, q) in [(m, u), (u, w), (w, m)] {
                self.unlink(edge_key(p, q), t);
            }
            dropped[t as usize] = true;
            return Flip::Dropped;
        }
        let outer = self.triangles[neighbor as usize];
        let Some(x) = outer.iter().copied().find(|&v| v != u && v != w) else {
            return Flip::Blocked;
        };
        let (pm, pu, pw, px) = (self.p(m), self.p(u), self.p(w), self.p(x));
        if x == m
            || self.edges.contains_key(&edge_key(m, x))
            || has_zero_area(&pu, &pm, &px)
            || has_zero_area(&pm, &pw, &px)
        {
            return Flip::Blocked;
        }
        let replace = |from: u32| outer.map(|v| if v == from { m } else { v });
        self.triangles[t as usize] = replace(w); // u, m, x
        self.triangles[neighbor as usize] = replace(u); // m, w, x
        self.apex[t as usize] = NONE;
        self.apex[neighbor as usize] = NONE;
        self.edges.remove(&long_edge);
        self.relink(edge_key(m, w), t, neighbor);
        self.relink(edge_key(x, u), neighbor, t);
        self.edges.insert(edge_key(m, x), [t, neighbor]);
        Flip::Flipped
    }

    /// Flip away every zero-area triangle that can be, in passes (a flip can unblock another)
    /// until one changes nothing; drop the rest. Returns the number flipped.
    fn resolve_zero_area(&mut self, dropped: &mut [bool]) -> usize {
        let mut pending = std::mem::take(&mut self.zero_area);
        let mut flipped = 0;
        loop {
            let before = pending.len();
            let mut blocked = Vec::new();
            for &t in &pending {
                match self.flip_zero_area(t, dropped) {
                    Flip::Flipped => flipped += 1,
                    Flip::Dropped => self.rejected.degenerate += 1,
                    Flip::Blocked => blocked.push(t),
                }
            }
            pending = blocked;
            if pending.is_empty() || pending.len() == before {
                break;
            }
        }
        for t in pending {
            let [a, b, c] = self.triangles[t as usize];
            for (p, q) in [(a, b), (b, c), (c, a)] {
                self.unlink(edge_key(p, q), t);
            }
            dropped[t as usize] = true;
            self.rejected.degenerate += 1;
        }
        flipped
    }

    /// Resolve zero-area triangles and folds and return the triangles. Zero-area triangles are
    /// flipped away where possible (see `flip_zero_area`; the triangle count stays), else
    /// dropped; then wherever two triangles lie on the same side of their shared edge (they
    /// overlap), the one with the smaller area is dropped.
    pub fn finish(mut self) -> SinkOutput {
        let area2 = |t: &[u32; 3], p: &[Point3<f64>]| {
            let (a, b, c) = (p[t[0] as usize], p[t[1] as usize], p[t[2] as usize]);
            (b - a).cross(&(c - a)).norm_squared()
        };
        let apex = |t: &[u32; 3], u: u32, v: u32| {
            t.iter().copied().find(|&x| x != u && x != v).unwrap_or(u)
        };
        let mut drop = vec![false; self.triangles.len()];
        let zero_area_flipped = self.resolve_zero_area(&mut drop);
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
        SinkOutput {
            triangles: self.triangles,
            apex: self.apex,
            rejected: self.rejected,
            zero_area_flipped,
        }
    }
}

/// Outcome of one flip attempt.
enum Flip {
    Flipped,
    /// On the boundary: removed.
    Dropped,
    /// Not possible now (the flip would give a zero-area triangle or an existing edge).
    Blocked,
}

/// Does the triangle have (numerically) zero area: a cross product below 1e-12 of its longest
/// squared edge?
pub fn has_zero_area(a: &Point3<f64>, b: &Point3<f64>, c: &Point3<f64>) -> bool {
    let longest = (b - a)
        .norm_squared()
        .max((c - b).norm_squared())
        .max((a - c).norm_squared());
    (b - a).cross(&(c - a)).norm_squared() <= 1e-24 * longest * longest
}

const NONE: u32 = u32::MAX;

fn edge_key(u: u32, v: u32) -> (u32, u32) {
    if u < v {
        (u, v)
    } else {
        (v, u)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn corners(points: &[Point3<f64>], t: &[u32; 3]) -> [Point3<f64>; 3] {
        t.map(|i| points[i as usize])
    }

    #[test]
    fn zero_area_triangle_is_flipped_into_its_neighbour() {
        // u, m, w on a line, x above m: (u, w, x) and the zero-area (u, m, w).
        let points = [
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(2.0, 0.0, 0.0),
            Point3::new(1.0, 1.0, 0.0),
        ];
        let normals = [Vector3::z(); 4];
        let mut sink = TriangleSink::new(&points, &normals, 10.0);
        assert!(sink.add(0, 2, 3, NONE));
        assert!(sink.add(0, 1, 2, NONE));
        let out = sink.finish();
        assert_eq!(out.zero_area_flipped, 1);
        assert_eq!(out.rejected, Rejections::default());
        let mut got: Vec<[u32; 3]> = out
            .triangles
            .iter()
            .map(|t| {
                let mut s = *t;
                s.sort_unstable();
                s
            })
            .collect();
        got.sort_unstable();
        assert_eq!(got, vec![[0, 1, 3], [1, 2, 3]]);
        for t in &out.triangles {
            let [a, b, c] = corners(&points, t);
            // Counter-clockwise around +z, like the neighbour they replace.
            assert!((b - a).cross(&(c - a)).z > 0.0, "{t:?}");
        }
    }

    #[test]
    fn zero_area_triangle_without_a_neighbour_is_dropped() {
        let points = [
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(2.0, 0.0, 0.0),
        ];
        let normals = [Vector3::z(); 3];
        let mut sink = TriangleSink::new(&points, &normals, 10.0);
        assert!(sink.add(0, 1, 2, NONE));
        let out = sink.finish();
        assert!(out.triangles.is_empty());
        assert_eq!((out.rejected.degenerate, out.zero_area_flipped), (1, 0));
    }
}
