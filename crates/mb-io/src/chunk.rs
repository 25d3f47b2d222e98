//! What a [`PointStream`](crate::PointStream) hands out — scan headers, point chunks, byte
//! progress — and the one interface every format's chunk reader implements.

use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use mb_core::{AttributeSet, PointCloud, Rgb};
use nalgebra::{Isometry3, Point3, Vector3};

use crate::error::IoError;

/// Default points per chunk of a [`PointStream`](crate::PointStream): 2²⁰ (about 24 MiB of
/// positions plus their attributes).
pub const DEFAULT_CHUNK_POINTS: usize = 1 << 20;

/// A scan about to be streamed: everything known before its first point.
#[derive(Debug, Clone, PartialEq)]
pub struct ScanInfo {
    /// 0-based index of the scan in the input ([`PointChunk::scan`] refers to it).
    pub index: usize,
    /// Short name: the file stem (`scan003`, `kitti_000008`).
    pub name: String,
    /// The file the points come from.
    pub path: PathBuf,
    /// Format and encoding, e.g. `ply binary_little_endian`, `3dtk uosr`,
    /// `raw float32 (x,y,z,intensity)`.
    pub format: String,
    /// The scanner pose: maps scan-frame coordinates to world coordinates. The chunks' points
    /// are already in the world frame.
    pub world_from_scan: Isometry3<f64>,
    /// Where the sensor was, in the world frame, when the file or
    /// [`ReadOptions::sensor_origin`](crate::ReadOptions::sensor_origin) says.
    pub sensor_origin_in_world: Option<Point3<f64>>,
    /// The attributes every chunk of this scan carries.
    pub attributes: AttributeSet,
    /// The record count the header declares (PLY, PCD, LAS, raw: from the file size); `None`
    /// for text. Records with non-finite coordinates are among them (they are dropped).
    pub declared_points: Option<u64>,
    /// `width × height` of an organised (image-structured) PCD cloud.
    pub grid: Option<[u64; 2]>,
    /// `comment georef_offset X Y Z` of a PLY file (zero otherwise).
    pub georef_offset: Vector3<f64>,
    /// Size of the scan's file in bytes.
    pub bytes: u64,
}

impl ScanInfo {
    /// The header of the only scan of a file, with an identity pose and no sensor origin.
    pub(crate) fn for_file(
        path: &Path,
        bytes: u64,
        format: String,
        attributes: AttributeSet,
    ) -> Self {
        ScanInfo {
            index: 0,
            name: stem(path),
            path: path.to_path_buf(),
            format,
            world_from_scan: Isometry3::identity(),
            sensor_origin_in_world: None,
            attributes,
            declared_points: None,
            grid: None,
            georef_offset: Vector3::zeros(),
            bytes,
        }
    }
}

/// A file's name without its (last) extension, as a scan name.
pub(crate) fn stem(path: &Path) -> String {
    path.file_stem()
        .map_or_else(|| "cloud".to_string(), |s| s.to_string_lossy().into_owned())
}

/// A run of consecutive points of one scan, owned (and `Send`), in the world frame.
#[derive(Debug, Clone, PartialEq)]
pub struct PointChunk {
    /// Index of the scan ([`ScanInfo::index`]).
    pub scan: usize,
    /// Index of the chunk's first point among the scan's delivered points.
    pub first_point: usize,
    /// The points with the scan's attributes ([`ScanInfo::attributes`]).
    pub cloud: PointCloud,
    /// Records with a NaN/Inf coordinate dropped while reading this chunk.
    pub dropped_nonfinite: usize,
}

/// One step of a [`PointStream`](crate::PointStream): a scan starts, or a chunk of its points.
#[derive(Debug, Clone, PartialEq)]
pub enum StreamItem {
    /// A new scan; its chunks follow.
    Scan(ScanInfo),
    /// Points of the current scan.
    Chunk(PointChunk),
}

/// Bytes read out of the input's total size (known when the stream is opened). Cheap to clone
/// and `Send + Sync`, so a progress bar on another thread can poll it.
#[derive(Debug, Clone)]
pub struct Progress {
    consumed: Arc<AtomicU64>,
    total: u64,
}

impl Progress {
    pub(crate) fn new(total: u64) -> Self {
        Progress {
            consumed: Arc::new(AtomicU64::new(0)),
            total,
        }
    }

    pub(crate) fn counter(&self) -> Arc<AtomicU64> {
        self.consumed.clone()
    }

    /// Bytes of the input read so far (at most [`Progress::bytes_total`]).
    pub fn bytes_consumed(&self) -> u64 {
        self.consumed.load(Ordering::Relaxed).min(self.total)
    }

    /// Size of the input in bytes: the file, or the sum of a 3DTK folder's `.3d` files.
    pub fn bytes_total(&self) -> u64 {
        self.total
    }

    /// Record that everything up to `offset` of the input has been read.
    pub(crate) fn reach(&self, offset: u64) {
        self.consumed.fetch_max(offset, Ordering::Relaxed);
    }
}

/// A chunk reader of one scan. Implementations append whole points and never hold more than a
/// bounded look-ahead (one block of the file and what it decodes to) beyond the points asked
/// for.
pub(crate) trait ScanSource: Send {
    /// Append up to `max` points to `out` (whose attribute vectors match the scan's
    /// attributes) and add the records dropped for a non-finite coordinate to `dropped`.
    /// Appends exactly `max` unless the scan ends; returns `Ok(true)` when it has ended. On an
    /// error, `out` holds the points read before it.
    fn fill(
        &mut self,
        out: &mut PointCloud,
        max: usize,
        dropped: &mut usize,
    ) -> Result<bool, IoError>;

    /// How many more points to expect (exact for declared counts, an estimate for text,
    /// bounded by the bytes left in the file), for presizing.
    fn remaining_hint(&self) -> usize;
}

/// A scan's header with its chunk reader.
pub(crate) type OpenedScan = (ScanInfo, Box<dyn ScanSource>);

/// The scans of an input, opened one after the other.
pub(crate) trait ScanOpener: Send {
    /// The next scan's header and chunk reader; `None` after the last.
    fn next_scan(&mut self) -> Result<Option<OpenedScan>, IoError>;
}

/// The one scan of a single-file input, opened up front.
pub(crate) struct OneScan(pub Option<OpenedScan>);

impl ScanOpener for OneScan {
    fn next_scan(&mut self) -> Result<Option<OpenedScan>, IoError> {
        Ok(self.0.take())
    }
}

/// An empty cloud with the given attributes.
pub(crate) fn empty_cloud(attributes: AttributeSet, capacity: usize) -> PointCloud {
    PointCloud {
        positions: Vec::with_capacity(capacity),
        intensity: attributes.intensity.then(|| Vec::with_capacity(capacity)),
        temperature: attributes.temperature.then(|| Vec::with_capacity(capacity)),
        color: attributes.color.then(|| Vec::with_capacity(capacity)),
        normals: attributes.normals.then(|| Vec::with_capacity(capacity)),
    }
}

/// Make room for `additional` more points in every vector of `cloud`.
pub(crate) fn reserve_points(cloud: &mut PointCloud, additional: usize) {
    cloud.positions.reserve(additional);
    for v in [&mut cloud.intensity, &mut cloud.temperature]
        .into_iter()
        .flatten()
    {
        v.reserve(additional);
    }
    if let Some(v) = cloud.color.as_mut() {
        v.reserve(additional);
    }
    if let Some(v) = cloud.normals.as_mut() {
        v.reserve(additional);
    }
}

/// Append `src[range]` to `out` (attributes the two share).
pub(crate) fn append_range(out: &mut PointCloud, src: &PointCloud, range: Range<usize>) {
    fn ext<T: Clone>(a: &mut Option<Vec<T>>, b: &Option<Vec<T>>, r: Range<usize>) {
        if let (Some(a), Some(b)) = (a.as_mut(), b.as_ref()) {
            a.extend_from_slice(&b[r]);
        }
    }
    out.positions
        .extend_from_slice(&src.positions[range.clone()]);
    ext(&mut out.intensity, &src.intensity, range.clone());
    ext(&mut out.temperature, &src.temperature, range.clone());
    ext(&mut out.color, &src.color, range.clone());
    ext(&mut out.normals, &src.normals, range);
}

/// One record's values on their way into a cloud.
#[derive(Debug, Default)]
pub(crate) struct RecordValues {
    pub xyz: [f64; 3],
    pub intensity: f32,
    pub temperature: f32,
    pub color: Rgb,
    pub normal: [f32; 3],
}

/// Append a record's point; when a coordinate is NaN or infinite, count the record as dropped
/// instead, or refuse it at `location` when `strict`.
#[inline(always)]
pub(crate) fn push_finite(
    out: &mut PointCloud,
    v: &RecordValues,
    strict: bool,
    dropped: &mut usize,
    path: &Path,
    location: impl FnOnce() -> String,
) -> Result<(), IoError> {
    if !v.xyz.iter().all(|c| c.is_finite()) {
        if strict {
            return Err(IoError::NonFinite {
                path: path.to_path_buf(),
                location: location(),
            });
        }
        *dropped += 1;
        return Ok(());
    }
    out.push_point(
        Point3::from(v.xyz),
        v.intensity,
        v.temperature,
        v.color,
        Vector3::from(v.normal),
    );
    Ok(())
}
