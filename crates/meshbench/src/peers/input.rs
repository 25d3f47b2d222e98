//! The input every peer reads: the ensemble's points in the world frame with, for each point,
//! the sensor position it was seen from (where the scan has none, the world origin, as our
//! meshers orient normals), as binary little-endian PLY of doubles. Written once per run into
//! a temporary folder that also takes the peers' meshes and is removed afterwards.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use mb_core::Ensemble;

/// The peers' input file and their work folder.
pub struct PeerInput {
    dir: tempfile::TempDir,
    path: PathBuf,
}

impl PeerInput {
    /// Write `ensemble` into a new temporary folder.
    pub fn write(ensemble: &Ensemble) -> Result<Self> {
        let dir = tempfile::Builder::new()
            .prefix("meshbench-peers-")
            .tempdir()
            .context("cannot create a temporary folder for the peers")?;
        let path = dir.path().join("input.ply");
        let header = format!(
            "ply\nformat binary_little_endian 1.0\ncomment meshbench peer input: points and their sensor positions, world frame\nelement vertex {}\nproperty double x\nproperty double y\nproperty double z\nproperty double vx\nproperty double vy\nproperty double vz\nend_header\n",
            ensemble.point_count()
        );
        mb_io::atomic_write(&path, |w| {
            w.write_all(header.as_bytes())?;
            for scan in &ensemble.scans {
                let sensor = scan
                    .sensor_origin_in_world
                    .unwrap_or_else(mb_core::nalgebra::Point3::origin);
                for p in &scan.cloud.positions {
                    for v in [p.x, p.y, p.z, sensor.x, sensor.y, sensor.z] {
                        w.write_all(&v.to_le_bytes())?;
                    }
                }
            }
            Ok(())
        })?;
        Ok(Self { dir, path })
    }

    /// The input file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// A path in the work folder for a peer's output.
    pub fn work_file(&self, name: &str) -> PathBuf {
        self.dir.path().join(name)
    }
}
