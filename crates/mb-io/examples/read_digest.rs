//! One line per input with a SHA-256 of everything a read returns, whole and streamed, to show
//! that two builds of the readers (and writers) give the same bits:
//! `cargo run -p mb-io --example read_digest -- [--columns=SPEC] INPUT... [--write=DIR INPUT]
//! [--together=INPUT,INPUT...]`.
//!
//! For each input (a file or a 3DTK folder; `--columns=SPEC` applies to the inputs after it)
//! it prints the point count, the scan count and three digests: [`read_input`], and
//! [`PointStream`] collected by [`StreamCollector`] at chunks of 1,000 and 77,777 points. A
//! digest covers every position's f64 bits, every attribute, each scan's name, pose and sensor
//! origin, the georeference offset, the format name, the dropped count and the warnings.
//! `--write=DIR INPUT` reads INPUT whole, writes it as a points PLY (float and double), a cloud
//! PLY (binary and ascii) and a mesh over its points (binary and ascii PLY, OBJ) into DIR, and
//! prints the SHA-256 of each file's bytes. `--together=A,B,...` reads the inputs as one
//! ensemble, whole ([`read_inputs`]) and streamed with every chunk placed in one
//! [`LocalFrame`], and prints the two ensembles' digests.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};

use mb_core::Scan;
use mb_core::{Ensemble, TriangleMesh};
use mb_io::{
    read_input, write_cloud_ply_with, write_mesh_with, write_points_ply, Loaded, MeshFormat,
    PlyCoordinate, PlyPointsLayout, PointStream, ReadOptions, StreamCollector, StreamItem,
    WriteOptions,
};
use nalgebra::Vector3;
use sha2::{Digest, Sha256};

fn hex(d: impl AsRef<[u8]>) -> String {
    d.as_ref().iter().map(|b| format!("{b:02x}")).collect()
}

fn f64s(h: &mut Sha256, v: impl IntoIterator<Item = f64>) {
    for x in v {
        h.update(x.to_bits().to_le_bytes());
    }
}

fn f32s(h: &mut Sha256, v: impl IntoIterator<Item = f32>) {
    for x in v {
        h.update(x.to_bits().to_le_bytes());
    }
}

fn vec3(h: &mut Sha256, v: &Vector3<f64>) {
    f64s(h, v.iter().copied());
}

fn ensemble_digest(h: &mut Sha256, e: &Ensemble) {
    vec3(h, &e.georef_offset);
    for s in &e.scans {
        h.update(s.name.as_bytes());
        h.update([0]);
        vec3(h, &s.world_from_scan.translation.vector);
        f64s(h, s.world_from_scan.rotation.coords.iter().copied());
        match &s.sensor_origin_in_world {
            Some(o) => {
                h.update([1]);
                vec3(h, &o.coords);
            }
            None => h.update([0]),
        }
        let c = &s.cloud;
        h.update((c.len() as u64).to_le_bytes());
        f64s(h, c.positions.iter().flat_map(|p| p.coords.iter().copied()));
        for (tag, v) in [(b'i', &c.intensity), (b't', &c.temperature)] {
            if let Some(v) = v {
                h.update([tag]);
                f32s(h, v.iter().copied());
            }
        }
        if let Some(v) = &c.color {
            h.update([b'c']);
            v.iter().for_each(|rgb| h.update(rgb));
        }
        if let Some(v) = &c.normals {
            h.update([b'n']);
            f32s(h, v.iter().flat_map(|n| n.iter().copied()));
        }
    }
}

fn loaded_digest(l: &Loaded) -> String {
    let mut h = Sha256::new();
    ensemble_digest(&mut h, &l.ensemble);
    h.update(l.format.as_bytes());
    h.update((l.dropped_nonfinite as u64).to_le_bytes());
    for w in &l.warnings {
        h.update(w.as_bytes());
        h.update([0]);
    }
    hex(h.finalize())
}

fn streamed(path: &Path, options: &ReadOptions, chunk: usize) -> Loaded {
    let stream = PointStream::open(path, options, chunk).unwrap();
    let mut collector = StreamCollector::new(stream.path(), stream.format());
    for item in stream {
        collector.push(item.unwrap());
    }
    collector.finish().unwrap()
}

fn digest_input(path: &Path, options: &ReadOptions) {
    let whole = match read_input(path, options) {
        Ok(whole) => whole,
        Err(e) => {
            let name = path.file_name().unwrap().to_string_lossy();
            return println!("{name} error={e}");
        }
    };
    let a = streamed(path, options, 1000);
    let b = streamed(path, options, 77_777);
    println!(
        "{} points={} scans={} whole={} stream1000={} stream77777={}",
        path.file_name().unwrap().to_string_lossy(),
        whole.ensemble.point_count(),
        whole.ensemble.scans.len(),
        loaded_digest(&whole),
        loaded_digest(&a),
        loaded_digest(&b),
    );
}

fn file_digest(path: &Path) -> String {
    hex(Sha256::digest(std::fs::read(path).unwrap()))
}

fn digest_writers(dir: &Path, path: &Path, options: &ReadOptions) {
    std::fs::create_dir_all(dir).unwrap();
    let loaded = read_input(path, options).unwrap();
    let e = &loaded.ensemble;
    let opts = WriteOptions {
        // A non-zero offset so the georef comment is written and hashed too.
        georef_offset: e.georef_offset + Vector3::new(500_000.0, 4_000_000.5, 12.25),
    };
    let positions: Vec<_> = e
        .scans
        .iter()
        .flat_map(|s| s.cloud.positions.iter().copied())
        .collect();
    let intensity: Option<Vec<f32>> = e
        .scans
        .iter()
        .map(|s| s.cloud.intensity.clone())
        .collect::<Option<Vec<_>>>()
        .map(|v| v.concat());
    let mut outputs: Vec<PathBuf> = Vec::new();
    for (name, coordinates) in [
        ("points_f32.ply", PlyCoordinate::Float32),
        ("points_f64.ply", PlyCoordinate::Float64),
    ] {
        let out = dir.join(name);
        let layout = PlyPointsLayout {
            count: positions.len() as u64,
            coordinates,
            intensity: intensity.is_some(),
            georef_offset: opts.georef_offset,
        };
        write_points_ply(&out, &layout, |w| {
            for (k, chunk) in positions.chunks(4096).enumerate() {
                let i = intensity
                    .as_ref()
                    .map(|v| &v[k * 4096..k * 4096 + chunk.len()]);
                w.write_chunk(chunk, i)?;
            }
            Ok(())
        })
        .unwrap();
        outputs.push(out);
    }
    let cloud = &e.scans[0].cloud;
    for (name, binary) in [("cloud_bin.ply", true), ("cloud_ascii.ply", false)] {
        let out = dir.join(name);
        write_cloud_ply_with(&out, cloud, binary, &opts).unwrap();
        outputs.push(out);
    }
    // A mesh over the points: consecutive triples as triangles (degenerate ones included).
    let n = positions.len() as u32;
    let mesh = TriangleMesh {
        vertices: positions.clone(),
        triangles: (0..n / 3).map(|t| [3 * t, 3 * t + 1, 3 * t + 2]).collect(),
        ..TriangleMesh::default()
    };
    for (name, format) in [
        ("mesh_bin.ply", MeshFormat::PlyBinary),
        ("mesh_ascii.ply", MeshFormat::PlyAscii),
        ("mesh.obj", MeshFormat::Obj),
    ] {
        let out = dir.join(name);
        write_mesh_with(&out, &mesh, format, &opts).unwrap();
        outputs.push(out);
    }
    for out in outputs {
        println!(
            "write {} {} sha256={}",
            path.file_name().unwrap().to_string_lossy(),
            out.file_name().unwrap().to_string_lossy(),
            file_digest(&out)
        );
    }
}

/// The inputs read whole as one ensemble.
fn whole_together(inputs: &[PathBuf], options: &ReadOptions) -> Ensemble {
    mb_io::read_inputs(inputs, options).unwrap().ensemble
}

/// The inputs streamed, every chunk placed in one frame as a consumer of the streams does.
fn streamed_together(inputs: &[PathBuf], options: &ReadOptions) -> Ensemble {
    let mut frame = mb_io::LocalFrame::new();
    let mut ensemble = Ensemble::default();
    for path in inputs {
        for item in PointStream::open(path, options, 10_007).unwrap() {
            match item.unwrap() {
                StreamItem::Scan(info) => {
                    if info.index == 0 {
                        frame.begin_input(info.georef_offset);
                    }
                    ensemble.scans.push(Scan {
                        name: info.name,
                        world_from_scan: info.world_from_scan,
                        sensor_origin_in_world: info.sensor_origin_in_world,
                        cloud: Default::default(),
                    });
                }
                StreamItem::Chunk(mut c) => {
                    frame.place(&mut c.cloud.positions);
                    let scan = ensemble.scans.last_mut().unwrap();
                    scan.cloud.positions.extend(c.cloud.positions);
                }
            }
        }
    }
    ensemble.georef_offset = frame.georef_offset();
    ensemble
}

/// Only what both ways of reading several inputs carry: the georeference and the positions.
fn positions_digest(e: &Ensemble) -> String {
    let mut h = Sha256::new();
    vec3(&mut h, &e.georef_offset);
    for s in &e.scans {
        h.update((s.cloud.len() as u64).to_le_bytes());
        f64s(
            &mut h,
            s.cloud
                .positions
                .iter()
                .flat_map(|p| p.coords.iter().copied()),
        );
    }
    hex(h.finalize())
}

fn digest_together(inputs: &[PathBuf], options: &ReadOptions) {
    let whole = whole_together(inputs, options);
    let streamed = streamed_together(inputs, options);
    let names: Vec<String> = inputs
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    println!(
        "together {} points={} whole={} streamed={}",
        names.join("+"),
        whole.point_count(),
        positions_digest(&whole),
        positions_digest(&streamed),
    );
}

fn main() {
    let mut options = ReadOptions::default();
    let mut write_dir: Option<PathBuf> = None;
    for arg in std::env::args().skip(1) {
        if let Some(spec) = arg.strip_prefix("--columns=") {
            options.columns = (!spec.is_empty()).then(|| spec.to_string());
        } else if let Some(list) = arg.strip_prefix("--together=") {
            let inputs: Vec<PathBuf> = list.split(',').map(PathBuf::from).collect();
            digest_together(&inputs, &options);
        } else if let Some(dir) = arg.strip_prefix("--write=") {
            write_dir = Some(PathBuf::from(dir));
        } else if let Some(dir) = write_dir.take() {
            digest_writers(&dir, Path::new(&arg), &options);
        } else {
            digest_input(Path::new(&arg), &options);
        }
    }
}
