//! A map restricted to one tile and its halo.

use crate::block::Block;
use crate::error::VoxelMapError;
use crate::key::VoxelKey;
use crate::map::VoxelMap;
use crate::partition::tiling::{TileId, Tiling};
use crate::stats::{AttrSums, VoxelStats};

/// One voxel as [`VoxelMap::from_parts`] takes it.
pub(crate) type Part = (VoxelKey, VoxelStats, Option<AttrSums>);

/// Append the voxels of block `bk` to `parts`, with their attribute sums when `with_attrs`.
pub(crate) fn push_block_parts(parts: &mut Vec<Part>, bk: VoxelKey, b: &Block, with_attrs: bool) {
    for ((l, st), j) in crate::block::mask_iter(&b.occ).zip(&b.stats).zip(0..) {
        let attrs = with_attrs.then(|| b.attrs.get(j).copied().unwrap_or_default());
        parts.push((crate::block::key_at(bk, l), *st, attrs));
    }
}

impl VoxelMap {
    /// The voxels of this map in `tile` and within `halo` blocks of it, with the map's global
    /// sums (the points inserted without a sensor origin, the attribute flags) kept whole, so
    /// that [`VoxelMap::mesh_tile`] of the result equals that of `self` when `halo` is at
    /// least [`crate::partition::halo_blocks`] of the parameters. Its point count is the
    /// points its voxels hold, halo included (as in every map: the count is the sum of the
    /// voxels' counts); [`VoxelMap::tiles`] counts the tile's own points.
    ///
    /// # Errors
    /// Only what rebuilding a map of this map's voxel size can give (nothing for a valid map).
    pub fn restrict(
        &self,
        tiling: Tiling,
        tile: TileId,
        halo: u32,
    ) -> Result<VoxelMap, VoxelMapError> {
        let with_attrs = self.keeps_attrs();
        let mut parts: Vec<Part> = Vec::new();
        for (bk, b) in self.sorted_blocks() {
            if tiling.in_halo(bk, tile, halo) {
                push_block_parts(&mut parts, bk, b, with_attrs);
            }
        }
        self.rebuilt(true, parts)
    }

    /// A map of this one's voxel size and attribute flags holding `parts` (its point count the
    /// sum of theirs, the invariant every map and map file keeps) and, with `global`, this
    /// map's unseen sums (else none).
    pub(crate) fn rebuilt(
        &self,
        global: bool,
        parts: Vec<Part>,
    ) -> Result<VoxelMap, VoxelMapError> {
        let points = parts.iter().map(|(_, st, _)| u64::from(st.n)).sum();
        let (hi, ht) = self.has_attributes();
        let unseen = if global {
            self.unseen
        } else {
            Default::default()
        };
        Self::from_parts(
            self.voxel_size,
            points,
            hi,
            ht,
            self.has_colour,
            unseen,
            parts,
        )
    }
}
