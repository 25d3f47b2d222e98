//! The contents of a compact file: quantised voxels (a whole map or a delta), and the
//! polygons they decode to.

use mb_core::TriangleMesh;
use rayon::prelude::*;

use crate::compact::error::CompactError;
use crate::compact::format::CompactKind;
use crate::compact::voxel::{CompactQuant, CompactVoxel};
use crate::key::VoxelKey;
use crate::mesh::polygon::{Polygon, VoxelPolygons, NO_POLYGON};

/// A compact voxel-planes map or delta: per voxel the quantised plane and labels, sorted by
/// key; for a delta also the keys that lost their polygon.
#[derive(Debug, Clone, PartialEq)]
pub struct CompactMap {
    /// A whole map or a delta.
    pub kind: CompactKind,
    /// Voxel edge (m).
    pub voxel_size: f64,
    /// The offset from the map's (local) frame to the world frame, e.g. the georeference
    /// offset a reader subtracted ([`mb_core::Ensemble::georef_offset`]); zero by default.
    pub georef_offset: [f64; 3],
    /// The planes' quantisation.
    pub quant: CompactQuant,
    /// Bits of the attribute codes.
    pub attribute_bits: u8,
    /// Whether the voxels carry intensity (the mesh gets an `intensity` face scalar).
    pub has_intensity: bool,
    /// Whether the voxels carry temperature.
    pub has_temperature: bool,
    /// Whether the voxels carry colour (the mesh gets face colours).
    pub has_colour: bool,
    /// Whether the map was meshed with a fill (the mesh gets a `plane_source` face scalar).
    pub has_source: bool,
    /// Whether the voxels carry their planarity.
    pub has_planarity: bool,
    /// The voxels with a polygon (for a delta: new or changed), sorted by key.
    pub voxels: Vec<CompactVoxel>,
    /// A delta's voxels that lost their polygon, sorted by key (empty for a map).
    pub removed: Vec<VoxelKey>,
}

impl CompactMap {
    /// The decoded polygons, sorted by key, cut by the mesher's own cut
    /// ([`crate::mesh::plane_record`]); one per voxel.
    pub fn polygons(&self) -> VoxelPolygons {
        let s = self.voxel_size;
        let q = self.quant;
        let polygons: Vec<Polygon> = self
            .voxels
            .par_iter()
            .with_min_len(4096)
            .filter_map(|v| {
                let mut p = NO_POLYGON;
                v.record(q).write_polygon(&mut p, v.key, s).then_some(p)
            })
            .collect();
        VoxelPolygons {
            polygons,
            has_intensity: self.has_intensity,
            has_temperature: self.has_temperature,
            has_source: self.has_source,
        }
    }

    /// The decoded mesh (fan triangles, face normals and scalars as the mesher's).
    pub fn to_triangle_mesh(&self) -> TriangleMesh {
        self.polygons().to_triangle_mesh()
    }

    /// Apply a delta to this map: remove its removed keys, then add or replace its voxels.
    /// Applying the deltas of a sequence of updates to the map of the first gives the map of
    /// the last (tested).
    pub fn apply(&mut self, delta: &CompactMap) -> Result<(), CompactError> {
        self.check_delta(delta)?;
        let old = std::mem::take(&mut self.voxels);
        let mut out = Vec::with_capacity(old.len() + delta.voxels.len());
        let mut removed = delta.removed.iter().peekable();
        let mut changed = delta.voxels.iter().peekable();
        for v in old {
            while let Some(c) = changed.next_if(|c| c.key < v.key) {
                out.push(*c);
            }
            while removed.next_if(|k| **k < v.key).is_some() {}
            if removed.next_if(|k| **k == v.key).is_some() {
                continue;
            }
            match changed.next_if(|c| c.key == v.key) {
                Some(c) => out.push(*c),
                None => out.push(v),
            }
        }
        out.extend(changed.copied());
        self.voxels = out;
        self.has_intensity |= delta.has_intensity;
        self.has_temperature |= delta.has_temperature;
        self.has_colour |= delta.has_colour;
        self.has_source |= delta.has_source;
        Ok(())
    }
}
