//! Analytic primitives with exact closest-point, distance and ray queries.
//!
//! Every shape is a closed surface (the rectangle is a two-sided patch). All queries work in the
//! world frame (metres). Solid shapes (cuboid, cylinder, sphere) report the closest point *on
//! their surface* also for query points inside them, so `distance` is the unsigned distance to the
//! surface, never zero inside the solid.

use mb_core::Aabb;
use nalgebra::{Isometry3, Point3, Rotation3, Unit, Vector3};

/// A ray `origin + t * dir`, `dir` of unit length, in the world frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray {
    /// Start of the ray.
    pub origin: Point3<f64>,
    /// Unit direction.
    pub dir: Vector3<f64>,
}

impl Ray {
    /// A ray; `dir` is normalised here.
    pub fn new(origin: Point3<f64>, dir: Vector3<f64>) -> Self {
        Self {
            origin,
            dir: dir.normalize(),
        }
    }

    /// The point at parameter `t`.
    pub fn at(&self, t: f64) -> Point3<f64> {
        self.origin + self.dir * t
    }
}

/// Where a ray meets a shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShapeHit {
    /// Ray parameter (metres along the ray).
    pub t: f64,
    /// Outward unit surface normal at the hit (for a rectangle: `u × v`).
    pub normal: Vector3<f64>,
}

/// An oriented rectangle: `center + a·u + b·v`, `|a| ≤ half_u`, `|b| ≤ half_v`. Two-sided.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rect {
    /// Centre.
    pub center: Point3<f64>,
    /// First in-plane unit axis.
    pub u: Vector3<f64>,
    /// Second in-plane unit axis, orthogonal to `u`.
    pub v: Vector3<f64>,
    /// Half extent along `u`.
    pub half_u: f64,
    /// Half extent along `v`.
    pub half_v: f64,
}

impl Rect {
    /// A rectangle; `u` and `v` are orthonormalised (Gram–Schmidt) here.
    pub fn new(
        center: Point3<f64>,
        u: Vector3<f64>,
        v: Vector3<f64>,
        half_u: f64,
        half_v: f64,
    ) -> Self {
        let u = u.normalize();
        let v = (v - u * u.dot(&v)).normalize();
        Self {
            center,
            u,
            v,
            half_u,
            half_v,
        }
    }

    /// An axis-aligned horizontal rectangle `[x0,x1]×[y0,y1]` at height `z`, normal up (+z) or
    /// down.
    pub fn horizontal(x0: f64, x1: f64, y0: f64, y1: f64, z: f64, normal_up: bool) -> Self {
        let (u, v) = if normal_up {
            (Vector3::x(), Vector3::y())
        } else {
            (Vector3::y(), Vector3::x())
        };
        Self::new(
            Point3::new((x0 + x1) / 2.0, (y0 + y1) / 2.0, z),
            u,
            v,
            (x1 - x0).abs() / 2.0,
            (y1 - y0).abs() / 2.0,
        )
    }

    /// Unit normal `u × v`.
    pub fn normal(&self) -> Vector3<f64> {
        self.u.cross(&self.v)
    }
}

/// An oriented box (cuboid): `center + rotation * q`, `|q_i| ≤ half_extents_i`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cuboid {
    /// Centre.
    pub center: Point3<f64>,
    /// Orientation: maps box-local axes to world axes.
    pub world_from_local: Rotation3<f64>,
    /// Half edge lengths along the local axes.
    pub half_extents: Vector3<f64>,
}

impl Cuboid {
    /// An axis-aligned box from its min and max corners.
    pub fn from_corners(a: Point3<f64>, b: Point3<f64>) -> Self {
        let min = a.inf(&b);
        let max = a.sup(&b);
        Self {
            center: nalgebra::center(&min, &max),
            world_from_local: Rotation3::identity(),
            half_extents: (max - min) / 2.0,
        }
    }

    /// A box with half extents `half`, rotated by `yaw` (radians, about +z) around its centre.
    pub fn yawed(center: Point3<f64>, half: Vector3<f64>, yaw: f64) -> Self {
        Self {
            center,
            world_from_local: Rotation3::from_axis_angle(&Vector3::z_axis(), yaw),
            half_extents: half,
        }
    }
}

/// A capped solid cylinder: axis from `base` along unit `axis` for `height`, radius `radius`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cylinder {
    /// Centre of the bottom cap.
    pub base: Point3<f64>,
    /// Unit axis.
    pub axis: Unit<Vector3<f64>>,
    /// Radius.
    pub radius: f64,
    /// Length along the axis.
    pub height: f64,
}

impl Cylinder {
    /// A vertical cylinder standing on `base`.
    pub fn vertical(base: Point3<f64>, radius: f64, height: f64) -> Self {
        Self {
            base,
            axis: Vector3::z_axis(),
            radius,
            height,
        }
    }

    /// A cylinder between two points (a pipe).
    pub fn between(a: Point3<f64>, b: Point3<f64>, radius: f64) -> Self {
        let d = b - a;
        Self {
            base: a,
            axis: Unit::new_normalize(d),
            radius,
            height: d.norm(),
        }
    }

    /// Two unit vectors orthogonal to the axis and to each other (`e1 × e2 = axis`).
    pub fn radial_axes(&self) -> (Vector3<f64>, Vector3<f64>) {
        orthonormal_pair(&self.axis)
    }
}

/// A sphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere {
    /// Centre.
    pub center: Point3<f64>,
    /// Radius.
    pub radius: f64,
}

/// One analytic surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    /// A two-sided rectangle.
    Rect(Rect),
    /// An oriented box.
    Cuboid(Cuboid),
    /// A capped cylinder.
    Cylinder(Cylinder),
    /// A sphere.
    Sphere(Sphere),
}

/// Two unit vectors `(e1, e2)` with `e1 × e2 = n` for a unit `n`.
pub(crate) fn orthonormal_pair(n: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let helper = if n.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let e1 = helper.cross(n).normalize();
    let e2 = n.cross(&e1);
    (e1, e2)
}

/// Solve `|o + t d|² = r²` (2-D or 3-D, `o`, `d` given as their dot products) for the roots,
/// after shifting the origin to the point of closest approach for accuracy. Returns the roots
/// in ascending order relative to the unshifted origin.
fn quadratic_roots(oo: f64, od: f64, dd: f64, r: f64) -> Option<(f64, f64)> {
    if dd < 1e-300 {
        return None;
    }
    // Closest approach at t0 = -od/dd; squared distance there:
    let t0 = -od / dd;
    let m2 = (oo - od * od / dd).max(0.0);
    let rem = r * r - m2;
    if rem < 0.0 {
        return None;
    }
    let half = (rem / dd).sqrt();
    Some((t0 - half, t0 + half))
}

impl Shape {
    /// The same surface moved rigidly by `motion` (world to world).
    pub fn transformed(&self, motion: &Isometry3<f64>) -> Shape {
        let r = motion.rotation;
        match self {
            Shape::Rect(x) => Shape::Rect(Rect {
                center: motion * x.center,
                u: r * x.u,
                v: r * x.v,
                ..*x
            }),
            Shape::Cuboid(c) => Shape::Cuboid(Cuboid {
                center: motion * c.center,
                world_from_local: r.to_rotation_matrix() * c.world_from_local,
                half_extents: c.half_extents,
            }),
            Shape::Cylinder(c) => Shape::Cylinder(Cylinder {
                base: motion * c.base,
                axis: Unit::new_normalize(r * c.axis.into_inner()),
                ..*c
            }),
            Shape::Sphere(s) => Shape::Sphere(Sphere {
                center: motion * s.center,
                radius: s.radius,
            }),
        }
    }

    /// Axis-aligned bounds.
    pub fn aabb(&self) -> Aabb {
        match self {
            Shape::Rect(r) => {
                let a = r.u * r.half_u;
                let b = r.v * r.half_v;
                let ext = Vector3::new(
                    a.x.abs() + b.x.abs(),
                    a.y.abs() + b.y.abs(),
                    a.z.abs() + b.z.abs(),
                );
                Aabb {
                    min: r.center - ext,
                    max: r.center + ext,
                }
            }
            Shape::Cuboid(c) => {
                let m = c.world_from_local.matrix();
                let h = c.half_extents;
                let ext = Vector3::from_fn(|i, _| {
                    m[(i, 0)].abs() * h.x + m[(i, 1)].abs() * h.y + m[(i, 2)].abs() * h.z
                });
                Aabb {
                    min: c.center - ext,
                    max: c.center + ext,
                }
            }
            Shape::Cylinder(c) => {
                let a = c.axis.into_inner();
                let top = c.base + a * c.height;
                let ext = Vector3::from_fn(|i, _| c.radius * (1.0 - a[i] * a[i]).max(0.0).sqrt());
                Aabb {
                    min: c.base.inf(&top) - ext,
                    max: c.base.sup(&top) + ext,
                }
            }
            Shape::Sphere(s) => {
                let ext = Vector3::repeat(s.radius);
                Aabb {
                    min: s.center - ext,
                    max: s.center + ext,
                }
            }
        }
    }

    /// The exact closest point of the surface to `p`.
    pub fn closest_point(&self, p: &Point3<f64>) -> Point3<f64> {
        match self {
            Shape::Rect(r) => {
                let q = p - r.center;
                let a = q.dot(&r.u).clamp(-r.half_u, r.half_u);
                let b = q.dot(&r.v).clamp(-r.half_v, r.half_v);
                r.center + r.u * a + r.v * b
            }
            Shape::Cuboid(c) => {
                let mut q = c.world_from_local.inverse_transform_vector(&(p - c.center));
                let h = c.half_extents;
                let outside = (0..3).any(|i| q[i].abs() > h[i]);
                if outside {
                    for i in 0..3 {
                        q[i] = q[i].clamp(-h[i], h[i]);
                    }
                } else {
                    let mut best = 0;
                    let mut best_gap = f64::INFINITY;
                    for i in 0..3 {
                        let gap = h[i] - q[i].abs();
                        if gap < best_gap {
                            best_gap = gap;
                            best = i;
                        }
                    }
                    q[best] = if q[best] < 0.0 { -h[best] } else { h[best] };
                }
                c.center + c.world_from_local * q
            }
            Shape::Cylinder(c) => {
                let a = c.axis.into_inner();
                let q = p - c.base;
                let s = q.dot(&a);
                let w = q - a * s;
                let rho = w.norm();
                let dir = if rho > 1e-300 {
                    w / rho
                } else {
                    c.radial_axes().0
                };
                let outside = rho > c.radius || s < 0.0 || s > c.height;
                let (rc, sc) = if outside {
                    (rho.min(c.radius), s.clamp(0.0, c.height))
                } else {
                    let side = c.radius - rho;
                    let bottom = s;
                    let top = c.height - s;
                    if side <= bottom && side <= top {
                        (c.radius, s)
                    } else if bottom <= top {
                        (rho, 0.0)
                    } else {
                        (rho, c.height)
                    }
                };
                c.base + a * sc + dir * rc
            }
            Shape::Sphere(s) => {
                let d = p - s.center;
                let n = d.norm();
                let dir = if n > 1e-300 { d / n } else { Vector3::z() };
                s.center + dir * s.radius
            }
        }
    }

    /// Exact unsigned distance from `p` to the surface.
    pub fn distance(&self, p: &Point3<f64>) -> f64 {
        match self {
            Shape::Sphere(s) => ((p - s.center).norm() - s.radius).abs(),
            _ => (self.closest_point(p) - p).norm(),
        }
    }

    /// First intersection with `t` in `(t_min, t_max]`, if any.
    pub fn intersect(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<ShapeHit> {
        let hit = match self {
            Shape::Rect(r) => {
                let n = r.normal();
                let denom = ray.dir.dot(&n);
                if denom.abs() < 1e-14 {
                    return None;
                }
                let t = (r.center - ray.origin).dot(&n) / denom;
                if !(t > t_min && t <= t_max) {
                    return None;
                }
                let q = ray.at(t) - r.center;
                if q.dot(&r.u).abs() > r.half_u || q.dot(&r.v).abs() > r.half_v {
                    return None;
                }
                ShapeHit { t, normal: n }
            }
            Shape::Cuboid(c) => {
                let o = c
                    .world_from_local
                    .inverse_transform_vector(&(ray.origin - c.center));
                let d = c.world_from_local.inverse_transform_vector(&ray.dir);
                let h = c.half_extents;
                let mut t_near = f64::NEG_INFINITY;
                let mut t_far = f64::INFINITY;
                let mut near_axis = 0usize;
                let mut far_axis = 0usize;
                for i in 0..3 {
                    if d[i].abs() < 1e-300 {
                        if o[i].abs() > h[i] {
                            return None;
                        }
                        continue;
                    }
                    let inv = 1.0 / d[i];
                    let mut t1 = (-h[i] - o[i]) * inv;
                    let mut t2 = (h[i] - o[i]) * inv;
                    if t1 > t2 {
                        std::mem::swap(&mut t1, &mut t2);
                    }
                    if t1 > t_near {
                        t_near = t1;
                        near_axis = i;
                    }
                    if t2 < t_far {
                        t_far = t2;
                        far_axis = i;
                    }
                }
                if t_near > t_far {
                    return None;
                }
                let (t, axis, sign) = if t_near > t_min {
                    (t_near, near_axis, -d[near_axis].signum())
                } else if t_far > t_min {
                    (t_far, far_axis, d[far_axis].signum())
                } else {
                    return None;
                };
                if t > t_max {
                    return None;
                }
                let mut n_local = Vector3::zeros();
                n_local[axis] = sign;
                ShapeHit {
                    t,
                    normal: c.world_from_local * n_local,
                }
            }
            Shape::Cylinder(c) => {
                let a = c.axis.into_inner();
                let (e1, e2) = c.radial_axes();
                let q = ray.origin - c.base;
                let o = Vector3::new(q.dot(&e1), q.dot(&e2), q.dot(&a));
                let d = Vector3::new(ray.dir.dot(&e1), ray.dir.dot(&e2), ray.dir.dot(&a));
                let mut best: Option<ShapeHit> = None;
                let mut consider = |t: f64, normal: Vector3<f64>| {
                    if t > t_min && t <= t_max && best.is_none_or(|b| t < b.t) {
                        best = Some(ShapeHit { t, normal });
                    }
                };
                let oo = o.x * o.x + o.y * o.y;
                let od = o.x * d.x + o.y * d.y;
                let dd = d.x * d.x + d.y * d.y;
                if let Some((t1, t2)) = quadratic_roots(oo, od, dd, c.radius) {
                    for t in [t1, t2] {
                        let z = o.z + t * d.z;
                        if (0.0..=c.height).contains(&z) {
                            let x = o.x + t * d.x;
                            let y = o.y + t * d.y;
                            let n = (e1 * x + e2 * y).normalize();
                            consider(t, n);
                        }
                    }
                }
                if d.z.abs() > 1e-300 {
                    for (z, n) in [(0.0, -a), (c.height, a)] {
                        let t = (z - o.z) / d.z;
                        let x = o.x + t * d.x;
                        let y = o.y + t * d.y;
                        if x * x + y * y <= c.radius * c.radius {
                            consider(t, n);
                        }
                    }
                }
                return best;
            }
            Shape::Sphere(s) => {
                let q = ray.origin - s.center;
                let (t1, t2) = quadratic_roots(q.dot(&q), q.dot(&ray.dir), 1.0, s.radius)?;
                let t = if t1 > t_min { t1 } else { t2 };
                if !(t > t_min && t <= t_max) {
                    return None;
                }
                ShapeHit {
                    t,
                    normal: (ray.at(t) - s.center).normalize(),
                }
            }
        };
        Some(hit)
    }

    /// Outward unit normal at a surface point `p` (the normal of the nearest face).
    pub fn normal_at(&self, p: &Point3<f64>) -> Vector3<f64> {
        match self {
            Shape::Rect(r) => r.normal(),
            Shape::Sphere(s) => {
                let d = p - s.center;
                if d.norm() > 1e-300 {
                    d.normalize()
                } else {
                    Vector3::z()
                }
            }
            Shape::Cuboid(c) => {
                let q = c.world_from_local.inverse_transform_vector(&(p - c.center));
                let h = c.half_extents;
                let mut best = 0;
                let mut gap = f64::INFINITY;
                for i in 0..3 {
                    let g = (h[i] - q[i].abs()).abs();
                    if g < gap {
                        gap = g;
                        best = i;
                    }
                }
                let mut n = Vector3::zeros();
                n[best] = if q[best] < 0.0 { -1.0 } else { 1.0 };
                c.world_from_local * n
            }
            Shape::Cylinder(c) => {
                let a = c.axis.into_inner();
                let q = p - c.base;
                let s = q.dot(&a);
                let w = q - a * s;
                let side = (w.norm() - c.radius).abs();
                let bottom = s.abs();
                let top = (c.height - s).abs();
                if side <= bottom && side <= top && w.norm() > 1e-300 {
                    w.normalize()
                } else if bottom <= top {
                    -a
                } else {
                    a
                }
            }
        }
    }

    /// Surface area (m²).
    pub fn area(&self) -> f64 {
        match self {
            Shape::Rect(r) => 4.0 * r.half_u * r.half_v,
            Shape::Cuboid(c) => {
                let h = c.half_extents;
                8.0 * (h.x * h.y + h.y * h.z + h.x * h.z)
            }
            Shape::Cylinder(c) => std::f64::consts::TAU * c.radius * (c.height + c.radius),
            Shape::Sphere(s) => 2.0 * std::f64::consts::TAU * s.radius * s.radius,
        }
    }

    /// Triangulate the surface, appending to `vertices`/`triangles` (counter-clockwise seen from
    /// outside). Curved shapes use `segments` around (spheres `segments/2` rings), so they are
    /// approximations: metrics must use [`Shape::distance`], not this mesh.
    pub fn tessellate(
        &self,
        segments: usize,
        vertices: &mut Vec<Point3<f64>>,
        triangles: &mut Vec<[u32; 3]>,
    ) {
        let base = vertices.len() as u32;
        let segments = segments.max(3);
        match self {
            Shape::Rect(r) => {
                let a = r.u * r.half_u;
                let b = r.v * r.half_v;
                vertices.extend([
                    r.center - a - b,
                    r.center + a - b,
                    r.center + a + b,
                    r.center - a + b,
                ]);
                triangles.extend([[base, base + 1, base + 2], [base, base + 2, base + 3]]);
            }
            Shape::Cuboid(c) => {
                let h = c.half_extents;
                for i in 0..8u32 {
                    let q = Vector3::new(
                        if i & 1 == 0 { -h.x } else { h.x },
                        if i & 2 == 0 { -h.y } else { h.y },
                        if i & 4 == 0 { -h.z } else { h.z },
                    );
                    vertices.push(c.center + c.world_from_local * q);
                }
                // Faces as quads (corner bit indices), counter-clockwise from outside.
                const QUADS: [[u32; 4]; 6] = [
                    [0, 2, 3, 1], // -z
                    [4, 5, 7, 6], // +z
                    [0, 1, 5, 4], // -y
                    [2, 6, 7, 3], // +y
                    [0, 4, 6, 2], // -x
                    [1, 3, 7, 5], // +x
                ];
                for q in QUADS {
                    triangles.push([base + q[0], base + q[1], base + q[2]]);
                    triangles.push([base + q[0], base + q[2], base + q[3]]);
                }
            }
            Shape::Cylinder(c) => {
                let a = c.axis.into_inner();
                let (e1, e2) = c.radial_axes();
                let n = segments as u32;
                for k in 0..segments {
                    let ang = std::f64::consts::TAU * k as f64 / segments as f64;
                    let r = (e1 * ang.cos() + e2 * ang.sin()) * c.radius;
                    vertices.push(c.base + r);
                    vertices.push(c.base + a * c.height + r);
                }
                let bottom_c = base + 2 * n;
                vertices.push(c.base);
                vertices.push(c.base + a * c.height);
                let top_c = bottom_c + 1;
                for k in 0..n {
                    let k2 = (k + 1) % n;
                    let (b0, t0, b1, t1) = (
                        base + 2 * k,
                        base + 2 * k + 1,
                        base + 2 * k2,
                        base + 2 * k2 + 1,
                    );
                    triangles.push([b0, b1, t1]);
                    triangles.push([b0, t1, t0]);
                    triangles.push([bottom_c, b1, b0]);
                    triangles.push([top_c, t0, t1]);
                }
            }
            Shape::Sphere(s) => {
                let rings = (segments / 2).max(2);
                let n = segments as u32;
                vertices.push(s.center + Vector3::z() * s.radius);
                for i in 1..rings {
                    let th = std::f64::consts::PI * i as f64 / rings as f64;
                    for k in 0..segments {
                        let ph = std::f64::consts::TAU * k as f64 / segments as f64;
                        vertices.push(
                            s.center
                                + Vector3::new(th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos())
                                    * s.radius,
                        );
                    }
                }
                vertices.push(s.center - Vector3::z() * s.radius);
                let south = base + 1 + (rings as u32 - 1) * n;
                let ring = |i: u32, k: u32| base + 1 + i * n + (k % n);
                for k in 0..n {
                    triangles.push([base, ring(0, k), ring(0, k + 1)]);
                    triangles.push([
                        south,
                        ring(rings as u32 - 2, k + 1),
                        ring(rings as u32 - 2, k),
                    ]);
                }
                for i in 0..rings as u32 - 2 {
                    for k in 0..n {
                        triangles.push([ring(i, k), ring(i + 1, k), ring(i + 1, k + 1)]);
                        triangles.push([ring(i, k), ring(i + 1, k + 1), ring(i, k + 1)]);
                    }
                }
            }
        }
    }

    /// A uniformly random point of the surface from two uniform numbers and a face selector, all
    /// in `[0, 1)`.
    pub fn sample(&self, s: f64, a: f64, b: f64) -> Point3<f64> {
        match self {
            Shape::Rect(r) => {
                r.center + r.u * ((2.0 * a - 1.0) * r.half_u) + r.v * ((2.0 * b - 1.0) * r.half_v)
            }
            Shape::Cuboid(c) => {
                let h = c.half_extents;
                let areas = [h.y * h.z, h.x * h.z, h.x * h.y];
                let total = areas[0] + areas[1] + areas[2];
                let mut pick = s * total * 2.0;
                let mut face = 0;
                let mut sign = 1.0;
                'outer: for side in [1.0, -1.0] {
                    for (i, ar) in areas.iter().enumerate() {
                        if pick < *ar || (i == 2 && side < 0.0) {
                            face = i;
                            sign = side;
                            break 'outer;
                        }
                        pick -= ar;
                    }
                }
                let (i1, i2) = ((face + 1) % 3, (face + 2) % 3);
                let mut q = Vector3::zeros();
                q[face] = sign * h[face];
                q[i1] = (2.0 * a - 1.0) * h[i1];
                q[i2] = (2.0 * b - 1.0) * h[i2];
                c.center + c.world_from_local * q
            }
            Shape::Cylinder(c) => {
                let ax = c.axis.into_inner();
                let (e1, e2) = c.radial_axes();
                let side = c.height;
                let cap = c.radius / 2.0; // each cap's share relative to the side: r²/(2 r h)·h
                let pick = s * (side + 2.0 * cap);
                let ang = std::f64::consts::TAU * a;
                let radial = e1 * ang.cos() + e2 * ang.sin();
                if pick < side {
                    c.base + ax * (b * c.height) + radial * c.radius
                } else {
                    let z = if pick < side + cap { 0.0 } else { c.height };
                    c.base + ax * z + radial * (c.radius * b.sqrt())
                }
            }
            Shape::Sphere(sp) => {
                let z = 2.0 * a - 1.0;
                let r = (1.0 - z * z).max(0.0).sqrt();
                let ph = std::f64::consts::TAU * b;
                sp.center + Vector3::new(r * ph.cos(), r * ph.sin(), z) * sp.radius
            }
        }
    }
}
