//! Row cursors over the sorted block list: the 27 blocks around each block, in order.

use crate::block::Block;
use crate::key::VoxelKey;

/// The 27 blocks around each block of a key-sorted block list, found by nine cursors, one
/// per row `(x+dx, y+dy)` of blocks, that walk the list in step with the block visited. The
/// batch mesh visits blocks in this order, so each cursor moves about one entry per block,
/// through memory in order, where a hash lookup per neighbour would miss the cache once the
/// map outgrows it.
pub(crate) struct BlockRows<'s, 'a> {
    blocks: &'s [(VoxelKey, &'a Block)],
    /// Per row, the first entry not before `(x+dx, y+dy, z-1)` of the last block visited.
    pos: [usize; 9],
}

impl<'s, 'a> BlockRows<'s, 'a> {
    /// Cursors placed for visiting `blocks[at..]` in order.
    pub(crate) fn new(blocks: &'s [(VoxelKey, &'a Block)], at: usize) -> Self {
        let mut pos = [0; 9];
        if let Some((k, _)) = blocks.get(at) {
            for (r, p) in pos.iter_mut().enumerate() {
                let t = k.offset(r as i32 / 3 - 1, r as i32 % 3 - 1, -1);
                *p = blocks.partition_point(|e| e.0.cmp_xyz(&t).is_lt());
            }
        }
        Self { blocks, pos }
    }

    /// The neighbours of `blocks[i]` (itself in the middle), indexed as [`BlockNeighbourhood`] does;
    /// `i` at or after the last block visited.
    pub(crate) fn around(&mut self, i: usize) -> [Option<&'a Block>; 27] {
        let mut near = [None; 27];
        let Some((k, _)) = self.blocks.get(i) else {
            return near;
        };
        for (r, p) in self.pos.iter_mut().enumerate() {
            let lo = k.offset(r as i32 / 3 - 1, r as i32 % 3 - 1, -1);
            while self
                .blocks
                .get(*p)
                .is_some_and(|e| e.0.cmp_xyz(&lo).is_lt())
            {
                *p += 1;
            }
            for (ek, eb) in self.blocks[*p..].iter().take(3) {
                let dz = ek.z - lo.z;
                if (ek.x, ek.y) != (lo.x, lo.y) || dz > 2 {
                    break;
                }
                near[r * 3 + dz as usize] = Some(*eb);
            }
        }
        near
    }
}
