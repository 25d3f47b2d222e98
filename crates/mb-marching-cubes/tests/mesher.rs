//! The mesher on point clouds: planes, bands, incremental updates, determinism, limits,
//! degenerate input, k-d tree queries against brute force, parameters.

#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use mb_core::synth::{self, PlanePatch, SplitMix64};
use mb_core::{Ensemble, MeshError, MesherFactory, MesherSettings, PointCloud, Scan};
use mb_marching_cubes::internals::{
    build_tree, canonical_knn, dist2, nearest_sqr_dist, unsigned_block, unsigned_value,
};
use mb_marching_cubes::{FieldKind, MarchingCubes, MarchingCubesConfig, MarchingCubesFactory};
use nalgebra::{Point3, Vector3};

fn plane(size: f64, spacing: f64, z: f64, seed: u64) -> Vec<Point3<f64>> {
    let mut rng = SplitMix64::new(seed);
    PlanePatch {
        center: Point3::new(0.0, 0.0, z),
        normal: Vector3::z_axis(),
        size,
        spacing,
        jitter: 0.5,
        noise: 0.0,
    }
    .sample(&mut rng)
}

fn mesh(settings: MesherSettings, e: &Ensemble) -> Result<mb_core::MeshOutput, MeshError> {
    MarchingCubesFactory.create(&settings)?.mesh(e)
}

#[test]
fn unsigned_plane_gives_two_sheets_at_iso() {
    let h = 0.1;
    let z0 = 0.0137;
    // Dense exact grid: the nearest point is at most h/8/√2 sideways, so the sheets sit within
    // 0.01 h of the offset iso.
    let pts = PlanePatch {
        center: Point3::new(0.0, 0.0, z0),
        normal: Vector3::z_axis(),
        size: 2.0,
        spacing: h / 8.0,
        jitter: 0.0,
        noise: 0.0,
    }
    .sample(&mut SplitMix64::new(1));
    let e = synth::ensemble(pts, Some(Point3::new(0.0, 0.0, 3.0)));
    let out = mesh(MesherSettings::new(h), &e).unwrap();
    let m = &out.mesh;
    common::assert_watertight(m); // the shell of the band is closed
    common::assert_no_duplicate_vertices(m);
    let iso = mb_marching_cubes::DEFAULT_ISO_FACTOR * h;
    let (mut above, mut below) = (0usize, 0usize);
    for v in m
        .vertices
        .iter()
        .filter(|v| v.x.abs() < 0.8 && v.y.abs() < 0.8)
    {
        let dz = v.z - z0;
        // The nearest point lies straight below/above every grid vertex (the point grid is
        // aligned with the cells), so the samples are |z - z0| and the vertex must sit at the
        // linear crossing of the two samples of its vertical edge.
        let k = (v.z / h).floor();
        let (f0, f1) = ((k * h - z0).abs(), ((k + 1.0) * h - z0).abs());
        let predicted = (k + (iso - f0) / (f1 - f0)) * h;
        assert!(
            (v.z - predicted).abs() < 1e-6 * h,
            "vertex {v:?} vs linear crossing {predicted}"
        );
        // That is within 0.1 h of the true offset iso (exact when the edge does not span the
        // points; biased towards them by the kink of |z - z0| otherwise).
        assert!(
            (dz.abs() - iso).abs() < 0.1 * h,
            "vertex {v:?} at {dz} from the plane, iso {iso}"
        );
        if dz > 0.0 {
            above += 1
        } else {
            below += 1
        }
    }
    assert!(
        above > 100 && below > 100 && above.abs_diff(below) < above / 10,
        "{above} / {below}"
    );
    // Normals point away from the points (towards larger distance).
    let n = m.face_normals.as_ref().unwrap();
    for (t, nn) in n.iter().enumerate() {
        let c = m.triangle(t)[0];
        if c.x.abs() < 0.8 && c.y.abs() < 0.8 {
            assert!((nn.z as f64) * (c.z - z0) > 0.9 * (c.z - z0).abs());
        }
    }
    for k in ["grid_vertices", "blocks", "field_bytes"] {
        assert!(out.counters[k] > 0.0, "{k}");
    }
    for p in ["tree", "field", "contour"] {
        assert!(out.timings.get(p).is_some(), "{p}");
    }
}

#[test]
fn signed_plane_gives_one_sheet_on_the_plane() {
    let h = 0.1;
    let z0 = 0.0137;
    let e = synth::ensemble(plane(2.0, h / 3.0, z0, 2), Some(Point3::new(0.3, 0.2, 3.0)));
    let out = mesh(MesherSettings::new(h).with("field", "signed"), &e).unwrap();
    let m = &out.mesh;
    m.validate().unwrap();
    common::assert_no_duplicate_vertices(m);
    for v in &m.vertices {
        assert!((v.z - z0).abs() < 1e-6 * h, "vertex {v:?} off the plane");
    }
    // One sheet of about the patch's area (it may extend up to max_distance past the edge).
    let area = m.area();
    assert!(
        area > 3.9 && area < (2.0 + 4.0 * h) * (2.0 + 4.0 * h),
        "area {area}"
    );
    assert_eq!(common::components(m), 1);
    let (und, oriented) = common::edge_counts(m);
    assert!(oriented && und.values().all(|&n| n <= 2));
    // Oriented towards the sensor above.
    assert!(m.face_normals.as_ref().unwrap().iter().all(|n| n.z > 0.999));
}

#[test]
fn signed_field_invents_no_surface_beyond_max_distance() {
    let h = 0.05;
    let mut rng = SplitMix64::new(3);
    let mut pts = plane(1.0, 0.02, 0.0, 4);
    pts.extend(synth::sphere(
        Point3::new(2.0, 0.0, 0.3),
        0.3,
        4000,
        0.002,
        &mut rng,
    ));
    let e = synth::ensemble(pts.clone(), Some(Point3::new(1.0, 0.0, 3.0)));
    for maxd in [1.0 * h, 2.0 * h, 4.0 * h] {
        let out = mesh(
            MesherSettings::new(h)
                .with("field", "signed")
                .with("max_distance", maxd),
            &e,
        )
        .unwrap();
        let tree = build_tree(&pts.iter().map(|p| [p.x, p.y, p.z]).collect::<Vec<_>>())
            .unwrap()
            .unwrap();
        assert!(!out.mesh.is_empty());
        for v in &out.mesh.vertices {
            let d = nearest_sqr_dist(&tree, &[v.x, v.y, v.z]).sqrt();
            assert!(
                d <= maxd + h,
                "vertex {d} m from the data with max_distance {maxd}"
            );
        }
    }
}

fn random_scans(seed: u64, scans: usize) -> (Ensemble, Vec<Scan>) {
    let mut rng = SplitMix64::new(seed);
    let mut pts = plane(2.0, 0.03, 0.0, seed);
    pts.extend(synth::sphere(
        Point3::new(0.2, 0.1, 0.5),
        0.35,
        6000,
        0.003,
        &mut rng,
    ));
    let mut parts: Vec<Vec<Point3<f64>>> = vec![Vec::new(); scans];
    for p in pts {
        parts[(rng.next_u64() % scans as u64) as usize].push(p);
    }
    let list: Vec<Scan> = parts
        .into_iter()
        .enumerate()
        .map(|(i, p)| {
            let mut s = Scan::from_world_cloud(format!("s{i}"), PointCloud::from_positions(p));
            s.sensor_origin_in_world = if i == 1 {
                None
            } else {
                Some(Point3::new(i as f64, -1.0, 3.0))
            };
            s
        })
        .collect();
    (
        Ensemble {
            scans: list.clone(),
            georef_offset: Vector3::zeros(),
        },
        list,
    )
}

#[test]
fn incremental_equals_batch() {
    for field in ["unsigned", "signed"] {
        let (e, scans) = random_scans(11, 4);
        let settings = MesherSettings::new(0.08).with("field", field);
        let batch = mesh(settings.clone(), &e).unwrap().mesh;
        let mut inc = MarchingCubesFactory
            .create_incremental(&settings)
            .unwrap()
            .unwrap();
        let mut recomputed = Vec::new();
        for s in &scans {
            inc.insert(s).unwrap();
            recomputed.push(inc.update().unwrap().recomputed);
        }
        let cur = inc.current_mesh();
        assert_eq!(cur.vertices.len(), batch.vertices.len(), "{field}");
        assert!(cur == batch, "{field}: incremental mesh differs from batch");
        // An update with nothing new recomputes nothing.
        assert_eq!(inc.update().unwrap().recomputed, 0);
        // A small local addition re-contours only a few blocks.
        let mut s = Scan::from_world_cloud(
            "local",
            PointCloud::from_positions(vec![Point3::new(0.5, 0.5, 0.01)]),
        );
        s.sensor_origin_in_world = Some(Point3::new(0.0, 0.0, 3.0));
        inc.insert(&s).unwrap();
        let st = inc.update().unwrap();
        assert!(
            st.recomputed > 0 && st.recomputed < 30,
            "{field}: {} blocks",
            st.recomputed
        );
        let mut e2 = e.clone();
        e2.scans.push(s);
        assert!(
            inc.current_mesh() == mesh(settings.clone(), &e2).unwrap().mesh,
            "{field}: after local insert"
        );
        eprintln!(
            "{field}: blocks recomputed per scan {recomputed:?}, local {}",
            st.recomputed
        );
    }
}

/// The k-d tree paths (reach beyond one block: the splat path does not apply) also match.
#[test]
fn incremental_equals_batch_on_the_kd_tree_path() {
    let (e, scans) = random_scans(12, 3);
    for settings in [
        MesherSettings::new(0.05).with("iso", 0.4),
        MesherSettings::new(0.05)
            .with("field", "signed")
            .with("max_distance", 0.45),
    ] {
        let batch = mesh(settings.clone(), &e).unwrap().mesh;
        let mut inc = MarchingCubesFactory
            .create_incremental(&settings)
            .unwrap()
            .unwrap();
        for s in &scans {
            inc.insert(s).unwrap();
            inc.update().unwrap();
        }
        assert!(!batch.is_empty());
        assert!(inc.current_mesh() == batch, "{settings:?}");
    }
}

#[test]
fn deterministic_across_thread_counts() {
    let (e, _) = random_scans(5, 3);
    for field in ["unsigned", "signed"] {
        let settings = MesherSettings::new(0.07).with("field", field);
        let mut meshes = Vec::new();
        for n in [1, 2, 8] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .unwrap();
            meshes.push(pool.install(|| mesh(settings.clone(), &e).unwrap().mesh));
        }
        assert!(!meshes[0].is_empty());
        assert!(meshes[0] == meshes[1] && meshes[1] == meshes[2], "{field}");
    }
}

#[test]
fn refuses_over_the_memory_limit_and_suggests_a_spacing() {
    // A 100 m x 100 m ground plane sampled every 0.25 m, at h = 1 cm, with a 16 MiB limit.
    let mut pts = Vec::new();
    for i in 0..400 {
        for j in 0..400 {
            pts.push(Point3::new(
                i as f64 * 0.25 - 50.0,
                j as f64 * 0.25 - 50.0,
                0.0,
            ));
        }
    }
    let e = synth::ensemble(pts, Some(Point3::new(0.0, 0.0, 2.0)));
    let err = mesh(MesherSettings::new(0.01).with("max_memory_mb", 16), &e).unwrap_err();
    let MeshError::ResourceLimit { suggestion, .. } = &err else {
        panic!("{err}")
    };
    let msg = err.to_string();
    assert!(
        msg.contains("grid spacing") && msg.contains("max_memory_mb"),
        "{msg}"
    );
    // The suggested spacing really fits.
    let h2: f64 = suggestion
        .split_whitespace()
        .find_map(|w| w.parse::<f64>().ok())
        .unwrap();
    assert!(h2 > 0.01);
    let mut cfg = MarchingCubesConfig::new(FieldKind::Unsigned, h2);
    cfg.max_memory_mb = 16;
    let est = MarchingCubes::new(cfg).estimate(&e);
    assert!(est.complete && est.total_bytes <= 16 << 20, "{est:?}");
    eprintln!("{msg}");
}

#[test]
fn outdoor_scan_100m_at_5cm_is_bounded() {
    // Ground 100 m x 100 m plus building walls, points every 10 cm on the ground.
    let mut pts = Vec::new();
    for i in 0..1000 {
        for j in 0..1000 {
            pts.push([i as f64 * 0.1 - 50.0, j as f64 * 0.1 - 50.0, 0.0]);
        }
    }
    for i in 0..1000 {
        for k in 0..100 {
            pts.push([i as f64 * 0.1 - 50.0, 20.0, k as f64 * 0.1]);
        }
    }
    let cfg = MarchingCubesConfig::new(FieldKind::Unsigned, 0.05);
    let est = cfg.estimate(&pts);
    let dense = (2000.0f64 * 2000.0 * 200.0) * 4.0; // a dense f32 grid over the bounds
    eprintln!("{est:?}, dense grid would need {:.1} GB", dense / 1e9);
    assert!(est.complete);
    assert!(
        est.total_bytes < 1 << 30,
        "narrow band estimate {} MiB",
        est.total_bytes >> 20
    );
    assert!((est.field_bytes as f64) < dense / 10.0);
}

#[test]
fn degenerate_input_gives_valid_mesh_or_clear_error() {
    let h = 0.1;
    let one = synth::ensemble(vec![Point3::new(0.31, 0.12, -0.4)], None);
    let same = synth::ensemble(vec![Point3::new(0.31, 0.12, -0.4); 500], None);
    let line = synth::ensemble(
        (0..50)
            .map(|i| Point3::new(i as f64 * 0.02, 0.0, 0.0))
            .collect(),
        None,
    );
    let m1 = mesh(MesherSettings::new(h), &one).unwrap().mesh;
    common::assert_watertight(&m1);
    assert_eq!(common::euler(&m1), 2);
    let m2 = mesh(MesherSettings::new(h), &same).unwrap().mesh;
    assert!(m1 == m2, "identical points give the single point's mesh");
    let m3 = mesh(MesherSettings::new(h), &line).unwrap().mesh;
    common::assert_watertight(&m3);
    assert_eq!(common::euler(&m3), 2);
    for e in [&one, &same, &line] {
        let err = mesh(MesherSettings::new(h).with("field", "signed"), e).unwrap_err();
        assert!(err.to_string().contains("no point with a normal"), "{err}");
    }
    assert_eq!(
        mesh(MesherSettings::new(h), &Ensemble::default()).unwrap_err(),
        MeshError::EmptyInput
    );
    let nan = synth::ensemble(vec![Point3::new(f64::NAN, 0.0, 0.0)], None);
    assert!(matches!(
        mesh(MesherSettings::new(h), &nan),
        Err(MeshError::NonFiniteInput { .. })
    ));
    let far = synth::ensemble(vec![Point3::new(1e15, 0.0, 0.0)], None);
    assert!(matches!(
        mesh(MesherSettings::new(h), &far),
        Err(MeshError::InvalidParameter { .. })
    ));
}

#[test]
fn field_and_neighbours_match_brute_force() {
    let mut rng = SplitMix64::new(9);
    let mut pts: Vec<[f64; 3]> = (0..3000)
        .map(|_| {
            [
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
                rng.range(-0.2, 0.2),
            ]
        })
        .collect();
    // Exact grid points too, to create distance ties.
    for i in 0..10 {
        for j in 0..10 {
            pts.push([i as f64 * 0.05, j as f64 * 0.05, 0.5]);
        }
    }
    let tree = build_tree(&pts).unwrap().unwrap();
    let (h, band) = (0.07, 0.2);
    for _ in 0..2000 {
        let g = [
            (rng.range(-16.0, 16.0)) as i64,
            (rng.range(-16.0, 16.0)) as i64,
            (rng.range(-5.0, 9.0)) as i64,
        ];
        let v = [g[0] as f64 * h, g[1] as f64 * h, g[2] as f64 * h];
        let brute = pts
            .iter()
            .map(|p| dist2(p, &v))
            .fold(f64::INFINITY, f64::min)
            .sqrt();
        let got = unsigned_value(&tree, g, h, band);
        if brute < band {
            assert_eq!(got, brute as f32);
        } else {
            assert_eq!(got, f32::INFINITY);
        }
    }
    // Whole blocks by both paths (splat and k-d tree) against brute force.
    for key in [[0i64, 0, 0], [-1, -2, 0], [1, 1, 0], [0, 0, 1], [-2, 0, -1]] {
        let s = unsigned_block(&pts, key, h, band, true);
        let t = unsigned_block(&pts, key, h, band, false);
        assert_eq!(s, t, "block {key:?}: splat and k-d tree disagree");
        for z in 0..8 {
            for y in 0..8 {
                for x in 0..8 {
                    let g = [key[0] * 8 + x, key[1] * 8 + y, key[2] * 8 + z];
                    let v = [g[0] as f64 * h, g[1] as f64 * h, g[2] as f64 * h];
                    let brute = pts
                        .iter()
                        .map(|p| dist2(p, &v))
                        .fold(f64::INFINITY, f64::min)
                        .sqrt();
                    let want = if brute < band {
                        brute as f32
                    } else {
                        f32::INFINITY
                    };
                    assert_eq!(s[((z * 8 + y) * 8 + x) as usize], want);
                }
            }
        }
    }
    for i in (0..pts.len()).step_by(7) {
        let k = 10;
        let r = 0.12;
        let got = canonical_knn(&tree, &pts, i, k, r);
        let mut all: Vec<(f64, usize)> = (0..pts.len())
            .map(|j| (dist2(&pts[j], &pts[i]), j))
            .filter(|&(d, _)| d <= r * r)
            .collect();
        all.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        all.truncate(k);
        assert_eq!(
            got,
            all.into_iter().map(|(_, j)| j).collect::<Vec<_>>(),
            "point {i}"
        );
    }
}

#[test]
fn parameters_are_parsed_validated_and_reported() {
    let f = MarchingCubesFactory;
    assert_eq!(f.name(), "marching-cubes");
    let names: Vec<&str> = f.params().iter().map(|p| p.name).collect();
    for n in [
        "field",
        "iso",
        "grid_spacing",
        "max_distance",
        "normal_k",
        "max_memory_mb",
    ] {
        assert!(names.contains(&n), "{n}");
    }
    let m = f.create(&MesherSettings::new(0.2)).unwrap();
    let p = m.params();
    assert_eq!(p["field"], "unsigned");
    assert!((p["iso"].as_f64().unwrap() - 0.17).abs() < 1e-12);
    assert_eq!(p["grid_spacing"], 0.2);
    assert!((p["max_distance"].as_f64().unwrap() - 0.4).abs() < 1e-12);
    let m = f
        .create(
            &MesherSettings::new(0.2)
                .with("field", "signed")
                .with("grid_spacing", "0.1"),
        )
        .unwrap();
    assert_eq!(m.params()["iso"], 0.0);
    assert_eq!(m.params()["grid_spacing"], 0.1);
    for (k, v) in [
        ("isolevel", "1"),
        ("field", "both"),
        ("iso", "-0.1"),
        ("iso", "0"),
        ("normal_k", "2"),
        ("grid_spacing", "0"),
        ("max_memory_mb", "0"),
    ] {
        let e = f
            .create(&MesherSettings::new(0.2).with(k, v))
            .err()
            .unwrap_or_else(|| panic!("{k}={v} accepted"));
        assert!(matches!(e, MeshError::InvalidParameter { .. }), "{e}");
    }
    assert!(f.create(&MesherSettings::new(0.0)).is_err());
    assert!(f
        .create_incremental(&MesherSettings::new(0.1))
        .unwrap()
        .is_ok());
}

/// Coloured input: every face takes the colour of the point nearest its centroid, the same
/// incrementally and on any thread count; one scan without colour turns colour off.
#[test]
fn faces_take_the_colour_of_the_nearest_point() {
    let (mut e, _) = random_scans(21, 3);
    for s in &mut e.scans {
        s.cloud.color = Some(
            s.cloud
                .positions
                .iter()
                .map(|p| [(p.x * 40.0 + 128.0) as u8, (p.y * 40.0 + 128.0) as u8, 7])
                .collect(),
        );
    }
    let settings = MesherSettings::new(0.08);
    let m = mesh(settings.clone(), &e).unwrap().mesh;
    let colors = m
        .face_colors
        .as_ref()
        .expect("coloured input, coloured faces");
    let points: Vec<[f64; 3]> = e
        .scans
        .iter()
        .flat_map(|s| s.cloud.positions.iter().map(|p| [p.x, p.y, p.z]))
        .collect();
    let all: Vec<[u8; 3]> = e
        .scans
        .iter()
        .flat_map(|s| s.cloud.color.clone().unwrap())
        .collect();
    for t in (0..m.triangle_count()).step_by(97) {
        let [a, b, c] = m.triangle(t);
        let g = (a.coords + b.coords + c.coords) / 3.0;
        let g = [g.x, g.y, g.z];
        let best = (0..points.len())
            .min_by(|&i, &j| {
                dist2(&points[i], &g)
                    .total_cmp(&dist2(&points[j], &g))
                    .then(i.cmp(&j))
            })
            .unwrap();
        assert_eq!(colors[t], all[best], "face {t}");
    }
    let mut inc = MarchingCubesFactory
        .create_incremental(&settings)
        .unwrap()
        .unwrap();
    for s in &e.scans {
        inc.insert(s).unwrap();
        inc.update().unwrap();
    }
    assert!(
        inc.current_mesh() == m,
        "incremental colours differ from batch"
    );
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    assert!(one.install(|| mesh(settings.clone(), &e).unwrap().mesh) == m);
    e.scans[1].cloud.color = None;
    assert!(mesh(settings, &e).unwrap().mesh.face_colors.is_none());
}
