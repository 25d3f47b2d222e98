//! Greedy projection on a jittered noisy plane of 10^5 points (1 mm noise, 1 cm spacing,
//! search radius 3 cm), on 1 and 2 threads; with `GP_BENCH_1M=1` also on 10^6 points (10
//! samples of 5–10 s each, so about 3 minutes; `cargo run --release -p mb-greedy-projection
//! --example gp_speed` prints medians of 3 instead).
//!
//! `cargo bench -p mb-greedy-projection --bench greedy -- --warm-up-time 1 --measurement-time 3`

#![allow(clippy::expect_used)]

use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion};
use mb_core::{synth, Mesher};
use mb_greedy_projection::{GreedyProjection, GreedyProjectionParams};
use nalgebra::{Point3, Vector3};

fn plane(size: f64) -> mb_core::Ensemble {
    let mut rng = synth::SplitMix64::new(1);
    let pts = synth::PlanePatch {
        center: Point3::origin(),
        normal: Vector3::z_axis(),
        size,
        spacing: 0.01,
        jitter: 0.5,
        noise: 0.001,
    }
    .sample(&mut rng);
    synth::ensemble(pts, Some(Point3::new(0.0, 0.0, 3.0)))
}

fn bench(c: &mut Criterion) {
    let m = GreedyProjection::new(GreedyProjectionParams {
        search_radius: 0.03,
        ..GreedyProjectionParams::default()
    })
    .expect("valid parameters");
    let mut sizes = vec![3.16];
    if std::env::var_os("GP_BENCH_1M").is_some() {
        sizes.push(10.0);
    }
    for size in sizes {
        let input = plane(size);
        let n = input.merged_cloud().len();
        let mut g = c.benchmark_group(format!("greedy_projection_{n}_points"));
        g.sample_size(10);
        if n > 500_000 {
            g.warm_up_time(Duration::from_millis(1));
            g.measurement_time(Duration::from_secs(1));
        }
        for threads in [1, 2] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .expect("thread pool");
            g.bench_function(format!("{threads}_threads"), |b| {
                b.iter(|| pool.install(|| m.mesh(&input).expect("mesh")))
            });
        }
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
