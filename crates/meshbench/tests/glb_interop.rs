//! Every registered mesher's GLB of the real 3DTK sample, checked by outside readers: the
//! Khronos glTF validator (npm package `gltf-validator`, installed by
//! `(cd crates/mb-gltf/tests/validator && npm ci)`) reports 0 errors, and Open3D reads the
//! same triangle count. Each check skips with a notice when its tool or the data is absent.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::process::Command;

fn sample_dir() -> Option<PathBuf> {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/3dtk-sample");
    if p.join("scan000.3d").exists() {
        Some(p)
    } else {
        eprintln!(
            "NOTICE: {} is absent; skipping the GLB interoperability test",
            p.display()
        );
        None
    }
}

/// The validator project, when node and the installed package are there.
fn validator_dir() -> Option<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../mb-gltf/tests/validator");
    let node = Command::new("node").arg("--version").output();
    if !node.is_ok_and(|o| o.status.success()) {
        eprintln!("NOTICE: node is absent; skipping the Khronos glTF validator check");
        return None;
    }
    if !dir.join("node_modules/gltf-validator").is_dir() {
        eprintln!(
            "NOTICE: gltf-validator is not installed (run `npm ci` in {}); skipping the Khronos \
             glTF validator check",
            dir.display()
        );
        return None;
    }
    Some(dir)
}

/// True when `/usr/bin/python3` imports open3d.
fn have_open3d() -> bool {
    let ok = Command::new("/usr/bin/python3")
        .args(["-c", "import open3d"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        eprintln!("NOTICE: /usr/bin/python3 cannot import open3d; skipping the Open3D check");
    }
    ok
}

/// `(mesher, GLB path, triangles written)` for every registered mesher at 0.2 m, the GLB
/// coded as `--glb-compression` says.
fn write_glbs(sample: &Path, dir: &Path, compression: &str) -> Vec<(String, PathBuf, usize)> {
    let mut out = Vec::new();
    for f in meshbench::registry::FACTORIES {
        let glb = dir.join(format!("{}.{compression}.glb", f.name()));
        let run = Command::new(env!("CARGO_BIN_EXE_meshbench"))
            .arg("mesh")
            .arg(sample)
            .arg("-o")
            .arg(&glb)
            .args(["--method", f.name(), "--voxel-size", "0.2"])
            .args(["--glb-compression", compression])
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&run.stderr);
        assert!(run.status.success(), "{}: {stderr}", f.name());
        let mesh = mb_gltf::read_glb(&glb).unwrap();
        assert!(mesh.triangle_count() > 1000, "{}: {stderr}", f.name());
        assert!(
            stderr.contains(&format!(" {} triangles", mesh.triangle_count())),
            "{}: read back {} triangles; {stderr}",
            f.name(),
            mesh.triangle_count()
        );
        out.push((f.name().to_string(), glb, mesh.triangle_count()));
    }
    out
}

#[test]
fn every_meshers_glb_passes_the_validator_and_opens_in_open3d() {
    let Some(sample) = sample_dir() else { return };
    let validator = validator_dir();
    let open3d = have_open3d();
    if validator.is_none() && !open3d {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let glbs = write_glbs(&sample, tmp.path(), "none");
    // EXT_meshopt_compression: the same meshes, read back by this crate bit for bit as the
    // plain files (Open3D's readers lack the extension; three.js's is checked by the
    // browser tests).
    let coded = write_glbs(&sample, tmp.path(), "meshopt");
    for ((name, plain, _), (_, packed, _)) in glbs.iter().zip(&coded) {
        let (a, b) = (
            std::fs::metadata(plain).unwrap().len(),
            std::fs::metadata(packed).unwrap().len(),
        );
        eprintln!(
            "meshopt: {name}: {b} bytes against {a} ({:.2}x)",
            a as f64 / b as f64
        );
        assert!(b < a, "{name}: {b} coded bytes against {a}");
        assert_eq!(
            mb_gltf::read_glb(packed).unwrap(),
            mb_gltf::read_glb(plain).unwrap(),
            "{name}"
        );
    }
    if let Some(dir) = validator {
        let run = Command::new("node")
            .arg(dir.join("validate.mjs"))
            .args(glbs.iter().chain(&coded).map(|g| &g.1))
            .output()
            .unwrap();
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
        let stdout = String::from_utf8_lossy(&run.stdout);
        let reports: Vec<serde_json::Value> = stdout
            .lines()
            .map(|l| serde_json::from_str(l).unwrap())
            .collect();
        assert_eq!(reports.len(), 2 * glbs.len(), "{stdout}");
        for ((name, _, _), r) in glbs.iter().chain(&coded).zip(&reports) {
            eprintln!(
                "validator: {name}: {} errors, {} warnings, {} infos",
                r["errors"], r["warnings"], r["infos"]
            );
            assert_eq!(r["errors"], 0, "{name}: {:#}", r["messages"]);
        }
    }
    if open3d {
        let script = "import sys, open3d as o3d\n\
                      for p in sys.argv[1:]:\n    \
                          m = o3d.io.read_triangle_mesh(p)\n    \
                          print(len(m.triangles), len(m.vertices), int(m.has_vertex_colors()))\n";
        let run = Command::new("/usr/bin/python3")
            .args(["-c", script])
            .args(glbs.iter().map(|g| &g.1))
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&run.stdout);
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
        let counts: Vec<usize> = stdout
            .lines()
            .map(|l| l.split_whitespace().next().unwrap().parse().unwrap())
            .collect();
        for ((name, _, triangles), open3d) in glbs.iter().zip(&counts) {
            eprintln!("open3d: {name}: {open3d} triangles (written {triangles})");
            assert_eq!(open3d, triangles, "{name}");
        }
        assert_eq!(counts.len(), glbs.len(), "{stdout}");
    }
}
