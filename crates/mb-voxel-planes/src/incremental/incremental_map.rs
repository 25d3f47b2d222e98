//! The map kept meshed: a [`VoxelMap`] and the plane records of its last update.

use nalgebra::Point3;

use crate::error::VoxelMapError;
use crate::incremental::cache::MeshCache;
use crate::map::{Contribution, PointAttributes, VoxelMap};

/// A [`VoxelMap`] kept meshed incrementally: the map plus the cache of the plane records of
/// its last [`IncrementalMap::update`], which re-meshes only what changed since.
///
/// Every change goes through this type (insert, remove, merge), so the cache always belongs
/// to the map beside it; [`IncrementalMap::map`] reads the map, [`IncrementalMap::into_map`]
/// takes it back. A map handed over by [`IncrementalMap::new`] (built, loaded, coarsened) is
/// meshed in full by the first update.
#[derive(Debug, Clone)]
pub struct IncrementalMap {
    pub(crate) map: VoxelMap,
    pub(crate) cache: MeshCache,
}

impl From<VoxelMap> for IncrementalMap {
    fn from(map: VoxelMap) -> Self {
        Self::new(map)
    }
}

impl IncrementalMap {
    /// Keep `map` meshed; nothing is meshed until the first [`IncrementalMap::update`].
    pub fn new(map: VoxelMap) -> Self {
        Self {
            map,
            cache: MeshCache::default(),
        }
    }

    /// An empty map of voxel edge `voxel_size` metres ([`VoxelMap::new`]).
    pub fn with_voxel_size(voxel_size: f64) -> Result<Self, VoxelMapError> {
        VoxelMap::new(voxel_size).map(Self::new)
    }

    /// The map.
    pub fn map(&self) -> &VoxelMap {
        &self.map
    }

    /// Free the map's insert working memory ([`VoxelMap::release_insert_buffers`]).
    pub fn release_insert_buffers(&mut self) {
        self.map.release_insert_buffers();
    }

    /// The map, without the mesh cache.
    pub fn into_map(self) -> VoxelMap {
        self.map
    }

    /// Bytes held by the cache of incremental meshing (a 64-byte plane record per polygon).
    pub fn cache_bytes(&self) -> usize {
        self.cache.heap_bytes()
    }

    /// [`VoxelMap::insert_scan`]; the next update re-meshes around its voxels.
    pub fn insert_scan(&mut self, scan: &mb_core::Scan) -> Result<(), VoxelMapError> {
        self.map.insert_scan(scan)
    }

    /// [`VoxelMap::insert`]; the next update re-meshes around its voxels.
    pub fn insert(
        &mut self,
        points_in_world: &[Point3<f64>],
        sensor_origin_in_world: Option<Point3<f64>>,
        attributes: PointAttributes<'_>,
    ) -> Result<(), VoxelMapError> {
        self.map
            .insert(points_in_world, sensor_origin_in_world, attributes)
    }

    /// [`VoxelMap::insert_kept`]; the next update re-meshes around its voxels.
    pub fn insert_kept(
        &mut self,
        points_in_world: &[Point3<f64>],
        sensor_origin_in_world: Option<Point3<f64>>,
        attributes: PointAttributes<'_>,
    ) -> Result<Contribution, VoxelMapError> {
        self.map
            .insert_kept(points_in_world, sensor_origin_in_world, attributes)
    }

    /// [`VoxelMap::remove_scan`]; the next update re-meshes around its voxels.
    pub fn remove_scan(&mut self, scan: &mb_core::Scan) -> Result<(), VoxelMapError> {
        self.map.remove_scan(scan)
    }

    /// [`VoxelMap::remove`]; the next update re-meshes around its voxels.
    pub fn remove(
        &mut self,
        points_in_world: &[Point3<f64>],
        sensor_origin_in_world: Option<Point3<f64>>,
        attributes: PointAttributes<'_>,
    ) -> Result<(), VoxelMapError> {
        self.map
            .remove(points_in_world, sensor_origin_in_world, attributes)
    }

    /// [`VoxelMap::remove_contribution`]; the next update re-meshes around its voxels.
    pub fn remove_contribution(
        &mut self,
        contribution: &Contribution,
    ) -> Result<(), VoxelMapError> {
        self.map.remove_contribution(contribution)
    }

    /// [`VoxelMap::merge`]; the next update re-meshes the voxels it touched.
    pub fn merge(&mut self, other: &VoxelMap) -> Result<(), VoxelMapError> {
        self.map.merge(other)
    }

    /// [`VoxelMap::shrink_to_fit`].
    pub fn shrink_to_fit(&mut self) {
        self.map.shrink_to_fit();
    }
}
