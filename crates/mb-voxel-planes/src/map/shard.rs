//! One of the map's fixed shards and the merge of new voxels into its blocks.

use crate::block::{key_at, local_of, Block, PendingVoxel};
use crate::key::{KeyMap, VoxelKey};
use crate::stats::{AttrSums, VoxelStats};

/// One of the map's fixed shards: the blocks whose key hashes to it.
#[derive(Debug, Clone, Default)]
pub(crate) struct Shard {
    /// Occupied blocks with their keys, in no particular order.
    pub blocks: Vec<(VoxelKey, Block)>,
    /// Position in `blocks` by block key (a compact table: 16-byte slots).
    pub index: KeyMap<u32>,
    /// Occupied voxels in these blocks.
    pub voxels: usize,
    /// Voxels touched since the last update (with repeats; one entry per voxel and chunk).
    pub dirty: Vec<VoxelKey>,
}

impl Shard {
    #[inline]
    pub(crate) fn get(&self, k: VoxelKey) -> Option<&VoxelStats> {
        self.block(k.block())?.get(local_of(k))
    }

    /// The block of key `b`.
    #[inline]
    pub fn block(&self, b: VoxelKey) -> Option<&Block> {
        let i = *self.index.get(&b)?;
        self.blocks.get(i as usize).map(|e| &e.1)
    }

    /// Position of block `b` in `blocks`, created empty if absent.
    pub(crate) fn slot_or_insert(&mut self, b: VoxelKey) -> usize {
        let blocks = &mut self.blocks;
        *self.index.entry(b).or_insert_with(|| {
            blocks.push((b, Block::default()));
            (blocks.len() - 1) as u32
        }) as usize
    }

    /// Remove block `b` (swapping the last block into its place).
    pub(crate) fn remove_block(&mut self, b: VoxelKey) {
        let Some(i) = self.index.remove(&b) else {
            return;
        };
        self.blocks.swap_remove(i as usize);
        if let Some((moved, _)) = self.blocks.get(i as usize) {
            self.index.insert(*moved, i);
        }
    }

    /// Merge new voxels (any order; equal keys merged in their order) into the blocks.
    /// Returns a voxel whose count would overflow, if any (that voxel's new points are dropped).
    pub(crate) fn insert_pending<'s>(
        &mut self,
        pending: &[PendingVoxel],
        src: &impl Fn([u32; 2]) -> (&'s VoxelStats, AttrSums),
        with_attrs: bool,
    ) -> Option<VoxelKey> {
        // Group by block in first-seen order (a stable counting sort on a group id), then sort
        // each group by local index, stably: equal keys keep their order.
        let mut group_of: KeyMap<u32> =
            KeyMap::with_capacity_and_hasher(pending.len() / 16 + 4, Default::default());
        let mut firsts: Vec<u32> = Vec::new();
        let mut counts: Vec<u32> = Vec::new();
        // Scan order brings runs of voxels of one block: the last block's group skips the table.
        let mut last = (VoxelKey::new(i32::MIN, i32::MIN, i32::MIN), 0u32);
        let gid: Vec<u32> = pending
            .iter()
            .enumerate()
            .map(|(i, p)| {
                if p.block != last.0 {
                    let g = *group_of.entry(p.block).or_insert_with(|| {
                        firsts.push(i as u32);
                        counts.push(0);
                        (firsts.len() - 1) as u32
                    });
                    last = (p.block, g);
                }
                counts[last.1 as usize] += 1;
                last.1
            })
            .collect();
        drop(group_of);
        let mut start: Vec<u32> = Vec::with_capacity(counts.len() + 1);
        let mut acc = 0;
        start.push(0);
        for c in &counts {
            acc += c;
            start.push(acc);
        }
        let mut next = start.clone();
        let mut order = vec![0u32; pending.len()];
        for (i, &g) in gid.iter().enumerate() {
            order[next[g as usize] as usize] = i as u32;
            next[g as usize] += 1;
        }
        drop(gid);
        self.index.reserve(firsts.len());
        self.blocks.reserve(firsts.len());
        let mut overflow = None;
        let mut keyed: Vec<u64> = Vec::new();
        for (g, &first) in firsts.iter().enumerate() {
            let idx = &mut order[start[g] as usize..start[g + 1] as usize];
            // A group's indices are increasing, so sorting (local, index) pairs as integers
            // is the stable sort by local index, without indirection in the comparisons.
            keyed.clear();
            keyed.extend(
                idx.iter()
                    .map(|&i| (u64::from(pending[i as usize].local) << 32) | u64::from(i)),
            );
            keyed.sort_unstable();
            for (o, k) in idx.iter_mut().zip(&keyed) {
                *o = *k as u32;
            }
            let bk = pending[first as usize].block;
            let slot = self.slot_or_insert(bk);
            let blk = &mut self.blocks[slot].1;
            let before = blk.len();
            if let Some(l) = blk.insert_new(idx, pending, src, with_attrs) {
                overflow = overflow.or(Some(key_at(bk, l)));
            }
            self.voxels += blk.len() - before;
        }
        overflow
    }
}
