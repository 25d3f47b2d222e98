//! Mean point-to-surface error of each window mode, to choose the default:
//! `cargo run --release -p mb-voxel-planes --example window_error`
//!
//! Error of a point: distance to the nearest triangle among the polygons of its own voxel and
//! its 26 neighbours (capped at s). Real data: the 3DTK sample scans (uos, cm, converted to
//! metric z-up, see docs/design.md, *Formats read*), if present.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use mb_core::synth::{self, SplitMix64};
use mb_voxel_planes::scene::{building_scene, SweepScanner};
use mb_voxel_planes::{MeshParams, PointAttributes, VoxelMap, WindowMode};
use nalgebra::{Point3, Unit, Vector3};

#[path = "../tests/common/mod.rs"]
mod common;

/// Points of one scan and its sensor origin.
type ScanPoints = (Vec<Point3<f64>>, Option<Point3<f64>>);

fn main() {
    let s = 0.1;
    let mut rng = SplitMix64::new(7);
    let mut sets: Vec<(String, Vec<ScanPoints>)> = Vec::new();
    for noise in [0.0, 0.005, 0.01] {
        let c = Point3::new(0.3, 0.1, 0.2);
        sets.push((
            format!("sphere r=1 noise={noise}"),
            vec![(synth::sphere(c, 1.0, 80_000, noise, &mut rng), None)],
        ));
        let axis = Unit::new_normalize(Vector3::new(0.2, 0.1, 1.0));
        sets.push((
            format!("cylinder r=0.5 noise={noise}"),
            vec![(
                synth::cylinder(c, axis, 0.5, 2.0, 50_000, noise, &mut rng),
                None,
            )],
        ));
    }
    for noise in [0.002, 0.01] {
        let mut sc = SweepScanner::full(Point3::new(1.0, 0.5, 1.5), 1_000_000, 1);
        sc.range_noise = noise;
        sets.push((
            format!("sim hall 1M range noise={noise}"),
            vec![(sc.scan_points(&building_scene()), Some(sc.origin))],
        ));
    }
    let dir = std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/data/3dtk-sample"
    ));
    let real = common::load_uos(dir);
    if real.is_empty() {
        println!("(3dtk sample absent at {}: skipped)", dir.display());
    } else {
        sets.push((
            "3dtk sample (real, 3 scans)".into(),
            real.into_iter().map(|(p, o)| (p, Some(o))).collect(),
        ));
    }
    println!("| data | single | anchored | octant | (mean error / s; polygons) |");
    println!("|---|---|---|---|---|");
    for (name, scans) in &sets {
        let mut map = VoxelMap::new(s).unwrap_or_else(|e| panic!("{e}"));
        for (p, o) in scans {
            map.insert(p, *o, PointAttributes::default())
                .unwrap_or_else(|e| panic!("{e}"));
        }
        let all: Vec<Point3<f64>> = scans
            .iter()
            .flat_map(|(p, _)| p.iter().step_by(7).copied())
            .collect();
        let mut row = format!("| {name} |");
        for w in [WindowMode::Single, WindowMode::Anchored, WindowMode::Octant] {
            let polys = map
                .mesh(&MeshParams {
                    window: w,
                    ..MeshParams::default()
                })
                .polygons;
            let e = common::mean_point_to_surface(&all, &polys, s);
            row += &format!(" {:.4} ({}) |", e / s, polys.len());
        }
        println!("{row}");
    }
}
