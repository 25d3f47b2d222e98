//! Write a large simulated cloud straight to a binary PLY, chunk by chunk (the points are never
//! all in memory): the hall of [`building_scene`] (ground, walls, roof, pillars, furniture)
//! seen by a laser scanner at (1, 0.5, 1.5), in scan order (column by column) or in random
//! order (every ray drawn independently, so the file is a shuffled cloud). Scene `field`
//! is the random-order ingest figure's scene instead: a 60 × 60 m ground and two 12 m walls
//! along its west and south edges, points uniform by area with 1 cm noise along the normal, in
//! raster order (`scan`: row by row of a 1 cm grid) or random order.
//!
//! `cargo run --release -p mb-voxel-planes --example scene_ply -- OUT.ply POINTS [scan|random] [seed] [hall|field]`
//!
//! Then mesh it streaming, e.g.
//! `/usr/bin/time -v target/release/meshbench mesh OUT.ply -s 0.1 --sensor-origin 1,0.5,1.5 -o mesh.ply`.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::time::Instant;

use mb_core::synth::SplitMix64;
use mb_voxel_planes::scene::{building_scene, cast, SweepScanner};
use nalgebra::{Point3, Vector3};
use rayon::prelude::*;

/// Rays per chunk written.
const CHUNK: usize = 1 << 20;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let out = std::path::PathBuf::from(args.first().expect("OUT.ply"));
    let n: usize = args.get(1).map_or(50_000_000, |a| a.parse().unwrap());
    let random = match args.get(2).map_or("random", String::as_str) {
        "random" => true,
        "scan" => false,
        other => panic!("order must be scan or random, not {other}"),
    };
    let seed: u64 = args.get(3).map_or(1, |a| a.parse().unwrap());
    let field = match args.get(4).map_or("hall", String::as_str) {
        "hall" => false,
        "field" => true,
        other => panic!("scene must be hall or field, not {other}"),
    };
    let scene = building_scene();
    let origin = Point3::new(1.0, 0.5, 1.5);
    let full = SweepScanner::full(origin, n, seed);
    let t0 = Instant::now();
    // Every ray from inside the hall hits a surface, so each ray is a point; the count is
    // exact before the first chunk (the PLY header states it).
    let chunks = n.div_ceil(CHUNK);
    let chunk_points = |k: usize| -> Vec<Point3<f64>> {
        let first = k * CHUNK;
        let count = CHUNK.min(n - first);
        if field {
            (first..first + count)
                .into_par_iter()
                .map(|i| field_point(i, n, random, seed))
                .collect()
        } else if random {
            (0..count)
                .into_par_iter()
                .map(|i| {
                    let mut rng = SplitMix64::new(
                        seed ^ ((first + i) as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15),
                    );
                    loop {
                        let az = rng.range(full.azimuth.0, full.azimuth.1);
                        let el = rng.range(full.elevation.0, full.elevation.1);
                        let d = Vector3::new(el.cos() * az.cos(), el.cos() * az.sin(), el.sin());
                        if let Some(t) = cast(&scene, &origin, &d) {
                            return origin + d * (t + full.range_noise * rng.normal());
                        }
                    }
                })
                .collect()
        } else {
            // Rays `first..first + count` of the sweep, column-major (a sweep of whole columns
            // and the rows of the partial ones).
            (first..first + count)
                .into_par_iter()
                .map(|ray| {
                    let (c, r) = (ray / full.rows, ray % full.rows);
                    let mut rng =
                        SplitMix64::new(seed ^ (ray as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
                    let az = full.azimuth.0
                        + (full.azimuth.1 - full.azimuth.0) * (c as f64 + 0.5)
                            / full.columns as f64;
                    let el = full.elevation.0
                        + (full.elevation.1 - full.elevation.0) * (r as f64 + 0.5)
                            / full.rows as f64;
                    let d = Vector3::new(el.cos() * az.cos(), el.cos() * az.sin(), el.sin());
                    let t = cast(&scene, &origin, &d).expect("a ray from inside the hall hits");
                    origin + d * (t + full.range_noise * rng.normal())
                })
                .collect()
        }
    };
    let layout = mb_io::PlyPointsLayout {
        count: n as u64,
        ..Default::default()
    };
    let bytes = mb_io::write_points_ply(&out, &layout, |w| {
        for k in 0..chunks {
            w.write_chunk(&chunk_points(k), None)?;
            if k % 10 == 9 {
                eprintln!(
                    "  {} M points at {:.1} s",
                    (k + 1) * CHUNK / 1_000_000,
                    t0.elapsed().as_secs_f64()
                );
            }
        }
        Ok(())
    })
    .expect("write the PLY");
    println!(
        "{}: {n} points in {} order, {:.1} MB, {:.1} s",
        out.display(),
        if random { "random" } else { "scan" },
        bytes as f64 / 1e6,
        t0.elapsed().as_secs_f64()
    );
}

/// Edge of the field's ground and length of its walls (m).
const FIELD: f64 = 60.0;
/// Height of the field's walls (m).
const WALL: f64 = 12.0;

/// Point `i` of `n` of the field: the ground (3,600 m²) and two walls (720 m² each) share the
/// points by area. In raster order point `i` sits at its share of a row-major grid of its
/// surface (jittered within its cell); in random order anywhere on it.
fn field_point(i: usize, n: usize, random: bool, seed: u64) -> Point3<f64> {
    let mut rng = SplitMix64::new(seed ^ (i as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    let areas = [FIELD * FIELD, FIELD * WALL, FIELD * WALL];
    let total: f64 = areas.iter().sum();
    // Surface and its local (u, v) in [0, 1)^2.
    let (surface, u, v) = if random {
        let mut a = rng.uniform() * total;
        let mut surface = 0;
        while surface < 2 && a >= areas[surface] {
            a -= areas[surface];
            surface += 1;
        }
        (surface, rng.uniform(), rng.uniform())
    } else {
        let f = (i as f64 + 0.5) / n as f64 * total;
        let (surface, start) = if f < areas[0] {
            (0, 0.0)
        } else if f < areas[0] + areas[1] {
            (1, areas[0])
        } else {
            (2, areas[0] + areas[1])
        };
        let cells = n as f64 * areas[surface] / total;
        let cols = (cells * FIELD / (areas[surface] / FIELD))
            .sqrt()
            .max(1.0)
            .round();
        let j = ((f - start) / areas[surface] * cells).floor();
        let (row, col) = ((j / cols).floor(), j % cols);
        let rows = (cells / cols).ceil();
        (
            surface,
            (col + rng.uniform()) / cols,
            ((row + rng.uniform()) / rows).min(1.0),
        )
    };
    let noise = 0.01 * rng.normal();
    match surface {
        0 => Point3::new(u * FIELD, v * FIELD, noise),
        1 => Point3::new(noise, u * FIELD, v * WALL),
        _ => Point3::new(u * FIELD, noise, v * WALL),
    }
}
