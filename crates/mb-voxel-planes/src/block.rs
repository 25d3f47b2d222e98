//! The storage unit of the map: a block of 8×8×8 voxels with an occupancy mask and its occupied
//! voxels' statistics packed in local order.
//!
//! Keys are implicit (block key plus a bit of the mask), so a voxel costs its 88 bytes of
//! statistics plus a share of the block's 128-byte header, and its 26 neighbours are a mask
//! test and a popcount away instead of 26 hash lookups. Local index `l = lx·64 + ly·8 + lz`
//! (word `lx` of the mask, bit `ly·8 + lz`); voxels are stored in increasing `l`, which is the
//! key order within the block (see [`crate::VoxelKey`]'s `Ord`).

use crate::key::VoxelKey;
use crate::stats::{AttrSums, VoxelStats, MAX_VOXEL_POINTS};

/// A 512-bit set of local voxel positions: word `lx`, bit `ly·8 + lz`.
pub(crate) type Mask = [u64; 8];

/// A voxel to be added to a block: its block key, local index, and where the caller keeps its
/// statistics and attributes (read through the caller's source function, so the 100-odd
/// bytes are not copied into the pending list).
#[derive(Debug, Clone, Copy)]
pub(crate) struct PendingVoxel {
    /// Block key (block units).
    pub block: VoxelKey,
    /// Local index in the block.
    pub local: u16,
    /// Location of the statistics, as the caller's source function understands it.
    pub src: [u32; 2],
}

/// One occupied block.
#[derive(Debug, Clone, Default)]
pub(crate) struct Block {
    /// Occupied local positions.
    pub occ: Mask,
    /// `rank[w]`: occupied positions in words `0..w` (so a voxel's index is one popcount away).
    pub rank: [u16; 8],
    /// Statistics of the occupied voxels, in increasing local index (exactly sized).
    pub stats: Vec<VoxelStats>,
    /// Attribute sums, parallel to `stats`, or empty when the map carries no attributes.
    pub attrs: Vec<AttrSums>,
}

/// Word and bit of a local index.
#[inline(always)]
pub(crate) fn split_local(l: u16) -> (usize, u32) {
    ((l >> 6) as usize, (l & 63) as u32)
}

/// The local index of voxel `k` inside its block.
#[inline(always)]
pub(crate) fn local_of(k: VoxelKey) -> u16 {
    (((k.x & 7) << 6) | ((k.y & 7) << 3) | (k.z & 7)) as u16
}

/// The voxel at local index `l` of block `block`.
#[inline(always)]
pub(crate) fn key_at(block: VoxelKey, l: u16) -> VoxelKey {
    let l = l as i32;
    VoxelKey::new(
        (block.x << 3) | (l >> 6),
        (block.y << 3) | ((l >> 3) & 7),
        (block.z << 3) | (l & 7),
    )
}

/// Iterate the set bits of a mask as local indices, increasing.
pub(crate) fn mask_iter(m: &Mask) -> impl Iterator<Item = u16> + '_ {
    m.iter().enumerate().flat_map(|(w, &word)| {
        let mut bits = word;
        std::iter::from_fn(move || {
            if bits == 0 {
                return None;
            }
            let b = bits.trailing_zeros();
            bits &= bits - 1;
            Some(((w as u16) << 6) | b as u16)
        })
    })
}

impl Block {
    /// Number of occupied voxels.
    #[inline]
    pub fn len(&self) -> usize {
        self.stats.len()
    }

    /// Position in `stats` of local index `l`, if occupied.
    #[inline(always)]
    pub fn index_of(&self, l: u16) -> Option<usize> {
        let (w, b) = split_local(l);
        let word = self.occ[w];
        if (word >> b) & 1 == 0 {
            return None;
        }
        Some(self.rank[w] as usize + (word & ((1u64 << b) - 1)).count_ones() as usize)
    }

    /// Recompute `rank` after `occ` changed.
    pub(crate) fn rerank(&mut self) {
        let mut r = 0u16;
        for w in 0..8 {
            self.rank[w] = r;
            r += self.occ[w].count_ones() as u16;
        }
    }

    /// Statistics at local index `l`.
    #[inline(always)]
    pub fn get(&self, l: u16) -> Option<&VoxelStats> {
        self.index_of(l).map(|i| &self.stats[i])
    }

    /// Merge the voxels `all[i]` for `i` in `order` (sorted by local index; equal indices
    /// merged in their order; statistics read through `src`) into the block; an index already occupied is merged into the
    /// existing voxel. Attributes are kept when `with_attrs`. Returns a local index whose count
    /// would reach [`MAX_VOXEL_POINTS`] (its excess is dropped), if any.
    pub fn insert_new<'s>(
        &mut self,
        order: &[u32],
        all: &[PendingVoxel],
        src: &impl Fn([u32; 2]) -> (&'s VoxelStats, AttrSums),
        with_attrs: bool,
    ) -> Option<u16> {
        let pick = |i: usize| order.get(i).map(|&j| &all[j as usize]);
        let mut added = 0;
        let mut prev = None;
        for e in order.iter().map(|&j| &all[j as usize]) {
            if prev != Some(e.local) && self.index_of(e.local).is_none() {
                added += 1;
            }
            prev = Some(e.local);
        }
        let n = self.stats.len() + added;
        let mut stats = Vec::with_capacity(n);
        let mut attrs = Vec::with_capacity(if with_attrs { n } else { 0 });
        let old_occ = self.occ;
        let mut old = mask_iter(&old_occ).peekable();
        let (mut j, mut i) = (0, 0);
        let mut overflow = None;
        loop {
            let (o, l) = match (old.peek(), pick(i)) {
                (None, None) => break,
                (o, e) => (o.copied(), e.map(|e| e.local)),
            };
            let (mut st, mut at) = (VoxelStats::default(), AttrSums::default());
            // A new voxel starts as a copy of its first part (not 0 + part: that would turn a
            // stored −0.0 into +0.0, and a loaded map would not save to the same bytes).
            let mut fresh = true;
            if let Some(o) = o.filter(|&o| l.is_none_or(|l| o <= l)) {
                fresh = false;
                old.next();
                st = self.stats[j];
                at = self.attrs.get(j).copied().unwrap_or_default();
                j += 1;
                if l != Some(o) {
                    stats.push(st);
                    if with_attrs {
                        attrs.push(at);
                    }
                    continue;
                }
            }
            let Some(l) = l else { break };
            while let Some(e) = pick(i).filter(|e| e.local == l) {
                let (es, ea) = src(e.src);
                if fresh {
                    (st, at) = (*es, ea);
                    fresh = false;
                } else if st.n as u64 + es.n as u64 >= u64::from(MAX_VOXEL_POINTS) {
                    overflow = overflow.or(Some(l));
                } else {
                    st.merge(es);
                    at.merge(&ea);
                }
                i += 1;
            }
            let (w, b) = split_local(l);
            self.occ[w] |= 1 << b;
            stats.push(st);
            if with_attrs {
                attrs.push(at);
            }
        }
        self.stats = stats;
        self.attrs = attrs;
        self.rerank();
        overflow
    }

    /// Add the statistics of a dense block of parts (`parts[l]` for every `l` set in
    /// `touched`; `part_attrs` likewise, or none) and keep attribute sums when `with_attrs`.
    /// Returns the voxels added and a voxel whose count would overflow, if any (that voxel
    /// keeps its old statistics).
    pub fn add_dense(
        &mut self,
        touched: &Mask,
        parts: &[VoxelStats],
        part_attrs: Option<&[AttrSums]>,
        with_attrs: bool,
    ) -> (usize, Option<u16>) {
        let part_attr = |l: u16| part_attrs.map_or_else(AttrSums::default, |a| a[l as usize]);
        let fits = |old: &VoxelStats, part: &VoxelStats| {
            u64::from(old.n) + u64::from(part.n) < u64::from(MAX_VOXEL_POINTS)
        };
        let mut overflow = None;
        if touched.iter().zip(&self.occ).all(|(t, o)| t & !o == 0) {
            // Every voxel is already here: merge in place.
            if with_attrs {
                self.ensure_attrs();
            }
            for l in mask_iter(touched) {
                let Some(j) = self.index_of(l) else { continue };
                if !fits(&self.stats[j], &parts[l as usize]) {
                    overflow = overflow.or(Some(l));
                    continue;
                }
                self.stats[j].merge(&parts[l as usize]);
                if with_attrs {
                    self.attrs[j].merge(&part_attr(l));
                }
            }
            return (0, overflow);
        }
        // New voxels: rebuild the packed arrays in local order over the union of the masks. A
        // new voxel is a copy of its part (not 0 + part, which would turn −0.0 into +0.0).
        let mut union = self.occ;
        for (u, t) in union.iter_mut().zip(touched) {
            *u |= t;
        }
        let n = union.iter().map(|w| w.count_ones() as usize).sum::<usize>();
        let added = n - self.stats.len();
        let mut stats = Vec::with_capacity(n);
        let mut attrs = Vec::with_capacity(if with_attrs { n } else { 0 });
        let mut j = 0;
        for l in mask_iter(&union) {
            let (w, b) = split_local(l);
            let old = (self.occ[w] >> b) & 1 == 1;
            let new = (touched[w] >> b) & 1 == 1;
            let (mut st, mut at) = if old {
                j += 1;
                (
                    self.stats[j - 1],
                    self.attrs.get(j - 1).copied().unwrap_or_default(),
                )
            } else {
                (parts[l as usize], part_attr(l))
            };
            if old && new {
                if fits(&st, &parts[l as usize]) {
                    st.merge(&parts[l as usize]);
                    at.merge(&part_attr(l));
                } else {
                    overflow = overflow.or(Some(l));
                }
            }
            stats.push(st);
            if with_attrs {
                attrs.push(at);
            }
        }
        self.occ = union;
        self.stats = stats;
        self.attrs = attrs;
        self.rerank();
        (added, overflow)
    }

    /// Drop the voxels left with no points (after subtractions).
    pub fn drop_empty(&mut self) {
        if self.stats.iter().all(|s| s.n > 0) {
            return;
        }
        let keep: Vec<bool> = self.stats.iter().map(|s| s.n > 0).collect();
        for (l, &k) in mask_iter(&self.occ.clone()).zip(&keep) {
            if !k {
                let (w, b) = split_local(l);
                self.occ[w] &= !(1 << b);
            }
        }
        let mut it = keep.iter();
        self.stats.retain(|_| it.next().copied().unwrap_or(false));
        if !self.attrs.is_empty() {
            let mut it = keep.iter();
            self.attrs.retain(|_| it.next().copied().unwrap_or(false));
        }
        self.stats.shrink_to_fit();
        self.attrs.shrink_to_fit();
        self.rerank();
    }

    /// Make sure attributes are stored (all zero so far) for every voxel.
    pub fn ensure_attrs(&mut self) {
        if self.attrs.len() != self.stats.len() {
            self.attrs.resize(self.stats.len(), AttrSums::default());
            self.attrs.shrink_to_fit();
        }
    }

    /// Heap bytes held by the block's arrays.
    pub fn heap_bytes(&self) -> usize {
        self.stats.capacity() * std::mem::size_of::<VoxelStats>()
            + self.attrs.capacity() * std::mem::size_of::<AttrSums>()
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn local_index_round_trips_and_orders_like_keys() {
        for &(x, y, z) in &[(0, 0, 0), (-1, 7, -9), (15, -16, 3), (-8, -8, -8)] {
            let k = VoxelKey::new(x, y, z);
            let b = VoxelKey::new(x >> 3, y >> 3, z >> 3);
            assert_eq!(key_at(b, local_of(k)), k);
        }
        let m: Mask = [1 | (1 << 63), 0, 1 << 9, 0, 0, 0, 0, 1 << 5];
        let got: Vec<u16> = mask_iter(&m).collect();
        assert_eq!(got, vec![0, 63, 128 + 9, 7 * 64 + 5]);
    }
}
