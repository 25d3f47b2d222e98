//! Sensors and the ray-casting simulation of one scan.
//!
//! Both sensors sweep *lines* of constant azimuth (the terrestrial scanner's mirror sweeps a
//! vertical line while the head turns; the multi-beam LiDAR fires all beams at one azimuth). Each
//! line has its own random stream seeded from `(seed, scan index, line index)`, lines are cast in
//! parallel with rayon and concatenated in azimuth order, so the output is identical for any
//! thread count.

use mb_core::{PointCloud, Rgb, Scan};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use rayon::prelude::*;

use crate::scene::Scene;
use crate::shape::Ray;

/// A scanner pose: position and heading (yaw about +z). Scanners are levelled, as a terrestrial
/// scanner on a tripod with its inclination sensor, and a roof-mounted LiDAR on flat ground.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScanPose {
    /// Sensor origin in the world frame (metres, z up).
    pub position_in_world: Point3<f64>,
    /// Heading in radians, counter-clockwise about +z.
    pub yaw: f64,
}

impl ScanPose {
    /// A pose.
    pub fn new(x: f64, y: f64, z: f64, yaw_deg: f64) -> Self {
        Self {
            position_in_world: Point3::new(x, y, z),
            yaw: yaw_deg.to_radians(),
        }
    }

    /// `world_from_scan`: maps scan-frame points (metric, z up) into the world frame.
    pub fn world_from_scan(&self) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::from(self.position_in_world.coords),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), self.yaw),
        )
    }
}

/// Poses along a polyline, `spacing` metres apart, at `height` above the polyline's points,
/// heading along the path (the multi-beam LiDAR on a vehicle).
pub fn trajectory(
    waypoints: &[(f64, f64)],
    spacing: f64,
    height: f64,
    count: usize,
) -> Vec<ScanPose> {
    let mut out = Vec::with_capacity(count);
    if waypoints.len() < 2 || spacing <= 0.0 {
        return out;
    }
    let mut seg = 0usize;
    let mut along = 0.0;
    while out.len() < count && seg + 1 < waypoints.len() {
        let (a, b) = (waypoints[seg], waypoints[seg + 1]);
        let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        if along > len {
            along -= len;
            seg += 1;
            continue;
        }
        let f = if len > 0.0 { along / len } else { 0.0 };
        let yaw = (b.1 - a.1).atan2(b.0 - a.0);
        out.push(ScanPose {
            position_in_world: Point3::new(a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1), height),
            yaw,
        });
        along += spacing;
    }
    out
}

/// A terrestrial laser scanner in the manner of the Riegl VZ-400: a full 360° horizontal sweep,
/// a vertical field of 100° (+60° to −40°), millimetre range noise.
#[derive(Debug, Clone, PartialEq)]
pub struct TerrestrialScanner {
    /// Horizontal angular step in degrees.
    pub horizontal_step_deg: f64,
    /// Vertical angular step in degrees.
    pub vertical_step_deg: f64,
    /// Lowest elevation in degrees (negative = below the horizon).
    pub min_elevation_deg: f64,
    /// Highest elevation in degrees.
    pub max_elevation_deg: f64,
    /// Common range parameters.
    pub range: RangeModel,
}

impl TerrestrialScanner {
    /// VZ-400-like defaults with the given angular steps (degrees): field +60°/−40°, range
    /// 1.5–350 m, range noise σ = 3 mm (the VZ-400's stated precision), grazing dropout from 75°
    /// to 88° incidence.
    pub fn riegl_vz400(horizontal_step_deg: f64, vertical_step_deg: f64) -> Self {
        Self {
            horizontal_step_deg,
            vertical_step_deg,
            min_elevation_deg: -40.0,
            max_elevation_deg: 60.0,
            range: RangeModel {
                noise_sigma_m: 0.003,
                min_range_m: 1.5,
                max_range_m: 350.0,
                grazing_start_deg: 75.0,
                grazing_max_deg: 88.0,
            },
        }
    }
}

/// A spinning multi-beam LiDAR (Velodyne-like): `beams` fixed elevations, full revolution.
#[derive(Debug, Clone, PartialEq)]
pub struct MultiBeamLidar {
    /// Beam elevations in degrees.
    pub beam_elevations_deg: Vec<f64>,
    /// Azimuth step in degrees.
    pub azimuth_step_deg: f64,
    /// Common range parameters.
    pub range: RangeModel,
}

impl MultiBeamLidar {
    /// A 32-beam sensor like the Velodyne HDL-32E: elevations −30.67° to +10.67° in 32 even
    /// steps, range 1–100 m, noise σ = 2 cm, the given azimuth step.
    pub fn hdl32(azimuth_step_deg: f64) -> Self {
        let beam_elevations_deg = (0..32)
            .map(|i| -30.67 + i as f64 * (41.34 / 31.0))
            .collect();
        Self {
            beam_elevations_deg,
            azimuth_step_deg,
            range: RangeModel {
                noise_sigma_m: 0.02,
                min_range_m: 1.0,
                max_range_m: 100.0,
                grazing_start_deg: 80.0,
                grazing_max_deg: 89.0,
            },
        }
    }
}

/// Range limits, noise and grazing-angle dropout.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RangeModel {
    /// Standard deviation of the Gaussian range noise, metres.
    pub noise_sigma_m: f64,
    /// Returns closer than this are dropped.
    pub min_range_m: f64,
    /// No return beyond this.
    pub max_range_m: f64,
    /// Incidence angle (from the surface normal) where dropout starts, degrees.
    pub grazing_start_deg: f64,
    /// Incidence angle at and beyond which every return is dropped, degrees. Between the two the
    /// dropout probability rises quadratically from 0 to 1.
    pub grazing_max_deg: f64,
}

/// Either sensor.
#[derive(Debug, Clone, PartialEq)]
pub enum Sensor {
    /// A terrestrial scanner.
    Terrestrial(TerrestrialScanner),
    /// A multi-beam LiDAR.
    MultiBeam(MultiBeamLidar),
}

impl Sensor {
    /// Number of azimuth lines in one scan.
    pub fn line_count(&self) -> usize {
        let step = match self {
            Sensor::Terrestrial(t) => t.horizontal_step_deg,
            Sensor::MultiBeam(m) => m.azimuth_step_deg,
        };
        if step > 0.0 {
            (360.0 / step).round().max(1.0) as usize
        } else {
            0
        }
    }

    /// Elevations of one line, radians, in firing order (bottom to top).
    pub fn elevations_rad(&self) -> Vec<f64> {
        match self {
            Sensor::Terrestrial(t) => {
                if t.vertical_step_deg <= 0.0 {
                    return Vec::new();
                }
                let n = ((t.max_elevation_deg - t.min_elevation_deg) / t.vertical_step_deg).floor()
                    as usize
                    + 1;
                (0..n)
                    .map(|i| (t.min_elevation_deg + i as f64 * t.vertical_step_deg).to_radians())
                    .collect()
            }
            Sensor::MultiBeam(m) => m
                .beam_elevations_deg
                .iter()
                .map(|e| e.to_radians())
                .collect(),
        }
    }

    /// The range model.
    pub fn range(&self) -> &RangeModel {
        match self {
            Sensor::Terrestrial(t) => &t.range,
            Sensor::MultiBeam(m) => &m.range,
        }
    }

    /// Rays per scan.
    pub fn rays_per_scan(&self) -> usize {
        self.line_count() * self.elevations_rad().len()
    }
}

/// One simulated scan. Points are in the order they were measured (azimuth line by line, bottom
/// to top within a line).
#[derive(Debug, Clone, PartialEq)]
pub struct SimScan {
    /// Name, `scanNNN`.
    pub name: String,
    /// Index in the ensemble.
    pub index: usize,
    /// The scanner pose.
    pub world_from_scan: Isometry3<f64>,
    /// Measured (noisy) points in the scan frame, metric, right-handed, z up.
    pub points_in_scan: Vec<Point3<f64>>,
    /// The noise-free hit point of each measured ray, world frame: the observed true surface.
    pub true_points_in_world: Vec<Point3<f64>>,
    /// Reflectance in `[0, 1]` (albedo · cos incidence, with 1 % noise).
    pub reflectance: Vec<f32>,
    /// Colour (material colour, shaded by incidence).
    pub color: Vec<Rgb>,
    /// Temperature in °C (the surface's field plus 0.1 °C sensor noise).
    pub temperature: Vec<f32>,
    /// Index of the primitive each point lies on.
    pub primitive: Vec<u32>,
    /// Rays cast (returns + misses + dropouts).
    pub rays_cast: usize,
}

impl SimScan {
    /// Number of points.
    pub fn len(&self) -> usize {
        self.points_in_scan.len()
    }

    /// True when the scan has no points.
    pub fn is_empty(&self) -> bool {
        self.points_in_scan.is_empty()
    }

    /// The scan as an [`mb_core::Scan`]: points transformed to the world frame, all attributes,
    /// the pose and the sensor origin.
    pub fn to_scan(&self) -> Scan {
        let positions = self
            .points_in_scan
            .iter()
            .map(|p| self.world_from_scan * p)
            .collect();
        Scan {
            name: self.name.clone(),
            world_from_scan: self.world_from_scan,
            sensor_origin_in_world: Some(Point3::from(self.world_from_scan.translation.vector)),
            cloud: PointCloud {
                positions,
                intensity: Some(self.reflectance.clone()),
                temperature: Some(self.temperature.clone()),
                color: Some(self.color.clone()),
                normals: None,
            },
        }
    }
}

/// Seed of one line's random stream: a SplitMix64 hash of `(seed, scan, line)`.
pub fn stream_seed(seed: u64, scan: u64, line: u64) -> u64 {
    let mut h = mb_core::synth::SplitMix64::new(seed ^ 0x5EED_0000_0000_0000);
    let a = h.next_u64() ^ scan.wrapping_mul(0xA24B_AED4_963E_E407);
    let mut h = mb_core::synth::SplitMix64::new(a);
    let b = h.next_u64() ^ line.wrapping_mul(0x9FB2_1C65_1E98_DF25);
    mb_core::synth::SplitMix64::new(b).next_u64()
}

#[derive(Default)]
struct Line {
    p: Vec<Point3<f64>>,
    t: Vec<Point3<f64>>,
    r: Vec<f32>,
    c: Vec<Rgb>,
    k: Vec<f32>,
    id: Vec<u32>,
}

/// Simulate one scan of `scene` by `sensor` at `pose`, deterministic for `(seed, index)`.
pub fn simulate_scan(
    scene: &Scene,
    sensor: &Sensor,
    pose: &ScanPose,
    index: usize,
    seed: u64,
) -> SimScan {
    let lines = sensor.line_count();
    let elev = sensor.elevations_rad();
    let rm = *sensor.range();
    let world_from_scan = pose.world_from_scan();
    let origin = pose.position_in_world;
    let cos_start = rm.grazing_start_deg.to_radians().cos();
    let cos_max = rm.grazing_max_deg.to_radians().cos();
    let az_step = std::f64::consts::TAU / lines.max(1) as f64;
    let (sy, cy) = pose.yaw.sin_cos();
    let per_line: Vec<Line> = (0..lines)
        .into_par_iter()
        .map(|j| {
            let mut rng =
                mb_core::synth::SplitMix64::new(stream_seed(seed, index as u64, j as u64));
            let az = j as f64 * az_step;
            let (sa, ca) = az.sin_cos();
            let mut line = Line::default();
            for &e in &elev {
                let (se, ce) = e.sin_cos();
                let d_scan = Vector3::new(ce * ca, ce * sa, se);
                let d = Vector3::new(
                    cy * d_scan.x - sy * d_scan.y,
                    sy * d_scan.x + cy * d_scan.y,
                    d_scan.z,
                );
                let ray = Ray { origin, dir: d };
                let Some(hit) = scene.raycast(&ray, 0.0, rm.max_range_m) else {
                    continue;
                };
                // Random draws in a fixed order per return: dropout, range, reflectance, temperature.
                let u_drop = rng.uniform();
                let n_range = rng.normal();
                let n_refl = rng.normal();
                let n_temp = rng.normal();
                if hit.t < rm.min_range_m {
                    continue;
                }
                let cos_inc = hit.normal.dot(&d).abs();
                if cos_inc <= cos_max {
                    continue;
                }
                if cos_inc < cos_start {
                    let f = (cos_start - cos_inc) / (cos_start - cos_max);
                    if u_drop < f * f {
                        continue;
                    }
                }
                let range = hit.t + rm.noise_sigma_m * n_range;
                line.p.push(Point3::from(d_scan * range));
                line.t.push(hit.point);
                let m =
                    &scene.materials[scene.primitives[hit.primitive as usize].material as usize];
                line.r
                    .push(((m.albedo as f64 * cos_inc + 0.01 * n_refl).clamp(0.0, 1.0)) as f32);
                let shade = 0.55 + 0.45 * cos_inc;
                line.c.push(
                    m.color
                        .map(|v| (v as f64 * shade).round().clamp(0.0, 255.0) as u8),
                );
                let temp = scene.temperature_at(hit.primitive, &hit.point, &hit.normal)
                    + 0.1 * n_temp as f32;
                line.k.push(temp);
                line.id.push(hit.primitive);
            }
            line
        })
        .collect();
    let n: usize = per_line.iter().map(|l| l.p.len()).sum();
    let mut s = SimScan {
        name: format!("scan{index:03}"),
        index,
        world_from_scan,
        points_in_scan: Vec::with_capacity(n),
        true_points_in_world: Vec::with_capacity(n),
        reflectance: Vec::with_capacity(n),
        color: Vec::with_capacity(n),
        temperature: Vec::with_capacity(n),
        primitive: Vec::with_capacity(n),
        rays_cast: lines * elev.len(),
    };
    for l in per_line {
        s.points_in_scan.extend(l.p);
        s.true_points_in_world.extend(l.t);
        s.reflectance.extend(l.r);
        s.color.extend(l.c);
        s.temperature.extend(l.k);
        s.primitive.extend(l.id);
    }
    s
}

/// Estimate the points of a full scan by casting only every `stride`-th line and elevation
/// (noise-free, dropout by its expected value), scaled up. Cheap check of a recipe's size.
pub fn estimate_points(scene: &Scene, sensor: &Sensor, pose: &ScanPose, stride: usize) -> f64 {
    let stride = stride.max(1);
    let lines = sensor.line_count();
    let elev = sensor.elevations_rad();
    let rm = *sensor.range();
    let cos_start = rm.grazing_start_deg.to_radians().cos();
    let cos_max = rm.grazing_max_deg.to_radians().cos();
    let az_step = std::f64::consts::TAU / lines.max(1) as f64;
    let mut kept = 0.0;
    let mut cast = 0usize;
    for j in (0..lines).step_by(stride) {
        let az = j as f64 * az_step + pose.yaw;
        for e in elev.iter().step_by(stride) {
            cast += 1;
            let d = Vector3::new(e.cos() * az.cos(), e.cos() * az.sin(), e.sin());
            let ray = Ray {
                origin: pose.position_in_world,
                dir: d,
            };
            if let Some(h) = scene.raycast(&ray, 0.0, rm.max_range_m) {
                let c = h.normal.dot(&d).abs();
                if h.t < rm.min_range_m || c <= cos_max {
                    continue;
                }
                kept += if c < cos_start {
                    let f = (cos_start - c) / (cos_start - cos_max);
                    1.0 - f * f
                } else {
                    1.0
                };
            }
        }
    }
    if cast == 0 {
        return 0.0;
    }
    kept / cast as f64 * (lines * elev.len()) as f64
}
