//! Incremental update timing: `cargo run --release -p mb-voxel-planes --example incremental -- [reps] [sweep points] [threads]`
//! (a 100k-point sector cut from a sweep of `sweep points`, default 4M: dense, ~15k voxels touched).
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;
use common::cpu_s;
use std::time::Instant;

use mb_voxel_planes::scene::{building_scene, SweepScanner};
use mb_voxel_planes::{IncrementalMap, MeshParams};
use nalgebra::Point3;

/// 100k points of a sweep of `density` points: full columns over the matching azimuth span.
fn sector_scan(scene: &[mb_voxel_planes::scene::SceneBox], density: usize) -> mb_core::Scan {
    let mut sc = SweepScanner::full(Point3::new(5.0, -6.0, 1.4), density, 9);
    let full = sc.columns;
    sc.columns = 100_000usize.div_ceil(sc.rows);
    sc.azimuth = (
        1.0,
        1.0 + std::f64::consts::TAU * sc.columns as f64 / full as f64,
    );
    sc.scan(scene, "sector")
}

fn main() {
    let scene = building_scene();
    let mut map = IncrementalMap::with_voxel_size(0.1).unwrap();
    for (i, o) in [(-12.0, -5.0), (0.0, 4.0), (12.0, -3.0)]
        .into_iter()
        .enumerate()
    {
        map.insert_scan(
            &SweepScanner::full(Point3::new(o.0, o.1, 1.6), 1_000_000, i as u64).scan(&scene, "s"),
        )
        .unwrap();
    }
    let params = MeshParams::default();
    // A 100k-point sector cut from a full sweep of `density` points (1M: the sparse 36° sector
    // of the old bench; 4M: a denser 9° sector, like a real terrestrial scan).
    let density: usize = std::env::args()
        .nth(2)
        .and_then(|v| v.parse().ok())
        .unwrap_or(4_000_000);
    let sector = sector_scan(&scene, density);
    println!(
        "map: {} points, {} voxels; sector: {} points from a {density}-point sweep",
        map.map().point_count(),
        map.map().len(),
        sector.cloud.len()
    );
    let threads: usize = std::env::args()
        .nth(3)
        .and_then(|v| v.parse().ok())
        .unwrap_or(1);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    let reps: usize = std::env::args()
        .nth(1)
        .and_then(|v| v.parse().ok())
        .unwrap_or(5);
    pool.install(|| {
        map.update(&params);
        for _ in 0..reps {
            let (c0, t0) = (cpu_s(), Instant::now());
            map.insert_scan(&sector).unwrap();
            let (c1, t1) = (cpu_s(), Instant::now());
            let d = map.update(&params);
            let (c2, t2) = (cpu_s(), Instant::now());
            println!(
                "insert {:.2} ms ({:.2} cpu), update {:.2} ms ({:.2} cpu): recomputed {}, changed {}, deleted {}, full {}",
                (t1 - t0).as_secs_f64() * 1e3,
                (c1 - c0) * 1e3,
                (t2 - t1).as_secs_f64() * 1e3,
                (c2 - c1) * 1e3,
                d.recomputed,
                d.changed.len(),
                d.deleted.len(),
                d.full
            );
            map.remove_scan(&sector).unwrap();
            let d = map.update(&params);
            println!(
                "  (remove + update: recomputed {}, changed {}, deleted {}, full {})",
                d.recomputed,
                d.changed.len(),
                d.deleted.len(),
                d.full
            );
        }
    });
}
