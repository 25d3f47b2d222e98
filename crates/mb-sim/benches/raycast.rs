//! Ray casting and nearest-surface queries on the thermogauss scene.
//!
//! `cargo bench -p mb-sim --bench raycast -- --warm-up-time 1 --measurement-time 3`

#![allow(clippy::expect_used)]

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use mb_sim::sensor::{Sensor, TerrestrialScanner};
use mb_sim::simulate_scan;
use nalgebra::Point3;

fn bench(c: &mut Criterion) {
    let recipe = mb_sim::recipe("thermogauss", false).expect("built-in recipe");
    let scene = &recipe.scene;
    let sensor = Sensor::Terrestrial(TerrestrialScanner::riegl_vz400(0.5, 0.5));
    let rays = sensor.rays_per_scan() as u64;
    let mut g = c.benchmark_group("thermogauss");
    g.throughput(Throughput::Elements(rays));
    g.bench_function("scan_0.5deg", |b| {
        b.iter(|| simulate_scan(scene, &sensor, &recipe.poses[0], 0, 1).len())
    });
    let mut rng = mb_core::synth::SplitMix64::new(3);
    // Anywhere in the square up to 15 m above its ground (the scene's box minus the outskirts).
    let b = scene.bounds().expect("non-empty scene");
    let queries: Vec<Point3<f64>> = (0..10_000)
        .map(|_| {
            Point3::new(
                rng.range(b.min.x + 20.0, b.max.x - 20.0),
                rng.range(b.min.y + 20.0, b.max.y - 20.0),
                rng.range(b.min.z, b.min.z + 15.0),
            )
        })
        .collect();
    g.throughput(Throughput::Elements(queries.len() as u64));
    g.bench_function("distance_bvh", |b| {
        b.iter(|| queries.iter().map(|q| scene.distance(q)).sum::<f64>())
    });
    g.throughput(Throughput::Elements(1000));
    g.bench_function("distance_linear", |b| {
        b.iter(|| {
            queries
                .iter()
                .take(1000)
                .map(|q| scene.closest_linear(q).map_or(0.0, |c| c.distance))
                .sum::<f64>()
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
