//! PCL's PCD format (v0.7): ascii, binary and binary_compressed (LZF, column-major) bodies;
//! organised clouds; `VIEWPOINT` as the sensor pose.

use std::path::Path;

use mb_core::PointCloud;
use nalgebra::{Isometry3, Point3, Quaternion, Translation3, UnitQuaternion, Vector3};

use crate::error::{snippet, IoError};
use crate::num::parse_f64;
use crate::ply::{read_scalar, Scalar};
use crate::table;

/// Body encoding.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Data {
    Ascii,
    Binary,
    Compressed,
}

impl Data {
    fn name(self) -> &'static str {
        match self {
            Data::Ascii => "ascii",
            Data::Binary => "binary",
            Data::Compressed => "binary_compressed",
        }
    }
}

#[derive(Debug, Clone)]
struct Field {
    name: String,
    ty: Scalar,
    count: usize,
}

/// What a field feeds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Slot {
    X,
    Y,
    Z,
    Intensity,
    Temperature,
    /// Packed `rgb`/`rgba` (float or uint bits: 0x00RRGGBB).
    Rgb,
    Nx,
    Ny,
    Nz,
}

fn slot(name: &str) -> Option<Slot> {
    Some(match name {
        "x" => Slot::X,
        "y" => Slot::Y,
        "z" => Slot::Z,
        "intensity" | "reflectance" => Slot::Intensity,
        "temperature" => Slot::Temperature,
        "rgb" | "rgba" => Slot::Rgb,
        "normal_x" | "nx" => Slot::Nx,
        "normal_y" | "ny" => Slot::Ny,
        "normal_z" | "nz" => Slot::Nz,
        _ => return None,
    })
}

/// A PCD cloud with its metadata.
pub(crate) struct PcdCloud {
    pub cloud: PointCloud,
    pub data: &'static str,
    pub width: u64,
    pub height: u64,
    pub viewpoint: Option<Isometry3<f64>>,
    /// NaN points dropped.
    pub dropped: usize,
}

fn herr(path: &Path, line: usize, message: impl Into<String>) -> IoError {
    IoError::Header {
        path: path.to_path_buf(),
        line,
        message: message.into(),
    }
}

/// Read PCD bytes.
pub(crate) fn read_bytes(
    path: &Path,
    bytes: &[u8],
    strict_nonfinite: bool,
) -> Result<PcdCloud, IoError> {
    let mut pos = 0;
    let mut line_no = 0;
    let mut names: Option<(usize, Vec<String>)> = None;
    let mut sizes: Option<(usize, Vec<String>)> = None;
    let mut types: Option<(usize, Vec<String>)> = None;
    let mut counts: Option<(usize, Vec<String>)> = None;
    let (mut width, mut height, mut points) = (None, None, None);
    let mut viewpoint = None;
    let data;
    loop {
        if pos >= bytes.len() {
            return Err(herr(
                path,
                line_no.max(1),
                "missing DATA line: the file ends inside the PCD header (expected 'DATA ascii', \
                 'DATA binary' or 'DATA binary_compressed')",
            ));
        }
        let end = bytes[pos..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(bytes.len(), |p| pos + p);
        let raw = &bytes[pos..end];
        pos = end + 1;
        line_no += 1;
        let Ok(line) = std::str::from_utf8(raw) else {
            return Err(herr(
                path,
                line_no,
                "header line is not text: not a PCD file, or the DATA line is missing",
            ));
        };
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let mut tok = line.split_whitespace();
        let key = tok.next().unwrap_or("").to_ascii_uppercase();
        let rest: Vec<String> = tok.map(str::to_string).collect();
        let int = |v: &[String], what: &str| -> Result<u64, IoError> {
            v.first()
                .and_then(|s| s.parse::<u64>().ok())
                .ok_or_else(|| {
                    herr(
                        path,
                        line_no,
                        format!(
                            "{what} needs one non-negative integer, found '{}'",
                            v.join(" ")
                        ),
                    )
                })
        };
        match key.as_str() {
            "VERSION" => {}
            "FIELDS" | "COLUMNS" => names = Some((line_no, rest)),
            "SIZE" => sizes = Some((line_no, rest)),
            "TYPE" => types = Some((line_no, rest)),
            "COUNT" => counts = Some((line_no, rest)),
            "WIDTH" => width = Some(int(&rest, "WIDTH")?),
            "HEIGHT" => height = Some(int(&rest, "HEIGHT")?),
            "POINTS" => points = Some(int(&rest, "POINTS")?),
            "VIEWPOINT" => {
                let v: Vec<f64> = rest.iter().filter_map(|s| s.parse().ok()).collect();
                if v.len() != 7 || rest.len() != 7 || !v.iter().all(|x| x.is_finite()) {
                    return Err(herr(
                        path,
                        line_no,
                        "VIEWPOINT needs 7 numbers: tx ty tz qw qx qy qz",
                    ));
                }
                let q = Quaternion::new(v[3], v[4], v[5], v[6]);
                if q.norm() < 1e-9 {
                    return Err(herr(path, line_no, "VIEWPOINT quaternion is zero"));
                }
                viewpoint = Some(Isometry3::from_parts(
                    Translation3::new(v[0], v[1], v[2]),
                    UnitQuaternion::from_quaternion(q),
                ));
            }
            "DATA" => {
                data = match rest.first().map(String::as_str) {
                    Some("ascii") => Data::Ascii,
                    Some("binary") => Data::Binary,
                    Some("binary_compressed") => Data::Compressed,
                    other => {
                        return Err(herr(
                            path,
                            line_no,
                            format!(
                            "unknown DATA kind '{}' (expected ascii, binary or binary_compressed)",
                            other.unwrap_or("")
                        ),
                        ))
                    }
                };
                break;
            }
            _ => {
                return Err(herr(
                    path,
                    line_no,
                    format!(
                        "unknown PCD header line '{}' (expected VERSION, FIELDS, SIZE, TYPE, \
                         COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS or DATA)",
                        snippet(line.as_bytes())
                    ),
                ))
            }
        }
    }
    let data_line = line_no;
    let body_start = pos.min(bytes.len());
    let Some((_, names)) = names else {
        return Err(herr(path, data_line, "missing FIELDS line before DATA"));
    };
    let nfields = names.len();
    let Some((sl, sizes)) = sizes else {
        return Err(herr(path, data_line, "missing SIZE line before DATA"));
    };
    let Some((tl, types)) = types else {
        return Err(herr(path, data_line, "missing TYPE line before DATA"));
    };
    for (l, v, what) in [(sl, &sizes, "SIZE"), (tl, &types, "TYPE")] {
        if v.len() != nfields {
            return Err(herr(
                path,
                l,
                format!("{what} has {} entries but FIELDS has {nfields}", v.len()),
            ));
        }
    }
    let counts: Vec<usize> = match counts {
        None => vec![1; nfields],
        Some((l, c)) => {
            if c.len() != nfields {
                return Err(herr(
                    path,
                    l,
                    format!("COUNT has {} entries but FIELDS has {nfields}", c.len()),
                ));
            }
            let mut out = Vec::with_capacity(nfields);
            for s in &c {
                match s.parse::<usize>() {
                    Ok(n) if (1..=1 << 20).contains(&n) => out.push(n),
                    _ => return Err(herr(path, l, format!("bad COUNT entry '{s}'"))),
                }
            }
            out
        }
    };
    let mut fields = Vec::with_capacity(nfields);
    for k in 0..nfields {
        let ty = match (types[k].as_str(), sizes[k].as_str()) {
            ("F", "4") => Scalar::F32,
            ("F", "8") => Scalar::F64,
            ("I", "1") => Scalar::I8,
            ("I", "2") => Scalar::I16,
            ("I", "4") => Scalar::I32,
            ("I", "8") => Scalar::I64,
            ("U", "1") => Scalar::U8,
            ("U", "2") => Scalar::U16,
            ("U", "4") => Scalar::U32,
            ("U", "8") => Scalar::U64,
            (t, s) => {
                return Err(herr(
                    path,
                    tl,
                    format!(
                        "field '{}' has TYPE {t} SIZE {s}; valid: F 4/8, I 1/2/4/8, U 1/2/4/8",
                        names[k]
                    ),
                ))
            }
        };
        fields.push(Field {
            name: names[k].clone(),
            ty,
            count: counts[k],
        });
    }
    let width = width.unwrap_or(points.unwrap_or(0));
    let height = height.unwrap_or(1);
    let wh = u128::from(width) * u128::from(height);
    let npoints = points.unwrap_or(u64::try_from(wh).unwrap_or(u64::MAX));
    if u128::from(npoints) != wh {
        return Err(herr(
            path,
            data_line,
            format!("POINTS {npoints} differs from WIDTH x HEIGHT = {width} x {height}"),
        ));
    }
    // Which fields we keep, at which byte offset of a row-major record.
    let mut wanted: Vec<(usize, Slot, usize)> = Vec::new(); // (field, slot, offset)
    let mut off = 0;
    for (k, f) in fields.iter().enumerate() {
        if let Some(s) = slot(&f.name) {
            if !wanted.iter().any(|w| w.1 == s) {
                wanted.push((k, s, off));
            }
        }
        off += f.ty.size() * f.count;
    }
    let point_size = off;
    for (axis, s) in [("x", Slot::X), ("y", Slot::Y), ("z", Slot::Z)] {
        if !wanted.iter().any(|w| w.1 == s) {
            return Err(herr(
                path,
                data_line,
                format!("FIELDS has no '{axis}' field"),
            ));
        }
    }
    let organised = height > 1;
    let has = |s: &[Slot]| wanted.iter().any(|w| s.contains(&w.1));
    let available = (bytes.len() - body_start) as u64;
    let size_err = |claimed: u64, item: u64| IoError::SizeMismatch {
        path: path.to_path_buf(),
        claimed,
        what: "points".into(),
        item_bytes: item,
        available,
        offset: body_start as u64,
    };
    // Bound every allocation by the file size before making it.
    let min_item = match data {
        Data::Ascii => 2 * fields.iter().map(|f| f.count).sum::<usize>() as u64,
        _ => point_size.max(1) as u64,
    };
    let bound = match data {
        // LZF expands at most ~88x; allow 128x.
        Data::Compressed => u128::from(available) * 128 + 1024,
        _ => u128::from(available) + 1,
    };
    if u128::from(npoints) * u128::from(min_item) > bound {
        return Err(size_err(npoints, min_item));
    }
    let n = npoints as usize;
    let mut cloud = PointCloud {
        positions: Vec::with_capacity(n),
        intensity: has(&[Slot::Intensity]).then(|| Vec::with_capacity(n)),
        temperature: has(&[Slot::Temperature]).then(|| Vec::with_capacity(n)),
        color: has(&[Slot::Rgb]).then(|| Vec::with_capacity(n)),
        normals: has(&[Slot::Nx, Slot::Ny, Slot::Nz]).then(|| Vec::with_capacity(n)),
    };
    let mut dropped = 0usize;
    let mut push = |i: usize, line: usize, get: &dyn Fn(usize, Slot) -> (f64, u32)| {
        let mut xyz = [0.0; 3];
        let mut nrm = [0f32; 3];
        let (mut inten, mut temp, mut rgb) = (0f32, 0f32, [0u8; 3]);
        for &(k, s, _) in &wanted {
            let (v, bits) = get(k, s);
            match s {
                Slot::X => xyz[0] = v,
                Slot::Y => xyz[1] = v,
                Slot::Z => xyz[2] = v,
                Slot::Intensity => inten = v as f32,
                Slot::Temperature => temp = v as f32,
                Slot::Rgb => {
                    rgb = [(bits >> 16) as u8, (bits >> 8) as u8, bits as u8];
                }
                Slot::Nx => nrm[0] = v as f32,
                Slot::Ny => nrm[1] = v as f32,
                Slot::Nz => nrm[2] = v as f32,
            }
        }
        if !xyz.iter().all(|c| c.is_finite()) {
            if strict_nonfinite && !organised {
                return Err(IoError::NonFinite {
                    path: path.to_path_buf(),
                    location: if line > 0 {
                        format!("line {line}")
                    } else {
                        format!("point {i}")
                    },
                });
            }
            dropped += 1;
            return Ok(());
        }
        cloud.push_point(
            Point3::new(xyz[0], xyz[1], xyz[2]),
            inten,
            temp,
            rgb,
            Vector3::new(nrm[0], nrm[1], nrm[2]),
        );
        Ok(())
    };
    // Value and raw bits (for packed rgb) of field `k` at byte `at` of `b`.
    let value = |b: &[u8], at: usize, k: usize| -> (f64, u32) {
        let ty = fields[k].ty;
        let v = read_scalar(b, at, ty, false);
        let bits = match ty {
            Scalar::F32 | Scalar::U32 | Scalar::I32 => {
                let mut a = [0u8; 4];
                a.copy_from_slice(&b[at..at + 4]);
                u32::from_le_bytes(a)
            }
            _ => v as u32,
        };
        (v, bits)
    };
    match data {
        Data::Binary => {
            let need = u128::from(npoints) * point_size as u128;
            if need > u128::from(available) {
                return Err(size_err(npoints, point_size as u64));
            }
            let body = &bytes[body_start..body_start + n * point_size];
            if point_size > 0 {
                for (i, rec) in body.chunks_exact(point_size).enumerate() {
                    push(i, 0, &|k, _| {
                        let off = wanted.iter().find(|w| w.0 == k).map_or(0, |w| w.2);
                        value(rec, off, k)
                    })?;
                }
            }
        }
        Data::Compressed => {
            let trunc = |message: &str| IoError::Truncated {
                path: path.to_path_buf(),
                offset: body_start as u64,
                message: message.to_string(),
            };
            if available < 8 {
                return Err(trunc("binary_compressed body needs 8 bytes of sizes"));
            }
            let rd = |o: usize| {
                let mut a = [0u8; 4];
                a.copy_from_slice(&bytes[o..o + 4]);
                u32::from_le_bytes(a)
            };
            let csize = rd(body_start) as u64;
            let usize_ = rd(body_start + 4) as u64;
            let expect = npoints as u128 * point_size as u128;
            if u128::from(usize_) != expect {
                return Err(IoError::Corrupt {
                    path: path.to_path_buf(),
                    offset: body_start as u64 + 4,
                    message: format!(
                        "uncompressed size {usize_} differs from POINTS x point size = {npoints} x {point_size} = {expect}"
                    ),
                });
            }
            if csize > available - 8 {
                return Err(IoError::SizeMismatch {
                    path: path.to_path_buf(),
                    claimed: csize,
                    what: "compressed bytes".into(),
                    item_bytes: 1,
                    available: available - 8,
                    offset: body_start as u64 + 8,
                });
            }
            if u128::from(usize_) > u128::from(csize) * 128 + 1024 {
                return Err(IoError::Corrupt {
                    path: path.to_path_buf(),
                    offset: body_start as u64,
                    message: format!(
                        "uncompressed size {usize_} is impossible for {csize} LZF-compressed bytes"
                    ),
                });
            }
            let raw = if usize_ == 0 {
                Vec::new()
            } else {
                let c = &bytes[body_start + 8..body_start + 8 + csize as usize];
                lzf::decompress(c, usize_ as usize).map_err(|e| IoError::Corrupt {
                    path: path.to_path_buf(),
                    offset: body_start as u64 + 8,
                    message: format!("LZF decompression failed: {e:?}"),
                })?
            };
            if raw.len() as u128 != expect {
                return Err(IoError::Corrupt {
                    path: path.to_path_buf(),
                    offset: body_start as u64 + 8,
                    message: format!(
                        "LZF data decompressed to {} bytes, expected {expect}",
                        raw.len()
                    ),
                });
            }
            // Column-major: field k's block starts at n * (offset of field k in a record).
            for i in 0..n {
                push(i, 0, &|k, _| {
                    let off = wanted.iter().find(|w| w.0 == k).map_or(0, |w| w.2);
                    let f = &fields[k];
                    value(&raw, n * off + i * f.ty.size() * f.count, k)
                })?;
            }
        }
        Data::Ascii => {
            // Token index of each field.
            let mut tok_of = vec![0usize; fields.len()];
            let mut t = 0;
            for (k, f) in fields.iter().enumerate() {
                tok_of[k] = t;
                t += f.count;
            }
            let ntok = t;
            let mut ranges = vec![(0usize, 0usize); ntok.min(4096)];
            let mut p = body_start;
            let mut line = data_line;
            let mut i = 0usize;
            let mut vals = vec![(0.0f64, 0u32); fields.len()];
            while p < bytes.len() && i < n {
                let end = bytes[p..]
                    .iter()
                    .position(|&b| b == b'\n')
                    .map_or(bytes.len(), |q| p + q);
                let l = &bytes[p..end];
                p = end + 1;
                line += 1;
                if table::is_blank_or_comment(l) {
                    continue;
                }
                let found = table::split_fields(l, false, &mut ranges);
                if found != ntok {
                    return Err(IoError::ColumnCount {
                        path: path.to_path_buf(),
                        line,
                        expected: ntok,
                        found,
                        layout: format!("PCD FIELDS {}", names.join(" ")),
                    });
                }
                for &(k, s, _) in &wanted {
                    let Some(&(a, b)) = ranges.get(tok_of[k]) else {
                        continue;
                    };
                    let text = &l[a..b];
                    let Some(v) = parse_f64(text) else {
                        return Err(IoError::NotANumber {
                            path: path.to_path_buf(),
                            line,
                            field: tok_of[k] + 1,
                            text: snippet(text),
                        });
                    };
                    let v = if fields[k].ty == Scalar::F32 {
                        f64::from(v as f32)
                    } else {
                        v
                    };
                    let bits = if s == Slot::Rgb {
                        if fields[k].ty == Scalar::F32 {
                            (v as f32).to_bits()
                        } else {
                            v as u32
                        }
                    } else {
                        0
                    };
                    vals[k] = (v, bits);
                }
                push(i, line, &|k, _| vals[k])?;
                i += 1;
            }
            if i < n {
                return Err(IoError::Truncated {
                    path: path.to_path_buf(),
                    offset: bytes.len() as u64,
                    message: format!(
                        "the header promises {n} points but only {i} data lines follow"
                    ),
                });
            }
        }
    }
    Ok(PcdCloud {
        cloud,
        data: data.name(),
        width,
        height,
        viewpoint,
        dropped,
    })
}

/// Write a cloud as PCD (test helper and for peers): x y z float plus intensity, packed rgb.
#[cfg(test)]
pub(crate) fn write_pcd(cloud: &PointCloud, data: Data, width: usize, height: usize) -> Vec<u8> {
    let mut fields = vec!["x", "y", "z"];
    if cloud.intensity.is_some() {
        fields.push("intensity");
    }
    if cloud.color.is_some() {
        fields.push("rgb");
    }
    let nf = fields.len();
    let mut out = format!(
        "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS {}\nSIZE {}\nTYPE {}\nCOUNT {}\nWIDTH {width}\nHEIGHT {height}\nVIEWPOINT 1 2 3 1 0 0 0\nPOINTS {}\nDATA {}\n",
        fields.join(" "),
        vec!["4"; nf].join(" "),
        vec!["F"; nf].join(" "),
        vec!["1"; nf].join(" "),
        cloud.len(),
        data.name()
    )
    .into_bytes();
    let vals = |i: usize| -> Vec<f32> {
        let p = cloud.positions[i];
        let mut v = vec![p.x as f32, p.y as f32, p.z as f32];
        if let Some(it) = &cloud.intensity {
            v.push(it[i]);
        }
        if let Some(c) = &cloud.color {
            let bits = (u32::from(c[i][0]) << 16) | (u32::from(c[i][1]) << 8) | u32::from(c[i][2]);
            v.push(f32::from_bits(bits));
        }
        v
    };
    match data {
        Data::Ascii => {
            for i in 0..cloud.len() {
                let v = vals(i);
                let s: Vec<String> = v.iter().map(|x| format!("{x}")).collect();
                out.extend_from_slice(s.join(" ").as_bytes());
                out.push(b'\n');
            }
        }
        Data::Binary => {
            for i in 0..cloud.len() {
                for x in vals(i) {
                    out.extend_from_slice(&x.to_le_bytes());
                }
            }
        }
        Data::Compressed => {
            let mut raw = Vec::new();
            for k in 0..nf {
                for i in 0..cloud.len() {
                    raw.extend_from_slice(&vals(i)[k].to_le_bytes());
                }
            }
            let c = lzf::compress(&raw).unwrap_or_else(|_| raw.clone());
            out.extend_from_slice(&(c.len() as u32).to_le_bytes());
            out.extend_from_slice(&(raw.len() as u32).to_le_bytes());
            out.extend_from_slice(&c);
        }
    }
    out
}
