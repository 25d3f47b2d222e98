//! Rebuilding a map from its voxels (the loader's last step).

use crate::block::{local_of, PendingVoxel};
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
}
