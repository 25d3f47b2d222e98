//! Loading one cloud of the suite: check every file against its manifest checksum, read the
//! inputs with the manifest's reader settings into one ensemble, and describe it as real data.

use std::path::{Path, PathBuf};

use clap::ValueEnum;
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
    #[error("`--format {0}` is not a format meshbench reads (ply, pcd, xyz, las, raw, 3dtk)")]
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
        sensor_origin: cloud.read.sensor_origin,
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
    use crate::eval::suite::manifest::{CloudFile, CloudRead};

    /// A one-file manifest of `bytes` written to `<data>/cloud.bin`, read as `read`.
    fn one_file_cloud(data: &Path, bytes: &[u8], read: CloudRead) -> CloudManifest {
        std::fs::write(data.join("cloud.bin"), bytes).unwrap();
        CloudManifest {
            name: "cloud".into(),
            description: "a test cloud".into(),
            voxel_size: 0.5,
            inputs: vec!["cloud.bin".into()],
            read,
            repository: "https://example.org/repo".into(),
            licence: "test".into(),
            files: vec![CloudFile {
                path: "cloud.bin".into(),
                sha256: format!("{:x}", Sha256::digest(bytes)),
                url: "https://example.org/cloud.bin".into(),
            }],
        }
    }

    /// Little-endian float32 records.
    fn float32_records(values: &[f32]) -> Vec<u8> {
        values.iter().flat_map(|v| v.to_le_bytes()).collect()
    }

    fn raw_read(columns: &str) -> CloudRead {
        CloudRead {
            format: Some("raw".into()),
            columns: Some(columns.into()),
            sensor_origin: Some([1.0, 2.0, 3.0]),
        }
    }

    #[test]
    fn raw_float32_clouds_are_read_with_the_manifest_columns_and_sensor_origin() {
        let tmp = tempfile::tempdir().unwrap();
        let bytes = float32_records(&[
            1.0, 0.0, 0.5, 0.25, //
            0.0, 2.0, -0.5, 0.5, //
            -3.0, 1.5, 4.0, 0.75,
        ]);
        let cloud = one_file_cloud(tmp.path(), &bytes, raw_read("x,y,z,intensity"));
        let resolved = resolve(&cloud, tmp.path()).unwrap();
        assert_eq!(resolved.provenance.kind, ProvenanceKind::Real);
        assert_eq!(resolved.voxel_sizes, [0.5]);
        let scans = &resolved.ensemble.scans;
        assert_eq!(scans.len(), 1);
        let positions: Vec<[f64; 3]> = scans[0]
            .cloud
            .positions
            .iter()
            .map(|p| {
                let w = scans[0].world_from_scan * p;
                [w.x, w.y, w.z]
            })
            .collect();
        assert_eq!(
            positions,
            [[1.0, 0.0, 0.5], [0.0, 2.0, -0.5], [-3.0, 1.5, 4.0]]
        );
        let origin = scans[0].sensor_origin_in_world.unwrap();
        assert_eq!([origin.x, origin.y, origin.z], [1.0, 2.0, 3.0]);
    }

    #[test]
    fn a_raw_file_that_is_not_whole_records_is_refused_naming_it() {
        let tmp = tempfile::tempdir().unwrap();
        let bytes = float32_records(&[1.0, 0.0, 0.5, 0.25, 0.0, 2.0]);
        let cloud = one_file_cloud(tmp.path(), &bytes, raw_read("x,y,z,intensity"));
        let e = resolve(&cloud, tmp.path()).unwrap_err();
        assert!(matches!(e, Skip::Failed(_)), "{e}");
        assert!(e.to_string().contains("cloud.bin"), "{e}");
    }

    #[test]
    fn an_unknown_format_is_refused_before_reading() {
        let tmp = tempfile::tempdir().unwrap();
        let read = CloudRead {
            format: Some("e57".into()),
            ..CloudRead::default()
        };
        let cloud = one_file_cloud(tmp.path(), b"whatever", read);
        let e = resolve(&cloud, tmp.path()).unwrap_err();
        assert!(matches!(&e, Skip::Format(f) if f == "e57"), "{e}");
    }

    #[test]
    fn resolve_checks_every_file_before_reading() {
        let tmp = tempfile::tempdir().unwrap();
        let bytes = float32_records(&[1.0, 0.0, 0.5, 0.25]);
        let mut cloud = one_file_cloud(tmp.path(), &bytes, raw_read("x,y,z,intensity"));
        cloud.files[0].sha256 = "f".repeat(64);
        let e = resolve(&cloud, tmp.path()).unwrap_err();
        assert!(matches!(e, Skip::Checksum { .. }), "{e}");
        std::fs::remove_file(tmp.path().join("cloud.bin")).unwrap();
        let e = resolve(&cloud, tmp.path()).unwrap_err();
        assert!(matches!(e, Skip::Missing { .. }), "{e}");
        assert!(
            e.to_string().contains("https://example.org/cloud.bin"),
            "{e}"
        );
    }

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
