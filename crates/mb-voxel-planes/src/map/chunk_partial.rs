//! The statistics of one chunk of points, bucketed by the map's shards: what an insert merges
//! into the map, and what a kept contribution holds.

use crate::key::{shard_of_block, VoxelKey};
use crate::map::layout::SHARDS;
use crate::stats::{AttrSums, VoxelStats};

/// The statistics of one chunk of points, bucketed by shard.
#[derive(Debug, Clone)]
pub(crate) struct ChunkPartial {
    /// Voxels of the chunk in first-seen order, with their statistics.
    pub(crate) entries: Vec<(VoxelKey, VoxelStats)>,
    /// Attribute sums parallel to `entries` (empty without attributes).
    pub(crate) attrs: Vec<AttrSums>,
    /// Indices into `entries`, grouped by shard.
    pub(crate) order: Vec<u32>,
    pub(crate) offsets: [u32; SHARDS + 1],
    /// Every point finite and within the key range (otherwise the partial is garbage).
    pub(crate) in_range: bool,
}

impl ChunkPartial {
    /// The partial of `entries` (each key once) and their attribute sums, bucketed by shard.
    pub(crate) fn bucketed(
        entries: Vec<(VoxelKey, VoxelStats)>,
        attrs: Vec<AttrSums>,
        in_range: bool,
    ) -> Self {
        // Bucket by shard (counting sort; order inside a bucket does not affect any sum, since a
        // key occurs once per chunk).
        let mut counts = [0u32; SHARDS + 1];
        let shard_ids: Vec<u8> = entries
            .iter()
            .map(|(k, _)| shard_of_block(k.block(), SHARDS) as u8)
            .collect();
        for &s in &shard_ids {
            counts[s as usize + 1] += 1;
        }
        for s in 0..SHARDS {
            counts[s + 1] += counts[s];
        }
        let offsets = counts;
        let mut next = counts;
        let mut order = vec![0u32; entries.len()];
        for (i, &s) in shard_ids.iter().enumerate() {
            order[next[s as usize] as usize] = i as u32;
            next[s as usize] += 1;
        }
        ChunkPartial {
            entries,
            attrs,
            order,
            offsets,
            in_range,
        }
    }

    /// Release slack capacity.
    pub(crate) fn shrink_to_fit(&mut self) {
        self.entries.shrink_to_fit();
        self.attrs.shrink_to_fit();
        self.order.shrink_to_fit();
    }

    /// Indices into `entries` of the voxels of shard `s`.
    pub(crate) fn bucket(&self, s: usize) -> impl Iterator<Item = usize> + '_ {
        self.order[self.offsets[s] as usize..self.offsets[s + 1] as usize]
            .iter()
            .map(|&i| i as usize)
    }
}
