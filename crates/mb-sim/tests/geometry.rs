//! Exact queries against brute-force oracles.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use mb_core::synth::SplitMix64;
use mb_sim::shape::{Cuboid, Cylinder, Ray, Rect, Shape, Sphere};
use mb_sim::{Material, SceneBuilder};
use nalgebra::{Point3, Rotation3, Unit, Vector3};
use proptest::prelude::*;

fn shapes() -> Vec<Shape> {
    vec![
        Shape::Rect(Rect::new(
            Point3::new(1.0, -2.0, 0.5),
            Vector3::new(1.0, 0.3, 0.2),
            Vector3::new(0.0, 1.0, -0.4),
            2.0,
            0.7,
        )),
        Shape::Cuboid(Cuboid {
            center: Point3::new(0.5, 1.0, -0.3),
            world_from_local: Rotation3::from_euler_angles(0.3, -0.5, 1.1),
            half_extents: Vector3::new(1.2, 0.4, 0.8),
        }),
        Shape::Cylinder(Cylinder {
            base: Point3::new(-1.0, 0.0, 0.2),
            axis: Unit::new_normalize(Vector3::new(0.4, -0.3, 1.0)),
            radius: 0.6,
            height: 1.8,
        }),
        Shape::Sphere(Sphere {
            center: Point3::new(0.2, 0.3, 0.4),
            radius: 1.1,
        }),
    ]
}

/// Dense samples of a shape's surface (many random samples: the oracle).
fn dense(shape: &Shape, n: usize, rng: &mut SplitMix64) -> Vec<Point3<f64>> {
    (0..n)
        .map(|_| shape.sample(rng.uniform(), rng.uniform(), rng.uniform()))
        .collect()
}

#[test]
fn closest_point_matches_brute_force_sampling() {
    let mut rng = SplitMix64::new(11);
    for shape in shapes() {
        let samples = dense(&shape, 200_000, &mut rng);
        // Sampling resolution: mean spacing ~ sqrt(area / n); allow a few spacings.
        let slack = 4.0 * (shape.area() / samples.len() as f64).sqrt();
        for _ in 0..60 {
            let q = Point3::new(
                rng.range(-3.0, 3.0),
                rng.range(-3.0, 3.0),
                rng.range(-3.0, 3.0),
            );
            let exact = shape.distance(&q);
            let c = shape.closest_point(&q);
            assert!(((c - q).norm() - exact).abs() < 1e-12, "{shape:?}");
            let brute = samples
                .iter()
                .map(|s| (s - q).norm())
                .fold(f64::INFINITY, f64::min);
            // No surface sample may be closer than the exact distance ...
            assert!(
                brute >= exact - 1e-9,
                "{shape:?} q={q} brute {brute} < exact {exact}"
            );
            // ... and the nearest sample is within sampling resolution of it.
            assert!(
                brute <= exact + slack,
                "{shape:?} q={q} brute {brute} exact {exact}"
            );
            // The closest point itself lies on the surface (near a sample).
            let to_samples = samples
                .iter()
                .map(|s| (s - c).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(
                to_samples <= slack,
                "{shape:?} closest point off the surface"
            );
        }
    }
}

#[test]
fn ray_hits_lie_on_surface_and_match_sampled_first_crossing() {
    let mut rng = SplitMix64::new(5);
    for shape in shapes() {
        let mut hits = 0;
        for _ in 0..2000 {
            let o = Point3::new(
                rng.range(-6.0, 6.0),
                rng.range(-6.0, 6.0),
                rng.range(-6.0, 6.0),
            );
            let target = Point3::new(
                rng.range(-1.5, 1.5),
                rng.range(-1.5, 1.5),
                rng.range(-1.5, 1.5),
            );
            let ray = Ray::new(o, target - o);
            if let Some(h) = shape.intersect(&ray, 0.0, 100.0) {
                hits += 1;
                let p = ray.at(h.t);
                assert!(
                    shape.distance(&p) < 1e-9,
                    "{shape:?}: hit off surface by {}",
                    shape.distance(&p)
                );
                assert!((h.normal.norm() - 1.0).abs() < 1e-9);
                // Brute force: march the ray; no surface crossing before t (for solids, the
                // signed side flips; here: distance along the ray before t never reaches ~0).
                let steps = 400;
                for k in 1..steps {
                    let t = h.t * k as f64 / steps as f64;
                    let d = shape.distance(&ray.at(t));
                    assert!(
                        d > 1e-7 || (h.t - t) < 1e-6,
                        "{shape:?}: earlier crossing at t={t} < {}",
                        h.t
                    );
                }
            }
        }
        assert!(hits > 100, "{shape:?}: only {hits} hits");
    }
}

#[test]
fn bvh_matches_linear_scan() {
    let mut b = SceneBuilder::new("random");
    let m = b.material(Material::new("m", 0.5, [1, 2, 3], 10.0, 1.0));
    let mut rng = SplitMix64::new(99);
    for i in 0..300 {
        let c = Point3::new(
            rng.range(-30.0, 30.0),
            rng.range(-30.0, 30.0),
            rng.range(0.0, 10.0),
        );
        let s = match i % 4 {
            0 => Shape::Sphere(Sphere {
                center: c,
                radius: rng.range(0.1, 1.5),
            }),
            1 => Shape::Cuboid(Cuboid::yawed(
                c,
                Vector3::new(
                    rng.range(0.1, 2.0),
                    rng.range(0.1, 2.0),
                    rng.range(0.1, 2.0),
                ),
                rng.range(0.0, 3.0),
            )),
            2 => Shape::Cylinder(Cylinder::between(
                c,
                c + rng.unit_vector() * rng.range(0.5, 4.0),
                rng.range(0.05, 0.5),
            )),
            _ => Shape::Rect(Rect::new(
                c,
                rng.unit_vector(),
                rng.unit_vector(),
                rng.range(0.5, 3.0),
                rng.range(0.5, 3.0),
            )),
        };
        b.add(s, m);
    }
    b.add(
        Shape::Rect(Rect::horizontal(-40.0, 40.0, -40.0, 40.0, 0.0, true)),
        m,
    );
    let scene = b.build();
    for _ in 0..3000 {
        let o = Point3::new(
            rng.range(-35.0, 35.0),
            rng.range(-35.0, 35.0),
            rng.range(0.5, 12.0),
        );
        let ray = Ray::new(o, rng.unit_vector());
        let a = scene.raycast(&ray, 0.0, 200.0);
        let b = scene.raycast_linear(&ray, 0.0, 200.0);
        match (a, b) {
            (None, None) => {}
            (Some(a), Some(b)) => {
                assert!((a.t - b.t).abs() < 1e-12, "bvh {} vs linear {}", a.t, b.t);
                assert!(scene.distance(&a.point) < 1e-9);
            }
            other => panic!("bvh and linear disagree: {other:?}"),
        }
        let q = Point3::new(
            rng.range(-45.0, 45.0),
            rng.range(-45.0, 45.0),
            rng.range(-5.0, 15.0),
        );
        let a = scene.closest(&q).unwrap();
        let b = scene.closest_linear(&q).unwrap();
        assert!((a.distance - b.distance).abs() < 1e-12);
        assert!((scene.distance(&q) - b.distance).abs() < 1e-12);
    }
}

#[test]
fn ground_truth_mesh_is_valid_and_close_to_the_surface() {
    let recipe = mb_sim::recipe("thermolab", true).unwrap();
    let mesh = recipe.scene.ground_truth_mesh();
    assert!(mesh.validate().is_ok());
    assert!(mesh.triangle_count() > 100);
    // Flat primitives are exact; curved ones are within the polygon sagitta of their largest
    // radius (0.7 m here): r·(1−cos(π/16)), the spheres' 16 rings being the coarser direction.
    let max_sag = 0.7 * (1.0 - (std::f64::consts::PI / 16.0).cos()) + 1e-9;
    for v in &mesh.vertices {
        assert!(
            recipe.scene.distance(v) < 1e-9,
            "mesh vertex off the surface"
        );
    }
    for t in mesh.triangles.iter().step_by(7) {
        let c = Point3::from(
            (mesh.vertices[t[0] as usize].coords
                + mesh.vertices[t[1] as usize].coords
                + mesh.vertices[t[2] as usize].coords)
                / 3.0,
        );
        let d = recipe.scene.distance(&c);
        assert!(d <= max_sag, "triangle centre {c} is {d} m off the surface");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    #[test]
    fn closest_point_is_a_fixed_point_and_not_farther_than_samples(
        x in -4.0f64..4.0, y in -4.0f64..4.0, z in -4.0f64..4.0, k in 0usize..4,
        a in 0.0f64..1.0, b in 0.0f64..1.0, s in 0.0f64..1.0,
    ) {
        let shape = shapes()[k];
        let q = Point3::new(x, y, z);
        let c = shape.closest_point(&q);
        // Projecting a surface point gives itself.
        prop_assert!((shape.closest_point(&c) - c).norm() < 1e-9);
        prop_assert!(shape.distance(&c) < 1e-9);
        // Any surface point is at least as far as the closest point.
        let other = shape.sample(s, a, b);
        prop_assert!((other - q).norm() >= (c - q).norm() - 1e-9);
    }
}
