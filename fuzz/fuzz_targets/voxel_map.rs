//! Voxel-planes map files (`VoxelMap::from_bytes`). First byte even: the raw input; odd: the
//! input with the checksum recomputed and appended (so the record checks are reached), and
//! a loaded map is meshed and its mesh validated.
#![no_main]
use libfuzzer_sys::fuzz_target;
use mb_voxel_planes::{MeshParams, VoxelMap};
use meshbench_fuzz::map_checksum;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let Some((&sel, rest)) = data.split_first() else { return };
    let mut bytes = rest.to_vec();
    if sel & 1 == 1 {
        let c = map_checksum(&bytes);
        bytes.extend_from_slice(&c.to_le_bytes());
    }
    if let Ok(map) = VoxelMap::from_bytes(&bytes, Path::new("fuzz.vmap")) {
        let polys = map.mesh(&MeshParams::default());
        let mesh = polys.to_triangle_mesh();
        if let Err(e) = mesh.validate() {
            panic!("mesh of a loaded map is invalid: {e}");
        }
        // round trip: a loaded map saves to the same bytes
        assert_eq!(map.to_bytes(), bytes, "map does not round-trip");
    }
});
