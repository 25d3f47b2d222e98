//! `meshbench map`: maps of parts of the inputs, built apart, merged and meshed, give the bytes
//! of `meshbench mesh` of all inputs; the meshes of the tiles join into the whole mesh.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::process::Command;

use mb_core::synth::{self, PlanePatch, SplitMix64};
use nalgebra::{Point3, Vector3};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_meshbench"))
}

fn run_ok(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "{cmd:?} failed: {stderr}");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Two binary PLY files: a floor and a wall, without sensor origins (so the orientation comes
/// from the map's global sums), overlapping in the voxels along the wall's foot.
fn two_files(dir: &Path) -> [PathBuf; 2] {
    let mut rng = SplitMix64::new(9);
    let patch = |center: Point3<f64>, normal, size| PlanePatch {
        center,
        normal,
        size,
        spacing: 0.03,
        jitter: 0.5,
        noise: 0.003,
    };
    let floor = patch(Point3::new(0.3, 0.2, 0.0), Vector3::z_axis(), 5.0).sample(&mut rng);
    let wall = patch(Point3::new(0.0, 1.9, 1.4), Vector3::y_axis(), 3.0).sample(&mut rng);
    let mut out = Vec::new();
    for (name, pts) in [("floor.ply", floor), ("wall.ply", wall)] {
        let e = synth::ensemble(pts, None);
        let path = dir.join(name);
        mb_io::write_cloud_ply(&path, &e.scans[0].cloud, true).unwrap();
        out.push(path);
    }
    [out[0].clone(), out[1].clone()]
}

/// The triangles of a mesh file as sorted byte records (vertex coordinates of each).
fn triangle_records(path: &Path) -> Vec<Vec<u8>> {
    let m = mb_io::read_mesh_ply(path).unwrap();
    let mut out: Vec<Vec<u8>> = m
        .triangles
        .iter()
        .map(|t| {
            let mut b = Vec::new();
            for &i in t {
                for c in m.vertices[i as usize].coords.iter() {
                    b.extend_from_slice(&c.to_le_bytes());
                }
            }
            b
        })
        .collect();
    out.sort();
    out
}

#[test]
fn parts_built_apart_merge_and_mesh_like_mesh_of_all_inputs() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let [a, b] = two_files(d);
    let s = "0.1";
    run_ok(
        bin()
            .args(["mesh", "-s", s, "-o"])
            .arg(d.join("whole.ply"))
            .arg(&a)
            .arg(&b),
    );
    run_ok(
        bin()
            .args(["map", "build", "-s", s, "-o"])
            .arg(d.join("a.map"))
            .arg(&a),
    );
    run_ok(
        bin()
            .args(["map", "build", "-s", s, "-o"])
            .arg(d.join("b.map"))
            .arg(&b),
    );
    run_ok(
        bin()
            .args(["map", "merge", "-o"])
            .arg(d.join("all.map"))
            .arg(d.join("b.map"))
            .arg(d.join("a.map")),
    );
    run_ok(
        bin()
            .args(["map", "mesh", "-o"])
            .arg(d.join("merged.ply"))
            .arg(d.join("all.map")),
    );
    let whole = std::fs::read(d.join("whole.ply")).unwrap();
    assert_eq!(whole, std::fs::read(d.join("merged.ply")).unwrap());

    // A map of both inputs at once is the merged map, byte for byte.
    run_ok(
        bin()
            .args(["map", "build", "-s", s, "-o"])
            .arg(d.join("ab.map"))
            .arg(&a)
            .arg(&b),
    );
    assert_eq!(
        std::fs::read(d.join("ab.map")).unwrap(),
        std::fs::read(d.join("all.map")).unwrap()
    );

    // The tiles (2 blocks = 1.6 m: they cut through the floor and the wall) join seamlessly.
    let json = run_ok(
        bin()
            .args(["map", "tiles", "--tile-blocks", "2"])
            .arg(d.join("all.map")),
    );
    let doc: serde_json::Value = serde_json::from_str(&json).unwrap();
    let tiles = doc["tiles"].as_array().unwrap();
    assert!(tiles.len() > 4, "{json}");
    let mut union = Vec::new();
    for t in tiles {
        let ijk: Vec<String> = t["tile"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_i64().unwrap().to_string())
            .collect();
        let out = d.join(format!("tile_{}.ply", ijk.join("_")));
        run_ok(
            bin()
                .args([
                    "map",
                    "mesh",
                    "--tile-blocks",
                    "2",
                    "--tile",
                    &ijk.join(","),
                    "-o",
                ])
                .arg(&out)
                .arg(d.join("all.map")),
        );
        union.extend(triangle_records(&out));
    }
    union.sort();
    assert_eq!(union, triangle_records(&d.join("whole.ply")));
}

#[test]
fn map_errors_name_the_file() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let bad = d.join("bad.map");
    std::fs::write(&bad, b"not a map").unwrap();
    let out = bin()
        .args(["map", "mesh", "-o"])
        .arg(d.join("x.ply"))
        .arg(&bad)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bad.map"), "{err}");
    assert!(!d.join("x.ply").exists());
    let [a, _] = two_files(d);
    run_ok(
        bin()
            .args(["map", "build", "-s", "0.1", "-o"])
            .arg(d.join("a.map"))
            .arg(&a),
    );
    run_ok(
        bin()
            .args(["map", "build", "-s", "0.2", "-o"])
            .arg(d.join("c.map"))
            .arg(&a),
    );
    let out = bin()
        .args(["map", "merge", "-o"])
        .arg(d.join("m.map"))
        .arg(d.join("a.map"))
        .arg(d.join("c.map"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("c.map") && err.contains("voxel size"), "{err}");
    assert!(!d.join("m.map").exists());
}
