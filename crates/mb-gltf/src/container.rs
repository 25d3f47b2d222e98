//! The GLB container (glTF 2.0 spec, "Binary glTF Layout"): a 12-byte header (magic `glTF`,
//! version 2, total length) and chunks of (length, type, data) — JSON first, then an
//! optional BIN chunk — every chunk padded to 4 bytes (JSON with spaces, BIN with zeros).

use crate::GltfError;

/// `glTF` read as a little-endian u32.
pub(crate) const MAGIC: u32 = 0x4654_6C67;
/// Chunk type `JSON`.
pub(crate) const CHUNK_JSON: u32 = 0x4E4F_534A;
/// Chunk type `BIN\0`.
pub(crate) const CHUNK_BIN: u32 = 0x004E_4942;
/// The largest GLB: every length field is a u32.
pub const GLB_LIMIT: u64 = u32::MAX as u64;

/// Bytes of a GLB with a `json_len`-byte JSON chunk and a `bin_len`-byte BIN chunk (0: none),
/// padding included.
pub(crate) fn glb_len(json_len: u64, bin_len: u64) -> u64 {
    let bin = if bin_len > 0 { 8 + pad4(bin_len) } else { 0 };
    12 + 8 + pad4(json_len) + bin
}

/// `n` rounded up to a multiple of 4.
pub(crate) fn pad4(n: u64) -> u64 {
    n.div_ceil(4) * 4
}

/// Write the container; the caller has checked the size against [`GLB_LIMIT`].
pub(crate) fn encode(json: &[u8], bin: &[u8]) -> Vec<u8> {
    let total = glb_len(json.len() as u64, bin.len() as u64);
    let mut out = Vec::with_capacity(total as usize);
    out.extend_from_slice(&MAGIC.to_le_bytes());
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    let json_pad = pad4(json.len() as u64) as usize;
    out.extend_from_slice(&(json_pad as u32).to_le_bytes());
    out.extend_from_slice(&CHUNK_JSON.to_le_bytes());
    out.extend_from_slice(json);
    out.resize(out.len() + json_pad - json.len(), b' ');
    if !bin.is_empty() {
        let bin_pad = pad4(bin.len() as u64) as usize;
        out.extend_from_slice(&(bin_pad as u32).to_le_bytes());
        out.extend_from_slice(&CHUNK_BIN.to_le_bytes());
        out.extend_from_slice(bin);
        out.resize(out.len() + bin_pad - bin.len(), 0);
    }
    out
}

/// The chunks of a GLB.
#[derive(Debug)]
pub(crate) struct Chunks<'a> {
    /// The JSON chunk's data.
    pub json: &'a [u8],
    /// Byte offset of the JSON data in the file.
    pub json_offset: u64,
    /// The BIN chunk's data, if any.
    pub bin: Option<&'a [u8]>,
}

/// Split a GLB into its chunks, checking every length against the bytes present.
pub(crate) fn decode(bytes: &[u8]) -> Result<Chunks<'_>, GltfError> {
    let u32_at = |off: usize, what: &str| -> Result<u32, GltfError> {
        bytes
            .get(off..off + 4)
            .and_then(|b| b.try_into().ok())
            .map(u32::from_le_bytes)
            .ok_or_else(|| {
                GltfError::container(
                    off as u64,
                    format!("the file ends ({} bytes) inside the {what}", bytes.len()),
                )
            })
    };
    let magic = u32_at(0, "header's magic")?;
    if magic != MAGIC {
        return Err(GltfError::container(
            0,
            format!(
                "wrong magic {:02x?}, a GLB starts with `glTF`",
                &bytes[..4.min(bytes.len())]
            ),
        ));
    }
    let version = u32_at(4, "header's version")?;
    if version != 2 {
        return Err(GltfError::container(
            4,
            format!("version {version}, only glTF 2 is read"),
        ));
    }
    let length = u64::from(u32_at(8, "header's length")?);
    if length > bytes.len() as u64 {
        return Err(GltfError::container(
            8,
            format!(
                "the header's length is {length} bytes but the file has {}",
                bytes.len()
            ),
        ));
    }
    let bytes = &bytes[..length as usize];
    let mut chunks = Vec::new();
    let mut off = 12usize;
    while off < bytes.len() {
        let len = u32_at(off, "chunk length")? as usize;
        let kind = u32_at(off + 4, "chunk type")?;
        let data = off + 8;
        if len > bytes.len() - data {
            return Err(GltfError::container(
                off as u64,
                format!(
                    "a chunk of {len} bytes starting at byte {data} passes the end of the GLB ({} bytes)",
                    bytes.len()
                ),
            ));
        }
        chunks.push((off, kind, data, &bytes[data..data + len]));
        off = data + len;
    }
    let Some(&(_, first, json_offset, json)) = chunks.first() else {
        return Err(GltfError::container(
            12,
            "no chunk: a GLB needs a JSON chunk after the header",
        ));
    };
    if first != CHUNK_JSON {
        return Err(GltfError::container(
            16,
            format!("the first chunk has type {first:#010x}, expected JSON (0x4e4f534a)"),
        ));
    }
    let mut bin = None;
    for &(at, kind, _, data) in &chunks[1..] {
        match kind {
            CHUNK_BIN if bin.is_none() => bin = Some(data),
            CHUNK_BIN | CHUNK_JSON => {
                return Err(GltfError::container(
                    at as u64 + 4,
                    format!(
                        "a second {} chunk",
                        if kind == CHUNK_BIN { "BIN" } else { "JSON" }
                    ),
                ))
            }
            // Unknown chunk types are skipped, as the spec requires.
            _ => {}
        }
    }
    Ok(Chunks {
        json,
        json_offset: json_offset as u64,
        bin,
    })
}
