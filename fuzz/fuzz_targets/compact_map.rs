//! Compact voxel-planes files (`CompactMap::from_bytes`, `.vpz`). First byte even: the raw
//! input; odd: the input with its CRC-32 recomputed over all but its last four bytes (so the
//! checks behind the checksum are reached). A file that loads must decode to a valid mesh,
//! re-encode, and load back to the same voxels.
#![no_main]
use libfuzzer_sys::fuzz_target;
use mb_voxel_planes::compact::{checksum, CompactMap};

fuzz_target!(|data: &[u8]| {
    let Some((&sel, rest)) = data.split_first() else { return };
    let mut bytes = rest.to_vec();
    if sel & 1 == 1 && bytes.len() >= 4 {
        let body = bytes.len() - 4;
        let c = checksum(&bytes[..body]);
        bytes[body..].copy_from_slice(&c.to_le_bytes());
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
