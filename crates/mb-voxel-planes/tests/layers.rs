//! The modules of this crate import downwards only (the order is `layers.txt`).

#[test]
fn modules_import_downwards_only() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    if let Err(report) = mb_layering::check_crate(dir) {
        panic!("{report}");
    }
}
