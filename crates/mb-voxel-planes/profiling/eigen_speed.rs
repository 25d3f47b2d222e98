//! Micro-benchmark of the eigen-solver and the cut: `cargo run --release -p mb-voxel-planes --example eigen_speed`
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;
use common::cpu_s;
use std::time::Instant;

fn main() {
    let mut rng = mb_core::synth::SplitMix64::new(1);
    let mats: Vec<[f64; 6]> = (0..1_000_000)
        .map(|_| {
            let n = rng.unit_vector();
            let t = rng.range(0.0, 0.001);
            // plane-like covariance
            let a = 1.0 / 12.0;
            [
                a - a * n.x * n.x + t,
                -a * n.x * n.y,
                -a * n.x * n.z,
                a - a * n.y * n.y + t,
                -a * n.y * n.z,
                a - a * n.z * n.z + t,
            ]
        })
        .collect();
    for _ in 0..3 {
        let t0 = Instant::now();
        let c0 = cpu_s();
        let mut acc = 0.0;
        for m in &mats {
            if let Some(e) = mb_voxel_planes::sym3_eigen(m) {
                acc += e.min_vector[0] + e.values[1];
            }
        }
        println!(
            "sym3_eigen: {:.1} ns/call wall, {:.1} cpu ({acc})",
            t0.elapsed().as_secs_f64() * 1e9 / mats.len() as f64,
            (cpu_s() - c0) * 1e9 / mats.len() as f64
        );
        let t0 = Instant::now();
        let c0 = cpu_s();
        let mut acc = 0.0;
        for m in &mats {
            if let Some(e) = mb_voxel_planes::sym3_min_eigen(m) {
                acc += e.min_vector[0] + e.values[1];
            }
        }
        println!(
            "sym3_min_eigen: {:.1} ns/call wall, {:.1} cpu ({acc})",
            t0.elapsed().as_secs_f64() * 1e9 / mats.len() as f64,
            (cpu_s() - c0) * 1e9 / mats.len() as f64
        );
        let t0 = Instant::now();
        let c0 = cpu_s();
        let mut acc = 0.0;
        for m in &mats {
            let e = nalgebra::Matrix3::new(m[0], m[1], m[2], m[1], m[3], m[4], m[2], m[4], m[5])
                .symmetric_eigen();
            acc += e.eigenvalues[0];
        }
        println!(
            "nalgebra symmetric_eigen: {:.1} ns/call wall, {:.1} cpu ({acc})",
            t0.elapsed().as_secs_f64() * 1e9 / mats.len() as f64,
            (cpu_s() - c0) * 1e9 / mats.len() as f64
        );
    }
}
