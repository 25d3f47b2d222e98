//! Streaming equals the whole-file read, bit for bit, for every format, chunk size and block
//! size (blocks of 1 and 13 bytes cut every binary record and text line); chunk sizes and
//! scan headers are as documented; the stream runs on its own thread; real clouds.

use std::path::Path;

use mb_core::PointCloud;
use nalgebra::{Point3, Vector3};
use proptest::prelude::*;

use super::las_read::write_las;
use super::pcd_read::{small_cloud, write_pcd};
use super::ply_read::{attr_cloud, big_endian_ply};
use super::*;
use crate::pcd::header::Data;

/// Positions and attributes compared by their bits.
fn cloud_bits(c: &PointCloud) -> Vec<u64> {
    let mut out = Vec::new();
    for p in &c.positions {
        out.extend([p.x.to_bits(), p.y.to_bits(), p.z.to_bits()]);
    }
    for v in [&c.intensity, &c.temperature].into_iter().flatten() {
        out.push(u64::MAX);
        out.extend(v.iter().map(|x| u64::from(x.to_bits())));
    }
    if let Some(v) = &c.color {
        out.push(u64::MAX - 1);
        out.extend(
            v.iter()
                .map(|c| u64::from(u32::from_le_bytes([c[0], c[1], c[2], 0]))),
        );
    }
    if let Some(v) = &c.normals {
        out.push(u64::MAX - 2);
        for n in v {
            out.extend([n.x, n.y, n.z].map(|x| u64::from(x.to_bits())));
        }
    }
    out
}

/// The two reads are the same, bit for bit.
pub(crate) fn assert_same(a: &Loaded, b: &Loaded, what: &str) {
    assert_eq!(a.format, b.format, "{what}");
    assert_eq!(a.dropped_nonfinite, b.dropped_nonfinite, "{what}");
    assert_eq!(a.warnings, b.warnings, "{what}");
    assert_eq!(a.ensemble.georef_offset, b.ensemble.georef_offset, "{what}");
    assert_eq!(a.ensemble.scans.len(), b.ensemble.scans.len(), "{what}");
    for (x, y) in a.ensemble.scans.iter().zip(&b.ensemble.scans) {
        assert_eq!(x.name, y.name, "{what}");
        assert_eq!(x.world_from_scan, y.world_from_scan, "{what}");
        assert_eq!(x.sensor_origin_in_world, y.sensor_origin_in_world, "{what}");
        assert_eq!(x.cloud.attributes(), y.cloud.attributes(), "{what}");
        assert!(
            cloud_bits(&x.cloud) == cloud_bits(&y.cloud),
            "{what}: points differ"
        );
    }
}

/// Stream `path` and check the items' order, chunk sizes and progress; returns the items
/// collected and the error that ended the stream, if any.
pub(crate) fn stream_items(
    path: &Path,
    options: &ReadOptions,
    chunk: usize,
    block: usize,
) -> (Result<Loaded, IoError>, usize) {
    let s = match PointStream::open_with_block(path, options, chunk, block) {
        Ok(s) => s,
        Err(e) => return (Err(e), 0),
    };
    let progress = s.progress();
    let mut collector = StreamCollector::new(s.path(), s.format());
    let mut scan: Option<ScanInfo> = None;
    // Per scan: the chunk sizes seen.
    let mut sizes: Vec<usize> = Vec::new();
    let mut delivered = 0usize;
    let mut last_consumed = 0;
    let check_sizes = |sizes: &[usize]| {
        if let Some((_, body)) = sizes.split_last() {
            assert!(
                body.iter().all(|&n| n == chunk),
                "chunk sizes {sizes:?} for {chunk}"
            );
        }
    };
    for item in s {
        let consumed = progress.bytes_consumed();
        assert!(consumed >= last_consumed, "progress went back");
        last_consumed = consumed;
        match item {
            Ok(StreamItem::Scan(info)) => {
                check_sizes(&sizes);
                sizes.clear();
                assert_eq!(info.index, scan.as_ref().map_or(0, |s| s.index + 1));
                scan = Some(info.clone());
                collector.push(StreamItem::Scan(info));
            }
            Ok(StreamItem::Chunk(c)) => {
                let info = scan.as_ref().expect("a chunk before its scan");
                assert_eq!(c.scan, info.index);
                assert_eq!(c.first_point, sizes.iter().sum::<usize>());
                assert_eq!(c.cloud.attributes(), info.attributes);
                assert!(c.cloud.len() <= chunk);
                assert!(
                    !c.cloud.is_empty() || c.dropped_nonfinite > 0,
                    "an empty chunk"
                );
                assert!(c.cloud.validate().is_ok());
                sizes.push(c.cloud.len());
                delivered += c.cloud.len();
                collector.push(StreamItem::Chunk(c));
            }
            Err(e) => return (Err(e), delivered),
        }
    }
    check_sizes(&sizes);
    assert_eq!(
        progress.bytes_consumed(),
        progress.bytes_total(),
        "progress at the end"
    );
    (collector.finish(), delivered)
}

/// Streaming `path` in every combination equals [`read_input`] (and `read_all` at that
/// chunk size).
pub(crate) fn check_stream(path: &Path, options: &ReadOptions, chunks: &[usize], blocks: &[usize]) {
    let whole = read_input(path, options);
    for &chunk in chunks {
        for &block in blocks {
            let what = format!("{} chunk {chunk} block {block}", path.display());
            let (streamed, _) = stream_items(path, options, chunk, block);
            let all = PointStream::open_with_block(path, options, chunk, block)
                .and_then(PointStream::read_all);
            for other in [&streamed, &all] {
                match (&whole, other) {
                    (Ok(a), Ok(b)) => assert_same(a, b, &what),
                    (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string(), "{what}"),
                    (a, b) => panic!(
                        "{what}: whole {:?} but streamed {:?}",
                        a.as_ref().map(|l| l.ensemble.point_count()),
                        b.as_ref().map(|l| l.ensemble.point_count())
                    ),
                }
            }
        }
    }
}

const CHUNKS: [usize; 4] = [1, 7, 4096, 1000];
const BLOCKS: [usize; 3] = [1, 13, 1 << 23];

#[test]
fn ply_streams_like_the_whole_file() {
    let d = tmp();
    let cloud = attr_cloud(2_345);
    for binary in [true, false] {
        let p = d.path().join(format!("c{binary}.ply"));
        write_cloud_ply(&p, &cloud, binary).unwrap();
        check_stream(&p, &ReadOptions::default(), &CHUNKS, &BLOCKS);
    }
    // Big endian doubles with a list in the vertex element (variable-size records) and an
    // element before the vertices.
    let p = write(d.path(), "be.ply", big_endian_ply());
    check_stream(&p, &ReadOptions::default(), &CHUNKS, &BLOCKS);
    let p = write(d.path(), "lists.ply", list_ply(3_001, true));
    check_stream(&p, &ReadOptions::default(), &CHUNKS, &BLOCKS);
    let strict = ReadOptions {
        strict_nonfinite: true,
        ..ReadOptions::default()
    };
    check_stream(&p, &strict, &[7, 4096], &[13]);
}

/// A binary PLY of `n` vertices: x y z float, a list of 0–2 floats, intensity uchar; every
/// 50th vertex has a NaN x when `with_nan`.
pub(crate) fn list_ply(n: usize, with_nan: bool) -> Vec<u8> {
    let mut b = format!(
        "ply\nformat binary_little_endian 1.0\nelement vertex {n}\nproperty float x\n\
         property float y\nproperty float z\nproperty list uchar float extra\n\
         property uchar intensity\nend_header\n"
    )
    .into_bytes();
    for i in 0..n {
        let x = if with_nan && i % 50 == 49 {
            f32::NAN
        } else {
            i as f32 * 0.5
        };
        for c in [x, 1.0, -(i as f32)] {
            b.extend_from_slice(&c.to_le_bytes());
        }
        b.push((i % 3) as u8);
        for k in 0..i % 3 {
            b.extend_from_slice(&(k as f32).to_le_bytes());
        }
        b.push((i % 256) as u8);
    }
    b
}

#[test]
fn pcd_streams_like_the_whole_file() {
    let d = tmp();
    let mut cloud = small_cloud(2_345);
    cloud.positions[5].x = f64::NAN;
    for data in [Data::Ascii, Data::Binary, Data::Compressed] {
        let p = write(d.path(), "c.pcd", write_pcd(&cloud, data, 2_345, 1));
        check_stream(&p, &ReadOptions::default(), &CHUNKS, &BLOCKS);
        // Organised: NaN pixels dropped always.
        let p = write(d.path(), "o.pcd", write_pcd(&cloud, data, 35, 67));
        check_stream(&p, &ReadOptions::default(), &[7, 1000], &[13, 1 << 23]);
    }
}

#[test]
fn text_and_3dtk_stream_like_the_whole_file() {
    let d = tmp();
    let mut text = String::from("# exported\nx,y,z,intensity,label\n");
    for i in 0..2_345 {
        if i % 101 == 7 {
            text.push_str("nan,0,0,1,x\n\n# comment\n");
        }
        text.push_str(&format!("{}.25, {}, -{i}e-3, {i}, w\r\n", i / 7, i % 13));
    }
    let p = write(d.path(), "c.csv", &text);
    check_stream(&p, &ReadOptions::default(), &CHUNKS, &BLOCKS);
    let scans = d.path().join("scans");
    std::fs::create_dir(&scans).unwrap();
    for s in 0..3 {
        let mut t = String::new();
        for i in 0..(500 + 700 * s) {
            t.push_str(&format!("{} {} {} {}\n", i * 3 + s, i % 17, -i, i % 5));
        }
        if s == 1 {
            t.push_str("nan 0 0 1\n");
        }
        write(&scans, &format!("scan{s:03}.3d"), t);
        write(
            &scans,
            &format!("scan{s:03}.pose"),
            format!("{s}0 0 5\n0 {s}5 1\n"),
        );
    }
    check_stream(&scans, &ReadOptions::default(), &CHUNKS, &BLOCKS);
    let range = ReadOptions {
        start: Some(1),
        end: Some(2),
        ..ReadOptions::default()
    };
    check_stream(&scans, &range, &[7], &[13]);
}

#[test]
fn raw_streams_like_the_whole_file() {
    let d = tmp();
    let mut b = Vec::new();
    for i in 0..2_345u32 {
        let x = if i % 200 == 3 { f32::NAN } else { i as f32 };
        for v in [x, 1.5, -2.0, (i % 7) as f32 / 7.0, 0.25, 1.0] {
            b.extend_from_slice(&v.to_le_bytes());
        }
    }
    let p = write(d.path(), "c.bin", b);
    let opts = ReadOptions {
        columns: Some("x,y,z,r,g,b".into()),
        ..ReadOptions::default()
    };
    check_stream(&p, &opts, &CHUNKS, &BLOCKS);
}

#[test]
fn las_and_laz_stream_like_the_whole_file_across_laz_chunks() {
    let d = tmp();
    // 120,003 points: the LAZ writer compresses in chunks of 50,000 points and our worker
    // decodes batches of 2^16 points, so chunks of 7, 4096 and 50,001 points cut both.
    let pts: Vec<_> = (0..120_003u32)
        .map(|i| {
            let f = f64::from(i);
            (
                500_000.0 + f * 0.01,
                5_000_000.0 - f * 0.003,
                (f * 0.1).sin(),
                (i % 4000) as u16,
                [(i % 65536) as u16, ((i * 7) % 65536) as u16, 4096],
            )
        })
        .collect();
    for ext in ["las", "laz"] {
        let p = d.path().join(format!("g.{ext}"));
        write_las(&p, &pts);
        check_stream(&p, &ReadOptions::default(), &[7, 4096, 50_001], &[1 << 23]);
    }
}

#[test]
fn scan_headers_come_first_with_name_pose_and_origin() {
    let dir = super::dtk_read::sample_dir();
    if !dir.is_dir() {
        println!(
            "SKIPPED scan_headers_come_first_with_name_pose_and_origin: {} is absent",
            dir.display()
        );
        return;
    }
    let whole = read(&dir).unwrap();
    let s = PointStream::open(&dir, &ReadOptions::default(), 50_000).unwrap();
    assert_eq!(
        s.progress().bytes_total(),
        2_000_635 + 2_005_266 + 2_004_614
    );
    let mut infos = Vec::new();
    let mut chunks_per_scan = vec![0usize; 3];
    for item in s {
        match item.unwrap() {
            StreamItem::Scan(i) => infos.push(i),
            StreamItem::Chunk(c) => {
                assert_eq!(c.scan + 1, infos.len(), "chunks follow their scan header");
                chunks_per_scan[c.scan] += 1;
            }
        }
    }
    assert_eq!(chunks_per_scan, vec![2, 2, 2]);
    for (info, scan) in infos.iter().zip(&whole.ensemble.scans) {
        assert_eq!(info.name, scan.name);
        assert_eq!(info.world_from_scan, scan.world_from_scan);
        assert_eq!(info.sensor_origin_in_world, scan.sensor_origin_in_world);
        assert_eq!(info.format, "3dtk uos");
        assert_eq!(info.declared_points, None);
    }
}

#[test]
fn stream_runs_on_its_own_thread_and_hands_chunks_to_another() {
    fn is_send<T: Send>() {}
    is_send::<PointStream>();
    is_send::<PointChunk>();
    is_send::<Progress>();
    let d = tmp();
    let p = d.path().join("c.ply");
    write_cloud_ply(&p, &attr_cloud(10_000), true).unwrap();
    let whole = read(&p).unwrap();
    let stream = PointStream::open(&p, &ReadOptions::default(), 999).unwrap();
    let progress = stream.progress();
    let (tx, rx) = std::sync::mpsc::sync_channel(2);
    let reader = std::thread::spawn(move || {
        for item in stream {
            tx.send(item.unwrap()).unwrap();
        }
    });
    let ingest = std::thread::spawn(move || {
        let mut c = StreamCollector::new(&p, InputFormat::Ply);
        for item in rx {
            c.push(item);
        }
        c.finish().unwrap()
    });
    reader.join().unwrap();
    let got = ingest.join().unwrap();
    assert_same(&whole, &got, "threads");
    assert_eq!(progress.bytes_consumed(), progress.bytes_total());
}

#[test]
fn real_clouds_stream_like_the_whole_file() {
    let dir = shared_data("real-dev");
    if !dir.is_dir() {
        println!(
            "SKIPPED real_clouds_stream_like_the_whole_file: {} is absent",
            dir.display()
        );
        return;
    }
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            matches!(
                p.extension().and_then(|e| e.to_str()),
                Some("pcd" | "las" | "laz" | "bin")
            )
        })
        .collect();
    files.sort();
    for p in &files {
        let columns = match p.file_name().and_then(|n| n.to_str()) {
            Some(n) if n.starts_with("kitti") => Some("x,y,z,intensity".to_string()),
            Some(n) if n.starts_with("sunrgbd") => Some("x,y,z,r,g,b".to_string()),
            _ => None,
        };
        let opts = ReadOptions {
            columns,
            ..ReadOptions::default()
        };
        check_stream(p, &opts, &[4096, 100_003], &[65_537, 1 << 23]);
    }
    let sample = super::dtk_read::sample_dir();
    if sample.is_dir() {
        check_stream(
            &sample,
            &ReadOptions::default(),
            &[4096, 100_003],
            &[65_537, 1 << 23],
        );
    }
}

#[test]
fn stream_points_are_identical_for_any_thread_count() {
    let d = tmp();
    let mut t = String::new();
    for i in 0..300_000 {
        t.push_str(&format!("{}.5 {} {} {}\n", i, i % 91, -(i % 7), i % 3));
    }
    let p = write(d.path(), "big.xyz", t);
    let run = |n: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
            .install(|| {
                stream_items(&p, &ReadOptions::default(), 4096, 1 << 20)
                    .0
                    .unwrap()
            })
    };
    let one = run(1);
    assert_eq!(one.ensemble.point_count(), 300_000);
    assert_same(&one, &run(2), "2 threads");
    assert_same(&one, &run(8), "8 threads");
}

/// A random cloud with finite f32-representable positions and the given attributes.
fn random_cloud(seed: u64, n: usize, attrs: u8) -> PointCloud {
    let mut rng = mb_core::synth::SplitMix64::new(seed);
    let mut c = PointCloud::from_positions(
        (0..n)
            .map(|_| {
                Point3::new(
                    rng.range(-100.0, 100.0) as f32 as f64,
                    rng.range(-100.0, 100.0) as f32 as f64,
                    rng.range(-5.0, 30.0) as f32 as f64,
                )
            })
            .collect(),
    );
    if attrs & 1 != 0 {
        c.intensity = Some((0..n).map(|_| rng.uniform() as f32).collect());
    }
    if attrs & 2 != 0 {
        c.color = Some((0..n).map(|i| [i as u8, (i / 3) as u8, 9]).collect());
    }
    if attrs & 4 != 0 {
        c.normals = Some((0..n).map(|_| Vector3::new(0.0, 0.0, 1.0)).collect());
    }
    c
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, .. ProptestConfig::default() })]

    #[test]
    fn stream_equals_whole_for_random_clouds_written_by_our_writers(
        seed in any::<u64>(),
        n in 1usize..3000,
        attrs in 0u8..8,
        chunk in 1usize..5000,
        block in prop::sample::select(vec![1usize, 5, 64, 4093, 1 << 23]),
        kind in 0usize..6,
    ) {
        let d = tmp();
        let cloud = random_cloud(seed, n, attrs);
        let p = match kind {
            0 | 1 => {
                let p = d.path().join("c.ply");
                write_cloud_ply(&p, &cloud, kind == 0).unwrap();
                p
            }
            2 => {
                let p = d.path().join("p.ply");
                let layout = PlyPointsLayout {
                    count: n as u64,
                    coordinates: PlyCoordinate::Float64,
                    intensity: cloud.intensity.is_some(),
                    ..PlyPointsLayout::default()
                };
                write_points_ply(&p, &layout, |w| {
                    for (k, part) in cloud.positions.chunks(777).enumerate() {
                        let i = cloud.intensity.as_ref().map(|v| &v[k * 777..k * 777 + part.len()]);
                        w.write_chunk(part, i)?;
                    }
                    Ok(())
                })
                .unwrap();
                p
            }
            k => {
                let data = [Data::Ascii, Data::Binary, Data::Compressed][k - 3];
                write(d.path(), "c.pcd", write_pcd(&cloud, data, n, 1))
            }
        };
        let whole = read(&p).unwrap();
        prop_assert_eq!(whole.ensemble.point_count(), n);
        let (streamed, delivered) = stream_items(&p, &ReadOptions::default(), chunk, block);
        prop_assert_eq!(delivered, n);
        assert_same(&whole, &streamed.unwrap(), "random cloud");
    }
}
