//! Coarsening the map to twice the voxel size.

use rayon::prelude::*;

use crate::block::{key_at, local_of, mask_iter, PendingVoxel};
use crate::key::shard_of_block;
use crate::map::layout::SHARDS;
use crate::map::shard::Shard;
use crate::map::voxel_map::VoxelMap;
use crate::stats::{AttrSums, VoxelStats};

impl VoxelMap {
    /// A map of edge `2s` made by merging 2x2x2 blocks of voxels. Equals (up to rounding) the
    /// map built directly at `2s` from the same points. The result re-meshes fully on its first
    /// update.
    pub fn coarsen(&self) -> VoxelMap {
        let mut out = VoxelMap {
            voxel_size: self.voxel_size * 2.0,
            inv: self.inv * 0.5,
            shards: vec![Shard::default(); SHARDS],
            has_intensity: self.has_intensity,
            has_temperature: self.has_temperature,
            has_colour: self.has_colour,
            points: self.points,
            track_changes: self.track_changes,
            all_dirty: true,
            unseen: self.unseen.halved(),
            grouping: Default::default(),
        };
        let with_attrs = self.keeps_attrs();
        let mut pending: Vec<Vec<PendingVoxel>> = vec![Vec::new(); SHARDS];
        let mut moved: Vec<Vec<(VoxelStats, AttrSums)>> = vec![Vec::new(); SHARDS];
        for (bk, b) in self.sorted_blocks() {
            for ((l, st), j) in mask_iter(&b.occ).zip(&b.stats).zip(0..) {
                let k = key_at(bk, l);
                let p = k.parent();
                let o = [
                    (k.x - 2 * p.x) as f64,
                    (k.y - 2 * p.y) as f64,
                    (k.z - 2 * p.z) as f64,
                ];
                let pb = p.block();
                let sh = shard_of_block(pb, SHARDS);
                pending[sh].push(PendingVoxel {
                    block: pb,
                    local: local_of(p),
                    src: [0, moved[sh].len() as u32],
                });
                moved[sh].push((
                    st.shifted(o).scaled(0.5),
                    b.attrs.get(j).copied().unwrap_or_default(),
                ));
            }
        }
        out.shards
            .par_iter_mut()
            .zip(pending.into_par_iter().zip(moved))
            .for_each(|(shard, (p, m))| {
                shard.insert_pending(
                    &p,
                    &|[_, i]| (&m[i as usize].0, m[i as usize].1),
                    with_attrs,
                );
            });
        out
    }
}
