//! Streaming errors: a truncated or corrupt file delivers the points before the damage in
//! chunks, then the whole-file read's located error; a header claiming more than the file holds
//! is refused when the stream is opened, before anything is allocated.

use std::path::Path;
use std::time::{Duration, Instant};

use super::las_read::write_las;
use super::pcd_read::{small_cloud, write_pcd};
use super::stream_chunks::{list_ply, stream_items};
use super::*;
use crate::pcd::header::Data;

/// The stream delivers `points` points in several chunks and then the whole-file error.
fn assert_late_error(path: &Path, options: &ReadOptions, points: usize, want: &str) {
    let whole = read_input(path, options).unwrap_err().to_string();
    assert!(whole.contains(want), "{whole}");
    for (chunk, block) in [(7, 13), (100, 4096), (4096, 1 << 23)] {
        let (result, delivered) = stream_items(path, options, chunk, block);
        assert_eq!(
            result.unwrap_err().to_string(),
            whole,
            "chunk {chunk} block {block}"
        );
        assert_eq!(delivered, points, "chunk {chunk} block {block}");
    }
}

fn strict() -> ReadOptions {
    ReadOptions {
        strict_nonfinite: true,
        ..ReadOptions::default()
    }
}

#[test]
fn text_errors_come_after_the_points_before_them() {
    let d = tmp();
    let mut t = String::new();
    for i in 0..3_000 {
        t.push_str(&format!("{i} 1 2\n"));
    }
    let mut bad = t.clone();
    bad.push_str("1 2 x3\n4 5 6\n");
    let p = write(d.path(), "n.xyz", &bad);
    assert_late_error(
        &p,
        &ReadOptions::default(),
        3_000,
        "n.xyz line 3001: field 3 'x3'",
    );
    let mut short = t.clone();
    short.push_str("1 2\n");
    let p = write(d.path(), "w.xyz", &short);
    assert_late_error(
        &p,
        &ReadOptions::default(),
        3_000,
        "w.xyz line 3001: expected 3 fields",
    );
    let mut nan = t;
    nan.push_str("nan 0 0\n");
    let scans = d.path().join("scans");
    std::fs::create_dir(&scans).unwrap();
    write(&scans, "scan000.3d", &nan);
    write(&scans, "scan000.pose", "0 0 0\n0 0 0\n");
    assert_late_error(&scans, &strict(), 3_000, "scan000.3d line 3001: non-finite");
}

#[test]
fn ply_truncation_and_nan_come_after_the_points_before_them() {
    let d = tmp();
    // Records with lists: the size check cannot see the truncation, the reader meets it.
    let full = list_ply(1_000, false);
    let p = write(d.path(), "cut.ply", &full[..full.len() * 9 / 10]);
    let whole = err(&p);
    assert!(
        whole.contains("cut.ply: truncated at byte") && whole.contains("element 'vertex' record"),
        "{whole}"
    );
    let (result, delivered) = stream_items(&p, &ReadOptions::default(), 7, 13);
    assert_eq!(result.unwrap_err().to_string(), whole);
    assert!(delivered > 800 && delivered < 1_000, "{delivered}");
    let p = write(d.path(), "nan.ply", list_ply(1_000, true));
    assert_late_error(&p, &strict(), 49, "nan.ply vertex 49: non-finite");
    // Ascii with fewer lines than the header claims.
    let mut text = String::from(
        "ply\nformat ascii 1.0\nelement vertex 500\nproperty float x\nproperty float y\n\
         property float z\nend_header\n",
    );
    for i in 0..400 {
        text.push_str(&format!("{i} 0 1\n"));
    }
    let p = write(d.path(), "short.ply", &text);
    assert_late_error(
        &p,
        &ReadOptions::default(),
        400,
        "the file ends before all 500 'vertex'",
    );
}

#[test]
fn pcd_errors_come_after_the_points_before_them() {
    let d = tmp();
    let mut cloud = small_cloud(1_000);
    cloud.positions[777].z = f64::INFINITY;
    let p = write(d.path(), "b.pcd", write_pcd(&cloud, Data::Binary, 1_000, 1));
    assert_late_error(&p, &strict(), 777, "b.pcd point 777: non-finite");
    let p = write(
        d.path(),
        "c.pcd",
        write_pcd(&cloud, Data::Compressed, 1_000, 1),
    );
    assert_late_error(&p, &strict(), 777, "c.pcd point 777: non-finite");
    let text = write_pcd(&small_cloud(1_000), Data::Ascii, 1_000, 1);
    let lines: Vec<&[u8]> = text.split_inclusive(|&b| b == b'\n').collect();
    let cut: Vec<u8> = lines[..lines.len() - 100].concat();
    let p = write(d.path(), "a.pcd", cut);
    assert_late_error(
        &p,
        &ReadOptions::default(),
        900,
        "only 900 data lines follow",
    );
}

#[test]
fn raw_nan_comes_after_the_records_before_it() {
    let d = tmp();
    let mut b = Vec::new();
    for i in 0..5_000u32 {
        let x = if i == 4_321 { f32::NAN } else { i as f32 };
        for v in [x, 0.0, 1.0] {
            b.extend_from_slice(&v.to_le_bytes());
        }
    }
    let p = write(d.path(), "s.bin", b);
    let opts = ReadOptions {
        columns: Some("x,y,z".into()),
        ..strict()
    };
    assert_late_error(
        &p,
        &opts,
        4_321,
        "s.bin record 4321 (byte 51852): non-finite",
    );
}

#[test]
fn las_and_laz_damage_comes_after_the_chunks_before_it() {
    let d = tmp();
    let pts: Vec<_> = (0..150_000u32)
        .map(|i| {
            let f = f64::from(i);
            (
                500_000.0 + f * 0.01,
                5_000_000.0 + (f * 0.37).sin() * 50.0,
                (f * 0.1).cos(),
                (i % 999) as u16,
                [0, 0, 0],
            )
        })
        .collect();
    // LAS cut inside its last points (less than the header's length, so the size check passes):
    // the first two 65,536-point batches are delivered.
    let p = d.path().join("g.las");
    write_las(&p, &pts);
    let full = std::fs::read(&p).unwrap();
    let cut = write(d.path(), "cut.las", &full[..full.len() - 100]);
    let whole = err(&cut);
    assert!(whole.contains("cut.las: LAS/LAZ: point 131072"), "{whole}");
    let (result, delivered) = stream_items(&cut, &ReadOptions::default(), 4096, 1 << 23);
    assert_eq!(result.unwrap_err().to_string(), whole);
    assert_eq!(delivered, 131_072);
    // LAZ with its third compressed chunk (50,000 points each) overwritten.
    let p = d.path().join("g.laz");
    write_las(&p, &pts);
    let mut laz = std::fs::read(&p).unwrap();
    let n = laz.len();
    for b in &mut laz[n * 3 / 4..n * 3 / 4 + 2000] {
        *b = 0xA5;
    }
    let bad = write(d.path(), "bad.laz", &laz);
    let whole = err(&bad);
    assert!(whole.contains("bad.laz: LAS/LAZ: point 131072"), "{whole}");
    let (result, delivered) = stream_items(&bad, &ReadOptions::default(), 4096, 1 << 23);
    assert_eq!(result.unwrap_err().to_string(), whole);
    assert_eq!(delivered, 131_072);
}

#[test]
fn lying_headers_are_refused_when_the_stream_opens() {
    let d = tmp();
    let mut ply = b"ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\n\
property float x\nproperty float y\nproperty float z\nend_header\n"
        .to_vec();
    ply.extend(std::iter::repeat_n(0u8, 3456));
    let pcd = "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n\
WIDTH 1000000000000\nHEIGHT 1\nPOINTS 1000000000000\nDATA binary\n"
        .as_bytes()
        .to_vec();
    let las_path = d.path().join("g.las");
    write_las(&las_path, &[(500_001.0, 5_000_002.0, 3.0, 1, [1, 2, 3])]);
    let mut las = std::fs::read(&las_path).unwrap();
    las[107..111].copy_from_slice(&u32::MAX.to_le_bytes());
    for (name, bytes, want) in [
        ("huge.ply", ply, "header claims 1000000000000 vertices"),
        ("huge.pcd", pcd, "header claims 1000000000000 points"),
        ("huge.las", las, "header claims 4294967295 points"),
    ] {
        let p = write(d.path(), name, bytes);
        let t = Instant::now();
        let e = PointStream::open(&p, &ReadOptions::default(), DEFAULT_CHUNK_POINTS)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(t.elapsed() < Duration::from_secs(2));
        assert!(e.contains(want), "{name}: {e}");
        assert_eq!(e, err(&p));
    }
}
