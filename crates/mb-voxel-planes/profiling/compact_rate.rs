//! The compact voxel-planes file measured: bytes per voxel, encode and decode time against the
//! mesh time, the decoded mesh's point-to-surface error against the full-precision one's, and
//! the entropy coders the payload could use; or the delta bytes per sweep of a simulated
//! recipe fed sweep by sweep.
//!
//! `cargo run --release -p mb-voxel-planes --example compact_rate -- INPUT CELL [name=value ...]`
//! (INPUT a cloud file, a 3DTK folder, several joined by `+`, or `sim:RECIPE` for a simulated
//! recipe; names are
//! `normal_bits`, `offset_bits`, `rect_bits`, `attribute_bits`, `zstd_level`,
//! `attributes=none|colour|all` (what of the points' values the map keeps; default all),
//! `coders=false` (skip the comparison of entropy coders), `relative=false` (deltas coded on
//! their own, not against the receiver's map),
//! `columns=x,y,z,...` for raw records, and `deltas=true` to feed the scans one by one and
//! measure the deltas). Prints one JSON line.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::io::Write;
use std::path::PathBuf;
use std::time::Instant;

use mb_core::Ensemble;
use mb_eval::metrics::{point_to_surface, MeshDistance};
use mb_voxel_planes::compact::{payload_columns, CompactMap, CompactParams};
use mb_voxel_planes::{IncrementalMap, MeshParams, PointAttributes, VoxelMap};

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn time<T>(runs: usize, mut f: impl FnMut() -> T) -> (T, f64) {
    let mut times = Vec::new();
    let mut out = None;
    for _ in 0..runs {
        let t = Instant::now();
        out = Some(f());
        times.push(t.elapsed().as_secs_f64());
    }
    (out.unwrap(), median(times))
}

/// The points' values a measured map keeps.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Kept {
    None,
    Colour,
    All,
}

/// `scan` with only the values `kept` asks for.
fn kept(scan: &mb_core::Scan, kept: Kept) -> mb_core::Scan {
    let mut scan = scan.clone();
    if kept != Kept::All {
        scan.cloud.intensity = None;
        scan.cloud.temperature = None;
    }
    if kept == Kept::None {
        scan.cloud.color = None;
    }
    scan
}

fn build(e: &Ensemble, s: f64, attributes: Kept) -> VoxelMap {
    let mut map = VoxelMap::new(s).unwrap().without_change_tracking();
    for scan in &e.scans {
        map.insert_scan(&kept(scan, attributes)).unwrap();
    }
    map
}

/// Bytes and seconds of each coder on the concatenated columns.
fn coders(columns: &[Vec<u8>]) -> String {
    let raw: Vec<u8> = columns.concat();
    let mut out = Vec::new();
    let mut put = |name: &str, f: &dyn Fn() -> usize| {
        let (bytes, secs) = time(3, f);
        out.push(format!("\"{name}\": [{bytes}, {secs:.4}]"));
    };
    put("raw", &|| raw.len());
    for level in [1, 3, 9, 19] {
        put(&format!("zstd-{level}"), &|| {
            zstd::bulk::compress(&raw, level).unwrap().len()
        });
    }
    put("zstd-9-per-column", &|| {
        columns
            .iter()
            .map(|c| zstd::bulk::compress(c, 9).unwrap().len())
            .sum()
    });
    for q in [5, 9, 11] {
        put(&format!("brotli-{q}"), &|| {
            let mut o = Vec::new();
            let p = brotli::enc::BrotliEncoderParams {
                quality: q,
                lgwin: 22,
                ..Default::default()
            };
            brotli::BrotliCompress(&mut &raw[..], &mut o, &p).unwrap();
            o.len()
        });
    }
    put("lz4_flex", &|| lz4_flex::compress(&raw).len());
    put("deflate-9", &|| {
        let mut e = flate2::write::DeflateEncoder::new(Vec::new(), flate2::Compression::best());
        e.write_all(&raw).unwrap();
        e.finish().unwrap().len()
    });
    format!("{{{}}}", out.join(", "))
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    assert!(
        args.len() >= 2,
        "usage: compact_rate INPUT CELL [name=value ...]"
    );
    let s: f64 = args[1].parse().expect("CELL in metres");
    let mut params = CompactParams::default();
    let (mut attributes, mut deltas, mut compare_coders) = (Kept::All, false, true);
    let mut relative = true;
    let mut read = mb_io::ReadOptions::default();
    for a in &args[2..] {
        let (k, v) = a.split_once('=').expect("name=value");
        match k {
            "normal_bits" => params.normal_bits = v.parse().unwrap(),
            "offset_bits" => params.offset_bits = v.parse().unwrap(),
            "attribute_bits" => params.attribute_bits = v.parse().unwrap(),
            "zstd_level" => params.zstd_level = v.parse().unwrap(),
            "rect_bits" => params.rect_bits = v.parse().unwrap(),
            "rect_min_clip" => params.rect_min_clip = v.parse().unwrap(),
            "rate_tolerance" => params.rate_tolerance = v.parse().unwrap(),
            "attributes" => {
                attributes = match v {
                    "none" => Kept::None,
                    "colour" => Kept::Colour,
                    "all" => Kept::All,
                    _ => panic!("attributes=none|colour|all"),
                }
            }
            "columns" => read.columns = Some(v.into()),
            "deltas" => deltas = v.parse().unwrap(),
            "coders" => compare_coders = v.parse().unwrap(),
            "relative" => relative = v.parse().unwrap(),
            _ => panic!("unknown parameter {k}"),
        }
    }
    params.validate().unwrap();
    let ensemble = match args[0].strip_prefix("sim:") {
        Some(name) => mb_sim::recipes::recipe(name, false)
            .expect("recipe")
            .ensemble(1),
        None => {
            let inputs: Vec<PathBuf> = args[0].split('+').map(PathBuf::from).collect();
            mb_io::read_inputs(&inputs, &read).expect("read").ensemble
        }
    };
    let points: usize = ensemble.scans.iter().map(|s| s.cloud.len()).sum();
    let mesh = MeshParams::default();
    if deltas {
        return measure_deltas(&ensemble, s, &mesh, &params, attributes, relative);
    }
    let (map, build_s) = time(3, || build(&ensemble, s, attributes));
    let (full, mesh_s) = time(3, || {
        map.triangle_mesh_timed(&mesh, &mut Default::default()).0
    });
    // The mesh and the compact map from one solve: the compact map's share is the time
    // beyond the plain mesh step.
    let ((compact, meshed), meshed_s) =
        time(3, || CompactMap::from_map_meshed(&map, &mesh, &params));
    assert_eq!(meshed.triangles, full.triangles, "one solve, the same mesh");
    // The quantisation alone: the planes solved as the mesh step solves them, then quantised.
    let mut quantise_runs: Vec<f64> = (0..3)
        .map(|_| {
            let solved = CompactMap::solve(&map, &mesh);
            let t = Instant::now();
            let c = CompactMap::from_solved(&map, &mesh, solved, &params);
            let dt = t.elapsed().as_secs_f64();
            assert_eq!(c, compact, "solve + from_solved = from_map_meshed");
            dt
        })
        .collect();
    quantise_runs.sort_by(f64::total_cmp);
    let quantise_s = quantise_runs[1];
    let (bytes, encode_s) = time(3, || compact.to_bytes(params.zstd_level));
    let (back, decode_s) = time(3, || CompactMap::from_bytes(&bytes).unwrap());
    assert_eq!(back, compact, "the file round-trips");
    let (decoded, draw_s) = time(3, || back.to_triangle_mesh());
    let all: Vec<_> = ensemble
        .scans
        .iter()
        .flat_map(|s| s.cloud.positions.iter().copied())
        .collect();
    let p2s = |m| point_to_surface(&all, &MeshDistance::new(m).unwrap(), 300_000, 7).mean / s;
    let (p_full, p_dec) = (p2s(&full), p2s(&decoded));
    let n = compact.voxels.len();
    println!(
        "{{\"input\": {:?}, \"cell\": {s}, \"points\": {points}, \"voxels\": {n}, \"points_per_voxel\": {:.2}, \"attributes\": \"{:?}\", \"rects\": {}, \"bytes\": {}, \"bytes_per_voxel\": {:.3}, \"raw_points_bytes\": {}, \"p2s_full\": {p_full:.5}, \"p2s_decoded\": {p_dec:.5}, \"p2s_ratio\": {:.4}, \"build_s\": {build_s:.4}, \"mesh_s\": {mesh_s:.4}, \"quantise_s\": {quantise_s:.4}, \"encode_s\": {encode_s:.4}, \"decode_s\": {decode_s:.4}, \"draw_s\": {draw_s:.4}, \"meshed_s\": {meshed_s:.4}, \"codec_share_of_mesh\": {:.3}, \"area_ratio\": {:.4}, \"quant\": \"{:?}\", \"triangles\": [{}, {}], \"params\": \"{:?}\", \"column_bytes\": {:?}, \"coders\": {}}}",
        args[0],
        points as f64 / n.max(1) as f64,
        attributes,
        compact.voxels.iter().filter(|v| v.rect.is_some()).count(),
        bytes.len(),
        bytes.len() as f64 / n.max(1) as f64,
        points * 12,
        p_dec / p_full,
        (quantise_s + encode_s + decode_s) / (build_s + mesh_s),
        decoded.area() / full.area(),
        compact.quant,
        full.triangles.len(),
        decoded.triangles.len(),
        params,
        payload_columns(&compact)
            .iter()
            .map(|c| zstd::bulk::compress(c, params.zstd_level).unwrap().len())
            .collect::<Vec<_>>(),
        if compare_coders {
            coders(&payload_columns(&compact))
        } else {
            "{}".to_string()
        },
    );
}

/// Feed the scans one by one into an incremental map; per update the delta's bytes.
fn measure_deltas(
    e: &Ensemble,
    s: f64,
    mesh: &MeshParams,
    params: &CompactParams,
    attributes: Kept,
    relative: bool,
) {
    let mut map = IncrementalMap::with_voxel_size(s).unwrap();
    let mut receiver: Option<CompactMap> = None;
    let mut params = *params;
    let mut rows = Vec::new();
    for scan in &e.scans {
        let scan = kept(scan, attributes);
        map.insert(
            &scan.cloud.positions,
            scan.sensor_origin_in_world,
            PointAttributes::of_cloud(&scan.cloud),
        )
        .unwrap();
        let delta = map.update(mesh);
        let d = CompactMap::from_delta(&map, &delta, &params);
        let changed = d.voxels.len() + d.removed.len();
        // The sender knows what the receiver holds: only what changed in the coding is sent.
        let d = match receiver.as_ref() {
            Some(r) => d.without_unchanged(r),
            None => d,
        };
        // Coded against the receiver's map, which the sender mirrors.
        let bytes = match receiver.as_ref() {
            Some(r) if relative => d.to_delta_bytes(params.zstd_level, r).unwrap(),
            _ => d.to_bytes(params.zstd_level),
        };
        let sent = d.voxels.len() + d.removed.len();
        match receiver.as_mut() {
            None => {
                let first = CompactMap::from_map(map.map(), mesh, &params);
                // The deltas take the first map's bits.
                params = params.with_quant(first.quant);
                receiver = Some(first);
            }
            Some(r) => r.apply_bytes(&bytes).unwrap(),
        }
        rows.push((bytes.len(), changed, scan.cloud.len(), sent));
    }
    let last = CompactMap::from_map(map.map(), mesh, &params);
    let equal = receiver.is_some_and(|r| r.voxels == last.voxels);
    let later = &rows[1..];
    let bytes: usize = later.iter().map(|r| r.0).sum();
    let changed: usize = later.iter().map(|r| r.1).sum();
    let sent: usize = later.iter().map(|r| r.3).sum();
    println!(
        "{{\"sweeps\": {}, \"cell\": {s}, \"delta_bytes_per_sweep\": {:.1}, \"changed_voxels_per_sweep\": {:.1}, \"bytes_per_changed_voxel\": {:.3}, \"sent_voxels_per_sweep\": {:.1}, \"points_per_sweep\": {:.0}, \"final_voxels\": {}, \"final_map_bytes\": {}, \"receiver_equals_final\": {equal}, \"relative\": {relative}}}",
        rows.len(),
        bytes as f64 / later.len().max(1) as f64,
        changed as f64 / later.len().max(1) as f64,
        bytes as f64 / changed.max(1) as f64,
        sent as f64 / later.len().max(1) as f64,
        later.iter().map(|r| r.2).sum::<usize>() as f64 / later.len().max(1) as f64,
        last.voxels.len(),
        last.to_bytes(params.zstd_level).len(),
    );
}
