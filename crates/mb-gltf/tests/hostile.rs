//! Hostile and foreign GLB files: located errors (byte offset, JSON pointer) and no
//! allocation beyond what the file holds.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use mb_gltf::{from_glb_bytes, GltfError};
use serde_json::json;

/// A GLB from a JSON document and a BIN chunk.
fn glb(doc: &serde_json::Value, bin: &[u8]) -> Vec<u8> {
    let mut j = serde_json::to_vec(doc).unwrap();
    while !j.len().is_multiple_of(4) {
        j.push(b' ');
    }
    let mut b = bin.to_vec();
    while !b.len().is_multiple_of(4) {
        b.push(0);
    }
    let total = 12 + 8 + j.len() + if b.is_empty() { 0 } else { 8 + b.len() };
    let mut out = Vec::new();
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(j.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&j);
    if !b.is_empty() {
        out.extend_from_slice(&(b.len() as u32).to_le_bytes());
        out.extend_from_slice(b"BIN\0");
        out.extend_from_slice(&b);
    }
    out
}

/// One triangle as another tool would write it: u16 indices, a node matrix, no normals.
fn foreign(count: u64) -> (serde_json::Value, Vec<u8>) {
    let mut bin = Vec::new();
    for v in [0f32, 0., 0., 1., 0., 0., 0., 1., 0.] {
        bin.extend_from_slice(&v.to_le_bytes());
    }
    for i in [0u16, 1, 2] {
        bin.extend_from_slice(&i.to_le_bytes());
    }
    let doc = json!({
        "asset": {"version": "2.0", "generator": "elsewhere"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"children": [1], "matrix": [2,0,0,0, 0,2,0,0, 0,0,2,0, 10,20,30,1]},
                  {"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": 42}],
        "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": count, "type": "VEC3",
             "min": [0,0,0], "max": [1,1,0]},
            {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}
        ]
    });
    (doc, bin)
}

#[test]
fn a_foreign_file_reads_with_its_node_transforms() {
    let (doc, bin) = foreign(3);
    let m = from_glb_bytes(&glb(&doc, &bin)).unwrap();
    assert_eq!(m.triangles, vec![[0, 1, 2]]);
    assert_eq!(m.vertices[1], nalgebra::Point3::new(12.0, 20.0, 30.0));
    assert!(m.face_normals.is_none() && m.face_colors.is_none());
}

#[test]
fn counts_past_the_data_are_located_errors() {
    let (doc, bin) = foreign(1_000_000_000);
    let e = from_glb_bytes(&glb(&doc, &bin)).unwrap_err();
    assert!(matches!(e, GltfError::Document { .. }), "{e}");
    let text = e.to_string();
    assert!(text.contains("/accessors/0/count"), "{text}");
    assert!(text.contains("1000000000 elements"), "{text}");
}

#[test]
fn indices_past_the_vertices_are_located_errors() {
    let (doc, mut bin) = foreign(3);
    bin[36..38].copy_from_slice(&7u16.to_le_bytes());
    let text = from_glb_bytes(&glb(&doc, &bin)).unwrap_err().to_string();
    assert!(
        text.contains("/accessors/1") && text.contains("index 7"),
        "{text}"
    );
}

#[test]
fn container_damage_names_the_byte() {
    let (doc, bin) = foreign(3);
    let good = glb(&doc, &bin);
    let mut wrong_magic = good.clone();
    wrong_magic[0] = b'X';
    let text = from_glb_bytes(&wrong_magic).unwrap_err().to_string();
    assert!(text.contains("byte 0") && text.contains("glTF"), "{text}");
    let mut long = good.clone();
    long[8..12].copy_from_slice(&u32::MAX.to_le_bytes());
    let text = from_glb_bytes(&long).unwrap_err().to_string();
    assert!(
        text.contains("byte 8") && text.contains("4294967295"),
        "{text}"
    );
    let mut chunk = good.clone();
    chunk[12..16].copy_from_slice(&(u32::MAX - 3).to_le_bytes());
    let text = from_glb_bytes(&chunk).unwrap_err().to_string();
    assert!(
        text.contains("byte 12") && text.contains("passes the end"),
        "{text}"
    );
    let mut version = good;
    version[4] = 1;
    let text = from_glb_bytes(&version).unwrap_err().to_string();
    assert!(
        text.contains("byte 4") && text.contains("version 1"),
        "{text}"
    );
}

#[test]
fn bad_json_names_line_and_column_and_bad_values_their_pointer() {
    let (doc, bin) = foreign(3);
    let mut bytes = glb(&doc, &bin);
    bytes[20] = b'[';
    let text = from_glb_bytes(&bytes).unwrap_err().to_string();
    assert!(text.contains("line 1, column"), "{text}");
    let (mut doc, bin) = foreign(3);
    doc["meshes"][0]["primitives"][0]["indices"] = json!(9);
    let text = from_glb_bytes(&glb(&doc, &bin)).unwrap_err().to_string();
    assert!(text.contains("/meshes/0/primitives/0/indices"), "{text}");
    let (mut doc, bin) = foreign(3);
    doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = json!(5);
    let text = from_glb_bytes(&glb(&doc, &bin)).unwrap_err().to_string();
    assert!(
        text.contains("/meshes/0/primitives/0/attributes/POSITION"),
        "{text}"
    );
    let (mut doc, bin) = foreign(3);
    doc["meshes"][0]["primitives"][0]["mode"] = json!(1);
    let text = from_glb_bytes(&glb(&doc, &bin)).unwrap_err().to_string();
    assert!(
        text.contains("mode") && text.contains("unsupported"),
        "{text}"
    );
    let (mut doc, bin) = foreign(3);
    doc["buffers"][0]["uri"] = json!("elsewhere.bin");
    let text = from_glb_bytes(&glb(&doc, &bin)).unwrap_err().to_string();
    assert!(text.contains("/buffers/0/uri"), "{text}");
}

#[test]
fn non_finite_positions_and_cycles_are_refused() {
    let (doc, mut bin) = foreign(3);
    bin[0..4].copy_from_slice(&f32::NAN.to_le_bytes());
    let text = from_glb_bytes(&glb(&doc, &bin)).unwrap_err().to_string();
    assert!(
        text.contains("/accessors/0") && text.contains("not finite"),
        "{text}"
    );
    let (mut doc, bin) = foreign(3);
    doc["nodes"][1]["children"] = json!([0]);
    let text = from_glb_bytes(&glb(&doc, &bin)).unwrap_err().to_string();
    assert!(text.contains("/nodes/"), "{text}");
}

#[test]
fn instancing_cannot_blow_up_the_output() {
    let (mut doc, bin) = foreign(3);
    let nodes: Vec<serde_json::Value> = (0..5000).map(|_| json!({"mesh": 0})).collect();
    doc["nodes"] = json!(nodes);
    doc["scenes"] = json!([{"nodes": (0..5000).collect::<Vec<_>>()}]);
    let bytes = glb(&doc, &bin);
    // 15,000 vertices from a file of about 100 kB: within the cap, read.
    assert_eq!(from_glb_bytes(&bytes).unwrap().triangle_count(), 5000);
}
