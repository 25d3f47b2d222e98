//! LAS / LAZ through the `las` crate (scale and offset applied by the crate): the checks made
//! before handing a file to it, and the colour depth rule. The points are read in batches by
//! [`super::cloud`], so a lying header cannot make us allocate its claimed size.

use std::path::Path;

use crate::error::IoError;

/// An error reported by (or about) the `las` crate.
pub(crate) fn las_err(path: &Path, e: impl std::fmt::Display) -> IoError {
    IoError::Las {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// las 0.11 sizes an extended VLR's buffer from its 64-bit length field before reading it, so
/// a 600-byte file claiming a 70 TB EVLR aborted the process on allocation (found by fuzzing;
/// no `catch_unwind` stops that). Check every EVLR header against the file length first, then
/// rewind.
pub(crate) fn check_evlrs<R: std::io::Read + std::io::Seek>(
    path: &Path,
    source: &mut R,
    file_len: u64,
) -> Result<(), IoError> {
    use std::io::SeekFrom;
    let io = |source: std::io::Error| IoError::Read {
        path: path.to_path_buf(),
        source,
    };
    let raw = las::raw::Header::read_from(&mut *source).map_err(|e| las_err(path, e))?;
    if let Some(evlr) = raw.evlr {
        let mut pos = evlr.start_of_first_evlr;
        for i in 0..evlr.number_of_evlrs {
            // 60-byte EVLR header: reserved u16, user id [u8; 16], record id u16, length u64, ..
            if pos.saturating_add(60) > file_len {
                return Err(las_err(
                    path,
                    format!("extended VLR {i} at byte {pos} lies beyond the end of the file ({file_len} bytes); the header is corrupt"),
                ));
            }
            source.seek(SeekFrom::Start(pos + 20)).map_err(io)?;
            let mut w = [0u8; 8];
            source.read_exact(&mut w).map_err(io)?;
            let len = u64::from_le_bytes(w);
            let end = (pos + 60).saturating_add(len);
            if end > file_len {
                return Err(las_err(
                    path,
                    format!("extended VLR {i} at byte {pos} claims {len} bytes but the file has only {file_len}; the header is corrupt"),
                ));
            }
            pos = end;
        }
    }
    source.seek(SeekFrom::Start(0)).map_err(io)?;
    Ok(())
}

/// Points whose colours decide the colour depth (the first batch read).
pub(crate) const COLOR_PROBE_POINTS: u64 = 1 << 16;

/// The right shift that turns the file's 16-bit colour fields into 8 bits, decided from the
/// first [`COLOR_PROBE_POINTS`] points: LAS colours are 16-bit (shift 8), but some writers put
/// 8-bit values in the 16-bit fields (every value ≤ 255: kept as they are, shift 0). A probe of
/// zeros only says nothing and keeps the 16-bit reading.
pub(crate) fn color_shift(probe: &[(u16, u16, u16)]) -> u32 {
    let max = probe
        .iter()
        .map(|&(r, g, b)| r.max(g).max(b))
        .max()
        .unwrap_or(0);
    if (1..=255).contains(&max) {
        0
    } else {
        8
    }
}

/// A 16-bit colour channel to 8 bits with the file's shift (values above 255 after an
/// 8-bit probe saturate).
#[inline]
pub(crate) fn color_channel(v: u16, shift: u32) -> u8 {
    (v >> shift).min(255) as u8
}
