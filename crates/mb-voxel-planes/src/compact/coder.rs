//! The payload's entropy coder: the columns (each a `u32` length and its bytes) stored as
//! they are, as one zstd frame (versions 1–2), or each column as its own zstd frame
//! (version 3's default): the columns differ in statistics (octree masks, noisy low bytes,
//! near-constant high bytes, labels), and a frame per column gives each its own Huffman
//! tables, 4–8 % fewer bytes than one frame at the same level (README, "Compact file").

use std::borrow::Cow;
use std::io::Read;

use crate::compact::bytes::{put_varint, Reader};
use crate::compact::error::{CompactError, Place};
use crate::compact::format::{CODER_STORED, CODER_ZSTD, CODER_ZSTD_COLUMNS, HEADER};

/// Columns shorter than this are stored as they are (a zstd frame costs about a dozen bytes).
const MIN_CODED: usize = 32;

/// A column's frame in a per-column payload: stored as it is.
const FRAME_STORED: u8 = 0;
/// A column's frame in a per-column payload: one zstd frame.
const FRAME_ZSTD: u8 = 1;

/// The payload of `sections` as the decoder reassembles it: per column a `u32` length and
/// its bytes.
fn joined(sections: &[Vec<u8>]) -> Vec<u8> {
    let mut payload = Vec::with_capacity(sections.iter().map(|s| s.len() + 4).sum());
    for s in sections {
        payload.extend_from_slice(&(s.len() as u32).to_le_bytes());
        payload.extend_from_slice(s);
    }
    payload
}

/// The coded payload of `sections` at zstd level `level` (0: stored): the coder byte, the
/// length of the joined payload, and the bytes the file stores.
pub(crate) fn encode_payload(sections: &[Vec<u8>], level: i32) -> (u8, u64, Vec<u8>) {
    let raw_len = sections.iter().map(|s| s.len() as u64 + 4).sum();
    if level == 0 {
        return (CODER_STORED, raw_len, joined(sections));
    }
    // Per column: its frame kind (a byte), its length, then the frame's length and bytes.
    let mut out = Vec::new();
    for s in sections {
        let coded = (s.len() >= MIN_CODED)
            .then(|| zstd::bulk::compress(s, level).ok())
            .flatten()
            .filter(|c| c.len() < s.len());
        put_varint(&mut out, s.len() as u64);
        match coded {
            Some(c) => {
                out.push(FRAME_ZSTD);
                put_varint(&mut out, c.len() as u64);
                out.extend_from_slice(&c);
            }
            None => {
                out.push(FRAME_STORED);
                out.extend_from_slice(s);
            }
        }
    }
    (CODER_ZSTD_COLUMNS, raw_len, out)
}

/// Decompress `frame` (at file offset `at`) onto the end of `out`: exactly `len` bytes, read
/// at most one past them, so the buffer grows with the data and never to a length a header
/// claims.
fn inflate(frame: &[u8], len: u64, at: u64, out: &mut Vec<u8>) -> Result<(), CompactError> {
    let start = out.len();
    zstd::stream::read::Decoder::new(frame)
        .and_then(|d| d.take(len.saturating_add(1)).read_to_end(out))
        .map_err(|e| CompactError::at(Place::File(at), "payload", format!("zstd: {e}")))?;
    let got = (out.len() - start) as u64;
    if got != len {
        return Err(CompactError::at(
            Place::File(at),
            "payload",
            format!(
                "a frame of {len} bytes announced, {got}{} decompressed",
                if got > len { " or more" } else { "" }
            ),
        ));
    }
    Ok(())
}

/// The joined payload of the stored bytes `stored` (at file offset [`HEADER`]) coded with
/// `coder`; `raw_len` (announced at `raw_place`) is checked against what decodes.
pub(crate) fn decode_payload(
    coder: u8,
    stored: &[u8],
    raw_len: u64,
    raw_place: Place,
) -> Result<Cow<'_, [u8]>, CompactError> {
    let mismatch = |got: u64| {
        CompactError::at(
            raw_place,
            "payload length",
            format!("{raw_len} bytes announced, {got} decoded"),
        )
    };
    match coder {
        CODER_STORED => {
            if raw_len != stored.len() as u64 {
                return Err(mismatch(stored.len() as u64));
            }
            Ok(Cow::Borrowed(stored))
        }
        CODER_ZSTD => {
            let mut out = Vec::new();
            inflate(stored, raw_len, HEADER as u64, &mut out)?;
            Ok(Cow::Owned(out))
        }
        _ => {
            let mut r = Reader::file_at(stored, HEADER as u64);
            let mut out = Vec::new();
            while r.remaining() > 0 {
                let place = r.place();
                let len = r.varint("column length")?;
                if (out.len() as u64).saturating_add(len).saturating_add(4) > raw_len {
                    return Err(CompactError::at(
                        place,
                        "column length",
                        format!("{len} bytes run past the {raw_len} of the payload"),
                    ));
                }
                out.extend_from_slice(&(len as u32).to_le_bytes());
                let place = r.place();
                match r.u8("column frame")? {
                    FRAME_STORED => out.extend_from_slice(r.take(len as usize, "column")?),
                    FRAME_ZSTD => {
                        let n = r.varint("column frame length")?;
                        let at = r.place().offset();
                        let frame =
                            r.take(usize::try_from(n).unwrap_or(usize::MAX), "column frame")?;
                        inflate(frame, len, at, &mut out)?;
                    }
                    k => {
                        return Err(CompactError::at(
                            place,
                            "column frame",
                            format!("{k}: 0 (stored) or 1 (zstd)"),
                        ))
                    }
                }
            }
            if out.len() as u64 != raw_len {
                return Err(mismatch(out.len() as u64));
            }
            Ok(Cow::Owned(out))
        }
    }
}
