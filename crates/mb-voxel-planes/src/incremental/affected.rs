//! Which blocks an update re-solves: the change masks dilated by the window's reach.

use crate::block::Mask;
use crate::incremental::dilate::dilate_axis;
use crate::key::{KeyMap, VoxelKey};
use crate::mesh::params::WindowMode;

/// The blocks (sorted) whose voxels' windows may contain a voxel of `dirty` (sorted blocks
/// with masks): the masks dilated by the window's reach, mirrored (a voxel `v` is affected by
/// `d` when `v − d` lies in [`WindowMode::affected_range`]).
pub(crate) fn affected(dirty: Vec<(VoxelKey, Mask)>, mode: WindowMode) -> Vec<(VoxelKey, Mask)> {
    let (lo, hi) = mode.affected_range();
    // v = d + o with o in lo..=hi: spreading towards minus when lo < 0, towards plus when hi > 0.
    let (down, up) = (lo < 0, hi > 0);
    if !down && !up {
        return dirty;
    }
    let mut cur = dirty;
    for axis in 0..3 {
        let mut out: KeyMap<Mask> =
            KeyMap::with_capacity_and_hasher(cur.len() * 2, Default::default());
        let step = |k: VoxelKey, d: i32| match axis {
            0 => k.offset(d, 0, 0),
            1 => k.offset(0, d, 0),
            _ => k.offset(0, 0, d),
        };
        let mut or = |k: VoxelKey, m: &Mask| {
            if m.iter().any(|&w| w != 0) {
                let e = out.entry(k).or_insert([0; 8]);
                for (a, b) in e.iter_mut().zip(m) {
                    *a |= *b;
                }
            }
        };
        for (k, m) in &cur {
            let (inner, below, above) = dilate_axis(m, axis, down, up);
            or(*k, &inner);
            or(step(*k, -1), &below);
            or(step(*k, 1), &above);
        }
        cur = out.into_iter().collect();
        cur.sort_unstable_by(|a, b| a.0.cmp_xyz(&b.0));
    }
    cur
}
