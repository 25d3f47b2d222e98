//! `meshbench eval real`: the suite over the real clouds of `datasets/real/` (checksums,
//! skipping, one report with a section per cloud, plots across clouds).
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_meshbench"))
}

fn shared_data() -> Option<PathBuf> {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data");
    if p.join("real-dev/SHA256SUMS").exists() && p.join("3dtk-sample/scan000.3d").exists() {
        Some(p)
    } else {
        eprintln!(
            "NOTICE: {} is absent; skipping the real-data suite run",
            p.display()
        );
        None
    }
}

/// `eval real` with only voxel planes' main sweep and a small error sample.
fn quick_suite(data: &Path, out: &Path) -> Output {
    quick_suite_command(data, out).output().unwrap()
}

fn quick_suite_command(data: &Path, out: &Path) -> Command {
    let mut cmd = bin();
    cmd.args(["eval", "real", "--out"])
        .arg(out)
        .arg("--real-data")
        .arg(data)
        .args([
            "--methods",
            "voxel-planes",
            "--repeats",
            "1",
            "--max-error-points",
            "20000",
            "--skip",
            "single-thread,ablation,scaling,incremental,renders",
        ]);
    cmd
}

#[test]
fn absent_or_changed_files_are_skipped_with_their_upstream_address() {
    let tmp = tempfile::tempdir().unwrap();
    let data = tmp.path().join("data");
    std::fs::create_dir_all(data.join("real-dev")).unwrap();
    std::fs::write(data.join("real-dev/4_6_crop.las"), b"not the upstream file").unwrap();
    let out = tmp.path().join("results");
    let run = quick_suite(&data, &out);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(run.status.success(), "{stderr}");
    assert!(
        stderr.contains("skipping 4-6-crop") && stderr.contains("SHA-256"),
        "{stderr}"
    );
    assert!(
        stderr.contains("skipping lone-star")
            && stderr.contains(
                "download it from https://raw.githubusercontent.com/PDAL/PDAL/master/test/data/ept/source/lone-star.laz"
            ),
        "{stderr}"
    );
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert_eq!(report.matches("skipped:").count(), 7, "{report}");
}

#[test]
fn the_suite_measures_every_readable_cloud_at_its_cell() {
    let Some(data) = shared_data() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("results");
    // With `--peers` but none installed: one notice for the whole suite, and it goes on.
    let no_peers = tmp.path().join("no-peers");
    std::fs::create_dir_all(&no_peers).unwrap();
    let run = quick_suite_command(&data, &out)
        .arg("--peers")
        .env("MESHBENCH_PEERS", &no_peers)
        .env("MESHBENCH_PEER_PYTHON", tmp.path().join("no-python3"))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(run.status.success(), "{stderr}");
    assert_eq!(stderr.matches("note: --peers:").count(), 1, "{stderr}");
    let mut reader = csv::Reader::from_path(out.join("results.csv")).unwrap();
    let cols: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    let col = |name: &str| cols.iter().position(|c| c == name).unwrap();
    let rows: Vec<csv::StringRecord> = reader.records().map(|r| r.unwrap()).collect();
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    // Each cloud at its cell, the two raw float32 clouds (read with the manifest's columns and
    // sensor origin) included: 275,808 bytes of 16-byte and 1,200,000 of 24-byte records.
    let raw_points = [("kitti-000008", "17238"), ("sunrgbd-000017", "50000")];
    for (cloud, cell) in [
        ("3dtk-sample", "0.2"),
        ("4-6-crop", "2.0"),
        ("five-people", "0.05"),
        ("kinect-table", "0.01"),
        ("lone-star", "0.2"),
        ("kitti-000008", "0.5"),
        ("sunrgbd-000017", "0.1"),
    ] {
        assert!(!stderr.contains(&format!("skipping {cloud}")), "{stderr}");
        let r = rows
            .iter()
            .find(|r| &r[col("dataset")] == cloud)
            .unwrap_or_else(|| panic!("{cloud} was not measured:\n{stderr}"));
        assert_eq!(&r[col("status")], "ok", "{cloud}: {}", &r[col("error")]);
        assert_eq!(&r[col("provenance")], "real");
        assert_eq!(&r[col("voxel_size")], cell, "{cloud}");
        if let Some(points) = raw_points.iter().find(|(c, _)| *c == cloud).map(|(_, n)| n) {
            assert_eq!(
                &r[col("input_points")],
                *points,
                "{cloud}: every raw record read"
            );
        }
        let p2s: f64 = r[col("p2s_mean")].parse().unwrap();
        let coverage: f64 = r[col("coverage")].parse().unwrap();
        assert!(
            p2s.is_finite() && (0.0..=1.0).contains(&coverage),
            "{cloud}"
        );
        assert!(out.join(&r[col("mesh_path")]).is_file(), "{cloud}");
        assert!(report.contains(&format!("## {cloud}: ")), "{cloud}");
    }
    assert!(
        rows.iter()
            .all(|r| &r[col("implementation")] == "meshbench"),
        "a peer ran although none is installed"
    );
    assert!(report.contains("claims on real clouds"), "{report}");
    // The data folder is shown from the workspace, not as this machine's absolute path.
    assert!(
        report.contains("Every real cloud of `datasets/real/` from `../shared/data`, "),
        "{report}"
    );
    assert!(out.join("plots/error_per_cloud.png").is_file());
}
