//! From a [`TriangleMesh`] (per-face attributes) to glTF's per-vertex attribute arrays.

use std::borrow::Cow;

use mb_core::{FaceScalar, Rgb, TriangleMesh};
use nalgebra::{Point3, Vector3};

use crate::color::{srgb_to_linear, srgb_to_linear_u16};
use crate::options::{Normals, ScalarColors, VertexColors};
use crate::{GlbOptions, GltfError};

/// The per-vertex arrays of one glTF primitive.
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct VertexArrays {
    /// Positions relative to the origin.
    pub positions: Vec<[f32; 3]>,
    /// Unit normals (`None`: [`Normals::Off`]).
    pub normals: Option<Vec<[f32; 3]>>,
    /// Linear RGB, normalised u16.
    pub colors: Option<Vec<[u16; 3]>>,
    /// Custom attributes: (mesh scalar name, one value per vertex).
    pub scalars: Vec<(String, Vec<f32>)>,
    /// Three indices per triangle, in the mesh's triangle order.
    pub indices: Vec<u32>,
}

/// The per-face attributes that split vertices, and which per-vertex ones are averaged, as
/// the options ask.
#[derive(Debug)]
pub(crate) struct Plan<'a> {
    /// Unit face normals written flat.
    flat_normals: Option<Vec<Vector3<f32>>>,
    /// Area-weighted vertex normals are written.
    smooth_normals: bool,
    /// Face colours written exactly.
    face_colors: Option<Cow<'a, [Rgb]>>,
    /// Face colours averaged per vertex.
    smooth_colors: Option<&'a [Rgb]>,
    /// Face scalars written as custom attributes.
    pub scalars: &'a [FaceScalar],
}

impl<'a> Plan<'a> {
    /// The plan for `mesh` under `options`.
    ///
    /// # Errors
    /// [`GltfError::NoSuchScalar`] when [`VertexColors::Scalar`] names a scalar the mesh lacks.
    pub fn new(mesh: &'a TriangleMesh, options: &GlbOptions) -> Result<Plan<'a>, GltfError> {
        let flat_normals = match (options.normals, &mesh.face_normals) {
            (Normals::Faces, Some(given)) => Some(
                given
                    .iter()
                    .zip(&mesh.computed_face_normals())
                    .map(|(n, c)| unit_or(*n, *c))
                    .collect(),
            ),
            _ => None,
        };
        let smooth_normals = options.normals != Normals::Off && flat_normals.is_none();
        let (face_colors, smooth_colors) = match &options.colors {
            VertexColors::Faces => (mesh.face_colors.as_deref().map(Cow::Borrowed), None),
            VertexColors::SmoothFaces => (None, mesh.face_colors.as_deref()),
            VertexColors::Scalar(s) => (Some(Cow::Owned(scalar_colors(mesh, s)?)), None),
            VertexColors::Off => (None, None),
        };
        Ok(Plan {
            flat_normals,
            smooth_normals,
            face_colors,
            smooth_colors,
            scalars: &mesh.face_scalars,
        })
    }

    /// True when the GLB gets a `COLOR_0`.
    pub fn has_colors(&self) -> bool {
        self.face_colors.is_some() || self.smooth_colors.is_some()
    }

    /// True when the GLB gets a `NORMAL`.
    pub fn has_normals(&self) -> bool {
        self.flat_normals.is_some() || self.smooth_normals
    }

    /// True when faces `a` and `b` carry bit-for-bit the same splitting attributes.
    fn same_faces(&self, a: usize, b: usize) -> bool {
        let bits = |n: &Vector3<f32>| [n.x.to_bits(), n.y.to_bits(), n.z.to_bits()];
        self.flat_normals
            .as_ref()
            .is_none_or(|n| bits(&n[a]) == bits(&n[b]))
            && self.face_colors.as_ref().is_none_or(|c| c[a] == c[b])
            && self
                .scalars
                .iter()
                .all(|s| s.values[a].to_bits() == s.values[b].to_bits())
    }
}

/// Each face's colour from a face scalar through the colour map.
fn scalar_colors(mesh: &TriangleMesh, s: &ScalarColors) -> Result<Vec<Rgb>, GltfError> {
    let values = mesh
        .face_scalar(&s.name)
        .ok_or_else(|| GltfError::NoSuchScalar {
            name: s.name.clone(),
            available: mesh.face_scalars.iter().map(|f| f.name.clone()).collect(),
        })?;
    let (lo, hi) = s.range.unwrap_or_else(|| {
        values
            .iter()
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                (lo.min(f64::from(v)), hi.max(f64::from(v)))
            })
    });
    Ok(values
        .iter()
        .map(|&v| {
            let v = f64::from(v);
            let t = if hi > lo {
                ((v - lo) / (hi - lo)).clamp(0.0, 1.0)
            } else if v.is_nan() {
                v
            } else {
                0.5
            };
            (s.colormap)(t)
        })
        .collect())
}

/// Output vertex count of [`build`] without building the arrays (for the size check).
pub(crate) fn vertex_count(mesh: &TriangleMesh, plan: &Plan<'_>) -> usize {
    let mut count = 0;
    split_corners(mesh, plan, |_, _, new| count += usize::from(new.is_none()));
    count
}

/// Expand `mesh` into per-vertex arrays relative to `origin`.
///
/// Where the plan has per-face attributes, every corner of a face gets a vertex whose
/// attributes are the face's; corners of one mesh vertex share an output vertex when their
/// faces' attributes are bit-for-bit equal, so a mesh whose vertices are already per polygon
/// (voxel planes) is not duplicated. Smooth normals and colours are the area-weighted means
/// over the faces around the mesh vertex. Vertices no triangle uses are dropped.
pub(crate) fn build(mesh: &TriangleMesh, plan: &Plan<'_>, origin: &Point3<f64>) -> VertexArrays {
    // Twice each face's area times its unit normal: the weights of the smooth attributes.
    let area_normal = |t: &[u32; 3]| {
        let [a, b, c] = t.map(|i| mesh.vertices[i as usize]);
        (b - a).cross(&(c - a))
    };
    let mut smooth_n = Vec::new();
    if plan.smooth_normals {
        smooth_n = vec![Vector3::<f64>::zeros(); mesh.vertices.len()];
        for t in &mesh.triangles {
            let n = area_normal(t);
            for &i in t {
                smooth_n[i as usize] += n;
            }
        }
    }
    // Linear-light colour sums and area weights per vertex; a vertex whose faces all have
    // zero area takes the plain mean.
    let mut smooth_c: Vec<([f64; 3], f64, [f64; 3], f64)> = Vec::new();
    if let Some(colors) = plan.smooth_colors {
        smooth_c = vec![([0.0; 3], 0.0, [0.0; 3], 0.0); mesh.vertices.len()];
        for (t, c) in mesh.triangles.iter().zip(colors) {
            let w = area_normal(t).norm();
            let lin = c.map(|x| srgb_to_linear(f64::from(x) / 255.0));
            for &i in t {
                let s = &mut smooth_c[i as usize];
                for (k, l) in lin.iter().enumerate() {
                    s.0[k] += w * l;
                    s.2[k] += l;
                }
                s.1 += w;
                s.3 += 1.0;
            }
        }
    }
    let mut out = VertexArrays {
        normals: plan.has_normals().then(Vec::new),
        colors: plan.has_colors().then(Vec::new),
        scalars: plan
            .scalars
            .iter()
            .map(|s| (s.name.clone(), Vec::new()))
            .collect(),
        indices: vec![0; mesh.triangles.len() * 3],
        ..VertexArrays::default()
    };
    let mut next = 0u32;
    split_corners(mesh, plan, |v, (face, corner), new| {
        if let Some(existing) = new {
            out.indices[face * 3 + corner] = existing;
            return;
        }
        let v = v as usize;
        let p = mesh.vertices[v] - origin;
        out.positions.push([p.x as f32, p.y as f32, p.z as f32]);
        if let Some(dst) = out.normals.as_mut() {
            let n = match &plan.flat_normals {
                Some(flat) => flat[face],
                None => unit_or(smooth_n[v].cast::<f32>(), Vector3::z()),
            };
            dst.push([n.x, n.y, n.z]);
        }
        if let Some(dst) = out.colors.as_mut() {
            dst.push(match &plan.face_colors {
                Some(c) => c[face].map(srgb_to_linear_u16),
                None => {
                    let (sum, w, plain, n) = smooth_c[v];
                    let (sum, w) = if w > 0.0 { (sum, w) } else { (plain, n) };
                    sum.map(|x| ((x / w).clamp(0.0, 1.0) * 65535.0).round() as u16)
                }
            });
        }
        for ((_, dst), src) in out.scalars.iter_mut().zip(plan.scalars) {
            dst.push(src.values[face]);
        }
        out.indices[face * 3 + corner] = next;
        next += 1;
    });
    out
}

/// `n` normalised when it has a finite non-zero length, else `fallback` normalised, else +z
/// (glTF requires unit normals).
fn unit_or(n: Vector3<f32>, fallback: Vector3<f32>) -> Vector3<f32> {
    for c in [n, fallback] {
        let len = c.norm();
        if len.is_finite() && len > 0.0 {
            return c / len;
        }
    }
    Vector3::z()
}

/// Visit every triangle corner grouped by mesh vertex (vertices in index order):
/// `visit(vertex, (face, corner), None)` for a corner that needs a new output vertex,
/// `visit(vertex, (face, corner), Some(out))` for one that reuses output vertex `out`.
/// Output vertices are numbered in the order of their first visit.
fn split_corners<F>(mesh: &TriangleMesh, plan: &Plan<'_>, mut visit: F)
where
    F: FnMut(u32, (usize, usize), Option<u32>),
{
    let nv = mesh.vertices.len();
    // Corners bucketed by vertex (counting sort), so the faces around a vertex are adjacent.
    let mut start = vec![0usize; nv + 1];
    for t in &mesh.triangles {
        for &i in t {
            start[i as usize + 1] += 1;
        }
    }
    for v in 0..nv {
        start[v + 1] += start[v];
    }
    let mut fill = start.clone();
    let mut bucket = vec![(0usize, 0usize); mesh.triangles.len() * 3];
    for (f, t) in mesh.triangles.iter().enumerate() {
        for (k, &i) in t.iter().enumerate() {
            bucket[fill[i as usize]] = (f, k);
            fill[i as usize] += 1;
        }
    }
    let mut next = 0u32;
    // The distinct attribute sets seen at the current vertex: (a face carrying it, its
    // output vertex). Usually one to a few entries, so a linear scan is fastest.
    let mut reps: Vec<(usize, u32)> = Vec::new();
    for v in 0..nv {
        reps.clear();
        for &(f, k) in &bucket[start[v]..start[v + 1]] {
            match reps.iter().find(|(g, _)| plan.same_faces(*g, f)) {
                Some(&(_, out)) => visit(v as u32, (f, k), Some(out)),
                None => {
                    reps.push((f, next));
                    visit(v as u32, (f, k), None);
                    next += 1;
                }
            }
        }
    }
}
