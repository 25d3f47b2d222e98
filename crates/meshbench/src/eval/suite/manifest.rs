//! The real-data suite's manifests: one TOML file per cloud in `datasets/real/`, naming the
//! files to read (under the data folder), how to read them, the cell the cloud is measured at,
//! and every file's checksum and upstream address.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use serde::Deserialize;

/// One cloud of the suite.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CloudManifest {
    /// Name (= file stem): the `dataset` column and the folder of its meshes and renders.
    pub name: String,
    /// One line saying what the cloud is.
    pub description: String,
    /// The voxel size the cloud is measured at, metres.
    pub voxel_size: f64,
    /// What the reader reads, relative to the data folder: files or 3DTK folders; several
    /// inputs are one ensemble, their scans in this order.
    pub inputs: Vec<String>,
    /// How to read the inputs.
    #[serde(default)]
    pub read: CloudRead,
    /// The upstream repository.
    pub repository: String,
    /// Its licence or terms.
    pub licence: String,
    /// Every file the inputs consist of, checked before reading.
    pub files: Vec<CloudFile>,
}

/// Reader settings of a cloud.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CloudRead {
    /// The format, as `--format` takes it (detected from the file when absent).
    pub format: Option<String>,
    /// The column spec, as `--columns` takes it (text and raw record files).
    pub columns: Option<String>,
    /// Where the sensor was in the file's frame, when the file does not say.
    pub sensor_origin: Option<[f64; 3]>,
}

/// One file of a cloud.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CloudFile {
    /// Path relative to the data folder.
    pub path: String,
    /// SHA-256 of the file, lower-case hex.
    pub sha256: String,
    /// Where to download it.
    pub url: String,
}

impl CloudManifest {
    /// Parse and check one manifest.
    pub fn load(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("cannot read {}", path.display()))?;
        let m: CloudManifest = toml::from_str(&text)
            .with_context(|| format!("{}: not a cloud manifest", path.display()))?;
        let stem = path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or_default();
        if m.name != stem {
            bail!(
                "{}: name `{}` differs from the file name",
                path.display(),
                m.name
            );
        }
        if !(m.voxel_size.is_finite() && m.voxel_size > 0.0) {
            bail!(
                "{}: voxel_size must be a positive number of metres",
                path.display()
            );
        }
        if m.inputs.is_empty() || m.files.is_empty() {
            bail!("{}: needs at least one input and one file", path.display());
        }
        if let Some(f) = m
            .files
            .iter()
            .find(|f| f.sha256.len() != 64 || !f.sha256.chars().all(|c| c.is_ascii_hexdigit()))
        {
            bail!(
                "{}: sha256 of {} must be 64 hex digits",
                path.display(),
                f.path
            );
        }
        Ok(m)
    }
}

/// Every manifest of `dir`, sorted by name.
pub fn load_all(dir: &Path) -> Result<Vec<CloudManifest>> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .with_context(|| format!("cannot list the real-data manifests in {}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    paths.iter().map(|p| CloudManifest::load(p)).collect()
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn the_shipped_manifests_load_and_name_distinct_checked_files() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../datasets/real");
        let clouds = load_all(&dir).unwrap();
        assert_eq!(clouds.len(), 7);
        let mut names = std::collections::BTreeSet::new();
        for c in &clouds {
            assert!(names.insert(c.name.clone()));
            for f in &c.files {
                assert!(f.url.starts_with("https://"), "{}", f.url);
                assert!(
                    c.inputs.iter().any(|i| f.path.starts_with(i.as_str())),
                    "{}: {} is not under an input",
                    c.name,
                    f.path
                );
            }
        }
    }
}
