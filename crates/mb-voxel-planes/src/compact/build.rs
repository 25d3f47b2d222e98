//! Quantising a map's planes: the whole map, or the change of one incremental update.

use rayon::prelude::*;

use crate::block::local_of;
use crate::compact::encode::{attribute_code, attribute_grid};
use crate::compact::format::CompactKind;
use crate::compact::map::CompactMap;
use crate::compact::params::CompactParams;
use crate::compact::voxel::{CompactQuant, CompactVoxel};
use crate::incremental::delta::MeshDelta;
use crate::incremental::IncrementalMap;
use crate::key::VoxelKey;
use crate::map::VoxelMap;
use crate::mesh::params::MeshParams;
use crate::mesh::plane_record::PlaneRecord;
use crate::mesh::polygon::NO_POLYGON;

impl CompactMap {
    /// The compact map of `map` meshed with `mesh`: every voxel with a polygon, its plane
    /// quantised by `params` (solved as [`VoxelMap::mesh`] solves it; the incremental cache is
    /// not touched).
    pub fn from_map(map: &VoxelMap, mesh: &MeshParams, params: &CompactParams) -> Self {
        let blocks = map.sorted_blocks();
        let s = map.voxel_size();
        let (parts, _) = map.solve_runs(&blocks, mesh, Vec::with_capacity, |out, k, r| {
            out.push((k, *r));
        });
        let records: Vec<(VoxelKey, PlaneRecord)> = parts.into_iter().flatten().collect();
        let (hi, ht) = map.has_attributes();
        quantised(
            CompactKind::Map,
            records,
            Vec::new(),
            s,
            (hi, ht, map.has_colour(), mesh.fill.uses_levels()),
            params,
        )
    }

    /// The delta of the update that returned `delta` (call right after
    /// [`IncrementalMap::update`]): its changed voxels' planes (from the map's incremental cache)
    /// and its deleted keys.
    pub fn from_delta(inc: &IncrementalMap, delta: &MeshDelta, params: &CompactParams) -> Self {
        let map = &inc.map;
        let records: Vec<(VoxelKey, PlaneRecord)> = delta
            .changed
            .iter()
            .filter_map(|(k, _)| inc.cached_record(*k).map(|r| (*k, *r)))
            .collect();
        let (hi, ht) = map.has_attributes();
        let source = inc.cache.params.is_some_and(|p| p.fill.uses_levels());
        quantised(
            CompactKind::Delta,
            records,
            delta.deleted.clone(),
            map.voxel_size(),
            (hi, ht, map.has_colour(), source),
            params,
        )
    }
}

impl IncrementalMap {
    /// The plane record of voxel `key` in the incremental cache, if it has a polygon.
    pub(crate) fn cached_record(&self, key: VoxelKey) -> Option<&PlaneRecord> {
        self.cache.blocks.get(&key.block())?.get(local_of(key))
    }
}

/// The compact map of `records` (sorted by key): each with a full-precision polygon is
/// quantised; `flags` are (intensity, temperature, colour, plane source).
fn quantised(
    kind: CompactKind,
    records: Vec<(VoxelKey, PlaneRecord)>,
    mut removed: Vec<VoxelKey>,
    voxel_size: f64,
    flags: (bool, bool, bool, bool),
    params: &CompactParams,
) -> CompactMap {
    let quant = CompactQuant {
        normal_bits: params.normal_bits,
        offset_bits: params.offset_bits,
        rect_bits: params.rect_bits,
    };
    let bits = params.attribute_bits;
    let grids = [
        attribute_grid(
            records.iter().filter_map(|(_, r)| r.labels().intensity),
            bits,
        ),
        attribute_grid(
            records.iter().filter_map(|(_, r)| r.labels().temperature),
            bits,
        ),
    ];
    let attr = |a: usize, v: f32| {
        let g = grids[a];
        (g.0 + f64::from(attribute_code(v, g, bits)) * g.1) as f32
    };
    let voxels: Vec<CompactVoxel> = records
        .par_iter()
        .with_min_len(4096)
        .filter_map(|(k, r)| {
            let mut p = NO_POLYGON;
            if !r.write_polygon(&mut p, *k, voxel_size) {
                return None;
            }
            CompactVoxel::quantise(*k, r, quant, params.planarity, attr, voxel_size)
        })
        .collect();
    // A voxel whose quantised plane gives no polygon is sent as removed (receivers drop it).
    if kind == CompactKind::Delta && voxels.len() < records.len() {
        let kept: std::collections::HashSet<VoxelKey> = voxels.iter().map(|v| v.key).collect();
        removed.extend(
            records
                .iter()
                .map(|(k, _)| *k)
                .filter(|k| !kept.contains(k)),
        );
        removed.sort_unstable();
        removed.dedup();
    }
    CompactMap {
        kind,
        voxel_size,
        georef_offset: [0.0; 3],
        quant,
        attribute_bits: bits,
        has_intensity: flags.0,
        has_temperature: flags.1,
        has_colour: flags.2,
        has_source: flags.3,
        has_planarity: params.planarity,
        voxels,
        removed,
    }
}
