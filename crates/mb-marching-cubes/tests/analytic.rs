//! Closed analytic fields contoured with the mesher's table and welding: watertight, consistently
//! wound, vertices on the iso-surface of the linearly interpolated samples.

#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use mb_core::synth::SplitMix64;
use mb_marching_cubes::contour_function;
use nalgebra::Point3;

/// For every vertex on a grid edge: the linear interpolation of the sampled field along that
/// edge equals iso at the vertex, to 1e-6 h. Returns how many vertices were off-edge (centre
/// vertices of ambiguous configurations).
fn check_on_interpolated_surface(
    m: &mb_core::TriangleMesh,
    h: f64,
    iso: f64,
    f: &dyn Fn(Point3<f64>) -> f64,
) -> usize {
    let mut off_edge = 0;
    for v in &m.vertices {
        let c = [v.x / h, v.y / h, v.z / h];
        let frac: Vec<f64> = c.iter().map(|x| (x - x.round()).abs()).collect();
        let axis = (0..3).max_by(|&a, &b| frac[a].total_cmp(&frac[b])).unwrap();
        let on_grid_line = (0..3).filter(|&a| a != axis).all(|a| frac[a] < 1e-9);
        if !on_grid_line {
            off_edge += 1;
            continue;
        }
        let mut g0 = [c[0].round(), c[1].round(), c[2].round()];
        g0[axis] = c[axis].floor();
        let mut g1 = g0;
        g1[axis] += 1.0;
        let p0 = Point3::new(g0[0] * h, g0[1] * h, g0[2] * h);
        let p1 = Point3::new(g1[0] * h, g1[1] * h, g1[2] * h);
        // The mesher stores f32 samples; interpolate those.
        let (f0, f1) = (f(p0) as f32 as f64, f(p1) as f32 as f64);
        let t_exact = (iso - f0) / (f1 - f0);
        let t = c[axis] - g0[axis];
        assert!(
            ((t - t_exact) * h).abs() <= 1e-6 * h,
            "vertex {v:?}: t {t} vs linear crossing {t_exact}"
        );
    }
    off_edge
}

#[test]
fn sphere_is_watertight_closed_and_on_surface() {
    let h = 0.05;
    let c = Point3::new(0.013, 0.021, -0.007);
    let r = 0.5;
    let f = move |p: Point3<f64>| (p - c).norm() - r;
    let m = contour_function(h, [-14; 3], [14; 3], 0.0, f).unwrap();
    common::assert_watertight(&m);
    common::assert_no_duplicate_vertices(&m);
    assert_eq!(common::euler(&m), 2, "a sphere has Euler characteristic 2");
    assert_eq!(common::components(&m), 1);
    let off = check_on_interpolated_surface(&m, h, 0.0, &f);
    assert_eq!(off, 0);
    // Face normals point outward (towards larger field values).
    let normals = m.face_normals.as_ref().unwrap();
    for (t, n) in normals.iter().enumerate() {
        let [a, b, cc] = m.triangle(t);
        let centroid = Point3::from((a.coords + b.coords + cc.coords) / 3.0);
        assert!(n.cast::<f64>().dot(&(centroid - c)) > 0.0);
    }
    // Area close to 4πr².
    let area = m.area();
    let want = 4.0 * std::f64::consts::PI * r * r;
    assert!((area - want).abs() / want < 0.01, "area {area} vs {want}");
}

#[test]
fn torus_is_watertight_genus_one() {
    let h = 0.04;
    let (big, small) = (0.6, 0.21);
    let f = move |p: Point3<f64>| {
        let q = ((p.x - 0.011).hypot(p.y + 0.017) - big).hypot(p.z - 0.005);
        q - small
    };
    let m = contour_function(h, [-24, -24, -9], [24, 24, 9], 0.0, f).unwrap();
    common::assert_watertight(&m);
    common::assert_no_duplicate_vertices(&m);
    assert_eq!(common::euler(&m), 0, "a torus has Euler characteristic 0");
    assert_eq!(common::components(&m), 1);
    assert_eq!(check_on_interpolated_surface(&m, h, 0.0, &f), 0);
}

/// Random samples with the boundary forced outside: every ambiguous configuration occurs, and
/// the result must still be a closed, consistently wound surface.
#[test]
fn random_closed_fields_are_watertight() {
    for seed in 0..6u64 {
        let n = 20i64;
        let hash = move |p: Point3<f64>| {
            let g = [
                (p.x / 0.1).round() as i64,
                (p.y / 0.1).round() as i64,
                (p.z / 0.1).round() as i64,
            ];
            if g.iter().any(|&x| x <= 0 || x >= n) {
                return 1.0;
            }
            let mut r =
                SplitMix64::new(seed ^ ((g[0] as u64) << 40) ^ ((g[1] as u64) << 20) ^ g[2] as u64);
            r.next_u64();
            r.range(-1.0, 1.0)
        };
        let iso = 0.1 * seed as f64 - 0.2;
        let m = contour_function(0.1, [0; 3], [n; 3], iso, hash).unwrap();
        common::assert_watertight(&m);
        common::assert_no_duplicate_vertices(&m);
        let off = check_on_interpolated_surface(&m, 0.1, iso, &hash);
        eprintln!(
            "seed {seed}: {} triangles, {off} centre vertices",
            m.triangle_count()
        );
    }
}

/// The same field contoured with a grid whose origin falls in different blocks gives the same
/// surface (block boundaries do not show).
#[test]
fn block_boundaries_do_not_matter() {
    let f = |p: Point3<f64>| (p - Point3::new(0.4, 0.4, 0.4)).norm() - 0.25;
    let a = contour_function(0.05, [0; 3], [16; 3], 0.0, f).unwrap();
    let b = contour_function(0.05, [-5; 3], [20; 3], 0.0, f).unwrap();
    assert_eq!(a.triangle_count(), b.triangle_count());
    assert!((a.area() - b.area()).abs() < 1e-12);
}
