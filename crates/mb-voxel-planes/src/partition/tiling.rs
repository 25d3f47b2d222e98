//! The tiling of the voxel key space into cubes of whole blocks, and the halo a tile needs.

use crate::key::VoxelKey;
use crate::mesh::{FillStrategy, MeshParams, WindowMode};

/// Voxels along one edge of a block (the map's storage unit).
const BLOCK_EDGE: i64 = 8;

/// The index of one tile: tile `(i, j, k)` holds the blocks `b` with
/// `floor(b.x / tile_blocks) = i` (and so on per axis). Ordered `(i, j, k)` lexicographically.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
pub struct TileId {
    /// Index along x.
    pub i: i32,
    /// Index along y.
    pub j: i32,
    /// Index along z.
    pub k: i32,
}

impl TileId {
    /// A tile id from its three indices.
    pub const fn new(i: i32, j: i32, k: i32) -> Self {
        Self { i, j, k }
    }

    /// The id as `[i, j, k]`.
    pub const fn to_array(self) -> [i32; 3] {
        [self.i, self.j, self.k]
    }
}

/// Cubic tiles of `tile_blocks`³ blocks (`8·tile_blocks` voxels per edge), aligned to the
/// key origin.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Tiling {
    tile_blocks: i32,
}

impl Tiling {
    /// Tiles of `tile_blocks` blocks per edge; `None` unless `1 ≤ tile_blocks ≤ 2^20`.
    pub fn new(tile_blocks: u32) -> Option<Self> {
        (1..=1 << 20).contains(&tile_blocks).then_some(Self {
            tile_blocks: tile_blocks as i32,
        })
    }

    /// Blocks per tile edge.
    pub fn tile_blocks(self) -> u32 {
        self.tile_blocks as u32
    }

    /// The tile holding block `b` (a key in block units, [`VoxelKey::block`]).
    #[inline]
    pub fn tile_of_block(self, b: VoxelKey) -> TileId {
        let t = self.tile_blocks;
        TileId::new(b.x.div_euclid(t), b.y.div_euclid(t), b.z.div_euclid(t))
    }

    /// The tile holding voxel `key`.
    #[inline]
    pub fn tile_of(self, key: VoxelKey) -> TileId {
        self.tile_of_block(key.block())
    }

    /// Whether block `b` lies in tile `tile` or within `halo` blocks of it (per axis).
    #[inline]
    pub fn in_halo(self, b: VoxelKey, tile: TileId, halo: u32) -> bool {
        let (t, h) = (i64::from(self.tile_blocks), i64::from(halo));
        let near = |c: i32, i: i32| {
            let lo = i64::from(i) * t;
            (lo - h..lo + t + h).contains(&i64::from(c))
        };
        near(b.x, tile.i) && near(b.y, tile.j) && near(b.z, tile.k)
    }

    /// Every tile whose block range, widened by `halo` blocks, holds block `b`: its own tile
    /// and, near a tile face, the neighbours across it (at most 8 for a halo smaller than a
    /// tile), in `(i, j, k)` order.
    pub fn tiles_near_block(self, b: VoxelKey, halo: u32) -> impl Iterator<Item = TileId> {
        let (t, h) = (i64::from(self.tile_blocks), i64::from(halo));
        // Tiles i with i·t − h ≤ c < (i+1)·t + h, i.e. floor((c − h)/t) ..= floor((c + h)/t),
        // computed in i64 so keys near the range's ends do not overflow.
        let range = move |c: i32| {
            let c = i64::from(c);
            let lo = (c - h).div_euclid(t) as i32;
            let hi = (c + h).div_euclid(t) as i32;
            lo..=hi
        };
        let (rx, ry, rz) = (range(b.x), range(b.y), range(b.z));
        rx.flat_map(move |i| {
            let rz = rz.clone();
            ry.clone()
                .flat_map(move |j| rz.clone().map(move |k| TileId::new(i, j, k)))
        })
    }

    /// The tile's voxel keys: `(min, max)` per axis, both inclusive.
    pub fn voxel_bounds(self, tile: TileId) -> (VoxelKey, VoxelKey) {
        let edge = i64::from(self.tile_blocks) * BLOCK_EDGE;
        let lo = |i: i32| (i64::from(i) * edge).clamp(i64::from(i32::MIN), i64::from(i32::MAX));
        let hi = |i: i32| {
            (i64::from(i) * edge + edge - 1).clamp(i64::from(i32::MIN), i64::from(i32::MAX))
        };
        (
            VoxelKey::new(lo(tile.i) as i32, lo(tile.j) as i32, lo(tile.k) as i32),
            VoxelKey::new(hi(tile.i) as i32, hi(tile.j) as i32, hi(tile.k) as i32),
        )
    }

    /// The tile's extent in the world frame for voxel size `s`: minimum and maximum corner.
    pub fn world_bounds(self, tile: TileId, voxel_size: f64) -> ([f64; 3], [f64; 3]) {
        let (lo, hi) = self.voxel_bounds(tile);
        let hi = hi.offset(1, 1, 1);
        (
            lo.to_array().map(|c| f64::from(c) * voxel_size),
            hi.to_array().map(|c| f64::from(c) * voxel_size),
        )
    }
}

/// The halo, in blocks, that meshing a tile with `params` reads around it (see the module
/// doc): 0 for the single window without the fill, else 1.
pub fn halo_blocks(params: &MeshParams) -> u32 {
    if params.window == WindowMode::Single && params.fill == FillStrategy::None {
        0
    } else {
        1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiles_and_halos_agree() {
        let t = Tiling::new(3).unwrap();
        assert!(Tiling::new(0).is_none());
        assert_eq!(t.tile_of(VoxelKey::new(-1, 0, 23)), TileId::new(-1, 0, 0));
        assert_eq!(
            t.tile_of(VoxelKey::new(-24, 24, -25)),
            TileId::new(-1, 1, -2)
        );
        for bx in -8..8 {
            for halo in 0..3 {
                let b = VoxelKey::new(bx, 2, -3);
                let near: Vec<TileId> = t.tiles_near_block(b, halo).collect();
                for i in -5..5 {
                    for j in -3..3 {
                        for k in -4..3 {
                            let tile = TileId::new(i, j, k);
                            assert_eq!(near.contains(&tile), t.in_halo(b, tile, halo));
                        }
                    }
                }
                assert!(near.contains(&t.tile_of_block(b)));
                assert!(near.windows(2).all(|w| w[0] < w[1]));
            }
        }
        let (lo, hi) = t.voxel_bounds(TileId::new(-1, 0, 2));
        assert_eq!((lo.x, hi.x, lo.z, hi.z), (-24, -1, 48, 71));
        assert_eq!(t.tile_of(lo), t.tile_of(hi));
        assert_ne!(t.tile_of(hi.offset(1, 0, 0)), t.tile_of(hi));
    }

    #[test]
    fn halo_by_parameters() {
        let mut p = MeshParams::default();
        assert_eq!(halo_blocks(&p), 1);
        p.fill = FillStrategy::None;
        assert_eq!(halo_blocks(&p), 0);
        p.window = WindowMode::Octant;
        assert_eq!(halo_blocks(&p), 1);
    }
}
