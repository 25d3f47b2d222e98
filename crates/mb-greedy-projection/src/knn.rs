//! Exact k-nearest-neighbour queries over the input points.
//!
//! A query is a range query (radius from the previous query's k-th distance, grown until it
//! holds k points) on a uniform grid ([`Grid`]: cells about half the typical k = 100 radius,
//! points stored contiguously per row of cells, each row scanned only along the ball's chord),
//! then an exact selection by a counting sort on squared distance. Where the ball would span
//! too many grid rows (sparse parts of uneven scans) the query goes to kiddo's immutable k-d
//! tree instead (built on first need; it takes any number of coincident points). About 2.5–4 µs per k = 100 query on the jittered planes
//! (kiddo range queries alone took 6–14 µs).
//!
//! Results are canonical: sorted by squared distance (computed here on both paths, so the k-d
//! tree's own arithmetic never decides an order), ties broken by point index, and for a query
//! at an input point the point itself comes first. That makes every caller independent of the index's layout, of which structure
//! answered, and of the thread that asked; [`brute_force_knn`] is the test oracle.

use std::sync::OnceLock;

use kiddo::leaf_strategies::FlatVec;
use kiddo::{Eytzinger, KdTree, SquaredEuclidean};
use nalgebra::Point3;
use rayon::prelude::*;

/// Largest [`NeighborTable`] built up front (bytes): 512 MiB, i.e. about 1.3 million points at
/// k = 100. Larger clouds fall back to lists computed ahead of the front in bounded batches.
pub const TABLE_BUDGET_BYTES: usize = 512 << 20;

/// Queries per parallel task when filling a [`NeighborTable`] (consecutive points, so the
/// radius hint of one query suits the next).
const TABLE_CHUNK: usize = 256;

/// Factor from the last k-th squared distance to the next query's search radius (squared).
const HINT_GROWTH: f64 = 1.3;

/// Squared distance, summed in x, y, z order (as kiddo's `SquaredEuclidean` sums it). Both the
/// grid and the k-d tree path compute every distance with it, so no neighbour order depends on
/// which structure answered.
#[inline]
fn squared_distance(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    let (dx, dy, dz) = (a[0] - b[0], a[1] - b[1], a[2] - b[2]);
    dx * dx + dy * dy + dz * dz
}

/// The k-d tree for queries in sparse parts: kiddo's immutable tree with flat per-axis leaf
/// columns (`FlatVec`), which answers these radius queries faster here than the default
/// `ImmutableKdTree` layout (tiled leaf arenas); like it, it takes any number of coincident
/// points.
type SparseTree = KdTree<f64, u32, Eytzinger, FlatVec<f64, u32, 3, 32>, 3, 32>;

/// Relative slack on the k-d tree's search radius, so that a point the tree's own rounding
/// puts just outside `r2` is still seen and then judged by [`squared_distance`].
const TREE_RADIUS_SLACK: f64 = 1e-9;

/// The `k` nearest neighbours of every input point, stored as indices only (4 bytes per entry;
/// distances are recomputed on read, bit-identically), in chunks of `TABLE_CHUNK` (256) rows
/// that are filled either all at once in parallel ([`NeighborTable::build`]) or on first use
/// and by a helper thread running ahead ([`NeighborTable::lazy`], [`NeighborTable::ensure_chunk`]).
///
/// Row `i` is [`NeighborIndex::knn_of_point`]`(i, k)`; because that order is canonical, its
/// first `j` entries are the `j` nearest neighbours for every `j <= k`, so one table serves the
/// normals (k = 20) and the triangulation (k = 100), and it does not matter which thread filled
/// a chunk.
pub struct NeighborTable {
    k: usize,
    /// Row of each point (rows are in Z-order, so consecutive queries are spatial neighbours
    /// and the radius hint carried from one to the next fits).
    row_of: Vec<u32>,
    /// Point of each row.
    order: Vec<u32>,
    /// `k` · `TABLE_CHUNK` indices per chunk (fewer in the last).
    chunks: Vec<OnceLock<Box<[u32]>>>,
}

impl NeighborTable {
    /// Fill the table for all points of `index` (parallel over chunks of points in Z-order).
    /// `None` when it would exceed `budget_bytes` (the caller then queries on demand).
    pub fn build(index: &NeighborIndex, k: usize, budget_bytes: usize) -> Option<Self> {
        let table = Self::lazy(index, k, budget_bytes)?;
        (0..table.chunks.len()).into_par_iter().for_each(|c| {
            table.chunk(index, c);
        });
        Some(table)
    }

    /// An empty table whose chunks are filled on first use ([`NeighborTable::neighbors`]) or by
    /// [`NeighborTable::ensure_chunk`]. `None` when it would exceed `budget_bytes`.
    pub fn lazy(index: &NeighborIndex, k: usize, budget_bytes: usize) -> Option<Self> {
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
        let chunks = (0..n.div_ceil(TABLE_CHUNK))
            .map(|_| OnceLock::new())
            .collect();
        Some(Self {
            k,
            row_of,
            order,
            chunks,
        })
    }

    /// Number of chunks.
    pub fn chunk_count(&self) -> usize {
        self.chunks.len()
    }

    /// The chunk holding the row of point `p`.
    pub fn chunk_of(&self, p: u32) -> usize {
        self.row_of[p as usize] as usize / TABLE_CHUNK
    }

    /// Fill chunk `c` (out of [`NeighborTable::chunk_count`]) unless it is filled already.
    pub fn ensure_chunk(&self, index: &NeighborIndex, c: usize) {
        if c < self.chunks.len() {
            self.chunk(index, c);
        }
    }

    /// Whether chunk `c` is filled.
    pub fn is_filled(&self, c: usize) -> bool {
        self.chunks.get(c).is_some_and(|x| x.get().is_some())
    }

    /// As [`NeighborTable::neighbors`] if the chunk holding the row of `query` is filled
    /// already; `false` (and `out` empty) otherwise.
    pub fn try_neighbors(
        &self,
        index: &NeighborIndex,
        query: u32,
        k: usize,
        out: &mut Vec<Neighbor>,
    ) -> bool {
        out.clear();
        let row = self.row_of[query as usize] as usize;
        let Some(chunk) = self.chunks[row / TABLE_CHUNK].get() else {
            return false;
        };
        self.read_row(index, chunk, row, query, k, out);
        true
    }

    fn read_row(
        &self,
        index: &NeighborIndex,
        chunk: &[u32],
        row: usize,
        query: u32,
        k: usize,
        out: &mut Vec<Neighbor>,
    ) {
        let k = k.min(self.k);
        let start = (row % TABLE_CHUNK) * self.k;
        let q = &index.points_in_world[query as usize];
        out.extend(chunk[start..start + k].iter().map(|&i| Neighbor {
            index: i,
            sqr_dist: squared_distance(q, &index.points_in_world[i as usize]),
        }));
    }

    /// Chunk `c`, computed now if nobody has yet (if another thread is computing it, waits).
    fn chunk(&self, index: &NeighborIndex, c: usize) -> &[u32] {
        self.chunks[c].get_or_init(|| {
            let k = self.k;
            let queries =
                &self.order[c * TABLE_CHUNK..((c + 1) * TABLE_CHUNK).min(self.order.len())];
            let mut rows = vec![0u32; queries.len() * k];
            let mut buf = Vec::with_capacity(2 * k);
            let mut hint = f64::INFINITY;
            for (row, &q) in rows.chunks_mut(k).zip(queries) {
                index.knn_of_point_hinted(q, k, &mut buf, &mut hint);
                for (dst, nb) in row.iter_mut().zip(&buf) {
                    *dst = nb.index;
                }
            }
            rows.into_boxed_slice()
        })
    }

    /// Neighbours per row.
    pub fn k(&self) -> usize {
        self.k
    }

    /// The first `k` (at most [`NeighborTable::k`]) neighbours of point `query` with their
    /// squared distances, into `out`: identical to `index.knn_of_point(query, k, out)`.
    pub fn neighbors(&self, index: &NeighborIndex, query: u32, k: usize, out: &mut Vec<Neighbor>) {
        out.clear();
        let row = self.row_of[query as usize] as usize;
        let chunk = self.chunk(index, row / TABLE_CHUNK);
        self.read_row(index, chunk, row, query, k, out);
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

/// An exact nearest-neighbour index over a fixed set of points in the world frame: a uniform
/// grid of cubic cells ([`Grid`]) sized from the point density, so a k-nearest query scans a
/// few contiguous runs of points.
pub struct NeighborIndex {
    points_in_world: Vec<[f64; 3]>,
    grid: Grid,
    /// k-d tree for queries in sparse parts (built on first need; `None` when it cannot be
    /// built, and those queries scan every point).
    tree: OnceLock<Option<SparseTree>>,
}

thread_local! {
    /// Per-thread scratch of packed (squared distance bits, index) keys.
    static SCRATCH: std::cell::RefCell<(Vec<u128>, Vec<u128>, Vec<u32>)> =
        const { std::cell::RefCell::new((Vec::new(), Vec::new(), Vec::new())) };
}

/// Neighbours wanted in the ball of radius [`CELLS_PER_RADIUS`] cells, when sizing the grid.
const GRID_TARGET_K: f64 = 100.0;
/// Radius of the ball holding [`GRID_TARGET_K`] neighbours, in cells.
const CELLS_PER_RADIUS: f64 = 2.0;

impl NeighborIndex {
    /// Build the index (O(n log n); the sort is parallel).
    pub fn new(points_in_world: &[Point3<f64>]) -> Self {
        let points_in_world: Vec<[f64; 3]> =
            points_in_world.iter().map(|p| [p.x, p.y, p.z]).collect();
        let grid = Grid::new(&points_in_world);
        Self {
            points_in_world,
            grid,
            tree: OnceLock::new(),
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
    /// the query first looks within `hint` (squared metres) and grows the radius while fewer
    /// than `k` points lie within it, so the result is always the exact k nearest.
    /// On return `hint` holds a bound suited to a nearby query (1.3 × the k-th squared distance).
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
        self.k_nearest(&q, k, out, hint);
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

    /// The exact `k` (at most the point count, at least 1) nearest neighbours of `q` in
    /// (squared distance, index) order into `out`, starting from radius² `hint`.
    fn k_nearest(&self, q: &[f64; 3], k: usize, out: &mut Vec<Neighbor>, hint: &mut f64) {
        SCRATCH.with(|cell| match cell.try_borrow_mut() {
            Ok(mut scratch) => {
                let (keys, tmp, counts) = &mut *scratch;
                self.k_nearest_in(q, k, out, hint, keys, tmp, counts);
            }
            // Only if a query ever ran inside another on this thread: fresh buffers.
            Err(_) => {
                let (mut keys, mut tmp, mut counts) = (Vec::new(), Vec::new(), Vec::new());
                self.k_nearest_in(q, k, out, hint, &mut keys, &mut tmp, &mut counts);
            }
        });
    }

    /// [`NeighborIndex::k_nearest`] with the given scratch buffers.
    #[allow(clippy::too_many_arguments)]
    fn k_nearest_in(
        &self,
        q: &[f64; 3],
        k: usize,
        out: &mut Vec<Neighbor>,
        hint: &mut f64,
        keys: &mut Vec<u128>,
        tmp: &mut Vec<u128>,
        counts: &mut Vec<u32>,
    ) {
        // A range query over a radius expected to hold a few more than k points, grown
        // until it holds k; then an exact selection of the k nearest by integer keys:
        // squared distances are non-negative, so their bit patterns order like the values
        // (`total_cmp`), and ties go by index.
        let mut r2 = if hint.is_finite() && *hint > 0.0 {
            *hint
        } else {
            self.initial_hint(k)
        };
        loop {
            keys.clear();
            if !self.grid.within(q, r2, keys) {
                // A sparse part: the ball spans too many grid rows; ask the tree.
                self.tree_within(q, r2, keys);
            }
            if keys.len() >= k || keys.len() == self.len() || !r2.is_finite() {
                break;
            }
            r2 *= 2.0;
        }
        let k = k.min(keys.len());
        if k == 0 {
            return;
        }
        sort_smallest(keys, tmp, counts, k, r2);
        out.extend(keys.iter().map(|&key| Neighbor {
            index: key as u32,
            sqr_dist: f64::from_bits((key >> 32) as u64),
        }));
        let kth = out.last().map_or(0.0, |n| n.sqr_dist);
        // 1.3 × the k-th squared distance: usually enough for the next (nearby) query.
        *hint = if kth > 0.0 { kth * HINT_GROWTH } else { r2 };
    }

    /// As [`Grid::within`] by the k-d tree (built on first use), for balls spanning many grid
    /// rows. Every point the tree reports is judged by [`squared_distance`] against `r2` itself.
    fn tree_within(&self, q: &[f64; 3], r2: f64, out: &mut Vec<u128>) {
        // Serial construction: the tree may be built inside a rayon task while other tasks
        // wait on this cell, and a parallel build could run one of them on this thread.
        let tree = self.tree.get_or_init(|| {
            SparseTree::builder()
                .with_serial_construction()
                .build_from_slice(&self.points_in_world)
                .ok()
        });
        let mut push = |i: u32, p: &[f64; 3]| {
            let d = squared_distance(q, p);
            if d <= r2 {
                out.push((d.to_bits() as u128) << 32 | i as u128);
            }
        };
        match tree {
            // With the points as stored in the leaves (already in cache), not looked up.
            Some(tree) => tree
                .query(q)
                .within::<SquaredEuclidean<f64>>(r2 * (1.0 + TREE_RADIUS_SLACK))
                .unsorted()
                .with_points()
                .visit(|n| push(n.item, &n.point)),
            // Only past u32::MAX points, which the mesher refuses before building the index.
            None => {
                for (i, p) in self.points_in_world.iter().enumerate() {
                    push(i as u32, p);
                }
            }
        }
    }

    /// A first radius guess (squared) for k neighbours on a surface-like cloud.
    fn initial_hint(&self, k: usize) -> f64 {
        let r = CELLS_PER_RADIUS * self.grid.h;
        (r * r * k as f64 / GRID_TARGET_K).max(1e-18)
    }

    /// The `k` nearest neighbours of an arbitrary location, canonical order.
    pub fn knn(&self, query_in_world: &Point3<f64>, k: usize) -> Vec<Neighbor> {
        let mut out = Vec::new();
        let k = k.min(self.len());
        if k > 0 {
            let mut hint = f64::INFINITY;
            let q = [query_in_world.x, query_in_world.y, query_in_world.z];
            self.k_nearest(&q, k, &mut out, &mut hint);
        }
        out
    }
}

/// A uniform grid of cubic cells over the points: points sorted by (row, cell, index), where a
/// row is the run of cells along grid axis 0 (the longest extent) at one position on axes 1
/// and 2; a range query visits the rows its ball touches and scans, per row, the one
/// contiguous run of points whose cells meet the ball's chord there.
pub struct Grid {
    /// Cell edge, m.
    h: f64,
    inv_h: f64,
    lo: [f64; 3],
    /// Cells per grid axis (each at most 2^20; `dims[1] · dims[2]` at most about 8 per point).
    dims: [u64; 3],
    /// World axis of grid axes 0, 1 and 2.
    axes: [usize; 3],
    /// Point positions in grid order.
    pos: Vec<[f64; 3]>,
    /// Input index of each point in grid order.
    idx: Vec<u32>,
    /// Per non-empty cell (grid order): its cell along axis 0.
    cell_x: Vec<u32>,
    /// Per non-empty cell: first point (grid order); one extra entry at the end.
    cell_start: Vec<u32>,
    /// Per row (`c2 · dims[1] + c1`): its first non-empty cell; one extra entry at the end.
    row_first: Vec<u32>,
}

/// Largest cell count per axis.
const MAX_CELLS_PER_AXIS: f64 = (1u64 << 20) as f64;

/// Rows a query box may span before the query goes to the k-d tree instead.
const MAX_ROWS_PER_QUERY: u64 = 400;

impl Grid {
    /// Build the grid, sizing cells so that about 100 neighbours lie within 2 cells of a
    /// typical point (density estimated from the occupancy of
    /// a trial grid, weighted by points, so dense parts of uneven scans decide).
    pub fn new(points: &[[f64; 3]]) -> Self {
        let n = points.len();
        let (mut lo, mut hi) = ([f64::MAX; 3], [f64::MIN; 3]);
        for p in points {
            for i in 0..3 {
                lo[i] = lo[i].min(p[i]);
                hi[i] = hi[i].max(p[i]);
            }
        }
        if n == 0 {
            lo = [0.0; 3];
            hi = [0.0; 3];
        }
        let ext = [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]];
        let mut axes = [0usize, 1, 2];
        axes.sort_by(|&a, &b| ext[b].total_cmp(&ext[a]));
        let e = axes.map(|a| ext[a]);
        let min_h = (e[0] / MAX_CELLS_PER_AXIS)
            // At most about 8 rows per point.
            .max((e[1] * e[2] / (8.0 * n.max(1) as f64)).sqrt())
            .max(f64::MIN_POSITIVE);
        let area_per_point = e[0].max(1e-9) * e[1].max(1e-9) / n.max(1) as f64;
        // A first guess assuming a surface filling the largest bounding-box face, then up to
        // three refinements from the measured occupancy.
        let per_cell = GRID_TARGET_K / (std::f64::consts::PI * CELLS_PER_RADIUS * CELLS_PER_RADIUS);
        let mut h = (area_per_point * per_cell).sqrt().max(min_h);
        let mut keyed = Self::keyed(points, lo, h, axes);
        for _ in 0..3 {
            // Point-weighted mean occupancy of a point's cell.
            let mut sum_sq = 0.0f64;
            let mut run = 0usize;
            for (i, k) in keyed.iter().enumerate() {
                run += 1;
                if keyed.get(i + 1).is_none_or(|next| next.0 != k.0) {
                    sum_sq += (run * run) as f64;
                    run = 0;
                }
            }
            let occupancy = sum_sq / n.max(1) as f64;
            // On a surface, occupancy ∝ h²: scale h to reach `per_cell`.
            let new_h = (h * (per_cell / occupancy.max(1e-9)).sqrt()).max(min_h);
            if !(new_h.is_finite() && new_h > 0.0) || (new_h / h - 1.0).abs() < 0.5 {
                break;
            }
            h = new_h;
            keyed = Self::keyed(points, lo, h, axes);
        }
        let inv_h = 1.0 / h;
        let dims = axes.map(|a| ((ext[a] * inv_h) as u64 + 1).min(1 << 20));
        let n_rows = (dims[1] * dims[2]) as usize;
        let mut pos = Vec::with_capacity(n);
        let mut idx = Vec::with_capacity(n);
        let mut cell_x = Vec::new();
        let mut cell_start = Vec::new();
        let mut row_first = vec![0u32; n_rows + 1];
        let mut last_key = u64::MAX;
        for (j, &(key, i)) in keyed.iter().enumerate() {
            if key != last_key {
                let row = ((key >> 40) * dims[1] + ((key >> 20) & 0xf_ffff)) as usize;
                // Cells per row, turned into first cells below.
                row_first[row + 1] += 1;
                cell_x.push((key & 0xf_ffff) as u32);
                cell_start.push(j as u32);
                last_key = key;
            }
            pos.push(points[i as usize]);
            idx.push(i);
        }
        cell_start.push(n as u32);
        for r in 0..n_rows {
            row_first[r + 1] += row_first[r];
        }
        Self {
            h,
            inv_h,
            lo,
            dims,
            axes,
            pos,
            idx,
            cell_x,
            cell_start,
            row_first,
        }
    }

    /// (cell key, point index) for every point, sorted.
    fn keyed(points: &[[f64; 3]], lo: [f64; 3], h: f64, axes: [usize; 3]) -> Vec<(u64, u32)> {
        let inv_h = 1.0 / h;
        let cap = (1u64 << 20) - 1;
        let mut keyed: Vec<(u64, u32)> = points
            .par_iter()
            .enumerate()
            .map(|(i, p)| {
                let c = |a: usize| (((p[axes[a]] - lo[axes[a]]) * inv_h) as u64).min(cap);
                ((c(2) << 20 | c(1)) << 20 | c(0), i as u32)
            })
            .collect();
        keyed.par_sort_unstable();
        keyed
    }

    /// Cell range `[lo, hi]` along grid axis `a` of the interval `[x - r, x + r]` (clamped).
    #[inline]
    fn span(&self, a: usize, x: f64, r: f64) -> (u64, u64) {
        let last = self.dims[a] - 1;
        let lo = self.lo[self.axes[a]];
        let c = |v: f64| (((v - lo) * self.inv_h).max(0.0) as u64).min(last);
        (c(x - r), c(x + r))
    }

    /// Distance from `x` to the slab of cell `c` along grid axis `a` (0 inside).
    #[inline]
    fn slab_gap(&self, a: usize, x: f64, c: u64) -> f64 {
        let lo = self.lo[self.axes[a]] + c as f64 * self.h;
        (lo - x).max(x - (lo + self.h)).max(0.0)
    }

    /// Push the packed key `(squared distance bits) << 32 | index` of every point within
    /// squared distance `r2` of `q` (squared distances by [`squared_distance`]); `false` (and
    /// nothing pushed) when the ball spans more than 400 rows (`MAX_ROWS_PER_QUERY`).
    pub fn within(&self, q: &[f64; 3], r2: f64, out: &mut Vec<u128>) -> bool {
        if self.pos.is_empty() {
            return true;
        }
        let qa = self.axes.map(|a| q[a]);
        // A little slack so that rounding in the box never drops a point the exact test keeps.
        let r = r2.sqrt() * (1.0 + 1e-9) + 1e-12 * (q[0].abs() + q[1].abs() + q[2].abs() + 1.0);
        let slack = r * 1e-6;
        let (y0, y1) = self.span(1, qa[1], r);
        let (z0, z1) = self.span(2, qa[2], r);
        if (y1 - y0 + 1) * (z1 - z0 + 1) > MAX_ROWS_PER_QUERY {
            return false;
        }
        let rr = r * r;
        for z in z0..=z1 {
            let gz = self.slab_gap(2, qa[2], z);
            let rem_z = rr - gz * gz;
            if rem_z < 0.0 {
                continue;
            }
            for y in y0..=y1 {
                let gy = self.slab_gap(1, qa[1], y);
                let rem = rem_z - gy * gy;
                if rem < 0.0 {
                    continue;
                }
                let row = (z * self.dims[1] + y) as usize;
                let (a, b) = (
                    self.row_first[row] as usize,
                    self.row_first[row + 1] as usize,
                );
                if a == b {
                    continue;
                }
                let half = rem.sqrt() + slack;
                let (x0, x1) = self.span(0, qa[0], half);
                let (x0, x1) = (x0 as u32, x1 as u32);
                let cells = &self.cell_x[a..b];
                let c0 = a + cells.partition_point(|&c| c < x0);
                let c1 = a + cells.partition_point(|&c| c <= x1);
                if c0 >= c1 {
                    continue;
                }
                let (s, e) = (self.cell_start[c0] as usize, self.cell_start[c1] as usize);
                for (p, &i) in self.pos[s..e].iter().zip(&self.idx[s..e]) {
                    let d = squared_distance(q, p);
                    if d <= r2 {
                        out.push((d.to_bits() as u128) << 32 | i as u128);
                    }
                }
            }
        }
        true
    }
}

/// Leave the `k` smallest of `keys` (packed `(squared distance bits) << 32 | index`, all
/// distances at most `r2`), sorted, in `keys`: a counting sort on buckets linear in the squared
/// distance (about uniform for points on a surface, so buckets hold one or two keys; monotone,
/// so bucket order agrees with key order), then an insertion sort that only fixes the order
/// within buckets. `tmp` and `counts` are scratch.
fn sort_smallest(
    keys: &mut Vec<u128>,
    tmp: &mut Vec<u128>,
    counts: &mut Vec<u32>,
    k: usize,
    r2: f64,
) {
    let m = keys.len();
    if m <= 32 || !(r2.is_finite() && r2 > 0.0) {
        if m > k {
            keys.select_nth_unstable(k - 1);
            keys.truncate(k);
        }
        keys.sort_unstable();
        return;
    }
    let nb = m;
    let scale = nb as f64 / r2;
    let bucket = |key: u128| {
        let d = f64::from_bits((key >> 32) as u64);
        ((d * scale) as usize).min(nb - 1)
    };
    counts.clear();
    counts.resize(nb + 1, 0);
    for &key in keys.iter() {
        counts[bucket(key) + 1] += 1;
    }
    for b in 0..nb {
        counts[b + 1] += counts[b];
    }
    // counts[b]..counts[b + 1] is bucket b; buckets after the one holding the k-th key go.
    let last = (0..nb)
        .find(|&b| counts[b + 1] as usize >= k)
        .unwrap_or(nb - 1);
    tmp.clear();
    tmp.resize(counts[last + 1] as usize, 0);
    for &key in keys.iter() {
        let b = bucket(key);
        if b <= last {
            tmp[counts[b] as usize] = key;
            counts[b] += 1;
        }
    }
    for i in 1..tmp.len() {
        let x = tmp[i];
        let mut j = i;
        while j > 0 && tmp[j - 1] > x {
            tmp[j] = tmp[j - 1];
            j -= 1;
        }
        tmp[j] = x;
    }
    tmp.truncate(k);
    std::mem::swap(keys, tmp);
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
    use mb_core::order::morton_spread21 as spread;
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

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;
    use mb_core::synth::{duplicate_clusters, SplitMix64};

    #[test]
    fn neighbours_match_brute_force_with_duplicate_clusters() {
        // Five clusters of 600 identical points and 400 points scattered over 100 m (the grid is
        // sized for the clusters, so queries there go to the k-d tree), and 400 points on the
        // plane x = 3.
        let mut rng = SplitMix64::new(8);
        let mut pts = duplicate_clusters(5, 600, 400, 100.0, &mut rng);
        for i in 0..20 {
            for j in 0..20 {
                pts.push(Point3::new(3.0, i as f64 * 0.05, j as f64 * 0.05));
            }
        }
        let index = NeighborIndex::new(&pts);
        let mut out = Vec::new();
        for q in (0..pts.len() as u32).step_by(7) {
            for k in [1, 20, 100, 700] {
                index.knn_of_point(q, k, &mut out);
                assert_eq!(out, brute_force_knn(&pts, q, k), "query {q}, k {k}");
            }
        }
        assert!(
            index.tree.get().is_some_and(|t| t.is_some()),
            "no query reached the k-d tree"
        );
    }

    #[test]
    fn ten_thousand_identical_points_give_the_lowest_indices() {
        let pts = vec![Point3::new(1.0, -2.0, 0.5); 10_000];
        let index = NeighborIndex::new(&pts);
        let mut out = Vec::new();
        for q in [0u32, 17, 9_999] {
            index.knn_of_point(q, 100, &mut out);
            assert_eq!(out, brute_force_knn(&pts, q, 100), "query {q}");
            assert_eq!(out[0].index, q);
            assert!(out.iter().all(|n| n.sqr_dist == 0.0));
        }
        let at = index.knn(&Point3::new(1.0, -2.0, 1.5), 3);
        assert_eq!(at.iter().map(|n| n.index).collect::<Vec<_>>(), [0, 1, 2]);
    }
}
