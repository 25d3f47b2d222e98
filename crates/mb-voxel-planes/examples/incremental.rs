//! Incremental update timing: `cargo run --release -p mb-voxel-planes --example incremental`
#![allow(clippy::unwrap_used, clippy::expect_used)]
use std::time::Instant;

use mb_voxel_planes::scene::{building_scene, SweepScanner};
use mb_voxel_planes::{MeshParams, VoxelMap};
use nalgebra::Point3;

fn main() {
    let scene = building_scene();
    let mut map = VoxelMap::new(0.1).unwrap();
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
    map.update(&params);
    let mut sc = SweepScanner::full(Point3::new(5.0, -6.0, 1.4), 1_000_000, 9);
    sc.columns /= 10;
    sc.azimuth = (1.0, 1.0 + std::f64::consts::TAU / 10.0);
    let sector = sc.scan(&scene, "sector");
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    pool.install(|| {
        for _ in 0..5 {
            let t0 = Instant::now();
            map.insert_scan(&sector).unwrap();
            let t1 = Instant::now();
            let d = map.update(&params);
            let t2 = Instant::now();
            println!(
                "insert {:.2} ms, update {:.2} ms: recomputed {}, changed {}, deleted {}, full {}",
                (t1 - t0).as_secs_f64() * 1e3,
                (t2 - t1).as_secs_f64() * 1e3,
                d.recomputed,
                d.changed.len(),
                d.deleted.len(),
                d.full
            );
            map.remove_scan(&sector).unwrap();
            map.update(&params);
        }
    });
}
