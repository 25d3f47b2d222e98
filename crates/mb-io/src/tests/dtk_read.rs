//! 3DTK scan folders: poses, variants, ranges, located errors, the real sample.

use std::path::PathBuf;

use nalgebra::{Point3, Vector3};

use super::*;

// ---------------------------------------------------------------------------------------------
// 3DTK
// ---------------------------------------------------------------------------------------------

#[test]
fn dtk_pose_matches_hand_computation() {
    // θ = (0, 90°, 0), t = (100, 0, 0) cm, point (10, 0, 0) cm in the uos frame.
    // Ry(90°) = [[0,0,1],[0,1,0],[-1,0,0]], so R·p = (0, 0, -10) and world_uos = (100, 0, -10).
    // Metric: x = z/100 = -0.1, y = -x/100 = -1.0, z = y/100 = 0.0.
    // Sensor origin: t = (100, 0, 0) cm → (0, -1, 0) m.
    let d = tmp();
    write(d.path(), "scan000.3d", "10 0 0\n");
    write(d.path(), "scan000.pose", "100 0 0\n0 90 0\n");
    let l = read(d.path()).unwrap();
    assert_eq!(l.format, "3dtk uos");
    let s = &l.ensemble.scans[0];
    assert_close(s.cloud.positions[0], Point3::new(-0.1, -1.0, 0.0), 1e-12);
    assert_close(
        s.sensor_origin_in_world.unwrap(),
        Point3::new(0.0, -1.0, 0.0),
        1e-12,
    );
    // The pose applied to the metric scan point gives the same world point.
    let p_scan = dtk::uos_to_metric([10.0, 0.0, 0.0]);
    assert_close(s.world_from_scan * p_scan, s.cloud.positions[0], 1e-12);

    // θ = (0, 0, 90°), t = 0, point (10, 0, 0): Rz(90°)·p = (0, 10, 0) uos → metric (0, 0, 0.1).
    let d = tmp();
    write(d.path(), "scan000.3d", "10 0 0\n");
    write(d.path(), "scan000.pose", "0 0 0\n0 0 90\n");
    let l = read(d.path()).unwrap();
    assert_close(
        l.ensemble.scans[0].cloud.positions[0],
        Point3::new(0.0, 0.0, 0.1),
        1e-12,
    );

    // θ = (90°, 0, 0), t = (0, 50, 0), point (0, 10, 0): Rx(90°)·p = (0, 0, 10) → (0, 50, 10)
    // → metric (0.1, 0, 0.5).
    let d = tmp();
    write(d.path(), "scan000.3d", "0 10 0\n");
    write(d.path(), "scan000.pose", "0 50 0\n90 0 0\n");
    let l = read(d.path()).unwrap();
    assert_close(
        l.ensemble.scans[0].cloud.positions[0],
        Point3::new(0.1, 0.0, 0.5),
        1e-12,
    );
}

#[test]
fn dtk_composed_rotation_order_is_rx_ry_rz() {
    // R = Rx(90)·Ry(90): p = (10, 0, 0): Ry(90)·p = (0, 0, -10); Rx(90)·(0,0,-10) = (0, 10, 0)
    // → metric (0, 0, 0.1).
    let d = tmp();
    write(d.path(), "scan000.3d", "10 0 0\n");
    write(d.path(), "scan000.pose", "0 0 0\n90 90 0\n");
    let l = read(d.path()).unwrap();
    assert_close(
        l.ensemble.scans[0].cloud.positions[0],
        Point3::new(0.0, 0.0, 0.1),
        1e-12,
    );
}

#[test]
fn dtk_frames_last_line_wins_over_pose() {
    let d = tmp();
    write(d.path(), "scan000.3d", "10 0 0\n");
    write(d.path(), "scan000.pose", "0 0 0\n0 0 0\n");
    // Column-major Ry(90°) with t = (100, 0, 0): columns (0,0,-1,0) (0,1,0,0) (1,0,0,0)
    // (100,0,0,1). The first line (identity) is an earlier registration step.
    write(
        d.path(),
        "scan000.frames",
        "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1 2\n0 0 -1 0 0 1 0 0 1 0 0 0 100 0 0 1 2\n",
    );
    let l = read(d.path()).unwrap();
    assert_close(
        l.ensemble.scans[0].cloud.positions[0],
        Point3::new(-0.1, -1.0, 0.0),
        1e-12,
    );
    // A frames file alone is enough (no .pose).
    std::fs::remove_file(d.path().join("scan000.pose")).unwrap();
    assert!(read(d.path()).is_ok());
    // A non-rigid frame is refused with the line.
    write(
        d.path(),
        "scan000.frames",
        "2 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1 2\n",
    );
    let e = err(d.path());
    assert!(
        e.contains("scan000.frames line 1") && e.contains("not a rigid"),
        "{e}"
    );
}

#[test]
fn dtk_variants_and_old_header() {
    let d = tmp();
    write(d.path(), "scan000.3d", "1 x 2\n100 0 0 5.5\n0 100 0 6.5\n");
    write(d.path(), "scan000.pose", "0 0 0\n0 0 0\n");
    write(d.path(), "scan001.3d", "100 0 0 1 2 3\n");
    write(d.path(), "scan001.pose", "0 0 0\n0 0 0\n");
    write(
        d.path(),
        "scan002.3d",
        "# comment\n\n100 0 0 7 10 20 30 21.5\r\n",
    );
    write(d.path(), "scan002.pose", "0 0 0\n0 0 0\n");
    let l = read(d.path()).unwrap();
    assert_eq!(l.format, "3dtk uosr+uos_rgb+uos_rrgbt");
    let s = &l.ensemble.scans;
    assert_eq!(s.len(), 3);
    assert_eq!(s[0].cloud.len(), 2);
    assert_eq!(s[0].cloud.intensity, Some(vec![5.5, 6.5]));
    assert_close(s[0].cloud.positions[0], Point3::new(0.0, -1.0, 0.0), 1e-12);
    assert_close(s[0].cloud.positions[1], Point3::new(0.0, 0.0, 1.0), 1e-12);
    assert_eq!(s[1].cloud.color, Some(vec![[1, 2, 3]]));
    assert_eq!(s[2].cloud.intensity, Some(vec![7.0]));
    assert_eq!(s[2].cloud.color, Some(vec![[10, 20, 30]]));
    assert_eq!(s[2].cloud.temperature, Some(vec![21.5]));
    assert_eq!(s[2].name, "scan002");

    // uosr with temperature in the fourth column.
    let opts = ReadOptions {
        reflectance_is_temperature: true,
        start: Some(0),
        end: Some(0),
        ..ReadOptions::default()
    };
    let l = read_input(d.path(), &opts).unwrap();
    assert_eq!(l.ensemble.scans.len(), 1);
    assert_eq!(l.ensemble.scans[0].cloud.temperature, Some(vec![5.5, 6.5]));
    assert_eq!(l.ensemble.scans[0].cloud.intensity, None);
}

#[test]
fn dtk_scan_range_and_single_file() {
    let d = tmp();
    for i in 0..4 {
        write(d.path(), &format!("scan{i:03}.3d"), format!("{i} 0 0\n"));
        write(d.path(), &format!("scan{i:03}.pose"), "0 0 0\n0 0 0\n");
    }
    let opts = ReadOptions {
        start: Some(1),
        end: Some(2),
        ..ReadOptions::default()
    };
    let l = read_input(d.path(), &opts).unwrap();
    let names: Vec<&str> = l.ensemble.scans.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(names, ["scan001", "scan002"]);
    let opts = ReadOptions {
        start: Some(7),
        ..ReadOptions::default()
    };
    let e = read_input(d.path(), &opts).unwrap_err().to_string();
    assert!(e.contains("no scanNNN.3d files in range 7..=end"), "{e}");
    // One file of the folder.
    let l = read(&d.path().join("scan003.3d")).unwrap();
    assert_eq!(l.ensemble.scans.len(), 1);
    assert_close(
        l.ensemble.scans[0].cloud.positions[0],
        Point3::new(0.0, -0.03, 0.0),
        1e-12,
    );
}

#[test]
fn dtk_missing_pose_names_the_file() {
    let d = tmp();
    write(d.path(), "scan000.3d", "1 2 3\n");
    write(d.path(), "scan000.pose", "0 0 0\n0 0 0\n");
    write(d.path(), "scan001.3d", "1 2 3\n");
    let e = err(d.path());
    assert!(
        e.contains("missing pose file") && e.contains("scan001.pose") && e.contains("scan001"),
        "{e}"
    );
    // A malformed pose file names its line.
    write(d.path(), "scan001.pose", "0 0 0\n0 0\n");
    let e = err(d.path());
    assert!(
        e.contains("scan001.pose line 2") && e.contains("expected 3 numbers"),
        "{e}"
    );
    write(d.path(), "scan001.pose", "0 0 zero\n0 0 0\n");
    let e = err(d.path());
    assert!(
        e.contains("scan001.pose line 1: field 3 'zero' is not a number"),
        "{e}"
    );
}

#[test]
fn dtk_bad_lines_are_located() {
    let d = tmp();
    write(d.path(), "scan000.pose", "0 0 0\n0 0 0\n");
    write(d.path(), "scan000.3d", "1 2 3\n4 5 6\n7 abc 9\n");
    let e = err(d.path());
    assert!(
        e.ends_with("scan000.3d line 3: field 2 'abc' is not a number"),
        "{e}"
    );
    write(d.path(), "scan000.3d", "1 2 3\n4 5 6\n# c\n7 8\n");
    let e = err(d.path());
    assert!(
        e.contains("scan000.3d line 4: expected 3 fields (3dtk uos: x y z) but found 2"),
        "{e}"
    );
    write(d.path(), "scan000.3d", "1 2 3 4 5\n");
    let e = err(d.path());
    assert!(e.contains("line 1") && e.contains("uos_rrgbt 8"), "{e}");
    // Non-finite: dropped and counted, or an error with the line.
    write(d.path(), "scan000.3d", "1 2 3\nnan 5 6\n7 inf 9\n1 1 1\n");
    let l = read(d.path()).unwrap();
    assert_eq!(l.ensemble.point_count(), 2);
    assert_eq!(l.dropped_nonfinite, 2);
    assert_eq!(l.warnings.len(), 1);
    assert!(
        l.warnings[0].contains("dropped 2 points"),
        "{:?}",
        l.warnings
    );
    let strict = ReadOptions {
        strict_nonfinite: true,
        ..ReadOptions::default()
    };
    let e = read_input(d.path(), &strict).unwrap_err().to_string();
    assert!(e.contains("scan000.3d line 2: non-finite"), "{e}");
    // An error deep in a multi-chunk file reports the right line.
    let mut big = String::new();
    for i in 0..150_000 {
        big.push_str(&format!("{i}.5 1.25 -3\n"));
    }
    big.push_str("1 2 x3\n");
    write(d.path(), "scan000.3d", &big);
    let e = err(d.path());
    assert!(e.contains("line 150001: field 3 'x3'"), "{e}");
}

pub(crate) fn synthetic_scan_text(n: usize) -> String {
    let mut rng = mb_core::synth::SplitMix64::new(7);
    let mut s = String::with_capacity(n * 48);
    for _ in 0..n {
        use std::fmt::Write;
        let x = rng.uniform() * 2000.0 - 1000.0;
        let y = rng.uniform() * 500.0;
        let z = rng.uniform() * 2000.0 - 1000.0;
        let _ = writeln!(
            s,
            "{x:.4} {y:.4} {z:.4} {:.3} {} {} {} {:.2}",
            rng.uniform(),
            (rng.uniform() * 255.0) as u8,
            (rng.uniform() * 255.0) as u8,
            (rng.uniform() * 255.0) as u8,
            rng.uniform() * 40.0
        );
    }
    s
}

#[test]
fn dtk_parse_is_identical_for_any_thread_count() {
    let text = synthetic_scan_text(60_000);
    let pose = dtk::metric_pose_from_uos(
        &dtk::uos_rotation_from_degrees([3.0, 40.0, -7.0]),
        &Vector3::new(120.0, -30.0, 999.0),
    );
    let d = tmp();
    write(d.path(), "scan000.3d", &text);
    write(d.path(), "scan000.pose", "120 -30 999\n3 40 -7\n");
    let run = |n: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
            .install(|| read(d.path()).unwrap().ensemble.scans.remove(0))
    };
    let a = run(1);
    assert_eq!(a.cloud.len(), 60_000);
    assert!(a.cloud.validate().is_ok());
    assert_eq!(a, run(2));
    assert_eq!(a, run(8));
    // Brute-force oracle: std parsing, the documented formula, nalgebra's isometry.
    for (i, line) in text.lines().enumerate().step_by(997) {
        let v: Vec<f64> = line
            .split_whitespace()
            .map(|t| t.parse().unwrap())
            .collect();
        let expect = pose * dtk::uos_to_metric([v[0], v[1], v[2]]);
        assert_close(a.cloud.positions[i], expect, 1e-9);
        assert_eq!(a.cloud.temperature.as_ref().unwrap()[i], v[7] as f32);
    }
}

#[test]
fn dtk_streams_multi_block_files_exactly() {
    // > 8 MiB, so the reader carries partial lines across blocks and sums line numbers.
    let n = 230_000;
    let text = synthetic_scan_text(n);
    assert!(text.len() > crate::bytes::BLOCK_BYTES);
    let d = tmp();
    write(d.path(), "scan000.pose", "0 0 0\n0 0 0\n");
    write(d.path(), "scan000.3d", &text);
    let l = read(d.path()).unwrap();
    let c = &l.ensemble.scans[0].cloud;
    assert_eq!(c.len(), n);
    let lines: Vec<&str> = text.lines().collect();
    for i in (0..n).step_by(1009).chain([n - 1]) {
        let v: Vec<f64> = lines[i]
            .split_whitespace()
            .map(|t| t.parse().unwrap())
            .collect();
        assert_eq!(
            c.positions[i],
            dtk::uos_to_metric([v[0], v[1], v[2]]),
            "line {}",
            i + 1
        );
        assert_eq!(
            c.color.as_ref().unwrap()[i],
            [v[4] as u8, v[5] as u8, v[6] as u8]
        );
    }
    // An error in the second block names the right line.
    let mut bad = text.clone();
    bad.push_str("1 2 3 4 5 6 7 oops\n");
    write(d.path(), "scan000.3d", &bad);
    let e = err(d.path());
    assert!(
        e.contains(&format!("line {}: field 8 'oops'", n + 1)),
        "{e}"
    );
}

#[test]
fn dtk_metric_uos_round_trip() {
    let p = Point3::new(1.5, -2.25, 3.0);
    assert_eq!(dtk::uos_to_metric(dtk::metric_to_uos(&p)), p);
}

pub(crate) fn sample_dir() -> PathBuf {
    shared_data("3dtk-sample")
}

#[test]
fn dtk_reads_the_real_sample() {
    let dir = sample_dir();
    if !dir.is_dir() {
        println!(
            "SKIPPED dtk_reads_the_real_sample: {} is absent",
            dir.display()
        );
        return;
    }
    let l = read(&dir).unwrap();
    assert_eq!(l.format, "3dtk uos");
    assert_eq!(l.ensemble.scans.len(), 3);
    assert_eq!(l.ensemble.point_count(), 244_080);
    for s in &l.ensemble.scans {
        assert_eq!(s.cloud.len(), 81_360);
        assert!(s.cloud.validate().is_ok());
    }
    assert_eq!(l.dropped_nonfinite, 0);
    // scan000 has the identity pose: first point "10.1 0 0" (cm) → (0, -0.101, 0) m.
    let s0 = &l.ensemble.scans[0];
    assert_close(s0.cloud.positions[0], Point3::new(0.0, -0.101, 0.0), 1e-12);
    assert_close(s0.sensor_origin_in_world.unwrap(), Point3::origin(), 1e-12);
    // scan001.pose: t = (-3.10605, -7.50803, 156.917) cm → (1.56917, 0.0310605, -0.0750803) m.
    assert_close(
        l.ensemble.scans[1].sensor_origin_in_world.unwrap(),
        Point3::new(1.56917, 0.0310605, -0.0750803),
        1e-12,
    );
    let b = l.ensemble.bounds().unwrap();
    assert!(b.diagonal() > 1.0 && b.diagonal() < 1000.0, "{b:?}");
}
