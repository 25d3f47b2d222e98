//! Shared pieces of the fuzz targets: the readers take paths, so each input is written to a
//! per-process scratch file in /dev/shm (RAM; falls back to the temp folder) and read back.
//! A successful read must satisfy the reader's promises (non-empty, finite positions,
//! attribute arrays as long as the positions); an error is fine; a panic, an abort on a huge
//! allocation (libFuzzer's -rss_limit_mb / -malloc_limit_mb) or a hang (-timeout) is a bug.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use mb_io::{read_input, InputFormat, ReadOptions};

/// The scratch folder of this process (created once).
pub fn scratch() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let base = if Path::new("/dev/shm").is_dir() {
            PathBuf::from("/dev/shm")
        } else {
            std::env::temp_dir()
        };
        let d = base.join(format!("mbfuzz-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).expect("scratch folder");
        d
    })
}

/// Write `bytes` to `name` in the scratch folder and return its path.
pub fn put(name: &str, bytes: &[u8]) -> PathBuf {
    let p = scratch().join(name);
    std::fs::write(&p, bytes).expect("write scratch file");
    p
}

/// Read `path` as `format` (strict or lenient about NaN) and check what a reader promises.
pub fn read_and_check(path: &Path, format: Option<InputFormat>, options: ReadOptions) {
    let options = ReadOptions { format, ..options };
    if let Ok(loaded) = read_input(path, &options) {
        check_loaded(&loaded);
    }
}

/// The promises of a successful read.
pub fn check_loaded(loaded: &mb_io::Loaded) {
    assert!(loaded.ensemble.point_count() > 0, "Ok with an empty ensemble");
    for s in &loaded.ensemble.scans {
        if let Err(e) = s.cloud.validate() {
            panic!("reader returned an invalid cloud: {e}");
        }
        for p in &s.cloud.positions {
            assert!(
                p.x.is_finite() && p.y.is_finite() && p.z.is_finite(),
                "reader returned a non-finite point {p:?}"
            );
        }
    }
}

/// The voxel-map file checksum, so the map target can get past it and reach the record checks.
pub use mb_voxel_planes::io::checksum as map_checksum;
