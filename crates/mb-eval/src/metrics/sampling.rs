//! Area-uniform sampling of a mesh and nearest-input-point distances (k-d tree).

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use mb_core::synth::SplitMix64;
use mb_core::TriangleMesh;
use nalgebra::{Point3, Vector3};
use rayon::prelude::*;

use super::stats::DistanceStats;
use crate::error::EvalError;

/// `n` points uniformly distributed over the mesh's area, seeded.
///
/// A triangle is chosen with probability proportional to its area (binary search in the
/// cumulative area table), then a point uniformly inside it,
/// `p = (1 − √r1)·a + √r1(1 − r2)·b + √r1·r2·c` (the square-root rule of Osada et al. 2002). Same `(mesh, n, seed)` → same points.
///
/// # Errors
/// [`EvalError::EmptyMesh`], [`EvalError::InvalidMesh`], [`EvalError::ZeroAreaMesh`].
pub fn sample_mesh_area_uniform(
    mesh: &TriangleMesh,
    n: usize,
    seed: u64,
) -> Result<Vec<Point3<f64>>, EvalError> {
    if mesh.triangles.is_empty() {
        return Err(EvalError::EmptyMesh);
    }
    mesh.validate()?;
    let mut cumulative = Vec::with_capacity(mesh.triangles.len());
    let mut total = 0.0;
    for t in 0..mesh.triangles.len() {
        total += mesh.triangle_area(t);
        cumulative.push(total);
    }
    if total.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) || !total.is_finite() {
        return Err(EvalError::ZeroAreaMesh {
            triangles: mesh.triangles.len(),
        });
    }
    let mut rng = SplitMix64::new(seed);
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        let target = rng.uniform() * total;
        // First triangle whose cumulative area exceeds the target (skips zero-area ones).
        let t = cumulative
            .partition_point(|&c| c <= target)
            .min(cumulative.len() - 1);
        let [a, b, c] = mesh.triangle(t);
        let r1 = rng.uniform().sqrt();
        let r2 = rng.uniform();
        let p = a.coords * (1.0 - r1) + b.coords * (r1 * (1.0 - r2)) + c.coords * (r1 * r2);
        out.push(Point3::from(p));
    }
    Ok(out)
}

/// A k-d tree over a point set (kiddo's `ImmutableKdTree`, which accepts any number of
/// duplicate points and of points sharing a coordinate), queried for the distance to the
/// nearest point.
///
/// Points are stored relative to their first point so that georeferenced coordinates keep their
/// precision.
pub struct PointIndex {
    tree: ImmutableKdTree<f64, 3>,
    origin: Vector3<f64>,
    len: usize,
}

impl std::fmt::Debug for PointIndex {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PointIndex")
            .field("len", &self.len)
            .finish()
    }
}

impl PointIndex {
    /// Build the index.
    ///
    /// # Errors
    /// [`EvalError::EmptyPoints`] for no points, [`EvalError::NonFinitePoint`] for NaN/inf,
    /// [`EvalError::InvalidParameter`] for more than `u32::MAX` points.
    pub fn new(points_in_world: &[Point3<f64>]) -> Result<Self, EvalError> {
        let first = points_in_world
            .first()
            .ok_or(EvalError::EmptyPoints { what: "input" })?;
        if let Some(index) = points_in_world
            .iter()
            .position(|p| !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()))
        {
            return Err(EvalError::NonFinitePoint {
                what: "input",
                index,
            });
        }
        let origin = first.coords;
        let local: Vec<[f64; 3]> = points_in_world
            .iter()
            .map(|p| {
                let v = p.coords - origin;
                [v.x, v.y, v.z]
            })
            .collect();
        // The tree's only construction error: more points than its u32 items can number.
        let tree =
            ImmutableKdTree::new_from_slice(&local).map_err(|_| EvalError::InvalidParameter {
                name: "points",
                value: points_in_world.len().to_string(),
                reason: "at most 2^32-1 points per index; subsample first",
            })?;
        Ok(Self {
            tree,
            origin,
            len: points_in_world.len(),
        })
    }

    /// Number of points indexed.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Always false (construction rejects empty sets).
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Distance from `point_in_world` to the nearest indexed point (NaN for a non-finite query).
    pub fn nearest_distance(&self, point_in_world: &Point3<f64>) -> f64 {
        if !(point_in_world.x.is_finite()
            && point_in_world.y.is_finite()
            && point_in_world.z.is_finite())
        {
            return f64::NAN;
        }
        let v = point_in_world.coords - self.origin;
        self.tree
            .query(&[v.x, v.y, v.z])
            .nearest_one::<SquaredEuclidean<f64>>()
            .execute()
            .distance
            .sqrt()
    }

    /// Nearest distances of many queries, in input order, in parallel (deterministic). Large
    /// batches are answered in Morton order for cache locality, as in
    /// [`MeshDistance::distances`](super::MeshDistance::distances).
    pub fn nearest_distances(&self, points_in_world: &[Point3<f64>]) -> Vec<f64> {
        if points_in_world.len() < 4096 {
            return points_in_world
                .par_iter()
                .with_min_len(256)
                .map(|p| self.nearest_distance(p))
                .collect();
        }
        let order = super::distance::morton_order(points_in_world);
        let sorted: Vec<f64> = order
            .par_iter()
            .with_min_len(1024)
            .map(|&i| self.nearest_distance(&points_in_world[i as usize]))
            .collect();
        let mut out = vec![0.0; points_in_world.len()];
        for (&i, d) in order.iter().zip(sorted) {
            out[i as usize] = d;
        }
        out
    }
}

/// Reverse error: `n_samples` area-uniform samples of the mesh to the nearest input point.
/// Large values expose surface where there is no data (hallucinated or offset surface).
///
/// # Errors
/// As [`sample_mesh_area_uniform`].
pub fn reverse_distance(
    mesh: &TriangleMesh,
    input: &PointIndex,
    n_samples: usize,
    seed: u64,
) -> Result<DistanceStats, EvalError> {
    let samples = sample_mesh_area_uniform(mesh, n_samples, seed)?;
    Ok(DistanceStats::from_distances(
        input.nearest_distances(&samples),
    ))
}

/// [`reverse_distance`] building the k-d tree from `input_points` first.
///
/// # Errors
/// As [`PointIndex::new`] and [`sample_mesh_area_uniform`].
pub fn reverse_distance_points(
    mesh: &TriangleMesh,
    input_points: &[Point3<f64>],
    n_samples: usize,
    seed: u64,
) -> Result<DistanceStats, EvalError> {
    reverse_distance(mesh, &PointIndex::new(input_points)?, n_samples, seed)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn square(z: f64, size: f64) -> TriangleMesh {
        TriangleMesh {
            vertices: vec![
                Point3::new(0.0, 0.0, z),
                Point3::new(size, 0.0, z),
                Point3::new(size, size, z),
                Point3::new(0.0, size, z),
            ],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
            ..TriangleMesh::default()
        }
    }

    #[test]
    fn samples_lie_on_the_mesh_and_are_area_uniform() {
        // Two unit squares side by side, one split into 2 triangles, the other into 8 slivers:
        // each square must get half of the samples whatever its triangulation.
        let mut m = square(0.0, 1.0);
        let mut fan = TriangleMesh::default();
        fan.vertices.push(Point3::new(1.5, 0.5, 0.0));
        for i in 0..8 {
            let a = i as f64 / 8.0 * std::f64::consts::TAU;
            // Points on the square's boundary, by angle.
            let (c, s) = (a.cos(), a.sin());
            let k = 0.5 / c.abs().max(s.abs());
            fan.vertices
                .push(Point3::new(1.5 + c * k, 0.5 + s * k, 0.0));
        }
        for i in 0..8u32 {
            fan.triangles.push([0, 1 + i, 1 + (i + 1) % 8]);
        }
        let fan_area = fan.area();
        m.append(&fan);
        let s = sample_mesh_area_uniform(&m, 40_000, 9).unwrap();
        assert_eq!(s, sample_mesh_area_uniform(&m, 40_000, 9).unwrap());
        let right = s.iter().filter(|p| p.x > 1.0).count() as f64 / s.len() as f64;
        let want = fan_area / (1.0 + fan_area);
        assert!((right - want).abs() < 0.01, "{right} vs {want}");
        let left: Vec<_> = s.iter().filter(|p| p.x <= 1.0).collect();
        // Within the unit square, uniform: a quarter of samples in each quadrant.
        let q = left.iter().filter(|p| p.x < 0.5 && p.y < 0.5).count() as f64 / left.len() as f64;
        assert!((q - 0.25).abs() < 0.015, "{q}");
        assert!(s.iter().all(|p| p.z == 0.0));
    }

    #[test]
    fn sampling_errors() {
        assert!(matches!(
            sample_mesh_area_uniform(&TriangleMesh::default(), 3, 0),
            Err(EvalError::EmptyMesh)
        ));
        let flat = TriangleMesh {
            vertices: vec![
                Point3::origin(),
                Point3::new(1.0, 0.0, 0.0),
                Point3::new(2.0, 0.0, 0.0),
            ],
            triangles: vec![[0, 1, 2]],
            ..TriangleMesh::default()
        };
        assert!(matches!(
            sample_mesh_area_uniform(&flat, 3, 0),
            Err(EvalError::ZeroAreaMesh { triangles: 1 })
        ));
        assert!(matches!(
            PointIndex::new(&[]),
            Err(EvalError::EmptyPoints { .. })
        ));
        assert!(matches!(
            PointIndex::new(&[Point3::new(0.0, f64::INFINITY, 0.0)]),
            Err(EvalError::NonFinitePoint { index: 0, .. })
        ));
    }

    #[test]
    fn reverse_distance_of_offset_plane() {
        // Input points on z = 0 (dense grid); mesh at z = 0.1: every sample is ~0.1 from data.
        let mut pts = Vec::new();
        for i in 0..=100 {
            for j in 0..=100 {
                pts.push(Point3::new(i as f64 / 100.0, j as f64 / 100.0, 0.0));
            }
        }
        let s = reverse_distance_points(&square(0.1, 1.0), &pts, 2000, 1).unwrap();
        assert_eq!(s.count, 2000);
        assert!(
            s.median >= 0.1 && s.max <= (0.01f64 + 0.1 * 0.1).sqrt() + 1e-12,
            "{s:?}"
        );
    }

    #[test]
    fn batch_equals_single_queries_for_any_thread_count() {
        let mut rng = SplitMix64::new(2);
        let pts: Vec<_> = (0..3000)
            .map(|_| Point3::new(rng.range(0.0, 5.0), rng.range(0.0, 5.0), rng.uniform()))
            .collect();
        let qs: Vec<_> = (0..10_000)
            .map(|_| {
                Point3::new(
                    rng.range(-1.0, 6.0),
                    rng.range(-1.0, 6.0),
                    rng.range(-1.0, 2.0),
                )
            })
            .collect();
        let idx = PointIndex::new(&pts).unwrap();
        let single: Vec<f64> = qs.iter().map(|q| idx.nearest_distance(q)).collect();
        for n in [1, 2, 8] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .unwrap();
            assert_eq!(pool.install(|| idx.nearest_distances(&qs)), single);
        }
    }

    #[test]
    fn many_duplicates_do_not_break_the_tree() {
        let mut pts = vec![Point3::new(1.0, 1.0, 1.0); 5000];
        pts.extend((0..100).map(|i| Point3::new(1.0, i as f64, 1.0)));
        let idx = PointIndex::new(&pts).unwrap();
        assert_eq!(idx.nearest_distance(&Point3::new(1.0, 1.0, 3.0)), 2.0);
        assert!((idx.nearest_distance(&Point3::new(1.0, 50.2, 1.0)) - 0.2).abs() < 1e-9);
    }

    #[test]
    fn duplicate_clusters_and_a_coordinate_plane_match_brute_force() {
        let mut rng = SplitMix64::new(12);
        let mut pts = mb_core::synth::duplicate_clusters(5, 3000, 2000, 4.0, &mut rng);
        pts.extend((0..2000).map(|_| Point3::new(2.5, rng.range(0.0, 4.0), rng.range(0.0, 4.0))));
        let idx = PointIndex::new(&pts).unwrap();
        let queries: Vec<Point3<f64>> = pts
            .iter()
            .step_by(97)
            .copied()
            .chain((0..300).map(|_| {
                Point3::new(
                    rng.range(-1.0, 5.0),
                    rng.range(-1.0, 5.0),
                    rng.range(-1.0, 5.0),
                )
            }))
            .collect();
        for q in &queries {
            let want = pts
                .iter()
                .map(|p| (p - q).norm())
                .fold(f64::INFINITY, f64::min);
            assert!((idx.nearest_distance(q) - want).abs() < 1e-12, "{q:?}");
        }
        let same = PointIndex::new(&vec![Point3::new(3.0, 1.0, 2.0); 10_000]).unwrap();
        assert_eq!(same.nearest_distance(&Point3::new(3.0, 1.0, 2.0)), 0.0);
        assert_eq!(same.nearest_distance(&Point3::new(3.0, 1.0, 4.0)), 2.0);
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]
        #[test]
        fn kdtree_matches_brute_force(
            pts in prop::collection::vec((-5.0f64..5.0, -5.0f64..5.0, -5.0f64..5.0), 1..300),
            qs in prop::collection::vec((-6.0f64..6.0, -6.0f64..6.0, -6.0f64..6.0), 1..40),
        ) {
            let pts: Vec<_> = pts.into_iter().map(|(x, y, z)| Point3::new(x, y, z)).collect();
            let idx = PointIndex::new(&pts).unwrap();
            for (x, y, z) in qs {
                let q = Point3::new(x, y, z);
                let want = pts.iter().map(|p| (p - q).norm()).fold(f64::INFINITY, f64::min);
                let got = idx.nearest_distance(&q);
                prop_assert!((got - want).abs() < 1e-9, "{got} vs {want}");
            }
        }

        #[test]
        fn kdtree_matches_brute_force_with_duplicates(
            palette in prop::collection::vec((-2i32..2, -2i32..2, -2i32..2), 1..6),
            picks in prop::collection::vec(0usize..6, 1..400),
            qs in prop::collection::vec((-3.0f64..3.0, -3.0f64..3.0, -3.0f64..3.0), 1..40),
        ) {
            // Few distinct positions, many copies of each (and many shared coordinates).
            let pts: Vec<_> = picks
                .iter()
                .map(|&i| {
                    let (x, y, z) = palette[i % palette.len()];
                    Point3::new(f64::from(x), f64::from(y), f64::from(z))
                })
                .collect();
            let idx = PointIndex::new(&pts).unwrap();
            for (x, y, z) in qs {
                let q = Point3::new(x, y, z);
                let want = pts.iter().map(|p| (p - q).norm()).fold(f64::INFINITY, f64::min);
                prop_assert!((idx.nearest_distance(&q) - want).abs() < 1e-12);
            }
        }
    }
}
