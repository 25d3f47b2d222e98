//! `meshbench map build`: stream inputs into a map file.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result};
use mb_core::nalgebra::Vector3;
use mb_io::{PointStream, StreamItem};
use mb_voxel_planes::{PointAttributes, VoxelMap};

use meshbench::interrupt::Stop;
use meshbench::pools::pool;
use meshbench::ReadArgs;

/// Stream `inputs` in order into a map of voxel size `s` and save it to `output`. The points
/// are those `meshbench mesh` ingests (same readers, same local-origin shift unless
/// `local_origin` is given), so merging the maps of any split of the inputs and meshing gives
/// `meshbench mesh`'s bytes.
pub fn run(
    inputs: &[PathBuf],
    output: &Path,
    s: f64,
    local_origin: Option<[f64; 3]>,
    threads: Option<usize>,
    read: &ReadArgs,
) -> Result<()> {
    let t0 = Instant::now();
    let stop = Stop::install()?;
    let pool = pool(threads)?;
    let mut map = VoxelMap::new(s)?.without_change_tracking();
    let options = read.options();
    // Open every input first: a bad header or a missing file fails before any work.
    let mut streams = Vec::with_capacity(inputs.len());
    for input in inputs {
        let stream = PointStream::open(input, &options, mb_io::DEFAULT_CHUNK_POINTS)
            .with_context(|| format!("cannot stream {}", input.display()))?;
        streams.push(stream);
    }
    let mut shift: Option<Option<Vector3<f64>>> =
        local_origin.map(|o| Some(Vector3::from(o)).filter(|v| *v != Vector3::zeros()));
    let mut points = 0u64;
    for (input, stream) in inputs.iter().zip(streams) {
        let mut origin = None;
        let mut scan = String::new();
        let mut dropped = 0usize;
        for item in stream {
            stop.check()?;
            match item? {
                StreamItem::Scan(info) => {
                    origin = info.sensor_origin_in_world;
                    scan = info.name;
                }
                StreamItem::Chunk(mut chunk) => {
                    dropped += chunk.dropped_nonfinite;
                    if chunk.cloud.is_empty() {
                        continue;
                    }
                    let off = *shift.get_or_insert_with(|| {
                        let s = chunk
                            .cloud
                            .positions
                            .first()
                            .and_then(mb_io::local_origin_for);
                        if let Some(off) = &s {
                            eprintln!("warning: {}", mb_io::shift_warning(input, off));
                        }
                        s
                    });
                    let o = match off {
                        Some(off) => {
                            chunk.cloud.positions.iter_mut().for_each(|p| *p -= off);
                            origin.map(|o| o - off)
                        }
                        None => origin,
                    };
                    points += chunk.cloud.len() as u64;
                    pool.install(|| {
                        map.insert(
                            &chunk.cloud.positions,
                            o,
                            PointAttributes::of_cloud(&chunk.cloud),
                        )
                    })
                    .with_context(|| format!("{} (scan {scan})", input.display()))?;
                }
            }
        }
        if dropped > 0 {
            eprintln!(
                "warning: {}: dropped {dropped} points with non-finite (NaN/Inf) coordinates",
                input.display()
            );
        }
    }
    stop.check()?;
    map.save(output)?;
    let origin = shift.flatten().unwrap_or_else(Vector3::zeros);
    eprintln!(
        "map of {} points, {} voxels ({:.1} MiB) from {} input(s) in {:.2} s; wrote {}; local \
         origin {},{},{} (give it to the other parts as --local-origin, to `map mesh` as \
         --georef-offset)",
        points,
        map.len(),
        map.map_bytes() as f64 / 1048576.0,
        inputs.len(),
        t0.elapsed().as_secs_f64(),
        output.display(),
        origin.x,
        origin.y,
        origin.z
    );
    Ok(())
}
