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

/// The JSON document and BIN chunk of a GLB written by `mb_gltf::to_glb_bytes`.
fn split(glb: &[u8]) -> (serde_json::Value, Vec<u8>) {
    let u32_at = |o: usize| u32::from_le_bytes(glb[o..o + 4].try_into().unwrap()) as usize;
    let json_len = u32_at(12);
    let doc = serde_json::from_slice(&glb[20..20 + json_len]).unwrap();
    let bin_at = 20 + json_len;
    let bin = glb[bin_at + 8..bin_at + 8 + u32_at(bin_at)].to_vec();
    (doc, bin)
}

/// A GLB coded with EXT_meshopt_compression: a strip of 40 coloured triangles.
fn meshopt_glb() -> (serde_json::Value, Vec<u8>) {
    let mut mesh = mb_core::TriangleMesh::default();
    for i in 0..42 {
        let (x, y) = (f64::from(i / 2), f64::from(i % 2));
        mesh.vertices.push(nalgebra::Point3::new(x, y, 0.1 * x));
    }
    for i in 0..40u32 {
        mesh.triangles.push([i, i + 1, i + 2]);
    }
    mesh.face_colors = Some((0..40).map(|t| [t as u8 * 6, 40, 200]).collect());
    let options = mb_gltf::GlbOptions {
        compression: mb_gltf::GlbCompression::Meshopt,
        ..mb_gltf::GlbOptions::default()
    };
    split(&mb_gltf::to_glb_bytes(&mesh, &options).unwrap())
}

#[test]
fn meshopt_views_with_bad_fields_are_located_errors() {
    let (doc, bin) = meshopt_glb();
    assert_eq!(
        from_glb_bytes(&glb(&doc, &bin)).unwrap().triangles.len(),
        40
    );
    let ext = "/bufferViews/0/extensions/EXT_meshopt_compression";
    let cases: [(&str, serde_json::Value, &str); 6] = [
        ("count", json!(1_000_000_000u64), "do not fill the view"),
        ("byteLength", json!(1_000_000), "pass the"),
        (
            "filter",
            json!("OCTAHEDRAL"),
            "unsupported: the OCTAHEDRAL filter",
        ),
        ("mode", json!("STRIPS"), "not ATTRIBUTES"),
        ("byteStride", json!(68), "stride 68"),
        ("buffer", json!(1), "outside the GLB's BIN chunk"),
    ];
    for (field, value, says) in cases {
        let mut bad = doc.clone();
        bad.pointer_mut(ext)
            .unwrap()
            .as_object_mut()
            .unwrap()
            .insert(field.into(), value);
        if field == "byteStride" {
            // a stride the reader does not decode, with a count and view that agree with it
            let count = bad
                .pointer(&format!("{ext}/count"))
                .unwrap()
                .as_u64()
                .unwrap();
            *bad.pointer_mut("/bufferViews/0/byteLength").unwrap() = json!(count * 68);
        }
        let text = from_glb_bytes(&glb(&bad, &bin)).unwrap_err().to_string();
        assert!(text.contains(ext) && text.contains(says), "{field}: {text}");
    }
}

#[test]
fn a_meshopt_view_cannot_claim_gigabytes_from_a_few_bytes() {
    let (mut doc, bin) = meshopt_glb();
    let ext = "/bufferViews/0/extensions/EXT_meshopt_compression";
    // A view of 12 GB decoded from its few hundred coded bytes, consistent otherwise.
    *doc.pointer_mut(&format!("{ext}/count")).unwrap() = json!(1_000_000_000u64);
    *doc.pointer_mut("/bufferViews/0/byteLength").unwrap() = json!(12_000_000_000u64);
    *doc.pointer_mut("/buffers/1/byteLength").unwrap() = json!(13_000_000_000u64);
    let text = from_glb_bytes(&glb(&doc, &bin)).unwrap_err().to_string();
    assert!(
        text.contains(&format!("{ext}/count")) && text.contains("more than the codecs'"),
        "{text}"
    );
}

#[test]
fn damaged_meshopt_streams_give_errors_or_valid_meshes_never_panics() {
    let (doc, bin) = meshopt_glb();
    let mut errors = 0;
    for at in 0..bin.len() {
        for flip in [0x01u8, 0x80, 0xff] {
            let mut bad = bin.clone();
            bad[at] ^= flip;
            match from_glb_bytes(&glb(&doc, &bad)) {
                Ok(m) => assert!(m.validate().is_ok(), "byte {at}: an invalid mesh"),
                Err(_) => errors += 1,
            }
        }
    }
    assert!(errors > 0, "some damage is detected");
}
