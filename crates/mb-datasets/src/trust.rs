//! Trust on first use for downloads whose manifest records no checksum: the SHA-256 of the
//! first archive that downloaded, unpacked and read is recorded in the cache
//! (`<cache>/trusted/NAME.sha256`, `sha256sum` format: digest, two spaces, the address), and
//! every later download of that dataset must match it.
//!
//! The record lives beside the data, not inside it, so it outlives removing
//! `<cache>/real/NAME/`. A checksum in the manifest always takes precedence.

use std::path::{Path, PathBuf};

use crate::DatasetError;

/// The file recording the trusted digest of dataset `name`.
pub fn record_path(cache_dir: &Path, name: &str) -> PathBuf {
    cache_dir.join("trusted").join(format!("{name}.sha256"))
}

/// The digest recorded for `name`, if any.
///
/// # Errors
/// [`DatasetError::Io`] when the record exists but cannot be read, [`DatasetError::Cache`]
/// when it holds no 64-digit hex digest.
pub fn recorded(cache_dir: &Path, name: &str) -> Result<Option<String>, DatasetError> {
    let path = record_path(cache_dir, name);
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(source) => return Err(DatasetError::Io { path, source }),
    };
    let digest = text.split_whitespace().next().unwrap_or("");
    if digest.len() != 64 || !digest.bytes().all(|b| b.is_ascii_hexdigit()) {
        return Err(DatasetError::Cache {
            path,
            message: format!(
                "line 1: expected a 64-digit hex SHA-256, found `{digest}`; delete the file to \
                 trust the next download"
            ),
        });
    }
    Ok(Some(digest.to_ascii_lowercase()))
}

/// Check the digest `actual` of a download of `name` from `url` against the recorded one.
/// `Ok(true)`: it matches; `Ok(false)`: nothing is recorded yet (first use).
///
/// # Errors
/// [`DatasetError::TrustedChecksumMismatch`] when a different digest is recorded; as
/// [`recorded`].
pub fn check(cache_dir: &Path, name: &str, url: &str, actual: &str) -> Result<bool, DatasetError> {
    match recorded(cache_dir, name)? {
        None => Ok(false),
        Some(expected) if expected.eq_ignore_ascii_case(actual) => Ok(true),
        Some(expected) => Err(DatasetError::TrustedChecksumMismatch {
            url: url.to_string(),
            expected,
            actual: actual.to_ascii_lowercase(),
            record: record_path(cache_dir, name),
        }),
    }
}

/// Record `digest` of `name`, downloaded from `url`, as trusted (atomically). Returns the
/// warning to show: the digest is trusted because it was the first one seen, not verified.
///
/// # Errors
/// [`DatasetError::Io`] when the record cannot be written.
pub fn record(
    cache_dir: &Path,
    name: &str,
    url: &str,
    digest: &str,
) -> Result<String, DatasetError> {
    let path = record_path(cache_dir, name);
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).map_err(|source| DatasetError::Io {
            path: parent.to_path_buf(),
            source,
        })?;
    }
    let line = format!("{}  {url}\n", digest.to_ascii_lowercase());
    mb_atomic::write_bytes(&path, line.as_bytes()).map_err(|source| DatasetError::Io {
        path: path.clone(),
        source,
    })?;
    Ok(format!(
        "{name}: no checksum is recorded for {url}; trusting it on first use: sha256 {digest} \
         recorded in {} and checked on every later download",
        path.display()
    ))
}
