//! # mb-sim: scan simulator with exact ground truth
//!
//! Deterministic simulation of laser-scan ensembles of scenes built from analytic primitives,
//! written in the 3DTK layout so that simulated and real data take the same reading path.
//!
//! - [`shape`]: rectangles, oriented boxes, capped cylinders, spheres with exact closest-point,
//!   distance and ray queries.
//! - [`composite`]: façades with recessed windows and doors, lamp posts, benches, a column
//!   monument, tables, cabinets, pipes, trees, cars.
//! - [`scene`]: [`Scene`] with a bounding-volume hierarchy (median split, ≤ 4 primitives per leaf)
//!   for ray casting and branch-and-bound nearest-surface queries; [`Scene::distance`],
//!   [`Scene::closest_point`] and [`Scene::ground_truth_mesh`] are the ground truth.
//! - [`sensor`]: a terrestrial scanner like the Riegl VZ-400 (360° × 100°, configurable steps,
//!   3 mm range noise, max range, grazing-angle dropout) and a spinning 32-beam LiDAR moved along
//!   a [`sensor::trajectory`]; per-point reflectance (albedo · cos incidence), colour and
//!   temperature (a smooth per-surface field) and the noise-free hit of every ray.
//! - [`dtk`]: `uos_rrgbt` writer (`x y z reflectance r g b temperature`, cm, left-handed y-up,
//!   points in the scan frame, `scanNNN.pose` with `R = Rx·Ry·Rz`).
//! - [`recipes`]: versioned look-alikes `thermogauss`, `thermolab`, `lidar-street`.
//!
//! **Algorithm.** Whitted-style ray casting (one primary ray per laser shot, no multiple
//! returns) through a BVH (Wald, "On fast construction of SAH-based bounding volume
//! hierarchies", 2007, here with the simpler median split); range noise Gaussian along the ray;
//! dropout probability rising quadratically between two incidence angles. Each azimuth line has
//! its own random stream seeded from `(seed, scan, line)` ([`sensor::stream_seed`]), so the
//! output is bit-identical for every rayon thread count.
//!
//! **How it differs from its neighbours.** `mb_core::synth` samples surfaces directly (no
//! sensor, no occlusion); this crate models the sensor: occlusion, angular sampling, range
//! noise, dropouts and the scan-order structure the meshers see in real data. It does not depend
//! on `mb-io`; `mb-datasets` reads the written folders back with the 3DTK reader.
//!
//! **Performance** (2-core shared VM, release, medians of this machine's noisy runs): the
//! thermogauss recipe — 3 scans of ≈1.9 M rays, 3.59 M points in all — generates *and* writes
//! (175 MB of text) in 5.3–5.6 s:
//! `cargo run --release -p mb-sim --example generate -- thermogauss /tmp/tg` (prints the time).
//! Ray casting runs at ≈2.1 M rays/s on 2 threads; exact distance queries through the BVH at
//! ≈1.1 M/s for points anywhere in the square, ≈9× the linear scan over its 593 primitives
//! (`cargo bench -p mb-sim --bench raycast -- --warm-up-time 1 --measurement-time 3`).
//!
//! **Caveats.** Scanners are levelled (poses are position + yaw). The LiDAR scan is taken at one
//! pose (no motion distortion within a revolution). Faces shared by touching primitives count as
//! surface for [`Scene::distance`] (they are inside solids, where no measured point lies). The
//! ground-truth mesh approximates curved surfaces with polygons; use the exact distance for
//! metrics. Reflectance is a unitless `[0, 1]` value, not Riegl's dB scale.
//!
//! ```
//! use mb_sim::{SceneBuilder, Material, shape::{Shape, Cuboid, Rect}, sensor::*};
//! use nalgebra::Point3;
//!
//! let mut b = SceneBuilder::new("demo");
//! let grey = b.material(Material::new("grey", 0.5, [128, 128, 128], 15.0, 1.0));
//! b.add(Shape::Rect(Rect::horizontal(-20.0, 20.0, -20.0, 20.0, 0.0, true)), grey);
//! b.add(Shape::Cuboid(Cuboid::from_corners(Point3::new(3.0, -1.0, 0.0), Point3::new(5.0, 1.0, 2.0))), grey);
//! let scene = b.build();
//! let sensor = Sensor::Terrestrial(TerrestrialScanner::riegl_vz400(2.0, 2.0));
//! let scan = simulate_scan(&scene, &sensor, &ScanPose::new(0.0, 0.0, 1.5, 30.0), 0, 42);
//! assert!(scan.len() > 1000);
//! // Every noise-free hit lies exactly on the scene's surface.
//! assert!(scan.true_points_in_world.iter().all(|p| scene.distance(p) < 1e-9));
//! // Same seed, same scan.
//! assert_eq!(scan, simulate_scan(&scene, &sensor, &ScanPose::new(0.0, 0.0, 1.5, 30.0), 0, 42));
//! ```

pub mod composite;
pub mod dtk;
pub mod recipes;
pub mod scene;
pub mod sensor;
pub mod shape;

use std::path::PathBuf;

pub use recipes::{recipe, Recipe, RECIPE_NAMES};
pub use scene::{
    Closest, Material, MaterialId, Primitive, Scene, SceneBuilder, SceneHit, ThermalModel,
};
pub use sensor::{simulate_scan, MultiBeamLidar, ScanPose, Sensor, SimScan, TerrestrialScanner};
pub use shape::{Ray, Shape};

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
        "unknown simulation recipe `{0}`; known recipes: thermogauss, thermolab, lidar-street"
    )]
    UnknownRecipe(String),
}
