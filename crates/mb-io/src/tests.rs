//! Unit and integration tests of the readers and writers (in-crate, so the byte-level parsers
//! can be fuzzed without files).

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use mb_core::{FaceScalar, PointCloud, TriangleMesh};
use nalgebra::{Isometry3, Point3, Vector3};

use super::*;

fn tmp() -> tempfile::TempDir {
    tempfile::tempdir().unwrap()
}

fn write(dir: &Path, name: &str, bytes: impl AsRef<[u8]>) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

fn read(path: &Path) -> Result<Loaded, IoError> {
    read_input(path, &ReadOptions::default())
}

fn err(path: &Path) -> String {
    match read(path) {
        Ok(l) => panic!("expected an error, got {} points", l.ensemble.point_count()),
        Err(e) => e.to_string(),
    }
}

fn assert_close(a: Point3<f64>, b: Point3<f64>, tol: f64) {
    assert!((a - b).norm() <= tol, "{a} vs {b}");
}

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

fn synthetic_scan_text(n: usize) -> String {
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
    let run = |n: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
            .install(|| {
                dtk::parse_scan_bytes(
                    Path::new("mem.3d"),
                    "scan000",
                    text.as_bytes(),
                    pose,
                    &ReadOptions::default(),
                )
                .unwrap()
                .scan
            })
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
    assert!(text.len() > table::BLOCK_BYTES);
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

fn sample_dir() -> PathBuf {
    PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/data/3dtk-sample"
    ))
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

// ---------------------------------------------------------------------------------------------
// PLY
// ---------------------------------------------------------------------------------------------

fn attr_cloud(n: usize) -> PointCloud {
    let mut rng = mb_core::synth::SplitMix64::new(3);
    let positions: Vec<Point3<f64>> = (0..n)
        .map(|_| {
            Point3::new(
                (rng.uniform() * 100.0) as f32 as f64,
                (rng.uniform() * 10.0 - 5.0) as f32 as f64,
                (rng.uniform() * 3.0) as f32 as f64,
            )
        })
        .collect();
    PointCloud {
        intensity: Some((0..n).map(|i| i as f32 * 0.5).collect()),
        temperature: Some((0..n).map(|i| 20.0 + i as f32 * 0.01).collect()),
        color: Some((0..n).map(|i| [i as u8, (i * 7) as u8, 255]).collect()),
        normals: Some(
            (0..n)
                .map(|i| Vector3::new(0.0, (i as f32).sin(), (i as f32).cos()))
                .collect(),
        ),
        positions,
    }
}

#[test]
fn ply_cloud_round_trip_binary_and_ascii_with_georef() {
    let d = tmp();
    let cloud = attr_cloud(500);
    for binary in [true, false] {
        let p = d.path().join(if binary { "b.ply" } else { "a.ply" });
        let opts = WriteOptions {
            georef_offset: Vector3::new(500_000.0, 5_000_000.0, 12.5),
        };
        let bytes = write_cloud_ply_with(&p, &cloud, binary, &opts).unwrap();
        assert_eq!(bytes, std::fs::metadata(&p).unwrap().len());
        let l = read(&p).unwrap();
        assert_eq!(
            l.format,
            if binary {
                "ply binary_little_endian"
            } else {
                "ply ascii"
            }
        );
        assert_eq!(l.ensemble.georef_offset, opts.georef_offset);
        let back = &l.ensemble.scans[0].cloud;
        assert_eq!(back, &cloud, "binary={binary}");
    }
    // Plain write: no georef comment.
    let p = d.path().join("plain.ply");
    write_cloud_ply(
        &p,
        &PointCloud::from_positions(vec![Point3::new(1.0, 2.0, 3.0)]),
        true,
    )
    .unwrap();
    let text = String::from_utf8_lossy(&std::fs::read(&p).unwrap()).into_owned();
    assert!(!text.contains("georef"));
    assert_eq!(read(&p).unwrap().ensemble.georef_offset, Vector3::zeros());
}

/// A PLY with big-endian doubles, an element before the vertices, extra properties of every
/// kind (including a list in the vertex element) and float colours.
fn big_endian_ply() -> Vec<u8> {
    let mut b = b"ply\r\nformat binary_big_endian 1.0\r\ncomment made by hand\r\nobj_info x\r\n\
element camera 1\r\nproperty float view_x\r\nproperty list uchar int junk\r\n\
element vertex 2\r\nproperty double x\r\nproperty double y\r\nproperty double z\r\n\
property list ushort float extra\r\nproperty float scalar_intensity\r\nproperty float red\r\n\
property float green\r\nproperty float blue\r\nproperty short weird\r\n\
element face 0\r\nproperty list uchar uint vertex_indices\r\nend_header\r\n"
        .to_vec();
    // camera: view_x, list of 2 ints
    b.extend_from_slice(&1.5f32.to_be_bytes());
    b.push(2);
    b.extend_from_slice(&7i32.to_be_bytes());
    b.extend_from_slice(&8i32.to_be_bytes());
    for (i, (x, y, z)) in [(1.0f64, 2.0f64, 3.0f64), (-4.5, 5.25, 1e-3)]
        .into_iter()
        .enumerate()
    {
        for c in [x, y, z] {
            b.extend_from_slice(&c.to_be_bytes());
        }
        b.extend_from_slice(&(i as u16 + 1).to_be_bytes());
        for k in 0..=i {
            b.extend_from_slice(&(k as f32).to_be_bytes());
        }
        b.extend_from_slice(&(10.0f32 + i as f32).to_be_bytes());
        for c in [1.0f32, 0.5, 0.0] {
            b.extend_from_slice(&c.to_be_bytes());
        }
        b.extend_from_slice(&(-3i16).to_be_bytes());
    }
    b
}

#[test]
fn ply_big_endian_doubles_extra_properties() {
    let d = tmp();
    let p = write(d.path(), "be.ply", big_endian_ply());
    let l = read(&p).unwrap();
    assert_eq!(l.format, "ply binary_big_endian");
    let c = &l.ensemble.scans[0].cloud;
    assert_eq!(
        c.positions,
        vec![Point3::new(1.0, 2.0, 3.0), Point3::new(-4.5, 5.25, 1e-3)]
    );
    assert_eq!(c.intensity, Some(vec![10.0, 11.0]));
    assert_eq!(c.color, Some(vec![[255, 128, 0], [255, 128, 0]]));
    assert_eq!(c.normals, None);
    assert_eq!(l.ensemble.scans[0].name, "be");
    // Truncating the body anywhere is a located error, never a panic.
    let full = big_endian_ply();
    let hdr_len = parse_header_len(&full);
    for cut in hdr_len..full.len() {
        let p = write(d.path(), "cut.ply", &full[..cut]);
        let e = err(&p);
        assert!(
            e.contains("truncated at byte") || e.contains("header claims"),
            "{cut}: {e}"
        );
    }
}

fn parse_header_len(b: &[u8]) -> usize {
    let pat = b"end_header";
    let i = b.windows(pat.len()).position(|w| w == pat).unwrap();
    b[i..].iter().position(|&c| c == b'\n').unwrap() + i + 1
}

fn sample_mesh() -> TriangleMesh {
    let vertices = vec![
        Point3::new(0.0, 0.0, 0.0),
        Point3::new(1.0, 0.0, 0.0),
        Point3::new(1.0, 1.0, 0.0),
        Point3::new(0.0, 1.0, 0.25),
    ];
    let mut m = TriangleMesh {
        vertices,
        triangles: vec![[0, 1, 2], [0, 2, 3]],
        face_colors: Some(vec![[255, 0, 0], [1, 2, 3]]),
        face_scalars: vec![
            FaceScalar {
                name: "planarity".into(),
                values: vec![0.9, 0.125],
            },
            FaceScalar {
                name: "temperature".into(),
                values: vec![21.5, -3.0],
            },
        ],
        ..TriangleMesh::default()
    };
    m.face_normals = Some(m.computed_face_normals());
    m
}

#[test]
fn ply_mesh_round_trip_binary_and_ascii() {
    let d = tmp();
    let m = sample_mesh();
    for f in [MeshFormat::PlyBinary, MeshFormat::PlyAscii] {
        let p = d.path().join(format!("{f:?}.ply"));
        let n = write_mesh(&p, &m, f).unwrap();
        assert_eq!(n, std::fs::metadata(&p).unwrap().len());
        let back = read_mesh_ply(&p).unwrap();
        assert_eq!(back, m, "{f:?}");
        // The same file read as a cloud gives the vertices.
        let l = read(&p).unwrap();
        assert_eq!(l.ensemble.scans[0].cloud.positions, m.vertices);
    }
    // Binary layout: header + 4 × 12 + 2 × (1 + 12 + 12 + 3 + 8).
    let p = d.path().join("PlyBinary.ply");
    let bytes = std::fs::read(&p).unwrap();
    assert_eq!(bytes.len() - parse_header_len(&bytes), 4 * 12 + 2 * 36);
    let text = String::from_utf8_lossy(&bytes[..parse_header_len(&bytes)]).into_owned();
    assert!(
        text.contains("property list uchar int vertex_indices"),
        "{text}"
    );
    assert!(text.contains("property float planarity\nproperty float temperature\n"));
    // A bare mesh has just the two elements.
    let bare = TriangleMesh {
        vertices: m.vertices.clone(),
        triangles: m.triangles.clone(),
        ..TriangleMesh::default()
    };
    write_mesh(&p, &bare, MeshFormat::PlyBinary).unwrap();
    assert_eq!(read_mesh_ply(&p).unwrap(), bare);
    // Georef comment.
    let opts = WriteOptions {
        georef_offset: Vector3::new(1.0, 2.0, 3.0),
    };
    write_mesh_with(&p, &bare, MeshFormat::PlyBinary, &opts).unwrap();
    let head = std::fs::read(&p).unwrap();
    assert!(String::from_utf8_lossy(&head).contains("comment georef_offset 1 2 3\n"));
}

#[test]
fn ply_reads_peer_meshes() {
    // PCL/VTK style: double vertices, `uint` indices with `uchar` counts, a quad, plus an
    // Open3D-style `vertex_index` with int counts, little endian.
    let d = tmp();
    let mut b = b"ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty double x\n\
property double y\nproperty double z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n\
element face 2\nproperty list uchar uint vertex_indices\nelement edge 1\nproperty int a\nend_header\n"
        .to_vec();
    for (x, y) in [(0.0f64, 0.0f64), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        for c in [x, y, 0.5] {
            b.extend_from_slice(&c.to_le_bytes());
        }
        b.extend_from_slice(&[1, 2, 3]);
    }
    b.push(4);
    for i in [0u32, 1, 2, 3] {
        b.extend_from_slice(&i.to_le_bytes());
    }
    b.push(3);
    for i in [0u32, 2, 1] {
        b.extend_from_slice(&i.to_le_bytes());
    }
    b.extend_from_slice(&9i32.to_le_bytes());
    let p = write(d.path(), "pcl.ply", &b);
    let m = read_mesh_ply(&p).unwrap();
    assert_eq!(m.vertices.len(), 4);
    assert_eq!(m.vertices[2], Point3::new(1.0, 1.0, 0.5));
    assert_eq!(m.triangles, vec![[0, 1, 2], [0, 2, 3], [0, 2, 1]]);
    assert!(m.validate().is_ok());

    let text = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
property float z\nelement face 1\nproperty list int int vertex_index\nproperty float quality\n\
end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 0.75\n";
    let p = write(d.path(), "o3d.ply", text);
    let m = read_mesh_ply(&p).unwrap();
    assert_eq!(m.triangles, vec![[0, 1, 2]]);
    assert_eq!(m.face_scalar("quality"), Some(&[0.75f32][..]));
    // An index out of range is located.
    let p = write(d.path(), "bad.ply", text.replace("3 0 1 2", "3 0 1 7"));
    let e = read_mesh_ply(&p).unwrap_err().to_string();
    assert!(
        e.contains("bad.ply line 14") && e.contains("face 0 refers to vertex 7"),
        "{e}"
    );
}

#[test]
fn ply_bad_headers() {
    let d = tmp();
    let cases: &[(&str, &[u8], &str)] = &[
        ("magic.ply", b"plx\nformat ascii 1.0\n", "magic.ply line 1: bad magic"),
        (
            "fmt.ply",
            b"ply\nformat binary_middle_endian 1.0\nend_header\n",
            "fmt.ply line 2: unknown format line 'format binary_middle_endian 1.0'",
        ),
        (
            "type.ply",
            b"ply\nformat ascii 1.0\nelement vertex 1\nproperty flot x\nend_header\n",
            "type.ply line 4: bad property type 'flot'",
        ),
        (
            "end.ply",
            b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n",
            "end.ply line 4: missing end_header",
        ),
        (
            "count.ply",
            b"ply\nformat ascii 1.0\nelement vertex many\nend_header\n",
            "count.ply line 3: element 'vertex' count 'many'",
        ),
        (
            "novert.ply",
            b"ply\nformat ascii 1.0\nelement face 0\nend_header\n",
            "no 'element vertex'",
        ),
        (
            "noz.ply",
            b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n",
            "no scalar property 'z'",
        ),
    ];
    for (name, bytes, want) in cases {
        let p = write(d.path(), name, bytes);
        let e = err(&p);
        assert!(e.contains(want), "{name}: {e}");
    }
}

#[test]
fn ply_huge_claim_fails_fast_without_allocating() {
    let d = tmp();
    let mut b = b"ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\n\
property float x\nproperty float y\nproperty float z\nend_header\n"
        .to_vec();
    let hdr = b.len();
    b.extend(std::iter::repeat_n(0u8, 3456));
    let p = write(d.path(), "cloud.ply", &b);
    let t = Instant::now();
    let e = err(&p);
    assert!(t.elapsed() < Duration::from_secs(2));
    assert_eq!(
        e,
        format!(
            "{}: header claims 1000000000000 vertices (element 'vertex') of 12 bytes but only \
             3456 bytes follow the header at byte {hdr}",
            p.display()
        )
    );
    // Same for meshes, faces and ascii bodies.
    let e = read_mesh_ply(&p).unwrap_err().to_string();
    assert!(e.contains("header claims 1000000000000 vertices"), "{e}");
    let text = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
property float z\nelement face 1000000000000\nproperty list uchar int vertex_indices\n\
end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    let p = write(d.path(), "faces.ply", text);
    let t = Instant::now();
    let e = read_mesh_ply(&p).unwrap_err().to_string();
    assert!(t.elapsed() < Duration::from_secs(2));
    assert!(e.contains("header claims 1000000000000 faces"), "{e}");
    let p = write(
        d.path(),
        "ascii.ply",
        text.replace("vertex 3", "vertex 1000000000000"),
    );
    assert!(err(&p).contains("header claims 1000000000000 vertices"));
}

#[test]
fn ply_truncated_and_bad_values() {
    let d = tmp();
    let p = d.path().join("m.ply");
    write_mesh(&p, &sample_mesh(), MeshFormat::PlyBinary).unwrap();
    let full = std::fs::read(&p).unwrap();
    let p2 = write(d.path(), "t.ply", &full[..full.len() - 5]);
    let e = read_mesh_ply(&p2).unwrap_err().to_string();
    assert!(
        e.contains("t.ply: truncated at byte") && e.contains("element 'face' record 1"),
        "{e}"
    );

    let text = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n\
property float z\nend_header\n0 0 0\n1 zz 0\n";
    let p = write(d.path(), "nn.ply", text);
    assert!(err(&p).ends_with("nn.ply line 9: field 2 'zz' is not a number"));
    let p = write(
        d.path(),
        "short.ply",
        text.replace("0 0 0\n1 zz 0", "0.0 0.0 0.0\n1.5 2.5"),
    );
    let e = err(&p);
    assert!(
        e.contains("short.ply line 9") && e.contains("field 3 (z) is missing"),
        "{e}"
    );
    // Non-finite vertices: dropped and counted, strict names the vertex.
    let p = write(d.path(), "nan.ply", text.replace("1 zz 0", "1 nan 0"));
    let l = read(&p).unwrap();
    assert_eq!((l.ensemble.point_count(), l.dropped_nonfinite), (1, 1));
    let strict = ReadOptions {
        strict_nonfinite: true,
        ..ReadOptions::default()
    };
    let e = read_input(&p, &strict).unwrap_err().to_string();
    assert!(e.contains("nan.ply vertex 1: non-finite"), "{e}");
    // Empty cloud.
    let p = write(
        d.path(),
        "empty.ply",
        "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nend_header\n",
    );
    assert!(err(&p).ends_with("empty.ply: empty cloud: no points"));
    let p = write(
        d.path(),
        "allnan.ply",
        text.replace("0 0 0\n1 zz 0", "nan 0 0\n1 inf 0"),
    );
    assert!(err(&p).contains("empty cloud: no points (2 non-finite points were dropped)"));
}

// ---------------------------------------------------------------------------------------------
// OBJ
// ---------------------------------------------------------------------------------------------

type ObjParts = (Vec<Point3<f64>>, Vec<Vector3<f32>>, Vec<([u32; 3], usize)>);

/// Test-only OBJ parser: `v`, `vn`, `f a//n`.
fn parse_obj(text: &str) -> ObjParts {
    let (mut v, mut vn, mut f) = (Vec::new(), Vec::new(), Vec::new());
    for line in text.lines() {
        let t: Vec<&str> = line.split_whitespace().collect();
        match t.first() {
            Some(&"v") => v.push(Point3::new(
                t[1].parse().unwrap(),
                t[2].parse().unwrap(),
                t[3].parse().unwrap(),
            )),
            Some(&"vn") => vn.push(Vector3::new(
                t[1].parse().unwrap(),
                t[2].parse().unwrap(),
                t[3].parse().unwrap(),
            )),
            Some(&"f") => {
                let parts: Vec<(u32, usize)> = t[1..]
                    .iter()
                    .map(|s| {
                        let (a, n) = s.split_once("//").unwrap();
                        (
                            a.parse::<u32>().unwrap() - 1,
                            n.parse::<usize>().unwrap() - 1,
                        )
                    })
                    .collect();
                assert!(parts.iter().all(|p| p.1 == parts[0].1));
                f.push(([parts[0].0, parts[1].0, parts[2].0], parts[0].1));
            }
            _ => {}
        }
    }
    (v, vn, f)
}

#[test]
fn obj_round_trip() {
    let d = tmp();
    let mut m = sample_mesh();
    m.vertices[3] = Point3::new(0.1, 1.0 / 3.0, 1e-7);
    m.face_normals = Some(m.computed_face_normals());
    let p = d.path().join("m.obj");
    assert_eq!(MeshFormat::from_path(&p).unwrap(), MeshFormat::Obj);
    let opts = WriteOptions {
        georef_offset: Vector3::new(5.0, 0.0, 0.0),
    };
    write_mesh_with(&p, &m, MeshFormat::Obj, &opts).unwrap();
    let text = std::fs::read_to_string(&p).unwrap();
    assert!(text.contains("# georef_offset 5 0 0"));
    let (v, vn, f) = parse_obj(&text);
    assert_eq!(v, m.vertices, "f64 positions round-trip exactly");
    assert_eq!(vn, m.face_normals.clone().unwrap());
    assert_eq!(
        f.iter().map(|x| x.0).collect::<Vec<_>>(),
        m.triangles,
        "faces"
    );
    assert_eq!(f.iter().map(|x| x.1).collect::<Vec<_>>(), vec![0, 1]);
    // Without stored normals, they are computed from the winding.
    m.face_normals = None;
    write_mesh(&p, &m, MeshFormat::Obj).unwrap();
    let (_, vn, _) = parse_obj(&std::fs::read_to_string(&p).unwrap());
    assert_eq!(vn, m.computed_face_normals());
}

#[test]
fn mesh_format_from_path_and_invalid_meshes() {
    assert_eq!(
        MeshFormat::from_path(Path::new("a/B.PLY")).unwrap(),
        MeshFormat::PlyBinary
    );
    let e = MeshFormat::from_path(Path::new("x.stl"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("x.stl: unknown format") && e.contains("'.stl'"),
        "{e}"
    );
    let d = tmp();
    let p = d.path().join("bad.ply");
    let mut m = sample_mesh();
    m.triangles[1][2] = 99;
    let e = write_mesh(&p, &m, MeshFormat::PlyBinary)
        .unwrap_err()
        .to_string();
    assert!(e.contains("triangle 1 refers to vertex 99"), "{e}");
    assert!(!p.exists());
    let mut m = sample_mesh();
    m.face_scalars[0].values.pop();
    let e = write_mesh(&p, &m, MeshFormat::Obj).unwrap_err().to_string();
    assert!(
        e.contains("'planarity' has 1 values for 2 triangles"),
        "{e}"
    );
}

// ---------------------------------------------------------------------------------------------
// Atomic writes
// ---------------------------------------------------------------------------------------------

#[test]
fn atomic_write_leaves_target_untouched_on_error() {
    let d = tmp();
    let p = write(d.path(), "out.ply", "old contents");
    let e = atomic_write(&p, |w| {
        use std::io::Write;
        w.write_all(&[0u8; 100_000])?;
        Err(std::io::Error::other("disk on fire"))
    })
    .unwrap_err();
    assert!(
        e.to_string()
            .contains("out.ply: cannot write: disk on fire"),
        "{e}"
    );
    assert_eq!(std::fs::read_to_string(&p).unwrap(), "old contents");
    let entries: Vec<_> = std::fs::read_dir(d.path()).unwrap().collect();
    assert_eq!(entries.len(), 1, "temporary file removed");
    // Success replaces and keeps the old permissions.
    let n = atomic_write(&p, |w| {
        use std::io::Write;
        w.write_all(b"new")
    })
    .unwrap();
    assert_eq!(n, 3);
    assert_eq!(std::fs::read_to_string(&p).unwrap(), "new");
    // A folder that does not exist is a write error naming the path.
    let e = write_mesh(
        &d.path().join("no/such/dir/m.ply"),
        &sample_mesh(),
        MeshFormat::PlyBinary,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("m.ply: cannot write"), "{e}");
}

// ---------------------------------------------------------------------------------------------
// PCD
// ---------------------------------------------------------------------------------------------

fn small_cloud(n: usize) -> PointCloud {
    let mut c = attr_cloud(n);
    c.temperature = None;
    c.normals = None;
    c
}

#[test]
fn pcd_round_trip_all_encodings() {
    let d = tmp();
    let cloud = small_cloud(300);
    for (data, name) in [
        (pcd::Data::Ascii, "ascii"),
        (pcd::Data::Binary, "binary"),
        (pcd::Data::Compressed, "binary_compressed"),
    ] {
        let p = write(
            d.path(),
            &format!("{name}.pcd"),
            pcd::write_pcd(&cloud, data, 300, 1),
        );
        let l = read(&p).unwrap();
        assert_eq!(l.format, format!("pcd {name}"));
        let s = &l.ensemble.scans[0];
        assert_eq!(s.cloud, cloud, "{name}");
        assert_eq!(s.sensor_origin_in_world, Some(Point3::new(1.0, 2.0, 3.0)));
        assert_eq!(s.world_from_scan, Isometry3::translation(1.0, 2.0, 3.0));
    }
}

#[test]
fn pcd_organised_nan_pixels_dropped_and_counted() {
    let d = tmp();
    let mut cloud = small_cloud(12);
    for i in [1, 5, 6] {
        cloud.positions[i] = Point3::new(f64::NAN, f64::NAN, f64::NAN);
    }
    for data in [pcd::Data::Binary, pcd::Data::Compressed, pcd::Data::Ascii] {
        let p = write(d.path(), "org.pcd", pcd::write_pcd(&cloud, data, 4, 3));
        for strict in [false, true] {
            let opts = ReadOptions {
                strict_nonfinite: strict,
                ..ReadOptions::default()
            };
            let l = read_input(&p, &opts).unwrap();
            assert_eq!(l.dropped_nonfinite, 3);
            assert_eq!(l.ensemble.point_count(), 9);
            assert!(l.format.contains("organised 4 x 3"), "{}", l.format);
            assert!(
                l.warnings[0].contains("dropped 3 points")
                    && l.warnings[0].contains("organised 4 x 3"),
                "{:?}",
                l.warnings
            );
            let kept = cloud.filter_by_index(|i| ![1, 5, 6].contains(&i));
            assert_eq!(l.ensemble.scans[0].cloud, kept);
        }
    }
    // Unorganised: strict makes NaN an error with the point index / line.
    let p = write(
        d.path(),
        "u.pcd",
        pcd::write_pcd(&cloud, pcd::Data::Binary, 12, 1),
    );
    let strict = ReadOptions {
        strict_nonfinite: true,
        ..ReadOptions::default()
    };
    let e = read_input(&p, &strict).unwrap_err().to_string();
    assert!(e.contains("u.pcd point 1: non-finite"), "{e}");
    let p = write(
        d.path(),
        "u.pcd",
        pcd::write_pcd(&cloud, pcd::Data::Ascii, 12, 1),
    );
    let e = read_input(&p, &strict).unwrap_err().to_string();
    assert!(e.contains("u.pcd line 13: non-finite"), "{e}");
}

#[test]
fn pcd_extra_fields_counts_and_types() {
    // x y z as doubles, a COUNT 3 extra field, uint8 label, intensity as uint16, rgb as U4.
    let d = tmp();
    let mut b = b"# .PCD v0.7\nVERSION 0.7\nFIELDS label x y z hist intensity rgb _\n\
SIZE 1 8 8 8 4 2 4 1\nTYPE U F F F F U U I\nCOUNT 1 1 1 1 3 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary\n"
        .to_vec();
    for i in 0..2u8 {
        b.push(i);
        for c in [1.0f64 + f64::from(i), 2.0, 3.0] {
            b.extend_from_slice(&c.to_le_bytes());
        }
        for h in [9.0f32, 9.0, 9.0] {
            b.extend_from_slice(&h.to_le_bytes());
        }
        b.extend_from_slice(&(1000u16 + u16::from(i)).to_le_bytes());
        b.extend_from_slice(&0x00AA_BB11u32.to_le_bytes());
        b.push(0);
    }
    let p = write(d.path(), "x.pcd", &b);
    let l = read(&p).unwrap();
    let c = &l.ensemble.scans[0].cloud;
    assert_eq!(c.positions[1], Point3::new(2.0, 2.0, 3.0));
    assert_eq!(c.intensity, Some(vec![1000.0, 1001.0]));
    assert_eq!(c.color, Some(vec![[0xAA, 0xBB, 0x11]; 2]));
    assert_eq!(l.ensemble.scans[0].sensor_origin_in_world, None);
}

#[test]
fn pcd_bad_headers_and_sizes() {
    let d = tmp();
    let good = pcd::write_pcd(&small_cloud(4), pcd::Data::Binary, 4, 1);
    let text = String::from_utf8_lossy(&good).into_owned();
    let no_fields = text.replace("FIELDS x y z intensity rgb\n", "");
    let p = write(d.path(), "nf.pcd", no_fields.as_bytes());
    let e = err(&p);
    assert!(
        e.contains("nf.pcd line") && e.contains("missing FIELDS"),
        "{e}"
    );
    let hdr_only: String = text.split("DATA").next().unwrap().to_string();
    let p = write(d.path(), "nd.pcd", hdr_only.as_bytes());
    let e = err(&p);
    assert!(
        e.contains("nd.pcd line") && e.contains("missing DATA"),
        "{e}"
    );
    let p = write(
        d.path(),
        "ty.pcd",
        text.replace("TYPE F F F F F", "TYPE F F F F Q"),
    );
    assert!(err(&p).contains("TYPE Q SIZE 4"));
    let p = write(d.path(), "pts.pcd", text.replace("POINTS 4", "POINTS 5"));
    assert!(err(&p).contains("POINTS 5 differs from WIDTH x HEIGHT = 4 x 1"));
    // A huge claim is refused before allocating, promptly.
    let huge = text
        .replace("WIDTH 4", "WIDTH 1000000000000")
        .replace("POINTS 4", "POINTS 1000000000000");
    let p = write(d.path(), "huge.pcd", huge.as_bytes());
    let t = Instant::now();
    let e = err(&p);
    assert!(t.elapsed() < Duration::from_secs(2));
    assert!(
        e.contains("header claims 1000000000000 points of 20 bytes"),
        "{e}"
    );
    // Truncated binary body.
    let p = write(d.path(), "tr.pcd", &good[..good.len() - 3]);
    assert!(err(&p).contains("header claims 4 points of 20 bytes"));
    // Compressed: lying sizes.
    let c = pcd::write_pcd(&small_cloud(64), pcd::Data::Compressed, 64, 1);
    let body = parse_pcd_body(&c);
    let mut lie = c.clone();
    lie[body..body + 4].copy_from_slice(&u32::MAX.to_le_bytes());
    let p = write(d.path(), "cs.pcd", &lie);
    let e = err(&p);
    assert!(
        e.contains("header claims 4294967295 compressed bytes"),
        "{e}"
    );
    let mut lie = c.clone();
    lie[body + 4..body + 8].copy_from_slice(&7u32.to_le_bytes());
    let p = write(d.path(), "us.pcd", &lie);
    assert!(err(&p).contains("uncompressed size 7 differs"));
    let mut bad = c.clone();
    let n = bad.len();
    for b in &mut bad[body + 8..n] {
        *b = 0xFF;
    }
    let p = write(d.path(), "lzf.pcd", &bad);
    assert!(err(&p).contains("LZF"));
}

fn parse_pcd_body(b: &[u8]) -> usize {
    let i = b.windows(4).position(|w| w == b"DATA").unwrap();
    b[i..].iter().position(|&c| c == b'\n').unwrap() + i + 1
}

// ---------------------------------------------------------------------------------------------
// XYZ / CSV
// ---------------------------------------------------------------------------------------------

#[test]
fn xyz_default_specs_by_column_count() {
    let d = tmp();
    let p = write(d.path(), "a.xyz", "1 2 3\n4 5 6\n");
    let l = read(&p).unwrap();
    assert_eq!(l.format, "xyz (x,y,z)");
    assert_eq!(
        l.ensemble.scans[0].cloud.positions[1],
        Point3::new(4.0, 5.0, 6.0)
    );
    let p = write(d.path(), "b.txt", "1 2 3 0.5\n");
    assert_eq!(
        read(&p).unwrap().ensemble.scans[0].cloud.intensity,
        Some(vec![0.5])
    );
    let p = write(d.path(), "c.xyz", "1 2 3 10 20 30\n");
    assert_eq!(
        read(&p).unwrap().ensemble.scans[0].cloud.color,
        Some(vec![[10, 20, 30]])
    );
    let p = write(d.path(), "d.pts", "1\t2\t3\t7\t300\t-5\t254.6\n");
    let c = read(&p).unwrap().ensemble.scans[0].cloud.clone();
    assert_eq!(c.intensity, Some(vec![7.0]));
    assert_eq!(c.color, Some(vec![[255, 0, 255]]));
    let p = write(d.path(), "e.xyz", "1 2 3 4 5\n");
    let e = err(&p);
    assert!(
        e.contains("line 1 has 5 fields") && e.contains("column spec"),
        "{e}"
    );
}

#[test]
fn xyz_header_csv_comments_and_spec() {
    let d = tmp();
    let p = write(
        d.path(),
        "h.csv",
        "# exported\nX,Y,Z,Temperature,label\n1, 2, 3, 20.5, wall\n\n4,5,6,21,roof\r\n",
    );
    let l = read(&p).unwrap();
    let c = &l.ensemble.scans[0].cloud;
    assert_eq!(l.format, "xyz (x,y,z,temperature,_)");
    assert_eq!(c.temperature, Some(vec![20.5, 21.0]));
    assert_eq!(c.positions[1], Point3::new(4.0, 5.0, 6.0));
    let opts = ReadOptions {
        columns: Some("x,y,z,intensity,_,temperature".into()),
        ..ReadOptions::default()
    };
    let p = write(d.path(), "s.txt", "1 2 3 4 skip 6\n7 8 9 10 skip 12\n");
    let l = read_input(&p, &opts).unwrap();
    let c = &l.ensemble.scans[0].cloud;
    assert_eq!(c.intensity, Some(vec![4.0, 10.0]));
    assert_eq!(c.temperature, Some(vec![6.0, 12.0]));
    let bad = ReadOptions {
        columns: Some("x,y,q".into()),
        ..ReadOptions::default()
    };
    let e = read_input(&p, &bad).unwrap_err().to_string();
    assert!(
        e.contains("s.txt: invalid option: unknown column 'q'"),
        "{e}"
    );
    let bad = ReadOptions {
        columns: Some("x,y,_".into()),
        ..ReadOptions::default()
    };
    let e = read_input(&p, &bad).unwrap_err().to_string();
    assert!(e.contains("must name column 'z' exactly once"), "{e}");
}

#[test]
fn xyz_errors_are_located() {
    let d = tmp();
    let p = write(d.path(), "n.xyz", "1 2 3\n4 5 6\n7 8 abc\n");
    assert!(err(&p).ends_with("n.xyz line 3: field 3 'abc' is not a number"));
    let p = write(d.path(), "w.xyz", "1 2 3\n4 5\n");
    assert!(err(&p).contains("w.xyz line 2: expected 3 fields (columns x,y,z) but found 2"));
    let p = write(d.path(), "c.csv", "x,y,z\n1,2,3\n1,,3\n");
    assert!(err(&p).contains("c.csv line 3: field 2 '' is not a number"));
    let p = write(d.path(), "empty.xyz", "# nothing\n\n");
    assert!(err(&p).contains("empty.xyz: empty cloud"));
    let p = write(d.path(), "hdr.xyz", "x y z\n");
    assert!(err(&p).ends_with("hdr.xyz: empty cloud: no points"));
}

// ---------------------------------------------------------------------------------------------
// LAS / LAZ
// ---------------------------------------------------------------------------------------------

fn write_las(path: &Path, points: &[(f64, f64, f64, u16, [u16; 3])]) {
    let mut b = las::Builder::default();
    b.version = las::Version::new(1, 2);
    b.point_format = las::point::Format::new(3).unwrap();
    b.transforms = las::Vector {
        x: las::Transform {
            scale: 0.001,
            offset: 500_000.0,
        },
        y: las::Transform {
            scale: 0.001,
            offset: 5_000_000.0,
        },
        z: las::Transform {
            scale: 0.001,
            offset: 0.0,
        },
    };
    let header = b.into_header().unwrap();
    let mut w = las::Writer::from_path(path, header).unwrap();
    for &(x, y, z, i, c) in points {
        w.write_point(las::Point {
            x,
            y,
            z,
            intensity: i,
            color: Some(las::Color::new(c[0], c[1], c[2])),
            gps_time: Some(0.0),
            ..las::Point::default()
        })
        .unwrap();
    }
    w.close().unwrap();
}

#[test]
fn las_and_laz_with_georef_shift_and_colour() {
    let d = tmp();
    let pts = [
        (500_123.456, 5_000_987.654, 12.5, 100, [65535, 0, 32768]),
        (500_124.001, 5_000_988.002, 13.0, 200, [256, 512, 1024]),
    ];
    for ext in ["las", "laz"] {
        let p = d.path().join(format!("g.{ext}"));
        write_las(&p, &pts);
        let l = read(&p).unwrap();
        assert!(
            l.format.starts_with(&format!("{ext} 1.2 point format 3")),
            "{}",
            l.format
        );
        assert_eq!(
            l.ensemble.georef_offset,
            Vector3::new(500_123.0, 5_000_987.0, 12.0)
        );
        let c = &l.ensemble.scans[0].cloud;
        assert_close(c.positions[0], Point3::new(0.456, 0.654, 0.5), 1e-9);
        assert_close(c.positions[1], Point3::new(1.001, 1.002, 1.0), 1e-9);
        assert_eq!(c.intensity, Some(vec![100.0, 200.0]));
        assert_eq!(c.color, Some(vec![[255, 0, 128], [1, 2, 4]]));
        assert!(
            l.warnings.iter().any(|w| w.contains("local origin")),
            "{:?}",
            l.warnings
        );
    }
    // A LAS whose header claims far more points than it holds.
    let p = d.path().join("g.las");
    let mut b = std::fs::read(&p).unwrap();
    // LAS 1.2 legacy point count at byte 107.
    b[107..111].copy_from_slice(&u32::MAX.to_le_bytes());
    let p = write(d.path(), "lie.las", &b);
    let e = err(&p);
    assert!(
        e.contains("lie.las")
            && (e.contains("header claims 4294967295 points") || e.contains("LAS")),
        "{e}"
    );
    let p = write(d.path(), "junk.las", b"LASF but nothing else");
    assert!(err(&p).contains("junk.las: LAS/LAZ:"));
}

// ---------------------------------------------------------------------------------------------
// Detection
// ---------------------------------------------------------------------------------------------

#[test]
fn detect_by_extension_contents_and_folder() {
    let d = tmp();
    let p = write(d.path(), "noext", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n");
    assert_eq!(detect_format(&p).unwrap(), InputFormat::Ply);
    assert_eq!(read(&p).unwrap().ensemble.point_count(), 1);
    let p = write(d.path(), "cloud.bin", "# .PCD v0.7\n");
    assert_eq!(detect_format(&p).unwrap(), InputFormat::Pcd);
    let p = write(d.path(), "cloud.dat", [0u8, 1, 2, 3]);
    let e = err(&p);
    assert!(
        e.contains("cloud.dat: unknown format: extension '.dat' is not known"),
        "{e}"
    );
    let e = detect_format(&d.path().join("nope.ply"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("nope.ply: cannot read"), "{e}");
    let sub = d.path().join("empty_dir");
    std::fs::create_dir(&sub).unwrap();
    let e = err(&sub);
    assert!(
        e.contains("empty_dir: unknown format: the folder holds no scanNNN.3d files"),
        "{e}"
    );
    assert_eq!(InputFormat::from_name("LAZ"), Some(InputFormat::Las));
    assert_eq!(InputFormat::Dtk.to_string(), "3dtk");
    // Forcing a format overrides the extension.
    let p = write(d.path(), "points.dat", "1 2 3\n");
    let opts = ReadOptions {
        format: Some(InputFormat::Xyz),
        ..ReadOptions::default()
    };
    assert_eq!(read_input(&p, &opts).unwrap().ensemble.point_count(), 1);
}

#[test]
fn shift_keeps_local_data_untouched() {
    let mut e = mb_core::synth::ensemble(vec![Point3::new(1.0, 2.0, 3.0)], None);
    assert_eq!(shift_to_local_origin(&mut e), None);
    assert_eq!(e.georef_offset, Vector3::zeros());
}

// ---------------------------------------------------------------------------------------------
// No panics on any input
// ---------------------------------------------------------------------------------------------

/// Feed bytes to every byte-level parser; returns how many accepted them.
fn all_readers(bytes: &[u8]) -> usize {
    let p = PathBuf::from("fuzz.bin");
    let mut ok = 0;
    ok += usize::from(ply::read_cloud_bytes(&p, bytes, false).is_ok());
    ok += usize::from(ply::read_mesh_bytes(&p, bytes).is_ok());
    ok += usize::from(pcd::read_bytes(&p, bytes, false).is_ok());
    ok += usize::from(pcd::read_bytes(&p, bytes, true).is_ok());
    ok += usize::from(xyz::read_bytes(&p, bytes, None, false).is_ok());
    ok += usize::from(xyz::read_bytes(&p, bytes, Some("x,y,z,_,intensity"), true).is_ok());
    let opts = ReadOptions::default();
    ok += usize::from(
        dtk::parse_scan_bytes(&p, "scan000", bytes, Isometry3::identity(), &opts).is_ok(),
    );
    ok += usize::from(dtk::parse_pose(&p, bytes).is_ok());
    ok += usize::from(dtk::parse_frames(&p, bytes).is_ok());
    ok += usize::from(
        lasio::read_from(
            &p,
            std::io::Cursor::new(bytes.to_vec()),
            bytes.len() as u64,
            false,
        )
        .is_ok(),
    );
    ok
}

fn seed_files() -> Vec<Vec<u8>> {
    let d = tmp();
    let mut out = vec![big_endian_ply()];
    for f in [MeshFormat::PlyBinary, MeshFormat::PlyAscii] {
        let p = d.path().join("m.ply");
        write_mesh(&p, &sample_mesh(), f).unwrap();
        out.push(std::fs::read(&p).unwrap());
    }
    let p = d.path().join("c.ply");
    write_cloud_ply(&p, &attr_cloud(5), true).unwrap();
    out.push(std::fs::read(&p).unwrap());
    for data in [pcd::Data::Ascii, pcd::Data::Binary, pcd::Data::Compressed] {
        out.push(pcd::write_pcd(&small_cloud(300), data, 30, 10));
    }
    out.push(b"1 x 2\n1 2 3 4 5 6 7 8\n9 10 11 12 13 14 15 16\n".to_vec());
    out.push(b"x,y,z,i\n1,2,3,4\n".to_vec());
    out.push(b"1 2 3\n4 5 6\n".to_vec());
    out.push(b"0 0 -1 0 0 1 0 0 1 0 0 0 100 0 0 1 2\n".to_vec());
    let p = d.path().join("g.las");
    write_las(&p, &[(500_000.0, 5_000_000.0, 1.0, 1, [1, 2, 3])]);
    out.push(std::fs::read(&p).unwrap());
    out
}

mod fuzz {
    use super::*;
    use proptest::prelude::*;
    use std::sync::OnceLock;

    fn seeds() -> &'static Vec<Vec<u8>> {
        static S: OnceLock<Vec<Vec<u8>>> = OnceLock::new();
        S.get_or_init(seed_files)
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 256, .. ProptestConfig::default() })]

        #[test]
        fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..512)) {
            let _ = all_readers(&bytes);
        }

        #[test]
        fn random_headers_never_panic(prefix in prop::sample::select(vec![
            "ply\nformat ascii 1.0\n", "ply\nformat binary_little_endian 1.0\n",
            "ply\nformat binary_big_endian 1.0\n", "# .PCD v0.7\nVERSION 0.7\n", "1 x 3\n", "LASF",
        ]), tail in "[ -~\n]{0,200}", bin in proptest::collection::vec(any::<u8>(), 0..64)) {
            let mut b = prefix.as_bytes().to_vec();
            b.extend_from_slice(tail.as_bytes());
            b.extend_from_slice(&bin);
            let _ = all_readers(&b);
        }

        #[test]
        fn mutated_valid_files_never_panic(
            which in 0usize..64,
            edits in proptest::collection::vec((any::<prop::sample::Index>(), any::<u8>(), 0u8..4), 1..8),
            cut in any::<prop::sample::Index>(),
        ) {
            let seeds = seeds();
            let mut b = seeds[which % seeds.len()].clone();
            for (at, byte, kind) in edits {
                if b.is_empty() { break; }
                let i = at.index(b.len());
                match kind {
                    0 => b[i] = byte,
                    1 => b.insert(i, byte),
                    2 => { b.remove(i); }
                    _ => b[i] = b"0123456789 \n-.e"[usize::from(byte) % 15],
                }
            }
            let _ = all_readers(&b);
            let n = cut.index(b.len() + 1);
            let _ = all_readers(&b[..n]);
        }
    }

    #[test]
    fn seeds_are_accepted() {
        // The unmutated seeds parse (so mutations start from valid files).
        for (k, s) in seeds().iter().enumerate() {
            assert!(all_readers(s) > 0, "seed {k}");
        }
    }
}
