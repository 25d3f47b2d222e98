//! End-to-end tests of the `meshbench` binary: info, methods, mesh with every registered method,
//! eval on a small cloud, and the error paths a user meets first.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::process::Command;

use mb_core::synth::{self, PlanePatch, SplitMix64};
use nalgebra::{Point3, Vector3};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_meshbench"))
}

fn sample_dir() -> Option<PathBuf> {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/3dtk-sample");
    if p.join("scan000.3d").exists() {
        Some(p)
    } else {
        eprintln!(
            "NOTICE: {} is absent; skipping the test on the real 3DTK sample",
            p.display()
        );
        None
    }
}

/// A small two-plane cloud (a floor and a wall) written as binary PLY.
fn small_cloud(dir: &Path) -> PathBuf {
    let mut rng = SplitMix64::new(5);
    let mut pts = PlanePatch {
        center: Point3::new(0.0, 0.0, 0.0),
        normal: Vector3::z_axis(),
        size: 4.0,
        spacing: 0.04,
        jitter: 0.5,
        noise: 0.002,
    }
    .sample(&mut rng);
    pts.extend(
        PlanePatch {
            center: Point3::new(0.0, 2.0, 1.5),
            normal: Vector3::y_axis(),
            size: 3.0,
            spacing: 0.04,
            jitter: 0.5,
            noise: 0.002,
        }
        .sample(&mut rng),
    );
    let e = synth::ensemble(pts, None);
    let path = dir.join("cloud.ply");
    mb_io::write_cloud_ply(&path, &e.scans[0].cloud, true).unwrap();
    path
}

fn run_ok(cmd: &mut Command) -> (String, String) {
    let out = cmd.output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "failed: {cmd:?}\n{stdout}\n{stderr}");
    (stdout, stderr)
}

#[test]
fn info_reports_the_real_sample() {
    let Some(dir) = sample_dir() else { return };
    let (out, _) = run_ok(bin().arg("info").arg(&dir));
    assert!(out.contains("scans:       3"), "{out}");
    assert!(out.contains("points:      244080"), "{out}");
    assert!(out.contains("3dtk uos"), "{out}");
    assert!(out.contains("spacing:"), "{out}");
}

#[test]
fn methods_lists_every_registered_mesher_with_flags() {
    let (out, _) = run_ok(bin().arg("methods"));
    for f in meshbench::registry::FACTORIES {
        assert!(out.contains(f.name()), "{} missing:\n{out}", f.name());
        for p in f.params() {
            assert!(
                out.contains(&format!("--{}", p.name.replace('_', "-"))),
                "{out}"
            );
        }
    }
}

#[test]
fn mesh_with_every_method_writes_a_valid_ply() {
    let tmp = tempfile::tempdir().unwrap();
    let cloud = small_cloud(tmp.path());
    for f in meshbench::registry::FACTORIES {
        let out = tmp.path().join(format!("{}.ply", f.name()));
        run_ok(bin().arg("mesh").arg(&cloud).arg("-o").arg(&out).args([
            "--method",
            f.name(),
            "--voxel-size",
            "0.1",
        ]));
        let mesh = mb_io::read_mesh_ply(&out).unwrap();
        assert!(
            mesh.triangle_count() > 100,
            "{}: {}",
            f.name(),
            mesh.triangle_count()
        );
        mesh.validate().unwrap();
        // No temporary file is left next to the output.
        let stray: Vec<_> = std::fs::read_dir(tmp.path())
            .unwrap()
            .filter_map(|e| e.ok())
            .filter(|e| e.file_name().to_string_lossy().starts_with('.'))
            .collect();
        assert!(stray.is_empty(), "stray files: {stray:?}");
    }
    // OBJ too.
    let obj = tmp.path().join("vp.obj");
    run_ok(
        bin()
            .arg("mesh")
            .arg(&cloud)
            .arg("-o")
            .arg(&obj)
            .args(["--voxel-size", "0.1"]),
    );
    let text = std::fs::read_to_string(&obj).unwrap();
    assert!(text.lines().any(|l| l.starts_with("f ")));
}

#[test]
fn mesh_errors_are_clear() {
    let tmp = tempfile::tempdir().unwrap();
    let cloud = small_cloud(tmp.path());
    let out = tmp.path().join("o.ply");
    let check = |args: &[&str], expect: &str| {
        let o = bin()
            .arg("mesh")
            .arg(&cloud)
            .arg("-o")
            .arg(&out)
            .args(args)
            .output()
            .unwrap();
        assert!(!o.status.success(), "{args:?} should fail");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            err.contains(expect),
            "{args:?}: expected `{expect}` in:\n{err}"
        );
    };
    check(
        &["--method", "nope", "--voxel-size", "0.1"],
        "unknown method `nope`",
    );
    check(&["--voxel-size", "0"], "voxel_size");
    check(&["--voxel-size", "0.1", "--window", "diagonal"], "window");
    check(
        &["--voxel-size", "0.1", "--iso", "0.1"],
        "no such parameter",
    );
    assert!(!out.exists(), "a failed run left {}", out.display());
    let missing = bin()
        .args(["mesh", "/nonexistent/cloud.ply", "-o"])
        .arg(&out)
        .args(["--voxel-size", "0.1"])
        .output()
        .unwrap();
    assert!(!missing.status.success());
    assert!(String::from_utf8_lossy(&missing.stderr).contains("/nonexistent/cloud.ply"));
}

#[test]
fn eval_on_a_user_cloud_writes_csv_report_plots_and_renders() {
    let tmp = tempfile::tempdir().unwrap();
    let cloud = small_cloud(tmp.path());
    let out = tmp.path().join("results");
    run_ok(bin().arg("eval").arg(&cloud).arg("--out").arg(&out).args([
        "--voxel-sizes",
        "0.1,0.2",
        "--repeats",
        "1",
    ]));
    let csv = std::fs::read_to_string(out.join("results.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(
        header.starts_with("experiment,dataset,provenance,source,seed"),
        "{header}"
    );
    let mut reader = csv::Reader::from_reader(csv.as_bytes());
    let cols = reader.headers().unwrap().clone();
    let col = |name: &str| cols.iter().position(|c| c == name).unwrap();
    let rows: Vec<csv::StringRecord> = reader.records().map(|r| r.unwrap()).collect();
    for f in meshbench::registry::FACTORIES {
        let main: Vec<_> = rows
            .iter()
            .filter(|r| &r[col("experiment")] == "main" && &r[col("method")] == f.name())
            .collect();
        assert_eq!(main.len(), 2, "{} main rows", f.name());
        for r in &main {
            assert_eq!(
                &r[col("status")],
                "ok",
                "{}: {}",
                f.name(),
                &r[col("error")]
            );
            assert_eq!(&r[col("provenance")], "user");
            let e: f64 = r[col("p2s_mean")].parse().unwrap();
            assert!(e.is_finite() && e >= 0.0);
        }
    }
    assert!(rows
        .iter()
        .any(|r| &r[col("experiment")] == "incremental"
            && &r[col("incremental_equals_batch")] == "true"));
    // Every incremental row names the resolved parameters it ran with, as the main rows do.
    for r in rows
        .iter()
        .filter(|r| &r[col("experiment")] == "incremental")
    {
        let params: serde_json::Value = serde_json::from_str(&r[col("params")]).unwrap();
        assert!(
            params.as_object().is_some_and(|o| !o.is_empty()),
            "{}: params {:?}",
            &r[col("method")],
            &r[col("params")]
        );
    }
    for f in [
        "report.md",
        "plots/error_vs_voxel_size.png",
        "plots/time_per_method.svg",
        "renders/side_by_side.png",
    ] {
        assert!(out.join(f).exists(), "{f} missing");
    }
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("The paper's three claims"), "{report}");
}

/// An eval of a real RGB-D frame draws its meshes in the scan's own colours too: the picture is
/// there, named in the report, and its voxel-planes panel holds coloured (not grey) faces.
#[test]
fn eval_of_a_coloured_scan_renders_its_colours() {
    let cloud = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/data/real-dev/sunrgbd_000017.bin");
    if !cloud.exists() {
        eprintln!("NOTICE: {} is absent; skipping", cloud.display());
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    run_ok(bin().args([
        "eval",
        cloud.to_str().unwrap(),
        "--format",
        "raw",
        "--columns",
        "x,y,z,r,g,b",
        "--sensor-origin",
        "0,0,0",
        "--voxel-sizes",
        "0.1",
        "--methods",
        "voxel-planes",
        "--quick",
        "--skip",
        "single-thread,ablation,scaling,incremental",
        "--out",
        out.to_str().unwrap(),
    ]));
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        report.contains("renders/side_by_side_colour.png"),
        "{report}"
    );
    let img = image::open(out.join("renders/side_by_side_colour.png"))
        .unwrap()
        .to_rgb8();
    // the right half is the voxel-planes panel (two panels side by side); a saturated pixel
    // has a channel at least 20 levels from another (grey shading keeps them equal)
    let coloured = img
        .enumerate_pixels()
        .filter(|(x, _, p)| {
            *x > img.width() / 2 && p.0.iter().max().unwrap() - p.0.iter().min().unwrap() >= 20
        })
        .count();
    assert!(coloured > 500, "{coloured} coloured pixels");
}

/// The rows of a results.csv with a column lookup.
fn read_results(path: &Path) -> (Vec<String>, Vec<csv::StringRecord>) {
    let mut reader = csv::Reader::from_path(path).unwrap();
    let cols = reader.headers().unwrap().iter().map(String::from).collect();
    let rows = reader.records().map(|r| r.unwrap()).collect();
    (cols, rows)
}

/// A quick eval of the small cloud with `--peers`, only the main sweep of voxel planes and
/// marching cubes at 0.2 m, with extra environment.
fn eval_with_peers(tmp: &Path, env: &[(&str, &Path)]) -> (String, PathBuf) {
    let cloud = small_cloud(tmp);
    let out = tmp.join("results");
    let mut cmd = bin();
    cmd.arg("eval").arg(&cloud).arg("--out").arg(&out).args([
        "--methods",
        "voxel-planes,marching-cubes,greedy-projection",
        "--voxel-sizes",
        "0.2",
        "--repeats",
        "1",
        "--skip",
        "rate-distortion,single-thread,ablation,scaling,incremental",
        "--peers",
    ]);
    for (k, v) in env {
        cmd.env(k, v);
    }
    let (_, stderr) = run_ok(&mut cmd);
    (stderr, out)
}

#[test]
fn eval_with_peers_missing_says_so_once_and_goes_on() {
    let tmp = tempfile::tempdir().unwrap();
    let empty = tmp.path().join("no-peers");
    std::fs::create_dir_all(&empty).unwrap();
    let no_python = tmp.path().join("no-python3");
    let (stderr, out) = eval_with_peers(
        tmp.path(),
        &[
            ("MESHBENCH_PEERS", &empty),
            ("MESHBENCH_PEER_PYTHON", &no_python),
        ],
    );
    assert_eq!(stderr.matches("note: --peers:").count(), 1, "{stderr}");
    assert!(stderr.contains("just peers"), "{stderr}");
    let (cols, rows) = read_results(&out.join("results.csv"));
    let col = |name: &str| cols.iter().position(|c| c == name).unwrap();
    assert_eq!(rows.len(), 3);
    for r in &rows {
        assert_eq!(&r[col("implementation")], "meshbench");
        assert!(r[col("library")].starts_with("meshbench "));
    }
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("Not installed, so not run"), "{report}");
}

#[test]
fn eval_with_peers_puts_them_in_the_csv_report_and_renders() {
    let missing = meshbench::peers::discover::Installed::discover().missing();
    if !missing.is_empty() {
        eprintln!("NOTICE: peers not installed ({missing:?}); skipping the peer run (`just peers` installs them)");
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let (stderr, out) = eval_with_peers(tmp.path(), &[]);
    assert!(!stderr.contains("note: --peers"), "{stderr}");
    let (cols, rows) = read_results(&out.join("results.csv"));
    let col = |name: &str| cols.iter().position(|c| c == name).unwrap();
    for p in meshbench::peers::PEERS {
        let r = rows
            .iter()
            .find(|r| &r[col("method")] == p.name)
            .unwrap_or_else(|| panic!("no row of {}", p.name));
        assert_eq!(&r[col("status")], "ok", "{}: {}", p.name, &r[col("error")]);
        assert_eq!(&r[col("implementation")], "peer");
        assert!(
            r[col("library")].starts_with(p.library.name()),
            "{}",
            &r[col("library")]
        );
        let p2s: f64 = r[col("p2s_mean")].parse().unwrap();
        assert!(p2s.is_finite() && p2s < 0.2, "{}: {p2s}", p.name);
        assert!(out.join(&r[col("mesh_path")]).is_file());
        assert!(out.join(format!("renders/{}.png", p.name)).is_file());
    }
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("## Peers"), "{report}");
    assert!(
        report.contains("| vtk-unsigned-distance (cell=0.2, iso="),
        "peers are named with their parameters in the tables: {report}"
    );
    assert!(report.contains("VTK-UD time / VP time"), "{report}");
    assert!(
        report.contains("VP mesh compression / PCL-GP mesh compression"),
        "{report}"
    );
    assert!(
        report.contains("PCL-GP PLY bytes / VP compact file bytes"),
        "{report}"
    );
}

/// A cell of `r` as a number (panics on an empty or malformed cell).
fn num(r: &csv::StringRecord, i: usize) -> f64 {
    r[i].parse()
        .unwrap_or_else(|e| panic!("column {i} `{}`: {e}", &r[i]))
}

#[test]
fn eval_records_the_compact_file_of_the_measured_map_and_its_claim() {
    use mb_voxel_planes::compact::{CompactMap, CompactParams};
    use mb_voxel_planes::{ScanSlices, VoxelPlanesBatch};

    let tmp = tempfile::tempdir().unwrap();
    let cloud = small_cloud(tmp.path());
    let out = tmp.path().join("results");
    run_ok(bin().arg("eval").arg(&cloud).arg("--out").arg(&out).args([
        "--voxel-sizes",
        "0.1,0.2",
        "--repeats",
        "1",
        "--skip",
        "single-thread,ablation,scaling,incremental,renders",
    ]));
    let (cols, rows) = read_results(&out.join("results.csv"));
    let col = |name: &str| {
        cols.iter()
            .position(|c| c == name)
            .unwrap_or_else(|| panic!("no column {name}"))
    };
    const COMPACT: [&str; 9] = [
        "compact_params",
        "compact_voxels",
        "compact_bytes",
        "compact_bytes_per_voxel",
        "points_per_voxel",
        "compact_encode_ms",
        "compact_decode_ms",
        "compact_p2s_mean",
        "compact_p2s_ratio",
    ];
    // The map the eval meshed, built here from the same file as the mesher builds it.
    let input = mb_io::read_inputs(std::slice::from_ref(&cloud), &mb_io::ReadOptions::default())
        .unwrap()
        .ensemble;
    let defaults = CompactParams::default();
    let main = |method: &str| -> Vec<&csv::StringRecord> {
        rows.iter()
            .filter(|r| &r[col("experiment")] == "main" && &r[col("method")] == method)
            .collect()
    };
    let planes = main("voxel-planes");
    assert_eq!(planes.len(), 2);
    for r in planes {
        assert_eq!(&r[col("status")], "ok");
        assert_eq!(&r[col("error")], "", "the compact file was measured");
        let s = num(r, col("voxel_size"));
        let settings = mb_core::MesherSettings::new(s);
        let (_, mesh_params) = mb_voxel_planes::mesher::params_from_settings(&settings).unwrap();
        let mut batch = VoxelPlanesBatch::from_settings(&settings).unwrap();
        for scan in &input.scans {
            batch.insert(ScanSlices::of_scan(scan)).unwrap();
        }
        let compact = CompactMap::from_map(batch.map(), &mesh_params, &defaults);
        let bytes = compact.to_bytes(defaults.zstd_level);
        assert_eq!(
            num(r, col("compact_bytes")) as usize,
            bytes.len(),
            "s = {s}"
        );
        assert_eq!(num(r, col("compact_voxels")) as usize, compact.voxels.len());
        let written = std::fs::read(out.join(format!("meshes/voxel-planes_{s}m.vpz"))).unwrap();
        assert_eq!(written.len(), bytes.len());
        assert_eq!(
            CompactMap::from_bytes(&written).unwrap().voxels,
            compact.voxels
        );
        let per_voxel = num(r, col("compact_bytes_per_voxel"));
        assert!((per_voxel - bytes.len() as f64 / compact.voxels.len() as f64).abs() < 1e-9);
        let density = num(r, col("points_per_voxel"));
        assert!((density * compact.voxels.len() as f64 - num(r, col("input_points"))).abs() < 1e-6);
        let p2s = num(r, col("compact_p2s_mean"));
        let ratio = num(r, col("compact_p2s_ratio"));
        assert!(p2s.is_finite() && p2s > 0.0, "{p2s}");
        assert!((ratio - p2s / num(r, col("p2s_mean"))).abs() < 1e-9);
        assert!((0.99..1.05).contains(&ratio), "decoded p2s / full: {ratio}");
        assert!(num(r, col("compact_encode_ms")) >= 0.0);
        assert!(num(r, col("compact_decode_ms")) >= 0.0);
        // The bits recorded are those rate control chose and the file holds.
        let params: serde_json::Value = serde_json::from_str(&r[col("compact_params")]).unwrap();
        assert_eq!(params["rate_tolerance"], defaults.rate_tolerance);
        assert_eq!(params["normal_bits"], compact.quant.normal_bits);
        assert_eq!(params["offset_bits"], compact.quant.offset_bits);
    }
    for method in ["marching-cubes", "greedy-projection", "occupancy-cubes"] {
        for r in main(method) {
            for c in COMPACT {
                assert_eq!(&r[col(c)], "", "{method} {c} is not empty");
            }
        }
    }
    // The sweep of quantisation bits at the reference size, one row per setting.
    let sweep: Vec<_> = rows
        .iter()
        .filter(|r| &r[col("experiment")] == "rate-distortion")
        .collect();
    assert_eq!(sweep.len(), 8);
    let widths: Vec<f64> = sweep
        .iter()
        .map(|r| {
            assert_eq!(&r[col("status")], "ok", "{}", &r[col("error")]);
            assert!(num(r, col("compact_p2s_ratio")) > 0.99);
            num(r, col("compact_bytes_per_voxel"))
        })
        .collect();
    // More fixed normal and offset bits, more bytes (the first four rows: 6, 8, 10, 12 bits).
    assert!(widths[..4].windows(2).all(|w| w[0] < w[1]), "{widths:?}");
    // The fifth row is the default: the main sweep's file at the reference size.
    let reference = main("voxel-planes")
        .into_iter()
        .find(|r| (num(r, col("voxel_size")) - num(sweep[4], col("voxel_size"))).abs() < 1e-12)
        .unwrap();
    assert_eq!(
        &sweep[4][col("compact_bytes")],
        &reference[col("compact_bytes")]
    );
    assert!(out.join("plots/compact_rate_distortion.svg").is_file());
    assert!(out.join("plots/rate_distortion_methods.svg").is_file());
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("The paper's three claims"), "{report}");
    assert!(
        report.contains("GP PLY bytes / VP compact file bytes"),
        "{report}"
    );
    assert!(report.contains("VP points / voxel"), "{report}");
    assert!(
        report.contains("plots/compact_rate_distortion.png"),
        "{report}"
    );
    // The factor of the claim row is the ratio of the files' sizes.
    let at = |method: &str, c: &str| num(main(method)[0], col(c));
    let factor = at("greedy-projection", "ply_bytes") / at("voxel-planes", "compact_bytes");
    let line = report.lines().find(|l| l.starts_with("| 0.1 m |")).unwrap();
    assert!(
        line.contains(&format!("{factor:.1}×")),
        "{line} lacks {factor:.1}×"
    );
}
