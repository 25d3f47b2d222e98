//! Timing of greedy projection on the speed-test clouds, 1 and 2 threads interleaved, medians
//! of 3 (wall and process CPU time of `mesh`): the 10^6-point case the criterion bench leaves
//! out by default.
//!
//! ```text
//! cargo run --release -p mb-greedy-projection --example gp_speed [-- bigplane|plane100k] [REPS]
//! ```
//! Clouds from the generator of `gp_ply synth bigplane` (1,002,001 points, 10 m square; kept in
//! f64 here, so a few triangles differ from a run on the PLY file) and a 317 × 317 plane
//! (100,489 points), both 1 cm jittered spacing with 1 mm noise, viewpoint at the origin,
//! search radius 3 cm (cell 0.01), PCL defaults otherwise.
#![allow(clippy::expect_used)]

use std::time::Instant;

use mb_core::{synth, MesherFactory, MesherSettings};
use mb_greedy_projection::GreedyProjectionFactory;
use nalgebra::{Point3, Vector3};

/// CPU time (user + system) of this process so far, seconds (Linux `/proc`; NaN elsewhere).
fn cpu_seconds() -> f64 {
    let Ok(stat) = std::fs::read_to_string("/proc/self/stat") else {
        return f64::NAN;
    };
    // Fields after the parenthesised command name: state is field 3, utime 14, stime 15.
    let Some(rest) = stat.rsplit(')').next() else {
        return f64::NAN;
    };
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks = |i: usize| {
        f.get(i)
            .and_then(|x| x.parse::<f64>().ok())
            .unwrap_or(f64::NAN)
    };
    // `rest` starts at field 3, so field j is f[j - 3]; 100 ticks per second on Linux.
    (ticks(11) + ticks(12)) / 100.0
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let which: Vec<&str> = match args.first().map(String::as_str) {
        Some(w) => vec![w],
        None => vec!["plane100k", "bigplane"],
    };
    let reps: usize = args.get(1).and_then(|r| r.parse().ok()).unwrap_or(3);
    let mesher = GreedyProjectionFactory
        .create(&MesherSettings::new(0.01))
        .expect("valid settings");
    for name in which {
        let (seed, size) = match name {
            "bigplane" => (42, 10.0),
            _ => (1, 3.16),
        };
        let mut rng = synth::SplitMix64::new(seed);
        let pts = synth::PlanePatch {
            center: Point3::new(0.0, 0.0, 0.0),
            normal: Vector3::z_axis(),
            size,
            spacing: 0.01,
            jitter: 0.5,
            noise: 0.001,
        }
        .sample(&mut rng);
        let n = pts.len();
        let input = synth::ensemble(pts, Some(Point3::origin()));
        let pools: Vec<_> = [1, 2]
            .iter()
            .map(|&t| {
                rayon::ThreadPoolBuilder::new()
                    .num_threads(t)
                    .build()
                    .expect("thread pool")
            })
            .collect();
        let mut wall = vec![Vec::new(); 2];
        let mut cpu = vec![Vec::new(); 2];
        let mut triangles = 0;
        for _ in 0..reps {
            for (i, pool) in pools.iter().enumerate() {
                let (t0, c0) = (Instant::now(), cpu_seconds());
                let out = pool.install(|| mesher.mesh(&input)).expect("mesh");
                wall[i].push(t0.elapsed().as_secs_f64());
                cpu[i].push(cpu_seconds() - c0);
                triangles = out.mesh.triangle_count();
            }
        }
        for (i, threads) in [1, 2].iter().enumerate() {
            println!(
                "{name} {n} points, {triangles} triangles, {threads} thread(s): median wall {:.2} s, cpu {:.2} s (of {reps}: {:?})",
                median(wall[i].clone()),
                median(cpu[i].clone()),
                wall[i].iter().map(|w| (w * 100.0).round() / 100.0).collect::<Vec<_>>()
            );
        }
    }
}
