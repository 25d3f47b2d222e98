//! # mb-sim: scan simulator with exact ground truth
//!
//! Deterministic simulation of scan ensembles of scenes built from analytic primitives, with
//! the artefacts of real sensors, written in the 3DTK layout so that simulated and real data
//! take the same reading path.
//!
//! - [`shape`]: rectangles, oriented boxes, capped cylinders, spheres with exact closest-point,
//!   distance and ray queries, and rigid motions of them.
//! - [`composite`], [`clutter`]: façades with recessed windows, doors, sills and drainpipes, an
//!   arcade, lamp posts, benches, a column monument, tables, chairs, cabinets, pipes, cars,
//!   people, bicycles, bollards, bins, railings, overhead cables, café furniture, signs; trees
//!   with several crown blobs, hedges and bushes.
//! - [`scene`]: [`Scene`] with a bounding-volume hierarchy (median split, ≤ 4 primitives per leaf)
//!   for ray casting and branch-and-bound nearest-surface queries; [`Scene::distance`],
//!   [`Scene::closest_point`] and [`Scene::ground_truth_mesh`] are the ground truth. Materials
//!   may be volumetric scatterers (foliage).
//! - [`sensor`]: scan patterns: a rotating-head terrestrial scanner (Riegl VZ-400-like), a SICK
//!   LMS nodded on a tilt unit (3DTK's Kurt3D robot), spinning multi-beam LiDARs (HDL-32E,
//!   HDL-64E) over a field of view, a structured-light depth camera (Kinect v1).
//! - [`model`]: what a ray measures ([`MeasurementModel`]): range- and reflectance-dependent
//!   detection, range- and incidence-dependent noise, mixed pixels at depth edges, spurious
//!   returns, no-echo readings at the maximum range, range resolution; per sensor class.
//! - [`dynamics`]: people and cars that move between the scans, the sensor's own platform, and
//!   the registration error of the recorded poses.
//! - [`simulate`]: the two-pass simulation of one scan ([`SimScan`], each point labelled with
//!   its [`ReturnKind`]).
//! - [`dtk`]: `uos_rrgbt` writer (`x y z reflectance r g b temperature`, cm, left-handed y-up,
//!   points in the scan frame, `scanNNN.pose` with `R = Rx·Ry·Rz`).
//! - [`recipes`]: versioned look-alikes `thermogauss`, `thermolab`, `lidar-street`,
//!   `tabletop`, and their calibration profiles ([`calibration_profile`]: a recipe's scene and
//!   sensor model at the acquisition profile of a real cloud of its sensor class).
//!
//! **Algorithm.** Ray casting (one primary ray per shot, the first interaction only) through a
//! BVH (Wald, "On fast construction of SAH-based bounding volume hierarchies", 2007, here with
//! the simpler median split). Foliage scatters a ray after an exponentially distributed free
//! path (Beer–Lambert attenuation) or lets it through. The measurement model follows the
//! radar equation for detection (echo power ∝ ρ·cos θ / r²), a beam-footprint term for the
//! incidence-dependent noise, the axial noise model of Nguyen, Izadi and Lovell (3DIMPVT 2012)
//! and disparity quantisation for the depth camera. Every ray draws from its own generator
//! seeded by `(seed, scan, line, ray)` ([`simulate::ray_seed`]), so the output is bit-identical
//! for every rayon thread count. Only returns from static opaque surfaces
//! ([`ReturnKind::Surface`]) are ground truth.
//!
//! **How it differs from its neighbours.** `mb_core::synth` samples surfaces directly (no
//! sensor, no occlusion); this crate models the sensor and the scene's disorder: occlusion,
//! angular sampling, dropout, noise, edges, vegetation, clutter, motion and pose error, the
//! scan-order structure the meshers see in real data. It does not depend on `mb-io`;
//! `mb-datasets` reads the written folders back with the 3DTK reader and holds which real cloud
//! each look-alike is calibrated against.
//!
//! **Performance** (2-core shared VM under a load average of 10–11, release): the thermogauss
//! recipe — 3 scans of 2.04 M rays, 3.61 M points in all — simulates *and* writes (176 MB of
//! text) in 17.8 s wall, 4.9 s of user CPU (median of 3):
//! `cargo run --release -p mb-sim --example generate -- thermogauss /tmp/tg` (prints the time;
//! `MB_SIM_KINDS=1` also counts the points of each kind).
//!
//! **Caveats.** A multi-beam sweep is taken at one pose (no motion distortion within a
//! revolution). Faces shared by touching primitives count as surface for [`Scene::distance`]
//! (they are inside solids, where no measured point lies). The ground-truth mesh approximates
//! curved surfaces with polygons; use the exact distance for metrics. Foliage's ground truth is
//! its envelope (the crown blobs). Reflectance is a unitless `[0, 1]` value, not Riegl's dB
//! scale. The depth camera's noise is independent per pixel (a real one's is correlated over
//! its matching window).
//!
//! ```
//! use mb_sim::{SceneBuilder, Material, ReturnKind, shape::{Shape, Cuboid, Rect}, sensor::*};
//! use nalgebra::Point3;
//!
//! let mut b = SceneBuilder::new("demo");
//! let grey = b.material(Material::new("grey", 0.5, [128, 128, 128], 15.0, 1.0));
//! b.add(Shape::Rect(Rect::horizontal(-20.0, 20.0, -20.0, 20.0, 0.0, true)), grey);
//! b.add(Shape::Cuboid(Cuboid::from_corners(Point3::new(3.0, -1.0, 0.0), Point3::new(5.0, 1.0, 2.0))), grey);
//! let scene = b.build();
//! let sensor = Sensor::Terrestrial(TerrestrialScanner::riegl_vz400(2.0, 2.0));
//! let pose = ScanPose::new(0.0, 0.0, 1.5, 30.0);
//! let scan = mb_sim::simulate_scan(&scene, &sensor, &pose, 0, 42);
//! assert!(scan.len() > 1000);
//! // The noise-free point of every surface return lies exactly on the scene's surface.
//! for (p, kind) in scan.true_points_in_world.iter().zip(&scan.kind) {
//!     if *kind == ReturnKind::Surface {
//!         assert!(scene.distance(p) < 1e-9);
//!     }
//! }
//! // No foliage, nothing moving: no vegetation or moving returns.
//! assert_eq!(scan.count(ReturnKind::Vegetation) + scan.count(ReturnKind::Moving), 0);
//! // Same seed, same scan.
//! assert_eq!(scan, mb_sim::simulate_scan(&scene, &sensor, &pose, 0, 42));
//! ```

pub mod clutter;
pub mod composite;
pub mod dtk;
pub mod dynamics;
pub mod model;
pub mod recipes;
pub mod scene;
pub mod sensor;
pub mod shape;
pub mod simulate;

use std::path::PathBuf;

pub use dynamics::{Mover, RegistrationError};
pub use model::MeasurementModel;
pub use recipes::{calibration_profile, recipe, Recipe, CALIBRATION_PROFILES, RECIPE_NAMES};
pub use scene::{
    Closest, Material, MaterialId, Primitive, Scene, SceneBuilder, SceneHit, ThermalModel,
};
pub use sensor::{DepthCamera, MultiBeamLidar, ScanPose, Sensor, TerrestrialScanner};
pub use shape::{Ray, Shape};
pub use simulate::{simulate_scan, ReturnKind, SimScan};

/// Errors of the simulator.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// Writing an output file failed.
    #[error(
        "cannot write {path}: {source} (check that the folder is writable and the disk has space)"
    )]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// No built-in recipe of that name.
    #[error(
        "unknown simulation recipe `{0}`; known recipes: thermogauss, thermolab, lidar-street, tabletop"
    )]
    UnknownRecipe(String),
}
