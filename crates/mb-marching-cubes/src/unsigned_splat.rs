//! The unsigned field by splatting: every point writes its distance onto the grid vertices within
//! reach and each vertex keeps the smallest, which is the exact distance to the nearest point for
//! every vertex within reach of one (a brute-force distance transform restricted to the band).

use rustc_hash::FxHashMap;

use crate::grid::{block_range, vertex_range, BlockKey, BLOCK};

const B: usize = BLOCK as usize;

/// Point indices listed under every block that owns a grid vertex within `reach` of the point
/// (the blocks [`crate::grid::activate`] marks for it), so a block's samples read only the points
/// that can reach them.
#[derive(Debug, Default, Clone)]
pub struct ReachBuckets {
    map: FxHashMap<BlockKey, Vec<u32>>,
}

impl ReachBuckets {
    /// List points `indices` (positions in `points`) under the blocks within `reach` of them.
    pub fn add(
        &mut self,
        points: &[[f64; 3]],
        indices: impl IntoIterator<Item = u32>,
        reach: f64,
        h: f64,
    ) {
        // Consecutive points of a scan mostly reach the same blocks: list each run of points
        // with equal block ranges at once (one map look-up per block and run, not per point).
        let mut run: Vec<u32> = Vec::new();
        let mut run_range = None;
        for i in indices {
            let range = block_range(&points[i as usize], reach, h);
            if run_range != Some(range) {
                if let Some(r) = run_range {
                    self.list(r, &run);
                }
                run.clear();
                run_range = Some(range);
            }
            run.push(i);
        }
        if let Some(r) = run_range {
            self.list(r, &run);
        }
    }

    /// List `run` under every block of the inclusive block range `(lo, hi)`.
    fn list(&mut self, (lo, hi): ([i64; 3], [i64; 3]), run: &[u32]) {
        for z in lo[2]..=hi[2] {
            for y in lo[1]..=hi[1] {
                for x in lo[0]..=hi[0] {
                    self.map
                        .entry([x, y, z])
                        .or_default()
                        .extend_from_slice(run);
                }
            }
        }
    }

    /// The points listed under block `key`.
    fn block(&self, key: BlockKey) -> &[u32] {
        self.map.get(&key).map_or(&[], |v| v.as_slice())
    }
}

/// The unsigned field of one block: at each owned vertex the distance to the nearest point where
/// it is below `band`, `+inf` elsewhere. Requires `band <= BLOCK * h` and `buckets` built with
/// reach `band`. Bit-identical to the k-d tree path: the squared distance of a vertex `g` to a
/// point `p` is `(dx² + dy²) + dz²` with `dx = g_x h - p_x`, the sum and rounding of
/// [`crate::field::dist2`]; the smallest of those is the nearest point's, whatever the order.
pub fn sample_unsigned_splat(
    points: &[[f64; 3]],
    buckets: &ReachBuckets,
    key: BlockKey,
    h: f64,
    band: f64,
) -> Vec<f32> {
    // Squared distances, one row of x per (z, y).
    let mut best = [[f64::INFINITY; B]; B * B];
    let g0 = [key[0] * BLOCK, key[1] * BLOCK, key[2] * BLOCK];
    'points: for &i in buckets.block(key) {
        let p = points[i as usize];
        // Per axis, the squared offset from p to each of the block's vertex planes within reach,
        // +inf beyond reach (so a whole row of x can be updated at once: inf never wins).
        let mut axis2 = [[f64::INFINITY; B]; 3];
        let mut lo = [0usize; 3];
        let mut hi = [0usize; 3];
        for a in 0..3 {
            let (l, u) = vertex_range(p[a], band, h);
            let (l, u) = ((l - g0[a]).max(0), (u - g0[a]).min(BLOCK - 1));
            if l > u {
                continue 'points;
            }
            for j in l..=u {
                let d = (g0[a] + j) as f64 * h - p[a];
                axis2[a][j as usize] = d * d;
            }
            (lo[a], hi[a]) = (l as usize, u as usize);
        }
        let [ax, ay, az] = &axis2;
        for z in lo[2]..=hi[2] {
            for y in lo[1]..=hi[1] {
                let (dy2, dz2) = (ay[y], az[z]);
                let row = &mut best[z * B + y];
                for x in 0..B {
                    // A select, not a branch, so the row becomes a few vector min operations.
                    let d = (ax[x] + dy2) + dz2;
                    row[x] = if d < row[x] { d } else { row[x] };
                }
            }
        }
    }
    best.iter()
        .flatten()
        .map(|&d2| {
            let d = d2.sqrt();
            if d < band {
                d as f32
            } else {
                f32::INFINITY
            }
        })
        .collect()
}
