//! Field and contour throughput (grid vertices per second) on the real 3DTK sample (244k points,
//! outdoor building), falling back to a synthetic building when the sample is absent.
//!
//! `cargo bench -p mb-marching-cubes --bench field_contour -- --warm-up-time 1 --measurement-time 3`

#![allow(clippy::unwrap_used, clippy::expect_used)]

#[path = "../tests/common/mod.rs"]
mod common;

use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use mb_core::synth::{self, PlanePatch, SplitMix64};
use mb_core::{Ensemble, MesherFactory, MesherSettings};
use mb_marching_cubes::MarchingCubesFactory;
use nalgebra::{Point3, Unit, Vector3};

fn input() -> (Ensemble, &'static str) {
    if let Some(dir) = common::sample_dir() {
        return (common::load_uos(&dir, &[0, 1, 2]), "3dtk");
    }
    // A synthetic building: ground and four walls, 2 cm spacing.
    let mut rng = SplitMix64::new(1);
    let mut pts = Vec::new();
    let walls = [
        (Point3::new(0.0, 0.0, 0.0), Vector3::z()),
        (Point3::new(10.0, 0.0, 5.0), Vector3::x()),
        (Point3::new(-10.0, 0.0, 5.0), Vector3::x()),
        (Point3::new(0.0, 10.0, 5.0), Vector3::y()),
        (Point3::new(0.0, -10.0, 5.0), Vector3::y()),
    ];
    for (c, n) in walls {
        pts.extend(
            PlanePatch {
                center: c,
                normal: Unit::new_normalize(n),
                size: 20.0,
                spacing: 0.04,
                jitter: 0.5,
                noise: 0.005,
            }
            .sample(&mut rng),
        );
    }
    (
        synth::ensemble(pts, Some(Point3::new(0.0, 0.0, 1.5))),
        "synthetic",
    )
}

fn bench(c: &mut Criterion) {
    let (e, name) = input();
    for field in ["unsigned", "signed"] {
        let mesher = MarchingCubesFactory
            .create(&MesherSettings::new(0.1).with("field", field))
            .unwrap();
        let probe = mesher.mesh(&e).unwrap();
        let verts = probe.counters["grid_vertices"] as u64;
        let mut g = c.benchmark_group(format!("{name}_{field}_h0.1"));
        g.sample_size(10);
        g.throughput(Throughput::Elements(verts));
        for phase in ["field", "contour"] {
            g.bench_function(phase, |b| {
                b.iter_custom(|iters| {
                    let mut total = Duration::ZERO;
                    for _ in 0..iters {
                        let out = mesher.mesh(&e).unwrap();
                        total += out.timings.get(phase).unwrap_or_default();
                    }
                    total
                })
            });
        }
        g.bench_function("mesh_total", |b| b.iter(|| mesher.mesh(&e).unwrap()));
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
