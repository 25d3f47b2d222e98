//! Parameters, with PCL's names and meanings, and their command-line descriptions.

use mb_core::{MeshError, MesherSettings, ParamKind, ParamSpec};

/// Parameters of greedy projection triangulation. Names and meanings follow PCL's
/// `GreedyProjectionTriangulation` (its setters take radians; here angles are in degrees, as on
/// the command line).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GreedyProjectionParams {
    /// Maximum edge length and upper bound of each point's neighbourhood radius, metres
    /// (PCL `setSearchRadius`). Default: 3 × voxel size.
    pub search_radius: f64,
    /// Multiplier of the distance to the nearest neighbour giving each point's neighbourhood
    /// radius `min(search_radius, mu · d_nn)` (PCL `setMu`). Default 2.5.
    pub mu: f64,
    /// Neighbours considered per point (PCL `setMaximumNearestNeighbors`). Default 100.
    pub maximum_nearest_neighbors: usize,
    /// Neighbours whose normal deviates more than this from the point's are not connected
    /// (PCL `setMaximumSurfaceAngle`), degrees. Default 45.
    pub maximum_surface_angle: f64,
    /// Preferred minimum angle of a triangle at the fringe point, degrees (PCL
    /// `setMinimumAngle`; greedy, so violated where no neighbour can be skipped). Default 10.
    pub minimum_angle: f64,
    /// Maximum angle of a triangle at the fringe point, degrees (PCL `setMaximumAngle`): a wider
    /// opening is left as a hole. Default 120.
    pub maximum_angle: f64,
    /// Whether normals are consistently oriented (PCL `setNormalConsistency`); if false, two
    /// normals more than 90° apart are treated as flipped. Default false.
    pub normal_consistency: bool,
    /// Neighbours for the PCA normal of each point (PCL `NormalEstimation::setKSearch`).
    /// Default 20.
    pub normal_k: usize,
    /// Fringe points whose neighbour lists are computed in one parallel batch (not a PCL
    /// parameter; only speed depends on it). Default 4096.
    pub prefetch: usize,
}

impl Default for GreedyProjectionParams {
    /// PCL's recommended values with a 0.1 m search radius (what 3 × a 3.3 cm voxel gives).
    fn default() -> Self {
        Self {
            search_radius: 0.1,
            mu: 2.5,
            maximum_nearest_neighbors: 100,
            maximum_surface_angle: 45.0,
            minimum_angle: 10.0,
            maximum_angle: 120.0,
            normal_consistency: false,
            normal_k: 20,
            prefetch: 4096,
        }
    }
}

/// Multiple of the voxel size used as `search_radius` when it is not given.
pub const SEARCH_RADIUS_PER_VOXEL: f64 = 3.0;

/// The parameters as the command line shows them (`--search-radius`, `--mu`, ...).
pub const PARAM_SPECS: &[ParamSpec] = &[
    ParamSpec {
        name: "search_radius",
        kind: ParamKind::Float,
        default: "3 * voxel_size",
        help: "maximum edge length in metres and cap of each point's neighbourhood radius \
               (PCL setSearchRadius); default 3 x the voxel size, as the PCL peer uses",
    },
    ParamSpec {
        name: "mu",
        kind: ParamKind::Float,
        default: "2.5",
        help: "neighbourhood radius of a point = min(search_radius, mu x distance to its nearest \
               neighbour) (PCL setMu); 2.5-3 suits scans with varying density",
    },
    ParamSpec {
        name: "maximum_nearest_neighbors",
        kind: ParamKind::Integer,
        default: "100",
        help: "neighbours examined per fringe point (PCL setMaximumNearestNeighbors), at least 3",
    },
    ParamSpec {
        name: "maximum_surface_angle",
        kind: ParamKind::Float,
        default: "45",
        help: "degrees; neighbours whose normal deviates more are not connected \
               (PCL setMaximumSurfaceAngle)",
    },
    ParamSpec {
        name: "minimum_angle",
        kind: ParamKind::Float,
        default: "10",
        help: "degrees; preferred smallest triangle angle at the fringe point, honoured where a \
               neighbour can be skipped (PCL setMinimumAngle)",
    },
    ParamSpec {
        name: "maximum_angle",
        kind: ParamKind::Float,
        default: "120",
        help: "degrees; wider openings at a fringe point stay holes (PCL setMaximumAngle)",
    },
    ParamSpec {
        name: "normal_consistency",
        kind: ParamKind::Bool,
        default: "false",
        help: "true if normals are consistently oriented; false treats normals more than 90 \
               degrees apart as flipped (PCL setNormalConsistency)",
    },
    ParamSpec {
        name: "normal_k",
        kind: ParamKind::Integer,
        default: "20",
        help: "nearest neighbours for each PCA normal (oriented towards the scan's sensor \
               origin, or towards (0,0,0) like PCL's default viewpoint when the scan has none)",
    },
];

impl GreedyProjectionParams {
    /// Resolve parameters from settings: explicit values win, `search_radius` defaults to
    /// [`SEARCH_RADIUS_PER_VOXEL`] × `voxel_size`, unknown names are rejected.
    pub fn from_settings(settings: &MesherSettings) -> Result<Self, MeshError> {
        settings.reject_unknown(crate::NAME, PARAM_SPECS)?;
        let d = Self::default();
        let search_radius = match settings.f64("search_radius")? {
            Some(r) => r,
            None => {
                let voxel = settings.positive_voxel_size().map_err(|_| {
                    MeshError::invalid(
                        "search_radius",
                        "(not given)",
                        "give --search-radius in metres, or a voxel size > 0 to derive it \
                         (3 x voxel size)",
                    )
                })?;
                SEARCH_RADIUS_PER_VOXEL * voxel
            }
        };
        let p = Self {
            search_radius,
            mu: settings.f64("mu")?.unwrap_or(d.mu),
            maximum_nearest_neighbors: settings
                .usize("maximum_nearest_neighbors")?
                .unwrap_or(d.maximum_nearest_neighbors),
            maximum_surface_angle: settings
                .f64("maximum_surface_angle")?
                .unwrap_or(d.maximum_surface_angle),
            minimum_angle: settings.f64("minimum_angle")?.unwrap_or(d.minimum_angle),
            maximum_angle: settings.f64("maximum_angle")?.unwrap_or(d.maximum_angle),
            normal_consistency: settings
                .bool("normal_consistency")?
                .unwrap_or(d.normal_consistency),
            normal_k: settings.usize("normal_k")?.unwrap_or(d.normal_k),
            prefetch: d.prefetch,
        };
        p.validate()?;
        Ok(p)
    }

    /// Check ranges; the error names the parameter and the allowed range.
    pub fn validate(&self) -> Result<(), MeshError> {
        let finite_pos = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(MeshError::invalid(name, v, "must be a finite number > 0"))
            }
        };
        finite_pos("search_radius", self.search_radius)?;
        finite_pos("mu", self.mu)?;
        if self.maximum_nearest_neighbors < 3 {
            return Err(MeshError::invalid(
                "maximum_nearest_neighbors",
                self.maximum_nearest_neighbors,
                "must be at least 3 (a triangle needs the point and two neighbours); PCL uses 100",
            ));
        }
        if self.normal_k < 3 {
            return Err(MeshError::invalid(
                "normal_k",
                self.normal_k,
                "must be at least 3 (a plane needs three points); 20 is typical",
            ));
        }
        if !(self.maximum_surface_angle > 0.0 && self.maximum_surface_angle <= 180.0) {
            return Err(MeshError::invalid(
                "maximum_surface_angle",
                self.maximum_surface_angle,
                "must be in (0, 180] degrees; PCL suggests 45",
            ));
        }
        if !(self.minimum_angle >= 0.0 && self.minimum_angle < 60.0) {
            return Err(MeshError::invalid(
                "minimum_angle",
                self.minimum_angle,
                "must be in [0, 60) degrees; PCL suggests 10",
            ));
        }
        if !(self.maximum_angle > self.minimum_angle && self.maximum_angle <= 180.0) {
            return Err(MeshError::invalid(
                "maximum_angle",
                self.maximum_angle,
                format!(
                    "must be in (minimum_angle = {}, 180] degrees; PCL suggests 120",
                    self.minimum_angle
                ),
            ));
        }
        Ok(())
    }

    /// The parameters as a JSON object (PCL names; angles in degrees).
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::json!({
            "search_radius": self.search_radius,
            "mu": self.mu,
            "maximum_nearest_neighbors": self.maximum_nearest_neighbors,
            "maximum_surface_angle": self.maximum_surface_angle,
            "minimum_angle": self.minimum_angle,
            "maximum_angle": self.maximum_angle,
            "normal_consistency": self.normal_consistency,
            "normal_k": self.normal_k,
        })
    }
}
