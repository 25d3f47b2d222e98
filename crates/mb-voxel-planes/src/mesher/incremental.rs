//! The incremental mesher of the harness: an [`IncrementalMap`] and its parameters.

use std::time::Instant;

use mb_core::{IncrementalMesher, MeshError, Scan, TriangleMesh, UpdateStats};

use crate::incremental::IncrementalMap;
use crate::mesh::MeshParams;
use crate::mesher::batch::insert_error;

/// The incremental voxel-planes mesher: an [`IncrementalMap`] plus parameters.
#[derive(Debug, Clone)]
pub struct VoxelPlanesIncremental {
    /// The map kept meshed (public so callers can remove scans, save, coarsen).
    pub map: IncrementalMap,
    /// Meshing parameters.
    pub params: MeshParams,
}

impl IncrementalMesher for VoxelPlanesIncremental {
    fn insert(&mut self, scan: &Scan) -> Result<(), MeshError> {
        self.map
            .insert_scan(scan)
            .map_err(|e| insert_error(&scan.name, 0, e))
    }

    fn update(&mut self) -> Result<UpdateStats, MeshError> {
        let t0 = Instant::now();
        let d = self.map.update(&self.params);
        Ok(UpdateStats {
            recomputed: d.recomputed,
            removed: d.deleted.len(),
            elapsed: t0.elapsed(),
        })
    }

    fn current_mesh(&self) -> TriangleMesh {
        self.map.current_mesh()
    }
}
