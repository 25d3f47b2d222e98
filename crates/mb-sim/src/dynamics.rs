//! What changes between the scans of an ensemble: objects that move (people, cars), the
//! sensor's own platform, and the error of the recorded scan poses.
//!
//! None of it is ground truth: the static [`crate::Scene`] is. Returns from movers and from the
//! platform are labelled as such ([`crate::simulate::ReturnKind`]) and never enter the truth
//! samples.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use crate::scene::{Material, MaterialId, Scene, SceneBuilder};
use crate::shape::Shape;

/// An object that is somewhere else in every scan (or absent).
#[derive(Debug, Clone, PartialEq)]
pub struct Mover {
    /// Its parts at the reference position (world frame).
    pub parts: Vec<(Shape, MaterialId)>,
    /// Per scan: the motion applied to the parts, `None` when it is not there. Scans beyond the
    /// list repeat it cyclically.
    pub placements: Vec<Option<Isometry3<f64>>>,
}

impl Mover {
    /// A mover shifted by `offsets[i]` in scan `i` (no rotation).
    pub fn shifted(parts: Vec<(Shape, MaterialId)>, offsets: &[Vector3<f64>]) -> Self {
        Self {
            parts,
            placements: offsets
                .iter()
                .map(|v| {
                    Some(Isometry3::from_parts(
                        Translation3::from(*v),
                        UnitQuaternion::identity(),
                    ))
                })
                .collect(),
        }
    }

    /// Where it is in scan `scan`.
    pub fn placement(&self, scan: usize) -> Option<Isometry3<f64>> {
        if self.placements.is_empty() {
            return None;
        }
        self.placements[scan % self.placements.len()]
    }
}

/// Error of the recorded scan poses against the true ones. The first scan defines the world
/// frame and is never perturbed by [`RegistrationError::Random`].
#[derive(Debug, Clone, PartialEq, Default)]
pub enum RegistrationError {
    /// The recorded poses are the true ones.
    #[default]
    Exact,
    /// Independent Gaussian error per scan after the first, applied in the sensor frame.
    Random {
        /// Standard deviation of each translation component (metres).
        translation_sigma_m: f64,
        /// Standard deviation of each rotation component (degrees, a rotation vector).
        rotation_sigma_deg: f64,
    },
    /// Given errors, one per scan (scans beyond the list are exact), applied in the world
    /// frame: `recorded = error · true`. E.g. a real ensemble's pose errors measured by ICP.
    Measured(Vec<Isometry3<f64>>),
    /// The recorded poses themselves, one per scan (scans beyond the list are exact): e.g. a
    /// depth-camera sequence without poses, every frame recorded at the first one's while the
    /// camera drifted.
    Recorded(Vec<Isometry3<f64>>),
}

impl RegistrationError {
    /// About 1 cm and 0.05° (per component 0.6 cm and 0.03°): a good scan registration.
    pub fn typical() -> Self {
        Self::Random {
            translation_sigma_m: 0.006,
            rotation_sigma_deg: 0.03,
        }
    }

    /// A world-frame error from a translation (metres) and a rotation vector (degrees).
    pub fn offset(translation_m: [f64; 3], rotation_deg: [f64; 3]) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::from(Vector3::from(translation_m)),
            UnitQuaternion::from_scaled_axis(Vector3::from(rotation_deg).map(f64::to_radians)),
        )
    }

    /// The recorded pose of scan `scan` whose true pose is `true_pose`, for the seed.
    pub fn recorded(&self, true_pose: &Isometry3<f64>, scan: usize, seed: u64) -> Isometry3<f64> {
        match self {
            Self::Exact => *true_pose,
            Self::Measured(errors) => errors.get(scan).map_or(*true_pose, |e| e * true_pose),
            Self::Recorded(poses) => poses.get(scan).copied().unwrap_or(*true_pose),
            Self::Random { .. } if scan == 0 => *true_pose,
            Self::Random {
                translation_sigma_m,
                rotation_sigma_deg,
            } => {
                let mut rng = mb_core::synth::SplitMix64::new(crate::simulate::ray_seed(
                    seed,
                    scan as u64,
                    u64::MAX,
                    0,
                ));
                let t =
                    Vector3::new(rng.normal(), rng.normal(), rng.normal()) * *translation_sigma_m;
                let w = Vector3::new(rng.normal(), rng.normal(), rng.normal())
                    * rotation_sigma_deg.to_radians();
                let error = Isometry3::from_parts(
                    Translation3::from(t),
                    UnitQuaternion::from_scaled_axis(w),
                );
                // In the sensor frame: world_from_recorded = world_from_true · error.
                true_pose * error
            }
        }
    }
}

/// The objects of scan `scan` that are not part of the static scene: the movers at their
/// placements and the `platform` parts (given in the sensor frame) carried by `sensor_pose`.
/// Returns `None` when there is nothing. Materials are the static scene's.
pub fn dynamic_scene(
    materials: &[Material],
    movers: &[Mover],
    platform: &[(Shape, MaterialId)],
    sensor_pose: &Isometry3<f64>,
    scan: usize,
) -> Option<(Scene, usize)> {
    let mut b = SceneBuilder::with_materials("dynamic", materials.to_vec());
    for m in movers {
        if let Some(place) = m.placement(scan) {
            b.extend(m.parts.iter().map(|(s, mat)| (s.transformed(&place), *mat)));
        }
    }
    let mover_parts = b.primitive_count();
    b.extend(
        platform
            .iter()
            .map(|(s, mat)| (s.transformed(sensor_pose), *mat)),
    );
    if b.primitive_count() == 0 {
        return None;
    }
    Some((b.build(), mover_parts))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn registration_error_is_small_seeded_and_spares_the_first_scan() {
        let e = RegistrationError::typical();
        let pose = Isometry3::translation(3.0, 4.0, 1.5);
        assert_eq!(e.recorded(&pose, 0, 7), pose);
        let r1 = e.recorded(&pose, 1, 7);
        assert_eq!(r1, e.recorded(&pose, 1, 7));
        assert_ne!(r1, e.recorded(&pose, 1, 8));
        let d = r1.translation.vector - pose.translation.vector;
        assert!(d.norm() > 1e-5 && d.norm() < 0.05, "{}", d.norm());
        let angle = (pose.rotation.inverse() * r1.rotation).angle().to_degrees();
        assert!(angle > 1e-4 && angle < 0.3, "{angle}");
        assert_eq!(RegistrationError::default().recorded(&pose, 2, 1), pose);
        let m = RegistrationError::Measured(vec![
            Isometry3::identity(),
            RegistrationError::offset([0.0, 0.0, -0.1], [0.0, 0.0, 0.0]),
        ]);
        assert_eq!(m.recorded(&pose, 0, 1), pose);
        let r = m.recorded(&pose, 1, 1);
        assert!((r.translation.vector.z - 1.4).abs() < 1e-12);
        assert_eq!(m.recorded(&pose, 5, 1), pose);
    }

    #[test]
    fn movers_cycle_and_can_be_absent() {
        let m = Mover {
            parts: Vec::new(),
            placements: vec![Some(Isometry3::identity()), None],
        };
        assert!(m.placement(0).is_some() && m.placement(1).is_none() && m.placement(2).is_some());
        assert!(dynamic_scene(&[], &[m], &[], &Isometry3::identity(), 0).is_none());
    }
}
