//! Download, verify, unpack and check a real dataset, atomically.
//!
//! Everything happens inside a work folder under `<cache>/.partial/`; the unpacked data are
//! renamed to `<cache>/real/NAME/` only after the checksum matched (the manifest's, or the one
//! trusted on first use, [`crate::trust`]), the archive unpacked completely with no entry
//! escaping the work folder ([`crate::unpack`]) and `mb_io::read_input` read the scans. Any failure drops the work
//! folder, so the final location never holds a half-unpacked set.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::time::Duration;

use sha2::{Digest, Sha256};

use crate::manifest::Manifest;
use crate::registry::{ensure_cache_dir, partial_dir, present_real_dir, real_dir, FETCH_MARKER};
use crate::DatasetError;

pub use crate::unpack::unpack;

/// Fetch `manifest`'s real data into the cache (a no-op when already present) and return the
/// folder holding the `scanNNN.3d` files. `progress(bytes_so_far, total_if_known)` is called
/// while downloading; warnings (a checksum trusted on first use) go to stderr.
pub fn fetch(
    manifest: &Manifest,
    cache_dir: &Path,
    progress: &dyn Fn(u64, Option<u64>),
) -> Result<PathBuf, DatasetError> {
    fetch_with(manifest, cache_dir, progress, &|w| {
        eprintln!("warning: {w}")
    })
}

/// [`fetch`], handing each warning to `warn` instead of printing it.
///
/// Without a checksum in the manifest, the download is checked against the digest recorded
/// on first use ([`crate::trust`]); when none is recorded, the digest of this download is
/// recorded once the archive has unpacked and read, and `warn` says it is trusted on first use.
pub fn fetch_with(
    manifest: &Manifest,
    cache_dir: &Path,
    progress: &dyn Fn(u64, Option<u64>),
    warn: &dyn Fn(&str),
) -> Result<PathBuf, DatasetError> {
    let source = manifest
        .source
        .as_ref()
        .ok_or_else(|| DatasetError::NoSource {
            name: manifest.name.clone(),
        })?;
    if let Some(d) = present_real_dir(manifest, cache_dir) {
        return scan_folder(&d);
    }
    let kind = manifest
        .archive_kind()
        .ok_or_else(|| DatasetError::Manifest {
            path: PathBuf::from(format!("{}.toml", manifest.name)),
            message: "unknown archive kind".into(),
        })?;
    ensure_cache_dir(cache_dir)?;
    let partial = partial_dir(cache_dir);
    std::fs::create_dir_all(&partial).map_err(|source| DatasetError::Io {
        path: partial.clone(),
        source,
    })?;
    let work = tempfile::Builder::new()
        .prefix(&format!("fetch-{}-", manifest.name))
        .tempdir_in(&partial)
        .map_err(|source| DatasetError::Io {
            path: partial.clone(),
            source,
        })?;
    let archive = work.path().join(format!("archive.{}", kind.extension()));
    let mut errors = Vec::new();
    let mut fetched = None;
    for url in std::iter::once(&source.url).chain(source.mirrors.iter()) {
        match download(url, &archive, progress) {
            Ok(sha) => {
                fetched = Some((url.clone(), sha));
                break;
            }
            Err(e) => errors.push(e),
        }
    }
    let Some((url, actual)) = fetched else {
        return Err(if errors.len() == 1 {
            errors.remove(0)
        } else {
            DatasetError::AllSourcesFailed {
                name: manifest.name.clone(),
                errors: errors
                    .iter()
                    .map(|e| format!("  - {e}"))
                    .collect::<Vec<_>>()
                    .join("\n"),
            }
        });
    };
    // A manifest checksum verifies; without one, the digest trusted on first use does.
    let first_use = match manifest.sha256() {
        Some(expected) => {
            if !expected.eq_ignore_ascii_case(&actual) {
                return Err(DatasetError::ChecksumMismatch {
                    url,
                    expected: expected.to_ascii_lowercase(),
                    actual,
                });
            }
            false
        }
        None => !crate::trust::check(cache_dir, &manifest.name, &url, &actual)?,
    };
    let data = work.path().join("data");
    unpack(&archive, kind, &data)?;
    let scans = scan_folder(&data)?;
    // The scans must read before they are moved into place.
    mb_io::read_input(&scans, &manifest.read_options()).map_err(|source| DatasetError::Read {
        path: scans.clone(),
        source: Box::new(source),
    })?;
    let rel = scans
        .strip_prefix(&data)
        .unwrap_or(Path::new(""))
        .to_path_buf();
    let marker = serde_json::json!({
        "name": manifest.name,
        "url": url,
        "sha256": actual,
        "sha256_verified": manifest.sha256().is_some(),
        "scan_folder": rel,
    });
    mb_atomic::write_bytes(&data.join(FETCH_MARKER), marker.to_string().as_bytes()).map_err(
        |source| DatasetError::Io {
            path: data.join(FETCH_MARKER),
            source,
        },
    )?;
    if first_use {
        // Recorded only now that the archive unpacked and its scans read.
        warn(&crate::trust::record(
            cache_dir,
            &manifest.name,
            &url,
            &actual,
        )?);
    }
    let fin = real_dir(cache_dir, &manifest.name);
    if let Some(parent) = fin.parent() {
        std::fs::create_dir_all(parent).map_err(|source| DatasetError::Io {
            path: parent.to_path_buf(),
            source,
        })?;
    }
    if fin.exists() && !fin.join(FETCH_MARKER).is_file() {
        // An incomplete leftover of an older tool: replace it.
        std::fs::remove_dir_all(&fin).map_err(|source| DatasetError::Io {
            path: fin.clone(),
            source,
        })?;
    }
    if let Err(source) = std::fs::rename(&data, &fin) {
        // Another process may have completed the same fetch meanwhile.
        if present_real_dir(manifest, cache_dir).is_none() {
            return Err(DatasetError::Io { path: fin, source });
        }
    }
    drop(work);
    scan_folder(&fin)
}

/// Download `url` to `dest`, streaming through SHA-256; returns the hex digest. Fails when the
/// body ends before its announced length.
pub fn download(
    url: &str,
    dest: &Path,
    progress: &dyn Fn(u64, Option<u64>),
) -> Result<String, DatasetError> {
    let err = |message: String| DatasetError::Download {
        url: url.to_string(),
        message,
    };
    let config = ureq::Agent::config_builder()
        .timeout_connect(Some(Duration::from_secs(20)))
        .timeout_recv_response(Some(Duration::from_secs(60)))
        .build();
    let agent: ureq::Agent = config.into();
    let response = agent.get(url).call().map_err(|e| err(e.to_string()))?;
    let total = response
        .headers()
        .get("content-length")
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.trim().parse::<u64>().ok());
    let mut reader = response.into_body().into_reader();
    let mut hasher = Sha256::new();
    let mut got: u64 = 0;
    // A failed connection is told apart from a failed write: the callback parks it here.
    let mut network: Option<DatasetError> = None;
    let written = mb_atomic::write(dest, |file| {
        let mut buf = vec![0u8; 1 << 16];
        loop {
            let n = match reader.read(&mut buf) {
                Ok(0) => return Ok(()),
                Ok(n) => n,
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                Err(e) => {
                    network = Some(err(format!("connection failed after {got} bytes: {e}")));
                    return Err(std::io::Error::other("download interrupted"));
                }
            };
            hasher.update(&buf[..n]);
            file.write_all(&buf[..n])?;
            got += n as u64;
            progress(got, total);
        }
    });
    if let Some(e) = network {
        return Err(e);
    }
    written.map_err(|source| DatasetError::Io {
        path: dest.to_path_buf(),
        source,
    })?;
    if let Some(t) = total {
        if got != t {
            return Err(DatasetError::Truncated {
                url: url.to_string(),
                got,
                expected: t,
            });
        }
    }
    Ok(hex(&hasher.finalize()))
}

/// Lower-case hex of bytes.
pub fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// SHA-256 of a file, lower-case hex.
pub fn sha256_file(path: &Path) -> Result<String, DatasetError> {
    let mut f = std::fs::File::open(path).map_err(|source| DatasetError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let mut h = Sha256::new();
    std::io::copy(&mut f, &mut h).map_err(|source| DatasetError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    Ok(hex(&h.finalize()))
}

fn is_scan_file(p: &Path) -> bool {
    let Some(name) = p.file_name().and_then(|n| n.to_str()) else {
        return false;
    };
    name.strip_prefix("scan")
        .and_then(|r| r.strip_suffix(".3d"))
        .is_some_and(|d| !d.is_empty() && d.chars().all(|c| c.is_ascii_digit()))
}

/// The first folder (breadth-first, sorted, depth ≤ 4) under `root` holding `scanNNN.3d` files.
pub fn scan_folder(root: &Path) -> Result<PathBuf, DatasetError> {
    let mut level = vec![root.to_path_buf()];
    for _ in 0..=4 {
        let mut next = Vec::new();
        for dir in &level {
            let Ok(rd) = std::fs::read_dir(dir) else {
                continue;
            };
            let mut entries: Vec<PathBuf> = rd.filter_map(|e| e.ok().map(|e| e.path())).collect();
            entries.sort();
            if entries.iter().any(|p| p.is_file() && is_scan_file(p)) {
                return Ok(dir.clone());
            }
            next.extend(entries.into_iter().filter(|p| p.is_dir()));
        }
        level = next;
    }
    Err(DatasetError::ArchiveLayout {
        path: root.to_path_buf(),
    })
}
