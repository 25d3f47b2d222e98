//! Queries per second of `MeshDistance` on a 1M-triangle mesh, and render time at 1600×1000.
//!
//! `cargo bench -p mb-eval --bench mesh_distance -- --warm-up-time 1 --measurement-time 3`
#![allow(clippy::expect_used)] // a benchmark aborts on a broken fixture

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use mb_core::synth::SplitMix64;
use mb_core::TriangleMesh;
use mb_eval::metrics::{MeshDistance, PointIndex};
use mb_eval::render::{render_mesh, Camera, ColorMode};
use nalgebra::{Point3, Vector3};

/// A wavy height field with `2 n²` triangles over 10 m × 10 m.
fn terrain(n: usize) -> TriangleMesh {
    let mut m = TriangleMesh::default();
    for j in 0..=n {
        for i in 0..=n {
            let (x, y) = (i as f64 / n as f64 * 10.0, j as f64 / n as f64 * 10.0);
            m.vertices
                .push(Point3::new(x, y, 0.5 * (x * 1.3).sin() * (y * 0.7).cos()));
        }
    }
    for j in 0..n {
        for i in 0..n {
            let a = (j * (n + 1) + i) as u32;
            m.triangles.push([a, a + 1, a + n as u32 + 2]);
            m.triangles.push([a, a + n as u32 + 2, a + n as u32 + 1]);
        }
    }
    m
}

fn queries(k: usize, noise: f64) -> Vec<Point3<f64>> {
    let mut rng = SplitMix64::new(7);
    (0..k)
        .map(|_| {
            let (x, y) = (rng.range(0.0, 10.0), rng.range(0.0, 10.0));
            Point3::new(
                x,
                y,
                0.5 * (x * 1.3).sin() * (y * 0.7).cos() + noise * rng.normal(),
            )
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let mesh = terrain(708); // 1,002,528 triangles
    let mut g = c.benchmark_group("mesh_distance_1M_triangles");
    g.sample_size(10);
    g.bench_function("build", |b| {
        b.iter(|| MeshDistance::new(&mesh).map(|m| m.triangle_count()))
    });
    let md = MeshDistance::new(&mesh).expect("mesh");
    for (name, noise) in [("near_surface_2cm", 0.02), ("off_surface_50cm", 0.5)] {
        let q = queries(200_000, noise);
        g.throughput(Throughput::Elements(q.len() as u64));
        g.bench_function(name, |b| b.iter(|| md.distances(&q)));
    }
    let pts = queries(1_000_000, 0.02);
    g.throughput(Throughput::Elements(1));
    g.bench_function("kdtree_build_1M_points", |b| {
        b.iter(|| PointIndex::new(&pts).map(|i| i.len()))
    });
    let idx = PointIndex::new(&pts).expect("points");
    let q = queries(200_000, 0.05);
    g.throughput(Throughput::Elements(q.len() as u64));
    g.bench_function("kdtree_nearest", |b| b.iter(|| idx.nearest_distances(&q)));
    let cam = Camera::fit(
        &mesh.bounds().expect("bounds"),
        Vector3::new(-1.0, -1.2, -0.8),
    );
    g.throughput(Throughput::Elements(1));
    g.bench_function("render_1600x1000", |b| {
        b.iter(|| render_mesh(&mesh, &cam, 1600, 1000, &ColorMode::Normal).map(|i| i.width()))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
