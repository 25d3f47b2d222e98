//! Shared test helpers: a tiny 3DTK "uos" loader (docs/design.md, *Formats read*) and mesh checks.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used)]

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use mb_core::{Ensemble, PointCloud, Scan, TriangleMesh};
use nalgebra::{Isometry3, Matrix3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};

/// The real 3DTK sample folder, or `None` (with a printed notice) when absent.
pub fn sample_dir() -> Option<PathBuf> {
    let d = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/data/3dtk-sample"
    ));
    if d.join("scan000.3d").exists() {
        Some(d)
    } else {
        eprintln!("NOTICE: 3DTK sample not found at {}; skipping", d.display());
        None
    }
}

/// Load `scanNNN.3d` + `.pose` (centimetres, left-handed, y up) into metric right-handed z-up
/// world coordinates: x = z_uos/100, y = -x_uos/100, z = y_uos/100; pose R = Rx·Ry·Rz, t in cm.
pub fn load_uos(dir: &Path, scans: &[usize]) -> Ensemble {
    let mut e = Ensemble::default();
    for &i in scans {
        let pts = std::fs::read_to_string(dir.join(format!("scan{i:03}.3d"))).unwrap();
        let pose = std::fs::read_to_string(dir.join(format!("scan{i:03}.pose"))).unwrap();
        let v: Vec<f64> = pose
            .split_whitespace()
            .map(|s| s.parse().unwrap())
            .collect();
        let (t, a) = (
            [v[0], v[1], v[2]],
            [v[3].to_radians(), v[4].to_radians(), v[5].to_radians()],
        );
        let r = Rotation3::from_axis_angle(&Vector3::x_axis(), a[0])
            * Rotation3::from_axis_angle(&Vector3::y_axis(), a[1])
            * Rotation3::from_axis_angle(&Vector3::z_axis(), a[2]);
        let conv = |p: Vector3<f64>| Point3::new(p.z / 100.0, -p.x / 100.0, p.y / 100.0);
        let tv = Vector3::new(t[0], t[1], t[2]);
        let mut positions = Vec::new();
        for line in pts.lines() {
            let f: Vec<f64> = line
                .split_whitespace()
                .filter_map(|s| s.parse().ok())
                .collect();
            if f.len() < 3 {
                continue;
            }
            positions.push(conv(r * Vector3::new(f[0], f[1], f[2]) + tv));
        }
        // The pose expressed in metric z-up coordinates (only the origin matters here).
        let origin = conv(tv);
        let m = Matrix3::new(0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0);
        let rot = Rotation3::from_matrix_unchecked(m * r.matrix() * m.transpose());
        let world_from_scan = Isometry3::from_parts(
            Translation3::from(origin.coords),
            UnitQuaternion::from_rotation_matrix(&rot),
        );
        e.scans.push(Scan {
            name: format!("scan{i:03}"),
            world_from_scan,
            sensor_origin_in_world: Some(origin),
            cloud: PointCloud::from_positions(positions),
        });
    }
    e
}

/// Undirected edge -> number of triangles using it; and whether every directed edge is unique.
pub fn edge_counts(m: &TriangleMesh) -> (HashMap<(u32, u32), usize>, bool) {
    let mut und = HashMap::new();
    let mut dir = HashMap::new();
    for t in &m.triangles {
        for i in 0..3 {
            let (a, b) = (t[i], t[(i + 1) % 3]);
            *und.entry((a.min(b), a.max(b))).or_insert(0) += 1;
            *dir.entry((a, b)).or_insert(0usize) += 1;
        }
    }
    let oriented = dir.values().all(|&n| n == 1);
    (und, oriented)
}

/// Every edge shared by exactly two triangles, consistently oriented.
pub fn assert_watertight(m: &TriangleMesh) {
    assert!(!m.is_empty(), "empty mesh");
    m.validate().unwrap();
    let (und, oriented) = edge_counts(m);
    let bad: Vec<_> = und.iter().filter(|(_, &n)| n != 2).take(5).collect();
    assert!(
        bad.is_empty(),
        "{} edges not shared by exactly two triangles, e.g. {bad:?}",
        und.values().filter(|&&n| n != 2).count()
    );
    assert!(
        oriented,
        "inconsistent winding: a directed edge is used twice"
    );
}

/// No two vertices at the same position.
pub fn assert_no_duplicate_vertices(m: &TriangleMesh) {
    let mut seen = std::collections::HashSet::new();
    for v in &m.vertices {
        assert!(
            seen.insert([v.x.to_bits(), v.y.to_bits(), v.z.to_bits()]),
            "duplicate vertex {v:?}"
        );
    }
    // Every vertex is used.
    let mut used = vec![false; m.vertices.len()];
    for t in &m.triangles {
        for &i in t {
            used[i as usize] = true;
        }
    }
    assert!(used.iter().all(|&u| u), "unreferenced vertex");
}

/// Euler characteristic V - E + F.
pub fn euler(m: &TriangleMesh) -> i64 {
    let (und, _) = edge_counts(m);
    m.vertices.len() as i64 - und.len() as i64 + m.triangles.len() as i64
}

/// Connected components (by shared vertices).
pub fn components(m: &TriangleMesh) -> usize {
    let mut parent: Vec<u32> = (0..m.vertices.len() as u32).collect();
    fn find(p: &mut [u32], mut x: u32) -> u32 {
        while p[x as usize] != x {
            p[x as usize] = p[p[x as usize] as usize];
            x = p[x as usize];
        }
        x
    }
    for t in &m.triangles {
        let a = find(&mut parent, t[0]);
        for &o in &t[1..] {
            let b = find(&mut parent, o);
            parent[b as usize] = a;
        }
    }
    let mut roots = std::collections::HashSet::new();
    for t in &m.triangles {
        roots.insert(find(&mut parent, t[0]));
    }
    roots.len()
}
