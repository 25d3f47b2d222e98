//! The compact file's decoded accuracy on a real cloud: the 3DTK sample at the cell of `just
//! eval real` (0.2 m). Skips with a notice when `../shared/data` is absent.
#![allow(clippy::unwrap_used)]

use std::path::Path;

use mb_eval::metrics::{point_to_surface, MeshDistance};
use mb_voxel_planes::compact::{CompactMap, CompactParams};
use mb_voxel_planes::{MeshParams, VoxelMap};

#[test]
fn decoded_3dtk_sample_is_within_a_percent_of_the_full_mesh() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/3dtk-sample");
    if !dir.exists() {
        eprintln!("skipped: {} is absent", dir.display());
        return;
    }
    let read = mb_io::read_inputs(&[dir], &mb_io::ReadOptions::default()).unwrap();
    let mut map = VoxelMap::new(0.2).unwrap();
    for scan in &read.ensemble.scans {
        let mut scan = scan.clone();
        scan.cloud.intensity = None;
        scan.cloud.temperature = None;
        scan.cloud.color = None;
        map.insert_scan(&scan).unwrap();
    }
    let mesh = MeshParams::default();
    let (compact, full) = CompactMap::from_map_meshed(&map, &mesh, &CompactParams::default());
    let bytes = compact.to_bytes(CompactParams::default().zstd_level);
    let decoded = CompactMap::from_bytes(&bytes).unwrap();
    assert_eq!(decoded, compact);
    let polygons = decoded.polygons().polygons.len();
    assert_eq!(polygons, compact.voxels.len(), "a polygon for every voxel");
    let points: Vec<_> = read
        .ensemble
        .scans
        .iter()
        .flat_map(|s| s.cloud.positions.iter().copied())
        .collect();
    let p2s = |m| point_to_surface(&points, &MeshDistance::new(m).unwrap(), 100_000, 7).mean;
    let (f, d) = (p2s(&full), p2s(&decoded.to_triangle_mesh()));
    let per_voxel = bytes.len() as f64 / compact.voxels.len() as f64;
    eprintln!(
        "3DTK sample: {per_voxel:.2} bytes a voxel, {:?}, p2s decoded / full {:.4}",
        compact.quant,
        d / f
    );
    assert!(d <= 1.01 * f, "decoded p2s {d} against {f}");
    // Regression guard on the size (7.1 bytes a voxel measured, README).
    assert!(per_voxel < 7.6, "{per_voxel} bytes a voxel");
}
