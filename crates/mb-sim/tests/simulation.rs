//! Sensor simulation: determinism, thread-count independence, counts, 3DTK output.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use mb_sim::dtk::{self, UosPose};
use mb_sim::recipes;
use mb_sim::sensor::{estimate_points, ScanPose, Sensor, TerrestrialScanner};
use mb_sim::simulate_scan;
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
fn hits_lie_on_the_surface_and_noise_is_millimetres() {
    let r = recipes::thermogauss(true);
    let scan = r.simulate_scan(0, 1).unwrap();
    let world_from_scan = scan.world_from_scan;
    let mut sq = 0.0;
    for (p, t) in scan
        .points_in_scan
        .iter()
        .zip(&scan.true_points_in_world)
        .step_by(13)
    {
        assert!(r.scene.distance(t) < 1e-9, "true hit off surface");
        let e = (world_from_scan * p - t).norm();
        assert!(e < 0.03, "noise {e} too large for sigma 3 mm");
        sq += e * e;
    }
    let rms = (sq / (scan.len() / 13) as f64).sqrt();
    assert!(rms > 0.002 && rms < 0.004, "rms range noise {rms}");
    assert!(scan.temperature.iter().all(|t| (-10.0..80.0).contains(t)));
    assert!(scan.reflectance.iter().all(|v| (0.0..=1.0).contains(v)));
}

#[test]
fn grazing_dropout_and_max_range() {
    // A flat ground only: with the scanner 1.6 m up, incidence 88° is reached 46 m out, so no
    // point lies beyond; points beyond 75° (6 m) are thinned.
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
    let max_r = scan
        .true_points_in_world
        .iter()
        .map(|p| (p.x * p.x + p.y * p.y).sqrt())
        .fold(0.0, f64::max);
    assert!(max_r < 1.6 * 88f64.to_radians().tan() + 1e-6, "{max_r}");
    assert!(max_r > 20.0);
}

#[test]
fn recipe_point_counts_in_range() {
    // Estimated from a strided subset of the full-resolution rays (cheap in a debug test).
    let r = recipes::thermogauss(false);
    assert_eq!(r.poses.len(), 3);
    for p in &r.poses {
        let est = estimate_points(&r.scene, &r.sensor, p, 8);
        println!("thermogauss estimate {est}");
        assert!(
            (1.0e6..1.45e6).contains(&est),
            "thermogauss scan estimate {est}"
        );
    }
    let lab = recipes::thermolab(false);
    assert_eq!(lab.poses.len(), 8);
    for p in &lab.poses {
        let est = estimate_points(&lab.scene, &lab.sensor, p, 4);
        println!("thermolab estimate {est}");
        assert!(
            (3.0e5..4.5e5).contains(&est),
            "thermolab scan estimate {est}"
        );
    }
    let street = recipes::lidar_street(false);
    assert!(street.poses.len() >= 100);
    let est = estimate_points(&street.scene, &street.sensor, &street.poses[60], 2);
    println!("street estimate {est}");
    assert!(
        (2.5e4..5.0e4).contains(&est),
        "lidar-street scan estimate {est}"
    );
    // Real counts of a quick scan match the estimate.
    let q = recipes::thermogauss(true);
    let real = q.simulate_scan(1, 5).unwrap().len() as f64;
    let est = estimate_points(&q.scene, &q.sensor, &q.poses[1], 1);
    assert!(
        (real - est).abs() / est < 0.02,
        "real {real} vs estimate {est}"
    );
}

#[test]
fn lidar_street_moves_along_the_trajectory() {
    let r = recipes::lidar_street(true);
    assert_eq!(r.poses.len(), 30);
    let first = r.poses[0].position_in_world;
    let last = r.poses[29].position_in_world;
    assert!((last - first).norm() > 100.0);
    let scan = r.simulate_scan(10, 2).unwrap();
    assert!(scan.len() > 3_000, "{}", scan.len());
    assert!(scan
        .true_points_in_world
        .iter()
        .all(|p| r.scene.distance(p) < 1e-9));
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
    let scan = r.simulate_scan(2, 9).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let (path, bytes) = dtk::write_scan(dir.path(), &scan).unwrap();
    assert_eq!(path.file_name().unwrap(), "scan002.3d");
    assert!(bytes > 0);
    let pose_text = std::fs::read_to_string(dir.path().join("scan002.pose")).unwrap();
    let (t, a) = parse_pose(&pose_text);
    // Yaw-only pose: rotation about the uos y axis only, and non-zero.
    assert!(
        a[0].abs() < 1e-9 && a[2].abs() < 1e-9 && a[1].abs() > 1.0,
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
        // uos (cm, scan frame) -> uos world -> metric world (DESIGN §5).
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
