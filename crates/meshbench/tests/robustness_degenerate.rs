//! Robustness (issue 8): degenerate clouds and bad parameters through every registered mesher.
//!
//! Every case must end in a clear error or a valid mesh (`TriangleMesh::validate` ok, finite
//! vertices, no zero-area triangle) — never a panic. Each mesher × case runs under
//! `catch_unwind`, and a failing test lists every mesher/case that panicked or produced an
//! invalid mesh. Clouds are small so the whole file runs in seconds in the dev profile.

#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers outside #[test] fns

use std::panic::{catch_unwind, AssertUnwindSafe};

use mb_core::nalgebra::Point3;
use mb_core::synth::SplitMix64;
use mb_core::{Ensemble, MeshError, MesherFactory, MesherSettings, ParamKind, PointCloud, Scan};
use meshbench::registry::FACTORIES;
use proptest::prelude::*;

/// What a run ended in.
#[derive(Debug)]
enum Outcome {
    /// `create` or `mesh` returned an error (the message).
    Error(String),
    /// A mesh that passed every check: (vertices, triangles).
    Mesh(#[allow(dead_code)] usize, #[allow(dead_code)] usize),
}

fn ensemble_of(points: Vec<Point3<f64>>) -> Ensemble {
    let mut scan = Scan::from_world_cloud("case", PointCloud::from_positions(points));
    scan.sensor_origin_in_world = Some(Point3::new(0.0, 0.0, 10.0));
    Ensemble::single(scan)
}

/// Check a mesh: validate, finite vertices, no zero-area triangles.
fn check_mesh(m: &mb_core::TriangleMesh) -> Result<(), String> {
    m.validate().map_err(|e| format!("invalid mesh: {e}"))?;
    if let Some(i) = m
        .vertices
        .iter()
        .position(|p| !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()))
    {
        return Err(format!("vertex {i} is not finite"));
    }
    for t in 0..m.triangles.len() {
        let a = m.triangle_area(t);
        if a.is_nan() || a <= 0.0 {
            return Err(format!("triangle {t} {:?} has area {a}", m.triangles[t]));
        }
    }
    Ok(())
}

/// Create + mesh under catch_unwind; `Err` is a bug (a panic or an invalid mesh).
fn run(
    f: &dyn MesherFactory,
    settings: &MesherSettings,
    input: &Ensemble,
) -> Result<Outcome, String> {
    let r = catch_unwind(AssertUnwindSafe(|| {
        let mesher = match f.create(settings) {
            Ok(m) => m,
            Err(e) => return Ok(Outcome::Error(e.to_string())),
        };
        match mesher.mesh(input) {
            Err(e) => Ok(Outcome::Error(e.to_string())),
            Ok(out) => {
                check_mesh(&out.mesh)?;
                Ok(Outcome::Mesh(
                    out.mesh.vertex_count(),
                    out.mesh.triangle_count(),
                ))
            }
        }
    }));
    match r {
        Ok(x) => x,
        Err(p) => {
            let msg = p
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            Err(format!("PANIC: {msg}"))
        }
    }
}

/// Incremental path too, where the mesher has one: insert every scan, update, check.
fn run_incremental(
    f: &dyn MesherFactory,
    settings: &MesherSettings,
    input: &Ensemble,
) -> Result<(), String> {
    let r = catch_unwind(AssertUnwindSafe(|| -> Result<(), String> {
        let Some(Ok(mut inc)) = f.create_incremental(settings) else {
            return Ok(());
        };
        for s in &input.scans {
            if inc.insert(s).is_err() {
                return Ok(());
            }
        }
        if inc.update().is_err() {
            return Ok(());
        }
        check_mesh(&inc.current_mesh())
    }));
    match r {
        Ok(x) => x,
        Err(_) => Err("PANIC in incremental".into()),
    }
}

fn plane_grid(n: usize, spacing: f64, origin: Point3<f64>) -> Vec<Point3<f64>> {
    let mut rng = SplitMix64::new(3);
    let mut v = Vec::new();
    for i in 0..n {
        for j in 0..n {
            v.push(Point3::new(
                origin.x + i as f64 * spacing + rng.range(-1e-3, 1e-3) * spacing,
                origin.y + j as f64 * spacing + rng.range(-1e-3, 1e-3) * spacing,
                origin.z + 0.02 * spacing * ((i * 7 + j * 3) % 5) as f64,
            ));
        }
    }
    v
}

/// The named cases: (name, ensemble, voxel size).
fn named_cases() -> Vec<(&'static str, Ensemble, f64)> {
    let s = 0.1;
    let mut rng = SplitMix64::new(11);
    let mut cases = vec![
        ("empty ensemble (no scans)", Ensemble::default(), s),
        ("empty scan", ensemble_of(vec![]), s),
        ("1 point", ensemble_of(vec![Point3::new(0.3, 0.2, 0.1)]), s),
        (
            "2 points",
            ensemble_of(vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(0.05, 0.01, 0.0),
            ]),
            s,
        ),
        (
            "all identical",
            ensemble_of(vec![Point3::new(1.0, 2.0, 3.0); 60]),
            s,
        ),
        (
            "all identical on a voxel corner",
            ensemble_of(vec![Point3::new(0.2, 0.2, 0.2); 60]),
            s,
        ),
        (
            "collinear",
            ensemble_of(
                (0..80)
                    .map(|i| Point3::new(i as f64 * 0.01, i as f64 * 0.02, 0.0))
                    .collect(),
            ),
            s,
        ),
        (
            "collinear along an axis",
            ensemble_of(
                (0..80)
                    .map(|i| Point3::new(i as f64 * 0.013, 0.0, 0.0))
                    .collect(),
            ),
            s,
        ),
        (
            "coplanar exact (z = 0)",
            ensemble_of(
                (0..400)
                    .map(|i| Point3::new((i % 20) as f64 * 0.02, (i / 20) as f64 * 0.02, 0.0))
                    .collect(),
            ),
            s,
        ),
        (
            "coplanar tilted",
            ensemble_of(
                (0..400)
                    .map(|i| {
                        let (u, v) = ((i % 20) as f64 * 0.02, (i / 20) as f64 * 0.02);
                        Point3::new(u, v, 0.3 * u + 0.7 * v)
                    })
                    .collect(),
            ),
            s,
        ),
        (
            "coplanar on a voxel boundary (z = 0.2)",
            ensemble_of(plane_grid(20, 0.02, Point3::new(0.0, 0.0, 0.2))),
            s,
        ),
        (
            "two far-apart clusters (1e4 m)",
            {
                let mut p = plane_grid(12, 0.02, Point3::origin());
                p.extend(plane_grid(12, 0.02, Point3::new(1e4, 0.0, 0.0)));
                ensemble_of(p)
            },
            s,
        ),
        (
            "two far-apart clusters (diagonal 1e4 m)",
            {
                let mut p = plane_grid(12, 0.02, Point3::origin());
                p.extend(plane_grid(12, 0.02, Point3::new(-6e3, 6e3, 5e3)));
                ensemble_of(p)
            },
            s,
        ),
        (
            "coordinates near 1e7 m",
            ensemble_of(plane_grid(15, 0.02, Point3::new(1e7, 1e7, 1e7))),
            s,
        ),
        (
            "coordinates near -1e7 m",
            ensemble_of(plane_grid(15, 0.02, Point3::new(-1e7, -1e7, 1e3))),
            s,
        ),
        (
            "coordinates spanning 1e-4 .. 1e4 m",
            {
                let mut p = plane_grid(10, 0.02, Point3::origin());
                for e in -4..=4 {
                    let m = 10f64.powi(e);
                    p.push(Point3::new(m, 0.0, 0.0));
                    p.push(Point3::new(0.0, -m, m));
                    p.push(Point3::new(m, m, m));
                }
                ensemble_of(p)
            },
            s,
        ),
        (
            "random blob",
            ensemble_of(
                (0..300)
                    .map(|_| {
                        Point3::new(
                            rng.range(0.0, 1.0),
                            rng.range(0.0, 1.0),
                            rng.range(0.0, 1.0),
                        )
                    })
                    .collect(),
            ),
            s,
        ),
        (
            "tiny cloud, tiny voxel (1e-6 m)",
            ensemble_of(plane_grid(10, 2e-7, Point3::new(1.0, 1.0, 1.0))),
            1e-6,
        ),
        (
            "huge voxel (1e6 m)",
            ensemble_of(plane_grid(10, 0.02, Point3::origin())),
            1e6,
        ),
    ];
    // several scans, one of them empty, some sharing points
    let mut e = ensemble_of(plane_grid(10, 0.02, Point3::origin()));
    e.scans
        .push(Scan::from_world_cloud("empty", PointCloud::default()));
    e.scans.push(Scan::from_world_cloud(
        "dup",
        PointCloud::from_positions(plane_grid(10, 0.02, Point3::origin())),
    ));
    cases.push(("three scans, one empty, one duplicate", e, s));
    cases
}

#[test]
fn named_degenerate_clouds_through_every_mesher() {
    let mut bugs = Vec::new();
    let mut table = Vec::new();
    for (name, input, s) in named_cases() {
        for f in FACTORIES {
            let settings = MesherSettings::new(s);
            match run(*f, &settings, &input) {
                Ok(o) => table.push(format!("{:<22} {:<42} {:?}", f.name(), name, o)),
                Err(e) => bugs.push(format!("{} / {name}: {e}", f.name())),
            }
            if let Err(e) = run_incremental(*f, &settings, &input) {
                bugs.push(format!("{} (incremental) / {name}: {e}", f.name()));
            }
        }
    }
    println!("{}", table.join("\n"));
    assert!(
        bugs.is_empty(),
        "degenerate-cloud failures:\n{}",
        bugs.join("\n")
    );
}

#[test]
fn empty_input_is_a_clear_error() {
    for f in FACTORIES {
        for input in [Ensemble::default(), ensemble_of(vec![])] {
            match run(*f, &MesherSettings::new(0.1), &input) {
                Ok(Outcome::Error(m)) => assert!(m.contains("no points"), "{}: {m}", f.name()),
                other => panic!("{}: empty input gave {other:?}", f.name()),
            }
        }
    }
}

#[test]
fn nan_and_inf_in_the_input_are_a_clear_error() {
    let bad = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
    let mut bugs = Vec::new();
    for (k, v) in bad.iter().enumerate() {
        for axis in 0..3 {
            let mut pts = plane_grid(8, 0.02, Point3::origin());
            let mut p = Point3::new(0.05, 0.05, 0.0);
            p[axis] = *v;
            pts.insert(10 + k, p);
            let input = ensemble_of(pts);
            assert!(matches!(
                mb_core::check_input(&input),
                Err(MeshError::NonFiniteInput { .. })
            ));
            for f in FACTORIES {
                match run(*f, &MesherSettings::new(0.1), &input) {
                    Ok(Outcome::Error(m)) if m.contains("not finite") => {}
                    other => bugs.push(format!("{}: {v} on axis {axis}: {other:?}", f.name())),
                }
            }
        }
    }
    assert!(
        bugs.is_empty(),
        "non-finite input not rejected clearly:\n{}",
        bugs.join("\n")
    );
}

#[test]
fn bad_voxel_sizes_are_a_clear_error() {
    let input = ensemble_of(plane_grid(8, 0.02, Point3::origin()));
    let mut bugs = Vec::new();
    for s in [
        0.0,
        -0.0,
        -0.1,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::MIN_POSITIVE / 4.0,
        1e30,
        1e300,
        f64::MAX / 2.0,
        f64::MAX,
    ] {
        for f in FACTORIES {
            match run(*f, &MesherSettings::new(s), &input) {
                Ok(Outcome::Error(m)) => {
                    if s.is_nan() || s <= 0.0 || s.is_infinite() {
                        assert!(
                            m.contains("voxel_size") || m.contains("voxel size"),
                            "{} with voxel size {s}: {m}",
                            f.name()
                        );
                    }
                }
                Ok(Outcome::Mesh(..)) if s > 0.0 && s.is_finite() => {}
                other => bugs.push(format!("{}: voxel size {s}: {other:?}", f.name())),
            }
        }
    }
    assert!(bugs.is_empty(), "{}", bugs.join("\n"));
}

/// Every Float parameter set to negative, zero, NaN, infinite or huge values; every Integer
/// parameter to 0, 1 and huge values; every Bool/Choice parameter to an unknown word.
#[test]
fn bad_parameter_values_give_an_error_or_a_valid_mesh() {
    let input = ensemble_of(plane_grid(12, 0.02, Point3::origin()));
    let mut bugs = Vec::new();
    let mut table = Vec::new();
    for f in FACTORIES {
        for p in f.params() {
            let values: &[&str] = match p.kind {
                ParamKind::Float => &[
                    "-1", "-0.05", "0", "-0", "NaN", "nan", "inf", "-inf", "1e-300", "1e300",
                    "abc", "",
                ],
                ParamKind::Integer => &[
                    "0",
                    "1",
                    "-1",
                    "4294967296",
                    "18446744073709551615",
                    "1.5",
                    "x",
                ],
                ParamKind::Bool => &["maybe", ""],
                ParamKind::Choice(_) => &["no-such-choice", ""],
            };
            for v in values {
                let settings = MesherSettings::new(0.1).with(p.name, v);
                match run(*f, &settings, &input) {
                    Ok(o) => {
                        if let Outcome::Error(m) = &o {
                            if matches!(p.kind, ParamKind::Float)
                                && ["NaN", "nan", "inf", "-inf", "abc", ""].contains(v)
                                && !m.contains(p.name)
                            {
                                bugs.push(format!(
                                    "{} --{} {v}: error does not name the parameter: {m}",
                                    f.name(),
                                    p.name
                                ));
                            }
                        } else if matches!(p.kind, ParamKind::Float)
                            && ["NaN", "nan", "inf", "-inf"].contains(v)
                        {
                            bugs.push(format!(
                                "{} --{} {v}: accepted a non-finite value",
                                f.name(),
                                p.name
                            ));
                        }
                        table.push(format!("{:<22} {:<28} {:<22} {o:?}", f.name(), p.name, v));
                    }
                    Err(e) => bugs.push(format!("{} --{} {v}: {e}", f.name(), p.name)),
                }
            }
        }
        // an unknown parameter is an error naming it
        match run(
            *f,
            &MesherSettings::new(0.1).with("no_such_param", "1"),
            &input,
        ) {
            Ok(Outcome::Error(m)) if m.contains("no_such_param") => {}
            other => bugs.push(format!("{}: unknown parameter gave {other:?}", f.name())),
        }
    }
    println!("{}", table.join("\n"));
    assert!(
        bugs.is_empty(),
        "bad-parameter failures:\n{}",
        bugs.join("\n")
    );
}

/// Strategy: a small cloud with duplicates, planes, lines and mixed scales.
fn cloud_strategy() -> impl Strategy<Value = (Vec<Point3<f64>>, f64)> {
    let scale = prop_oneof![Just(1e-3), Just(0.3), Just(1.0), Just(5.0)];
    let offset = prop_oneof![Just(0.0), Just(-3.7), Just(1e6), Just(1e7)];
    let kind = 0u8..5;
    let voxel = prop_oneof![Just(0.05), Just(0.1), Just(0.37)];
    (
        scale,
        offset,
        kind,
        voxel,
        prop::collection::vec((-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0), 0..40),
        0usize..4,
    )
        .prop_map(|(scale, offset, kind, voxel, raw, dups)| {
            let mut pts: Vec<Point3<f64>> = raw
                .iter()
                .map(|&(x, y, z)| {
                    let (x, y, z) = match kind {
                        0 => (x, y, z),                         // blob
                        1 => (x, y, 0.0),                       // exact plane
                        2 => (x, 2.0 * x, -x),                  // line
                        3 => (x.round(), y.round(), z.round()), // lattice, many duplicates
                        _ => (x, y, 1e-9 * z),                  // almost a plane
                    };
                    Point3::new(offset + scale * x, offset + scale * y, scale * z)
                })
                .collect();
            for i in 0..dups.min(pts.len()) {
                let p = pts[i];
                pts.push(p);
            }
            (pts, voxel * scale.max(0.05))
        })
}

proptest! {
    #![proptest_config(ProptestConfig {
        // ROBUSTNESS_CASES=5000 for a longer exploration
        cases: std::env::var("ROBUSTNESS_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(128),
        max_shrink_iters: 200,
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_degenerate_clouds_never_panic((pts, voxel) in cloud_strategy()) {
        let input = ensemble_of(pts);
        for f in FACTORIES {
            let r = run(*f, &MesherSettings::new(voxel), &input);
            prop_assert!(r.is_ok(), "{} at voxel {voxel}: {:?}", f.name(), r);
        }
    }
}
