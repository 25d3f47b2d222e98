//! Telling the format of an input from its extension, folder layout or first bytes.

use std::path::Path;

use crate::dtk;
use crate::error::IoError;
use crate::options::InputFormat;

/// The lower-case extension of a path.
pub(crate) fn extension(path: &Path) -> Option<String> {
    path.extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
}

/// Detect the format of a file or folder: a folder holding `scanNNN.3d` files is 3DTK; a file
/// is judged by its extension (`.ply .pcd .xyz .txt .csv .pts .asc .las .laz .3d`), otherwise
/// by its first bytes (`ply`, `LASF`, a PCD header); a `.bin` file (`.pcd.bin` too) without
/// one of those headers holds raw float32 records.
pub fn detect_format(path: &Path) -> Result<InputFormat, IoError> {
    let meta = std::fs::metadata(path).map_err(|source| IoError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    if meta.is_dir() {
        return if dtk::is_scan_folder(path) {
            Ok(InputFormat::Dtk)
        } else {
            Err(IoError::UnknownFormat {
                path: path.to_path_buf(),
                reason: "the folder holds no scanNNN.3d files".into(),
            })
        };
    }
    let ext = extension(path);
    if let Some(f) = ext.as_deref().and_then(|e| match e {
        "3d" => Some(InputFormat::Dtk),
        "ply" | "pcd" | "xyz" | "txt" | "csv" | "pts" | "asc" | "las" | "laz" => {
            InputFormat::from_name(e)
        }
        _ => None,
    }) {
        return Ok(f);
    }
    let mut head = [0u8; 64];
    let n = {
        use std::io::Read;
        let mut f = std::fs::File::open(path).map_err(|source| IoError::Read {
            path: path.to_path_buf(),
            source,
        })?;
        let mut n = 0;
        while n < head.len() {
            match f.read(&mut head[n..]) {
                Ok(0) => break,
                Ok(k) => n += k,
                Err(source) => {
                    return Err(IoError::Read {
                        path: path.to_path_buf(),
                        source,
                    })
                }
            }
        }
        n
    };
    let head = &head[..n];
    if head.starts_with(b"ply\n") || head.starts_with(b"ply\r\n") {
        return Ok(InputFormat::Ply);
    }
    if head.starts_with(b"LASF") {
        return Ok(InputFormat::Las);
    }
    if head.starts_with(b"# .PCD") || head.starts_with(b"VERSION") || head.starts_with(b"FIELDS") {
        return Ok(InputFormat::Pcd);
    }
    if ext.as_deref() == Some("bin") {
        return Ok(InputFormat::Raw);
    }
    Err(IoError::UnknownFormat {
        path: path.to_path_buf(),
        reason: format!(
            "{} and the first bytes are not a PLY, PCD or LAS header",
            ext.map_or("no extension".to_string(), |e| format!(
                "extension '.{e}' is not known"
            ))
        ),
    })
}
