//! Micro-benchmark of the neighbour queries (diagnostics): sequential hinted queries over a
//! 10^5-point jittered plane, or over the points of a PLY file given as the first argument,
//! and the parallel [`NeighborTable`] fill.
//!
//! `cargo run --release -p mb-greedy-projection --example knn_speed [-- CLOUD.ply]`
#![allow(clippy::expect_used)]

#[path = "common/ply.rs"]
mod ply;

use mb_core::synth;
use mb_greedy_projection::knn::NeighborIndex;
use mb_greedy_projection::knn::NeighborTable;
use nalgebra::{Point3, Vector3};

fn main() {
    let mut rng = synth::SplitMix64::new(1);
    let pts = if let Some(path) = std::env::args().nth(1) {
        ply::read_points(path.as_ref()).expect("readable PLY point cloud")
    } else {
        synth::PlanePatch {
            center: Point3::origin(),
            normal: Vector3::z_axis(),
            size: 3.16,
            spacing: 0.01,
            jitter: 0.5,
            noise: 0.001,
        }
        .sample(&mut rng)
    };
    let t = std::time::Instant::now();
    let idx = NeighborIndex::new(&pts);
    println!("build {:?}", t.elapsed());
    let mut out = Vec::new();
    for k in [20, 100] {
        let t = std::time::Instant::now();
        let mut s = 0usize;
        let mut hint = f64::INFINITY;
        for q in 0..pts.len() as u32 {
            if std::env::var_os("HINT").is_some() {
                idx.knn_of_point_hinted(q, k, &mut out, &mut hint);
            } else {
                idx.knn_of_point(q, k, &mut out);
            }
            s += out.len();
        }
        println!(
            "k={k}: {:?} total, {:.2} us/query ({s})",
            t.elapsed(),
            t.elapsed().as_secs_f64() * 1e6 / pts.len() as f64
        );
    }
    let t = std::time::Instant::now();
    let table = NeighborTable::build(&idx, 100, usize::MAX).expect("table");
    println!(
        "table k={}: {:?} ({:.2} us/point)",
        table.k(),
        t.elapsed(),
        t.elapsed().as_secs_f64() * 1e6 / pts.len() as f64
    );
}
