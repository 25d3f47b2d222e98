//! Sufficient statistics: partitions merge to the whole, subtraction, shifts, large offsets.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::needless_range_loop)]

mod common;

use mb_core::synth::SplitMix64;
use mb_voxel_planes::{MeshParams, PointAttributes, VoxelMap, VoxelStats};
use nalgebra::{Point3, Vector3};
use proptest::prelude::*;

fn close(a: &VoxelStats, b: &VoxelStats, tol: f64) -> bool {
    a.n == b.n
        && a.s1
            .iter()
            .zip(&b.s1)
            .all(|(x, y)| (x - y).abs() <= tol * (1.0 + y.abs()))
        && a.s2
            .iter()
            .zip(&b.s2)
            .all(|(x, y)| (x - y).abs() <= tol * (1.0 + y.abs()))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Stats of a set equal the merge of the stats of any partition of it, exactly (rounded
    /// coordinates make every sum exact); subtracting a part gives exactly the stats of the
    /// rest.
    #[test]
    fn partition_merge_subtract(
        pts in prop::collection::vec(prop::array::uniform3(0.0f64..1.0), 1..200),
        labels in prop::collection::vec(0usize..4, 200),
    ) {
        let whole = VoxelStats::from_local_points(&pts);
        let mut parts = vec![Vec::new(); 4];
        for (i, p) in pts.iter().enumerate() {
            parts[labels[i]].push(*p);
        }
        let mut merged = VoxelStats::default();
        for p in &parts {
            merged.merge(&VoxelStats::from_local_points(p));
        }
        prop_assert_eq!(merged, whole);
        let mut rest = whole;
        prop_assert!(rest.subtract(&VoxelStats::from_local_points(&parts[0])));
        let mut expect = VoxelStats::default();
        for p in &parts[1..] {
            expect.merge(&VoxelStats::from_local_points(p));
        }
        prop_assert_eq!(rest, expect);
        // Subtracting more than is held is refused.
        let mut small = VoxelStats::from_local_points(&pts[..1]);
        if pts.len() > 1 {
            prop_assert!(!small.subtract(&whole));
        }
    }

    /// Shifting stats equals recomputing them from shifted points.
    #[test]
    fn shift(pts in prop::collection::vec(prop::array::uniform3(0.0f64..1.0), 1..50),
             o in prop::array::uniform3(-1i32..=1)) {
        let of = o.map(|v| v as f64);
        let moved: Vec<[f64; 3]> = pts.iter().map(|p| [p[0] + of[0], p[1] + of[1], p[2] + of[2]]).collect();
        prop_assert!(close(&VoxelStats::from_local_points(&pts).shifted(of), &VoxelStats::from_local_points(&moved), 1e-12));
    }

    /// The map of all points equals the union of maps of random partitions, whatever the
    /// order of scans: counts and moments exactly (the sensor sums are per insert, so only
    /// their directions agree).
    #[test]
    fn map_partition(seed in any::<u64>(), parts in 1usize..5) {
        let mut rng = SplitMix64::new(seed);
        let pts: Vec<Point3<f64>> = (0..500).map(|_| Point3::new(rng.range(-0.5, 0.5), rng.range(-0.5, 0.5), rng.range(-0.2, 0.2))).collect();
        let mut whole = VoxelMap::new(0.1).unwrap();
        whole.insert(&pts, Some(Point3::new(0.0, 0.0, 3.0)), PointAttributes::default()).unwrap();
        let mut split = VoxelMap::new(0.1).unwrap();
        let mut groups = vec![Vec::new(); parts];
        for p in &pts {
            groups[(rng.next_u64() % parts as u64) as usize].push(*p);
        }
        for g in groups.iter().rev() {
            split.insert(g, Some(Point3::new(0.0, 0.0, 3.0)), PointAttributes::default()).unwrap();
        }
        let a = whole.voxels();
        let b = split.voxels();
        prop_assert_eq!(a.len(), b.len());
        for ((ka, sa), (kb, sb)) in a.iter().zip(&b) {
            prop_assert_eq!(ka, kb);
            prop_assert_eq!((sa.n, sa.s1, sa.s2), (sb.n, sb.s1, sb.s2));
        }
    }
}

/// Normals at a 5·10⁶ m offset equal those at the origin (local-origin accumulation).
#[test]
fn utm_offset_normals() {
    let mut rng = SplitMix64::new(3);
    let (n, u, v) = common::frame(&mut rng);
    let local: Vec<Vector3<f64>> = (0..20000)
        .map(|_| u * rng.range(-1.0, 1.0) + v * rng.range(-1.0, 1.0))
        .collect();
    let params = MeshParams::default();
    let mut normals = Vec::new();
    for base in [
        Point3::new(0.3, 0.2, 0.1),
        Point3::new(5.0e6 + 0.3, 5.0e6 + 0.2, 100.1),
    ] {
        let pts: Vec<Point3<f64>> = local.iter().map(|d| base + d).collect();
        let mut m = VoxelMap::new(0.1).unwrap();
        m.insert(&pts, Some(base + n * 5.0), PointAttributes::default())
            .unwrap();
        let polys = m.mesh(&params).polygons;
        assert!(polys.len() > 300);
        let worst = polys
            .iter()
            .map(|p| p.normal.cross(&n).norm())
            .fold(0.0, f64::max);
        normals.push(worst);
        for p in &polys {
            assert!(p.normal.dot(&n) > 0.0, "oriented towards the sensor");
        }
    }
    // Coordinates are rounded to s/65536 in their voxel (a few points in a corner sliver tilt
    // their plane by up to a milliradian); at 5e6 m the inputs themselves are quantised to
    // ~1e-9 m, which changes nothing at that scale.
    assert!(normals[0] < 5e-3, "origin: {}", normals[0]);
    assert!(normals[1] < 5e-3, "5e6 m: {}", normals[1]);
}
