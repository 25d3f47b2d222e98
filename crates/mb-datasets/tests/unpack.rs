//! Unpacking refuses every archive entry that would reach outside the destination, naming the
//! entry: `..` components, absolute paths, symbolic and hard links pointing outside, and files
//! written through a symbolic link an earlier entry created. The archives are crafted here
//! (tar headers written byte by byte, so the tar crate's own path checks are bypassed, and zips
//! with the zip crate); a sentinel folder beside the destination must stay untouched.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::io::Write;
use std::path::PathBuf;

use mb_datasets::manifest::ArchiveKind;
use mb_datasets::unpack::unpack;
use mb_datasets::DatasetError;

/// A tar entry: name, type, link target ("" for none), content.
type Entry<'a> = (&'a str, tar::EntryType, &'a str, &'a [u8]);

/// A tar archive with the names and link targets written straight into the headers.
fn tar_raw(entries: &[Entry<'_>]) -> Vec<u8> {
    let mut b = tar::Builder::new(Vec::new());
    for &(name, kind, link, data) in entries {
        let mut h = tar::Header::new_gnu();
        let old = h.as_old_mut();
        old.name[..name.len()].copy_from_slice(name.as_bytes());
        old.linkname[..link.len()].copy_from_slice(link.as_bytes());
        h.set_entry_type(kind);
        h.set_size(data.len() as u64);
        h.set_mode(if kind == tar::EntryType::Directory {
            0o755
        } else {
            0o644
        });
        h.set_cksum();
        b.append(&h, data).unwrap();
    }
    b.into_inner().unwrap()
}

enum Z<'a> {
    File(&'a str, &'a [u8]),
    Dir(&'a str),
    Link(&'a str, &'a str),
}

fn zip_raw(entries: &[Z<'_>]) -> Vec<u8> {
    let mut w = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let opts = zip::write::SimpleFileOptions::default();
    for e in entries {
        match e {
            Z::File(name, data) => {
                w.start_file(*name, opts).unwrap();
                w.write_all(data).unwrap();
            }
            Z::Dir(name) => w.add_directory(*name, opts).unwrap(),
            Z::Link(name, target) => w.add_symlink(*name, *target, opts).unwrap(),
        }
    }
    w.finish().unwrap().into_inner()
}

/// `tmp/outside/sentinel.txt` (must stay as it is) and the destination `tmp/work/data`.
struct Scene {
    tmp: tempfile::TempDir,
}

impl Scene {
    fn new() -> Self {
        let tmp = tempfile::tempdir().unwrap();
        std::fs::create_dir_all(tmp.path().join("outside")).unwrap();
        std::fs::write(tmp.path().join("outside/sentinel.txt"), "untouched").unwrap();
        std::fs::create_dir_all(tmp.path().join("work")).unwrap();
        Self { tmp }
    }
    fn outside(&self) -> PathBuf {
        self.tmp.path().join("outside")
    }
    fn dest(&self) -> PathBuf {
        self.tmp.path().join("work/data")
    }
    /// Unpack `bytes` as `kind`.
    fn unpack(&self, bytes: &[u8], kind: ArchiveKind) -> Result<(), DatasetError> {
        let archive = self.tmp.path().join("work/archive");
        std::fs::write(&archive, bytes).unwrap();
        unpack(&archive, kind, &self.dest())
    }
    /// Nothing was written outside `work/`: `outside/` holds the sentinel only, unchanged.
    fn assert_outside_untouched(&self) {
        let mut top: Vec<_> = std::fs::read_dir(self.tmp.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        top.sort();
        assert_eq!(top, ["outside", "work"]);
        let inside: Vec<_> = std::fs::read_dir(self.outside())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(inside, ["sentinel.txt"]);
        assert_eq!(
            std::fs::read_to_string(self.outside().join("sentinel.txt")).unwrap(),
            "untouched"
        );
    }
}

/// The error refuses entry `name` and says `why`.
fn assert_refused(r: Result<(), DatasetError>, name: &str, why: &str) {
    let e = r.expect_err("the archive must be refused");
    let m = e.to_string();
    println!("{m}");
    assert!(matches!(e, DatasetError::Archive { .. }), "{m}");
    assert!(m.contains("refusing entry"), "{m}");
    assert!(m.contains(&format!("`{name}`")), "the entry is named: {m}");
    assert!(m.contains(why), "`{why}` in: {m}");
}

use tar::EntryType as T;

#[test]
fn tar_parent_components_are_refused() {
    let s = Scene::new();
    let r = s.unpack(
        &tar_raw(&[
            ("ok.txt", T::Regular, "", b"fine"),
            ("../../outside/evil.txt", T::Regular, "", b"evil"),
        ]),
        ArchiveKind::Tar,
    );
    assert_refused(r, "../../outside/evil.txt", "`..` component");
    s.assert_outside_untouched();
}

#[test]
fn tar_absolute_paths_are_refused() {
    let s = Scene::new();
    let evil = s.outside().join("evil.txt").display().to_string();
    let r = s.unpack(
        &tar_raw(&[(&evil, T::Regular, "", b"evil")]),
        ArchiveKind::Tar,
    );
    assert_refused(r, &evil, "absolute path");
    s.assert_outside_untouched();
}

#[test]
fn tar_symlinks_pointing_outside_are_refused() {
    for target in ["../../outside", "/"] {
        let s = Scene::new();
        let abs = s.outside().display().to_string();
        let target = if target == "/" { abs.as_str() } else { target };
        let r = s.unpack(
            &tar_raw(&[
                ("link", T::Symlink, target, b""),
                ("link/evil.txt", T::Regular, "", b"evil"),
            ]),
            ArchiveKind::Tar,
        );
        assert_refused(r, "link", &format!("symbolic link to `{target}`"));
        s.assert_outside_untouched();
        assert!(std::fs::symlink_metadata(s.dest().join("link")).is_err());
    }
}

#[test]
fn tar_file_written_through_an_earlier_symlink_is_refused() {
    let s = Scene::new();
    // `up` points inside (to the destination itself), `up/../outside` is the classic chain;
    // `alias/x` goes through a link that stays inside: both refused.
    let r = s.unpack(
        &tar_raw(&[
            ("sub/", T::Directory, "", b""),
            ("sub/up", T::Symlink, "..", b""),
            ("sub/up/evil.txt", T::Regular, "", b"evil"),
        ]),
        ArchiveKind::Tar,
    );
    assert_refused(r, "sub/up/evil.txt", "through the symbolic link `sub/up`");
    assert!(!s.dest().join("evil.txt").exists());
    s.assert_outside_untouched();
    // Replacing the link itself is refused too.
    let s = Scene::new();
    let r = s.unpack(
        &tar_raw(&[
            ("a.txt", T::Regular, "", b"a"),
            ("alias", T::Symlink, "a.txt", b""),
            ("alias", T::Regular, "", b"evil"),
        ]),
        ArchiveKind::Tar,
    );
    assert_refused(r, "alias", "through the symbolic link `alias`");
    assert_eq!(
        std::fs::read_to_string(s.dest().join("a.txt")).unwrap(),
        "a"
    );
}

#[test]
fn tar_hard_links_outside_are_refused() {
    let s = Scene::new();
    let abs = s.outside().join("sentinel.txt").display().to_string();
    for target in ["../outside/sentinel.txt", abs.as_str()] {
        let r = s.unpack(&tar_raw(&[("hl", T::Link, target, b"")]), ArchiveKind::Tar);
        assert_refused(r, "hl", &format!("hard link to `{target}`"));
        s.assert_outside_untouched();
    }
    // A hard link through a symlink an earlier entry made: refused.
    let s = Scene::new();
    let r = s.unpack(
        &tar_raw(&[("out", T::Symlink, ".", b""), ("hl", T::Link, "out/x", b"")]),
        ArchiveKind::Tar,
    );
    assert_refused(r, "hl", "through the symbolic link `out`");
}

#[test]
fn tar_devices_are_refused() {
    let s = Scene::new();
    let r = s.unpack(&tar_raw(&[("fifo", T::Fifo, "", b"")]), ArchiveKind::Tar);
    assert_refused(r, "fifo", "unsupported entry type");
}

#[test]
fn tar_gz_and_links_inside_unpack() {
    let s = Scene::new();
    let tar = tar_raw(&[
        ("./set/", T::Directory, "", b""),
        ("set/a.txt", T::Regular, "", b"alpha"),
        ("set/b.txt", T::Symlink, "a.txt", b""),
        ("set/deeper/c.txt", T::Link, "set/a.txt", b""),
        ("set/deeper/up", T::Symlink, "../a.txt", b""),
    ]);
    let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
    gz.write_all(&tar).unwrap();
    s.unpack(&gz.finish().unwrap(), ArchiveKind::TarGz).unwrap();
    let d = s.dest();
    for f in [
        "set/a.txt",
        "set/b.txt",
        "set/deeper/c.txt",
        "set/deeper/up",
    ] {
        assert_eq!(std::fs::read_to_string(d.join(f)).unwrap(), "alpha", "{f}");
    }
    s.assert_outside_untouched();
}

#[test]
fn zip_parent_components_and_absolute_paths_are_refused() {
    let s = Scene::new();
    let r = s.unpack(
        &zip_raw(&[Z::File("../../outside/evil.txt", b"evil")]),
        ArchiveKind::Zip,
    );
    assert_refused(r, "../../outside/evil.txt", "`..` component");
    s.assert_outside_untouched();
    let r = s.unpack(
        &zip_raw(&[Z::File("..\\..\\outside\\evil.txt", b"evil")]),
        ArchiveKind::Zip,
    );
    assert_refused(r, "..\\..\\outside\\evil.txt", "`..` component");
    let evil = s.outside().join("evil.txt").display().to_string();
    let r = s.unpack(&zip_raw(&[Z::File(&evil, b"evil")]), ArchiveKind::Zip);
    assert_refused(r, &evil, "absolute path");
    s.assert_outside_untouched();
}

#[test]
fn zip_symlinks_outside_and_writes_through_symlinks_are_refused() {
    let s = Scene::new();
    let r = s.unpack(
        &zip_raw(&[
            Z::Link("link", "../../outside"),
            Z::File("link/evil.txt", b"evil"),
        ]),
        ArchiveKind::Zip,
    );
    assert_refused(r, "link", "symbolic link to `../../outside`");
    s.assert_outside_untouched();
    let s = Scene::new();
    let r = s.unpack(
        &zip_raw(&[
            Z::Dir("sub/"),
            Z::Link("alias", "sub"),
            Z::File("alias/evil.txt", b"evil"),
        ]),
        ArchiveKind::Zip,
    );
    assert_refused(r, "alias/evil.txt", "through the symbolic link `alias`");
    assert!(!s.dest().join("sub/evil.txt").exists());
    s.assert_outside_untouched();
}

#[test]
fn refusals_name_the_archive() {
    let s = Scene::new();
    let e = s
        .unpack(&tar_raw(&[("../x", T::Regular, "", b"")]), ArchiveKind::Tar)
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with(&format!(
            "cannot unpack {}",
            s.tmp.path().join("work/archive").display()
        )),
        "{e}"
    );
    assert!(e.contains("entry 1"), "{e}");
}

#[test]
fn symlink_chains_reaching_outside_are_refused() {
    // Each link passes the lexical check on its own; followed as the OS does, `t` reaches
    // the destination's parent (`s` is the destination, `s/..` its parent).
    let cases: [(&[Entry<'_>], &str); 3] = [
        (
            &[("s", T::Symlink, ".", b""), ("t", T::Symlink, "s/..", b"")],
            "t",
        ),
        // The link it goes through comes later in the archive.
        (
            &[
                ("q", T::Symlink, "sub/..", b""),
                ("sub", T::Symlink, ".", b""),
            ],
            "q",
        ),
        (
            &[
                ("d/", T::Directory, "", b""),
                ("d/s", T::Symlink, "..", b""),
                ("d/t", T::Symlink, "s/../../outside", b""),
            ],
            "d/t",
        ),
    ];
    for (entries, refused) in cases {
        let s = Scene::new();
        let r = s.unpack(&tar_raw(entries), ArchiveKind::Tar);
        assert_refused(r, refused, "outside the destination");
        s.assert_outside_untouched();
    }
    let s = Scene::new();
    let r = s.unpack(
        &zip_raw(&[Z::Link("s", "."), Z::Link("t", "s/..")]),
        ArchiveKind::Zip,
    );
    assert_refused(r, "t", "outside the destination");
    s.assert_outside_untouched();
}

#[test]
fn dangling_symlinks_are_refused() {
    let s = Scene::new();
    let r = s.unpack(
        &tar_raw(&[("d", T::Symlink, "not-there", b"")]),
        ArchiveKind::Tar,
    );
    assert_refused(r, "d", "resolves to nothing unpacked");
}
