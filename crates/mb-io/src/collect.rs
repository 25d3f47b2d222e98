//! Collecting a stream into an ensemble: the whole-file read ([`crate::read_input`]) is
//! [`PointStream::read_all`], which fills each scan's cloud straight from the chunk readers;
//! [`StreamCollector`] builds the same result from items a consumer already holds.

use std::path::{Path, PathBuf};

use mb_core::{Ensemble, Scan};

use crate::chunk::{empty_cloud, reserve_points, PointChunk, ScanInfo, StreamItem};
use crate::error::IoError;
use crate::local_origin::{shift_to_local_origin, shift_warning};
use crate::options::InputFormat;
use crate::stream::PointStream;

/// What [`crate::read_input`] returns.
#[derive(Debug, Clone, PartialEq)]
pub struct Loaded {
    /// The scans.
    pub ensemble: Ensemble,
    /// Name of the detected format, e.g. `"ply binary_little_endian"`, `"3dtk uosr"`.
    pub format: String,
    /// Points dropped because a coordinate was NaN or infinite.
    pub dropped_nonfinite: usize,
    /// Human-readable warnings (already counted, for the caller to print once).
    pub warnings: Vec<String>,
}

/// Builds a [`Loaded`] from a stream's items, exactly as [`crate::read_input`] would return
/// it: push every item in order, then [`StreamCollector::finish`].
#[derive(Debug)]
pub struct StreamCollector {
    path: PathBuf,
    format: InputFormat,
    ensemble: Ensemble,
    infos: Vec<ScanInfo>,
    dropped: usize,
}

impl StreamCollector {
    /// A collector for the stream of `path` in `format` ([`PointStream::path`],
    /// [`PointStream::format`]).
    pub fn new(path: &Path, format: InputFormat) -> Self {
        StreamCollector {
            path: path.to_path_buf(),
            format,
            ensemble: Ensemble::default(),
            infos: Vec::new(),
            dropped: 0,
        }
    }

    fn begin_scan(&mut self, info: ScanInfo) {
        self.ensemble.scans.push(Scan {
            name: info.name.clone(),
            world_from_scan: info.world_from_scan,
            sensor_origin_in_world: info.sensor_origin_in_world,
            cloud: empty_cloud(info.attributes, 0),
        });
        self.infos.push(info);
    }

    /// Add one item of the stream.
    pub fn push(&mut self, item: StreamItem) {
        match item {
            StreamItem::Scan(info) => self.begin_scan(info),
            StreamItem::Chunk(PointChunk {
                cloud,
                dropped_nonfinite,
                ..
            }) => {
                self.dropped += dropped_nonfinite;
                if let Some(scan) = self.ensemble.scans.last_mut() {
                    if scan.cloud.is_empty() {
                        scan.cloud = cloud;
                    } else {
                        crate::chunk::append_range(&mut scan.cloud, &cloud, 0..cloud.len());
                    }
                }
            }
        }
    }

    /// The ensemble with its format name, dropped count and warnings, after the checks of
    /// every read: the non-finite warning, the empty check, the local-origin shift.
    pub fn finish(self) -> Result<Loaded, IoError> {
        let path = self.path.clone();
        let mut loaded = self.finish_unshifted()?;
        apply_local_origin(&path, &mut loaded);
        Ok(loaded)
    }

    /// [`StreamCollector::finish`] without the local-origin shift (the points as the file
    /// holds them, plus a PLY's `georef_offset` comment as the ensemble's offset).
    pub(crate) fn finish_unshifted(self) -> Result<Loaded, IoError> {
        let StreamCollector {
            path,
            format,
            mut ensemble,
            infos,
            dropped,
        } = self;
        let mut warnings = Vec::new();
        let name = if format == InputFormat::Dtk {
            let mut variants: Vec<&str> = Vec::new();
            for info in &infos {
                let v = info.format.strip_prefix("3dtk ").unwrap_or(&info.format);
                if !variants.contains(&v) {
                    variants.push(v);
                }
            }
            for (info, scan) in infos.iter().zip(&ensemble.scans) {
                if scan.cloud.is_empty() {
                    warnings.push(format!("{}: scan has no points", info.path.display()));
                }
            }
            format!("3dtk {}", variants.join("+"))
        } else {
            infos
                .first()
                .map_or_else(|| format.name().to_string(), |i| i.format.clone())
        };
        let detail = match infos.first().and_then(|i| i.grid) {
            Some([w, h]) if dropped > 0 => Some(format!(
                " (invalid pixels of the organised {w} x {h} cloud)"
            )),
            _ => None,
        };
        if let (Some(info), InputFormat::Ply) = (infos.first(), format) {
            ensemble.georef_offset = info.georef_offset;
        }
        let mut loaded = Loaded {
            ensemble,
            format: name,
            dropped_nonfinite: dropped,
            warnings,
        };
        check(&path, &mut loaded, detail.as_deref())?;
        Ok(loaded)
    }
}

impl PointStream {
    /// Read the rest of the stream into one [`Loaded`], the result of [`crate::read_input`]:
    /// the chunk readers fill each scan's cloud directly (presized from the header counts).
    pub fn read_all(self) -> Result<Loaded, IoError> {
        let path = self.path().to_path_buf();
        let mut loaded = self.read_all_unshifted()?;
        apply_local_origin(&path, &mut loaded);
        Ok(loaded)
    }

    /// [`PointStream::read_all`] without the local-origin shift.
    pub(crate) fn read_all_unshifted(mut self) -> Result<Loaded, IoError> {
        let mut collector = StreamCollector::new(self.path(), self.format());
        let chunk = self.chunk_points();
        while let Some(info) = self.start_scan()? {
            collector.begin_scan(info);
            let mut dropped = 0;
            loop {
                let hint = self.remaining_hint();
                let Some(scan) = collector.ensemble.scans.last_mut() else {
                    break;
                };
                let cloud = &mut scan.cloud;
                if cloud.positions.capacity() - cloud.len() < hint {
                    reserve_points(cloud, hint + hint / 16);
                }
                if self.fill_current(cloud, chunk, &mut dropped)? {
                    break;
                }
            }
            collector.dropped += dropped;
        }
        collector.finish_unshifted()
    }
}

/// The local-origin shift of large coordinates ([`shift_to_local_origin`]) with its warning.
pub(crate) fn apply_local_origin(path: &Path, loaded: &mut Loaded) {
    if let Some(off) = shift_to_local_origin(&mut loaded.ensemble) {
        loaded.warnings.push(shift_warning(path, &off));
    }
}

/// The checks of every read: the non-finite warning, the empty check, the range check.
fn check(path: &Path, loaded: &mut Loaded, detail: Option<&str>) -> Result<(), IoError> {
    if loaded.dropped_nonfinite > 0 {
        loaded.warnings.insert(
            0,
            format!(
                "{}: dropped {} points with non-finite (NaN/Inf) coordinates{}",
                path.display(),
                loaded.dropped_nonfinite,
                detail.unwrap_or("")
            ),
        );
    }
    if loaded.ensemble.is_empty() {
        return Err(IoError::EmptyCloud {
            path: path.to_path_buf(),
            detail: if loaded.dropped_nonfinite > 0 {
                format!(
                    " ({} non-finite points were dropped)",
                    loaded.dropped_nonfinite
                )
            } else {
                String::new()
            },
        });
    }
    check_range(path, &loaded.ensemble)
}

/// Refuses coordinates that span more than an f64 holds.
pub(crate) fn check_range(path: &Path, ensemble: &Ensemble) -> Result<(), IoError> {
    // Finite coordinates can still span more than an f64 holds (±1e308, a corrupt LAS scale):
    // the local-origin shift would turn them into infinities (found by fuzzing).
    if let Some(b) = ensemble.bounds() {
        let extent = b.extent();
        if !(extent.x.is_finite() && extent.y.is_finite() && extent.z.is_finite()) {
            return Err(IoError::Corrupt {
                path: path.to_path_buf(),
                offset: 0,
                message: format!(
                    "the coordinates span from ({:e}, {:e}, {:e}) to ({:e}, {:e}, {:e}), more \
                     than a 64-bit float can hold; the file (or its LAS scale/offset) is corrupt",
                    b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z
                ),
            });
        }
    }
    Ok(())
}
