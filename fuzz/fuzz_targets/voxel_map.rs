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
        // round trip: a loaded map saves to the same bytes (version 2), or, read from an older
        // version, to bytes that load back to the same voxels
        let saved = map.to_bytes();
        if bytes.get(8..12) == Some(&mb_voxel_planes::io::FORMAT_VERSION.to_le_bytes()[..]) {
            assert_eq!(saved, bytes, "map does not round-trip");
        } else {
            let back = VoxelMap::from_bytes(&saved, Path::new("fuzz.vmap"))
                .unwrap_or_else(|e| panic!("a saved map does not load: {e}"));
            assert_eq!(back.voxels(), map.voxels(), "an old-version map changes on re-saving");
        }
    }
});
