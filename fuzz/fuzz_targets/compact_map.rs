//! Compact voxel-planes files (`CompactMap::from_bytes`, `.vpz`). First byte's bit 0 set: the
//! input with its CRC-32 recomputed over all but its last four bytes (so the checks behind
//! the checksum are reached). Bit 1 clear: the input is a file; a file that loads must decode
//! to a valid mesh, re-encode, and load back to the same voxels. Bit 1 set: the input is
//! XORed into a delta coded against a fixed base map (`CompactMap::to_delta_bytes`), which
//! is then applied to that map (`apply_bytes`): an error, or a map whose mesh is valid.
#![no_main]
use std::sync::OnceLock;

use libfuzzer_sys::fuzz_target;
use mb_voxel_planes::compact::{checksum, CompactMap, CompactParams};
use mb_voxel_planes::{IncrementalMap, MeshParams, PointAttributes};
use mb_core::nalgebra::Point3;

/// A base map and a delta coded against it: a tilted plane, then more of it and a wall.
fn relative_case() -> &'static (CompactMap, Vec<u8>) {
    static CASE: OnceLock<(CompactMap, Vec<u8>)> = OnceLock::new();
    CASE.get_or_init(|| {
        let plane = |n: usize, off: f64| -> Vec<Point3<f64>> {
            (0..n)
                .map(|i| {
                    let (x, y) = ((i % 60) as f64 * 0.013 + off, (i / 60) as f64 * 0.017);
                    Point3::new(x, y, 0.2 * x - 0.1 * y)
                })
                .collect()
        };
        let wall: Vec<Point3<f64>> = (0..2000)
            .map(|i| Point3::new(0.9, (i % 50) as f64 * 0.02, (i / 50) as f64 * 0.02))
            .collect();
        let mesh = MeshParams::default();
        let sensor = Some(Point3::new(0.3, 0.3, 2.0));
        let mut map = IncrementalMap::with_voxel_size(0.1).expect("voxel size");
        map.insert(&plane(3000, 0.0), sensor, PointAttributes::default())
            .expect("insert");
        map.update(&mesh);
        let base = CompactMap::from_map(map.map(), &mesh, &CompactParams::default());
        let params = CompactParams::default().with_quant(base.quant);
        map.insert(&plane(3000, 0.004), sensor, PointAttributes::default())
            .expect("insert");
        map.insert(&wall, sensor, PointAttributes::default())
            .expect("insert");
        let delta = map.update(&mesh);
        let bytes = CompactMap::from_delta(&map, &delta, &params)
            .to_delta_bytes(3, &base)
            .expect("a delta of the base's bits");
        (base, bytes)
    })
}

fn fix_crc(bytes: &mut [u8]) {
    if bytes.len() >= 4 {
        let body = bytes.len() - 4;
        let c = checksum(&bytes[..body]);
        bytes[body..].copy_from_slice(&c.to_le_bytes());
    }
}

fuzz_target!(|data: &[u8]| {
    let Some((&sel, rest)) = data.split_first() else { return };
    if sel & 2 == 2 {
        let (base, delta) = relative_case();
        let mut bytes = delta.clone();
        for (b, x) in bytes.iter_mut().zip(rest) {
            *b ^= x;
        }
        if sel & 1 == 1 {
            fix_crc(&mut bytes);
        }
        let mut map = base.clone();
        if map.apply_bytes(&bytes).is_ok() {
            if let Err(e) = map.to_triangle_mesh().validate() {
                panic!("mesh of a map after a fuzzed relative delta is invalid: {e}");
            }
        }
        return;
    }
    let mut bytes = rest.to_vec();
    if sel & 1 == 1 {
        fix_crc(&mut bytes);
    }
    if let Ok(map) = CompactMap::from_bytes(&bytes) {
        if let Err(e) = map.to_triangle_mesh().validate() {
            panic!("mesh of a loaded compact map is invalid: {e}");
        }
        for level in [0, 1] {
            let again = CompactMap::from_bytes(&map.to_bytes(level))
                .unwrap_or_else(|e| panic!("a re-encoded compact map does not load: {e}"));
            assert_eq!(again.voxels.len(), map.voxels.len(), "re-encoding changes the voxels");
            assert_eq!(again.removed, map.removed, "re-encoding changes the removed keys");
        }
    }
});
