//! The streaming mesher: chunks of points into the batch as they are read.

use mb_core::{MeshError, MeshOutput, PointCloud, StreamingMesher};
use nalgebra::Point3;

use crate::map::locality::scattered;
use crate::map::{PointAttributes, GROUPED_RUN};
use crate::mesher::batch::{ScanSlices, VoxelPlanesBatch};

/// The streaming voxel-planes mesher: chunks of points go straight into a [`VoxelMap`]
/// (about 92 bytes per occupied voxel, whatever the number of points), meshed at the end.
/// The statistics are exact sums, so chunks of any size give exactly the mesh of
/// [`VoxelPlanesMesher`] on the same scans.
#[derive(Debug, Clone)]
pub struct VoxelPlanesStreaming {
    batch: VoxelPlanesBatch,
    scan: String,
    sensor_origin_in_world: Option<Point3<f64>>,
    /// Points pushed so far in the current scan (for error indices).
    scan_points: usize,
    /// A chunk in random order was pushed: larger chunks are grouped faster
    /// ([`crate::map::GROUPED_RUN`]).
    scattered_seen: bool,
}

impl VoxelPlanesStreaming {
    /// Stream into `batch` (empty).
    pub(crate) fn new(batch: VoxelPlanesBatch) -> Self {
        Self {
            batch,
            scan: String::new(),
            sensor_origin_in_world: None,
            scan_points: 0,
            scattered_seen: false,
        }
    }
}

impl StreamingMesher for VoxelPlanesStreaming {
    fn begin_scan(&mut self, name: &str, sensor_origin_in_world: Option<Point3<f64>>) {
        self.scan = name.to_string();
        self.sensor_origin_in_world = sensor_origin_in_world;
        self.scan_points = 0;
    }

    fn push(&mut self, chunk: &PointCloud) -> Result<(), MeshError> {
        self.scattered_seen =
            self.scattered_seen || scattered(&chunk.positions, self.batch.map().voxel_size());
        let part = ScanSlices {
            name: &self.scan,
            positions: &chunk.positions,
            attributes: PointAttributes::of_cloud(chunk),
            sensor_origin_in_world: self.sensor_origin_in_world,
        };
        self.batch.insert_from(part, self.scan_points)?;
        self.scan_points += chunk.positions.len();
        Ok(())
    }

    fn state_bytes(&self) -> usize {
        self.batch.map().map_bytes()
    }

    fn bytes_per_voxel(&self) -> f64 {
        // The block store's measured cost (statistics and a share of the block tables).
        let map = self.batch.map();
        if map.is_empty() {
            96.0
        } else {
            map.map_bytes() as f64 / map.len() as f64
        }
    }

    fn finish(self: Box<Self>) -> Result<MeshOutput, MeshError> {
        self.batch.finish()
    }

    fn preferred_chunk_points(&self) -> Option<usize> {
        self.scattered_seen.then_some(GROUPED_RUN)
    }
}
