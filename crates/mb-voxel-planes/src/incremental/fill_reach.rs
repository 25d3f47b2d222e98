//! Which fill voxels an update re-solves: those one of whose consulted windows holds a changed
//! voxel.
//!
//! A voxel without a plane of its own takes the first plane of the fill's sequence
//! ([`crate::mesh::fill`]): the octant window at its own level (with a smaller window mode),
//! then the windows of its ancestors at levels `1, 2, …`. Its polygon depends on its own
//! statistics (a change there re-solves it anyway) and on the windows of the levels up to the
//! one that gave its plane — the later ones were never read. So a fill voxel whose plane came
//! from level `L` is re-solved only when a changed voxel lies in the window of one of its
//! ancestors at levels `≤ L`; a splat, or a voxel with no polygon, when any consulted level
//! changed. The level-`L` window of ancestor `P` reads level-`L` voxels `P + o`, `o` in the
//! window mode's reach on each axis, so the changed level-`L` keys (the ancestors of the
//! changed voxels) are dilated by that reach, exactly as the fine change masks are
//! ([`affected`]).

use crate::block::{key_at, local_of, mask_iter, split_local, Mask};
use crate::incremental::affected::affected;
use crate::incremental::cache::CachedBlock;
use crate::key::{KeyMap, VoxelKey};
use crate::mesh::coarse::ancestor;
use crate::mesh::params::{MeshParams, WindowMode, MAX_FILL_LEVELS};

/// The keys, per level, whose window may hold a changed voxel.
pub(crate) struct FillReach {
    /// Level `L` (index `L`; 0 = the fine level's octant window, used only with a window
    /// smaller than the octant one): dilated change masks of level-`L` keys, grouped in blocks
    /// of 8×8×8 level-`L` keys.
    levels: [KeyMap<Mask>; MAX_FILL_LEVELS as usize + 1],
    /// Whether the fill first tries the octant window at the fine level.
    octant_first: bool,
    /// The levels the fill consults.
    fill_levels: u8,
}

impl FillReach {
    /// The reach of the fine change masks `dirty` (block, mask) under `params`.
    pub(crate) fn new(dirty: &[(VoxelKey, Mask)], params: &MeshParams) -> Self {
        let fill_levels = params.fill_levels.min(MAX_FILL_LEVELS);
        let octant_first = params.window != WindowMode::Octant;
        // The coarse levels merge the octant window where the fine one is the single voxel.
        let coarse_mode = match params.window {
            WindowMode::Single => WindowMode::Octant,
            mode => mode,
        };
        let mut levels: [KeyMap<Mask>; MAX_FILL_LEVELS as usize + 1] = Default::default();
        if octant_first {
            levels[0] = affected(dirty.to_vec(), WindowMode::Octant)
                .into_iter()
                .collect();
        }
        for level in 1..=fill_levels {
            // The ancestors of one fine block's voxels lie in one block of level-`level` keys.
            let mut changed: KeyMap<Mask> = KeyMap::default();
            for (bk, m) in dirty {
                let mut local = [0u64; 8];
                let mut block = None;
                for l in mask_iter(m) {
                    let a = ancestor(key_at(*bk, l), level);
                    let (w, b) = split_local(local_of(a));
                    local[w] |= 1 << b;
                    block = Some(a.block());
                }
                if let Some(b) = block {
                    let e = changed.entry(b).or_insert([0; 8]);
                    for (x, y) in e.iter_mut().zip(&local) {
                        *x |= y;
                    }
                }
            }
            let mut changed: Vec<(VoxelKey, Mask)> = changed.into_iter().collect();
            changed.sort_unstable_by(|a, b| a.0.cmp_xyz(&b.0));
            levels[usize::from(level)] = affected(changed, coarse_mode).into_iter().collect();
        }
        Self {
            levels,
            octant_first,
            fill_levels,
        }
    }

    /// Of the fill candidates of block `bk` (voxels with a fill plane or no polygon, whose
    /// last records are `cached`), those whose consulted windows may hold a changed voxel.
    pub(crate) fn reached(
        &self,
        bk: VoxelKey,
        candidates: &Mask,
        cached: Option<&CachedBlock>,
    ) -> Mask {
        // Every voxel of a fine block has its level-`L` ancestor in one block of level-`L` keys.
        // (the fine key shifted by `L + 3`: the block key shifted by `L`).
        let masks: [Option<&Mask>; MAX_FILL_LEVELS as usize + 1] =
            std::array::from_fn(|level| self.levels[level].get(&ancestor(bk, level as u8)));
        let hit = |level: usize, k: VoxelKey| {
            masks[level].is_some_and(|m| {
                let (w, b) = split_local(local_of(ancestor(k, level as u8)));
                (m[w] >> b) & 1 == 1
            })
        };
        let mut out = [0u64; 8];
        for l in mask_iter(candidates) {
            let k = key_at(bk, l);
            // The last level the voxel's fill read: the one that gave its plane.
            // (3 for a splat: every level, as for a voxel without a polygon.)
            let last = cached
                .and_then(|c| c.fill_level_of(l))
                .unwrap_or(self.fill_levels);
            let reached = (self.octant_first && hit(0, k))
                || (1..=usize::from(last.min(self.fill_levels))).any(|level| hit(level, k));
            if reached {
                let (w, b) = split_local(l);
                out[w] |= 1 << b;
            }
        }
        out
    }
}
