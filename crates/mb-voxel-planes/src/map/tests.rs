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
