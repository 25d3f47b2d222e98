//! Quantising a map's planes: the whole map, or the change of one incremental update.

use mb_core::TriangleMesh;
use rayon::prelude::*;

use crate::block::local_of;
use crate::compact::encode::{attribute_code, attribute_grid};
use crate::compact::format::CompactKind;
use crate::compact::map::CompactMap;
use crate::compact::params::CompactParams;
use crate::compact::rate::choose_quant;
use crate::compact::voxel::{CompactQuant, CompactVoxel};
use crate::incremental::delta::MeshDelta;
use crate::incremental::IncrementalMap;
use crate::key::VoxelKey;
use crate::map::VoxelMap;
use crate::mesh::params::MeshParams;
use crate::mesh::plane_record::PlaneRecord;
use crate::mesh::polygon::NO_POLYGON;
use crate::mesh::triangulate::{MeshArrays, MeshBuilder};

/// A map's planes solved for its compact file ([`CompactMap::solve`]): every voxel's plane
/// record, as the mesh step solves them, so that [`CompactMap::from_solved`] costs the
/// quantisation alone.
pub struct SolvedPlanes {
    records: Vec<(VoxelKey, PlaneRecord)>,
}

impl CompactMap {
    /// The compact map of `map` meshed with `mesh`: every voxel with a polygon, its plane
    /// quantised by `params` (solved as [`VoxelMap::mesh`] solves it; the incremental cache is
    /// not touched). To have the mesh too, [`CompactMap::from_map_meshed`] solves once for
    /// both.
    pub fn from_map(map: &VoxelMap, mesh: &MeshParams, params: &CompactParams) -> Self {
        Self::from_solved(map, mesh, Self::solve(map, mesh), params)
    }

    /// The planes of `map` meshed with `mesh`, solved, the voxels whose polygon the cut
    /// leaves empty dropped (the mesh step's work).
    pub fn solve(map: &VoxelMap, mesh: &MeshParams) -> SolvedPlanes {
        let blocks = map.sorted_blocks();
        let s = map.voxel_size();
        let make = |voxels| (NO_POLYGON, Vec::with_capacity(voxels));
        let (parts, _) = map.solve_runs(&blocks, mesh, make, |(poly, out), k, r| {
            if r.write_polygon(poly, k, s) {
                out.push((k, *r));
            }
        });
        SolvedPlanes {
            records: parts.into_iter().flat_map(|(_, records)| records).collect(),
        }
    }

    /// The compact map of planes `solved` from `map` with `mesh` ([`CompactMap::solve`]),
    /// quantised by `params`: equal to [`CompactMap::from_map`]'s.
    pub fn from_solved(
        map: &VoxelMap,
        mesh: &MeshParams,
        solved: SolvedPlanes,
        params: &CompactParams,
    ) -> Self {
        of_map_records(map, mesh, solved.records, params)
    }

    /// The full-precision triangle mesh of `map` meshed with `mesh` (equal to
    /// [`VoxelMap::triangle_mesh_timed`]'s) and its compact map (equal to
    /// [`CompactMap::from_map`]'s), from one solve: each plane record is cut into the mesh and
    /// kept for the compact map, so the compact map costs only its quantisation.
    pub fn from_map_meshed(
        map: &VoxelMap,
        mesh: &MeshParams,
        params: &CompactParams,
    ) -> (Self, TriangleMesh) {
        let blocks = map.sorted_blocks();
        let s = map.voxel_size();
        let scalars = map.face_scalars(mesh);
        let make = |voxels| {
            (
                MeshBuilder::with_capacity(voxels, scalars),
                NO_POLYGON,
                Vec::with_capacity(voxels),
            )
        };
        let (parts, _) = map.solve_runs(&blocks, mesh, make, |(b, poly, out), k, r| {
            if r.write_polygon(poly, k, s) {
                b.push(poly);
                out.push((k, *r));
            }
        });
        let mut meshes = Vec::with_capacity(parts.len());
        let mut records = Vec::with_capacity(parts.iter().map(|p| p.2.len()).sum());
        for (b, _, r) in parts {
            meshes.push(b.out);
            records.extend(r);
        }
        let triangles = MeshArrays::concat(meshes, scalars).into_mesh();
        (of_map_records(map, mesh, records, params), triangles)
    }

    /// The delta of the update that returned `delta` (call right after
    /// [`IncrementalMap::update`]): its changed voxels' planes (from the map's incremental cache)
    /// and its deleted keys, quantised with the fixed bits of `params` (a delta applies to a map
    /// of the same bits: give [`CompactParams::with_quant`] of the receiver's map).
    pub fn from_delta(inc: &IncrementalMap, delta: &MeshDelta, params: &CompactParams) -> Self {
        let map = &inc.map;
        let s = map.voxel_size();
        let mut poly = NO_POLYGON;
        // A changed voxel whose polygon the cut leaves empty is sent as removed.
        let mut removed = delta.deleted.clone();
        let mut records: Vec<(VoxelKey, PlaneRecord)> = Vec::with_capacity(delta.changed.len());
        for (k, _) in &delta.changed {
            match inc.cached_record(*k) {
                Some(r) if r.write_polygon(&mut poly, *k, s) => records.push((*k, *r)),
                Some(_) => removed.push(*k),
                None => {}
            }
        }
        let (hi, ht) = map.has_attributes();
        let source = inc.cache.params.is_some_and(|p| p.fill.uses_levels());
        let quant = CompactQuant {
            normal_bits: params.normal_bits,
            offset_bits: params.offset_bits,
            rect_bits: params.rect_bits,
        };
        quantised(
            CompactKind::Delta,
            records,
            removed,
            map.voxel_size(),
            (hi, ht, map.has_colour(), source),
            (quant, params),
        )
    }
}

impl IncrementalMap {
    /// The plane record of voxel `key` in the incremental cache, if it has a polygon.
    pub(crate) fn cached_record(&self, key: VoxelKey) -> Option<&PlaneRecord> {
        self.cache.blocks.get(&key.block())?.get(local_of(key))
    }
}

/// The compact map of the records of the whole of `map` meshed with `mesh`, its bits chosen by
/// rate control.
fn of_map_records(
    map: &VoxelMap,
    mesh: &MeshParams,
    records: Vec<(VoxelKey, PlaneRecord)>,
    params: &CompactParams,
) -> CompactMap {
    let quant = choose_quant(map, &records, params);
    let (hi, ht) = map.has_attributes();
    quantised(
        CompactKind::Map,
        records,
        Vec::new(),
        map.voxel_size(),
        (hi, ht, map.has_colour(), mesh.fill.uses_levels()),
        (quant, params),
    )
}

/// The compact map of `records` (sorted by key, each with a full-precision polygon),
/// quantised with `quant`; `flags` are (intensity, temperature, colour, plane source).
fn quantised(
    kind: CompactKind,
    records: Vec<(VoxelKey, PlaneRecord)>,
    mut removed: Vec<VoxelKey>,
    voxel_size: f64,
    flags: (bool, bool, bool, bool),
    (quant, params): (CompactQuant, &CompactParams),
) -> CompactMap {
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
        .filter_map(|(k, r)| CompactVoxel::quantise(*k, r, quant, params, attr, voxel_size))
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
    }
    removed.sort_unstable();
    removed.dedup();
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
