//! The real 3DTK sample (3 terrestrial scans of an outdoor building, 244k points): the default
//! iso leaves no grid-induced holes; both fields mesh it validly; the unsigned field's splat path
//! equals the k-d tree path there and the mesh is the same at 1, 2 and 8 threads. Skips when the
//! data is absent.

#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use mb_core::{MesherFactory, MesherSettings};
use mb_marching_cubes::internals::{build_tree, canonical_knn, nearest_distance, unsigned_block};
use mb_marching_cubes::{MarchingCubesFactory, DEFAULT_ISO_FACTOR};

/// Fraction of "pinched" midpoints: for pairs of neighbouring points closer than `h` (data dense
/// enough for the grid), the trilinear interpolation of the sampled unsigned field at their
/// midpoint is >= iso, i.e. the contoured shell has a hole between two points that lie closer
/// than one grid spacing.
fn pinched_fraction(pts: &[[f64; 3]], h: f64, iso_factor: f64, step: usize) -> (f64, usize) {
    let tree = build_tree(pts).unwrap().unwrap();
    let iso = iso_factor * h;
    let (mut pairs, mut pinched) = (0usize, 0usize);
    for i in (0..pts.len()).step_by(step) {
        for j in canonical_knn(&tree, pts, i, 7, h) {
            if j == i {
                continue;
            }
            let m = [0, 1, 2].map(|a| 0.5 * (pts[i][a] + pts[j][a]) / h);
            let g0 = m.map(|x| x.floor() as i64);
            let t = [0, 1, 2].map(|a| m[a] - g0[a] as f64);
            let mut val = 0.0;
            for c in 0..8i64 {
                let o = [c & 1, (c >> 1) & 1, c >> 2];
                let g = [g0[0] + o[0], g0[1] + o[1], g0[2] + o[2]];
                let w: f64 = (0..3)
                    .map(|a| if o[a] == 1 { t[a] } else { 1.0 - t[a] })
                    .product();
                val += w * nearest_distance(&tree, g, h);
            }
            pairs += 1;
            if val >= iso {
                pinched += 1;
            }
        }
    }
    (pinched as f64 / pairs.max(1) as f64, pairs)
}

#[test]
fn default_iso_leaves_no_grid_holes_on_real_scans() {
    let Some(dir) = common::sample_dir() else {
        return;
    };
    let e = common::load_uos(&dir, &[0, 1, 2]);
    assert_eq!(e.point_count(), 3 * 81_360);
    let pts: Vec<[f64; 3]> = e
        .scans
        .iter()
        .flat_map(|s| s.cloud.positions.iter().map(|p| [p.x, p.y, p.z]))
        .collect();
    eprintln!("pinched midpoints (pairs closer than h), by iso / h:");
    let mut checks = Vec::new();
    for h in [0.05, 0.1, 0.2] {
        let mut row = format!("h = {h:.2} m:");
        for f in [0.5, 0.6, 0.75, 0.8, 0.85, 0.9, 1.0] {
            let (frac, pairs) = pinched_fraction(&pts, h, f, 40);
            row += &format!("  {f:.2}: {:.3}% of {pairs}", 100.0 * frac);
            checks.push((h, f, frac));
        }
        eprintln!("{row}");
    }
    for (h, f, frac) in checks {
        if f == DEFAULT_ISO_FACTOR {
            assert!(
                frac == 0.0,
                "default iso {f} h leaves holes at h = {h}: {frac}"
            );
        }
        if f == 0.5 && h == 0.1 {
            assert!(
                frac > 0.001,
                "iso 0.5 h should pinch (VTK's peer default); got {frac}"
            );
        }
    }
}

#[test]
fn real_scans_mesh_validly_with_both_fields() {
    let Some(dir) = common::sample_dir() else {
        return;
    };
    let e = common::load_uos(&dir, &[0, 1, 2]);
    for field in ["unsigned", "signed"] {
        let out = MarchingCubesFactory
            .create(&MesherSettings::new(0.1).with("field", field))
            .unwrap()
            .mesh(&e)
            .unwrap();
        let m = &out.mesh;
        m.validate().unwrap();
        common::assert_no_duplicate_vertices(m);
        let (und, oriented) = common::edge_counts(m);
        assert!(oriented, "{field}: inconsistent winding");
        assert!(und.values().all(|&n| n <= 2), "{field}: non-manifold edge");
        if field == "unsigned" {
            common::assert_watertight(m); // the shell around the points is closed
        }
        eprintln!(
            "{field}: {} vertices, {} triangles, {} blocks, {} grid vertices, phases {:?}",
            m.vertex_count(),
            m.triangle_count(),
            out.counters["blocks"],
            out.counters["grid_vertices"],
            out.timings.phases
        );
    }
}

#[test]
fn unsigned_splat_equals_kd_tree_path_and_threads_agree_on_real_scans() {
    let Some(dir) = common::sample_dir() else {
        return;
    };
    let e = common::load_uos(&dir, &[0, 1, 2]);
    let pts: Vec<[f64; 3]> = e
        .scans
        .iter()
        .flat_map(|s| s.cloud.positions.iter().map(|p| [p.x, p.y, p.z]))
        .collect();
    // The peer's comparison setting: h = 0.2 m, iso 0.5 h, band iso + √3 h.
    let h = 0.2;
    let band = 0.5 * h + 3f64.sqrt() * h * (1.0 + 1e-9);
    let mut keys: Vec<[i64; 3]> = pts
        .iter()
        .step_by(20_011)
        .map(|p| p.map(|c| (c / (8.0 * h)).floor() as i64))
        .collect();
    keys.sort_unstable();
    keys.dedup();
    assert!(keys.len() >= 5);
    for key in keys {
        let splat = unsigned_block(&pts, key, h, band, true);
        assert!(splat.iter().any(|v| v.is_finite()), "block {key:?} empty");
        assert_eq!(
            splat,
            unsigned_block(&pts, key, h, band, false),
            "block {key:?}"
        );
    }
    let settings = MesherSettings::new(h).with("iso", 0.5 * h);
    let meshes: Vec<_> = [1, 2, 8]
        .into_iter()
        .map(|n| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .unwrap();
            let mesher = MarchingCubesFactory.create(&settings).unwrap();
            pool.install(|| mesher.mesh(&e).unwrap().mesh)
        })
        .collect();
    assert!(meshes[0].triangle_count() > 10_000);
    assert!(meshes[0] == meshes[1] && meshes[1] == meshes[2]);
}
