//! Property tests: any valid mesh round-trips (corner positions, face colours, face scalars,
//! face normals), whatever the options; hostile bytes never panic and never give an invalid
//! mesh.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use mb_core::{FaceScalar, TriangleMesh};
use mb_gltf::{from_glb_bytes, to_glb_bytes, GlbCompression, GlbOptions, Normals, VertexColors};
use nalgebra::{Point3, Vector3};
use proptest::prelude::*;

/// A random valid mesh: up to 40 vertices in a box `scale` wide around `offset`, up to 60
/// triangles with distinct corners, attributes present or not.
fn mesh_strategy() -> impl Strategy<Value = TriangleMesh> {
    (
        3usize..40,
        1usize..60,
        any::<u8>(),
        0.0..1e6f64,
        0.01..100.0f64,
    )
        .prop_flat_map(|(nv, nt, flags, offset, scale)| {
            (
                proptest::collection::vec((0.0..1.0f64, 0.0..1.0f64, 0.0..1.0f64), nv),
                proptest::collection::vec((0..nv, 0..nv, 0..nv), nt),
                proptest::collection::vec(any::<[u8; 3]>(), nt),
                proptest::collection::vec(-1e3..1e3f32, nt),
            )
                .prop_map(move |(v, t, colors, scalars)| {
                    let mut m = TriangleMesh {
                        vertices: v
                            .into_iter()
                            .map(|(x, y, z)| {
                                Point3::new(offset + x * scale, -offset + y * scale, z * scale)
                            })
                            .collect(),
                        triangles: t
                            .into_iter()
                            .filter(|(a, b, c)| a != b && b != c && a != c)
                            .map(|(a, b, c)| [a as u32, b as u32, c as u32])
                            .collect(),
                        ..TriangleMesh::default()
                    };
                    let n = m.triangles.len();
                    if flags & 1 == 1 {
                        m.face_normals = Some(m.computed_face_normals());
                    }
                    if flags & 2 == 2 {
                        m.face_colors = Some(colors[..n].to_vec());
                    }
                    if flags & 4 == 4 {
                        m.face_scalars.push(FaceScalar {
                            name: "intensity".into(),
                            values: scalars[..n].to_vec(),
                        });
                    }
                    m
                })
        })
}

fn options(k: u8) -> GlbOptions {
    GlbOptions {
        normals: [Normals::Faces, Normals::Smooth, Normals::Off][k as usize % 3],
        colors: if (k / 3).is_multiple_of(2) {
            VertexColors::Faces
        } else {
            VertexColors::Off
        },
        compression: if k >= 6 {
            GlbCompression::Meshopt
        } else {
            GlbCompression::None
        },
        ..GlbOptions::default()
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn any_mesh_round_trips(mesh in mesh_strategy(), k in 0u8..12) {
        let opts = options(k);
        let back = from_glb_bytes(&to_glb_bytes(&mesh, &opts).unwrap()).unwrap();
        prop_assert!(back.validate().is_ok());
        // meshopt is lossless: the compressed file reads as the plain one.
        let plain = GlbOptions { compression: GlbCompression::None, ..opts.clone() };
        // (Compared as text: a NaN scalar equals itself there.)
        let plain_back = from_glb_bytes(&to_glb_bytes(&mesh, &plain).unwrap()).unwrap();
        prop_assert_eq!(format!("{plain_back:?}"), format!("{back:?}"));
        prop_assert_eq!(back.triangle_count(), mesh.triangle_count());
        // f32 positions relative to the bounding-box centre: error below 2^-23 of the size.
        let size = mesh.bounds().map_or(1.0, |b| (b.max - b.min).norm().max(1e-3));
        for t in 0..mesh.triangle_count() {
            for (p, q) in mesh.triangle(t).iter().zip(back.triangle(t).iter()) {
                prop_assert!((p - q).norm() <= size * 1e-6, "{} vs {}", p, q);
            }
        }
        let colors_kept = matches!(opts.colors, VertexColors::Faces) && !mesh.is_empty();
        prop_assert_eq!(
            &back.face_colors,
            &if colors_kept { mesh.face_colors.clone() } else { None }
        );
        if !mesh.is_empty() {
            prop_assert_eq!(&back.face_scalars, &mesh.face_scalars);
        }
        if let (Normals::Faces, Some(given), false) =
            (opts.normals, &mesh.face_normals, mesh.is_empty())
        {
            let got = back.face_normals.as_ref().expect("flat normals come back");
            let computed = mesh.computed_face_normals();
            for ((g, n), c) in got.iter().zip(given).zip(&computed) {
                // A degenerate face's zero normal is written as its computed one or +z.
                let want = if n.norm() > 0.0 { *n } else if c.norm() > 0.0 { *c } else { Vector3::z() };
                prop_assert!((g - want).norm() < 1e-5, "{} vs {}", g, want);
            }
        }
    }

    #[test]
    fn damaged_files_fail_cleanly(
        mesh in mesh_strategy(),
        flips in proptest::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 1..8),
        cut in any::<prop::sample::Index>(),
    ) {
        let glb = to_glb_bytes(&mesh, &GlbOptions::default()).unwrap();
        let mut bad = glb.clone();
        for (at, x) in &flips {
            let i = at.index(bad.len());
            bad[i] ^= x | 1;
        }
        if let Ok(m) = from_glb_bytes(&bad) {
            prop_assert!(m.validate().is_ok());
        }
        let end = cut.index(glb.len());
        prop_assert!(from_glb_bytes(&glb[..end]).is_err());
    }
}
