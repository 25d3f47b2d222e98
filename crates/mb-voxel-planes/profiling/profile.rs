//! Time the phases on the synthetic hall: `cargo run --release -p mb-voxel-planes --example profile -- 2000000`
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;
use common::cpu_s;

use std::time::Instant;

use mb_voxel_planes::scene::{building_scene, SweepScanner};
use mb_voxel_planes::{MeshParams, VoxelMap};
use nalgebra::Point3;

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|v| v.parse().ok())
        .unwrap_or(2_000_000);
    let reps: usize = std::env::args()
        .nth(2)
        .and_then(|v| v.parse().ok())
        .unwrap_or(3);
    let scan = SweepScanner::full(Point3::new(1.0, 0.5, 1.5), n, 1).scan(&building_scene(), "hall");
    {
        let mut runs = 0usize;
        let mut chunk_voxels = 0usize;
        let mut last = None;
        for c in scan.cloud.positions.chunks(1 << 15) {
            let mut set = std::collections::HashSet::new();
            for p in c {
                let k = (
                    (p.x / 0.1).floor() as i64,
                    (p.y / 0.1).floor() as i64,
                    (p.z / 0.1).floor() as i64,
                );
                if Some(k) != last {
                    runs += 1;
                    last = Some(k);
                }
                set.insert(k);
            }
            chunk_voxels += set.len();
        }
        println!(
            "points per run {:.2}, points per chunk-voxel {:.2}",
            scan.cloud.len() as f64 / runs as f64,
            scan.cloud.len() as f64 / chunk_voxels as f64
        );
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap_or_else(|e| panic!("{e}"));
    pool.install(|| {
        for _ in 0..reps {
            let t0 = Instant::now();
            let c0 = cpu_s();
            let mut map = VoxelMap::new(0.1).unwrap_or_else(|e| panic!("{e}")).without_change_tracking();
            map.insert_scan(&scan).unwrap_or_else(|e| panic!("{e}"));
            let ti = t0.elapsed();
            let ci = cpu_s() - c0;
            let ts = Instant::now();
            let cs = cpu_s();
            let v = map.voxels();
            println!("sorted gather of {} voxels: {:.1} ms wall, {:.1} ms cpu", v.len(), ts.elapsed().as_secs_f64() * 1e3, (cpu_s() - cs) * 1e3);
            drop(v);
            let c0 = cpu_s() - ci;
            let t1 = Instant::now();
            let mut tm_ = mb_core::PhaseTimings::default();
            let polys = map.mesh_timed(&MeshParams::default(), &mut tm_);
            println!("{:?}", tm_.phases);
            let tm = t1.elapsed();
            let cm = cpu_s() - c0 - ci;
            println!("cpu: ingest {:.1} ms = {:.1} M pts/s, mesh {:.1} ms = {:.2} M voxels/s", ci * 1e3, scan.cloud.len() as f64 / ci / 1e6, cm * 1e3, map.len() as f64 / cm / 1e6);
            println!(
                "{} points: ingest {:.1} ms ({:.1} M pts/s); {} voxels: mesh {:.1} ms ({:.2} M voxels/s); {} polygons; {:.0} map bytes/voxel",
                scan.cloud.len(),
                ti.as_secs_f64() * 1e3,
                scan.cloud.len() as f64 / ti.as_secs_f64() / 1e6,
                map.len(),
                tm.as_secs_f64() * 1e3,
                map.len() as f64 / tm.as_secs_f64() / 1e6,
                polys.polygons.len(),
                map.map_bytes() as f64 / map.len() as f64
            );
        }
    });
}
