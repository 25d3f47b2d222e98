//! The coarser levels of the map, read from the fine blocks.
//!
//! The statistics are additive, so the voxel of level `L` (edge `2^L s`) that contains fine
//! voxel `k` — key `k >> L` — has the merged statistics of its `2^L` fine voxels per axis,
//! with no new pass over the points. For `L ≤ 3` those fine voxels lie inside one 8×8×8
//! block, and a level-`L` window (2×2×2 voxels of that level) around a fine voxel stays
//! within the 27 blocks around the fine voxel's block.

use crate::block::{split_local, Block};
use crate::key::VoxelKey;
use crate::mesh::neighbourhood::BlockNeighbourhood;
use crate::mesh::params::WindowMode;
use crate::mesh::window::{window_of, window_signs};
use crate::stats::VoxelStats;

/// The key of the level-`level` voxel holding fine voxel `k` (floor division by `2^level`).
#[inline]
pub(crate) fn ancestor(k: VoxelKey, level: u8) -> VoxelKey {
    VoxelKey::new(k.x >> level, k.y >> level, k.z >> level)
}

/// The statistics of the level-`level` voxel `coarse` (`1 ≤ level ≤ 3`), in its own frame
/// (its voxel units, relative to its corner): its fine voxels merged in local order.
/// `centre` is the fine block the neighbourhood `blocks` is centred on; the coarse voxel's
/// block must be one of the 27 around it. `None` when no fine voxel is occupied.
pub(crate) fn level_stats<'a, F: Fn(VoxelKey) -> Option<&'a Block>>(
    blocks: &mut BlockNeighbourhood<'a, Block, F>,
    centre: VoxelKey,
    level: u8,
    coarse: VoxelKey,
) -> Option<VoxelStats> {
    let side = 1i32 << level;
    let corner = VoxelKey::new(coarse.x << level, coarse.y << level, coarse.z << level);
    let bk = corner.block();
    let block = blocks.get(bk.x - centre.x, bk.y - centre.y, bk.z - centre.z)?;
    let (lx, ly, lz) = (corner.x & 7, corner.y & 7, corner.z & 7);
    // The (y, z) bits of the sub-cube in one x-word of the mask.
    let z_bits = ((1u64 << side) - 1) << lz;
    let yz_mask = (0..side).fold(0u64, |m, dy| m | (z_bits << ((ly + dy) * 8)));
    let inv = 1.0 / f64::from(side);
    let mut out: Option<VoxelStats> = None;
    for x in lx..lx + side {
        let mut bits = block.occ[x as usize] & yz_mask;
        while bits != 0 {
            let b = bits.trailing_zeros();
            bits &= bits - 1;
            let l = ((x as u16) << 6) | b as u16;
            let (w, _) = split_local(l);
            let i =
                block.rank[w] as usize + (block.occ[w] & ((1u64 << b) - 1)).count_ones() as usize;
            let Some(st) = block.stats.get(i) else {
                continue;
            };
            let offset = [
                f64::from(x - lx),
                f64::from((b >> 3) as i32 - ly),
                f64::from((b & 7) as i32 - lz),
            ];
            let moved = st.shifted(offset).scaled(inv);
            match out.as_mut() {
                Some(acc) => acc.merge(&moved),
                None => out = Some(moved),
            }
        }
    }
    out
}

/// The level-`level` window around the ancestor of fine voxel `key` (block `centre`): the
/// ancestor's statistics merged with its window neighbours at that level, as `mode` picks
/// them, in the ancestor's frame. `None` when the ancestor is empty (never for an occupied
/// `key`).
pub(crate) fn level_window<'a, F: Fn(VoxelKey) -> Option<&'a Block>>(
    blocks: &mut BlockNeighbourhood<'a, Block, F>,
    centre: VoxelKey,
    level: u8,
    key: VoxelKey,
    mode: WindowMode,
) -> Option<VoxelStats> {
    let p = ancestor(key, level);
    let own = level_stats(blocks, centre, level, p)?;
    let (sx, sy, sz) = window_signs(mode, &own);
    // The seven neighbours, indexed by their offset bits x·4 + y·2 + z.
    let mut near: [Option<VoxelStats>; 8] = [None; 8];
    if mode != WindowMode::Single {
        for (bits, slot) in near.iter_mut().enumerate().skip(1) {
            let d = [(bits >> 2) & 1, (bits >> 1) & 1, bits & 1].map(|b| b as i32);
            *slot = level_stats(
                blocks,
                centre,
                level,
                p.offset(d[0] * sx, d[1] * sy, d[2] * sz),
            );
        }
    }
    let index = |dx: i32, dy: i32, dz: i32| {
        usize::from(dx != 0) << 2 | usize::from(dy != 0) << 1 | usize::from(dz != 0)
    };
    Some(window_of(mode, &own, |dx, dy, dz| {
        near[index(dx, dy, dz)].as_ref()
    }))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::map::VoxelMap;
    use crate::PointAttributes;
    use mb_core::synth::SplitMix64;
    use nalgebra::Point3;

    /// The level statistics read from the blocks against a brute-force merge of every fine
    /// voxel of the ancestor: exactly equal (the sums are exact, so order does not matter).
    #[test]
    fn level_stats_match_a_brute_force_merge() {
        let mut rng = SplitMix64::new(5);
        let pts: Vec<Point3<f64>> = (0..40_000)
            .map(|_| {
                Point3::new(
                    rng.range(-2.3, 2.1),
                    rng.range(-1.7, 1.9),
                    rng.range(-0.6, 0.7),
                )
            })
            .collect();
        let mut map = VoxelMap::new(0.1).unwrap();
        map.insert(
            &pts,
            Some(Point3::new(0.0, 0.0, 3.0)),
            PointAttributes::default(),
        )
        .unwrap();
        let voxels = map.voxels();
        for level in 1..=3u8 {
            let side = 1i32 << level;
            let mut brute: std::collections::HashMap<VoxelKey, VoxelStats> = Default::default();
            for (k, st) in &voxels {
                let p = ancestor(*k, level);
                let o = [k.x - p.x * side, k.y - p.y * side, k.z - p.z * side].map(f64::from);
                let moved = st.shifted(o).scaled(1.0 / f64::from(side));
                brute
                    .entry(p)
                    .and_modify(|a| a.merge(&moved))
                    .or_insert(moved);
            }
            for (k, _) in voxels.iter().step_by(3) {
                let centre = k.block();
                let mut blocks = BlockNeighbourhood::new(centre, |b| map.block(b));
                for dx in -1..=1 {
                    for dy in -1..=1 {
                        let p = ancestor(*k, level).offset(dx, dy, 0);
                        let got = level_stats(&mut blocks, centre, level, p);
                        assert_eq!(got, brute.get(&p).copied(), "level {level} {p:?}");
                    }
                }
            }
        }
    }
}
