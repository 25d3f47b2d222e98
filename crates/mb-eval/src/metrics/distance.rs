//! Exact point-to-mesh distance through parry3d-f64's BVH, and a brute-force oracle.

use mb_core::TriangleMesh;
use nalgebra::{Point3, Vector3};
use parry3d_f64::glamx::DVec3;
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::{CompositeShapeRef, TriMesh};
use rayon::prelude::*;

use crate::error::EvalError;

/// Exact unsigned distance from query points to a triangle mesh's surface.
///
/// Built once per mesh (a parry3d-f64 [`TriMesh`]: its BVH, no topology, no pseudo-normals),
/// then queried from many threads. Vertices are stored relative to the centre of the mesh's
/// bounds ([`MeshDistance::origin`]) so that georeferenced coordinates keep their precision.
/// Degenerate (zero-area) triangles are kept: they still have a distance (to their segment or
/// point). Tested against [`brute_force_distance`] (this crate's own Ericson closest point).
///
/// parry was kept over a hand-written median-split BVH that was tried: equal per query in
/// random order, and parry was 1.2–1.8x faster on Morton-ordered batches (see
/// [`MeshDistance::distances`]), at a 1.5x slower build (0.75 s vs 0.5 s for 1M triangles).
#[derive(Clone)]
pub struct MeshDistance {
    trimesh: TriMesh,
    origin: Vector3<f64>,
}

impl std::fmt::Debug for MeshDistance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MeshDistance")
            .field("triangles", &self.trimesh.num_triangles())
            .field("origin", &self.origin)
            .finish()
    }
}

/// The closest point of the surface to a query.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosestPoint {
    /// The closest surface point, in the mesh's (world) frame.
    pub point: Point3<f64>,
    /// Index of the triangle it lies on (one of them on ties, deterministically).
    pub triangle: usize,
    /// Euclidean distance from the query to `point` (metres).
    pub distance: f64,
}

fn finite(p: &Point3<f64>) -> bool {
    p.x.is_finite() && p.y.is_finite() && p.z.is_finite()
}

impl MeshDistance {
    /// Index `mesh` for distance queries.
    ///
    /// # Errors
    /// [`EvalError::EmptyMesh`] without triangles; [`EvalError::InvalidMesh`] when
    /// [`TriangleMesh::validate`] fails (an out-of-range index would otherwise panic inside
    /// parry).
    pub fn new(mesh: &TriangleMesh) -> Result<Self, EvalError> {
        if mesh.triangles.is_empty() {
            return Err(EvalError::EmptyMesh);
        }
        mesh.validate()?;
        let bounds = mesh.bounds().ok_or(EvalError::EmptyMesh)?;
        let origin = nalgebra::center(&bounds.min, &bounds.max).coords;
        let vertices: Vec<DVec3> = mesh
            .vertices
            .iter()
            .map(|p| self_local(p, &origin))
            .collect();
        let trimesh =
            TriMesh::new(vertices, mesh.triangles.clone()).map_err(|_| EvalError::EmptyMesh)?;
        Ok(Self { trimesh, origin })
    }

    /// Number of triangles indexed.
    pub fn triangle_count(&self) -> usize {
        self.trimesh.num_triangles()
    }

    /// The local origin subtracted from every vertex (centre of the mesh bounds).
    pub fn origin(&self) -> Point3<f64> {
        Point3::from(self.origin)
    }

    /// The closest surface point to `point_in_world`, `None` when the query is not finite.
    pub fn closest(&self, point_in_world: &Point3<f64>) -> Option<ClosestPoint> {
        if !finite(point_in_world) {
            return None;
        }
        let q = self_local(point_in_world, &self.origin);
        let (tri, proj) =
            CompositeShapeRef(&self.trimesh).project_local_point(q, f64::MAX, false)?;
        let p = proj.point;
        Some(ClosestPoint {
            point: Point3::new(p.x, p.y, p.z) + self.origin,
            triangle: tri as usize,
            distance: (p - q).length(),
        })
    }

    /// Distance from `point_in_world` to the surface (metres); NaN for a non-finite query.
    pub fn distance(&self, point_in_world: &Point3<f64>) -> f64 {
        if !finite(point_in_world) {
            return f64::NAN;
        }
        let q = self_local(point_in_world, &self.origin);
        (self.trimesh.project_local_point(q, false).point - q).length()
    }

    /// Distances of many points, in input order, computed in parallel (rayon). Each value
    /// depends only on its own point, so the output is identical for any thread count.
    ///
    /// Large batches are answered in Morton (Z-curve) order of the queries, so consecutive
    /// queries walk the same part of the tree and stay in cache (2–3x faster than random
    /// order on a 1M-triangle mesh); results are scattered back to input order.
    pub fn distances(&self, points_in_world: &[Point3<f64>]) -> Vec<f64> {
        if points_in_world.len() < 4096 {
            return points_in_world
                .par_iter()
                .with_min_len(256)
                .map(|p| self.distance(p))
                .collect();
        }
        let order = morton_order(points_in_world);
        let sorted: Vec<f64> = order
            .par_iter()
            .with_min_len(1024)
            .map(|&i| self.distance(&points_in_world[i as usize]))
            .collect();
        let mut out = vec![0.0; points_in_world.len()];
        for (&i, d) in order.iter().zip(sorted) {
            out[i as usize] = d;
        }
        out
    }
}

fn self_local(p: &Point3<f64>, origin: &Vector3<f64>) -> DVec3 {
    let v = p.coords - origin;
    DVec3::new(v.x, v.y, v.z)
}

/// Indices of `points` sorted along a Z-order curve over their bounds (non-finite points
/// last); ties by index, so the order is deterministic.
pub fn morton_order(points: &[Point3<f64>]) -> Vec<u32> {
    let fin = points.iter().filter(|p| finite(p));
    let Some(b) = mb_core::Aabb::from_points(fin) else {
        return (0..points.len() as u32).collect();
    };
    let ext = b.extent();
    let scale = |k: usize| {
        if ext[k] > 0.0 {
            2_097_151.0 / ext[k]
        } else {
            0.0
        }
    };
    let (sx, sy, sz) = (scale(0), scale(1), scale(2));
    use mb_core::order::morton_spread21 as spread;
    let mut keyed: Vec<(u64, u32)> = points
        .par_iter()
        .enumerate()
        .map(|(i, p)| {
            let code = if finite(p) {
                let q = |v: f64, lo: f64, s: f64| (((v - lo) * s) as u64).min(2_097_151);
                spread(q(p.x, b.min.x, sx))
                    | spread(q(p.y, b.min.y, sy)) << 1
                    | spread(q(p.z, b.min.z, sz)) << 2
            } else {
                u64::MAX
            };
            (code, i as u32)
        })
        .collect();
    keyed.par_sort_unstable();
    keyed.into_iter().map(|(_, i)| i).collect()
}

/// Exact distance from `p` to triangle `(a, b, c)`, robust to degenerate triangles.
pub fn point_triangle_distance(
    p: &Point3<f64>,
    a: &Point3<f64>,
    b: &Point3<f64>,
    c: &Point3<f64>,
) -> f64 {
    (closest_point_on_triangle(p, a, b, c) - p).norm()
}

/// The point of triangle `(a, b, c)` closest to `p`.
///
/// Ericson, *Real-Time Collision Detection* (2005), §5.1.5 (Voronoi regions of the vertices,
/// edges and face), with a fallback to the three edges when the triangle has (near) zero area,
/// where the face formula would divide by zero.
pub fn closest_point_on_triangle(
    p: &Point3<f64>,
    a: &Point3<f64>,
    b: &Point3<f64>,
    c: &Point3<f64>,
) -> Point3<f64> {
    let ab = b - a;
    let ac = c - a;
    let n = ab.cross(&ac);
    let scale = ab.norm_squared().max(ac.norm_squared());
    if scale == 0.0 || n.norm_squared() <= 1e-24 * scale * scale {
        let cands = [
            closest_point_on_segment(p, a, b),
            closest_point_on_segment(p, b, c),
            closest_point_on_segment(p, c, a),
        ];
        let mut best = cands[0];
        for q in &cands[1..] {
            if (q - p).norm_squared() < (best - p).norm_squared() {
                best = *q;
            }
        }
        return best;
    }
    let ap = p - a;
    let d1 = ab.dot(&ap);
    let d2 = ac.dot(&ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return *a;
    }
    let bp = p - b;
    let d3 = ab.dot(&bp);
    let d4 = ac.dot(&bp);
    if d3 >= 0.0 && d4 <= d3 {
        return *b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return a + ab * (d1 / (d1 - d3));
    }
    let cp = p - c;
    let d5 = ab.dot(&cp);
    let d6 = ac.dot(&cp);
    if d6 >= 0.0 && d5 <= d6 {
        return *c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return a + ac * (d2 / (d2 - d6));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    let denom = 1.0 / (va + vb + vc);
    a + ab * (vb * denom) + ac * (vc * denom)
}

/// The point of segment `[a, b]` closest to `p` (`a` when `a == b`).
pub fn closest_point_on_segment(p: &Point3<f64>, a: &Point3<f64>, b: &Point3<f64>) -> Point3<f64> {
    let ab = b - a;
    let len2 = ab.norm_squared();
    if len2 == 0.0 {
        return *a;
    }
    a + ab * ((p - a).dot(&ab) / len2).clamp(0.0, 1.0)
}

/// Exact distance from `p` to segment `[a, b]` (a point when `a == b`).
pub fn point_segment_distance(p: &Point3<f64>, a: &Point3<f64>, b: &Point3<f64>) -> f64 {
    let ab = b - a;
    let len2 = ab.norm_squared();
    if len2 == 0.0 {
        return (p - a).norm();
    }
    let t = ((p - a).dot(&ab) / len2).clamp(0.0, 1.0);
    (p - (a + ab * t)).norm()
}

/// Brute-force distance from `p` to the mesh: the minimum over all triangles (the oracle).
/// `f64::INFINITY` for a mesh without triangles.
pub fn brute_force_distance(mesh: &TriangleMesh, p: &Point3<f64>) -> f64 {
    (0..mesh.triangles.len())
        .map(|t| {
            let [a, b, c] = mesh.triangle(t);
            point_triangle_distance(p, &a, &b, &c)
        })
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn pt(v: (f64, f64, f64)) -> Point3<f64> {
        Point3::new(v.0, v.1, v.2)
    }

    fn coord() -> impl Strategy<Value = f64> {
        -2.0f64..2.0
    }

    fn point() -> impl Strategy<Value = Point3<f64>> {
        (coord(), coord(), coord()).prop_map(pt)
    }

    /// Random soup of triangles, some degenerate (repeated positions, collinear corners).
    fn mesh() -> impl Strategy<Value = TriangleMesh> {
        prop::collection::vec((point(), point(), point(), 0u8..6), 1..40).prop_map(|tris| {
            let mut m = TriangleMesh::default();
            for (a, b, c, kind) in tris {
                let base = m.vertices.len() as u32;
                let c = match kind {
                    0 => a,                        // two equal corners
                    1 => nalgebra::center(&a, &b), // collinear
                    _ => c,
                };
                m.vertices.extend([a, b, c]);
                m.triangles.push([base, base + 1, base + 2]);
            }
            m
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        #[test]
        fn bvh_matches_brute_force(m in mesh(), queries in prop::collection::vec(point(), 1..30)) {
            let md = MeshDistance::new(&m).unwrap();
            let got = md.distances(&queries);
            for (q, d) in queries.iter().zip(&got) {
                let want = brute_force_distance(&m, q);
                prop_assert!((d - want).abs() <= 1e-9 * (1.0 + want), "query {q:?}: bvh {d} brute {want}");
                let c = md.closest(q).unwrap();
                prop_assert!((c.distance - want).abs() <= 1e-9 * (1.0 + want));
                prop_assert!(((c.point - q).norm() - c.distance).abs() < 1e-9);
            }
        }

        #[test]
        fn ericson_matches_dense_sampling(a in point(), b in point(), c in point(), q in point()) {
            // The exact distance is a lower bound of every sampled surface point's distance and
            // within the sampling resolution of the best one.
            let d = point_triangle_distance(&q, &a, &b, &c);
            let mut best = f64::INFINITY;
            let k = 60;
            for i in 0..=k {
                for j in 0..=(k - i) {
                    let (u, v) = (i as f64 / k as f64, j as f64 / k as f64);
                    let s = a + (b - a) * u + (c - a) * v;
                    best = best.min((s - q).norm());
                }
            }
            prop_assert!(d <= best + 1e-12);
            let diam = (b - a).norm().max((c - a).norm()).max((c - b).norm());
            prop_assert!(best - d <= diam / k as f64 + 1e-9, "d {d} best {best}");
        }
    }

    #[test]
    fn deep_tree_matches_brute_force() {
        // A height field of 8k triangles plus scattered slivers: a tree ~12 levels deep.
        let mut rng = mb_core::synth::SplitMix64::new(3);
        let n = 64usize;
        let mut m = TriangleMesh::default();
        for j in 0..=n {
            for i in 0..=n {
                let (x, y) = (i as f64 / 8.0, j as f64 / 8.0);
                m.vertices
                    .push(Point3::new(x, y, (x * 0.9).sin() * (y * 1.7).cos()));
            }
        }
        for j in 0..n {
            for i in 0..n {
                let a = (j * (n + 1) + i) as u32;
                m.triangles.push([a, a + 1, a + n as u32 + 2]);
                m.triangles.push([a, a + n as u32 + 2, a + n as u32 + 1]);
            }
        }
        for _ in 0..200 {
            let base = m.vertices.len() as u32;
            let c = Point3::new(
                rng.range(0.0, 8.0),
                rng.range(0.0, 8.0),
                rng.range(-2.0, 2.0),
            );
            m.vertices.extend([
                c,
                c + Vector3::new(rng.range(-0.5, 0.5), 0.0, 0.0),
                c + Vector3::new(1e-9, 0.0, 0.0),
            ]);
            m.triangles.push([base, base + 1, base + 2]);
        }
        let md = MeshDistance::new(&m).unwrap();
        for _ in 0..300 {
            let q = Point3::new(
                rng.range(-1.0, 9.0),
                rng.range(-1.0, 9.0),
                rng.range(-3.0, 3.0),
            );
            let want = brute_force_distance(&m, &q);
            let c = md.closest(&q).unwrap();
            assert!(
                (c.distance - want).abs() <= 1e-12 * (1.0 + want),
                "{q:?}: {} vs {want}",
                c.distance
            );
            let [a, b, cc] = m.triangle(c.triangle);
            assert!((point_triangle_distance(&q, &a, &b, &cc) - c.distance).abs() < 1e-12);
        }
    }

    #[test]
    fn origin_shift_matches_raw_parry() {
        use parry3d_f64::glamx::DVec3;
        use parry3d_f64::query::PointQuery;
        let mut rng = mb_core::synth::SplitMix64::new(21);
        let mut m = TriangleMesh::default();
        for i in 0..300u32 {
            for _ in 0..3 {
                m.vertices.push(Point3::new(
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                    rng.range(-0.2, 0.2),
                ));
            }
            m.triangles.push([3 * i, 3 * i + 1, 3 * i + 2]);
        }
        let verts = m
            .vertices
            .iter()
            .map(|p| DVec3::new(p.x, p.y, p.z))
            .collect();
        let parry = parry3d_f64::shape::TriMesh::new(verts, m.triangles.clone()).unwrap();
        let md = MeshDistance::new(&m).unwrap();
        for _ in 0..2000 {
            let q = Point3::new(
                rng.range(-2.0, 2.0),
                rng.range(-2.0, 2.0),
                rng.range(-1.0, 1.0),
            );
            let pr = parry
                .project_local_point(DVec3::new(q.x, q.y, q.z), false)
                .point;
            let want = ((pr.x - q.x).powi(2) + (pr.y - q.y).powi(2) + (pr.z - q.z).powi(2)).sqrt();
            assert!((md.distance(&q) - want).abs() < 1e-9);
        }
    }

    #[test]
    fn known_distances_and_errors() {
        let m = TriangleMesh {
            vertices: vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(1.0, 0.0, 0.0),
                Point3::new(0.0, 1.0, 0.0),
            ],
            triangles: vec![[0, 1, 2]],
            ..TriangleMesh::default()
        };
        let md = MeshDistance::new(&m).unwrap();
        assert!((md.distance(&Point3::new(0.2, 0.2, 0.5)) - 0.5).abs() < 1e-12);
        assert!((md.distance(&Point3::new(-1.0, 0.0, 0.0)) - 1.0).abs() < 1e-12);
        assert!(md.distance(&Point3::new(f64::NAN, 0.0, 0.0)).is_nan());
        assert!(matches!(
            MeshDistance::new(&TriangleMesh::default()),
            Err(EvalError::EmptyMesh)
        ));
        let mut bad = m.clone();
        bad.triangles[0][2] = 7;
        assert!(matches!(
            MeshDistance::new(&bad),
            Err(EvalError::InvalidMesh(_))
        ));
    }

    #[test]
    fn georeferenced_coordinates_keep_precision() {
        let off = Vector3::new(5.0e6, 3.0e6, 100.0);
        let m = TriangleMesh {
            vertices: vec![
                Point3::new(0.0, 0.0, 0.0) + off,
                Point3::new(1.0, 0.0, 0.0) + off,
                Point3::new(0.0, 1.0, 0.0) + off,
            ],
            triangles: vec![[0, 1, 2]],
            ..TriangleMesh::default()
        };
        let md = MeshDistance::new(&m).unwrap();
        let d = md.distance(&(Point3::new(0.25, 0.25, 0.001) + off));
        assert!((d - 0.001).abs() < 1e-8, "{d}");
    }

    #[test]
    fn deterministic_across_thread_counts() {
        let mut rng = mb_core::synth::SplitMix64::new(5);
        let mut m = TriangleMesh::default();
        for i in 0..500u32 {
            for _ in 0..3 {
                m.vertices.push(Point3::new(
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                ));
            }
            m.triangles.push([3 * i, 3 * i + 1, 3 * i + 2]);
        }
        let q: Vec<_> = (0..5000)
            .map(|_| {
                Point3::new(
                    rng.range(-2.0, 2.0),
                    rng.range(-2.0, 2.0),
                    rng.range(-2.0, 2.0),
                )
            })
            .collect();
        let md = MeshDistance::new(&m).unwrap();
        let runs: Vec<Vec<f64>> = [1, 2, 8]
            .iter()
            .map(|&n| {
                rayon::ThreadPoolBuilder::new()
                    .num_threads(n)
                    .build()
                    .unwrap()
                    .install(|| md.distances(&q))
            })
            .collect();
        assert_eq!(runs[0], runs[1]);
        assert_eq!(runs[0], runs[2]);
        let single: Vec<f64> = q.iter().map(|p| md.distance(p)).collect();
        assert_eq!(runs[0], single);
    }
}
