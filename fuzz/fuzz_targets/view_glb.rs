//! glTF binary through `meshbench view`'s reader: any bytes (lengths, offsets and counts that
//! lie); a successful parse must give a mesh that passes `TriangleMesh::validate`, and a
//! header claiming more than the file holds must not allocate it.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(m) = meshbench::view::glb::parse(data) {
        assert!(m.validate().is_ok(), "{:?}", m.validate());
    }
});
