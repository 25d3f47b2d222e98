//! Compression in bytes and in counts (docs/design.md, *Measuring*).

use mb_core::TriangleMesh;
use serde::Serialize;

/// Compression of `input_points` points into a mesh.
///
/// Bytes follow docs/design.md, *Measuring*: input = points × 12 (float32 xyz), output = vertices × 12 +
/// triangles × 12 (the binary PLY payload without header, per-face attributes and the
/// per-face count byte). Ratios are input / output; `f64::INFINITY` when the denominator is 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Compression {
    /// Input point count.
    pub input_points: usize,
    /// Output vertex count.
    pub vertices: usize,
    /// Output triangle count.
    pub triangles: usize,
    /// `input_points × 12`.
    pub input_bytes: u64,
    /// `vertices × 12 + triangles × 12`.
    pub output_bytes: u64,
    /// `input_bytes / output_bytes`.
    pub ratio_bytes: f64,
    /// `input_points / vertices`.
    pub points_per_vertex: f64,
    /// `input_points / triangles`.
    pub points_per_triangle: f64,
}

impl Compression {
    /// Compression of `input_points` points into `mesh`.
    pub fn of(input_points: usize, mesh: &TriangleMesh) -> Self {
        let v = mesh.vertices.len();
        let t = mesh.triangles.len();
        let input_bytes = input_points as u64 * 12;
        let output_bytes = v as u64 * 12 + t as u64 * 12;
        let ratio = |a: f64, b: f64| if b > 0.0 { a / b } else { f64::INFINITY };
        Self {
            input_points,
            vertices: v,
            triangles: t,
            input_bytes,
            output_bytes,
            ratio_bytes: ratio(input_bytes as f64, output_bytes as f64),
            points_per_vertex: ratio(input_points as f64, v as f64),
            points_per_triangle: ratio(input_points as f64, t as f64),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Point3;

    #[test]
    fn bytes_per_design() {
        let m = TriangleMesh {
            vertices: vec![Point3::origin(); 4],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
            ..TriangleMesh::default()
        };
        let c = Compression::of(600, &m);
        assert_eq!(c.input_bytes, 7200);
        assert_eq!(c.output_bytes, 72);
        assert_eq!(c.ratio_bytes, 100.0);
        assert_eq!(c.points_per_vertex, 150.0);
        assert_eq!(c.points_per_triangle, 300.0);
        assert!(Compression::of(10, &TriangleMesh::default())
            .ratio_bytes
            .is_infinite());
    }
}
