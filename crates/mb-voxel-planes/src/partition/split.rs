//! Cutting a partial map into per-tile pieces for a distributed build.

use std::collections::BTreeMap;

use crate::error::VoxelMapError;
use crate::map::VoxelMap;
use crate::partition::restrict::{push_block_parts, Part};
use crate::partition::tiling::{TileId, Tiling};

impl VoxelMap {
    /// This map cut into tiles: for every tile that holds a voxel of the map or has one within
    /// `halo` blocks, the piece of those voxels (each voxel goes to its own tile and to every
    /// tile whose halo holds it), sorted by tile. The pieces carry the attribute flags but not
    /// the unseen sums (each would count them again): merge [`VoxelMap::global_part`] of every
    /// part into each tile's owner. A piece's point count is the points its voxels hold, halo
    /// included, so a piece's bytes load as any map's and the pieces of one tile merged from
    /// every part equal the whole map's [`VoxelMap::restrict`] to that tile, byte for byte.
    ///
    /// # Errors
    /// As [`VoxelMap::restrict`].
    pub fn split_tiles(
        &self,
        tiling: Tiling,
        halo: u32,
    ) -> Result<Vec<(TileId, VoxelMap)>, VoxelMapError> {
        let with_attrs = self.keeps_attrs();
        let mut pieces: BTreeMap<TileId, Vec<Part>> = BTreeMap::new();
        for (bk, b) in self.sorted_blocks() {
            for tile in tiling.tiles_near_block(bk, halo) {
                push_block_parts(pieces.entry(tile).or_default(), bk, b, with_attrs);
            }
        }
        pieces
            .into_iter()
            .map(|(tile, parts)| Ok((tile, self.rebuilt(false, parts)?)))
            .collect()
    }
}
