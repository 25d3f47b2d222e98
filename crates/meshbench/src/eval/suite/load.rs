//! Loading one cloud of the suite: check every file against its manifest checksum, read the
//! inputs with the manifest's reader settings into one ensemble, and describe it as real data.

use std::path::{Path, PathBuf};

use clap::ValueEnum;
use mb_core::nalgebra::Point3;
use mb_core::Ensemble;
use mb_datasets::{Provenance, ProvenanceKind, Resolved};
use sha2::{Digest, Sha256};

use super::manifest::CloudManifest;
use crate::{guard, FormatArg, ReadArgs};

/// Why a cloud is not measured.
#[derive(Debug, thiserror::Error)]
pub enum Skip {
    /// A file is not in the data folder.
    #[error("{path} is absent (download it from {url})")]
    Missing {
        /// Where it should be.
        path: PathBuf,
        /// Where to get it.
        url: String,
    },
    /// A file's bytes are not the upstream file's.
    #[error("{path} has SHA-256 {found}, the manifest records {expected}: it is not the upstream file ({url})")]
    Checksum {
        /// The file.
        path: PathBuf,
        /// The manifest's digest.
        expected: String,
        /// The file's digest.
        found: String,
        /// Where the upstream file is.
        url: String,
    },
    /// This build's readers do not know the manifest's format.
    #[error("this build cannot read `--format {0}` (the reader for it is not in this build yet)")]
    Format(String),
    /// Reading or checking failed.
    #[error("{0:#}")]
    Failed(anyhow::Error),
}

/// Check and read `cloud` from `data_root`.
pub fn resolve(cloud: &CloudManifest, data_root: &Path) -> Result<Resolved, Skip> {
    for f in &cloud.files {
        check_file(&data_root.join(&f.path), &f.sha256, &f.url)?;
    }
    let read = read_args(cloud)?;
    let mut ensemble = Ensemble::default();
    let mut warnings = Vec::new();
    for (i, input) in cloud.inputs.iter().enumerate() {
        let path = data_root.join(input);
        let loaded =
            mb_io::read_input(&path, &read.options()).map_err(|e| Skip::Failed(e.into()))?;
        if i > 0 && loaded.ensemble.georef_offset != ensemble.georef_offset {
            return Err(Skip::Failed(anyhow::anyhow!(
                "{} is shifted by another georeference offset than the inputs before it",
                path.display()
            )));
        }
        ensemble.georef_offset = loaded.ensemble.georef_offset;
        ensemble.scans.extend(loaded.ensemble.scans);
        warnings.extend(loaded.warnings);
    }
    if let Some(origin) = cloud.read.sensor_origin {
        for scan in &mut ensemble.scans {
            let at = Point3::new(origin[0], origin[1], origin[2]);
            scan.sensor_origin_in_world = Some(scan.world_from_scan * at);
        }
    }
    guard::check_points_memory(
        ensemble.point_count() as u64,
        guard::EVAL_BYTES_PER_POINT,
        "eval",
    )
    .map_err(|e| Skip::Failed((*e).into()))?;
    Ok(Resolved {
        ensemble,
        provenance: Provenance {
            kind: ProvenanceKind::Real,
            dataset: cloud.name.clone(),
            source: cloud.repository.clone(),
            seed: None,
            recipe_version: None,
            quick: false,
            path: data_root.join(&cloud.inputs[0]).display().to_string(),
        },
        ground_truth: None,
        notice: None,
        voxel_sizes: vec![cloud.voxel_size],
        method_voxel_sizes: Default::default(),
        warnings,
    })
}

/// The reader options of the manifest, refused when this build does not know its format.
fn read_args(cloud: &CloudManifest) -> Result<ReadArgs, Skip> {
    let format = match &cloud.read.format {
        Some(name) => {
            Some(FormatArg::from_str(name, true).map_err(|_| Skip::Format(name.clone()))?)
        }
        None => None,
    };
    Ok(ReadArgs {
        format,
        columns: cloud.read.columns.clone(),
        ..ReadArgs::default()
    })
}

/// The file exists and has the recorded digest.
fn check_file(path: &Path, sha256: &str, url: &str) -> Result<(), Skip> {
    let mut file = match std::fs::File::open(path) {
        Ok(f) => f,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            return Err(Skip::Missing {
                path: path.to_path_buf(),
                url: url.to_string(),
            })
        }
        Err(e) => {
            return Err(Skip::Failed(anyhow::anyhow!(
                "cannot open {}: {e}",
                path.display()
            )))
        }
    };
    let mut hasher = Sha256::new();
    std::io::copy(&mut file, &mut hasher)
        .map_err(|e| Skip::Failed(anyhow::anyhow!("cannot read {}: {e}", path.display())))?;
    let found = format!("{:x}", hasher.finalize());
    if found != sha256.to_ascii_lowercase() {
        return Err(Skip::Checksum {
            path: path.to_path_buf(),
            expected: sha256.to_string(),
            found,
            url: url.to_string(),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn a_changed_or_absent_file_is_refused_with_its_upstream_address() {
        let tmp = tempfile::tempdir().unwrap();
        let path = tmp.path().join("cloud.xyz");
        std::fs::write(&path, b"0 0 0\n").unwrap();
        let digest = format!("{:x}", Sha256::digest(b"0 0 0\n"));
        assert!(check_file(&path, &digest, "https://example.org/a").is_ok());
        let wrong = "0".repeat(64);
        let e = check_file(&path, &wrong, "https://example.org/a").unwrap_err();
        assert!(matches!(e, Skip::Checksum { .. }), "{e}");
        assert!(e.to_string().contains("https://example.org/a"), "{e}");
        let e =
            check_file(&tmp.path().join("absent"), &digest, "https://example.org/b").unwrap_err();
        assert!(matches!(e, Skip::Missing { .. }), "{e}");
    }
}
