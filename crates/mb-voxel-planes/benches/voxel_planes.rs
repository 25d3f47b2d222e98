//! Criterion benches: ingest, full mesh, incremental update, linear scaling.
//!
//! `cargo bench -p mb-voxel-planes --bench voxel_planes -- --warm-up-time 1 --measurement-time 3`
//! Scene: `mb_voxel_planes::scene` — a 40 m × 24 m × 8 m hall with pillars and crates, scanned
//! by a simulated rotating line scanner (points in scan order), s = 0.1 m.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::time::{Duration, Instant};

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use mb_core::{Ensemble, MesherFactory, MesherSettings, Scan};
use mb_voxel_planes::scene::{building_scene, SweepScanner};
use mb_voxel_planes::{IncrementalMap, MeshParams, VoxelMap, VoxelPlanesFactory};
use nalgebra::Point3;

const S: f64 = 0.1;

fn pool(n: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .expect("pool")
}

fn sweep(points: usize, origin: Point3<f64>, seed: u64) -> Scan {
    SweepScanner::full(origin, points, seed).scan(&building_scene(), "bench")
}

fn ingest(c: &mut Criterion) {
    let mut g = c.benchmark_group("ingest");
    g.sample_size(10);
    let all = rayon::current_num_threads();
    for n in [2_000_000, 10_000_000] {
        let scan = sweep(n, Point3::new(1.0, 0.5, 1.5), 1);
        g.throughput(Throughput::Elements(scan.cloud.len() as u64));
        for threads in [1, all] {
            let p = pool(threads);
            g.bench_function(
                BenchmarkId::new(format!("{n}_points_fresh_map_threads"), threads),
                |b| {
                    b.iter(|| {
                        p.install(|| {
                            let mut m = VoxelMap::new(S).expect("map").without_change_tracking();
                            m.insert_scan(&scan).expect("insert");
                            m.len()
                        })
                    })
                },
            );
        }
    }
    g.finish();
}

fn mesh(c: &mut Criterion) {
    let scan = sweep(2_000_000, Point3::new(1.0, 0.5, 1.5), 1);
    let mut map = VoxelMap::new(S).expect("map");
    map.insert_scan(&scan).expect("insert");
    let mut g = c.benchmark_group("mesh");
    g.throughput(Throughput::Elements(map.len() as u64));
    g.sample_size(10);
    let p = pool(1);
    let params = MeshParams::default();
    g.bench_function("full_mesh_1_thread", |b| {
        b.iter(|| p.install(|| map.mesh(&params).polygons.len()))
    });
    g.finish();
}

fn incremental(c: &mut Criterion) {
    let mut map = IncrementalMap::with_voxel_size(S).expect("map");
    for (i, o) in [(-12.0, -5.0), (0.0, 4.0), (12.0, -3.0)]
        .into_iter()
        .enumerate()
    {
        map.insert_scan(&sweep(1_000_000, Point3::new(o.0, o.1, 1.6), i as u64))
            .expect("insert");
    }
    let params = MeshParams::default();
    map.update(&params);
    // 100k-point sectors from a new pose, cut from full sweeps of two densities: from a
    // 4M-point sweep (a 9° sector; dense, like a real terrestrial scan: ~15k voxels touched)
    // and from a 1M-point sweep (a sparse 36° sector: ~31k voxels touched).
    let sector = |density: usize| {
        let mut sc = SweepScanner::full(Point3::new(5.0, -6.0, 1.4), density, 9);
        let full = sc.columns;
        sc.columns = 100_000usize.div_ceil(sc.rows);
        sc.azimuth = (
            1.0,
            1.0 + std::f64::consts::TAU * sc.columns as f64 / full as f64,
        );
        sc.scan(&building_scene(), "sector")
    };
    let p = pool(1);
    let mut g = c.benchmark_group("incremental");
    g.sample_size(20);
    for (name, density) in [("dense_9deg", 4_000_000), ("sparse_36deg", 1_000_000)] {
        let sector = sector(density);
        map.insert_scan(&sector).expect("insert");
        let d = map.update(&params);
        eprintln!(
            "incremental/{name}: map holds {} points in {} voxels; sector scan {} points, {} windows re-solved",
            map.map().point_count(),
            map.map().len(),
            sector.cloud.len(),
            d.recomputed
        );
        map.remove_scan(&sector).expect("remove");
        map.update(&params);
        g.bench_function(
            format!("insert_100k_{name}_into_3M_and_update_1_thread"),
            |b| {
                b.iter_custom(|iters| {
                    p.install(|| {
                        let mut total = Duration::ZERO;
                        for _ in 0..iters {
                            let t0 = Instant::now();
                            map.insert_scan(&sector).expect("insert");
                            let d = map.update(&params);
                            total += t0.elapsed();
                            std::hint::black_box(d.changed.len());
                            map.remove_scan(&sector).expect("remove");
                            map.update(&params);
                        }
                        total
                    })
                })
            },
        );
    }
    g.finish();
}

/// Time the whole `Mesher::mesh` on one thread for 10^5, 10^6, ... points up to
/// `VP_SCALING_MAX` (default 10^7), on the ensemble `make(n)`.
fn scaling_series(c: &mut Criterion, group: &str, make: impl Fn(usize) -> Ensemble) {
    let mut g = c.benchmark_group(group);
    g.sample_size(10);
    let p = pool(1);
    let mesher = VoxelPlanesFactory
        .create(&MesherSettings::new(S))
        .expect("mesher");
    let top: usize = std::env::var("VP_SCALING_MAX")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(10_000_000);
    let mut n = 100_000;
    while n <= top {
        let ens = make(n);
        g.throughput(Throughput::Elements(ens.point_count() as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &ens, |b, ens| {
            b.iter(|| p.install(|| mesher.mesh(ens).expect("mesh").mesh.triangle_count()))
        });
        n *= 10;
    }
    g.finish();
}

/// Scaling over one ever denser sweep of one hall (voxels saturate, so time per point falls).
fn scaling(c: &mut Criterion) {
    scaling_series(c, "scaling_full_pipeline_1_thread", |n| {
        Ensemble::single(sweep(n, Point3::new(1.0, 0.5, 1.5), 3))
    });
}

/// Scaling at constant density: `n / 10^5` copies of the hall side by side (50 m apart), each
/// with its own 10^5-point sweep, so voxels grow with points (the fixed-scene series above
/// saturates its voxels and so flatters large inputs).
fn scaling_constant_density(c: &mut Criterion) {
    let tiles: Vec<Scan> = (0..8)
        .map(|i| sweep(100_000, Point3::new(1.0, 0.5, 1.5), 10 + i))
        .collect();
    scaling_series(c, "scaling_constant_density_1_thread", |n| {
        let scans = (0..n / 100_000)
            .map(|t| {
                let mut s = tiles[t % tiles.len()].clone();
                let dx = 50.0 * t as f64;
                for q in &mut s.cloud.positions {
                    q.x += dx;
                }
                s.sensor_origin_in_world = s
                    .sensor_origin_in_world
                    .map(|o| o + nalgebra::Vector3::new(dx, 0.0, 0.0));
                s
            })
            .collect();
        Ensemble {
            scans,
            ..Ensemble::default()
        }
    });
}

criterion_group!(
    benches,
    ingest,
    mesh,
    incremental,
    scaling,
    scaling_constant_density
);
criterion_main!(benches);
