//! Wavefront OBJ meshes for `meshbench view`: `v` and `f` records (polygons fan-triangulated,
//! `i/t/n` and negative indices accepted), the rest ignored.

use std::path::Path;

use anyhow::{bail, Context, Result};
use mb_core::TriangleMesh;
use nalgebra::Point3;

/// Read the triangles of the OBJ file `path`.
pub fn read(path: &Path) -> Result<TriangleMesh> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    parse(&text).with_context(|| format!("{}", path.display()))
}

/// Parse OBJ text; errors name the line.
pub fn parse(text: &str) -> Result<TriangleMesh> {
    let mut mesh = TriangleMesh::default();
    for (n, line) in text.lines().enumerate() {
        let line_no = n + 1;
        let mut words = line.split_whitespace();
        match words.next() {
            Some("v") => {
                let c: Vec<f64> = words
                    .take(3)
                    .map(|w| w.parse::<f64>())
                    .collect::<Result<_, _>>()
                    .with_context(|| {
                        format!("line {line_no}: a vertex coordinate is not a number")
                    })?;
                if c.len() != 3 || c.iter().any(|v| !v.is_finite()) {
                    bail!("line {line_no}: a vertex needs three finite coordinates");
                }
                mesh.vertices.push(Point3::new(c[0], c[1], c[2]));
            }
            Some("f") => {
                let mut idx = Vec::new();
                for w in words {
                    let first = w.split('/').next().unwrap_or("");
                    let i: i64 = first.parse().with_context(|| {
                        format!("line {line_no}: face index '{w}' is not an integer")
                    })?;
                    let nv = mesh.vertices.len() as i64;
                    // 1-based, or negative: counted back from the last vertex so far
                    let k = if i > 0 { i - 1 } else { nv + i };
                    if i == 0 || k < 0 || k >= nv {
                        bail!("line {line_no}: face index {i} is outside the {nv} vertices read so far");
                    }
                    idx.push(k as u32);
                }
                if idx.len() < 3 {
                    bail!("line {line_no}: a face needs at least three vertices");
                }
                for k in 1..idx.len() - 1 {
                    mesh.triangles.push([idx[0], idx[k], idx[k + 1]]);
                }
            }
            _ => {}
        }
    }
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    use super::parse;

    #[test]
    fn quads_are_fans_and_bad_indices_are_located() {
        let m = parse("# x\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1/1/1 2/2/2 3/3/3 -1\n").unwrap();
        assert_eq!(m.triangles, vec![[0, 1, 2], [0, 2, 3]]);
        let e = format!("{:#}", parse("v 0 0 0\nf 1 2 3\n").unwrap_err());
        assert!(e.contains("line 2") && e.contains("face index 2"), "{e}");
    }
}
