//! The modules of mb-io import downwards only (the order is `layers.txt`): the byte source and
//! chunk types below every format, the formats independent of each other, the dispatch above.

#[test]
fn modules_import_downwards_only() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    if let Err(report) = mb_layering::check_crate(dir) {
        panic!("{report}");
    }
}
