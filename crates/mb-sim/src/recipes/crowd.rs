//! People and vehicles that move between the scans of a recipe.

use mb_core::synth::SplitMix64;
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

use crate::clutter;
use crate::dynamics::Mover;
use crate::scene::MaterialId;
use crate::shape::Shape;

fn placed(x: f64, y: f64, yaw: f64) -> Option<Isometry3<f64>> {
    Some(Isometry3::from_parts(
        Translation3::new(x, y, 0.0),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw),
    ))
}

/// `count` people standing somewhere else in the rectangle `[x0, x1] × [y0, y1]` (ground at
/// `z`) in each of `scans` scans, absent from a scan with probability `absent`; as between
/// terrestrial scans minutes apart.
#[allow(clippy::too_many_arguments)]
pub fn loiterers(
    area: (f64, f64, f64, f64),
    z: f64,
    count: usize,
    scans: usize,
    absent: f64,
    seed: u64,
    clothes: MaterialId,
    skin: MaterialId,
) -> Vec<Mover> {
    let mut rng = SplitMix64::new(seed);
    let (x0, x1, y0, y1) = area;
    (0..count)
        .map(|_| Mover {
            parts: clutter::person(Point3::new(0.0, 0.0, z), 0.0, clothes, skin),
            placements: (0..scans)
                .map(|_| {
                    let (x, y, yaw) = (
                        rng.range(x0, x1),
                        rng.range(y0, y1),
                        rng.range(0.0, std::f64::consts::TAU),
                    );
                    if rng.uniform() < absent {
                        None
                    } else {
                        placed(x, y, yaw)
                    }
                })
                .collect(),
        })
        .collect()
}

/// Objects walking or driving in straight lines: each of `starts` `(x, y, heading)` moves at
/// `speed` metres per scan (`parts` built at the origin facing +x).
pub fn travellers(
    parts: &[(Shape, MaterialId)],
    starts: &[(f64, f64, f64)],
    speed: f64,
    scans: usize,
) -> Vec<Mover> {
    starts
        .iter()
        .map(|&(x, y, heading)| Mover {
            parts: parts.to_vec(),
            placements: (0..scans)
                .map(|i| {
                    let d = speed * i as f64;
                    placed(x + d * heading.cos(), y + d * heading.sin(), heading)
                })
                .collect(),
        })
        .collect()
}
