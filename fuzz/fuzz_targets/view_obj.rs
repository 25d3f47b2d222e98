//! OBJ text through `meshbench view`'s reader: any bytes; a successful parse must give a mesh
//! that passes `TriangleMesh::validate` (indices in range, finite positions).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(m) = meshbench::view::obj::parse(text) {
            assert!(m.validate().is_ok(), "{:?}", m.validate());
        }
    }
});
