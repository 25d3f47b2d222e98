//! LAS / LAZ: georeferenced coordinates, colour depth, lying headers.

use std::path::Path;

use nalgebra::{Point3, Vector3};

use super::*;

// ---------------------------------------------------------------------------------------------
// LAS / LAZ
// ---------------------------------------------------------------------------------------------

pub(crate) fn write_las(path: &Path, points: &[(f64, f64, f64, u16, [u16; 3])]) {
    let mut b = ::las::Builder::default();
    b.version = ::las::Version::new(1, 2);
    b.point_format = ::las::point::Format::new(3).unwrap();
    b.transforms = ::las::Vector {
        x: ::las::Transform {
            scale: 0.001,
            offset: 500_000.0,
        },
        y: ::las::Transform {
            scale: 0.001,
            offset: 5_000_000.0,
        },
        z: ::las::Transform {
            scale: 0.001,
            offset: 0.0,
        },
    };
    let header = b.into_header().unwrap();
    let mut w = ::las::Writer::from_path(path, header).unwrap();
    for &(x, y, z, i, c) in points {
        w.write_point(::las::Point {
            x,
            y,
            z,
            intensity: i,
            color: Some(::las::Color::new(c[0], c[1], c[2])),
            gps_time: Some(0.0),
            ..::las::Point::default()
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
