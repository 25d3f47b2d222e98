//! Time `read_input` on a file or folder:
//! `cargo run --release -p mb-io --example profile_read -- PATH [THREADS] [RUNS]`.
//! Prints wall time per run; run it under `time` to see CPU time (robust on a shared machine).
#![allow(clippy::unwrap_used, clippy::expect_used)]
use std::time::Instant;

fn main() {
    let mut args = std::env::args().skip(1);
    let path = std::path::PathBuf::from(args.next().expect("path"));
    let threads: usize = args.next().map_or(2, |s| s.parse().unwrap());
    let runs: usize = args.next().map_or(3, |s| s.parse().unwrap());
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    for _ in 0..runs {
        let t = Instant::now();
        let l = pool.install(|| mb_io::read_input(&path, &mb_io::ReadOptions::default()).unwrap());
        let dt = t.elapsed().as_secs_f64();
        println!(
            "threads {threads}: {} points in {:.1} ms = {:.1} M points/s ({})",
            l.ensemble.point_count(),
            dt * 1e3,
            l.ensemble.point_count() as f64 / dt / 1e6,
            l.format
        );
    }
}
