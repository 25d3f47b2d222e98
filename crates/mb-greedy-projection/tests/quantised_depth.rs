#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Depth-camera data: quantised depths put whole rows and columns of points on exact lines,
//! where a fan corner can lie straight behind another, seen from the fan centre.

use mb_core::{synth, Mesher, MesherFactory, MesherSettings, TriangleMesh};
use mb_greedy_projection::builder::has_zero_area;
use mb_greedy_projection::GreedyProjectionFactory;
use nalgebra::Point3;

/// A wall facing the sensor at `depth` metres, sampled on an `n` × `n` grid of `spacing`
/// computed in `f32`, as a depth camera's points are: every row and column is an exact line.
fn exact_grid_wall(n: usize, spacing: f32, depth: f32) -> Vec<Point3<f64>> {
    let half = (n / 2) as f32;
    let mut pts = Vec::with_capacity(n * n);
    for v in 0..n {
        for u in 0..n {
            let x = (u as f32 - half) * spacing;
            let y = (v as f32 - half) * spacing;
            pts.push(Point3::new(f64::from(x), f64::from(y), f64::from(depth)));
        }
    }
    pts
}

/// Triangles of (numerically) zero area, by the guard's own criterion.
fn zero_area_triangles(mesh: &TriangleMesh) -> usize {
    mesh.triangles
        .iter()
        .filter(|t| {
            let [a, b, c] = t.map(|i| mesh.vertices[i as usize]);
            has_zero_area(&a, &b, &c)
        })
        .count()
}

fn greedy(voxel: f64) -> Box<dyn Mesher> {
    GreedyProjectionFactory
        .create(&MesherSettings::new(voxel))
        .unwrap()
}

#[test]
fn exact_grid_rows_mesh_as_densely_as_pcl_without_zero_area_triangles() {
    let pts = exact_grid_wall(200, 0.002, 1.5);
    let n = pts.len();
    let out = greedy(0.002)
        .mesh(&synth::ensemble(pts, Some(Point3::origin())))
        .unwrap();
    // PCL 1.13 on the same 40,000 points (written as float PLY):
    // `pcl_peer gp3 grid.ply out.ply --cell 0.002 --normal-k 20` gives 77,313 triangles
    // (9,696 of them of zero area). Deciding "straight behind" ties like `visible` did (the
    // corner kept, its zero-area triangle refused) gave 66,583.
    let pcl = 77_313.0;
    let ours = out.mesh.triangle_count() as f64;
    assert!(
        (ours - pcl).abs() < 0.05 * pcl,
        "{ours} triangles vs PCL's {pcl}"
    );
    assert!(ours / n as f64 > 1.9, "{ours} triangles on {n} points");
    assert_eq!(zero_area_triangles(&out.mesh), 0);
    assert!(out.mesh.validate().is_ok());
}

#[test]
fn exact_grid_mesh_is_the_same_on_1_2_and_8_threads() {
    let pts = exact_grid_wall(120, 0.002, 1.2);
    let input = synth::ensemble(pts, Some(Point3::origin()));
    let mesher = greedy(0.002);
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| mesher.mesh(&input).unwrap()).mesh.triangles
    };
    let one = run(1);
    assert_eq!(run(2), one);
    assert_eq!(run(8), one);
}

#[test]
fn real_kinect_frame_meshes_like_pcl() {
    let path = std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/data/real-dev/frame_20121214T142255.814212.pcd"
    ));
    if !path.exists() {
        eprintln!("skipping: {} not found", path.display());
        return;
    }
    let loaded = mb_io::read_input(path, &mb_io::ReadOptions::default()).unwrap();
    assert_eq!(loaded.ensemble.point_count(), 271_575);
    let out = greedy(0.01).mesh(&loaded.ensemble).unwrap();
    // PCL 1.13 on the same points (NaN pixels dropped, same order): `pcl_peer gp3
    // frame_20121214T142255.814212.pcd out.ply --cell 0.01 --normal-k 20` (search radius 3 cm,
    // viewpoint 0 0 0) gives 512,003 triangles; before exact "straight behind" ties were
    // decided geometrically and zero-area triangles flipped away, ours gave 449,258.
    let pcl = 512_003.0;
    let ours = out.mesh.triangle_count() as f64;
    assert!(
        (ours - pcl).abs() < 0.05 * pcl,
        "{ours} triangles vs PCL's {pcl}"
    );
    assert_eq!(zero_area_triangles(&out.mesh), 0);
    assert!(out.mesh.validate().is_ok());
}
