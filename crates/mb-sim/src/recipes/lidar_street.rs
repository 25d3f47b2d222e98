//! The lidar-street look-alike: a street driven by a spinning multi-beam LiDAR.

use std::f64::consts::PI;

use nalgebra::Point3;

use super::crowd;
use super::materials::{building, outdoor_materials, Outdoor};
use super::{Layout, Recipe};
use crate::clutter;
use crate::composite;
use crate::dynamics::{Mover, RegistrationError};
use crate::scene::{Material, SceneBuilder, ThermalModel};
use crate::sensor::{self, MultiBeamLidar, ScanPose, Sensor};
use crate::shape::{Cuboid, Rect, Shape};

/// Version of [`lidar_street`] and [`lidar_street_kitti`].
pub const LIDAR_STREET_VERSION: u32 = 2;

/// The static street in its own coordinates: road y ∈ [−5, 5], x ∈ [−80, 80].
fn street(b: &mut SceneBuilder, m: &Outdoor) {
    let asphalt = b.material(Material::new("asphalt", 0.15, [60, 60, 64], 19.0, 2.0));
    let car_paint = m.car_paint;
    b.add(
        Shape::Rect(Rect::horizontal(-80.0, 80.0, -5.0, 5.0, 0.0, true)),
        asphalt,
    );
    b.add(
        Shape::Rect(Rect::horizontal(-80.0, 80.0, -20.0, -9.0, 0.0, true)),
        m.ground,
    );
    b.add(
        Shape::Rect(Rect::horizontal(-80.0, 80.0, 9.0, 20.0, 0.0, true)),
        m.ground,
    );
    for (y0, y1) in [(5.0, 9.0), (-9.0, -5.0)] {
        b.add(
            Shape::Cuboid(Cuboid::from_corners(
                Point3::new(-80.0, y0, 0.0),
                Point3::new(80.0, y1, 0.15),
            )),
            m.ground,
        );
    }
    let mut x = 75.0;
    for (i, w) in [24.0, 30.0, 22.0, 28.0, 26.0, 20.0].iter().enumerate() {
        let wall = if i % 2 == 0 { m.plaster } else { m.brick };
        b.extend(building((x, 9.0), PI, *w, 3 + i % 3, wall, m, &[1 + i % 4]));
        x -= w;
    }
    let mut x = -75.0;
    for (i, w) in [28.0, 22.0, 30.0, 24.0, 26.0, 20.0].iter().enumerate() {
        let wall = if i % 2 == 0 { m.brick } else { m.plaster };
        b.extend(building(
            (x, -9.0),
            0.0,
            *w,
            2 + i % 4,
            wall,
            m,
            &[2 + i % 3],
        ));
        x += w;
    }
    for k in 0..8 {
        let x = -70.0 + k as f64 * 20.0;
        b.extend(composite::lamp_post(
            Point3::new(x, 5.6, 0.15),
            5.0,
            m.pole,
            m.lantern,
        ));
        b.extend(composite::lamp_post(
            Point3::new(x + 10.0, -5.6, 0.15),
            5.0,
            m.pole,
            m.lantern,
        ));
        // Street trees on both sides and bushes in the front gardens.
        for (k2, (tx, ty)) in [(x + 5.0, 7.6), (x + 15.0, 7.6), (x + 1.0, -7.4)]
            .into_iter()
            .enumerate()
        {
            b.extend(clutter::leafy_tree(
                Point3::new(tx, ty, 0.15),
                2.6,
                1.9,
                (k * 3 + k2) as u64,
                m.bark,
                m.leaves,
            ));
        }
        for (bx, by, r) in [
            (x + 9.0, 8.3, 0.6),
            (x + 12.0, -8.2, 0.7),
            (x + 17.5, -8.3, 0.5),
        ] {
            b.extend(clutter::bush(Point3::new(bx, by, 0.15), r, m.hedge));
        }
    }
    for (x, y, paint) in [
        (-42.0, 3.8, car_paint),
        (-18.0, -3.8, m.pole),
        (12.0, 3.8, car_paint),
        (37.0, -3.8, m.brick),
    ] {
        b.extend(composite::car(Point3::new(x, y, 0.0), 0.0, paint, m.glass));
    }
    for x in [-55.0, -5.0, 45.0] {
        b.extend(composite::bench(
            Point3::new(x, -7.8, 0.15),
            0.0,
            m.wood,
            m.pole,
        ));
    }
    b.thermal(ThermalModel {
        phase_seed: 0x57EE7,
        ..ThermalModel::default()
    });
    for k in 0..8 {
        let x = -70.0 + k as f64 * 20.0;
        // Cables between consecutive lamp posts on each side.
        for (y, dx) in [(5.6, 0.0), (-5.6, 10.0)] {
            b.extend(clutter::wire(
                Point3::new(x + dx, y, 5.05),
                Point3::new(x + dx + 20.0, y, 5.05),
                0.4,
                0.008,
                m.cable,
            ));
        }
        b.extend(clutter::bin(Point3::new(x + 8.0, 6.2, 0.15), m.pole));
        b.extend(clutter::bollard(Point3::new(x + 2.0, -5.4, 0.15), m.pole));
    }
    for (x, y) in [
        (-48.0, 4.1),
        (-30.0, -4.1),
        (-8.0, 4.1),
        (24.0, 4.1),
        (50.0, -4.1),
        (62.0, 4.1),
    ] {
        b.extend(composite::car(
            Point3::new(x, y, 0.0),
            0.0,
            m.car_paint,
            m.glass,
        ));
    }
    for k in 0..5 {
        b.extend(clutter::bicycle(
            Point3::new(-12.0 + 0.7 * k as f64, 8.2, 0.15),
            1.5,
            m.pole,
            m.spokes,
        ));
    }
    b.extend(clutter::hedge(
        Point3::new(-60.0, -8.4, 0.15),
        Point3::new(-35.0, -8.4, 0.15),
        0.8,
        1.2,
        m.hedge,
    ));
    b.extend(clutter::hedge(
        Point3::new(20.0, 8.4, 0.15),
        Point3::new(44.0, 8.4, 0.15),
        0.8,
        1.0,
        m.hedge,
    ));
    for x in [-26.0, -6.0, 28.0, 58.0] {
        b.extend(clutter::sign_post(
            Point3::new(x, -5.5, 0.15),
            PI / 2.0,
            2.3,
            m.pole,
            m.sign,
        ));
    }
}

fn movers(m: &Outdoor, scans: usize, step_m: f64) -> Vec<Mover> {
    let person = clutter::person(Point3::new(0.0, 0.0, 0.15), 0.0, m.clothes, m.skin);
    // Walkers cover 1.4 m/s; the vehicle's scans are `step_m` apart at 10 m/s.
    let walk = 1.4 * step_m / 10.0;
    let mut v = crowd::travellers(
        &person,
        &[
            (-50.0, 7.0, 0.0),
            (-20.0, 6.5, PI),
            (10.0, -7.0, 0.0),
            (40.0, -6.6, PI),
            (0.0, 7.4, 0.0),
            (-65.0, -7.2, 0.0),
        ],
        walk,
        scans,
    );
    let car = composite::car(Point3::origin(), 0.0, m.car_paint, m.glass);
    // Oncoming traffic at 12 m/s relative to the road.
    v.extend(crowd::travellers(
        &car,
        &[(60.0, 2.2, PI), (20.0, 2.2, PI)],
        1.2 * step_m,
        scans,
    ));
    v
}

/// **lidar-street** (version [`LIDAR_STREET_VERSION`]): a 150 m street (road y ∈ [−5, 5],
/// raised sidewalks, façades on both sides at y = ±9 with sills and drainpipes, lamp posts with
/// cables, street trees on both sides, hedges and bushes (volumetric foliage), parked cars, bicycles, bins, bollards, signs;
/// pedestrians and two oncoming cars that move) driven by a 32-beam LiDAR at 1.9 m with a lane
/// change: 120 scans 1 m apart at 0.3° azimuth (≈35 k points each), registration error about
/// 1 cm and 0.05°. Quick: 30 scans 4 m apart at 0.6°.
pub fn lidar_street(quick: bool) -> Recipe {
    let mut b = SceneBuilder::new("lidar-street");
    let m = outdoor_materials(&mut b);
    street(&mut b, &m);
    let (count, spacing, step) = if quick {
        (30, 4.0, 0.6)
    } else {
        (120, 1.0, 0.3)
    };
    let poses = sensor::trajectory(
        &[(-60.0, -2.0), (-20.0, -2.0), (0.0, 1.5), (70.0, 1.5)],
        spacing,
        1.9,
        count,
    );
    let (scene, poses, movers) = Layout {
        builder: b,
        movers: movers(&m, poses.len(), spacing),
        poses,
    }
    .finish();
    Recipe {
        name: "lidar-street".into(),
        version: LIDAR_STREET_VERSION,
        quick,
        description: "simulated street (150 m) with facades, street furniture, trees, parked and moving cars, pedestrians; 32-beam spinning LiDAR on a vehicle".into(),
        scene,
        sensor: Sensor::MultiBeam(MultiBeamLidar::hdl32(step)),
        poses,
        movers,
        platform: Vec::new(),
        registration: RegistrationError::typical(),
    }
}

/// The lidar-street scene at the profile of the KITTI sweep (`kitti`): one sweep of a 64-beam
/// HDL-64E-like sensor at 0.18° azimuth, 1.73 m above the road, cropped to the front camera's
/// field of view (azimuth ±40.3°, nothing below −14.75° elevation), as in KITTI's object
/// benchmark, with the sweep's extra firing after every 12th column.
pub fn lidar_street_kitti() -> Recipe {
    let mut b = SceneBuilder::new("lidar-street");
    let m = outdoor_materials(&mut b);
    street(&mut b, &m);
    let poses = vec![ScanPose::new(8.0, -1.8, 1.73, 0.0)];
    let (scene, poses, movers) = Layout {
        builder: b,
        movers: movers(&m, 1, 1.0),
        poses,
    }
    .finish();
    let mut lidar = MultiBeamLidar::hdl64(0.18);
    lidar.azimuth_range_deg = (-40.3, 40.3);
    lidar.min_elevation_deg = -14.75;
    lidar.extra_column_every = 12;
    Recipe {
        name: "lidar-street".into(),
        version: LIDAR_STREET_VERSION,
        quick: false,
        description: "simulated lidar-street at the KITTI sweep's profile: HDL-64E-like, 0.18 deg, 1.73 m, front camera field of view".into(),
        scene,
        sensor: Sensor::MultiBeam(lidar),
        poses,
        movers,
        platform: Vec::new(),
        registration: RegistrationError::default(),
    }
}
