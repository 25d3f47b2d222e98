//! Atomic file writes for the readers' and writers' callers: [`mb_atomic::write`] with the
//! error as an [`IoError`] naming the file.

use std::path::Path;

use crate::error::IoError;

/// Write `path` atomically through [`mb_atomic::write`] (temporary file in the same folder,
/// fsync, rename; on any error the temporary file is removed and `path` is left untouched).
/// Returns the number of bytes written.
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
    F: FnOnce(&mut mb_atomic::AtomicWriter) -> std::io::Result<()>,
{
    mb_atomic::write(path, write).map_err(|source| IoError::Write {
        path: path.to_path_buf(),
        source,
    })
}
