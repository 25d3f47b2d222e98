//! Mesh a real cloud with voxel planes and write the mesh and the points (both in the
//! reader's local frame) for an independent evaluator.
//!
//! `cargo run --release -p mb-voxel-planes --example real_clouds -- INPUT CELL OUT_DIR
//! [name=value ...]`, e.g. `... ../shared/data/real-dev/five_people.pcd 0.05 /tmp/vp fill=none`.
//! Writes `OUT_DIR/mesh.ply` and `OUT_DIR/points.ply` and prints one line of JSON with the
//! counts and the mesh time (median of 5 runs).
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::Instant;

use mb_core::{MesherFactory, MesherSettings, PointCloud};
use mb_voxel_planes::VoxelPlanesFactory;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    assert!(
        args.len() >= 3,
        "usage: real_clouds INPUT CELL OUT_DIR [name=value ...]"
    );
    let input = PathBuf::from(&args[0]);
    let cell: f64 = args[1].parse().expect("CELL must be a number of metres");
    let out = PathBuf::from(&args[2]);
    std::fs::create_dir_all(&out).expect("create OUT_DIR");
    let values: BTreeMap<String, String> = args[3..]
        .iter()
        .map(|a| {
            let (k, v) = a.split_once('=').expect("parameters are name=value");
            (k.to_string(), v.to_string())
        })
        .collect();
    let loaded = mb_io::read_input(&input, &mb_io::ReadOptions::default()).expect("read input");
    let settings = MesherSettings {
        voxel_size: cell,
        values,
    };
    let mesher = VoxelPlanesFactory.create(&settings).expect("parameters");
    let mut times = Vec::new();
    let mut result = None;
    for _ in 0..5 {
        let t = Instant::now();
        let r = mesher.mesh(&loaded.ensemble).expect("mesh");
        times.push(t.elapsed().as_secs_f64());
        result = Some(r);
    }
    times.sort_by(f64::total_cmp);
    let r = result.expect("ran");
    mb_io::write_mesh(&out.join("mesh.ply"), &r.mesh, mb_io::MeshFormat::PlyBinary)
        .expect("write mesh");
    let mut points = PointCloud::default();
    for scan in &loaded.ensemble.scans {
        points.positions.extend_from_slice(&scan.cloud.positions);
    }
    mb_io::write_cloud_ply(&out.join("points.ply"), &points, true).expect("write points");
    println!(
        "{{\"input\": {:?}, \"cell\": {cell}, \"points\": {}, \"voxels\": {}, \"polygons\": {}, \"triangles\": {}, \"mesh_s\": {:.4}, \"params\": {}}}",
        input.display().to_string(),
        points.positions.len(),
        r.counters.get("occupied_voxels").copied().unwrap_or(0.0),
        r.counters.get("polygons").copied().unwrap_or(0.0),
        r.mesh.triangle_count(),
        times[times.len() / 2],
        mesher.params()
    );
}
