//! Meshing the map: sliding window, plane fit, plane–cube cut, incremental updates.

use std::borrow::Borrow;
use std::time::Instant;

use mb_core::{FaceScalar, PhaseTimings, TriangleMesh};
use nalgebra::{Point3, Vector3};
use rayon::prelude::*;

use crate::eigen::sym3_min_eigen;
use crate::key::{KeyMap, VoxelKey};
use crate::map::VoxelMap;
use crate::stats::VoxelStats;

/// Which 2x2x2 block of voxels around a voxel `v` is merged to fit `v`'s plane (DESIGN §2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum WindowMode {
    /// No window: `v`'s own points only (the ablation).
    Single,
    /// `v` and its +1 neighbours on each axis (the block with `v` at its minimum corner).
    Anchored,
    /// On each axis, the neighbour on the side of the half of `v` where `v`'s own centroid lies
    /// (the block centred nearest the centroid).
    Octant,
}

impl WindowMode {
    /// The accepted names, in the order of the enum.
    pub const NAMES: &'static [&'static str] = &["single", "anchored", "octant"];

    /// Parse a name from [`WindowMode::NAMES`].
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "single" => Some(Self::Single),
            "anchored" => Some(Self::Anchored),
            "octant" => Some(Self::Octant),
            _ => None,
        }
    }

    /// The name.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Single => "single",
            Self::Anchored => "anchored",
            Self::Octant => "octant",
        }
    }

    /// Per-axis range of offsets `v − d` of the voxels `v` whose window may contain voxel `d`.
    fn affected_range(self) -> (i32, i32) {
        match self {
            Self::Single => (0, 0),
            Self::Anchored => (-1, 0),
            Self::Octant => (-1, 1),
        }
    }
}

/// Meshing parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshParams {
    /// Window mode.
    pub window: WindowMode,
    /// Minimum number of points in the window for a plane to be fitted.
    pub min_points: u32,
    /// A voxel is of class [`PlanarityClass::Planar`] when its planarity `(λ₁−λ₀)/λ₂` is at
    /// least this.
    pub planarity_min: f64,
    /// Emit no polygon for voxels that are not planar.
    pub skip_nonplanar: bool,
}

impl Default for MeshParams {
    fn default() -> Self {
        Self {
            window: WindowMode::Octant,
            min_points: 4,
            planarity_min: 0.5,
            skip_nonplanar: false,
        }
    }
}

/// Shape class of a voxel's window from its covariance eigenvalues `λ₀ ≤ λ₁ ≤ λ₂`
/// (Demantké et al. 2011 dimensionality features).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PlanarityClass {
    /// Planarity `(λ₁−λ₀)/λ₂ ≥ planarity_min`.
    Planar,
    /// Not planar; linearity `(λ₂−λ₁)/λ₂` exceeds scattering `λ₀/λ₂`.
    Linear,
    /// Not planar; scattering dominates.
    Scattered,
}

/// Maximum polygon vertex count (a plane cuts a cube in at most a hexagon).
pub const MAX_POLYGON_VERTICES: usize = 6;

/// One voxel's surface: the plane cut of its cube, a convex polygon of 3 to 6 vertices
/// ordered counter-clockwise seen from the side `normal` points to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Polygon {
    /// The voxel.
    pub key: VoxelKey,
    len: u8,
    vertices_in_world: [Point3<f64>; MAX_POLYGON_VERTICES],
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

    /// Fan-triangulate into an indexed mesh (vertices not shared between voxels), with face
    /// normals and face scalars `planarity` and, when present, `intensity` / `temperature`
    /// (NaN for voxels whose points lacked them).
    pub fn to_triangle_mesh(&self) -> TriangleMesh {
        polygons_to_mesh(&self.polygons, self.has_intensity, self.has_temperature)
    }
}

/// The change produced by one [`VoxelMap::update`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MeshDelta {
    /// Voxels whose polygon is new or different, with the new polygon, sorted by key.
    pub changed: Vec<(VoxelKey, Polygon)>,
    /// Voxels that lost their polygon, sorted by key.
    pub deleted: Vec<VoxelKey>,
    /// Windows re-solved.
    pub recomputed: usize,
    /// Whether the whole map was re-meshed (first update, changed parameters, loaded map, or
    /// more than a quarter of the voxels touched).
    pub full: bool,
}

/// Fan-triangulate polygons into one mesh. Runs in parallel over fixed blocks of polygons,
/// each writing its own slice of the output arrays (sizes known from a first counting pass),
/// so the result does not depend on the thread count.
pub fn polygons_to_mesh(polys: &[Polygon], intensity: bool, temperature: bool) -> TriangleMesh {
    const BLOCK: usize = 8192;
    let counts: Vec<(usize, usize)> = polys
        .par_chunks(BLOCK)
        .map(|c| {
            c.iter().fold((0, 0), |(v, t), p| {
                let l = p.len as usize;
                (v + l, t + l.saturating_sub(2))
            })
        })
        .collect();
    let nv: usize = counts.iter().map(|c| c.0).sum();
    let nt: usize = counts.iter().map(|c| c.1).sum();
    let fill = |n: usize, f: bool| -> Vec<f32> {
        let mut v = Vec::with_capacity(if f { n } else { 0 });
        if f {
            v.par_extend((0..n).into_par_iter().map(|_| 0.0f32));
        }
        v
    };
    let mut vertices: Vec<Point3<f64>> = Vec::with_capacity(nv);
    vertices.par_extend((0..nv).into_par_iter().map(|_| Point3::origin()));
    let mut triangles: Vec<[u32; 3]> = Vec::with_capacity(nt);
    triangles.par_extend((0..nt).into_par_iter().map(|_| [0u32; 3]));
    let mut normals: Vec<Vector3<f32>> = Vec::with_capacity(nt);
    normals.par_extend((0..nt).into_par_iter().map(|_| Vector3::zeros()));
    let mut planarity = fill(nt, true);
    let mut inten = fill(nt, intensity);
    let mut temp = fill(nt, temperature);
    {
        let vl: Vec<usize> = counts.iter().map(|c| c.0).collect();
        let tl: Vec<usize> = counts.iter().map(|c| c.1).collect();
        let zl = vec![0; counts.len()];
        let vs = split_lens(&mut vertices, &vl);
        let ts = split_lens(&mut triangles, &tl);
        let ns = split_lens(&mut normals, &tl);
        let ps = split_lens(&mut planarity, &tl);
        let is = split_lens(&mut inten, if intensity { &tl } else { &zl });
        let es = split_lens(&mut temp, if temperature { &tl } else { &zl });
        let mut base = 0u32;
        let jobs: Vec<_> = polys
            .chunks(BLOCK)
            .zip(vs)
            .zip(ts)
            .zip(ns)
            .zip(ps)
            .zip(is)
            .zip(es)
            .zip(&vl)
            .map(|(((((((c, v), t), n), p), i), e), &l)| {
                let b = base;
                base += l as u32;
                (c, b, v, t, n, p, i, e)
            })
            .collect();
        jobs.into_par_iter()
            .for_each(|(c, mut base, v, t, n, p, i, e)| {
                let (mut jv, mut jt) = (0, 0);
                for poly in c {
                    let l = poly.len as usize;
                    v[jv..jv + l].copy_from_slice(poly.vertices());
                    let nf = poly.normal.cast::<f32>();
                    for k in 1..l.saturating_sub(1) as u32 {
                        t[jt] = [base, base + k, base + k + 1];
                        n[jt] = nf;
                        p[jt] = poly.planarity;
                        if intensity {
                            i[jt] = poly.intensity.unwrap_or(f32::NAN);
                        }
                        if temperature {
                            e[jt] = poly.temperature.unwrap_or(f32::NAN);
                        }
                        jt += 1;
                    }
                    jv += l;
                    base += l as u32;
                }
            });
    }
    let mut m = TriangleMesh {
        vertices,
        triangles,
        face_normals: Some(normals),
        ..TriangleMesh::default()
    };
    m.face_scalars.push(FaceScalar {
        name: "planarity".into(),
        values: planarity,
    });
    if intensity {
        m.face_scalars.push(FaceScalar {
            name: "intensity".into(),
            values: inten,
        });
    }
    if temperature {
        m.face_scalars.push(FaceScalar {
            name: "temperature".into(),
            values: temp,
        });
    }
    m
}

/// Split a slice into consecutive pieces of the given lengths (which sum to at most its length).
fn split_lens<'a, T>(mut s: &'a mut [T], lens: &[usize]) -> Vec<&'a mut [T]> {
    let mut out = Vec::with_capacity(lens.len());
    for &l in lens {
        let n = l.min(s.len());
        let (a, b) = std::mem::take(&mut s).split_at_mut(n);
        out.push(a);
        s = b;
    }
    out
}

/// Merge the window of a voxel from its own statistics and a neighbour accessor
/// (`nb(dx, dy, dz)`), in a fixed order, in the voxel's own frame. The same function serves
/// batch and incremental meshing, so both give bit-identical windows.
#[inline]
pub(crate) fn window_of<'a>(
    mode: WindowMode,
    own: &VoxelStats,
    nb: impl Fn(i32, i32, i32) -> Option<&'a VoxelStats>,
) -> VoxelStats {
    let (sx, sy, sz) = window_signs(mode, own);
    let mut w = *own;
    if mode == WindowMode::Single {
        return w;
    }
    for ax in [0, sx] {
        for ay in [0, sy] {
            for az in [0, sz] {
                if ax == 0 && ay == 0 && az == 0 {
                    continue;
                }
                if let Some(s) = nb(ax, ay, az) {
                    w.merge(&s.shifted([ax as f64, ay as f64, az as f64]));
                }
            }
        }
    }
    w
}

#[inline]
fn window_signs(mode: WindowMode, own: &VoxelStats) -> (i32, i32, i32) {
    match mode {
        WindowMode::Single => (0, 0, 0),
        WindowMode::Anchored => (1, 1, 1),
        WindowMode::Octant => {
            let h = 0.5 * own.n as f64;
            let s = |v: f64| if v >= h { 1 } else { -1 };
            (s(own.s1[0]), s(own.s1[1]), s(own.s1[2]))
        }
    }
}

/// The plane of a voxel: oriented unit normal (voxel units = world directions) and class.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Fit {
    normal: [f64; 3],
    planarity: f32,
    class: PlanarityClass,
    window_points: u32,
}

/// Fit the plane to a window; `None` when guarded (too few points, degenerate, skipped).
#[inline]
pub(crate) fn fit(w: &VoxelStats, params: &MeshParams) -> Option<Fit> {
    if w.n < params.min_points.max(1) {
        return None;
    }
    let cov = w.covariance()?;
    let e = sym3_min_eigen(&cov)?;
    let [l0, l1, l2] = e.values;
    let l0 = l0.max(0.0);
    if l2.is_nan() || l2 <= 1e-24 || l1 <= 1e-10 * l2 {
        return None; // identical points, or collinear: the plane is undefined
    }
    let planarity = ((l1 - l0) / l2).clamp(0.0, 1.0);
    let linearity = (l2 - l1) / l2;
    let scattering = l0 / l2;
    let class = if planarity >= params.planarity_min {
        PlanarityClass::Planar
    } else if linearity >= scattering {
        PlanarityClass::Linear
    } else {
        PlanarityClass::Scattered
    };
    if params.skip_nonplanar && class != PlanarityClass::Planar {
        return None;
    }
    let mut n = e.min_vector;
    let d = [w.sensor[0] as f64, w.sensor[1] as f64, w.sensor[2] as f64];
    let dn = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
    let dl = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    let flip = if dl > 0.0 && dn.abs() > 1e-6 * dl {
        dn < 0.0
    } else if n[2].abs() > 1e-9 {
        n[2] < 0.0
    } else if n[1].abs() > 1e-9 {
        n[1] < 0.0
    } else {
        n[0] < 0.0
    };
    if flip {
        n = n.map(|v| -v);
    }
    Some(Fit {
        normal: n,
        planarity: planarity as f32,
        class,
        window_points: w.n,
    })
}

/// Cut the unit cube `[0,1]³` with the plane through `c` (voxel units) of unit normal `n`:
/// intersections with the cube's 12 edges, ordered by angle around `n`. Returns the vertices
/// counter-clockwise around `n` and their count (0 when fewer than 3). A plane lying in a cube
/// face yields that face.
#[inline]
pub(crate) fn cut_unit_cube(c: [f64; 3], n: [f64; 3]) -> ([[f64; 3]; MAX_POLYGON_VERTICES], usize) {
    const EDGES: [(usize, usize, usize); 12] = [
        (0, 1, 0),
        (2, 3, 0),
        (4, 5, 0),
        (6, 7, 0),
        (0, 2, 1),
        (1, 3, 1),
        (4, 6, 1),
        (5, 7, 1),
        (0, 4, 2),
        (1, 5, 2),
        (2, 6, 2),
        (3, 7, 2),
    ];
    let d = n[0] * c[0] + n[1] * c[1] + n[2] * c[2];
    let mut f = [0.0f64; 8];
    for (i, fi) in f.iter_mut().enumerate() {
        let x = (i & 1) as f64;
        let y = ((i >> 1) & 1) as f64;
        let z = ((i >> 2) & 1) as f64;
        *fi = n[0] * x + n[1] * y + n[2] * z - d;
    }
    let mut pts = [[0.0f64; 3]; 12];
    let mut m = 0;
    for pass in 0..2 {
        m = 0;
        for &(a, b, axis) in &EDGES {
            let (pa, pb) = if pass == 0 {
                (f[a] > 0.0, f[b] > 0.0)
            } else {
                (f[a] >= 0.0, f[b] >= 0.0)
            };
            if pa != pb {
                let t = (f[a] / (f[a] - f[b])).clamp(0.0, 1.0);
                let mut p = [(a & 1) as f64, ((a >> 1) & 1) as f64, ((a >> 2) & 1) as f64];
                p[axis] = t;
                pts[m] = p;
                m += 1;
            }
        }
        if m >= 3 {
            break;
        }
    }
    let mut out = [[0.0; 3]; MAX_POLYGON_VERTICES];
    if m < 3 {
        return (out, 0);
    }
    // Order by pseudo-angle around n in the basis (e1, e2), e1 × e2 = n.
    let helper = if n[0].abs() < 0.6 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let e1 = {
        let v = [
            n[1] * helper[2] - n[2] * helper[1],
            n[2] * helper[0] - n[0] * helper[2],
            n[0] * helper[1] - n[1] * helper[0],
        ];
        let l = 1.0 / (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        v.map(|x| x * l)
    };
    let e2 = [
        n[1] * e1[2] - n[2] * e1[1],
        n[2] * e1[0] - n[0] * e1[2],
        n[0] * e1[1] - n[1] * e1[0],
    ];
    let mut mean = [0.0; 3];
    for p in &pts[..m] {
        for a in 0..3 {
            mean[a] += p[a];
        }
    }
    let im = 1.0 / m as f64;
    let mean = mean.map(|v| v * im);
    let mut ang = [0.0f64; 12];
    for i in 0..m {
        let r = [
            pts[i][0] - mean[0],
            pts[i][1] - mean[1],
            pts[i][2] - mean[2],
        ];
        let x = r[0] * e1[0] + r[1] * e1[1] + r[2] * e1[2];
        let y = r[0] * e2[0] + r[1] * e2[1] + r[2] * e2[2];
        let l = x.abs() + y.abs();
        ang[i] = if l > 0.0 {
            let p = x / l;
            if y < 0.0 {
                3.0 + p
            } else {
                1.0 - p
            }
        } else {
            0.0
        };
    }
    // Insertion sort (≤ 12 items).
    for i in 1..m {
        let (a, p) = (ang[i], pts[i]);
        let mut j = i;
        while j > 0 && ang[j - 1] > a {
            ang[j] = ang[j - 1];
            pts[j] = pts[j - 1];
            j -= 1;
        }
        ang[j] = a;
        pts[j] = p;
    }
    let mut k = 0;
    for i in 0..m {
        if k > 0 && close(out_get(&pts, k - 1), pts[i]) {
            continue;
        }
        if k == MAX_POLYGON_VERTICES {
            break;
        }
        pts[k] = pts[i];
        k += 1;
    }
    while k > 1 && close(pts[k - 1], pts[0]) {
        k -= 1;
    }
    if k < 3 {
        return (out, 0);
    }
    out[..k].copy_from_slice(&pts[..k]);
    (out, k)
}

#[inline(always)]
fn out_get(p: &[[f64; 3]; 12], i: usize) -> [f64; 3] {
    p[i]
}

/// Reference cut (test oracle): Sutherland–Hodgman clipping of a large square of the plane
/// against the cube's six faces.
#[cfg(test)]
pub(crate) fn cut_unit_cube_clip(
    c: [f64; 3],
    n: [f64; 3],
) -> ([[f64; 3]; MAX_POLYGON_VERTICES], usize) {
    let helper = if n[0].abs() < 0.6 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let e1 = {
        let v = [
            n[1] * helper[2] - n[2] * helper[1],
            n[2] * helper[0] - n[0] * helper[2],
            n[0] * helper[1] - n[1] * helper[0],
        ];
        let l = 1.0 / (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        v.map(|x| x * l)
    };
    let e2 = [
        n[1] * e1[2] - n[2] * e1[1],
        n[2] * e1[0] - n[0] * e1[2],
        n[0] * e1[1] - n[1] * e1[0],
    ];
    const R: f64 = 2.0;
    let corner = |a: f64, b: f64| {
        [
            c[0] + a * e1[0] + b * e2[0],
            c[1] + a * e1[1] + b * e2[1],
            c[2] + a * e1[2] + b * e2[2],
        ]
    };
    let mut buf_a = [[0.0f64; 3]; 16];
    let mut buf_b = [[0.0f64; 3]; 16];
    buf_a[0] = corner(-R, -R);
    buf_a[1] = corner(R, -R);
    buf_a[2] = corner(R, R);
    buf_a[3] = corner(-R, R);
    let mut len = 4;
    for axis in 0..3 {
        for (bound, keep_greater) in [(0.0, true), (1.0, false)] {
            let mut out = 0;
            for i in 0..len {
                let p = buf_a[i];
                let q = buf_a[(i + 1) % len];
                let dp = if keep_greater {
                    p[axis] - bound
                } else {
                    bound - p[axis]
                };
                let dq = if keep_greater {
                    q[axis] - bound
                } else {
                    bound - q[axis]
                };
                if dp >= 0.0 {
                    buf_b[out] = p;
                    out += 1;
                }
                if (dp >= 0.0) != (dq >= 0.0) {
                    let t = dp / (dp - dq);
                    let mut x = [
                        p[0] + t * (q[0] - p[0]),
                        p[1] + t * (q[1] - p[1]),
                        p[2] + t * (q[2] - p[2]),
                    ];
                    x[axis] = bound;
                    buf_b[out] = x;
                    out += 1;
                }
            }
            std::mem::swap(&mut buf_a, &mut buf_b);
            len = out;
            if len == 0 {
                return ([[0.0; 3]; MAX_POLYGON_VERTICES], 0);
            }
        }
    }
    // Drop (near-)duplicate consecutive vertices (plane through a cube corner or edge).
    let mut uniq = [[0.0f64; 3]; 16];
    let mut m = 0;
    for &p in &buf_a[..len] {
        if m > 0 && close(uniq[m - 1], p) {
            continue;
        }
        uniq[m] = p;
        m += 1;
    }
    while m > 1 && close(uniq[m - 1], uniq[0]) {
        m -= 1;
    }
    // More than 6 can only come from rounding near a corner: drop the shortest edges.
    while m > MAX_POLYGON_VERTICES {
        let mut best = 0;
        let mut best_d = f64::INFINITY;
        for i in 0..m {
            let a = uniq[i];
            let b = uniq[(i + 1) % m];
            let d = (a[0] - b[0]).abs() + (a[1] - b[1]).abs() + (a[2] - b[2]).abs();
            if d < best_d {
                best_d = d;
                best = (i + 1) % m;
            }
        }
        for j in best..m - 1 {
            uniq[j] = uniq[j + 1];
        }
        m -= 1;
    }
    let mut out = [[0.0; 3]; MAX_POLYGON_VERTICES];
    if m < 3 {
        return (out, 0);
    }
    out[..m].copy_from_slice(&uniq[..m]);
    (out, m)
}

#[inline(always)]
fn close(a: [f64; 3], b: [f64; 3]) -> bool {
    (a[0] - b[0]).abs() <= 1e-12 && (a[1] - b[1]).abs() <= 1e-12 && (a[2] - b[2]).abs() <= 1e-12
}

/// Build the polygon of a voxel from its fit.
#[inline]
pub(crate) fn make_polygon(
    key: VoxelKey,
    own: &VoxelStats,
    fit: &Fit,
    voxel_size: f64,
    attrs: Option<&crate::stats::AttrSums>,
) -> Option<Polygon> {
    let c = own.mean()?;
    let (v, len) = cut_unit_cube(c, fit.normal);
    if len < 3 {
        return None;
    }
    let k = [key.x as f64, key.y as f64, key.z as f64];
    let mut vertices_in_world = [Point3::origin(); MAX_POLYGON_VERTICES];
    for i in 0..len {
        vertices_in_world[i] = Point3::new(
            (k[0] + v[i][0]) * voxel_size,
            (k[1] + v[i][1]) * voxel_size,
            (k[2] + v[i][2]) * voxel_size,
        );
    }
    Some(Polygon {
        key,
        len: len as u8,
        vertices_in_world,
        normal: Vector3::new(fit.normal[0], fit.normal[1], fit.normal[2]),
        planarity: fit.planarity,
        class: fit.class,
        window_points: fit.window_points,
        intensity: attrs.and_then(|a| a.mean_intensity()),
        temperature: attrs.and_then(|a| a.mean_temperature()),
    })
}

/// Windows of the sorted `entries` at the strictly increasing positions `at`, found with
/// cursors on the neighbouring rows (no hash lookups), appended to `out`.
fn windows_sorted<S: Borrow<VoxelStats>>(
    entries: &[(VoxelKey, S)],
    at: &[usize],
    mode: WindowMode,
    out: &mut Vec<VoxelStats>,
) {
    if mode == WindowMode::Single {
        out.extend(at.iter().map(|&i| *entries[i].1.borrow()));
        return;
    }
    let Some(&first) = at.first() else {
        return;
    };
    let len = entries.len();
    let k0 = entries[first].0;
    let mut cur = [0usize; 9];
    for (r, c) in cur.iter_mut().enumerate() {
        let t = k0.offset(r as i32 / 3 - 1, r as i32 % 3 - 1, -1);
        *c = entries.partition_point(|e| e.0 < t);
    }
    for &i in at {
        let k = entries[i].0;
        let own = entries[i].1.borrow();
        let (sx, sy, sz) = window_signs(mode, own);
        // nb[ia][ib][ic]: the neighbour at (ia·sx, ib·sy, ic·sz).
        let mut nb: [[[Option<&VoxelStats>; 2]; 2]; 2] = [[[None; 2]; 2]; 2];
        for (ia, dx) in [0, sx].into_iter().enumerate() {
            for (ib, dy) in [0, sy].into_iter().enumerate() {
                let r = ((dx + 1) * 3 + (dy + 1)) as usize;
                let t = k.offset(dx, dy, -1);
                let mut c = cur[r];
                while c < len && entries[c].0 < t {
                    c += 1;
                }
                cur[r] = c;
                let mut j = c;
                while j < len {
                    let e = entries[j].0;
                    if e.x != t.x || e.y != t.y || e.z > k.z + 1 {
                        break;
                    }
                    if e.z == k.z {
                        nb[ia][ib][0] = Some(entries[j].1.borrow());
                    } else if e.z == k.z + sz {
                        nb[ia][ib][1] = Some(entries[j].1.borrow());
                    }
                    j += 1;
                }
            }
        }
        out.push(window_of(mode, own, |dx, dy, dz| {
            nb[(dx != 0) as usize][(dy != 0) as usize][(dz != 0) as usize]
        }));
    }
}

/// A polygon with no vertices: the placeholder of a voxel without a surface while the batch
/// path writes one slot per voxel (removed before returning).
const NO_POLYGON: Polygon = Polygon {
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

const PAR_CHUNK: usize = 4096;

impl VoxelMap {
    /// Mesh the whole map (batch). Does not touch the incremental cache.
    pub fn mesh(&self, params: &MeshParams) -> VoxelPolygons {
        self.mesh_timed(params, &mut PhaseTimings::default())
    }

    /// [`VoxelMap::mesh`] recording the phases `window` (sort + window merge), `fit`
    /// (eigen-solve, classify, orient) and `cut` (plane–cube polygons). Window and fit run
    /// fused per chunk of 4096 voxels on all threads and are reported as their shares of CPU
    /// time times the wall time of that pass; the cut is a second pass that writes every
    /// polygon straight into the output array.
    pub fn mesh_timed(&self, params: &MeshParams, timings: &mut PhaseTimings) -> VoxelPolygons {
        let t_all = Instant::now();
        let entries = self.sorted_voxels();
        let t_sort = t_all.elapsed();
        let n = entries.len();
        let s = self.voxel_size();
        let with_attrs = self.has_attributes() != (false, false);
        // Pass 1: windows and fits, one slot per voxel.
        let t1 = Instant::now();
        let mut fits: Vec<Option<Fit>> = Vec::with_capacity(n);
        fits.par_extend((0..n).into_par_iter().map(|_| None));
        let cpu: Vec<[f64; 2]> = fits
            .par_chunks_mut(PAR_CHUNK)
            .enumerate()
            .map_init(
                || (Vec::new(), Vec::new()),
                |(wbuf, at), (ci, slots)| {
                    let a = ci * PAR_CHUNK;
                    let t0 = Instant::now();
                    at.clear();
                    at.extend(a..a + slots.len());
                    wbuf.clear();
                    windows_sorted(&entries, at, params.window, wbuf);
                    let t1 = Instant::now();
                    for (slot, w) in slots.iter_mut().zip(wbuf.iter()) {
                        *slot = fit(w, params);
                    }
                    [(t1 - t0).as_secs_f64(), t1.elapsed().as_secs_f64()]
                },
            )
            .collect();
        let pass1 = t1.elapsed();
        // Pass 2: cut, written in place (one slot per voxel), then compacted.
        let t2 = Instant::now();
        let mut polygons: Vec<Polygon> = Vec::with_capacity(n);
        polygons.par_extend(
            entries
                .par_iter()
                .zip(fits.par_iter())
                .with_min_len(256)
                .map(|((k, own), f)| {
                    let Some(f) = f else {
                        return NO_POLYGON;
                    };
                    let attrs = if with_attrs {
                        self.attributes(*k)
                    } else {
                        None
                    };
                    make_polygon(*k, own, f, s, attrs).unwrap_or(NO_POLYGON)
                }),
        );
        drop(fits);
        polygons.retain(|p| p.len > 0);
        let pass2 = t2.elapsed();
        let (has_intensity, has_temperature) = self.has_attributes();
        let (cw, cf) = cpu
            .iter()
            .fold((0.0, 0.0), |(a, b), t| (a + t[0], b + t[1]));
        let share = pass1.as_secs_f64() * cw / (cw + cf).max(1e-12);
        let share = std::time::Duration::from_secs_f64(share);
        timings.push("window", t_sort + share);
        timings.push("fit", pass1.saturating_sub(share));
        timings.push("cut", pass2);
        VoxelPolygons {
            polygons,
            has_intensity,
            has_temperature,
        }
    }

    /// The polygon of one voxel computed from the map through hash lookups (bit-identical to
    /// the batch and incremental paths, which find the window with sorted cursors).
    pub fn polygon_at(&self, key: VoxelKey, params: &MeshParams) -> Option<Polygon> {
        let own = self.get(key)?;
        let w = window_of(params.window, own, |dx, dy, dz| {
            self.get(key.offset(dx, dy, dz))
        });
        let f = fit(&w, params)?;
        make_polygon(key, own, &f, self.voxel_size(), self.attributes(key))
    }

    /// Re-mesh what changed since the last update and return the delta. The first update (or
    /// one with different parameters, or after `load`/`coarsen`) re-meshes everything. After
    /// it, [`VoxelMap::polygons`] equals `self.mesh(params).polygons` exactly.
    ///
    /// Only the voxels near a changed one are looked up (once each): the occupied voxels of the
    /// changed keys dilated by twice the window reach are gathered into a small sorted array,
    /// and the affected windows are merged from it with the batch path's row cursors.
    pub fn update(&mut self, params: &MeshParams) -> MeshDelta {
        let dirty = self.take_dirty();
        let same_params = self.cache_params.as_ref() == Some(params);
        let dirty = match dirty {
            Some(d) if same_params && d.len() * 4 <= self.len() => d,
            _ => return self.update_full(params),
        };
        let (lo, hi) = params.window.affected_range();
        // Windows that may contain a changed voxel, and the voxels those windows may contain
        // (a window reaches as far from its voxel as the affected range, mirrored).
        let candidates = dilate3(&dirty, lo, hi);
        let (rlo, rhi) = (-hi, -lo);
        let region = dilate3(&candidates, rlo, rhi);
        let this = &*self;
        let local: Vec<(VoxelKey, VoxelStats)> = region
            .par_chunks(4096)
            .flat_map_iter(|c| c.iter().filter_map(|&k| this.get(k).map(|st| (k, *st))))
            .collect();
        // Positions in `local` of the occupied candidates; dirty keys no longer occupied.
        let mut at = Vec::with_capacity(local.len());
        let mut gone = Vec::new();
        {
            let (mut ci, mut di) = (0, 0);
            for (i, (k, _)) in local.iter().enumerate() {
                while ci < candidates.len() && candidates[ci] < *k {
                    ci += 1;
                }
                if ci < candidates.len() && candidates[ci] == *k {
                    at.push(i);
                }
                while di < dirty.len() && dirty[di] < *k {
                    gone.push(dirty[di]);
                    di += 1;
                }
                if di < dirty.len() && dirty[di] == *k {
                    di += 1;
                }
            }
            gone.extend_from_slice(&dirty[di..]);
        }
        let s = self.voxel_size();
        let computed: Vec<Vec<(VoxelKey, Option<Polygon>)>> = at
            .par_chunks(1024)
            .map_init(Vec::new, |wbuf, c| {
                wbuf.clear();
                windows_sorted(&local, c, params.window, wbuf);
                c.iter()
                    .zip(wbuf.iter())
                    .map(|(&i, w)| {
                        let (k, own) = &local[i];
                        let p = fit(w, params)
                            .and_then(|f| make_polygon(*k, own, &f, s, this.attributes(*k)));
                        let k = *k;
                        (k, p)
                    })
                    .collect::<Vec<_>>()
            })
            .collect();
        drop(local);
        let mut delta = MeshDelta {
            recomputed: at.len(),
            changed: Vec::with_capacity(at.len()),
            ..MeshDelta::default()
        };
        for (k, p) in computed.into_iter().flatten() {
            match p {
                Some(p) => match self.cache.entry(k) {
                    std::collections::hash_map::Entry::Occupied(mut e) => {
                        if *e.get() != p {
                            e.insert(p);
                            delta.changed.push((k, p));
                        }
                    }
                    std::collections::hash_map::Entry::Vacant(e) => {
                        e.insert(p);
                        delta.changed.push((k, p));
                    }
                },
                None => {
                    if self.cache.remove(&k).is_some() {
                        delta.deleted.push(k);
                    }
                }
            }
        }
        for k in gone {
            if self.cache.remove(&k).is_some() {
                delta.deleted.push(k);
            }
        }
        delta.deleted.sort_unstable();
        delta
    }

    fn update_full(&mut self, params: &MeshParams) -> MeshDelta {
        let polys = self.mesh(params).polygons;
        let mut delta = MeshDelta {
            recomputed: self.len(),
            full: true,
            ..MeshDelta::default()
        };
        let mut cache: KeyMap<Polygon> =
            KeyMap::with_capacity_and_hasher(polys.len(), Default::default());
        for p in polys {
            if self.cache.get(&p.key) != Some(&p) {
                delta.changed.push((p.key, p));
            }
            cache.insert(p.key, p);
        }
        delta.deleted = self
            .cache
            .keys()
            .filter(|k| !cache.contains_key(k))
            .copied()
            .collect();
        delta.deleted.sort_unstable();
        self.cache = cache;
        self.cache_params = Some(*params);
        delta
    }

    /// The current polygons (as of the last [`VoxelMap::update`]), sorted by key.
    pub fn polygons(&self) -> VoxelPolygons {
        let mut polygons: Vec<Polygon> = self.cache.values().copied().collect();
        polygons.par_sort_unstable_by_key(|p| p.key);
        let (has_intensity, has_temperature) = self.has_attributes();
        VoxelPolygons {
            polygons,
            has_intensity,
            has_temperature,
        }
    }

    /// The current mesh (as of the last [`VoxelMap::update`]).
    pub fn current_mesh(&self) -> TriangleMesh {
        self.polygons().to_triangle_mesh()
    }
}

/// A key packed into one `u128` whose order is the key order: each index offset by 2^31 into
/// its own 32-bit field (`x` high). Shifting a key by `o` along an axis is adding `o` to its
/// field, with no carry between fields (indices stay within ±(2^30 + 4)).
#[inline(always)]
fn pack128(k: VoxelKey) -> u128 {
    let f = |v: i32| (v as u32 ^ 0x8000_0000) as u128;
    (f(k.x) << 64) | (f(k.y) << 32) | f(k.z)
}

#[inline(always)]
fn unpack128(p: u128) -> VoxelKey {
    let f = |v: u128| ((v as u32) ^ 0x8000_0000) as i32;
    VoxelKey::new(f(p >> 64), f(p >> 32), f(p))
}

/// Dilate a sorted set of keys by offsets `lo..=hi` (each in `-1..=1`) on every axis: the
/// sorted, deduplicated set of `k + (dx, dy, dz)`. Along z a linear sweep (the shifted
/// intervals of consecutive keys overlap in order); along y and x a merge of the (at most 3)
/// shifted copies, each of which is sorted.
fn dilate3(keys: &[VoxelKey], lo: i32, hi: i32) -> Vec<VoxelKey> {
    if lo == 0 && hi == 0 {
        return keys.to_vec();
    }
    debug_assert!((-1..=1).contains(&lo) && (-1..=1).contains(&hi) && lo <= hi);
    let m = ((hi - lo + 1) as usize).min(3);
    let mut z: Vec<u128> = Vec::with_capacity(keys.len() * 2);
    for &k in keys {
        let p = pack128(k);
        for o in lo..=hi {
            let c = p.wrapping_add(o as i128 as u128);
            if z.last().is_none_or(|&l| l < c) {
                z.push(c);
            }
        }
    }
    let merge = |a: &[u128], shift: u32| -> Vec<u128> {
        let mut d = [0u128; 3];
        for (j, o) in (lo..=hi).enumerate() {
            d[j] = ((o as i128) << shift) as u128;
        }
        let mut idx = [0usize; 3];
        let mut out = Vec::with_capacity(a.len() * 2);
        loop {
            let mut best = u128::MAX;
            for j in 0..m {
                if let Some(&v) = a.get(idx[j]) {
                    best = best.min(v.wrapping_add(d[j]));
                }
            }
            if best == u128::MAX {
                break;
            }
            out.push(best);
            for j in 0..m {
                if a.get(idx[j]).is_some_and(|&v| v.wrapping_add(d[j]) == best) {
                    idx[j] += 1;
                }
            }
        }
        out
    };
    let y = merge(&z, 32);
    drop(z);
    merge(&y, 64).into_iter().map(unpack128).collect()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use mb_core::synth::SplitMix64;

    fn same_cycle(a: &[[f64; 3]], b: &[[f64; 3]]) -> bool {
        if a.len() != b.len() {
            return false;
        }
        if a.is_empty() {
            return true;
        }
        (0..a.len()).any(|r| {
            (0..a.len()).all(|i| {
                let (p, q) = (a[i], b[(i + r) % b.len()]);
                (0..3).all(|j| (p[j] - q[j]).abs() < 1e-9)
            })
        })
    }

    #[test]
    fn edge_cut_matches_clipping_oracle() {
        let mut rng = SplitMix64::new(1);
        let mut cases = Vec::new();
        for _ in 0..20000 {
            let c = [rng.uniform(), rng.uniform(), rng.uniform()];
            let v = rng.unit_vector();
            cases.push((c, [v.x, v.y, v.z]));
        }
        // Faces, edges, corners, axis-aligned and diagonal planes.
        for c in [
            [0.0, 0.5, 0.5],
            [0.5, 0.5, 0.0],
            [0.3, 0.7, 1.0],
            [0.0, 0.0, 0.0],
            [0.5, 0.5, 0.5],
            [1.0, 1.0, 0.2],
        ] {
            for n in [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]] {
                cases.push((c, n));
            }
            let d = 1.0 / 3f64.sqrt();
            cases.push((c, [d, d, d]));
            cases.push((c, [-d, d, d]));
        }
        for (c, n) in cases {
            let (a, la) = cut_unit_cube(c, n);
            let (b, lb) = cut_unit_cube_clip(c, n);
            assert!(
                same_cycle(&a[..la], &b[..lb]),
                "c {c:?} n {n:?}: {:?} vs {:?}",
                &a[..la],
                &b[..lb]
            );
            let interior = c.iter().all(|v| *v > 1e-9 && *v < 1.0 - 1e-9);
            assert!(
                la >= 3 || !interior,
                "plane through an interior point must cut: {c:?} {n:?}"
            );
        }
    }

    #[test]
    fn parallel_triangulation_matches_serial_fan() {
        let mut rng = SplitMix64::new(3);
        let mut polys = Vec::new();
        for i in 0..20000 {
            let c = [rng.uniform(), rng.uniform(), rng.uniform()];
            let v = rng.unit_vector();
            let (pts, len) = cut_unit_cube(c, [v.x, v.y, v.z]);
            let mut p = NO_POLYGON;
            p.key = VoxelKey::new(i, 0, 0);
            p.len = len as u8;
            for (dst, src) in p.vertices_in_world.iter_mut().zip(&pts[..len]) {
                *dst = Point3::new(src[0] + i as f64, src[1], src[2]);
            }
            p.normal = v;
            p.planarity = rng.uniform() as f32;
            p.intensity = (i % 3 != 0).then_some(i as f32);
            if len >= 3 {
                polys.push(p);
            }
        }
        let m = polygons_to_mesh(&polys, true, false);
        let (mut v, mut t, mut inten) = (Vec::new(), Vec::new(), Vec::new());
        for p in &polys {
            let base = v.len() as u32;
            v.extend_from_slice(p.vertices());
            for i in 1..p.len as u32 - 1 {
                t.push([base, base + i, base + i + 1]);
                inten.push(p.intensity.unwrap_or(f32::NAN));
            }
        }
        assert_eq!(m.vertices, v);
        assert_eq!(m.triangles, t);
        assert_eq!(m.face_normals.as_ref().unwrap().len(), t.len());
        assert_eq!(m.face_scalars.len(), 2);
        let got = &m.face_scalars[1].values;
        assert!(got
            .iter()
            .zip(&inten)
            .all(|(a, b)| a.to_bits() == b.to_bits()));
        assert!(m.validate().is_ok());
    }

    #[test]
    fn dilation_matches_brute_force() {
        let mut rng = SplitMix64::new(2);
        let mut keys: Vec<VoxelKey> = (0..500)
            .map(|_| {
                let r = |rng: &mut SplitMix64| (rng.next_u64() % 12) as i32 - 6;
                VoxelKey::new(r(&mut rng), r(&mut rng), r(&mut rng))
            })
            .collect();
        keys.sort();
        keys.dedup();
        for (lo, hi) in [(-1, 1), (-1, 0), (0, 1), (0, 0)] {
            let got = dilate3(&keys, lo, hi);
            let mut want = Vec::new();
            for k in &keys {
                for dx in lo..=hi {
                    for dy in lo..=hi {
                        for dz in lo..=hi {
                            want.push(k.offset(dx, dy, dz));
                        }
                    }
                }
            }
            want.sort();
            want.dedup();
            assert_eq!(got, want);
        }
    }
}
