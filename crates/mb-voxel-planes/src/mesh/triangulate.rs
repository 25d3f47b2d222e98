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
    /// before it; each array grown from its first part ([`concat_in_place`]), the vertices
    /// beside the face arrays on two threads. The attribute arrays are kept when asked for.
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
        fn take<T>(parts: &mut [MeshArrays], f: impl Fn(&mut MeshArrays) -> Vec<T>) -> Vec<Vec<T>> {
            parts.iter_mut().map(f).collect()
        }
        // Colours are kept when any part has them; a part without gets NO_COLOUR per face.
        let colours = parts.iter().any(|p| p.colours.is_some()).then(|| {
            take(&mut parts, |p| {
                let n = p.triangles.len();
                p.colours.take().unwrap_or_else(|| vec![NO_COLOUR; n])
            })
        });
        let vertices = take(&mut parts, |p| std::mem::take(&mut p.vertices));
        let triangles = take(&mut parts, |p| std::mem::take(&mut p.triangles));
        let normals = take(&mut parts, |p| std::mem::take(&mut p.normals));
        let planarity = take(&mut parts, |p| std::mem::take(&mut p.planarity));
        let intensity = scalars
            .intensity
            .then(|| take(&mut parts, |p| p.intensity.take().unwrap_or_default()));
        let temperature = scalars
            .temperature
            .then(|| take(&mut parts, |p| p.temperature.take().unwrap_or_default()));
        let source = scalars
            .source
            .then(|| take(&mut parts, |p| p.source.take().unwrap_or_default()));
        let (vertices, faces) = rayon::join(
            || concat_in_place(vertices, same),
            || {
                let shift = |i: usize, t: [u32; 3]| t.map(|v| v + bases[i]);
                let scalar = |v: Option<Vec<Vec<f32>>>| v.map(|v| concat_in_place(v, same));
                (
                    concat_in_place(triangles, shift),
                    concat_in_place(normals, same),
                    concat_in_place(planarity, same),
                    [scalar(intensity), scalar(temperature), scalar(source)],
                    colours.map(|c| concat_in_place(c, same)),
                )
            },
        );
        let (triangles, normals, planarity, [intensity, temperature, source], colours) = faces;
        MeshArrays {
            vertices,
            triangles,
            normals,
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

/// `parts` one after another as one vector, each element passed through `f(part, element)`.
/// The first part grows into the whole (a large vector's pages are remapped, not copied) and
/// each later part is appended and freed at once, so the memory held stays near the parts'
/// own: a fresh vector filled in parallel would hold every part and the whole array at once,
/// twice the array at its end.
pub(crate) fn concat_in_place<T: Copy>(parts: Vec<Vec<T>>, f: impl Fn(usize, T) -> T) -> Vec<T> {
    let n: usize = parts.iter().map(Vec::len).sum();
    let mut parts = parts.into_iter().enumerate();
    let Some((_, mut out)) = parts.next() else {
        return Vec::new();
    };
    for x in &mut out {
        *x = f(0, *x);
    }
    out.reserve_exact(n - out.len());
    for (i, part) in parts {
        out.extend(part.iter().map(|x| f(i, *x)));
    }
    out
}

/// `parts` one after another ([`concat_in_place`]).
pub(crate) fn join<T: Copy>(parts: Vec<Vec<T>>) -> Vec<T> {
    concat_in_place(parts, |_, x| x)
}
