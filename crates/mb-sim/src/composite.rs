//! Composite objects built from primitives: a façade with recessed windows and doors, a lamp
//! post, a bench, a column monument, a table, a cabinet, a pipe, a tree and a parked car.
//!
//! Each returns `(Shape, MaterialId)` parts for [`crate::SceneBuilder::extend`]. Parts touch but
//! do not overlap where possible, so the union's visible surface is the union of the parts'
//! outer faces.

use nalgebra::{Point3, Rotation3, Vector3};

use crate::scene::MaterialId;
use crate::shape::{Cuboid, Cylinder, Shape, Sphere};

/// A rectangular opening in a façade, in façade coordinates (metres from its left end and from
/// its foot).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Opening {
    /// Left edge along the façade.
    pub x0: f64,
    /// Right edge.
    pub x1: f64,
    /// Bottom edge above the foot.
    pub z0: f64,
    /// Top edge.
    pub z1: f64,
    /// A door (filled with a door leaf) rather than a window (showing the glass behind).
    pub door: bool,
}

/// Materials of a façade.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FacadeMaterials {
    /// Wall surface and window reveals.
    pub wall: MaterialId,
    /// Glass (the back of window recesses).
    pub glass: MaterialId,
    /// Door leaves.
    pub door: MaterialId,
}

/// A building façade: a wall slab of `width × height` whose front face carries a layer of
/// depth `recess` with the openings cut out, so windows and doors sit `recess` metres behind the
/// wall surface.
#[derive(Debug, Clone, PartialEq)]
pub struct Facade {
    /// Left end of the façade's foot (world frame).
    pub origin: Point3<f64>,
    /// Direction along the façade as a yaw angle (radians about +z): `along = (cos, sin, 0)`.
    /// The front faces `z × along`, i.e. to the left of `along` seen from above.
    pub yaw: f64,
    /// Length along the façade.
    pub width: f64,
    /// Height.
    pub height: f64,
    /// Depth of the window and door recesses.
    pub recess: f64,
    /// Thickness of the wall slab behind the recesses.
    pub thickness: f64,
    /// Openings (must not overlap each other; clipped to the façade).
    pub openings: Vec<Opening>,
}

impl Facade {
    /// A regular façade: `floors` storeys of `floor_height`, windows `win_w × win_h` on a pitch
    /// of `pitch` metres, sill at `sill` above each floor, and doors `door_w × door_h` on the
    /// ground floor at the given window slots (which then hold a door instead of a window).
    #[allow(clippy::too_many_arguments)]
    pub fn regular(
        origin: Point3<f64>,
        yaw: f64,
        width: f64,
        floors: usize,
        floor_height: f64,
        pitch: f64,
        (win_w, win_h, sill): (f64, f64, f64),
        (door_w, door_h): (f64, f64),
        door_slots: &[usize],
    ) -> Self {
        let slots = ((width / pitch).floor() as usize).max(1);
        let margin = (width - slots as f64 * pitch) / 2.0;
        let mut openings = Vec::new();
        for f in 0..floors {
            for s in 0..slots {
                let cx = margin + (s as f64 + 0.5) * pitch;
                if f == 0 && door_slots.contains(&s) {
                    openings.push(Opening {
                        x0: cx - door_w / 2.0,
                        x1: cx + door_w / 2.0,
                        z0: 0.0,
                        z1: door_h,
                        door: true,
                    });
                } else {
                    let z0 = f as f64 * floor_height + sill;
                    openings.push(Opening {
                        x0: cx - win_w / 2.0,
                        x1: cx + win_w / 2.0,
                        z0,
                        z1: z0 + win_h,
                        door: false,
                    });
                }
            }
        }
        Self {
            origin,
            yaw,
            width,
            height: floors as f64 * floor_height + 0.8,
            recess: 0.25,
            thickness: 0.4,
            openings,
        }
    }

    /// The outward unit normal of the façade's front.
    pub fn outward_normal(&self) -> Vector3<f64> {
        Vector3::new(-self.yaw.sin(), self.yaw.cos(), 0.0)
    }

    /// The parts: the slab (glass material, visible only through windows), the front layer
    /// decomposed into boxes around the openings, and door leaves.
    pub fn parts(&self, m: FacadeMaterials) -> Vec<(Shape, MaterialId)> {
        let rot = Rotation3::from_axis_angle(&Vector3::z_axis(), self.yaw);
        // Façade-local frame: x along, y outward, z up; front surface at y = 0.
        let to_world = |x0: f64, x1: f64, y0: f64, y1: f64, z0: f64, z1: f64| -> Shape {
            let c_local = Vector3::new((x0 + x1) / 2.0, (y0 + y1) / 2.0, (z0 + z1) / 2.0);
            Shape::Cuboid(Cuboid {
                center: self.origin + rot * c_local,
                world_from_local: rot,
                half_extents: Vector3::new((x1 - x0) / 2.0, (y1 - y0) / 2.0, (z1 - z0) / 2.0),
            })
        };
        let mut parts = Vec::new();
        let back = -self.recess;
        parts.push((
            to_world(
                0.0,
                self.width,
                back - self.thickness,
                back,
                0.0,
                self.height,
            ),
            m.glass,
        ));
        let ops: Vec<Opening> = self
            .openings
            .iter()
            .map(|o| Opening {
                x0: o.x0.clamp(0.0, self.width),
                x1: o.x1.clamp(0.0, self.width),
                z0: o.z0.clamp(0.0, self.height),
                z1: o.z1.clamp(0.0, self.height),
                door: o.door,
            })
            .filter(|o| o.x1 > o.x0 && o.z1 > o.z0)
            .collect();
        // Horizontal bands between all distinct opening z-boundaries; in each band the wall is
        // the complement of the openings that span it.
        let mut zs: Vec<f64> = vec![0.0, self.height];
        for o in &ops {
            zs.push(o.z0);
            zs.push(o.z1);
        }
        zs.sort_by(f64::total_cmp);
        zs.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
        for w in zs.windows(2) {
            let (z0, z1) = (w[0], w[1]);
            let zm = (z0 + z1) / 2.0;
            let mut holes: Vec<(f64, f64)> = ops
                .iter()
                .filter(|o| o.z0 < zm && o.z1 > zm)
                .map(|o| (o.x0, o.x1))
                .collect();
            holes.sort_by(|a, b| a.0.total_cmp(&b.0));
            let mut x = 0.0;
            for (h0, h1) in holes
                .into_iter()
                .chain(std::iter::once((self.width, self.width)))
            {
                if h0 > x + 1e-9 {
                    parts.push((to_world(x, h0, back, 0.0, z0, z1), m.wall));
                }
                x = x.max(h1);
            }
        }
        for o in ops.iter().filter(|o| o.door) {
            parts.push((to_world(o.x0, o.x1, back, back + 0.06, o.z0, o.z1), m.door));
        }
        parts
    }
}

impl Facade {
    /// Window sills: a slab under every window, 10 cm wider than it, sticking 6 cm out of the
    /// wall surface.
    pub fn sills(&self, m: MaterialId) -> Vec<(Shape, MaterialId)> {
        let rot = Rotation3::from_axis_angle(&Vector3::z_axis(), self.yaw);
        self.openings
            .iter()
            .filter(|o| !o.door && o.z0 > 0.1)
            .map(|o| {
                let c = Vector3::new((o.x0 + o.x1) / 2.0, 0.0, o.z0 - 0.03);
                (
                    Shape::Cuboid(Cuboid {
                        center: self.origin + rot * c,
                        world_from_local: rot,
                        half_extents: Vector3::new((o.x1 - o.x0) / 2.0 + 0.05, 0.06, 0.03),
                    }),
                    m,
                )
            })
            .collect()
    }
}

/// A street lamp: a pole of `height` and a spherical lantern on top.
pub fn lamp_post(
    foot: Point3<f64>,
    height: f64,
    pole: MaterialId,
    lantern: MaterialId,
) -> Vec<(Shape, MaterialId)> {
    vec![
        (
            Shape::Cylinder(Cylinder::vertical(foot, 0.07, height)),
            pole,
        ),
        (Shape::Cylinder(Cylinder::vertical(foot, 0.14, 0.5)), pole),
        (
            Shape::Sphere(Sphere {
                center: foot + Vector3::new(0.0, 0.0, height + 0.25),
                radius: 0.25,
            }),
            lantern,
        ),
    ]
}

/// A park bench 1.8 m long facing `yaw + 90°`: seat, backrest and two leg blocks.
pub fn bench(
    center_foot: Point3<f64>,
    yaw: f64,
    wood: MaterialId,
    metal: MaterialId,
) -> Vec<(Shape, MaterialId)> {
    let rot = Rotation3::from_axis_angle(&Vector3::z_axis(), yaw);
    let part = |c: Vector3<f64>, h: Vector3<f64>| {
        Shape::Cuboid(Cuboid {
            center: center_foot + rot * c,
            world_from_local: rot,
            half_extents: h,
        })
    };
    vec![
        (
            part(Vector3::new(0.0, 0.0, 0.44), Vector3::new(0.9, 0.22, 0.03)),
            wood,
        ),
        (
            part(Vector3::new(0.0, -0.2, 0.75), Vector3::new(0.9, 0.025, 0.2)),
            wood,
        ),
        (
            part(
                Vector3::new(-0.75, 0.0, 0.205),
                Vector3::new(0.04, 0.2, 0.205),
            ),
            metal,
        ),
        (
            part(
                Vector3::new(0.75, 0.0, 0.205),
                Vector3::new(0.04, 0.2, 0.205),
            ),
            metal,
        ),
    ]
}

/// A monument: a square plinth, a column of `height` and a sphere on top.
pub fn column_monument(
    foot: Point3<f64>,
    height: f64,
    stone: MaterialId,
    bronze: MaterialId,
) -> Vec<(Shape, MaterialId)> {
    let plinth_h = 1.2;
    vec![
        (
            Shape::Cuboid(Cuboid::from_corners(
                foot + Vector3::new(-1.5, -1.5, 0.0),
                foot + Vector3::new(1.5, 1.5, plinth_h),
            )),
            stone,
        ),
        (
            Shape::Cylinder(Cylinder::vertical(
                foot + Vector3::new(0.0, 0.0, plinth_h),
                0.55,
                height,
            )),
            stone,
        ),
        (
            Shape::Sphere(Sphere {
                center: foot + Vector3::new(0.0, 0.0, plinth_h + height + 0.7),
                radius: 0.7,
            }),
            bronze,
        ),
    ]
}

/// A table `len × depth`, top at `height`, four cylindrical legs.
pub fn table(
    center_foot: Point3<f64>,
    yaw: f64,
    (len, depth, height): (f64, f64, f64),
    top: MaterialId,
    legs: MaterialId,
) -> Vec<(Shape, MaterialId)> {
    let rot = Rotation3::from_axis_angle(&Vector3::z_axis(), yaw);
    let mut v = vec![(
        Shape::Cuboid(Cuboid {
            center: center_foot + Vector3::new(0.0, 0.0, height - 0.02),
            world_from_local: rot,
            half_extents: Vector3::new(len / 2.0, depth / 2.0, 0.02),
        }),
        top,
    )];
    for (sx, sy) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        let off = rot * Vector3::new(sx * (len / 2.0 - 0.06), sy * (depth / 2.0 - 0.06), 0.0);
        v.push((
            Shape::Cylinder(Cylinder::vertical(center_foot + off, 0.025, height - 0.04)),
            legs,
        ));
    }
    v
}

/// A cabinet `w × d × h` with its front (doors and two handles) facing local +y.
pub fn cabinet(
    center_foot: Point3<f64>,
    yaw: f64,
    (w, d, h): (f64, f64, f64),
    body: MaterialId,
    handle: MaterialId,
) -> Vec<(Shape, MaterialId)> {
    let rot = Rotation3::from_axis_angle(&Vector3::z_axis(), yaw);
    let part = |c: Vector3<f64>, he: Vector3<f64>| {
        Shape::Cuboid(Cuboid {
            center: center_foot + rot * c,
            world_from_local: rot,
            half_extents: he,
        })
    };
    vec![
        (
            part(
                Vector3::new(0.0, 0.0, h / 2.0),
                Vector3::new(w / 2.0, d / 2.0, h / 2.0),
            ),
            body,
        ),
        (
            part(
                Vector3::new(-0.06, d / 2.0 + 0.015, h * 0.55),
                Vector3::new(0.012, 0.015, 0.1),
            ),
            handle,
        ),
        (
            part(
                Vector3::new(0.06, d / 2.0 + 0.015, h * 0.55),
                Vector3::new(0.012, 0.015, 0.1),
            ),
            handle,
        ),
    ]
}

/// A pipe between two points.
pub fn pipe(
    a: Point3<f64>,
    b: Point3<f64>,
    radius: f64,
    m: MaterialId,
) -> Vec<(Shape, MaterialId)> {
    vec![(Shape::Cylinder(Cylinder::between(a, b, radius)), m)]
}

/// A tree: a trunk and a spherical crown.
pub fn tree(
    foot: Point3<f64>,
    trunk_h: f64,
    crown_r: f64,
    bark: MaterialId,
    leaves: MaterialId,
) -> Vec<(Shape, MaterialId)> {
    vec![
        (
            Shape::Cylinder(Cylinder::vertical(foot, 0.18, trunk_h)),
            bark,
        ),
        (
            Shape::Sphere(Sphere {
                center: foot + Vector3::new(0.0, 0.0, trunk_h + crown_r * 0.8),
                radius: crown_r,
            }),
            leaves,
        ),
    ]
}

/// A parked car (two boxes) aligned with `yaw`.
pub fn car(
    center_foot: Point3<f64>,
    yaw: f64,
    body: MaterialId,
    glass: MaterialId,
) -> Vec<(Shape, MaterialId)> {
    let rot = Rotation3::from_axis_angle(&Vector3::z_axis(), yaw);
    vec![
        (
            Shape::Cuboid(Cuboid {
                center: center_foot + Vector3::new(0.0, 0.0, 0.55),
                world_from_local: rot,
                half_extents: Vector3::new(2.2, 0.9, 0.4),
            }),
            body,
        ),
        (
            Shape::Cuboid(Cuboid {
                center: center_foot + rot * Vector3::new(-0.2, 0.0, 1.2),
                world_from_local: rot,
                half_extents: Vector3::new(1.2, 0.8, 0.25),
            }),
            glass,
        ),
    ]
}
