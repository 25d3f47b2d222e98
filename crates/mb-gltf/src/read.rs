//! Reading a GLB back into a [`TriangleMesh`].

use std::path::Path;

use gltf_json as json;
use json::mesh::{Mode, Semantic};
use json::validation::{Checked, Validate};
use mb_core::{FaceScalar, TriangleMesh};
use nalgebra::{Matrix3, Matrix4, Point3, Quaternion, UnitQuaternion, Vector3};
use serde_json::Value;

use crate::accessor::{read_floats, read_indices};
use crate::color::linear_to_srgb;
use crate::container;
use crate::meshopt;
use crate::names::scalar_name;
use crate::write::SCALAR_NAMES_KEY;
use crate::GltfError;

/// How many times more vertices than the file could hold uninstanced the reader accepts.
const MAX_EXPANSION: usize = 64;

/// Read a GLB file; see [`from_glb_bytes`].
///
/// # Errors
/// [`GltfError::Io`] when the file cannot be read, otherwise the errors of
/// [`from_glb_bytes`] wrapped with the path.
pub fn read_glb(path: &Path) -> Result<TriangleMesh, GltfError> {
    let bytes = std::fs::read(path).map_err(|source| GltfError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    from_glb_bytes(&bytes).map_err(|e| GltfError::File {
        path: path.to_path_buf(),
        source: Box::new(e),
    })
}

/// The triangles of every mesh instance of the GLB's scene, in world coordinates (node
/// transforms applied in f64, so an origin-relative file comes back at full precision).
///
/// Per-vertex attributes become per-face ones: `NORMAL` becomes `face_normals` when it is the
/// same at the three corners of every face (as [`crate::to_glb_bytes`] writes face normals),
/// `COLOR_0` the corners' mean (linear light, converted back to sRGB bytes), custom `_NAME`
/// attributes the corners' mean as face scalars (named as recorded by the writer, else the
/// attribute name lower-cased without the underscore). Vertices are not merged: a file
/// written with per-face attributes comes back with its split vertices. Only triangle lists
/// in the GLB's own BIN chunk are read.
///
/// # Errors
/// A located error: [`GltfError::Container`] (byte offset) for the header and chunks,
/// [`GltfError::Json`] (line, column) for the JSON text, [`GltfError::Document`] (JSON
/// pointer) for an invalid value or a count, offset or index past the data present, and
/// [`GltfError::Unsupported`] for glTF features this reader does not handle.
pub fn from_glb_bytes(bytes: &[u8]) -> Result<TriangleMesh, GltfError> {
    let chunks = container::decode(bytes)?;
    let json_err = |e: serde_json::Error| GltfError::Json {
        chunk_offset: chunks.json_offset,
        line: e.line(),
        column: e.column(),
        reason: e.to_string(),
    };
    let mut value: Value = serde_json::from_slice(chunks.json).map_err(json_err)?;
    let mut bin = chunks.bin.unwrap_or_default();
    // A GLB coded with EXT_meshopt_compression is read as its plain form.
    let plain = meshopt::decompress(&mut value, bin)?;
    let root = match &plain {
        Some(plain) => {
            bin = plain.as_slice();
            serde_json::from_value::<json::Root>(value.clone())
                .map_err(|e| GltfError::doc("", format!("not a glTF document: {e}")))?
        }
        None => json::Root::from_slice(chunks.json).map_err(json_err)?,
    };
    // gltf-json's validation indexes the POSITION accessor without a bounds check (1.4.1):
    // refuse an out-of-range one first.
    for (m, mesh) in root.meshes.iter().enumerate() {
        for (p, prim) in mesh.primitives.iter().enumerate() {
            if let Some(a) = prim.attributes.get(&Checked::Valid(Semantic::Positions)) {
                if a.value() >= root.accessors.len() {
                    return Err(GltfError::doc(
                        format!("/meshes/{m}/primitives/{p}/attributes/POSITION"),
                        format!(
                            "accessor {} but the document has {}",
                            a.value(),
                            root.accessors.len()
                        ),
                    ));
                }
            }
        }
    }
    let mut first = None;
    root.validate(&root, json::Path::new, &mut |path, err| {
        if first.is_none() {
            first = Some(GltfError::doc(json_pointer(&path().0), format!("{err:?}")));
        }
    });
    if let Some(e) = first {
        return Err(e);
    }
    let mut out = TriangleMesh::default();
    let mut first_part = true;
    // Instancing lets a small file name one mesh many times; the output is capped so a
    // hostile file cannot make the reader allocate without bound.
    let max_vertices = MAX_EXPANSION * (bytes.len() / 12 + 1);
    for (node, transform) in mesh_instances(&root, &value)? {
        let Some(mesh) = root.nodes[node].mesh else {
            continue;
        };
        for p in 0..root.meshes[mesh.value()].primitives.len() {
            let part = read_primitive(&root, bin, mesh.value(), p, &transform)?;
            if first_part {
                out = part;
                first_part = false;
            } else {
                out.append(&part);
            }
            if out.vertex_count() > max_vertices {
                return Err(GltfError::unsupported(
                    format!("/nodes/{node}/mesh"),
                    format!(
                        "the scene's mesh instances hold more than {max_vertices} vertices, \
                         {MAX_EXPANSION} times what a {}-byte file holds without instancing",
                        bytes.len()
                    ),
                ));
            }
        }
    }
    Ok(out)
}

/// `accessors[3].count` → `/accessors/3/count`.
fn json_pointer(path: &str) -> String {
    let mut out = String::new();
    for part in path.split('.') {
        let mut rest = part;
        let name_end = rest.find('[').unwrap_or(rest.len());
        out.push('/');
        out.push_str(&rest[..name_end]);
        rest = &rest[name_end..];
        while let Some(close) = rest.find(']') {
            out.push('/');
            out.push_str(rest[1..close].trim_matches('"'));
            rest = &rest[close + 1..];
        }
    }
    out
}

/// The nodes holding a mesh in the default scene (the first when none is named, every root
/// node when the file has no scene), with their world transforms.
fn mesh_instances(
    root: &json::Root,
    value: &Value,
) -> Result<Vec<(usize, Matrix4<f64>)>, GltfError> {
    let roots: Vec<usize> = match root
        .scene
        .map(|s| s.value())
        .or((!root.scenes.is_empty()).then_some(0))
    {
        Some(s) => root.scenes[s].nodes.iter().map(|n| n.value()).collect(),
        None => {
            let mut child = vec![false; root.nodes.len()];
            for n in &root.nodes {
                for c in n.children.iter().flatten() {
                    child[c.value()] = true;
                }
            }
            (0..root.nodes.len()).filter(|&n| !child[n]).collect()
        }
    };
    let mut seen = vec![false; root.nodes.len()];
    let mut out = Vec::new();
    let mut stack: Vec<(usize, Matrix4<f64>)> = roots
        .into_iter()
        .rev()
        .map(|n| (n, Matrix4::identity()))
        .collect();
    while let Some((n, parent)) = stack.pop() {
        if std::mem::replace(&mut seen[n], true) {
            return Err(GltfError::doc(
                format!("/nodes/{n}"),
                "the node is reached twice (a cycle or a node with two parents)",
            ));
        }
        let world = parent * local_transform(value, n)?;
        if root.nodes[n].mesh.is_some() {
            out.push((n, world));
        }
        for c in root.nodes[n].children.iter().flatten().rev() {
            stack.push((c.value(), world));
        }
    }
    Ok(out)
}

/// Node `n`'s transform read from the JSON as doubles (`matrix`, or translation × rotation ×
/// scale).
fn local_transform(value: &Value, n: usize) -> Result<Matrix4<f64>, GltfError> {
    let numbers = |field: &str, len: usize| -> Result<Option<Vec<f64>>, GltfError> {
        let pointer = format!("/nodes/{n}/{field}");
        match value.pointer(&pointer) {
            None => Ok(None),
            Some(Value::Array(a)) if a.len() == len => a
                .iter()
                .map(|x| x.as_f64().filter(|x| x.is_finite()))
                .collect::<Option<Vec<f64>>>()
                .map(Some)
                .ok_or_else(|| GltfError::doc(pointer.clone(), "not an array of numbers")),
            Some(_) => Err(GltfError::doc(pointer, format!("expected {len} numbers"))),
        }
    };
    if let Some(m) = numbers("matrix", 16)? {
        return Ok(Matrix4::from_column_slice(&m));
    }
    let mut m = Matrix4::identity();
    if let Some(s) = numbers("scale", 3)? {
        m = Matrix4::new_nonuniform_scaling(&Vector3::new(s[0], s[1], s[2]));
    }
    if let Some(q) = numbers("rotation", 4)? {
        // glTF stores (x, y, z, w).
        let q = UnitQuaternion::from_quaternion(Quaternion::new(q[3], q[0], q[1], q[2]));
        m = q.to_homogeneous() * m;
    }
    if let Some(t) = numbers("translation", 3)? {
        m = Matrix4::new_translation(&Vector3::new(t[0], t[1], t[2])) * m;
    }
    Ok(m)
}

fn read_primitive(
    root: &json::Root,
    bin: &[u8],
    mesh: usize,
    p: usize,
    transform: &Matrix4<f64>,
) -> Result<TriangleMesh, GltfError> {
    let pp = format!("/meshes/{mesh}/primitives/{p}");
    let prim = &root.meshes[mesh].primitives[p];
    if !matches!(prim.mode, Checked::Valid(Mode::Triangles)) {
        return Err(GltfError::unsupported(
            format!("{pp}/mode"),
            "primitives other than triangle lists (mode 4)",
        ));
    }
    let attribute = |s: &Semantic| {
        prim.attributes
            .get(&Checked::Valid(s.clone()))
            .map(|a| a.value())
    };
    let Some(pos) = attribute(&Semantic::Positions) else {
        return Err(GltfError::doc(
            format!("{pp}/attributes/POSITION"),
            "a triangle primitive needs positions",
        ));
    };
    let positions = read_floats(root, bin, pos, &[3])?.values;
    let nv = positions.len() / 3;
    let indices = match prim.indices {
        Some(i) => {
            let idx = read_indices(root, bin, i.value())?;
            if let Some(bad) = idx.iter().find(|&&k| k as usize >= nv) {
                return Err(GltfError::doc(
                    format!("/accessors/{}", i.value()),
                    format!("index {bad} but POSITION has {nv} vertices"),
                ));
            }
            idx
        }
        None => (0..nv as u32).collect(),
    };
    if indices.len() % 3 != 0 {
        return Err(GltfError::doc(
            format!("{pp}/indices"),
            format!(
                "{} indices is not a whole number of triangles",
                indices.len()
            ),
        ));
    }
    let check_count = |name: &str, count: usize| {
        if count == nv {
            Ok(())
        } else {
            Err(GltfError::doc(
                format!("{pp}/attributes/{name}"),
                format!("{count} elements but POSITION has {nv}"),
            ))
        }
    };
    let normal_matrix: Matrix3<f64> = transform
        .fixed_view::<3, 3>(0, 0)
        .try_inverse()
        .map_or_else(Matrix3::identity, |m| m.transpose());
    let vertices: Vec<Point3<f64>> = positions
        .chunks_exact(3)
        .map(|c| {
            transform.transform_point(&Point3::new(
                f64::from(c[0]),
                f64::from(c[1]),
                f64::from(c[2]),
            ))
        })
        .collect();
    if let Some(i) = vertices
        .iter()
        .position(|p| !p.coords.iter().all(|c| c.is_finite()))
    {
        return Err(GltfError::doc(
            format!("/accessors/{pos}"),
            format!("vertex {i} is not finite (after the node transforms)"),
        ));
    }
    // Triangles repeating a vertex (zero area, allowed by glTF) are dropped: a mesh here has
    // none.
    let triangles: Vec<[u32; 3]> = indices
        .chunks_exact(3)
        .map(|c| [c[0], c[1], c[2]])
        .filter(|t| t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
        .collect();
    let corners = |t: &[u32; 3]| t.map(|i| i as usize);
    let mut face_normals = None;
    if let Some(a) = attribute(&Semantic::Normals) {
        let n = read_floats(root, bin, a, &[3])?.values;
        check_count("NORMAL", n.len() / 3)?;
        let at = |i: usize| [n[3 * i], n[3 * i + 1], n[3 * i + 2]].map(f32::to_bits);
        let flat = triangles.iter().all(|t| {
            let [a, b, c] = corners(t);
            at(a) == at(b) && at(b) == at(c)
        });
        if flat {
            face_normals = Some(
                triangles
                    .iter()
                    .map(|t| {
                        let i = t[0] as usize;
                        let v = normal_matrix
                            * Vector3::new(
                                f64::from(n[3 * i]),
                                f64::from(n[3 * i + 1]),
                                f64::from(n[3 * i + 2]),
                            );
                        v.try_normalize(0.0).unwrap_or(v).cast::<f32>()
                    })
                    .collect(),
            );
        }
    }
    let mut face_colors = None;
    if let Some(a) = attribute(&Semantic::Colors(0)) {
        let c = read_floats(root, bin, a, &[3, 4])?;
        check_count("COLOR_0", c.values.len() / c.components)?;
        let k = c.components;
        face_colors = Some(
            triangles
                .iter()
                .map(|t| {
                    let [a, b, d] = corners(t);
                    [0, 1, 2].map(|ch| {
                        let mean = (f64::from(c.values[a * k + ch])
                            + f64::from(c.values[b * k + ch])
                            + f64::from(c.values[d * k + ch]))
                            / 3.0;
                        linear_to_srgb(mean)
                    })
                })
                .collect(),
        );
    }
    let recorded = prim
        .extras
        .as_ref()
        .and_then(|raw| serde_json::from_str::<Value>(raw.get()).ok())
        .and_then(|v| v.get(SCALAR_NAMES_KEY).cloned());
    let mut face_scalars = Vec::new();
    for (semantic, accessor) in &prim.attributes {
        let Checked::Valid(Semantic::Extras(name)) = semantic else {
            continue;
        };
        let attr = format!("_{name}");
        let s = read_floats(root, bin, accessor.value(), &[1, 2, 3, 4])?;
        if s.components != 1 {
            // Application-specific vectors (texture-like data) have no per-face meaning here.
            continue;
        }
        check_count(&attr, s.values.len())?;
        let values = triangles
            .iter()
            .map(|t| {
                let [a, b, c] = corners(t);
                let (x, y, z) = (s.values[a], s.values[b], s.values[c]);
                // Exact when the three corners agree (as written from a face scalar).
                if x.to_bits() == y.to_bits() && y.to_bits() == z.to_bits() {
                    x
                } else {
                    ((f64::from(x) + f64::from(y) + f64::from(z)) / 3.0) as f32
                }
            })
            .collect();
        let name = recorded
            .as_ref()
            .and_then(|r| r.get(&attr))
            .and_then(Value::as_str)
            .map_or_else(|| scalar_name(&attr), str::to_string);
        face_scalars.push(FaceScalar { name, values });
    }
    Ok(TriangleMesh {
        vertices,
        triangles,
        face_normals,
        face_colors,
        face_scalars,
    })
}
