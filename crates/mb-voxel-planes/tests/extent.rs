//! Polygons bounded by their points ([`Extent::Points`]): inside the cube and within the
//! `±k·σ` rectangle of the voxel's own points, the full cross-section for an evenly covered
//! voxel, a patch for a corner, a floor for a lone return; exact under incremental updates,
//! whatever the thread count; and closer to the real points than whole-cube polygons.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use mb_core::synth::SplitMix64;
use mb_voxel_planes::{
    Extent, FillStrategy, IncrementalMap, MeshParams, PlaneSource, PointAttributes, Polygon,
    VoxelKey, VoxelMap, VoxelStats, WindowMode,
};
use nalgebra::{Matrix3, Point3, Vector3};
use proptest::prelude::*;
use rustc_hash::FxHashMap;

const S: f64 = 0.1;

fn map_of(points: &[Point3<f64>], sensor: Option<Point3<f64>>) -> VoxelMap {
    let mut m = VoxelMap::new(S).unwrap();
    m.insert(points, sensor, PointAttributes::default())
        .unwrap();
    m
}

fn params(extent: Extent, fill: FillStrategy) -> MeshParams {
    MeshParams {
        extent,
        fill,
        ..MeshParams::default()
    }
}

/// The in-plane principal axes and half-extents `max(k·σᵢ, floor/√n)` of `st`'s points in the
/// plane of unit normal `n`, computed independently of the library (nalgebra's eigen-solver on
/// the projected covariance `P C P`, voxel units).
fn box_of(st: &VoxelStats, n: &Vector3<f64>, k: f64, floor: f64) -> [(Vector3<f64>, f64); 2] {
    let [xx, xy, xz, yy, yz, zz] = st.covariance().unwrap();
    let c = Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz);
    let p = Matrix3::identity() - n * n.transpose();
    let e = (p * c * p).symmetric_eigen();
    let mut idx = [0usize, 1, 2];
    idx.sort_by(|a, b| e.eigenvalues[*b].total_cmp(&e.eigenvalues[*a]));
    let lo = floor / f64::from(st.n).sqrt();
    [idx[0], idx[1]].map(|i| {
        let axis: Vector3<f64> = e.eigenvectors.column(i).into();
        (axis, (k * e.eigenvalues[i].max(0.0).sqrt()).max(lo))
    })
}

/// Every polygon lies in its cube and, along each in-plane principal axis of its voxel's own
/// points, within the half-extent of the rectangle around their centroid (`extent_sigma`
/// standard deviations for a polygon of its own window, `fill_extent_sigma` for the fill's).
fn check_bounded(map: &VoxelMap, polys: &[Polygon], p: &MeshParams) -> Result<(), String> {
    let stats: FxHashMap<VoxelKey, VoxelStats> = map.voxels().into_iter().collect();
    for poly in polys {
        let st = &stats[&poly.key];
        let corner = poly.key.corner_in_world(S);
        let mean = st.mean().unwrap();
        let centre = Vector3::from(mean.map(|m| m.clamp(1e-6, 1.0 - 1e-6)));
        let k = match poly.source {
            PlaneSource::Window => p.extent_sigma,
            _ => p.fill_extent_sigma,
        };
        let axes = box_of(st, &poly.normal, k, p.extent_floor);
        // Where the two spreads are (nearly) equal the principal axes are not defined: the
        // rectangle is then a square in some orientation, inside the circle of radius √2·h.
        let round = (axes[0].1 - axes[1].1).abs() <= 1e-3 * axes[0].1;
        for v in poly.vertices() {
            let u = (v - corner) / S;
            if (0..3).any(|a| !(-1e-9..=1.0 + 1e-9).contains(&u[a])) {
                return Err(format!("{:?}: vertex {u:?} outside its cube", poly.key));
            }
            let off = u - centre;
            if round {
                let r = std::f64::consts::SQRT_2 * axes[0].1;
                if off.norm() > r + 1e-5 {
                    return Err(format!(
                        "{:?}: vertex {:.4} from the centre, radius {r:.4}",
                        poly.key,
                        off.norm()
                    ));
                }
                continue;
            }
            for (axis, h) in &axes {
                let along = off.dot(axis).abs();
                if along > h + 1e-5 {
                    return Err(format!(
                        "{:?}: vertex {along:.4} along an axis, half-extent {h:.4}",
                        poly.key
                    ));
                }
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]

    /// Bounded polygons stay in their cube and within the ±kσ rectangle, at most one per voxel,
    /// for every fill and window, for several k and floors.
    #[test]
    fn bounded_polygons_lie_in_the_cube_and_the_points_rectangle(
        seed in 0u64..1_000_000,
        n in 1usize..300,
        spread in 0.05f64..2.0,
        k in 1.0f64..3.0,
        fill_k in 0.1f64..3.0,
        floor in 0.005f64..1.0,
    ) {
        let mut rng = SplitMix64::new(seed);
        let pts: Vec<Point3<f64>> = (0..n)
            .map(|_| Point3::new(rng.range(-spread, spread), rng.range(-spread, spread), rng.range(-spread, spread) * 0.3))
            .collect();
        let sensor = (seed % 2 == 0).then(|| Point3::new(0.0, 0.0, 5.0));
        let map = map_of(&pts, sensor);
        for fill in [FillStrategy::None, FillStrategy::LodSplat] {
            for window in [WindowMode::Single, WindowMode::Octant] {
                let p = MeshParams { window, extent_sigma: k, fill_extent_sigma: fill_k, extent_floor: floor, ..params(Extent::Points, fill) };
                let polys = map.mesh(&p);
                let keys: Vec<VoxelKey> = polys.polygons.iter().map(|q| q.key).collect();
                prop_assert!(keys.windows(2).all(|w| w[0] < w[1]), "one per voxel, sorted");
                prop_assert!(polys.to_triangle_mesh().validate().is_ok());
                if let Err(e) = check_bounded(&map, &polys.polygons, &p) {
                    return Err(TestCaseError::fail(e));
                }
            }
        }
    }
}

/// Total polygon area of the mesh of `pts` under `p`.
fn area(pts: &[Point3<f64>], p: &MeshParams) -> f64 {
    map_of(pts, Some(Point3::new(0.3, 0.3, 5.0)))
        .mesh(p)
        .polygons
        .iter()
        .map(Polygon::area)
        .sum()
}

#[test]
fn an_evenly_covered_plane_keeps_its_whole_cross_section() {
    // A dense grid over a tilted plane: every voxel's points fill its cross-section, and
    // ±√3σ reproduces it (the grid is offset by half a step, so each voxel holds a centred
    // 30×30 grid whose ±√3σ is the cross-section within 0.1 %).
    let mut pts = Vec::new();
    let m = 300;
    for i in 0..m {
        for j in 0..m {
            let (x, y) = ((i as f64 + 0.5) / m as f64, (j as f64 + 0.5) / m as f64);
            pts.push(Point3::new(x, y, 0.0512 + 0.1 * x));
        }
    }
    let full = area(&pts, &params(Extent::Cube, FillStrategy::LodSplat));
    let bounded = area(&pts, &params(Extent::Points, FillStrategy::LodSplat));
    assert!(bounded <= full + 1e-12);
    assert!(bounded > 0.97 * full, "{bounded} of {full}");
}

#[test]
fn a_corner_patch_gets_a_polygon_of_its_size() {
    // Points over the quarter [0, 0.5)² of one voxel's horizontal cross-section.
    let mut pts = Vec::new();
    for i in 0..20 {
        for j in 0..20 {
            pts.push(Point3::new(
                0.0025 + 0.0025 * i as f64,
                0.0025 + 0.0025 * j as f64,
                0.05,
            ));
        }
    }
    let full = area(&pts, &params(Extent::Cube, FillStrategy::LodSplat));
    let bounded = area(&pts, &params(Extent::Points, FillStrategy::LodSplat));
    assert!((full - S * S).abs() < 1e-12, "{full}");
    // The patch spans 0.0025..0.05 on each axis: 0.0475² plus the grid's half step around it.
    assert!(
        (bounded - 0.05 * 0.05).abs() < 0.15 * 0.05 * 0.05,
        "{bounded} against {}",
        0.05 * 0.05
    );
}

#[test]
fn a_lone_return_gets_a_polygon_of_the_floor_size() {
    let p = params(Extent::Points, FillStrategy::LodSplat);
    let a = area(&[Point3::new(0.55, 0.55, 0.55)], &p);
    let side = 2.0 * p.extent_floor * S;
    assert!(
        (a - side * side).abs() < 1e-12,
        "{a} against {}",
        side * side
    );
    let none = area(
        &[Point3::new(0.55, 0.55, 0.55)],
        &params(Extent::Points, FillStrategy::None),
    );
    assert_eq!(none, 0.0);
}

/// Scans of a bumpy ground with poles and scattered returns, seeded.
fn scans(count: usize, points: usize) -> Vec<(Vec<Point3<f64>>, Point3<f64>)> {
    let mut rng = SplitMix64::new(29);
    (0..count)
        .map(|i| {
            let origin = Point3::new(i as f64 * 0.7, 0.0, 1.5);
            let pts = (0..points)
                .map(|j| {
                    let (x, y) = (rng.range(-3.0, 3.0) + origin.x, rng.range(-3.0, 3.0));
                    match j % 10 {
                        0 => Point3::new(x, y, rng.range(0.0, 2.0)),
                        1 => Point3::new(
                            origin.x + 1.0,
                            0.5 + rng.range(0.0, 0.05),
                            rng.range(0.0, 2.0),
                        ),
                        _ => Point3::new(x, y, 0.1 * (x * 1.3).sin() + rng.range(-0.01, 0.01)),
                    }
                })
                .collect();
            (pts, origin)
        })
        .collect()
}

#[test]
fn incremental_updates_equal_the_batch_mesh_with_bounded_polygons() {
    let scans = scans(6, 4000);
    for fill in [FillStrategy::None, FillStrategy::LodSplat] {
        let p = params(Extent::Points, fill);
        let mut inc = IncrementalMap::with_voxel_size(S).unwrap();
        let mut kept = Vec::new();
        for (i, (pts, o)) in scans.iter().enumerate() {
            kept.push(
                inc.insert_kept(pts, Some(*o), PointAttributes::default())
                    .unwrap(),
            );
            inc.update(&p);
            if i == 3 {
                inc.remove_contribution(&kept[1]).unwrap();
                inc.update(&p);
            }
        }
        let mut batch = VoxelMap::new(S).unwrap();
        for (i, (pts, o)) in scans.iter().enumerate() {
            if i != 1 {
                batch
                    .insert(pts, Some(*o), PointAttributes::default())
                    .unwrap();
            }
        }
        assert_eq!(
            inc.polygons().polygons,
            batch.mesh(&p).polygons,
            "fill {fill:?}"
        );
    }
}

#[test]
fn bounded_polygons_do_not_depend_on_the_thread_count() {
    let scans = scans(3, 20_000);
    let mut map = VoxelMap::new(S).unwrap();
    for (pts, o) in &scans {
        map.insert(pts, Some(*o), PointAttributes::default())
            .unwrap();
    }
    let p = params(Extent::Points, FillStrategy::LodSplat);
    let mesh_on = |t: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build()
            .unwrap()
            .install(|| map.mesh(&p))
    };
    let one = mesh_on(1);
    assert_eq!(one, mesh_on(2));
    assert_eq!(one, mesh_on(4));
}

/// Mean distance from area-uniform samples of the polygons (a seeded `per_m2` per m²) to the
/// nearest input point, through a hash grid of cell `S` (samples with no point within `S`
/// count as `S`).
fn mesh_to_points(polys: &[Polygon], pts: &[Point3<f64>], per_m2: f64) -> f64 {
    let cell = |p: &Point3<f64>| (p / S).map(|c| c.floor() as i32);
    let mut grid: FxHashMap<[i32; 3], Vec<Point3<f64>>> = FxHashMap::default();
    for p in pts {
        let c = cell(p);
        grid.entry([c.x, c.y, c.z]).or_default().push(*p);
    }
    let mut rng = SplitMix64::new(7);
    let (mut sum, mut count) = (0.0, 0usize);
    for poly in polys {
        for [a, b, c] in poly.triangles() {
            let area = 0.5 * (b - a).cross(&(c - a)).norm();
            let n = (area * per_m2 + rng.range(0.0, 1.0)).floor() as usize;
            for _ in 0..n {
                let (mut u, mut v) = (rng.range(0.0, 1.0), rng.range(0.0, 1.0));
                if u + v > 1.0 {
                    (u, v) = (1.0 - u, 1.0 - v);
                }
                let q = a + (b - a) * u + (c - a) * v;
                let k = cell(&q);
                let mut best = S;
                for o in 0..27 {
                    let key = [k.x + o / 9 - 1, k.y + (o / 3) % 3 - 1, k.z + o % 3 - 1];
                    for p in grid.get(&key).into_iter().flatten() {
                        best = best.min((p - q).norm());
                    }
                }
                sum += best;
                count += 1;
            }
        }
    }
    sum / count.max(1) as f64
}

#[test]
fn real_3dtk_sample_bounded_polygons_stay_near_the_points() {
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
    let points: Vec<Point3<f64>> = scans.iter().flat_map(|(p, _)| p.iter().copied()).collect();
    let sample: Vec<Point3<f64>> = points.iter().step_by(50).copied().collect();
    let bounded_p = params(Extent::Points, FillStrategy::LodSplat);
    let bounded = map.mesh(&bounded_p);
    let whole = map.mesh(&params(Extent::Cube, FillStrategy::LodSplat));
    let none = map.mesh(&params(Extent::Cube, FillStrategy::None));
    assert_eq!(bounded.polygons.len(), whole.polygons.len());
    check_bounded(&map, &bounded.polygons, &bounded_p).unwrap();
    let p2s = common::mean_point_to_surface(&sample, &bounded.polygons, S);
    let reverse = |polys: &[Polygon]| mesh_to_points(polys, &points, 2e4);
    let (rb, rw, rn) = (
        reverse(&bounded.polygons),
        reverse(&whole.polygons),
        reverse(&none.polygons),
    );
    println!(
        "3dtk sample at {S} m: p2s {:.4} s; mesh to points {:.4} s bounded, {:.4} s whole cubes, {:.4} s fill none",
        p2s / S,
        rb / S,
        rw / S,
        rn / S
    );
    assert!(p2s < 0.12 * S, "{}", p2s / S);
    assert!(rb < rw, "bounded {rb} against whole cubes {rw}");
    assert!(rb <= rn, "bounded {rb} against fill none {rn}");
}
