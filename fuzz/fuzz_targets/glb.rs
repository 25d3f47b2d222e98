//! glTF binary files (`mb_gltf::from_glb_bytes`). A mesh read must be valid, and written back
//! and read again it must keep its triangle count.
#![no_main]
use libfuzzer_sys::fuzz_target;
use mb_gltf::{from_glb_bytes, to_glb_bytes, GlbOptions};

fuzz_target!(|data: &[u8]| {
    if let Ok(mesh) = from_glb_bytes(data) {
        if let Err(e) = mesh.validate() {
            panic!("a mesh read from a GLB is invalid: {e}");
        }
        let again = to_glb_bytes(&mesh, &GlbOptions::default())
            .unwrap_or_else(|e| panic!("a mesh read from a GLB does not write: {e}"));
        let back = from_glb_bytes(&again)
            .unwrap_or_else(|e| panic!("a GLB written here does not read: {e}"));
        assert_eq!(back.triangle_count(), mesh.triangle_count());
    }
});
