#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Geometric invariants, PCL-like behaviour, determinism and degenerate inputs.

#[path = "../examples/common/check.rs"]
mod check;

use std::collections::{HashMap, HashSet};

use mb_core::{
    synth, Ensemble, MeshError, Mesher, MesherFactory, MesherSettings, PointCloud, Scan,
};
use mb_greedy_projection::{
    front, knn, normals, GreedyProjection, GreedyProjectionFactory, GreedyProjectionParams,
};
use nalgebra::{Point3, Vector3};

fn plane_points(seed: u64, spacing: f64, size: f64, jitter: f64) -> Vec<Point3<f64>> {
    let mut rng = synth::SplitMix64::new(seed);
    synth::PlanePatch {
        center: Point3::new(0.3, -0.2, 1.5),
        normal: Vector3::z_axis(),
        size,
        spacing,
        jitter,
        noise: 0.0,
    }
    .sample(&mut rng)
}

fn mesher(radius: f64) -> GreedyProjection {
    GreedyProjection::new(GreedyProjectionParams {
        search_radius: radius,
        ..GreedyProjectionParams::default()
    })
    .unwrap()
}

/// Strict 2-D overlap of two triangles' interiors (separating axis test with a tolerance).
fn interiors_overlap(a: &[[f64; 2]; 3], b: &[[f64; 2]; 3], eps: f64) -> bool {
    for tri in [a, b] {
        for i in 0..3 {
            let (p, q) = (tri[i], tri[(i + 1) % 3]);
            let axis = [q[1] - p[1], p[0] - q[0]];
            let proj = |t: &[[f64; 2]; 3]| {
                let v: Vec<f64> = t.iter().map(|x| x[0] * axis[0] + x[1] * axis[1]).collect();
                (
                    v.iter().cloned().fold(f64::MAX, f64::min),
                    v.iter().cloned().fold(f64::MIN, f64::max),
                )
            };
            let ((a0, a1), (b0, b1)) = (proj(a), proj(b));
            let len = (axis[0] * axis[0] + axis[1] * axis[1]).sqrt();
            if a1 <= b0 + eps * len || b1 <= a0 + eps * len {
                return false;
            }
        }
    }
    true
}

/// Pairs of triangles (projected to xy) whose interiors overlap, via a bucket grid.
fn overlapping_pairs(v: &[Point3<f64>], t: &[[u32; 3]], cell: f64) -> usize {
    let tri2: Vec<[[f64; 2]; 3]> = t
        .iter()
        .map(|x| x.map(|i| [v[i as usize].x, v[i as usize].y]))
        .collect();
    let mut grid: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
    for (k, tr) in tri2.iter().enumerate() {
        let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
        for p in tr {
            x0 = x0.min(p[0]);
            y0 = y0.min(p[1]);
            x1 = x1.max(p[0]);
            y1 = y1.max(p[1]);
        }
        for gx in (x0 / cell).floor() as i64..=(x1 / cell).floor() as i64 {
            for gy in (y0 / cell).floor() as i64..=(y1 / cell).floor() as i64 {
                grid.entry((gx, gy)).or_default().push(k);
            }
        }
    }
    let mut pairs = HashSet::new();
    for list in grid.values() {
        for (i, &a) in list.iter().enumerate() {
            for &b in &list[i + 1..] {
                if !pairs.contains(&(a.min(b), a.max(b)))
                    && interiors_overlap(&tri2[a], &tri2[b], 1e-9)
                {
                    pairs.insert((a.min(b), a.max(b)));
                }
            }
        }
    }
    pairs.len()
}

fn hull_area(pts: &[[f64; 2]]) -> f64 {
    let mut p = pts.to_vec();
    p.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut h: Vec<[f64; 2]> = Vec::new();
    for pass in 0..2 {
        let start = h.len();
        let iter: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in iter {
            while h.len() >= start + 2 && cross(h[h.len() - 2], h[h.len() - 1], q) <= 0.0 {
                h.pop();
            }
            h.push(q);
        }
        h.pop();
    }
    let n = h.len();
    (0..n)
        .map(|i| cross([0.0, 0.0], h[i], h[(i + 1) % n]))
        .sum::<f64>()
        / 2.0
}

#[test]
fn jittered_plane_is_a_clean_two_triangles_per_point_sheet() {
    let spacing = 0.02;
    let pts = plane_points(11, spacing, 1.0, 0.5);
    let n = pts.len();
    let radius = 3.0 * spacing;
    let input = synth::ensemble(pts.clone(), Some(Point3::new(0.0, 0.0, 4.0)));
    let out = mesher(radius).mesh(&input).unwrap();
    let m = &out.mesh;
    assert!(m.validate().is_ok());
    assert_eq!(
        m.vertices, pts,
        "every input point is a vertex, in input order"
    );
    let per_point = m.triangle_count() as f64 / n as f64;
    assert!(
        (1.9..=2.0).contains(&per_point),
        "triangles per point {per_point}"
    );

    let s = check::stats(&m.vertices, &m.triangles, radius, 10.0, 120.0);
    assert_eq!(s.duplicates, 0);
    assert_eq!(s.nonmanifold_edges, 0);
    assert_eq!(s.folded_pairs, 0);
    assert_eq!(s.edges_over, 0, "longest edge {}", s.longest_edge);
    assert_eq!(
        overlapping_pairs(&m.vertices, &m.triangles, 2.0 * radius),
        0
    );

    // No overlap, so the summed projected area is the covered area; it fills the hull.
    let sum: f64 = m
        .triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| m.vertices[i as usize]);
            0.5 * ((b - a).cross(&(c - a))).z.abs()
        })
        .sum();
    let hull = hull_area(&pts.iter().map(|p| [p.x, p.y]).collect::<Vec<_>>());
    assert!(
        sum <= hull * (1.0 + 1e-9) && sum >= 0.985 * hull,
        "covered {sum} of hull {hull}"
    );

    // Boundary edges only along the patch border (no interior holes).
    let mut edges: HashMap<(u32, u32), usize> = HashMap::new();
    for t in &m.triangles {
        for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
            *edges.entry((a.min(b), a.max(b))).or_default() += 1;
        }
    }
    let (cx, cy) = (0.3, -0.2);
    for ((a, b), c) in edges {
        if c == 1 {
            let mid =
                Point3::from((m.vertices[a as usize].coords + m.vertices[b as usize].coords) / 2.0);
            let border = 0.5 - (mid.x - cx).abs().max((mid.y - cy).abs());
            assert!(border < 2.0 * spacing, "interior boundary edge at {mid:?}");
        }
    }
    assert_eq!(out.counters["triangles"], m.triangle_count() as f64);
    assert!(out.counters["boundary_points"] > 0.0);
    assert_eq!(out.counters["seeds"], 1.0);
    assert!(
        m.face_normals.as_ref().unwrap().iter().all(|n| n.z > 0.99),
        "wound towards the sensor"
    );
}

#[test]
fn angle_limits_hold_at_every_fan_apex() {
    let spacing = 0.02;
    let pts = plane_points(5, spacing, 0.8, 0.6);
    let idx = knn::NeighborIndex::new(&pts);
    let nrm = normals::estimate_normals(&idx, &pts, 20, &|_| Point3::new(0.0, 0.0, 9.0));
    let cfg = plane_front_config();
    let res = front::triangulate(&pts, &nrm, &idx, &cfg);
    let mut fan = 0usize;
    let mut thin = 0usize;
    for (t, &apex) in res.triangles.iter().zip(&res.apex) {
        if apex == u32::MAX {
            continue;
        }
        fan += 1;
        let k = t.iter().position(|&i| i == apex).unwrap();
        let p = t.map(|i| pts[i as usize]);
        let a = check::corner_angles(p)[k];
        assert!(a < 120.0 + 1e-6, "fan angle {a} at apex {apex}");
        if a < 10.0 {
            thin += 1;
        }
    }
    // Seed and stitching triangles are rare; the minimum angle is a preference (as in PCL).
    assert!(
        fan as f64 >= 0.97 * res.triangles.len() as f64,
        "{fan} of {}",
        res.triangles.len()
    );
    assert!(
        (thin as f64) < 0.03 * fan as f64,
        "{thin} of {fan} fan triangles below 10 degrees"
    );
}

/// Nearly uniform sphere samples (Fibonacci lattice, slight jitter) with a cap removed.
fn sphere_with_hole(n: usize, cap_z: f64) -> Vec<Point3<f64>> {
    let mut rng = synth::SplitMix64::new(3);
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..n)
        .filter_map(|i| {
            let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
            let r = (1.0 - z * z).sqrt();
            let t = golden * i as f64 + 0.02 * rng.range(-1.0, 1.0);
            let p = Point3::new(r * t.cos(), r * t.sin(), z);
            (z <= cap_z).then_some(p)
        })
        .collect()
}

#[test]
fn sphere_holes_only_where_undersampled() {
    let cap_z = 0.8;
    let pts = sphere_with_hole(12_000, cap_z);
    let spacing = (4.0 * std::f64::consts::PI / 12_000.0f64).sqrt();
    let input = synth::ensemble(pts.clone(), Some(Point3::origin()));
    let out = mesher(3.0 * spacing).mesh(&input).unwrap();
    let m = &out.mesh;
    let s = check::stats(&m.vertices, &m.triangles, 3.0 * spacing, 10.0, 120.0);
    assert_eq!((s.duplicates, s.nonmanifold_edges, s.edges_over), (0, 0, 0));
    assert!(
        m.triangle_count() as f64 > 1.9 * pts.len() as f64,
        "{}",
        m.triangle_count()
    );
    let mut edges: HashMap<(u32, u32), usize> = HashMap::new();
    for t in &m.triangles {
        for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
            *edges.entry((a.min(b), a.max(b))).or_default() += 1;
        }
    }
    // (mid-point z, length) of every boundary edge.
    let boundary: Vec<(f64, f64)> = edges
        .iter()
        .filter(|(_, &c)| c == 1)
        .map(|((a, b), _)| {
            let (pa, pb) = (m.vertices[*a as usize], m.vertices[*b as usize]);
            ((pa.z + pb.z) / 2.0, (pa - pb).norm())
        })
        .collect();
    let near_cap: Vec<&(f64, f64)> = boundary
        .iter()
        .filter(|e| e.0 > cap_z - 2.0 * spacing)
        .collect();
    // The rim of the removed cap is a hole boundary at least as long as the rim circle ...
    let rim = 2.0 * std::f64::consts::PI * (1.0 - cap_z * cap_z).sqrt();
    let rim_len: f64 = near_cap.iter().map(|e| e.1).sum();
    assert!(
        rim_len > 0.95 * rim && rim_len < 1.6 * rim,
        "rim boundary {rim_len}, circle {rim}"
    );
    // Elsewhere GP3 (PCL too: 201 boundary edges on this cloud against our 190) leaves only
    // slits one triangle wide where two fronts meet: a negligible area and few edges.
    let others = boundary.len() - near_cap.len();
    assert!(
        others < m.triangle_count() / 100,
        "{others} boundary edges away from the cap"
    );
    let expected_area = 4.0 * std::f64::consts::PI - 2.0 * std::f64::consts::PI * (1.0 - cap_z);
    assert!(
        m.area() > 0.99 * expected_area,
        "area {} of {expected_area}",
        m.area()
    );
    // Nothing is spanned over the cap.
    assert!(m
        .triangles
        .iter()
        .all(|t| t.iter().any(|&i| m.vertices[i as usize].z <= cap_z)));
}

#[test]
fn deterministic_for_any_thread_count() {
    let mut rng = synth::SplitMix64::new(9);
    let mut pts = synth::sphere(Point3::new(1.0, 2.0, 0.5), 1.0, 8_000, 0.004, &mut rng);
    pts.extend(plane_points(2, 0.03, 1.5, 0.5));
    let input = synth::ensemble(pts, Some(Point3::new(1.0, 2.0, 0.5)));
    let m = GreedyProjection::new(GreedyProjectionParams {
        search_radius: 0.1,
        prefetch: 97,
        ..GreedyProjectionParams::default()
    })
    .unwrap();
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| m.mesh(&input).unwrap())
    };
    let a = run(1);
    assert!(a.mesh.triangle_count() > 10_000);
    for t in [2, 8] {
        let b = run(t);
        assert_eq!(a.mesh, b.mesh, "{t} threads");
        let mut ca = a.counters.clone();
        let mut cb = b.counters.clone();
        ca.remove("threads");
        cb.remove("threads");
        assert_eq!(ca, cb);
    }
}

#[test]
fn degenerate_inputs_give_valid_meshes_or_clear_errors() {
    let m = mesher(0.5);
    let cases: Vec<Vec<Point3<f64>>> = vec![
        vec![Point3::new(1.0, 2.0, 3.0)],
        vec![Point3::new(0.0, 0.0, 0.0), Point3::new(0.1, 0.0, 0.0)],
        vec![
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(0.1, 0.0, 0.0),
            Point3::new(0.0, 0.1, 0.0),
        ],
        (0..50)
            .map(|i| Point3::new(i as f64 * 0.01, 0.0, 0.0))
            .collect(),
        vec![Point3::new(0.5, 0.5, 0.5); 40],
        {
            let mut v = vec![Point3::new(0.0, 0.0, 0.0); 150];
            v.extend(plane_points(1, 0.05, 0.5, 0.3));
            v
        },
    ];
    for pts in cases {
        let n = pts.len();
        for origin in [None, Some(Point3::new(0.0, 0.0, 5.0))] {
            let out = m.mesh(&synth::ensemble(pts.clone(), origin)).unwrap();
            assert!(out.mesh.validate().is_ok());
            assert_eq!(out.mesh.vertex_count(), n);
            if n <= 2 {
                assert_eq!(out.mesh.triangle_count(), 0);
            }
        }
    }
    assert_eq!(m.mesh(&Ensemble::default()), Err(MeshError::EmptyInput));
    let bad = synth::ensemble(vec![Point3::new(0.0, f64::NAN, 0.0)], None);
    assert!(matches!(
        m.mesh(&bad),
        Err(MeshError::NonFiniteInput { index: 0, .. })
    ));
}

#[test]
fn kd_tree_neighbours_match_brute_force() {
    let mut rng = synth::SplitMix64::new(4);
    let pts: Vec<Point3<f64>> = (0..3000)
        .map(|_| {
            Point3::new(
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
                rng.range(-0.1, 0.1),
            )
        })
        .collect();
    let idx = knn::NeighborIndex::new(&pts);
    let mut out = Vec::new();
    for q in (0..3000u32).step_by(37) {
        for k in [1, 3, 20, 100] {
            idx.knn_of_point(q, k, &mut out);
            assert_eq!(out, knn::brute_force_knn(&pts, q, k), "query {q}, k {k}");
        }
    }
    // Coincident points: the query still comes first, distances agree with brute force.
    let mut dup = vec![Point3::new(0.0, 0.0, 0.0); 60];
    dup.extend(pts.iter().take(100));
    let idx = knn::NeighborIndex::new(&dup);
    for q in [0u32, 30, 59, 70] {
        idx.knn_of_point(q, 40, &mut out);
        let bf = knn::brute_force_knn(&dup, q, 40);
        assert_eq!(out[0].index, q);
        let d: Vec<f64> = out.iter().map(|n| n.sqr_dist).collect();
        assert_eq!(d, bf.iter().map(|n| n.sqr_dist).collect::<Vec<_>>());
    }
}

#[test]
fn factory_derives_defaults_and_rejects_bad_params() {
    let f = GreedyProjectionFactory;
    assert_eq!(f.name(), "greedy-projection");
    let m = f.create(&MesherSettings::new(0.05)).unwrap();
    let p = m.params();
    assert!((p["search_radius"].as_f64().unwrap() - 0.15).abs() < 1e-12);
    assert_eq!(p["mu"], 2.5);
    assert_eq!(p["maximum_nearest_neighbors"], 100);
    assert_eq!(p["maximum_surface_angle"], 45.0);
    assert_eq!(p["normal_consistency"], false);
    let m = f
        .create(&MesherSettings::new(0.05).with("search_radius", 0.4))
        .unwrap();
    assert_eq!(m.params()["search_radius"], 0.4);
    for (k, v) in [
        ("radius", "0.1"),
        ("mu", "-1"),
        ("maximum_nearest_neighbors", "2"),
        ("maximum_angle", "5"),
        ("minimum_angle", "70"),
        ("normal_consistency", "maybe"),
        ("normal_k", "1"),
    ] {
        let e = f
            .create(&MesherSettings::new(0.05).with(k, v))
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains(k), "{k}: {e}");
    }
    assert!(f.create(&MesherSettings::new(0.0)).is_err());
    assert!(f
        .create(&MesherSettings::new(0.0).with("search_radius", 0.1))
        .is_ok());
    assert!(f
        .params()
        .iter()
        .any(|s| s.name == "search_radius" && s.default.contains("voxel")));
}

#[test]
fn face_scalars_are_vertex_means() {
    let pts = plane_points(8, 0.05, 0.5, 0.4);
    let n = pts.len();
    let mut cloud = PointCloud::from_positions(pts);
    cloud.temperature = Some((0..n).map(|i| i as f32).collect());
    let mut scan = Scan::from_world_cloud("t", cloud);
    scan.sensor_origin_in_world = Some(Point3::new(0.0, 0.0, 3.0));
    let out = mesher(0.15).mesh(&Ensemble::single(scan)).unwrap();
    let temp = out.mesh.face_scalar("temperature").unwrap();
    for (t, v) in out.mesh.triangles.iter().zip(temp) {
        assert!((t.iter().map(|&i| i as f32).sum::<f32>() / 3.0 - v).abs() < 1e-3);
    }
    assert!(out.mesh.face_scalar("intensity").is_none());
    assert!(out.timings.get("normals").is_some() && out.timings.get("triangulate").is_some());
}

#[test]
fn real_3dtk_scan_meshes_like_pcl() {
    let dir = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/data/3dtk-sample"
    );
    let path = std::path::Path::new(dir).join("scan000.3d");
    let Ok(text) = std::fs::read_to_string(&path) else {
        eprintln!("skipping: {} not found", path.display());
        return;
    };
    // cm, left-handed y-up -> m, right-handed z-up.
    let pts: Vec<Point3<f64>> = text
        .lines()
        .filter_map(|l| {
            let v: Vec<f64> = l
                .split_whitespace()
                .take(3)
                .filter_map(|s| s.parse().ok())
                .collect();
            (v.len() == 3).then(|| Point3::new(v[2] / 100.0, -v[0] / 100.0, v[1] / 100.0))
        })
        .collect();
    let n = pts.len();
    let out = mesher(0.15)
        .mesh(&synth::ensemble(pts, Some(Point3::origin())))
        .unwrap();
    let s = check::stats(&out.mesh.vertices, &out.mesh.triangles, 0.15, 10.0, 120.0);
    // (Folds are judged in the tangent plane of the point normals, not by a 3-D test.)
    assert_eq!((s.duplicates, s.nonmanifold_edges, s.edges_over), (0, 0, 0));
    // PCL 1.13 (pcl_peer gp3 --cell 0.05 --normal-k 20, viewpoint 0 0 0) gives 125291 triangles.
    let pcl = 125_291.0;
    let ours = out.mesh.triangle_count() as f64;
    assert!(
        (ours - pcl).abs() < 0.15 * pcl,
        "{ours} triangles vs PCL's {pcl}"
    );
    assert_eq!(out.mesh.vertex_count(), n);
}

mod prop {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]
        #[test]
        fn tilted_noisy_planes_stay_manifold(seed in 0u64..1000, jitter in 0.0f64..0.9, tilt in 0.0f64..1.2) {
            let mut rng = synth::SplitMix64::new(seed);
            let normal = nalgebra::Unit::new_normalize(Vector3::new(tilt.sin(), 0.3 * tilt, tilt.cos()));
            let pts = synth::PlanePatch {
                center: Point3::new(5.0, -3.0, 2.0),
                normal,
                size: 0.5,
                spacing: 0.025,
                jitter,
                noise: 0.002,
            }
            .sample(&mut rng);
            let n = pts.len();
            let out = mesher(0.075).mesh(&synth::ensemble(pts, Some(Point3::new(5.0, -3.0, 2.0) + normal.into_inner() * 3.0))).unwrap();
            let s = check::stats(&out.mesh.vertices, &out.mesh.triangles, 0.075, 10.0, 120.0);
            prop_assert_eq!((s.duplicates, s.nonmanifold_edges, s.edges_over), (0, 0, 0));
            // A k x k grid triangulates into 2 (k - 1)^2 triangles; allow 3 % of it to be lost
            // where the jittered border is ragged.
            let k = (n as f64).sqrt();
            let ideal = 2.0 * (k - 1.0) * (k - 1.0);
            prop_assert!(out.mesh.triangle_count() as f64 > 0.97 * ideal, "{} for {n} points (ideal {ideal})", out.mesh.triangle_count());
        }
    }
}

#[test]
fn neighbor_table_matches_tree_queries_bit_for_bit() {
    let mut rng = synth::SplitMix64::new(11);
    let mut pts: Vec<Point3<f64>> = (0..2500)
        .map(|_| {
            Point3::new(
                rng.range(-1.0, 1.0) * 1e3,
                rng.range(-1.0, 1.0),
                rng.range(-0.1, 0.1),
            )
        })
        .collect();
    // Coincident points and far outliers exercise the tie and fallback paths.
    pts.extend(std::iter::repeat_n(Point3::new(0.5, 0.5, 0.0), 30));
    pts.push(Point3::new(1e6, 0.0, 0.0));
    let idx = knn::NeighborIndex::new(&pts);
    let table = knn::NeighborTable::build(&idx, 100, usize::MAX).unwrap();
    assert_eq!(table.k(), 100);
    assert!(
        knn::NeighborTable::build(&idx, 100, 1000).is_none(),
        "budget respected"
    );
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for q in 0..pts.len() as u32 {
        for k in [20, 100] {
            idx.knn_of_point(q, k, &mut a);
            table.neighbors(&idx, q, k, &mut b);
            assert_eq!(a.len(), b.len());
            for (x, y) in a.iter().zip(&b) {
                assert_eq!(x.index, y.index, "query {q}, k {k}");
                assert_eq!(
                    x.sqr_dist.to_bits(),
                    y.sqr_dist.to_bits(),
                    "query {q}, k {k}"
                );
            }
        }
    }
}

#[test]
fn table_and_on_demand_queries_give_the_same_mesh() {
    let pts = plane_points(8, 0.02, 1.0, 0.6);
    let idx = knn::NeighborIndex::new(&pts);
    let view = |_: usize| Point3::new(0.0, 0.0, 9.0);
    let nrm = normals::estimate_normals(&idx, &pts, 20, &view);
    let table = knn::NeighborTable::build(&idx, 100, usize::MAX).unwrap();
    let nrm_t = normals::estimate_normals_from_table(&idx, &table, &pts, 20, &view);
    assert_eq!(nrm, nrm_t);
    let cfg = plane_front_config();
    let on_demand = front::triangulate(&pts, &nrm, &idx, &cfg);
    let from_table = front::triangulate_with_table(&pts, &nrm, &idx, Some(&table), &cfg);
    assert!(on_demand.triangles.len() > pts.len());
    assert_eq!(on_demand.triangles, from_table.triangles);
    assert_eq!(on_demand.states, from_table.states);
}

#[test]
fn grid_neighbours_match_brute_force_on_uneven_clouds() {
    let mut rng = synth::SplitMix64::new(21);
    // A dense cluster, sparse far points (queries there go to the k-d tree), a line and a
    // sheet, then the same cloud far from the origin.
    let mut pts: Vec<Point3<f64>> = (0..2000)
        .map(|_| {
            Point3::new(
                rng.range(0.0, 0.1),
                rng.range(0.0, 0.1),
                rng.range(0.0, 0.1),
            )
        })
        .collect();
    pts.extend((0..300).map(|_| {
        Point3::new(
            rng.range(-50.0, 50.0),
            rng.range(-50.0, 50.0),
            rng.range(-5.0, 5.0),
        )
    }));
    pts.extend((0..400).map(|i| Point3::new(1.0 + i as f64 * 0.003, 2.0, -1.0)));
    pts.extend(plane_points(5, 0.02, 1.0, 0.5));
    let far: Vec<Point3<f64>> = pts
        .iter()
        .map(|p| p + Vector3::new(3.0e5, -1.0e5, 42.0))
        .collect();
    for cloud in [&pts, &far] {
        let idx = knn::NeighborIndex::new(cloud);
        let (mut out, mut hinted) = (Vec::new(), Vec::new());
        for k in [1, 7, 20, 100] {
            let mut hint = f64::INFINITY;
            for q in (0..cloud.len() as u32).step_by(13) {
                let bf = knn::brute_force_knn(cloud, q, k);
                idx.knn_of_point(q, k, &mut out);
                assert_eq!(out, bf, "query {q}, k {k}");
                idx.knn_of_point_hinted(q, k, &mut hinted, &mut hint);
                assert_eq!(hinted, bf, "hinted query {q}, k {k}");
            }
        }
        // Arbitrary locations: (distance, index) order, nothing moved to the front.
        for q in [cloud[5], cloud[2100] + Vector3::new(0.3, -0.2, 0.1)] {
            let mut bf: Vec<knn::Neighbor> = cloud
                .iter()
                .enumerate()
                .map(|(i, p)| knn::Neighbor {
                    index: i as u32,
                    sqr_dist: (p - q).norm_squared(),
                })
                .collect();
            bf.sort_by(|a, b| {
                a.sqr_dist
                    .total_cmp(&b.sqr_dist)
                    .then(a.index.cmp(&b.index))
            });
            bf.truncate(50);
            assert_eq!(idx.knn(&q, 50), bf);
        }
    }
}

#[test]
fn lazy_table_and_overlapped_front_match_the_eager_table() {
    let pts = plane_points(12, 0.02, 1.5, 0.6);
    let idx = knn::NeighborIndex::new(&pts);
    let view = |_: usize| Point3::new(0.0, 0.0, 9.0);
    let eager = knn::NeighborTable::build(&idx, 100, usize::MAX).unwrap();
    let nrm = normals::estimate_normals_from_table(&idx, &eager, &pts, 20, &view);
    let cfg = plane_front_config();
    let want = front::triangulate_with_table(&pts, &nrm, &idx, Some(&eager), &cfg);
    assert!(want.triangles.len() > pts.len());
    for threads in [1, 2, 3] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let lazy = knn::NeighborTable::lazy(&idx, 100, usize::MAX).unwrap();
        let got = pool.install(|| front::triangulate_overlapped(&pts, &nrm, &idx, &lazy, &cfg));
        assert_eq!(got.triangles, want.triangles, "{threads} threads");
        assert_eq!(got.states, want.states, "{threads} threads");
        // Every row, in scattered order, as the eager table has it.
        let (mut a, mut b) = (Vec::new(), Vec::new());
        for q in (0..pts.len() as u32).rev().step_by(7) {
            lazy.neighbors(&idx, q, 100, &mut a);
            eager.neighbors(&idx, q, 100, &mut b);
            assert_eq!(a, b, "query {q}");
        }
    }
}

/// PCL's recommended front settings for the 2 cm jittered planes of these tests (search radius
/// 3 × spacing, look-ahead 64).
fn plane_front_config() -> front::FrontConfig {
    front::FrontConfig {
        search_radius: 0.06,
        mu: 2.5,
        max_nearest_neighbors: 100,
        max_surface_angle: 45f64.to_radians(),
        min_angle: 10f64.to_radians(),
        max_angle: 120f64.to_radians(),
        normal_consistency: false,
        prefetch: 64,
    }
}

#[test]
fn faces_take_the_mean_colour_of_their_corners() {
    let spacing = 0.05;
    let pts = plane_points(5, spacing, 0.5, 0.3);
    let mut input = synth::ensemble(pts, Some(Point3::new(0.0, 0.0, 4.0)));
    let cloud = &mut input.scans[0].cloud;
    // Colour = position quantised, so a face's mean is checkable.
    let colors: Vec<[u8; 3]> = (0..cloud.len())
        .map(|i| [(i % 251) as u8, (i * 7 % 256) as u8, 255 - (i % 200) as u8])
        .collect();
    cloud.color = Some(colors.clone());
    let m = mesher(3.0 * spacing).mesh(&input).unwrap().mesh;
    assert!(m.triangle_count() > 0);
    let fc = m
        .face_colors
        .as_ref()
        .expect("coloured input, coloured faces");
    for (t, c) in m.triangles.iter().zip(fc) {
        for k in 0..3 {
            let mean = t
                .iter()
                .map(|&i| f64::from(colors[i as usize][k]))
                .sum::<f64>()
                / 3.0;
            assert!(
                (f64::from(c[k]) - mean).abs() <= 0.5 + 1e-9,
                "{c:?} vs mean {mean}"
            );
        }
    }
    assert!(m.validate().is_ok());
}
