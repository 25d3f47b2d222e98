//! The ray-casting simulation of one scan, in two passes over the scan's lines.
//!
//! 1. **Cast.** Every ray of every line (in parallel) finds its first hit among the static
//!    scene and the scan's dynamic objects (movers, the platform). A volumetric material
//!    (foliage) scatters the ray at an exponentially distributed depth inside it, or lets it
//!    pass. A depth camera's return also needs the projector to see the point.
//! 2. **Measure.** Each cast (in parallel, reading its neighbours in the same and the adjacent
//!    lines) is turned into a measurement by the [`MeasurementModel`]: detection, mixed pixels
//!    at depth edges, range noise, spurious and no-echo returns, quantisation.
//!
//! Every ray draws its random numbers from its own generator seeded by `(seed, scan, line,
//! ray)` ([`ray_seed`]), so the output is bit-identical for every rayon thread count.

use mb_core::synth::SplitMix64;
use mb_core::{PointCloud, Rgb, Scan};
use nalgebra::{Isometry3, Point3, Vector3};
use rayon::prelude::*;

use crate::model::MeasurementModel;
use crate::scene::{Scene, SceneHit};
use crate::sensor::{ScanPose, Sensor};
use crate::shape::Ray;

/// What produced a measured point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ReturnKind {
    /// A static opaque surface of the scene: the noise-free point lies exactly on the ground
    /// truth.
    Surface,
    /// Scattered inside a volumetric material (foliage); its ground truth is the volume's
    /// envelope.
    Vegetation,
    /// A mixed pixel: the footprint straddled a depth edge and the range lies between the two
    /// surfaces.
    Mixed,
    /// An object that moves between the scans (a person, a car).
    Moving,
    /// The sensor's own platform (robot, vehicle).
    Platform,
    /// A spurious return from dust, insects or spray.
    Spurious,
    /// A ray without an echo reported at the maximum range.
    NoEcho,
}

/// One simulated scan. Points are in the order they were measured (line by line).
#[derive(Debug, Clone, PartialEq)]
pub struct SimScan {
    /// Name, `scanNNN`.
    pub name: String,
    /// Index in the ensemble.
    pub index: usize,
    /// The *recorded* pose (with the registration error): what a `.pose` file holds.
    pub world_from_scan: Isometry3<f64>,
    /// The true pose the scan was taken from.
    pub true_world_from_scan: Isometry3<f64>,
    /// Measured points in the scan frame, metric, right-handed, z up.
    pub points_in_scan: Vec<Point3<f64>>,
    /// The noise-free position of each return in the world frame; on the static surface
    /// exactly for [`ReturnKind::Surface`].
    pub true_points_in_world: Vec<Point3<f64>>,
    /// What produced each point.
    pub kind: Vec<ReturnKind>,
    /// Reflectance in `[0, 1]` (albedo · cos incidence, with 1 % noise).
    pub reflectance: Vec<f32>,
    /// Colour (material colour, shaded by incidence).
    pub color: Vec<Rgb>,
    /// Temperature in °C (the surface's field plus 0.1 °C sensor noise).
    pub temperature: Vec<f32>,
    /// Index of the primitive hit (in the static scene for surface, vegetation and mixed
    /// returns); `u32::MAX` for spurious and no-echo returns.
    pub primitive: Vec<u32>,
    /// Rays cast.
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

    /// The scan as an [`mb_core::Scan`]: points transformed to the world frame with the
    /// recorded pose, all attributes, the pose and the sensor origin.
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

    /// Count of the points of each kind.
    pub fn count(&self, kind: ReturnKind) -> usize {
        self.kind.iter().filter(|k| **k == kind).count()
    }
}

/// Seed of one ray's random generator: a SplitMix64 hash of `(seed, scan, line, ray)`.
pub fn ray_seed(seed: u64, scan: u64, line: u64, ray: u64) -> u64 {
    let mut h = SplitMix64::new(seed ^ 0x5EED_0000_0000_0000);
    let a = h.next_u64() ^ scan.wrapping_mul(0xA24B_AED4_963E_E407);
    let b = SplitMix64::new(a).next_u64() ^ line.wrapping_mul(0x9FB2_1C65_1E98_DF25);
    let c = SplitMix64::new(b).next_u64() ^ ray.wrapping_mul(0xD6E8_FEB8_6659_FD93);
    SplitMix64::new(c).next_u64()
}

/// Which scene a cast hit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Source {
    Static,
    Moving,
    Platform,
}

/// The first interaction of one ray.
#[derive(Debug, Clone, Copy)]
struct Cast {
    /// Range (NaN for no hit).
    t: f64,
    normal: Vector3<f64>,
    primitive: u32,
    source: Source,
    volumetric: bool,
}

impl Cast {
    const MISS: Cast = Cast {
        t: f64::NAN,
        normal: Vector3::new(0.0, 0.0, 0.0),
        primitive: u32::MAX,
        source: Source::Static,
        volumetric: false,
    };

    fn is_hit(&self) -> bool {
        self.t.is_finite()
    }
}

/// The dynamic objects of a scan: a scene and how many of its primitives are movers (the rest
/// is the platform).
pub struct DynamicObjects<'a> {
    /// The scene of movers and platform.
    pub scene: &'a Scene,
    /// Primitives `0..movers` are movers, the others the platform.
    pub movers: usize,
}

/// Everything a scan is simulated from.
pub struct ScanSetup<'a> {
    /// The static scene (ground truth).
    pub scene: &'a Scene,
    /// Movers and platform in this scan, if any.
    pub dynamic: Option<DynamicObjects<'a>>,
    /// The sensor.
    pub sensor: &'a Sensor,
    /// The true pose.
    pub true_pose: ScanPose,
    /// The recorded pose (registration error included).
    pub recorded_pose: Isometry3<f64>,
    /// Index in the ensemble.
    pub index: usize,
    /// Measurement seed.
    pub seed: u64,
}

/// Simulate one scan of `scene` (nothing moving, exact pose), deterministic for `(seed, index)`.
pub fn simulate_scan(
    scene: &Scene,
    sensor: &Sensor,
    pose: &ScanPose,
    index: usize,
    seed: u64,
) -> SimScan {
    simulate(&ScanSetup {
        scene,
        dynamic: None,
        sensor,
        true_pose: *pose,
        recorded_pose: pose.world_from_sensor,
        index,
        seed,
    })
}

fn nearest_hit(
    setup: &ScanSetup<'_>,
    ray: &Ray,
    t_min: f64,
    t_max: f64,
) -> Option<(SceneHit, Source)> {
    let s = setup
        .scene
        .raycast(ray, t_min, t_max)
        .map(|h| (h, Source::Static));
    let d = setup.dynamic.as_ref().and_then(|dy| {
        dy.scene.raycast(ray, t_min, t_max).map(|h| {
            let src = if (h.primitive as usize) < dy.movers {
                Source::Moving
            } else {
                Source::Platform
            };
            (h, src)
        })
    });
    match (s, d) {
        (Some(a), Some(b)) => Some(if b.0.t < a.0.t { b } else { a }),
        (a, b) => a.or(b),
    }
}

fn scene_of<'a>(setup: &'a ScanSetup<'_>, source: Source) -> &'a Scene {
    match (source, &setup.dynamic) {
        (Source::Static, _) | (_, None) => setup.scene,
        (_, Some(d)) => d.scene,
    }
}

/// Pass 1 for one ray: the first surface hit, a scattering depth inside a volume, or a miss.
fn cast(setup: &ScanSetup<'_>, ray: &Ray, max_range: f64, rng: &mut SplitMix64) -> Cast {
    let eps = |t: f64| 1e-7 * (1.0 + t);
    let mut t_min = 0.0;
    // Each round passes one volume (or one surface inside it); eight are plenty for crowns.
    for _ in 0..8 {
        let Some((hit, source)) = nearest_hit(setup, ray, t_min, max_range) else {
            return Cast::MISS;
        };
        let scene = scene_of(setup, source);
        let prim = &scene.primitives[hit.primitive as usize];
        let mfp = scene.materials[prim.material as usize].mean_free_path_m;
        if mfp <= 0.0 {
            return Cast {
                t: hit.t,
                normal: hit.normal,
                primitive: hit.primitive,
                source,
                volumetric: false,
            };
        }
        // Inside [enter, leave] the ray scatters after an exponential free path.
        let entering = hit.normal.dot(&ray.dir) < 0.0;
        let (enter, leave) = if entering {
            let leave = prim
                .shape
                .intersect(ray, hit.t + eps(hit.t), max_range)
                .map_or(hit.t, |e| e.t);
            (hit.t, leave)
        } else {
            (t_min, hit.t)
        };
        let free = -mfp * (1.0 - rng.uniform()).ln();
        let scatter = enter + free;
        // Anything else inside the volume (a trunk, a wall) before the scattering depth?
        let inner = nearest_hit(setup, ray, enter + eps(enter), leave - eps(leave))
            .filter(|(h, s)| !(h.primitive == hit.primitive && *s == source));
        if let Some((h, _)) = inner {
            if h.t < scatter {
                t_min = h.t - eps(h.t);
                continue;
            }
        }
        if scatter < leave {
            return Cast {
                t: scatter,
                normal: -ray.dir,
                primitive: hit.primitive,
                source,
                volumetric: true,
            };
        }
        t_min = leave + eps(leave);
    }
    Cast::MISS
}

/// Whether the depth camera's projector sees `point` (nothing nearer on the way).
fn projector_sees(setup: &ScanSetup<'_>, projector: &Point3<f64>, point: &Point3<f64>) -> bool {
    let to = point - projector;
    let dist = to.norm();
    if dist <= 0.0 {
        return true;
    }
    let ray = Ray {
        origin: *projector,
        dir: to / dist,
    };
    nearest_hit(setup, &ray, 0.0, dist * (1.0 - 1e-6) - 1e-4).is_none()
}

#[derive(Default)]
struct Measured {
    p: Vec<Point3<f64>>,
    t: Vec<Point3<f64>>,
    kind: Vec<ReturnKind>,
    r: Vec<f32>,
    c: Vec<Rgb>,
    k: Vec<f32>,
    id: Vec<u32>,
}

const CAST_SALT: u64 = 0xCA57_0000_0000_0001;
const MEASURE_SALT: u64 = 0x3EA5_0000_0000_0002;

/// Simulate one scan from a full [`ScanSetup`].
pub fn simulate(setup: &ScanSetup<'_>) -> SimScan {
    let sensor = setup.sensor;
    let model = *sensor.model();
    let lines = sensor.line_count();
    let world_from_sensor = setup.true_pose.world_from_sensor;
    let origin = setup.true_pose.position_in_world();
    let projector = match sensor {
        Sensor::DepthCamera(c) => Some(world_from_sensor * Point3::new(0.0, -c.baseline_m, 0.0)),
        _ => None,
    };
    let directions: Vec<Vec<Vector3<f64>>> = (0..lines)
        .into_par_iter()
        .map(|j| sensor.line_directions(j))
        .collect();
    let scan_u = setup.index as u64;
    let casts: Vec<Vec<Cast>> = directions
        .par_iter()
        .enumerate()
        .map(|(j, dirs)| {
            dirs.iter()
                .enumerate()
                .map(|(i, d_scan)| {
                    let mut rng = SplitMix64::new(
                        ray_seed(setup.seed, scan_u, j as u64, i as u64) ^ CAST_SALT,
                    );
                    let ray = Ray {
                        origin,
                        dir: world_from_sensor * d_scan,
                    };
                    let c = cast(setup, &ray, model.max_range_m, &mut rng);
                    match projector {
                        Some(pj) if c.is_hit() && !c.volumetric => {
                            if projector_sees(setup, &pj, &ray.at(c.t)) {
                                c
                            } else {
                                Cast::MISS
                            }
                        }
                        _ => c,
                    }
                })
                .collect()
        })
        .collect();
    let mixed_probability = model.mixed_pixel_probability(sensor.angular_step_rad());
    let per_line: Vec<Measured> = (0..lines)
        .into_par_iter()
        .map(|j| {
            let mut out = Measured::default();
            for (i, d_scan) in directions[j].iter().enumerate() {
                let mut rng = SplitMix64::new(
                    ray_seed(setup.seed, scan_u, j as u64, i as u64) ^ MEASURE_SALT,
                );
                let neighbours = [
                    i.checked_sub(1).and_then(|k| casts[j].get(k)),
                    casts[j].get(i + 1),
                    j.checked_sub(1).and_then(|l| casts[l].get(i)),
                    casts.get(j + 1).and_then(|l| l.get(i)),
                ];
                let ray = Ray {
                    origin,
                    dir: world_from_sensor * d_scan,
                };
                measure(
                    setup,
                    &model,
                    mixed_probability,
                    &casts[j][i],
                    &neighbours,
                    &ray,
                    d_scan,
                    &mut rng,
                    &mut out,
                );
            }
            out
        })
        .collect();
    let n: usize = per_line.iter().map(|l| l.p.len()).sum();
    let mut s = SimScan {
        name: format!("scan{:03}", setup.index),
        index: setup.index,
        world_from_scan: setup.recorded_pose,
        true_world_from_scan: world_from_sensor,
        points_in_scan: Vec::with_capacity(n),
        true_points_in_world: Vec::with_capacity(n),
        kind: Vec::with_capacity(n),
        reflectance: Vec::with_capacity(n),
        color: Vec::with_capacity(n),
        temperature: Vec::with_capacity(n),
        primitive: Vec::with_capacity(n),
        rays_cast: directions.iter().map(Vec::len).sum(),
    };
    for l in per_line {
        s.points_in_scan.extend(l.p);
        s.true_points_in_world.extend(l.t);
        s.kind.extend(l.kind);
        s.reflectance.extend(l.r);
        s.color.extend(l.c);
        s.temperature.extend(l.k);
        s.primitive.extend(l.id);
    }
    s
}

/// Air temperature given to spurious and no-echo returns (°C).
const AIR_TEMPERATURE_C: f32 = 12.0;

/// Pass 2 for one ray.
#[allow(clippy::too_many_arguments)]
fn measure(
    setup: &ScanSetup<'_>,
    model: &MeasurementModel,
    mixed_probability: f64,
    cast: &Cast,
    neighbours: &[Option<&Cast>; 4],
    ray: &Ray,
    d_scan: &Vector3<f64>,
    rng: &mut SplitMix64,
    out: &mut Measured,
) {
    // A fixed set of draws per ray, in a fixed order.
    let u_detect = rng.uniform();
    let u_spurious = rng.uniform();
    let u_spurious_range = rng.uniform();
    let u_mixed = rng.uniform();
    let u_mix = rng.uniform();
    let u_no_echo = rng.uniform();
    let n_range = rng.normal();
    let n_refl = rng.normal();
    let n_temp = rng.normal();
    let mut push = |range: f64, truth: Point3<f64>, kind, refl: f64, color: Rgb, temp: f32, id| {
        let range = model.quantise_range(range);
        let range = match setup.sensor {
            // A depth camera measures depth along its optical axis (x), quantised in disparity.
            Sensor::DepthCamera(c) if d_scan.x > 0.0 => {
                c.quantise_depth(range * d_scan.x) / d_scan.x
            }
            _ => range,
        };
        out.p.push(Point3::from(d_scan * range));
        out.t.push(truth);
        out.kind.push(kind);
        out.r.push((refl + 0.01 * n_refl).clamp(0.0, 1.0) as f32);
        out.c.push(color);
        out.k.push(temp + 0.1 * n_temp as f32);
        out.id.push(id);
    };
    let no_echo = |push: &mut dyn FnMut(f64, Point3<f64>, ReturnKind, f64, Rgb, f32, u32),
                   share: f64| {
        if u_no_echo < share {
            let r = model.max_range_m;
            push(
                r,
                ray.at(r),
                ReturnKind::NoEcho,
                0.0,
                [0, 0, 0],
                AIR_TEMPERATURE_C,
                u32::MAX,
            );
        }
    };
    // An isolated return (dust, insects, spray) in front of `limit`; true when one was pushed.
    let spurious = |push: &mut dyn FnMut(f64, Point3<f64>, ReturnKind, f64, Rgb, f32, u32),
                    limit: f64| {
        let lo = model.min_range_m;
        let hi = limit.min(model.isolated_return_max_range_m);
        let happens = u_spurious < model.isolated_return_share && hi > lo;
        if happens {
            let r = lo + u_spurious_range * (hi - lo);
            push(
                r,
                ray.at(r),
                ReturnKind::Spurious,
                0.05,
                [40, 40, 40],
                AIR_TEMPERATURE_C,
                u32::MAX,
            );
        }
        happens
    };
    if !cast.is_hit() {
        if !spurious(&mut push, model.max_range_m) {
            no_echo(&mut push, model.open_sky_reports);
        }
        return;
    }
    let scene = scene_of(setup, cast.source);
    let prim = &scene.primitives[cast.primitive as usize];
    let material = &scene.materials[prim.material as usize];
    // Volumetric returns come from leaves of every orientation: mean |cos| of ½.
    let cos_inc = if cast.volumetric {
        0.5
    } else {
        cast.normal.dot(&ray.dir).abs()
    };
    let albedo = material.albedo as f64;
    if cast.t < model.min_range_m
        || u_detect >= model.detection_probability(cast.t, albedo, cos_inc)
    {
        no_echo(&mut push, model.max_range_reports);
        return;
    }
    let hit_point = ray.at(cast.t);
    if spurious(&mut push, cast.t) {
        return;
    }
    let mut kind = match (cast.source, cast.volumetric) {
        (Source::Moving, _) => ReturnKind::Moving,
        (Source::Platform, _) => ReturnKind::Platform,
        (Source::Static, true) => ReturnKind::Vegetation,
        (Source::Static, false) => ReturnKind::Surface,
    };
    let mut range = cast.t;
    let mut truth = hit_point;
    if !cast.volumetric && u_mixed < mixed_probability {
        let jump = model.edge_jump_m(cast.t);
        // A depth edge: the neighbouring ray is on another surface, at another depth (a
        // continuous surface seen at a grazing angle is not an edge; its spread is noise).
        if let Some(other) = neighbours.iter().flatten().find(|n| {
            n.is_hit()
                && (n.primitive != cast.primitive || n.source != cast.source)
                && (n.t - cast.t).abs() > jump
        }) {
            range = cast.t + u_mix * (other.t - cast.t);
            truth = ray.at(range);
            kind = ReturnKind::Mixed;
        }
    }
    let noisy = range + model.noise_sigma(range, cos_inc) * n_range;
    let shade = 0.55 + 0.45 * cos_inc;
    let color = material
        .color
        .map(|v| (v as f64 * shade).round().clamp(0.0, 255.0) as u8);
    let temp = scene.temperature_at(cast.primitive, &hit_point, &cast.normal);
    let id = if cast.source == Source::Static {
        cast.primitive
    } else {
        u32::MAX
    };
    push(noisy, truth, kind, albedo * cos_inc, color, temp, id);
}
