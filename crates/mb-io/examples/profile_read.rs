//! Time a read of a file or folder, whole (`read_input`) or streamed (`PointStream`, chunks
//! dropped after a pass over their points, as an ingest would):
//! `cargo run --release -p mb-io --example profile_read -- PATH [THREADS] [RUNS] [whole|stream] [CHUNK]`.
//! Prints wall time per run; run it under `/usr/bin/time -v` for CPU time and peak RSS.
#![allow(clippy::unwrap_used, clippy::expect_used)]
use std::time::Instant;

use mb_io::{PointStream, ReadOptions, StreamItem, DEFAULT_CHUNK_POINTS};

fn main() {
    let mut args = std::env::args().skip(1);
    let path = std::path::PathBuf::from(args.next().expect("path"));
    let threads: usize = args.next().map_or(2, |s| s.parse().unwrap());
    let runs: usize = args.next().map_or(3, |s| s.parse().unwrap());
    let stream = args.next().is_some_and(|m| m == "stream");
    let chunk: usize = args
        .next()
        .map_or(DEFAULT_CHUNK_POINTS, |s| s.parse().unwrap());
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    let options = ReadOptions::default();
    for _ in 0..runs {
        let t = Instant::now();
        let (points, what) = pool.install(|| {
            if stream {
                let mut points = 0usize;
                let mut sum = 0.0f64;
                for item in PointStream::open(&path, &options, chunk).unwrap() {
                    if let StreamItem::Chunk(c) = item.unwrap() {
                        points += c.cloud.len();
                        sum += c.cloud.positions.iter().map(|p| p.x).sum::<f64>();
                    }
                }
                (
                    points,
                    format!("stream, chunks of {chunk}, sum x {sum:.3e}"),
                )
            } else {
                let l = mb_io::read_input(&path, &options).unwrap();
                (l.ensemble.point_count(), format!("whole, {}", l.format))
            }
        });
        let dt = t.elapsed().as_secs_f64();
        println!(
            "threads {threads}: {points} points in {:.1} ms = {:.1} M points/s ({what})",
            dt * 1e3,
            points as f64 / dt / 1e6,
        );
    }
}
