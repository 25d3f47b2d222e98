//! The PLY mesh reader: vertices and faces (polygons fan-triangulated) with per-face normals,
//! colours and scalars, read record by record from the file.

use mb_core::{FaceScalar, Rgb, TriangleMesh};
use nalgebra::{Point3, Vector3};

use super::body::Body;
use super::header::read_header;
use super::{color_scale, header_err, Encoding, Kind};
use crate::bytes::ByteSource;
use crate::error::IoError;
use crate::table;

/// Read a triangle mesh (vertices and faces) from a PLY file.
pub(crate) fn read_mesh(mut src: ByteSource) -> Result<TriangleMesh, IoError> {
    let h = read_header(&mut src)?;
    let path = src.path().to_path_buf();
    let path = path.as_path();
    let mut body = Body::new(src, &h);
    let mut mesh = TriangleMesh::default();
    let mut have_vertices = false;
    for el in &h.elements {
        match el.name.as_str() {
            "vertex" if !have_vertices => {
                body.check_claim(el, "vertices")?;
                let find = |n: &str| {
                    el.props
                        .iter()
                        .position(|p| p.name == n && matches!(p.kind, Kind::Scalar(_)))
                };
                let (Some(ix), Some(iy), Some(iz)) = (find("x"), find("y"), find("z")) else {
                    return Err(header_err(
                        path,
                        h.lines,
                        "element 'vertex' lacks scalar properties x, y and z",
                    ));
                };
                mesh.vertices.reserve(el.count as usize);
                let mut vals = vec![0.0; el.props.len()];
                let mut list = Vec::new();
                for i in 0..el.count {
                    let at = body.src.pos();
                    body.record(el, i, &mut vals, None, &mut list)?;
                    let p = Point3::new(vals[ix], vals[iy], vals[iz]);
                    if !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()) {
                        return Err(IoError::NonFinite {
                            path: path.to_path_buf(),
                            location: format!("vertex {i} (byte {at})"),
                        });
                    }
                    mesh.vertices.push(p);
                }
                have_vertices = true;
            }
            "face" => {
                body.check_claim(el, "faces")?;
                let Some(li) = el
                    .props
                    .iter()
                    .position(|p| {
                        matches!(p.kind, Kind::List { .. })
                            && (p.name == "vertex_indices" || p.name == "vertex_index")
                    })
                    .or_else(|| {
                        el.props
                            .iter()
                            .position(|p| matches!(p.kind, Kind::List { .. }))
                    })
                else {
                    return Err(header_err(
                        path,
                        h.lines,
                        "element 'face' has no list property (expected 'vertex_indices')",
                    ));
                };
                let scalar = |n: &str| {
                    el.props
                        .iter()
                        .position(|p| p.name == n && matches!(p.kind, Kind::Scalar(_)))
                };
                let normals = match (scalar("nx"), scalar("ny"), scalar("nz")) {
                    (Some(a), Some(b), Some(c)) => Some([a, b, c]),
                    _ => None,
                };
                let colors = match (scalar("red"), scalar("green"), scalar("blue")) {
                    (Some(a), Some(b), Some(c)) => {
                        let sc = match el.props[a].kind {
                            Kind::Scalar(s) => color_scale(s),
                            Kind::List { .. } => 1.0,
                        };
                        Some(([a, b, c], sc))
                    }
                    _ => None,
                };
                let reserved = ["nx", "ny", "nz", "red", "green", "blue", "alpha"];
                let others: Vec<usize> = el
                    .props
                    .iter()
                    .enumerate()
                    .filter(|(_, p)| {
                        matches!(p.kind, Kind::Scalar(_)) && !reserved.contains(&p.name.as_str())
                    })
                    .map(|(k, _)| k)
                    .collect();
                let cap = (el.count as usize).min(body.remaining() as usize / 4 + 1);
                mesh.triangles.reserve(cap);
                let mut fnormals: Vec<Vector3<f32>> = Vec::new();
                let mut fcolors: Vec<Rgb> = Vec::new();
                let mut fscal: Vec<Vec<f32>> = vec![Vec::new(); others.len()];
                let nv = mesh.vertices.len();
                let mut vals = vec![0.0; el.props.len()];
                let mut list = Vec::new();
                for i in 0..el.count {
                    let at = body.src.pos();
                    let line = body.line;
                    body.record(el, i, &mut vals, Some(li), &mut list)?;
                    let bad = |message: String| match h.encoding {
                        Encoding::Ascii => IoError::Content {
                            path: path.to_path_buf(),
                            line,
                            message,
                        },
                        _ => IoError::Corrupt {
                            path: path.to_path_buf(),
                            offset: at,
                            message,
                        },
                    };
                    let mut idx = Vec::with_capacity(list.len());
                    for &v in &list {
                        if !(v >= 0.0 && v.fract() == 0.0 && (v as usize) < nv) {
                            return Err(bad(format!(
                                "face {i} refers to vertex {v} but the file has {nv} vertices"
                            )));
                        }
                        idx.push(v as u32);
                    }
                    if idx.len() < 3 {
                        continue;
                    }
                    for k in 1..idx.len() - 1 {
                        mesh.triangles.push([idx[0], idx[k], idx[k + 1]]);
                        if let Some([a, b, c]) = normals {
                            fnormals.push(Vector3::new(
                                vals[a] as f32,
                                vals[b] as f32,
                                vals[c] as f32,
                            ));
                        }
                        if let Some(([a, b, c], sc)) = colors {
                            fcolors.push([
                                table::to_u8(vals[a] * sc),
                                table::to_u8(vals[b] * sc),
                                table::to_u8(vals[c] * sc),
                            ]);
                        }
                        for (s, &k) in fscal.iter_mut().zip(&others) {
                            s.push(vals[k] as f32);
                        }
                    }
                }
                if normals.is_some() {
                    mesh.face_normals = Some(fnormals);
                }
                if colors.is_some() {
                    mesh.face_colors = Some(fcolors);
                }
                mesh.face_scalars = others
                    .iter()
                    .zip(fscal)
                    .map(|(&k, values)| FaceScalar {
                        name: el.props[k].name.clone(),
                        values,
                    })
                    .collect();
                // Faces are the last thing we need.
                break;
            }
            _ => body.skip(el)?,
        }
    }
    if !have_vertices {
        return Err(header_err(
            path,
            h.lines,
            "no 'element vertex' in the header",
        ));
    }
    Ok(mesh)
}
