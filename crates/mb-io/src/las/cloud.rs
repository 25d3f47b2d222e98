//! LAS / LAZ in chunks. The `las` crate's reader cannot move between threads (it keeps its
//! point reader as a non-`Send` trait object), so it runs on a worker thread of its own that
//! decodes the file batch by batch (LAZ: chunk by chunk) through `Reader::fill_points` and
//! sends each batch over a channel of one slot: at most three batches (one being decoded, one
//! in the channel, one being handed out) are held at a time. Dropping the stream ends the
//! worker at its next send. A batch the crate fails to decode is lost whole: after damage, the
//! stream has delivered the points up to the start of that batch.

use std::path::{Path, PathBuf};
use std::sync::mpsc::{sync_channel, Receiver, SyncSender};

use mb_core::{AttributeSet, PointCloud};
use nalgebra::Point3;

use super::checks::{check_evlrs, color_channel, color_shift, las_err, COLOR_PROBE_POINTS};
use crate::bytes::ReadSeek;
use crate::chunk::{append_range, OpenedScan, ScanInfo, ScanSource};
use crate::error::IoError;

/// Points per batch; the first batch is the colour-depth probe.
const BATCH_POINTS: u64 = COLOR_PROBE_POINTS;

/// What the worker knows after reading the header.
struct LasHeader {
    format: String,
    claimed: u64,
    has_color: bool,
    /// Points the file can hold at its uncompressed record size (bounds presizing).
    capacity: u64,
}

/// The worker's messages, in file order.
enum Message {
    Header(LasHeader),
    Points { cloud: PointCloud, dropped: usize },
    Failed(IoError),
    End,
}

/// Hands out a decoded batch of points in pieces (a batch holds more points than a small chunk
/// takes).
#[derive(Debug, Default)]
struct Batch {
    pub cloud: PointCloud,
    /// Next point to hand out.
    pub next: usize,
}

impl Batch {
    /// Points not handed out yet.
    fn left(&self) -> usize {
        self.cloud.len() - self.next
    }

    /// Move up to `max` points into `out`; returns how many.
    fn take_into(&mut self, out: &mut PointCloud, max: usize) -> usize {
        let k = self.left().min(max);
        append_range(out, &self.cloud, self.next..self.next + k);
        self.next += k;
        k
    }
}

/// The chunk reader of a LAS/LAZ file: hands out the worker's batches.
struct LasSource {
    path: PathBuf,
    rx: Receiver<Message>,
    batch: Batch,
    done: bool,
    /// Points still expected (bounded by the file size).
    expected: u64,
}

/// Start the worker on `src`, wait for the header, and return the scan's header with its
/// chunk reader.
pub(crate) fn open(
    path: &Path,
    src: Box<dyn ReadSeek>,
    len: u64,
    strict_nonfinite: bool,
) -> Result<OpenedScan, IoError> {
    let (tx, rx) = sync_channel(1);
    let worker_path = path.to_path_buf();
    std::thread::Builder::new()
        .name("mb-io-las".into())
        .spawn(move || {
            // A third-party parser on untrusted bytes: a panic becomes an error, never a crash.
            let run = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                decode(&worker_path, src, len, strict_nonfinite, &tx)
            }));
            if run.is_err() {
                let _ = tx.send(Message::Failed(las_err(
                    &worker_path,
                    "the las crate failed on this file (corrupt header or data)",
                )));
            }
        })
        .map_err(|e| las_err(path, format!("cannot start the LAS reader thread: {e}")))?;
    let header = match rx.recv() {
        Ok(Message::Header(h)) => h,
        Ok(Message::Failed(e)) => return Err(e),
        _ => return Err(stopped(path)),
    };
    let attributes = AttributeSet {
        intensity: true,
        color: header.has_color,
        ..AttributeSet::default()
    };
    let mut info = ScanInfo::for_file(path, len, header.format, attributes);
    info.declared_points = Some(header.claimed);
    Ok((
        info,
        Box::new(LasSource {
            path: path.to_path_buf(),
            rx,
            batch: Batch::default(),
            done: false,
            expected: header.claimed.min(header.capacity),
        }),
    ))
}

fn stopped(path: &Path) -> IoError {
    las_err(path, "the LAS reader stopped before the end of the points")
}

/// The worker: check the file, read the header, then decode and send batches until the
/// claimed count, the end of the points, an error or a closed channel.
fn decode(
    path: &Path,
    src: Box<dyn ReadSeek>,
    file_len: u64,
    strict_nonfinite: bool,
    tx: &SyncSender<Message>,
) {
    let fail = |e: IoError| {
        let _ = tx.send(Message::Failed(e));
    };
    let mut source = std::io::BufReader::new(src);
    if let Err(e) = check_evlrs(path, &mut source, file_len) {
        return fail(e);
    }
    let mut reader = match las::Reader::new(source) {
        Ok(r) => r,
        Err(e) => return fail(las_err(path, e)),
    };
    let header = reader.header().clone();
    let fmt = header.point_format();
    let claimed = header.number_of_points();
    let record = u64::from(fmt.len()).max(1);
    if !fmt.is_compressed && u128::from(claimed) * u128::from(record) > u128::from(file_len) {
        return fail(IoError::SizeMismatch {
            path: path.to_path_buf(),
            claimed,
            what: "points".into(),
            item_bytes: record,
            available: file_len,
            offset: 0,
        });
    }
    let has_color = fmt.has_color;
    let head = LasHeader {
        format: format!(
            "{} {}.{} point format {}",
            if fmt.is_compressed { "laz" } else { "las" },
            header.version().major,
            header.version().minor,
            fmt.to_u8().unwrap_or(0)
        ),
        claimed,
        has_color,
        capacity: file_len / record + 1,
    };
    if tx.send(Message::Header(head)).is_err() {
        return;
    }
    let mut pd = las::PointDataBuilder::new().for_header(&header).build();
    let mut index = 0u64;
    let mut shift = None;
    while index < claimed {
        let got = match reader.fill_points(BATCH_POINTS, &mut pd) {
            Ok(0) => break,
            Ok(n) => n,
            Err(e) => return fail(las_err(path, format!("point {index}: {e}"))),
        };
        let rgb: Vec<(u16, u16, u16)> = pd.rgb().map(|it| it.collect()).unwrap_or_default();
        let shift = *shift.get_or_insert_with(|| color_shift(&rgb));
        let n = got as usize;
        let mut cloud = PointCloud {
            positions: Vec::with_capacity(n),
            intensity: Some(Vec::with_capacity(n)),
            temperature: None,
            color: has_color.then(|| Vec::with_capacity(n)),
            normals: None,
        };
        let mut dropped = 0;
        let points = pd.x().zip(pd.y()).zip(pd.z()).zip(pd.intensity());
        for (k, (((x, y), z), i)) in points.enumerate() {
            if !(x.is_finite() && y.is_finite() && z.is_finite()) {
                if strict_nonfinite {
                    let _ = tx.send(Message::Points { cloud, dropped });
                    return fail(IoError::NonFinite {
                        path: path.to_path_buf(),
                        location: format!("point {}", index + k as u64),
                    });
                }
                dropped += 1;
                continue;
            }
            cloud.positions.push(Point3::new(x, y, z));
            if let Some(v) = cloud.intensity.as_mut() {
                v.push(f32::from(i));
            }
            if let Some(v) = cloud.color.as_mut() {
                let c = rgb.get(k).copied().unwrap_or((0, 0, 0));
                v.push([
                    color_channel(c.0, shift),
                    color_channel(c.1, shift),
                    color_channel(c.2, shift),
                ]);
            }
        }
        if tx.send(Message::Points { cloud, dropped }).is_err() {
            return;
        }
        index += got;
    }
    let _ = tx.send(Message::End);
}

impl ScanSource for LasSource {
    fn fill(
        &mut self,
        out: &mut PointCloud,
        max: usize,
        dropped: &mut usize,
    ) -> Result<bool, IoError> {
        let mut left = max;
        loop {
            let k = self.batch.take_into(out, left);
            left -= k;
            self.expected = self.expected.saturating_sub(k as u64);
            if left == 0 || self.done {
                return Ok(self.done && self.batch.left() == 0);
            }
            match self.rx.recv() {
                Ok(Message::Points { cloud, dropped: d }) => {
                    *dropped += d;
                    self.batch = Batch { cloud, next: 0 };
                }
                Ok(Message::Failed(e)) => {
                    self.done = true;
                    return Err(e);
                }
                Ok(Message::End) => self.done = true,
                Ok(Message::Header(_)) | Err(_) => {
                    self.done = true;
                    return Err(stopped(&self.path));
                }
            }
        }
    }

    fn remaining_hint(&self) -> usize {
        self.batch.left() + self.expected as usize
    }
}
