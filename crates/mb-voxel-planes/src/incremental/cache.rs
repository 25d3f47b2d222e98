//! The incremental mesh cache: per block, the plane records of the last update.

use crate::block::{split_local, Mask};
use crate::key::{KeyMap, VoxelKey};
use crate::mesh::params::MeshParams;
use crate::mesh::plane_record::PlaneRecord;
use crate::mesh::polygon::PlaneSource;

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
    /// Of the fill's, the last level the fill read, two bits a voxel (bit `i` of the level in
    /// `fill_level[i]`): `L` for a plane of level `L`, 3 for a splat. What an update asks of
    /// every fill voxel around a change ([`crate::incremental::fill_reach`]), kept beside the
    /// masks so it does not read the records.
    pub(crate) fill_level: [Mask; 2],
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
        self.set_fill(w, b, &r);
        self.records.push(r);
    }

    /// Replace the record of voxel `l` (which has one, at position `i`).
    pub(crate) fn replace(&mut self, l: u16, i: usize, r: PlaneRecord) {
        let (w, b) = split_local(l);
        self.set_fill(w, b, &r);
        self.records[i] = r;
    }

    /// Set the fill bits of the voxel at word `w`, bit `b` from its record `r`.
    fn set_fill(&mut self, w: usize, b: u32, r: &PlaneRecord) {
        let level = match r.source() {
            PlaneSource::Window => 0,
            PlaneSource::Level(level) => level.min(3),
            PlaneSource::Splat => 3,
        };
        self.fill_mask[w] = (self.fill_mask[w] & !(1 << b)) | (u64::from(r.is_fill()) << b);
        for (i, plane) in self.fill_level.iter_mut().enumerate() {
            plane[w] = (plane[w] & !(1 << b)) | (u64::from((level >> i) & 1) << b);
        }
    }

    /// The last level the fill read for voxel `l` (see [`CachedBlock::fill_level`]); `None`
    /// when it has no polygon or its own window's plane.
    pub(crate) fn fill_level_of(&self, l: u16) -> Option<u8> {
        let (w, b) = split_local(l);
        let bit = |m: &Mask| ((m[w] >> b) & 1) as u8;
        (bit(&self.polygon_mask) & bit(&self.fill_mask) == 1)
            .then(|| bit(&self.fill_level[0]) | (bit(&self.fill_level[1]) << 1))
    }

    /// The voxels of `occupied` whose polygon a change nearby can alter through the fill:
    /// those with a fill plane and those with no polygon.
    pub(crate) fn fill_candidates(&self, occupied: &Mask) -> Mask {
        std::array::from_fn(|w| occupied[w] & (!self.polygon_mask[w] | self.fill_mask[w]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::params::PlanarityClass;
    use crate::mesh::plane_record::RecordLabels;

    fn record(source: PlaneSource) -> PlaneRecord {
        let labels = RecordLabels {
            planarity: 0.5,
            class: PlanarityClass::Planar,
            window_points: 3,
            source,
            extent: 1.0,
            intensity: None,
            temperature: None,
            colour: None,
        };
        PlaneRecord::from_plane([0.0, 0.0, 1.0], 0.5, None, labels)
    }

    /// The fill level kept in the masks is the one of the record, through pushes and
    /// replacements; voxels without a polygon or with their own window's plane have none.
    #[test]
    fn fill_levels_follow_the_records() {
        let sources = [
            PlaneSource::Window,
            PlaneSource::Level(0),
            PlaneSource::Level(1),
            PlaneSource::Level(2),
            PlaneSource::Level(3),
            PlaneSource::Splat,
        ];
        let expect = |s: PlaneSource| match s {
            PlaneSource::Window => None,
            PlaneSource::Level(l) => Some(l),
            PlaneSource::Splat => Some(3),
        };
        let mut block = CachedBlock::default();
        // Local indices in increasing order, spread over the block's words.
        let sorted: Vec<u16> = (0..sources.len() as u16).map(|i| i * 97).collect();
        for (i, l) in sorted.iter().enumerate() {
            block.push(*l, record(sources[i]));
        }
        for (i, l) in sorted.iter().enumerate() {
            assert_eq!(block.fill_level_of(*l), expect(sources[i]), "voxel {l}");
            assert_eq!(block.get(*l).map(PlaneRecord::source), Some(sources[i]));
        }
        assert_eq!(block.fill_level_of(511), None, "no polygon");
        // Replace each record with the next source: the levels follow.
        for (i, l) in sorted.iter().enumerate() {
            let next = sources[(i + 1) % sources.len()];
            let at = block.index_of(*l).unwrap_or(usize::MAX);
            block.replace(*l, at, record(next));
            assert_eq!(block.fill_level_of(*l), expect(next), "voxel {l} replaced");
        }
    }
}
