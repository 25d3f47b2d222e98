//! Sensor simulation: determinism, thread-count independence, counts, 3DTK output.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use mb_sim::dtk::{self, UosPose};
use mb_sim::recipes;
use mb_sim::sensor::{ScanPose, Sensor, TerrestrialScanner};
use mb_sim::{simulate_scan, ReturnKind};
use nalgebra::{Point3, Vector3};

fn in_pool<T: Send>(n: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .unwrap()
        .install(f)
}

#[test]
fn deterministic_for_a_seed_and_thread_count_independent() {
    let r = recipes::thermolab(true);
    let base = in_pool(1, || r.simulate_scan(3, 7).unwrap());
    for n in [2, 8] {
        let other = in_pool(n, || r.simulate_scan(3, 7).unwrap());
        assert_eq!(base, other, "{n} threads differ from 1");
    }
    let again = r.simulate_scan(3, 7).unwrap();
    assert_eq!(base, again);
    let different = r.simulate_scan(3, 8).unwrap();
    assert_ne!(
        base.points_in_scan, different.points_in_scan,
        "the seed must matter"
    );
    // Noise-free hits do not depend on the noise draws, only on which rays survived dropout.
    assert!(base.len() > 10_000);
}

#[test]
fn surface_returns_lie_on_the_surface_with_millimetre_noise() {
    let r = recipes::thermogauss(true);
    let scan = r.simulate_scan(0, 1).unwrap();
    let mut sq = 0.0;
    let mut n = 0usize;
    for ((p, t), k) in scan
        .points_in_scan
        .iter()
        .zip(&scan.true_points_in_world)
        .zip(&scan.kind)
        .step_by(13)
    {
        if *k != ReturnKind::Surface {
            continue;
        }
        assert!(r.scene.distance(t) < 1e-9, "true hit off surface");
        // Points are measured from the true pose; the recorded one (scan 0: exact) is stored.
        let e = (scan.true_world_from_scan * p - t).norm();
        // Far grazing hits spread by the footprint: 0.35 mrad · 100 m · tan 85° / √12 ≈ 0.1 m.
        assert!(e < 0.6, "noise {e} m");
        sq += e * e;
        n += 1;
    }
    let rms = (sq / n as f64).sqrt();
    // 3 mm at normal incidence, more on oblique surfaces (the footprint term).
    assert!(rms > 0.002 && rms < 0.008, "rms range noise {rms}");
    assert_eq!(scan.world_from_scan, scan.true_world_from_scan);
    assert!(scan.temperature.iter().all(|t| (-10.0..80.0).contains(t)));
    assert!(scan.reflectance.iter().all(|v| (0.0..=1.0).contains(v)));
    // Every effect shows up in a scan of the square.
    for kind in [
        ReturnKind::Surface,
        ReturnKind::Vegetation,
        ReturnKind::Mixed,
        ReturnKind::Moving,
        ReturnKind::Spurious,
    ] {
        assert!(scan.count(kind) > 0, "no {kind:?} returns");
    }
    assert!(scan.count(ReturnKind::Surface) * 10 > scan.len() * 8);
}

#[test]
fn grazing_dropout_and_max_range() {
    // A flat ground only: with the scanner 1.6 m up, incidence 88° is reached 46 m out, so no
    // surface point lies beyond.
    let mut b = mb_sim::SceneBuilder::new("ground");
    let m = b.material(mb_sim::Material::new("g", 0.3, [9, 9, 9], 10.0, 0.0));
    b.add(
        mb_sim::Shape::Rect(mb_sim::shape::Rect::horizontal(
            -500.0, 500.0, -500.0, 500.0, 0.0, true,
        )),
        m,
    );
    let scene = b.build();
    let sensor = Sensor::Terrestrial(TerrestrialScanner::riegl_vz400(1.0, 0.25));
    let scan = simulate_scan(&scene, &sensor, &ScanPose::new(0.0, 0.0, 1.6, 0.0), 0, 3);
    let surface = |k: &ReturnKind| *k == ReturnKind::Surface;
    let max_r = scan
        .true_points_in_world
        .iter()
        .zip(&scan.kind)
        .filter(|(_, k)| surface(k))
        .map(|(p, _)| (p.x * p.x + p.y * p.y).sqrt())
        .fold(0.0, f64::max);
    assert!(max_r < 1.6 * 88f64.to_radians().tan() + 1e-6, "{max_r}");
    assert!(max_r > 20.0);
    // One continuous surface has no depth edges, hence no mixed pixels.
    assert_eq!(scan.count(ReturnKind::Mixed), 0);
}

#[test]
fn recipe_point_counts_in_range() {
    // The quick variants, fully simulated (the full ones have 16x the rays).
    let q = recipes::thermogauss(true);
    assert_eq!(
        (q.poses.len(), recipes::thermogauss(false).poses.len()),
        (3, 3)
    );
    for i in 0..3 {
        let n = q.simulate_scan(i, 1).unwrap().len();
        assert!(
            (55_000..95_000).contains(&n),
            "thermogauss quick scan {i}: {n}"
        );
    }
    let lab = recipes::thermolab(true);
    assert_eq!(lab.poses.len(), 8);
    let n = lab.simulate_scan(3, 1).unwrap().len();
    assert!((18_000..32_000).contains(&n), "thermolab quick scan: {n}");
    let street = recipes::lidar_street(true);
    assert_eq!(street.poses.len(), 30);
    let n = street.simulate_scan(15, 1).unwrap().len();
    assert!(
        (12_000..25_000).contains(&n),
        "lidar-street quick scan: {n}"
    );
    let table = recipes::tabletop(true);
    let n = table.simulate_scan(0, 1).unwrap().len();
    assert!((200_000..290_000).contains(&n), "tabletop frame: {n}");
}

#[test]
fn lidar_street_moves_along_the_trajectory() {
    let r = recipes::lidar_street(true);
    assert_eq!(r.poses.len(), 30);
    // The world frame is the first scan's sensor frame.
    let first = r.poses[0].position_in_world();
    assert!(first.coords.norm() < 1e-9);
    let last = r.poses[29].position_in_world();
    assert!((last - first).norm() > 100.0);
    let scan = r.simulate_scan(10, 2).unwrap();
    assert!(scan.len() > 3_000, "{}", scan.len());
    for (p, k) in scan.true_points_in_world.iter().zip(&scan.kind) {
        if *k == ReturnKind::Surface {
            assert!(r.scene.distance(p) < 1e-9);
        }
    }
    // The recorded pose is off the true one by about a centimetre.
    let err = (scan.world_from_scan.translation.vector
        - scan.true_world_from_scan.translation.vector)
        .norm();
    assert!(err > 1e-4 && err < 0.05, "{err}");
}

#[test]
fn all_effects_are_thread_count_independent() {
    // Mixed pixels read neighbouring lines, foliage scatters, people move, poses are off,
    // the depth camera quantises: none of it may depend on the number of threads.
    let tg = mb_sim::calibration_profile("thermogauss", "3dtk-sample").unwrap();
    let cam = recipes::tabletop(true);
    let one = in_pool(1, || {
        (
            tg.simulate_scan(1, 4).unwrap(),
            cam.simulate_scan(0, 4).unwrap(),
        )
    });
    for n in [2, 8] {
        let other = in_pool(n, || {
            (
                tg.simulate_scan(1, 4).unwrap(),
                cam.simulate_scan(0, 4).unwrap(),
            )
        });
        assert!(one == other, "{n} threads differ from 1");
    }
    assert!(one.0.count(ReturnKind::Platform) > 0 && one.0.count(ReturnKind::NoEcho) > 0);
}

#[test]
fn depth_camera_quantises_depth_and_casts_projector_shadows() {
    let cam = recipes::tabletop(true);
    let Sensor::DepthCamera(k) = &cam.sensor else {
        panic!("tabletop has a depth camera");
    };
    let scan = cam.simulate_scan(0, 2).unwrap();
    let fb = k.disparity_focal_px * k.baseline_m;
    for p in scan.points_in_scan.iter().step_by(97) {
        // Depth along the optical axis sits on the disparity lattice fb / (m·step).
        let steps = fb / p.x / k.disparity_step_px;
        assert!(
            (steps - steps.round()).abs() < 1e-6,
            "depth {} off the lattice",
            p.x
        );
    }
    // Fewer returns than valid pixels: the projector's shadows beside the boxes, dropouts.
    let valid = (k.width - 7 - 32) * (k.height - 16 - 5);
    assert!(scan.rays_cast == valid && scan.len() < valid && scan.len() > valid * 8 / 10);
}

#[test]
fn foliage_scatters_inside_and_lets_rays_through() {
    // A foliage ball 1.5 m in radius in front of a wall, seen from 10 m.
    let mut b = mb_sim::SceneBuilder::new("crown");
    let wall = b.material(mb_sim::Material::new("wall", 0.6, [9, 9, 9], 10.0, 0.0));
    let leaves =
        b.material(mb_sim::Material::new("leaves", 0.5, [9, 90, 9], 10.0, 0.0).volumetric(0.7));
    b.add(
        mb_sim::Shape::Rect(mb_sim::shape::Rect::new(
            Point3::new(15.0, 0.0, 0.0),
            Vector3::y(),
            Vector3::z(),
            10.0,
            10.0,
        )),
        wall,
    );
    let crown = mb_sim::shape::Sphere {
        center: Point3::new(10.0, 0.0, 0.0),
        radius: 1.5,
    };
    b.add(mb_sim::Shape::Sphere(crown), leaves);
    let scene = b.build();
    let mut scanner = TerrestrialScanner::riegl_vz400(0.25, 0.25);
    scanner.azimuth_range_deg = (-8.0, 8.0);
    scanner.min_elevation_deg = -8.0;
    scanner.max_elevation_deg = 8.0;
    let sensor = Sensor::Terrestrial(scanner);
    let scan = simulate_scan(&scene, &sensor, &ScanPose::new(0.0, 0.0, 0.0, 0.0), 0, 9);
    let mut inside = 0;
    let mut behind = 0;
    for (t, k) in scan.true_points_in_world.iter().zip(&scan.kind) {
        let d = (t - crown.center).norm();
        match k {
            ReturnKind::Vegetation => {
                assert!(
                    d <= crown.radius + 1e-6,
                    "vegetation return outside the crown"
                );
                inside += 1;
            }
            ReturnKind::Surface if t.x > 14.9 && t.y.abs() < 1.0 && t.z.abs() < 1.0 => behind += 1,
            _ => {}
        }
    }
    assert!(inside > 500, "{inside}");
    // The wall right behind the crown centre is seen through gaps.
    assert!(behind > 5, "{behind}");
}
// ---- 3DTK output: a tiny independent parser -------------------------------------------

fn parse_pose(text: &str) -> ([f64; 3], [f64; 3]) {
    let mut lines = text.lines();
    let nums = |l: &str| -> [f64; 3] {
        let v: Vec<f64> = l.split_whitespace().map(|s| s.parse().unwrap()).collect();
        assert_eq!(v.len(), 3);
        [v[0], v[1], v[2]]
    };
    let t = nums(lines.next().unwrap());
    let a = nums(lines.next().unwrap());
    (t, a)
}

fn rot_deg(a: [f64; 3]) -> nalgebra::Matrix3<f64> {
    let [x, y, z] = a.map(f64::to_radians);
    let rx = nalgebra::Matrix3::new(1.0, 0.0, 0.0, 0.0, x.cos(), -x.sin(), 0.0, x.sin(), x.cos());
    let ry = nalgebra::Matrix3::new(y.cos(), 0.0, y.sin(), 0.0, 1.0, 0.0, -y.sin(), 0.0, y.cos());
    let rz = nalgebra::Matrix3::new(z.cos(), -z.sin(), 0.0, z.sin(), z.cos(), 0.0, 0.0, 0.0, 1.0);
    rx * ry * rz
}

#[test]
fn dtk_output_round_trips_through_an_independent_parser() {
    let r = recipes::thermolab(true);
    // Scan 1 turns 45° from scan 0 (the world frame): far from the angles' gimbal lock at 90°.
    let scan = r.simulate_scan(1, 9).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let (path, bytes) = dtk::write_scan(dir.path(), &scan).unwrap();
    assert_eq!(path.file_name().unwrap(), "scan001.3d");
    assert!(bytes > 0);
    let pose_text = std::fs::read_to_string(dir.path().join("scan001.pose")).unwrap();
    let (t, a) = parse_pose(&pose_text);
    // A levelled pose (yaw about the uos y axis) with a registration error of hundredths of
    // a degree in the other angles.
    assert!(
        a[0].abs() < 0.3 && a[2].abs() < 0.3 && a[1].abs() > 1.0,
        "{a:?}"
    );
    let rot = rot_deg(a);
    let text = std::fs::read_to_string(&path).unwrap();
    let mut n = 0;
    for (i, line) in text.lines().enumerate() {
        let v: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(v.len(), 8, "line {i}: {line}");
        let f: Vec<f64> = v.iter().map(|s| s.parse::<f64>().unwrap()).collect();
        for c in &v[4..7] {
            let _: u8 = c.parse().unwrap();
        }
        // uos (cm, scan frame) -> uos world -> metric world (docs/design.md, *Formats read*).
        let w = rot * Vector3::new(f[0], f[1], f[2]) + Vector3::new(t[0], t[1], t[2]);
        let metric = Point3::new(w.z / 100.0, -w.x / 100.0, w.y / 100.0);
        let expected = scan.world_from_scan * scan.points_in_scan[i];
        assert!(
            (metric - expected).norm() < 2e-4,
            "line {i}: {metric} vs {expected}"
        );
        assert!((f[3] - scan.reflectance[i] as f64).abs() < 1e-4);
        assert!((f[7] - scan.temperature[i] as f64).abs() < 0.006);
        n += 1;
    }
    assert_eq!(n, scan.len());
}

#[test]
fn pose_angles_round_trip_for_general_rotations() {
    let mut rng = mb_core::synth::SplitMix64::new(4);
    for _ in 0..200 {
        let (ax, ay, az) = (
            rng.range(-3.0, 3.0),
            rng.range(-1.5, 1.5),
            rng.range(-3.0, 3.0),
        );
        let r = dtk::rotation_xyz(ax, ay, az);
        let (bx, by, bz) = dtk::angles_xyz(&r);
        assert!((dtk::rotation_xyz(bx, by, bz) - r).norm() < 1e-12);
    }
    // A yawed metric pose maps to a pure rotation about uos y.
    let pose = ScanPose::new(1.0, 2.0, 3.0, 40.0);
    let u = UosPose::from_world_from_scan(&pose.world_from_scan());
    assert!((u.translation_cm - Vector3::new(-200.0, 300.0, 100.0)).norm() < 1e-9);
    assert!(u.angles_deg.x.abs() < 1e-9 && u.angles_deg.z.abs() < 1e-9);
    assert!((u.angles_deg.y.abs() - 40.0).abs() < 1e-9);
    let p = Point3::new(0.3, -1.2, 4.5);
    assert!((dtk::metric_from_uos(&dtk::uos_from_metric(&p)) - p).norm() < 1e-15);
}

#[test]
fn fixed_point_formatting_matches_std() {
    let mut rng = mb_core::synth::SplitMix64::new(8);
    for _ in 0..10_000 {
        let v = rng.range(-5000.0, 5000.0);
        for d in [0u32, 2, 3, 4] {
            let mut buf = Vec::new();
            dtk::push_fixed(&mut buf, v, d);
            let s = String::from_utf8(buf).unwrap();
            let parsed: f64 = s.parse().unwrap();
            assert!(
                (parsed - v).abs() <= 0.5 * 10f64.powi(-(d as i32)) + 1e-9,
                "{v} -> {s}"
            );
        }
    }
    let mut buf = Vec::new();
    dtk::push_fixed(&mut buf, -0.00001, 3);
    assert_eq!(buf, b"0.000");
    buf.clear();
    dtk::push_fixed(&mut buf, -12.5, 1);
    assert_eq!(buf, b"-12.5");
}

#[test]
fn written_text_is_thread_count_independent() {
    let r = recipes::thermogauss(true);
    let scan = r.simulate_scan(2, 3).unwrap();
    let one = in_pool(1, || dtk::format_points(&scan));
    for n in [2, 8] {
        assert!(
            one == in_pool(n, || dtk::format_points(&scan)),
            "{n} threads"
        );
    }
    assert_eq!(one.iter().filter(|&&b| b == b'\n').count(), scan.len());
}
