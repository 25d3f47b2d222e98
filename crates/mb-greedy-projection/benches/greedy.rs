//! Greedy projection on 10^5 points (jittered noisy plane), 1 thread vs all threads.
//!
//! `cargo bench -p mb-greedy-projection --bench greedy -- --warm-up-time 1 --measurement-time 3`

#![allow(clippy::expect_used)]

use criterion::{criterion_group, criterion_main, Criterion};
use mb_core::{synth, Mesher};
use mb_greedy_projection::{GreedyProjection, GreedyProjectionParams};
use nalgebra::{Point3, Vector3};

fn bench(c: &mut Criterion) {
    let mut rng = synth::SplitMix64::new(1);
    let pts = synth::PlanePatch {
        center: Point3::origin(),
        normal: Vector3::z_axis(),
        size: 3.16,
        spacing: 0.01,
        jitter: 0.5,
        noise: 0.001,
    }
    .sample(&mut rng);
    let n = pts.len();
    let input = synth::ensemble(pts, Some(Point3::new(0.0, 0.0, 3.0)));
    let m = GreedyProjection::new(GreedyProjectionParams {
        search_radius: 0.03,
        ..GreedyProjectionParams::default()
    })
    .expect("valid parameters");
    let mut g = c.benchmark_group(format!("greedy_projection_{n}_points"));
    g.sample_size(10);
    let all = std::thread::available_parallelism().map_or(1, |n| n.get());
    for threads in [1, all] {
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

criterion_group!(benches, bench);
criterion_main!(benches);
