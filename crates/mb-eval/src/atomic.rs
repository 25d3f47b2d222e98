//! Atomic file writes: a temporary file in the destination's directory, then a rename.

use std::io::Write;
use std::path::Path;

use crate::error::EvalError;

/// Write `bytes` to `path` atomically (readers see the old file or the whole new one).
///
/// # Errors
/// [`EvalError::Io`] when the directory does not exist or is not writable.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), EvalError> {
    write_atomic_with(path, |f| f.write_all(bytes))
}

/// Write `path` atomically through a writer callback.
///
/// # Errors
/// [`EvalError::Io`] from the callback, the temporary file or the rename.
pub fn write_atomic_with(
    path: &Path,
    write: impl FnOnce(&mut std::io::BufWriter<&mut std::fs::File>) -> std::io::Result<()>,
) -> Result<(), EvalError> {
    let io = |source| EvalError::Io {
        path: path.to_path_buf(),
        source,
    };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let mut tmp = tempfile::Builder::new()
        .prefix(".mb-eval-")
        .suffix(".tmp")
        .tempfile_in(dir)
        .map_err(io)?;
    {
        let mut w = std::io::BufWriter::new(tmp.as_file_mut());
        write(&mut w).map_err(io)?;
        w.flush().map_err(io)?;
    }
    tmp.persist(path).map_err(|e| io(e.error))?;
    Ok(())
}
