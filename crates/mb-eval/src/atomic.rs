//! Atomic file writes for plots and renders: [`mb_atomic::write`] with the error as an
//! [`EvalError`] naming the file.

use std::path::Path;

use crate::error::EvalError;

/// Write `bytes` to `path` atomically (readers see the old file or the whole new one).
///
/// # Errors
/// [`EvalError::Io`] when the folder does not exist or is not writable, or a write, fsync or
/// rename fails.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), EvalError> {
    mb_atomic::write_bytes(path, bytes)
        .map(drop)
        .map_err(|source| EvalError::Io {
            path: path.to_path_buf(),
            source,
        })
}
