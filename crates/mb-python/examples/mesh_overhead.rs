//! The Rust side of the binding's overhead benchmark: `VoxelPlanesMesher::mesh` on the 1 M-point
//! simulated sweep that `meshbench._native._scene_sweep((0, 0, 1.5), 1_000_000, seed=3)` gives
//! Python, timed `reps` times on a pool of `threads`.
//!
//! `cargo run --release -p mb-python --example mesh_overhead -- [reps] [threads]`; prints one
//! wall time in ms per line. `benches/bench_overhead.py` runs it interleaved with the Python
//! call and reports the ratio of the medians.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::time::Instant;

use mb_core::{Ensemble, Mesher};
use mb_voxel_planes::scene::{building_scene, SweepScanner};
use mb_voxel_planes::{MeshParams, VoxelPlanesMesher};
use nalgebra::Point3;

fn main() {
    let arg = |i: usize, default: usize| {
        std::env::args()
            .nth(i)
            .and_then(|v| v.parse().ok())
            .unwrap_or(default)
    };
    let (reps, threads) = (arg(1, 5), arg(2, 1));
    let scan = SweepScanner::full(Point3::new(0.0, 0.0, 1.5), 1_000_000, 3)
        .scan(&building_scene(), "sweep");
    let points = scan.cloud.len();
    let input = Ensemble::single(scan);
    let mesher = VoxelPlanesMesher {
        voxel_size: 0.1,
        params: MeshParams::default(),
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    eprintln!("{points} points, {threads} thread(s)");
    pool.install(|| {
        for _ in 0..reps {
            let t0 = Instant::now();
            let out = mesher.mesh(&input).unwrap();
            let ms = t0.elapsed().as_secs_f64() * 1e3;
            println!("{ms:.3} {}", out.mesh.triangle_count());
        }
    });
}
