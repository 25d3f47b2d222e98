//! k-nearest-neighbour queries over the input points (kiddo's immutable k-d tree).
//!
//! Results are canonical: sorted by squared distance, ties broken by point index, and for a query
//! at an input point the point itself comes first. That makes every caller independent of the
//! tree's internal layout (and of the thread that asked).

use std::num::NonZeroUsize;

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use nalgebra::Point3;
use rayon::prelude::*;

/// Largest [`NeighborTable`] built up front (bytes): 512 MiB, i.e. about 1.3 million points at
/// k = 100. Larger clouds fall back to lists computed ahead of the front in bounded batches.
pub const TABLE_BUDGET_BYTES: usize = 512 << 20;

/// Queries per parallel task when filling a [`NeighborTable`] (consecutive points, so the
/// radius hint of one query suits the next).
const TABLE_CHUNK: usize = 256;

/// Factor from the last k-th squared distance to the next query's search radius (squared).
const HINT_GROWTH: f64 = 1.44;

/// Squared distance computed exactly as kiddo's `SquaredEuclidean` does (same operation order,
/// so the value is bit-identical to the one a tree query reports).
#[inline]
fn kiddo_sqr_dist(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    let (dx, dy, dz) = (a[0] - b[0], a[1] - b[1], a[2] - b[2]);
    0.0 + dx * dx + dy * dy + dz * dz
}

/// The `k` nearest neighbours of every input point, computed once in parallel and stored as
/// indices only (4 bytes per entry; distances are recomputed on read, bit-identically).
///
/// Row `i` is [`NeighborIndex::knn_of_point`]`(i, k)`; because that order is canonical, its
/// first `j` entries are the `j` nearest neighbours for every `j <= k`, so one table serves the
/// normals (k = 20) and the triangulation (k = 100).
pub struct NeighborTable {
    k: usize,
    /// Row of each point (rows are in Z-order, so consecutive queries are spatial neighbours
    /// and the radius hint carried from one to the next fits).
    row_of: Vec<u32>,
    indices: Vec<u32>,
}

impl NeighborTable {
    /// Fill the table for all points of `index` (parallel over chunks of points in Z-order).
    /// `None` when it would exceed `budget_bytes` (the caller then queries on demand).
    pub fn build(index: &NeighborIndex, k: usize, budget_bytes: usize) -> Option<Self> {
        let n = index.len();
        let k = k.min(n);
        let bytes = n
            .checked_mul(k)?
            .checked_add(2 * n)?
            .checked_mul(std::mem::size_of::<u32>())?;
        if k == 0 || bytes > budget_bytes {
            return None;
        }
        let order = z_order(&index.points_in_world);
        let mut row_of = vec![0u32; n];
        for (row, &p) in order.iter().enumerate() {
            row_of[p as usize] = row as u32;
        }
        let mut indices = vec![0u32; n * k];
        indices
            .par_chunks_mut(k * TABLE_CHUNK)
            .zip(order.par_chunks(TABLE_CHUNK))
            .for_each(|(rows, queries)| {
                let mut buf = Vec::with_capacity(2 * k);
                let mut hint = f64::INFINITY;
                for (row, &q) in rows.chunks_mut(k).zip(queries) {
                    index.knn_of_point_hinted(q, k, &mut buf, &mut hint);
                    for (dst, nb) in row.iter_mut().zip(&buf) {
                        *dst = nb.index;
                    }
                }
            });
        Some(Self { k, row_of, indices })
    }

    /// Neighbours per row.
    pub fn k(&self) -> usize {
        self.k
    }

    /// The first `k` (at most [`NeighborTable::k`]) neighbours of point `query` with their
    /// squared distances, into `out`: identical to `index.knn_of_point(query, k, out)`.
    pub fn neighbors(&self, index: &NeighborIndex, query: u32, k: usize, out: &mut Vec<Neighbor>) {
        out.clear();
        let k = k.min(self.k);
        let start = self.row_of[query as usize] as usize * self.k;
        let q = &index.points_in_world[query as usize];
        out.extend(self.indices[start..start + k].iter().map(|&i| Neighbor {
            index: i,
            sqr_dist: kiddo_sqr_dist(q, &index.points_in_world[i as usize]),
        }));
    }
}

/// One neighbour: index into the input points and squared distance in m².
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Neighbor {
    /// Index of the neighbouring point.
    pub index: u32,
    /// Squared Euclidean distance to the query, m².
    pub sqr_dist: f64,
}

/// A k-d tree over a fixed set of points in the world frame.
pub struct NeighborIndex {
    tree: ImmutableKdTree<f64, 3>,
    points_in_world: Vec<[f64; 3]>,
    /// Squared radius expected to hold one point on average (largest bounding-box face).
    area_per_point: f64,
}

impl NeighborIndex {
    /// Build the tree (sequential, O(n log n)).
    pub fn new(points_in_world: &[Point3<f64>]) -> Self {
        let points_in_world: Vec<[f64; 3]> =
            points_in_world.iter().map(|p| [p.x, p.y, p.z]).collect();
        let tree = ImmutableKdTree::new_from_slice(&points_in_world);
        let (mut lo, mut hi) = ([f64::MAX; 3], [f64::MIN; 3]);
        for p in &points_in_world {
            for i in 0..3 {
                lo[i] = lo[i].min(p[i]);
                hi[i] = hi[i].max(p[i]);
            }
        }
        let mut e: Vec<f64> = (0..3).map(|i| (hi[i] - lo[i]).max(1e-9)).collect();
        e.sort_by(f64::total_cmp);
        let area_per_point = e[1] * e[2] / points_in_world.len().max(1) as f64;
        Self {
            tree,
            points_in_world,
            area_per_point,
        }
    }

    /// Number of indexed points.
    pub fn len(&self) -> usize {
        self.points_in_world.len()
    }

    /// True when no point is indexed.
    pub fn is_empty(&self) -> bool {
        self.points_in_world.is_empty()
    }

    /// The `k` nearest neighbours of input point `query` (the point itself included, first),
    /// written into `out` in canonical order.
    pub fn knn_of_point(&self, query: u32, k: usize, out: &mut Vec<Neighbor>) {
        let mut hint = f64::INFINITY;
        self.knn_of_point_hinted(query, k, out, &mut hint);
    }

    /// As [`NeighborIndex::knn_of_point`], with a search-radius hint that only changes speed:
    /// the query first looks within `hint` (squared metres) and falls back to an unbounded
    /// search when fewer than `k` points lie there, so the result is always the exact k nearest.
    /// On return `hint` holds a bound suited to a nearby query (1.5² × the k-th distance).
    pub fn knn_of_point_hinted(
        &self,
        query: u32,
        k: usize,
        out: &mut Vec<Neighbor>,
        hint: &mut f64,
    ) {
        out.clear();
        let k = k.min(self.len());
        if k == 0 {
            return;
        }
        let q = self.points_in_world[query as usize];
        // A range query (no heap) over a radius expected to hold a few more than k points, grown
        // until it holds k; then an exact selection of the k nearest. Same result as a kNN query.
        let mut r2 = if hint.is_finite() && *hint > 0.0 {
            *hint
        } else {
            self.initial_hint(k)
        };
        loop {
            let found = self.tree.within_unsorted::<SquaredEuclidean>(&q, r2);
            if found.len() >= k || found.len() == self.len() {
                out.extend(found.into_iter().map(|n| Neighbor {
                    index: n.item as u32,
                    sqr_dist: n.distance,
                }));
                break;
            }
            r2 *= 4.0;
        }
        // Canonical order by integer keys: squared distances are non-negative, so their bit
        // patterns order like the values (`total_cmp`), and ties go by index.
        let key = |n: &Neighbor| (n.sqr_dist.to_bits(), n.index);
        if out.len() > k {
            out.select_nth_unstable_by_key(k - 1, key);
            out.truncate(k);
        }
        out.sort_unstable_by_key(key);
        let kth = out.last().map_or(0.0, |n| n.sqr_dist);
        // 1.2² × the k-th distance: usually enough for the next (nearby) query.
        *hint = if kth > 0.0 { kth * HINT_GROWTH } else { r2 };
        // The query itself first (callers rely on entry 0 being the point itself), the rest in
        // (distance, index) order; if more than k points coincide with the query and the
        // selection left it out, it replaces the last one.
        match out.iter().position(|n| n.index == query) {
            Some(0) => {}
            Some(pos) => out[..=pos].rotate_right(1),
            None => {
                out.pop();
                out.insert(
                    0,
                    Neighbor {
                        index: query,
                        sqr_dist: 0.0,
                    },
                );
            }
        }
    }

    /// A first radius guess (squared) for k neighbours on a surface-like cloud.
    fn initial_hint(&self, k: usize) -> f64 {
        (self.area_per_point * k as f64 / std::f64::consts::PI).max(1e-18)
    }

    /// The `k` nearest neighbours of an arbitrary location, canonical order.
    pub fn knn(&self, query_in_world: &Point3<f64>, k: usize) -> Vec<Neighbor> {
        let Some(k) = NonZeroUsize::new(k.min(self.len())) else {
            return Vec::new();
        };
        let mut out: Vec<Neighbor> = self
            .tree
            .nearest_n::<SquaredEuclidean>(
                &[query_in_world.x, query_in_world.y, query_in_world.z],
                k,
            )
            .into_iter()
            .map(|n| Neighbor {
                index: n.item as u32,
                sqr_dist: n.distance,
            })
            .collect();
        canonicalise(&mut out, u32::MAX);
        out
    }
}

/// Sort by (distance, index) and move `query` (if present) to the front.
fn canonicalise(out: &mut [Neighbor], query: u32) {
    out.sort_unstable_by(|a, b| {
        (a.index != query)
            .cmp(&(b.index != query))
            .then(a.sqr_dist.total_cmp(&b.sqr_dist))
            .then(a.index.cmp(&b.index))
    });
}

/// Point indices sorted by their Morton (Z-order) code on a 2^21 grid over the bounding box
/// (ties by index): a cheap locality-preserving order for batched queries.
fn z_order(points: &[[f64; 3]]) -> Vec<u32> {
    let (mut lo, mut hi) = ([f64::MAX; 3], [f64::MIN; 3]);
    for p in points {
        for i in 0..3 {
            lo[i] = lo[i].min(p[i]);
            hi[i] = hi[i].max(p[i]);
        }
    }
    let scale: Vec<f64> = (0..3)
        .map(|i| {
            let e = hi[i] - lo[i];
            if e > 0.0 {
                ((1u64 << 21) - 1) as f64 / e
            } else {
                0.0
            }
        })
        .collect();
    // Spread the low 21 bits of `v` to every third bit.
    fn spread(v: u64) -> u64 {
        let mut x = v & 0x1f_ffff;
        x = (x | x << 32) & 0x1f_0000_0000_ffff;
        x = (x | x << 16) & 0x1f_0000_ff00_00ff;
        x = (x | x << 8) & 0x100f_00f0_0f00_f00f;
        x = (x | x << 4) & 0x10c3_0c30_c30c_30c3;
        x = (x | x << 2) & 0x1249_2492_4924_9249;
        x
    }
    let mut keyed: Vec<(u64, u32)> = points
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let c = |a: usize| ((p[a] - lo[a]) * scale[a]) as u64;
            (
                spread(c(0)) | spread(c(1)) << 1 | spread(c(2)) << 2,
                i as u32,
            )
        })
        .collect();
    keyed.par_sort_unstable();
    keyed.into_iter().map(|(_, i)| i).collect()
}

/// Brute-force oracle with the same ordering contract (for tests).
pub fn brute_force_knn(points: &[Point3<f64>], query: u32, k: usize) -> Vec<Neighbor> {
    let q = points[query as usize];
    let mut all: Vec<Neighbor> = points
        .iter()
        .enumerate()
        .map(|(i, p)| Neighbor {
            index: i as u32,
            sqr_dist: (p - q).norm_squared(),
        })
        .collect();
    canonicalise(&mut all, query);
    all.truncate(k);
    all
}
