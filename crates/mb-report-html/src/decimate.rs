//! Light previews of large meshes by vertex clustering (Rossignac & Borrel, "Multi-resolution
//! 3D approximations for rendering complex scenes", 1993): vertices are snapped to a grid, each
//! grid cell's vertices merge into their mean, and triangles that collapse or repeat are dropped.
//! The cell is grown until the preview fits the triangle budget.

use mb_core::TriangleMesh;
use nalgebra::{Point3, Vector3};
use rustc_hash::FxHashMap;

/// A preview of a mesh and, per preview face, the index of the source face it stands for (its
/// per-face values are that face's).
#[derive(Debug, Clone)]
pub struct Preview {
    /// The preview mesh (positions and triangles; per-face arrays copied from the sources).
    pub mesh: TriangleMesh,
    /// Source face of every preview face.
    pub source_faces: Vec<u32>,
    /// The grid cell of the clustering (metres); `None` when the mesh was kept whole or only
    /// capped.
    pub cell: Option<f64>,
    /// Whether faces were dropped by striding after the clustering could not reach the budget.
    pub strided: bool,
}

/// At most `max_triangles` triangles of `mesh`: the mesh itself when it fits, else a vertex
/// clustering, else (a budget below what clustering reaches in a few rounds) every k-th face.
pub fn preview(mesh: &TriangleMesh, max_triangles: usize) -> Preview {
    let n = mesh.triangle_count();
    if n <= max_triangles || max_triangles == 0 {
        return Preview {
            mesh: mesh.clone(),
            source_faces: (0..n as u32).collect(),
            cell: None,
            strided: false,
        };
    }
    let Some(bounds) = mesh.bounds() else {
        return strided(mesh, max_triangles, None, (0..n as u32).collect());
    };
    // A surface of area A cut by cells of side h keeps about 2 A / h² triangles.
    let area = mesh.area().max(f64::MIN_POSITIVE);
    let mut cell = (2.0 * area / max_triangles as f64).sqrt();
    let mut best: Option<Clustered> = None;
    for _ in 0..8 {
        let (tris, verts, src) = cluster(mesh, &bounds.min, cell);
        let k = tris.len();
        best = Some((tris, verts, src));
        if k <= max_triangles {
            break;
        }
        cell *= (k as f64 / max_triangles as f64).sqrt() * 1.05;
    }
    let Some((triangles, vertices, source)) = best else {
        return strided(mesh, max_triangles, None, (0..n as u32).collect());
    };
    let clustered = TriangleMesh {
        vertices,
        triangles,
        ..TriangleMesh::default()
    };
    if clustered.triangle_count() > max_triangles {
        return strided(&clustered, max_triangles, Some(cell), source).with_attributes_of(mesh);
    }
    Preview {
        mesh: clustered,
        source_faces: source,
        cell: Some(cell),
        strided: false,
    }
    .with_attributes_of(mesh)
}

impl Preview {
    /// Copy the per-face arrays of `source` through [`Preview::source_faces`].
    fn with_attributes_of(mut self, source: &TriangleMesh) -> Self {
        let pick = |i: &u32| *i as usize;
        let src = &self.source_faces;
        if let Some(n) = &source.face_normals {
            self.mesh.face_normals = Some(
                src.iter()
                    .map(|i| n[pick(i)])
                    .collect::<Vec<Vector3<f32>>>(),
            );
        }
        if let Some(c) = &source.face_colors {
            self.mesh.face_colors = Some(src.iter().map(|i| c[pick(i)]).collect());
        }
        self.mesh.face_scalars = source
            .face_scalars
            .iter()
            .map(|s| mb_core::FaceScalar {
                name: s.name.clone(),
                values: src.iter().map(|i| s.values[pick(i)]).collect(),
            })
            .collect();
        self
    }
}

/// Every k-th face of `mesh` so that at most `max` remain; `source` maps `mesh`'s faces to the
/// original ones.
fn strided(mesh: &TriangleMesh, max: usize, cell: Option<f64>, source: Vec<u32>) -> Preview {
    let step = mesh.triangle_count().div_ceil(max.max(1));
    let keep: Vec<usize> = (0..mesh.triangle_count()).step_by(step.max(1)).collect();
    let mut remap = vec![u32::MAX; mesh.vertices.len()];
    let mut vertices = Vec::new();
    let mut triangles = Vec::with_capacity(keep.len());
    for &t in &keep {
        let mut tri = [0u32; 3];
        for (c, &v) in mesh.triangles[t].iter().enumerate() {
            let v = v as usize;
            if remap[v] == u32::MAX {
                remap[v] = vertices.len() as u32;
                vertices.push(mesh.vertices[v]);
            }
            tri[c] = remap[v];
        }
        triangles.push(tri);
    }
    Preview {
        mesh: TriangleMesh {
            vertices,
            triangles,
            ..TriangleMesh::default()
        },
        source_faces: keep.iter().map(|&t| source[t]).collect(),
        cell,
        strided: true,
    }
}

/// The kept triangles (cluster ids), the clusters' positions, each kept triangle's source face.
type Clustered = (Vec<[u32; 3]>, Vec<Point3<f64>>, Vec<u32>);

/// One round of clustering with cells of side `cell` from corner `min`: the triangles that
/// keep three distinct clusters, once each, with the clusters' mean positions and each kept
/// triangle's source face.
fn cluster(mesh: &TriangleMesh, min: &Point3<f64>, cell: f64) -> Clustered {
    let mut ids: FxHashMap<[i64; 3], u32> = FxHashMap::default();
    let mut sums: Vec<(Vector3<f64>, u32)> = Vec::new();
    let mut of_vertex = Vec::with_capacity(mesh.vertices.len());
    for p in &mesh.vertices {
        let key = [0, 1, 2].map(|k| ((p[k] - min[k]) / cell).floor() as i64);
        let id = *ids.entry(key).or_insert_with(|| {
            sums.push((Vector3::zeros(), 0));
            (sums.len() - 1) as u32
        });
        sums[id as usize].0 += p.coords;
        sums[id as usize].1 += 1;
        of_vertex.push(id);
    }
    let mut seen: FxHashMap<[u32; 3], ()> = FxHashMap::default();
    let mut tris = Vec::new();
    let mut src = Vec::new();
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let c = tri.map(|v| of_vertex[v as usize]);
        if c[0] == c[1] || c[1] == c[2] || c[0] == c[2] {
            continue;
        }
        // the same three clusters in either winding are one face
        let mut key = c;
        key.sort_unstable();
        if seen.insert(key, ()).is_some() {
            continue;
        }
        tris.push(c);
        src.push(t as u32);
    }
    let verts = sums
        .iter()
        .map(|(s, n)| Point3::from(s / f64::from((*n).max(1))))
        .collect();
    (tris, verts, src)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A flat grid of `n` × `n` squares, two triangles each, with a per-face scalar.
    fn grid(n: u32) -> TriangleMesh {
        let mut m = TriangleMesh::default();
        for y in 0..=n {
            for x in 0..=n {
                m.vertices
                    .push(Point3::new(f64::from(x) * 0.1, f64::from(y) * 0.1, 0.0));
            }
        }
        for y in 0..n {
            for x in 0..n {
                let a = y * (n + 1) + x;
                m.triangles.push([a, a + 1, a + n + 2]);
                m.triangles.push([a, a + n + 2, a + n + 1]);
            }
        }
        let values = (0..m.triangles.len()).map(|t| t as f32).collect();
        m.face_scalars.push(mb_core::FaceScalar {
            name: "planarity".into(),
            values,
        });
        m
    }

    #[test]
    fn small_mesh_is_kept_whole() {
        let m = grid(4);
        let p = preview(&m, 1000);
        assert_eq!(p.mesh, m);
        assert_eq!(p.cell, None);
    }

    #[test]
    fn large_mesh_fits_budget_and_keeps_extent_and_values() {
        let m = grid(200); // 80,000 triangles
        let p = preview(&m, 5_000);
        let k = p.mesh.triangle_count();
        assert!(k <= 5_000 && k > 1_000, "{k} triangles");
        assert!(p.cell.is_some());
        assert!(p.mesh.validate().is_ok());
        let b = p.mesh.bounds().unwrap();
        assert!(b.max.x > 19.0 && b.min.x < 1.0, "{b:?}");
        // every preview face carries the value of the face it came from
        let values = p.mesh.face_scalar("planarity").unwrap();
        for (v, s) in values.iter().zip(&p.source_faces) {
            assert_eq!(*v, *s as f32);
        }
        // the area is about kept (a flat grid: clustering moves vertices within the plane)
        let ratio = p.mesh.area() / m.area();
        assert!((0.9..1.05).contains(&ratio), "area ratio {ratio}");
    }
}
