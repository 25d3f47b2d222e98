//! Fan triangulation of polygons into one indexed mesh, in runs joined in order.

use mb_core::{FaceScalar, TriangleMesh};
use nalgebra::{Point3, Vector3};
use rayon::prelude::*;

use crate::mesh::params::PlanarityClass;
use crate::mesh::polygon::{Polygon, VoxelPolygons};

/// Which optional face scalars a voxel-planes mesh carries (`planarity` it always has).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct FaceScalars {
    /// `intensity`: the voxel's mean intensity (NaN where its points had none).
    pub intensity: bool,
    /// `temperature`: the voxel's mean temperature (NaN where its points had none).
    pub temperature: bool,
    /// `plane_source`: where the plane came from ([`crate::PlaneSource::as_scalar`]: 0 the
    /// own window, 1 the octant window, 2–4 a coarser level, −1 a splat); present when a fill
    /// strategy is on.
    pub source: bool,
}

impl VoxelPolygons {
    /// The face scalars the mesh of these polygons carries.
    pub fn face_scalars(&self) -> FaceScalars {
        FaceScalars {
            intensity: self.has_intensity,
            temperature: self.has_temperature,
            source: self.has_source,
        }
    }

    /// Fan-triangulate into an indexed mesh (vertices not shared between voxels), with face
    /// normals, the face scalars of [`VoxelPolygons::face_scalars`] and, when some polygon
    /// carries a colour, face colours.
    pub fn to_triangle_mesh(&self) -> TriangleMesh {
        polygons_to_mesh(&self.polygons, self.face_scalars())
    }
}

/// The face colour of a polygon without one in a mesh whose other polygons have one: mid grey.
pub const NO_COLOUR: mb_core::Rgb = [128, 128, 128];

/// Fan-triangulate polygons into one mesh (vertices not shared between polygons), in runs of
/// consecutive polygons (one on one thread, eight per thread otherwise) triangulated in
/// parallel and joined in order, so the result does not depend on the thread count.
pub fn polygons_to_mesh(polys: &[Polygon], scalars: FaceScalars) -> TriangleMesh {
    let run = batch_run(polys.len());
    let parts: Vec<MeshArrays> = polys
        .par_chunks(run)
        .map(|c| {
            let mut b = MeshBuilder::with_capacity(c.len(), scalars);
            for p in c {
                b.push(p);
            }
            b.out
        })
        .collect();
    MeshArrays::concat(parts, scalars).into_mesh()
}

/// The length of the runs a batch pass splits `n` items into: one run on one thread (nothing
/// to join), else eight per thread (for balance; joining them costs one parallel copy).
pub(crate) fn batch_run(n: usize) -> usize {
    let runs = match rayon::current_num_threads() {
        1 => 1,
        t => 8 * t,
    };
    n.div_ceil(runs).max(1)
}

/// The fan triangles `(0, k, k+1)` of a polygon of `len` vertices stored from index `base`.
pub(crate) fn fan(base: u32, len: usize) -> impl Iterator<Item = [u32; 3]> {
    (1..len.saturating_sub(1) as u32).map(move |k| [base, base + k, base + k + 1])
}

/// The arrays of a fan-triangulated mesh: vertices, triangles, a normal and a planarity per
/// face, `intensity` / `temperature` / `plane_source` per face when asked for, and a colour
/// per face once some polygon carried one.
pub(crate) struct MeshArrays {
    vertices: Vec<Point3<f64>>,
    triangles: Vec<[u32; 3]>,
    normals: Vec<Vector3<f32>>,
    planarity: Vec<f32>,
    intensity: Option<Vec<f32>>,
    temperature: Option<Vec<f32>>,
    source: Option<Vec<f32>>,
    colours: Option<Vec<mb_core::Rgb>>,
}

impl MeshArrays {
    /// The arrays of `parts` one after another, each part's triangles shifted by the vertices
    /// before it; copied in parallel, array by array, each part's array freed once copied (one
    /// part is returned as it is). The attribute arrays are kept when asked for.
    pub(crate) fn concat(mut parts: Vec<MeshArrays>, scalars: FaceScalars) -> MeshArrays {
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
        let intensity = scalars
            .intensity
            .then(|| take(|p| p.intensity.take().unwrap_or_default()));
        let temperature = scalars
            .temperature
            .then(|| take(|p| p.temperature.take().unwrap_or_default()));
        let source = scalars
            .source
            .then(|| take(|p| p.source.take().unwrap_or_default()));
        // Colours are kept when any part has them; a part without gets NO_COLOUR per face.
        let colours = parts.iter().any(|p| p.colours.is_some()).then(|| {
            par_concat(
                parts
                    .iter_mut()
                    .map(|p| {
                        let n = p.triangles.len();
                        p.colours.take().unwrap_or_else(|| vec![NO_COLOUR; n])
                    })
                    .collect(),
                NO_COLOUR,
                same,
            )
        });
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
            source,
            colours,
        }
    }

    /// The mesh, with the face scalars in the order planarity, intensity, temperature,
    /// plane_source.
    pub(crate) fn into_mesh(self) -> TriangleMesh {
        let mut m = TriangleMesh {
            vertices: self.vertices,
            triangles: self.triangles,
            face_normals: Some(self.normals),
            face_colors: self.colours,
            ..TriangleMesh::default()
        };
        let scalars = [
            ("planarity", Some(self.planarity)),
            ("intensity", self.intensity),
            ("temperature", self.temperature),
            ("plane_source", self.source),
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
    pub(crate) out: MeshArrays,
    /// Polygons pushed, and of them of class planar.
    pub(crate) polygons: usize,
    pub(crate) planar: usize,
}

impl MeshBuilder {
    /// Room for about `polygons` polygons: four vertices and two triangles each (the mean of
    /// a plane's cut is under four; beyond that the arrays grow, which for large ones remaps
    /// pages rather than copying). Room never written costs no memory, but reserving the
    /// six-vertex worst case would claim twice the address space of the mesh.
    pub(crate) fn with_capacity(polygons: usize, scalars: FaceScalars) -> Self {
        let nt = polygons * 2;
        Self {
            out: MeshArrays {
                vertices: Vec::with_capacity(polygons * 4),
                triangles: Vec::with_capacity(nt),
                normals: Vec::with_capacity(nt),
                planarity: Vec::with_capacity(nt),
                intensity: scalars.intensity.then(|| Vec::with_capacity(nt)),
                temperature: scalars.temperature.then(|| Vec::with_capacity(nt)),
                source: scalars.source.then(|| Vec::with_capacity(nt)),
                colours: None,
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
        if p.colour.is_some() && o.colours.is_none() {
            // The first coloured polygon: the faces before it get NO_COLOUR.
            o.colours = Some(vec![NO_COLOUR; o.triangles.len()]);
        }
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
            if let Some(v) = o.source.as_mut() {
                v.push(p.source.as_scalar());
            }
            if let Some(v) = o.colours.as_mut() {
                v.push(p.colour.unwrap_or(NO_COLOUR));
            }
        }
        self.polygons += 1;
        self.planar += usize::from(p.class == PlanarityClass::Planar);
    }
}

/// `parts` one after another as one vector, each element passed through `f(part, element)`;
/// the output is filled with `zero` and then copied into, part by part, in parallel; the parts
/// are freed on return.
pub(crate) fn par_concat<T: Copy + Send + Sync>(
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
pub(crate) fn join<T: Copy + Send + Sync>(mut parts: Vec<Vec<T>>, zero: T) -> Vec<T> {
    if parts.len() == 1 {
        if let Some(p) = parts.pop() {
            return p;
        }
    }
    par_concat(parts, zero, |_, x| x)
}

/// Split a slice into consecutive pieces of the given lengths (which sum to at most its length).
pub(crate) fn split_lens<'a, T>(mut s: &'a mut [T], lens: &[usize]) -> Vec<&'a mut [T]> {
    let mut out = Vec::with_capacity(lens.len());
    for &l in lens {
        let n = l.min(s.len());
        let (a, b) = std::mem::take(&mut s).split_at_mut(n);
        out.push(a);
        s = b;
    }
    out
}
