//! The chunked binary PLY point writer: round trips in float32 and float64 with and without
//! intensity, count and input checks that leave no file behind.

use nalgebra::{Point3, Vector3};

use super::*;

fn points(n: usize) -> Vec<Point3<f64>> {
    let mut rng = mb_core::synth::SplitMix64::new(17);
    (0..n)
        .map(|_| {
            Point3::new(
                rng.range(-50.0, 50.0),
                rng.range(-50.0, 50.0),
                rng.range(0.0, 100.0),
            )
        })
        .collect()
}

fn write_in_chunks(
    path: &Path,
    layout: &PlyPointsLayout,
    pts: &[Point3<f64>],
    intensity: Option<&[f32]>,
) -> Result<u64, IoError> {
    write_points_ply(path, layout, |w| {
        for (k, part) in pts.chunks(1_013).enumerate() {
            let i = intensity.map(|v| &v[k * 1_013..k * 1_013 + part.len()]);
            w.write_chunk(part, i)?;
            assert_eq!(w.written(), (k * 1_013 + part.len()) as u64);
        }
        Ok(())
    })
}

#[test]
fn points_writer_round_trips_float32_float64_and_intensity() {
    let d = tmp();
    let pts = points(10_000);
    let inten: Vec<f32> = (0..10_000).map(|i| i as f32 * 0.5).collect();
    for coordinates in [PlyCoordinate::Float32, PlyCoordinate::Float64] {
        for with_intensity in [false, true] {
            let p = d
                .path()
                .join(format!("{coordinates:?}{with_intensity}.ply"));
            let layout = PlyPointsLayout {
                count: pts.len() as u64,
                coordinates,
                intensity: with_intensity,
                georef_offset: Vector3::new(500_000.0, 0.0, 0.0),
            };
            let bytes =
                write_in_chunks(&p, &layout, &pts, with_intensity.then_some(&inten[..])).unwrap();
            let per = match coordinates {
                PlyCoordinate::Float32 => 12,
                PlyCoordinate::Float64 => 24,
            } + if with_intensity { 4 } else { 0 };
            assert_eq!(bytes, std::fs::metadata(&p).unwrap().len());
            let l = read(&p).unwrap();
            assert_eq!(
                bytes as usize - super::ply_read::parse_header_len(&std::fs::read(&p).unwrap()),
                10_000 * per
            );
            assert_eq!(l.ensemble.georef_offset, layout.georef_offset);
            let c = &l.ensemble.scans[0].cloud;
            let want: Vec<Point3<f64>> = match coordinates {
                PlyCoordinate::Float32 => pts.iter().map(|p| p.map(|v| v as f32 as f64)).collect(),
                PlyCoordinate::Float64 => pts.clone(),
            };
            assert_eq!(c.positions, want);
            assert_eq!(c.intensity.as_deref(), with_intensity.then_some(&inten[..]));
        }
    }
}

#[test]
fn points_writer_refuses_wrong_counts_and_inputs_leaving_nothing() {
    let d = tmp();
    let p = d.path().join("sim.ply");
    let pts = points(100);
    let layout = PlyPointsLayout {
        count: 101,
        ..PlyPointsLayout::default()
    };
    let e = write_in_chunks(&p, &layout, &pts, None)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("100 points written but the header declares 101"),
        "{e}"
    );
    assert!(!p.exists());
    let layout = PlyPointsLayout {
        count: 99,
        ..PlyPointsLayout::default()
    };
    let e = write_in_chunks(&p, &layout, &pts, None)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("100 points written but the header declares 99"),
        "{e}"
    );
    let layout = PlyPointsLayout {
        count: 100,
        intensity: true,
        ..PlyPointsLayout::default()
    };
    let e = write_in_chunks(&p, &layout, &pts, None)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("the layout has intensity but none was given"),
        "{e}"
    );
    let short = vec![1.0f32; 5];
    let e = write_points_ply(&p, &layout, |w| w.write_chunk(&pts, Some(&short)))
        .unwrap_err()
        .to_string();
    assert!(e.contains("5 intensities for 100 positions"), "{e}");
    let mut bad = pts.clone();
    bad[42].x = f64::NAN;
    let layout = PlyPointsLayout {
        count: 100,
        ..PlyPointsLayout::default()
    };
    let e = write_in_chunks(&p, &layout, &bad, None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("point 42 is not finite"), "{e}");
    assert!(!p.exists());
    assert_eq!(
        std::fs::read_dir(d.path()).unwrap().count(),
        0,
        "no temporary file left"
    );
}
