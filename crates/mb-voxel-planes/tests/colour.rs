//! Colour: exact under merge and removal, carried to the mesh's face colours and through the
//! compact file, and close to the points' colours on the real SUN RGB-D frame.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::needless_range_loop)]

use std::path::PathBuf;

use mb_core::synth::SplitMix64;
use mb_core::PointCloud;
use mb_voxel_planes::compact::{CompactMap, CompactParams};
use mb_voxel_planes::{MeshParams, PointAttributes, VoxelMap};
use nalgebra::Point3;

const S: f64 = 0.1;

/// A tilted plane of points, coloured by position with noise.
fn patch(seed: u64, n: usize) -> (Vec<Point3<f64>>, Vec<[u8; 3]>) {
    let mut rng = SplitMix64::new(seed);
    let pts: Vec<Point3<f64>> = (0..n)
        .map(|_| {
            let (x, y) = (rng.range(0.0, 2.0), rng.range(0.0, 2.0));
            Point3::new(x, y, 0.3 * x - 0.2 * y + 0.002 * rng.normal())
        })
        .collect();
    let c = pts
        .iter()
        .map(|p| {
            let noise = (rng.next_u64() % 21) as f64 - 10.0;
            [
                (p.x * 120.0 + noise).clamp(0.0, 255.0) as u8,
                (p.y * 120.0).clamp(0.0, 255.0) as u8,
                200,
            ]
        })
        .collect();
    (pts, c)
}

fn attrs(c: &[[u8; 3]]) -> PointAttributes<'_> {
    PointAttributes {
        colour: Some(c),
        ..PointAttributes::default()
    }
}

#[test]
fn colour_is_exact_under_merge_and_remove_and_reaches_the_faces() {
    let o = Some(Point3::new(1.0, 1.0, 3.0));
    let parts: Vec<_> = (0..3).map(|i| patch(i, 30_000)).collect();
    let mut direct = VoxelMap::new(S).unwrap();
    for (p, c) in &parts {
        direct.insert(p, o, attrs(c)).unwrap();
    }
    let mut merged = VoxelMap::new(S).unwrap();
    merged.insert(&parts[0].0, o, attrs(&parts[0].1)).unwrap();
    let mut other = VoxelMap::new(S).unwrap();
    for (p, c) in &parts[1..] {
        other.insert(p, o, attrs(c)).unwrap();
    }
    merged.merge(&other).unwrap();
    assert!(merged.has_colour());
    let params = MeshParams::default();
    let mesh = direct.mesh(&params);
    assert_eq!(merged.mesh(&params), mesh);
    for (k, _) in direct.voxels() {
        assert_eq!(merged.attributes(k), direct.attributes(k), "{k:?}");
    }
    // Removing a part leaves exactly the map of the rest.
    merged.remove(&parts[1].0, o, attrs(&parts[1].1)).unwrap();
    let mut rest = VoxelMap::new(S).unwrap();
    for i in [0, 2] {
        rest.insert(&parts[i].0, o, attrs(&parts[i].1)).unwrap();
    }
    assert_eq!(merged.voxels(), rest.voxels());
    for (k, _) in rest.voxels() {
        assert_eq!(merged.attributes(k), rest.attributes(k), "{k:?}");
    }
    // Every polygon carries its voxel's mean colour, and the mesh's faces carry the polygons'.
    for p in &mesh.polygons {
        let a = direct.attributes(p.key).unwrap();
        assert_eq!(p.colour, a.mean_colour());
        let c = p.colour.unwrap();
        assert_eq!(c[2], 200);
    }
    let tm = mesh.to_triangle_mesh();
    tm.validate().unwrap();
    let fc = tm.face_colors.as_ref().expect("face colours");
    assert_eq!(fc.len(), tm.triangles.len());
    // Through the compact file: the colour comes back exactly (8 bits a channel).
    let c = CompactMap::from_map(&direct, &params, &CompactParams::default());
    let back = CompactMap::from_bytes(&c.to_bytes(9)).unwrap();
    assert_eq!(back, c);
    let dec = back.polygons().polygons;
    assert_eq!(dec.len(), mesh.polygons.len());
    for (a, b) in dec.iter().zip(&mesh.polygons) {
        assert_eq!(a.colour, b.colour);
    }
    assert_eq!(back.to_triangle_mesh().face_colors.unwrap().len(), {
        back.to_triangle_mesh().triangles.len()
    });
}

fn shared(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/data")
        .join(rel)
}

#[test]
fn sunrgbd_faces_take_the_colour_of_their_points() {
    let path = shared("real-dev/sunrgbd_000017.bin");
    if !path.is_file() {
        println!(
            "SKIPPED sunrgbd_faces_take_the_colour_of_their_points: {} is absent",
            path.display()
        );
        return;
    }
    let opts = mb_io::ReadOptions {
        columns: Some("x,y,z,r,g,b".into()),
        ..mb_io::ReadOptions::default()
    };
    let l = mb_io::read_input(&path, &opts).unwrap();
    let cloud: &PointCloud = &l.ensemble.scans[0].cloud;
    let colours = cloud
        .color
        .as_ref()
        .expect("the SUN RGB-D frame is coloured");
    let mut map = VoxelMap::new(S).unwrap();
    map.insert_scan(&l.ensemble.scans[0]).unwrap();
    assert!(map.has_colour());
    let mesh = map.mesh(&MeshParams::default());
    assert!(mesh.polygons.iter().all(|p| p.colour.is_some()));
    // Per voxel the polygon's colour against the colours of the voxel's own points: the mean
    // absolute difference from the points' mean is at most half a level (rounding), and the
    // spread of the points around their mean is the scene's texture.
    let mut sums: std::collections::HashMap<_, ([u64; 3], u64)> = Default::default();
    for (p, c) in cloud.positions.iter().zip(colours) {
        let e = sums.entry(map.key_of(p)).or_default();
        for k in 0..3 {
            e.0[k] += u64::from(c[k]);
        }
        e.1 += 1;
    }
    let (mut err, mut n) = (0.0, 0usize);
    for p in &mesh.polygons {
        let (s, m) = sums[&p.key];
        let c = p.colour.unwrap();
        for k in 0..3 {
            let d = (f64::from(c[k]) - s[k] as f64 / m as f64).abs();
            assert!(d <= 0.5 + 1e-9, "{:?}: channel {k} {d}", p.key);
            err += d;
            n += 1;
        }
    }
    let tm = mesh.to_triangle_mesh();
    assert_eq!(tm.face_colors.as_ref().unwrap().len(), tm.triangles.len());
    println!(
        "sunrgbd at {S} m: {} polygons, mean |face − points' mean colour| {:.3} levels",
        mesh.polygons.len(),
        err / n as f64
    );
}
