//! The incremental mesh cache: per block, the plane records of the last update.

use crate::block::{split_local, Mask};
use crate::key::{KeyMap, VoxelKey};
use crate::mesh::params::MeshParams;
use crate::mesh::plane_record::PlaneRecord;

/// The cache of incremental meshing, owned by the [`crate::incremental::IncrementalMap`]:
/// the plane records of its last update by block, and the parameters they were solved with.
#[derive(Debug, Clone, Default)]
pub(crate) struct MeshCache {
    /// Plane records by block key (block units).
    pub blocks: KeyMap<CachedBlock>,
    /// The parameters of the last update (`None` before the first, or after a load or coarsen).
    pub params: Option<MeshParams>,
}

impl MeshCache {
    /// Bytes held: the block table (with its control bytes) and the record arrays.
    pub(crate) fn heap_bytes(&self) -> usize {
        let cap = self.blocks.capacity();
        (cap * 8 / 7 + 1) * (std::mem::size_of::<(VoxelKey, CachedBlock)>() + 1)
            + self
                .blocks
                .values()
                .map(CachedBlock::heap_bytes)
                .sum::<usize>()
    }
}

/// The polygons of one block kept by incremental meshing: which voxels have one, and their
/// plane records in local order.
#[derive(Debug, Clone, Default)]
pub(crate) struct CachedBlock {
    /// Voxels with a polygon.
    pub(crate) polygon_mask: Mask,
    /// Of them, those whose plane is the fill's (not their own window's).
    pub(crate) fill_mask: Mask,
    /// Their plane records, in local order.
    pub(crate) records: Vec<PlaneRecord>,
}

impl CachedBlock {
    /// Heap bytes of the record array.
    pub(crate) fn heap_bytes(&self) -> usize {
        self.records.capacity() * std::mem::size_of::<PlaneRecord>()
    }

    pub(crate) fn index_of(&self, l: u16) -> Option<usize> {
        let (w, b) = split_local(l);
        if (self.polygon_mask[w] >> b) & 1 == 0 {
            return None;
        }
        let r = self.polygon_mask[..w]
            .iter()
            .map(|v| v.count_ones())
            .sum::<u32>()
            + (self.polygon_mask[w] & ((1u64 << b) - 1)).count_ones();
        Some(r as usize)
    }

    pub(crate) fn get(&self, l: u16) -> Option<&PlaneRecord> {
        self.records.get(self.index_of(l)?)
    }

    pub(crate) fn push(&mut self, l: u16, r: PlaneRecord) {
        let (w, b) = split_local(l);
        self.polygon_mask[w] |= 1 << b;
        self.fill_mask[w] |= u64::from(r.is_fill()) << b;
        self.records.push(r);
    }

    /// Replace the record of voxel `l` (which has one, at position `i`).
    pub(crate) fn replace(&mut self, l: u16, i: usize, r: PlaneRecord) {
        let (w, b) = split_local(l);
        self.fill_mask[w] = (self.fill_mask[w] & !(1 << b)) | (u64::from(r.is_fill()) << b);
        self.records[i] = r;
    }

    /// The voxels of `occupied` whose polygon a change nearby can alter through the fill:
    /// those with a fill plane and those with no polygon.
    pub(crate) fn fill_candidates(&self, occupied: &Mask) -> Mask {
        std::array::from_fn(|w| occupied[w] & (!self.polygon_mask[w] | self.fill_mask[w]))
    }
}
