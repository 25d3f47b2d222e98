//! glTF binary (`.glb`) meshes for `meshbench view`: every triangle primitive's `POSITION` and
//! indices (float positions; 8-, 16- or 32-bit indices, or none), placed by its node's matrix
//! or translation/rotation/scale, and the `COLOR_0` of its vertices when 8-bit or float.
//! The file is checked against its declared lengths before any array is read.

use std::path::Path;

use anyhow::{anyhow, bail, Context, Result};
use mb_core::TriangleMesh;
use nalgebra::{Matrix4, Point3, Quaternion, UnitQuaternion, Vector3};
use serde_json::Value;

/// Read the triangles of the GLB file `path`.
pub fn read(path: &Path) -> Result<TriangleMesh> {
    let bytes = std::fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
    parse(&bytes).with_context(|| format!("{}", path.display()))
}

fn u32_at(b: &[u8], at: usize) -> Result<u32> {
    let s = b
        .get(at..at + 4)
        .ok_or_else(|| anyhow!("byte {at}: the file ends inside a length field"))?;
    Ok(u32::from_le_bytes([s[0], s[1], s[2], s[3]]))
}

/// Parse the bytes of a GLB file.
pub fn parse(b: &[u8]) -> Result<TriangleMesh> {
    if b.len() < 12 || &b[..4] != b"glTF" {
        bail!("not a glTF binary file (no 'glTF' magic at byte 0)");
    }
    let version = u32_at(b, 4)?;
    if version != 2 {
        bail!("byte 4: glTF version {version}, only 2 is read");
    }
    let total = u32_at(b, 8)? as usize;
    if total > b.len() {
        bail!(
            "byte 8: the header says {total} bytes, the file has {}",
            b.len()
        );
    }
    let (mut json, mut bin): (Option<&[u8]>, Option<&[u8]>) = (None, None);
    let mut at = 12;
    while at + 8 <= total {
        let len = u32_at(b, at)? as usize;
        let kind = u32_at(b, at + 4)?;
        let body = b
            .get(at + 8..at + 8 + len)
            .filter(|_| at + 8 + len <= total)
            .ok_or_else(|| anyhow!("byte {at}: a chunk of {len} bytes runs past the file's end"))?;
        match kind {
            0x4E4F_534A => json = Some(body),
            0x004E_4942 => bin = Some(body),
            _ => {}
        }
        at += 8 + len;
    }
    let json = json.ok_or_else(|| anyhow!("no JSON chunk"))?;
    let doc: Value = serde_json::from_slice(json).context("the JSON chunk")?;
    let bin = bin.unwrap_or(&[]);
    let mut mesh = TriangleMesh::default();
    let mut colors = Vec::new();
    let mut any_color = false;
    let nodes = doc["nodes"].as_array().cloned().unwrap_or_default();
    // Meshes placed by nodes (with the nodes' own transforms; children inherit), or every mesh
    // once when no node refers to it.
    let mut placed = Vec::new();
    let roots: Vec<usize> =
        match doc["scenes"][doc["scene"].as_u64().unwrap_or(0) as usize]["nodes"].as_array() {
            Some(r) => r
                .iter()
                .filter_map(Value::as_u64)
                .map(|n| n as usize)
                .collect(),
            None => (0..nodes.len()).collect(),
        };
    let mut stack: Vec<(usize, Matrix4<f64>, usize)> = roots
        .into_iter()
        .map(|n| (n, Matrix4::identity(), 0))
        .collect();
    while let Some((n, parent, depth)) = stack.pop() {
        if depth > 64 {
            bail!("nodes nest deeper than 64 (a cycle?) at node {n}");
        }
        let node = nodes
            .get(n)
            .ok_or_else(|| anyhow!("node {n} does not exist"))?;
        let m = parent * node_matrix(node).with_context(|| format!("node {n}"))?;
        if let Some(mi) = node["mesh"].as_u64() {
            placed.push((mi as usize, m));
        }
        for c in node["children"]
            .as_array()
            .into_iter()
            .flatten()
            .filter_map(Value::as_u64)
        {
            stack.push((c as usize, m, depth + 1));
        }
    }
    let mesh_count = doc["meshes"].as_array().map_or(0, Vec::len);
    if placed.is_empty() {
        placed = (0..mesh_count).map(|i| (i, Matrix4::identity())).collect();
    }
    for (mi, transform) in placed {
        let prims = doc["meshes"][mi]["primitives"]
            .as_array()
            .ok_or_else(|| anyhow!("meshes[{mi}]: no primitives"))?;
        for (pi, prim) in prims.iter().enumerate() {
            let here = format!("meshes[{mi}].primitives[{pi}]");
            if prim["mode"].as_u64().unwrap_or(4) != 4 {
                continue; // points and lines have no triangles
            }
            let pos_acc = prim["attributes"]["POSITION"]
                .as_u64()
                .ok_or_else(|| anyhow!("{here}: no POSITION"))? as usize;
            let positions = floats(&doc, bin, pos_acc, 3).with_context(|| here.clone())?;
            let base = mesh.vertices.len();
            for p in positions.chunks_exact(3) {
                let q = transform.transform_point(&Point3::new(p[0], p[1], p[2]));
                mesh.vertices.push(q);
            }
            let nv = positions.len() / 3;
            let color = match prim["attributes"]["COLOR_0"].as_u64() {
                Some(a) => Some(colors_of(&doc, bin, a as usize).with_context(|| here.clone())?),
                None => None,
            };
            let indices: Vec<u32> = match prim["indices"].as_u64() {
                Some(a) => ints(&doc, bin, a as usize).with_context(|| here.clone())?,
                None => (0..nv as u32).collect(),
            };
            for t in indices.chunks_exact(3) {
                if t.iter().any(|&i| i as usize >= nv) {
                    bail!("{here}: an index is past the primitive's {nv} vertices");
                }
                mesh.triangles
                    .push([t[0] + base as u32, t[1] + base as u32, t[2] + base as u32]);
                // a face's colour: the mean of its vertices' colours
                colors.push(color.as_ref().map_or([200, 200, 200], |c| {
                    let mut s = [0u32; 3];
                    for &i in t {
                        for k in 0..3 {
                            s[k] += u32::from(c[i as usize][k]);
                        }
                    }
                    s.map(|v| (v / 3) as u8)
                }));
                any_color |= color.is_some();
            }
        }
    }
    if any_color {
        mesh.face_colors = Some(colors);
    }
    Ok(mesh)
}

/// The local transform of a node: its `matrix`, or translation · rotation · scale.
fn node_matrix(node: &Value) -> Result<Matrix4<f64>> {
    let nums = |v: &Value, n: usize, what: &str| -> Result<Option<Vec<f64>>> {
        match v.as_array() {
            None => Ok(None),
            Some(a) if a.len() == n => a
                .iter()
                .map(|x| x.as_f64().ok_or_else(|| anyhow!("{what}: not a number")))
                .collect::<Result<Vec<_>>>()
                .map(Some),
            Some(a) => bail!("{what}: {} numbers, expected {n}", a.len()),
        }
    };
    if let Some(m) = nums(&node["matrix"], 16, "matrix")? {
        return Ok(Matrix4::from_column_slice(&m));
    }
    let t = nums(&node["translation"], 3, "translation")?.unwrap_or(vec![0.0; 3]);
    let r = nums(&node["rotation"], 4, "rotation")?.unwrap_or(vec![0.0, 0.0, 0.0, 1.0]);
    let s = nums(&node["scale"], 3, "scale")?.unwrap_or(vec![1.0; 3]);
    let rot = UnitQuaternion::from_quaternion(Quaternion::new(r[3], r[0], r[1], r[2]));
    Ok(Matrix4::new_translation(&Vector3::new(t[0], t[1], t[2]))
        * rot.to_homogeneous()
        * Matrix4::new_nonuniform_scaling(&Vector3::new(s[0], s[1], s[2])))
}

/// The bytes of accessor `a`'s elements: `(bytes, count, component type, components, stride)`.
fn accessor<'a>(
    doc: &Value,
    bin: &'a [u8],
    a: usize,
) -> Result<(&'a [u8], usize, u64, usize, usize)> {
    let acc = &doc["accessors"][a];
    if acc.is_null() {
        bail!("accessor {a} does not exist");
    }
    let count = acc["count"]
        .as_u64()
        .ok_or_else(|| anyhow!("accessors[{a}].count missing"))? as usize;
    let ctype = acc["componentType"]
        .as_u64()
        .ok_or_else(|| anyhow!("accessors[{a}].componentType missing"))?;
    let comps = match acc["type"].as_str() {
        Some("SCALAR") => 1,
        Some("VEC2") => 2,
        Some("VEC3") => 3,
        Some("VEC4") => 4,
        other => bail!("accessors[{a}].type {other:?} is not read"),
    };
    let size = match ctype {
        5120 | 5121 => 1,
        5122 | 5123 => 2,
        5125 | 5126 => 4,
        t => bail!("accessors[{a}].componentType {t} is not a glTF type"),
    };
    let bv_index = acc["bufferView"].as_u64().ok_or_else(|| {
        anyhow!("accessors[{a}] has no bufferView (sparse accessors are not read)")
    })? as usize;
    let bv = &doc["bufferViews"][bv_index];
    if bv["buffer"].as_u64() != Some(0) {
        bail!("bufferViews[{bv_index}] is not in the GLB's own buffer");
    }
    let start = bv["byteOffset"].as_u64().unwrap_or(0) as usize
        + acc["byteOffset"].as_u64().unwrap_or(0) as usize;
    let stride = bv["byteStride"]
        .as_u64()
        .map_or(size * comps, |s| s as usize);
    let need = if count == 0 {
        0
    } else {
        (count - 1) * stride + size * comps
    };
    let end = start
        .checked_add(need)
        .ok_or_else(|| anyhow!("accessors[{a}]: size overflows"))?;
    let view_end = bv["byteOffset"].as_u64().unwrap_or(0) as usize
        + bv["byteLength"].as_u64().unwrap_or(0) as usize;
    if end > bin.len() || end > view_end {
        bail!("accessors[{a}]: {count} elements from byte {start} run past bufferViews[{bv_index}] or the binary chunk ({} bytes)", bin.len());
    }
    Ok((&bin[start..end], count, ctype, comps, stride))
}

fn floats(doc: &Value, bin: &[u8], a: usize, want: usize) -> Result<Vec<f64>> {
    let (b, count, ctype, comps, stride) = accessor(doc, bin, a)?;
    if ctype != 5126 || comps != want {
        bail!("accessors[{a}]: expected {want} floats per element");
    }
    let mut out = Vec::with_capacity(count * comps);
    for i in 0..count {
        for c in 0..comps {
            let at = i * stride + c * 4;
            out.push(f64::from(f32::from_le_bytes([
                b[at],
                b[at + 1],
                b[at + 2],
                b[at + 3],
            ])));
        }
    }
    Ok(out)
}

fn ints(doc: &Value, bin: &[u8], a: usize) -> Result<Vec<u32>> {
    let (b, count, ctype, comps, stride) = accessor(doc, bin, a)?;
    if comps != 1 {
        bail!("accessors[{a}]: indices must be scalars");
    }
    (0..count)
        .map(|i| {
            let at = i * stride;
            Ok(match ctype {
                5121 => u32::from(b[at]),
                5123 => u32::from(u16::from_le_bytes([b[at], b[at + 1]])),
                5125 => u32::from_le_bytes([b[at], b[at + 1], b[at + 2], b[at + 3]]),
                t => bail!("accessors[{a}]: index component type {t} is not unsigned"),
            })
        })
        .collect()
}

fn colors_of(doc: &Value, bin: &[u8], a: usize) -> Result<Vec<[u8; 3]>> {
    let (b, count, ctype, comps, stride) = accessor(doc, bin, a)?;
    if comps < 3 {
        bail!("accessors[{a}]: COLOR_0 needs 3 or 4 components");
    }
    (0..count)
        .map(|i| {
            let at = i * stride;
            Ok(match ctype {
                5121 => [b[at], b[at + 1], b[at + 2]],
                5123 => {
                    [0, 2, 4].map(|k| (u16::from_le_bytes([b[at + k], b[at + k + 1]]) >> 8) as u8)
                }
                5126 => [0, 4, 8].map(|k| {
                    let v = f32::from_le_bytes([
                        b[at + k],
                        b[at + k + 1],
                        b[at + k + 2],
                        b[at + k + 3],
                    ]);
                    (v.clamp(0.0, 1.0) * 255.0).round() as u8
                }),
                t => bail!("accessors[{a}]: COLOR_0 component type {t} is not read"),
            })
        })
        .collect()
}

/// A minimal GLB of `mesh` (positions and 32-bit indices), for tests and examples.
pub fn minimal(mesh: &TriangleMesh) -> Vec<u8> {
    let mut bin = Vec::new();
    for p in &mesh.vertices {
        for k in 0..3 {
            bin.extend_from_slice(&(p[k] as f32).to_le_bytes());
        }
    }
    let pos_len = bin.len();
    for t in &mesh.triangles {
        for i in t {
            bin.extend_from_slice(&i.to_le_bytes());
        }
    }
    let idx_len = bin.len() - pos_len;
    let (lo, hi) = mesh.bounds().map_or(([0.0; 3], [0.0; 3]), |b| {
        ([b.min.x, b.min.y, b.min.z], [b.max.x, b.max.y, b.max.z])
    });
    let json = serde_json::json!({
        "asset": {"version": "2.0", "generator": "meshbench view test"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": bin.len()}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": pos_len, "target": 34962},
            {"buffer": 0, "byteOffset": pos_len, "byteLength": idx_len, "target": 34963}
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": mesh.vertices.len(), "type": "VEC3", "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5125, "count": mesh.triangles.len() * 3, "type": "SCALAR"}
        ]
    });
    let mut j = json.to_string().into_bytes();
    while !j.len().is_multiple_of(4) {
        j.push(b' ');
    }
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let total = 12 + 8 + j.len() + 8 + bin.len();
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(j.len() as u32).to_le_bytes());
    out.extend_from_slice(&0x4E4F_534Au32.to_le_bytes());
    out.extend_from_slice(&j);
    out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    out.extend_from_slice(&0x004E_4942u32.to_le_bytes());
    out.extend_from_slice(&bin);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_truncation_is_located() {
        let mesh = TriangleMesh {
            vertices: vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(1.0, 0.0, 0.0),
                Point3::new(0.0, 2.0, 0.5),
            ],
            triangles: vec![[0, 1, 2]],
            ..TriangleMesh::default()
        };
        let bytes = minimal(&mesh);
        let back = parse(&bytes).unwrap();
        assert_eq!(back.triangles, mesh.triangles);
        assert_eq!(back.vertices, mesh.vertices);
        let e = format!("{:#}", parse(&bytes[..bytes.len() - 10]).unwrap_err());
        assert!(e.contains("byte 8"), "{e}");
    }
}
