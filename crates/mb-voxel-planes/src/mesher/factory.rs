//! The factory: parameters, ablations, and the batch, streaming and incremental meshers it
//! creates.

use mb_core::{
    Ablation, IncrementalMesher, MeshError, Mesher, MesherFactory, MesherSettings, ParamKind,
    ParamSpec, StreamingMesher,
};

use crate::error::VoxelMapError;
use crate::incremental::IncrementalMap;
use crate::map::VoxelMap;
use crate::mesh::{Extent, FillStrategy, MeshParams, WindowMode, MAX_FILL_LEVELS};
use crate::mesher::batch::VoxelPlanesBatch;
use crate::mesher::batch_mesher::VoxelPlanesMesher;
use crate::mesher::incremental::VoxelPlanesIncremental;
use crate::mesher::streaming::VoxelPlanesStreaming;
use crate::mesher::NAME;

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
        default: "0.015625",
        help: "with extent=points or fill: least half-extent of the rectangle in voxel edges for a voxel of one point, divided by sqrt(n) for n points (0..1]",
    },
    ParamSpec {
        name: "fill_extent_sigma",
        kind: ParamKind::Float,
        default: "1",
        help: "with extent=points or fill: extent_sigma for the fill's polygons (coarse-level planes and splats, not fitted to the voxel's own points)",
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
        param: "fill_extent_sigma",
        values: &["0.25", "0.5", "1", "1.732"],
        paper: None,
        with: &[],
    },
    Ablation {
        param: "extent_floor",
        values: &["0.0078125", "0.015625", "0.03125", "0.0625", "0.125"],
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
    if let Some(v) = settings.f64("fill_extent_sigma")? {
        if !(v > 0.0 && v <= 10.0) {
            return Err(MeshError::invalid(
                "fill_extent_sigma",
                v,
                "must lie in (0, 10]",
            ));
        }
        p.fill_extent_sigma = v;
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
        Some(
            VoxelPlanesBatch::from_settings(settings).map(|batch| {
                Box::new(VoxelPlanesStreaming::new(batch)) as Box<dyn StreamingMesher>
            }),
        )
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
