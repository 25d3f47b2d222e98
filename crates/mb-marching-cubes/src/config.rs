//! Parameters: parsing from [`MesherSettings`], defaults and validation.

use mb_core::{MeshError, MesherSettings, ParamKind, ParamSpec};
use rustc_hash::FxHashSet;

use crate::contour::ContourParams;
use crate::grid::{activate, WorkEstimate};

/// Default unsigned iso level as a multiple of the grid spacing (see the crate doc for the
/// measurement that chose it).
pub const DEFAULT_ISO_FACTOR: f64 = 0.85;
/// Default `max_distance` of the signed field, in grid spacings.
pub const DEFAULT_MAX_DISTANCE_FACTOR: f64 = 2.0;
/// Default `normal_radius`, in grid spacings.
pub const DEFAULT_NORMAL_RADIUS_FACTOR: f64 = 3.0;
/// Default PCA neighbourhood size.
pub const DEFAULT_NORMAL_K: usize = 10;
/// Default memory limit in MiB.
pub const DEFAULT_MAX_MEMORY_MB: usize = 4096;

/// Which distance field is contoured.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FieldKind {
    /// Distance to the nearest point, contoured at `iso > 0`: a two-sided shell (the paper's
    /// baseline).
    Unsigned,
    /// Signed distance to the tangent plane of the nearest point (Hoppe et al. 1992), contoured
    /// at `iso` (default 0): one surface.
    Signed,
}

impl FieldKind {
    /// The parameter word.
    pub fn as_str(&self) -> &'static str {
        match self {
            FieldKind::Unsigned => "unsigned",
            FieldKind::Signed => "signed",
        }
    }
}

/// The parameters of the marching-cubes mesher.
pub const PARAMS: &[ParamSpec] = &[
    ParamSpec {
        name: "field",
        kind: ParamKind::Choice(&["unsigned", "signed"]),
        default: "unsigned",
        help: "unsigned: distance to the nearest point at iso > 0, a two-sided shell (the paper's baseline); signed: Hoppe tangent-plane distance at 0, one surface",
    },
    ParamSpec {
        name: "iso",
        kind: ParamKind::Float,
        default: "0.85 * grid_spacing (unsigned), 0 (signed)",
        help: "iso level in metres; unsigned: the shell's offset from the points (measured on real scans: below 0.8 h the grid pinches holes between points closer than h)",
    },
    ParamSpec {
        name: "grid_spacing",
        kind: ParamKind::Float,
        default: "voxel_size",
        help: "grid spacing h in metres",
    },
    ParamSpec {
        name: "max_distance",
        kind: ParamKind::Float,
        default: "2 * grid_spacing",
        help: "signed field: grid vertices farther than this from every point stay empty, so no surface is invented away from the data",
    },
    ParamSpec {
        name: "normal_k",
        kind: ParamKind::Integer,
        default: "10",
        help: "signed field: neighbours for the PCA normal of each point (oriented towards its scan's sensor origin, else the world origin)",
    },
    ParamSpec {
        name: "normal_radius",
        kind: ParamKind::Float,
        default: "3 * grid_spacing",
        help: "signed field: neighbours for normals are taken within this radius (points with fewer than 3 get no normal)",
    },
    ParamSpec {
        name: "max_memory_mb",
        kind: ParamKind::Integer,
        default: "4096",
        help: "refuse up front when the estimated memory (field, mesh, tree) exceeds this many MiB",
    },
];

/// Resolved parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct MarchingCubesConfig {
    /// Field kind.
    pub field: FieldKind,
    /// Grid spacing `h` in metres.
    pub grid_spacing: f64,
    /// Iso level in metres.
    pub iso: f64,
    /// Signed field: maximum distance to the nearest point for a vertex to be defined.
    pub max_distance: f64,
    /// Signed field: PCA neighbourhood size.
    pub normal_k: usize,
    /// Signed field: PCA neighbourhood radius.
    pub normal_radius: f64,
    /// Memory limit in MiB.
    pub max_memory_mb: usize,
}

impl MarchingCubesConfig {
    /// Defaults for a grid spacing.
    pub fn new(field: FieldKind, grid_spacing: f64) -> Self {
        Self {
            field,
            grid_spacing,
            iso: match field {
                FieldKind::Unsigned => DEFAULT_ISO_FACTOR * grid_spacing,
                FieldKind::Signed => 0.0,
            },
            max_distance: DEFAULT_MAX_DISTANCE_FACTOR * grid_spacing,
            normal_k: DEFAULT_NORMAL_K,
            normal_radius: DEFAULT_NORMAL_RADIUS_FACTOR * grid_spacing,
            max_memory_mb: DEFAULT_MAX_MEMORY_MB,
        }
    }

    /// Parse settings (unknown names rejected).
    pub fn from_settings(settings: &MesherSettings) -> Result<Self, MeshError> {
        settings.reject_unknown("marching-cubes", PARAMS)?;
        let field = match settings
            .choice("field", &["unsigned", "signed"])?
            .as_deref()
        {
            Some("signed") => FieldKind::Signed,
            _ => FieldKind::Unsigned,
        };
        let h = match settings.f64("grid_spacing")? {
            Some(h) => h,
            None => settings.positive_voxel_size()?,
        };
        if !(h.is_finite() && h > 0.0) {
            return Err(MeshError::invalid(
                "grid_spacing",
                h,
                "must be a finite number of metres greater than 0",
            ));
        }
        let d = Self::new(field, h);
        let cfg = Self {
            field,
            grid_spacing: h,
            iso: settings.f64("iso")?.unwrap_or(d.iso),
            max_distance: settings.positive_f64("max_distance", d.max_distance, false)?,
            normal_k: settings.usize("normal_k")?.unwrap_or(d.normal_k),
            normal_radius: settings.positive_f64("normal_radius", d.normal_radius, false)?,
            max_memory_mb: settings.usize("max_memory_mb")?.unwrap_or(d.max_memory_mb),
        };
        cfg.validate()?;
        Ok(cfg)
    }

    /// Check ranges.
    pub fn validate(&self) -> Result<(), MeshError> {
        let h = self.grid_spacing;
        if !(h.is_finite() && h > 0.0) {
            return Err(MeshError::invalid(
                "grid_spacing",
                h,
                "must be a finite number of metres greater than 0",
            ));
        }
        if !self.iso.is_finite() {
            return Err(MeshError::invalid("iso", self.iso, "must be finite"));
        }
        match self.field {
            FieldKind::Unsigned if self.iso <= 0.0 => {
                return Err(MeshError::invalid(
                    "iso",
                    self.iso,
                    "the unsigned field needs iso > 0 (the shell's distance from the points), e.g. 0.85 * grid_spacing",
                ))
            }
            FieldKind::Signed if self.iso.abs() >= self.max_distance => {
                return Err(MeshError::invalid(
                    "iso",
                    self.iso,
                    format!("the signed field's iso must lie within ±max_distance ({} m)", self.max_distance),
                ))
            }
            _ => {}
        }
        if self.iso > 1000.0 * h {
            return Err(MeshError::invalid(
                "iso",
                self.iso,
                "is over 1000 grid spacings: the band would be enormous; use a larger grid_spacing",
            ));
        }
        if !(self.max_distance.is_finite() && self.max_distance > 0.0) {
            return Err(MeshError::invalid(
                "max_distance",
                self.max_distance,
                "must be > 0",
            ));
        }
        if self.normal_k < 3 {
            return Err(MeshError::invalid(
                "normal_k",
                self.normal_k,
                "a plane needs at least 3 neighbours",
            ));
        }
        if !(self.normal_radius.is_finite() && self.normal_radius > 0.0) {
            return Err(MeshError::invalid(
                "normal_radius",
                self.normal_radius,
                "must be > 0",
            ));
        }
        if self.max_memory_mb == 0 {
            return Err(MeshError::invalid("max_memory_mb", 0, "must be at least 1"));
        }
        Ok(())
    }

    /// Unsigned field: the band half-width within which samples are kept exactly,
    /// `iso + √3 h` (every corner of a cell that can produce a triangle lies in it).
    pub fn band(&self) -> f64 {
        self.iso + 3f64.sqrt() * self.grid_spacing * (1.0 + 1e-9)
    }

    pub(crate) fn contour_params(&self) -> ContourParams {
        let h = self.grid_spacing;
        match self.field {
            FieldKind::Unsigned => ContourParams {
                h,
                iso: self.iso,
                missing: f32::INFINITY,
                max_span: None,
            },
            FieldKind::Signed => ContourParams {
                h,
                iso: self.iso,
                missing: f32::NAN,
                max_span: Some((2.0 * h) as f32),
            },
        }
    }

    /// The resolved parameters as JSON.
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::json!({
            "field": self.field.as_str(),
            "iso": self.iso,
            "grid_spacing": self.grid_spacing,
            "max_distance": self.max_distance,
            "normal_k": self.normal_k,
            "normal_radius": self.normal_radius,
            "max_memory_mb": self.max_memory_mb,
        })
    }

    /// Scale every length parameter by `s`.
    fn scaled(&self, s: f64) -> Self {
        Self {
            grid_spacing: self.grid_spacing * s,
            iso: self.iso * s,
            max_distance: self.max_distance * s,
            normal_radius: self.normal_radius * s,
            ..self.clone()
        }
    }

    /// Estimate the work for a set of points (one cheap pass; stops counting past the limit).
    pub fn estimate(&self, points: &[[f64; 3]]) -> WorkEstimate {
        let reach = match self.field {
            FieldKind::Unsigned => self.band(),
            FieldKind::Signed => self.max_distance + self.normal_radius,
        };
        let per_point = match self.field {
            FieldKind::Unsigned => 88,
            FieldKind::Signed => 156,
        };
        let limit_bytes = self.max_memory_mb.saturating_mul(1 << 20);
        let per_block = crate::grid::FIELD_BYTES_PER_BLOCK
            + crate::grid::MESH_BYTES_PER_BLOCK
            + crate::grid::OVERHEAD_BYTES_PER_BLOCK;
        let block_limit = limit_bytes.saturating_sub(points.len() * per_point) / per_block;
        let mut set = FxHashSet::default();
        let complete = activate(
            points.iter(),
            reach,
            self.grid_spacing,
            &mut set,
            block_limit,
        );
        WorkEstimate::from_counts(set.len(), points.len(), per_point, complete)
    }

    /// The refusal for an estimate over the limit, suggesting a spacing that fits (found by
    /// re-estimating at growing spacings).
    pub(crate) fn resource_error(&self, est: &WorkEstimate, points: &[[f64; 3]]) -> MeshError {
        let limit = self.max_memory_mb.saturating_mul(1 << 20);
        let mut s = 1.0;
        let mut fits = None;
        for _ in 0..12 {
            s *= 1.5;
            let e = self.scaled(s).estimate(points);
            if e.complete && e.total_bytes <= limit {
                fits = Some(self.grid_spacing * s);
                break;
            }
        }
        let mb = |b: usize| format!("{:.0} MiB", b as f64 / (1u64 << 20) as f64);
        let suggestion = match fits {
            Some(h2) => format!(
                "use a larger grid spacing (--grid-spacing / --voxel-size {:.3} m or more would fit, with iso, max_distance and normal_radius scaled alike), or raise max_memory_mb",
                (h2 * 1000.0).ceil() / 1000.0
            ),
            None => "use a much larger grid spacing (--voxel-size), or raise max_memory_mb".to_string(),
        };
        MeshError::ResourceLimit {
            what: format!(
                "marching-cubes memory ({} blocks of 8³ grid vertices, grid spacing {} m)",
                if est.complete {
                    est.blocks.to_string()
                } else {
                    format!("at least {}", est.blocks)
                },
                self.grid_spacing
            ),
            estimate: if est.complete {
                mb(est.total_bytes)
            } else {
                format!("more than {}", mb(est.total_bytes))
            },
            limit: format!("{} MiB (max_memory_mb)", self.max_memory_mb),
            suggestion,
        }
    }
}
