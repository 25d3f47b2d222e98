//! The tabletop look-alike: a table with boxes seen by a depth camera.

use nalgebra::{Isometry3, Point3, Vector3};

use super::{Layout, Recipe};
use crate::dynamics::RegistrationError;
use crate::scene::{Material, SceneBuilder, ThermalModel};
use crate::sensor::{DepthCamera, ScanPose, Sensor};
use crate::shape::{Cuboid, Cylinder, Rect, Shape};

/// Version of [`tabletop`].
pub const TABLETOP_VERSION: u32 = 1;

/// **tabletop** (version [`TABLETOP_VERSION`]): a table 1.2 m × 1.6 m with two boxes, a mug and
/// a book in a room corner, seen by a Kinect v1-like depth camera ([`DepthCamera::kinect`])
/// 0.4 m above the table, pitched down 25°: 3 frames from a hand-held camera that drifts by
/// about half a centimetre and half a degree, all recorded at the first frame's pose (an
/// ensemble of consecutive frames without poses, like the PCL grabber sequence), about 0.27 M
/// points each, with the camera's disparity quantisation, noise, projector shadows and the
/// registered depth image's invalid border. Quick: 1 frame.
pub fn tabletop(quick: bool) -> Recipe {
    let mut b = SceneBuilder::new("tabletop");
    let floor = b.material(Material::new(
        "floor tiles",
        0.35,
        [150, 140, 130],
        21.0,
        0.5,
    ));
    let wall = b.material(Material::new(
        "wall paint",
        0.75,
        [230, 228, 220],
        21.5,
        0.5,
    ));
    let top = b.material(Material::new("table top", 0.45, [120, 90, 60], 22.0, 0.5));
    let steel = b.material(Material::new("steel", 0.35, [92, 92, 96], 21.0, 0.5));
    let card = b.material(Material::new("cardboard", 0.5, [172, 132, 82], 21.0, 0.5));
    let mug = b.material(Material::new("mug", 0.6, [240, 240, 235], 40.0, 2.0));
    let book = b.material(Material::new("book", 0.3, [40, 60, 120], 21.0, 0.3));
    b.add(
        Shape::Rect(Rect::horizontal(-1.0, 3.0, -2.0, 2.0, 0.0, true)),
        floor,
    );
    b.add(
        Shape::Cuboid(Cuboid::from_corners(
            Point3::new(1.9, -2.0, 0.0),
            Point3::new(2.0, 2.0, 2.6),
        )),
        wall,
    );
    b.add(
        Shape::Cuboid(Cuboid::from_corners(
            Point3::new(-1.0, -1.5, 0.0),
            Point3::new(1.9, -1.4, 2.6),
        )),
        wall,
    );
    b.extend(crate::composite::table(
        Point3::new(0.9, 0.0, 0.0),
        0.0,
        (1.2, 1.6, 0.75),
        top,
        steel,
    ));
    b.add(
        Shape::Cuboid(Cuboid::yawed(
            Point3::new(1.15, -0.12, 0.75 + 0.18),
            Vector3::new(0.16, 0.24, 0.18),
            0.05,
        )),
        card,
    );
    b.add(
        Shape::Cuboid(Cuboid::yawed(
            Point3::new(1.0, 0.33, 0.75 + 0.1),
            Vector3::new(0.13, 0.11, 0.1),
            -0.45,
        )),
        card,
    );
    b.add(
        Shape::Cylinder(Cylinder::vertical(
            Point3::new(0.72, -0.42, 0.75),
            0.04,
            0.1,
        )),
        mug,
    );
    b.add(
        Shape::Cuboid(Cuboid::yawed(
            Point3::new(0.65, 0.25, 0.75 + 0.015),
            Vector3::new(0.12, 0.09, 0.015),
            0.3,
        )),
        book,
    );
    b.thermal(ThermalModel {
        phase_seed: 0x7AB1E,
        ..ThermalModel::default()
    });
    let frames = if quick { 1 } else { 3 };
    // The camera drifts between the frames, and every frame is recorded at the first frame's
    // pose (the PCL sequence comes without poses). ICP of that sequence's frames 1 and 2
    // against frame 0 finds 7.6 mm and 0.84°, 12.3 mm and 1.2°; half of that (the same
    // directions) keeps its share of identical points across frames (22 %), which the full
    // motion would shift away, and its per-voxel planarity.
    let drift = [
        Isometry3::identity(),
        RegistrationError::offset([0.00128, 0.00124, 0.00335], [-0.306, 0.105, 0.273]),
        RegistrationError::offset([0.00253, 0.00175, 0.00531], [-0.41, -0.168, 0.408]),
    ];
    let first = ScanPose::tilted(0.0, 0.0, 1.15, 0.0, -25.0, 0.0);
    let poses: Vec<ScanPose> = drift[..frames]
        .iter()
        .map(|e| ScanPose {
            world_from_sensor: first.world_from_sensor * e.inverse(),
        })
        .collect();
    let (scene, poses, movers) = Layout {
        builder: b,
        poses,
        movers: Vec::new(),
    }
    .finish();
    Recipe {
        name: "tabletop".into(),
        version: TABLETOP_VERSION,
        quick,
        description: "simulated table with boxes in a room corner; Kinect v1-like depth camera, 3 frames from a drifting hand-held camera".into(),
        scene,
        sensor: Sensor::DepthCamera(DepthCamera::kinect()),
        poses,
        movers,
        platform: Vec::new(),
        registration: RegistrationError::Recorded(vec![Isometry3::identity(); frames]),
    }
}
