//! The registry of named datasets and the cache layout.
//!
//! Cache layout (all under one folder, default `<workspace>/cache`, or `$MESHBENCH_CACHE`):
//! - `real/NAME/` — a fetched, unpacked real set (moved into place only when complete; contains
//!   `meshbench-fetch.json`);
//! - `sim/NAME-vV-seedS[-quick]/` — a simulated look-alike in the 3DTK layout with
//!   `truth-samples.bin` and, written last, `meshbench-sim.json`;
//! - `.partial/` — work folders of downloads and simulations in progress (removed on failure);
//! - `.gitignore` containing `*`, so the cache never enters git.

use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::manifest::{manifest_path, Manifest};
use crate::DatasetError;

/// File written into a completed real-data folder.
pub const FETCH_MARKER: &str = "meshbench-fetch.json";
/// File written last into a completed simulation folder.
pub const SIM_MARKER: &str = "meshbench-sim.json";

/// The default cache folder: `$MESHBENCH_CACHE` when set and non-empty, else
/// `<workspace_root>/cache`.
pub fn default_cache_dir(workspace_root: &Path) -> PathBuf {
    match std::env::var_os("MESHBENCH_CACHE") {
        Some(v) if !v.is_empty() => PathBuf::from(v),
        _ => workspace_root.join("cache"),
    }
}

/// The `datasets/` folder of this source tree (for tools run from the workspace).
pub fn default_manifest_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../datasets")
}

/// Create the cache folder (and its `.gitignore`) if needed.
pub fn ensure_cache_dir(cache_dir: &Path) -> Result<(), DatasetError> {
    let io = |source| DatasetError::Io {
        path: cache_dir.to_path_buf(),
        source,
    };
    std::fs::create_dir_all(cache_dir).map_err(io)?;
    let gi = cache_dir.join(".gitignore");
    if !gi.exists() {
        mb_atomic::write_bytes(
            &gi,
            b"# meshbench cache: downloaded and generated data, never committed\n*\n",
        )
        .map_err(io)?;
    }
    Ok(())
}

/// Folder of a fetched real set.
pub fn real_dir(cache_dir: &Path, name: &str) -> PathBuf {
    cache_dir.join("real").join(name)
}

/// Folder of a simulated variant.
pub fn sim_dir(
    cache_dir: &Path,
    name: &str,
    recipe_version: u32,
    seed: u64,
    quick: bool,
) -> PathBuf {
    let q = if quick { "-quick" } else { "" };
    cache_dir
        .join("sim")
        .join(format!("{name}-v{recipe_version}-seed{seed}{q}"))
}

/// Folder for work in progress (same file system as the final locations, for atomic renames).
pub fn partial_dir(cache_dir: &Path) -> PathBuf {
    cache_dir.join(".partial")
}

/// What is available of a dataset.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum DatasetState {
    /// The real data are in the cache.
    Present,
    /// The real data are not cached, but a simulated look-alike is (and will be used).
    Simulated,
    /// Nothing cached; the real data can be fetched (`just fetch NAME`); evaluating it now
    /// would generate the simulated look-alike.
    Downloadable,
    /// A simulation-only set not generated yet; evaluating it generates it.
    SimulateOnDemand,
}

impl std::fmt::Display for DatasetState {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            DatasetState::Present => "present",
            DatasetState::Simulated => "simulated",
            DatasetState::Downloadable => "downloadable",
            DatasetState::SimulateOnDemand => "simulate-on-demand",
        })
    }
}

/// One row of [`Registry::list`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DatasetStatus {
    /// Dataset name.
    pub name: String,
    /// One-line description.
    pub description: String,
    /// What is available.
    pub state: DatasetState,
    /// Scans of the real set.
    pub scan_count: usize,
    /// Download address of the real set, when known.
    pub source_url: Option<String>,
    /// Simulation recipe as `scene vV seed S`, when there is one.
    pub simulation: Option<String>,
    /// Where the real data are, when present.
    pub real_path: Option<PathBuf>,
    /// Where the (full, non-quick) simulated data are, when generated.
    pub simulated_path: Option<PathBuf>,
    /// Default voxel sizes.
    pub voxel_sizes: Vec<f64>,
}

/// The named datasets of a manifest folder.
#[derive(Debug, Clone)]
pub struct Registry {
    dir: PathBuf,
    cache_dir: PathBuf,
    manifests: Vec<Manifest>,
}

impl Registry {
    /// Load every `*.toml` manifest of `dir` (sorted by name). The cache folder defaults to
    /// [`default_cache_dir`] of `dir`'s parent (the workspace root); change it with
    /// [`Registry::with_cache_dir`].
    pub fn load(dir: &Path) -> Result<Registry, DatasetError> {
        let rd = std::fs::read_dir(dir).map_err(|source| DatasetError::Io {
            path: dir.to_path_buf(),
            source,
        })?;
        let mut paths: Vec<PathBuf> = rd
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "toml"))
            .collect();
        paths.sort();
        let mut manifests: Vec<Manifest> = Vec::new();
        for p in paths {
            let m = Manifest::load(&p)?;
            if manifests.iter().any(|o| o.name == m.name) {
                return Err(DatasetError::Manifest {
                    path: p,
                    message: format!("dataset `{}` is defined twice", m.name),
                });
            }
            manifests.push(m);
        }
        manifests.sort_by(|a, b| a.name.cmp(&b.name));
        let root = dir
            .parent()
            .map_or_else(|| PathBuf::from("."), Path::to_path_buf);
        Ok(Registry {
            dir: dir.to_path_buf(),
            cache_dir: default_cache_dir(&root),
            manifests,
        })
    }

    /// A registry from manifests in memory (tests, tools).
    pub fn from_manifests(manifests: Vec<Manifest>, cache_dir: &Path) -> Registry {
        Registry {
            dir: PathBuf::new(),
            cache_dir: cache_dir.to_path_buf(),
            manifests,
        }
    }

    /// Use another cache folder for [`Registry::list`].
    pub fn with_cache_dir(mut self, cache_dir: &Path) -> Registry {
        self.cache_dir = cache_dir.to_path_buf();
        self
    }

    /// The cache folder [`Registry::list`] inspects.
    pub fn cache_dir(&self) -> &Path {
        &self.cache_dir
    }

    /// The manifest folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// All manifests, sorted by name.
    pub fn manifests(&self) -> &[Manifest] {
        &self.manifests
    }

    /// The manifest of `name`.
    pub fn get(&self, name: &str) -> Option<&Manifest> {
        self.manifests.iter().find(|m| m.name == name)
    }

    /// Path of the manifest file of `name` (whether or not it exists).
    pub fn manifest_file(&self, name: &str) -> PathBuf {
        manifest_path(&self.dir, name)
    }

    /// Comma-separated names, for messages.
    pub fn names(&self) -> String {
        self.manifests
            .iter()
            .map(|m| m.name.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// Every dataset with its state in [`Registry::cache_dir`].
    pub fn list(&self) -> Vec<DatasetStatus> {
        self.manifests
            .iter()
            .map(|m| status(m, &self.cache_dir))
            .collect()
    }
}

/// The real data folder of `m` if it is complete in the cache.
pub fn present_real_dir(m: &Manifest, cache_dir: &Path) -> Option<PathBuf> {
    let d = real_dir(cache_dir, &m.name);
    d.join(FETCH_MARKER).is_file().then_some(d)
}

/// The state of one dataset.
pub fn status(m: &Manifest, cache_dir: &Path) -> DatasetStatus {
    let real_path = present_real_dir(m, cache_dir);
    let sim = m.simulation.as_ref().map(|s| {
        let v = mb_sim::recipes::recipe_version(&s.scene).unwrap_or(s.recipe_version);
        (s, v, sim_dir(cache_dir, &m.name, v, s.seed, false))
    });
    let simulated_path = sim
        .as_ref()
        .map(|(_, _, d)| d.clone())
        .filter(|d| d.join(SIM_MARKER).is_file());
    let state = if real_path.is_some() {
        DatasetState::Present
    } else if simulated_path.is_some() {
        DatasetState::Simulated
    } else if m.source.is_some() {
        DatasetState::Downloadable
    } else {
        DatasetState::SimulateOnDemand
    };
    DatasetStatus {
        name: m.name.clone(),
        description: m.description.clone(),
        state,
        scan_count: m.scan_count,
        source_url: m.source.as_ref().map(|s| s.url.clone()),
        simulation: sim.map(|(s, v, _)| format!("{} v{} seed {}", s.scene, v, s.seed)),
        real_path,
        simulated_path,
        voxel_sizes: m.voxel_sizes.clone(),
    }
}
