//! LAS / LAZ through the `las` crate (scale and offset applied by the crate), read in batches
//! so a lying header cannot make us allocate its claimed size.

use std::path::Path;

use mb_core::PointCloud;
use nalgebra::Point3;

use crate::error::IoError;

/// Points per batch.
const BATCH: u64 = 1 << 18;

/// What the LAS reader produced.
pub(crate) struct LasCloud {
    pub cloud: PointCloud,
    pub format: String,
    pub dropped: usize,
}

fn las_err(path: &Path, e: impl std::fmt::Display) -> IoError {
    IoError::Las {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// Read a LAS/LAZ file from any seekable source (`file_len` is its size in bytes).
pub(crate) fn read_from<R>(
    path: &Path,
    source: R,
    file_len: u64,
    strict_nonfinite: bool,
) -> Result<LasCloud, IoError>
where
    R: std::io::Read + std::io::Seek + Send + Sync + 'static,
{
    // A third-party parser on untrusted bytes: turn a panic into an error, never a crash.
    let out = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        read_inner(path, source, file_len, strict_nonfinite)
    }));
    match out {
        Ok(r) => r,
        Err(_) => Err(las_err(
            path,
            "the las crate failed on this file (corrupt header or data)",
        )),
    }
}

/// las 0.11 sizes an extended VLR's buffer from its 64-bit length field before reading it, so
/// a 600-byte file claiming a 70 TB EVLR aborted the process on allocation (found by fuzzing;
/// no `catch_unwind` stops that). Check every EVLR header against the file length first, then
/// rewind.
fn check_evlrs<R: std::io::Read + std::io::Seek>(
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

fn read_inner<R>(
    path: &Path,
    source: R,
    file_len: u64,
    strict_nonfinite: bool,
) -> Result<LasCloud, IoError>
where
    R: std::io::Read + std::io::Seek + Send + Sync + 'static,
{
    let mut source = source;
    check_evlrs(path, &mut source, file_len)?;
    let mut reader = las::Reader::new(source).map_err(|e| las_err(path, e))?;
    let header = reader.header().clone();
    let fmt = header.point_format();
    let claimed = header.number_of_points();
    let record = u64::from(fmt.len()).max(1);
    if !fmt.is_compressed && u128::from(claimed) * u128::from(record) > u128::from(file_len) {
        return Err(IoError::SizeMismatch {
            path: path.to_path_buf(),
            claimed,
            what: "points".into(),
            item_bytes: record,
            available: file_len,
            offset: 0,
        });
    }
    let has_color = fmt.has_color;
    let cap = claimed.min(file_len / record + 1) as usize;
    let mut positions = Vec::with_capacity(cap);
    let mut intensity = Vec::with_capacity(cap);
    let mut color16: Vec<[u16; 3]> = if has_color {
        Vec::with_capacity(cap)
    } else {
        Vec::new()
    };
    let mut dropped = 0;
    let mut pd = las::PointDataBuilder::new().for_header(&header).build();
    let mut index = 0u64;
    loop {
        let got = reader
            .fill_points(BATCH, &mut pd)
            .map_err(|e| las_err(path, format!("point {index}: {e}")))?;
        if got == 0 {
            break;
        }
        let rgb: Vec<(u16, u16, u16)> = pd.rgb().map(|it| it.collect()).unwrap_or_default();
        for (k, (((x, y), z), i)) in pd
            .x()
            .zip(pd.y())
            .zip(pd.z())
            .zip(pd.intensity())
            .enumerate()
        {
            if !(x.is_finite() && y.is_finite() && z.is_finite()) {
                if strict_nonfinite {
                    return Err(IoError::NonFinite {
                        path: path.to_path_buf(),
                        location: format!("point {}", index + k as u64),
                    });
                }
                dropped += 1;
                continue;
            }
            positions.push(Point3::new(x, y, z));
            intensity.push(f32::from(i));
            if has_color {
                let c = rgb.get(k).copied().unwrap_or((0, 0, 0));
                color16.push([c.0, c.1, c.2]);
            }
        }
        index += got;
        if index >= claimed {
            break;
        }
    }
    // 16-bit colour to 8 bits; files that store 8-bit values in the 16-bit fields are kept.
    let color = has_color.then(|| {
        let max = color16.iter().flatten().copied().max().unwrap_or(0);
        let shift = if max > 255 { 8 } else { 0 };
        color16
            .iter()
            .map(|c| c.map(|v| (v >> shift) as u8))
            .collect()
    });
    Ok(LasCloud {
        cloud: PointCloud {
            positions,
            intensity: Some(intensity),
            temperature: None,
            color,
            normals: None,
        },
        format: format!(
            "{} {}.{} point format {}",
            if fmt.is_compressed { "laz" } else { "las" },
            header.version().major,
            header.version().minor,
            fmt.to_u8().unwrap_or(0)
        ),
        dropped,
    })
}
