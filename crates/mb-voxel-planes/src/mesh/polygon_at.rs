//! One voxel's polygon through hash lookups.

use crate::key::VoxelKey;
use crate::map::VoxelMap;
use crate::mesh::fill::{fill_record, FillVoxel, LevelFits};
use crate::mesh::fit::{away_from, fit};
use crate::mesh::neighbourhood::BlockNeighbourhood;
use crate::mesh::params::MeshParams;
use crate::mesh::plane_record::PlaneRecord;
use crate::mesh::polygon::Polygon;
use crate::mesh::window::window_of;

impl VoxelMap {
    /// The polygon of one voxel computed from the map through hash lookups (bit-identical to
    /// the batch and incremental paths, which find the window through the block masks), with
    /// the fill where its window has no plane.
    pub fn polygon_at(&self, key: VoxelKey, params: &MeshParams) -> Option<Polygon> {
        let own = self.get(key)?;
        let w = window_of(params.window, own, |dx, dy, dz| {
            self.get(key.offset(dx, dy, dz))
        });
        let attrs = self.attributes(key);
        let unseen = self.unseen_centroid();
        let corner = key.to_array().map(f64::from);
        let record = match fit(&w, params, || away_from(unseen, corner, own.mean())) {
            Some(f) => PlaneRecord::new(own, &f, attrs, params).filter(|r| r.kept_by(params)),
            None => {
                let bk = key.block();
                let mut blocks = BlockNeighbourhood::new(bk, |k| self.block(k));
                let mut memo = LevelFits::default();
                let voxel = FillVoxel { key, own, attrs };
                fill_record(&mut blocks, bk, voxel, params, unseen, &mut memo)
            }
        }?;
        record.polygon(key, self.voxel_size())
    }
}
