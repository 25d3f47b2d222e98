//! One voxel of a compact file: its plane quantised, and its labels.

use crate::compact::octahedral;
use crate::compact::params::CompactParams;
use crate::compact::rect::RectCode;
use crate::key::VoxelKey;
use crate::mesh::cut::cut_unit_cube_plane;
use crate::mesh::extent::{clip_to_rect, cross, Rect};
use crate::mesh::params::PlanarityClass;
use crate::mesh::plane_record::{PlaneRecord, RecordLabels};
use crate::mesh::polygon::{PlaneSource, MAX_POLYGON_VERTICES, NO_POLYGON};

/// A polygon's vertices in a voxel (voxel units), as the cut and the clip hold them.
type Polygon3 = [[f64; 3]; MAX_POLYGON_VERTICES];

/// A voxel as a compact file holds it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CompactVoxel {
    /// The voxel.
    pub key: VoxelKey,
    /// Octahedral code of the unit normal ([`CompactQuant::normal_bits`] per axis).
    pub normal: [u16; 2],
    /// The plane's offset from the voxel's centre along the normal, in units of
    /// `h / (2^(offset_bits−1) − 1)`, `h = (|n₀|+|n₁|+|n₂|)/2` the offset at which the plane
    /// touches a corner; `|offset| < 2^(offset_bits−1) − 1`.
    pub offset: i32,
    /// Shape class of the window.
    pub class: PlanarityClass,
    /// Where the plane came from.
    pub source: PlaneSource,
    /// A splat's size relative to the whole cut, in 255ths (255 for every other source).
    pub extent: u8,
    /// The rectangle the polygon is clipped to, when it is bounded by its points and the
    /// rectangle cuts something off the cut ([`crate::Extent`]).
    pub rect: Option<RectCode>,
    /// Planarity in 255ths, when stored.
    pub planarity: Option<u8>,
    /// Mean intensity (quantised), if the voxel's points carried one.
    pub intensity: Option<f32>,
    /// Mean temperature (quantised), if the voxel's points carried one.
    pub temperature: Option<f32>,
    /// Mean colour (8 bits a channel), if the voxel's points carried one.
    pub colour: Option<[u8; 3]>,
}

/// The quantisation of a file's planes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CompactQuant {
    /// Bits per axis of the octahedral normal code.
    pub normal_bits: u8,
    /// Bits of the offset code.
    pub offset_bits: u8,
    /// Bits of each code of a polygon's rectangle (4–8).
    pub rect_bits: u8,
}

impl CompactQuant {
    /// The largest offset code magnitude plus one: `2^(offset_bits−1) − 1`.
    pub(crate) fn offset_scale(&self) -> f64 {
        f64::from((1u32 << (self.offset_bits - 1)) - 1)
    }

    /// The plane `n·u = d` (voxel units, from the corner) of a normal and offset code.
    pub(crate) fn plane(&self, normal: [u16; 2], offset: i32) -> ([f64; 3], f64) {
        let n = octahedral::decode(normal, self.normal_bits);
        let h = half_reach(n);
        let t = f64::from(offset) / self.offset_scale() * h;
        (n, 0.5 * (n[0] + n[1] + n[2]) + t)
    }

    /// The offset code of the plane of normal `n` through `p` (voxel units), clamped inside
    /// the cube.
    pub(crate) fn offset_code(&self, n: [f64; 3], t: f64) -> i32 {
        let m = self.offset_scale();
        let h = half_reach(n);
        let q = (t / h * m).round();
        q.clamp(-(m - 1.0), m - 1.0) as i32
    }
}

/// `(|n₀|+|n₁|+|n₂|)/2`: the offset from the cube's centre at which a plane of normal `n`
/// touches a corner.
pub(crate) fn half_reach(n: [f64; 3]) -> f64 {
    0.5 * (n[0].abs() + n[1].abs() + n[2].abs())
}

/// The 3-bit code of a plane source.
pub(crate) fn source_code(s: PlaneSource) -> u8 {
    match s {
        PlaneSource::Window => 0,
        PlaneSource::Level(l) => 1 + l.min(3),
        PlaneSource::Splat => 5,
    }
}

/// The plane source of a 3-bit code.
pub(crate) fn source_of(c: u8) -> Option<PlaneSource> {
    match c {
        0 => Some(PlaneSource::Window),
        1..=4 => Some(PlaneSource::Level(c - 1)),
        5 => Some(PlaneSource::Splat),
        _ => None,
    }
}

/// The 2-bit code of a class.
pub(crate) fn class_code(c: PlanarityClass) -> u8 {
    match c {
        PlanarityClass::Planar => 0,
        PlanarityClass::Linear => 1,
        PlanarityClass::Scattered => 2,
    }
}

/// The class of a 2-bit code.
pub(crate) fn class_of(c: u8) -> Option<PlanarityClass> {
    match c {
        0 => Some(PlanarityClass::Planar),
        1 => Some(PlanarityClass::Linear),
        2 => Some(PlanarityClass::Scattered),
        _ => None,
    }
}

impl CompactVoxel {
    /// The voxel of record `r` (whose polygon exists) quantised with `q`, its attributes
    /// quantised by `attr`; `None` when not even the plane through the centre gives a polygon
    /// (far from the origin, where the full-precision polygon is barely above the rounding).
    pub(crate) fn quantise(
        key: VoxelKey,
        r: &PlaneRecord,
        q: CompactQuant,
        params: &CompactParams,
        attr: impl Fn(usize, f32) -> f32,
        voxel_size: f64,
    ) -> Option<Self> {
        let (n, d) = r.plane();
        let labels = r.labels();
        let code = octahedral::encode(n, q.normal_bits);
        let nq = octahedral::decode(code, q.normal_bits);
        let (cut, len) = cut_unit_cube_plane(n, d);
        let len = len.max(1);
        // A rectangle that clips less than `rect_min_clip` of the cut's area is not stored:
        // the polygon is the whole cut (a little larger, never farther from any point).
        let rect = r
            .rect()
            .filter(|rect| {
                if params.rect_min_clip <= 0.0 {
                    clips(rect, n, &cut[..len])
                } else {
                    clipped_share(rect, n, &cut, len) > params.rect_min_clip
                }
            })
            .copied();
        // Pivot the plane about the points' centroid (the rectangle's centre, through which
        // the plane passes), else the centre of its cut, so a tilted normal moves the plane
        // least where the points lie.
        let p = match r.rect() {
            Some(rect) => rect.centre,
            None => {
                let mut p = [0.0; 3];
                for v in &cut[..len] {
                    for a in 0..3 {
                        p[a] += v[a] / len as f64;
                    }
                }
                p
            }
        };
        let t = nq[0] * (p[0] - 0.5) + nq[1] * (p[1] - 0.5) + nq[2] * (p[2] - 0.5);
        let mut off = q.offset_code(nq, t);
        let planarity = params.planarity;
        let mut v = Self {
            key,
            normal: code,
            offset: off,
            class: labels.class,
            source: labels.source,
            extent: if labels.source == PlaneSource::Splat {
                (labels.extent.clamp(0.0, 1.0) * 255.0).round().max(1.0) as u8
            } else {
                255
            },
            rect: None,
            planarity: planarity.then(|| (labels.planarity.clamp(0.0, 1.0) * 255.0).round() as u8),
            intensity: labels.intensity.map(|x| attr(0, x)),
            temperature: labels.temperature.map(|x| attr(1, x)),
            colour: labels.colour,
        };
        // A plane quantised onto a corner may miss the cube: step towards the centre until
        // the decoded plane gives a polygon, so every encoded voxel decodes to one. A
        // quantised rectangle that leaves no polygon (a small one by an edge of the cut,
        // moved off it by the rounding) grows a code step at a time until it reaches the cut.
        let mut poly = NO_POLYGON;
        let top = q.rect_code_max()[3];
        loop {
            v.offset = off;
            let (nd, dd) = q.plane(code, off);
            let first = rect.map(|rect| q.rect_code(&rect, nd, dd));
            v.rect = first;
            if v.record(q).write_polygon(&mut poly, key, voxel_size) {
                return Some(v);
            }
            if let Some(mut r) = first {
                while r.half.iter().any(|h| *h < top) {
                    r.half = r.half.map(|h| h.saturating_add(1).min(top));
                    v.rect = Some(r);
                    if v.record(q).write_polygon(&mut poly, key, voxel_size) {
                        return Some(v);
                    }
                }
                v.rect = None;
                if v.record(q).write_polygon(&mut poly, key, voxel_size) {
                    return Some(v);
                }
            }
            if off == 0 {
                return None;
            }
            off -= off.signum();
        }
    }

    /// The decoded plane record (what [`PlaneRecord::write_polygon`] cuts).
    pub(crate) fn record(&self, q: CompactQuant) -> PlaneRecord {
        let (n, d) = q.plane(self.normal, self.offset);
        PlaneRecord::from_plane(
            n,
            d,
            self.rect.map(|c| q.rect(c, n, d)),
            RecordLabels {
                planarity: self.planarity.map_or(f32::NAN, |p| f32::from(p) / 255.0),
                class: self.class,
                window_points: 0,
                source: self.source,
                extent: if self.source == PlaneSource::Splat {
                    f32::from(self.extent) / 255.0
                } else {
                    1.0
                },
                intensity: self.intensity,
                temperature: self.temperature,
                colour: self.colour,
            },
        )
    }
}

/// Whether `rect` clips anything off the convex polygon `v` (in the plane of unit normal
/// `n`): some vertex lies strictly outside one of its sides (as [`clip_to_rect`] decides).
fn clips(rect: &Rect, n: [f64; 3], v: &[[f64; 3]]) -> bool {
    let minor = cross(n, rect.major);
    v.iter().any(|p| {
        let d = [0, 1, 2].map(|i| p[i] - rect.centre[i]);
        let along = |a: [f64; 3]| d[0] * a[0] + d[1] * a[1] + d[2] * a[2];
        along(rect.major).abs() > rect.half[0] || along(minor).abs() > rect.half[1]
    })
}

/// The share of the area of the cut `cut[..len]` (in the plane of unit normal `n`) that
/// `rect` clips off (0 when the rectangle contains the cut).
fn clipped_share(rect: &Rect, n: [f64; 3], cut: &Polygon3, len: usize) -> f64 {
    let whole = area(n, &cut[..len]);
    let mut kept = *cut;
    let k = clip_to_rect(&mut kept, len, n, rect);
    if whole <= 0.0 {
        return 0.0;
    }
    1.0 - area(n, &kept[..k]) / whole
}

/// The area of a planar convex polygon of unit normal `n`.
fn area(n: [f64; 3], v: &[[f64; 3]]) -> f64 {
    let mut s = 0.0;
    for i in 1..v.len().saturating_sub(1) {
        let (a, b) = (
            [0, 1, 2].map(|k| v[i][k] - v[0][k]),
            [0, 1, 2].map(|k| v[i + 1][k] - v[0][k]),
        );
        let c = [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ];
        s += c[0] * n[0] + c[1] * n[1] + c[2] * n[2];
    }
    0.5 * s.abs()
}
