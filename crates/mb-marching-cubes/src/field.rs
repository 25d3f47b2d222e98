//! Distance fields sampled at grid vertices: unsigned (distance to the nearest point) and signed
//! (Hoppe et al. 1992: distance to the tangent plane of the nearest point), plus PCA normals.

use std::num::NonZeroUsize;

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use nalgebra::{Matrix3, SymmetricEigen, Vector3};

use crate::grid::{local_index, BlockKey, BLOCK, BLOCK_VERTICES};

/// The k-d tree used throughout (kiddo's immutable tree; items are indices into the slice it was
/// built from).
pub type Tree = ImmutableKdTree<f64, 3>;

/// Build a tree over `points` (`None` when empty).
pub fn build_tree(points: &[[f64; 3]]) -> Option<Tree> {
    if points.is_empty() {
        None
    } else {
        Some(ImmutableKdTree::new_from_slice(points))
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
                let d = tree.nearest_one::<SquaredEuclidean>(&v).distance.sqrt();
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
/// normal-carrying point `p`, NaN (undefined) where `p` is farther than `max_distance`.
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
                let nn = tree.nearest_one::<SquaredEuclidean>(&v);
                let d = nn.distance.sqrt();
                if d <= max_distance {
                    let i = set.index[nn.item as usize] as usize;
                    if let Some(n) = set.normals[i] {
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
    let Some(kk) = NonZeroUsize::new(k + 1) else {
        return Vec::new();
    };
    let mut cand: Vec<(f64, usize)> = tree
        .nearest_n_within::<SquaredEuclidean>(&q, r2, kk, true)
        .into_iter()
        .map(|n| {
            let j = n.item as usize;
            (dist2(&points[j], &q), j)
        })
        .filter(|&(d, _)| d <= r2)
        .collect();
    cand.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    if cand.len() > k && cand[k - 1].0 == cand[k].0 {
        // A tie straddles the k-th place: take every point at or below that distance.
        let cut = cand[k - 1].0;
        cand = tree
            .within_unsorted_exclusive::<SquaredEuclidean>(&q, cut, true)
            .into_iter()
            .map(|n| {
                let j = n.item as usize;
                (dist2(&points[j], &q), j)
            })
            .filter(|&(d, _)| d <= cut)
            .collect();
        cand.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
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

/// [`sample_unsigned`] by splatting (same values, bit for bit).
pub fn sample_unsigned_splat(
    points: &[[f64; 3]],
    buckets: &Buckets,
    key: BlockKey,
    h: f64,
    band: f64,
) -> Vec<f32> {
    splat_nearest(points, buckets, key, h, band)
        .into_iter()
        .map(|(d2, _)| {
            let d = d2.sqrt();
            if d < band {
                d as f32
            } else {
                f32::INFINITY
            }
        })
        .collect()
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
