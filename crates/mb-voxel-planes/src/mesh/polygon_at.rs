//! One voxel's polygon through hash lookups.

use crate::key::VoxelKey;
use crate::map::VoxelMap;
use crate::mesh::fit::fit;
use crate::mesh::params::MeshParams;
use crate::mesh::plane_record::make_polygon;
use crate::mesh::polygon::Polygon;
use crate::mesh::window::window_of;

impl VoxelMap {
    /// The polygon of one voxel computed from the map through hash lookups (bit-identical to
    /// the batch and incremental paths, which find the window through the block masks).
    pub fn polygon_at(&self, key: VoxelKey, params: &MeshParams) -> Option<Polygon> {
        let own = self.get(key)?;
        let w = window_of(params.window, own, |dx, dy, dz| {
            self.get(key.offset(dx, dy, dz))
        });
        let f = fit(&w, params)?;
        make_polygon(key, own, &f, self.voxel_size(), self.attributes(key))
    }
}
