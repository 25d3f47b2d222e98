//! A voxel's polygon and the polygons of a map.

use nalgebra::{Point3, Vector3};

use crate::key::VoxelKey;
use crate::mesh::params::PlanarityClass;

/// Maximum polygon vertex count: a plane cuts a cube in at most a hexagon, and clipping it to
/// the rectangle of its points ([`crate::Extent::Points`]) adds at most one vertex per
/// side of the rectangle.
pub const MAX_POLYGON_VERTICES: usize = 10;

/// Maximum vertex count of a plane's cut of the cube.
pub(crate) const MAX_CUT_VERTICES: usize = 6;

/// Where a voxel's plane came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PlaneSource {
    /// The voxel's own window.
    Window,
    /// The fill's plane from the octant window at this level: 0 the voxel's own level (the
    /// fill's first step when the window is smaller than the octant one), 1–3 the window of
    /// the voxel's ancestor at a coarser level (`2s`, `4s`, `8s`).
    Level(u8),
    /// No level had a plane: a splat facing the sensors.
    Splat,
}

impl PlaneSource {
    /// As a face scalar: 0 for the own window, `level + 1` for a fill plane (1 the octant
    /// window at the voxel's own level, 2–4 the levels `2s`–`8s`), −1 for a splat.
    pub fn as_scalar(self) -> f32 {
        match self {
            Self::Window => 0.0,
            Self::Level(l) => f32::from(l) + 1.0,
            Self::Splat => -1.0,
        }
    }
}

/// One voxel's surface: the plane cut of its cube (clipped to its points' rectangle with
/// [`crate::Extent::Points`]), a convex polygon of 3 to [`MAX_POLYGON_VERTICES`] vertices
/// ordered counter-clockwise seen from the side `normal` points to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Polygon {
    /// The voxel.
    pub key: VoxelKey,
    pub(crate) len: u8,
    pub(crate) vertices_in_world: [Point3<f64>; MAX_POLYGON_VERTICES],
    /// Unit normal, oriented towards the sensor(s) (or by the documented fallback).
    pub normal: Vector3<f64>,
    /// Planarity `(λ₁−λ₀)/λ₂` of the window, in `[0, 1]`.
    pub planarity: f32,
    /// Shape class of the window.
    pub class: PlanarityClass,
    /// Points in the window the plane was fitted to (at its level), or the voxel's own points
    /// for a splat.
    pub window_points: u32,
    /// Where the plane came from.
    pub source: PlaneSource,
    /// Mean intensity of the voxel's own points, if they carried one.
    pub intensity: Option<f32>,
    /// Mean temperature of the voxel's own points, if they carried one.
    pub temperature: Option<f32>,
    /// Mean colour of the voxel's own points, if they carried one.
    pub colour: Option<[u8; 3]>,
}

impl Polygon {
    /// The vertices, world frame, counter-clockwise around `normal`.
    pub fn vertices(&self) -> &[Point3<f64>] {
        &self.vertices_in_world[..self.len as usize]
    }

    /// Area in m².
    pub fn area(&self) -> f64 {
        let v = self.vertices();
        let mut a = Vector3::zeros();
        for i in 1..v.len().saturating_sub(1) {
            a += (v[i] - v[0]).cross(&(v[i + 1] - v[0]));
        }
        0.5 * a.norm()
    }

    /// Fan triangles `(0, i, i+1)` as vertex triples.
    pub fn triangles(&self) -> impl Iterator<Item = [Point3<f64>; 3]> + '_ {
        let v = self.vertices();
        (1..v.len().saturating_sub(1)).map(move |i| [v[0], v[i], v[i + 1]])
    }
}

/// The polygons of a whole map, sorted by voxel key.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct VoxelPolygons {
    /// Polygons sorted by key.
    pub polygons: Vec<Polygon>,
    /// Whether the map carries intensity (so the mesh gets an `intensity` face scalar).
    pub has_intensity: bool,
    /// Whether the map carries temperature.
    pub has_temperature: bool,
    /// Whether a fill strategy made them (so the mesh gets a `plane_source` face scalar).
    pub has_source: bool,
}

impl VoxelPolygons {
    /// Number of polygons of class planar.
    pub fn planar_count(&self) -> usize {
        self.polygons
            .iter()
            .filter(|p| p.class == PlanarityClass::Planar)
            .count()
    }
}

/// A polygon with no vertices: the starting value a polygon is cut into.
pub(crate) const NO_POLYGON: Polygon = Polygon {
    key: VoxelKey::new(0, 0, 0),
    len: 0,
    vertices_in_world: [Point3::new(0.0, 0.0, 0.0); MAX_POLYGON_VERTICES],
    normal: Vector3::new(0.0, 0.0, 0.0),
    planarity: 0.0,
    class: PlanarityClass::Scattered,
    window_points: 0,
    source: PlaneSource::Window,
    intensity: None,
    temperature: None,
    colour: None,
};
