//! The thermogauss look-alike: an urban square scanned by a terrestrial laser scanner.

use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::Point3;

use super::crowd;
use super::materials::{building, outdoor_materials, Outdoor};
use super::{Layout, Recipe};
use crate::clutter;
use crate::composite;
use crate::dynamics::RegistrationError;
use crate::scene::{SceneBuilder, ThermalModel};
use crate::sensor::{ScanPose, Sensor, TerrestrialScanner};
use crate::shape::{Cuboid, Rect, Shape};

/// Version of [`thermogauss`] and [`thermogauss_3dtk`].
pub const THERMOGAUSS_VERSION: u32 = 2;

/// The static square in its own coordinates: x ∈ [−40, 40], y ∈ [−30, 30].
fn square(b: &mut SceneBuilder, m: &Outdoor) {
    b.add(
        Shape::Rect(Rect::horizontal(-70.0, 70.0, -60.0, 60.0, 0.0, true)),
        m.ground,
    );
    // North side (front faces −y): along −x from x = 40.
    b.extend(building((40.0, 30.0), PI, 26.0, 4, m.plaster, m, &[3]));
    b.extend(building((14.0, 30.0), PI, 28.0, 5, m.brick, m, &[2, 6]));
    b.extend(building((-14.0, 30.0), PI, 26.0, 4, m.plaster, m, &[4]));
    // West side (front faces +x): along −y from y = 30.
    b.extend(building(
        (-40.0, 30.0),
        -FRAC_PI_2,
        32.0,
        5,
        m.plaster,
        m,
        &[5],
    ));
    b.extend(building(
        (-40.0, -2.0),
        -FRAC_PI_2,
        28.0,
        3,
        m.brick,
        m,
        &[2],
    ));
    // East side (front faces −x): along +y from y = −30, with an arcade in front (a bench
    // and a bin under it).
    b.extend(building(
        (40.0, -30.0),
        FRAC_PI_2,
        30.0,
        4,
        m.brick,
        m,
        &[4],
    ));
    b.extend(building(
        (40.0, 0.0),
        FRAC_PI_2,
        30.0,
        6,
        m.plaster,
        m,
        &[3, 6],
    ));
    b.extend(clutter::arcade(
        Point3::new(40.0, -24.0, 0.0),
        Point3::new(40.0, 24.0, 0.0),
        (5.0, 2.4, 3.0, 1.1),
        m.stone,
    ));
    b.extend(composite::bench(
        Point3::new(37.6, -6.5, 0.0),
        FRAC_PI_2,
        m.wood,
        m.pole,
    ));
    b.extend(clutter::bin(Point3::new(37.4, -2.0, 0.0), m.pole));
    // South side (front faces +y): along +x, with a street gap x ∈ [−10, 15].
    b.extend(building((-40.0, -30.0), 0.0, 30.0, 4, m.plaster, m, &[5]));
    b.extend(building((15.0, -30.0), 0.0, 25.0, 5, m.brick, m, &[2]));
    b.extend(composite::column_monument(
        Point3::new(4.0, 3.0, 0.0),
        9.0,
        m.stone,
        m.bronze,
    ));
    for (a, c) in [
        ((1.5, 0.5), (6.5, 0.5)),
        ((6.5, 0.5), (6.5, 5.5)),
        ((6.5, 5.5), (1.5, 5.5)),
        ((1.5, 5.5), (1.5, 0.5)),
    ] {
        b.extend(clutter::railing(
            Point3::new(a.0, a.1, 0.0),
            Point3::new(c.0, c.1, 0.0),
            1.0,
            m.pole,
        ));
    }
    let lamps = [
        (-26.0, -18.0),
        (-26.0, 18.0),
        (26.0, -18.0),
        (26.0, 18.0),
        (-8.0, -22.0),
        (10.0, 22.0),
        (-10.0, 22.0),
        (12.0, -22.0),
    ];
    for (x, y) in lamps {
        b.extend(composite::lamp_post(
            Point3::new(x, y, 0.0),
            4.5,
            m.pole,
            m.lantern,
        ));
    }
    // Festoon cables between lamp posts.
    for (i, j) in [(0, 4), (4, 7), (7, 2), (1, 6), (6, 5), (5, 3)] {
        let (a, c) = (lamps[i], lamps[j]);
        b.extend(clutter::wire(
            Point3::new(a.0, a.1, 4.4),
            Point3::new(c.0, c.1, 4.4),
            0.6,
            0.01,
            m.cable,
        ));
    }
    for (x, y, yaw) in [
        (4.0, -4.0, 0.0),
        (4.0, 10.0, 180.0),
        (-3.0, 3.0, -90.0),
        (11.0, 3.0, 90.0),
        (-20.0, 10.0, 30.0),
        (22.0, -10.0, 200.0),
    ] {
        b.extend(composite::bench(
            Point3::new(x, y, 0.0),
            f64::to_radians(yaw),
            m.wood,
            m.pole,
        ));
    }
    for (k, (x, y)) in [
        (-24.0, 0.0),
        (24.0, 6.0),
        (-12.0, -18.0),
        (20.0, -20.0),
        (-30.0, 22.0),
        (30.0, -24.0),
    ]
    .into_iter()
    .enumerate()
    {
        b.extend(clutter::leafy_tree(
            Point3::new(x, y, 0.0),
            2.6,
            2.3,
            100 + k as u64,
            m.bark,
            m.leaves,
        ));
    }
    b.extend(clutter::hedge(
        Point3::new(-36.0, -12.0, 0.0),
        Point3::new(-36.0, 8.0, 0.0),
        0.9,
        1.3,
        m.hedge,
    ));
    b.extend(clutter::hedge(
        Point3::new(-8.0, 27.0, 0.0),
        Point3::new(8.0, 27.0, 0.0),
        0.8,
        1.1,
        m.hedge,
    ));
    for (x, y, r) in [
        (-34.0, 12.0, 0.7),
        (-34.0, -16.0, 0.8),
        (32.0, 12.0, 0.6),
        (18.0, -26.0, 0.9),
    ] {
        b.extend(clutter::bush(Point3::new(x, y, 0.0), r, m.hedge));
    }
    // Café terrace in front of the north side.
    for (x, y) in [(-4.0, 24.0), (-1.0, 23.5), (2.0, 24.2), (5.0, 23.6)] {
        b.extend(clutter::cafe_set(Point3::new(x, y, 0.0), 3, m.wood, m.pole));
    }
    // Bicycles at the east arcade, bollards across the street gap, bins, signs.
    for k in 0..6 {
        b.extend(clutter::bicycle(
            Point3::new(34.8, -14.0 + 0.8 * k as f64, 0.0),
            FRAC_PI_2 + 1.4,
            m.pole,
            m.spokes,
        ));
    }
    for k in 0..9 {
        b.extend(clutter::bollard(
            Point3::new(-9.0 + 3.0 * k as f64, -28.5, 0.0),
            m.pole,
        ));
    }
    for (x, y) in [(-15.0, -20.0), (18.0, 16.0), (30.0, 2.0), (-28.0, -5.0)] {
        b.extend(clutter::bin(Point3::new(x, y, 0.0), m.pole));
    }
    b.extend(clutter::sign_post(
        Point3::new(-11.0, -29.0, 0.0),
        FRAC_PI_2,
        2.4,
        m.pole,
        m.sign,
    ));
    b.extend(clutter::sign_post(
        Point3::new(16.0, -29.0, 0.0),
        FRAC_PI_2,
        2.4,
        m.pole,
        m.sign,
    ));
    // Parked cars in the street gap.
    for (x, paint) in [(-6.0, m.car_paint), (0.5, m.pole), (9.0, m.brick)] {
        b.extend(composite::car(
            Point3::new(x, -34.0, 0.0),
            0.0,
            paint,
            m.glass,
        ));
    }
    b.add(
        Shape::Cuboid(Cuboid::from_corners(
            Point3::new(-40.0, -31.2, 0.0),
            Point3::new(40.0, -30.0, 0.12),
        )),
        m.stone,
    );
    b.thermal(ThermalModel {
        phase_seed: 0x7E57_6A55,
        ..ThermalModel::default()
    });
}

fn movers(m: &Outdoor, scans: usize) -> Vec<crate::dynamics::Mover> {
    let mut v = crowd::loiterers(
        (-32.0, 32.0, -24.0, 24.0),
        0.0,
        12,
        scans,
        0.25,
        0x9E0_9E0,
        m.clothes,
        m.skin,
    );
    let car = composite::car(Point3::origin(), 0.0, m.car_paint, m.glass);
    v.extend(crowd::travellers(&car, &[(-30.0, -40.0, 0.0)], 24.0, scans));
    v
}

/// **thermogauss** look-alike (version [`THERMOGAUSS_VERSION`]): an urban square of 80 m × 60 m
/// framed by façades (recessed windows and doors, sills, drainpipes; an arcade with a parapet
/// along the east side), a column monument behind a railing, lamp posts with festoon cables, benches, café
/// furniture, bicycles, bollards, bins, signs, parked cars, trees, hedges and bushes
/// (volumetric foliage), twelve people and a car that move between the scans; scanned by a
/// VZ-400-like scanner from 3 poses at 0.133° × 0.133° (≈1.2 M points per scan), with a
/// registration error of about 1 cm and 0.05°. Quick: 0.532° steps (≈1/16 of the points).
pub fn thermogauss(quick: bool) -> Recipe {
    let mut b = SceneBuilder::new("thermogauss");
    let m = outdoor_materials(&mut b);
    square(&mut b, &m);
    let poses = vec![
        ScanPose::new(-14.0, -6.0, 1.6, 30.0),
        ScanPose::new(16.0, 2.0, 1.6, 160.0),
        ScanPose::new(-2.0, 18.0, 1.6, -95.0),
    ];
    let (scene, poses, movers) = Layout {
        builder: b,
        movers: movers(&m, poses.len()),
        poses,
    }
    .finish();
    let step = if quick { 0.532 } else { 0.133 };
    Recipe {
        name: "thermogauss".into(),
        version: THERMOGAUSS_VERSION,
        quick,
        description: "simulated urban square (80 m x 60 m) with facades, arcade, monument, street furniture, trees, people; Riegl VZ-400-like scanner, 3 poses".into(),
        scene,
        sensor: Sensor::Terrestrial(TerrestrialScanner::riegl_vz400(step, step)),
        poses,
        movers,
        platform: Vec::new(),
        registration: RegistrationError::typical(),
    }
}

/// The thermogauss scene at the profile of 3DTK's sample scans (`3dtk-sample`): a SICK LMS
/// nodded on a small robot ([`TerrestrialScanner::pitching_sick`], 0.39 m above the ground),
/// driven along the east arcade 1 m from the façade, 3 scans 1.57 m and 3.38 m apart with the robot's tilt of about
/// a degree, the tilt unit's side plates in view of the lowest pitches, and the sample's own
/// pose errors (its poses are odometry: 1.7 cm and 0.38°, 17.8 cm and 1.08°).
pub fn thermogauss_3dtk() -> Recipe {
    let mut b = SceneBuilder::new("thermogauss");
    let m = outdoor_materials(&mut b);
    square(&mut b, &m);
    let h = 0.39;
    let poses = vec![
        ScanPose::new(39.0, -9.0, h, 90.0),
        ScanPose::tilted(38.97, -7.43, h - 0.03, 90.6, 0.9, -0.6),
        ScanPose::tilted(38.95, -5.62, h - 0.04, 90.3, 0.5, -0.4),
    ];
    let (scene, poses, movers) = Layout {
        builder: b,
        movers: movers(&m, poses.len()),
        poses,
    }
    .finish();
    // The side plates of the tilt unit beside the scanner, seen by the fans' ends at low
    // pitches (the 3DTK scans' returns at 0.1-0.2 m).
    let plates = [-1.0, 1.0].map(|side: f64| {
        let (y0, y1) = if side > 0.0 {
            (0.095, 0.2)
        } else {
            (-0.2, -0.095)
        };
        (
            Shape::Cuboid(Cuboid::from_corners(
                Point3::new(-0.02, y0, -0.06),
                Point3::new(0.02, y1, -0.006),
            )),
            m.pole,
        )
    });
    Recipe {
        name: "thermogauss".into(),
        version: THERMOGAUSS_VERSION,
        quick: false,
        description: "simulated thermogauss square at the 3DTK sample's profile: pitching SICK LMS on a robot, 0.39 m, 3 scans along the arcade".into(),
        scene,
        sensor: Sensor::Terrestrial(TerrestrialScanner::pitching_sick()),
        poses,
        movers,
        platform: plates.to_vec(),
        // The sample's poses are odometry, not a registration: ICP of scans 1 and 2 against
        // scan 0 (Open3D, point-to-plane, 2 cm voxels) moves them by these.
        registration: RegistrationError::Measured(vec![
            nalgebra::Isometry3::identity(),
            RegistrationError::offset([-0.0004, -0.003, 0.0168], [0.138, 0.357, -0.003]),
            RegistrationError::offset([0.013, 0.0043, -0.1778], [-0.084, -1.074, -0.071]),
        ]),
    }
}
