//! The closed-form eigen-solver against nalgebra's SymmetricEigen.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::needless_range_loop)]

use mb_core::synth::SplitMix64;
use mb_voxel_planes::{sym3_eigen, sym3_min_eigen};
use nalgebra::{Matrix3, Rotation3, Unit, Vector3};
use proptest::prelude::*;

fn to_upper(m: &Matrix3<f64>) -> [f64; 6] {
    [
        m[(0, 0)],
        m[(0, 1)],
        m[(0, 2)],
        m[(1, 1)],
        m[(1, 2)],
        m[(2, 2)],
    ]
}

fn rotated_diag(d: [f64; 3], rng: &mut SplitMix64) -> Matrix3<f64> {
    let axis = Unit::new_normalize(rng.unit_vector());
    let r = Rotation3::from_axis_angle(&axis, rng.range(0.0, std::f64::consts::TAU)).into_inner();
    r * Matrix3::from_diagonal(&Vector3::from(d)) * r.transpose()
}

/// Compare against nalgebra: eigenvalues, the residual of the returned vector, and (when the
/// smallest eigenvalue is well separated) the angle to nalgebra's vector.
fn check(m: &Matrix3<f64>) {
    let scale = m.abs().max().max(1e-300);
    let ours = sym3_eigen(&to_upper(m)).unwrap();
    let theirs = m.symmetric_eigen();
    let mut tv: Vec<(f64, Vector3<f64>)> = (0..3)
        .map(|i| {
            (
                theirs.eigenvalues[i],
                theirs.eigenvectors.column(i).into_owned(),
            )
        })
        .collect();
    tv.sort_by(|a, b| a.0.total_cmp(&b.0));
    for i in 0..3 {
        assert!(
            (ours.values[i] - tv[i].0).abs() <= 1e-12 * scale + 1e-300,
            "eigenvalue {i}: {:?} vs {:?} for {m}",
            ours.values,
            tv.iter().map(|t| t.0).collect::<Vec<_>>()
        );
    }
    let v = Vector3::from(ours.min_vector);
    assert!((v.norm() - 1.0).abs() < 1e-12, "not unit: {v}");
    let resid = (m * v - v * tv[0].0).norm();
    assert!(resid <= 1e-10 * scale, "residual {resid} for {m}");
    let gap = tv[1].0 - tv[0].0;
    if gap > 1e-6 * scale {
        let angle_sin = v.cross(&tv[0].1).norm();
        assert!(
            angle_sin <= 1e-10 * scale / gap + 1e-14,
            "vector off by sin {angle_sin} (gap {gap})"
        );
    }
    // The fast variant: smallest eigenpair exact, the others to 1e-7.
    let fast = sym3_min_eigen(&to_upper(m)).unwrap();
    assert!(
        (fast.values[0] - tv[0].0).abs() <= 1e-12 * scale + 1e-300,
        "fast λ0 {:?}",
        fast.values
    );
    for i in 1..3 {
        assert!(
            (fast.values[i] - tv[i].0).abs() <= 1e-7 * scale + 1e-300,
            "fast λ{i} {:?}",
            fast.values
        );
    }
    let v = Vector3::from(fast.min_vector);
    assert!((v.norm() - 1.0).abs() < 1e-12);
    assert!(
        (m * v - v * tv[0].0).norm() <= 1e-10 * scale,
        "fast residual"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]
    #[test]
    fn random_symmetric(a in prop::array::uniform6(-10.0f64..10.0)) {
        let m = Matrix3::new(a[0], a[1], a[2], a[1], a[3], a[4], a[2], a[4], a[5]);
        check(&m);
    }

    #[test]
    fn random_spectra(d in prop::array::uniform3(0.0f64..5.0), seed in any::<u64>()) {
        let mut rng = SplitMix64::new(seed);
        check(&rotated_diag(d, &mut rng));
    }
}

#[test]
fn repeated_and_degenerate() {
    let mut rng = SplitMix64::new(11);
    for _ in 0..200 {
        for d in [
            [1.0, 1.0, 2.0],               // repeated smallest (line-like)
            [0.0, 0.0, 1.0],               // rank 1: collinear points
            [1.0, 2.0, 2.0],               // repeated largest
            [3.0, 3.0, 3.0],               // isotropic
            [0.0, 0.0, 0.0],               // zero matrix: identical points
            [1e-12, 1.0, 2.0],             // near-degenerate thin plane
            [0.0, 1.0 / 12.0, 1.0 / 12.0], // a square patch of a plane
            [1e-9, 1e-9 + 1e-15, 1.0],
        ] {
            check(&rotated_diag(d, &mut rng));
        }
    }
    // Diagonal and exactly-axis-aligned input take the p1 == 0 branch.
    check(&Matrix3::from_diagonal(&Vector3::new(3.0, 1.0, 2.0)));
    assert!(sym3_eigen(&[f64::NAN, 0.0, 0.0, 1.0, 0.0, 1.0]).is_none());
}

#[test]
fn thin_plane_normal_is_exact() {
    // Covariance of a noiseless plane: the normal must come out to ~1e-15.
    let mut rng = SplitMix64::new(5);
    for _ in 0..1000 {
        let n = rng.unit_vector();
        let h = if n.x.abs() < 0.9 {
            Vector3::x()
        } else {
            Vector3::y()
        };
        let u = n.cross(&h).normalize();
        let v = n.cross(&u);
        let m = u * u.transpose() * rng.range(0.01, 1.0) + v * v.transpose() * rng.range(0.01, 1.0);
        for e in [
            sym3_eigen(&to_upper(&m)).unwrap(),
            sym3_min_eigen(&to_upper(&m)).unwrap(),
        ] {
            let got = Vector3::from(e.min_vector);
            assert!(got.cross(&n).norm() < 1e-12, "{}", got.cross(&n).norm());
        }
    }
}
