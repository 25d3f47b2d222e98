//! Solving the windows of one block: merge, fit, emit a plane record per voxel.

use std::time::Instant;

use crate::block::{key_at, mask_iter, split_local, Block, Mask};
use crate::key::{KeyMap, VoxelKey};
use crate::map::VoxelMap;
use crate::mesh::fill::{fill_record, FillVoxel, LevelFits};
use crate::mesh::fit::{away_from, fit, Fit};
use crate::mesh::neighbourhood::{changed_near, BlockNeighbourhood, WindowNeighbours};
use crate::mesh::params::MeshParams;
use crate::mesh::plane_record::PlaneRecord;
use crate::mesh::window::{window_into, window_signs};
use crate::stats::VoxelStats;

/// The phases [`solve_block`] times: window merge, fit, fill, cut.
pub(crate) const PHASES: usize = 4;

/// Per-thread scratch space of [`solve_block`].
#[derive(Default)]
pub(crate) struct SolveScratch {
    /// Selected voxels: local index and position in the block (`usize::MAX`: unoccupied).
    at: Vec<(u16, usize)>,
    /// Their windows (unused for unoccupied ones).
    windows: Vec<VoxelStats>,
    fits: Vec<Option<Fit>>,
    /// The plane record of each selected voxel (own plane, fill, or none).
    records: Vec<Option<PlaneRecord>>,
    /// Coarse-level fits already solved in this pass (the fill's memo).
    pub(crate) level_fits: LevelFits,
}

/// Which voxels of a block [`solve_block`] solves, and how it finds the neighbouring blocks:
/// the batch pass and the incremental update.
pub(crate) enum SolveMode<'a> {
    /// The batch pass over the sorted blocks: every selected voxel is solved; the 27 blocks
    /// around are known to the caller ([`BlockRows`](crate::mesh::block_rows::BlockRows)).
    Batch {
        /// The blocks around, indexed `(dx + 1) * 9 + (dy + 1) * 3 + (dz + 1)`.
        near: &'a [Option<&'a Block>; 27],
    },
    /// The incremental update: a selected voxel is solved only if it or a voxel of its window
    /// changed, or it is forced; the blocks around are looked up as needed.
    Changed {
        /// The change masks by block key (block units).
        changed: &'a KeyMap<Mask>,
        /// The voxels of this block to re-solve whatever their window.
        force: &'a Mask,
    },
}

/// What [`solve_block`] solves: the map and parameters, one block and the voxels of it.
pub(crate) struct BlockJob<'a> {
    /// The map the windows are read from.
    pub(crate) map: &'a VoxelMap,
    /// The meshing parameters.
    pub(crate) params: &'a MeshParams,
    /// The block's key (block units).
    pub(crate) key: VoxelKey,
    /// The block (empty when it lost every voxel).
    pub(crate) block: &'a Block,
    /// The voxels to solve (local order).
    pub(crate) mask: &'a Mask,
}

/// Solve the windows of the voxels of `job.block` selected by `job.mask` (local order): merge
/// the window (neighbours found through the block masks), fit. Calls `emit(local, record)` for
/// every selected local index (`None` for an unoccupied one or one without a plane), which
/// cuts the polygon where it is wanted, and adds the CPU time of the phases (window, fit,
/// fill, emit) to `times`. A voxel whose window has no plane gets the fill's record
/// ([`fill_record`]). In [`SolveMode::Changed`], a selected voxel is skipped (no `emit`)
/// unless it or a voxel of its window changed, or it is forced. Returns the number of
/// windows solved.
pub(crate) fn solve_block(
    job: BlockJob<'_>,
    mode: SolveMode<'_>,
    bufs: &mut SolveScratch,
    times: &mut [f64; PHASES],
    mut emit: impl FnMut(u16, Option<&PlaneRecord>),
) -> usize {
    let BlockJob {
        map,
        params,
        key: bk,
        block,
        mask,
    } = job;
    let t0 = Instant::now();
    let lookup = |k| map.block(k);
    let (mut nh, force, mut dirty) = match mode {
        SolveMode::Batch { near } => (BlockNeighbourhood::known(bk, lookup, near), None, None),
        SolveMode::Changed { changed, force } => (
            BlockNeighbourhood::new(bk, lookup),
            Some(force),
            Some(BlockNeighbourhood::new(bk, move |k| changed.get(&k))),
        ),
    };
    bufs.at.clear();
    let mut used = 0;
    for l in mask_iter(mask) {
        let (w, b) = split_local(l);
        if (block.occ[w] >> b) & 1 == 0 {
            bufs.at.push((l, usize::MAX));
            continue;
        }
        let i = block.rank[w] as usize + (block.occ[w] & ((1u64 << b) - 1)).count_ones() as usize;
        let own = &block.stats[i];
        let (x, y, z) = ((l >> 6) as i32, ((l >> 3) & 7) as i32, (l & 7) as i32);
        let forced = force.is_some_and(|f| (f[w] >> b) & 1 == 1);
        if let Some(d) = dirty.as_mut().filter(|_| !forced) {
            let (sx, sy, sz) = window_signs(params.window, own);
            let touched = [0, sx].into_iter().any(|dx| {
                [0, sy].into_iter().any(|dy| {
                    [0, sz]
                        .into_iter()
                        .any(|dz| changed_near(d, x + dx, y + dy, z + dz))
                })
            });
            if !touched {
                continue;
            }
        }
        if bufs.windows.len() <= used {
            bufs.windows.push(VoxelStats::default());
        }
        let near = WindowNeighbours {
            block,
            around: &mut nh,
            at: (x, y, z),
        };
        window_into(params.window, own, near, &mut bufs.windows[used]);
        used += 1;
        bufs.at.push((l, i));
    }
    let t1 = Instant::now();
    bufs.fits.clear();
    let mut wins = bufs.windows.iter();
    let unseen = map.unseen_centroid();
    for (l, i) in &bufs.at {
        bufs.fits.push(match *i {
            usize::MAX => None,
            i => wins.next().and_then(|w| {
                let corner = key_at(bk, *l).to_array().map(f64::from);
                let own = block.stats.get(i).and_then(VoxelStats::mean);
                fit(w, params, || away_from(unseen, corner, own))
            }),
        });
    }
    let t2 = Instant::now();
    bufs.records.clear();
    for ((l, i), f) in bufs.at.iter().zip(&bufs.fits) {
        let Some(own) = block.stats.get(*i) else {
            bufs.records.push(None); // unoccupied
            continue;
        };
        let attrs = block.attrs.get(*i);
        let rec = match f {
            Some(f) => PlaneRecord::new(own, f, attrs, params).filter(|r| r.kept_by(params)),
            None => fill_record(
                &mut nh,
                bk,
                FillVoxel {
                    key: key_at(bk, *l),
                    own,
                    attrs,
                },
                params,
                unseen,
                &mut bufs.level_fits,
            ),
        };
        bufs.records.push(rec);
    }
    let t3 = Instant::now();
    for ((l, _), rec) in bufs.at.iter().zip(&bufs.records) {
        emit(*l, rec.as_ref());
    }
    let t4 = Instant::now();
    times[0] += (t1 - t0).as_secs_f64();
    times[1] += (t2 - t1).as_secs_f64();
    times[2] += (t3 - t2).as_secs_f64();
    times[3] += (t4 - t3).as_secs_f64();
    used
}
