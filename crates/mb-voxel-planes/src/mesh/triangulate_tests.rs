//! Tests of the two triangulation paths against a plain fan.
#![allow(clippy::unwrap_used)]

use mb_core::synth::SplitMix64;
use mb_core::TriangleMesh;
use nalgebra::Point3;

use crate::key::VoxelKey;
use crate::mesh::cut_tests::cut_unit_cube;
use crate::mesh::polygon::NO_POLYGON;
use crate::mesh::triangulate::{polygons_to_mesh, FaceScalars};

/// Both triangulation paths (the parallel slices on several threads, the appending
/// builder on one) against a plain fan.
#[test]
fn parallel_triangulation_matches_serial_fan() {
    let mut rng = SplitMix64::new(3);
    let mut polys = Vec::new();
    for i in 0..20000 {
        let c = [rng.uniform(), rng.uniform(), rng.uniform()];
        let v = rng.unit_vector();
        let (pts, len) = cut_unit_cube(c, [v.x, v.y, v.z]);
        let mut p = NO_POLYGON;
        p.key = VoxelKey::new(i, 0, 0);
        p.len = len as u8;
        for (dst, src) in p.vertices_in_world.iter_mut().zip(&pts[..len]) {
            *dst = Point3::new(src[0] + i as f64, src[1], src[2]);
        }
        p.normal = v;
        p.planarity = rng.uniform() as f32;
        p.intensity = (i % 3 != 0).then_some(i as f32);
        if len >= 3 {
            polys.push(p);
        }
    }
    let on = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| {
                polygons_to_mesh(
                    &polys,
                    FaceScalars {
                        intensity: true,
                        ..FaceScalars::default()
                    },
                )
            })
    };
    for threads in [1, 3] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let empty = pool.install(|| {
            polygons_to_mesh(
                &[],
                FaceScalars {
                    intensity: true,
                    temperature: true,
                    source: true,
                },
            )
        });
        assert!(empty.vertices.is_empty() && empty.triangles.is_empty());
        let names: Vec<&str> = empty.face_scalars.iter().map(|s| s.name.as_str()).collect();
        assert_eq!(
            names,
            ["planarity", "intensity", "temperature", "plane_source"]
        );
    }
    let (m, one) = (on(3), on(1));
    assert_eq!((&one.vertices, &one.triangles), (&m.vertices, &m.triangles));
    assert_eq!(one.face_normals, m.face_normals);
    let bits = |m: &TriangleMesh| -> Vec<(String, Vec<u32>)> {
        let f = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect();
        m.face_scalars
            .iter()
            .map(|s| (s.name.clone(), f(&s.values)))
            .collect()
    };
    assert_eq!(
        bits(&one),
        bits(&m),
        "face scalars differ between the two paths"
    );
    let (mut v, mut t, mut inten) = (Vec::new(), Vec::new(), Vec::new());
    for p in &polys {
        let base = v.len() as u32;
        v.extend_from_slice(p.vertices());
        for i in 1..p.len as u32 - 1 {
            t.push([base, base + i, base + i + 1]);
            inten.push(p.intensity.unwrap_or(f32::NAN));
        }
    }
    assert_eq!(m.vertices, v);
    assert_eq!(m.triangles, t);
    assert_eq!(m.face_normals.as_ref().unwrap().len(), t.len());
    assert_eq!(m.face_scalars.len(), 2);
    let got = &m.face_scalars[1].values;
    assert!(got
        .iter()
        .zip(&inten)
        .all(|(a, b)| a.to_bits() == b.to_bits()));
    assert!(m.validate().is_ok());
}
