//! # mb-atomic: the workspace's one atomic file writer
//!
//! Every file the meshbench tools write — meshes, CSV, reports, plots, renders, voxel maps,
//! simulated scans, downloads — goes through [`write`], so an interrupted or failing run never
//! leaves a truncated file behind and never damages the file it was replacing:
//!
//! 1. the data is written into a temporary file created in the target's own folder (so the
//!    final rename stays on one file system), buffered;
//! 2. the buffer is flushed and the file fsynced;
//! 3. the temporary file gets the permissions of the file it replaces (or `0o644` on Unix)
//!    and is renamed over the target, then the folder is fsynced (best effort);
//! 4. on any error — from the caller's writer callback included — the temporary file is
//!    removed and the target is left as it was.
//!
//! Errors are plain [`std::io::Error`]s whose message names the step that failed; callers wrap
//! them in their own error type with the path.
//!
//! ```
//! let dir = tempfile::tempdir().unwrap();
//! let path = dir.path().join("report.csv");
//! let n = mb_atomic::write(&path, |w| {
//!     use std::io::Write;
//!     writeln!(w, "a,b")
//! })
//! .unwrap();
//! assert_eq!(n, 4);
//! assert_eq!(std::fs::read_to_string(&path).unwrap(), "a,b\n");
//!
//! // A failing writer leaves the old file and no temporary file.
//! let failed = mb_atomic::write(&path, |_| Err(std::io::Error::other("disk on fire")));
//! assert!(failed.is_err());
//! assert_eq!(std::fs::read_to_string(&path).unwrap(), "a,b\n");
//! assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
//! ```

use std::fs::File;
use std::io::{BufWriter, Error, Write};
use std::path::Path;

/// The writer a [`write`] callback fills: a 1 MiB buffer over the temporary file.
pub type AtomicWriter = BufWriter<File>;

/// Write `path` atomically; `fill` writes the content. Returns the number of bytes written.
///
/// # Errors
/// The folder does not exist or is not writable, `fill` failed, or the flush, fsync or rename
/// failed; the message says which. `path` is then unchanged and no temporary file remains.
pub fn write<F>(path: &Path, fill: F) -> Result<u64, Error>
where
    F: FnOnce(&mut AtomicWriter) -> std::io::Result<()>,
{
    let step = |what: &'static str| move |e: Error| Error::new(e.kind(), format!("{what}: {e}"));
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    // Dropping `tmp` on any early return removes the temporary file.
    let tmp = tempfile::Builder::new()
        .prefix(&format!(".{name}."))
        .suffix(".tmp")
        .tempfile_in(dir)
        .map_err(step("cannot create a temporary file in the folder"))?;
    let file = tmp
        .as_file()
        .try_clone()
        .map_err(step("cannot open the temporary file"))?;
    let mut w = BufWriter::with_capacity(1 << 20, file);
    fill(&mut w)?;
    w.flush().map_err(step("cannot flush"))?;
    let file = w
        .into_inner()
        .map_err(|e| step("cannot flush")(e.into_error()))?;
    file.sync_all().map_err(step("cannot fsync"))?;
    let bytes = file.metadata().map_err(step("cannot stat"))?.len();
    drop(file);
    let perms = match std::fs::metadata(path) {
        Ok(m) => Some(m.permissions()),
        Err(_) => default_permissions(),
    };
    if let Some(p) = perms {
        // Best effort: a failure here must not lose the data.
        let _ = std::fs::set_permissions(tmp.path(), p);
    }
    tmp.persist(path)
        .map_err(|e| step("cannot rename the temporary file over the target")(e.error))?;
    // Make the rename durable (best effort; not every platform can open a folder).
    if let Ok(d) = File::open(dir) {
        let _ = d.sync_all();
    }
    Ok(bytes)
}

/// [`write`] of a byte slice.
///
/// # Errors
/// As [`write`].
pub fn write_bytes(path: &Path, bytes: &[u8]) -> Result<u64, Error> {
    write(path, |w| w.write_all(bytes))
}

#[cfg(unix)]
fn default_permissions() -> Option<std::fs::Permissions> {
    use std::os::unix::fs::PermissionsExt;
    Some(std::fs::Permissions::from_mode(0o644))
}

#[cfg(not(unix))]
fn default_permissions() -> Option<std::fs::Permissions> {
    None
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn replaces_the_old_file_whole_and_keeps_its_permissions() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("mesh.ply");
        write_bytes(&path, b"old").unwrap();
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            assert_eq!(
                std::fs::metadata(&path).unwrap().permissions().mode() & 0o777,
                0o644
            );
            std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o600)).unwrap();
        }
        let n = write(&path, |w| w.write_all(&vec![7u8; 3 << 20])).unwrap();
        assert_eq!(n, 3 << 20);
        assert_eq!(std::fs::read(&path).unwrap(), vec![7u8; 3 << 20]);
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            assert_eq!(
                std::fs::metadata(&path).unwrap().permissions().mode() & 0o777,
                0o600
            );
        }
    }

    #[test]
    fn a_failing_writer_after_partial_output_leaves_nothing_behind() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("new.csv");
        let e = write(&path, |w| {
            w.write_all(&[1u8; 5 << 20])?;
            Err(Error::other("interrupted"))
        })
        .unwrap_err();
        assert!(e.to_string().contains("interrupted"));
        assert!(!path.exists());
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
    }

    #[test]
    fn a_missing_folder_is_an_error_that_says_so() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("no/such/folder/out.ply");
        let e = write_bytes(&path, b"x").unwrap_err();
        assert!(e.to_string().contains("temporary file"), "{e}");
    }
}
