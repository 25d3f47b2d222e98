//! Sensors: their scan patterns (which rays, in which order) and poses.
//!
//! Every sensor sweeps *lines*: the terrestrial scanner's mirror sweeps a vertical line while
//! the head turns (or, on a pitching line scanner, one fan per pitch angle), the multi-beam LiDAR
//! fires all beams at one azimuth, the depth camera reads one image row. Directions are in the
//! scan frame (metric, right-handed, z up, x forward). What a ray returns is the
//! [`crate::model::MeasurementModel`]'s business.

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

use crate::model::MeasurementModel;

/// A sensor pose: `world_from_sensor`, mapping scan-frame points to the world.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScanPose {
    /// The rigid transform from the sensor frame to the world.
    pub world_from_sensor: Isometry3<f64>,
}

impl ScanPose {
    /// A levelled pose at `(x, y, z)` heading `yaw_deg` (counter-clockwise about +z).
    pub fn new(x: f64, y: f64, z: f64, yaw_deg: f64) -> Self {
        Self::tilted(x, y, z, yaw_deg, 0.0, 0.0)
    }

    /// A pose heading `yaw_deg`, its x axis raised by `pitch_deg` (positive up) and rolled by
    /// `roll_deg` about it: `R = Rz(yaw)·Ry(−pitch)·Rx(roll)`.
    pub fn tilted(x: f64, y: f64, z: f64, yaw_deg: f64, pitch_deg: f64, roll_deg: f64) -> Self {
        let r = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw_deg.to_radians())
            * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), -pitch_deg.to_radians())
            * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), roll_deg.to_radians());
        Self {
            world_from_sensor: Isometry3::from_parts(Translation3::new(x, y, z), r),
        }
    }

    /// The sensor origin in the world.
    pub fn position_in_world(&self) -> Point3<f64> {
        Point3::from(self.world_from_sensor.translation.vector)
    }

    /// `world_from_scan`: maps scan-frame points (metric, z up) into the world frame.
    pub fn world_from_scan(&self) -> Isometry3<f64> {
        self.world_from_sensor
    }

    /// The pose seen from another frame: `frame_from_world · world_from_sensor`.
    pub fn expressed_in(&self, frame_from_world: &Isometry3<f64>) -> ScanPose {
        ScanPose {
            world_from_sensor: frame_from_world * self.world_from_sensor,
        }
    }
}

/// Levelled poses along a polyline, `spacing` metres apart, at `height` above it, heading along
/// the path (a sensor on a vehicle).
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
        out.push(ScanPose::new(
            a.0 + f * (b.0 - a.0),
            a.1 + f * (b.1 - a.1),
            height,
            yaw.to_degrees(),
        ));
        along += spacing;
    }
    out
}

/// How a terrestrial scanner forms its lines.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TerrestrialMount {
    /// A rotating head with a vertically sweeping mirror (Riegl, Faro, Leica): one line per
    /// azimuth, elevations from low to high.
    #[default]
    RotatingHead,
    /// A 2-D line scanner (SICK LMS) nodded about its horizontal axis: one line per pitch angle,
    /// each a fan of azimuths in the tilted plane (the fans meet at ±90°, where the density
    /// peaks). Direction `(cos φ cos ψ, sin φ, cos φ sin ψ)` for fan angle φ and pitch ψ.
    PitchingFan,
}

/// A terrestrial laser scanner.
#[derive(Debug, Clone, PartialEq)]
pub struct TerrestrialScanner {
    /// Horizontal (azimuth or fan) angular step in degrees.
    pub horizontal_step_deg: f64,
    /// Vertical (elevation or pitch) angular step in degrees.
    pub vertical_step_deg: f64,
    /// Lowest elevation (pitch) in degrees.
    pub min_elevation_deg: f64,
    /// Highest elevation (pitch) in degrees.
    pub max_elevation_deg: f64,
    /// Azimuths (fan angles) covered, degrees: `[start, end)`.
    pub azimuth_range_deg: (f64, f64),
    /// How lines are formed.
    pub mount: TerrestrialMount,
    /// What a ray returns.
    pub model: MeasurementModel,
}

impl TerrestrialScanner {
    /// A scanner like the Riegl VZ-400 with the given angular steps (degrees): 360° × (+60°,
    /// −40°), the measurement model of [`MeasurementModel::riegl_vz400`].
    pub fn riegl_vz400(horizontal_step_deg: f64, vertical_step_deg: f64) -> Self {
        Self {
            horizontal_step_deg,
            vertical_step_deg,
            min_elevation_deg: -40.0,
            max_elevation_deg: 60.0,
            azimuth_range_deg: (0.0, 360.0),
            mount: TerrestrialMount::RotatingHead,
            model: MeasurementModel::riegl_vz400(),
        }
    }

    /// A SICK LMS 2xx nodded on a pan-tilt unit, as on the Kurt3D robot of 3DTK's sample scans:
    /// fans of 180° at 0.5°, 226 pitches 0.51688° apart from −48.7° to +67.6°.
    pub fn pitching_sick() -> Self {
        Self {
            horizontal_step_deg: 0.5,
            vertical_step_deg: 0.51688,
            min_elevation_deg: -48.7,
            max_elevation_deg: 67.6,
            azimuth_range_deg: (-90.0, 90.0),
            mount: TerrestrialMount::PitchingFan,
            model: MeasurementModel::sick_lms(),
        }
    }
}

/// A spinning multi-beam LiDAR: fixed beam elevations, azimuth steps over a field of view.
#[derive(Debug, Clone, PartialEq)]
pub struct MultiBeamLidar {
    /// Beam elevations in degrees.
    pub beam_elevations_deg: Vec<f64>,
    /// Azimuth step in degrees.
    pub azimuth_step_deg: f64,
    /// Azimuths kept, degrees `[start, end)` (a full turn, or a camera's field of view).
    pub azimuth_range_deg: (f64, f64),
    /// Returns below this elevation are cut (a camera's lower image edge), degrees.
    pub min_elevation_deg: f64,
    /// After every this many columns an extra column fires half a step after the last one (0:
    /// never). KITTI's HDL-64E sweeps show it after about every 12th column: 14 % of the
    /// azimuth gaps in a ring are 0.09° instead of 0.18°.
    pub extra_column_every: usize,
    /// What a ray returns.
    pub model: MeasurementModel,
}

impl MultiBeamLidar {
    /// Azimuth of column `line` (degrees): regular steps, with the extra columns interleaved.
    pub fn column_azimuth_deg(&self, line: usize) -> f64 {
        let n = self.extra_column_every;
        let steps = if n == 0 {
            line as f64
        } else {
            let (group, within) = (line / (n + 1), line % (n + 1));
            if within < n {
                (group * n + within) as f64
            } else {
                (group * n + n) as f64 - 0.5
            }
        };
        self.azimuth_range_deg.0 + steps * self.azimuth_step_deg
    }

    /// Columns per sweep (extra columns included).
    pub fn column_count(&self) -> usize {
        let regular = steps(self.azimuth_range_deg, self.azimuth_step_deg);
        match self.extra_column_every {
            0 => regular,
            n => regular + regular.saturating_sub(1) / n,
        }
    }

    /// A 32-beam sensor like the Velodyne HDL-32E: elevations −30.67° to +10.67° in 32 even
    /// steps, a full turn at the given azimuth step, [`MeasurementModel::velodyne`].
    pub fn hdl32(azimuth_step_deg: f64) -> Self {
        Self {
            beam_elevations_deg: (0..32)
                .map(|i| -30.67 + i as f64 * (41.34 / 31.0))
                .collect(),
            azimuth_step_deg,
            azimuth_range_deg: (0.0, 360.0),
            min_elevation_deg: -90.0,
            extra_column_every: 0,
            model: MeasurementModel::velodyne(),
        }
    }

    /// A 64-beam sensor like the Velodyne HDL-64E of KITTI: an upper block of 32 beams from
    /// +2° down to −8.33° (1/3° apart) and a lower block of 32 from −8.83° to −24.33° (½°).
    pub fn hdl64(azimuth_step_deg: f64) -> Self {
        let upper = (0..32).map(|i| 2.0 - i as f64 / 3.0);
        let lower = (0..32).map(|i| -8.83 - i as f64 * 0.5);
        Self {
            beam_elevations_deg: upper.chain(lower).rev().collect(),
            azimuth_step_deg,
            azimuth_range_deg: (0.0, 360.0),
            min_elevation_deg: -90.0,
            extra_column_every: 0,
            model: MeasurementModel::velodyne(),
        }
    }
}

/// A structured-light depth camera (Kinect-like): a pinhole image of `width × height` pixels.
#[derive(Debug, Clone, PartialEq)]
pub struct DepthCamera {
    /// Image width in pixels.
    pub width: usize,
    /// Image height in pixels.
    pub height: usize,
    /// Focal length of the depth image in pixels (principal point at the image centre).
    pub focal_px: f64,
    /// Distance between the IR camera and the projector (metres), to the camera's right; a
    /// surface point the projector cannot see returns nothing (the shadow beside near objects).
    /// Also the baseline of the disparity.
    pub baseline_m: f64,
    /// Focal length of the IR camera that measures the disparity (pixels).
    pub disparity_focal_px: f64,
    /// Disparity quantisation step (pixels); depth is `focal·baseline / disparity`, so its steps
    /// grow with the square of the depth. 0 for none.
    pub disparity_step_px: f64,
    /// Pixels without depth at the image border: left, right, top, bottom.
    pub invalid_border_px: [usize; 4],
    /// What a ray returns.
    pub model: MeasurementModel,
}

impl DepthCamera {
    /// A Kinect v1-like camera as OpenNI delivers it, depth registered to the colour camera:
    /// 640 × 480 at a focal length of 525 px (63° × 49°) with the invalid borders of the
    /// registration, disparity measured by the IR camera (580 px) over a baseline of 7.5 cm in
    /// steps of 1/8 px (depth steps of 2.9 mm at 1 m, 11 mm at 2 m),
    /// [`MeasurementModel::kinect`].
    pub fn kinect() -> Self {
        Self {
            width: 640,
            height: 480,
            focal_px: 525.0,
            baseline_m: 0.075,
            disparity_focal_px: 580.0,
            disparity_step_px: 0.125,
            invalid_border_px: [7, 32, 16, 5],
            model: MeasurementModel::kinect(),
        }
    }

    /// Depth after disparity quantisation.
    pub fn quantise_depth(&self, depth: f64) -> f64 {
        if self.disparity_step_px <= 0.0 || depth <= 0.0 {
            return depth;
        }
        let fb = self.disparity_focal_px * self.baseline_m;
        let steps = (fb / depth / self.disparity_step_px).round().max(1.0);
        fb / (steps * self.disparity_step_px)
    }
}

/// Any sensor.
#[derive(Debug, Clone, PartialEq)]
pub enum Sensor {
    /// A terrestrial scanner.
    Terrestrial(TerrestrialScanner),
    /// A multi-beam LiDAR.
    MultiBeam(MultiBeamLidar),
    /// A depth camera.
    DepthCamera(DepthCamera),
}

fn steps(range: (f64, f64), step: f64) -> usize {
    if step > 0.0 && range.1 > range.0 {
        ((range.1 - range.0) / step - 1e-9).ceil().max(1.0) as usize
    } else {
        0
    }
}

impl Sensor {
    /// Number of lines in one scan.
    pub fn line_count(&self) -> usize {
        match self {
            Sensor::Terrestrial(t) => match t.mount {
                TerrestrialMount::RotatingHead => steps(t.azimuth_range_deg, t.horizontal_step_deg),
                TerrestrialMount::PitchingFan => elevation_count(t),
            },
            Sensor::MultiBeam(m) => m.column_count(),
            Sensor::DepthCamera(c) => c.height,
        }
    }

    /// Unit ray directions of line `line` in the scan frame, in firing order.
    pub fn line_directions(&self, line: usize) -> Vec<Vector3<f64>> {
        let dir = |az: f64, el: f64| {
            let (sa, ca) = az.sin_cos();
            let (se, ce) = el.sin_cos();
            Vector3::new(ce * ca, ce * sa, se)
        };
        match self {
            Sensor::Terrestrial(t) => {
                let az0 = t.azimuth_range_deg.0;
                match t.mount {
                    TerrestrialMount::RotatingHead => {
                        let az = (az0 + line as f64 * t.horizontal_step_deg).to_radians();
                        (0..elevation_count(t))
                            .map(|i| {
                                let el = t.min_elevation_deg + i as f64 * t.vertical_step_deg;
                                dir(az, el.to_radians())
                            })
                            .collect()
                    }
                    TerrestrialMount::PitchingFan => {
                        let pitch =
                            (t.min_elevation_deg + line as f64 * t.vertical_step_deg).to_radians();
                        let (sp, cp) = pitch.sin_cos();
                        (0..steps(t.azimuth_range_deg, t.horizontal_step_deg))
                            .map(|i| {
                                let fan = (az0 + i as f64 * t.horizontal_step_deg).to_radians();
                                let (sf, cf) = fan.sin_cos();
                                Vector3::new(cf * cp, sf, cf * sp)
                            })
                            .collect()
                    }
                }
            }
            Sensor::MultiBeam(m) => {
                let az = m.column_azimuth_deg(line).to_radians();
                m.beam_elevations_deg
                    .iter()
                    .filter(|&&e| e >= m.min_elevation_deg)
                    .map(|e| dir(az, e.to_radians()))
                    .collect()
            }
            Sensor::DepthCamera(c) => {
                let [left, right, top, bottom] = c.invalid_border_px;
                if line < top || line + bottom >= c.height {
                    return Vec::new();
                }
                let (cx, cy) = (c.width as f64 / 2.0, c.height as f64 / 2.0);
                (left..c.width.saturating_sub(right))
                    .map(|u| {
                        Vector3::new(c.focal_px, -(u as f64 - cx), -(line as f64 - cy)).normalize()
                    })
                    .collect()
            }
        }
    }

    /// The measurement model.
    pub fn model(&self) -> &MeasurementModel {
        match self {
            Sensor::Terrestrial(t) => &t.model,
            Sensor::MultiBeam(m) => &m.model,
            Sensor::DepthCamera(c) => &c.model,
        }
    }

    /// The smaller angular step between neighbouring rays (radians): with the beam divergence,
    /// how often a footprint straddles a depth edge.
    pub fn angular_step_rad(&self) -> f64 {
        match self {
            Sensor::Terrestrial(t) => t.horizontal_step_deg.min(t.vertical_step_deg).to_radians(),
            Sensor::MultiBeam(m) => {
                let mut e = m.beam_elevations_deg.clone();
                e.sort_by(f64::total_cmp);
                let beam_gap = e
                    .windows(2)
                    .map(|w| w[1] - w[0])
                    .fold(f64::INFINITY, f64::min);
                m.azimuth_step_deg.min(beam_gap).to_radians()
            }
            Sensor::DepthCamera(c) => (1.0 / c.focal_px).atan(),
        }
    }

    /// Rays per scan.
    pub fn rays_per_scan(&self) -> usize {
        (0..self.line_count())
            .map(|j| self.line_directions(j).len())
            .sum()
    }
}

fn elevation_count(t: &TerrestrialScanner) -> usize {
    if t.vertical_step_deg <= 0.0 || t.max_elevation_deg < t.min_elevation_deg {
        return 0;
    }
    ((t.max_elevation_deg - t.min_elevation_deg) / t.vertical_step_deg + 1e-9).floor() as usize + 1
}
