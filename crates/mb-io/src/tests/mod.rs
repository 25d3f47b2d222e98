//! Unit and integration tests of the readers and writers (in-crate, so the byte-level parsers
//! can be driven from memory), one file per format plus the streaming, robustness and writer
//! tests.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};

use nalgebra::Point3;

use super::*;

mod dtk_read;
mod inputs_read;
mod las_read;
mod misc;
mod pcd_read;
mod ply_points_writer;
mod ply_read;
mod raw_read;
mod robust;
mod stream_chunks;
mod stream_errors;
mod xyz_read;

pub(crate) fn tmp() -> tempfile::TempDir {
    tempfile::tempdir().unwrap()
}

pub(crate) fn write(dir: &Path, name: &str, bytes: impl AsRef<[u8]>) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

pub(crate) fn read(path: &Path) -> Result<Loaded, IoError> {
    read_input(path, &ReadOptions::default())
}

pub(crate) fn err(path: &Path) -> String {
    match read(path) {
        Ok(l) => panic!("expected an error, got {} points", l.ensemble.point_count()),
        Err(e) => e.to_string(),
    }
}

pub(crate) fn assert_close(a: Point3<f64>, b: Point3<f64>, tol: f64) {
    assert!((a - b).norm() <= tol, "{a} vs {b}");
}

/// The shared data folder (`../shared/data` beside the workspace).
pub(crate) fn shared_data(sub: &str) -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data")).join(sub)
}

/// Read bytes in memory as if they were the file `name`, through the stream collected.
pub(crate) fn read_bytes(
    name: &str,
    format: InputFormat,
    bytes: &[u8],
    options: &ReadOptions,
) -> Result<Loaded, IoError> {
    PointStream::from_bytes(
        Path::new(name),
        format,
        bytes.to_vec(),
        options,
        DEFAULT_CHUNK_POINTS,
        bytes::BLOCK_BYTES,
    )?
    .read_all()
}
