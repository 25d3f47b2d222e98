//! Unpack a downloaded archive (`.tar.gz`, `.tar`, `.zip`) into a new folder, refusing every
//! entry that would reach outside it.
//!
//! The archives come from addresses this workspace does not control (some over plain http,
//! some without a recorded checksum), so each entry is checked here, before anything is
//! written, instead of trusting the tar and zip crates' own guards:
//!
//! - its name must be relative and free of `..` components (`/etc/x`, `C:\x`, `a/../../x` are
//!   refused);
//! - a symbolic or hard link must point inside the destination, resolved lexically from the
//!   link's own folder (symlinks) or the archive's root (hard links);
//! - no entry may be written through a symbolic link an earlier entry created (a link to `/`
//!   followed by `link/etc/x` is refused even though the link itself stayed inside), nor
//!   replace one;
//! - once every entry is out, each symbolic link must resolve, through the links beside it, to
//!   a file or folder inside the destination (`s -> .` then `t -> s/..` passes the lexical
//!   check but reaches the destination's parent);
//! - devices, FIFOs and sparse files are refused.
//!
//! Every refusal is a [`DatasetError::Archive`] naming the archive, the entry and why. Files
//! are written with `mb_atomic::write`.

use std::io::Read;
use std::path::{Component, Path, PathBuf};

use crate::manifest::ArchiveKind;
use crate::DatasetError;

/// Unpack `archive` into the (new) folder `dest`, refusing entries that escape it (see the
/// module documentation).
///
/// # Errors
/// [`DatasetError::Io`] when `dest` cannot be created or read back,
/// [`DatasetError::Archive`] for a damaged archive or a refused entry (its name and the reason
/// in the message).
pub fn unpack(archive: &Path, kind: ArchiveKind, dest: &Path) -> Result<(), DatasetError> {
    std::fs::create_dir_all(dest).map_err(|source| DatasetError::Io {
        path: dest.to_path_buf(),
        source,
    })?;
    let file = std::fs::File::open(archive).map_err(|source| DatasetError::Io {
        path: archive.to_path_buf(),
        source,
    })?;
    let reader = std::io::BufReader::new(file);
    let mut out = Unpacker {
        archive,
        dest,
        index: 0,
        links: Vec::new(),
    };
    match kind {
        ArchiveKind::TarGz => out.tar(tar::Archive::new(flate2::read::GzDecoder::new(reader)))?,
        ArchiveKind::Tar => out.tar(tar::Archive::new(reader))?,
        ArchiveKind::Zip => out.zip(reader)?,
    }
    out.links_resolve_inside()
}

/// What an entry is, after its type has been read.
enum Kind {
    Dir,
    File,
    Symlink(String),
    HardLink(String),
}

struct Unpacker<'a> {
    archive: &'a Path,
    dest: &'a Path,
    /// Number of the entry being unpacked, from 1 (for the messages).
    index: usize,
    /// The symbolic links written: entry number, entry name, path relative to `dest`.
    links: Vec<(usize, String, PathBuf)>,
}

impl Unpacker<'_> {
    fn damaged(&self, message: impl std::fmt::Display) -> DatasetError {
        DatasetError::Archive {
            path: self.archive.to_path_buf(),
            message: message.to_string(),
        }
    }

    fn refuse(&self, name: &str, why: impl std::fmt::Display) -> DatasetError {
        self.refuse_at(self.index, name, why)
    }

    fn refuse_at(&self, index: usize, name: &str, why: impl std::fmt::Display) -> DatasetError {
        DatasetError::Archive {
            path: self.archive.to_path_buf(),
            message: format!("refusing entry {index} `{name}`: {why}"),
        }
    }

    fn tar<R: Read>(&mut self, mut archive: tar::Archive<R>) -> Result<(), DatasetError> {
        let entries = archive.entries().map_err(|e| self.damaged(e))?;
        for entry in entries {
            self.index += 1;
            let mut entry =
                entry.map_err(|e| self.damaged(format!("entry {}: {e}", self.index)))?;
            let name = String::from_utf8_lossy(&entry.path_bytes()).into_owned();
            let link = || {
                entry
                    .link_name_bytes()
                    .map(|l| String::from_utf8_lossy(&l).into_owned())
                    .unwrap_or_default()
            };
            use tar::EntryType as T;
            let kind = match entry.header().entry_type() {
                // Old tars mark folders only by a trailing slash.
                T::Regular | T::Continuous if name.ends_with('/') => Kind::Dir,
                T::Regular | T::Continuous => Kind::File,
                T::Directory => Kind::Dir,
                T::Symlink => Kind::Symlink(link()),
                T::Link => Kind::HardLink(link()),
                // Metadata for the entries after it; nothing to write.
                T::XGlobalHeader | T::XHeader | T::GNULongName | T::GNULongLink => continue,
                other => {
                    return Err(self.refuse(&name, format!("unsupported entry type {other:?}")))
                }
            };
            self.entry(&name, kind, &mut entry)?;
        }
        Ok(())
    }

    fn zip<R: Read + std::io::Seek>(&mut self, reader: R) -> Result<(), DatasetError> {
        let mut archive = zip::ZipArchive::new(reader).map_err(|e| self.damaged(e))?;
        for i in 0..archive.len() {
            self.index = i + 1;
            let mut file = archive
                .by_index(i)
                .map_err(|e| self.damaged(format!("entry {}: {e}", self.index)))?;
            let name = file.name().to_string();
            let kind = if file.is_symlink() {
                // A zip symlink's content is its target.
                let mut target = String::new();
                file.read_to_string(&mut target)
                    .map_err(|e| self.refuse(&name, format!("unreadable link target: {e}")))?;
                Kind::Symlink(target)
            } else if file.is_dir() {
                Kind::Dir
            } else {
                Kind::File
            };
            self.entry(&name, kind, &mut file)?;
        }
        Ok(())
    }

    /// Check one entry and write it.
    fn entry(&mut self, name: &str, kind: Kind, data: &mut dyn Read) -> Result<(), DatasetError> {
        let rel = relative(name).map_err(|why| self.refuse(name, why))?;
        if rel.as_os_str().is_empty() {
            // `./` or `/`-only names: the destination itself.
            return match kind {
                Kind::Dir => Ok(()),
                _ => Err(self.refuse(name, "names the destination folder itself")),
            };
        }
        self.no_symlink_on_the_way(name, &rel)?;
        let path = self.dest.join(&rel);
        let io = |source| DatasetError::Io {
            path: path.clone(),
            source,
        };
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent).map_err(|source| DatasetError::Io {
                path: parent.to_path_buf(),
                source,
            })?;
        }
        match kind {
            Kind::Dir => std::fs::create_dir_all(&path).map_err(io),
            Kind::File => mb_atomic::write(&path, |f| std::io::copy(data, f).map(|_| ()))
                .map(|_| ())
                .map_err(|e| self.refuse(name, format!("cannot write {}: {e}", path.display()))),
            Kind::Symlink(target) => {
                // A symlink's target is relative to the folder that holds the link.
                let base = rel.parent().unwrap_or(Path::new(""));
                inside(base, &target).map_err(|why| {
                    self.refuse(name, format!("symbolic link to `{target}` {why}"))
                })?;
                symlink(&target, &path).map_err(|e| self.refuse(name, e))?;
                self.links.push((self.index, name.to_string(), rel));
                Ok(())
            }
            Kind::HardLink(target) => {
                // A hard link's target is a name in the archive, relative to its root.
                let within = inside(Path::new(""), &target)
                    .map_err(|why| self.refuse(name, format!("hard link to `{target}` {why}")))?;
                self.no_symlink_on_the_way(name, &within)?;
                let source = self.dest.join(&within);
                let is_file = std::fs::symlink_metadata(&source).is_ok_and(|m| m.is_file());
                if !is_file {
                    return Err(self.refuse(
                        name,
                        format!("hard link to `{target}`, which is not a file unpacked before it"),
                    ));
                }
                std::fs::hard_link(&source, &path).map_err(io)
            }
        }
    }

    /// The check after the last entry: every symbolic link resolves, following the links it
    /// passes through as the OS does, to something inside `dest`. The lexical check of each
    /// target when it was written cannot see a chain (`s -> .`, then `t -> s/..`), nor a link
    /// whose target a later entry made a link; a link that resolves to nothing is refused
    /// too, since where it would point depends on what appears later.
    fn links_resolve_inside(&self) -> Result<(), DatasetError> {
        if self.links.is_empty() {
            return Ok(());
        }
        let root = std::fs::canonicalize(self.dest).map_err(|source| DatasetError::Io {
            path: self.dest.to_path_buf(),
            source,
        })?;
        for (index, name, rel) in &self.links {
            let path = self.dest.join(rel);
            let target = std::fs::read_link(&path)
                .map(|t| t.display().to_string())
                .unwrap_or_default();
            match std::fs::canonicalize(&path) {
                Ok(resolved) if resolved.starts_with(&root) => {}
                Ok(resolved) => {
                    return Err(self.refuse_at(
                        *index,
                        name,
                        format!(
                            "symbolic link to `{target}` resolves, through the links beside it, \
                             to {} outside the destination",
                            resolved.display()
                        ),
                    ))
                }
                Err(e) => {
                    return Err(self.refuse_at(
                        *index,
                        name,
                        format!("symbolic link to `{target}` resolves to nothing unpacked ({e})"),
                    ))
                }
            }
        }
        Ok(())
    }

    /// Refuse when a folder on the way to `rel`, or `rel` itself, is a symbolic link (one an
    /// earlier entry created: the destination started empty).
    fn no_symlink_on_the_way(&self, name: &str, rel: &Path) -> Result<(), DatasetError> {
        let mut at = self.dest.to_path_buf();
        let mut shown = PathBuf::new();
        for c in rel.components() {
            at.push(c);
            shown.push(c);
            match std::fs::symlink_metadata(&at) {
                Ok(m) if m.file_type().is_symlink() => {
                    return Err(self.refuse(
                        name,
                        format!(
                            "it would be written through the symbolic link `{}` an earlier entry created",
                            shown.display()
                        ),
                    ));
                }
                Ok(_) => {}
                // Not there yet: nothing below it can be a link either.
                Err(_) => return Ok(()),
            }
        }
        Ok(())
    }
}

/// The entry name as a relative path, or why it is refused.
fn relative(name: &str) -> Result<PathBuf, String> {
    if name.contains('\0') {
        return Err("its name holds a NUL byte".into());
    }
    if name.starts_with('/') || name.starts_with('\\') || has_drive(name) {
        return Err("an absolute path".into());
    }
    let mut rel = PathBuf::new();
    // Backslashes separate folders in zips written on Windows: split on both so that
    // `..\x` cannot hide a parent component.
    for part in name.split(['/', '\\']) {
        match part {
            "" | "." => {}
            ".." => return Err("a `..` component leaves the destination".into()),
            p => rel.push(p),
        }
    }
    // `Path` may still see a prefix or root in a component on some platforms.
    if rel.components().any(|c| !matches!(c, Component::Normal(_))) {
        return Err("an absolute path".into());
    }
    Ok(rel)
}

/// `C:` at the start of a name (a Windows drive).
fn has_drive(name: &str) -> bool {
    let b = name.as_bytes();
    b.len() >= 2 && b[0].is_ascii_alphabetic() && b[1] == b':'
}

/// Resolve link `target` lexically from `base` (a folder relative to the destination); the
/// path it reaches, relative to the destination, or why it escapes.
fn inside(base: &Path, target: &str) -> Result<PathBuf, String> {
    if target.is_empty() {
        return Err("is empty".into());
    }
    if target.starts_with('/') || target.starts_with('\\') || has_drive(target) {
        return Err("points to an absolute path outside the destination".into());
    }
    let mut at: Vec<String> = base
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    for part in target.split(['/', '\\']) {
        match part {
            "" | "." => {}
            ".." => {
                if at.pop().is_none() {
                    return Err("points outside the destination".into());
                }
            }
            p => at.push(p.to_string()),
        }
    }
    Ok(at.iter().collect())
}

#[cfg(unix)]
fn symlink(target: &str, path: &Path) -> std::io::Result<()> {
    std::os::unix::fs::symlink(target, path)
}

#[cfg(not(unix))]
fn symlink(_target: &str, path: &Path) -> std::io::Result<()> {
    Err(std::io::Error::other(format!(
        "cannot create the symbolic link {} on this platform",
        path.display()
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_link_targets() {
        assert_eq!(relative("a/./b/").unwrap(), Path::new("a/b"));
        assert!(relative("../x").unwrap_err().contains(".."));
        assert!(relative("a/../../x").is_err());
        assert!(relative("a\\..\\x").is_err());
        assert!(relative("/etc/x").unwrap_err().contains("absolute"));
        assert!(relative("C:/x").unwrap_err().contains("absolute"));
        assert_eq!(inside(Path::new("a/b"), "../c").unwrap(), Path::new("a/c"));
        assert!(inside(Path::new("a"), "../../x").is_err());
        assert!(inside(Path::new(""), "/etc").is_err());
    }
}
