//! Distance fields sampled at grid vertices: unsigned (distance to the nearest point) and signed
//! (Hoppe et al. 1992: distance to the tangent plane of the nearest point), plus PCA normals.

use std::num::NonZeroUsize;

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use mb_core::MeshError;
use nalgebra::{Matrix3, SymmetricEigen, Vector3};

use crate::grid::{local_index, BlockKey, BLOCK, BLOCK_VERTICES};

/// The k-d tree used throughout (kiddo's immutable tree, which takes any number of coincident
/// points; items are indices into the slice it was built from).
pub type Tree = ImmutableKdTree<f64, 3>;

/// The squared-distance metric of every tree query.
type Metric = SquaredEuclidean<f64>;

/// Relative widening of every radius query's squared radius. kiddo prunes a subtree when its
/// incrementally updated cell distance exceeds the radius, and that sum's rounding can exceed
/// the exact distance of a point on the boundary by a few ulps (measured: `within(d)` missing
/// 225 coincident points at exactly `d`); every candidate is then judged by its exact distance.
const RADIUS_SLACK: f64 = 1e-9;

/// Build a tree over `points` (`None` when empty).
///
/// # Errors
/// [`MeshError::ResourceLimit`] for more points than 32-bit items can number.
pub fn build_tree(points: &[[f64; 3]]) -> Result<Option<Tree>, MeshError> {
    if points.is_empty() {
        return Ok(None);
    }
    // The immutable tree's only construction error: item indices that do not fit in u32.
    ImmutableKdTree::new_from_slice(points)
        .map(Some)
        .map_err(|_| MeshError::ResourceLimit {
            what: "marching-cubes k-d tree".into(),
            estimate: format!("{} points", points.len()),
            limit: format!("{} points (32-bit point indices)", u32::MAX),
            suggestion: "subsample the cloud or mesh fewer scans".into(),
        })
}

/// Squared distance from `v` to its nearest tree item.
#[inline]
pub fn nearest_sqr_dist(tree: &Tree, v: &[f64; 3]) -> f64 {
    tree.query(v).nearest_one::<Metric>().execute().distance
}

/// The nearest tree item to `v` as `(squared distance, item)`; among equidistant items the
/// smallest, as [`splat_nearest`] breaks ties, so the answer does not depend on the tree's
/// layout (a nearest query alone returns whichever tied item its traversal met first).
/// `(inf, u32::MAX)` for an empty tree.
pub fn nearest_lowest_item(tree: &Tree, v: &[f64; 3]) -> (f64, u32) {
    let two = NonZeroUsize::MIN.saturating_add(1);
    let nearest = tree.query(v).nearest_n::<Metric>(two).execute();
    match nearest.as_slice() {
        [] => (f64::INFINITY, u32::MAX),
        [only] => (only.distance, only.item),
        // The runner-up is clearly farther: no pruning slip can hide a tie with the first.
        [first, second, ..] if second.distance > first.distance * (1.0 + RADIUS_SLACK) => {
            (first.distance, first.item)
        }
        // A tie (or a near one): every item at about that distance, the smallest (distance,
        // item) of them.
        [first, ..] => {
            let mut best = (f64::INFINITY, u32::MAX);
            tree.query(v)
                .within::<Metric>(first.distance * (1.0 + RADIUS_SLACK))
                .unsorted()
                .visit(|n| {
                    if n.distance < best.0 || (n.distance == best.0 && n.item < best.1) {
                        best = (n.distance, n.item);
                    }
                });
            best
        }
    }
}

/// Squared distance, summed in x, y, z order (the same order kiddo uses).
#[inline]
pub fn dist2(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    let dx = a[0] - b[0];
    let dy = a[1] - b[1];
    let dz = a[2] - b[2];
    dx * dx + dy * dy + dz * dz
}

/// The world position of grid vertex `g`.
#[inline]
pub fn vertex_position(g: [i64; 3], h: f64) -> [f64; 3] {
    [g[0] as f64 * h, g[1] as f64 * h, g[2] as f64 * h]
}

/// Sample the unsigned field over one block: distance to the nearest point where it is below
/// `band`, `+inf` elsewhere. Exact: a vertex is only skipped when the 1-Lipschitz bound proves its
/// distance is at least `band`.
pub fn sample_unsigned(tree: &Tree, key: BlockKey, h: f64, band: f64) -> Vec<f32> {
    let mut out = vec![f32::INFINITY; BLOCK_VERTICES];
    let b = BLOCK as usize;
    for z in 0..b {
        for y in 0..b {
            let mut x = 0;
            while x < b {
                let g = [
                    key[0] * BLOCK + x as i64,
                    key[1] * BLOCK + y as i64,
                    key[2] * BLOCK + z as i64,
                ];
                let v = vertex_position(g, h);
                let d = nearest_sqr_dist(tree, &v).sqrt();
                if d < band {
                    out[local_index(x, y, z)] = d as f32;
                    x += 1;
                } else {
                    // Every vertex j steps further along x has distance >= d - j h >= band.
                    let skip = (((d - band) / h) * (1.0 - 1e-12)).floor();
                    x += 1 + if skip > 0.0 {
                        skip.min(b as f64) as usize
                    } else {
                        0
                    };
                }
            }
        }
    }
    out
}

/// Points that carry a normal, and the tree over them, for the signed field.
pub struct NormalSet<'a> {
    /// Tree over the positions of the points that have a normal (in input order); `None` on the
    /// splat path.
    pub tree: Option<&'a Tree>,
    /// For each tree item, the index of the point.
    pub index: &'a [u32],
    /// All point positions.
    pub points: &'a [[f64; 3]],
    /// Oriented unit normals per point (`None` where none could be estimated).
    pub normals: &'a [Option<[f64; 3]>],
}

/// Sample the signed (tangent-plane) field over one block: `(v - p) · n_p` for the nearest
/// normal-carrying point `p` (the lowest-indexed one among equidistant points), NaN (undefined)
/// where `p` is farther than `max_distance`.
pub fn sample_signed(set: &NormalSet<'_>, key: BlockKey, h: f64, max_distance: f64) -> Vec<f32> {
    let mut out = vec![f32::NAN; BLOCK_VERTICES];
    let Some(tree) = set.tree else { return out };
    let b = BLOCK as usize;
    for z in 0..b {
        for y in 0..b {
            let mut x = 0;
            while x < b {
                let g = [
                    key[0] * BLOCK + x as i64,
                    key[1] * BLOCK + y as i64,
                    key[2] * BLOCK + z as i64,
                ];
                let v = vertex_position(g, h);
                let (d2, item) = nearest_lowest_item(tree, &v);
                let d = d2.sqrt();
                if d <= max_distance {
                    let i = set
                        .index
                        .get(item as usize)
                        .map_or(usize::MAX, |&i| i as usize);
                    if let Some(&Some(n)) = set.normals.get(i) {
                        let p = set.points[i];
                        let f = (v[0] - p[0]) * n[0] + (v[1] - p[1]) * n[1] + (v[2] - p[2]) * n[2];
                        out[local_index(x, y, z)] = f as f32;
                    }
                    x += 1;
                } else {
                    // Vertices j steps further have distance >= d - j h > max_distance.
                    let skip = (((d - max_distance) / h) * (1.0 - 1e-12)).ceil() - 1.0;
                    x += 1 + if skip > 0.0 {
                        skip.min(b as f64) as usize
                    } else {
                        0
                    };
                }
            }
        }
    }
    out
}

/// The `k` nearest points of point `i` within `radius` (itself included), chosen canonically:
/// ordered by (squared distance, index), so the set does not depend on the tree's layout even
/// when distances tie.
pub fn canonical_knn(
    tree: &Tree,
    points: &[[f64; 3]],
    i: usize,
    k: usize,
    radius: f64,
) -> Vec<usize> {
    let q = points[i];
    let r2 = radius * radius;
    if k == 0 {
        return Vec::new();
    }
    // k + 1: one more than wanted, to see whether a tie straddles the k-th place.
    let kk = NonZeroUsize::MIN.saturating_add(k);
    let mut cand: Vec<(f64, usize)> = tree
        .query(&q)
        .nearest_n::<Metric>(kk)
        .within(r2 * (1.0 + RADIUS_SLACK))
        .unsorted()
        .execute()
        .into_iter()
        .map(|n| {
            let j = n.item as usize;
            (dist2(&points[j], &q), j)
        })
        .filter(|&(d, _)| d <= r2)
        .collect();
    let by_distance_then_index =
        |a: &(f64, usize), b: &(f64, usize)| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1));
    cand.sort_by(by_distance_then_index);
    if cand.len() > k && cand[k - 1].0 == cand[k].0 {
        // A tie straddles the k-th place: take every point at or below that distance (all the
        // duplicates of a point, say), then the k smallest by (distance, index).
        let cut = cand[k - 1].0;
        cand.clear();
        let radius = cut * (1.0 + RADIUS_SLACK);
        tree.query(&q)
            .within::<Metric>(radius)
            .unsorted()
            .visit(|n| {
                let j = n.item as usize;
                let d = dist2(&points[j], &q);
                if d <= cut {
                    cand.push((d, j));
                }
            });
        if cand.len() > k {
            cand.select_nth_unstable_by(k - 1, by_distance_then_index);
            cand.truncate(k);
        }
        cand.sort_by(by_distance_then_index);
    }
    cand.truncate(k);
    cand.into_iter().map(|(_, j)| j).collect()
}

/// PCA normal of a neighbourhood, oriented towards `viewpoint`. `None` when fewer than three
/// points or when they are (nearly) collinear or coincident, so no plane is defined.
pub fn pca_normal(points: &[[f64; 3]], nbrs: &[usize], viewpoint: [f64; 3]) -> Option<[f64; 3]> {
    if nbrs.len() < 3 {
        return None;
    }
    let inv = 1.0 / nbrs.len() as f64;
    let mut mean = [0.0; 3];
    for &j in nbrs {
        for a in 0..3 {
            mean[a] += points[j][a];
        }
    }
    for m in &mut mean {
        *m *= inv;
    }
    let mut c = Matrix3::<f64>::zeros();
    for &j in nbrs {
        let d = Vector3::new(
            points[j][0] - mean[0],
            points[j][1] - mean[1],
            points[j][2] - mean[2],
        );
        c += d * d.transpose();
    }
    c *= inv;
    let eig = SymmetricEigen::new(c);
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    let (l0, l1, l2) = (
        eig.eigenvalues[order[0]],
        eig.eigenvalues[order[1]],
        eig.eigenvalues[order[2]],
    );
    if l2.is_nan() || l2 <= 0.0 || l1 <= 1e-10 * l2 || !l0.is_finite() {
        return None;
    }
    let n = eig.eigenvectors.column(order[0]).into_owned();
    let len = n.norm();
    if len.is_nan() || len <= 0.0 || !len.is_finite() {
        return None;
    }
    let mut n = n / len;
    let p = points[nbrs[0]];
    let to_view = Vector3::new(
        viewpoint[0] - p[0],
        viewpoint[1] - p[1],
        viewpoint[2] - p[2],
    );
    if n.dot(&to_view) < 0.0 {
        n = -n;
    }
    Some([n.x, n.y, n.z])
}

/// Point indices bucketed by the block that contains them (block of the grid cell holding the
/// point). With a reach of at most [`BLOCK`] grid spacings, every point within reach of a
/// block's vertices lies in the block or one of its 26 neighbours.
#[derive(Debug, Default, Clone)]
pub struct Buckets {
    map: rustc_hash::FxHashMap<BlockKey, Vec<u32>>,
}

impl Buckets {
    /// Add points `indices` (positions in `points`).
    pub fn add(&mut self, points: &[[f64; 3]], indices: impl IntoIterator<Item = u32>, h: f64) {
        let bh = h * BLOCK as f64;
        for i in indices {
            let p = points[i as usize];
            let k = [
                (p[0] / bh).floor() as i64,
                (p[1] / bh).floor() as i64,
                (p[2] / bh).floor() as i64,
            ];
            self.map.entry(k).or_default().push(i);
        }
    }

    fn around(&self, key: BlockKey) -> impl Iterator<Item = u32> + '_ {
        (0..27i64).flat_map(move |n| {
            let k = [
                key[0] + n % 3 - 1,
                key[1] + (n / 3) % 3 - 1,
                key[2] + n / 9 - 1,
            ];
            self.map.get(&k).into_iter().flatten().copied()
        })
    }
}

/// Exact nearest candidate per owned vertex of a block by splatting every point within `reach`
/// onto the vertices around it: returns `(squared distance, point index)` per vertex, `(inf,
/// u32::MAX)` where no point is within `reach`. Ties go to the smaller index, so the result does
/// not depend on any tree or bucket order. Requires `reach <= BLOCK * h`.
pub fn splat_nearest(
    points: &[[f64; 3]],
    buckets: &Buckets,
    key: BlockKey,
    h: f64,
    reach: f64,
) -> Vec<(f64, u32)> {
    let b = BLOCK as usize;
    let mut best = vec![(f64::INFINITY, u32::MAX); BLOCK_VERTICES];
    let g0 = [key[0] * BLOCK, key[1] * BLOCK, key[2] * BLOCK];
    let r2 = reach * reach;
    for i in buckets.around(key) {
        let p = points[i as usize];
        let mut lo = [0usize; 3];
        let mut hi = [0usize; 3];
        let mut empty = false;
        for a in 0..3 {
            let (l, u) = crate::grid::vertex_range(p[a], reach, h);
            let l = (l - g0[a]).max(0);
            let u = (u - g0[a]).min(BLOCK - 1);
            if l > u {
                empty = true;
                break;
            }
            lo[a] = l as usize;
            hi[a] = u as usize;
        }
        if empty {
            continue;
        }
        for z in lo[2]..=hi[2] {
            for y in lo[1]..=hi[1] {
                for x in lo[0]..=hi[0] {
                    let g = [g0[0] + x as i64, g0[1] + y as i64, g0[2] + z as i64];
                    let d = dist2(&vertex_position(g, h), &p);
                    if d > r2 {
                        continue;
                    }
                    let slot = &mut best[(z * b + y) * b + x];
                    if d < slot.0 || (d == slot.0 && i < slot.1) {
                        *slot = (d, i);
                    }
                }
            }
        }
    }
    best
}

/// [`sample_signed`] by splatting over the normal-carrying points in `buckets`; ties between
/// equidistant points go to the smaller index.
pub fn sample_signed_splat(
    set: &NormalSet<'_>,
    buckets: &Buckets,
    key: BlockKey,
    h: f64,
    max_distance: f64,
) -> Vec<f32> {
    let b = BLOCK as usize;
    let near = splat_nearest(set.points, buckets, key, h, max_distance);
    let mut out = vec![f32::NAN; BLOCK_VERTICES];
    for z in 0..b {
        for y in 0..b {
            for x in 0..b {
                let (d2, i) = near[local_index(x, y, z)];
                if i == u32::MAX || d2.sqrt() > max_distance {
                    continue;
                }
                if let Some(n) = set.normals[i as usize] {
                    let g = [
                        key[0] * BLOCK + x as i64,
                        key[1] * BLOCK + y as i64,
                        key[2] * BLOCK + z as i64,
                    ];
                    let v = vertex_position(g, h);
                    let p = set.points[i as usize];
                    let f = (v[0] - p[0]) * n[0] + (v[1] - p[1]) * n[1] + (v[2] - p[2]) * n[2];
                    out[local_index(x, y, z)] = f as f32;
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;
    use mb_core::synth::{duplicate_clusters, SplitMix64};

    /// Five clusters of 300 identical points, 200 scattered points and 400 points on the plane
    /// x = 0.55 (many points on one coordinate, and exact distance ties between them).
    fn duplicate_heavy_cloud() -> Vec<[f64; 3]> {
        let mut rng = SplitMix64::new(17);
        let mut pts: Vec<[f64; 3]> = duplicate_clusters(5, 300, 200, 1.5, &mut rng)
            .iter()
            .map(|p| [p.x, p.y, p.z])
            .collect();
        for i in 0..20 {
            for j in 0..20 {
                pts.push([0.55, 0.3 + i as f64 * 0.05, 0.3 + j as f64 * 0.05]);
            }
        }
        pts
    }

    /// Brute force: the smallest (squared distance, index) over `points`.
    fn brute_nearest(points: &[[f64; 3]], v: &[f64; 3]) -> (f64, u32) {
        points
            .iter()
            .enumerate()
            .map(|(i, p)| (dist2(p, v), i as u32))
            .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)))
            .unwrap_or((f64::INFINITY, u32::MAX))
    }

    /// Brute force: the `k` smallest (squared distance, index) within `radius` of point `i`.
    fn brute_knn(points: &[[f64; 3]], i: usize, k: usize, radius: f64) -> Vec<usize> {
        let mut all: Vec<(f64, usize)> = (0..points.len())
            .map(|j| (dist2(&points[j], &points[i]), j))
            .filter(|&(d, _)| d <= radius * radius)
            .collect();
        all.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        all.truncate(k);
        all.into_iter().map(|(_, j)| j).collect()
    }

    #[test]
    fn nearest_queries_match_brute_force_with_duplicates() {
        let pts = duplicate_heavy_cloud();
        let tree = build_tree(&pts).unwrap().unwrap();
        let mut rng = SplitMix64::new(5);
        // Queries at input points (exact duplicates), on the plane's grid and at random places.
        let mut queries: Vec<[f64; 3]> = pts.iter().step_by(11).copied().collect();
        queries.extend((0..300).map(|_| {
            [
                rng.range(-0.2, 1.7),
                rng.range(-0.2, 1.7),
                rng.range(-0.2, 1.7),
            ]
        }));
        queries.extend((0..40).map(|i| [0.3 + i as f64 * 0.025, 0.425, 0.675]));
        for v in &queries {
            let want = brute_nearest(&pts, v);
            assert_eq!(nearest_sqr_dist(&tree, v), want.0, "{v:?}");
            assert_eq!(nearest_lowest_item(&tree, v), want, "{v:?}");
        }
        let single = build_tree(&[[1.0, 2.0, 3.0]]).unwrap().unwrap();
        assert_eq!(nearest_lowest_item(&single, &[1.0, 2.0, 4.0]), (1.0, 0));
        assert!(build_tree(&[]).unwrap().is_none());
    }

    #[test]
    fn canonical_knn_matches_brute_force_with_duplicates() {
        let pts = duplicate_heavy_cloud();
        let tree = build_tree(&pts).unwrap().unwrap();
        for i in (0..pts.len()).step_by(13) {
            for (k, radius) in [(1, 0.1), (10, 0.12), (20, 0.3), (400, 0.5)] {
                assert_eq!(
                    canonical_knn(&tree, &pts, i, k, radius),
                    brute_knn(&pts, i, k, radius),
                    "point {i}, k {k}"
                );
            }
        }
        assert!(canonical_knn(&tree, &pts, 0, 0, 1.0).is_empty());
        // 10,000 identical points: the k lowest indices, whatever the tree's layout.
        let same = vec![[0.5, -1.0, 2.0]; 10_000];
        let tree = build_tree(&same).unwrap().unwrap();
        for i in [0, 4321, 9999] {
            assert_eq!(
                canonical_knn(&tree, &same, i, 20, 0.1),
                (0..20).collect::<Vec<_>>()
            );
        }
        assert_eq!(nearest_lowest_item(&tree, &[0.5, -1.0, 2.5]), (0.25, 0));
    }

    #[test]
    fn both_field_paths_agree_with_brute_force_on_duplicates() {
        let pts = duplicate_heavy_cloud();
        // Coincident points carry different normals (and some none), so the tie rule shows in
        // the signed field's values.
        let normals: Vec<Option<[f64; 3]>> = (0..pts.len())
            .map(|i| match i % 4 {
                0 => None,
                1 => Some([1.0, 0.0, 0.0]),
                2 => Some([0.0, 0.6, 0.8]),
                _ => Some([0.0, 0.0, -1.0]),
            })
            .collect();
        let index: Vec<u32> = (0..pts.len() as u32)
            .filter(|&i| normals[i as usize].is_some())
            .collect();
        let npos: Vec<[f64; 3]> = index.iter().map(|&i| pts[i as usize]).collect();
        let ntree = build_tree(&npos).unwrap().unwrap();
        let tree = build_tree(&pts).unwrap().unwrap();
        let h = 0.1;
        let (band, max_distance) = (0.25, 0.3);
        let mut all = crate::unsigned_splat::ReachBuckets::default();
        all.add(&pts, 0..pts.len() as u32, band, h);
        let mut with_normals = Buckets::default();
        with_normals.add(&pts, index.iter().copied(), h);
        let set = NormalSet {
            tree: Some(&ntree),
            index: &index,
            points: &pts,
            normals: &normals,
        };
        let b = BLOCK as usize;
        for key in [[0i64, 0, 0], [0, 1, 0], [1, 0, 1], [0, 0, 1], [-1, 0, 0]] {
            let unsigned = sample_unsigned(&tree, key, h, band);
            assert_eq!(
                unsigned,
                crate::unsigned_splat::sample_unsigned_splat(&pts, &all, key, h, band)
            );
            let signed = sample_signed(&set, key, h, max_distance);
            let splat = sample_signed_splat(&set, &with_normals, key, h, max_distance);
            assert_eq!(
                signed.iter().map(|f| f.to_bits()).collect::<Vec<_>>(),
                splat.iter().map(|f| f.to_bits()).collect::<Vec<_>>(),
                "block {key:?}"
            );
            for z in 0..b {
                for y in 0..b {
                    for x in 0..b {
                        let g = [
                            key[0] * BLOCK + x as i64,
                            key[1] * BLOCK + y as i64,
                            key[2] * BLOCK + z as i64,
                        ];
                        let v = vertex_position(g, h);
                        let (d2, _) = brute_nearest(&pts, &v);
                        let want = if d2.sqrt() < band {
                            d2.sqrt() as f32
                        } else {
                            f32::INFINITY
                        };
                        assert_eq!(unsigned[local_index(x, y, z)], want);
                        let (d2, j) = brute_nearest(&npos, &v);
                        let got = signed[local_index(x, y, z)];
                        if d2.sqrt() > max_distance {
                            assert!(got.is_nan());
                        } else {
                            let i = index[j as usize] as usize;
                            let (p, n) = (pts[i], normals[i].unwrap());
                            let f =
                                (v[0] - p[0]) * n[0] + (v[1] - p[1]) * n[1] + (v[2] - p[2]) * n[2];
                            assert_eq!(got, f as f32, "vertex {g:?}");
                        }
                    }
                }
            }
        }
    }
}
