//! Raw float32 records: the real KITTI and SUN RGB-D files, layouts, colour scaling, size and
//! layout errors, non-finite records, detection, the sensor origin option.

use nalgebra::Point3;

use super::*;

fn with_columns(columns: &str) -> ReadOptions {
    ReadOptions {
        columns: Some(columns.into()),
        ..ReadOptions::default()
    }
}

fn records(rows: &[&[f32]]) -> Vec<u8> {
    rows.iter()
        .flat_map(|r| r.iter().flat_map(|v| v.to_le_bytes()))
        .collect()
}

#[test]
fn raw_reads_the_real_kitti_and_sunrgbd_files() {
    let kitti = shared_data("real-dev/kitti_000008.bin");
    let sun = shared_data("real-dev/sunrgbd_000017.bin");
    if !kitti.is_file() || !sun.is_file() {
        println!(
            "SKIPPED raw_reads_the_real_kitti_and_sunrgbd_files: {} is absent",
            kitti.display()
        );
        return;
    }
    let opts = ReadOptions {
        sensor_origin: Some(Point3::origin()),
        ..with_columns("x,y,z,intensity")
    };
    let l = read_input(&kitti, &opts).unwrap();
    assert_eq!(l.format, "raw float32 (x,y,z,intensity)");
    let s = &l.ensemble.scans[0];
    assert_eq!(s.name, "kitti_000008");
    assert_eq!(s.cloud.len(), 17_238);
    assert_eq!(l.dropped_nonfinite, 0);
    assert_eq!(s.sensor_origin_in_world, Some(Point3::origin()));
    let b = s.cloud.bounds().unwrap();
    // Bounds of the float32 values (computed independently with Python's struct module).
    assert_eq!(
        b.min,
        Point3::new(
            2.888_999_938_964_843_8,
            -26.420_000_076_293_945,
            -3.607_000_112_533_569_3
        )
    );
    assert_eq!(
        b.max,
        Point3::new(
            76.834_999_084_472_66,
            10.277_999_877_929_688,
            2.865_999_937_057_495
        )
    );
    let i = s.cloud.intensity.as_ref().unwrap();
    assert_eq!(i.iter().copied().fold(f32::MIN, f32::max), 0.99);

    let l = read_input(&sun, &with_columns("x,y,z,r,g,b")).unwrap();
    let c = &l.ensemble.scans[0].cloud;
    assert_eq!(c.len(), 50_000);
    assert_eq!(l.ensemble.scans[0].sensor_origin_in_world, None);
    let b = c.bounds().unwrap();
    assert_eq!(
        b.min,
        Point3::new(
            -2.181_865_453_720_092_8,
            1.150_545_239_448_547_4,
            -1.449_497_818_946_838_4
        )
    );
    assert_eq!(
        b.max,
        Point3::new(
            4.386_400_222_778_32,
            8.210_496_902_465_82,
            1.656_530_141_830_444_3
        )
    );
    let colours = c.color.as_ref().unwrap();
    // Colour 0–1 becomes 0–255: the file's smallest green/blue, 0.0078431 = 2/255, gives 2.
    assert_eq!(colours.iter().map(|c| c[1]).min(), Some(2));
    assert_eq!(colours.iter().map(|c| c[0]).max(), Some(255));
}

#[test]
fn raw_layouts_colour_scale_ring_and_skips() {
    let d = tmp();
    // nuScenes: x y z intensity ring.
    let p = write(
        d.path(),
        "sweep.pcd.bin",
        records(&[&[1.0, 2.0, 3.0, 7.5, 31.0], &[-1.0, 0.5, 0.25, 2.0, 5.0]]),
    );
    assert_eq!(detect_format(&p).unwrap(), InputFormat::Raw);
    let l = read_input(&p, &with_columns("x,y,z,intensity,ring")).unwrap();
    let c = &l.ensemble.scans[0].cloud;
    assert_eq!(
        c.positions,
        vec![Point3::new(1.0, 2.0, 3.0), Point3::new(-1.0, 0.5, 0.25)]
    );
    assert_eq!(c.intensity, Some(vec![7.5, 2.0]));
    assert_eq!(l.ensemble.scans[0].name, "sweep.pcd");
    // r g b in 0–1, rounded half up and clamped; `_` skips a field.
    let p = write(
        d.path(),
        "rgbd.bin",
        records(&[&[0.0, 0.0, 1.0, 9.0, 0.5, 1.5, -0.1]]),
    );
    let l = read_input(&p, &with_columns("x,y,z,_,r,g,b")).unwrap();
    assert_eq!(l.ensemble.scans[0].cloud.color, Some(vec![[128, 255, 0]]));
    assert_eq!(l.ensemble.scans[0].cloud.intensity, None);
    // A forced format reads any extension.
    let p = write(d.path(), "points.dat", records(&[&[1.0, 2.0, 3.0]]));
    let opts = ReadOptions {
        format: Some(InputFormat::Raw),
        ..with_columns("x y z")
    };
    assert_eq!(read_input(&p, &opts).unwrap().ensemble.point_count(), 1);
    // A .bin holding a PCD header is a PCD file.
    let p = write(d.path(), "cloud.bin", "# .PCD v0.7\n");
    assert_eq!(detect_format(&p).unwrap(), InputFormat::Pcd);
}

#[test]
fn raw_errors_name_size_layout_and_record() {
    let d = tmp();
    let p = write(d.path(), "kitti.bin", [0u8; 4 * 4 * 3 + 6]);
    let e = read_input(&p, &with_columns("x,y,z,intensity"))
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with(&format!(
            "{}: 54 bytes is not a whole number of 16-byte records (layout x,y,z,intensity): 3 \
             whole records and 6 bytes left over",
            p.display()
        )),
        "{e}"
    );
    assert!(e.contains("nuScenes .pcd.bin: x,y,z,intensity,ring"), "{e}");
    let e = err(&p);
    assert!(
        e.contains("kitti.bin: invalid option: a raw float32 record file has no header")
            && e.contains("--columns")
            && e.contains("KITTI .bin: x,y,z,intensity")
            && e.contains("SUN RGB-D: x,y,z,r,g,b"),
        "{e}"
    );
    let e = read_input(&p, &with_columns("x,y,intensity"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("must name column 'z' exactly once") && e.contains("raw float32 records"),
        "{e}"
    );
    let e = read_input(&p, &with_columns("x,y,z,time"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("unknown column 'time'") && e.contains("ring"),
        "{e}"
    );
    // Non-finite records: dropped and counted, or an error naming the record and its byte.
    let rows: Vec<[f32; 3]> = vec![
        [1.0, 1.0, 1.0],
        [f32::NAN, 0.0, 0.0],
        [2.0, f32::INFINITY, 0.0],
        [3.0, 3.0, 3.0],
    ];
    let bytes = records(&rows.iter().map(|r| &r[..]).collect::<Vec<_>>());
    let p = write(d.path(), "nan.bin", bytes);
    let l = read_input(&p, &with_columns("x,y,z")).unwrap();
    assert_eq!((l.ensemble.point_count(), l.dropped_nonfinite), (2, 2));
    assert!(
        l.warnings[0].contains("dropped 2 points"),
        "{:?}",
        l.warnings
    );
    let strict = ReadOptions {
        strict_nonfinite: true,
        ..with_columns("x,y,z")
    };
    let e = read_input(&p, &strict).unwrap_err().to_string();
    assert!(e.contains("nan.bin record 1 (byte 12): non-finite"), "{e}");
    // An empty file is an empty cloud.
    let p = write(d.path(), "empty.bin", []);
    let e = read_input(&p, &with_columns("x,y,z"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("empty.bin: empty cloud"), "{e}");
}

#[test]
fn sensor_origin_option_sets_single_scans_and_is_refused_for_3dtk() {
    let d = tmp();
    let p = write(d.path(), "c.xyz", "1 2 3\n");
    let o = Point3::new(0.5, -1.0, 2.0);
    let opts = ReadOptions {
        sensor_origin: Some(o),
        ..ReadOptions::default()
    };
    let l = read_input(&p, &opts).unwrap();
    assert_eq!(l.ensemble.scans[0].sensor_origin_in_world, Some(o));
    // Known before the first chunk.
    let mut s = PointStream::open(&p, &opts, 10).unwrap();
    match s.next() {
        Some(Ok(StreamItem::Scan(info))) => assert_eq!(info.sensor_origin_in_world, Some(o)),
        other => panic!("{other:?}"),
    }
    write(d.path(), "scan000.3d", "1 2 3\n");
    write(d.path(), "scan000.pose", "0 0 0\n0 0 0\n");
    let sub = d.path().join("scan000.3d");
    let e = read_input(&sub, &opts).unwrap_err().to_string();
    assert!(
        e.contains("a sensor origin cannot be set for 3DTK input"),
        "{e}"
    );
}
