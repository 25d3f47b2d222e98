//! What one insert added to a map, kept so exactly that can be taken away again.

use crate::map::chunk_partial::ChunkPartial;

/// The statistics one insert added to a map ([`crate::VoxelMap::insert_kept`]), kept so that
/// exactly these can be taken away again ([`crate::VoxelMap::remove_contribution`]) without
/// keeping the points: one entry of about 100 bytes per voxel the insert touched (per 32,768
/// points), a fraction of the points' own 24 bytes each wherever voxels hold several points.
/// The statistics are exact sums, so removing a contribution leaves the map exactly as if
/// its points had never been inserted.
#[derive(Debug, Clone)]
pub struct Contribution {
    pub(crate) partials: Vec<ChunkPartial>,
    /// Points added.
    pub(crate) points: u64,
    /// Whether they came with a sensor origin (without one they count in the unseen sums).
    pub(crate) with_sensor: bool,
    /// Whether they carried intensity / temperature.
    pub(crate) with_intensity: bool,
    pub(crate) with_temperature: bool,
    /// Whether they carried colour.
    pub(crate) with_colour: bool,
}

impl Contribution {
    /// Points the contribution holds.
    pub fn point_count(&self) -> u64 {
        self.points
    }

    /// Voxel entries kept (one per voxel and 32,768-point chunk).
    pub fn entry_count(&self) -> usize {
        self.partials.iter().map(|p| p.entries.len()).sum()
    }

    /// Heap bytes held.
    pub fn heap_bytes(&self) -> usize {
        self.partials
            .iter()
            .map(|p| {
                p.entries.capacity()
                    * std::mem::size_of::<(crate::key::VoxelKey, crate::stats::VoxelStats)>()
                    + p.attrs.capacity() * std::mem::size_of::<crate::stats::AttrSums>()
                    + p.order.capacity() * 4
            })
            .sum::<usize>()
            + self.partials.capacity() * std::mem::size_of::<ChunkPartial>()
    }
}
