//! PCD: every encoding, organised clouds, extra fields, bad headers and sizes.

use std::time::{Duration, Instant};

use mb_core::PointCloud;
use nalgebra::{Isometry3, Point3};

use super::ply_read::attr_cloud;
use super::*;
use crate::pcd::header::Data;

// ---------------------------------------------------------------------------------------------
// PCD
// ---------------------------------------------------------------------------------------------

pub(crate) fn small_cloud(n: usize) -> PointCloud {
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
        (Data::Ascii, "ascii"),
        (Data::Binary, "binary"),
        (Data::Compressed, "binary_compressed"),
    ] {
        let p = write(
            d.path(),
            &format!("{name}.pcd"),
            write_pcd(&cloud, data, 300, 1),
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
    for data in [Data::Binary, Data::Compressed, Data::Ascii] {
        let p = write(d.path(), "org.pcd", write_pcd(&cloud, data, 4, 3));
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
    let p = write(d.path(), "u.pcd", write_pcd(&cloud, Data::Binary, 12, 1));
    let strict = ReadOptions {
        strict_nonfinite: true,
        ..ReadOptions::default()
    };
    let e = read_input(&p, &strict).unwrap_err().to_string();
    assert!(e.contains("u.pcd point 1: non-finite"), "{e}");
    let p = write(d.path(), "u.pcd", write_pcd(&cloud, Data::Ascii, 12, 1));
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
    let good = write_pcd(&small_cloud(4), Data::Binary, 4, 1);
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
    let c = write_pcd(&small_cloud(64), Data::Compressed, 64, 1);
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

/// Write a cloud as PCD (test helper): x y z float plus intensity, packed rgb.
pub(crate) fn write_pcd(cloud: &PointCloud, data: Data, width: usize, height: usize) -> Vec<u8> {
    let mut fields = vec!["x", "y", "z"];
    if cloud.intensity.is_some() {
        fields.push("intensity");
    }
    if cloud.color.is_some() {
        fields.push("rgb");
    }
    let nf = fields.len();
    let mut out = format!(
        "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS {}\nSIZE {}\nTYPE {}\nCOUNT {}\nWIDTH {width}\nHEIGHT {height}\nVIEWPOINT 1 2 3 1 0 0 0\nPOINTS {}\nDATA {}\n",
        fields.join(" "),
        vec!["4"; nf].join(" "),
        vec!["F"; nf].join(" "),
        vec!["1"; nf].join(" "),
        cloud.len(),
        data.name()
    )
    .into_bytes();
    let vals = |i: usize| -> Vec<f32> {
        let p = cloud.positions[i];
        let mut v = vec![p.x as f32, p.y as f32, p.z as f32];
        if let Some(it) = &cloud.intensity {
            v.push(it[i]);
        }
        if let Some(c) = &cloud.color {
            let bits = (u32::from(c[i][0]) << 16) | (u32::from(c[i][1]) << 8) | u32::from(c[i][2]);
            v.push(f32::from_bits(bits));
        }
        v
    };
    match data {
        Data::Ascii => {
            for i in 0..cloud.len() {
                let v = vals(i);
                let s: Vec<String> = v.iter().map(|x| format!("{x}")).collect();
                out.extend_from_slice(s.join(" ").as_bytes());
                out.push(b'\n');
            }
        }
        Data::Binary => {
            for i in 0..cloud.len() {
                for x in vals(i) {
                    out.extend_from_slice(&x.to_le_bytes());
                }
            }
        }
        Data::Compressed => {
            let mut raw = Vec::new();
            for k in 0..nf {
                for i in 0..cloud.len() {
                    raw.extend_from_slice(&vals(i)[k].to_le_bytes());
                }
            }
            // Incompressible data (random clouds) as LZF literal runs of at most 32 bytes.
            let c = lzf::compress(&raw).unwrap_or_else(|_| {
                raw.chunks(32)
                    .flat_map(|run| std::iter::once(run.len() as u8 - 1).chain(run.iter().copied()))
                    .collect()
            });
            out.extend_from_slice(&(c.len() as u32).to_le_bytes());
            out.extend_from_slice(&(raw.len() as u32).to_le_bytes());
            out.extend_from_slice(&c);
        }
    }
    out
}
