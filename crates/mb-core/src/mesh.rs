//! Indexed triangle meshes with optional per-face attributes.

use nalgebra::{Point3, Vector3};

use crate::cloud::{Aabb, Rgb};

/// A named per-face scalar (planarity, temperature, intensity, ...).
#[derive(Debug, Clone, PartialEq)]
pub struct FaceScalar {
    /// Property name, written as-is into PLY (`planarity`, `temperature`, `intensity`).
    pub name: String,
    /// One value per triangle.
    pub values: Vec<f32>,
}

/// An indexed triangle mesh in the world frame (metres).
///
/// Triangles are counter-clockwise seen from the side their normal points to. Every `Some`
/// per-face vector has `triangles.len()` entries.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TriangleMesh {
    /// Vertex positions in the world frame.
    pub vertices: Vec<Point3<f64>>,
    /// Triangles as indices into `vertices`.
    pub triangles: Vec<[u32; 3]>,
    /// Unit normal per face.
    pub face_normals: Option<Vec<Vector3<f32>>>,
    /// Colour per face.
    pub face_colors: Option<Vec<Rgb>>,
    /// Further named scalars per face.
    pub face_scalars: Vec<FaceScalar>,
}

/// An inconsistency found by [`TriangleMesh::validate`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MeshValidationError {
    /// A triangle refers to a vertex that does not exist.
    #[error("triangle {triangle} refers to vertex {index} but the mesh has {vertices} vertices")]
    IndexOutOfRange {
        /// Triangle index.
        triangle: usize,
        /// Offending vertex index.
        index: u32,
        /// Vertex count.
        vertices: usize,
    },
    /// A vertex is NaN or infinite.
    #[error("vertex {0} is not finite")]
    NonFiniteVertex(usize),
    /// A per-face attribute's length differs from the triangle count.
    #[error("face attribute `{name}` has {found} values for {expected} triangles")]
    AttributeLength {
        /// Attribute name.
        name: String,
        /// Triangle count.
        expected: usize,
        /// Values found.
        found: usize,
    },
    /// A triangle repeats a vertex index.
    #[error("triangle {0} repeats a vertex index")]
    RepeatedIndex(usize),
}

impl TriangleMesh {
    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.vertices.len()
    }

    /// True when the mesh has no triangle.
    pub fn is_empty(&self) -> bool {
        self.triangles.is_empty()
    }

    /// The three corners of triangle `t`.
    pub fn triangle(&self, t: usize) -> [Point3<f64>; 3] {
        let [a, b, c] = self.triangles[t];
        [
            self.vertices[a as usize],
            self.vertices[b as usize],
            self.vertices[c as usize],
        ]
    }

    /// Area of triangle `t` in square metres.
    pub fn triangle_area(&self, t: usize) -> f64 {
        let [a, b, c] = self.triangle(t);
        0.5 * (b - a).cross(&(c - a)).norm()
    }

    /// Total surface area in square metres.
    pub fn area(&self) -> f64 {
        (0..self.triangles.len())
            .map(|t| self.triangle_area(t))
            .sum()
    }

    /// Bounds of the vertices.
    pub fn bounds(&self) -> Option<Aabb> {
        Aabb::from_points(self.vertices.iter())
    }

    /// The named face scalar, if present.
    pub fn face_scalar(&self, name: &str) -> Option<&[f32]> {
        self.face_scalars
            .iter()
            .find(|s| s.name == name)
            .map(|s| s.values.as_slice())
    }

    /// Unit normals computed from the winding (zero for a degenerate triangle).
    pub fn computed_face_normals(&self) -> Vec<Vector3<f32>> {
        (0..self.triangles.len())
            .map(|t| {
                let [a, b, c] = self.triangle(t);
                let n = (b - a).cross(&(c - a));
                let len = n.norm();
                if len > 0.0 {
                    (n / len).cast::<f32>()
                } else {
                    Vector3::zeros()
                }
            })
            .collect()
    }

    /// Check indices, finiteness and attribute lengths.
    pub fn validate(&self) -> Result<(), MeshValidationError> {
        let nv = self.vertices.len();
        if let Some(i) = self
            .vertices
            .iter()
            .position(|p| !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()))
        {
            return Err(MeshValidationError::NonFiniteVertex(i));
        }
        for (t, tri) in self.triangles.iter().enumerate() {
            for &i in tri {
                if i as usize >= nv {
                    return Err(MeshValidationError::IndexOutOfRange {
                        triangle: t,
                        index: i,
                        vertices: nv,
                    });
                }
            }
            if tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] {
                return Err(MeshValidationError::RepeatedIndex(t));
            }
        }
        let nt = self.triangles.len();
        let check = |name: &str, found: usize| {
            if found != nt {
                Err(MeshValidationError::AttributeLength {
                    name: name.to_string(),
                    expected: nt,
                    found,
                })
            } else {
                Ok(())
            }
        };
        if let Some(n) = &self.face_normals {
            check("face_normals", n.len())?;
        }
        if let Some(c) = &self.face_colors {
            check("face_colors", c.len())?;
        }
        for s in &self.face_scalars {
            check(&s.name, s.values.len())?;
        }
        Ok(())
    }

    /// Append another mesh (indices shifted). Per-face attributes present in only one of the two
    /// are dropped.
    pub fn append(&mut self, other: &TriangleMesh) {
        let was_empty = self.triangles.is_empty() && self.vertices.is_empty();
        let base = self.vertices.len() as u32;
        self.vertices.extend_from_slice(&other.vertices);
        self.triangles.extend(
            other
                .triangles
                .iter()
                .map(|t| [t[0] + base, t[1] + base, t[2] + base]),
        );
        fn merge<T: Clone>(mine: &mut Option<Vec<T>>, theirs: &Option<Vec<T>>, was_empty: bool) {
            match (mine.as_mut(), theirs) {
                (Some(a), Some(b)) => a.extend_from_slice(b),
                (None, Some(b)) if was_empty => *mine = Some(b.clone()),
                _ => *mine = None,
            }
        }
        merge(&mut self.face_normals, &other.face_normals, was_empty);
        merge(&mut self.face_colors, &other.face_colors, was_empty);
        if was_empty {
            self.face_scalars = other.face_scalars.clone();
        } else {
            let theirs = &other.face_scalars;
            self.face_scalars.retain_mut(|s| {
                if let Some(o) = theirs.iter().find(|o| o.name == s.name) {
                    s.values.extend_from_slice(&o.values);
                    true
                } else {
                    false
                }
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_square() -> TriangleMesh {
        TriangleMesh {
            vertices: vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(1.0, 0.0, 0.0),
                Point3::new(1.0, 1.0, 0.0),
                Point3::new(0.0, 1.0, 0.0),
            ],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
            face_scalars: vec![FaceScalar {
                name: "planarity".into(),
                values: vec![1.0, 0.5],
            }],
            ..TriangleMesh::default()
        }
    }

    #[test]
    fn area_normals_and_validation() {
        let m = unit_square();
        assert!((m.area() - 1.0).abs() < 1e-12);
        assert_eq!(m.computed_face_normals()[0], Vector3::new(0.0, 0.0, 1.0));
        assert!(m.validate().is_ok());
        let mut bad = m.clone();
        bad.triangles[1][2] = 9;
        assert!(matches!(
            bad.validate(),
            Err(MeshValidationError::IndexOutOfRange { index: 9, .. })
        ));
        let mut bad = m;
        bad.face_scalars[0].values.pop();
        assert!(bad
            .validate()
            .unwrap_err()
            .to_string()
            .contains("planarity"));
    }

    #[test]
    fn append_shifts_indices() {
        let mut a = unit_square();
        a.append(&unit_square());
        assert_eq!(a.triangles[3], [4, 6, 7]);
        assert_eq!(a.face_scalar("planarity").map(<[f32]>::len), Some(4));
        assert!(a.validate().is_ok());
    }
}
