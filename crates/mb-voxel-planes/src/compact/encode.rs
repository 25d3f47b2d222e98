//! Writing a compact file: the columns, the payload coder, header and checksum.

use std::path::Path;

use crate::compact::coder::encode_payload;
use crate::compact::columns::{wrap_sub, Predictor};
use crate::compact::error::CompactError;
use crate::compact::format::*;
use crate::compact::keys::put_keys;
use crate::compact::map::CompactMap;
use crate::compact::rect::RectCode;
use crate::compact::voxel::{class_code, source_code};
use crate::mesh::polygon::PlaneSource;

/// The five codes of a rectangle in column order.
pub(crate) fn rect_codes(r: RectCode) -> [u8; 5] {
    [r.centre[0], r.centre[1], r.angle, r.half[0], r.half[1]]
}

/// The prediction of a rectangle's codes from the previous rectangle's (version 3): the
/// angle and half-extents are the previous ones (neighbouring voxels of a surface have alike
/// rectangles); the centre's offsets from the cut's centre are independent from voxel to
/// voxel (the points' centroid scatters about the cut's centre), so they are predicted as
/// 0, the middle code, rather than differenced (which would double their variance).
pub(crate) fn rect_prediction(prev: [u8; 5]) -> [u8; 5] {
    [0, 0, prev[2], prev[3], prev[4]]
}

/// Codes of up to 16 bits split into a low-byte and a high-byte column.
struct Split {
    bits: u8,
    lo: Vec<u8>,
    hi: Vec<u8>,
}

impl Split {
    fn new(bits: u8, n: usize) -> Self {
        Self {
            bits,
            lo: Vec::with_capacity(n),
            hi: Vec::with_capacity(if bits > 8 { n } else { 0 }),
        }
    }

    fn push(&mut self, v: u32) {
        self.lo.push(v as u8);
        if self.bits > 8 {
            self.hi.push((v >> 8) as u8);
        }
    }

    fn sections(self) -> impl Iterator<Item = Vec<u8>> {
        let bits = self.bits;
        [Some(self.lo), (bits > 8).then_some(self.hi)]
            .into_iter()
            .flatten()
    }
}

/// The grid `min + k·step` of an attribute's codes of `bits` bits over `values`.
pub(crate) fn attribute_grid(values: impl Iterator<Item = f32>, bits: u8) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.map(f64::from).filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if lo > hi {
        return (0.0, 1.0);
    }
    let step = (hi - lo) / f64::from((1u32 << bits) - 1);
    (lo, if step > 0.0 { step } else { 1.0 })
}

/// The code of `v` on grid `(min, step)`, `bits` bits.
pub(crate) fn attribute_code(v: f32, grid: (f64, f64), bits: u8) -> u32 {
    let k = ((f64::from(v) - grid.0) / grid.1).round();
    k.clamp(0.0, f64::from((1u32 << bits) - 1)) as u32
}

/// One attribute's columns: presence bits, then the codes of the present values as
/// differences from the previous present one.
fn attribute_sections(
    values: impl Iterator<Item = Option<f32>> + Clone,
    bits: u8,
    n: usize,
) -> ((f64, f64), Vec<Vec<u8>>) {
    let grid = attribute_grid(values.clone().flatten(), bits);
    let mut present = vec![0u8; n.div_ceil(8)];
    let mut codes = Split::new(bits, n);
    let mut prev = 0;
    for (i, v) in values.enumerate() {
        if let Some(v) = v {
            present[i / 8] |= 1 << (i % 8);
            let c = attribute_code(v, grid, bits);
            codes.push(wrap_sub(c, prev, bits));
            prev = c;
        }
    }
    (
        grid,
        std::iter::once(present).chain(codes.sections()).collect(),
    )
}

/// The colour columns: presence bits, then per channel the present values as differences
/// from the previous present one (mod 256).
fn colour_sections(values: impl Iterator<Item = Option<[u8; 3]>>, n: usize) -> Vec<Vec<u8>> {
    let mut present = vec![0u8; n.div_ceil(8)];
    let mut channels: [Vec<u8>; 3] = Default::default();
    let mut prev = [0u8; 3];
    for (i, c) in values.enumerate() {
        if let Some(c) = c {
            present[i / 8] |= 1 << (i % 8);
            for (col, (v, p)) in channels.iter_mut().zip(c.iter().zip(prev)) {
                col.push(v.wrapping_sub(p));
            }
            prev = c;
        }
    }
    std::iter::once(present).chain(channels).collect()
}

impl CompactMap {
    /// The file's bytes, the payload coded by zstd at `zstd_level` (0: stored).
    pub fn to_bytes(&self, zstd_level: i32) -> Vec<u8> {
        self.encode(zstd_level, None)
    }

    /// The file's bytes; a delta with a `base` is coded against it (module `relative`).
    pub(crate) fn encode(&self, zstd_level: i32, base: Option<&CompactMap>) -> Vec<u8> {
        let (sections, grids) = self.sections(base);
        let (coder, raw_len, stored) = encode_payload(&sections, zstd_level);
        let mut flags = if base.is_some() { FLAG_RELATIVE } else { 0 };
        for (on, f) in [
            (self.has_intensity, FLAG_INTENSITY),
            (self.has_temperature, FLAG_TEMPERATURE),
            (self.has_planarity, FLAG_PLANARITY),
            (self.has_source, FLAG_SOURCE),
            (self.has_colour, FLAG_COLOUR),
        ] {
            if on {
                flags |= f;
            }
        }
        let mut b = Vec::with_capacity(HEADER + stored.len() + CHECKSUM);
        b.extend_from_slice(MAGIC);
        b.extend_from_slice(&VERSION.to_le_bytes());
        b.push(match self.kind {
            CompactKind::Map => 0,
            CompactKind::Delta => 1,
        });
        b.push(coder);
        b.extend_from_slice(&flags.to_le_bytes());
        b.extend_from_slice(&[
            self.quant.normal_bits,
            self.quant.offset_bits,
            self.attribute_bits,
            self.quant.rect_bits,
            0,
            0,
        ]);
        b.extend_from_slice(&self.voxel_size.to_le_bytes());
        for v in self.georef_offset {
            b.extend_from_slice(&v.to_le_bytes());
        }
        b.extend_from_slice(&(self.voxels.len() as u64).to_le_bytes());
        b.extend_from_slice(&(self.removed.len() as u64).to_le_bytes());
        for (min, step) in grids {
            b.extend_from_slice(&min.to_le_bytes());
            b.extend_from_slice(&step.to_le_bytes());
        }
        b.extend_from_slice(&raw_len.to_le_bytes());
        b.extend_from_slice(&(stored.len() as u64).to_le_bytes());
        debug_assert_eq!(b.len(), HEADER);
        b.extend_from_slice(&stored);
        let c = checksum(&b);
        b.extend_from_slice(&c.to_le_bytes());
        b
    }

    /// Write the file atomically ([`mb_atomic::write`]: a temporary file in the same folder,
    /// fsync, rename; nothing is left behind on error).
    pub fn save(&self, path: &Path, zstd_level: i32) -> Result<(), CompactError> {
        mb_atomic::write_bytes(path, &self.to_bytes(zstd_level))
            .map(drop)
            .map_err(|source| CompactError::Io {
                action: "cannot write",
                path: path.to_path_buf(),
                source,
            })
    }

    /// The payload's columns in order (module `columns`) and the attribute grids; a delta
    /// with a `base` predicts the voxels the base holds from the base's codes, after a
    /// column holding the base's digest.
    pub(crate) fn sections(&self, base: Option<&CompactMap>) -> (Vec<Vec<u8>>, [(f64, f64); 2]) {
        let n = self.voxels.len();
        let q = self.quant;
        let mut out = Vec::new();
        if let Some(b) = base {
            out.push(b.digest().to_le_bytes().to_vec());
        }
        if self.kind == CompactKind::Delta {
            let (mut b, mut m) = (Vec::new(), Vec::new());
            put_keys(&self.removed, &mut b, &mut m);
            out.extend([b, m]);
        }
        let keys: Vec<_> = self.voxels.iter().map(|v| v.key).collect();
        let (mut b, mut m) = (Vec::new(), Vec::new());
        put_keys(&keys, &mut b, &mut m);
        out.extend([b, m]);
        let mut nu = Split::new(q.normal_bits, n);
        let mut nv = Split::new(q.normal_bits, n);
        let mut off = Split::new(q.offset_bits, n);
        let mut labels = Vec::with_capacity(n);
        let mut extents = Vec::new();
        let mut rects: [Vec<u8>; 5] = Default::default();
        let mut prev_rect = [0u8; 5];
        let mut planarity = Vec::new();
        let mut pred = Predictor::default();
        let half = 1i32 << (q.offset_bits - 1);
        for v in &self.voxels {
            let held = base.and_then(|b| b.held(v.key));
            let pn = held.map_or_else(|| pred.normal(), |h| h.normal);
            nu.push(wrap_sub(
                u32::from(v.normal[0]),
                u32::from(pn[0]),
                q.normal_bits,
            ));
            nv.push(wrap_sub(
                u32::from(v.normal[1]),
                u32::from(pn[1]),
                q.normal_bits,
            ));
            let po = held.map_or_else(|| pred.offset(v.key, v.normal, q), |h| h.offset);
            off.push(wrap_sub(
                (v.offset + half) as u32,
                (po + half) as u32,
                q.offset_bits,
            ));
            let rect_bit = if v.rect.is_some() { LABEL_RECT } else { 0 };
            labels.push((class_code(v.class) << 3) | source_code(v.source) | rect_bit);
            if v.source == PlaneSource::Splat {
                extents.push(v.extent);
            }
            if let Some(r) = v.rect {
                let codes = rect_codes(r);
                let predicted = match held.and_then(|h| h.rect) {
                    Some(h) => rect_codes(h),
                    None => rect_prediction(prev_rect),
                };
                for (c, (col, p)) in codes.iter().zip(rects.iter_mut().zip(predicted)) {
                    col.push(c.wrapping_sub(p));
                }
                prev_rect = codes;
            }
            if self.has_planarity {
                planarity.push(v.planarity.unwrap_or(0));
            }
            pred.advance(v, q);
        }
        out.extend(nu.sections());
        out.extend(nv.sections());
        out.extend(off.sections());
        out.push(labels);
        out.push(extents);
        out.extend(rects);
        if self.has_planarity {
            out.push(planarity);
        }
        let mut grids = [(0.0, 1.0); 2];
        if self.has_intensity {
            let (g, s) = attribute_sections(
                self.voxels.iter().map(|v| v.intensity),
                self.attribute_bits,
                n,
            );
            grids[0] = g;
            out.extend(s);
        }
        if self.has_temperature {
            let (g, s) = attribute_sections(
                self.voxels.iter().map(|v| v.temperature),
                self.attribute_bits,
                n,
            );
            grids[1] = g;
            out.extend(s);
        }
        if self.has_colour {
            out.extend(colour_sections(self.voxels.iter().map(|v| v.colour), n));
        }
        (out, grids)
    }
}
