//! Built-in look-alikes of the evaluation data: `thermogauss`, `thermolab`, `lidar-street`.
//!
//! A recipe fixes the scene, the sensor and the poses; its `version` changes whenever any of
//! them (or the simulation's random draws) changes, so cached data can be checked against it.
//! The measurement seed only drives noise and dropout; the scene (and hence the ground truth) is
//! the same for every seed.

use std::f64::consts::{FRAC_PI_2, PI};
use std::path::Path;

use nalgebra::{Point3, Vector3};

use crate::composite::{self, Facade, FacadeMaterials, Opening};
use crate::dtk;
use crate::scene::{Material, Scene, SceneBuilder, ThermalModel};
use crate::sensor::{self, MultiBeamLidar, ScanPose, Sensor, SimScan, TerrestrialScanner};
use crate::shape::{Cuboid, Rect, Shape, Sphere};
use crate::SimError;

/// Names of the built-in recipes.
pub const RECIPE_NAMES: [&str; 3] = ["thermogauss", "thermolab", "lidar-street"];

/// A reproducible simulation: scene, sensor, poses, version.
#[derive(Debug, Clone)]
pub struct Recipe {
    /// Recipe name (= dataset name).
    pub name: String,
    /// Recipe version; bump on any change of scene, sensor, poses or random draws.
    pub version: u32,
    /// The reduced (quick) variant: lower angular resolution and/or fewer scans.
    pub quick: bool,
    /// One line for reports.
    pub description: String,
    /// The scene (the exact ground truth).
    pub scene: Scene,
    /// The sensor.
    pub sensor: Sensor,
    /// One pose per scan.
    pub poses: Vec<ScanPose>,
}

/// What [`Recipe::write_3dtk`] produced.
#[derive(Debug, Clone, Default)]
pub struct WriteSummary {
    /// Points written per scan.
    pub points_per_scan: Vec<usize>,
    /// Bytes written.
    pub bytes: u64,
    /// A deterministic, evenly strided subset of the noise-free hit points (world frame): the
    /// observed true surface.
    pub truth_samples: Vec<Point3<f64>>,
}

impl Recipe {
    /// Simulate scan `i` (`None` when out of range).
    pub fn simulate_scan(&self, i: usize, seed: u64) -> Option<SimScan> {
        self.poses
            .get(i)
            .map(|p| sensor::simulate_scan(&self.scene, &self.sensor, p, i, seed))
    }

    /// Simulate every scan (all in memory; for large recipes prefer [`Recipe::write_3dtk`]).
    pub fn simulate(&self, seed: u64) -> Vec<SimScan> {
        (0..self.poses.len())
            .filter_map(|i| self.simulate_scan(i, seed))
            .collect()
    }

    /// Simulate scan by scan and write each to `dir` in the 3DTK layout, keeping at most
    /// `truth_limit` noise-free hit points over all scans. `progress(done, total)` is called
    /// after each scan.
    pub fn write_3dtk(
        &self,
        dir: &Path,
        seed: u64,
        truth_limit: usize,
        progress: &dyn Fn(usize, usize),
    ) -> Result<WriteSummary, SimError> {
        let mut out = WriteSummary::default();
        let n = self.poses.len();
        let per_scan = truth_limit / n.max(1);
        for i in 0..n {
            let Some(scan) = self.simulate_scan(i, seed) else {
                continue;
            };
            let (_, bytes) = dtk::write_scan(dir, &scan)?;
            out.bytes += bytes;
            out.points_per_scan.push(scan.len());
            if per_scan > 0 && !scan.is_empty() {
                let stride = scan.len().div_ceil(per_scan).max(1);
                out.truth_samples
                    .extend(scan.true_points_in_world.iter().step_by(stride).copied());
            }
            progress(i + 1, n);
        }
        Ok(out)
    }
}

/// A recipe by name (`None` for an unknown name).
pub fn recipe(name: &str, quick: bool) -> Option<Recipe> {
    match name {
        "thermogauss" => Some(thermogauss(quick)),
        "thermolab" => Some(thermolab(quick)),
        "lidar-street" => Some(lidar_street(quick)),
        _ => None,
    }
}

/// Current version of a recipe by name.
pub fn recipe_version(name: &str) -> Option<u32> {
    match name {
        "thermogauss" => Some(THERMOGAUSS_VERSION),
        "thermolab" => Some(THERMOLAB_VERSION),
        "lidar-street" => Some(LIDAR_STREET_VERSION),
        _ => None,
    }
}

/// Version of [`thermogauss`].
pub const THERMOGAUSS_VERSION: u32 = 1;
/// Version of [`thermolab`].
pub const THERMOLAB_VERSION: u32 = 1;
/// Version of [`lidar_street`].
pub const LIDAR_STREET_VERSION: u32 = 1;

struct Outdoor {
    ground: u16,
    plaster: u16,
    brick: u16,
    glass: u16,
    door: u16,
    stone: u16,
    bronze: u16,
    pole: u16,
    lantern: u16,
    wood: u16,
    bark: u16,
    leaves: u16,
}

fn outdoor_materials(b: &mut SceneBuilder) -> Outdoor {
    Outdoor {
        ground: b.material(Material::new("paving", 0.3, [105, 100, 98], 17.0, 3.0)),
        plaster: b.material(Material::new("plaster", 0.65, [214, 202, 180], 12.0, 2.0)),
        brick: b.material(Material::new("brick", 0.45, [160, 78, 56], 13.0, 2.0)),
        glass: b.material(Material::new("glass", 0.08, [70, 90, 110], 8.0, 1.0)),
        door: b.material(Material::new("wood door", 0.35, [105, 64, 34], 11.0, 1.0)),
        stone: b.material(Material::new("sandstone", 0.55, [190, 180, 160], 14.0, 1.5)),
        bronze: b.material(Material::new("bronze", 0.3, [120, 95, 45], 16.0, 2.0)),
        pole: b.material(Material::new("painted steel", 0.4, [55, 60, 58], 15.0, 1.0)),
        lantern: b.material(Material::new("lantern", 0.7, [240, 238, 220], 24.0, 1.0)),
        wood: b.material(Material::new("bench wood", 0.4, [140, 100, 62], 16.0, 1.0)),
        bark: b.material(Material::new("bark", 0.3, [84, 62, 44], 12.0, 1.0)),
        leaves: b.material(Material::new("leaves", 0.5, [62, 118, 50], 10.0, 1.5)),
    }
}

/// A building of `width` at `origin` with direction `yaw`: `floors` storeys, doors at slots.
fn building(
    origin: (f64, f64),
    yaw: f64,
    width: f64,
    floors: usize,
    wall: u16,
    m: &Outdoor,
    doors: &[usize],
) -> Vec<(Shape, u16)> {
    Facade::regular(
        Point3::new(origin.0, origin.1, 0.0),
        yaw,
        width,
        floors,
        3.4,
        3.2,
        (1.3, 1.7, 0.9),
        (1.4, 2.5),
        doors,
    )
    .parts(FacadeMaterials {
        wall,
        glass: m.glass,
        door: m.door,
    })
}

/// **thermogauss** look-alike (version [`THERMOGAUSS_VERSION`]): an urban square of 80 m × 60 m
/// (x ∈ [−40, 40], y ∈ [−30, 30]) framed by façades with recessed windows and doors on four
/// sides (a street gap in the south), a column monument, lamp posts, benches and trees, scanned
/// by a VZ-400-like scanner from 3 poses at 0.133°×0.133° (≈1.2 M points per scan). Quick: 0.532°
/// steps (≈1/16 of the points).
pub fn thermogauss(quick: bool) -> Recipe {
    let mut b = SceneBuilder::new("thermogauss");
    let m = outdoor_materials(&mut b);
    b.add(
        Shape::Rect(Rect::horizontal(-70.0, 70.0, -60.0, 60.0, 0.0, true)),
        m.ground,
    );
    // North side (front faces −y): along −x from x = 40.
    b.extend(building((40.0, 30.0), PI, 26.0, 4, m.plaster, &m, &[3]));
    b.extend(building((14.0, 30.0), PI, 28.0, 5, m.brick, &m, &[2, 6]));
    b.extend(building((-14.0, 30.0), PI, 26.0, 4, m.plaster, &m, &[4]));
    // West side (front faces +x): along −y from y = 30.
    b.extend(building(
        (-40.0, 30.0),
        -FRAC_PI_2,
        32.0,
        5,
        m.plaster,
        &m,
        &[5],
    ));
    b.extend(building(
        (-40.0, -2.0),
        -FRAC_PI_2,
        28.0,
        3,
        m.brick,
        &m,
        &[2],
    ));
    // East side (front faces −x): along +y from y = −30.
    b.extend(building(
        (40.0, -30.0),
        FRAC_PI_2,
        30.0,
        4,
        m.brick,
        &m,
        &[4],
    ));
    b.extend(building(
        (40.0, 0.0),
        FRAC_PI_2,
        30.0,
        6,
        m.plaster,
        &m,
        &[3, 6],
    ));
    // South side (front faces +y): along +x, with a street gap x ∈ [−10, 15].
    b.extend(building((-40.0, -30.0), 0.0, 30.0, 4, m.plaster, &m, &[5]));
    b.extend(building((15.0, -30.0), 0.0, 25.0, 5, m.brick, &m, &[2]));
    b.extend(composite::column_monument(
        Point3::new(4.0, 3.0, 0.0),
        9.0,
        m.stone,
        m.bronze,
    ));
    for (x, y) in [
        (-26.0, -18.0),
        (-26.0, 18.0),
        (26.0, -18.0),
        (26.0, 18.0),
        (-8.0, -22.0),
        (10.0, 22.0),
        (-10.0, 22.0),
        (12.0, -22.0),
    ] {
        b.extend(composite::lamp_post(
            Point3::new(x, y, 0.0),
            4.5,
            m.pole,
            m.lantern,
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
    for (x, y) in [(-24.0, 0.0), (24.0, 6.0), (-12.0, -18.0), (20.0, -20.0)] {
        b.extend(composite::tree(
            Point3::new(x, y, 0.0),
            3.0,
            2.2,
            m.bark,
            m.leaves,
        ));
    }
    b.thermal(ThermalModel {
        phase_seed: 0x7E57_6A55,
        ..ThermalModel::default()
    });
    let step = if quick { 0.532 } else { 0.133 };
    Recipe {
        name: "thermogauss".into(),
        version: THERMOGAUSS_VERSION,
        quick,
        description: "simulated urban square (80 m x 60 m) with facades, monument, lamp posts, benches; Riegl VZ-400-like scanner, 3 poses".into(),
        scene: b.build(),
        sensor: Sensor::Terrestrial(TerrestrialScanner::riegl_vz400(step, step)),
        poses: vec![
            ScanPose::new(-14.0, -6.0, 1.6, 30.0),
            ScanPose::new(16.0, 2.0, 1.6, 160.0),
            ScanPose::new(-2.0, 18.0, 1.6, -95.0),
        ],
    }
}

/// **thermolab** look-alike (version [`THERMOLAB_VERSION`]): an indoor lab of 10 m × 8 m × 3 m
/// (x ∈ [0, 10], y ∈ [0, 8]) with walls (two recessed windows with a radiator below, a recessed
/// door), floor, ceiling, tables, cabinets, boxes, hot and cold pipes and a hanging lamp, scanned
/// from 8 poses at 0.3° (≈0.4 M points per scan; minimum range 0.5 m). Quick: 1.2° steps.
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
    let step = if quick { 1.2 } else { 0.3 };
    let mut scanner = TerrestrialScanner::riegl_vz400(step, step);
    scanner.range.min_range_m = 0.5;
    Recipe {
        name: "thermolab".into(),
        version: THERMOLAB_VERSION,
        quick,
        description: "simulated indoor lab (10 m x 8 m x 3 m) with tables, cabinets, boxes, pipes; VZ-400-like scanner, 8 poses".into(),
        scene: b.build(),
        sensor: Sensor::Terrestrial(scanner),
        poses: vec![
            ScanPose::new(2.0, 2.0, 1.1, 10.0),
            ScanPose::new(5.0, 2.0, 1.1, 55.0),
            ScanPose::new(8.0, 1.6, 1.1, 100.0),
            ScanPose::new(8.8, 5.0, 1.1, 145.0),
            ScanPose::new(5.0, 3.8, 1.1, 190.0),
            ScanPose::new(2.0, 4.0, 1.1, 235.0),
            ScanPose::new(1.5, 6.6, 1.1, 280.0),
            ScanPose::new(6.5, 6.9, 1.1, 325.0),
        ],
    }
}

/// **lidar-street** (version [`LIDAR_STREET_VERSION`]): a 150 m street (road y ∈ [−5, 5],
/// raised sidewalks, façades on both sides at y = ±9, lamp posts, trees, parked cars, benches)
/// driven by a 32-beam LiDAR at 1.9 m with a lane change: 120 scans 1 m apart at 0.3° azimuth
/// (≈35 k points each). Quick: 30 scans 4 m apart at 0.6°.
pub fn lidar_street(quick: bool) -> Recipe {
    let mut b = SceneBuilder::new("lidar-street");
    let m = outdoor_materials(&mut b);
    let asphalt = b.material(Material::new("asphalt", 0.15, [60, 60, 64], 19.0, 2.0));
    let car_paint = b.material(Material::new("car paint", 0.5, [150, 30, 30], 16.0, 2.0));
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
        b.extend(building(
            (x, 9.0),
            PI,
            *w,
            3 + i % 3,
            wall,
            &m,
            &[1 + i % 4],
        ));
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
            &m,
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
        b.extend(composite::tree(
            Point3::new(x + 5.0, 7.6, 0.15),
            2.8,
            1.8,
            m.bark,
            m.leaves,
        ));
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
    Recipe {
        name: "lidar-street".into(),
        version: LIDAR_STREET_VERSION,
        quick,
        description: "simulated street (150 m) with facades, lamp posts, trees, cars; 32-beam spinning LiDAR on a vehicle".into(),
        scene: b.build(),
        sensor: Sensor::MultiBeam(MultiBeamLidar::hdl32(step)),
        poses,
    }
}
