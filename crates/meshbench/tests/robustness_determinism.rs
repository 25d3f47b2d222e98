//! Robustness (issue 8): determinism. The same input gives byte-identical outputs across runs
//! and across 1, 2 and 8 threads, for every registered mesher (`meshbench mesh --threads N`
//! PLY bytes) and for `meshbench eval` (results.csv minus the timing and memory columns, and
//! every mesh it writes).

#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers outside #[test] fns

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use meshbench::registry::FACTORIES;

const BIN: &str = env!("CARGO_BIN_EXE_meshbench");

/// A noisy sphere and a plane, 4,000 points, ascii PLY with intensity.
fn input_ply(dir: &Path) -> PathBuf {
    let mut rng = mb_core::synth::SplitMix64::new(9);
    let mut text = String::new();
    let mut pts = mb_core::synth::sphere(
        mb_core::nalgebra::Point3::new(0.5, 0.5, 0.6),
        0.3,
        2_000,
        0.003,
        &mut rng,
    );
    for i in 0..2_000 {
        pts.push(mb_core::nalgebra::Point3::new(
            rng.range(0.0, 1.0),
            rng.range(0.0, 1.0),
            0.002 * rng.normal() + (i % 3) as f64 * 1e-4,
        ));
    }
    text.push_str(&format!(
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty double x\nproperty double y\nproperty double z\nproperty float intensity\nend_header\n",
        pts.len()
    ));
    for (i, p) in pts.iter().enumerate() {
        text.push_str(&format!(
            "{} {} {} {}\n",
            p.x,
            p.y,
            p.z,
            (i % 17) as f32 * 0.5
        ));
    }
    let path = dir.join("det.ply");
    std::fs::write(&path, text).unwrap();
    path
}

/// A 3DTK folder with the first 15,000 points of two real scans (skipped when absent).
fn sample_folder(dir: &Path) -> Option<PathBuf> {
    let src = Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/data/3dtk-sample"
    ));
    if !src.is_dir() {
        println!(
            "skipping the real-scan determinism input: {} is absent",
            src.display()
        );
        return None;
    }
    let out = dir.join("dtk");
    std::fs::create_dir_all(&out).unwrap();
    for i in 0..2 {
        let scan = std::fs::read_to_string(src.join(format!("scan{i:03}.3d"))).unwrap();
        let head: String = scan.lines().take(15_000).flat_map(|l| [l, "\n"]).collect();
        std::fs::write(out.join(format!("scan{i:03}.3d")), head).unwrap();
        std::fs::copy(
            src.join(format!("scan{i:03}.pose")),
            out.join(format!("scan{i:03}.pose")),
        )
        .unwrap();
    }
    Some(out)
}

fn mesh_bytes(input: &Path, out: &Path, method: &str, voxel: &str, threads: usize) -> Vec<u8> {
    let o = Command::new(BIN)
        .args([
            "mesh",
            input.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--method",
            method,
            "--voxel-size",
            voxel,
            "--threads",
            &threads.to_string(),
        ])
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{method} --threads {threads}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    std::fs::read(out).unwrap()
}

#[test]
fn every_mesher_writes_identical_ply_for_1_2_8_threads_and_reruns() {
    let tmp = tempfile::tempdir().unwrap();
    let mut inputs = vec![(input_ply(tmp.path()), "0.05")];
    if let Some(d) = sample_folder(tmp.path()) {
        inputs.push((d, "0.2"));
    }
    let mut bad = Vec::new();
    for (input, voxel) in &inputs {
        for f in FACTORIES {
            let name = f.name();
            let reference = mesh_bytes(
                input,
                &tmp.path().join(format!("{name}-ref.ply")),
                name,
                voxel,
                2,
            );
            assert!(
                reference.len() > 200,
                "{name}: empty mesh on {}",
                input.display()
            );
            for (k, threads) in [1usize, 2, 8].into_iter().enumerate() {
                let b = mesh_bytes(
                    input,
                    &tmp.path().join(format!("{name}-{k}.ply")),
                    name,
                    voxel,
                    threads,
                );
                if b != reference {
                    bad.push(format!(
                        "{name} on {}: --threads {threads} differs ({} vs {} bytes)",
                        input.display(),
                        b.len(),
                        reference.len()
                    ));
                }
            }
        }
    }
    assert!(
        bad.is_empty(),
        "non-deterministic output:\n{}",
        bad.join("\n")
    );
}

/// Columns that measure the run rather than the result.
const RUN_COLUMNS: [&str; 10] = [
    "time_s",
    "time_min_s",
    "time_max_s",
    "phases",
    "peak_mem_bytes",
    "threads",
    "update_s",
    "compact_encode_ms",
    "compact_decode_ms",
    "params",
];

/// CSV rows as column → cell, and mesh file name → bytes.
type EvalOutputs = (Vec<BTreeMap<String, String>>, BTreeMap<String, Vec<u8>>);

/// results.csv as (row key → cells without timing columns), and the mesh files' bytes.
fn eval_outputs(input: &Path, out: &Path, threads: usize) -> EvalOutputs {
    let o = Command::new(BIN)
        .args([
            "eval",
            input.to_str().unwrap(),
            "--quick",
            "--skip",
            "renders",
            "--threads",
            &threads.to_string(),
            "--out",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "eval --threads {threads}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let mut r = csv::Reader::from_path(out.join("results.csv")).unwrap();
    let header = r.headers().unwrap().clone();
    let mut rows = Vec::new();
    for rec in r.records() {
        let rec = rec.unwrap();
        let mut m = BTreeMap::new();
        for (h, v) in header.iter().zip(rec.iter()) {
            if !RUN_COLUMNS.contains(&h) {
                m.insert(h.to_string(), v.to_string());
            }
        }
        // params may record the thread count; keep it minus that key
        if let Some(p) = header.iter().position(|h| h == "params") {
            let mut v: serde_json::Value =
                serde_json::from_str(rec.get(p).unwrap_or("{}")).unwrap_or_default();
            if let Some(o) = v.as_object_mut() {
                o.remove("threads");
            }
            m.insert("params".into(), v.to_string());
        }
        // `--threads 1` has no separate single-thread experiment: compare the others
        if m.get("experiment").map(String::as_str) != Some("single-thread") {
            rows.push(m);
        }
    }
    let mut meshes = BTreeMap::new();
    for e in std::fs::read_dir(out.join("meshes")).unwrap().flatten() {
        meshes.insert(
            e.file_name().to_string_lossy().into_owned(),
            std::fs::read(e.path()).unwrap(),
        );
    }
    (rows, meshes)
}

#[test]
fn eval_csv_and_meshes_are_identical_across_runs_and_threads() {
    let tmp = tempfile::tempdir().unwrap();
    let input = input_ply(tmp.path());
    let (rows_a, meshes_a) = eval_outputs(&input, &tmp.path().join("a"), 2);
    assert!(!rows_a.is_empty() && !meshes_a.is_empty());
    for (name, threads) in [("b", 2), ("c", 1), ("d", 8)] {
        let (rows, meshes) = eval_outputs(&input, &tmp.path().join(name), threads);
        assert_eq!(rows.len(), rows_a.len(), "--threads {threads}: row count");
        for (i, (x, y)) in rows_a.iter().zip(&rows).enumerate() {
            for (k, v) in x {
                assert_eq!(Some(v), y.get(k), "--threads {threads}: row {i} column {k}");
            }
        }
        assert_eq!(
            meshes.keys().collect::<Vec<_>>(),
            meshes_a.keys().collect::<Vec<_>>()
        );
        for (k, b) in &meshes {
            assert!(b == &meshes_a[k], "--threads {threads}: mesh {k} differs");
        }
    }
}
