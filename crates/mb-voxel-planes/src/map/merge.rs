//! Merging another map's statistics into this one.

use crate::error::VoxelMapError;
use crate::map::chunk_partial::ChunkPartial;
use crate::map::contribution::Contribution;
use crate::map::voxel_map::VoxelMap;

impl VoxelMap {
    /// Add another map's statistics (same voxel size; both maps' keys in the same world
    /// frame). The statistics are exact sums, so batches or tiles ingested on separate threads,
    /// processes or machines combine into exactly the map one ingest of all their points would
    /// have built, whatever the order of the merges and however the points were split between
    /// the parts. Voxels it touches are re-meshed by the next update.
    ///
    /// # Errors
    /// [`VoxelMapError::VoxelSizeMismatch`] for maps of different voxel sizes (nothing is
    /// merged); [`VoxelMapError::CountOverflow`] when a voxel would reach 2^21 points.
    pub fn merge(&mut self, other: &VoxelMap) -> Result<(), VoxelMapError> {
        if other.voxel_size.to_bits() != self.voxel_size.to_bits() {
            return Err(VoxelMapError::VoxelSizeMismatch {
                this: self.voxel_size,
                other: other.voxel_size,
            });
        }
        let (with_intensity, with_temperature) = other.has_attributes();
        let with_attrs = other.keeps_attrs();
        let mut entries = Vec::with_capacity(other.len());
        let mut attrs = Vec::new();
        for (bk, b) in other.sorted_blocks() {
            for ((l, st), j) in crate::block::mask_iter(&b.occ).zip(&b.stats).zip(0..) {
                entries.push((crate::block::key_at(bk, l), *st));
                if with_attrs {
                    attrs.push(b.attrs.get(j).copied().unwrap_or_default());
                }
            }
        }
        let contribution = Contribution {
            partials: vec![ChunkPartial::bucketed(entries, attrs, true)],
            points: other.point_count(),
            // The other map's unseen points are merged as sums, not recounted from its voxels.
            with_sensor: true,
            with_intensity,
            with_temperature,
            with_colour: other.has_colour,
        };
        if other.unseen.count > 0 {
            self.unseen.merge(&other.unseen);
            self.mark_all_dirty();
        }
        self.add(&contribution)
    }
}
