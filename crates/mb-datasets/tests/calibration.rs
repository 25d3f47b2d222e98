//! Every look-alike stays calibrated: at each `[[calibration]]` profile of its manifest, the
//! simulated cloud's calibration statistics (spacing over range, points per voxel, planarity,
//! sparse-voxel share) are within a total variation of 0.15 of the real cloud's. A recipe
//! change that drifts outside fails here. Entries whose real cloud is absent or unreadable
//! (e.g. raw float32 records before `mb_io` reads them) are skipped with a notice.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::Path;

use mb_datasets::calibration as cal;
use mb_datasets::Registry;
use mb_eval::calibration::{compare, CalibrationStatistics, StatisticsOptions};

/// The calibration target of issue 17.
const TARGET: f64 = 0.15;

#[test]
fn every_look_alike_is_within_the_target_of_its_real_cloud() {
    let registry = Registry::load(&mb_datasets::default_manifest_dir()).unwrap();
    let root = cal::workspace_root(&registry);
    let entries = cal::calibrations(&registry);
    // Every profile mb-sim offers is registered against a real cloud.
    for (recipe, profile) in mb_sim::CALIBRATION_PROFILES {
        assert!(
            entries.iter().any(|(m, c)| {
                m.simulation.as_ref().is_some_and(|s| s.scene == recipe) && c.profile == profile
            }),
            "profile {recipe}/{profile} is in no manifest's [[calibration]]"
        );
    }
    let mut failures = Vec::new();
    let mut checked = 0;
    for (manifest, entry) in entries {
        let (real, path) = match cal::read_real(entry, &root) {
            Ok(r) => r,
            Err(e) => {
                println!(
                    "NOTICE: skipping {} at {}: the real cloud is not readable here ({e})",
                    manifest.name, entry.profile
                );
                continue;
            }
        };
        let t0 = std::time::Instant::now();
        let (simulated, version, seed) = cal::simulate_profile(manifest, entry).unwrap();
        let s = entry.voxel_size;
        let sim = CalibrationStatistics::of_ensemble(&simulated, s, &StatisticsOptions::default())
            .unwrap();
        let real = CalibrationStatistics::of_ensemble(
            &real,
            s,
            &StatisticsOptions {
                fallback_sensor_origin: entry.sensor_origin.map(nalgebra::Point3::from),
            },
        )
        .unwrap();
        println!(
            "{} v{version} seed {seed} at {} against {} ({:.1} s):",
            manifest.name,
            entry.profile,
            path.display(),
            t0.elapsed().as_secs_f64()
        );
        for row in compare(&sim, &real) {
            println!(
                "  {:<20} simulated {:>9.5} real {:>9.5} distance {:.3}",
                row.statistic, row.simulated, row.real, row.distance
            );
            if row.distance.is_nan() || row.distance > TARGET {
                failures.push(format!(
                    "{} at {}: {} distance {:.3} > {TARGET}",
                    manifest.name, entry.profile, row.statistic, row.distance
                ));
            }
        }
        checked += 1;
    }
    println!("{checked} calibration(s) checked");
    assert!(
        failures.is_empty(),
        "recipes drifted:\n{}",
        failures.join("\n")
    );
}

/// `meshbench sim-compare thermogauss DIR` picks the 3DTK sample's profile however DIR names
/// the sample: relative, absolute, through a symlink, or a copy of its files elsewhere; a
/// folder with one file changed is not the sample.
#[test]
fn the_real_cloud_is_recognised_by_canonical_path_or_content() {
    let registry = Registry::load(&mb_datasets::default_manifest_dir()).unwrap();
    let relative = Path::new("../../../shared/data/3dtk-sample");
    if !relative.join("scan000.3d").is_file() {
        println!(
            "NOTICE: skipping: {} is absent (run from {})",
            relative.display(),
            std::env::current_dir().unwrap().display()
        );
        return;
    }
    let profile = |p: &Path| {
        cal::find_calibration(&registry, "thermogauss", p, None).map(|c| c.profile.clone())
    };
    let tmp = tempfile::tempdir().unwrap();
    let absolute = std::fs::canonicalize(relative).unwrap();
    let link = tmp.path().join("sample-link");
    std::os::unix::fs::symlink(&absolute, &link).unwrap();
    let copy = tmp.path().join("copy");
    std::fs::create_dir(&copy).unwrap();
    for e in std::fs::read_dir(&absolute).unwrap() {
        let e = e.unwrap();
        if e.file_type().unwrap().is_file() {
            std::fs::copy(e.path(), copy.join(e.file_name())).unwrap();
        }
    }
    let spelled_through = absolute.join("../3dtk-sample/.");
    for p in [
        relative,
        absolute.as_path(),
        link.as_path(),
        copy.as_path(),
        spelled_through.as_path(),
    ] {
        assert_eq!(
            profile(p).as_deref(),
            Some("3dtk-sample"),
            "{} not recognised",
            p.display()
        );
    }
    // One byte changed: a different cloud, compared as generated.
    let pose = copy.join("scan000.pose");
    let mut bytes = std::fs::read(&pose).unwrap();
    bytes[0] = if bytes[0] == b'0' { b'1' } else { b'0' };
    std::fs::write(&pose, bytes).unwrap();
    assert_eq!(profile(&copy), None);
    assert_eq!(profile(tmp.path()), None);
}
