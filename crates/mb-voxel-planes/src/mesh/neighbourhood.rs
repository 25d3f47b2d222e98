//! Neighbour lookups through the block masks: the 27 blocks around a block, a voxel's window
//! neighbours, the change masks.

use crate::block::{split_local, Block, Mask};
use crate::key::VoxelKey;
use crate::mesh::window::Neighbours;
use crate::stats::VoxelStats;

/// Something kept per block (a block, a change mask) for the 27 blocks around one block,
/// each looked up once, on first use.
pub(crate) struct BlockNeighbourhood<'a, T, F: Fn(VoxelKey) -> Option<&'a T>> {
    key: VoxelKey,
    lookup: F,
    cache: [Option<Option<&'a T>>; 27],
}

impl<'a, T, F: Fn(VoxelKey) -> Option<&'a T>> BlockNeighbourhood<'a, T, F> {
    pub(crate) fn new(key: VoxelKey, lookup: F) -> Self {
        Self {
            key,
            lookup,
            cache: [None; 27],
        }
    }

    /// With every neighbour already known (`near[(ox+1)*9 + (oy+1)*3 + (oz+1)]`): `lookup` is
    /// never called.
    pub(crate) fn known(key: VoxelKey, lookup: F, near: &[Option<&'a T>; 27]) -> Self {
        Self {
            key,
            lookup,
            cache: near.map(Some),
        }
    }

    /// The item of the block at offset `(ox, oy, oz)` (each in `-1..=1`).
    #[inline(always)]
    pub(crate) fn get(&mut self, ox: i32, oy: i32, oz: i32) -> Option<&'a T> {
        match self.cache[((ox + 1) * 9 + (oy + 1) * 3 + (oz + 1)) as usize] {
            Some(v) => v,
            None => self.fill(ox, oy, oz),
        }
    }

    /// Look the block up and cache it: out of line, so the hit path above stays small enough
    /// to inline into the window merge.
    #[cold]
    #[inline(never)]
    fn fill(&mut self, ox: i32, oy: i32, oz: i32) -> Option<&'a T> {
        let v = (self.lookup)(self.key.offset(ox, oy, oz));
        self.cache[((ox + 1) * 9 + (oy + 1) * 3 + (oz + 1)) as usize] = Some(v);
        v
    }
}

/// The local index and block offset of `(x, y, z)` given in a block's local coordinates
/// (each in `-8..16`).
#[inline(always)]
pub(crate) fn locate(x: i32, y: i32, z: i32) -> ((i32, i32, i32), u16) {
    let l = (((x & 7) << 6) | ((y & 7) << 3) | (z & 7)) as u16;
    ((x >> 3, y >> 3, z >> 3), l)
}

/// The statistics of the voxel at `(x, y, z)` in `centre`'s local coordinates.
#[inline(always)]
pub(crate) fn stats_near<'a>(
    centre: &'a Block,
    around: &mut BlockNeighbourhood<'a, Block, impl Fn(VoxelKey) -> Option<&'a Block>>,
    x: i32,
    y: i32,
    z: i32,
) -> Option<&'a VoxelStats> {
    let ((ox, oy, oz), l) = locate(x, y, z);
    let b = if (ox | oy | oz) == 0 {
        centre
    } else {
        around.get(ox, oy, oz)?
    };
    b.get(l)
}

/// The neighbours of the voxel at `at` (local coordinates) of `block`.
pub(crate) struct WindowNeighbours<'a, 'b, F: Fn(VoxelKey) -> Option<&'a Block>> {
    pub(crate) block: &'a Block,
    pub(crate) around: &'b mut BlockNeighbourhood<'a, Block, F>,
    pub(crate) at: (i32, i32, i32),
}

impl<'a, F: Fn(VoxelKey) -> Option<&'a Block>> Neighbours<'a> for WindowNeighbours<'a, '_, F> {
    #[inline(always)]
    fn at(&mut self, dx: i32, dy: i32, dz: i32) -> Option<&'a VoxelStats> {
        let (x, y, z) = self.at;
        stats_near(self.block, self.around, x + dx, y + dy, z + dz)
    }
}

/// Whether the voxel at `(x, y, z)` (a block's local coordinates) is set in the change masks.
#[inline(always)]
pub(crate) fn changed_near<'a>(
    masks: &mut BlockNeighbourhood<'a, Mask, impl Fn(VoxelKey) -> Option<&'a Mask>>,
    x: i32,
    y: i32,
    z: i32,
) -> bool {
    let ((ox, oy, oz), l) = locate(x, y, z);
    let (w, b) = split_local(l);
    masks.get(ox, oy, oz).is_some_and(|m| (m[w] >> b) & 1 == 1)
}
