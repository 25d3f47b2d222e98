//! The [`Mesher`] trait, its factory ([`MesherFactory`]), parameters and timings.
//!
//! A mesher crate implements [`MesherFactory`] once (a unit struct is enough) and the harness
//! registers it in one line. The factory describes the mesher's parameters ([`ParamSpec`]), which
//! the command line turns into flags, and builds a configured [`Mesher`] from
//! [`MesherSettings`]. What the trait does *not* guarantee: thread-count independence is each
//! mesher's own promise (every mesher in this workspace keeps it), and meshers may use rayon's
//! current thread pool, which the caller chooses.

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

use nalgebra::Point3;

use crate::cloud::{Ensemble, PointCloud, Scan};
use crate::mesh::TriangleMesh;

/// Why a mesher could not produce a mesh. Each variant says how to fix it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MeshError {
    /// A parameter is out of range or unparseable: change the named parameter.
    #[error("parameter `{name}` = {value}: {reason}")]
    InvalidParameter {
        /// Parameter name (snake_case, as in [`ParamSpec::name`]).
        name: String,
        /// The offending value as given.
        value: String,
        /// What is wrong and what is allowed.
        reason: String,
    },
    /// The input holds no usable point: check the input file.
    #[error("the input holds no points to mesh")]
    EmptyInput,
    /// The input holds a NaN or infinite coordinate: readers drop these, so a caller built the
    /// cloud by hand.
    #[error("input point {index} of scan `{scan}` is not finite")]
    NonFiniteInput {
        /// Scan name.
        scan: String,
        /// Point index within the scan.
        index: usize,
    },
    /// The work estimated up front exceeds a limit: follow `suggestion`.
    #[error("refusing to run: {what} is estimated at {estimate}, over the limit of {limit}; {suggestion}")]
    ResourceLimit {
        /// What was estimated (e.g. "grid memory").
        what: String,
        /// The estimate, with unit.
        estimate: String,
        /// The limit, with unit.
        limit: String,
        /// What to change (e.g. a larger voxel size, or the limit parameter).
        suggestion: String,
    },
    /// The mesher failed for a reason of its own.
    #[error("{mesher}: {message}")]
    Failed {
        /// Mesher name.
        mesher: String,
        /// What happened.
        message: String,
    },
}

impl MeshError {
    /// Shorthand for [`MeshError::InvalidParameter`].
    pub fn invalid(name: &str, value: impl ToString, reason: impl Into<String>) -> Self {
        MeshError::InvalidParameter {
            name: name.to_string(),
            value: value.to_string(),
            reason: reason.into(),
        }
    }
}

/// Wall time of each phase of one `mesh` call, in the order they ran.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PhaseTimings {
    /// `(phase name, duration)` pairs, e.g. `("accumulate", ..)`, `("fit", ..)`.
    pub phases: Vec<(String, Duration)>,
}

impl PhaseTimings {
    /// Record a phase.
    pub fn push(&mut self, name: impl Into<String>, d: Duration) {
        self.phases.push((name.into(), d));
    }

    /// Run `f`, record its wall time under `name`, return its value.
    pub fn time<T>(&mut self, name: &str, f: impl FnOnce() -> T) -> T {
        let t0 = Instant::now();
        let v = f();
        self.push(name, t0.elapsed());
        v
    }

    /// Sum of all phases.
    pub fn total(&self) -> Duration {
        self.phases.iter().map(|(_, d)| *d).sum()
    }

    /// Duration of a named phase (summed if it appears more than once).
    pub fn get(&self, name: &str) -> Option<Duration> {
        let mut found = None;
        for (n, d) in &self.phases {
            if n == name {
                *found.get_or_insert(Duration::ZERO) += *d;
            }
        }
        found
    }
}

/// What a mesher returns.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MeshOutput {
    /// The mesh, in the input's world frame.
    pub mesh: TriangleMesh,
    /// Per-phase wall times.
    pub timings: PhaseTimings,
    /// Mesher-specific counters (`occupied_voxels`, `grid_vertices`, ...) for the CSV.
    pub counters: BTreeMap<String, f64>,
}

/// The kind of value a parameter takes (for help text and parsing).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ParamKind {
    /// A real number.
    Float,
    /// A non-negative integer.
    Integer,
    /// `true` or `false`.
    Bool,
    /// One of a fixed set of words.
    Choice(&'static [&'static str]),
}

/// Description of one mesher parameter. Names are snake_case; the command line shows them as
/// `--kebab-case` flags.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ParamSpec {
    /// snake_case name, also the key in [`MesherSettings::values`] and in CSV rows.
    pub name: &'static str,
    /// Value kind.
    pub kind: ParamKind,
    /// The default, as text, or a description of how it is derived (`"3 * voxel_size"`).
    pub default: &'static str,
    /// One line of help.
    pub help: &'static str,
}

/// A parameter the evaluation varies on its own (the others at their defaults, or at the
/// values of `with`) to show what it does: the ablation experiment measures one mesh per
/// value, and the report lists them with the default and, when it differs, the published
/// algorithm's choice marked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ablation {
    /// The parameter varied ([`ParamSpec::name`]).
    pub param: &'static str,
    /// The values measured, in the order the report lists them.
    pub values: &'static [&'static str],
    /// The value the published algorithm uses, when the mesher's default is another one.
    pub paper: Option<&'static str>,
    /// Other parameters set for every value (`(name, value)`; empty: all at their defaults),
    /// so one parameter can be ablated at a second setting of another.
    pub with: &'static [(&'static str, &'static str)],
}

/// Settings handed to [`MesherFactory::create`]: the run's voxel size (the common scale every
/// mesher derives its defaults from) and any explicitly given parameter values, as text.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MesherSettings {
    /// Voxel size / grid spacing / scale of the run, in metres.
    pub voxel_size: f64,
    /// Explicit parameter values keyed by [`ParamSpec::name`].
    pub values: BTreeMap<String, String>,
}

impl MesherSettings {
    /// Settings with only a voxel size.
    pub fn new(voxel_size: f64) -> Self {
        Self {
            voxel_size,
            values: BTreeMap::new(),
        }
    }

    /// Builder: set one parameter.
    pub fn with(mut self, name: &str, value: impl ToString) -> Self {
        self.values.insert(name.to_string(), value.to_string());
        self
    }

    /// The voxel size, checked to be finite and positive.
    pub fn positive_voxel_size(&self) -> Result<f64, MeshError> {
        if self.voxel_size.is_finite() && self.voxel_size > 0.0 {
            Ok(self.voxel_size)
        } else {
            Err(MeshError::invalid(
                "voxel_size",
                self.voxel_size,
                "must be a finite number of metres greater than 0",
            ))
        }
    }

    /// A float parameter, if given. Rejects text that is not a finite number.
    pub fn f64(&self, name: &str) -> Result<Option<f64>, MeshError> {
        match self.values.get(name) {
            None => Ok(None),
            Some(s) => match s.trim().parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(Some(v)),
                _ => Err(MeshError::invalid(name, s, "expected a finite number")),
            },
        }
    }

    /// A float parameter that must be `> 0` (or `>= 0` with `allow_zero`), or `default`.
    pub fn positive_f64(
        &self,
        name: &str,
        default: f64,
        allow_zero: bool,
    ) -> Result<f64, MeshError> {
        let v = self.f64(name)?.unwrap_or(default);
        if v > 0.0 || (allow_zero && v == 0.0) {
            Ok(v)
        } else {
            let bound = if allow_zero { ">= 0" } else { "> 0" };
            Err(MeshError::invalid(name, v, format!("must be {bound}")))
        }
    }

    /// An integer parameter, if given.
    pub fn usize(&self, name: &str) -> Result<Option<usize>, MeshError> {
        match self.values.get(name) {
            None => Ok(None),
            Some(s) => s
                .trim()
                .parse::<usize>()
                .map(Some)
                .map_err(|_| MeshError::invalid(name, s, "expected a non-negative integer")),
        }
    }

    /// A boolean parameter, if given (`true/false/1/0/yes/no`).
    pub fn bool(&self, name: &str) -> Result<Option<bool>, MeshError> {
        match self.values.get(name).map(|s| s.trim().to_ascii_lowercase()) {
            None => Ok(None),
            Some(s) => match s.as_str() {
                "true" | "1" | "yes" | "on" => Ok(Some(true)),
                "false" | "0" | "no" | "off" => Ok(Some(false)),
                _ => Err(MeshError::invalid(name, s, "expected true or false")),
            },
        }
    }

    /// A choice parameter, if given, checked against `allowed`.
    pub fn choice(&self, name: &str, allowed: &[&str]) -> Result<Option<String>, MeshError> {
        match self.values.get(name) {
            None => Ok(None),
            Some(s) if allowed.contains(&s.as_str()) => Ok(Some(s.clone())),
            Some(s) => Err(MeshError::invalid(
                name,
                s,
                format!("expected one of: {}", allowed.join(", ")),
            )),
        }
    }

    /// Reject values whose names are not in `specs` (a typo should not pass silently).
    pub fn reject_unknown(&self, mesher: &str, specs: &[ParamSpec]) -> Result<(), MeshError> {
        for (k, v) in &self.values {
            if !specs.iter().any(|s| s.name == k) {
                let known: Vec<&str> = specs.iter().map(|s| s.name).collect();
                return Err(MeshError::invalid(
                    k,
                    v,
                    format!(
                        "{mesher} has no such parameter (it takes: {})",
                        if known.is_empty() {
                            "none".to_string()
                        } else {
                            known.join(", ")
                        }
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// A configured meshing algorithm.
pub trait Mesher: Send + Sync {
    /// The registered name (`voxel-planes`, `marching-cubes`, ...).
    fn name(&self) -> &'static str;

    /// The fully resolved parameters (defaults filled in), as a JSON object. They go into every
    /// CSV row and report, so a result can be reproduced from them.
    fn params(&self) -> serde_json::Value;

    /// Mesh an ensemble. The points are in the ensemble's world frame; sensor origins, where
    /// known, orient normals. Returns the mesh with per-phase timings, or a typed error; never
    /// panics on valid input (use [`check_input`] for the common validation).
    fn mesh(&self, input: &Ensemble) -> Result<MeshOutput, MeshError>;
}

/// Statistics of one incremental update.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct UpdateStats {
    /// Number of cells (voxels, blocks) whose output was recomputed.
    pub recomputed: usize,
    /// Number of cells removed from the output.
    pub removed: usize,
    /// Wall time of the update.
    pub elapsed: Duration,
}

/// A mesher that keeps state and takes scans one at a time.
pub trait IncrementalMesher: Send {
    /// Add a scan (points in the world frame) to the state; the mesh is updated by
    /// [`IncrementalMesher::update`].
    fn insert(&mut self, scan: &Scan) -> Result<(), MeshError>;

    /// Recompute the output affected by everything inserted since the last update.
    fn update(&mut self) -> Result<UpdateStats, MeshError>;

    /// The whole current mesh. Equals the batch mesh over all inserted points after `update`.
    fn current_mesh(&self) -> TriangleMesh;
}

/// A mesher that takes the points chunk by chunk and never needs them all at once, so a reader
/// can stream an ensemble larger than memory into it; its state follows the surface, not the
/// point count. [`StreamingMesher::finish`] gives the same mesh as [`Mesher::mesh`] on an
/// ensemble of the same scans, whatever the chunk sizes.
pub trait StreamingMesher: Send {
    /// Start a scan: the points pushed until the next call were seen from
    /// `sensor_origin_in_world` (`None` when unknown).
    fn begin_scan(&mut self, name: &str, sensor_origin_in_world: Option<Point3<f64>>);

    /// Add a chunk of the current scan's points (world frame) with their attributes.
    fn push(&mut self, chunk: &PointCloud) -> Result<(), MeshError>;

    /// Heap bytes of the state now.
    fn state_bytes(&self) -> usize;

    /// About how many bytes of state one occupied voxel of edge `voxel_size` costs (for a
    /// memory guard that estimates the state before reading).
    fn bytes_per_voxel(&self) -> f64;

    /// Mesh everything pushed.
    fn finish(self: Box<Self>) -> Result<MeshOutput, MeshError>;

    /// The chunk size (points) this mesher ingests fastest given what it has seen so far, if
    /// not the caller's own; a reader may switch to it for the chunks it decodes next.
    fn preferred_chunk_points(&self) -> Option<usize> {
        None
    }
}

/// Describes a mesher and builds it from settings. One per mesher crate; the harness lists all
/// of them in its registry.
pub trait MesherFactory: Send + Sync {
    /// The registered name, kebab-case.
    fn name(&self) -> &'static str;

    /// One line saying what the mesher does (shown by `meshbench methods`).
    fn summary(&self) -> &'static str;

    /// The parameters it takes, besides the common voxel size.
    fn params(&self) -> &'static [ParamSpec];

    /// Build a configured mesher. Fails on unknown or invalid parameters.
    fn create(&self, settings: &MesherSettings) -> Result<Box<dyn Mesher>, MeshError>;

    /// The parameters the evaluation's ablation experiment varies, one at a time (none by
    /// default). Each is one [`Ablation`] entry: a new variant to measure is one more entry.
    fn ablations(&self) -> &'static [Ablation] {
        &[]
    }

    /// Build an incremental mesher, if the algorithm supports incremental updates.
    fn create_incremental(
        &self,
        settings: &MesherSettings,
    ) -> Option<Result<Box<dyn IncrementalMesher>, MeshError>> {
        let _ = settings;
        None
    }

    /// Build a streaming mesher, if the algorithm can mesh points chunk by chunk.
    fn create_streaming(
        &self,
        settings: &MesherSettings,
    ) -> Option<Result<Box<dyn StreamingMesher>, MeshError>> {
        let _ = settings;
        None
    }
}

/// Common input validation: at least one point, every position finite.
pub fn check_input(input: &Ensemble) -> Result<(), MeshError> {
    if input.is_empty() {
        return Err(MeshError::EmptyInput);
    }
    for s in &input.scans {
        if let Some(index) = s
            .cloud
            .positions
            .iter()
            .position(|p| !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()))
        {
            return Err(MeshError::NonFiniteInput {
                scan: s.name.clone(),
                index,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settings_parse_and_reject() {
        let s = MesherSettings::new(0.1)
            .with("mu", "2.5")
            .with("window", "octant")
            .with("k", "x");
        assert_eq!(s.f64("mu").unwrap(), Some(2.5));
        assert_eq!(s.f64("absent").unwrap(), None);
        assert!(s.usize("k").unwrap_err().to_string().contains("`k` = x"));
        assert!(s.choice("window", &["single", "octant"]).unwrap().is_some());
        let e = s.choice("window", &["single"]).unwrap_err().to_string();
        assert!(e.contains("expected one of: single"), "{e}");
        let nan = MesherSettings::new(f64::NAN);
        assert!(nan.positive_voxel_size().is_err());
        let neg = MesherSettings::new(0.1).with("iso", "-1");
        assert!(neg.positive_f64("iso", 1.0, false).is_err());
        let spec = [ParamSpec {
            name: "mu",
            kind: ParamKind::Float,
            default: "2.5",
            help: "",
        }];
        let e = s.reject_unknown("gp", &spec).unwrap_err().to_string();
        assert!(e.contains("no such parameter"), "{e}");
    }

    #[test]
    fn timings_sum() {
        let mut t = PhaseTimings::default();
        t.push("a", Duration::from_millis(2));
        t.push("b", Duration::from_millis(3));
        t.push("a", Duration::from_millis(1));
        assert_eq!(t.total(), Duration::from_millis(6));
        assert_eq!(t.get("a"), Some(Duration::from_millis(3)));
        assert_eq!(t.get("c"), None);
    }

    #[test]
    fn check_input_rejects_empty_and_nan() {
        use crate::cloud::{PointCloud, Scan};
        use nalgebra::Point3;
        assert_eq!(
            check_input(&Ensemble::default()),
            Err(MeshError::EmptyInput)
        );
        let c = PointCloud::from_positions(vec![Point3::new(0.0, f64::INFINITY, 0.0)]);
        let e = Ensemble::single(Scan::from_world_cloud("s", c));
        assert!(matches!(
            check_input(&e),
            Err(MeshError::NonFiniteInput { index: 0, .. })
        ));
    }
}
