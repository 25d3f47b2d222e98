//! Write a large binary PLY of random points in a 100 m box (x y z float + intensity) with the
//! chunked point writer, for read benchmarks:
//! `cargo run --release -p mb-io --example make_points_ply -- /tmp/big.ply 50000000`.
#![allow(clippy::unwrap_used, clippy::expect_used)]
use mb_core::{nalgebra::Point3, synth::SplitMix64};
use mb_io::{write_points_ply, PlyPointsLayout};

fn main() {
    let mut args = std::env::args().skip(1);
    let path = std::path::PathBuf::from(args.next().expect("output path"));
    let count: u64 = args
        .next()
        .map_or(50_000_000, |s| s.parse().expect("point count"));
    let layout = PlyPointsLayout {
        count,
        intensity: true,
        ..PlyPointsLayout::default()
    };
    let mut rng = SplitMix64::new(21);
    let chunk = 1 << 20;
    let t = std::time::Instant::now();
    let bytes = write_points_ply(&path, &layout, |w| {
        let mut left = count;
        while left > 0 {
            let n = left.min(chunk) as usize;
            let pts: Vec<Point3<f64>> = (0..n)
                .map(|_| {
                    Point3::new(
                        rng.range(0.0, 100.0),
                        rng.range(0.0, 100.0),
                        rng.range(0.0, 100.0),
                    )
                })
                .collect();
            let intensity: Vec<f32> = (0..n).map(|_| rng.uniform() as f32).collect();
            w.write_chunk(&pts, Some(&intensity))?;
            left -= n as u64;
        }
        Ok(())
    })
    .unwrap();
    println!(
        "{count} points, {bytes} bytes in {:.1} s",
        t.elapsed().as_secs_f64()
    );
}
