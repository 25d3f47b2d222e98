//! The batch mesher of the harness.

use mb_core::{check_input, Ensemble, MeshError, MeshOutput, Mesher};

use crate::mesh::MeshParams;
use crate::mesher::batch::{ScanSlices, VoxelPlanesBatch};
use crate::mesher::NAME;

/// The batch voxel-planes mesher.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VoxelPlanesMesher {
    /// Voxel edge in metres.
    pub voxel_size: f64,
    /// Meshing parameters.
    pub params: MeshParams,
}

impl Mesher for VoxelPlanesMesher {
    fn name(&self) -> &'static str {
        NAME
    }

    fn params(&self) -> serde_json::Value {
        serde_json::json!({
            "voxel_size": self.voxel_size,
            "window": self.params.window.as_str(),
            "min_points": self.params.min_points,
            "planarity_min": self.params.planarity_min,
            "skip_nonplanar": self.params.skip_nonplanar,
            "fill": self.params.fill.as_str(),
            "fill_levels": self.params.fill_levels,
            "splat_scale": self.params.splat_scale,
            "extent": self.params.extent.as_str(),
            "extent_sigma": self.params.extent_sigma,
            "extent_floor": self.params.extent_floor,
            "fill_extent_sigma": self.params.fill_extent_sigma,
        })
    }

    /// Builds the map from every scan (each scan's `sensor_origin_in_world` orients its
    /// normals; without one, normals point away from that scan's centroid, or +z where that is
    /// ambiguous), then meshes it. Phases: `accumulate`, `window`, `fit`, `cut`, `triangulate`
    /// (polygons are triangulated as they are cut, within `cut`; `triangulate` joins the runs
    /// of blocks that the threads meshed).
    fn mesh(&self, input: &Ensemble) -> Result<MeshOutput, MeshError> {
        check_input(input)?;
        let mut batch = VoxelPlanesBatch::new(self.voxel_size, self.params)?;
        for scan in &input.scans {
            batch.insert(ScanSlices::of_scan(scan))?;
        }
        batch.finish()
    }
}
