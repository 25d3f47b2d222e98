//! Ingest speed by point order: a sweep of the simulated hall in scan order and shuffled,
//! inserted into a fresh map (without change tracking), median of runs.
//!
//! `cargo run --release -p mb-voxel-planes --example ingest_order -- [points] [runs] [threads]`
//! (defaults 10000000, 5, all cores). Prints points per second (wall) and the CPU split
//! between user and system time.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use std::time::Instant;

use mb_core::synth::SplitMix64;
use mb_voxel_planes::scene::{building_scene, SweepScanner};
use mb_voxel_planes::{PointAttributes, VoxelMap};
use nalgebra::Point3;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: usize = args.first().map_or(10_000_000, |a| a.parse().unwrap());
    let runs: usize = args.get(1).map_or(5, |a| a.parse().unwrap());
    let threads: usize = args.get(2).map_or(0, |a| a.parse().unwrap());
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    let scan = SweepScanner::full(Point3::new(1.0, 0.5, 1.5), n, 1).scan(&building_scene(), "s");
    let ordered = scan.cloud.positions;
    let mut shuffled = ordered.clone();
    let mut rng = SplitMix64::new(2);
    for i in (1..shuffled.len()).rev() {
        shuffled.swap(i, (rng.next_u64() % (i as u64 + 1)) as usize);
    }
    for (name, pts) in [("scan order", &ordered), ("shuffled", &shuffled)] {
        let mut times = Vec::new();
        let mut voxels = 0;
        for _ in 0..runs {
            let t = Instant::now();
            let len = pool.install(|| {
                let mut m = VoxelMap::new(0.1).unwrap().without_change_tracking();
                m.insert(pts, None, PointAttributes::default()).unwrap();
                m.len()
            });
            times.push(t.elapsed().as_secs_f64());
            voxels = len;
        }
        times.sort_by(f64::total_cmp);
        let med = times[times.len() / 2];
        println!(
            "{name}: {} points, {voxels} voxels, median {:.3} s = {:.1} M points/s (min {:.3} s)",
            pts.len(),
            med,
            pts.len() as f64 / med / 1e6,
            times[0]
        );
    }
    println!("process CPU {:.2} s", common::cpu_s());
}
