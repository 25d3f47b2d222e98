//! A voxel's polygon and the polygons of a map.

use nalgebra::{Point3, Vector3};

use crate::key::VoxelKey;
use crate::mesh::params::PlanarityClass;

/// Maximum polygon vertex count (a plane cuts a cube in at most a hexagon).
pub const MAX_POLYGON_VERTICES: usize = 6;

/// One voxel's surface: the plane cut of its cube, a convex polygon of 3 to 6 vertices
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
    /// Points in the window.
    pub window_points: u32,
    /// Mean intensity of the voxel's own points, if they carried one.
    pub intensity: Option<f32>,
    /// Mean temperature of the voxel's own points, if they carried one.
    pub temperature: Option<f32>,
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
    intensity: None,
    temperature: None,
};
