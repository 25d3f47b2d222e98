//! A scene: analytic primitives with materials, a bounding-volume hierarchy over them for fast
//! ray casting and exact nearest-surface queries, a smooth temperature field and the tessellated
//! ground-truth mesh.

use mb_core::{Aabb, Rgb, TriangleMesh};
use nalgebra::{Point3, Vector3};

use crate::shape::{Ray, Shape};

/// Index of a [`Material`] in [`Scene::materials`].
pub type MaterialId = u16;

/// Surface properties that drive the simulated attributes.
#[derive(Debug, Clone, PartialEq)]
pub struct Material {
    /// Name, e.g. `"plaster"`.
    pub name: String,
    /// Diffuse albedo in `[0, 1]` at the laser wavelength: reflectance = albedo · cos(incidence).
    pub albedo: f32,
    /// Colour.
    pub color: Rgb,
    /// Mean surface temperature in °C.
    pub temperature_c: f32,
    /// Amplitude of the smooth spatial temperature variation in °C.
    pub temperature_variation_c: f32,
    /// Mean free path of a laser ray inside the primitive (metres) for volumetric scatterers
    /// such as foliage: returns come from an exponentially distributed depth inside the volume
    /// and some rays pass through. 0 for an opaque surface.
    pub mean_free_path_m: f64,
}

impl Material {
    /// A material.
    pub fn new(
        name: &str,
        albedo: f32,
        color: Rgb,
        temperature_c: f32,
        temperature_variation_c: f32,
    ) -> Self {
        Self {
            name: name.into(),
            albedo,
            color,
            temperature_c,
            temperature_variation_c,
            mean_free_path_m: 0.0,
        }
    }

    /// The material as a volumetric scatterer with the given mean free path (metres).
    pub fn volumetric(mut self, mean_free_path_m: f64) -> Self {
        self.mean_free_path_m = mean_free_path_m.max(0.0);
        self
    }

    /// True for a volumetric scatterer.
    pub fn is_volumetric(&self) -> bool {
        self.mean_free_path_m > 0.0
    }
}

/// One primitive of a scene: a shape and its material.
#[derive(Debug, Clone, PartialEq)]
pub struct Primitive {
    /// The surface.
    pub shape: Shape,
    /// Its material.
    pub material: MaterialId,
}

/// Parameters of the smooth temperature field `T(p) = T_material + A·f(p) + solar·max(0, n·sun)`
/// where `f` is a product of sinusoids with per-primitive phases.
#[derive(Debug, Clone, PartialEq)]
pub struct ThermalModel {
    /// Wavelengths of the spatial variation along x, y, z in metres.
    pub wavelengths_m: [f64; 3],
    /// Unit direction towards the sun (world frame).
    pub sun_direction: Vector3<f64>,
    /// Extra warming of a surface facing the sun, °C.
    pub solar_gain_c: f64,
    /// Seed of the per-primitive phases (part of the recipe, not of the measurement seed).
    pub phase_seed: u64,
}

impl Default for ThermalModel {
    fn default() -> Self {
        Self {
            wavelengths_m: [17.0, 23.0, 9.0],
            sun_direction: Vector3::new(0.3, -0.6, 0.74).normalize(),
            solar_gain_c: 4.0,
            phase_seed: 1,
        }
    }
}

/// A ray's first hit in a scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SceneHit {
    /// Ray parameter (distance from the ray origin, metres).
    pub t: f64,
    /// Hit point in the world frame (exactly on the surface up to rounding).
    pub point: Point3<f64>,
    /// Outward unit normal of the surface hit.
    pub normal: Vector3<f64>,
    /// Index of the primitive hit.
    pub primitive: u32,
}

/// The closest surface point to a query.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Closest {
    /// Closest point on the scene's surface.
    pub point: Point3<f64>,
    /// Its distance from the query.
    pub distance: f64,
    /// Index of the primitive it lies on.
    pub primitive: u32,
}

#[derive(Debug, Clone, Copy)]
struct Node {
    min: [f64; 3],
    max: [f64; 3],
    /// Leaf: first index into `order`; inner: index of the left child (right = left + 1).
    start: u32,
    /// Leaf: number of primitives (> 0); inner: 0.
    count: u32,
}

/// A scene of analytic primitives. Build with [`SceneBuilder`].
#[derive(Debug, Clone)]
pub struct Scene {
    /// Name of the scene (the recipe name).
    pub name: String,
    /// Materials referenced by the primitives.
    pub materials: Vec<Material>,
    /// The primitives.
    pub primitives: Vec<Primitive>,
    /// The temperature field.
    pub thermal: ThermalModel,
    phases: Vec<[f64; 3]>,
    nodes: Vec<Node>,
    order: Vec<u32>,
}

/// Collects materials and primitives, then builds the [`Scene`] with its BVH.
#[derive(Debug, Clone, Default)]
pub struct SceneBuilder {
    name: String,
    materials: Vec<Material>,
    primitives: Vec<Primitive>,
    thermal: ThermalModel,
}

impl SceneBuilder {
    /// An empty builder.
    pub fn new(name: &str) -> Self {
        Self {
            name: name.into(),
            ..Self::default()
        }
    }

    /// A builder that starts with `materials` (e.g. a scene's, for objects that move between
    /// scans and must share its material ids).
    pub fn with_materials(name: &str, materials: Vec<Material>) -> Self {
        Self {
            name: name.into(),
            materials,
            ..Self::default()
        }
    }

    /// Move every primitive added so far rigidly by `motion` (e.g. into the frame of the first
    /// scan).
    pub fn transform(&mut self, motion: &nalgebra::Isometry3<f64>) -> &mut Self {
        for p in &mut self.primitives {
            p.shape = p.shape.transformed(motion);
        }
        self.thermal.sun_direction = motion.rotation * self.thermal.sun_direction;
        self
    }

    /// Register a material, returning its id.
    pub fn material(&mut self, m: Material) -> MaterialId {
        self.materials.push(m);
        (self.materials.len() - 1) as MaterialId
    }

    /// Add one primitive.
    pub fn add(&mut self, shape: Shape, material: MaterialId) -> &mut Self {
        self.primitives.push(Primitive { shape, material });
        self
    }

    /// Add several primitives (a composite object).
    pub fn extend(&mut self, parts: impl IntoIterator<Item = (Shape, MaterialId)>) -> &mut Self {
        for (shape, material) in parts {
            self.add(shape, material);
        }
        self
    }

    /// Number of primitives added so far.
    pub fn primitive_count(&self) -> usize {
        self.primitives.len()
    }

    /// Set the temperature field.
    pub fn thermal(&mut self, t: ThermalModel) -> &mut Self {
        self.thermal = t;
        self
    }

    /// Build the scene and its BVH. Primitives referring to unknown materials get material 0
    /// (a grey default is added when there are no materials at all).
    pub fn build(self) -> Scene {
        let mut materials = self.materials;
        if materials.is_empty() {
            materials.push(Material::new("default", 0.5, [128, 128, 128], 15.0, 1.0));
        }
        let mut primitives = self.primitives;
        for p in &mut primitives {
            if p.material as usize >= materials.len() {
                p.material = 0;
            }
        }
        let mut rng = mb_core::synth::SplitMix64::new(self.thermal.phase_seed);
        let phases = primitives
            .iter()
            .map(|_| {
                let t = std::f64::consts::TAU;
                [rng.range(0.0, t), rng.range(0.0, t), rng.range(0.0, t)]
            })
            .collect();
        let mut scene = Scene {
            name: self.name,
            materials,
            primitives,
            thermal: self.thermal,
            phases,
            nodes: Vec::new(),
            order: Vec::new(),
        };
        scene.build_bvh();
        scene
    }
}

fn to_arr(p: &Point3<f64>) -> [f64; 3] {
    [p.x, p.y, p.z]
}

const LEAF_SIZE: usize = 4;

impl Scene {
    fn build_bvh(&mut self) {
        let n = self.primitives.len();
        self.order = (0..n as u32).collect();
        self.nodes.clear();
        if n == 0 {
            return;
        }
        let boxes: Vec<Aabb> = self.primitives.iter().map(|p| p.shape.aabb()).collect();
        let centroids: Vec<Point3<f64>> = boxes
            .iter()
            .map(|b| nalgebra::center(&b.min, &b.max))
            .collect();
        self.nodes.push(Node {
            min: [0.0; 3],
            max: [0.0; 3],
            start: 0,
            count: 0,
        });
        // Iterative build: (node index, start, end).
        let mut stack = vec![(0usize, 0usize, n)];
        while let Some((ni, start, end)) = stack.pop() {
            let mut b = boxes[self.order[start] as usize];
            for &i in &self.order[start + 1..end] {
                b = b.union(&boxes[i as usize]);
            }
            self.nodes[ni].min = to_arr(&b.min);
            self.nodes[ni].max = to_arr(&b.max);
            if end - start <= LEAF_SIZE {
                self.nodes[ni].start = start as u32;
                self.nodes[ni].count = (end - start) as u32;
                continue;
            }
            // Split at the median centroid along the widest centroid axis.
            let mut cmin = centroids[self.order[start] as usize];
            let mut cmax = cmin;
            for &i in &self.order[start..end] {
                cmin = cmin.inf(&centroids[i as usize]);
                cmax = cmax.sup(&centroids[i as usize]);
            }
            let ext = cmax - cmin;
            let axis = if ext.x >= ext.y && ext.x >= ext.z {
                0
            } else if ext.y >= ext.z {
                1
            } else {
                2
            };
            let mid = (start + end) / 2;
            self.order[start..end].select_nth_unstable_by(mid - start, |&a, &b| {
                centroids[a as usize][axis]
                    .total_cmp(&centroids[b as usize][axis])
                    .then(a.cmp(&b))
            });
            let left = self.nodes.len();
            for _ in 0..2 {
                self.nodes.push(Node {
                    min: [0.0; 3],
                    max: [0.0; 3],
                    start: 0,
                    count: 0,
                });
            }
            self.nodes[ni].start = left as u32;
            self.nodes[ni].count = 0;
            stack.push((left, start, mid));
            stack.push((left + 1, mid, end));
        }
    }

    /// Number of BVH nodes (for diagnostics).
    pub fn bvh_node_count(&self) -> usize {
        self.nodes.len()
    }

    /// Bounds of the whole scene, `None` when empty.
    pub fn bounds(&self) -> Option<Aabb> {
        self.nodes.first().map(|n| Aabb {
            min: Point3::from(n.min),
            max: Point3::from(n.max),
        })
    }

    /// First hit of `ray` with `t` in `(t_min, t_max]` (BVH traversal).
    pub fn raycast(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<SceneHit> {
        if self.nodes.is_empty() {
            return None;
        }
        let o = [ray.origin.x, ray.origin.y, ray.origin.z];
        let inv = [1.0 / ray.dir.x, 1.0 / ray.dir.y, 1.0 / ray.dir.z];
        let slab = |n: &Node, t_far: f64| -> Option<f64> {
            let mut lo = t_min;
            let mut hi = t_far;
            for i in 0..3 {
                let mut t1 = (n.min[i] - o[i]) * inv[i];
                let mut t2 = (n.max[i] - o[i]) * inv[i];
                if t1 > t2 {
                    std::mem::swap(&mut t1, &mut t2);
                }
                // NaN (0 * inf when the origin lies on a slab plane) must not cull: max/min ignore NaN.
                lo = lo.max(t1);
                hi = hi.min(t2);
            }
            (lo <= hi).then_some(lo)
        };
        let mut best_t = t_max;
        let mut best: Option<(f64, Vector3<f64>, u32)> = None;
        let mut stack: Vec<u32> = Vec::with_capacity(64);
        if slab(&self.nodes[0], best_t).is_some() {
            stack.push(0);
        }
        while let Some(ni) = stack.pop() {
            let n = &self.nodes[ni as usize];
            if n.count > 0 {
                for &pi in &self.order[n.start as usize..(n.start + n.count) as usize] {
                    if let Some(h) = self.primitives[pi as usize]
                        .shape
                        .intersect(ray, t_min, best_t)
                    {
                        if h.t < best_t || best.is_none() {
                            best_t = h.t;
                            best = Some((h.t, h.normal, pi));
                        }
                    }
                }
                continue;
            }
            let (l, r) = (n.start, n.start + 1);
            let tl = slab(&self.nodes[l as usize], best_t);
            let tr = slab(&self.nodes[r as usize], best_t);
            match (tl, tr) {
                (Some(a), Some(b)) => {
                    // Push the far child first so the near one is processed first.
                    if a <= b {
                        stack.push(r);
                        stack.push(l);
                    } else {
                        stack.push(l);
                        stack.push(r);
                    }
                }
                (Some(_), None) => stack.push(l),
                (None, Some(_)) => stack.push(r),
                (None, None) => {}
            }
        }
        best.map(|(t, normal, primitive)| SceneHit {
            t,
            point: ray.at(t),
            normal,
            primitive,
        })
    }

    /// [`Scene::raycast`] by testing every primitive: the brute-force oracle.
    pub fn raycast_linear(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<SceneHit> {
        let mut best: Option<SceneHit> = None;
        for (i, p) in self.primitives.iter().enumerate() {
            let limit = best.map_or(t_max, |b| b.t);
            if let Some(h) = p.shape.intersect(ray, t_min, limit) {
                if best.is_none_or(|b| h.t < b.t) {
                    best = Some(SceneHit {
                        t: h.t,
                        point: ray.at(h.t),
                        normal: h.normal,
                        primitive: i as u32,
                    });
                }
            }
        }
        best
    }

    /// The exact closest surface point to `p_in_world`, `None` for an empty scene.
    pub fn closest(&self, p_in_world: &Point3<f64>) -> Option<Closest> {
        if self.nodes.is_empty() {
            return None;
        }
        let p = p_in_world;
        let box_d2 = |n: &Node| -> f64 {
            let mut d2 = 0.0;
            for i in 0..3 {
                let v = p[i];
                let d = if v < n.min[i] {
                    n.min[i] - v
                } else if v > n.max[i] {
                    v - n.max[i]
                } else {
                    0.0
                };
                d2 += d * d;
            }
            d2
        };
        let mut best = Closest {
            point: *p,
            distance: f64::INFINITY,
            primitive: u32::MAX,
        };
        let mut best_d2 = f64::INFINITY;
        let mut stack: Vec<(u32, f64)> = Vec::with_capacity(64);
        stack.push((0, box_d2(&self.nodes[0])));
        while let Some((ni, lb)) = stack.pop() {
            if lb > best_d2 {
                continue;
            }
            let n = &self.nodes[ni as usize];
            if n.count > 0 {
                for &pi in &self.order[n.start as usize..(n.start + n.count) as usize] {
                    let c = self.primitives[pi as usize].shape.closest_point(p);
                    let d2 = (c - p).norm_squared();
                    if d2 < best_d2 || (d2 == best_d2 && pi < best.primitive) {
                        best_d2 = d2;
                        best = Closest {
                            point: c,
                            distance: d2.sqrt(),
                            primitive: pi,
                        };
                    }
                }
                continue;
            }
            let (l, r) = (n.start, n.start + 1);
            let dl = box_d2(&self.nodes[l as usize]);
            let dr = box_d2(&self.nodes[r as usize]);
            if dl <= dr {
                stack.push((r, dr));
                stack.push((l, dl));
            } else {
                stack.push((l, dl));
                stack.push((r, dr));
            }
        }
        Some(best)
    }

    /// [`Scene::closest`] over every primitive: the brute-force oracle.
    pub fn closest_linear(&self, p_in_world: &Point3<f64>) -> Option<Closest> {
        let mut best: Option<Closest> = None;
        for (i, prim) in self.primitives.iter().enumerate() {
            let c = prim.shape.closest_point(p_in_world);
            let d = (c - p_in_world).norm();
            if best.is_none_or(|b| d < b.distance) {
                best = Some(Closest {
                    point: c,
                    distance: d,
                    primitive: i as u32,
                });
            }
        }
        best
    }

    /// Exact distance from `p_in_world` to the nearest primitive surface (∞ for an empty scene).
    ///
    /// Faces shared by touching primitives (a window reveal box against the wall slab behind
    /// it) count as surface too; they are inside the solid, where no measured point lies.
    pub fn distance(&self, p_in_world: &Point3<f64>) -> f64 {
        self.closest(p_in_world)
            .map_or(f64::INFINITY, |c| c.distance)
    }

    /// The exact closest surface point (`None` for an empty scene).
    pub fn closest_point(&self, p_in_world: &Point3<f64>) -> Option<Point3<f64>> {
        self.closest(p_in_world).map(|c| c.point)
    }

    /// Temperature (°C) of primitive `primitive` at surface point `p` with outward normal `n`.
    pub fn temperature_at(&self, primitive: u32, p: &Point3<f64>, n: &Vector3<f64>) -> f32 {
        let Some(prim) = self.primitives.get(primitive as usize) else {
            return f32::NAN;
        };
        let m = &self.materials[prim.material as usize];
        let ph = self.phases[primitive as usize];
        let w = self.thermal.wavelengths_m;
        let tau = std::f64::consts::TAU;
        let f = 0.6 * (tau * p.x / w[0] + ph[0]).sin() * (tau * p.y / w[1] + ph[1]).cos()
            + 0.4 * (tau * p.z / w[2] + ph[2]).sin();
        let solar = self.thermal.solar_gain_c * n.dot(&self.thermal.sun_direction).max(0.0);
        (m.temperature_c as f64 + m.temperature_variation_c as f64 * f + solar) as f32
    }

    /// Total surface area of all primitives (m²).
    pub fn surface_area(&self) -> f64 {
        self.primitives.iter().map(|p| p.shape.area()).sum()
    }

    /// `n` area-uniform random points on the scene's surface (all of it, also faces no sensor
    /// sees), deterministic for `seed`.
    pub fn sample_surface(&self, n: usize, seed: u64) -> Vec<Point3<f64>> {
        let areas: Vec<f64> = self.primitives.iter().map(|p| p.shape.area()).collect();
        let total: f64 = areas.iter().sum();
        if total <= 0.0 || n == 0 {
            return Vec::new();
        }
        let mut cum = Vec::with_capacity(areas.len());
        let mut acc = 0.0;
        for a in &areas {
            acc += a;
            cum.push(acc);
        }
        let mut rng = mb_core::synth::SplitMix64::new(seed);
        (0..n)
            .map(|_| {
                let x = rng.uniform() * total;
                let k = cum.partition_point(|&c| c <= x).min(areas.len() - 1);
                self.primitives[k]
                    .shape
                    .sample(rng.uniform(), rng.uniform(), rng.uniform())
            })
            .collect()
    }

    /// A tessellated ground-truth mesh of every primitive (world frame, metres) with per-face
    /// material colours and a `temperature` face scalar. Curved surfaces use `segments` around
    /// (spheres and cylinders are polygonal here; exact metrics use [`Scene::distance`]).
    pub fn ground_truth_mesh_with(&self, segments: usize) -> TriangleMesh {
        let mut mesh = TriangleMesh::default();
        let mut colors = Vec::new();
        let mut temps = Vec::new();
        for (i, p) in self.primitives.iter().enumerate() {
            let t0 = mesh.triangles.len();
            p.shape
                .tessellate(segments, &mut mesh.vertices, &mut mesh.triangles);
            let m = &self.materials[p.material as usize];
            for tri in &mesh.triangles[t0..] {
                let c = nalgebra::center(
                    &mesh.vertices[tri[0] as usize],
                    &nalgebra::center(
                        &mesh.vertices[tri[1] as usize],
                        &mesh.vertices[tri[2] as usize],
                    ),
                );
                let n = p.shape.normal_at(&c);
                temps.push(self.temperature_at(i as u32, &c, &n));
                colors.push(m.color);
            }
        }
        let normals = mesh
            .triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| mesh.vertices[i as usize]);
                let n = (b - a).cross(&(c - a));
                let l = n.norm();
                if l > 0.0 {
                    (n / l).cast::<f32>()
                } else {
                    Vector3::z()
                }
            })
            .collect();
        mesh.face_normals = Some(normals);
        mesh.face_colors = Some(colors);
        mesh.face_scalars.push(mb_core::FaceScalar {
            name: "temperature".into(),
            values: temps,
        });
        mesh
    }

    /// [`Scene::ground_truth_mesh_with`] 32 segments.
    pub fn ground_truth_mesh(&self) -> TriangleMesh {
        self.ground_truth_mesh_with(32)
    }
}
