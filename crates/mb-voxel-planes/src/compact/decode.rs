//! Reading a compact file: header, checksum, payload, columns; every count checked against
//! the bytes that hold it before anything is allocated.

use std::path::Path;

use crate::compact::bytes::Reader;
use crate::compact::coder::decode_payload;
use crate::compact::columns::{name, wrap_add, Predictor};
use crate::compact::encode::{rect_codes, rect_prediction};
use crate::compact::error::{CompactError, Place};
use crate::compact::format::*;
use crate::compact::keys::read_keys;
use crate::compact::map::CompactMap;
use crate::compact::rect::RectCode;
use crate::compact::voxel::{class_of, source_of, CompactQuant, CompactVoxel};
use crate::mesh::polygon::PlaneSource;

/// A column of codes of up to 16 bits read back from its low and high bytes.
struct SplitReader<'a> {
    lo: Reader<'a>,
    hi: Option<Reader<'a>>,
}

impl SplitReader<'_> {
    fn next(&mut self, field: [&'static str; 2]) -> Result<u32, CompactError> {
        let lo = u32::from(self.lo.u8(field[0])?);
        let hi = match self.hi.as_mut() {
            Some(h) => u32::from(h.u8(field[1])?),
            None => 0,
        };
        Ok(lo | (hi << 8))
    }
}

/// The payload's columns, read one after another.
struct Sections<'a> {
    r: Reader<'a>,
}

impl<'a> Sections<'a> {
    fn next(&mut self, field: &'static str) -> Result<Reader<'a>, CompactError> {
        let n = self.r.u32(field)? as usize;
        self.r.section(n, field)
    }

    /// A column of exactly `n` bytes.
    fn exact(&mut self, n: u64, field: &'static str) -> Result<Reader<'a>, CompactError> {
        let place = self.r.place();
        let s = self.next(field)?;
        if s.remaining() as u64 != n {
            return Err(CompactError::at(
                place,
                field,
                format!("{} bytes where {n} are needed", s.remaining()),
            ));
        }
        Ok(s)
    }

    /// A split column of `n` codes of `bits` bits.
    fn split(
        &mut self,
        n: u64,
        bits: u8,
        field: [&'static str; 2],
    ) -> Result<SplitReader<'a>, CompactError> {
        let lo = self.exact(n, field[0])?;
        let hi = if bits > 8 {
            Some(self.exact(n, field[1])?)
        } else {
            None
        };
        Ok(SplitReader { lo, hi })
    }
}

/// A header bit count in 4..=16.
fn bits_field(r: &mut Reader<'_>, field: &'static str) -> Result<u8, CompactError> {
    let place = r.place();
    let b = r.u8(field)?;
    if !(4..=16).contains(&b) {
        return Err(CompactError::at(
            place,
            field,
            format!("{b} bits; 4 to 16 are valid"),
        ));
    }
    Ok(b)
}

/// A finite `f64` header field, positive when `positive`.
fn finite_field(
    r: &mut Reader<'_>,
    field: &'static str,
    positive: bool,
) -> Result<f64, CompactError> {
    let place = r.place();
    let v = r.f64(field)?;
    if !v.is_finite() || (positive && v <= 0.0) {
        return Err(CompactError::at(
            place,
            field,
            format!(
                "{v} is not a finite{} number",
                if positive { " positive" } else { "" }
            ),
        ));
    }
    Ok(v)
}

/// A column of `n` presence bits (no bit set past the last voxel).
fn presence<'a>(
    s: &mut Sections<'a>,
    n: u64,
    field: &'static str,
) -> Result<&'a [u8], CompactError> {
    let present = s.exact(n.div_ceil(8), field)?;
    let bits = present.rest();
    if !n.is_multiple_of(8) && bits.last().is_some_and(|b| b >> (n % 8) != 0) {
        return Err(CompactError::at(
            present.place(),
            field,
            "bits set past the last voxel",
        ));
    }
    Ok(bits)
}

impl CompactMap {
    /// Read a compact file.
    pub fn load(path: &Path) -> Result<Self, CompactError> {
        let bytes = std::fs::read(path).map_err(|source| CompactError::Io {
            action: "cannot read",
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_bytes(&bytes)
    }

    /// Parse the bytes of a compact file. Foreign, truncated, damaged or hostile bytes give a
    /// [`CompactError`] naming the byte and the field.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, CompactError> {
        Self::decode(bytes, None)
    }

    /// [`CompactMap::from_bytes`], a delta coded against its base read against `base`.
    pub(crate) fn decode(bytes: &[u8], base: Option<&CompactMap>) -> Result<Self, CompactError> {
        let mut r = Reader::file(bytes);
        if r.take(MAGIC.len(), "magic")? != MAGIC {
            return Err(CompactError::at(
                Place::File(0),
                "magic",
                "not a compact voxel-planes file (a .vpz written by meshbench or mb-voxel-planes)",
            ));
        }
        let version = r.u16("version")?;
        // Version 1 (before the bounded polygons' rectangles) is read as it was written:
        // whole cuts, no rectangle columns; version 2 with its one zstd frame.
        if !(1..=VERSION).contains(&version) {
            return Err(CompactError::UnsupportedVersion {
                found: version,
                supported: VERSION,
            });
        }
        if bytes.len() < HEADER + CHECKSUM {
            return Err(CompactError::at(
                Place::File(bytes.len() as u64),
                "header",
                format!(
                    "the file has {} bytes; a header and checksum need {}",
                    bytes.len(),
                    HEADER + CHECKSUM
                ),
            ));
        }
        let body = bytes.len() - CHECKSUM;
        let mut c = [0u8; CHECKSUM];
        c.copy_from_slice(&bytes[body..]);
        let (stored_crc, crc) = (u32::from_le_bytes(c), checksum(&bytes[..body]));
        if stored_crc != crc {
            return Err(CompactError::at(
                Place::File(body as u64),
                "checksum",
                format!("CRC-32 {stored_crc:08x} stored, {crc:08x} computed"),
            ));
        }
        let place = r.place();
        let kind = match r.u8("kind")? {
            0 => CompactKind::Map,
            1 => CompactKind::Delta,
            k => {
                return Err(CompactError::at(
                    place,
                    "kind",
                    format!("{k}: 0 (map) or 1 (delta)"),
                ))
            }
        };
        let place = r.place();
        let coder = r.u8("coder")?;
        if coder > CODER_ZSTD_COLUMNS || (coder == CODER_ZSTD_COLUMNS && version < 3) {
            return Err(CompactError::at(
                place,
                "coder",
                format!("{coder}: 0 (stored), 1 (zstd) or, from version 3, 2 (zstd per column)"),
            ));
        }
        let place = r.place();
        let flags = r.u16("flags")?;
        let known = match version {
            1 => FLAGS_KNOWN & !FLAG_COLOUR,
            2 | 3 => FLAGS_KNOWN,
            _ => FLAGS_KNOWN | FLAG_RELATIVE,
        };
        if flags & !known != 0 {
            return Err(CompactError::at(
                place,
                "flags",
                format!(
                    "unknown flag bits {:#x} for version {version}",
                    flags & !known
                ),
            ));
        }
        let relative = flags & FLAG_RELATIVE != 0;
        if relative && kind == CompactKind::Map {
            return Err(CompactError::at(
                place,
                "flags",
                "a map file coded against a base (only deltas are)",
            ));
        }
        let mut quant = CompactQuant {
            normal_bits: bits_field(&mut r, "normal bits")?,
            offset_bits: bits_field(&mut r, "offset bits")?,
            rect_bits: 8,
        };
        let attribute_bits = bits_field(&mut r, "attribute bits")?;
        let place = r.place();
        let rect_bits = match r.u8("rectangle bits")? {
            _ if version == 1 => 8,
            b => b,
        };
        if !(4..=8).contains(&rect_bits) {
            return Err(CompactError::at(
                place,
                "rectangle bits",
                format!("{rect_bits} bits; 4 to 8 are valid"),
            ));
        }
        quant.rect_bits = rect_bits;
        r.take(2, "reserved")?;
        let voxel_size = finite_field(&mut r, "voxel size", true)?;
        let mut georef_offset = [0.0; 3];
        for v in &mut georef_offset {
            *v = finite_field(&mut r, "georeference offset", false)?;
        }
        let voxels_place = r.place();
        let n = r.u64("voxel count")?;
        let removed_place = r.place();
        let n_removed = r.u64("removed count")?;
        let mut grids = [(0.0, 1.0); 2];
        for (g, names) in grids.iter_mut().zip([
            ["intensity minimum", "intensity step"],
            ["temperature minimum", "temperature step"],
        ]) {
            *g = (
                finite_field(&mut r, names[0], false)?,
                finite_field(&mut r, names[1], true)?,
            );
        }
        let raw_place = r.place();
        let raw_len = r.u64("payload length")?;
        let stored_place = r.place();
        let stored_len = r.u64("stored payload length")?;
        let left = (body - HEADER) as u64;
        if stored_len != left {
            return Err(CompactError::at(
                stored_place,
                "stored payload length",
                format!(
                    "{stored_len} bytes announced, {left} in the file (truncated or extended copy)"
                ),
            ));
        }
        let stored = &bytes[HEADER..body];
        let payload = decode_payload(coder, stored, raw_len, raw_place)?;
        // Every voxel takes at least two bytes of the payload (normal codes and offset code
        // are at least a byte each; a removed key at least a mask bit): check the counts
        // against the payload before anything is sized by them.
        if n > raw_len / 2 {
            return Err(CompactError::at(
                voxels_place,
                "voxel count",
                format!("{n} voxels cannot fit a payload of {raw_len} bytes"),
            ));
        }
        if kind == CompactKind::Map && n_removed != 0 {
            return Err(CompactError::at(
                removed_place,
                "removed count",
                "a map file removes no keys",
            ));
        }
        if n_removed > raw_len.saturating_mul(8) {
            return Err(CompactError::at(
                removed_place,
                "removed count",
                format!("{n_removed} keys cannot fit a payload of {raw_len} bytes"),
            ));
        }
        let mut map = CompactMap {
            kind,
            voxel_size,
            georef_offset,
            quant,
            attribute_bits,
            has_intensity: flags & FLAG_INTENSITY != 0,
            has_temperature: flags & FLAG_TEMPERATURE != 0,
            has_colour: flags & FLAG_COLOUR != 0,
            has_source: flags & FLAG_SOURCE != 0,
            has_planarity: flags & FLAG_PLANARITY != 0,
            voxels: Vec::new(),
            removed: Vec::new(),
        };
        let base =
            match (relative, base) {
                (false, _) => None,
                (true, None) => return Err(CompactError::DeltaMismatch(
                    "a delta coded against its base map: apply it with CompactMap::apply_bytes \
                     on that map"
                        .into(),
                )),
                (true, Some(b)) => {
                    b.check_delta(&map)?;
                    Some(b)
                }
            };
        map.read_columns(&payload, (n, n_removed), grids, version, base)?;
        Ok(map)
    }

    /// Read the columns of the payload into `self.voxels` and `self.removed`.
    /// `counts` are the voxels and the removed keys; a delta coded against `base` starts
    /// with the base's digest and predicts the voxels it holds from the base's codes.
    fn read_columns(
        &mut self,
        payload: &[u8],
        (n, n_removed): (u64, u64),
        grids: [(f64, f64); 2],
        version: u16,
        base: Option<&CompactMap>,
    ) -> Result<(), CompactError> {
        let mut s = Sections {
            r: Reader::payload(payload),
        };
        if let Some(b) = base {
            let stored = s.exact(4, name::BASE_DIGEST)?.u32(name::BASE_DIGEST)?;
            let ours = b.digest();
            if stored != ours {
                return Err(CompactError::DeltaMismatch(format!(
                    "the delta was coded against a map of digest {stored:08x}, this map's is \
                     {ours:08x}: a delta before it was missed or applied twice"
                )));
            }
        }
        if self.kind == CompactKind::Delta {
            let mut b = s.next(name::REMOVED_BLOCKS)?;
            let mut m = s.next(name::REMOVED_MASKS)?;
            self.removed = read_keys(
                &mut b,
                &mut m,
                n_removed,
                (name::REMOVED_BLOCKS, name::REMOVED_MASKS),
            )?;
        }
        let mut b = s.next(name::BLOCKS)?;
        let mut m = s.next(name::MASKS)?;
        let keys = read_keys(&mut b, &mut m, n, (name::BLOCKS, name::MASKS))?;
        let q = self.quant;
        let mut nu = s.split(n, q.normal_bits, name::NORMAL_U)?;
        let mut nv = s.split(n, q.normal_bits, name::NORMAL_V)?;
        let mut off = s.split(n, q.offset_bits, name::OFFSET)?;
        let mut labels = s.exact(n, name::LABELS)?;
        if version == 1 {
            if let Some(i) = labels.rest().iter().position(|l| l & LABEL_RECT != 0) {
                return Err(CompactError::at(
                    Place::Payload(labels.place().offset() + i as u64),
                    name::LABELS,
                    "a rectangle in a version 1 file",
                ));
            }
        }
        let n_rects = labels
            .rest()
            .iter()
            .filter(|l| **l & LABEL_RECT != 0)
            .count() as u64;
        let mut extents = s.next(name::EXTENTS)?;
        let mut rects = Vec::with_capacity(5);
        if version > 1 {
            for field in name::RECT {
                rects.push(s.exact(n_rects, field)?);
            }
        }
        let rect_max = q.rect_code_max();
        let mut prev_rect = [0u8; 5];
        let mut planarity = if self.has_planarity {
            Some(s.exact(n, name::PLANARITY)?)
        } else {
            None
        };
        let mut attrs: [Option<(&[u8], SplitReader<'_>)>; 2] = [None, None];
        for (i, (on, names)) in [
            (
                self.has_intensity,
                (name::INTENSITY_PRESENT, name::INTENSITY),
            ),
            (
                self.has_temperature,
                (name::TEMPERATURE_PRESENT, name::TEMPERATURE),
            ),
        ]
        .into_iter()
        .enumerate()
        {
            if on {
                let bits = presence(&mut s, n, names.0)?;
                let ones: u64 = bits.iter().map(|b| u64::from(b.count_ones())).sum();
                let codes = s.split(ones, self.attribute_bits, names.1)?;
                attrs[i] = Some((bits, codes));
            }
        }
        let mut colour = if self.has_colour {
            let present = presence(&mut s, n, name::COLOUR_PRESENT)?;
            let ones: u64 = present.iter().map(|b| u64::from(b.count_ones())).sum();
            let mut channels = Vec::with_capacity(3);
            for field in name::COLOUR {
                channels.push(s.exact(ones, field)?);
            }
            Some((present, channels))
        } else {
            None
        };
        let mut prev_colour = [0u8; 3];
        s.r.finish("payload")?;
        let nb = q.normal_bits;
        let half = 1i32 << (q.offset_bits - 1);
        let max_off = (half - 2).max(0);
        let mut pred = Predictor::default();
        let mut prev_attr = [0u32; 2];
        let mut voxels = Vec::with_capacity(keys.len());
        for (i, key) in keys.into_iter().enumerate() {
            let held = base.and_then(|b| b.held(key));
            let pn = held.map_or_else(|| pred.normal(), |h| h.normal);
            let normal = [
                wrap_add(nu.next(name::NORMAL_U)?, u32::from(pn[0]), nb) as u16,
                wrap_add(nv.next(name::NORMAL_V)?, u32::from(pn[1]), nb) as u16,
            ];
            let po = held.map_or_else(|| pred.offset(key, normal, q), |h| h.offset);
            let place = off.lo.place();
            let offset =
                wrap_add(off.next(name::OFFSET)?, (po + half) as u32, q.offset_bits) as i32 - half;
            if offset.abs() > max_off {
                return Err(CompactError::at(place, name::OFFSET[0], format!("offset code {offset} puts the plane on or beyond a corner (|code| ≤ {max_off})")));
            }
            let place = labels.place();
            let l = labels.u8(name::LABELS)?;
            let (class, source) = match (class_of((l & !LABEL_RECT) >> 3), source_of(l & 7)) {
                (Some(c), Some(s)) => (c, s),
                _ => {
                    return Err(CompactError::at(
                        place,
                        name::LABELS,
                        format!("{l:#04x} is no class and plane source"),
                    ))
                }
            };
            let extent = if source == PlaneSource::Splat {
                let place = extents.place();
                match extents.u8(name::EXTENTS)? {
                    0 => {
                        return Err(CompactError::at(
                            place,
                            name::EXTENTS,
                            "a splat of extent 0",
                        ))
                    }
                    e => e,
                }
            } else {
                255
            };
            let rect = if l & LABEL_RECT != 0 {
                // Version 2 differenced every code from the previous rectangle's.
                let predicted = match held.and_then(|h| h.rect) {
                    Some(h) => rect_codes(h),
                    None if version >= 3 => rect_prediction(prev_rect),
                    None => prev_rect,
                };
                let mut codes = [0u8; 5];
                for (k, col) in rects.iter_mut().enumerate() {
                    let place = col.place();
                    let c = col.u8(name::RECT[k])?.wrapping_add(predicted[k]);
                    if c > rect_max[k] || (k >= 3 && c == 0) {
                        return Err(CompactError::at(
                            place,
                            name::RECT[k],
                            format!("code {c} out of range for {} bits", q.rect_bits),
                        ));
                    }
                    codes[k] = c;
                }
                prev_rect = codes;
                Some(RectCode {
                    centre: [codes[0], codes[1]],
                    angle: codes[2],
                    half: [codes[3], codes[4]],
                })
            } else {
                None
            };
            let planarity = match planarity.as_mut() {
                Some(p) => Some(p.u8(name::PLANARITY)?),
                None => None,
            };
            let mut values = [None; 2];
            for (a, slot) in attrs.iter_mut().enumerate() {
                if let Some((present, codes)) = slot {
                    if (present[i / 8] >> (i % 8)) & 1 == 1 {
                        let names = [name::INTENSITY, name::TEMPERATURE][a];
                        let c = wrap_add(codes.next(names)?, prev_attr[a], self.attribute_bits);
                        prev_attr[a] = c;
                        values[a] = Some((grids[a].0 + f64::from(c) * grids[a].1) as f32);
                    }
                }
            }
            let colour = match colour.as_mut() {
                Some((present, channels)) if (present[i / 8] >> (i % 8)) & 1 == 1 => {
                    let mut c = [0u8; 3];
                    for (k, col) in channels.iter_mut().enumerate() {
                        c[k] = col.u8(name::COLOUR[k])?.wrapping_add(prev_colour[k]);
                    }
                    prev_colour = c;
                    Some(c)
                }
                _ => None,
            };
            let v = CompactVoxel {
                key,
                normal,
                offset,
                class,
                source,
                extent,
                rect,
                planarity,
                intensity: values[0],
                temperature: values[1],
                colour,
            };
            pred.advance(&v, q);
            voxels.push(v);
        }
        extents.finish(name::EXTENTS)?;
        self.voxels = voxels;
        Ok(())
    }
}
