//! Solving the windows of one block: merge, fit, emit a plane record per voxel.

use std::time::Instant;

use crate::block::{mask_iter, split_local, Block, Mask};
use crate::key::{KeyMap, VoxelKey};
use crate::map::VoxelMap;
use crate::mesh::fit::{fit, Fit};
use crate::mesh::neighbourhood::{changed_near, BlockNeighbourhood, WindowNeighbours};
use crate::mesh::params::MeshParams;
use crate::mesh::plane_record::PlaneRecord;
use crate::mesh::window::{window_into, window_signs};
use crate::stats::VoxelStats;

/// Per-thread scratch space of [`solve_block`].
#[derive(Default)]
pub(crate) struct SolveScratch {
    /// Selected voxels: local index and position in the block (`usize::MAX`: unoccupied).
    at: Vec<(u16, usize)>,
    /// Their windows (unused for unoccupied ones).
    windows: Vec<VoxelStats>,
    fits: Vec<Option<Fit>>,
}

/// Solve the windows of the voxels of block `bk` selected by `mask` (local order): merge the
/// window (neighbours found through the block masks), fit. Calls `emit(local, record)` for
/// every selected local index (`None` for an unoccupied one or one without a plane), which
/// cuts the polygon where it is wanted, and adds the CPU time of the three phases (window,
/// fit, emit) to `times`. With `changed`, a selected voxel is
/// skipped (no `emit`) unless it or a voxel of its window changed. The neighbouring blocks are
/// `near` when the caller knows them ([`BlockRows`]), else looked up as needed. Returns the number
/// of windows solved.
#[allow(clippy::too_many_arguments)]
pub(crate) fn solve_block(
    map: &VoxelMap,
    bk: VoxelKey,
    block: &Block,
    mask: &Mask,
    params: &MeshParams,
    changed: Option<&KeyMap<Mask>>,
    near: Option<&[Option<&Block>; 27]>,
    bufs: &mut SolveScratch,
    times: &mut [f64; 3],
    mut emit: impl FnMut(u16, Option<&PlaneRecord>),
) -> usize {
    let t0 = Instant::now();
    let lookup = |k| map.block(k);
    let mut nh = match near {
        Some(near) => BlockNeighbourhood::known(bk, lookup, near),
        None => BlockNeighbourhood::new(bk, lookup),
    };
    let mut dirty = changed.map(|m| BlockNeighbourhood::new(bk, move |k| m.get(&k)));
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
        if let Some(d) = dirty.as_mut() {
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
    for (_, i) in &bufs.at {
        bufs.fits.push(match *i {
            usize::MAX => None,
            _ => wins.next().and_then(|w| fit(w, params)),
        });
    }
    let t2 = Instant::now();
    for ((l, i), f) in bufs.at.iter().zip(&bufs.fits) {
        let rec = f
            .as_ref()
            .and_then(|f| PlaneRecord::new(&block.stats[*i], f, block.attrs.get(*i)));
        emit(*l, rec.as_ref());
    }
    let t3 = Instant::now();
    times[0] += (t1 - t0).as_secs_f64();
    times[1] += (t2 - t1).as_secs_f64();
    times[2] += (t3 - t2).as_secs_f64();
    used
}
