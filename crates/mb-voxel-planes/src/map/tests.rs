//! The block store against a plain hash map of per-voxel statistics.
#![allow(clippy::unwrap_used)]

use std::collections::HashMap;

use nalgebra::Point3;

use crate::key::VoxelKey;
use crate::map::{PointAttributes, VoxelMap};
use crate::stats::quantize_coordinate;

/// The block store against a plain hash map of per-voxel statistics, under inserts and
/// removals straddling block boundaries and negative coordinates.
#[test]
fn block_store_matches_hash_map_oracle() {
    let mut rng = mb_core::synth::SplitMix64::new(21);
    let s = 0.1;
    let scans: Vec<Vec<Point3<f64>>> = (0..6)
        .map(|_| {
            (0..20_000)
                .map(|_| {
                    Point3::new(
                        rng.range(-1.7, 1.3),
                        rng.range(-0.9, 0.85),
                        rng.range(-0.4, 0.45),
                    )
                })
                .collect()
        })
        .collect();
    let mut map = VoxelMap::new(s).unwrap();
    let mut live = vec![false; scans.len()];
    for step in 0..14 {
        let i = (rng.next_u64() % scans.len() as u64) as usize;
        if live[i] {
            map.remove(&scans[i], None, PointAttributes::default())
                .unwrap();
        } else {
            map.insert(&scans[i], None, PointAttributes::default())
                .unwrap();
        }
        live[i] = !live[i];
        let mut oracle: HashMap<VoxelKey, (u32, [f64; 3])> = HashMap::new();
        for (scan, _) in scans.iter().zip(&live).filter(|e| *e.1) {
            for p in scan {
                let k = map.key_of(p);
                let e = oracle.entry(k).or_default();
                e.0 += 1;
                let inv = 1.0 / s;
                e.1[0] += quantize_coordinate(p.x * inv - k.x as f64);
                e.1[1] += quantize_coordinate(p.y * inv - k.y as f64);
                e.1[2] += quantize_coordinate(p.z * inv - k.z as f64);
            }
        }
        assert_eq!(map.len(), oracle.len(), "step {step}");
        let all = map.voxels();
        assert!(
            all.windows(2).all(|w| w[0].0 < w[1].0),
            "voxels() not sorted"
        );
        for (k, st) in &all {
            let (n, s1) = oracle[k];
            assert_eq!(st.n, n, "{k:?}");
            // Exact sums: the same whatever the order of inserts and removals.
            assert_eq!(st.s1, s1, "{k:?}");
            assert_eq!(map.get(*k), Some(st));
        }
        for _ in 0..2000 {
            let k = VoxelKey::new(
                (rng.next_u64() % 40) as i32 - 20,
                (rng.next_u64() % 24) as i32 - 12,
                (rng.next_u64() % 12) as i32 - 6,
            );
            assert_eq!(map.get(k).is_some(), oracle.contains_key(&k), "{k:?}");
        }
    }
}

/// A run in random order goes into the blocks grouped (`grouped_insert`), a run in scan order
/// by chunks: the same map, byte for byte, with a sensor or without, with attributes, into an
/// empty map and into one holding some of the voxels already (merged in place) and others not
/// (blocks rebuilt); and the same changed voxels recorded for an update.
#[test]
fn grouped_and_chunked_inserts_build_the_same_map() {
    use crate::scene::{building_scene, SweepScanner};
    let scan =
        SweepScanner::full(Point3::new(1.0, 0.5, 1.5), 400_000, 3).scan(&building_scene(), "s");
    let ordered = scan.cloud.positions;
    let n = ordered.len();
    let colour: Vec<mb_core::Rgb> = (0..n)
        .map(|i| [(i % 251) as u8, (i % 13) as u8, 7])
        .collect();
    let intensity: Vec<f32> = (0..n).map(|i| (i % 1000) as f32 * 0.37).collect();
    // A fixed permutation of the points and their attributes.
    let mut order: Vec<usize> = (0..n).collect();
    let mut rng = mb_core::synth::SplitMix64::new(11);
    for i in (1..n).rev() {
        order.swap(i, (rng.next_u64() % (i as u64 + 1)) as usize);
    }
    let permuted = |pick: &[usize]| -> (Vec<Point3<f64>>, Vec<mb_core::Rgb>, Vec<f32>) {
        (
            pick.iter().map(|&i| ordered[i]).collect(),
            pick.iter().map(|&i| colour[i]).collect(),
            pick.iter().map(|&i| intensity[i]).collect(),
        )
    };
    let all: Vec<usize> = (0..n).collect();
    // A few scattered points into a meshed map: few enough that the change lists are kept.
    let few: Vec<usize> = (0..n).step_by(97).collect();
    let few_shuffled: Vec<usize> = order.iter().copied().filter(|i| i % 97 == 0).collect();
    for sensor in [Some(Point3::new(1.0, 0.5, 1.5)), None] {
        for with_attrs in [false, true] {
            let build = |first: &[usize], then: &[usize]| {
                let mut m = VoxelMap::new(0.1).unwrap();
                let (p, c, it) = permuted(first);
                let attrs = |c, it| PointAttributes {
                    colour: with_attrs.then_some(c),
                    intensity: with_attrs.then_some(it),
                    temperature: None,
                };
                m.insert(&p, sensor, attrs(&c, &it)).unwrap();
                let meshed = m.to_bytes();
                // As after an update: the next changes are recorded.
                let _ = m.take_dirty();
                let (p, c, it) = permuted(then);
                m.insert(&p, sensor, attrs(&c, &it)).unwrap();
                let dirty = m.take_dirty().map(|mut d| {
                    d.sort_unstable();
                    d.dedup();
                    d
                });
                (meshed, m.to_bytes(), dirty)
            };
            let what = format!("sensor {sensor:?}, attributes {with_attrs}");
            let (a, b, dirty) = build(&all[..n / 3], &few);
            let (ga, gb, grouped_dirty) = build(&order, &few_shuffled);
            let (oa, _, _) = build(&all, &few);
            assert!(ga == oa, "{what}: a whole shuffled insert");
            let (_, gb2, _) = build(&all[..n / 3], &few_shuffled);
            assert!(
                gb2 == b,
                "{what}: a shuffled insert into a map holding some of its voxels"
            );
            assert!(a != ga && gb != b);
            if sensor.is_some() {
                // Without a sensor the fallback orientation changes: everything is re-meshed.
                let (d, g) = (dirty.unwrap(), grouped_dirty.unwrap());
                assert!(!d.is_empty(), "{what}");
                assert_eq!(d, g, "{what}");
            }
        }
    }
}

/// A voxel that would reach the count limit in a grouped run keeps its statistics and the
/// insert fails naming it, after the rest is added (as in the chunk path).
#[test]
fn a_grouped_run_refuses_a_count_overflow() {
    use crate::stats::MAX_VOXEL_POINTS;
    let mut m = VoxelMap::new(1.0).unwrap().without_change_tracking();
    let full: Vec<Point3<f64>> = vec![Point3::new(0.5, 0.5, 0.5); MAX_VOXEL_POINTS as usize - 1];
    m.insert(&full, None, PointAttributes::default()).unwrap();
    let before = *m.get(VoxelKey::new(0, 0, 0)).unwrap();
    // A scattered run through the full voxel and 999 others.
    let mut run: Vec<Point3<f64>> = (0..1000)
        .map(|i| Point3::new((i * 37 % 1000 + 1) as f64 * 10.5, (i % 7) as f64 * 9.5, 0.5))
        .collect();
    run[500] = Point3::new(0.25, 0.75, 0.5);
    let e = m
        .insert(&run, None, PointAttributes::default())
        .unwrap_err();
    assert!(
        matches!(e, crate::error::VoxelMapError::CountOverflow(k) if k == VoxelKey::new(0, 0, 0)),
        "{e}"
    );
    assert_eq!(m.get(VoxelKey::new(0, 0, 0)), Some(&before));
    assert_eq!(m.len(), 1 + 999);
}

/// A shuffled insert longer than [`crate::map::GROUPED_RUN`] (grouped in runs of that many)
/// builds the map its pieces of a million points build, and the map of the same points in
/// scan order; a streaming mesher asks for chunks of that size once it has seen them.
#[test]
fn long_grouped_runs_build_the_map_of_short_ones() {
    use crate::map::GROUPED_RUN;
    let n = GROUPED_RUN + 54_321;
    let mut rng = mb_core::synth::SplitMix64::new(5);
    // A floor and a wall, 0.1 m voxels.
    let ordered: Vec<Point3<f64>> = (0..n)
        .map(|i| {
            let (a, b) = ((i % 2048) as f64 * 0.004, (i / 2048) as f64 * 0.004);
            if i % 3 == 0 {
                Point3::new(a, 0.02 * rng.range(-1.0, 1.0), b)
            } else {
                Point3::new(a, b, 0.02 * rng.range(-1.0, 1.0))
            }
        })
        .collect();
    let mut shuffled = ordered.clone();
    for i in (1..n).rev() {
        shuffled.swap(i, (rng.next_u64() % (i as u64 + 1)) as usize);
    }
    let sensor = Some(Point3::new(4.0, 4.0, 3.0));
    let build = |pieces: &[&[Point3<f64>]]| {
        let mut m = VoxelMap::new(0.1).unwrap().without_change_tracking();
        for p in pieces {
            m.insert(p, sensor, PointAttributes::default()).unwrap();
        }
        m.to_bytes()
    };
    let whole = build(&[&shuffled]);
    let pieces: Vec<&[Point3<f64>]> = shuffled.chunks(1 << 20).collect();
    assert!(whole == build(&pieces), "grouped runs of 2^22 and of 2^20");
    assert!(whole == build(&[&ordered]), "shuffled and scan order");

    let factory = crate::VoxelPlanesFactory;
    let settings = mb_core::MesherSettings::new(0.1);
    let mut streaming = mb_core::MesherFactory::create_streaming(&factory, &settings)
        .unwrap()
        .unwrap();
    streaming.begin_scan("s", sensor);
    let chunk = |p: &[Point3<f64>]| mb_core::PointCloud::from_positions(p.to_vec());
    streaming.push(&chunk(&ordered[..100_000])).unwrap();
    assert_eq!(streaming.preferred_chunk_points(), None, "scan order");
    streaming.push(&chunk(&shuffled[..100_000])).unwrap();
    assert_eq!(streaming.preferred_chunk_points(), Some(GROUPED_RUN));
}
