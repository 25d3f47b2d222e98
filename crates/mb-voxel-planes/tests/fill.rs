//! The fill: every occupied voxel gets at most one polygon, and with `lod+splat` exactly one,
//! near its points, on the configurations real scans produce (LiDAR rings, two-point voxels,
//! depth-camera quantisation steps, thin poles, vegetation, sparse far range); and the exact
//! statistics behind it (merge, kept contributions, point order).
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use std::collections::HashMap;

use mb_core::synth::SplitMix64;
use mb_core::MesherFactory;
use mb_voxel_planes::{
    FillStrategy, MeshParams, PlanarityClass, PlaneSource, PointAttributes, Polygon, VoxelKey,
    VoxelMap, VoxelPolygons, WindowMode,
};
use nalgebra::{Point3, Vector3};
use proptest::prelude::*;

const S: f64 = 0.1;

fn map_of(points: &[Point3<f64>], sensor: Option<Point3<f64>>) -> VoxelMap {
    let mut m = VoxelMap::new(S).unwrap();
    m.insert(points, sensor, PointAttributes::default())
        .unwrap();
    m
}

/// Distance from `p` to the polygon's plane.
fn plane_distance(poly: &Polygon, p: &Point3<f64>) -> f64 {
    poly.normal.dot(&(p - poly.vertices()[0])).abs()
}

/// Every occupied voxel has exactly one polygon, in its own voxel.
fn one_polygon_per_voxel(map: &VoxelMap, polys: &VoxelPolygons) {
    let keys: Vec<VoxelKey> = polys.polygons.iter().map(|p| p.key).collect();
    let occupied: Vec<VoxelKey> = map.voxels().into_iter().map(|(k, _)| k).collect();
    assert_eq!(keys, occupied, "not one polygon per occupied voxel");
    for p in &polys.polygons {
        let lo = p.key.corner_in_world(S);
        for v in p.vertices() {
            for a in 0..3 {
                assert!(v[a] >= lo[a] - 1e-9 && v[a] <= lo[a] + S + 1e-9);
            }
        }
    }
}

#[test]
fn lidar_ring_far_from_anything_gets_a_polygon_containing_the_ring() {
    // A stretch of a ring 40 m out, seen from a sensor 1.7 m above the ground: one line of
    // points per voxel (a chord of the ring there is straight to 3e-5 m), no second ring
    // within reach.
    let sensor = Point3::new(0.0, 0.0, 1.7);
    let pts: Vec<Point3<f64>> = (0..400)
        .map(|i| Point3::new(40.0, -1.0 + i as f64 * 0.012, 0.013 + i as f64 * 1e-4))
        .collect();
    let map = map_of(&pts, Some(sensor));
    let paper = map.mesh(&MeshParams {
        fill: FillStrategy::None,
        ..MeshParams::default()
    });
    assert!(
        paper.polygons.is_empty(),
        "the paper's method leaves rings empty"
    );
    let polys = map.mesh(&MeshParams::default());
    one_polygon_per_voxel(&map, &polys);
    let by_key: HashMap<VoxelKey, &Polygon> = polys.polygons.iter().map(|p| (p.key, p)).collect();
    for p in &pts {
        let poly = by_key[&map.key_of(p)];
        assert_eq!(poly.source, PlaneSource::Splat);
        // The ring segment lies in the polygon's plane (to the arc's sagitta in a voxel).
        assert!(
            plane_distance(poly, p) < 1e-3 * S,
            "{}",
            plane_distance(poly, p)
        );
        assert!(poly.normal.dot(&(sensor - p)) > 0.0, "faces the sensor");
    }
}

#[test]
fn rings_two_voxels_apart_get_the_ground_plane_from_a_coarser_level() {
    // Rings 0.25 m apart on a ground plane z = 0.02 x: no voxel (0.1 m) nor octant window
    // holds two rings, the 4s level does.
    let sensor = Point3::new(-30.0, 0.3, 1.7);
    let mut pts = Vec::new();
    for ring in 0..8 {
        let x = 0.01 + 0.25 * ring as f64;
        for i in 0..200 {
            let y = -0.5 + 0.005 * i as f64;
            pts.push(Point3::new(x, y, 0.013 + 0.02 * x));
        }
    }
    let map = map_of(&pts, Some(sensor));
    let polys = map.mesh(&MeshParams::default());
    one_polygon_per_voxel(&map, &polys);
    let truth = Vector3::new(-0.02, 0.0, 1.0).normalize();
    let mut levels = 0;
    for poly in &polys.polygons {
        if let PlaneSource::Level(l) = poly.source {
            levels += usize::from(l >= 1);
            assert!(poly.normal.dot(&truth) > 0.99, "{:?}", poly.normal);
        }
    }
    assert!(
        levels * 2 > polys.polygons.len(),
        "{levels} of {}",
        polys.polygons.len()
    );
    for p in &pts {
        let poly = polys
            .polygons
            .iter()
            .find(|q| q.key == map.key_of(p))
            .unwrap();
        assert!(plane_distance(poly, p) < 1e-3 * S);
    }
}

#[test]
fn two_point_voxels_get_a_polygon_through_both_points() {
    let mut rng = SplitMix64::new(4);
    let sensor = Point3::new(0.0, 0.0, 10.0);
    for _ in 0..200 {
        let k = [
            rng.range(-50.0, 50.0),
            rng.range(-50.0, 50.0),
            rng.range(-5.0, 5.0),
        ]
        .map(|v| (v / S).floor() * S);
        let a = Point3::new(
            k[0] + rng.range(0.0, S),
            k[1] + rng.range(0.0, S),
            k[2] + rng.range(0.0, S),
        );
        let b = Point3::new(
            k[0] + rng.range(0.0, S),
            k[1] + rng.range(0.0, S),
            k[2] + rng.range(0.0, S),
        );
        let map = map_of(&[a, b], Some(sensor));
        let polys = map.mesh(&MeshParams::default());
        assert_eq!(polys.polygons.len(), 1);
        let poly = &polys.polygons[0];
        assert_eq!(poly.source, PlaneSource::Splat);
        assert_eq!(poly.class, PlanarityClass::Linear);
        for p in [a, b] {
            assert!(
                plane_distance(poly, &p) < 1e-4 * S,
                "{}",
                plane_distance(poly, &p) / S
            );
        }
        assert!(poly.normal.dot(&(sensor - a)) > 0.0);
    }
}

#[test]
fn depth_quantisation_steps_give_a_plane_parallel_to_the_steps() {
    // A depth camera's points on parallel layers 4 mm apart (its depth steps), in a wall at
    // 2 m seen head on, voxels of 5 cm.
    let s = 0.05;
    let sensor = Point3::new(0.0, 0.0, 2.0);
    let mut rng = SplitMix64::new(9);
    let pts: Vec<Point3<f64>> = (0..20_000)
        .map(|_| {
            let (x, y) = (rng.range(-0.3, 0.3), rng.range(-0.3, 0.3));
            let z = 0.004 * ((rng.range(-1.0, 1.0) * 2.0).round());
            Point3::new(x, y, z)
        })
        .collect();
    let mut map = VoxelMap::new(s).unwrap();
    map.insert(&pts, Some(sensor), PointAttributes::default())
        .unwrap();
    let polys = map.mesh(&MeshParams::default());
    assert_eq!(polys.polygons.len(), map.len());
    for poly in &polys.polygons {
        // ~70 points a voxel on 2-3 layers: sampling tilts a plane by a degree or two.
        assert!(poly.normal.z > 0.99, "{:?}", poly.normal);
    }
    // Each point is within a step of its polygon.
    let by_key: HashMap<VoxelKey, &Polygon> = polys.polygons.iter().map(|p| (p.key, p)).collect();
    for p in pts.iter().step_by(7) {
        let k = map.key_of(p);
        assert!(
            plane_distance(by_key[&k], p) <= 0.0081,
            "{}",
            plane_distance(by_key[&k], p)
        );
    }
}

#[test]
fn thin_pole_is_covered_voxel_by_voxel() {
    // A 2 cm pole (radius well under the voxel) scanned from one side, 3 m high.
    let sensor = Point3::new(5.0, 0.0, 1.5);
    let mut pts = Vec::new();
    for i in 0..3000 {
        let z = i as f64 * 0.001;
        for j in 0..7 {
            let a = std::f64::consts::PI * (j as f64 / 6.0 - 0.5);
            pts.push(Point3::new(0.03 + 0.01 * a.cos(), 0.04 + 0.01 * a.sin(), z));
        }
    }
    let map = map_of(&pts, Some(sensor));
    let polys = map.mesh(&MeshParams::default());
    one_polygon_per_voxel(&map, &polys);
    let mean = common::mean_point_to_surface(&pts, &polys.polygons, S);
    // The arc of a half cylinder of radius 0.1 s lies within 0.05 s of a plane.
    assert!(mean < 0.05 * S, "{mean}");
    for poly in &polys.polygons {
        assert!(poly.normal.x > 0.0, "faces the sensor");
    }
}

#[test]
fn vegetation_gets_a_polygon_per_voxel_with_its_planarity_recorded() {
    // A bush: points scattered through a 0.6 m ball.
    let mut rng = SplitMix64::new(17);
    let pts: Vec<Point3<f64>> = (0..6000)
        .map(|_| {
            let v = rng.unit_vector() * rng.uniform().cbrt() * 0.3;
            Point3::new(1.0 + v.x, 1.0 + v.y, 0.5 + v.z)
        })
        .collect();
    let map = map_of(&pts, Some(Point3::new(5.0, 1.0, 1.5)));
    let polys = map.mesh(&MeshParams::default());
    one_polygon_per_voxel(&map, &polys);
    let mesh = polys.to_triangle_mesh();
    let planarity = mesh.face_scalar("planarity").unwrap();
    assert_eq!(planarity.len(), mesh.triangle_count());
    let scattered = polys
        .polygons
        .iter()
        .filter(|p| p.class != PlanarityClass::Planar)
        .count();
    assert!(scattered * 2 > polys.polygons.len(), "a bush is not planar");
    assert!(planarity.iter().all(|v| (0.0..=1.0).contains(v)));
    let source = mesh.face_scalar("plane_source").unwrap();
    assert_eq!(source.len(), mesh.triangle_count());
    // Skipping non-planar voxels skips the fill's too.
    let skipped = map.mesh(&MeshParams {
        skip_nonplanar: true,
        ..MeshParams::default()
    });
    assert!(skipped
        .polygons
        .iter()
        .all(|p| p.class == PlanarityClass::Planar));
}

#[test]
fn sparse_far_range_and_isolated_returns_are_all_represented() {
    // A wall at 60 m with one return every 0.17 m, plus isolated returns in the air.
    let sensor = Point3::new(0.0, 0.0, 1.5);
    let mut rng = SplitMix64::new(23);
    let mut pts = Vec::new();
    for i in 0..60 {
        for j in 0..30 {
            pts.push(Point3::new(
                60.0 + rng.range(-0.01, 0.01),
                -5.0 + 0.17 * i as f64,
                0.17 * j as f64,
            ));
        }
    }
    for _ in 0..40 {
        pts.push(Point3::new(
            rng.range(5.0, 50.0),
            rng.range(-20.0, 20.0),
            rng.range(2.0, 20.0),
        ));
    }
    let map = map_of(&pts, Some(sensor));
    for fill in [FillStrategy::Lod, FillStrategy::LodSplat] {
        let polys = map.mesh(&MeshParams {
            fill,
            ..MeshParams::default()
        });
        let covered: std::collections::HashSet<VoxelKey> =
            polys.polygons.iter().map(|p| p.key).collect();
        let missing = pts
            .iter()
            .filter(|p| !covered.contains(&map.key_of(p)))
            .count();
        match fill {
            FillStrategy::LodSplat => assert_eq!(missing, 0),
            _ => assert_eq!(missing, 40, "only the isolated returns lack a plane"),
        }
    }
    let polys = map.mesh(&MeshParams::default());
    let mean = common::mean_point_to_surface(&pts, &polys.polygons, S);
    assert!(mean < 0.05 * S, "{mean}");
}

#[test]
fn polygon_at_equals_the_batch_mesh_with_the_fill() {
    let mut rng = SplitMix64::new(31);
    let pts: Vec<Point3<f64>> = (0..3000)
        .map(|_| {
            Point3::new(
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
                rng.range(-0.2, 0.2),
            )
        })
        .collect();
    let map = map_of(&pts, Some(Point3::new(0.0, 0.0, 3.0)));
    for window in [WindowMode::Single, WindowMode::Octant] {
        let params = MeshParams {
            window,
            ..MeshParams::default()
        };
        let polys = map.mesh(&params).polygons;
        for p in &polys {
            assert_eq!(map.polygon_at(p.key, &params).as_ref(), Some(p));
        }
    }
}

#[test]
fn merging_parts_equals_one_ingest_byte_for_byte() {
    let mut rng = SplitMix64::new(41);
    type ScanPoints = (Vec<Point3<f64>>, Option<Point3<f64>>);
    let scans: Vec<ScanPoints> = (0..6)
        .map(|i| {
            let pts = (0..20_000)
                .map(|_| {
                    Point3::new(
                        rng.range(-2.0, 2.0),
                        rng.range(-2.0, 2.0),
                        rng.range(-0.1, 0.1) + 0.1 * i as f64,
                    )
                })
                .collect();
            let sensor = (i % 3 != 0).then(|| Point3::new(i as f64, 0.0, 3.0));
            (pts, sensor)
        })
        .collect();
    let mut whole = VoxelMap::new(S).unwrap();
    for (p, o) in &scans {
        whole.insert(p, *o, PointAttributes::default()).unwrap();
    }
    // Parts built apart (in any order), merged in another order.
    let part = |idx: &[usize]| {
        let mut m = VoxelMap::new(S).unwrap();
        for &i in idx {
            m.insert(&scans[i].0, scans[i].1, PointAttributes::default())
                .unwrap();
        }
        m
    };
    let mut merged = part(&[4, 1]);
    merged.merge(&part(&[5, 0, 3])).unwrap();
    merged.merge(&part(&[2])).unwrap();
    assert_eq!(merged.to_bytes(), whole.to_bytes());
    let params = MeshParams::default();
    assert_eq!(merged.mesh(&params), whole.mesh(&params));
    // A different voxel size is refused and changes nothing.
    let before = merged.to_bytes();
    assert!(merged.merge(&VoxelMap::new(2.0 * S).unwrap()).is_err());
    assert_eq!(merged.to_bytes(), before);
}

#[test]
fn a_kept_contribution_removes_exactly_what_it_added() {
    let mut rng = SplitMix64::new(43);
    // About 100 points per voxel, as a scan near its sensor.
    let cloud = |rng: &mut SplitMix64| -> Vec<Point3<f64>> {
        (0..30_000)
            .map(|_| {
                Point3::new(
                    rng.range(-0.6, 0.6),
                    rng.range(-0.6, 0.6),
                    rng.range(-0.05, 0.05),
                )
            })
            .collect()
    };
    let (a, b) = (cloud(&mut rng), cloud(&mut rng));
    let mut only_a = VoxelMap::new(S).unwrap();
    only_a
        .insert(
            &a,
            Some(Point3::new(0.0, 0.0, 5.0)),
            PointAttributes::default(),
        )
        .unwrap();
    let mut map = only_a.clone();
    let kept = map
        .insert_kept(&b, None, PointAttributes::default())
        .unwrap();
    assert_eq!(kept.point_count(), b.len() as u64);
    assert!(
        kept.heap_bytes() < b.len() * 24,
        "{} bytes kept for {} points ({} entries)",
        kept.heap_bytes(),
        b.len(),
        kept.entry_count()
    );
    map.remove_contribution(&kept).unwrap();
    assert_eq!(
        map.to_bytes(),
        only_a.to_bytes(),
        "not exactly the map before"
    );
}

#[test]
fn point_order_and_batching_do_not_change_the_map() {
    // Exact sums: any order of the points in a chunk, and inserting a scan in runs of
    // 32,768 points, give the same bytes.
    let mut rng = SplitMix64::new(47);
    let pts: Vec<Point3<f64>> = (0..100_000)
        .map(|_| {
            Point3::new(
                rng.range(-4.0, 4.0),
                rng.range(-4.0, 4.0),
                rng.range(-0.2, 0.2),
            )
        })
        .collect();
    let sensor = Some(Point3::new(0.0, 0.0, 4.0));
    let reference = map_of(&pts, sensor).to_bytes();
    let mut shuffled = pts.clone();
    for chunk in shuffled.chunks_mut(1 << 15) {
        chunk.reverse();
        chunk.sort_by(|p, q| p.x.total_cmp(&q.x));
    }
    assert_eq!(map_of(&shuffled, sensor).to_bytes(), reference);
    let mut runs = VoxelMap::new(S).unwrap();
    for run in pts.chunks(1 << 16) {
        runs.insert(run, sensor, PointAttributes::default())
            .unwrap();
    }
    assert_eq!(runs.to_bytes(), reference);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// With `lod+splat`, every occupied voxel of any cloud gets exactly one polygon, inside
    /// it; with `lod` and `none`, at most one.
    #[test]
    fn every_voxel_gets_at_most_one_polygon(seed in 0u64..1_000_000, n in 1usize..400, spread in 0.05f64..3.0) {
        let mut rng = SplitMix64::new(seed);
        let pts: Vec<Point3<f64>> = (0..n)
            .map(|_| Point3::new(rng.range(-spread, spread), rng.range(-spread, spread), rng.range(-spread, spread) * 0.2))
            .collect();
        let sensor = (seed % 2 == 0).then(|| Point3::new(0.0, 0.0, 5.0));
        let map = map_of(&pts, sensor);
        for fill in [FillStrategy::None, FillStrategy::Lod, FillStrategy::LodSplat] {
            for window in [WindowMode::Single, WindowMode::Octant] {
                let polys = map.mesh(&MeshParams { fill, window, ..MeshParams::default() });
                let keys: Vec<VoxelKey> = polys.polygons.iter().map(|p| p.key).collect();
                prop_assert!(keys.windows(2).all(|w| w[0] < w[1]), "one per voxel, sorted");
                if fill == FillStrategy::LodSplat {
                    prop_assert_eq!(keys.len(), map.len());
                }
                prop_assert!(polys.to_triangle_mesh().validate().is_ok());
            }
        }
    }
}

#[test]
fn far_from_the_origin_no_triangle_is_degenerate() {
    // Three coincident points and two on a line, 1e6 m from the origin (the case the
    // degenerate-cloud property test shrank to): the fill's planes contain the line, and cut
    // points a hair apart in the voxel round to the same world coordinates; no triangle of the
    // mesh may have zero area.
    let pts = [
        [1e6, 1e6, -0.0],
        [1e6, 1e6, -0.0],
        [1e6, 1e6, -0.0],
        [1000000.2926568629, 1000000.5853137258, -0.2926568628618116],
        [1000000.2904562884, 1000000.5809125766, -0.29045628834304005],
    ]
    .map(Point3::from);
    let ensemble = mb_core::synth::ensemble(pts.to_vec(), Some(Point3::new(0.0, 0.0, 10.0)));
    let mesh = mb_voxel_planes::VoxelPlanesFactory
        .create(&mb_core::MesherSettings::new(0.05))
        .unwrap()
        .mesh(&ensemble)
        .unwrap()
        .mesh;
    assert!(mesh.triangle_count() > 0);
    for t in 0..mesh.triangles.len() {
        let a = mesh.triangle_area(t);
        assert!(a > 0.0, "triangle {t} has area {a}");
    }
}
