//! Write → read round trips of synthetic meshes.

use mb_core::{FaceScalar, TriangleMesh};
use mb_gltf::{
    from_glb_bytes, read_glb, to_glb_bytes, write_glb, GlbCompression, GlbOptions, Normals,
    ScalarColors, VertexColors,
};
use nalgebra::{Point3, Vector3};

/// A 3×3 grid of quads (18 triangles) far from the origin, with per-face attributes.
fn grid(offset: Vector3<f64>, attributes: bool) -> TriangleMesh {
    let mut m = TriangleMesh::default();
    for j in 0..4 {
        for i in 0..4 {
            let z = 0.1 * f64::from(i * j);
            m.vertices
                .push(Point3::new(f64::from(i) * 0.25, f64::from(j) * 0.25, z) + offset);
        }
    }
    for j in 0..3u32 {
        for i in 0..3u32 {
            let a = j * 4 + i;
            m.triangles.push([a, a + 1, a + 5]);
            m.triangles.push([a, a + 5, a + 4]);
        }
    }
    if attributes {
        let n = m.triangles.len();
        m.face_normals = Some(m.computed_face_normals());
        m.face_colors = Some((0..n).map(|t| [t as u8 * 13, 255 - t as u8, 7]).collect());
        m.face_scalars = vec![
            FaceScalar {
                name: "planarity".into(),
                values: (0..n).map(|t| t as f32 / 17.0).collect(),
            },
            FaceScalar {
                name: "plane_source".into(),
                values: (0..n).map(|t| (t % 3) as f32).collect(),
            },
        ];
    }
    m
}

/// Same triangles (as corner positions within `tol`) and the same per-face attributes.
fn assert_same(a: &TriangleMesh, b: &TriangleMesh, tol: f64) {
    assert_eq!(a.triangle_count(), b.triangle_count());
    for t in 0..a.triangle_count() {
        for (p, q) in a.triangle(t).iter().zip(b.triangle(t).iter()) {
            assert!((p - q).norm() <= tol, "triangle {t}: {p} vs {q}");
        }
    }
    match (&a.face_normals, &b.face_normals) {
        (Some(x), Some(y)) => {
            for (n, m) in x.iter().zip(y) {
                assert!((n - m).norm() < 1e-6, "{n} vs {m}");
            }
        }
        (None, _) => {}
        (Some(_), None) => panic!("normals lost"),
    }
    assert_eq!(a.face_colors, b.face_colors);
    assert_eq!(a.face_scalars, b.face_scalars);
}

#[test]
fn attributes_and_georeferenced_positions_round_trip() {
    let mesh = grid(Vector3::new(512_345.678, 5_432_109.876, 321.5), true);
    let glb = to_glb_bytes(&mesh, &GlbOptions::default()).unwrap();
    let back = from_glb_bytes(&glb).unwrap();
    // Positions are f32 relative to the bounding-box centre (under a metre away here).
    assert_same(&mesh, &back, 1e-6);
    // Face-split vertices: the grid's faces all differ (colour), so 3 per triangle.
    assert_eq!(back.vertex_count(), 3 * mesh.triangle_count());
    let text = String::from_utf8_lossy(&glb);
    assert!(text.contains("\"generator\":\"meshbench"));
    assert!(text.contains("_PLANARITY") && text.contains("_PLANE_SOURCE"));
    assert!(text.contains("\"componentType\":5125"));
}

#[test]
fn a_mesh_without_face_attributes_shares_vertices_with_smooth_normals() {
    let mesh = grid(Vector3::zeros(), false);
    let back = from_glb_bytes(&to_glb_bytes(&mesh, &GlbOptions::default()).unwrap()).unwrap();
    assert_same(&mesh, &back, 1e-6);
    assert_eq!(back.vertex_count(), mesh.vertex_count());
    // Smooth normals differ between a face's corners: no face normals come back.
    assert!(back.face_normals.is_none());
    // Smooth normals and shared vertices also on request for a mesh with face normals,
    // colours still exact.
    let mut coloured = grid(Vector3::zeros(), false);
    coloured.face_normals = Some(coloured.computed_face_normals());
    coloured.face_colors = Some(vec![[10, 20, 30]; coloured.triangle_count()]);
    let opts = GlbOptions {
        normals: Normals::Smooth,
        ..GlbOptions::default()
    };
    let back = from_glb_bytes(&to_glb_bytes(&coloured, &opts).unwrap()).unwrap();
    assert_eq!(back.vertex_count(), coloured.vertex_count());
    assert_eq!(back.face_colors, coloured.face_colors);
}

#[test]
fn shared_vertices_with_equal_face_attributes_are_not_split() {
    // Two coplanar triangles with one colour: 4 vertices stay 4.
    let mesh = TriangleMesh {
        vertices: vec![
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(1.0, 1.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
        ],
        triangles: vec![[0, 1, 2], [0, 2, 3]],
        face_normals: Some(vec![Vector3::z(); 2]),
        face_colors: Some(vec![[1, 2, 3]; 2]),
        face_scalars: vec![],
    };
    let back = from_glb_bytes(&to_glb_bytes(&mesh, &GlbOptions::default()).unwrap()).unwrap();
    assert_eq!(back.vertex_count(), 4);
    assert_same(&mesh, &back, 1e-6);
}

#[test]
fn explicit_origin_and_georeference_offset_move_the_node() {
    let mesh = grid(Vector3::zeros(), true);
    let opts = GlbOptions {
        origin: Some(Point3::new(0.5, 0.5, 0.0)),
        georef_offset: Vector3::new(1000.0, 2000.0, 3.0),
        ..GlbOptions::default()
    };
    let back = from_glb_bytes(&to_glb_bytes(&mesh, &opts).unwrap()).unwrap();
    let shifted = TriangleMesh {
        vertices: mesh
            .vertices
            .iter()
            .map(|p| p + opts.georef_offset)
            .collect(),
        ..mesh.clone()
    };
    assert_same(&shifted, &back, 1e-6);
}

#[test]
fn empty_mesh_and_file_round_trip() {
    let empty = TriangleMesh::default();
    let glb = to_glb_bytes(&empty, &GlbOptions::default()).unwrap();
    assert!(from_glb_bytes(&glb).unwrap().is_empty());
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("grid.glb");
    let mesh = grid(Vector3::zeros(), true);
    let n = write_glb(&path, &mesh, &GlbOptions::default()).unwrap();
    assert_eq!(n, std::fs::metadata(&path).unwrap().len());
    assert_same(&mesh, &read_glb(&path).unwrap(), 1e-6);
    // An invalid mesh is refused before the file is touched.
    let mut bad = mesh;
    bad.triangles[0][0] = 99;
    let e = write_glb(&dir.path().join("bad.glb"), &bad, &GlbOptions::default()).unwrap_err();
    assert!(e.to_string().contains("vertex 99"), "{e}");
    assert!(!dir.path().join("bad.glb").exists());
}

#[test]
fn colour_options_smooth_scalar_and_off() {
    // Two triangles sharing an edge, red and blue, the second twice as large.
    let mesh = TriangleMesh {
        vertices: vec![
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
            Point3::new(2.0, 2.0, 0.0),
        ],
        triangles: vec![[0, 1, 2], [1, 3, 2]],
        face_normals: Some(vec![Vector3::z(); 2]),
        face_colors: Some(vec![[255, 0, 0], [0, 0, 255]]),
        face_scalars: vec![FaceScalar {
            name: "planarity".into(),
            values: vec![0.25, 0.75],
        }],
    };
    let read_from = |mesh: &TriangleMesh, colors| {
        let opts = GlbOptions {
            colors,
            ..GlbOptions::default()
        };
        from_glb_bytes(&to_glb_bytes(mesh, &opts).unwrap()).unwrap()
    };
    let read = |colors| read_from(&mesh, colors);
    // Smooth (without the scalar, which would split the vertices): 4 shared vertices; the
    // shared corners mix red and blue by area (1 : 3 in linear light), so each face comes back
    // between the two.
    let mut plain = mesh.clone();
    plain.face_scalars.clear();
    let smooth = read_from(&plain, VertexColors::SmoothFaces);
    assert_eq!(smooth.vertex_count(), 4);
    // Corners 1 and 2: (1 red + 3 blue) / 4; corner 0 red, corner 3 blue. Face means in
    // linear light (0.5, 0, 0.5) and (1/6, 0, 5/6), as sRGB bytes:
    assert_eq!(
        smooth.face_colors.unwrap(),
        vec![[188, 0, 188], [113, 0, 235]]
    );
    // Scalar: the colour map at 0 and 1 of the value range, exact per face.
    let scalar = read(VertexColors::Scalar(ScalarColors {
        name: "planarity".into(),
        range: None,
        colormap: |t| [(t * 255.0).round() as u8, 7, 9],
    }));
    assert_eq!(scalar.face_colors.unwrap(), vec![[0, 7, 9], [255, 7, 9]]);
    let fixed = read(VertexColors::Scalar(ScalarColors {
        name: "planarity".into(),
        range: Some((0.0, 1.0)),
        colormap: |t| [(t * 100.0).round() as u8, 0, 0],
    }));
    assert_eq!(fixed.face_colors.unwrap(), vec![[25, 0, 0], [75, 0, 0]]);
    // Off: no COLOR_0, and without normals no NORMAL either.
    assert!(read(VertexColors::Off).face_colors.is_none());
    let bare = GlbOptions {
        colors: VertexColors::Off,
        normals: Normals::Off,
        ..GlbOptions::default()
    };
    let glb = to_glb_bytes(&mesh, &bare).unwrap();
    let text = String::from_utf8_lossy(&glb);
    assert!(!text.contains("NORMAL") && !text.contains("COLOR_0"));
    assert!(from_glb_bytes(&glb).unwrap().face_normals.is_none());
    // A missing scalar is named with the ones there are.
    let e = to_glb_bytes(
        &mesh,
        &GlbOptions {
            colors: VertexColors::Scalar(ScalarColors {
                name: "height".into(),
                range: None,
                colormap: |_| [0; 3],
            }),
            ..GlbOptions::default()
        },
    )
    .unwrap_err();
    assert!(
        e.to_string().contains("`height`") && e.to_string().contains("planarity"),
        "{e}"
    );
}

/// A `n`×`n` grid of quads with colours, like a scan's surface.
fn big_grid(n: u32) -> TriangleMesh {
    let mut m = TriangleMesh::default();
    for j in 0..=n {
        for i in 0..=n {
            let (x, y) = (f64::from(i) * 0.05, f64::from(j) * 0.05);
            m.vertices.push(
                Point3::new(x, y, 0.2 * (3.0 * x).sin() * y) + Vector3::new(100.0, 200.0, 0.0),
            );
        }
    }
    for j in 0..n {
        for i in 0..n {
            let a = j * (n + 1) + i;
            m.triangles.push([a, a + 1, a + n + 2]);
            m.triangles.push([a, a + n + 2, a + n + 1]);
        }
    }
    let t = m.triangles.len();
    m.face_normals = Some(m.computed_face_normals());
    m.face_colors = Some(
        (0..t)
            .map(|k| [(k / 64) as u8, 90, (k % 7) as u8 * 30])
            .collect(),
    );
    m
}

#[test]
fn meshopt_compression_is_lossless_and_smaller() {
    let mesh = big_grid(60);
    let plain = to_glb_bytes(&mesh, &GlbOptions::default()).unwrap();
    let options = GlbOptions {
        compression: GlbCompression::Meshopt,
        ..GlbOptions::default()
    };
    let packed = to_glb_bytes(&mesh, &options).unwrap();
    assert!(
        packed.len() * 2 < plain.len(),
        "{} bytes against {}",
        packed.len(),
        plain.len()
    );
    let text = String::from_utf8_lossy(&packed[..packed.len().min(4096)]).into_owned();
    assert!(
        text.contains("\"extensionsRequired\":[\"EXT_meshopt_compression\"]"),
        "{text}"
    );
    assert!(text.contains("\"fallback\":true") && text.contains("\"mode\":\"INDICES\""));
    // Bit for bit the plain file's mesh.
    let (a, b) = (
        from_glb_bytes(&plain).unwrap(),
        from_glb_bytes(&packed).unwrap(),
    );
    assert_eq!(a, b);
    assert_same(&mesh, &b, 1e-5);
    // And through a file.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("m.glb");
    write_glb(&path, &mesh, &options).unwrap();
    assert_eq!(read_glb(&path).unwrap(), a);
}
