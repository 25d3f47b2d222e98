//! Dataset manifests: one TOML file per named dataset in `datasets/`.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::DatasetError;

/// A dataset manifest (`datasets/NAME.toml`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    /// Dataset name, equal to the file stem (`thermogauss`).
    pub name: String,
    /// One-line description.
    pub description: String,
    /// Where the real data come from (repository entry, sensor, place).
    pub provenance: String,
    /// File format of the real data, e.g. `"3dtk uosr, 4th column temperature"`.
    pub format: String,
    /// Units and frame of the real data.
    pub units: String,
    /// Number of scans of the real set.
    pub scan_count: usize,
    /// Voxel sizes (metres) the evaluation sweeps by default.
    pub voxel_sizes: Vec<f64>,
    /// The voxel size(s) of a quick run.
    pub quick_voxel_sizes: Vec<f64>,
    /// Per-method override of the default sweep (method name → voxel sizes), for methods whose
    /// output barely depends on the voxel size and whose runs are long (greedy projection keeps
    /// every point). `--voxel-sizes` on the command line overrides this too.
    #[serde(default)]
    pub method_voxel_sizes: std::collections::BTreeMap<String, Vec<f64>>,
    /// How to read the real data.
    #[serde(default)]
    pub read: ReadSettings,
    /// Download source of the real data (absent for simulation-only sets).
    pub source: Option<Source>,
    /// The simulated look-alike.
    pub simulation: Option<Simulation>,
    /// Real clouds the look-alike is calibrated against (`[[calibration]]` tables).
    #[serde(default)]
    pub calibration: Vec<Calibration>,
}

/// A real cloud of the look-alike's sensor class, and the profile at which the look-alike is
/// simulated to be compared with it (`meshbench sim-compare`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Calibration {
    /// The `mb-sim` calibration profile of the recipe (`mb_sim::calibration_profile`).
    pub profile: String,
    /// Sensor class: `terrestrial`, `lidar` or `depth-camera`.
    pub sensor_class: String,
    /// The real cloud: a file or 3DTK folder, relative to the workspace root (or absolute).
    pub real: String,
    /// Further files of the same real ensemble (e.g. the other frames of a depth-camera
    /// sequence), whose scans follow those of `real`.
    #[serde(default)]
    pub more_real: Vec<String>,
    /// Reader column spec for text or raw-record files, e.g. `x,y,z,intensity`.
    pub columns: Option<String>,
    /// Sensor origin (metres, the cloud's frame) for a real cloud that carries none.
    pub sensor_origin: Option<[f64; 3]>,
    /// Voxel size of the comparison (metres).
    pub voxel_size: f64,
    /// What the real cloud is, for listings.
    pub note: Option<String>,
}

/// Reader settings for the real data.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReadSettings {
    /// `uosr` files whose fourth column is a temperature (the thermal sets).
    #[serde(default)]
    pub reflectance_is_temperature: bool,
}

/// Archive kinds [`crate::fetch`] can unpack.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ArchiveKind {
    /// gzip-compressed tar.
    #[serde(rename = "tar.gz")]
    TarGz,
    /// Plain tar.
    #[serde(rename = "tar")]
    Tar,
    /// Zip (stored or deflate).
    #[serde(rename = "zip")]
    Zip,
}

impl ArchiveKind {
    /// File extension without the dot.
    pub fn extension(self) -> &'static str {
        match self {
            ArchiveKind::TarGz => "tar.gz",
            ArchiveKind::Tar => "tar",
            ArchiveKind::Zip => "zip",
        }
    }

    /// Guess from a URL's ending.
    pub fn from_url(url: &str) -> Option<Self> {
        let u = url.to_ascii_lowercase();
        if u.ends_with(".tar.gz") || u.ends_with(".tgz") {
            Some(ArchiveKind::TarGz)
        } else if u.ends_with(".tar") {
            Some(ArchiveKind::Tar)
        } else if u.ends_with(".zip") {
            Some(ArchiveKind::Zip)
        } else {
            None
        }
    }
}

/// Where to download the real data.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Source {
    /// Archive address (tried first).
    pub url: String,
    /// Further addresses tried in order when the first fails.
    #[serde(default)]
    pub mirrors: Vec<String>,
    /// SHA-256 of the archive, lower-case hex; verified when present.
    pub sha256: Option<String>,
    /// Archive kind; guessed from the URL when absent.
    pub archive: Option<ArchiveKind>,
    /// Whether the address has been checked to work.
    #[serde(default)]
    pub verified: bool,
    /// Free text (e.g. why the address is a guess).
    pub note: Option<String>,
}

/// The simulated look-alike: an `mb-sim` recipe.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Simulation {
    /// Recipe name in `mb_sim::recipes`.
    pub scene: String,
    /// Measurement seed.
    pub seed: u64,
    /// Recipe version the manifest was written for.
    pub recipe_version: u32,
}

impl Manifest {
    /// The simulated look-alike, or [`DatasetError::NotAvailable`] for a set without one.
    pub fn simulation_or_unavailable(&self) -> Result<&Simulation, DatasetError> {
        self.simulation
            .as_ref()
            .ok_or_else(|| DatasetError::NotAvailable {
                name: self.name.clone(),
            })
    }

    /// Parse and validate a manifest file.
    pub fn load(path: &Path) -> Result<Self, DatasetError> {
        let text = std::fs::read_to_string(path).map_err(|source| DatasetError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let m: Manifest = toml::from_str(&text).map_err(|e| DatasetError::Manifest {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        m.validate(path)?;
        Ok(m)
    }

    /// Check the fields; `path` names the file in the error.
    pub fn validate(&self, path: &Path) -> Result<(), DatasetError> {
        let bad = |message: String| DatasetError::Manifest {
            path: path.to_path_buf(),
            message,
        };
        if self.name.is_empty()
            || !self
                .name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
        {
            return Err(bad(format!(
                "name `{}` must be non-empty ASCII letters, digits, - or _",
                self.name
            )));
        }
        if let Some(stem) = path.file_stem().and_then(|s| s.to_str()) {
            if stem != self.name {
                return Err(bad(format!(
                    "name `{}` differs from the file name `{stem}.toml`",
                    self.name
                )));
            }
        }
        let per_method: Vec<(&str, &Vec<f64>)> = self
            .method_voxel_sizes
            .values()
            .map(|v| ("method_voxel_sizes", v))
            .collect();
        for (field, v) in [
            ("voxel_sizes", &self.voxel_sizes),
            ("quick_voxel_sizes", &self.quick_voxel_sizes),
        ]
        .into_iter()
        .chain(per_method)
        {
            if v.is_empty() || v.iter().any(|s| !(s.is_finite() && *s > 0.0)) {
                return Err(bad(format!(
                    "{field} must be a non-empty list of positive metres, got {v:?}"
                )));
            }
        }
        if self.source.is_none() && self.simulation.is_none() {
            return Err(bad(
                "needs a [source] (download) or a [simulation] (recipe), or both".into(),
            ));
        }
        if let Some(s) = &self.source {
            if !(s.url.starts_with("http://") || s.url.starts_with("https://")) {
                return Err(bad(format!(
                    "source.url `{}` must be an http(s) address",
                    s.url
                )));
            }
            if s.archive.is_none() && ArchiveKind::from_url(&s.url).is_none() {
                return Err(bad(format!(
                    "cannot tell the archive kind of `{}`; add archive = \"tar.gz\" | \"tar\" | \"zip\"",
                    s.url
                )));
            }
            if let Some(h) = &s.sha256 {
                if !(h.is_empty() || (h.len() == 64 && h.chars().all(|c| c.is_ascii_hexdigit()))) {
                    return Err(bad(format!(
                        "source.sha256 must be 64 hex digits (or omitted), got `{h}`"
                    )));
                }
            }
        }
        for c in &self.calibration {
            let Some(sim) = &self.simulation else {
                return Err(bad(
                    "[[calibration]] needs a [simulation] to calibrate".into()
                ));
            };
            if !mb_sim::CALIBRATION_PROFILES.contains(&(sim.scene.as_str(), c.profile.as_str())) {
                return Err(bad(format!(
                    "calibration profile `{}` is not one of mb-sim's for recipe `{}` ({})",
                    c.profile,
                    sim.scene,
                    mb_sim::CALIBRATION_PROFILES
                        .iter()
                        .filter(|(r, _)| *r == sim.scene)
                        .map(|(_, p)| *p)
                        .collect::<Vec<_>>()
                        .join(", ")
                )));
            }
            if !["terrestrial", "lidar", "depth-camera"].contains(&c.sensor_class.as_str()) {
                return Err(bad(format!(
                    "calibration sensor_class `{}` must be terrestrial, lidar or depth-camera",
                    c.sensor_class
                )));
            }
            if !(c.voxel_size.is_finite() && c.voxel_size > 0.0) {
                return Err(bad(format!(
                    "calibration voxel_size must be positive metres, got {}",
                    c.voxel_size
                )));
            }
        }
        if let Some(sim) = &self.simulation {
            if mb_sim::recipes::recipe_version(&sim.scene).is_none() {
                return Err(bad(format!(
                    "simulation.scene `{}` is not a built-in recipe ({})",
                    sim.scene,
                    mb_sim::RECIPE_NAMES.join(", ")
                )));
            }
        }
        Ok(())
    }

    /// The archive kind of the source, if any.
    pub fn archive_kind(&self) -> Option<ArchiveKind> {
        self.source
            .as_ref()
            .and_then(|s| s.archive.or_else(|| ArchiveKind::from_url(&s.url)))
    }

    /// The recorded checksum, if a non-empty one is recorded.
    pub fn sha256(&self) -> Option<&str> {
        self.source
            .as_ref()
            .and_then(|s| s.sha256.as_deref())
            .filter(|h| !h.is_empty())
    }

    /// [`mb_io::ReadOptions`] for the real data.
    pub fn read_options(&self) -> mb_io::ReadOptions {
        mb_io::ReadOptions {
            reflectance_is_temperature: self.read.reflectance_is_temperature,
            ..mb_io::ReadOptions::default()
        }
    }
}

/// Where a manifest lives.
pub(crate) fn manifest_path(dir: &Path, name: &str) -> PathBuf {
    dir.join(format!("{name}.toml"))
}
