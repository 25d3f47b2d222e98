//! Several inputs as one ensemble ([`read_inputs`]) and the same inputs streamed into a
//! [`LocalFrame`]: the same bits, one local origin, later inputs re-based by their comments.

use nalgebra::Vector3;

use super::las_read::write_las;
use super::*;

/// Every input streamed in chunks of `chunk`, each chunk placed in one frame, as a consumer
/// of the streams does; the points in order and the frame's georeference.
fn streamed_in_frame(inputs: &[PathBuf], chunk: usize) -> (Vec<Point3<f64>>, Vector3<f64>) {
    let mut frame = LocalFrame::new();
    let mut points = Vec::new();
    for path in inputs {
        for item in PointStream::open(path, &ReadOptions::default(), chunk).unwrap() {
            match item.unwrap() {
                StreamItem::Scan(info) if info.index == 0 => frame.begin_input(info.georef_offset),
                StreamItem::Scan(_) => {}
                StreamItem::Chunk(mut c) => {
                    frame.place(&mut c.cloud.positions);
                    points.extend(c.cloud.positions);
                }
            }
        }
    }
    (points, frame.georef_offset())
}

fn all_points(l: &Loaded) -> Vec<Point3<f64>> {
    l.ensemble
        .scans
        .iter()
        .flat_map(|s| s.cloud.positions.iter().copied())
        .collect()
}

fn bits(points: &[Point3<f64>]) -> Vec<[u64; 3]> {
    points
        .iter()
        .map(|p| [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()])
        .collect()
}

/// `n` LAS points (millimetre grid) around `(x0, y0)`, heights on both sides of 0.
fn tile(x0: f64, y0: f64, n: usize) -> Vec<(f64, f64, f64, u16, [u16; 3])> {
    (0..n)
        .map(|i| {
            let k = i as f64;
            let z = ((i * 7919) % 20_001) as f64 * 0.001 - 10.0;
            (
                x0 + (k * 0.137) % 50.0,
                y0 + (k * 0.071) % 50.0,
                z,
                1,
                [0; 3],
            )
        })
        .collect()
}

#[test]
fn georeferenced_inputs_read_together_equal_the_streams_placed_in_one_frame() {
    let d = tmp();
    let a = d.path().join("a.las");
    let b = d.path().join("b.laz");
    let mut ta = tile(500_010.0, 5_000_020.0, 3_000);
    ta[0].2 = 3.5; // the first tile's origin height is 3
    let mut tb = tile(500_061.0, 5_000_017.0, 3_000);
    tb[0].2 = -7.25; // the second's would be -8
    write_las(&a, &ta);
    write_las(&b, &tb);
    let inputs = vec![a.clone(), b.clone()];
    let whole = read_inputs(&inputs, &ReadOptions::default()).unwrap();
    assert_eq!(
        whole.ensemble.georef_offset,
        Vector3::new(500_010.0, 5_000_020.0, 3.0)
    );
    assert_eq!(whole.ensemble.scans.len(), 2);
    assert_eq!(
        whole.format,
        "las 1.2 point format 3, laz 1.2 point format 3"
    );
    let shifts = whole.warnings.iter().filter(|w| w.contains("local origin"));
    assert_eq!(shifts.count(), 1, "{:?}", whole.warnings);
    for chunk in [DEFAULT_CHUNK_POINTS, 1_000, 7] {
        let (points, georef) = streamed_in_frame(&inputs, chunk);
        assert_eq!(georef, whole.ensemble.georef_offset);
        assert_eq!(
            bits(&points),
            bits(&all_points(&whole)),
            "chunks of {chunk}"
        );
    }
    // Each input read alone and re-based by the difference of the shifts rounds twice: the
    // heights near 0 of the second tile come out different in the last bit.
    let second = read(&b).unwrap();
    let delta = second.ensemble.georef_offset - whole.ensemble.georef_offset;
    let twice: Vec<Point3<f64>> = all_points(&second).iter().map(|p| p + delta).collect();
    let once = &all_points(&whole)[ta.len()..];
    assert!(
        bits(&twice) != bits(once),
        "the case no longer exercises the rounding"
    );
    // One input: exactly the single read.
    assert_eq!(
        read_inputs(&inputs[..1], &ReadOptions::default()).unwrap(),
        read(&a).unwrap()
    );
}

#[test]
fn a_later_plys_georef_comment_rebases_it_onto_the_first() {
    let d = tmp();
    let ply = |name: &str, comment: Vector3<f64>| {
        let p = d.path().join(name);
        let cloud = mb_core::PointCloud::from_positions(vec![
            Point3::new(-0.0, 1.0, 2.0),
            Point3::new(3.0, 4.0, 5.0),
        ]);
        write_cloud_ply_with(
            &p,
            &cloud,
            true,
            &WriteOptions {
                georef_offset: comment,
            },
        )
        .unwrap();
        p
    };
    let g = Vector3::new(600_000.0, 4_000_000.0, 100.0);
    let inputs = vec![
        ply("a.ply", g),
        ply("b.ply", g + Vector3::new(10.0, 0.0, -1.0)),
    ];
    let whole = read_inputs(&inputs, &ReadOptions::default()).unwrap();
    assert_eq!(whole.ensemble.georef_offset, g);
    let p = all_points(&whole);
    // The first input keeps its -0.0 (nothing is added to it); the second moves by (10, 0, -1).
    assert!(p[0].x == 0.0 && p[0].x.is_sign_negative());
    assert_eq!(p[2], Point3::new(10.0, 1.0, 1.0));
    assert_eq!(p[3], Point3::new(13.0, 4.0, 4.0));
    let (streamed, georef) = streamed_in_frame(&inputs, 1);
    assert_eq!((bits(&streamed), georef), (bits(&p), g));
    let e = read_inputs(&[], &ReadOptions::default()).unwrap_err();
    assert!(e.to_string().contains("no input given"), "{e}");
}
