//! Atomic file writes: temporary file in the target's folder, fsync, rename.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

use crate::error::IoError;

/// Write `path` atomically: `write` fills a buffered temporary file created in the same folder
/// (so the final rename stays on one file system); the data is flushed and fsynced, then the
/// file is renamed over `path`. On any error, including one returned by `write`, the temporary
/// file is removed and an existing `path` is left untouched, so readers never see a truncated
/// file. Returns the number of bytes written.
///
/// The new file gets the permissions of the file it replaces, or `0o644` on Unix when there was
/// none (a temporary file is created `0o600`).
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("report.csv");
/// let n = mb_io::atomic_write(&path, |w| {
///     use std::io::Write;
///     writeln!(w, "a,b")
/// })
/// .unwrap();
/// assert_eq!(n, 4);
/// assert_eq!(std::fs::read_to_string(&path).unwrap(), "a,b\n");
/// ```
pub fn atomic_write<F>(path: &Path, write: F) -> Result<u64, IoError>
where
    F: FnOnce(&mut BufWriter<File>) -> std::io::Result<()>,
{
    let werr = |source: std::io::Error| IoError::Write {
        path: path.to_path_buf(),
        source,
    };
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let tmp = tempfile::Builder::new()
        .prefix(&format!(".{name}."))
        .suffix(".tmp")
        .tempfile_in(dir)
        .map_err(werr)?;
    let file = tmp.as_file().try_clone().map_err(werr)?;
    let mut w = BufWriter::with_capacity(1 << 20, file);
    write(&mut w).map_err(werr)?;
    w.flush().map_err(werr)?;
    let file = w.into_inner().map_err(|e| werr(e.into_error()))?;
    file.sync_all().map_err(werr)?;
    let bytes = file.metadata().map_err(werr)?.len();
    drop(file);
    let perms = match std::fs::metadata(path) {
        Ok(m) => Some(m.permissions()),
        Err(_) => default_permissions(),
    };
    if let Some(p) = perms {
        // Best effort: a failure here must not lose the data.
        let _ = std::fs::set_permissions(tmp.path(), p);
    }
    tmp.persist(path).map_err(|e| werr(e.error))?;
    // Make the rename durable (best effort; not all platforms can open a directory).
    if let Ok(d) = File::open(dir) {
        let _ = d.sync_all();
    }
    Ok(bytes)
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
