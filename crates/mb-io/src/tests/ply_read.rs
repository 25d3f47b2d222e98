//! PLY clouds and meshes: round trips, peers' files, bad headers, huge claims, truncation.

use std::time::{Duration, Instant};

use mb_core::{FaceScalar, PointCloud, TriangleMesh};
use nalgebra::{Point3, Vector3};

use super::*;

// ---------------------------------------------------------------------------------------------
// PLY
// ---------------------------------------------------------------------------------------------

pub(crate) fn attr_cloud(n: usize) -> PointCloud {
    let mut rng = mb_core::synth::SplitMix64::new(3);
    let positions: Vec<Point3<f64>> = (0..n)
        .map(|_| {
            Point3::new(
                (rng.uniform() * 100.0) as f32 as f64,
                (rng.uniform() * 10.0 - 5.0) as f32 as f64,
                (rng.uniform() * 3.0) as f32 as f64,
            )
        })
        .collect();
    PointCloud {
        intensity: Some((0..n).map(|i| i as f32 * 0.5).collect()),
        temperature: Some((0..n).map(|i| 20.0 + i as f32 * 0.01).collect()),
        color: Some((0..n).map(|i| [i as u8, (i * 7) as u8, 255]).collect()),
        normals: Some(
            (0..n)
                .map(|i| Vector3::new(0.0, (i as f32).sin(), (i as f32).cos()))
                .collect(),
        ),
        positions,
    }
}

#[test]
fn ply_cloud_round_trip_binary_and_ascii_with_georef() {
    let d = tmp();
    let cloud = attr_cloud(500);
    for binary in [true, false] {
        let p = d.path().join(if binary { "b.ply" } else { "a.ply" });
        let opts = WriteOptions {
            georef_offset: Vector3::new(500_000.0, 5_000_000.0, 12.5),
        };
        let bytes = write_cloud_ply_with(&p, &cloud, binary, &opts).unwrap();
        assert_eq!(bytes, std::fs::metadata(&p).unwrap().len());
        let l = read(&p).unwrap();
        assert_eq!(
            l.format,
            if binary {
                "ply binary_little_endian"
            } else {
                "ply ascii"
            }
        );
        assert_eq!(l.ensemble.georef_offset, opts.georef_offset);
        let back = &l.ensemble.scans[0].cloud;
        assert_eq!(back, &cloud, "binary={binary}");
    }
    // Plain write: no georef comment.
    let p = d.path().join("plain.ply");
    write_cloud_ply(
        &p,
        &PointCloud::from_positions(vec![Point3::new(1.0, 2.0, 3.0)]),
        true,
    )
    .unwrap();
    let text = String::from_utf8_lossy(&std::fs::read(&p).unwrap()).into_owned();
    assert!(!text.contains("georef"));
    assert_eq!(read(&p).unwrap().ensemble.georef_offset, Vector3::zeros());
}

/// A PLY with big-endian doubles, an element before the vertices, extra properties of every
/// kind (including a list in the vertex element) and float colours.
pub(crate) fn big_endian_ply() -> Vec<u8> {
    let mut b = b"ply\r\nformat binary_big_endian 1.0\r\ncomment made by hand\r\nobj_info x\r\n\
element camera 1\r\nproperty float view_x\r\nproperty list uchar int junk\r\n\
element vertex 2\r\nproperty double x\r\nproperty double y\r\nproperty double z\r\n\
property list ushort float extra\r\nproperty float scalar_intensity\r\nproperty float red\r\n\
property float green\r\nproperty float blue\r\nproperty short weird\r\n\
element face 0\r\nproperty list uchar uint vertex_indices\r\nend_header\r\n"
        .to_vec();
    // camera: view_x, list of 2 ints
    b.extend_from_slice(&1.5f32.to_be_bytes());
    b.push(2);
    b.extend_from_slice(&7i32.to_be_bytes());
    b.extend_from_slice(&8i32.to_be_bytes());
    for (i, (x, y, z)) in [(1.0f64, 2.0f64, 3.0f64), (-4.5, 5.25, 1e-3)]
        .into_iter()
        .enumerate()
    {
        for c in [x, y, z] {
            b.extend_from_slice(&c.to_be_bytes());
        }
        b.extend_from_slice(&(i as u16 + 1).to_be_bytes());
        for k in 0..=i {
            b.extend_from_slice(&(k as f32).to_be_bytes());
        }
        b.extend_from_slice(&(10.0f32 + i as f32).to_be_bytes());
        for c in [1.0f32, 0.5, 0.0] {
            b.extend_from_slice(&c.to_be_bytes());
        }
        b.extend_from_slice(&(-3i16).to_be_bytes());
    }
    b
}

#[test]
fn ply_big_endian_doubles_extra_properties() {
    let d = tmp();
    let p = write(d.path(), "be.ply", big_endian_ply());
    let l = read(&p).unwrap();
    assert_eq!(l.format, "ply binary_big_endian");
    let c = &l.ensemble.scans[0].cloud;
    assert_eq!(
        c.positions,
        vec![Point3::new(1.0, 2.0, 3.0), Point3::new(-4.5, 5.25, 1e-3)]
    );
    assert_eq!(c.intensity, Some(vec![10.0, 11.0]));
    assert_eq!(c.color, Some(vec![[255, 128, 0], [255, 128, 0]]));
    assert_eq!(c.normals, None);
    assert_eq!(l.ensemble.scans[0].name, "be");
    // Truncating the body anywhere is a located error, never a panic.
    let full = big_endian_ply();
    let hdr_len = parse_header_len(&full);
    for cut in hdr_len..full.len() {
        let p = write(d.path(), "cut.ply", &full[..cut]);
        let e = err(&p);
        assert!(
            e.contains("truncated at byte") || e.contains("header claims"),
            "{cut}: {e}"
        );
    }
}

pub(crate) fn parse_header_len(b: &[u8]) -> usize {
    let pat = b"end_header";
    let i = b.windows(pat.len()).position(|w| w == pat).unwrap();
    b[i..].iter().position(|&c| c == b'\n').unwrap() + i + 1
}

pub(crate) fn sample_mesh() -> TriangleMesh {
    let vertices = vec![
        Point3::new(0.0, 0.0, 0.0),
        Point3::new(1.0, 0.0, 0.0),
        Point3::new(1.0, 1.0, 0.0),
        Point3::new(0.0, 1.0, 0.25),
    ];
    let mut m = TriangleMesh {
        vertices,
        triangles: vec![[0, 1, 2], [0, 2, 3]],
        face_colors: Some(vec![[255, 0, 0], [1, 2, 3]]),
        face_scalars: vec![
            FaceScalar {
                name: "planarity".into(),
                values: vec![0.9, 0.125],
            },
            FaceScalar {
                name: "temperature".into(),
                values: vec![21.5, -3.0],
            },
        ],
        ..TriangleMesh::default()
    };
    m.face_normals = Some(m.computed_face_normals());
    m
}

#[test]
fn ply_mesh_round_trip_binary_and_ascii() {
    let d = tmp();
    let m = sample_mesh();
    for f in [MeshFormat::PlyBinary, MeshFormat::PlyAscii] {
        let p = d.path().join(format!("{f:?}.ply"));
        let n = write_mesh(&p, &m, f).unwrap();
        assert_eq!(n, std::fs::metadata(&p).unwrap().len());
        let back = read_mesh_ply(&p).unwrap();
        assert_eq!(back, m, "{f:?}");
        // The same file read as a cloud gives the vertices.
        let l = read(&p).unwrap();
        assert_eq!(l.ensemble.scans[0].cloud.positions, m.vertices);
    }
    // Binary layout: header + 4 × 12 + 2 × (1 + 12 + 12 + 3 + 8).
    let p = d.path().join("PlyBinary.ply");
    let bytes = std::fs::read(&p).unwrap();
    assert_eq!(bytes.len() - parse_header_len(&bytes), 4 * 12 + 2 * 36);
    let text = String::from_utf8_lossy(&bytes[..parse_header_len(&bytes)]).into_owned();
    assert!(
        text.contains("property list uchar int vertex_indices"),
        "{text}"
    );
    assert!(text.contains("property float planarity\nproperty float temperature\n"));
    // A bare mesh has just the two elements.
    let bare = TriangleMesh {
        vertices: m.vertices.clone(),
        triangles: m.triangles.clone(),
        ..TriangleMesh::default()
    };
    write_mesh(&p, &bare, MeshFormat::PlyBinary).unwrap();
    assert_eq!(read_mesh_ply(&p).unwrap(), bare);
    // Georef comment.
    let opts = WriteOptions {
        georef_offset: Vector3::new(1.0, 2.0, 3.0),
    };
    write_mesh_with(&p, &bare, MeshFormat::PlyBinary, &opts).unwrap();
    let head = std::fs::read(&p).unwrap();
    assert!(String::from_utf8_lossy(&head).contains("comment georef_offset 1 2 3\n"));
}

#[test]
fn ply_reads_peer_meshes() {
    // PCL/VTK style: double vertices, `uint` indices with `uchar` counts, a quad, plus an
    // Open3D-style `vertex_index` with int counts, little endian.
    let d = tmp();
    let mut b = b"ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty double x\n\
property double y\nproperty double z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n\
element face 2\nproperty list uchar uint vertex_indices\nelement edge 1\nproperty int a\nend_header\n"
        .to_vec();
    for (x, y) in [(0.0f64, 0.0f64), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        for c in [x, y, 0.5] {
            b.extend_from_slice(&c.to_le_bytes());
        }
        b.extend_from_slice(&[1, 2, 3]);
    }
    b.push(4);
    for i in [0u32, 1, 2, 3] {
        b.extend_from_slice(&i.to_le_bytes());
    }
    b.push(3);
    for i in [0u32, 2, 1] {
        b.extend_from_slice(&i.to_le_bytes());
    }
    b.extend_from_slice(&9i32.to_le_bytes());
    let p = write(d.path(), "pcl.ply", &b);
    let m = read_mesh_ply(&p).unwrap();
    assert_eq!(m.vertices.len(), 4);
    assert_eq!(m.vertices[2], Point3::new(1.0, 1.0, 0.5));
    assert_eq!(m.triangles, vec![[0, 1, 2], [0, 2, 3], [0, 2, 1]]);
    assert!(m.validate().is_ok());

    let text = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
property float z\nelement face 1\nproperty list int int vertex_index\nproperty float quality\n\
end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 0.75\n";
    let p = write(d.path(), "o3d.ply", text);
    let m = read_mesh_ply(&p).unwrap();
    assert_eq!(m.triangles, vec![[0, 1, 2]]);
    assert_eq!(m.face_scalar("quality"), Some(&[0.75f32][..]));
    // An index out of range is located.
    let p = write(d.path(), "bad.ply", text.replace("3 0 1 2", "3 0 1 7"));
    let e = read_mesh_ply(&p).unwrap_err().to_string();
    assert!(
        e.contains("bad.ply line 14") && e.contains("face 0 refers to vertex 7"),
        "{e}"
    );
}

#[test]
fn ply_bad_headers() {
    let d = tmp();
    let cases: &[(&str, &[u8], &str)] = &[
        ("magic.ply", b"plx\nformat ascii 1.0\n", "magic.ply line 1: bad magic"),
        (
            "fmt.ply",
            b"ply\nformat binary_middle_endian 1.0\nend_header\n",
            "fmt.ply line 2: unknown format line 'format binary_middle_endian 1.0'",
        ),
        (
            "type.ply",
            b"ply\nformat ascii 1.0\nelement vertex 1\nproperty flot x\nend_header\n",
            "type.ply line 4: bad property type 'flot'",
        ),
        (
            "end.ply",
            b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n",
            "end.ply line 4: missing end_header",
        ),
        (
            "count.ply",
            b"ply\nformat ascii 1.0\nelement vertex many\nend_header\n",
            "count.ply line 3: element 'vertex' count 'many'",
        ),
        (
            "novert.ply",
            b"ply\nformat ascii 1.0\nelement face 0\nend_header\n",
            "no 'element vertex'",
        ),
        (
            "noz.ply",
            b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n",
            "no scalar property 'z'",
        ),
    ];
    for (name, bytes, want) in cases {
        let p = write(d.path(), name, bytes);
        let e = err(&p);
        assert!(e.contains(want), "{name}: {e}");
    }
}

#[test]
fn ply_huge_claim_fails_fast_without_allocating() {
    let d = tmp();
    let mut b = b"ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\n\
property float x\nproperty float y\nproperty float z\nend_header\n"
        .to_vec();
    let hdr = b.len();
    b.extend(std::iter::repeat_n(0u8, 3456));
    let p = write(d.path(), "cloud.ply", &b);
    let t = Instant::now();
    let e = err(&p);
    assert!(t.elapsed() < Duration::from_secs(2));
    assert_eq!(
        e,
        format!(
            "{}: header claims 1000000000000 vertices (element 'vertex') of 12 bytes but only \
             3456 bytes follow the header at byte {hdr}",
            p.display()
        )
    );
    // Same for meshes, faces and ascii bodies.
    let e = read_mesh_ply(&p).unwrap_err().to_string();
    assert!(e.contains("header claims 1000000000000 vertices"), "{e}");
    let text = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
property float z\nelement face 1000000000000\nproperty list uchar int vertex_indices\n\
end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    let p = write(d.path(), "faces.ply", text);
    let t = Instant::now();
    let e = read_mesh_ply(&p).unwrap_err().to_string();
    assert!(t.elapsed() < Duration::from_secs(2));
    assert!(e.contains("header claims 1000000000000 faces"), "{e}");
    let p = write(
        d.path(),
        "ascii.ply",
        text.replace("vertex 3", "vertex 1000000000000"),
    );
    assert!(err(&p).contains("header claims 1000000000000 vertices"));
}

#[test]
fn ply_truncated_and_bad_values() {
    let d = tmp();
    let p = d.path().join("m.ply");
    write_mesh(&p, &sample_mesh(), MeshFormat::PlyBinary).unwrap();
    let full = std::fs::read(&p).unwrap();
    let p2 = write(d.path(), "t.ply", &full[..full.len() - 5]);
    let e = read_mesh_ply(&p2).unwrap_err().to_string();
    assert!(
        e.contains("t.ply: truncated at byte") && e.contains("element 'face' record 1"),
        "{e}"
    );

    let text = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n\
property float z\nend_header\n0 0 0\n1 zz 0\n";
    let p = write(d.path(), "nn.ply", text);
    assert!(err(&p).ends_with("nn.ply line 9: field 2 'zz' is not a number"));
    let p = write(
        d.path(),
        "short.ply",
        text.replace("0 0 0\n1 zz 0", "0.0 0.0 0.0\n1.5 2.5"),
    );
    let e = err(&p);
    assert!(
        e.contains("short.ply line 9") && e.contains("field 3 (z) is missing"),
        "{e}"
    );
    // Non-finite vertices: dropped and counted, strict names the vertex.
    let p = write(d.path(), "nan.ply", text.replace("1 zz 0", "1 nan 0"));
    let l = read(&p).unwrap();
    assert_eq!((l.ensemble.point_count(), l.dropped_nonfinite), (1, 1));
    let strict = ReadOptions {
        strict_nonfinite: true,
        ..ReadOptions::default()
    };
    let e = read_input(&p, &strict).unwrap_err().to_string();
    assert!(e.contains("nan.ply vertex 1: non-finite"), "{e}");
    // Empty cloud.
    let p = write(
        d.path(),
        "empty.ply",
        "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nend_header\n",
    );
    assert!(err(&p).ends_with("empty.ply: empty cloud: no points"));
    let p = write(
        d.path(),
        "allnan.ply",
        text.replace("0 0 0\n1 zz 0", "nan 0 0\n1 inf 0"),
    );
    assert!(err(&p).contains("empty cloud: no points (2 non-finite points were dropped)"));
}

/// Little-endian float x, y, z with an unused property between them (the reader's bulk path):
/// the values as written, a non-finite vertex dropped and counted, or named under strict.
#[test]
fn ply_float_xyz_records_with_a_skipped_property() {
    let d = tmp();
    let verts: [[f32; 4]; 3] = [
        [1.5, -2.25, 3.0, 9.0],
        [f32::NAN, 0.0, 1.0, 9.0],
        [1e7, 0.125, -4.5, 9.0],
    ];
    let mut b = b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n\
property float y\nproperty float quality\nproperty float z\nend_header\n"
        .to_vec();
    for v in &verts {
        for i in [0, 1, 3, 2] {
            b.extend_from_slice(&v[i].to_le_bytes());
        }
    }
    let p = write(d.path(), "f.ply", &b);
    let l = read(&p).unwrap();
    assert_eq!(l.dropped_nonfinite, 1);
    let pts: Vec<Point3<f64>> = l
        .ensemble
        .scans
        .iter()
        .flat_map(|s| s.cloud.positions.clone())
        .collect();
    assert_eq!(pts.len(), 2);
    assert_eq!(pts[0], Point3::new(1.5, -2.25, 3.0));
    assert_eq!(pts[1], Point3::new(1e7, 0.125, -4.5));
    let strict = ReadOptions {
        strict_nonfinite: true,
        ..ReadOptions::default()
    };
    let e = read_input(&p, &strict).unwrap_err().to_string();
    assert!(e.contains("f.ply vertex 1: non-finite"), "{e}");
}
