//! The sparse block grid: keys, narrow-band activation and the up-front work estimate.
//!
//! Grid vertex `(i, j, k)` sits at `(i h, j h, k h)` in the world frame (the grid is anchored at
//! the world origin, not at the data's bounds, so adding points never moves it). A block holds
//! [`BLOCK`]³ vertices: block `b` owns vertices `BLOCK * b .. BLOCK * b + BLOCK - 1` per axis, and
//! its cells are the cells whose lowest corner it owns (their upper corners may belong to the
//! +1 neighbours).

use rustc_hash::FxHashSet;

/// Cells (and owned vertices) per block edge.
pub const BLOCK: i64 = 8;
/// Vertices owned by one block.
pub const BLOCK_VERTICES: usize = (BLOCK * BLOCK * BLOCK) as usize;
/// Bytes of field samples per block (f32 per vertex).
pub const FIELD_BYTES_PER_BLOCK: usize = BLOCK_VERTICES * 4;
/// Measured mesh bytes per active block on scanner data (vertex, edge key, triangle and
/// per-block lists; about 2.2 kB measured on the 3DTK sample, rounded up).
pub const MESH_BYTES_PER_BLOCK: usize = 3 * 1024;
/// Map and bookkeeping overhead per block.
pub const OVERHEAD_BYTES_PER_BLOCK: usize = 96;

/// Integer block key.
pub type BlockKey = [i64; 3];

/// Largest `|coordinate| / grid_spacing` accepted (keeps vertex indices exact in f64 and i64).
pub const MAX_INDEX: f64 = (1u64 << 50) as f64;

/// Index range `lo..=hi` of the grid vertices within the closed interval `[x - r, x + r]`.
#[inline]
pub fn vertex_range(x: f64, r: f64, h: f64) -> (i64, i64) {
    (((x - r) / h).ceil() as i64, ((x + r) / h).floor() as i64)
}

/// Block ranges (inclusive, per axis) of the blocks owning a vertex within the axis-aligned box of
/// half-width `r` around `p`.
#[inline]
pub fn block_range(p: &[f64; 3], r: f64, h: f64) -> ([i64; 3], [i64; 3]) {
    let mut lo = [0; 3];
    let mut hi = [0; 3];
    for a in 0..3 {
        let (l, u) = vertex_range(p[a], r, h);
        lo[a] = l.div_euclid(BLOCK);
        hi[a] = u.div_euclid(BLOCK);
    }
    (lo, hi)
}

/// Insert into `set` every block owning a grid vertex within distance `r` of a point (a
/// conservative superset: the box of half-width `r`). Stops early, returning `false`, once the
/// set holds more than `limit` blocks.
pub fn activate<'a>(
    points: impl IntoIterator<Item = &'a [f64; 3]>,
    r: f64,
    h: f64,
    set: &mut FxHashSet<BlockKey>,
    limit: usize,
) -> bool {
    let mut last: Option<([i64; 3], [i64; 3])> = None;
    for p in points {
        let range = block_range(p, r, h);
        if last == Some(range) {
            continue;
        }
        last = Some(range);
        let (lo, hi) = range;
        for z in lo[2]..=hi[2] {
            for y in lo[1]..=hi[1] {
                for x in lo[0]..=hi[0] {
                    set.insert([x, y, z]);
                }
            }
        }
        if set.len() > limit {
            return false;
        }
    }
    true
}

/// The work and memory a run is estimated to need, from one cheap pass over the points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WorkEstimate {
    /// Active blocks (at least this many when `complete` is false).
    pub blocks: usize,
    /// Grid vertices to sample: `blocks × 512`.
    pub grid_vertices: usize,
    /// Bytes of field samples.
    pub field_bytes: usize,
    /// Total estimated bytes: field, mesh, k-d tree and per-point state.
    pub total_bytes: usize,
    /// False when counting stopped early because the limit was already exceeded.
    pub complete: bool,
}

impl WorkEstimate {
    /// Bytes for `blocks` blocks and `points` points (`per_point` bytes each).
    pub fn from_counts(blocks: usize, points: usize, per_point: usize, complete: bool) -> Self {
        let field_bytes = blocks * FIELD_BYTES_PER_BLOCK;
        Self {
            blocks,
            grid_vertices: blocks * BLOCK_VERTICES,
            field_bytes,
            total_bytes: field_bytes
                + blocks * (MESH_BYTES_PER_BLOCK + OVERHEAD_BYTES_PER_BLOCK)
                + points * per_point,
            complete,
        }
    }
}

/// Linear index of an owned vertex within its block.
#[inline]
pub fn local_index(x: usize, y: usize, z: usize) -> usize {
    (z * BLOCK as usize + y) * BLOCK as usize + x
}
