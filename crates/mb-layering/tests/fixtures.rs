//! The check on small crates written to a temporary folder: it passes a crate whose imports
//! run downwards and fails each kind of reversed import.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::Path;

use mb_layering::{check_crate, LayerReport};

fn write_crate(dir: &Path, layers: &str, files: &[(&str, &str)]) {
    std::fs::create_dir_all(dir.join("src")).unwrap();
    std::fs::write(dir.join("layers.txt"), layers).unwrap();
    for (name, text) in files {
        let path = dir.join("src").join(name);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, text).unwrap();
    }
}

const LAYERS: &str = "# lowest first\nbytes\nply | pcd\nstream\n";

fn good_files() -> Vec<(&'static str, &'static str)> {
    vec![
        (
            "lib.rs",
            "mod bytes;\nmod ply;\nmod pcd;\nmod stream;\npub use stream::open;\n",
        ),
        ("bytes.rs", "pub struct Source;\n"),
        (
            "ply/mod.rs",
            "mod header;\nuse crate::bytes::Source;\n#[cfg(test)]\nmod tests;\n",
        ),
        (
            "ply/header.rs",
            "use super::super::bytes::Source;\nuse super::Other;\n",
        ),
        ("ply/tests.rs", "use crate::stream::open;\n"),
        ("pcd.rs", "use crate::{bytes::Source};\n"),
        ("stream.rs", "use crate::{ply, pcd};\npub fn open() {}\n"),
    ]
}

fn violations(dir: &Path) -> Vec<(String, usize)> {
    match check_crate(dir) {
        Ok(()) => Vec::new(),
        Err(LayerReport::Violations(list)) => list
            .into_iter()
            .map(|v| (v.file.display().to_string(), v.line))
            .collect(),
        Err(other) => panic!("unexpected report: {other}"),
    }
}

#[test]
fn downward_imports_pass() {
    let dir = tempfile::tempdir().unwrap();
    write_crate(dir.path(), LAYERS, &good_files());
    check_crate(dir.path()).unwrap();
}

#[test]
fn a_reversed_import_fails_with_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let mut files = good_files();
    files.push((
        "bytes.rs",
        "pub struct Source;\nfn f() { crate::stream::open(); }\n",
    ));
    write_crate(dir.path(), LAYERS, &files);
    assert_eq!(
        violations(dir.path()),
        vec![("src/bytes.rs".to_string(), 2)]
    );
    let text = check_crate(dir.path()).unwrap_err().to_string();
    assert!(
        text.contains("src/bytes.rs:2") && text.contains("higher layer"),
        "{text}"
    );
}

#[test]
fn a_super_chain_that_climbs_up_fails() {
    let dir = tempfile::tempdir().unwrap();
    let mut files = good_files();
    files.push(("ply/header.rs", "use super::super::stream::open;\n"));
    write_crate(dir.path(), LAYERS, &files);
    assert_eq!(
        violations(dir.path()),
        vec![("src/ply/header.rs".to_string(), 1)]
    );
}

#[test]
fn separated_siblings_may_not_import_each_other() {
    let dir = tempfile::tempdir().unwrap();
    let mut files = good_files();
    files.push(("pcd.rs", "use crate::{bytes::Source, ply::header};\n"));
    write_crate(dir.path(), LAYERS, &files);
    assert_eq!(violations(dir.path()), vec![("src/pcd.rs".to_string(), 1)]);
}

#[test]
fn root_items_and_unplaced_modules_are_reported() {
    let dir = tempfile::tempdir().unwrap();
    let mut files = good_files();
    files.push(("bytes.rs", "use crate::open;\n"));
    files.push(("extra.rs", "pub fn e() {}\n"));
    write_crate(dir.path(), LAYERS, &files);
    let found = violations(dir.path());
    assert_eq!(
        found,
        vec![
            ("src/bytes.rs".to_string(), 1),
            ("src/extra.rs".to_string(), 1)
        ],
        "{found:?}"
    );
}

#[test]
fn a_missing_layers_file_is_reported() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir_all(dir.path().join("src")).unwrap();
    assert!(matches!(
        check_crate(dir.path()),
        Err(LayerReport::Layers(_))
    ));
}
