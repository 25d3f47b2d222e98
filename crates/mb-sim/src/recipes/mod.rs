//! Built-in look-alikes of the evaluation data and their calibration profiles.
//!
//! A recipe fixes the scene, the sensor, the true poses, what moves between the scans and the
//! registration error of the recorded poses; its `version` changes whenever any of them (or the
//! simulation's random draws) changes, so cached data can be checked against it. The
//! measurement seed drives noise, dropout, scattering and the pose error; the scene (and hence
//! the ground truth) is the same for every seed.
//!
//! The world frame of every recipe is the sensor frame of its first scan, as in real data
//! (3DTK's `scan000.pose` is the identity, a LiDAR sweep and a depth frame come in the sensor's
//! frame), so walls are not aligned with the voxel grid unless the sensor was.
//!
//! A **calibration profile** ([`calibration_profile`]) simulates a recipe's scene and sensor
//! model at the acquisition profile of a real cloud (its scanner's angular steps, range,
//! height, number of scans), so that the two can be compared statistic by statistic.

mod crowd;
mod lidar_street;
mod materials;
mod tabletop;
mod thermogauss;
mod thermolab;

use std::path::Path;

use mb_core::{Ensemble, Scan};
use nalgebra::{Isometry3, Point3};

use crate::dtk;
use crate::dynamics::{dynamic_scene, Mover, RegistrationError};
use crate::scene::{MaterialId, Scene, SceneBuilder};
use crate::sensor::{ScanPose, Sensor};
use crate::shape::Shape;
use crate::simulate::{simulate, DynamicObjects, ReturnKind, ScanSetup, SimScan};
use crate::SimError;

pub use lidar_street::{lidar_street, lidar_street_kitti, LIDAR_STREET_VERSION};
pub use tabletop::{tabletop, TABLETOP_VERSION};
pub use thermogauss::{thermogauss, thermogauss_3dtk, THERMOGAUSS_VERSION};
pub use thermolab::{thermolab, THERMOLAB_VERSION};

/// Names of the built-in recipes.
pub const RECIPE_NAMES: [&str; 4] = ["thermogauss", "thermolab", "lidar-street", "tabletop"];

/// `(recipe, profile)`: every calibration profile of [`calibration_profile`].
pub const CALIBRATION_PROFILES: [(&str, &str); 3] = [
    ("thermogauss", "3dtk-sample"),
    ("lidar-street", "kitti"),
    ("tabletop", "kinect"),
];

/// A reproducible simulation.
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
    /// The static scene (the exact ground truth), world frame.
    pub scene: Scene,
    /// The sensor.
    pub sensor: Sensor,
    /// The true pose of each scan.
    pub poses: Vec<ScanPose>,
    /// Objects that move between scans.
    pub movers: Vec<Mover>,
    /// Parts of the sensor's platform (in the sensor frame) that it sees in every scan.
    pub platform: Vec<(Shape, MaterialId)>,
    /// Error of the recorded poses.
    pub registration: RegistrationError,
}

/// What [`Recipe::write_3dtk`] produced.
#[derive(Debug, Clone, Default)]
pub struct WriteSummary {
    /// Points written per scan.
    pub points_per_scan: Vec<usize>,
    /// Bytes written.
    pub bytes: u64,
    /// A deterministic, evenly strided subset of the noise-free hit points on static opaque
    /// surfaces (world frame): the observed true surface.
    pub truth_samples: Vec<Point3<f64>>,
}

impl Recipe {
    /// Simulate scan `i` (`None` when out of range).
    pub fn simulate_scan(&self, i: usize, seed: u64) -> Option<SimScan> {
        let pose = self.poses.get(i)?;
        let dynamic = dynamic_scene(
            &self.scene.materials,
            &self.movers,
            &self.platform,
            &pose.world_from_sensor,
            i,
        );
        Some(simulate(&ScanSetup {
            scene: &self.scene,
            dynamic: dynamic.as_ref().map(|(scene, movers)| DynamicObjects {
                scene,
                movers: *movers,
            }),
            sensor: &self.sensor,
            true_pose: *pose,
            recorded_pose: self.registration.recorded(&pose.world_from_sensor, i, seed),
            index: i,
            seed,
        }))
    }

    /// Simulate every scan (all in memory; for large recipes prefer [`Recipe::write_3dtk`]).
    pub fn simulate(&self, seed: u64) -> Vec<SimScan> {
        (0..self.poses.len())
            .filter_map(|i| self.simulate_scan(i, seed))
            .collect()
    }

    /// The simulated ensemble in memory, as a reader would return it (recorded poses).
    pub fn ensemble(&self, seed: u64) -> Ensemble {
        Ensemble {
            scans: self
                .simulate(seed)
                .iter()
                .map(SimScan::to_scan)
                .collect::<Vec<Scan>>(),
            ..Ensemble::default()
        }
    }

    /// Simulate scan by scan and write each to `dir` in the 3DTK layout, keeping at most
    /// `truth_limit` noise-free static-surface points over all scans. `progress(done, total)` is
    /// called after each scan.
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
            let surface: Vec<Point3<f64>> = scan
                .true_points_in_world
                .iter()
                .zip(&scan.kind)
                .filter(|(_, k)| **k == ReturnKind::Surface)
                .map(|(p, _)| *p)
                .collect();
            if per_scan > 0 && !surface.is_empty() {
                let stride = surface.len().div_ceil(per_scan).max(1);
                out.truth_samples
                    .extend(surface.iter().step_by(stride).copied());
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
        "tabletop" => Some(tabletop(quick)),
        _ => None,
    }
}

/// Current version of a recipe by name.
pub fn recipe_version(name: &str) -> Option<u32> {
    match name {
        "thermogauss" => Some(THERMOGAUSS_VERSION),
        "thermolab" => Some(THERMOLAB_VERSION),
        "lidar-street" => Some(LIDAR_STREET_VERSION),
        "tabletop" => Some(TABLETOP_VERSION),
        _ => None,
    }
}

/// The recipe's scene and sensor model at the acquisition profile of a real cloud (see
/// [`CALIBRATION_PROFILES`]); `None` for an unknown pair. The result carries the recipe's
/// version.
pub fn calibration_profile(recipe: &str, profile: &str) -> Option<Recipe> {
    match (recipe, profile) {
        ("thermogauss", "3dtk-sample") => Some(thermogauss_3dtk()),
        ("lidar-street", "kitti") => Some(lidar_street_kitti()),
        ("tabletop", "kinect") => Some(tabletop(false)),
        _ => None,
    }
}

/// A scene under construction with its poses and movers in the scene's own coordinates.
struct Layout {
    builder: SceneBuilder,
    poses: Vec<ScanPose>,
    movers: Vec<Mover>,
}

impl Layout {
    /// Scene, true poses and movers in the world frame, which is the first scan's sensor frame.
    fn finish(mut self) -> (Scene, Vec<ScanPose>, Vec<Mover>) {
        let to_world = self
            .poses
            .first()
            .map_or_else(Isometry3::identity, |p| p.world_from_sensor.inverse());
        self.builder.transform(&to_world);
        let back = to_world.inverse();
        let poses = self
            .poses
            .iter()
            .map(|p| p.expressed_in(&to_world))
            .collect();
        let movers = self
            .movers
            .into_iter()
            .map(|m| Mover {
                parts: m
                    .parts
                    .iter()
                    .map(|(s, mat)| (s.transformed(&to_world), *mat))
                    .collect(),
                placements: m
                    .placements
                    .iter()
                    .map(|p| p.map(|p| to_world * p * back))
                    .collect(),
            })
            .collect();
        (self.builder.build(), poses, movers)
    }
}
