//! The thermolab look-alike: an indoor lab scanned by a terrestrial laser scanner.

use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::{Point3, Vector3};

use super::crowd;
use super::{Layout, Recipe};
use crate::clutter;
use crate::composite::{self, Facade, FacadeMaterials, Opening};
use crate::dynamics::RegistrationError;
use crate::scene::{Material, SceneBuilder, ThermalModel};
use crate::sensor::{ScanPose, Sensor, TerrestrialScanner};
use crate::shape::{Cuboid, Rect, Shape, Sphere};

/// Version of [`thermolab`].
pub const THERMOLAB_VERSION: u32 = 2;

/// **thermolab** look-alike (version [`THERMOLAB_VERSION`]): an indoor lab of 10 m × 8 m × 3 m
/// (x ∈ [0, 10], y ∈ [0, 8] before the move into the first scan's frame) with walls (two
/// recessed windows with a radiator below, a recessed door), floor, ceiling, tables with
/// chairs, cabinets, boxes, hot and cold pipes, a hanging lamp with its cable, a potted plant
/// (volumetric foliage) and two people who move between the scans; scanned from 8 poses at 0.3°
/// (≈0.4 M points per scan; minimum range 0.5 m) with a registration error of about 1 cm and
/// 0.05°. Quick: 1.2° steps.
pub fn thermolab(quick: bool) -> Recipe {
    let mut b = SceneBuilder::new("thermolab");
    let floor = b.material(Material::new("linoleum", 0.4, [122, 120, 108], 20.5, 0.6));
    let wall = b.material(Material::new(
        "wall paint",
        0.75,
        [232, 230, 224],
        21.0,
        1.0,
    ));
    let ceiling = b.material(Material::new(
        "ceiling tiles",
        0.8,
        [242, 242, 240],
        23.0,
        0.6,
    ));
    let glass = b.material(Material::new(
        "window glass",
        0.08,
        [80, 100, 120],
        14.0,
        1.0,
    ));
    let door = b.material(Material::new("door", 0.4, [122, 82, 50], 20.0, 0.5));
    let top = b.material(Material::new("table top", 0.5, [172, 142, 100], 22.0, 0.5));
    let steel = b.material(Material::new("steel", 0.35, [92, 92, 96], 21.0, 0.5));
    let cab = b.material(Material::new("cabinet", 0.55, [182, 182, 188], 21.0, 0.5));
    let card = b.material(Material::new("cardboard", 0.45, [172, 132, 82], 20.0, 0.5));
    let hot = b.material(Material::new("hot pipe", 0.3, [150, 150, 150], 55.0, 3.0));
    let cold = b.material(Material::new("cold pipe", 0.3, [100, 122, 160], 12.0, 1.0));
    let radiator = b.material(Material::new("radiator", 0.6, [236, 236, 236], 45.0, 2.0));
    let lamp = b.material(Material::new("lamp", 0.7, [250, 248, 230], 35.0, 1.0));
    b.add(
        Shape::Rect(Rect::horizontal(0.0, 10.0, 0.0, 8.0, 0.0, true)),
        floor,
    );
    b.add(
        Shape::Rect(Rect::horizontal(0.0, 10.0, 0.0, 8.0, 3.0, false)),
        ceiling,
    );
    // South wall (y = 0, faces +y) with two recessed windows.
    let south = Facade {
        origin: Point3::new(0.0, 0.0, 0.0),
        yaw: 0.0,
        width: 10.0,
        height: 3.0,
        recess: 0.3,
        thickness: 0.1,
        openings: vec![
            Opening {
                x0: 2.0,
                x1: 4.0,
                z0: 0.9,
                z1: 2.2,
                door: false,
            },
            Opening {
                x0: 6.0,
                x1: 8.0,
                z0: 0.9,
                z1: 2.2,
                door: false,
            },
        ],
    };
    b.extend(south.parts(FacadeMaterials { wall, glass, door }));
    // West wall (x = 0, faces +x) with a recessed door, along −y from y = 8.
    let west = Facade {
        origin: Point3::new(0.0, 8.0, 0.0),
        yaw: -FRAC_PI_2,
        width: 8.0,
        height: 3.0,
        recess: 0.2,
        thickness: 0.1,
        openings: vec![Opening {
            x0: 1.0,
            x1: 2.0,
            z0: 0.0,
            z1: 2.1,
            door: true,
        }],
    };
    b.extend(west.parts(FacadeMaterials {
        wall,
        glass: wall,
        door,
    }));
    b.add(
        Shape::Cuboid(Cuboid::from_corners(
            Point3::new(10.0, -0.4, 0.0),
            Point3::new(10.2, 8.2, 3.0),
        )),
        wall,
    );
    b.add(
        Shape::Cuboid(Cuboid::from_corners(
            Point3::new(-0.4, 8.0, 0.0),
            Point3::new(10.2, 8.2, 3.0),
        )),
        wall,
    );
    for x0 in [2.1, 6.1] {
        b.add(
            Shape::Cuboid(Cuboid::from_corners(
                Point3::new(x0, 0.03, 0.2),
                Point3::new(x0 + 1.8, 0.13, 0.75),
            )),
            radiator,
        );
    }
    for (x, y, yaw) in [(2.5, 5.5, 0.0), (5.0, 5.5, 0.0), (8.0, 3.0, FRAC_PI_2)] {
        b.extend(composite::table(
            Point3::new(x, y, 0.0),
            yaw,
            (1.6, 0.8, 0.75),
            top,
            steel,
        ));
    }
    for x in [1.2, 2.2, 3.2, 6.5] {
        b.extend(composite::cabinet(
            Point3::new(x, 7.72, 0.0),
            PI,
            (0.9, 0.5, 1.9),
            cab,
            steel,
        ));
    }
    for (x, y, z, hx, hy, hz, yaw) in [
        (0.8, 2.5, 0.0, 0.3, 0.25, 0.25, 0.3),
        (1.1, 3.3, 0.0, 0.25, 0.25, 0.2, -0.2),
        (2.3, 5.4, 0.75, 0.2, 0.15, 0.12, 0.5),
        (5.3, 5.6, 0.75, 0.15, 0.15, 0.15, 0.0),
        (9.2, 6.8, 0.0, 0.35, 0.3, 0.4, 0.1),
    ] {
        b.add(
            Shape::Cuboid(Cuboid::yawed(
                Point3::new(x, y, z + hz),
                Vector3::new(hx, hy, hz),
                yaw,
            )),
            card,
        );
    }
    b.extend(composite::pipe(
        Point3::new(0.0, 7.6, 2.75),
        Point3::new(10.0, 7.6, 2.75),
        0.05,
        hot,
    ));
    b.extend(composite::pipe(
        Point3::new(0.0, 7.3, 2.8),
        Point3::new(10.0, 7.3, 2.8),
        0.04,
        cold,
    ));
    b.extend(composite::pipe(
        Point3::new(9.85, 7.85, 0.0),
        Point3::new(9.85, 7.85, 3.0),
        0.05,
        hot,
    ));
    b.add(
        Shape::Sphere(Sphere {
            center: Point3::new(5.0, 4.0, 2.55),
            radius: 0.2,
        }),
        lamp,
    );
    b.thermal(ThermalModel {
        wavelengths_m: [4.0, 5.0, 2.5],
        sun_direction: Vector3::new(0.0, 1.0, 0.3).normalize(),
        solar_gain_c: 1.0,
        phase_seed: 0x1AB,
    });
    let plant = b.material(
        Material::new("plant", 0.45, [60, 120, 60], 19.0, 0.5)
            .volumetric(super::materials::HEDGE_MEAN_FREE_PATH_M),
    );
    let clothes = b.material(Material::new("clothes", 0.35, [60, 60, 90], 27.0, 1.0));
    let skin = b.material(Material::new("skin", 0.45, [220, 180, 150], 33.0, 0.5));
    for (x, y, yaw) in [
        (2.0, 5.0, -FRAC_PI_2),
        (3.0, 6.0, FRAC_PI_2),
        (5.2, 4.9, -FRAC_PI_2),
        (7.4, 3.3, 0.0),
    ] {
        b.extend(clutter::chair(Point3::new(x, y, 0.0), yaw, top, steel));
    }
    for (x, y) in [(2.3, 5.7), (4.8, 5.6)] {
        b.add(
            Shape::Cuboid(Cuboid::yawed(
                Point3::new(x, y, 0.75 + 0.18),
                Vector3::new(0.03, 0.27, 0.17),
                0.1,
            )),
            card,
        );
    }
    b.add(
        Shape::Cylinder(crate::shape::Cylinder::vertical(
            Point3::new(9.3, 1.0, 0.0),
            0.2,
            0.45,
        )),
        card,
    );
    b.extend(clutter::bush(Point3::new(9.3, 1.0, 0.45), 0.45, plant));
    b.extend(clutter::wire(
        Point3::new(5.0, 4.0, 2.75),
        Point3::new(5.0, 4.0, 3.0),
        0.0,
        0.006,
        steel,
    ));
    let poses = vec![
        ScanPose::new(2.0, 2.0, 1.1, 10.0),
        ScanPose::new(5.0, 2.0, 1.1, 55.0),
        ScanPose::new(8.0, 1.6, 1.1, 100.0),
        ScanPose::new(8.8, 5.0, 1.1, 145.0),
        ScanPose::new(5.0, 3.8, 1.1, 190.0),
        ScanPose::new(2.0, 4.0, 1.1, 235.0),
        ScanPose::new(1.5, 6.6, 1.1, 280.0),
        ScanPose::new(6.5, 6.9, 1.1, 325.0),
    ];
    let movers = crowd::loiterers(
        (1.0, 9.0, 1.0, 7.0),
        0.0,
        2,
        poses.len(),
        0.3,
        0x1AB_BEE,
        clothes,
        skin,
    );
    let (scene, poses, movers) = Layout {
        builder: b,
        poses,
        movers,
    }
    .finish();
    let step = if quick { 1.2 } else { 0.3 };
    let mut scanner = TerrestrialScanner::riegl_vz400(step, step);
    scanner.model.min_range_m = 0.5;
    Recipe {
        name: "thermolab".into(),
        version: THERMOLAB_VERSION,
        quick,
        description: "simulated indoor lab (10 m x 8 m x 3 m) with tables, chairs, cabinets, boxes, pipes, a plant, people; VZ-400-like scanner, 8 poses".into(),
        scene,
        sensor: Sensor::Terrestrial(scanner),
        poses,
        movers,
        platform: Vec::new(),
        registration: RegistrationError::typical(),
    }
}
