//! Rebuilding a map from its voxels (the loader's last step).

use crate::block::{local_of, split_local, Block, PendingVoxel};
use crate::error::VoxelMapError;
use crate::key::{shard_of_block, VoxelKey};
use crate::map::layout::SHARDS;
use crate::map::unseen::UnseenSums;
use crate::map::voxel_map::VoxelMap;
use crate::stats::{AttrSums, VoxelStats};

impl VoxelMap {
    /// Rebuild a map from raw parts (used by `load`).
    pub(crate) fn from_parts(
        voxel_size: f64,
        points: u64,
        has_intensity: bool,
        has_temperature: bool,
        has_colour: bool,
        unseen: UnseenSums,
        voxels: Vec<(VoxelKey, VoxelStats, Option<AttrSums>)>,
    ) -> Result<Self, VoxelMapError> {
        let mut m = VoxelMap::new(voxel_size)?;
        m.points = points;
        m.has_intensity = has_intensity;
        m.has_temperature = has_temperature;
        m.has_colour = has_colour;
        m.unseen = unseen;
        m.all_dirty = true;
        let with_attrs = m.keeps_attrs();
        if voxels.windows(2).all(|w| w[0].0 < w[1].0) {
            m.fill_sorted(voxels, with_attrs);
            return Ok(m);
        }
        let mut pending: Vec<Vec<PendingVoxel>> = vec![Vec::new(); SHARDS];
        for (i, (k, _, _)) in voxels.iter().enumerate() {
            let block = k.block();
            pending[shard_of_block(block, SHARDS)].push(PendingVoxel {
                block,
                local: local_of(*k),
                src: [0, i as u32],
            });
        }
        let src = |[_, i]: [u32; 2]| {
            let (_, st, a) = &voxels[i as usize];
            (st, a.unwrap_or_default())
        };
        for (shard, p) in m.shards.iter_mut().zip(pending) {
            shard.insert_pending(&p, &src, with_attrs);
        }
        Ok(m)
    }

    /// Build the blocks of voxels in increasing key order (block-major, local order within a
    /// block: a loaded file's order), each block at once: no grouping or sorting.
    fn fill_sorted(
        &mut self,
        voxels: Vec<(VoxelKey, VoxelStats, Option<AttrSums>)>,
        with_attrs: bool,
    ) {
        let mut current: Option<(VoxelKey, Block)> = None;
        for (k, st, a) in voxels {
            let bk = k.block();
            if current.as_ref().is_none_or(|c| c.0 != bk) {
                if let Some(done) = current.take() {
                    self.place_block(done);
                }
                current = Some((bk, Block::default()));
            }
            if let Some((_, b)) = current.as_mut() {
                let (w, bit) = split_local(local_of(k));
                b.occ[w] |= 1 << bit;
                b.stats.push(st);
                if with_attrs {
                    b.attrs.push(a.unwrap_or_default());
                }
            }
        }
        if let Some(done) = current {
            self.place_block(done);
        }
    }

    /// Add a complete block (not yet in the map) to its shard.
    fn place_block(&mut self, (key, mut block): (VoxelKey, Block)) {
        block.rerank();
        block.stats.shrink_to_fit();
        block.attrs.shrink_to_fit();
        let shard = &mut self.shards[shard_of_block(key, SHARDS)];
        shard.voxels += block.len();
        shard.index.insert(key, shard.blocks.len() as u32);
        shard.blocks.push((key, block));
    }
}
