//! Robustness (issue 19): duplicate points. `meshbench info`, `mesh` with every registered
//! mesher and `eval --quick` on 10^4 identical points, on large clusters of identical points
//! among scattered ones, and on a cloud lying on the plane x = const. None may panic; `info`
//! reports a spacing of 0 where points coincide; every mesher writes a valid mesh or says
//! clearly why it cannot.

#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers outside #[test] fns

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use mb_core::nalgebra::Point3;
use mb_core::synth::{self, SplitMix64};
use mb_core::PointCloud;
use meshbench::registry::FACTORIES;

const BIN: &str = env!("CARGO_BIN_EXE_meshbench");

/// The clouds: (file stem, what it is, points).
fn cases() -> Vec<(&'static str, &'static str, Vec<Point3<f64>>)> {
    let mut rng = SplitMix64::new(19);
    let clusters = synth::duplicate_clusters(5, 3_000, 2_000, 2.0, &mut rng);
    let plane = (0..6_000)
        .map(|_| Point3::new(0.7, rng.range(0.0, 2.0), rng.range(0.0, 2.0)))
        .collect();
    vec![
        (
            "identical",
            "10^4 identical points",
            vec![Point3::new(1.25, -0.5, 2.0); 10_000],
        ),
        (
            "clusters",
            "5 clusters of 3,000 identical points and 2,000 scattered points",
            clusters,
        ),
        ("plane", "6,000 points on the plane x = 0.7", plane),
    ]
}

/// Write `points` as a binary PLY `<stem>.ply` in `dir`.
fn write_ply(dir: &Path, stem: &str, points: Vec<Point3<f64>>) -> PathBuf {
    let path = dir.join(format!("{stem}.ply"));
    mb_io::write_cloud_ply(&path, &PointCloud::from_positions(points), true).unwrap();
    path
}

fn run(args: &[&str]) -> Output {
    Command::new(BIN).args(args).output().unwrap()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A panic exits with 101 and prints "panicked"; anything else is the program's own answer.
fn assert_no_panic(o: &Output, what: &str) {
    assert!(
        o.status.code() != Some(101) && !stderr(o).contains("panicked"),
        "{what} panicked:\n{}",
        stderr(o)
    );
}

/// The spacing `meshbench info` prints, in metres.
fn info_spacing(input: &Path) -> f64 {
    let o = run(&["info", input.to_str().unwrap()]);
    assert_no_panic(&o, &format!("info {}", input.display()));
    assert!(o.status.success(), "info failed: {}", stderr(&o));
    let out = stdout(&o);
    let line = out
        .lines()
        .find(|l| l.starts_with("spacing:"))
        .unwrap_or_else(|| panic!("no spacing line in\n{out}"));
    line.split_whitespace().nth(1).unwrap().parse().unwrap()
}

#[test]
fn info_on_identical_points_prints_a_spacing_of_zero() {
    let tmp = tempfile::tempdir().unwrap();
    let thousand = write_ply(
        tmp.path(),
        "thousand",
        vec![Point3::new(3.0, 4.0, 5.0); 1_000],
    );
    let o = run(&["info", thousand.to_str().unwrap()]);
    assert_no_panic(&o, "info on 1,000 identical points");
    assert!(
        stdout(&o).contains("spacing:     0.0000 m"),
        "{}",
        stdout(&o)
    );
    for (stem, what, points) in cases() {
        let spacing = info_spacing(&write_ply(tmp.path(), stem, points));
        match stem {
            // Most points have a duplicate, so the median nearest-neighbour distance is 0.
            "identical" | "clusters" => assert_eq!(spacing, 0.0, "{what}"),
            // 6,000 random points on 4 m²: about half of 1/√(density) = 13 mm.
            _ => assert!((0.005..0.03).contains(&spacing), "{what}: {spacing}"),
        }
    }
}

#[test]
fn every_mesher_meshes_duplicate_clouds_or_says_why() {
    let tmp = tempfile::tempdir().unwrap();
    let mut methods: Vec<Vec<&str>> = FACTORIES
        .iter()
        .map(|f| vec!["--method", f.name()])
        .collect();
    methods.push(vec!["--method", "marching-cubes", "--field", "signed"]);
    let mut meshed = 0;
    for (stem, what, points) in cases() {
        let input = write_ply(tmp.path(), stem, points);
        for method in &methods {
            let out = tmp.path().join(format!("{stem}-{}.ply", method.join("-")));
            let mut args = vec![
                "mesh",
                input.to_str().unwrap(),
                "-o",
                out.to_str().unwrap(),
                "--voxel-size",
                "0.1",
            ];
            args.extend(method);
            let o = run(&args);
            let label = format!("{} on {what}", method.join(" "));
            assert_no_panic(&o, &label);
            if o.status.success() {
                let mesh = mb_io::read_mesh_ply(&out)
                    .unwrap_or_else(|e| panic!("{label}: the PLY does not parse: {e}"));
                mesh.validate()
                    .unwrap_or_else(|e| panic!("{label}: invalid mesh: {e}"));
                meshed += 1;
            } else {
                let err = stderr(&o);
                assert!(
                    err.contains("meshbench: error:") && err.contains(method[1]),
                    "{label}: failed without a clear error:\n{err}"
                );
                assert!(!out.exists(), "{label}: failed but left {}", out.display());
            }
        }
    }
    // Scattered points and the plane are ordinary input for every mesher.
    assert!(meshed >= 2 * methods.len(), "only {meshed} runs meshed");
}

#[test]
fn eval_quick_on_duplicate_clouds_completes() {
    let tmp = tempfile::tempdir().unwrap();
    for (stem, what, points) in cases() {
        let input = write_ply(tmp.path(), stem, points);
        let out = tmp.path().join(format!("eval-{stem}"));
        let o = run(&[
            "eval",
            input.to_str().unwrap(),
            "--quick",
            "--voxel-sizes",
            "0.1",
            "--skip",
            "single-thread,ablation,scaling,incremental,renders",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_no_panic(&o, &format!("eval on {what}"));
        assert!(o.status.success(), "eval on {what}: {}", stderr(&o));
        let csv = std::fs::read_to_string(out.join("results.csv")).unwrap();
        let mut reader = csv::Reader::from_reader(csv.as_bytes());
        let cols = reader.headers().unwrap().clone();
        let col = |name: &str| cols.iter().position(|c| c == name).unwrap();
        let rows: Vec<csv::StringRecord> = reader.records().map(|r| r.unwrap()).collect();
        for f in FACTORIES {
            let row = rows
                .iter()
                .find(|r| &r[col("experiment")] == "main" && &r[col("method")] == f.name())
                .unwrap_or_else(|| panic!("eval on {what}: no main row for {}", f.name()));
            // Either measured, or an error that says what went wrong.
            assert!(
                &row[col("status")] == "ok" || !row[col("error")].is_empty(),
                "eval on {what}, {}: status {} without an error message",
                f.name(),
                &row[col("status")]
            );
        }
    }
}
