//! Geometric guarantees of the mesher: noiseless planes, tiling, curved surfaces, degenerate
//! voxels.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::needless_range_loop)]

pub mod common;

use common::{frame, mean_point_to_mesh_brute, mean_point_to_surface};
use mb_core::synth::{self, SplitMix64};
use mb_voxel_planes::{
    Extent, FillStrategy, MeshParams, PlaneSource, PointAttributes, VoxelKey, VoxelMap, WindowMode,
};
use nalgebra::{Point3, Unit, Vector3};

const S: f64 = 0.1;

struct PlaneCase {
    center: Point3<f64>,
    n: Vector3<f64>,
    u: Vector3<f64>,
    v: Vector3<f64>,
    half: f64,
    map: VoxelMap,
}

/// The whole cube's cut (the paper's polygons), which these tests check against the geometry.
fn cube_cut() -> MeshParams {
    MeshParams {
        extent: Extent::Cube,
        ..MeshParams::default()
    }
}

fn plane_case(seed: u64) -> PlaneCase {
    let mut rng = SplitMix64::new(seed);
    let (n, u, v) = frame(&mut rng);
    let center = Point3::new(
        rng.range(-50.0, 50.0),
        rng.range(-50.0, 50.0),
        rng.range(-50.0, 50.0),
    );
    let half = 1.0;
    let mut pts = Vec::new();
    let steps = 200;
    for i in 0..=steps {
        for j in 0..=steps {
            let a = -half + 2.0 * half * (i as f64 + 0.5 * rng.uniform()) / steps as f64;
            let b = -half + 2.0 * half * (j as f64 + 0.5 * rng.uniform()) / steps as f64;
            pts.push(center + u * a + v * b);
        }
    }
    let mut map = VoxelMap::new(S).unwrap();
    map.insert(
        &pts,
        Some(center + n * 4.0 + u * 0.3),
        PointAttributes::default(),
    )
    .unwrap();
    PlaneCase {
        center,
        n,
        u,
        v,
        half,
        map,
    }
}

#[test]
fn noiseless_plane_vertices_on_plane_and_inside_voxel() {
    for seed in 0..6 {
        let c = plane_case(seed);
        for window in [WindowMode::Single, WindowMode::Anchored, WindowMode::Octant] {
            let params = MeshParams {
                window,
                extent: Extent::Cube,
                ..MeshParams::default()
            };
            let polys = c.map.mesh(&params).polygons;
            assert!(polys.len() > 400, "{} polygons", polys.len());
            for p in &polys {
                assert!((3..=6).contains(&p.vertices().len()));
                // Coordinates are rounded to s/65536 inside their voxel, which tilts a plane
                // fitted to three close points of a corner voxel by a few milliradians.
                assert!(
                    p.normal.dot(&c.n) > 1.0 - 1e-5,
                    "normal oriented to the sensor: {} ({} points, {:?})",
                    p.normal.dot(&c.n),
                    p.window_points,
                    p.source
                );
                let lo = p.key.corner_in_world(S);
                for q in p.vertices() {
                    let d = c.n.dot(&(q - c.center));
                    // A plane fitted to four nearly collinear points of a sliver voxel
                    // turns the rounding of coordinates into ~1e-3 s at far vertices.
                    assert!(
                        d.abs() <= 2e-3 * S,
                        "seed {seed} {window:?}: vertex {d} off the plane"
                    );
                    for a in 0..3 {
                        assert!(
                            q[a] >= lo[a] - 1e-9 * S && q[a] <= lo[a] + S + 1e-9 * S,
                            "vertex outside its voxel"
                        );
                    }
                }
                // Winding follows the normal.
                for [a, b, cc] in p.triangles() {
                    assert!((b - a).cross(&(cc - a)).dot(&p.normal) > 0.0);
                }
            }
        }
    }
}

/// Clip a convex 2D polygon by half-planes `α·p ≤ β`; returns the area.
fn clip2_area(poly: &[[f64; 2]], halfplanes: &[([f64; 2], f64)]) -> f64 {
    let mut pts: Vec<[f64; 2]> = poly.to_vec();
    for &(al, be) in halfplanes {
        let f = |p: &[f64; 2]| al[0] * p[0] + al[1] * p[1] - be;
        let mut out = Vec::new();
        for i in 0..pts.len() {
            let p = pts[i];
            let q = pts[(i + 1) % pts.len()];
            let (fp, fq) = (f(&p), f(&q));
            if fp <= 0.0 {
                out.push(p);
            }
            if (fp <= 0.0) != (fq <= 0.0) {
                let t = fp / (fp - fq);
                out.push([p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]);
            }
        }
        pts = out;
        if pts.len() < 3 {
            return 0.0;
        }
    }
    let mut a = 0.0;
    for i in 0..pts.len() {
        let p = pts[i];
        let q = pts[(i + 1) % pts.len()];
        a += p[0] * q[1] - q[0] * p[1];
    }
    0.5 * a.abs()
}

fn square(h: f64) -> Vec<([f64; 2], f64)> {
    vec![
        ([1.0, 0.0], h),
        ([-1.0, 0.0], h),
        ([0.0, 1.0], h),
        ([0.0, -1.0], h),
    ]
}

#[test]
fn noiseless_plane_polygons_tile_without_gap_or_overlap() {
    for seed in 10..14 {
        let c = plane_case(seed);
        let polys = c.map.mesh(&cube_cut()).polygons;
        let to2 = |q: &Point3<f64>| [c.u.dot(&(q - c.center)), c.v.dot(&(q - c.center))];
        let h = c.half - 3.0 * S;
        let sq = square(h);
        let big = [
            [-2.0 * h, -2.0 * h],
            [2.0 * h, -2.0 * h],
            [2.0 * h, 2.0 * h],
            [-2.0 * h, 2.0 * h],
        ];
        // The true cell of a voxel (plane ∩ cube ∩ square), computed independently in plane
        // coordinates as 12 half-planes.
        let true_cell = |k: VoxelKey| {
            let lo = k.corner_in_world(S);
            let mut hp = sq.clone();
            for i in 0..3 {
                let (ui, vi, ci) = (c.u[i], c.v[i], c.center[i]);
                hp.push(([ui, vi], lo[i] + S - ci));
                hp.push(([-ui, -vi], ci - lo[i]));
            }
            clip2_area(&big, &hp)
        };
        let mut area = 0.0;
        let mut covered = 0.0;
        for p in &polys {
            let a = clip2_area(&p.vertices().iter().map(to2).collect::<Vec<_>>(), &sq);
            let t = true_cell(p.key);
            // Within what rounding coordinates to s/65536 moves a plane.
            assert!(
                (a - t).abs() < 1e-3 * S * S,
                "seed {seed}: polygon {:?} area {a} vs cell {t}",
                p.key
            );
            area += a;
        }
        // Covered area: the true cells of every occupied voxel; each must have its polygon.
        let with_poly: std::collections::HashSet<VoxelKey> = polys.iter().map(|p| p.key).collect();
        for (k, _) in c.map.voxels() {
            let t = true_cell(k);
            if t > 0.0 {
                assert!(
                    with_poly.contains(&k),
                    "occupied voxel {k:?} crossing the square has no polygon"
                );
            }
            covered += t;
        }
        assert!(
            (area - covered).abs() < 1e-5 * covered,
            "seed {seed}: {area} vs {covered}"
        );
        assert!(covered > 0.99 * 4.0 * h * h);
        // Every sample point in an occupied voxel lies in exactly one polygon.
        let mut rng = SplitMix64::new(seed);
        for _ in 0..3000 {
            let a = rng.range(-h, h);
            let b = rng.range(-h, h);
            let q = c.center + c.u * a + c.v * b;
            let k = VoxelKey::new(
                (q.x / S).floor() as i32,
                (q.y / S).floor() as i32,
                (q.z / S).floor() as i32,
            );
            if c.map.get(k).is_none() {
                continue;
            }
            let inside = |p: &mb_voxel_planes::Polygon, eps: f64| {
                let v = p.vertices();
                (0..v.len()).all(|i| {
                    (v[(i + 1) % v.len()] - v[i])
                        .cross(&(q - v[i]))
                        .dot(&p.normal)
                        >= eps
                })
            };
            let near: Vec<_> = polys
                .iter()
                .filter(|p| {
                    (p.key.x - k.x).abs() <= 1
                        && (p.key.y - k.y).abs() <= 1
                        && (p.key.z - k.z).abs() <= 1
                })
                .collect();
            let loose = near.iter().filter(|p| inside(p, -1e-6 * S)).count();
            let strict = near.iter().filter(|p| inside(p, 1e-6 * S)).count();
            assert!(loose >= 1, "gap at ({a}, {b})");
            assert!(strict <= 1, "overlap at ({a}, {b})");
        }
    }
}

#[test]
fn sphere_and_cylinder_error_below_five_percent_of_s() {
    let mut rng = SplitMix64::new(42);
    let center = Point3::new(0.37, -0.21, 0.55);
    let sphere = synth::sphere(center, 1.0, 60_000, 0.0, &mut rng);
    let axis = Unit::new_normalize(Vector3::new(0.3, -0.5, 0.8));
    let cyl = synth::cylinder(
        Point3::new(0.1, 0.2, 0.3),
        axis,
        0.6,
        2.0,
        40_000,
        0.0,
        &mut rng,
    );
    for (name, pts) in [("sphere", &sphere), ("cylinder", &cyl)] {
        let mut map = VoxelMap::new(S).unwrap();
        map.insert(pts, None, PointAttributes::default()).unwrap();
        for window in [WindowMode::Single, WindowMode::Anchored, WindowMode::Octant] {
            let params = MeshParams {
                window,
                ..MeshParams::default()
            };
            let polys = map.mesh(&params).polygons;
            let sample: Vec<_> = pts.iter().step_by(4).copied().collect();
            let err = mean_point_to_surface(&sample, &polys, S);
            println!(
                "{name} {window:?}: mean point-to-surface {:.4} s over {} polygons",
                err / S,
                polys.len()
            );
            if window == WindowMode::Octant {
                assert!(err < 0.05 * S, "{name}: {} s", err / S);
            }
        }
    }
    // The neighbourhood shortcut agrees with brute force over the whole mesh.
    let mut map = VoxelMap::new(S).unwrap();
    map.insert(&sphere, None, PointAttributes::default())
        .unwrap();
    let polys = map.mesh(&MeshParams::default());
    let sample: Vec<_> = sphere.iter().step_by(300).copied().collect();
    let a = mean_point_to_surface(&sample, &polys.polygons, S);
    let b = mean_point_to_mesh_brute(&sample, &polys.to_triangle_mesh());
    assert!((a - b).abs() < 1e-12, "{a} vs {b}");
    // Fallback orientation for a closed object without sensor: outward.
    let outward = polys
        .polygons
        .iter()
        .filter(|p| p.normal.dot(&(p.vertices()[0] - center)) > 0.0)
        .count();
    assert!(outward as f64 > 0.99 * polys.polygons.len() as f64);
}

#[test]
fn degenerate_voxels_get_one_sensor_facing_polygon_or_none_without_fill() {
    let o = Point3::new(0.05, 0.05, 5.0);
    let cases: Vec<Vec<Point3<f64>>> = vec![
        vec![Point3::new(0.05, 0.05, 0.05)],
        vec![Point3::new(0.01, 0.02, 0.03), Point3::new(0.07, 0.08, 0.02)],
        (0..20)
            .map(|i| Point3::new(0.01 + 0.004 * i as f64, 0.02 + 0.002 * i as f64, 0.05))
            .collect(),
        vec![Point3::new(0.031, 0.042, 0.053); 50],
        vec![Point3::new(0.0, 0.0, 0.0); 7],
    ];
    for pts in &cases {
        let mut map = VoxelMap::new(S).unwrap();
        map.insert(pts, Some(o), PointAttributes::default())
            .unwrap();
        for window in [WindowMode::Single, WindowMode::Anchored, WindowMode::Octant] {
            for min_points in [0, 1, 3, 4] {
                // The paper's method: no plane, no polygon.
                let paper = MeshParams {
                    window,
                    min_points,
                    fill: FillStrategy::None,
                    ..MeshParams::default()
                };
                let out = map.mesh(&paper);
                assert!(out.polygons.is_empty(), "{pts:?} {window:?}");
                assert!(out.to_triangle_mesh().validate().is_ok());
                // The default fill: one splat through the points, facing the sensor.
                let filled = MeshParams {
                    window,
                    min_points,
                    ..MeshParams::default()
                };
                let out = map.mesh(&filled);
                assert_eq!(out.polygons.len(), 1, "{pts:?} {window:?}");
                let p = &out.polygons[0];
                assert_eq!(p.source, PlaneSource::Splat);
                let c = pts.iter().fold(Vector3::zeros(), |a, q| a + q.coords) / pts.len() as f64;
                assert!(p.normal.dot(&(o.coords - c)) > 0.0, "faces the sensor");
                for q in pts {
                    let d = p.normal.dot(&(q - p.vertices()[0]));
                    assert!(d.abs() < 1e-4 * S, "{pts:?}: point {d} off the splat");
                }
                let m = out.to_triangle_mesh();
                assert!(m.validate().is_ok());
                assert!(m
                    .vertices
                    .iter()
                    .all(|v| v.coords.iter().all(|x| x.is_finite())));
            }
        }
        let st = map.voxels();
        assert!(st
            .iter()
            .all(|(_, s)| s.s1.iter().chain(&s.s2).all(|v| v.is_finite())));
    }
    // Rescue: one lone point next to a dense planar voxel gets that voxel's plane through the
    // octant window: as the window, or as the fill's first step with the single window, but
    // not with neither.
    let mut pts: Vec<Point3<f64>> = (0..100)
        .map(|i| {
            Point3::new(
                0.005 + 0.01 * (i % 10) as f64,
                0.005 + 0.01 * (i / 10) as f64,
                0.05,
            )
        })
        .collect();
    pts.push(Point3::new(0.101, 0.05, 0.05));
    let mut map = VoxelMap::new(S).unwrap();
    map.insert(&pts, Some(o), PointAttributes::default())
        .unwrap();
    let lone = VoxelKey::new(1, 0, 0);
    for (window, fill, source) in [
        (WindowMode::Octant, FillStrategy::None, PlaneSource::Window),
        (WindowMode::Single, FillStrategy::Lod, PlaneSource::Level(0)),
    ] {
        let params = MeshParams {
            window,
            fill,
            ..MeshParams::default()
        };
        let polys = map.mesh(&params).polygons;
        let p = polys
            .iter()
            .find(|p| p.key == lone)
            .expect("the octant window rescues the lone point");
        assert_eq!(p.source, source);
        assert!(p.vertices().iter().all(|q| (q.z - 0.05).abs() < 1e-4 * S));
    }
    let single = map
        .mesh(&MeshParams {
            window: WindowMode::Single,
            fill: FillStrategy::None,
            ..MeshParams::default()
        })
        .polygons;
    assert!(single.iter().all(|p| p.key != lone));
}

#[test]
fn axis_aligned_plane_on_a_voxel_boundary() {
    // z = 0 exactly: every point lies on the bottom face of its voxel; the cut must still be
    // the full face, not empty.
    let pts: Vec<Point3<f64>> = (0..400)
        .map(|i| {
            Point3::new(
                0.0025 + 0.01 * (i % 20) as f64,
                0.0025 + 0.01 * (i / 20) as f64,
                0.0,
            )
        })
        .collect();
    let mut map = VoxelMap::new(S).unwrap();
    map.insert(
        &pts,
        Some(Point3::new(0.1, 0.1, 2.0)),
        PointAttributes::default(),
    )
    .unwrap();
    let polys = map.mesh(&cube_cut()).polygons;
    assert_eq!(polys.len(), 4);
    let area: f64 = polys.iter().map(|p| p.area()).sum();
    assert!((area - 4.0 * S * S).abs() < 1e-15, "{area}");
}

#[test]
fn real_3dtk_sample_meshes_with_small_error() {
    let dir = std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/data/3dtk-sample"
    ));
    let scans = common::load_uos(dir);
    if scans.is_empty() {
        println!("skipped: 3DTK sample not found at {}", dir.display());
        return;
    }
    let mut map = VoxelMap::new(S).unwrap();
    for (p, o) in &scans {
        map.insert(p, Some(*o), PointAttributes::default()).unwrap();
    }
    let polys = map.mesh(&MeshParams::default());
    assert!(polys.to_triangle_mesh().validate().is_ok());
    let sample: Vec<_> = scans
        .iter()
        .flat_map(|(p, _)| p.iter().step_by(50).copied())
        .collect();
    let err = mean_point_to_surface(&sample, &polys.polygons, S);
    println!(
        "3dtk sample: {} voxels, {} polygons, mean error {:.4} s",
        map.len(),
        polys.polygons.len(),
        err / S
    );
    assert!(err < 0.12 * S, "{}", err / S);
    // Orientation: most normals face their sensor side (dot with the direction to the nearest origin).
    let facing = polys
        .polygons
        .iter()
        .filter(|p| {
            let c = p.vertices()[0];
            let o = scans
                .iter()
                .map(|s| s.1)
                .min_by(|a, b| (a - c).norm().total_cmp(&(b - c).norm()))
                .unwrap();
            p.normal.dot(&(o - c)) > 0.0
        })
        .count();
    assert!(
        facing as f64 > 0.9 * polys.polygons.len() as f64,
        "{facing}"
    );
}
