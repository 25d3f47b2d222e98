//! Per-tile counts of a map.

use std::collections::BTreeMap;

use crate::map::VoxelMap;
use crate::partition::tiling::{TileId, Tiling};

/// One tile of a map: its id and what it holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TileSummary {
    /// The tile.
    pub tile: TileId,
    /// Occupied voxels in the tile (halo excluded).
    pub voxels: u64,
    /// Points in those voxels.
    pub points: u64,
    /// Occupied blocks in the tile.
    pub blocks: u64,
}

impl VoxelMap {
    /// The tiles that hold a voxel of this map, sorted by id, with their counts.
    pub fn tiles(&self, tiling: Tiling) -> Vec<TileSummary> {
        let mut out: BTreeMap<TileId, TileSummary> = BTreeMap::new();
        for (bk, b) in self.sorted_blocks() {
            let tile = tiling.tile_of_block(bk);
            let s = out.entry(tile).or_insert(TileSummary {
                tile,
                voxels: 0,
                points: 0,
                blocks: 0,
            });
            s.blocks += 1;
            s.voxels += b.stats.len() as u64;
            s.points += b.stats.iter().map(|st| u64::from(st.n)).sum::<u64>();
        }
        out.into_values().collect()
    }
}
