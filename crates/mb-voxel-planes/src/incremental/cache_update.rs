//! Updating one block's cached plane records with freshly solved ones.

use crate::block::{key_at, mask_iter};
use crate::incremental::cache::CachedBlock;
use crate::incremental::delta::MeshDelta;
use crate::key::VoxelKey;
use crate::mesh::plane_record::PlaneRecord;
use crate::mesh::polygon::NO_POLYGON;

/// Updates one block's cached plane records with freshly solved ones (given in local order):
/// in place where a voxel keeps a polygon, by one merge where voxels gain or lose one. The
/// block's changes are appended to the delta being built (blocks in increasing order).
pub(crate) struct CacheUpdate<'d> {
    key: VoxelKey,
    voxel_size: f64,
    block: CachedBlock,
    delta: &'d mut MeshDelta,
    /// Gains (`Some`) and losses (`None`), applied by [`CacheUpdate::finish`].
    structural: Vec<(u16, Option<PlaneRecord>)>,
}

impl<'d> CacheUpdate<'d> {
    pub(crate) fn new(
        key: VoxelKey,
        voxel_size: f64,
        block: CachedBlock,
        delta: &'d mut MeshDelta,
    ) -> Self {
        Self {
            key,
            voxel_size,
            block,
            delta,
            structural: Vec::new(),
        }
    }

    /// The new plane record of voxel `l`, if it has one. A record equal to the cached one
    /// gives the same polygon; any other is cut straight into the delta (and counts as none
    /// if its plane misses the cube).
    pub(crate) fn put(&mut self, l: u16, r: Option<&PlaneRecord>) {
        let old = self.block.index_of(l);
        let cut = match (old, r) {
            (Some(i), Some(r)) if self.block.records[i] == *r => return,
            (_, Some(r)) => {
                let key = key_at(self.key, l);
                let changed = &mut self.delta.changed;
                changed.push((key, NO_POLYGON));
                let made = changed
                    .last_mut()
                    .is_some_and(|(_, p)| r.write_polygon(p, key, self.voxel_size));
                if !made {
                    changed.pop();
                }
                made.then_some(r)
            }
            (_, None) => None,
        };
        match (old, cut) {
            (Some(i), Some(r)) => self.block.replace(l, i, *r),
            (None, Some(r)) => self.structural.push((l, Some(*r))),
            (Some(_), None) => {
                self.structural.push((l, None));
                self.delta.deleted.push(key_at(self.key, l));
            }
            (None, None) => {}
        }
    }

    /// Apply the gains and losses; the block's new records.
    pub(crate) fn finish(mut self) -> CachedBlock {
        if self.structural.is_empty() {
            return self.block;
        }
        let old = std::mem::take(&mut self.block);
        let gains = self.structural.iter().filter(|e| e.1.is_some()).count();
        self.block.records.reserve_exact(old.records.len() + gains);
        let mut s = self.structural.iter().peekable();
        for (l, r) in mask_iter(&old.polygon_mask).zip(&old.records) {
            while let Some((sl, sr)) = s.next_if(|e| e.0 < l) {
                if let Some(sr) = sr {
                    self.block.push(*sl, *sr);
                }
            }
            if s.next_if(|e| e.0 == l).is_none() {
                self.block.push(l, *r);
            }
        }
        for (sl, sr) in s {
            if let Some(sr) = sr {
                self.block.push(*sl, *sr);
            }
        }
        self.block
    }
}
