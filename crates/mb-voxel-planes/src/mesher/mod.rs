//! The `Mesher` / `MesherFactory` / `StreamingMesher` / `IncrementalMesher` implementations,
//! all on the one batch path of [`VoxelPlanesBatch`] (scans borrowed as slices) or the
//! [`IncrementalMap`].

mod batch;

use std::time::Instant;

use mb_core::{
    check_input, Ablation, Ensemble, IncrementalMesher, MeshError, MeshOutput, Mesher,
    MesherFactory, MesherSettings, ParamKind, ParamSpec, PointCloud, Scan, StreamingMesher,
    TriangleMesh, UpdateStats,
};
use nalgebra::Point3;

pub use batch::{ScanSlices, VoxelPlanesBatch};

use crate::error::VoxelMapError;
use crate::incremental::IncrementalMap;
use crate::map::{PointAttributes, VoxelMap};
use crate::mesh::{FillStrategy, MeshParams, WindowMode, MAX_FILL_LEVELS};
use batch::insert_error;

/// The registered name.
pub const NAME: &str = "voxel-planes";

const PARAMS: &[ParamSpec] = &[
    ParamSpec {
        name: "window",
        kind: ParamKind::Choice(WindowMode::NAMES),
        default: "single",
        help: "2x2x2 window merged for each voxel's plane: single (the voxel's own points; where they have no plane the fill tries the octant window first), anchored (+1 neighbours), octant (towards the centroid's half); default: lowest measured error on real scans",
    },
    ParamSpec {
        name: "min_points",
        kind: ParamKind::Integer,
        default: "4",
        help: "minimum points in the window before a plane is fitted",
    },
    ParamSpec {
        name: "planarity_min",
        kind: ParamKind::Float,
        default: "0.5",
        help: "planarity (l1-l0)/l2 at or above which a voxel is classed planar (0..1)",
    },
    ParamSpec {
        name: "skip_nonplanar",
        kind: ParamKind::Bool,
        default: "false",
        help: "emit no polygon for voxels not classed planar",
    },
    ParamSpec {
        name: "fill",
        kind: ParamKind::Choice(FillStrategy::NAMES),
        default: "lod+splat",
        help: "what voxels without a plane of their own window get: none (the paper's method), lod (the plane of the coarser levels 2s, 4s, 8s, cut within the voxel), lod+splat (and a sensor-facing splat where no level has a plane; default: lowest measured error on real scans)",
    },
    ParamSpec {
        name: "fill_levels",
        kind: ParamKind::Integer,
        default: "3",
        help: "coarser levels the fill consults (1..3: up to 2s, 4s, 8s)",
    },
    ParamSpec {
        name: "splat_scale",
        kind: ParamKind::Float,
        default: "1",
        help: "size of a splat relative to the cut of the whole voxel (0..1]",
    },
];

/// The variants `meshbench eval` measures beside the default: the window (the paper slides
/// the octant window) and the fill (the paper leaves voxels without a plane empty).
const ABLATIONS: &[Ablation] = &[
    Ablation {
        param: "window",
        values: WindowMode::NAMES,
        paper: Some("octant"),
    },
    Ablation {
        param: "fill",
        values: FillStrategy::NAMES,
        paper: Some("none"),
    },
];

/// The factory of the voxel-planes mesher.
#[derive(Debug, Clone, Copy, Default)]
pub struct VoxelPlanesFactory;

/// Parse [`MeshParams`] from settings (unknown names rejected).
pub fn params_from_settings(settings: &MesherSettings) -> Result<(f64, MeshParams), MeshError> {
    settings.reject_unknown(NAME, PARAMS)?;
    let s = settings.positive_voxel_size()?;
    let mut p = MeshParams::default();
    if let Some(w) = settings.choice("window", WindowMode::NAMES)? {
        p.window = WindowMode::parse(&w).unwrap_or(p.window);
    }
    if let Some(m) = settings.usize("min_points")? {
        p.min_points = u32::try_from(m)
            .map_err(|_| MeshError::invalid("min_points", m, "must be below 2^32"))?;
    }
    if let Some(v) = settings.f64("planarity_min")? {
        if !(0.0..=1.0).contains(&v) {
            return Err(MeshError::invalid("planarity_min", v, "must lie in [0, 1]"));
        }
        p.planarity_min = v;
    }
    if let Some(b) = settings.bool("skip_nonplanar")? {
        p.skip_nonplanar = b;
    }
    if let Some(f) = settings.choice("fill", FillStrategy::NAMES)? {
        p.fill = FillStrategy::parse(&f).unwrap_or(p.fill);
    }
    if let Some(l) = settings.usize("fill_levels")? {
        if !(1..=usize::from(MAX_FILL_LEVELS)).contains(&l) {
            return Err(MeshError::invalid(
                "fill_levels",
                l,
                "must lie in 1..=3 (2s, 4s, 8s)",
            ));
        }
        p.fill_levels = l as u8;
    }
    if let Some(v) = settings.f64("splat_scale")? {
        if !(v > 0.0 && v <= 1.0) {
            return Err(MeshError::invalid("splat_scale", v, "must lie in (0, 1]"));
        }
        p.splat_scale = v as f32;
    }
    Ok((s, p))
}

impl MesherFactory for VoxelPlanesFactory {
    fn name(&self) -> &'static str {
        NAME
    }

    fn summary(&self) -> &'static str {
        "voxel planes (Ryde, Dhiman & Platt 2013): one plane polygon per occupied voxel from additive per-voxel statistics; incremental"
    }

    fn params(&self) -> &'static [ParamSpec] {
        PARAMS
    }

    fn ablations(&self) -> &'static [Ablation] {
        ABLATIONS
    }

    fn create(&self, settings: &MesherSettings) -> Result<Box<dyn Mesher>, MeshError> {
        let (voxel_size, params) = params_from_settings(settings)?;
        Ok(Box::new(VoxelPlanesMesher { voxel_size, params }))
    }

    fn create_streaming(
        &self,
        settings: &MesherSettings,
    ) -> Option<Result<Box<dyn StreamingMesher>, MeshError>> {
        Some(VoxelPlanesBatch::from_settings(settings).map(|batch| {
            Box::new(VoxelPlanesStreaming {
                batch,
                scan: String::new(),
                sensor_origin_in_world: None,
                scan_points: 0,
            }) as Box<dyn StreamingMesher>
        }))
    }

    fn create_incremental(
        &self,
        settings: &MesherSettings,
    ) -> Option<Result<Box<dyn IncrementalMesher>, MeshError>> {
        Some(params_from_settings(settings).and_then(|(s, params)| {
            let map = IncrementalMap::new(VoxelMap::new(s).map_err(map_err)?);
            Ok(Box::new(VoxelPlanesIncremental { map, params }) as Box<dyn IncrementalMesher>)
        }))
    }
}

/// A map's error as the mesher's: a bad voxel size is a bad parameter, anything else a
/// failure of `voxel-planes`.
pub(crate) fn map_err(e: VoxelMapError) -> MeshError {
    match e {
        VoxelMapError::InvalidVoxelSize(v) => MeshError::invalid(
            "voxel_size",
            v,
            "must be a finite number of metres greater than 0",
        ),
        e => MeshError::Failed {
            mesher: NAME.into(),
            message: e.to_string(),
        },
    }
}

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

/// Mesh a built map into `out`: the phases after `accumulate` and the counters
/// (`occupied_voxels`, `polygons`, `planar_voxels`, `map_bytes`, `map_bytes_per_voxel`,
/// `points`) that [`VoxelPlanesMesher`] reports, for callers that build the map themselves.
pub fn mesh_map(map: &VoxelMap, params: &MeshParams, points: u64, out: &mut MeshOutput) {
    let (mesh, polygons, planar) = map.triangle_mesh_timed(params, &mut out.timings);
    out.mesh = mesh;
    let c = &mut out.counters;
    c.insert("occupied_voxels".into(), map.len() as f64);
    c.insert("polygons".into(), polygons as f64);
    c.insert("planar_voxels".into(), planar as f64);
    c.insert("map_bytes".into(), map.map_bytes() as f64);
    c.insert(
        "map_bytes_per_voxel".into(),
        map.map_bytes() as f64 / map.len().max(1) as f64,
    );
    c.insert("points".into(), points as f64);
}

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
}

impl StreamingMesher for VoxelPlanesStreaming {
    fn begin_scan(&mut self, name: &str, sensor_origin_in_world: Option<Point3<f64>>) {
        self.scan = name.to_string();
        self.sensor_origin_in_world = sensor_origin_in_world;
        self.scan_points = 0;
    }

    fn push(&mut self, chunk: &PointCloud) -> Result<(), MeshError> {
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
}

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
