//! Streaming and large inserts: the same map and mesh whichever way the points arrive.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use mb_core::synth::SplitMix64;
use mb_core::{Ensemble, MesherFactory, MesherSettings, PointCloud, Scan};
use mb_voxel_planes::scene::{building_scene, SweepScanner};
use mb_voxel_planes::{PointAttributes, VoxelMap, VoxelPlanesFactory};
use nalgebra::Point3;

const S: f64 = 0.1;

fn shuffle<T>(v: &mut [T], seed: u64) {
    let mut rng = SplitMix64::new(seed);
    for i in (1..v.len()).rev() {
        v.swap(i, (rng.next_u64() % (i as u64 + 1)) as usize);
    }
}

#[test]
fn streamed_chunks_give_the_batch_mesh() {
    let scans: Vec<Scan> = (0..2)
        .map(|i| {
            SweepScanner::full(Point3::new(1.0 + i as f64, 0.5, 1.5), 150_000, 7 + i)
                .scan(&building_scene(), &format!("scan{i}"))
        })
        .collect();
    let settings = MesherSettings::new(S);
    let batch = VoxelPlanesFactory
        .create(&settings)
        .unwrap()
        .mesh(&Ensemble {
            scans: scans.clone(),
            ..Ensemble::default()
        })
        .unwrap();
    for chunk in [1 << 15, 3 << 15, 1 << 20] {
        let mut stream = VoxelPlanesFactory
            .create_streaming(&settings)
            .unwrap()
            .unwrap();
        for scan in &scans {
            stream.begin_scan(&scan.name, scan.sensor_origin_in_world);
            for part in scan.cloud.positions.chunks(chunk) {
                stream
                    .push(&PointCloud::from_positions(part.to_vec()))
                    .unwrap();
            }
        }
        assert!(stream.state_bytes() > 0);
        let out = stream.finish().unwrap();
        assert_eq!(out.mesh, batch.mesh, "chunks of {chunk}");
        assert_eq!(out.counters["polygons"], batch.counters["polygons"]);
    }
}

#[test]
fn a_shuffled_cloud_builds_the_map_of_the_ordered_one() {
    // Without a sensor the statistics are exact sums whatever the order: a cloud in random
    // order (sorted by block inside the ingest) gives exactly the map of the scan-ordered
    // cloud, in one insert larger than a run and in runs.
    let scan =
        SweepScanner::full(Point3::new(1.0, 0.5, 1.5), 1_300_000, 9).scan(&building_scene(), "s");
    let ordered = scan.cloud.positions.clone();
    let mut shuffled = ordered.clone();
    shuffle(&mut shuffled, 5);
    let build = |pts: &[Point3<f64>]| {
        let mut m = VoxelMap::new(S).unwrap().without_change_tracking();
        m.insert(pts, None, PointAttributes::default()).unwrap();
        m.to_bytes()
    };
    let reference = build(&ordered);
    assert_eq!(build(&shuffled), reference);
    let mut runs = VoxelMap::new(S).unwrap().without_change_tracking();
    for part in shuffled.chunks(1 << 20) {
        runs.insert(part, None, PointAttributes::default()).unwrap();
    }
    assert_eq!(runs.to_bytes(), reference);
}

#[test]
fn a_bad_point_in_a_large_insert_leaves_the_map_unchanged() {
    let mut pts: Vec<Point3<f64>> = (0..1_200_000)
        .map(|i| Point3::new((i % 1000) as f64 * 0.01, (i / 1000) as f64 * 0.01, 0.0))
        .collect();
    pts[1_100_000].y = f64::NAN;
    let mut map = VoxelMap::new(S).unwrap();
    map.insert(&pts[..1000], None, PointAttributes::default())
        .unwrap();
    let before = map.to_bytes();
    let e = map
        .insert(&pts, None, PointAttributes::default())
        .unwrap_err();
    assert!(e.to_string().contains("1100000"), "{e}");
    assert_eq!(map.to_bytes(), before);
}
