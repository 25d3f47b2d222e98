//! Registry, manifests and resolution of names and paths.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::Path;

use mb_datasets::registry::{self, DatasetState, SIM_MARKER};
use mb_datasets::resolve::{read_truth, voxel_sizes_for, TRUTH_FILE};
use mb_datasets::{resolve, DatasetError, Manifest, ProvenanceKind, Registry};

fn registry_in(cache: &Path) -> Registry {
    Registry::load(&mb_datasets::default_manifest_dir())
        .unwrap()
        .with_cache_dir(cache)
}

#[test]
fn shipped_manifests_load_and_list() {
    let cache = tempfile::tempdir().unwrap();
    let reg = registry_in(cache.path());
    assert_eq!(
        reg.names(),
        "lidar-street, tabletop, thermogauss, thermolab"
    );
    let tg = reg.get("thermogauss").unwrap();
    assert_eq!(tg.scan_count, 3);
    assert!(tg.read.reflectance_is_temperature);
    assert_eq!(tg.quick_voxel_sizes.len(), 1);
    let src = tg.source.as_ref().unwrap();
    assert!(src
        .url
        .starts_with("http://kos.informatik.uni-osnabrueck.de/3Dscans/"));
    assert!(src.mirrors[0]
        .starts_with("https://robotik.informatik.uni-wuerzburg.de/telematics/3dscans/"));
    assert!(!src.verified);
    for m in reg.manifests() {
        let sim = m.simulation.as_ref().unwrap();
        assert_eq!(
            Some(sim.recipe_version),
            mb_sim::recipes::recipe_version(&sim.scene),
            "{}",
            m.name
        );
    }
    let states: Vec<_> = reg.list().into_iter().map(|s| (s.name, s.state)).collect();
    assert_eq!(
        states,
        vec![
            ("lidar-street".to_string(), DatasetState::SimulateOnDemand),
            ("tabletop".to_string(), DatasetState::SimulateOnDemand),
            ("thermogauss".to_string(), DatasetState::Downloadable),
            ("thermolab".to_string(), DatasetState::Downloadable),
        ]
    );
}

#[test]
fn manifest_errors_name_the_problem() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, text: &str| {
        let p = dir.path().join(format!("{name}.toml"));
        std::fs::write(&p, text).unwrap();
        p
    };
    let base = r#"name = "x"
description = "d"
provenance = "p"
format = "f"
units = "u"
scan_count = 1
voxel_sizes = [0.1]
quick_voxel_sizes = [0.1]
"#;
    let e = Manifest::load(&write("x", base)).unwrap_err().to_string();
    assert!(e.contains("[source]") && e.contains("[simulation]"), "{e}");
    let e = Manifest::load(&write(
        "y",
        &format!("{base}[simulation]\nscene=\"thermogauss\"\nseed=1\nrecipe_version=1\n"),
    ))
    .unwrap_err()
    .to_string();
    assert!(e.contains("differs from the file name"), "{e}");
    let e = Manifest::load(&write(
        "x",
        &format!("{base}[simulation]\nscene=\"moon\"\nseed=1\nrecipe_version=1\n"),
    ))
    .unwrap_err()
    .to_string();
    assert!(e.contains("moon") && e.contains("thermolab"), "{e}");
    let e = Manifest::load(&write(
        "x",
        &format!("{base}[source]\nurl=\"http://a/b.rar\"\n"),
    ))
    .unwrap_err()
    .to_string();
    assert!(e.contains("archive kind"), "{e}");
    let e = Manifest::load(&write("x", &base.replace("[0.1]\nquick", "[-1.0]\nquick")))
        .unwrap_err()
        .to_string();
    assert!(e.contains("voxel_sizes"), "{e}");
    let e = Manifest::load(&write("x", &format!("{base}colour = 3\n")))
        .unwrap_err()
        .to_string();
    assert!(e.contains("colour"), "{e}");
}

#[test]
fn unknown_name_lists_the_known_ones() {
    let cache = tempfile::tempdir().unwrap();
    let reg = registry_in(cache.path());
    let e = resolve("no-such-set", &reg, cache.path(), true).unwrap_err();
    assert!(matches!(e, DatasetError::UnknownDataset { .. }));
    assert!(e.to_string().contains("thermogauss"), "{e}");
    let fetch_sim_only =
        mb_datasets::fetch(reg.get("lidar-street").unwrap(), cache.path(), &|_, _| {}).unwrap_err();
    assert!(matches!(fetch_sim_only, DatasetError::NoSource { .. }));
}

#[test]
fn simulated_quick_set_is_generated_once_labelled_and_read_back_like_real_data() {
    let cache = tempfile::tempdir().unwrap();
    let reg = registry_in(cache.path());
    let r = resolve("thermolab", &reg, cache.path(), true).unwrap();
    let p = &r.provenance;
    assert_eq!(p.kind, ProvenanceKind::Simulated);
    let version = mb_sim::recipes::recipe_version("thermolab").unwrap();
    assert_eq!(
        (p.seed, p.recipe_version, p.quick),
        (Some(1), Some(version), true)
    );
    assert!(p.label().contains("simulated thermolab") && p.label().contains("quick"));
    let notice = r.notice.clone().unwrap();
    assert!(
        notice.contains("SIMULATED") && notice.contains("just fetch thermolab"),
        "{notice}"
    );
    assert_eq!(r.voxel_sizes, vec![0.1]);
    assert_eq!(r.ensemble.scans.len(), 8);
    // Read back through mb-io equals the simulation in memory (cm with 3 decimals = 10 µm).
    let recipe = mb_sim::recipe("thermolab", true).unwrap();
    let scan = recipe.simulate_scan(5, 1).unwrap();
    let read = &r.ensemble.scans[5];
    assert_eq!(read.cloud.len(), scan.len());
    for (a, b) in read
        .cloud
        .positions
        .iter()
        .zip(scan.points_in_scan.iter())
        .step_by(97)
    {
        let b = scan.world_from_scan * b;
        assert!((a - b).norm() < 1e-4, "{a} vs {b}");
    }
    assert!(
        (read.world_from_scan.translation.vector - scan.world_from_scan.translation.vector).norm()
            < 1e-6
    );
    let origin = read
        .sensor_origin_in_world
        .expect("3DTK poses give sensor origins");
    assert!(
        (origin - nalgebra::Point3::from(scan.world_from_scan.translation.vector)).norm() < 1e-6
    );
    let attrs = r.ensemble.attributes();
    assert!(
        attrs.temperature && attrs.intensity && attrs.color,
        "{attrs:?}"
    );
    // Ground truth: exact scene and noise-free samples on it.
    let gt = r.ground_truth.as_ref().unwrap();
    assert!(!gt.surface_samples.is_empty());
    assert!(gt
        .surface_samples
        .iter()
        .step_by(101)
        .all(|q| gt.scene.distance(q) < 1e-9));
    // Nearly all measured points are within a few sigma of the true surface (people, foliage,
    // mixed pixels and spurious returns are not on it; the pose is off by about a centimetre).
    let sampled: Vec<f64> = read
        .cloud
        .positions
        .iter()
        .step_by(53)
        .map(|q| gt.scene.distance(q))
        .collect();
    let near = sampled.iter().filter(|d| **d < 0.03).count();
    assert!(
        near * 100 > sampled.len() * 95,
        "{near} of {}",
        sampled.len()
    );

    // Second resolve reuses the cache (marker untouched) and says so.
    let dir = registry::sim_dir(cache.path(), "thermolab", version, 1, true);
    let t_marker = std::fs::metadata(dir.join(SIM_MARKER))
        .unwrap()
        .modified()
        .unwrap();
    let again = resolve("thermolab", &reg, cache.path(), true).unwrap();
    assert_eq!(
        std::fs::metadata(dir.join(SIM_MARKER))
            .unwrap()
            .modified()
            .unwrap(),
        t_marker
    );
    assert!(again.notice.unwrap().contains("cached"));
    assert_eq!(again.ensemble, r.ensemble);
    assert_eq!(
        read_truth(&dir.join(TRUTH_FILE)).unwrap(),
        gt.surface_samples
    );
    // The quick variant does not count as the (full) simulated state.
    assert_eq!(
        reg.get("thermolab")
            .map(|m| registry::status(m, cache.path()).state),
        Some(DatasetState::Downloadable)
    );
    assert!(registry::partial_dir(cache.path())
        .read_dir()
        .unwrap()
        .next()
        .is_none());
}

#[test]
fn stale_or_incomplete_simulation_is_regenerated() {
    let cache = tempfile::tempdir().unwrap();
    let reg = registry_in(cache.path());
    let v = mb_sim::recipes::recipe_version("lidar-street").unwrap();
    let dir = registry::sim_dir(cache.path(), "lidar-street", v, 1, true);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("scan000.3d"), "garbage half written\n").unwrap();
    let r = resolve("lidar-street", &reg, cache.path(), true).unwrap();
    assert_eq!(r.ensemble.scans.len(), 30);
    assert!(r.notice.unwrap().contains("a SIMULATED dataset"));
    assert!(dir.join(SIM_MARKER).is_file());
}

#[test]
fn a_path_is_user_data() {
    let sample = Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/data/3dtk-sample"
    ));
    if !sample.is_dir() {
        eprintln!("skipping: {} is absent", sample.display());
        return;
    }
    let cache = tempfile::tempdir().unwrap();
    let reg = registry_in(cache.path());
    let r = resolve(sample.to_str().unwrap(), &reg, cache.path(), false).unwrap();
    assert_eq!(r.provenance.kind, ProvenanceKind::User);
    assert_eq!(r.provenance.dataset, "3dtk-sample");
    assert_eq!(r.ensemble.scans.len(), 3);
    assert_eq!(r.ensemble.point_count(), 3 * 81_360);
    assert_eq!(r.voxel_sizes.len(), 3);
    assert!(r.ground_truth.is_none() && r.notice.is_none());
    let row = serde_json::to_value(&r.provenance).unwrap();
    assert_eq!(row["kind"], "user");
}

#[test]
fn user_voxel_sizes_follow_the_extent() {
    let mut rng = mb_core::synth::SplitMix64::new(1);
    let pts = mb_core::synth::sphere(nalgebra::Point3::origin(), 25.0, 500, 0.0, &mut rng);
    let e = mb_core::synth::ensemble(pts, None);
    // Diagonal ≈ 86.6 m → 0.17 → 0.2.
    assert_eq!(voxel_sizes_for(&e, false), vec![0.2, 0.4, 0.8]);
    assert_eq!(voxel_sizes_for(&e, true), vec![0.8]);
}

/// Full-size timing: `cargo test --release -p mb-datasets --test resolve -- --ignored --nocapture`.
#[test]
#[ignore = "generates the full thermogauss look-alike (~175 MB); run in release"]
fn thermogauss_full_generation_timing() {
    let cache = tempfile::tempdir().unwrap();
    let reg = registry_in(cache.path());
    let t0 = std::time::Instant::now();
    let m = reg.get("thermogauss").unwrap();
    let set =
        mb_datasets::simulate_into_cache(m, cache.path(), false, &|d, n| eprintln!("scan {d}/{n}"))
            .unwrap();
    let t_gen = t0.elapsed();
    let r = resolve("thermogauss", &reg, cache.path(), false).unwrap();
    let t_all = t0.elapsed();
    println!(
        "thermogauss: generate+write {:.2} s ({:?} points), generate+write+read {:.2} s, threads {}",
        t_gen.as_secs_f64(),
        set.marker.points_per_scan,
        t_all.as_secs_f64(),
        rayon::current_num_threads()
    );
    assert_eq!(r.ensemble.scans.len(), 3);
    assert!(r.ensemble.point_count() > 3_000_000);
}
