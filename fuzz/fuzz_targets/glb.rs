//! glTF binary files (`mb_gltf::from_glb_bytes`), plain or coded with EXT_meshopt_compression.
//! A mesh read must be valid, and written back (plain and meshopt-coded) and read again it
//! must keep its triangle count; the coded file must read as the plain one.
#![no_main]
use libfuzzer_sys::fuzz_target;
use mb_gltf::{from_glb_bytes, to_glb_bytes, GlbCompression, GlbOptions};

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
        let options = GlbOptions {
            compression: GlbCompression::Meshopt,
            ..GlbOptions::default()
        };
        let coded = to_glb_bytes(&mesh, &options)
            .unwrap_or_else(|e| panic!("a mesh read from a GLB does not write coded: {e}"));
        let coded_back = from_glb_bytes(&coded)
            .unwrap_or_else(|e| panic!("a meshopt GLB written here does not read: {e}"));
        assert_eq!(format!("{coded_back:?}"), format!("{back:?}"));
    }
});
