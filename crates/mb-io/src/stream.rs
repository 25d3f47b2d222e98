//! Streaming reads: every format as an iterator of bounded, owned point chunks, scan by scan.
//!
//! [`PointStream::open`] reads the header(s) and yields [`StreamItem::Scan`] (name, pose,
//! sensor origin, attributes) before the first [`StreamItem::Chunk`] of each scan. A chunk
//! holds at most the stream's chunk size in points (every chunk but the last of a scan holds
//! exactly that many); points are in the world frame, converted as by [`crate::read_input`],
//! which is this stream collected ([`PointStream::read_all`]). The local-origin shift of large
//! coordinates is decided by the first point ([`crate::local_origin_for`]) and applied when
//! collecting; a consumer of the chunks applies it to every chunk, pose and sensor origin.
//!
//! After an error the stream has delivered exactly the points before it (the offending record
//! is not in any chunk; LAS/LAZ: the points before the 65,536-point batch the `las` crate failed
//! in) and then yields the error — the one the whole-file read reports — and ends.

use std::path::{Path, PathBuf};

use mb_core::PointCloud;

use crate::bytes::{ByteSource, ReadSeek, Tracked, BLOCK_BYTES};
use crate::chunk::{
    empty_cloud, stem, OneScan, OpenedScan, PointChunk, Progress, ScanInfo, ScanOpener, ScanSource,
    StreamItem,
};
use crate::detect::detect_format;
use crate::dtk::scans::DtkScans;
use crate::error::IoError;
use crate::options::{InputFormat, ReadOptions};
use crate::{dtk, las, pcd, ply, raw, xyz};

/// The scan being read.
struct Current {
    info: ScanInfo,
    source: Box<dyn ScanSource>,
    /// Points delivered so far.
    delivered: usize,
}

/// A point-cloud input read as a sequence of owned chunks (see the module doc). `Send`: open
/// it on one thread, read it on another, and hand the chunks to a third.
pub struct PointStream {
    path: PathBuf,
    format: InputFormat,
    chunk_points: usize,
    progress: Progress,
    scans: Box<dyn ScanOpener>,
    current: Option<Current>,
    scan_count: usize,
    /// The error to yield after the chunk of the points before it.
    error: Option<IoError>,
    finished: bool,
    /// A chunk's cloud handed back ([`PointStream::recycle`]), refilled by the next chunk.
    spare: Option<PointCloud>,
}

impl PointStream {
    /// Open a file or 3DTK folder for streaming in chunks of at most `chunk_points` points
    /// ([`DEFAULT_CHUNK_POINTS`](crate::DEFAULT_CHUNK_POINTS) is a good size). Detects the
    /// format unless [`ReadOptions::format`] forces one; reads and checks the header of a
    /// single-file input (a claimed size the file cannot hold is refused here, before anything
    /// is allocated), lists the scans of a folder.
    pub fn open(
        path: &Path,
        options: &ReadOptions,
        chunk_points: usize,
    ) -> Result<PointStream, IoError> {
        Self::open_with_block(path, options, chunk_points, BLOCK_BYTES)
    }

    /// [`PointStream::open`] reading the file in blocks of `block` bytes (tests use tiny
    /// blocks to cut records and lines at every byte).
    pub(crate) fn open_with_block(
        path: &Path,
        options: &ReadOptions,
        chunk_points: usize,
        block: usize,
    ) -> Result<PointStream, IoError> {
        let format = match options.format {
            Some(f) => f,
            None => detect_format(path)?,
        };
        if format == InputFormat::Dtk {
            let scans = DtkScans::open(path, options, block)?;
            let progress = scans.progress();
            return Ok(Self::assemble(
                path,
                format,
                chunk_points,
                progress,
                Box::new(scans),
            ));
        }
        let read_err = |source| IoError::Read {
            path: path.to_path_buf(),
            source,
        };
        let file = std::fs::File::open(path).map_err(read_err)?;
        let len = file.metadata().map_err(read_err)?.len();
        let progress = Progress::new(len);
        let src = Box::new(Tracked::new(file, 0, progress.counter()));
        let scan = open_single(path, format, src, len, options, block)?;
        Ok(Self::assemble(
            path,
            format,
            chunk_points,
            progress,
            Box::new(OneScan(Some(scan))),
        ))
    }

    /// A stream over bytes in memory, as if they were the file `path` (tests and fuzzing; a
    /// 3DTK input is one scan with an identity pose).
    #[cfg(test)]
    pub(crate) fn from_bytes(
        path: &Path,
        format: InputFormat,
        bytes: Vec<u8>,
        options: &ReadOptions,
        chunk_points: usize,
        block: usize,
    ) -> Result<PointStream, IoError> {
        let len = bytes.len() as u64;
        let progress = Progress::new(len);
        let src = Box::new(Tracked::new(
            std::io::Cursor::new(bytes),
            0,
            progress.counter(),
        ));
        let scan = open_single(path, format, src, len, options, block)?;
        Ok(Self::assemble(
            path,
            format,
            chunk_points,
            progress,
            Box::new(OneScan(Some(scan))),
        ))
    }

    fn assemble(
        path: &Path,
        format: InputFormat,
        chunk_points: usize,
        progress: Progress,
        scans: Box<dyn ScanOpener>,
    ) -> PointStream {
        PointStream {
            path: path.to_path_buf(),
            format,
            chunk_points: chunk_points.max(1),
            progress,
            scans,
            current: None,
            scan_count: 0,
            error: None,
            finished: false,
            spare: None,
        }
    }

    /// The input (file or folder).
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The input's format (detected or forced).
    pub fn format(&self) -> InputFormat {
        self.format
    }

    /// Points per chunk.
    pub fn chunk_points(&self) -> usize {
        self.chunk_points
    }

    /// Deliver the chunks after the current one in chunks of at most `chunk_points` points
    /// (at least 1). The points are the same whatever the chunking.
    pub fn set_chunk_points(&mut self, chunk_points: usize) {
        self.chunk_points = chunk_points.max(1);
    }

    /// Bytes read out of the input's total, shareable with a progress bar on another thread.
    pub fn progress(&self) -> Progress {
        self.progress.clone()
    }

    /// Open the next scan; `None` after the last.
    pub(crate) fn start_scan(&mut self) -> Result<Option<ScanInfo>, IoError> {
        let Some((mut info, source)) = self.scans.next_scan()? else {
            self.progress.reach(self.progress.bytes_total());
            return Ok(None);
        };
        info.index = self.scan_count;
        self.scan_count += 1;
        self.current = Some(Current {
            info: info.clone(),
            source,
            delivered: 0,
        });
        Ok(Some(info))
    }

    /// Append up to `max` points of the current scan to `out`; `Ok(true)` when the scan has
    /// ended (the next call opens the next one).
    pub(crate) fn fill_current(
        &mut self,
        out: &mut PointCloud,
        max: usize,
        dropped: &mut usize,
    ) -> Result<bool, IoError> {
        let Some(cur) = self.current.as_mut() else {
            return Ok(true);
        };
        let before = out.len();
        let result = cur.source.fill(out, max, dropped);
        cur.delivered += out.len() - before;
        if !matches!(result, Ok(false)) {
            self.current = None;
        }
        result
    }

    /// Hand a chunk's cloud back to be refilled by the next chunk, so a reader that is done
    /// with each chunk before asking for the next one allocates its buffers once (freshly
    /// allocated chunks cost page faults on every chunk where the allocator returns freed
    /// memory eagerly, as under Dask's `MALLOC_TRIM_THRESHOLD_`).
    pub fn recycle(&mut self, mut cloud: PointCloud) {
        cloud.clear();
        self.spare = Some(cloud);
    }

    /// Points expected from the rest of the current scan (for presizing).
    pub(crate) fn remaining_hint(&self) -> usize {
        self.current
            .as_ref()
            .map_or(0, |c| c.source.remaining_hint())
    }

    fn next_item(&mut self) -> Result<Option<StreamItem>, IoError> {
        loop {
            let Some(cur) = self.current.as_ref() else {
                return Ok(self.start_scan()?.map(StreamItem::Scan));
            };
            // A whole chunk's capacity unless fewer points are known to remain: capacity never
            // written costs no memory, and equal sizes let the allocator reuse freed chunks.
            let hint = cur.source.remaining_hint();
            let capacity = match hint {
                0 => self.chunk_points,
                n => n.min(self.chunk_points),
            };
            let attributes = cur.info.attributes;
            let mut cloud = match self.spare.take() {
                Some(c) if c.attributes() == attributes && c.positions.capacity() >= capacity => c,
                _ => empty_cloud(attributes, capacity),
            };
            let (scan, first_point) = (cur.info.index, cur.delivered);
            let mut dropped = 0;
            let result = self.fill_current(&mut cloud, self.chunk_points, &mut dropped);
            let chunk = PointChunk {
                scan,
                first_point,
                cloud,
                dropped_nonfinite: dropped,
            };
            let empty = chunk.cloud.is_empty() && dropped == 0;
            match result {
                Ok(_) if empty => continue,
                Ok(_) => return Ok(Some(StreamItem::Chunk(chunk))),
                Err(e) if empty => return Err(e),
                Err(e) => {
                    self.error = Some(e);
                    return Ok(Some(StreamItem::Chunk(chunk)));
                }
            }
        }
    }
}

impl Iterator for PointStream {
    type Item = Result<StreamItem, IoError>;

    fn next(&mut self) -> Option<Self::Item> {
        if let Some(e) = self.error.take() {
            self.finished = true;
            return Some(Err(e));
        }
        if self.finished {
            return None;
        }
        match self.next_item() {
            Ok(Some(item)) => Some(Ok(item)),
            Ok(None) => {
                self.finished = true;
                None
            }
            Err(e) => {
                self.finished = true;
                Some(Err(e))
            }
        }
    }
}

/// The header and chunk reader of a single-file input (every format but 3DTK folders),
/// with the user's sensor origin applied.
fn open_single(
    path: &Path,
    format: InputFormat,
    src: Box<dyn ReadSeek>,
    len: u64,
    options: &ReadOptions,
    block: usize,
) -> Result<OpenedScan, IoError> {
    let strict = options.strict_nonfinite;
    let columns = options.columns.as_deref();
    let bytes = |src| ByteSource::new(path, src, len, block);
    let (mut info, source) = match format {
        InputFormat::Ply => ply::cloud::open(bytes(src), strict)?,
        InputFormat::Pcd => pcd::cloud::open(bytes(src), strict)?,
        InputFormat::Xyz => xyz::cloud::open(bytes(src), columns, strict)?,
        InputFormat::Raw => raw::cloud::open(bytes(src), columns, strict)?,
        InputFormat::Las => las::cloud::open(path, src, len, strict)?,
        // One `.3d` scan without its folder (bytes in memory): an identity pose. Folders and
        // files on disk go through `DtkScans`, which reads the poses.
        InputFormat::Dtk => dtk::scans::scan_source(
            bytes(src),
            &stem(path),
            nalgebra::Isometry3::identity(),
            options,
        )?,
    };
    if let Some(origin) = options.sensor_origin {
        info.sensor_origin_in_world = Some(origin);
    }
    Ok((info, source))
}
