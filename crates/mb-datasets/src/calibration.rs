//! Calibration pairs: a look-alike simulated at the acquisition profile of a real cloud of its
//! sensor class, and that real cloud, both as ensembles ready for the calibration statistics
//! (`mb_eval::calibration`).
//!
//! Which real cloud each look-alike is calibrated against, at which profile and voxel size, is
//! the `[[calibration]]` table of its manifest (`datasets/NAME.toml`).

use std::path::{Path, PathBuf};

use mb_core::nalgebra::Point3;
use mb_core::Ensemble;

use crate::manifest::{Calibration, Manifest};
use crate::registry::Registry;
use crate::DatasetError;

/// A look-alike at a real cloud's profile and the real cloud.
#[derive(Debug, Clone)]
pub struct CalibrationPair {
    /// Dataset (look-alike) name.
    pub dataset: String,
    /// The calibration entry.
    pub entry: Calibration,
    /// The mb-sim recipe version simulated.
    pub recipe_version: u32,
    /// The measurement seed.
    pub seed: u64,
    /// The simulated ensemble (recorded poses, as a reader would return it).
    pub simulated: Ensemble,
    /// The real cloud.
    pub real: Ensemble,
    /// Where the real cloud was read from.
    pub real_path: PathBuf,
    /// Sensor origin for real scans without one (from the entry).
    pub real_sensor_origin: Option<Point3<f64>>,
}

/// The workspace root of a registry (the parent of its `datasets/` folder); relative paths in
/// calibration entries are relative to it.
pub fn workspace_root(registry: &Registry) -> PathBuf {
    registry
        .dir()
        .parent()
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
}

fn under_root(path: &str, workspace_root: &Path) -> PathBuf {
    let p = Path::new(path);
    if p.is_absolute() {
        p.to_path_buf()
    } else {
        workspace_root.join(p)
    }
}

/// The real cloud's (first) path of `entry`.
pub fn real_path(entry: &Calibration, workspace_root: &Path) -> PathBuf {
    under_root(&entry.real, workspace_root)
}

/// Every `(manifest, entry)` of the registry, in manifest order.
pub fn calibrations(registry: &Registry) -> Vec<(&Manifest, &Calibration)> {
    registry
        .manifests()
        .iter()
        .flat_map(|m| m.calibration.iter().map(move |c| (m, c)))
        .collect()
}

/// The entry of `dataset` whose real cloud is `real`, or whose profile is `profile` when
/// given. `real` matches an entry when both name the same file or folder once links, `.` and
/// `..` are resolved (so a relative path, an absolute one and a symlink all match), or else
/// when they hold the same bytes ([`same_content`]: a copy of the cloud elsewhere).
pub fn find_calibration<'a>(
    registry: &'a Registry,
    dataset: &str,
    real: &Path,
    profile: Option<&str>,
) -> Option<&'a Calibration> {
    let m = registry.get(dataset)?;
    if let Some(p) = profile {
        return m.calibration.iter().find(|c| c.profile == p);
    }
    let root = absolute(&workspace_root(registry));
    let want = absolute(real);
    m.calibration
        .iter()
        .find(|c| absolute(&real_path(c, &root)) == want)
        .or_else(|| {
            m.calibration
                .iter()
                .find(|c| same_content(&real_path(c, &root), real))
        })
}

/// `p` canonical when it exists, else made absolute against the current folder.
fn absolute(p: &Path) -> PathBuf {
    std::fs::canonicalize(p)
        .unwrap_or_else(|_| std::env::current_dir().map_or_else(|_| p.to_path_buf(), |d| d.join(p)))
}

/// Whether `a` and `b` hold the same data: two files with equal SHA-256, or two folders whose
/// files (not descending) have the same names and SHA-256s. Sizes are compared first, so a
/// different cloud is told apart without reading it.
pub fn same_content(a: &Path, b: &Path) -> bool {
    let (Some(fa), Some(fb)) = (listing(a), listing(b)) else {
        return false;
    };
    let shape = |l: &[(String, u64, PathBuf)]| -> Vec<(String, u64)> {
        l.iter().map(|(n, s, _)| (n.clone(), *s)).collect()
    };
    if fa.is_empty() || shape(&fa) != shape(&fb) {
        return false;
    }
    fa.iter().zip(&fb).all(|((_, _, pa), (_, _, pb))| {
        matches!((crate::fetch::sha256_file(pa), crate::fetch::sha256_file(pb)), (Ok(x), Ok(y)) if x == y)
    })
}

/// The files to compare for [`same_content`], sorted by name: a file alone (under an empty
/// name), or a folder's regular files.
fn listing(p: &Path) -> Option<Vec<(String, u64, PathBuf)>> {
    let meta = std::fs::metadata(p).ok()?;
    if meta.is_file() {
        return Some(vec![(String::new(), meta.len(), p.to_path_buf())]);
    }
    let mut files = Vec::new();
    for e in std::fs::read_dir(p).ok()?.flatten() {
        let path = e.path();
        if let Ok(m) = std::fs::metadata(&path) {
            if m.is_file() {
                files.push((e.file_name().to_string_lossy().into_owned(), m.len(), path));
            }
        }
    }
    files.sort();
    Some(files)
}

/// Read the real cloud of `entry` (`real` and then `more_real`, as one ensemble).
///
/// # Errors
/// [`DatasetError::Read`] when a file is missing or cannot be read (e.g. a raw record format
/// `mb_io` does not read).
pub fn read_real(
    entry: &Calibration,
    workspace_root: &Path,
) -> Result<(Ensemble, PathBuf), DatasetError> {
    let options = mb_io::ReadOptions {
        columns: entry.columns.clone(),
        ..mb_io::ReadOptions::default()
    };
    let mut ensemble = Ensemble::default();
    for p in std::iter::once(&entry.real).chain(&entry.more_real) {
        let path = under_root(p, workspace_root);
        let loaded = mb_io::read_input(&path, &options).map_err(|source| DatasetError::Read {
            path: path.clone(),
            source: Box::new(source),
        })?;
        ensemble.scans.extend(loaded.ensemble.scans);
    }
    Ok((ensemble, real_path(entry, workspace_root)))
}

/// Simulate the look-alike of `manifest` at the profile of `entry` (in memory).
///
/// # Errors
/// [`DatasetError::NotAvailable`] without a simulation, [`DatasetError::Simulation`] for a
/// profile mb-sim does not know.
pub fn simulate_profile(
    manifest: &Manifest,
    entry: &Calibration,
) -> Result<(Ensemble, u32, u64), DatasetError> {
    let sim = manifest.simulation_or_unavailable()?;
    let recipe = mb_sim::calibration_profile(&sim.scene, &entry.profile).ok_or_else(|| {
        DatasetError::Simulation(mb_sim::SimError::UnknownRecipe(format!(
            "{} at profile {}",
            sim.scene, entry.profile
        )))
    })?;
    Ok((recipe.ensemble(sim.seed), recipe.version, sim.seed))
}

/// The simulated look-alike at `entry`'s profile and the real cloud.
///
/// # Errors
/// As [`simulate_profile`] and [`read_real`].
pub fn load_pair(
    manifest: &Manifest,
    entry: &Calibration,
    workspace_root: &Path,
) -> Result<CalibrationPair, DatasetError> {
    let (real, real_path) = read_real(entry, workspace_root)?;
    let (simulated, recipe_version, seed) = simulate_profile(manifest, entry)?;
    Ok(CalibrationPair {
        dataset: manifest.name.clone(),
        entry: entry.clone(),
        recipe_version,
        seed,
        simulated,
        real,
        real_path,
        real_sensor_origin: entry.sensor_origin.map(Point3::from),
    })
}
