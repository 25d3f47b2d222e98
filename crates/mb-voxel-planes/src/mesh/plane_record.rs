//! The plane record a voxel's polygon is cut from.

use nalgebra::{Point3, Vector3};

use crate::key::VoxelKey;
use crate::mesh::cut::{cut_unit_cube_plane, plane_offset};
use crate::mesh::fit::Fit;
use crate::mesh::params::PlanarityClass;
use crate::mesh::polygon::{Polygon, NO_POLYGON};
use crate::stats::VoxelStats;

/// Build the polygon of a voxel from its fit.
pub(crate) fn make_polygon(
    key: VoxelKey,
    own: &VoxelStats,
    fit: &Fit,
    voxel_size: f64,
    attrs: Option<&crate::stats::AttrSums>,
) -> Option<Polygon> {
    let mut p = NO_POLYGON;
    make_polygon_into(&mut p, key, own, fit, voxel_size, attrs).then_some(p)
}

/// [`make_polygon`] writing into `out` (no 200-byte temporaries on the hot paths); `false`
/// when the voxel has no surface (`out` is then unspecified).
#[inline]
pub(crate) fn make_polygon_into(
    out: &mut Polygon,
    key: VoxelKey,
    own: &VoxelStats,
    fit: &Fit,
    voxel_size: f64,
    attrs: Option<&crate::stats::AttrSums>,
) -> bool {
    PlaneRecord::new(own, fit, attrs).is_some_and(|r| r.write_polygon(out, key, voxel_size))
}

/// Everything a voxel's polygon is made from: the plane `n·u = d` (voxel units, relative to
/// the voxel's corner) and the values the polygon carries. The incremental cache keeps these
/// 64 bytes per voxel instead of the 200-byte polygon; equal records give identical polygons.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PlaneRecord {
    normal: [f64; 3],
    d: f64,
    planarity: f32,
    class: PlanarityClass,
    window_points: u32,
    intensity: Option<f32>,
    temperature: Option<f32>,
}

impl PlaneRecord {
    /// The record of a voxel with statistics `own`, window fit `fit` and attribute sums.
    #[inline]
    pub(crate) fn new(
        own: &VoxelStats,
        fit: &Fit,
        attrs: Option<&crate::stats::AttrSums>,
    ) -> Option<Self> {
        let c = own.mean()?;
        Some(Self {
            normal: fit.normal,
            d: plane_offset(fit.normal, c),
            planarity: fit.planarity,
            class: fit.class,
            window_points: fit.window_points,
            intensity: attrs.and_then(|a| a.mean_intensity()),
            temperature: attrs.and_then(|a| a.mean_temperature()),
        })
    }

    /// The record of a polygon made by [`make_polygon_into`] from a voxel with statistics `own`.
    pub(crate) fn of_polygon(p: &Polygon, own: &VoxelStats) -> Option<Self> {
        let normal = [p.normal.x, p.normal.y, p.normal.z];
        Some(Self {
            normal,
            d: plane_offset(normal, own.mean()?),
            planarity: p.planarity,
            class: p.class,
            window_points: p.window_points,
            intensity: p.intensity,
            temperature: p.temperature,
        })
    }

    /// Write the polygon of voxel `key` into `out`; `false` when the plane misses the cube.
    #[inline]
    pub(crate) fn write_polygon(&self, out: &mut Polygon, key: VoxelKey, voxel_size: f64) -> bool {
        let (v, len) = cut_unit_cube_plane(self.normal, self.d);
        if len < 3 {
            return false;
        }
        let k = [key.x as f64, key.y as f64, key.z as f64];
        for (dst, src) in out.vertices_in_world.iter_mut().zip(&v) {
            *dst = Point3::new(
                (k[0] + src[0]) * voxel_size,
                (k[1] + src[1]) * voxel_size,
                (k[2] + src[2]) * voxel_size,
            );
        }
        for dst in &mut out.vertices_in_world[len..] {
            *dst = Point3::origin();
        }
        out.key = key;
        out.len = len as u8;
        out.normal = Vector3::new(self.normal[0], self.normal[1], self.normal[2]);
        out.planarity = self.planarity;
        out.class = self.class;
        out.window_points = self.window_points;
        out.intensity = self.intensity;
        out.temperature = self.temperature;
        true
    }

    /// The polygon of voxel `key`.
    pub(crate) fn polygon(&self, key: VoxelKey, voxel_size: f64) -> Option<Polygon> {
        let mut p = NO_POLYGON;
        self.write_polygon(&mut p, key, voxel_size).then_some(p)
    }
}
