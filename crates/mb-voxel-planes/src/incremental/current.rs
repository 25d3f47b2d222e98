//! The current mesh of the incremental map, cut from the cache.

use mb_core::TriangleMesh;
use rayon::prelude::*;

use crate::block::{key_at, mask_iter};
use crate::incremental::cache::CachedBlock;
use crate::incremental::incremental_map::IncrementalMap;
use crate::key::VoxelKey;
use crate::mesh::polygon::{Polygon, VoxelPolygons};

impl IncrementalMap {
    /// The current polygons (as of the last [`IncrementalMap::update`]), sorted by key: cut from the
    /// cached plane records, in parallel over blocks (identical to `mesh()` of the map).
    pub fn polygons(&self) -> VoxelPolygons {
        let mut blocks: Vec<(&VoxelKey, &CachedBlock)> = self.cache.blocks.iter().collect();
        blocks.sort_unstable_by(|a, b| a.0.cmp_xyz(b.0));
        let s = self.map.voxel_size();
        let polygons: Vec<Polygon> = blocks
            .par_iter()
            .with_min_len(16)
            .flat_map_iter(|(bk, b)| {
                mask_iter(&b.polygon_mask)
                    .zip(&b.records)
                    .filter_map(move |(l, r)| r.polygon(key_at(**bk, l), s))
            })
            .collect();
        let (has_intensity, has_temperature) = self.map.has_attributes();
        VoxelPolygons {
            polygons,
            has_intensity,
            has_temperature,
            has_source: self.cache.params.is_some_and(|p| p.fill.uses_levels()),
        }
    }

    /// The current mesh (as of the last [`IncrementalMap::update`]).
    pub fn current_mesh(&self) -> TriangleMesh {
        self.polygons().to_triangle_mesh()
    }
}
