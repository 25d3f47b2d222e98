//! Resolution of a dataset name or a path to an ensemble with its provenance.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use mb_core::nalgebra::Point3;
use mb_core::Ensemble;
use serde::{Deserialize, Serialize};

use crate::manifest::Manifest;
use crate::registry::{
    ensure_cache_dir, partial_dir, present_real_dir, sim_dir, Registry, SIM_MARKER,
};
use crate::DatasetError;

/// Where data came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ProvenanceKind {
    /// The real scans of a registered dataset.
    Real,
    /// A simulated look-alike (mb-sim).
    Simulated,
    /// A file or folder given by the user.
    User,
}

impl std::fmt::Display for ProvenanceKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ProvenanceKind::Real => "real",
            ProvenanceKind::Simulated => "simulated",
            ProvenanceKind::User => "user",
        })
    }
}

/// Provenance of a resolved dataset; flat, so it serialises into one CSV row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    /// `real`, `simulated` or `user`.
    pub kind: ProvenanceKind,
    /// Dataset name (the file or folder name for user data).
    pub dataset: String,
    /// The archive URL (real), `mb-sim recipe NAME vV` (simulated) or `user path` (user).
    pub source: String,
    /// Simulation seed.
    pub seed: Option<u64>,
    /// Simulation recipe version.
    pub recipe_version: Option<u32>,
    /// The reduced (quick) simulation variant.
    pub quick: bool,
    /// Where the data were read from.
    pub path: String,
}

impl Provenance {
    /// A one-line label for reports, e.g. `simulated thermogauss (mb-sim recipe v1, seed 1, quick)`.
    pub fn label(&self) -> String {
        match self.kind {
            ProvenanceKind::Simulated => format!(
                "simulated {} (mb-sim recipe v{}, seed {}{})",
                self.dataset,
                self.recipe_version.unwrap_or(0),
                self.seed.unwrap_or(0),
                if self.quick { ", quick" } else { "" }
            ),
            ProvenanceKind::Real => format!("real {} ({})", self.dataset, self.source),
            ProvenanceKind::User => format!("user data {}", self.path),
        }
    }
}

/// Exact ground truth of a simulated set.
#[derive(Debug, Clone)]
pub struct GroundTruth {
    /// The scene: `scene.distance(p)` is the exact distance to the true surface,
    /// `scene.ground_truth_mesh()` a mesh for viewers.
    pub scene: mb_sim::Scene,
    /// Noise-free hit points of the simulated rays (an evenly strided subset, ≤ 1 M): the part
    /// of the true surface the scanners observed, for completeness / recall.
    pub surface_samples: Vec<Point3<f64>>,
}

/// A resolved dataset.
#[derive(Debug, Clone)]
pub struct Resolved {
    /// The scans, metric, right-handed, z up.
    pub ensemble: Ensemble,
    /// Where they came from.
    pub provenance: Provenance,
    /// Exact ground truth (simulated sets only).
    pub ground_truth: Option<GroundTruth>,
    /// A message to print once (e.g. that a simulated look-alike stands in for the real set).
    pub notice: Option<String>,
    /// Voxel sizes to sweep (metres).
    pub voxel_sizes: Vec<f64>,
    /// Per-method sweep overrides from the manifest (empty for user data and quick runs).
    pub method_voxel_sizes: std::collections::BTreeMap<String, Vec<f64>>,
    /// Reader warnings, to print once.
    pub warnings: Vec<String>,
}

/// Most noise-free hit points kept per simulated set.
pub const TRUTH_SAMPLE_LIMIT: usize = 1_000_000;
/// File of the noise-free hit points in a simulation folder.
pub const TRUTH_FILE: &str = "truth-samples.bin";
const TRUTH_MAGIC: &[u8; 8] = b"MBTRUTH1";

/// The marker written last into a simulation folder.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimMarker {
    /// Recipe name.
    pub recipe: String,
    /// Recipe version.
    pub recipe_version: u32,
    /// Seed.
    pub seed: u64,
    /// Quick variant.
    pub quick: bool,
    /// Points per scan.
    pub points_per_scan: Vec<usize>,
    /// Noise-free samples stored.
    pub truth_samples: usize,
    /// Seconds the generation took.
    pub seconds: f64,
}

/// A simulation in the cache.
#[derive(Debug, Clone)]
pub struct SimulatedSet {
    /// Folder with the `scanNNN.3d` files.
    pub dir: PathBuf,
    /// Its marker.
    pub marker: SimMarker,
    /// True when this call generated it (false: reused from the cache).
    pub generated: bool,
}

fn read_marker(dir: &Path) -> Option<SimMarker> {
    let text = std::fs::read_to_string(dir.join(SIM_MARKER)).ok()?;
    serde_json::from_str(&text).ok()
}

/// Write noise-free samples (little-endian f64 triplets after a magic and a count).
pub fn write_truth(path: &Path, points: &[Point3<f64>]) -> Result<(), DatasetError> {
    let io = |source| DatasetError::Io {
        path: path.to_path_buf(),
        source,
    };
    mb_atomic::write(path, |f| {
        f.write_all(TRUTH_MAGIC)?;
        f.write_all(&(points.len() as u64).to_le_bytes())?;
        for p in points {
            for c in [p.x, p.y, p.z] {
                f.write_all(&c.to_le_bytes())?;
            }
        }
        Ok(())
    })
    .map(drop)
    .map_err(io)
}

/// Read what [`write_truth`] wrote.
pub fn read_truth(path: &Path) -> Result<Vec<Point3<f64>>, DatasetError> {
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|mut f| f.read_to_end(&mut bytes))
        .map_err(|source| DatasetError::Io {
            path: path.to_path_buf(),
            source,
        })?;
    let bad = || DatasetError::Cache {
        path: path.to_path_buf(),
        message: "not a valid truth-sample file; delete the folder to regenerate it".into(),
    };
    if bytes.len() < 16 || &bytes[..8] != TRUTH_MAGIC {
        return Err(bad());
    }
    let mut n8 = [0u8; 8];
    n8.copy_from_slice(&bytes[8..16]);
    let n = u64::from_le_bytes(n8) as usize;
    if bytes.len() != 16 + n * 24 {
        return Err(bad());
    }
    let f = |o: usize| {
        let mut b = [0u8; 8];
        b.copy_from_slice(&bytes[o..o + 8]);
        f64::from_le_bytes(b)
    };
    Ok((0..n)
        .map(|i| {
            let o = 16 + i * 24;
            Point3::new(f(o), f(o + 8), f(o + 16))
        })
        .collect())
}

/// Generate the simulated look-alike of `manifest` into the cache, or reuse it when a complete
/// folder with the same recipe version, seed and variant exists. Generation happens in a work
/// folder under `.partial/` that is renamed into place after the marker is written.
pub fn simulate_into_cache(
    manifest: &Manifest,
    cache_dir: &Path,
    quick: bool,
    progress: &dyn Fn(usize, usize),
) -> Result<SimulatedSet, DatasetError> {
    let sim = manifest.simulation_or_unavailable()?;
    let recipe = mb_sim::recipe(&sim.scene, quick).ok_or_else(|| {
        DatasetError::Simulation(mb_sim::SimError::UnknownRecipe(sim.scene.clone()))
    })?;
    let dir = sim_dir(cache_dir, &manifest.name, recipe.version, sim.seed, quick);
    let matches = |m: &SimMarker| {
        m.recipe == sim.scene
            && m.recipe_version == recipe.version
            && m.seed == sim.seed
            && m.quick == quick
    };
    if let Some(m) = read_marker(&dir).filter(|m| matches(m)) {
        return Ok(SimulatedSet {
            dir,
            marker: m,
            generated: false,
        });
    }
    ensure_cache_dir(cache_dir)?;
    let partial = partial_dir(cache_dir);
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |source| DatasetError::Io { path, source }
    };
    std::fs::create_dir_all(&partial).map_err(io(&partial))?;
    let work = tempfile::Builder::new()
        .prefix(&format!("sim-{}-", manifest.name))
        .tempdir_in(&partial)
        .map_err(io(&partial))?;
    let t0 = std::time::Instant::now();
    let data = work.path().join("data");
    let summary = recipe
        .write_3dtk(&data, sim.seed, TRUTH_SAMPLE_LIMIT, progress)
        .map_err(DatasetError::Simulation)?;
    write_truth(
        &data.join(crate::resolve::TRUTH_FILE),
        &summary.truth_samples,
    )?;
    let marker = SimMarker {
        recipe: sim.scene.clone(),
        recipe_version: recipe.version,
        seed: sim.seed,
        quick,
        points_per_scan: summary.points_per_scan.clone(),
        truth_samples: summary.truth_samples.len(),
        seconds: t0.elapsed().as_secs_f64(),
    };
    let text = serde_json::to_string_pretty(&marker).map_err(|e| DatasetError::Cache {
        path: data.join(SIM_MARKER),
        message: e.to_string(),
    })?;
    mb_atomic::write_bytes(&data.join(SIM_MARKER), text.as_bytes())
        .map_err(io(&data.join(SIM_MARKER)))?;
    if let Some(parent) = dir.parent() {
        std::fs::create_dir_all(parent).map_err(io(parent))?;
    }
    if dir.exists() {
        // Incomplete or stale folder of the same name: replace it.
        std::fs::remove_dir_all(&dir).map_err(io(&dir))?;
    }
    if let Err(e) = std::fs::rename(&data, &dir) {
        // A concurrent run may have finished first; use its result if complete.
        if let Some(m) = read_marker(&dir).filter(|m| matches(m)) {
            return Ok(SimulatedSet {
                dir,
                marker: m,
                generated: false,
            });
        }
        return Err(DatasetError::Io {
            path: dir,
            source: e,
        });
    }
    Ok(SimulatedSet {
        dir,
        marker,
        generated: true,
    })
}

/// Voxel sizes for user data: a 1-2-5 value near 1/500 of the bounding-box diagonal, then ×2
/// and ×4 (quick: the largest).
pub fn voxel_sizes_for(ensemble: &Ensemble, quick: bool) -> Vec<f64> {
    let diag = ensemble.bounds().map_or(1.0, |b| b.diagonal()).max(1e-3);
    let raw = diag / 500.0;
    let e = raw.log10().floor();
    let base = 10f64.powf(e);
    let m = raw / base;
    let nice = if m < 1.5 {
        1.0
    } else if m < 3.5 {
        2.0
    } else if m < 7.5 {
        5.0
    } else {
        10.0
    } * base;
    // Round away binary noise (0.30000000000000004).
    let r = |v: f64| (v * 1e9).round() / 1e9;
    if quick {
        vec![r(nice * 4.0)]
    } else {
        vec![r(nice), r(nice * 2.0), r(nice * 4.0)]
    }
}

fn read(path: &Path, options: &mb_io::ReadOptions) -> Result<mb_io::Loaded, DatasetError> {
    mb_io::read_input(path, options).map_err(|source| DatasetError::Read {
        path: path.to_path_buf(),
        source: Box::new(source),
    })
}

/// Resolve a dataset name or a path.
///
/// - A registered name uses the real data when they are in the cache; otherwise it generates
///   (once) the simulated look-alike into the cache, reads it back through `mb_io::read_input`
///   like real data and returns a notice saying so and how to fetch the real set. `quick`
///   selects the reduced simulation (a separate cached variant, `provenance.quick = true`) and
///   the manifest's quick voxel sizes.
/// - An existing file or folder is read as user data.
pub fn resolve(
    name_or_path: &str,
    registry: &Registry,
    cache_dir: &Path,
    quick: bool,
) -> Result<Resolved, DatasetError> {
    resolve_with(
        name_or_path,
        registry,
        cache_dir,
        quick,
        &mb_io::ReadOptions::default(),
    )
}

/// [`resolve`] with reader options for a user path (format, column spec, scan range, ...);
/// registered datasets use their manifest's own settings.
pub fn resolve_with(
    name_or_path: &str,
    registry: &Registry,
    cache_dir: &Path,
    quick: bool,
    read_options: &mb_io::ReadOptions,
) -> Result<Resolved, DatasetError> {
    if let Some(m) = registry.get(name_or_path) {
        return resolve_manifest(m, cache_dir, quick);
    }
    let path = Path::new(name_or_path);
    if path.exists() {
        let loaded = read(path, read_options)?;
        let dataset = path.file_stem().map_or_else(
            || name_or_path.to_string(),
            |s| s.to_string_lossy().into_owned(),
        );
        let voxel_sizes = voxel_sizes_for(&loaded.ensemble, quick);
        return Ok(Resolved {
            ensemble: loaded.ensemble,
            provenance: Provenance {
                kind: ProvenanceKind::User,
                dataset,
                source: "user path".into(),
                seed: None,
                recipe_version: None,
                quick: false,
                path: path.display().to_string(),
            },
            ground_truth: None,
            notice: None,
            voxel_sizes,
            method_voxel_sizes: Default::default(),
            warnings: loaded.warnings,
        });
    }
    Err(DatasetError::UnknownDataset {
        name: name_or_path.to_string(),
        known: registry.names(),
    })
}

/// [`resolve`] for a manifest.
pub fn resolve_manifest(
    m: &Manifest,
    cache_dir: &Path,
    quick: bool,
) -> Result<Resolved, DatasetError> {
    let method_voxel_sizes = if quick {
        Default::default()
    } else {
        m.method_voxel_sizes.clone()
    };
    let voxel_sizes = if quick {
        m.quick_voxel_sizes.clone()
    } else {
        m.voxel_sizes.clone()
    };
    if let Some(real) = present_real_dir(m, cache_dir) {
        let scans = crate::fetch::scan_folder(&real)?;
        let loaded = read(&scans, &m.read_options())?;
        return Ok(Resolved {
            ensemble: loaded.ensemble,
            provenance: Provenance {
                kind: ProvenanceKind::Real,
                dataset: m.name.clone(),
                source: m
                    .source
                    .as_ref()
                    .map_or_else(String::new, |s| s.url.clone()),
                seed: None,
                recipe_version: None,
                quick: false,
                path: scans.display().to_string(),
            },
            ground_truth: None,
            notice: None,
            voxel_sizes,
            method_voxel_sizes,
            warnings: loaded.warnings,
        });
    }
    let Some(sim) = &m.simulation else {
        return Err(DatasetError::NotAvailable {
            name: m.name.clone(),
        });
    };
    let set = simulate_into_cache(m, cache_dir, quick, &|_, _| {})?;
    let loaded = read(
        &set.dir,
        &mb_io::ReadOptions {
            format: Some(mb_io::InputFormat::Dtk),
            ..mb_io::ReadOptions::default()
        },
    )?;
    let recipe = mb_sim::recipe(&sim.scene, quick).ok_or_else(|| {
        DatasetError::Simulation(mb_sim::SimError::UnknownRecipe(sim.scene.clone()))
    })?;
    let surface_samples = read_truth(&set.dir.join(TRUTH_FILE))?;
    let variant = if quick { ", quick variant" } else { "" };
    let how = if set.generated { "generated" } else { "cached" };
    let mut notice = match &m.source {
        Some(s) => format!(
            "{name}: the real scans are not in the cache ({real}); using a SIMULATED look-alike \
             ({how}: mb-sim recipe {scene} v{v}, seed {seed}{variant}, {pts} points in {n} scans, {dir}). \
             Results are labelled `simulated`. To use the real data run `just fetch {name}` \
             (downloads {url}).",
            name = m.name,
            real = crate::registry::real_dir(cache_dir, &m.name).display(),
            scene = sim.scene,
            v = set.marker.recipe_version,
            seed = sim.seed,
            pts = set.marker.points_per_scan.iter().sum::<usize>(),
            n = set.marker.points_per_scan.len(),
            dir = set.dir.display(),
            url = s.url,
        ),
        None => format!(
            "{name}: a SIMULATED dataset ({how}: mb-sim recipe {scene} v{v}, seed {seed}{variant}, {pts} points in {n} scans, {dir}).",
            name = m.name,
            scene = sim.scene,
            v = set.marker.recipe_version,
            seed = sim.seed,
            pts = set.marker.points_per_scan.iter().sum::<usize>(),
            n = set.marker.points_per_scan.len(),
            dir = set.dir.display(),
        ),
    };
    if sim.recipe_version != set.marker.recipe_version {
        notice.push_str(&format!(
            " Note: the manifest names recipe v{} but this build of mb-sim has v{}; the data follow v{} (update recipe_version in {}.toml).",
            sim.recipe_version, set.marker.recipe_version, set.marker.recipe_version, m.name
        ));
    }
    Ok(Resolved {
        ensemble: loaded.ensemble,
        provenance: Provenance {
            kind: ProvenanceKind::Simulated,
            dataset: m.name.clone(),
            source: format!("mb-sim recipe {} v{}", sim.scene, set.marker.recipe_version),
            seed: Some(sim.seed),
            recipe_version: Some(set.marker.recipe_version),
            quick,
            path: set.dir.display().to_string(),
        },
        ground_truth: Some(GroundTruth {
            scene: recipe.scene,
            surface_samples,
        }),
        notice: Some(notice),
        voxel_sizes,
        method_voxel_sizes,
        warnings: loaded.warnings,
    })
}
