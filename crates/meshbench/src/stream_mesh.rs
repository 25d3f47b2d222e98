//! `meshbench mesh` for the meshers that take points chunk by chunk ([`StreamingMesher`]):
//! a reader thread decodes the inputs into bounded chunks while the mesher ingests the previous
//! ones, so the whole cloud is never in memory; only the mesher's state (the voxel map) grows,
//! and a guard watches it.
//!
//! The points, poses and sensor origins are those of the whole-file read: the same readers
//! (the whole-file read is the same stream collected), the same frame for several inputs
//! ([`mb_io::LocalFrame`]: re-based onto the first input's georeference, shifted by the origin
//! the first point decides), and the streaming meshers' sums are exact whatever the chunking,
//! so the mesh is byte for byte the one `mesher.mesh(read_inputs(..))` gives (tested on every
//! reader, several georeferenced inputs and the real clouds).

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc::{sync_channel, Receiver};
use std::sync::Arc;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use mb_core::nalgebra::Vector3;
use mb_core::{MeshOutput, PointCloud, StreamingMesher};
use mb_io::{IoError, LocalFrame, PointStream, Progress, ReadOptions, StreamItem};

use crate::guard::{available_bytes, LIMIT_ENV, RESERVE_BYTES};
use crate::interrupt::Stop;

/// Chunks decoded ahead of the ingest (memory: this many chunks of the readers' size).
const CHUNKS_AHEAD: usize = 1;

/// What a streamed mesh run produced.
pub struct Streamed {
    /// The mesher's output.
    pub output: MeshOutput,
    /// The offset to add to the mesh's coordinates (a PLY `georef_offset` comment of the first
    /// input plus the local-origin shift).
    pub georef_offset: Vector3<f64>,
    /// Points ingested.
    pub points: u64,
    /// Scans with points.
    pub scans: usize,
    /// Seconds from opening the inputs to the last chunk ingested.
    pub ingest_seconds: f64,
}

/// One item of the reader thread: an input's item, tagged with the input's index.
type Tagged = (usize, Result<StreamItem, IoError>);

/// Stream `inputs` (files or 3DTK folders, read in this order) into `mesher` on `pool` in
/// chunks of `chunk_points` ([`mb_io::DEFAULT_CHUNK_POINTS`] is a good size) and mesh. Errors name the file and where in it; on an error or an interrupt nothing
/// is written (the caller writes the mesh only from the returned output).
pub fn mesh_streamed(
    inputs: &[PathBuf],
    options: &ReadOptions,
    chunk_points: usize,
    mut mesher: Box<dyn StreamingMesher>,
    voxel_size: f64,
    pool: &rayon::ThreadPool,
    stop: &Stop,
) -> Result<Streamed> {
    let t0 = Instant::now();
    // Open every input first: a bad header or a missing file fails before any work.
    let mut streams = Vec::with_capacity(inputs.len());
    for input in inputs {
        let stream = PointStream::open(input, options, chunk_points)
            .with_context(|| format!("cannot stream {}", input.display()))?;
        streams.push(stream);
    }
    let progress: Vec<Progress> = streams.iter().map(PointStream::progress).collect();
    let total: u64 = progress.iter().map(Progress::bytes_total).sum();
    let bar = progress_bar(total);
    let (send, receive) = sync_channel::<Tagged>(CHUNKS_AHEAD);
    // Ingested chunks go back to the reader to be refilled: a fresh chunk's tens of megabytes
    // cost a page fault every 4 KiB wherever the allocator has handed freed chunks back.
    let (give_back, returned) = sync_channel::<PointCloud>(CHUNKS_AHEAD + 1);
    // The chunk size the mesher asks for (0: the caller's), read before each chunk.
    let preferred = Arc::new(AtomicUsize::new(0));
    let asked = Arc::clone(&preferred);
    let reader = std::thread::Builder::new()
        .name("meshbench-reader".into())
        .spawn(move || {
            for (i, mut stream) in streams.into_iter().enumerate() {
                loop {
                    match asked.load(Ordering::Relaxed) {
                        0 => {}
                        n => stream.set_chunk_points(n),
                    }
                    let Some(item) = stream.next() else { break };
                    let failed = item.is_err();
                    // The receiver hangs up on an error or an interrupt: stop reading.
                    if send.send((i, item)).is_err() || failed {
                        return;
                    }
                    if let Ok(cloud) = returned.try_recv() {
                        stream.recycle(cloud);
                    }
                }
            }
        })
        .context("cannot start the reader thread")?;
    let mut ingest = Ingest {
        inputs,
        frame: LocalFrame::new(),
        pending: None,
        points: 0,
        scans: 0,
        dropped: vec![0; inputs.len()],
        guard: MapGuard::new(voxel_size, mesher.as_ref()),
    };
    let consumed = |p: &[Progress]| p.iter().map(Progress::bytes_consumed).sum::<u64>();
    let result = receive_all(&receive, |tagged| {
        stop.check()?;
        if let Some(cloud) = ingest.take(tagged, mesher.as_mut(), pool)? {
            // A full return channel (the reader is ahead) just frees the chunk.
            let _ = give_back.try_send(cloud);
        }
        if let Some(n) = mesher.preferred_chunk_points() {
            preferred.store(n, Ordering::Relaxed);
        }
        let read = consumed(&progress);
        bar.set_position(read);
        ingest
            .guard
            .check(mesher.as_ref(), read as f64 / total.max(1) as f64)
    });
    // Hang up first, so a reader blocked on a full channel ends, then wait for it.
    drop(receive);
    let _ = reader.join();
    bar.finish_and_clear();
    result?;
    ingest.report_dropped();
    if ingest.points == 0 {
        return Err(IoError::EmptyCloud {
            path: inputs.first().cloned().unwrap_or_default(),
            detail: String::new(),
        }
        .into());
    }
    let ingest_seconds = t0.elapsed().as_secs_f64();
    stop.check()?;
    // The chunks are freed; the mesh's large arrays come next.
    crate::alloc::return_freed_memory();
    let output = pool.install(|| mesher.finish())?;
    Ok(Streamed {
        output,
        georef_offset: ingest.frame.georef_offset(),
        points: ingest.points,
        scans: ingest.scans,
        ingest_seconds,
    })
}

/// Hand every item to `each` until the channel closes or `each` fails.
fn receive_all(
    receive: &Receiver<Tagged>,
    mut each: impl FnMut(Tagged) -> Result<()>,
) -> Result<()> {
    while let Ok(tagged) = receive.recv() {
        each(tagged)?;
    }
    Ok(())
}

/// A byte progress bar on stderr (hidden when stderr is not a terminal).
fn progress_bar(total: u64) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(total);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{msg:8} [{bar:40}] {binary_bytes}/{binary_total_bytes} {binary_bytes_per_sec} eta {eta}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    bar.set_message("reading");
    bar
}

/// The consumer's state between chunks.
struct Ingest<'a> {
    inputs: &'a [PathBuf],
    /// The inputs' shared frame (re-basing and local-origin shift), as the whole-file read
    /// of several inputs places them ([`mb_io::read_inputs`]).
    frame: LocalFrame,
    /// The scan announced and not begun yet (it begins with its first chunk, after the shift
    /// is known).
    pending: Option<mb_io::ScanInfo>,
    points: u64,
    scans: usize,
    /// Non-finite points dropped, per input.
    dropped: Vec<usize>,
    guard: MapGuard,
}

impl Ingest<'_> {
    /// Ingest one item; gives back the chunk's cloud once its points are in the mesher.
    fn take(
        &mut self,
        (input, item): Tagged,
        mesher: &mut dyn StreamingMesher,
        pool: &rayon::ThreadPool,
    ) -> Result<Option<PointCloud>> {
        match item? {
            StreamItem::Scan(info) => {
                if info.index == 0 {
                    self.frame.begin_input(info.georef_offset);
                }
                self.pending = Some(info);
            }
            StreamItem::Chunk(mut chunk) => {
                if let Some(d) = self.dropped.get_mut(input) {
                    *d += chunk.dropped_nonfinite;
                }
                if chunk.cloud.is_empty() {
                    return Ok(Some(chunk.cloud));
                }
                let frame = &mut self.frame;
                if let Some(off) = pool.install(|| frame.place(&mut chunk.cloud.positions)) {
                    let path = self.inputs.get(input).map_or(Path::new(""), |p| p);
                    eprintln!("warning: {}", mb_io::shift_warning(path, &off));
                }
                if let Some(info) = self.pending.take() {
                    let origin = info
                        .sensor_origin_in_world
                        .map(|o| self.frame.place_point(o));
                    mesher.begin_scan(&info.name, origin);
                    self.scans += 1;
                }
                self.points += chunk.cloud.len() as u64;
                pool.install(|| mesher.push(&chunk.cloud))
                    .with_context(|| match self.inputs.get(input) {
                        Some(p) => format!("{} (scan {})", p.display(), chunk.scan),
                        None => String::new(),
                    })?;
                return Ok(Some(chunk.cloud));
            }
        }
        Ok(None)
    }

    /// The readers' warning for dropped non-finite points, once per input.
    fn report_dropped(&self) {
        for (path, &n) in self.inputs.iter().zip(&self.dropped) {
            if n > 0 {
                eprintln!(
                    "warning: {}: dropped {n} points with non-finite (NaN/Inf) coordinates",
                    path.display()
                );
            }
        }
    }
}

/// Refuses a run whose map will not fit in memory, early: after every chunk the map's size is
/// projected to the end of the input from its growth over the last stretch (a map grows
/// sub-linearly: later points mostly fall in voxels already occupied), and the run stops with
/// the voxel size that would fit when the projection, with the mesh it will produce, exceeds
/// the memory available.
struct MapGuard {
    voxel_size: f64,
    available: Option<(u64, String)>,
    /// (fraction of the input read, map bytes) at the last check.
    last: (f64, f64),
    /// The mesh's bytes per byte of map (output vertices and triangles, with the meshing
    /// working set), from the mesher's bytes per voxel.
    mesh_per_map_byte: f64,
}

impl MapGuard {
    fn new(voxel_size: f64, mesher: &dyn StreamingMesher) -> Self {
        // A voxel's polygon: about 5 vertices (24 B) and 3 triangles (12 B), its normal and
        // scalars (≈ 40 B), and the meshing working set of the same order: ≈ 400 B.
        let mesh_per_voxel = 400.0;
        MapGuard {
            voxel_size,
            available: available_bytes(),
            last: (0.0, 0.0),
            mesh_per_map_byte: mesh_per_voxel / mesher.bytes_per_voxel().max(1.0),
        }
    }

    fn check(&mut self, mesher: &dyn StreamingMesher, read_fraction: f64) -> Result<()> {
        let Some((avail, source)) = &self.available else {
            return Ok(());
        };
        let now = mesher.state_bytes() as f64;
        let (f0, b0) = self.last;
        let stretch = read_fraction - f0;
        // Wait for a stretch of at least 2 % of the input (or the end) before projecting.
        if stretch < 0.02 && read_fraction < 1.0 {
            return Ok(());
        }
        self.last = (read_fraction, now);
        let growth = if f0 > 0.0 && stretch > 0.0 {
            (now - b0).max(0.0) / stretch
        } else {
            // The first stretch: linear from zero, an over-estimate only used once it exceeds
            // memory by itself at the end.
            now / read_fraction.max(1e-9)
        };
        let projected = now + growth * (1.0 - read_fraction).max(0.0);
        let need = projected * (1.0 + self.mesh_per_map_byte) + RESERVE_BYTES as f64;
        // The first stretch's linear projection over-estimates (ordered scans revisit
        // voxels): refuse on it only when even the map read so far, with its mesh, cannot fit.
        let refuse = if f0 > 0.0 {
            need > *avail as f64
        } else {
            now * (1.0 + self.mesh_per_map_byte) + RESERVE_BYTES as f64 > *avail as f64
        };
        if refuse {
            // A surface map grows as 1/s²: the voxel size at which the projection fits.
            let room = (*avail as f64 - RESERVE_BYTES as f64).max(1.0);
            let fits = self.voxel_size * (need / room).sqrt();
            bail!(
                "refusing to go on: the map would grow to about {} MiB and its mesh to about {} \
                 MiB at voxel size {} m ({} MiB of map after {:.0} % of the input), but only {} \
                 MiB are available ({source}). A voxel size of about {:.3} m would fit (the map \
                 follows the surface area, 1/s²); or free memory, or set {LIMIT_ENV}=<MiB> if \
                 the estimate is wrong. Nothing was written",
                projected as u64 >> 20,
                (projected * self.mesh_per_map_byte) as u64 >> 20,
                self.voxel_size,
                now as u64 >> 20,
                100.0 * read_fraction,
                avail >> 20,
                fits
            );
        }
        Ok(())
    }
}
