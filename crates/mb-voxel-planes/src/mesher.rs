//! The `Mesher` / `MesherFactory` / `IncrementalMesher` implementations.

use std::time::Instant;

use mb_core::{
    check_input, Ablation, Ensemble, IncrementalMesher, MeshError, MeshOutput, Mesher,
    MesherFactory, MesherSettings, ParamKind, ParamSpec, PointCloud, Scan, StreamingMesher,
    TriangleMesh, UpdateStats,
};
use nalgebra::Point3;

use crate::error::VoxelMapError;
use crate::map::{PointAttributes, VoxelMap};
use crate::mesh::{Extent, FillStrategy, MeshParams, WindowMode, MAX_FILL_LEVELS};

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
    ParamSpec {
        name: "extent",
        kind: ParamKind::Choice(Extent::NAMES),
        default: "points",
        help: "what bounds each polygon besides its cube: cube (the whole cross-section, the paper's method), fill (the fill's polygons bounded as with points, the own-window ones whole), points (every polygon clipped to the rectangle of the voxel's own points: extent_sigma standard deviations along each in-plane principal axis around their centroid)",
    },
    ParamSpec {
        name: "extent_sigma",
        kind: ParamKind::Float,
        default: "1.732",
        help: "with extent=points: half-extents of the rectangle in standard deviations of the points (1.732 = sqrt 3: uniformly spread points fill it exactly)",
    },
    ParamSpec {
        name: "extent_floor",
        kind: ParamKind::Float,
        default: "0.125",
        help: "with extent=points: least half-extent of the rectangle in voxel edges for a voxel of one point, divided by sqrt(n) for n points (0..1]",
    },
];

/// The variants `meshbench eval` measures beside the default: the window (the paper slides
/// the octant window), the fill (the paper leaves voxels without a plane empty) with bounded
/// and with whole-cube polygons (the paper cuts the whole cube), and the extent's bound.
const ABLATIONS: &[Ablation] = &[
    Ablation {
        param: "window",
        values: WindowMode::NAMES,
        paper: Some("octant"),
        with: &[],
    },
    Ablation {
        param: "fill",
        values: FillStrategy::NAMES,
        paper: Some("none"),
        with: &[],
    },
    Ablation {
        param: "fill",
        values: FillStrategy::NAMES,
        paper: Some("none"),
        with: &[("extent", "cube")],
    },
    Ablation {
        param: "extent",
        values: Extent::NAMES,
        paper: Some("cube"),
        with: &[],
    },
    Ablation {
        param: "extent_sigma",
        values: &["1.5", "1.732", "2", "2.5"],
        paper: None,
        with: &[],
    },
    Ablation {
        param: "extent_floor",
        values: &["0.0625", "0.125", "0.25", "0.5"],
        paper: None,
        with: &[],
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
    if let Some(e) = settings.choice("extent", Extent::NAMES)? {
        p.extent = Extent::parse(&e).unwrap_or(p.extent);
    }
    if let Some(v) = settings.f64("extent_sigma")? {
        if !(v > 0.0 && v <= 10.0) {
            return Err(MeshError::invalid("extent_sigma", v, "must lie in (0, 10]"));
        }
        p.extent_sigma = v;
    }
    if let Some(v) = settings.f64("extent_floor")? {
        if !(v > 0.0 && v <= 1.0) {
            return Err(MeshError::invalid("extent_floor", v, "must lie in (0, 1]"));
        }
        p.extent_floor = v;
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
        Some(params_from_settings(settings).and_then(|(s, params)| {
            let map = VoxelMap::new(s).map_err(map_err)?.without_change_tracking();
            Ok(Box::new(VoxelPlanesStreaming {
                map,
                params,
                scan: String::new(),
                sensor_origin_in_world: None,
                scan_points: 0,
                points: 0,
                accumulate: std::time::Duration::ZERO,
            }) as Box<dyn StreamingMesher>)
        }))
    }

    fn create_incremental(
        &self,
        settings: &MesherSettings,
    ) -> Option<Result<Box<dyn IncrementalMesher>, MeshError>> {
        Some(params_from_settings(settings).and_then(|(s, params)| {
            let map = VoxelMap::new(s).map_err(map_err)?;
            Ok(Box::new(VoxelPlanesIncremental { map, params }) as Box<dyn IncrementalMesher>)
        }))
    }
}

fn map_err(e: VoxelMapError) -> MeshError {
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
            "extent": self.params.extent.as_str(),
            "extent_sigma": self.params.extent_sigma,
            "extent_floor": self.params.extent_floor,
        })
    }

    /// Builds the map from every scan (each scan's `sensor_origin_in_world` orients its
    /// normals; without one, normals point away from that scan's centroid, or +z where that is
    /// ambiguous), then meshes it. Phases: `accumulate`, `window`, `fit`, `cut`, `triangulate`
    /// (polygons are triangulated as they are cut, within `cut`; `triangulate` joins the runs
    /// of blocks that the threads meshed).
    fn mesh(&self, input: &Ensemble) -> Result<MeshOutput, MeshError> {
        check_input(input)?;
        let mut out = MeshOutput::default();
        let t0 = Instant::now();
        let mut map = VoxelMap::new(self.voxel_size)
            .map_err(map_err)?
            .without_change_tracking();
        for scan in &input.scans {
            map.insert_scan(scan).map_err(|e| match e {
                VoxelMapError::NonFinitePoint { index } => MeshError::NonFiniteInput {
                    scan: scan.name.clone(),
                    index,
                },
                e => map_err(e),
            })?;
        }
        out.timings.push("accumulate", t0.elapsed());
        mesh_map(&map, &self.params, input.point_count() as u64, &mut out);
        Ok(out)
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
    map: VoxelMap,
    params: MeshParams,
    scan: String,
    sensor_origin_in_world: Option<Point3<f64>>,
    /// Points pushed so far in the current scan (for error indices) and in all.
    scan_points: usize,
    points: u64,
    accumulate: std::time::Duration,
}

impl StreamingMesher for VoxelPlanesStreaming {
    fn begin_scan(&mut self, name: &str, sensor_origin_in_world: Option<Point3<f64>>) {
        self.scan = name.to_string();
        self.sensor_origin_in_world = sensor_origin_in_world;
        self.scan_points = 0;
    }

    fn push(&mut self, chunk: &PointCloud) -> Result<(), MeshError> {
        let t0 = Instant::now();
        self.map
            .insert(
                &chunk.positions,
                self.sensor_origin_in_world,
                PointAttributes::of_cloud(chunk),
            )
            .map_err(|e| match e {
                VoxelMapError::NonFinitePoint { index } => MeshError::NonFiniteInput {
                    scan: self.scan.clone(),
                    index: self.scan_points + index,
                },
                e => map_err(e),
            })?;
        self.scan_points += chunk.positions.len();
        self.points += chunk.positions.len() as u64;
        self.accumulate += t0.elapsed();
        Ok(())
    }

    fn state_bytes(&self) -> usize {
        self.map.map_bytes()
    }

    fn bytes_per_voxel(&self) -> f64 {
        // The block store's measured cost (statistics and a share of the block tables).
        if self.map.is_empty() {
            96.0
        } else {
            self.map.map_bytes() as f64 / self.map.len() as f64
        }
    }

    fn finish(self: Box<Self>) -> Result<MeshOutput, MeshError> {
        if self.map.is_empty() {
            return Err(MeshError::EmptyInput);
        }
        let mut out = MeshOutput::default();
        out.timings.push("accumulate", self.accumulate);
        mesh_map(&self.map, &self.params, self.points, &mut out);
        Ok(out)
    }
}

/// The incremental voxel-planes mesher: a [`VoxelMap`] plus parameters.
#[derive(Debug, Clone)]
pub struct VoxelPlanesIncremental {
    /// The map (public so callers can remove scans, save, coarsen).
    pub map: VoxelMap,
    /// Meshing parameters.
    pub params: MeshParams,
}

impl IncrementalMesher for VoxelPlanesIncremental {
    fn insert(&mut self, scan: &Scan) -> Result<(), MeshError> {
        self.map.insert_scan(scan).map_err(|e| match e {
            VoxelMapError::NonFinitePoint { index } => MeshError::NonFiniteInput {
                scan: scan.name.clone(),
                index,
            },
            e => map_err(e),
        })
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
