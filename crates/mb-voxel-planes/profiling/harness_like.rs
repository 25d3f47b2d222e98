//! The harness's batch path (`Mesher::mesh`) on three 1.2M-point sweeps of the simulated hall,
//! phase by phase: `cargo run --release -p mb-voxel-planes --example harness_like -- [threads]`
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;
use common::cpu_s;
use std::time::Instant;

use mb_core::{Ensemble, MesherFactory, MesherSettings};
use mb_voxel_planes::scene::{building_scene, SweepScanner};
use mb_voxel_planes::VoxelPlanesFactory;
use nalgebra::Point3;

fn main() {
    let threads: usize = std::env::args()
        .nth(1)
        .and_then(|v| v.parse().ok())
        .unwrap_or(2);
    let scene = building_scene();
    let scans = [(-12.0, -5.0), (0.0, 4.0), (12.0, -3.0)]
        .into_iter()
        .enumerate()
        .map(|(i, o)| {
            SweepScanner::full(Point3::new(o.0, o.1, 1.6), 1_200_000, i as u64).scan(&scene, "s")
        })
        .collect();
    let ens = Ensemble {
        scans,
        ..Ensemble::default()
    };
    let mesher = VoxelPlanesFactory
        .create(&MesherSettings::new(0.1))
        .expect("mesher");
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        for _ in 0..3 {
            let (c0, t0) = (cpu_s(), Instant::now());
            let out = mesher.mesh(&ens).unwrap();
            println!(
                "{} points, {} voxels: {:.0} ms wall, {:.0} ms cpu; {:?}",
                ens.point_count(),
                out.counters["occupied_voxels"],
                t0.elapsed().as_secs_f64() * 1e3,
                (cpu_s() - c0) * 1e3,
                out.timings
                    .phases
                    .iter()
                    .map(|(n, d)| format!("{n} {:.0}", d.as_secs_f64() * 1e3))
                    .collect::<Vec<_>>()
            );
        }
    });
}
