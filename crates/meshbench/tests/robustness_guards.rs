//! Robustness (issue 8): resource guards. A run whose grid or memory estimate exceeds a limit
//! is refused up front, quickly, with a message that says what to change.

#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers outside #[test] fns

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

use mb_core::nalgebra::Point3;
use mb_core::synth::SplitMix64;
use mb_core::{Ensemble, MeshError, MesherSettings, PointCloud, Scan};
use meshbench::registry;

use meshbench::guard;

fn ensemble_of(points: Vec<Point3<f64>>) -> Ensemble {
    Ensemble::single(Scan::from_world_cloud(
        "case",
        PointCloud::from_positions(points),
    ))
}

fn blob(n: usize, extent: f64, origin: Point3<f64>) -> Vec<Point3<f64>> {
    let mut rng = SplitMix64::new(5);
    (0..n)
        .map(|_| {
            Point3::new(
                origin.x + rng.range(0.0, extent),
                origin.y + rng.range(0.0, extent),
                origin.z + rng.range(0.0, extent),
            )
        })
        .collect()
}

/// Mesh and return the error text; panics when the mesher returned a mesh.
fn refusal(method: &str, settings: MesherSettings, input: &Ensemble) -> (MeshError, Duration) {
    let f = registry::find(method).expect("registered");
    let t0 = Instant::now();
    let r = f.create(&settings).and_then(|m| m.mesh(input));
    let dt = t0.elapsed();
    match r {
        Err(e) => (e, dt),
        Ok(out) => panic!(
            "{method}: expected a refusal, got {} triangles",
            out.mesh.triangle_count()
        ),
    }
}

#[test]
fn marching_cubes_refuses_over_max_memory_and_names_a_spacing_that_fits() {
    // 20k points in a 2 m cube at 2 mm: far over a 16 MiB budget.
    let input = ensemble_of(blob(20_000, 2.0, Point3::origin()));
    let (e, dt) = refusal(
        "marching-cubes",
        MesherSettings::new(0.002).with("max_memory_mb", 16),
        &input,
    );
    let m = e.to_string();
    assert!(matches!(e, MeshError::ResourceLimit { .. }), "{m}");
    assert!(m.contains("refusing to run"), "{m}");
    assert!(m.contains("16 MiB (max_memory_mb)"), "{m}");
    assert!(
        m.contains("larger grid spacing") && m.contains("raise max_memory_mb"),
        "{m}"
    );
    assert!(dt < Duration::from_secs(20), "refusal took {dt:?}");
    println!("{m}");
}

#[test]
fn tiny_voxel_over_a_1e7_m_span_is_refused_by_every_grid_mesher() {
    // two clusters 1e7 m apart, voxel 1e-4 m: 1e11 voxels along x
    let mut pts = blob(200, 0.5, Point3::origin());
    pts.extend(blob(200, 0.5, Point3::new(1e7, 0.0, 0.0)));
    let input = ensemble_of(pts);
    for (method, must_mention) in [
        ("voxel-planes", "voxel"),
        ("marching-cubes", "spacing"),
        ("occupancy-cubes", "voxel"),
    ] {
        let f = registry::find(method).expect("registered");
        let t0 = Instant::now();
        let r = f
            .create(&MesherSettings::new(1e-9))
            .and_then(|m| m.mesh(&input));
        let dt = t0.elapsed();
        match r {
            Err(e) => {
                let m = e.to_string();
                println!("{method}: {m}");
                assert!(m.to_lowercase().contains(must_mention), "{method}: {m}");
            }
            Ok(out) => {
                // a sparse structure may mesh it; then it must be valid and quick
                out.mesh.validate().expect("valid");
            }
        }
        assert!(dt < Duration::from_secs(20), "{method} took {dt:?}");
    }
}

#[test]
fn voxel_planes_names_the_voxel_size_when_keys_overflow() {
    let input = ensemble_of(blob(50, 1.0, Point3::new(1e7, 1e7, 0.0)));
    let (e, _) = refusal("voxel-planes", MesherSettings::new(1e-4), &input);
    let m = e.to_string();
    println!("{m}");
    assert!(m.contains("voxel"), "{m}");
}

#[test]
fn greedy_projection_refuses_32_bit_overflow_only_by_count() {
    // The only up-front guard of greedy projection is the u32 vertex-index limit (its memory is
    // ~100 B/point + 8 B x maximum_nearest_neighbors per thread, so a big input is bounded by
    // the harness memory guard below). Check the huge-k / huge-radius case on a modest cloud
    // stays quick (neighbour lists are capped by the cloud size).
    let input = ensemble_of(blob(3_000, 1.0, Point3::origin()));
    let f = registry::find("greedy-projection").expect("registered");
    let t0 = Instant::now();
    let out = f
        .create(
            &MesherSettings::new(0.05)
                .with("maximum_nearest_neighbors", "1000000000")
                .with("search_radius", "0.2"),
        )
        .and_then(|m| m.mesh(&input))
        .expect("mesh");
    out.mesh.validate().expect("valid");
    assert!(
        t0.elapsed() < Duration::from_secs(60),
        "took {:?}",
        t0.elapsed()
    );
}

#[test]
fn memory_guard_refuses_with_an_explanation() {
    // 2e9 points at 250 B need ~466 GiB: refused against 16 GiB, with what to change.
    let e = guard::check_against(
        2_000_000_000,
        guard::EVAL_BYTES_PER_POINT,
        "eval",
        "the PLY header",
        Some((16 << 30, "MemAvailable".into())),
    )
    .unwrap_err();
    let m = e.to_string();
    println!("{m}");
    assert!(
        m.starts_with("refusing to eval: 2000000000 input points"),
        "{m}"
    );
    assert!(m.contains("16384 MiB are available (MemAvailable)"), "{m}");
    assert!(
        m.contains("subset") && m.contains("--quick") && m.contains(guard::LIMIT_ENV),
        "{m}"
    );
    // fits: passes; unknown memory: passes
    guard::check_against(
        1000,
        250,
        "eval",
        "x",
        Some((16 << 30, "MemAvailable".into())),
    )
    .unwrap();
    guard::check_against(u64::MAX, 250, "eval", "x", None).unwrap();
    assert!(
        guard::available_bytes().is_some_and(|(b, _)| b > 0),
        "/proc/meminfo readable"
    );
}

#[test]
fn memory_guard_estimates_point_counts_from_headers_and_sizes() {
    let dir = tempfile::tempdir().unwrap();
    let ply = dir.path().join("big.ply");
    std::fs::write(
        &ply,
        "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n",
    )
    .unwrap();
    assert_eq!(guard::estimate_points(&ply).unwrap().0, 1_000_000_000_000);
    let pcd = dir.path().join("a.pcd");
    std::fs::write(&pcd, "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 7\nHEIGHT 1\nPOINTS 7\nDATA ascii\n").unwrap();
    assert_eq!(guard::estimate_points(&pcd).unwrap().0, 7);
    let xyz = dir.path().join("a.xyz");
    std::fs::write(&xyz, "1.000 2.000 3.000\n".repeat(1000)).unwrap();
    assert_eq!(guard::estimate_points(&xyz).unwrap().0, 1000);
    let e = guard::check_input_memory(&ply, guard::EVAL_BYTES_PER_POINT, "eval");
    assert!(
        e.is_err(),
        "a 1e12-vertex header must be refused on this machine"
    );
    let sample = Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/data/3dtk-sample"
    ));
    if sample.is_dir() {
        let (n, how) = guard::estimate_points(sample).unwrap();
        println!("3dtk sample: {n} points estimated from {how} (true: 244,080)");
        assert!((200_000..300_000).contains(&n), "{n}");
        guard::check_input_memory(sample, guard::EVAL_BYTES_PER_POINT, "eval").unwrap();
    } else {
        println!("skipping the 3DTK estimate: {} is absent", sample.display());
    }
}

/// A hostile header (10^12 vertices in a 200-byte file) through the binary: refused quickly
/// with a located error, no attempt to allocate.
#[test]
fn binary_refuses_a_header_claiming_1e12_vertices() {
    let dir = tempfile::tempdir().unwrap();
    let ply = dir.path().join("liar.ply");
    std::fs::write(
        &ply,
        b"ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n\0\0\0\0\0\0\0\0\0\0\0\0",
    )
    .unwrap();
    for args in [
        vec!["info".to_string(), ply.display().to_string()],
        vec![
            "mesh".into(),
            ply.display().to_string(),
            "-o".into(),
            dir.path().join("o.ply").display().to_string(),
            "--voxel-size".into(),
            "0.1".into(),
        ],
        vec![
            "eval".into(),
            ply.display().to_string(),
            "--out".into(),
            dir.path().join("res").display().to_string(),
            "--quick".into(),
        ],
    ] {
        let t0 = Instant::now();
        let out = Command::new(env!("CARGO_BIN_EXE_meshbench"))
            .args(&args)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert!(
            err.contains("liar.ply") && err.contains("error"),
            "{args:?}: {err}"
        );
        assert!(t0.elapsed() < Duration::from_secs(30));
        assert!(!dir.path().join("o.ply").exists());
    }
}

/// End to end: `MESHBENCH_MEM_LIMIT_MB=1 meshbench eval <sample>` must be refused before
/// loading, with the guard's message. Ignored until `guard` is wired into `eval::run` (see the
/// module doc of crates/meshbench/src/guard.rs); run with `cargo test -- --ignored`.
#[test]
fn eval_larger_than_memory_is_refused_end_to_end() {
    let sample = Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/data/3dtk-sample"
    ));
    if !sample.is_dir() {
        println!("skipping: {} is absent", sample.display());
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_meshbench"))
        .env(guard::LIMIT_ENV, "1")
        .args(["eval", sample.to_str().unwrap(), "--quick", "--out"])
        .arg(dir.path().join("res"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("refusing to eval") && err.contains(guard::LIMIT_ENV),
        "{err}"
    );
}

#[test]
fn mesh_memory_refusal_names_the_streaming_meshers_from_their_factories() {
    let e = guard::check_against(
        2_000_000_000,
        guard::MESH_BYTES_PER_POINT,
        "mesh",
        "the PLY header",
        Some((1 << 30, "MemAvailable".into())),
    )
    .unwrap_err();
    let m = e.to_string();
    println!("{m}");
    // The streaming meshers are the ones whose factory builds a `StreamingMesher`.
    let streaming = registry::streaming_names();
    assert_eq!(streaming, ["voxel-planes", "occupancy-cubes"]);
    assert!(
        m.contains(
            ", or --method voxel-planes / occupancy-cubes, which stream the points and need \
             memory for the map only), or set MESHBENCH_MEM_LIMIT_MB"
        ),
        "{m}"
    );
    assert!(!m.contains("  "), "a run of spaces in the message: {m:?}");
    for f in registry::FACTORIES {
        let streams = f.create_streaming(&MesherSettings::new(0.1)).is_some();
        assert_eq!(m.contains(f.name()), streams, "{}: {m}", f.name());
    }
}
