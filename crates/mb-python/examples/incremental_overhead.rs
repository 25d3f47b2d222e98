//! The Rust side of the binding's incremental benchmark: the steps of mb-voxel-planes'
//! `incremental` example (three 1 M-point sweeps of the simulated building, then a 100k-point
//! sector of a 4 M-point sweep from (5, -6, 1.4) inserted `reps` times, each followed by
//! `update`), built as part of this crate so it shares the Python module's build.
//!
//! `cargo run --release -p mb-python --example incremental_overhead -- [reps] [threads]`;
//! prints `insert+update ms, changed, deleted` per rep. `benches/bench_incremental.py` runs it
//! interleaved with the same steps from Python.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::time::Instant;

use mb_voxel_planes::scene::{building_scene, SweepScanner};
use mb_voxel_planes::{IncrementalMap, MeshParams};
use nalgebra::Point3;

fn main() {
    let arg = |i: usize, default: usize| {
        std::env::args()
            .nth(i)
            .and_then(|v| v.parse().ok())
            .unwrap_or(default)
    };
    let (reps, threads) = (arg(1, 5), arg(2, 1));
    let scene = building_scene();
    let mut map = IncrementalMap::with_voxel_size(0.1).unwrap();
    for (i, (x, y)) in [(-12.0, -5.0), (0.0, 4.0), (12.0, -3.0)]
        .into_iter()
        .enumerate()
    {
        let sweep = SweepScanner::full(Point3::new(x, y, 1.6), 1_000_000, i as u64);
        map.insert_scan(&sweep.scan(&scene, "s")).unwrap();
    }
    // The example's `sector_scan`: whole columns of a 4 M-point sweep, from azimuth 1 rad.
    let mut sector = SweepScanner::full(Point3::new(5.0, -6.0, 1.4), 4_000_000, 9);
    let full = sector.columns;
    sector.columns = 100_000usize.div_ceil(sector.rows);
    sector.azimuth = (
        1.0,
        1.0 + std::f64::consts::TAU * sector.columns as f64 / full as f64,
    );
    let sector = sector.scan(&scene, "sector");
    let params = MeshParams::default();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    eprintln!(
        "map {} points, sector {} points, {threads} thread(s)",
        map.map().point_count(),
        sector.cloud.len()
    );
    pool.install(|| {
        map.update(&params);
        for _ in 0..reps {
            let t0 = Instant::now();
            map.insert_scan(&sector).unwrap();
            let d = map.update(&params);
            let ms = t0.elapsed().as_secs_f64() * 1e3;
            println!("{ms:.3} {} {}", d.changed.len(), d.deleted.len());
        }
    });
}
