//! Shared test helpers: brute-force point-to-triangle distance, generators, byte dumps.
#![allow(dead_code)]
#![allow(clippy::unwrap_used, clippy::expect_used)]

use mb_core::synth::SplitMix64;
use mb_core::TriangleMesh;
use mb_voxel_planes::{Polygon, VoxelKey};
use nalgebra::{Point3, Rotation3, Vector3};
use rustc_hash::FxHashMap;

/// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection §5.1.5).
pub fn closest_on_triangle(
    p: &Point3<f64>,
    a: &Point3<f64>,
    b: &Point3<f64>,
    c: &Point3<f64>,
) -> Point3<f64> {
    let ab = b - a;
    let ac = c - a;
    let ap = p - a;
    let d1 = ab.dot(&ap);
    let d2 = ac.dot(&ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return *a;
    }
    let bp = p - b;
    let d3 = ab.dot(&bp);
    let d4 = ac.dot(&bp);
    if d3 >= 0.0 && d4 <= d3 {
        return *b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return a + ab * v;
    }
    let cp = p - c;
    let d5 = ab.dot(&cp);
    let d6 = ac.dot(&cp);
    if d6 >= 0.0 && d5 <= d6 {
        return *c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return a + ac * w;
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return b + (c - b) * w;
    }
    let denom = 1.0 / (va + vb + vc);
    let v = vb * denom;
    let w = vc * denom;
    a + ab * v + ac * w
}

/// Mean distance from each point to the nearest triangle among the polygons of the point's
/// own voxel and its 26 neighbours, brute force over those triangles. Points with no polygon
/// within reach count as `s` (a gap is penalised, not ignored).
pub fn mean_point_to_surface(points: &[Point3<f64>], polys: &[Polygon], s: f64) -> f64 {
    let by_key: FxHashMap<VoxelKey, &Polygon> = polys.iter().map(|p| (p.key, p)).collect();
    let mut sum = 0.0;
    for p in points {
        let k = VoxelKey::new(
            (p.x / s).floor() as i32,
            (p.y / s).floor() as i32,
            (p.z / s).floor() as i32,
        );
        let mut best = f64::INFINITY;
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    if let Some(poly) = by_key.get(&k.offset(dx, dy, dz)) {
                        for [a, b, c] in poly.triangles() {
                            best = best.min((closest_on_triangle(p, &a, &b, &c) - p).norm());
                        }
                    }
                }
            }
        }
        sum += best.min(s);
    }
    sum / points.len() as f64
}

/// Mean distance to the nearest triangle of a whole mesh, brute force over all triangles.
pub fn mean_point_to_mesh_brute(points: &[Point3<f64>], mesh: &TriangleMesh) -> f64 {
    let mut sum = 0.0;
    for p in points {
        let mut best = f64::INFINITY;
        for t in 0..mesh.triangle_count() {
            let [a, b, c] = mesh.triangle(t);
            best = best.min((closest_on_triangle(p, &a, &b, &c) - p).norm());
        }
        sum += best;
    }
    sum / points.len() as f64
}

/// A byte dump of a mesh (what a binary PLY writer would serialise), for byte-identity tests.
pub fn mesh_bytes(m: &TriangleMesh) -> Vec<u8> {
    let mut b = Vec::new();
    for v in &m.vertices {
        for c in [v.x, v.y, v.z] {
            b.extend_from_slice(&c.to_le_bytes());
        }
    }
    for t in &m.triangles {
        for i in t {
            b.extend_from_slice(&i.to_le_bytes());
        }
    }
    if let Some(n) = &m.face_normals {
        for v in n {
            for c in [v.x, v.y, v.z] {
                b.extend_from_slice(&c.to_le_bytes());
            }
        }
    }
    for s in &m.face_scalars {
        b.extend_from_slice(s.name.as_bytes());
        for v in &s.values {
            b.extend_from_slice(&v.to_le_bytes());
        }
    }
    b
}

/// Random unit vector and an orthonormal in-plane pair.
pub fn frame(rng: &mut SplitMix64) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
    let n = rng.unit_vector();
    let h = if n.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let u = n.cross(&h).normalize();
    let v = n.cross(&u);
    (n, u, v)
}

/// Read the 3DTK uos sample scans (cm, left-handed y-up) as metric z-up world points with
/// their sensor origins (docs/design.md, *Formats read*).
pub fn load_uos(dir: &std::path::Path) -> Vec<(Vec<Point3<f64>>, Point3<f64>)> {
    let mut out = Vec::new();
    for i in 0..3 {
        let Ok(text) = std::fs::read_to_string(dir.join(format!("scan{i:03}.3d"))) else {
            continue;
        };
        let Ok(pose) = std::fs::read_to_string(dir.join(format!("scan{i:03}.pose"))) else {
            continue;
        };
        let nums: Vec<f64> = pose
            .split_whitespace()
            .filter_map(|v| v.parse().ok())
            .collect();
        if nums.len() < 6 {
            continue;
        }
        let r = |a: f64| a.to_radians();
        let rot = Rotation3::from_axis_angle(&Vector3::x_axis(), r(nums[3]))
            * Rotation3::from_axis_angle(&Vector3::y_axis(), r(nums[4]))
            * Rotation3::from_axis_angle(&Vector3::z_axis(), r(nums[5]));
        let t = Vector3::new(nums[0], nums[1], nums[2]);
        let conv = |p: Vector3<f64>| Point3::new(p.z / 100.0, -p.x / 100.0, p.y / 100.0);
        let pts: Vec<Point3<f64>> = text
            .lines()
            .filter_map(|l| {
                let v: Vec<f64> = l
                    .split_whitespace()
                    .take(3)
                    .filter_map(|x| x.parse().ok())
                    .collect();
                (v.len() == 3).then(|| conv(rot * Vector3::new(v[0], v[1], v[2]) + t))
            })
            .collect();
        out.push((pts, conv(t)));
    }
    out
}
