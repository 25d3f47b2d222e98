//! OBJ, mesh formats, atomic writes, format detection, the local-origin shift.

use std::path::Path;

use nalgebra::{Point3, Vector3};

use super::ply_read::sample_mesh;
use super::*;

// ---------------------------------------------------------------------------------------------
// OBJ
// ---------------------------------------------------------------------------------------------

type ObjParts = (Vec<Point3<f64>>, Vec<Vector3<f32>>, Vec<([u32; 3], usize)>);

/// Test-only OBJ parser: `v`, `vn`, `f a//n`.
fn parse_obj(text: &str) -> ObjParts {
    let (mut v, mut vn, mut f) = (Vec::new(), Vec::new(), Vec::new());
    for line in text.lines() {
        let t: Vec<&str> = line.split_whitespace().collect();
        match t.first() {
            Some(&"v") => v.push(Point3::new(
                t[1].parse().unwrap(),
                t[2].parse().unwrap(),
                t[3].parse().unwrap(),
            )),
            Some(&"vn") => vn.push(Vector3::new(
                t[1].parse().unwrap(),
                t[2].parse().unwrap(),
                t[3].parse().unwrap(),
            )),
            Some(&"f") => {
                let parts: Vec<(u32, usize)> = t[1..]
                    .iter()
                    .map(|s| {
                        let (a, n) = s.split_once("//").unwrap();
                        (
                            a.parse::<u32>().unwrap() - 1,
                            n.parse::<usize>().unwrap() - 1,
                        )
                    })
                    .collect();
                assert!(parts.iter().all(|p| p.1 == parts[0].1));
                f.push(([parts[0].0, parts[1].0, parts[2].0], parts[0].1));
            }
            _ => {}
        }
    }
    (v, vn, f)
}

#[test]
fn obj_round_trip() {
    let d = tmp();
    let mut m = sample_mesh();
    m.vertices[3] = Point3::new(0.1, 1.0 / 3.0, 1e-7);
    m.face_normals = Some(m.computed_face_normals());
    let p = d.path().join("m.obj");
    assert_eq!(MeshFormat::from_path(&p).unwrap(), MeshFormat::Obj);
    let opts = WriteOptions {
        georef_offset: Vector3::new(5.0, 0.0, 0.0),
    };
    write_mesh_with(&p, &m, MeshFormat::Obj, &opts).unwrap();
    let text = std::fs::read_to_string(&p).unwrap();
    assert!(text.contains("# georef_offset 5 0 0"));
    let (v, vn, f) = parse_obj(&text);
    assert_eq!(v, m.vertices, "f64 positions round-trip exactly");
    assert_eq!(vn, m.face_normals.clone().unwrap());
    assert_eq!(
        f.iter().map(|x| x.0).collect::<Vec<_>>(),
        m.triangles,
        "faces"
    );
    assert_eq!(f.iter().map(|x| x.1).collect::<Vec<_>>(), vec![0, 1]);
    // Without stored normals, they are computed from the winding.
    m.face_normals = None;
    write_mesh(&p, &m, MeshFormat::Obj).unwrap();
    let (_, vn, _) = parse_obj(&std::fs::read_to_string(&p).unwrap());
    assert_eq!(vn, m.computed_face_normals());
}

#[test]
fn mesh_format_from_path_and_invalid_meshes() {
    assert_eq!(
        MeshFormat::from_path(Path::new("a/B.PLY")).unwrap(),
        MeshFormat::PlyBinary
    );
    let e = MeshFormat::from_path(Path::new("x.stl"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("x.stl: unknown format") && e.contains("'.stl'"),
        "{e}"
    );
    let d = tmp();
    let p = d.path().join("bad.ply");
    let mut m = sample_mesh();
    m.triangles[1][2] = 99;
    let e = write_mesh(&p, &m, MeshFormat::PlyBinary)
        .unwrap_err()
        .to_string();
    assert!(e.contains("triangle 1 refers to vertex 99"), "{e}");
    assert!(!p.exists());
    let mut m = sample_mesh();
    m.face_scalars[0].values.pop();
    let e = write_mesh(&p, &m, MeshFormat::Obj).unwrap_err().to_string();
    assert!(
        e.contains("'planarity' has 1 values for 2 triangles"),
        "{e}"
    );
}

// ---------------------------------------------------------------------------------------------
// Atomic writes
// ---------------------------------------------------------------------------------------------

#[test]
fn atomic_write_leaves_target_untouched_on_error() {
    let d = tmp();
    let p = write(d.path(), "out.ply", "old contents");
    let e = atomic_write(&p, |w| {
        use std::io::Write;
        w.write_all(&[0u8; 100_000])?;
        Err(std::io::Error::other("disk on fire"))
    })
    .unwrap_err();
    assert!(
        e.to_string()
            .contains("out.ply: cannot write: disk on fire"),
        "{e}"
    );
    assert_eq!(std::fs::read_to_string(&p).unwrap(), "old contents");
    let entries: Vec<_> = std::fs::read_dir(d.path()).unwrap().collect();
    assert_eq!(entries.len(), 1, "temporary file removed");
    // Success replaces and keeps the old permissions.
    let n = atomic_write(&p, |w| {
        use std::io::Write;
        w.write_all(b"new")
    })
    .unwrap();
    assert_eq!(n, 3);
    assert_eq!(std::fs::read_to_string(&p).unwrap(), "new");
    // A folder that does not exist is a write error naming the path.
    let e = write_mesh(
        &d.path().join("no/such/dir/m.ply"),
        &sample_mesh(),
        MeshFormat::PlyBinary,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("m.ply: cannot write"), "{e}");
}

// ---------------------------------------------------------------------------------------------
// Detection
// ---------------------------------------------------------------------------------------------

#[test]
fn detect_by_extension_contents_and_folder() {
    let d = tmp();
    let p = write(d.path(), "noext", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n");
    assert_eq!(detect_format(&p).unwrap(), InputFormat::Ply);
    assert_eq!(read(&p).unwrap().ensemble.point_count(), 1);
    let p = write(d.path(), "cloud.bin", "# .PCD v0.7\n");
    assert_eq!(detect_format(&p).unwrap(), InputFormat::Pcd);
    let p = write(d.path(), "cloud.dat", [0u8, 1, 2, 3]);
    let e = err(&p);
    assert!(
        e.contains("cloud.dat: unknown format: extension '.dat' is not known"),
        "{e}"
    );
    let e = detect_format(&d.path().join("nope.ply"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("nope.ply: cannot read"), "{e}");
    let sub = d.path().join("empty_dir");
    std::fs::create_dir(&sub).unwrap();
    let e = err(&sub);
    assert!(
        e.contains("empty_dir: unknown format: the folder holds no scanNNN.3d files"),
        "{e}"
    );
    assert_eq!(InputFormat::from_name("LAZ"), Some(InputFormat::Las));
    assert_eq!(InputFormat::Dtk.to_string(), "3dtk");
    // Forcing a format overrides the extension.
    let p = write(d.path(), "points.dat", "1 2 3\n");
    let opts = ReadOptions {
        format: Some(InputFormat::Xyz),
        ..ReadOptions::default()
    };
    assert_eq!(read_input(&p, &opts).unwrap().ensemble.point_count(), 1);
}

#[test]
fn shift_keeps_local_data_untouched() {
    let mut e = mb_core::synth::ensemble(vec![Point3::new(1.0, 2.0, 3.0)], None);
    assert_eq!(shift_to_local_origin(&mut e), None);
    assert_eq!(e.georef_offset, Vector3::zeros());
}
