//! `meshbench mesh -o x.glb` and `meshbench convert` between PLY, OBJ and GLB: format by
//! extension, colour from the points, the georeference offset carried, bad requests refused
//! before anything is written.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::process::Command;

use mb_core::synth::{self, PlanePatch, SplitMix64};
use nalgebra::{Point3, Vector3};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_meshbench"))
}

fn run(cmd: &mut Command) -> (bool, String) {
    let out = cmd.output().unwrap();
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A coloured, georeferenced floor (colour by x) written as binary PLY.
fn coloured_cloud(dir: &Path) -> PathBuf {
    let pts = PlanePatch {
        center: Point3::new(0.0, 0.0, 0.0),
        normal: Vector3::z_axis(),
        size: 3.0,
        spacing: 0.04,
        jitter: 0.5,
        noise: 0.002,
    }
    .sample(&mut SplitMix64::new(9));
    let mut e = synth::ensemble(pts, None);
    let cloud = &mut e.scans[0].cloud;
    cloud.color = Some(
        cloud
            .positions
            .iter()
            .map(|p| [((p.x + 1.5) * 80.0) as u8, 100, 200])
            .collect(),
    );
    let path = dir.join("cloud.ply");
    let offset = Vector3::new(500_000.0, 4_000_000.0, 100.0);
    mb_io::write_cloud_ply_with(
        &path,
        &e.scans[0].cloud,
        true,
        &mb_io::WriteOptions {
            georef_offset: offset,
        },
    )
    .unwrap();
    path
}

#[test]
fn mesh_to_glb_then_convert_between_every_format() {
    let tmp = tempfile::tempdir().unwrap();
    let cloud = coloured_cloud(tmp.path());
    let glb = tmp.path().join("floor.GLB");
    let (ok, err) = run(bin().arg("mesh").arg(&cloud).arg("-o").arg(&glb).args([
        "--method",
        "occupancy-cubes",
        "-s",
        "0.2",
    ]));
    assert!(ok, "{err}");
    let from_glb = mb_gltf::read_glb(&glb).unwrap();
    assert!(
        from_glb.face_colors.is_some(),
        "coloured points, coloured GLB"
    );
    // World coordinates in the GLB: the georeference offset is in the node's translation.
    let b = from_glb.bounds().unwrap();
    assert!(b.min.x > 499_990.0 && b.max.y < 4_000_010.0, "{b:?}");

    // GLB -> PLY: shifted back to a local origin, offset recorded, colours kept.
    let ply = tmp.path().join("floor.ply");
    let (ok, err) = run(bin().arg("convert").arg(&glb).arg("-o").arg(&ply));
    assert!(ok, "{err}");
    let back = mb_io::read_mesh_ply(&ply).unwrap();
    assert_eq!(back.triangles, from_glb.triangles);
    assert_eq!(back.face_colors, from_glb.face_colors);
    let header = std::fs::read(&ply).unwrap();
    assert!(String::from_utf8_lossy(&header[..400]).contains("comment georef_offset 499"));

    // PLY -> GLB: the offset read from the PLY header, so the same world positions.
    let again = tmp.path().join("again.glb");
    let (ok, err) = run(bin()
        .arg("convert")
        .arg(&ply)
        .arg("-o")
        .arg(&again)
        .args(["--glb-color", "smooth"]));
    assert!(ok, "{err}");
    let twice = mb_gltf::read_glb(&again).unwrap();
    assert_eq!(twice.triangle_count(), from_glb.triangle_count());
    for t in [0, from_glb.triangle_count() / 2] {
        for (p, q) in from_glb.triangle(t).iter().zip(twice.triangle(t)) {
            assert!((p - q).norm() < 1e-3, "{p} vs {q}");
        }
    }

    // PLY -> OBJ works; OBJ is not read; unknown extensions and misplaced flags are refused
    // without writing.
    let obj = tmp.path().join("floor.obj");
    assert!(run(bin().arg("convert").arg(&ply).arg("-o").arg(&obj)).0);
    let (ok, err) = run(bin().arg("convert").arg(&obj).arg("-o").arg(&again));
    assert!(
        !ok && err.contains("OBJ meshes are written, not read"),
        "{err}"
    );
    let stl = tmp.path().join("floor.stl");
    let (ok, err) = run(bin().arg("convert").arg(&ply).arg("-o").arg(&stl));
    assert!(!ok && err.contains(".ply, .obj or .glb"), "{err}");
    let ascii_glb = tmp.path().join("ascii.glb");
    let (ok, err) = run(bin()
        .arg("convert")
        .arg(&ply)
        .arg("-o")
        .arg(&ascii_glb)
        .arg("--ascii"));
    assert!(!ok && err.contains("PLY output only"), "{err}");
    let (ok, err) = run(bin()
        .arg("convert")
        .arg(&ply)
        .arg("-o")
        .arg(&ascii_glb)
        .args(["--glb-color-by", "no_such_scalar"]));
    assert!(
        !ok && err.contains("no face scalar `no_such_scalar`"),
        "{err}"
    );
    assert!(!stl.exists() && !ascii_glb.exists());
    // A damaged GLB is a located error.
    let bytes = std::fs::read(&glb).unwrap();
    let cut = tmp.path().join("cut.glb");
    std::fs::write(&cut, &bytes[..bytes.len() / 2]).unwrap();
    let (ok, err) = run(bin().arg("convert").arg(&cut).arg("-o").arg(&ply));
    assert!(
        !ok && err.contains("cut.glb") && err.contains("byte 8"),
        "{err}"
    );
}

#[test]
fn a_compact_map_converts_to_a_mesh_with_a_polygon_per_voxel() {
    let dir = tempfile::tempdir().unwrap();
    let cloud = coloured_cloud(dir.path());
    let vpz = dir.path().join("map.vpz");
    let (ok, err) = run(bin()
        .args(["mesh", cloud.to_str().unwrap(), "-o", vpz.to_str().unwrap()])
        .args(["-s", "0.2"]));
    assert!(ok, "{err}");
    let whole = dir.path().join("whole.ply");
    let (ok, err) = run(bin()
        .args([
            "mesh",
            cloud.to_str().unwrap(),
            "-o",
            whole.to_str().unwrap(),
        ])
        .args(["-s", "0.2"]));
    assert!(ok, "{err}");
    let decoded = dir.path().join("decoded.ply");
    let (ok, err) = run(bin().args([
        "convert",
        vpz.to_str().unwrap(),
        "-o",
        decoded.to_str().unwrap(),
    ]));
    assert!(ok, "{err}");
    let a = mb_io::read_mesh_ply(&whole).unwrap();
    let b = mb_io::read_mesh_ply(&decoded).unwrap();
    assert!(a.triangle_count() > 0);
    // Quantised planes and rectangles clip the same cubes: the same polygons, so (nearly
    // always) the same number of triangles; every voxel keeps its polygon, and its colour.
    assert_eq!(
        b.face_colors.as_ref().map(Vec::len),
        Some(b.triangle_count()),
        "the decoded mesh is coloured"
    );
    let (ta, tb) = (a.triangle_count() as f64, b.triangle_count() as f64);
    assert!((ta - tb).abs() <= 0.02 * ta, "{ta} vs {tb} triangles");
    // The georeference offset travels in the file.
    let head = std::fs::read(&decoded).unwrap();
    let head = String::from_utf8_lossy(&head[..head.len().min(2000)]).into_owned();
    assert!(head.contains("georef_offset"), "{head}");
}
