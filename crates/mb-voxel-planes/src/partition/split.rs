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
        let blocks = self.sorted_blocks();
        // The blocks of each piece first, then the pieces one at a time: the voxels are
        // copied out for one piece at a time, not for all at once.
        let mut pieces: BTreeMap<TileId, Vec<usize>> = BTreeMap::new();
        for (i, (bk, _)) in blocks.iter().enumerate() {
            for tile in tiling.tiles_near_block(*bk, halo) {
                pieces.entry(tile).or_default().push(i);
            }
        }
        pieces
            .into_iter()
            .map(|(tile, of)| {
                let mut parts: Vec<Part> = Vec::new();
                for i in of {
                    let (bk, b) = blocks[i];
                    push_block_parts(&mut parts, bk, b, with_attrs);
                }
                Ok((tile, self.rebuilt(false, parts)?))
            })
            .collect()
    }
}
