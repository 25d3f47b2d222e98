//! A synthetic building-scale scene scanned by a rotating line scanner, for benchmarks and
//! tests: points come out in scan order (column by column), like a terrestrial laser scanner.
//! Simulated data, not a measurement.

use mb_core::synth::SplitMix64;
use mb_core::{PointCloud, Scan};
use nalgebra::{Isometry3, Point3, Vector3};
use rayon::prelude::*;

/// An axis-aligned box of the scene; `hollow` boxes are seen from inside (a room).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SceneBox {
    /// Minimum corner (world frame, metres).
    pub min: Point3<f64>,
    /// Maximum corner.
    pub max: Point3<f64>,
    /// Seen from inside.
    pub hollow: bool,
}

/// A 40 m × 24 m × 8 m hall with six pillars and a few crates.
pub fn building_scene() -> Vec<SceneBox> {
    let b = |min: [f64; 3], max: [f64; 3], hollow| SceneBox {
        min: Point3::from(min),
        max: Point3::from(max),
        hollow,
    };
    let mut v = vec![b([-20.0, -12.0, 0.0], [20.0, 12.0, 8.0], true)];
    for x in [-10.0, 0.0, 10.0] {
        for y in [-6.0, 6.0] {
            v.push(b([x - 0.3, y - 0.3, 0.0], [x + 0.3, y + 0.3, 8.0], false));
        }
    }
    v.push(b([4.0, 1.0, 0.0], [6.0, 2.5, 1.2], false));
    v.push(b([-7.0, -3.0, 0.0], [-5.5, -1.0, 2.0], false));
    v.push(b([12.0, -9.0, 0.0], [16.0, -7.0, 3.0], false));
    v
}

/// Distance along the unit ray `o + t·d` to the first surface of `boxes`.
pub fn cast(boxes: &[SceneBox], o: &Point3<f64>, d: &Vector3<f64>) -> Option<f64> {
    let mut best = f64::INFINITY;
    for b in boxes {
        let mut t0 = f64::NEG_INFINITY;
        let mut t1 = f64::INFINITY;
        for a in 0..3 {
            let inv = 1.0 / d[a];
            let (mut ta, mut tb) = ((b.min[a] - o[a]) * inv, (b.max[a] - o[a]) * inv);
            if ta > tb {
                std::mem::swap(&mut ta, &mut tb);
            }
            t0 = t0.max(ta);
            t1 = t1.min(tb);
        }
        if t0 > t1 {
            continue;
        }
        let t = if b.hollow { t1 } else { t0 };
        if t > 1e-6 && t < best {
            best = t;
        }
    }
    best.is_finite().then_some(best)
}

/// A rotating line scanner: `columns` azimuth steps over `azimuth` (radians), `rows`
/// elevation steps over `elevation` per column, Gaussian range noise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepScanner {
    /// Sensor origin, world frame.
    pub origin: Point3<f64>,
    /// Azimuth steps.
    pub columns: usize,
    /// Elevation steps per column.
    pub rows: usize,
    /// Azimuth interval (radians).
    pub azimuth: (f64, f64),
    /// Elevation interval (radians).
    pub elevation: (f64, f64),
    /// Range noise standard deviation (metres).
    pub range_noise: f64,
    /// Seed of the noise.
    pub seed: u64,
}

impl SweepScanner {
    /// A full 360° sweep of about `points` points from `origin`.
    pub fn full(origin: Point3<f64>, points: usize, seed: u64) -> Self {
        let columns = ((points as f64 * 2.0).sqrt().ceil() as usize).max(1);
        let rows = points.div_ceil(columns).max(1);
        Self {
            origin,
            columns,
            rows,
            azimuth: (0.0, std::f64::consts::TAU),
            elevation: (-1.2, 1.4),
            range_noise: 0.002,
            seed,
        }
    }

    /// Scan `scene`; points in scan order, world frame.
    pub fn scan_points(&self, scene: &[SceneBox]) -> Vec<Point3<f64>> {
        let cols: Vec<Vec<Point3<f64>>> = (0..self.columns)
            .into_par_iter()
            .map(|c| {
                let mut rng =
                    SplitMix64::new(self.seed ^ (c as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
                let az = self.azimuth.0
                    + (self.azimuth.1 - self.azimuth.0) * (c as f64 + 0.5) / self.columns as f64;
                let mut out = Vec::with_capacity(self.rows);
                for r in 0..self.rows {
                    let el = self.elevation.0
                        + (self.elevation.1 - self.elevation.0) * (r as f64 + 0.5)
                            / self.rows as f64;
                    let d = Vector3::new(el.cos() * az.cos(), el.cos() * az.sin(), el.sin());
                    if let Some(t) = cast(scene, &self.origin, &d) {
                        let t = t + self.range_noise * rng.normal();
                        out.push(self.origin + d * t);
                    }
                }
                out
            })
            .collect();
        cols.concat()
    }

    /// Scan `scene` into a [`Scan`] with its sensor origin.
    pub fn scan(&self, scene: &[SceneBox], name: &str) -> Scan {
        let mut s =
            Scan::from_world_cloud(name, PointCloud::from_positions(self.scan_points(scene)));
        s.world_from_scan = Isometry3::translation(self.origin.x, self.origin.y, self.origin.z);
        s.sensor_origin_in_world = Some(self.origin);
        s
    }
}
