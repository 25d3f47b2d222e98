//! Read throughput: a 3DTK `uos_rrgbt` scan of 1.2 M points (the simulator's size) and a
//! binary PLY cloud of 1 M vertices, both parsed from files written into a temporary folder,
//! read whole (`read_input`) and streamed (`PointStream`, chunks of 2^20 points dropped after a
//! pass over their points).
//!
//! `cargo bench -p mb-io --bench read -- --warm-up-time 1 --measurement-time 3`
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::fmt::Write as _;
use std::path::Path;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use mb_core::{synth::SplitMix64, PointCloud};
use mb_io::{
    read_input, write_cloud_ply, PointStream, ReadOptions, StreamItem, DEFAULT_CHUNK_POINTS,
};

/// Stream `path` and return the number of points (and touch every x, as an ingest would).
fn stream_points(path: &Path, opts: &ReadOptions) -> usize {
    let mut n = 0;
    let mut sum = 0.0;
    for item in PointStream::open(path, opts, DEFAULT_CHUNK_POINTS).unwrap() {
        if let StreamItem::Chunk(c) = item.unwrap() {
            n += c.cloud.len();
            sum += c.cloud.positions.iter().map(|p| p.x).sum::<f64>();
        }
    }
    assert!(sum.is_finite());
    n
}

const DTK_POINTS: usize = 1_200_000;
const PLY_POINTS: usize = 1_000_000;

fn write_dtk(dir: &Path) {
    let mut rng = SplitMix64::new(11);
    let mut s = String::with_capacity(DTK_POINTS * 50);
    for _ in 0..DTK_POINTS {
        let _ = writeln!(
            s,
            "{:.3} {:.3} {:.3} {:.2} {} {} {} {:.2}",
            rng.range(-5000.0, 5000.0),
            rng.range(-200.0, 1500.0),
            rng.range(-5000.0, 5000.0),
            rng.range(0.0, 1.0),
            (rng.uniform() * 255.0) as u8,
            (rng.uniform() * 255.0) as u8,
            (rng.uniform() * 255.0) as u8,
            rng.range(-5.0, 40.0)
        );
    }
    std::fs::write(dir.join("scan000.3d"), s).unwrap();
    std::fs::write(dir.join("scan000.pose"), "120.5 -30 999\n1.5 47 -3\n").unwrap();
}

fn bench(c: &mut Criterion) {
    let dir = tempfile::tempdir().unwrap();
    let dtk = dir.path().join("dtk");
    std::fs::create_dir(&dtk).unwrap();
    write_dtk(&dtk);
    let mut rng = SplitMix64::new(5);
    let mut cloud = PointCloud::from_positions(
        (0..PLY_POINTS)
            .map(|_| {
                mb_core::nalgebra::Point3::new(
                    rng.range(-50.0, 50.0),
                    rng.range(-50.0, 50.0),
                    rng.range(0.0, 10.0),
                )
            })
            .collect(),
    );
    cloud.intensity = Some((0..PLY_POINTS).map(|i| i as f32).collect());
    let ply = dir.path().join("cloud.ply");
    write_cloud_ply(&ply, &cloud, true).unwrap();
    let opts = ReadOptions::default();

    let mut g = c.benchmark_group("read");
    g.sample_size(10);
    g.throughput(Throughput::Elements(DTK_POINTS as u64));
    g.bench_function("3dtk_uos_rrgbt_1.2M", |b| {
        b.iter(|| {
            let l = read_input(&dtk, &opts).unwrap();
            assert_eq!(l.ensemble.point_count(), DTK_POINTS);
        })
    });
    g.bench_function("3dtk_uos_rrgbt_1.2M_stream", |b| {
        b.iter(|| assert_eq!(stream_points(&dtk, &opts), DTK_POINTS))
    });
    g.throughput(Throughput::Elements(PLY_POINTS as u64));
    g.bench_function("ply_binary_1M", |b| {
        b.iter(|| {
            let l = read_input(&ply, &opts).unwrap();
            assert_eq!(l.ensemble.point_count(), PLY_POINTS);
        })
    });
    g.bench_function("ply_binary_1M_stream", |b| {
        b.iter(|| assert_eq!(stream_points(&ply, &opts), PLY_POINTS))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
