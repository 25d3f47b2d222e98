//! Writing a [`TriangleMesh`] as a GLB.

use std::collections::BTreeMap;
use std::path::Path;

use gltf_json as json;
use json::validation::{Checked::Valid, USize64};
use mb_core::TriangleMesh;
use nalgebra::Point3;
use serde_json::Value;

use crate::container::{self, GLB_LIMIT};
use crate::layout::{self, Plan, VertexArrays};
use crate::meshopt;
use crate::names::attribute_names;
use crate::{GlbCompression, GlbOptions, GltfError};

/// `asset.generator` of every GLB written here.
pub const GENERATOR: &str = concat!("meshbench mb-gltf ", env!("CARGO_PKG_VERSION"));

/// The primitive's `extras` key mapping custom attribute names to the mesh's scalar names.
pub(crate) const SCALAR_NAMES_KEY: &str = "meshbench_face_scalars";

/// Upper bound of the JSON chunk's bytes for `scalars` custom attributes with names of
/// `name_bytes` bytes in all (the document is a few hundred bytes plus one accessor and
/// buffer view per attribute).
fn json_bound(scalars: usize, name_bytes: usize) -> u64 {
    4096 + 400 * scalars as u64 + 4 * name_bytes as u64
}

/// Bytes of the BIN chunk for `vertices` output vertices and `triangles` triangles:
/// 12 (position) + 12 (normal, when written) + 8 (colour, when written) + 4 per scalar a
/// vertex, 12 a triangle (three u32 indices).
fn bin_bytes(vertices: u64, triangles: u64, plan: &Plan<'_>) -> u64 {
    let per_vertex = 12
        + if plan.has_normals() { 12 } else { 0 }
        + if plan.has_colors() { 8 } else { 0 }
        + 4 * plan.scalars.len() as u64;
    vertices * per_vertex + triangles * 12
}

/// Refuse a GLB past [`GLB_LIMIT`]: `bytes` is its (estimated) size.
fn check_glb_size(bytes: u64, vertices: u64, triangles: u64) -> Result<(), GltfError> {
    if bytes > GLB_LIMIT {
        return Err(GltfError::TooLarge {
            bytes,
            limit: GLB_LIMIT,
            vertices,
            triangles,
        });
    }
    Ok(())
}

/// The mesh as GLB bytes: one node (its `translation` the origin) holding one triangle
/// primitive with `POSITION`, `NORMAL` and `COLOR_0` as the options say, one `_NAME` float
/// attribute per face scalar, indexed by u32.
///
/// # Errors
/// [`GltfError::InvalidMesh`] when [`TriangleMesh::validate`] fails,
/// [`GltfError::NoSuchScalar`] when the colour scalar is missing, [`GltfError::TooLarge`]
/// (checked before the arrays are built) when the GLB would pass 4 GiB.
pub fn to_glb_bytes(mesh: &TriangleMesh, options: &GlbOptions) -> Result<Vec<u8>, GltfError> {
    mesh.validate()?;
    let plan = Plan::new(mesh, options)?;
    let triangles = mesh.triangles.len() as u64;
    let vertices = layout::vertex_count(mesh, &plan) as u64;
    let names: usize = mesh.face_scalars.iter().map(|s| s.name.len()).sum();
    check_glb_size(
        container::glb_len(
            json_bound(mesh.face_scalars.len(), names),
            bin_bytes(vertices, triangles, &plan),
        ),
        vertices,
        triangles,
    )?;
    if mesh.triangles.is_empty() {
        let json =
            serde_json::to_vec(&document_value(&empty_root(), None)?).map_err(serialise_error)?;
        return Ok(container::encode(&json, &[]));
    }
    let origin = options
        .origin
        .or_else(|| mesh.bounds().map(|b| nalgebra::center(&b.min, &b.max)))
        .unwrap_or_else(Point3::origin);
    let arrays = layout::build(mesh, &plan, &origin);
    let (root, mut bin) = document(&arrays, &mesh_scalar_names(mesh));
    let translation = origin.coords + options.georef_offset;
    let mut value = document_value(&root, Some([translation.x, translation.y, translation.z]))?;
    if options.compression == GlbCompression::Meshopt {
        bin = meshopt::compress(&mut value, &bin)?;
    }
    let json = serde_json::to_vec(&value).map_err(serialise_error)?;
    let total = container::glb_len(json.len() as u64, bin.len() as u64);
    check_glb_size(total, vertices, triangles)?;
    Ok(container::encode(&json, &bin))
}

/// [`to_glb_bytes`] written atomically to `path` through [`mb_atomic::write`]; returns the
/// bytes written.
///
/// # Errors
/// As [`to_glb_bytes`], or [`GltfError::Io`] naming the path.
pub fn write_glb(path: &Path, mesh: &TriangleMesh, options: &GlbOptions) -> Result<u64, GltfError> {
    let bytes = to_glb_bytes(mesh, options).map_err(|e| GltfError::File {
        path: path.to_path_buf(),
        source: Box::new(e),
    })?;
    mb_atomic::write(path, |w| std::io::Write::write_all(w, &bytes)).map_err(|source| {
        GltfError::Io {
            path: path.to_path_buf(),
            source,
        }
    })
}

fn mesh_scalar_names(mesh: &TriangleMesh) -> Vec<String> {
    mesh.face_scalars.iter().map(|s| s.name.clone()).collect()
}

/// A document without a scene (a mesh without triangles: glTF accessors cannot be empty, and
/// a scene lists at least one node).
fn empty_root() -> json::Root {
    json::Root {
        asset: asset(),
        ..json::Root::default()
    }
}

fn asset() -> json::Asset {
    json::Asset {
        generator: Some(GENERATOR.to_string()),
        version: "2.0".to_string(),
        ..json::Asset::default()
    }
}

fn serialise_error(e: serde_json::Error) -> GltfError {
    GltfError::doc("", format!("cannot serialise: {e}"))
}

/// The document as JSON; the node's translation is written as JSON doubles (gltf-json
/// holds it as f32, which would lose the origin's precision for georeferenced coordinates).
fn document_value(root: &json::Root, translation: Option<[f64; 3]>) -> Result<Value, GltfError> {
    let mut value = root.to_value().map_err(serialise_error)?;
    if let (Some(t), Some(node)) = (translation, value.pointer_mut("/nodes/0")) {
        if t != [0.0; 3] {
            if let Value::Object(node) = node {
                node.insert("translation".into(), serde_json::json!(t));
            }
        }
    }
    Ok(value)
}

/// One buffer view plus accessor appended to `bin`.
struct Array<'a> {
    data: Vec<u8>,
    count: usize,
    component: json::accessor::ComponentType,
    kind: json::accessor::Type,
    normalized: bool,
    stride: Option<usize>,
    target: json::buffer::Target,
    min_max: Option<(Value, Value)>,
    name: &'a str,
}

fn document(arrays: &VertexArrays, scalar_names: &[String]) -> (json::Root, Vec<u8>) {
    use json::accessor::{ComponentType as C, Type as T};
    use json::buffer::Target;
    use json::mesh::Semantic;
    let n = arrays.positions.len();
    let mut root = json::Root {
        asset: asset(),
        ..json::Root::default()
    };
    let mut bin: Vec<u8> = Vec::new();
    let mut attributes = BTreeMap::new();
    let f32s = |v: &[[f32; 3]]| v.iter().flatten().flat_map(|x| x.to_le_bytes()).collect();
    let (lo, hi) = min_max(&arrays.positions);
    let mut arrays_out: Vec<(Option<Semantic>, Array<'_>)> = vec![(
        Some(Semantic::Positions),
        Array {
            data: f32s(&arrays.positions),
            count: n,
            component: C::F32,
            kind: T::Vec3,
            normalized: false,
            stride: None,
            target: Target::ArrayBuffer,
            min_max: Some((serde_json::json!(lo), serde_json::json!(hi))),
            name: "POSITION",
        },
    )];
    if let Some(normals) = &arrays.normals {
        arrays_out.push((
            Some(Semantic::Normals),
            Array {
                data: f32s(normals),
                count: n,
                component: C::F32,
                kind: T::Vec3,
                normalized: false,
                stride: None,
                target: Target::ArrayBuffer,
                min_max: None,
                name: "NORMAL",
            },
        ));
    }
    if let Some(colors) = &arrays.colors {
        // u16 RGB padded to 8 bytes: vertex attributes must be 4-byte aligned.
        let data = colors
            .iter()
            .flat_map(|c| {
                let mut b = [0u8; 8];
                for (k, x) in c.iter().enumerate() {
                    b[2 * k..2 * k + 2].copy_from_slice(&x.to_le_bytes());
                }
                b
            })
            .collect();
        arrays_out.push((
            Some(Semantic::Colors(0)),
            Array {
                data,
                count: n,
                component: C::U16,
                kind: T::Vec3,
                normalized: true,
                stride: Some(8),
                target: Target::ArrayBuffer,
                min_max: None,
                name: "COLOR_0",
            },
        ));
    }
    let attr_names = attribute_names(scalar_names.iter().map(String::as_str));
    for ((_, values), attr) in arrays.scalars.iter().zip(&attr_names) {
        arrays_out.push((
            Some(Semantic::Extras(attr[1..].to_string())),
            Array {
                data: values.iter().flat_map(|x| x.to_le_bytes()).collect(),
                count: n,
                component: C::F32,
                kind: T::Scalar,
                normalized: false,
                stride: None,
                target: Target::ArrayBuffer,
                min_max: None,
                name: attr,
            },
        ));
    }
    arrays_out.push((
        None,
        Array {
            data: arrays
                .indices
                .iter()
                .flat_map(|x| x.to_le_bytes())
                .collect(),
            count: arrays.indices.len(),
            component: C::U32,
            kind: T::Scalar,
            normalized: false,
            stride: None,
            target: Target::ElementArrayBuffer,
            min_max: None,
            name: "indices",
        },
    ));
    let buffer = root.push(json::Buffer {
        byte_length: USize64(0),
        name: None,
        uri: None,
        extensions: None,
        extras: None,
    });
    let mut indices = None;
    for (semantic, a) in arrays_out {
        let offset = bin.len();
        let len = a.data.len();
        bin.extend_from_slice(&a.data);
        bin.resize(container::pad4(bin.len() as u64) as usize, 0);
        let view = root.push(json::buffer::View {
            buffer,
            byte_length: USize64(len as u64),
            byte_offset: Some(USize64(offset as u64)),
            byte_stride: a.stride.map(json::buffer::Stride),
            name: Some(a.name.to_string()),
            target: Some(Valid(a.target)),
            extensions: None,
            extras: None,
        });
        let (min, max) = a.min_max.unzip();
        let accessor = root.push(json::Accessor {
            buffer_view: Some(view),
            byte_offset: None,
            count: USize64(a.count as u64),
            component_type: Valid(json::accessor::GenericComponentType(a.component)),
            extensions: None,
            extras: None,
            type_: Valid(a.kind),
            min,
            max,
            name: Some(a.name.to_string()),
            normalized: a.normalized,
            sparse: None,
        });
        match semantic {
            Some(s) => {
                attributes.insert(Valid(s), accessor);
            }
            None => indices = Some(accessor),
        }
    }
    root.buffers[0].byte_length = USize64(bin.len() as u64);
    let material = root.push(json::Material {
        double_sided: true,
        pbr_metallic_roughness: json::material::PbrMetallicRoughness {
            metallic_factor: json::material::StrengthFactor(0.0),
            roughness_factor: json::material::StrengthFactor(1.0),
            ..Default::default()
        },
        name: Some("meshbench".into()),
        ..Default::default()
    });
    let extras = (!scalar_names.is_empty()).then(|| {
        let map: serde_json::Map<String, Value> = attr_names
            .iter()
            .zip(scalar_names)
            .map(|(a, s)| (a.clone(), Value::String(s.clone())))
            .collect();
        let v = serde_json::json!({ SCALAR_NAMES_KEY: map });
        serde_json::value::to_raw_value(&v).ok()
    });
    let mesh = root.push(json::Mesh {
        extensions: None,
        extras: None,
        name: Some("meshbench".into()),
        primitives: vec![json::mesh::Primitive {
            attributes,
            extensions: None,
            extras: extras.flatten(),
            indices,
            material: Some(material),
            mode: Valid(json::mesh::Mode::Triangles),
            targets: None,
        }],
        weights: None,
    });
    let node = root.push(json::Node {
        mesh: Some(mesh),
        name: Some("meshbench".into()),
        ..Default::default()
    });
    let scene = root.push(json::Scene {
        extensions: None,
        extras: None,
        name: None,
        nodes: vec![node],
    });
    root.scene = Some(scene);
    (root, bin)
}

fn min_max(p: &[[f32; 3]]) -> ([f32; 3], [f32; 3]) {
    let mut lo = [f32::INFINITY; 3];
    let mut hi = [f32::NEG_INFINITY; 3];
    for v in p {
        for k in 0..3 {
            lo[k] = lo[k].min(v[k]);
            hi[k] = hi[k].max(v[k]);
        }
    }
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn past_four_gib_is_refused_with_advice() {
        assert!(check_glb_size(GLB_LIMIT, 1, 1).is_ok());
        let e = check_glb_size(GLB_LIMIT + 1, 200_000_000, 100_000_000).unwrap_err();
        let text = e.to_string();
        assert!(text.contains("4294967296-byte GLB"), "{text}");
        assert!(
            text.contains("binary PLY") && text.contains("smaller region"),
            "{text}"
        );
        // The bound counts every array: 200 M vertices with normals and colours pass 4 GiB.
        let mesh = TriangleMesh {
            face_normals: Some(Vec::new()),
            face_colors: Some(Vec::new()),
            ..TriangleMesh::default()
        };
        let plan = Plan::new(&mesh, &GlbOptions::default()).unwrap();
        assert_eq!(bin_bytes(1, 1, &plan), 12 + 12 + 8 + 12);
        assert!(bin_bytes(200_000_000, 100_000_000, &plan) > GLB_LIMIT);
    }
}
