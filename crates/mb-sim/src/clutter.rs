//! The clutter of real places, as composites of primitives: people, bicycles, bollards, bins,
//! railings, overhead wires, café furniture, chairs, sign posts, an arcade, and vegetation
//! (trees with several crown blobs, hedges, bushes) meant for a volumetric material.
//!
//! Like [`crate::composite`], each returns `(Shape, MaterialId)` parts.

use nalgebra::{Point3, Rotation3, Vector3};

use crate::scene::MaterialId;
use crate::shape::{Cuboid, Cylinder, Shape, Sphere};

type Parts = Vec<(Shape, MaterialId)>;

fn yawed_box(
    foot: Point3<f64>,
    rot: &Rotation3<f64>,
    c: Vector3<f64>,
    half: Vector3<f64>,
) -> Shape {
    Shape::Cuboid(Cuboid {
        center: foot + rot * c,
        world_from_local: *rot,
        half_extents: half,
    })
}

/// A standing person 1.75 m tall facing `yaw`: legs, torso, arms, head.
pub fn person(foot: Point3<f64>, yaw: f64, clothes: MaterialId, skin: MaterialId) -> Parts {
    let rot = Rotation3::from_axis_angle(&Vector3::z_axis(), yaw);
    let side = rot * Vector3::new(0.0, 1.0, 0.0);
    let mut v = Vec::new();
    for s in [-1.0, 1.0] {
        v.push((
            Shape::Cylinder(Cylinder::vertical(foot + side * (0.1 * s), 0.07, 0.85)),
            clothes,
        ));
        v.push((
            Shape::Cylinder(Cylinder::vertical(
                foot + side * (0.25 * s) + Vector3::new(0.0, 0.0, 0.8),
                0.045,
                0.62,
            )),
            clothes,
        ));
    }
    v.push((
        yawed_box(
            foot,
            &rot,
            Vector3::new(0.0, 0.0, 1.15),
            Vector3::new(0.11, 0.19, 0.3),
        ),
        clothes,
    ));
    v.push((
        Shape::Sphere(Sphere {
            center: foot + Vector3::new(0.0, 0.0, 1.64),
            radius: 0.11,
        }),
        skin,
    ));
    v
}

/// A bicycle along `yaw`: two spoked wheels (give them a sparse volumetric material), frame
/// tubes, saddle and handlebar.
pub fn bicycle(foot: Point3<f64>, yaw: f64, frame: MaterialId, wheels: MaterialId) -> Parts {
    let rot = Rotation3::from_axis_angle(&Vector3::z_axis(), yaw);
    let at = |x: f64, z: f64| foot + rot * Vector3::new(x, 0.0, z);
    let across = rot * Vector3::new(0.0, 1.0, 0.0);
    let tube = |a: Point3<f64>, b: Point3<f64>, r: f64| Shape::Cylinder(Cylinder::between(a, b, r));
    let mut v = Vec::new();
    for x in [-0.52, 0.52] {
        let hub = at(x, 0.34);
        v.push((tube(hub - across * 0.02, hub + across * 0.02, 0.34), wheels));
    }
    let (rear, front, seat, head) = (
        at(-0.52, 0.34),
        at(0.52, 0.34),
        at(-0.12, 0.85),
        at(0.38, 0.9),
    );
    let crank = at(0.0, 0.32);
    for (a, b) in [
        (rear, crank),
        (crank, seat),
        (seat, head),
        (crank, head),
        (rear, seat),
        (head, front),
    ] {
        v.push((tube(a, b, 0.017), frame));
    }
    v.push((
        tube(
            head - across * 0.28 + Vector3::new(0.0, 0.0, 0.12),
            head + across * 0.28 + Vector3::new(0.0, 0.0, 0.12),
            0.012,
        ),
        frame,
    ));
    v.push((
        yawed_box(
            foot,
            &rot,
            Vector3::new(-0.14, 0.0, 0.88),
            Vector3::new(0.12, 0.06, 0.025),
        ),
        frame,
    ));
    v
}

/// A bollard.
pub fn bollard(foot: Point3<f64>, m: MaterialId) -> Parts {
    vec![(Shape::Cylinder(Cylinder::vertical(foot, 0.09, 0.9)), m)]
}

/// A litter bin.
pub fn bin(foot: Point3<f64>, m: MaterialId) -> Parts {
    vec![(Shape::Cylinder(Cylinder::vertical(foot, 0.28, 0.95)), m)]
}

/// A railing from `a` to `b` (feet on the ground): posts every ≤ 1.5 m, a top rail at
/// `height` and a middle rail.
pub fn railing(a: Point3<f64>, b: Point3<f64>, height: f64, m: MaterialId) -> Parts {
    let up = Vector3::new(0.0, 0.0, 1.0);
    let len = (b - a).norm();
    let posts = ((len / 1.5).ceil() as usize).max(1);
    let mut v = Vec::new();
    for k in 0..=posts {
        let p = a + (b - a) * (k as f64 / posts as f64);
        v.push((Shape::Cylinder(Cylinder::vertical(p, 0.02, height)), m));
    }
    for h in [height, height * 0.5] {
        v.push((
            Shape::Cylinder(Cylinder::between(a + up * h, b + up * h, 0.022)),
            m,
        ));
    }
    v
}

/// An overhead cable from `a` to `b` sagging by `sag` metres in the middle (four straight
/// segments of radius `radius`).
pub fn wire(a: Point3<f64>, b: Point3<f64>, sag: f64, radius: f64, m: MaterialId) -> Parts {
    let at = |f: f64| a + (b - a) * f - Vector3::new(0.0, 0.0, 4.0 * sag * f * (1.0 - f));
    (0..4)
        .map(|k| {
            let (f0, f1) = (k as f64 / 4.0, (k + 1) as f64 / 4.0);
            (
                Shape::Cylinder(Cylinder::between(at(f0), at(f1), radius)),
                m,
            )
        })
        .collect()
}

/// A chair facing `yaw`: seat, backrest, four thin legs.
pub fn chair(foot: Point3<f64>, yaw: f64, seat: MaterialId, legs: MaterialId) -> Parts {
    let rot = Rotation3::from_axis_angle(&Vector3::z_axis(), yaw);
    let mut v = vec![
        (
            yawed_box(
                foot,
                &rot,
                Vector3::new(0.0, 0.0, 0.45),
                Vector3::new(0.21, 0.21, 0.015),
            ),
            seat,
        ),
        (
            yawed_box(
                foot,
                &rot,
                Vector3::new(-0.2, 0.0, 0.7),
                Vector3::new(0.012, 0.2, 0.16),
            ),
            seat,
        ),
    ];
    for (sx, sy) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        v.push((
            Shape::Cylinder(Cylinder::vertical(
                foot + rot * Vector3::new(sx * 0.18, sy * 0.18, 0.0),
                0.012,
                0.435,
            )),
            legs,
        ));
    }
    v
}

/// A round café table with `chairs` chairs around it.
pub fn cafe_set(foot: Point3<f64>, chairs: usize, top: MaterialId, metal: MaterialId) -> Parts {
    let mut v = vec![
        (
            Shape::Cylinder(Cylinder::vertical(
                foot + Vector3::new(0.0, 0.0, 0.71),
                0.35,
                0.03,
            )),
            top,
        ),
        (Shape::Cylinder(Cylinder::vertical(foot, 0.03, 0.71)), metal),
        (Shape::Cylinder(Cylinder::vertical(foot, 0.22, 0.02)), metal),
    ];
    for k in 0..chairs {
        let a = k as f64 / chairs.max(1) as f64 * std::f64::consts::TAU;
        let p = foot + Vector3::new(0.62 * a.cos(), 0.62 * a.sin(), 0.0);
        v.extend(chair(p, a, top, metal));
    }
    v
}

/// A sign: a pole and a square plate on top facing `yaw`.
pub fn sign_post(
    foot: Point3<f64>,
    yaw: f64,
    height: f64,
    pole: MaterialId,
    plate: MaterialId,
) -> Parts {
    let rot = Rotation3::from_axis_angle(&Vector3::z_axis(), yaw);
    vec![
        (
            Shape::Cylinder(Cylinder::vertical(foot, 0.03, height)),
            pole,
        ),
        (
            yawed_box(
                foot,
                &rot,
                Vector3::new(0.04, 0.0, height + 0.1),
                Vector3::new(0.006, 0.3, 0.3),
            ),
            plate,
        ),
    ]
}

/// A tree: trunk, three branches and four overlapping crown blobs around `crown_r`; give the
/// crown a volumetric material. `seed` varies the blobs.
pub fn leafy_tree(
    foot: Point3<f64>,
    trunk_h: f64,
    crown_r: f64,
    seed: u64,
    bark: MaterialId,
    leaves: MaterialId,
) -> Parts {
    let mut rng = mb_core::synth::SplitMix64::new(seed);
    let top = foot + Vector3::new(0.0, 0.0, trunk_h);
    let mut v = vec![(
        Shape::Cylinder(Cylinder::vertical(foot, 0.17, trunk_h + 0.4 * crown_r)),
        bark,
    )];
    for k in 0..3 {
        let a = k as f64 * 2.1 + rng.range(0.0, 0.6);
        let tip = top
            + Vector3::new(
                a.cos() * 0.7 * crown_r,
                a.sin() * 0.7 * crown_r,
                0.6 * crown_r,
            );
        v.push((Shape::Cylinder(Cylinder::between(top, tip, 0.06)), bark));
    }
    let centre = top + Vector3::new(0.0, 0.0, 0.8 * crown_r);
    v.push((
        Shape::Sphere(Sphere {
            center: centre,
            radius: crown_r * 0.85,
        }),
        leaves,
    ));
    for _ in 0..3 {
        let a = rng.range(0.0, std::f64::consts::TAU);
        let off = Vector3::new(a.cos(), a.sin(), rng.range(-0.3, 0.4)) * (0.55 * crown_r);
        v.push((
            Shape::Sphere(Sphere {
                center: centre + off,
                radius: crown_r * rng.range(0.45, 0.65),
            }),
            leaves,
        ));
    }
    v
}

/// A hedge: a box from `a` to `b` (ground level), `depth` wide and `height` tall; give it a
/// volumetric material.
pub fn hedge(a: Point3<f64>, b: Point3<f64>, depth: f64, height: f64, leaves: MaterialId) -> Parts {
    let d = b - a;
    let yaw = d.y.atan2(d.x);
    let centre = nalgebra::center(&a, &b) + Vector3::new(0.0, 0.0, height / 2.0);
    vec![(
        Shape::Cuboid(Cuboid::yawed(
            centre,
            Vector3::new(d.norm() / 2.0, depth / 2.0, height / 2.0),
            yaw,
        )),
        leaves,
    )]
}

/// A bush: a sphere of `radius` resting on the ground; give it a volumetric material.
pub fn bush(foot: Point3<f64>, radius: f64, leaves: MaterialId) -> Parts {
    vec![(
        Shape::Sphere(Sphere {
            center: foot + Vector3::new(0.0, 0.0, radius * 0.8),
            radius,
        }),
        leaves,
    )]
}

/// A covered walkway in front of a façade: a roof slab from `a` to `b` (the façade's line at
/// ground level) reaching `depth` out to the façade's left (seen from above, walking from `a`
/// to `b`), its underside at `height`, carried by square pillars every ≤ `pitch` metres on the
/// outer edge, with a parapet of `parapet` metres between them (0 for none).
pub fn arcade(
    a: Point3<f64>,
    b: Point3<f64>,
    (depth, height, pitch, parapet): (f64, f64, f64, f64),
    m: MaterialId,
) -> Parts {
    let d = b - a;
    let len = d.norm();
    let yaw = d.y.atan2(d.x);
    let rot = Rotation3::from_axis_angle(&Vector3::z_axis(), yaw);
    let mut v = vec![(
        yawed_box(
            a,
            &rot,
            Vector3::new(len / 2.0, depth / 2.0, height + 0.2),
            Vector3::new(len / 2.0, depth / 2.0, 0.2),
        ),
        m,
    )];
    let n = ((len / pitch).ceil() as usize).max(1);
    for k in 0..=n {
        let x = (len - 0.5) * k as f64 / n as f64 + 0.25;
        v.push((
            yawed_box(
                a,
                &rot,
                Vector3::new(x, depth - 0.2, height / 2.0),
                Vector3::new(0.2, 0.2, height / 2.0),
            ),
            m,
        ));
    }
    if parapet > 0.0 {
        v.push((
            yawed_box(
                a,
                &rot,
                Vector3::new(len / 2.0, depth - 0.2, parapet / 2.0),
                Vector3::new(len / 2.0, 0.1, parapet / 2.0),
            ),
            m,
        ));
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_have_sane_sizes() {
        let p = person(Point3::origin(), 0.3, 0, 1);
        let b = p
            .iter()
            .map(|(s, _)| s.aabb())
            .reduce(|a, b| a.union(&b))
            .unwrap_or(p[0].0.aabb());
        assert!((b.max.z - 1.75).abs() < 0.01 && b.min.z.abs() < 1e-9);
        let w = wire(
            Point3::new(0.0, 0.0, 5.0),
            Point3::new(10.0, 0.0, 5.0),
            0.5,
            0.01,
            0,
        );
        let low = w
            .iter()
            .map(|(s, _)| s.aabb().min.z)
            .fold(f64::INFINITY, f64::min);
        assert!((low - 4.49).abs() < 0.02, "{low}");
        let r = railing(Point3::origin(), Point3::new(4.0, 0.0, 0.0), 1.0, 0);
        assert_eq!(r.len(), 3 + 2 + 1);
        let a = arcade(
            Point3::origin(),
            Point3::new(12.0, 0.0, 0.0),
            (4.0, 2.4, 3.0, 1.0),
            0,
        );
        let roof = a[0].0.aabb();
        assert!((roof.min.z - 2.4).abs() < 1e-9 && (roof.max.y - 4.0).abs() < 1e-9);
        assert_eq!(a.len(), 1 + 5 + 1);
        assert!((a[6].0.aabb().max.z - 1.0).abs() < 1e-9);
    }
}
