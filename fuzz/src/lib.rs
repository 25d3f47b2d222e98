//! Shared pieces of the fuzz targets: the readers take paths, so each input is written to a
//! per-process scratch file in /dev/shm (RAM; falls back to the temp folder) and read back.
//! A successful read must satisfy the reader's promises (non-empty, finite positions,
//! attribute arrays as long as the positions); an error is fine; a panic, an abort on a huge
//! allocation (libFuzzer's -rss_limit_mb / -malloc_limit_mb) or a hang (-timeout) is a bug.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use mb_io::{read_input, InputFormat, Loaded, PointStream, ReadOptions, StreamCollector};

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

/// Read `path` chunk by chunk (`chunk` points) and collect the items as `read_input` would.
pub fn stream_collect(path: &Path, options: &ReadOptions, chunk: usize) -> Result<Loaded, mb_io::IoError> {
    let stream = PointStream::open(path, options, chunk)?;
    let mut collector = StreamCollector::new(stream.path(), stream.format());
    for item in stream {
        let item = item?;
        if let mb_io::StreamItem::Chunk(c) = &item {
            assert!(c.cloud.len() <= chunk, "a chunk of {} points for {chunk}", c.cloud.len());
            assert!(c.cloud.validate().is_ok(), "an invalid chunk");
        }
        collector.push(item);
    }
    collector.finish()
}

/// Bit-for-bit equality of two reads (NaN attributes compare equal to themselves).
pub fn same_loaded(a: &Loaded, b: &Loaded) -> bool {
    fn bits(c: &mb_core::PointCloud) -> Vec<u64> {
        let mut v: Vec<u64> = c.positions.iter().flat_map(|p| [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()]).collect();
        for a in [&c.intensity, &c.temperature].into_iter().flatten() {
            v.push(u64::MAX);
            v.extend(a.iter().map(|x| u64::from(x.to_bits())));
        }
        if let Some(a) = &c.color {
            v.push(u64::MAX - 1);
            v.extend(a.iter().map(|c| u64::from(c[0]) << 16 | u64::from(c[1]) << 8 | u64::from(c[2])));
        }
        if let Some(a) = &c.normals {
            v.push(u64::MAX - 2);
            v.extend(a.iter().flat_map(|n| [n.x, n.y, n.z].map(|x| u64::from(x.to_bits()))));
        }
        v
    }
    a.format == b.format
        && a.dropped_nonfinite == b.dropped_nonfinite
        && a.warnings == b.warnings
        && a.ensemble.georef_offset == b.ensemble.georef_offset
        && a.ensemble.scans.len() == b.ensemble.scans.len()
        && a.ensemble.scans.iter().zip(&b.ensemble.scans).all(|(x, y)| {
            x.name == y.name
                && x.world_from_scan == y.world_from_scan
                && x.sensor_origin_in_world == y.sensor_origin_in_world
                && bits(&x.cloud) == bits(&y.cloud)
        })
}

/// The voxel-map file checksum, so the map target can get past it and reach the record checks.
pub use mb_voxel_planes::io::checksum as map_checksum;
