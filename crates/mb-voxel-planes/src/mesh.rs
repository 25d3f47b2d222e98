//! Meshing the map: sliding window, plane fit, plane–cube cut, incremental updates.

use std::time::Instant;

use mb_core::{FaceScalar, PhaseTimings, TriangleMesh};
use nalgebra::{Point3, Vector3};
use rayon::prelude::*;

use crate::block::{dilate_axis, key_at, local_of, mask_iter, split_local, Block, Mask};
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

/// Fan-triangulate polygons into one mesh (vertices not shared between polygons), in runs of
/// consecutive polygons (one on one thread, eight per thread otherwise) triangulated in
/// parallel and joined in order, so the result does not depend on the thread count.
pub fn polygons_to_mesh(polys: &[Polygon], intensity: bool, temperature: bool) -> TriangleMesh {
    let run = batch_run(polys.len());
    let parts: Vec<MeshArrays> = polys
        .par_chunks(run)
        .map(|c| {
            let mut b = MeshBuilder::with_capacity(c.len(), intensity, temperature);
            for p in c {
                b.push(p);
            }
            b.out
        })
        .collect();
    MeshArrays::concat(parts, intensity, temperature).into_mesh()
}

/// The length of the runs a batch pass splits `n` items into: one run on one thread (nothing
/// to join), else eight per thread (for balance; joining them costs one parallel copy).
fn batch_run(n: usize) -> usize {
    let runs = match rayon::current_num_threads() {
        1 => 1,
        t => 8 * t,
    };
    n.div_ceil(runs).max(1)
}

/// The fan triangles `(0, k, k+1)` of a polygon of `len` vertices stored from index `base`.
fn fan(base: u32, len: usize) -> impl Iterator<Item = [u32; 3]> {
    (1..len.saturating_sub(1) as u32).map(move |k| [base, base + k, base + k + 1])
}

/// The arrays of a fan-triangulated mesh: vertices, triangles, a normal and a planarity per
/// face, and `intensity` / `temperature` per face when the map carries them.
struct MeshArrays {
    vertices: Vec<Point3<f64>>,
    triangles: Vec<[u32; 3]>,
    normals: Vec<Vector3<f32>>,
    planarity: Vec<f32>,
    intensity: Option<Vec<f32>>,
    temperature: Option<Vec<f32>>,
}

impl MeshArrays {
    /// The arrays of `parts` one after another, each part's triangles shifted by the vertices
    /// before it; copied in parallel, array by array, each part's array freed once copied (one
    /// part is returned as it is). The attribute arrays are kept when asked for.
    fn concat(mut parts: Vec<MeshArrays>, intensity: bool, temperature: bool) -> MeshArrays {
        if parts.len() == 1 {
            if let Some(p) = parts.pop() {
                return p;
            }
        }
        let mut base = 0u32;
        let bases: Vec<u32> = parts
            .iter()
            .map(|p| {
                let b = base;
                base += p.vertices.len() as u32;
                b
            })
            .collect();
        fn same<T>(_: usize, x: T) -> T {
            x
        }
        let mut take = |f: fn(&mut MeshArrays) -> Vec<f32>| {
            par_concat(parts.iter_mut().map(f).collect(), 0.0, same)
        };
        let planarity = take(|p| std::mem::take(&mut p.planarity));
        let intensity = intensity.then(|| take(|p| p.intensity.take().unwrap_or_default()));
        let temperature = temperature.then(|| take(|p| p.temperature.take().unwrap_or_default()));
        MeshArrays {
            vertices: par_concat(
                parts
                    .iter_mut()
                    .map(|p| std::mem::take(&mut p.vertices))
                    .collect(),
                Point3::origin(),
                same,
            ),
            triangles: par_concat(
                parts
                    .iter_mut()
                    .map(|p| std::mem::take(&mut p.triangles))
                    .collect(),
                [0; 3],
                |i, t: [u32; 3]| t.map(|v| v + bases[i]),
            ),
            normals: par_concat(
                parts
                    .iter_mut()
                    .map(|p| std::mem::take(&mut p.normals))
                    .collect(),
                Vector3::zeros(),
                same,
            ),
            planarity,
            intensity,
            temperature,
        }
    }

    /// The mesh, with the face scalars in the order planarity, intensity, temperature.
    fn into_mesh(self) -> TriangleMesh {
        let mut m = TriangleMesh {
            vertices: self.vertices,
            triangles: self.triangles,
            face_normals: Some(self.normals),
            ..TriangleMesh::default()
        };
        let scalars = [
            ("planarity", Some(self.planarity)),
            ("intensity", self.intensity),
            ("temperature", self.temperature),
        ];
        for (name, values) in scalars {
            if let Some(values) = values {
                m.face_scalars.push(FaceScalar {
                    name: name.into(),
                    values,
                });
            }
        }
        m
    }
}

/// Fan-triangulates polygons onto the end of a growing mesh: one run of [`polygons_to_mesh`],
/// or of the batch mesher, which cuts each polygon on the stack and appends it here (no
/// polygon array).
pub(crate) struct MeshBuilder {
    out: MeshArrays,
    /// Polygons pushed, and of them of class planar.
    pub(crate) polygons: usize,
    pub(crate) planar: usize,
}

impl MeshBuilder {
    /// Room for about `polygons` polygons: four vertices and two triangles each (the mean of
    /// a plane's cut is under four; beyond that the arrays grow, which for large ones remaps
    /// pages rather than copying). Room never written costs no memory, but reserving the
    /// six-vertex worst case would claim twice the address space of the mesh.
    pub(crate) fn with_capacity(polygons: usize, intensity: bool, temperature: bool) -> Self {
        let nt = polygons * 2;
        Self {
            out: MeshArrays {
                vertices: Vec::with_capacity(polygons * 4),
                triangles: Vec::with_capacity(nt),
                normals: Vec::with_capacity(nt),
                planarity: Vec::with_capacity(nt),
                intensity: intensity.then(|| Vec::with_capacity(nt)),
                temperature: temperature.then(|| Vec::with_capacity(nt)),
            },
            polygons: 0,
            planar: 0,
        }
    }

    /// Append polygon `p`'s vertices and fan triangles.
    #[inline]
    pub(crate) fn push(&mut self, p: &Polygon) {
        let o = &mut self.out;
        let base = o.vertices.len() as u32;
        o.vertices.extend_from_slice(p.vertices());
        let nf = p.normal.cast::<f32>();
        for tri in fan(base, p.len as usize) {
            o.triangles.push(tri);
            o.normals.push(nf);
            o.planarity.push(p.planarity);
            if let Some(v) = o.intensity.as_mut() {
                v.push(p.intensity.unwrap_or(f32::NAN));
            }
            if let Some(v) = o.temperature.as_mut() {
                v.push(p.temperature.unwrap_or(f32::NAN));
            }
        }
        self.polygons += 1;
        self.planar += usize::from(p.class == PlanarityClass::Planar);
    }
}

/// `parts` one after another as one vector, each element passed through `f(part, element)`;
/// the output is filled with `zero` and then copied into, part by part, in parallel; the parts
/// are freed on return.
fn par_concat<T: Copy + Send + Sync>(
    parts: Vec<Vec<T>>,
    zero: T,
    f: impl Fn(usize, T) -> T + Sync,
) -> Vec<T> {
    let lens: Vec<usize> = parts.iter().map(|p| p.len()).collect();
    let n = lens.iter().sum();
    let mut out = Vec::with_capacity(n);
    out.par_extend((0..n).into_par_iter().map(|_| zero));
    split_lens(&mut out, &lens)
        .into_par_iter()
        .zip(parts)
        .enumerate()
        .for_each(|(i, (dst, src))| {
            for (d, s) in dst.iter_mut().zip(src.iter()) {
                *d = f(i, *s);
            }
        });
    out
}

/// `parts` one after another (one part is returned as it is, more are copied in parallel).
fn join<T: Copy + Send + Sync>(mut parts: Vec<Vec<T>>, zero: T) -> Vec<T> {
    if parts.len() == 1 {
        if let Some(p) = parts.pop() {
            return p;
        }
    }
    par_concat(parts, zero, |_, x| x)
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
///
/// Rather than shifting each neighbour into the own frame ([`VoxelStats::shifted`]), the raw
/// sums are added and the shift terms collected per axis: with neighbour offsets `o = s ∘ b`
/// (`s` the window's signs, `b ∈ {0,1}³`), `Σ shifted = Σ raw + (s_a N_a)` for the first
/// moments and `+ s_a T_ab + s_b T_ba + s_a s_b N_ab` for the second, where `N_a`, `N_ab` count
/// the points of neighbours offset along `a` (and `b`) and `T_ab` sums their `Σu_b`.
pub(crate) fn window_of<'a>(
    mode: WindowMode,
    own: &VoxelStats,
    nb: impl FnMut(i32, i32, i32) -> Option<&'a VoxelStats>,
) -> VoxelStats {
    let mut w = VoxelStats::default();
    window_into(mode, own, nb, &mut w);
    w
}

/// A voxel's neighbours at offsets `(dx, dy, dz)`: any closure, or the block-mask lookup of
/// the batch and incremental paths (a type of its own, so its lookup is inlined into the
/// window merge).
pub(crate) trait Neighbours<'a> {
    fn at(&mut self, dx: i32, dy: i32, dz: i32) -> Option<&'a VoxelStats>;
}

impl<'a, F: FnMut(i32, i32, i32) -> Option<&'a VoxelStats>> Neighbours<'a> for F {
    #[inline(always)]
    fn at(&mut self, dx: i32, dy: i32, dz: i32) -> Option<&'a VoxelStats> {
        self(dx, dy, dz)
    }
}

/// [`window_of`] writing into `w`.
#[inline]
pub(crate) fn window_into<'a>(
    mode: WindowMode,
    own: &VoxelStats,
    mut nb: impl Neighbours<'a>,
    w: &mut VoxelStats,
) {
    let (sx, sy, sz) = window_signs(mode, own);
    *w = *own;
    if mode == WindowMode::Single {
        return;
    }
    // The seven neighbours in a fixed order (offset bits x·4 + y·2 + z = 1..7), unrolled so
    // each one's axis terms are known at compile time.
    let mut acc = ShiftTerms {
        na: [0.0; 3],
        nab: [0.0; 3],
        t: [[0.0; 3]; 3],
    };
    acc.add::<false, false, true>(w, nb.at(0, 0, sz));
    acc.add::<false, true, false>(w, nb.at(0, sy, 0));
    acc.add::<false, true, true>(w, nb.at(0, sy, sz));
    acc.add::<true, false, false>(w, nb.at(sx, 0, 0));
    acc.add::<true, false, true>(w, nb.at(sx, 0, sz));
    acc.add::<true, true, false>(w, nb.at(sx, sy, 0));
    acc.add::<true, true, true>(w, nb.at(sx, sy, sz));
    let ShiftTerms { na, nab, t } = acc;
    let o = [sx as f64, sy as f64, sz as f64];
    for a in 0..3 {
        w.s1[a] += o[a] * na[a];
    }
    w.s2[0] += 2.0 * o[0] * t[0][0] + na[0];
    w.s2[1] += o[0] * t[0][1] + o[1] * t[1][0] + o[0] * o[1] * nab[0];
    w.s2[2] += o[0] * t[0][2] + o[2] * t[2][0] + o[0] * o[2] * nab[1];
    w.s2[3] += 2.0 * o[1] * t[1][1] + na[1];
    w.s2[4] += o[1] * t[1][2] + o[2] * t[2][1] + o[1] * o[2] * nab[2];
    w.s2[5] += 2.0 * o[2] * t[2][2] + na[2];
}

/// The shift terms of a window collected per axis (see [`window_of`]).
struct ShiftTerms {
    /// Points of the neighbours offset along each axis.
    na: [f64; 3],
    /// Points of the neighbours offset along x and y, x and z, y and z.
    nab: [f64; 3],
    /// `t[a][b]`: Σu_b of the neighbours offset along `a`.
    t: [[f64; 3]; 3],
}

impl ShiftTerms {
    /// Merge neighbour `s` (offset along x, y, z as the flags say) into the raw sums `w` and
    /// collect its shift terms.
    #[inline(always)]
    fn add<const BX: bool, const BY: bool, const BZ: bool>(
        &mut self,
        w: &mut VoxelStats,
        s: Option<&VoxelStats>,
    ) {
        let Some(s) = s else {
            return;
        };
        w.merge(s);
        let n = s.n as f64;
        for (a, on) in [BX, BY, BZ].into_iter().enumerate() {
            if on {
                self.na[a] += n;
                for (tb, v) in self.t[a].iter_mut().zip(s.s1) {
                    *tb += v;
                }
            }
        }
        if BX && BY {
            self.nab[0] += n;
        }
        if BX && BZ {
            self.nab[1] += n;
        }
        if BY && BZ {
            self.nab[2] += n;
        }
    }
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
    let inv_l2 = 1.0 / l2;
    let planarity = ((l1 - l0) * inv_l2).clamp(0.0, 1.0);
    let linearity = (l2 - l1) * inv_l2;
    let scattering = l0 * inv_l2;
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
    let dl2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    let flip = if dl2 > 0.0 && dn * dn > 1e-12 * dl2 {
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
#[cfg(test)]
pub(crate) fn cut_unit_cube(c: [f64; 3], n: [f64; 3]) -> ([[f64; 3]; MAX_POLYGON_VERTICES], usize) {
    cut_unit_cube_plane(n, plane_offset(n, c))
}

/// The offset `d = n·c` of the plane through `c` of normal `n` (voxel units).
#[inline(always)]
fn plane_offset(n: [f64; 3], c: [f64; 3]) -> f64 {
    n[0] * c[0] + n[1] * c[1] + n[2] * c[2]
}

/// [`cut_unit_cube`] for the plane `n·u = d`.
#[inline]
fn cut_unit_cube_plane(n: [f64; 3], d: f64) -> ([[f64; 3]; MAX_POLYGON_VERTICES], usize) {
    // f_i = n·corner_i − d, summed in the order (x·n₀ + y·n₁) + z·n₂ − d with the products
    // exact (0 or n): the same values as the dot product, without the multiplications.
    let xy = [0.0, n[0], n[1], n[0] + n[1]];
    let mut f = [0.0f64; 8];
    for (i, fi) in f.iter_mut().enumerate() {
        let z = if i & 4 == 0 { 0.0 } else { n[2] };
        *fi = (xy[i & 3] + z) - d;
    }
    // Fast path: no corner within 1e-9 of the plane, so no two cut points can coincide and the
    // corner signs alone fix the cut edges and their order (table).
    let mut mask = 0usize;
    let mut clear = true;
    for (i, fi) in f.iter().enumerate() {
        mask |= usize::from(*fi > 0.0) << i;
        clear &= fi.abs() >= 1e-9;
    }
    let case = &CUT_TABLE[mask];
    if clear && case.len >= 3 {
        let mut out = [[0.0; 3]; MAX_POLYGON_VERTICES];
        for (o, &e) in out.iter_mut().zip(&case.edges[..case.len as usize]) {
            let (a, b, axis) = EDGES[e as usize];
            let t = (f[a] / (f[a] - f[b])).clamp(0.0, 1.0);
            let mut p = CORNERS[a];
            p[axis] = t;
            *o = p;
        }
        return (out, case.len as usize);
    }
    cut_unit_cube_general(&f, n)
}

/// The cube's corners: corner `i` is `(i&1, i>>1&1, i>>2&1)`.
const CORNERS: [[f64; 3]; 8] = [
    [0.0, 0.0, 0.0],
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [1.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [1.0, 0.0, 1.0],
    [0.0, 1.0, 1.0],
    [1.0, 1.0, 1.0],
];

/// The cube's 12 edges as (corner a, corner b, axis); corners as in [`CORNERS`].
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

/// The cut edges of a corner-sign configuration, in counter-clockwise order around the normal
/// (which points to the positive corners); `len` 0 for configurations no plane produces.
#[derive(Debug, Clone, Copy)]
struct CutCase {
    len: u8,
    edges: [u8; MAX_POLYGON_VERTICES],
}

/// [`CutCase`] by corner-sign mask (bit `i` set when corner `i` is on the positive side).
static CUT_TABLE: std::sync::LazyLock<[CutCase; 256]> = std::sync::LazyLock::new(cut_table);

/// Build the cut table: the cut edges are those whose corners differ in sign; consecutive cut
/// edges share a cube face (each face a plane crosses has exactly two); the orientation makes
/// the polygon of edge midpoints counter-clockwise around the direction from the negative to
/// the positive corners.
fn cut_table() -> [CutCase; 256] {
    let mut table = [CutCase {
        len: 0,
        edges: [0; MAX_POLYGON_VERTICES],
    }; 256];
    let corner = |c: usize| [(c & 1) as f64, ((c >> 1) & 1) as f64, ((c >> 2) & 1) as f64];
    // Face f: axis f / 2 at side f % 2; an edge lies on it when both corners do.
    let on_face = |e: usize, f: usize| {
        let (a, b, _) = EDGES[e];
        let (ax, side) = (f / 2, f % 2);
        (a >> ax) & 1 == side && (b >> ax) & 1 == side
    };
    'masks: for (m, slot) in table.iter_mut().enumerate() {
        let pos = |c: usize| (m >> c) & 1 == 1;
        // Only configurations some plane produces (separable by an integer normal with
        // components in -3..=3, which covers every threshold function of three variables).
        let separable = (0..343).any(|i: i32| {
            let w = [i % 7 - 3, (i / 7) % 7 - 3, i / 49 - 3];
            let h = |c: usize| {
                w[0] * (c & 1) as i32 + w[1] * ((c >> 1) & 1) as i32 + w[2] * ((c >> 2) & 1) as i32
            };
            let lo = (0..8).filter(|&c| pos(c)).map(h).min().unwrap_or(i32::MAX);
            let hi = (0..8).filter(|&c| !pos(c)).map(h).max().unwrap_or(i32::MIN);
            hi < lo
        });
        if !separable {
            continue;
        }
        let cut: Vec<usize> = (0..12)
            .filter(|&e| pos(EDGES[e].0) != pos(EDGES[e].1))
            .collect();
        if cut.len() < 3 || cut.len() > MAX_POLYGON_VERTICES {
            continue;
        }
        for f in 0..6 {
            let c = cut.iter().filter(|&&e| on_face(e, f)).count();
            if c != 0 && c != 2 {
                continue 'masks;
            }
        }
        let mut cycle = vec![cut[0]];
        let mut came = usize::MAX;
        loop {
            let cur = cycle[cycle.len() - 1];
            let Some(f) = (0..6).find(|&f| f != came && on_face(cur, f)) else {
                continue 'masks;
            };
            let Some(&next) = cut.iter().find(|&&e| e != cur && on_face(e, f)) else {
                continue 'masks;
            };
            if next == cycle[0] {
                break;
            }
            if cycle.contains(&next) {
                continue 'masks;
            }
            cycle.push(next);
            came = f;
        }
        if cycle.len() != cut.len() {
            continue;
        }
        let mid = |e: usize| {
            let (a, _, axis) = EDGES[e];
            let mut p = corner(a);
            p[axis] = 0.5;
            p
        };
        let mut normal = [0.0; 3];
        for i in 0..cycle.len() {
            let (p, q) = (mid(cycle[i]), mid(cycle[(i + 1) % cycle.len()]));
            normal[0] += p[1] * q[2] - p[2] * q[1];
            normal[1] += p[2] * q[0] - p[0] * q[2];
            normal[2] += p[0] * q[1] - p[1] * q[0];
        }
        let np = m.count_ones() as f64;
        let mut dir = [0.0; 3];
        for c in 0..8 {
            let s = if pos(c) { 1.0 / np } else { -1.0 / (8.0 - np) };
            for (d, v) in dir.iter_mut().zip(corner(c)) {
                *d += s * v;
            }
        }
        if normal[0] * dir[0] + normal[1] * dir[1] + normal[2] * dir[2] < 0.0 {
            cycle.reverse();
        }
        slot.len = cycle.len() as u8;
        for (d, e) in slot.edges.iter_mut().zip(&cycle) {
            *d = *e as u8;
        }
    }
    table
}

/// An orthonormal basis `(e1, e2)` of the plane of unit normal `n`, with `e1 × e2 = n`.
fn plane_basis(n: [f64; 3]) -> ([f64; 3], [f64; 3]) {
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
    (e1, e2)
}

/// The general cut (planes through or near a corner): all cut points, ordered by angle
/// around `n`, near-duplicates removed.
fn cut_unit_cube_general(f: &[f64; 8], n: [f64; 3]) -> ([[f64; 3]; MAX_POLYGON_VERTICES], usize) {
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
    let (e1, e2) = plane_basis(n);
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
    let (e1, e2) = plane_basis(n);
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
    PlaneRec::new(own, fit, attrs).is_some_and(|r| r.write_polygon(out, key, voxel_size))
}

/// Everything a voxel's polygon is made from: the plane `n·u = d` (voxel units, relative to
/// the voxel's corner) and the values the polygon carries. The incremental cache keeps these
/// 64 bytes per voxel instead of the 200-byte polygon; equal records give identical polygons.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PlaneRec {
    normal: [f64; 3],
    d: f64,
    planarity: f32,
    class: PlanarityClass,
    window_points: u32,
    intensity: Option<f32>,
    temperature: Option<f32>,
}

impl PlaneRec {
    /// The record of a voxel with statistics `own`, window fit `fit` and attribute sums.
    #[inline]
    fn new(own: &VoxelStats, fit: &Fit, attrs: Option<&crate::stats::AttrSums>) -> Option<Self> {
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
    fn of_polygon(p: &Polygon, own: &VoxelStats) -> Option<Self> {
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
    fn write_polygon(&self, out: &mut Polygon, key: VoxelKey, voxel_size: f64) -> bool {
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
    fn polygon(&self, key: VoxelKey, voxel_size: f64) -> Option<Polygon> {
        let mut p = NO_POLYGON;
        self.write_polygon(&mut p, key, voxel_size).then_some(p)
    }
}

/// A polygon with no vertices: the starting value a polygon is cut into.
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

/// The polygons of one block kept by incremental meshing: which voxels have one, and their
/// plane records in local order.
#[derive(Debug, Clone, Default)]
pub(crate) struct PolyBlock {
    has: Mask,
    recs: Vec<PlaneRec>,
}

impl PolyBlock {
    /// Heap bytes of the record array.
    pub(crate) fn heap_bytes(&self) -> usize {
        self.recs.capacity() * std::mem::size_of::<PlaneRec>()
    }

    fn index_of(&self, l: u16) -> Option<usize> {
        let (w, b) = split_local(l);
        if (self.has[w] >> b) & 1 == 0 {
            return None;
        }
        let r = self.has[..w].iter().map(|v| v.count_ones()).sum::<u32>()
            + (self.has[w] & ((1u64 << b) - 1)).count_ones();
        Some(r as usize)
    }

    fn get(&self, l: u16) -> Option<&PlaneRec> {
        self.recs.get(self.index_of(l)?)
    }

    fn push(&mut self, l: u16, r: PlaneRec) {
        let (w, b) = split_local(l);
        self.has[w] |= 1 << b;
        self.recs.push(r);
    }
}

/// Updates one block's cached plane records with freshly solved ones (given in local order):
/// in place where a voxel keeps a polygon, by one merge where voxels gain or lose one. The
/// block's changes are appended to the delta being built (blocks in increasing order).
struct CacheUpdate<'d> {
    key: VoxelKey,
    voxel_size: f64,
    block: PolyBlock,
    delta: &'d mut MeshDelta,
    /// Gains (`Some`) and losses (`None`), applied by [`CacheUpdate::finish`].
    structural: Vec<(u16, Option<PlaneRec>)>,
}

impl<'d> CacheUpdate<'d> {
    fn new(key: VoxelKey, voxel_size: f64, block: PolyBlock, delta: &'d mut MeshDelta) -> Self {
        Self {
            key,
            voxel_size,
            block,
            delta,
            structural: Vec::new(),
        }
    }

    /// The new plane record of voxel `l`, if it has one. A record equal to the cached one
    /// gives the same polygon; any other is cut straight into the delta (and counts as none
    /// if its plane misses the cube).
    fn put(&mut self, l: u16, r: Option<&PlaneRec>) {
        let old = self.block.index_of(l);
        let cut = match (old, r) {
            (Some(i), Some(r)) if self.block.recs[i] == *r => return,
            (_, Some(r)) => {
                let key = key_at(self.key, l);
                let changed = &mut self.delta.changed;
                changed.push((key, NO_POLYGON));
                let made = changed
                    .last_mut()
                    .is_some_and(|(_, p)| r.write_polygon(p, key, self.voxel_size));
                if !made {
                    changed.pop();
                }
                made.then_some(r)
            }
            (_, None) => None,
        };
        match (old, cut) {
            (Some(i), Some(r)) => self.block.recs[i] = *r,
            (None, Some(r)) => self.structural.push((l, Some(*r))),
            (Some(_), None) => {
                self.structural.push((l, None));
                self.delta.deleted.push(key_at(self.key, l));
            }
            (None, None) => {}
        }
    }

    /// Apply the gains and losses; the block's new records.
    fn finish(mut self) -> PolyBlock {
        if self.structural.is_empty() {
            return self.block;
        }
        let old = std::mem::take(&mut self.block);
        let gains = self.structural.iter().filter(|e| e.1.is_some()).count();
        self.block.recs.reserve_exact(old.recs.len() + gains);
        let mut s = self.structural.iter().peekable();
        for (l, r) in mask_iter(&old.has).zip(&old.recs) {
            while let Some((sl, sr)) = s.next_if(|e| e.0 < l) {
                if let Some(sr) = sr {
                    self.block.push(*sl, *sr);
                }
            }
            if s.next_if(|e| e.0 == l).is_none() {
                self.block.push(l, *r);
            }
        }
        for (sl, sr) in s {
            if let Some(sr) = sr {
                self.block.push(*sl, *sr);
            }
        }
        self.block
    }
}

/// Something kept per block (a block, a change mask) for the 27 blocks around one block,
/// each looked up once, on first use.
struct Around<'a, T, F: Fn(VoxelKey) -> Option<&'a T>> {
    key: VoxelKey,
    lookup: F,
    cache: [Option<Option<&'a T>>; 27],
}

impl<'a, T, F: Fn(VoxelKey) -> Option<&'a T>> Around<'a, T, F> {
    fn new(key: VoxelKey, lookup: F) -> Self {
        Self {
            key,
            lookup,
            cache: [None; 27],
        }
    }

    /// With every neighbour already known (`near[(ox+1)*9 + (oy+1)*3 + (oz+1)]`): `lookup` is
    /// never called.
    fn known(key: VoxelKey, lookup: F, near: &[Option<&'a T>; 27]) -> Self {
        Self {
            key,
            lookup,
            cache: near.map(Some),
        }
    }

    /// The item of the block at offset `(ox, oy, oz)` (each in `-1..=1`).
    #[inline(always)]
    fn get(&mut self, ox: i32, oy: i32, oz: i32) -> Option<&'a T> {
        match self.cache[((ox + 1) * 9 + (oy + 1) * 3 + (oz + 1)) as usize] {
            Some(v) => v,
            None => self.fill(ox, oy, oz),
        }
    }

    /// Look the block up and cache it: out of line, so the hit path above stays small enough
    /// to inline into the window merge.
    #[cold]
    #[inline(never)]
    fn fill(&mut self, ox: i32, oy: i32, oz: i32) -> Option<&'a T> {
        let v = (self.lookup)(self.key.offset(ox, oy, oz));
        self.cache[((ox + 1) * 9 + (oy + 1) * 3 + (oz + 1)) as usize] = Some(v);
        v
    }
}

/// The local index and block offset of `(x, y, z)` given in a block's local coordinates
/// (each in `-8..16`).
#[inline(always)]
fn locate(x: i32, y: i32, z: i32) -> ((i32, i32, i32), u16) {
    let l = (((x & 7) << 6) | ((y & 7) << 3) | (z & 7)) as u16;
    ((x >> 3, y >> 3, z >> 3), l)
}

/// The statistics of the voxel at `(x, y, z)` in `centre`'s local coordinates.
#[inline(always)]
fn stats_near<'a>(
    centre: &'a Block,
    around: &mut Around<'a, Block, impl Fn(VoxelKey) -> Option<&'a Block>>,
    x: i32,
    y: i32,
    z: i32,
) -> Option<&'a VoxelStats> {
    let ((ox, oy, oz), l) = locate(x, y, z);
    let b = if (ox | oy | oz) == 0 {
        centre
    } else {
        around.get(ox, oy, oz)?
    };
    b.get(l)
}

/// The neighbours of the voxel at `at` (local coordinates) of `block`.
struct Near<'a, 'b, F: Fn(VoxelKey) -> Option<&'a Block>> {
    block: &'a Block,
    around: &'b mut Around<'a, Block, F>,
    at: (i32, i32, i32),
}

impl<'a, F: Fn(VoxelKey) -> Option<&'a Block>> Neighbours<'a> for Near<'a, '_, F> {
    #[inline(always)]
    fn at(&mut self, dx: i32, dy: i32, dz: i32) -> Option<&'a VoxelStats> {
        let (x, y, z) = self.at;
        stats_near(self.block, self.around, x + dx, y + dy, z + dz)
    }
}

/// Whether the voxel at `(x, y, z)` (a block's local coordinates) is set in the change masks.
#[inline(always)]
fn changed_near<'a>(
    masks: &mut Around<'a, Mask, impl Fn(VoxelKey) -> Option<&'a Mask>>,
    x: i32,
    y: i32,
    z: i32,
) -> bool {
    let ((ox, oy, oz), l) = locate(x, y, z);
    let (w, b) = split_local(l);
    masks.get(ox, oy, oz).is_some_and(|m| (m[w] >> b) & 1 == 1)
}

/// The 27 blocks around each block of a key-sorted block list, found by nine cursors, one
/// per row `(x+dx, y+dy)` of blocks, that walk the list in step with the block visited. The
/// batch mesh visits blocks in this order, so each cursor moves about one entry per block,
/// through memory in order, where a hash lookup per neighbour would miss the cache once the
/// map outgrows it.
struct Rows<'s, 'a> {
    blocks: &'s [(VoxelKey, &'a Block)],
    /// Per row, the first entry not before `(x+dx, y+dy, z-1)` of the last block visited.
    pos: [usize; 9],
}

impl<'s, 'a> Rows<'s, 'a> {
    /// Cursors placed for visiting `blocks[at..]` in order.
    fn new(blocks: &'s [(VoxelKey, &'a Block)], at: usize) -> Self {
        let mut pos = [0; 9];
        if let Some((k, _)) = blocks.get(at) {
            for (r, p) in pos.iter_mut().enumerate() {
                let t = k.offset(r as i32 / 3 - 1, r as i32 % 3 - 1, -1);
                *p = blocks.partition_point(|e| e.0.cmp_xyz(&t).is_lt());
            }
        }
        Self { blocks, pos }
    }

    /// The neighbours of `blocks[i]` (itself in the middle), indexed as [`Around`] does;
    /// `i` at or after the last block visited.
    fn around(&mut self, i: usize) -> [Option<&'a Block>; 27] {
        let mut near = [None; 27];
        let Some((k, _)) = self.blocks.get(i) else {
            return near;
        };
        for (r, p) in self.pos.iter_mut().enumerate() {
            let lo = k.offset(r as i32 / 3 - 1, r as i32 % 3 - 1, -1);
            while self
                .blocks
                .get(*p)
                .is_some_and(|e| e.0.cmp_xyz(&lo).is_lt())
            {
                *p += 1;
            }
            for (ek, eb) in self.blocks[*p..].iter().take(3) {
                let dz = ek.z - lo.z;
                if (ek.x, ek.y) != (lo.x, lo.y) || dz > 2 {
                    break;
                }
                near[r * 3 + dz as usize] = Some(*eb);
            }
        }
        near
    }
}

/// Per-thread scratch space of [`solve_block`].
#[derive(Default)]
struct SolveBufs {
    /// Selected voxels: local index and position in the block (`usize::MAX`: unoccupied).
    at: Vec<(u16, usize)>,
    /// Their windows (unused for unoccupied ones).
    windows: Vec<VoxelStats>,
    fits: Vec<Option<Fit>>,
}

/// Solve the windows of the voxels of block `bk` selected by `mask` (local order): merge the
/// window (neighbours found through the block masks), fit. Calls `emit(local, record)` for
/// every selected local index (`None` for an unoccupied one or one without a plane), which
/// cuts the polygon where it is wanted, and adds the CPU time of the three phases (window,
/// fit, emit) to `times`. With `changed`, a selected voxel is
/// skipped (no `emit`) unless it or a voxel of its window changed. The neighbouring blocks are
/// `near` when the caller knows them ([`Rows`]), else looked up as needed. Returns the number
/// of windows solved.
#[allow(clippy::too_many_arguments)]
fn solve_block(
    map: &VoxelMap,
    bk: VoxelKey,
    block: &Block,
    mask: &Mask,
    params: &MeshParams,
    changed: Option<&KeyMap<Mask>>,
    near: Option<&[Option<&Block>; 27]>,
    bufs: &mut SolveBufs,
    times: &mut [f64; 3],
    mut emit: impl FnMut(u16, Option<&PlaneRec>),
) -> usize {
    let t0 = Instant::now();
    let lookup = |k| map.block(k);
    let mut nh = match near {
        Some(near) => Around::known(bk, lookup, near),
        None => Around::new(bk, lookup),
    };
    let mut dirty = changed.map(|m| Around::new(bk, move |k| m.get(&k)));
    bufs.at.clear();
    let mut used = 0;
    for l in mask_iter(mask) {
        let (w, b) = split_local(l);
        if (block.occ[w] >> b) & 1 == 0 {
            bufs.at.push((l, usize::MAX));
            continue;
        }
        let i = block.rank[w] as usize + (block.occ[w] & ((1u64 << b) - 1)).count_ones() as usize;
        let own = &block.stats[i];
        let (x, y, z) = ((l >> 6) as i32, ((l >> 3) & 7) as i32, (l & 7) as i32);
        if let Some(d) = dirty.as_mut() {
            let (sx, sy, sz) = window_signs(params.window, own);
            let touched = [0, sx].into_iter().any(|dx| {
                [0, sy].into_iter().any(|dy| {
                    [0, sz]
                        .into_iter()
                        .any(|dz| changed_near(d, x + dx, y + dy, z + dz))
                })
            });
            if !touched {
                continue;
            }
        }
        if bufs.windows.len() <= used {
            bufs.windows.push(VoxelStats::default());
        }
        let near = Near {
            block,
            around: &mut nh,
            at: (x, y, z),
        };
        window_into(params.window, own, near, &mut bufs.windows[used]);
        used += 1;
        bufs.at.push((l, i));
    }
    let t1 = Instant::now();
    bufs.fits.clear();
    let mut wins = bufs.windows.iter();
    for (_, i) in &bufs.at {
        bufs.fits.push(match *i {
            usize::MAX => None,
            _ => wins.next().and_then(|w| fit(w, params)),
        });
    }
    let t2 = Instant::now();
    for ((l, i), f) in bufs.at.iter().zip(&bufs.fits) {
        let rec = f
            .as_ref()
            .and_then(|f| PlaneRec::new(&block.stats[*i], f, block.attrs.get(*i)));
        emit(*l, rec.as_ref());
    }
    let t3 = Instant::now();
    times[0] += (t1 - t0).as_secs_f64();
    times[1] += (t2 - t1).as_secs_f64();
    times[2] += (t3 - t2).as_secs_f64();
    used
}

/// Cut the polygon of record `r` (voxel `key`) straight into the end of `out`, if its plane
/// meets the cube.
#[inline]
fn push_polygon(out: &mut Vec<Polygon>, r: &PlaneRec, key: VoxelKey, voxel_size: f64) {
    out.push(NO_POLYGON);
    let made = out
        .last_mut()
        .is_some_and(|p| r.write_polygon(p, key, voxel_size));
    if !made {
        out.pop();
    }
}

/// Record the phases `window` (`sort` plus its share), `fit` and `cut` of a pass of wall time
/// `pass` whose CPU time per phase is `cpu`.
fn push_phases(
    timings: &mut PhaseTimings,
    sort: std::time::Duration,
    pass: std::time::Duration,
    cpu: &[f64; 3],
) {
    let total = (cpu[0] + cpu[1] + cpu[2]).max(1e-12);
    let share = |i: usize| std::time::Duration::from_secs_f64(pass.as_secs_f64() * cpu[i] / total);
    timings.push("window", sort + share(0));
    timings.push("fit", share(1));
    timings.push("cut", share(2));
}

/// The run length that gives each thread one run of consecutive items (`with_min_len`), so a
/// fold makes one output per thread and the join copies at most once.
fn run_len(n: usize) -> usize {
    (n / rayon::current_num_threads().max(1)).max(1)
}

/// `a` followed by `b`, copying nothing when `a` is empty (the reduction's identity).
fn concat<T>(mut a: Vec<T>, mut b: Vec<T>) -> Vec<T> {
    if a.is_empty() {
        return b;
    }
    a.append(&mut b);
    a
}

/// The blocks (sorted) whose voxels' windows may contain a voxel of `dirty` (sorted blocks
/// with masks): the masks dilated by the window's reach, mirrored (a voxel `v` is affected by
/// `d` when `v − d` lies in [`WindowMode::affected_range`]).
fn affected(dirty: Vec<(VoxelKey, Mask)>, mode: WindowMode) -> Vec<(VoxelKey, Mask)> {
    let (lo, hi) = mode.affected_range();
    // v = d + o with o in lo..=hi: spreading towards minus when lo < 0, towards plus when hi > 0.
    let (down, up) = (lo < 0, hi > 0);
    if !down && !up {
        return dirty;
    }
    let mut cur = dirty;
    for axis in 0..3 {
        let mut out: KeyMap<Mask> =
            KeyMap::with_capacity_and_hasher(cur.len() * 2, Default::default());
        let step = |k: VoxelKey, d: i32| match axis {
            0 => k.offset(d, 0, 0),
            1 => k.offset(0, d, 0),
            _ => k.offset(0, 0, d),
        };
        let mut or = |k: VoxelKey, m: &Mask| {
            if m.iter().any(|&w| w != 0) {
                let e = out.entry(k).or_insert([0; 8]);
                for (a, b) in e.iter_mut().zip(m) {
                    *a |= *b;
                }
            }
        };
        for (k, m) in &cur {
            let (inner, below, above) = dilate_axis(m, axis, down, up);
            or(*k, &inner);
            or(step(*k, -1), &below);
            or(step(*k, 1), &above);
        }
        cur = out.into_iter().collect();
        cur.sort_unstable_by(|a, b| a.0.cmp_xyz(&b.0));
    }
    cur
}

impl VoxelMap {
    /// Mesh the whole map (batch). Does not touch the incremental cache.
    pub fn mesh(&self, params: &MeshParams) -> VoxelPolygons {
        self.mesh_timed(params, &mut PhaseTimings::default())
    }

    /// [`VoxelMap::mesh`] recording the phases `window` (block sort + window merge), `fit`
    /// (eigen-solve, classify, orient) and `cut` (plane–cube polygons, cut straight into the
    /// vector of their run of blocks; the runs are joined in parallel). The three run block by
    /// block on all threads; each is reported as its share of the CPU time times the wall time
    /// of the pass.
    pub fn mesh_timed(&self, params: &MeshParams, timings: &mut PhaseTimings) -> VoxelPolygons {
        let t_all = Instant::now();
        let blocks = self.sorted_blocks();
        let t_sort = t_all.elapsed();
        let t1 = Instant::now();
        let s = self.voxel_size();
        let (parts, c) = self.solve_runs(&blocks, params, Vec::with_capacity, |out, k, r| {
            push_polygon(out, r, k, s)
        });
        let polygons = join(parts, NO_POLYGON);
        push_phases(timings, t_sort, t1.elapsed(), &c);
        let (has_intensity, has_temperature) = self.has_attributes();
        VoxelPolygons {
            polygons,
            has_intensity,
            has_temperature,
        }
    }

    /// Mesh the whole map into a triangle mesh, recording the phases of
    /// [`VoxelMap::mesh_timed`] and `triangulate`; also returns the number of polygons and of
    /// planar ones. The mesh equals `self.mesh(params).to_triangle_mesh()`, but no polygon
    /// array is made: each polygon is cut on the stack and fan-triangulated onto the end of
    /// its run's mesh at once, so the triangulation is timed within `cut`; `triangulate` joins
    /// the runs ([`batch_run`]) in order. Against cutting into a polygon array first, 224
    /// bytes per voxel less memory written and read (10% faster at 10⁷ points on one thread).
    pub(crate) fn triangle_mesh_timed(
        &self,
        params: &MeshParams,
        timings: &mut PhaseTimings,
    ) -> (TriangleMesh, usize, usize) {
        let t_all = Instant::now();
        let blocks = self.sorted_blocks();
        let t_sort = t_all.elapsed();
        let t1 = Instant::now();
        let s = self.voxel_size();
        let (has_intensity, has_temperature) = self.has_attributes();
        let make = |voxels| {
            let b = MeshBuilder::with_capacity(voxels, has_intensity, has_temperature);
            (b, NO_POLYGON)
        };
        let (parts, c) = self.solve_runs(&blocks, params, make, |(b, poly), k, r| {
            // Cut on the stack, then append the fan.
            if r.write_polygon(poly, k, s) {
                b.push(poly);
            }
        });
        let polygons = parts.iter().map(|(b, _)| b.polygons).sum();
        let planar = parts.iter().map(|(b, _)| b.planar).sum();
        push_phases(timings, t_sort, t1.elapsed(), &c);
        let mesh = timings.time("triangulate", || {
            let parts = parts.into_iter().map(|(b, _)| b.out).collect();
            MeshArrays::concat(parts, has_intensity, has_temperature).into_mesh()
        });
        (mesh, polygons, planar)
    }

    /// Solve every window of `blocks` in runs of consecutive blocks ([`batch_run`]), in
    /// parallel: each run's output starts as `make(voxels in the run)` and `emit(output, key,
    /// record)` adds each voxel with a plane to it, in key order. Returns the outputs in block
    /// order and the CPU time of the phases.
    fn solve_runs<O: Send>(
        &self,
        blocks: &[(VoxelKey, &Block)],
        params: &MeshParams,
        make: impl Fn(usize) -> O + Sync,
        emit: impl Fn(&mut O, VoxelKey, &PlaneRec) + Sync,
    ) -> (Vec<O>, [f64; 3]) {
        let run = batch_run(blocks.len());
        let parts: Vec<(O, [f64; 3])> = blocks
            .par_chunks(run)
            .enumerate()
            .map(|(ri, chunk)| {
                let mut out = make(chunk.iter().map(|(_, b)| b.len()).sum());
                let mut c = [0.0; 3];
                let range = ri * run..ri * run + chunk.len();
                self.solve_run(blocks, range, params, &mut c, |k, r| emit(&mut out, k, r));
                (out, c)
            })
            .collect();
        let mut cpu = [0.0; 3];
        for (_, t) in &parts {
            for (a, b) in cpu.iter_mut().zip(t) {
                *a += b;
            }
        }
        (parts.into_iter().map(|(o, _)| o).collect(), cpu)
    }

    /// Solve every window of the blocks `blocks[range]` on this thread, calling
    /// `emit(key, record)` for each voxel with a plane, in key order; adds the phases' CPU
    /// time to `times`.
    fn solve_run(
        &self,
        blocks: &[(VoxelKey, &Block)],
        range: std::ops::Range<usize>,
        params: &MeshParams,
        times: &mut [f64; 3],
        mut emit: impl FnMut(VoxelKey, &PlaneRec),
    ) {
        let mut bufs = SolveBufs::default();
        let mut rows = Rows::new(blocks, range.start);
        for i in range {
            let Some((bk, b)) = blocks.get(i) else {
                break;
            };
            let near = rows.around(i);
            solve_block(
                self,
                *bk,
                b,
                &b.occ,
                params,
                None,
                Some(&near),
                &mut bufs,
                times,
                |l, r| {
                    if let Some(r) = r {
                        emit(key_at(*bk, l), r);
                    }
                },
            );
        }
    }

    /// The polygon of one voxel computed from the map through hash lookups (bit-identical to
    /// the batch and incremental paths, which find the window through the block masks).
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
    /// Only the windows that may contain a changed voxel are re-solved: the changed voxels
    /// become per-block bit masks, dilated by the window's reach with word shifts, and each
    /// affected block is solved like the batch path does, against its cached plane records.
    pub fn update(&mut self, params: &MeshParams) -> MeshDelta {
        let dirty = self.take_dirty();
        let same_params = self.cache_params.as_ref() == Some(params);
        match dirty {
            Some(d) if same_params && d.len() * 4 <= self.len() => self.update_dirty(d, params),
            _ => self.update_full(params),
        }
    }

    /// The incremental part of [`VoxelMap::update`]: re-solve the windows around `dirty`.
    #[inline(never)]
    fn update_dirty(&mut self, dirty: Vec<VoxelKey>, params: &MeshParams) -> MeshDelta {
        let mut masks: KeyMap<Mask> =
            KeyMap::with_capacity_and_hasher(dirty.len() / 16 + 16, Default::default());
        for k in &dirty {
            let (w, b) = split_local(local_of(*k));
            masks.entry(k.block()).or_insert([0; 8])[w] |= 1 << b;
        }
        drop(dirty);
        let mut blocks: Vec<(VoxelKey, Mask)> = masks.iter().map(|(k, m)| (*k, *m)).collect();
        blocks.sort_unstable_by(|a, b| a.0.cmp_xyz(&b.0));
        let jobs: Vec<(VoxelKey, Mask, PolyBlock)> = affected(blocks, params.window)
            .into_iter()
            .map(|(bk, m)| {
                let cached = self.cache.remove(&bk).unwrap_or_default();
                (bk, m, cached)
            })
            .collect();
        let this = &*self;
        let masks = &masks;
        let empty = Block::default();
        // One run of consecutive blocks per thread appends its polygons to one delta (in block
        // order); the runs are joined in order, so a polygon is copied at most once, and not
        // at all on one thread (the delta of a sparse 100k-point scan is ~11 MB). Each run
        // reserves room for its share of the voxels it may re-solve.
        let run = run_len(jobs.len());
        let bound: usize = jobs
            .iter()
            .map(|(bk, m, _)| {
                let occ = this.block(*bk).map_or([0; 8], |b| b.occ);
                let both = m.iter().zip(&occ).map(|(a, b)| (a & b).count_ones());
                both.sum::<u32>() as usize
            })
            .sum();
        let reserve = bound / jobs.len().div_ceil(run).max(1);
        let (delta, blocks) = jobs
            .into_par_iter()
            .with_min_len(run)
            .fold(
                || {
                    let changed = Vec::with_capacity(reserve);
                    let delta = MeshDelta {
                        changed,
                        ..MeshDelta::default()
                    };
                    (delta, Vec::new(), SolveBufs::default())
                },
                |(mut delta, mut blocks, mut bufs), (bk, m, cached)| {
                    let block = this.block(bk).unwrap_or(&empty);
                    let mut up = CacheUpdate::new(bk, this.voxel_size(), cached, &mut delta);
                    let solved = solve_block(
                        this,
                        bk,
                        block,
                        &m,
                        params,
                        Some(masks),
                        None,
                        &mut bufs,
                        &mut [0.0; 3],
                        |l, p| up.put(l, p),
                    );
                    blocks.push((bk, up.finish()));
                    delta.recomputed += solved;
                    (delta, blocks, bufs)
                },
            )
            .map(|(delta, blocks, _)| (delta, blocks))
            .reduce(
                || (MeshDelta::default(), Vec::new()),
                |(a, ab), (b, bb)| {
                    let delta = MeshDelta {
                        changed: concat(a.changed, b.changed),
                        deleted: concat(a.deleted, b.deleted),
                        recomputed: a.recomputed + b.recomputed,
                        full: false,
                    };
                    (delta, concat(ab, bb))
                },
            );
        for (bk, block) in blocks {
            if !block.recs.is_empty() {
                self.cache.insert(bk, block);
            }
        }
        delta
    }

    fn update_full(&mut self, params: &MeshParams) -> MeshDelta {
        let polys = self.mesh(params).polygons;
        let mut delta = MeshDelta {
            recomputed: self.len(),
            full: true,
            ..MeshDelta::default()
        };
        let mut cache: KeyMap<PolyBlock> = KeyMap::default();
        for group in polys.chunk_by(|a, b| a.key.block() == b.key.block()) {
            let bk = group[0].key.block();
            let old = self.cache.get(&bk);
            let stats = self.block(bk);
            let mut pb = PolyBlock {
                has: [0; 8],
                recs: Vec::with_capacity(group.len()),
            };
            for p in group {
                let l = local_of(p.key);
                let own = stats.and_then(|b| b.get(l));
                let Some(r) = own.and_then(|own| PlaneRec::of_polygon(p, own)) else {
                    continue; // cannot happen: every polygon's voxel is occupied
                };
                if old.and_then(|o| o.get(l)) != Some(&r) {
                    delta.changed.push((p.key, *p));
                }
                pb.push(l, r);
            }
            cache.insert(bk, pb);
        }
        for (bk, old) in &self.cache {
            let new = cache.get(bk);
            for l in mask_iter(&old.has) {
                if new.and_then(|n| n.get(l)).is_none() {
                    delta.deleted.push(key_at(*bk, l));
                }
            }
        }
        delta.deleted.sort_unstable();
        self.cache = cache;
        self.cache_params = Some(*params);
        delta
    }

    /// The current polygons (as of the last [`VoxelMap::update`]), sorted by key: cut from the
    /// cached plane records, in parallel over blocks (identical to `mesh()` of the same map).
    pub fn polygons(&self) -> VoxelPolygons {
        let mut blocks: Vec<(&VoxelKey, &PolyBlock)> = self.cache.iter().collect();
        blocks.sort_unstable_by(|a, b| a.0.cmp_xyz(b.0));
        let s = self.voxel_size();
        let polygons: Vec<Polygon> = blocks
            .par_iter()
            .with_min_len(16)
            .flat_map_iter(|(bk, b)| {
                mask_iter(&b.has)
                    .zip(&b.recs)
                    .filter_map(move |(l, r)| r.polygon(key_at(**bk, l), s))
            })
            .collect();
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
    fn cut_table_matches_the_general_cut() {
        let mut rng = SplitMix64::new(11);
        let mut fast = 0;
        for _ in 0..50000 {
            let c = [
                rng.range(-0.2, 1.2),
                rng.range(-0.2, 1.2),
                rng.range(-0.2, 1.2),
            ];
            let v = rng.unit_vector();
            let n = [v.x, v.y, v.z];
            let d = n[0] * c[0] + n[1] * c[1] + n[2] * c[2];
            let mut f = [0.0f64; 8];
            for (i, fi) in f.iter_mut().enumerate() {
                let p = [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64];
                *fi = n[0] * p[0] + n[1] * p[1] + n[2] * p[2] - d;
            }
            let (a, la) = cut_unit_cube(c, n);
            let (b, lb) = cut_unit_cube_general(&f, n);
            assert!(same_cycle(&a[..la], &b[..lb]), "{c:?} {n:?}");
            let mask = f
                .iter()
                .enumerate()
                .fold(0, |m, (i, v)| m | (usize::from(*v > 0.0) << i));
            if lb >= 3 && f.iter().all(|v| v.abs() >= 1e-9) {
                assert!(
                    CUT_TABLE[mask].len as usize == lb,
                    "mask {mask:#010b} not in the table"
                );
                fast += 1;
            }
        }
        assert!(fast > 20000);
        // The table holds exactly the configurations planes produce: the 104 threshold functions
        // of three variables minus the two constants.
        let cases = CUT_TABLE.iter().filter(|c| c.len >= 3).count();
        assert_eq!(cases, 102);
    }

    /// The row cursors against a brute-force search of the sorted list, visiting every block
    /// in order from a cold start at any index, over dense and sparse random block sets.
    #[test]
    fn row_cursors_find_the_same_neighbours_as_a_search() {
        let mut rng = SplitMix64::new(8);
        for (n, span) in [(300, 6), (300, 20), (40, 3)] {
            let mut keys: Vec<VoxelKey> = (0..n)
                .map(|_| {
                    let c = |r: &mut SplitMix64| (r.uniform() * span as f64) as i32 - span / 2;
                    VoxelKey::new(c(&mut rng), c(&mut rng), c(&mut rng))
                })
                .collect();
            keys.sort_unstable_by(|a, b| a.cmp_xyz(b));
            keys.dedup();
            let store: Vec<Block> = keys.iter().map(|_| Block::default()).collect();
            let blocks: Vec<(VoxelKey, &Block)> = keys.iter().copied().zip(&store).collect();
            let find = |k: VoxelKey| blocks.iter().find(|e| e.0 == k).map(|e| e.1);
            for start in [0, blocks.len() / 3, blocks.len() - 1] {
                let mut rows = Rows::new(&blocks, start);
                for (i, (k, _)) in blocks.iter().enumerate().skip(start) {
                    let near = rows.around(i);
                    for (j, got) in near.iter().enumerate() {
                        let o = (j as i32 / 9 - 1, (j as i32 / 3) % 3 - 1, j as i32 % 3 - 1);
                        let want = find(k.offset(o.0, o.1, o.2));
                        assert_eq!(
                            got.map(|b| b as *const Block),
                            want.map(|b| b as *const Block),
                            "block {i} offset {o:?}"
                        );
                    }
                }
            }
        }
    }

    /// Both triangulation paths (the parallel slices on several threads, the appending
    /// builder on one) against a plain fan.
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
        let on = |threads: usize| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| polygons_to_mesh(&polys, true, false))
        };
        for threads in [1, 3] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let empty = pool.install(|| polygons_to_mesh(&[], true, true));
            assert!(empty.vertices.is_empty() && empty.triangles.is_empty());
            let names: Vec<&str> = empty.face_scalars.iter().map(|s| s.name.as_str()).collect();
            assert_eq!(names, ["planarity", "intensity", "temperature"]);
        }
        let (m, one) = (on(3), on(1));
        assert_eq!((&one.vertices, &one.triangles), (&m.vertices, &m.triangles));
        assert_eq!(one.face_normals, m.face_normals);
        let bits = |m: &TriangleMesh| -> Vec<(String, Vec<u32>)> {
            let f = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect();
            m.face_scalars
                .iter()
                .map(|s| (s.name.clone(), f(&s.values)))
                .collect()
        };
        assert_eq!(
            bits(&one),
            bits(&m),
            "face scalars differ between the two paths"
        );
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
}
