//! Keep a voxel-planes map up to date as scans arrive, as a mapping loop does: insert a scan,
//! take the changed polygons (the delta), remove a scan whose pose was wrong and insert it again
//! corrected, and check that the incremental mesh equals meshing the surviving scans afresh.
//!
//! `cargo run --release -p mb-voxel-planes --example update_a_map`

use std::collections::BTreeMap;
use std::error::Error;

use mb_voxel_planes::scene::{building_scene, SweepScanner};
use mb_voxel_planes::{IncrementalMap, MeshParams, PointAttributes, VoxelMap};
use nalgebra::{Point3, Vector3};

fn main() -> Result<(), Box<dyn Error>> {
    let hall = building_scene();
    let stations = [
        Point3::new(1.0, 0.5, 1.5),
        Point3::new(-8.0, 3.0, 1.5),
        Point3::new(9.0, -4.0, 1.5),
    ];
    let scans: Vec<Vec<Point3<f64>>> = stations
        .iter()
        .enumerate()
        .map(|(i, o)| SweepScanner::full(*o, 300_000, i as u64).scan_points(&hall))
        .collect();
    let params = MeshParams::default();
    let mut map = IncrementalMap::with_voxel_size(0.1)?;
    // The polygons the application shows, kept up to date from the deltas alone.
    let mut shown = BTreeMap::new();

    for (points, origin) in scans.iter().zip(&stations) {
        map.insert(points, Some(*origin), PointAttributes::default())?;
        let delta = map.update(&params);
        println!(
            "scan of {} points: {} polygons new or changed, {} removed, {} windows re-solved{}",
            points.len(),
            delta.changed.len(),
            delta.deleted.len(),
            delta.recomputed,
            if delta.full { " (full re-mesh)" } else { "" }
        );
        for key in &delta.deleted {
            shown.remove(key);
        }
        for (key, polygon) in delta.changed {
            shown.insert(key, polygon);
        }
    }

    // The third scan was registered 5 cm off: take it out and put it back corrected.
    let shift = Vector3::new(0.05, 0.0, 0.0);
    let wrong: Vec<Point3<f64>> = scans[2].iter().map(|p| p + shift).collect();
    map.remove(&scans[2], Some(stations[2]), PointAttributes::default())?;
    map.insert(
        &wrong,
        Some(stations[2] + shift),
        PointAttributes::default(),
    )?;
    map.remove(
        &wrong,
        Some(stations[2] + shift),
        PointAttributes::default(),
    )?;
    map.insert(&scans[2], Some(stations[2]), PointAttributes::default())?;
    let delta = map.update(&params);
    for key in &delta.deleted {
        shown.remove(key);
    }
    for (key, polygon) in delta.changed {
        shown.insert(key, polygon);
    }

    // Incremental == batch: a fresh map of the same scans gives the same polygons.
    let mut fresh = VoxelMap::new(0.1)?;
    for (points, origin) in scans.iter().zip(&stations) {
        fresh.insert(points, Some(*origin), PointAttributes::default())?;
    }
    let batch = fresh.mesh(&params).polygons;
    let kept: Vec<_> = shown.into_values().collect();
    assert_eq!(kept, batch);
    assert_eq!(map.map().to_bytes(), fresh.to_bytes());
    println!(
        "{} polygons; the updated map equals a fresh one byte for byte",
        kept.len()
    );
    Ok(())
}
