//! Seeded synthetic clouds for tests, benchmarks and examples: planes, spheres, cylinders,
//! clusters of duplicate points.
//!
//! Deterministic for a seed on every platform (SplitMix64, no external RNG), so test failures
//! reproduce. Every generator returns points in the world frame together with a sensor origin
//! from which the surface is visible.

use nalgebra::{Point3, Rotation3, Unit, Vector3};

use crate::cloud::{Ensemble, PointCloud, Scan};

/// SplitMix64: a tiny, fast, seedable generator (Steele, Lea & Flood 2014).
#[derive(Debug, Clone)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`.
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in `[lo, hi)`.
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }

    /// Standard normal (Box–Muller).
    pub fn normal(&mut self) -> f64 {
        let u1 = self.uniform().max(f64::MIN_POSITIVE);
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }

    /// A uniformly random unit vector.
    pub fn unit_vector(&mut self) -> Vector3<f64> {
        loop {
            let v = Vector3::new(self.normal(), self.normal(), self.normal());
            let n = v.norm();
            if n > 1e-9 {
                return v / n;
            }
        }
    }
}

/// A square patch of a plane sampled on a jittered grid.
#[derive(Debug, Clone)]
pub struct PlanePatch {
    /// Centre of the patch.
    pub center: Point3<f64>,
    /// Unit normal of the plane.
    pub normal: Unit<Vector3<f64>>,
    /// Edge length of the square patch in metres.
    pub size: f64,
    /// Grid spacing in metres.
    pub spacing: f64,
    /// Jitter of each grid point within the plane, as a fraction of the spacing (0 = exact grid).
    pub jitter: f64,
    /// Gaussian noise along the normal, standard deviation in metres.
    pub noise: f64,
}

impl PlanePatch {
    /// Two orthonormal in-plane axes.
    pub fn axes(&self) -> (Vector3<f64>, Vector3<f64>) {
        let n = self.normal.into_inner();
        let helper = if n.x.abs() < 0.9 {
            Vector3::x()
        } else {
            Vector3::y()
        };
        let u = n.cross(&helper).normalize();
        let v = n.cross(&u);
        (u, v)
    }

    /// Sample the patch.
    pub fn sample(&self, rng: &mut SplitMix64) -> Vec<Point3<f64>> {
        let (u, v) = self.axes();
        let steps = (self.size / self.spacing).floor() as i64;
        let half = self.size / 2.0;
        let mut out = Vec::with_capacity(((steps + 1) * (steps + 1)) as usize);
        for i in 0..=steps {
            for j in 0..=steps {
                let a = -half
                    + i as f64 * self.spacing
                    + self.jitter * self.spacing * rng.range(-0.5, 0.5);
                let b = -half
                    + j as f64 * self.spacing
                    + self.jitter * self.spacing * rng.range(-0.5, 0.5);
                let h = if self.noise > 0.0 {
                    self.noise * rng.normal()
                } else {
                    0.0
                };
                out.push(self.center + u * a + v * b + self.normal.into_inner() * h);
            }
        }
        out
    }
}

/// `n` points uniformly on a sphere, with Gaussian radial noise.
pub fn sphere(
    center: Point3<f64>,
    radius: f64,
    n: usize,
    noise: f64,
    rng: &mut SplitMix64,
) -> Vec<Point3<f64>> {
    (0..n)
        .map(|_| {
            let d = rng.unit_vector();
            let r = radius
                + if noise > 0.0 {
                    noise * rng.normal()
                } else {
                    0.0
                };
            center + d * r
        })
        .collect()
}

/// `n` points uniformly on the side of a cylinder with axis along `axis` through `base`.
pub fn cylinder(
    base: Point3<f64>,
    axis: Unit<Vector3<f64>>,
    radius: f64,
    height: f64,
    n: usize,
    noise: f64,
    rng: &mut SplitMix64,
) -> Vec<Point3<f64>> {
    let rot = Rotation3::rotation_between(&Vector3::z(), &axis.into_inner())
        .unwrap_or_else(|| Rotation3::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI));
    (0..n)
        .map(|_| {
            let t = rng.range(0.0, std::f64::consts::TAU);
            let h = rng.range(0.0, height);
            let r = radius
                + if noise > 0.0 {
                    noise * rng.normal()
                } else {
                    0.0
                };
            base + rot * Vector3::new(r * t.cos(), r * t.sin(), h)
        })
        .collect()
}

/// A cloud with heavy duplication, for spatial indexes and meshers: `clusters` groups of
/// `per_cluster` identical points (each group at a random position in the cube `[0, extent]³`),
/// then `scattered` random points in the same cube. Groups are contiguous in the output.
pub fn duplicate_clusters(
    clusters: usize,
    per_cluster: usize,
    scattered: usize,
    extent: f64,
    rng: &mut SplitMix64,
) -> Vec<Point3<f64>> {
    let mut random_point = || {
        Point3::new(
            rng.range(0.0, extent),
            rng.range(0.0, extent),
            rng.range(0.0, extent),
        )
    };
    let mut out = Vec::with_capacity(clusters * per_cluster + scattered);
    for _ in 0..clusters {
        let p = random_point();
        out.extend(std::iter::repeat_n(p, per_cluster));
    }
    out.extend((0..scattered).map(|_| random_point()));
    out
}

/// Wrap points as a one-scan ensemble with a sensor origin.
pub fn ensemble(points: Vec<Point3<f64>>, sensor_origin_in_world: Option<Point3<f64>>) -> Ensemble {
    let mut scan = Scan::from_world_cloud("synthetic", PointCloud::from_positions(points));
    scan.sensor_origin_in_world = sensor_origin_in_world;
    Ensemble::single(scan)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deterministic_and_on_surface() {
        let mut a = SplitMix64::new(7);
        let mut b = SplitMix64::new(7);
        assert_eq!(a.next_u64(), b.next_u64());
        let pts = sphere(Point3::new(1.0, 2.0, 3.0), 2.0, 100, 0.0, &mut a);
        for p in &pts {
            assert!(((p - Point3::new(1.0, 2.0, 3.0)).norm() - 2.0).abs() < 1e-12);
        }
        let patch = PlanePatch {
            center: Point3::new(0.0, 0.0, 5.0),
            normal: Vector3::z_axis(),
            size: 1.0,
            spacing: 0.1,
            jitter: 0.5,
            noise: 0.0,
        };
        let pts = patch.sample(&mut a);
        assert_eq!(pts.len(), 121);
        assert!(pts.iter().all(|p| (p.z - 5.0).abs() < 1e-12));
        let dup = duplicate_clusters(3, 40, 10, 2.0, &mut a);
        assert_eq!(dup.len(), 130);
        assert!(dup[..40].iter().all(|p| *p == dup[0]) && dup[40] != dup[0]);
        assert!(dup
            .iter()
            .all(|p| p.iter().all(|c| (0.0..=2.0).contains(c))));
        let axis = Unit::new_normalize(Vector3::new(1.0, 1.0, 0.0));
        let c = cylinder(Point3::origin(), axis, 0.5, 2.0, 50, 0.0, &mut a);
        for p in &c {
            let v = p.coords;
            let along = v.dot(&axis);
            assert!(((v - axis.into_inner() * along).norm() - 0.5).abs() < 1e-12);
        }
    }
}
