//! The plane record a voxel's polygon is cut from.

use nalgebra::{Point3, Vector3};

use crate::key::VoxelKey;
use crate::mesh::cut::{cut_unit_cube_plane, plane_offset};
use crate::mesh::extent::{clip_to_rect, points_rect, Rect};
use crate::mesh::fit::Fit;
use crate::mesh::params::{Extent, MeshParams, PlanarityClass};
use crate::mesh::polygon::{PlaneSource, Polygon, NO_POLYGON};
use crate::stats::{AttrSums, VoxelStats};

/// Everything a voxel's polygon is made from: the plane `n·u = d` (voxel units, relative to
/// the voxel's corner), the rectangle of its points when the polygon is bounded by them
/// ([`crate::Extent`]), and the values the polygon carries. The incremental cache keeps these
/// records instead of the polygons; equal records give identical polygons.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PlaneRecord {
    normal: [f64; 3],
    d: f64,
    planarity: f32,
    class: PlanarityClass,
    window_points: u32,
    source: PlaneSource,
    /// The polygon's size relative to the whole cut (1 but for splats).
    extent: f32,
    /// The rectangle the cut is clipped to ([`crate::Extent`]).
    rect: Option<Rect>,
    intensity: Option<f32>,
    temperature: Option<f32>,
    colour: Option<[u8; 3]>,
}

impl PlaneRecord {
    /// The record of a voxel with statistics `own`, window fit `fit` and attribute sums.
    #[inline]
    pub(crate) fn new(
        own: &VoxelStats,
        fit: &Fit,
        attrs: Option<&AttrSums>,
        params: &MeshParams,
    ) -> Option<Self> {
        let c = own.mean()?;
        // A fill plane must cut the voxel even when its points lie on a corner or an edge.
        let c = match fit.source {
            PlaneSource::Window => c,
            _ => strictly_inside(c),
        };
        Some(Self {
            normal: fit.normal,
            d: plane_offset(fit.normal, c),
            planarity: fit.planarity,
            class: fit.class,
            window_points: fit.window_points,
            source: fit.source,
            extent: 1.0,
            rect: bounds(own, fit.normal, c, fit.source, params),
            intensity: attrs.and_then(|a| a.mean_intensity()),
            temperature: attrs.and_then(|a| a.mean_temperature()),
            colour: attrs.and_then(|a| a.mean_colour()),
        })
    }

    /// The record of a splat: the plane through `own`'s centroid of unit normal `normal`,
    /// its polygon scaled by `extent` about the cut's centre.
    pub(crate) fn splat(
        own: &VoxelStats,
        normal: [f64; 3],
        planarity: f32,
        class: PlanarityClass,
        attrs: Option<&AttrSums>,
        params: &MeshParams,
    ) -> Option<Self> {
        let c = strictly_inside(own.mean()?);
        Some(Self {
            normal,
            d: plane_offset(normal, c),
            planarity,
            class,
            window_points: own.n,
            source: PlaneSource::Splat,
            extent: params.splat_scale,
            rect: bounds(own, normal, c, PlaneSource::Splat, params),
            intensity: attrs.and_then(|a| a.mean_intensity()),
            temperature: attrs.and_then(|a| a.mean_temperature()),
            colour: attrs.and_then(|a| a.mean_colour()),
        })
    }

    /// Where the plane came from.
    pub(crate) fn source(&self) -> PlaneSource {
        self.source
    }

    /// Whether the plane is the fill's rather than the voxel's own window's.
    pub(crate) fn is_fill(&self) -> bool {
        self.source != PlaneSource::Window
    }

    /// Whether [`MeshParams::skip_nonplanar`] keeps the record's polygon.
    pub(crate) fn kept_by(&self, params: &MeshParams) -> bool {
        !params.skip_nonplanar || self.class == PlanarityClass::Planar
    }

    /// Write the polygon of voxel `key` into `out`; `false` when the plane misses the cube.
    #[inline]
    pub(crate) fn write_polygon(&self, out: &mut Polygon, key: VoxelKey, voxel_size: f64) -> bool {
        let (mut v, mut len) = cut_unit_cube_plane(self.normal, self.d);
        if let Some(rect) = &self.rect {
            len = clip_to_rect(&mut v, len, self.normal, rect);
        }
        if len < 3 {
            return false;
        }
        if self.extent < 1.0 {
            shrink(&mut v[..len], f64::from(self.extent));
        }
        let k = [key.x as f64, key.y as f64, key.z as f64];
        // Far from the origin (|x| of 1e6 m and more) cut points a hair apart in the voxel can
        // round to the same world coordinates: such vertices are merged, and a polygon left
        // with a zero-area fan triangle is dropped (never a degenerate triangle in the mesh).
        let mut len_world = 0;
        for src in &v[..len] {
            let p = Point3::new(
                (k[0] + src[0]) * voxel_size,
                (k[1] + src[1]) * voxel_size,
                (k[2] + src[2]) * voxel_size,
            );
            if len_world == 0 || out.vertices_in_world[len_world - 1] != p {
                out.vertices_in_world[len_world] = p;
                len_world += 1;
            }
        }
        while len_world > 1 && out.vertices_in_world[len_world - 1] == out.vertices_in_world[0] {
            len_world -= 1;
        }
        let w = &out.vertices_in_world[..len_world];
        let degenerate = len_world < 3
            || (1..len_world - 1)
                .any(|i| (w[i] - w[0]).cross(&(w[i + 1] - w[0])) == Vector3::zeros());
        if degenerate {
            return false;
        }
        let len = len_world;
        for dst in &mut out.vertices_in_world[len..] {
            *dst = Point3::origin();
        }
        out.key = key;
        out.len = len as u8;
        out.normal = Vector3::new(self.normal[0], self.normal[1], self.normal[2]);
        out.planarity = self.planarity;
        out.class = self.class;
        out.window_points = self.window_points;
        out.source = self.source;
        out.intensity = self.intensity;
        out.temperature = self.temperature;
        out.colour = self.colour;
        true
    }

    /// The polygon of voxel `key`.
    pub(crate) fn polygon(&self, key: VoxelKey, voxel_size: f64) -> Option<Polygon> {
        let mut p = NO_POLYGON;
        self.write_polygon(&mut p, key, voxel_size).then_some(p)
    }
}

/// The rectangle of `own`'s points in the plane of normal `n` through `c`, when the params
/// bound polygons from `source` by their points.
fn bounds(
    own: &VoxelStats,
    n: [f64; 3],
    c: [f64; 3],
    source: PlaneSource,
    params: &MeshParams,
) -> Option<Rect> {
    let fill = source != PlaneSource::Window;
    let bounded = match params.extent {
        Extent::Cube => false,
        Extent::Fill => fill,
        Extent::Points => true,
    };
    let k = if fill {
        params.fill_extent_sigma
    } else {
        params.extent_sigma
    };
    bounded
        .then(|| points_rect(own, n, c, k, params.extent_floor))
        .flatten()
}

/// Scale a convex polygon by `f` about the mean of its vertices (which lies inside it).
fn shrink(v: &mut [[f64; 3]], f: f64) {
    let inv = 1.0 / v.len() as f64;
    let mut c = [0.0; 3];
    for p in v.iter() {
        for a in 0..3 {
            c[a] += p[a] * inv;
        }
    }
    for p in v.iter_mut() {
        for a in 0..3 {
            p[a] = c[a] + f * (p[a] - c[a]);
        }
    }
}

/// `c` (voxel units) moved inside the cube by at most 1e-6 of its edge, so that any plane
/// through it cuts the cube in a polygon.
fn strictly_inside(c: [f64; 3]) -> [f64; 3] {
    c.map(|v| v.clamp(1e-6, 1.0 - 1e-6))
}

/// Read access and reconstruction for the compact file (module `crate::compact`), which
/// stores a record quantised and cuts the decoded one with [`PlaneRecord::write_polygon`].
impl PlaneRecord {
    /// The unit normal and the offset `d` of the plane `n·u = d` (voxel units).
    pub(crate) fn plane(&self) -> ([f64; 3], f64) {
        (self.normal, self.d)
    }

    /// The values the polygon carries besides its plane.
    pub(crate) fn labels(&self) -> RecordLabels {
        RecordLabels {
            planarity: self.planarity,
            class: self.class,
            window_points: self.window_points,
            source: self.source,
            extent: self.extent,
            intensity: self.intensity,
            temperature: self.temperature,
            colour: self.colour,
        }
    }

    /// The rectangle the cut is clipped to, if any.
    pub(crate) fn rect(&self) -> Option<&Rect> {
        self.rect.as_ref()
    }

    /// The record of plane `n·u = d` clipped to `rect`, with the given labels.
    pub(crate) fn from_plane(
        normal: [f64; 3],
        d: f64,
        rect: Option<Rect>,
        labels: RecordLabels,
    ) -> Self {
        Self {
            normal,
            d,
            rect,
            planarity: labels.planarity,
            class: labels.class,
            window_points: labels.window_points,
            source: labels.source,
            extent: labels.extent,
            intensity: labels.intensity,
            temperature: labels.temperature,
            colour: labels.colour,
        }
    }
}

/// A [`PlaneRecord`]'s values besides its plane (see the record's fields).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct RecordLabels {
    pub(crate) planarity: f32,
    pub(crate) class: PlanarityClass,
    pub(crate) window_points: u32,
    pub(crate) source: PlaneSource,
    pub(crate) extent: f32,
    pub(crate) intensity: Option<f32>,
    pub(crate) temperature: Option<f32>,
    pub(crate) colour: Option<[u8; 3]>,
}
