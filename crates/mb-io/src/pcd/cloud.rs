//! PCD point clouds in chunks. `binary` bodies are read block by block, `ascii` bodies line
//! by line. A `binary_compressed` body is one LZF block of column-major data (all x, then all
//! y, ...): no point is complete before the whole block is decompressed, so its reader holds
//! the decompressed body (POINTS × the record size) and hands it out in chunks; the compressed
//! bytes are freed once decompressed.

use std::path::Path;

use mb_core::{AttributeSet, PointCloud};

use super::header::{read_header, Data, Field, PcdHeader, Slot};
use crate::bytes::scalar::{read_scalar, Scalar};
use crate::bytes::ByteSource;
use crate::chunk::{push_finite, OpenedScan, RecordValues, ScanInfo, ScanSource};
use crate::error::{snippet, IoError};
use crate::num::parse_f64;
use crate::table;

/// The longest ascii line accepted.
const MAX_LINE_BYTES: usize = 64 << 20;

/// How the body is read.
enum Body {
    Binary,
    /// The decompressed column-major body.
    Compressed(Vec<u8>),
    Ascii {
        /// Line number of the last line read.
        line: usize,
        /// Token index of each field.
        tok_of: Vec<usize>,
        /// Tokens per line.
        ntok: usize,
        ranges: Vec<(usize, usize)>,
        /// Value and raw bits of each field of the current line.
        vals: Vec<(f64, u32)>,
    },
}

/// The chunk reader of a PCD cloud.
struct PcdSource {
    src: ByteSource,
    h: PcdHeader,
    /// Non-finite points are an error (never for organised clouds).
    strict: bool,
    /// Next point index.
    next: usize,
    /// Points in the body.
    n: usize,
    body: Body,
}

/// Read the header, check the claimed size against the file (and decompress a
/// binary_compressed body), and return the scan's header with its chunk reader.
pub(crate) fn open(mut src: ByteSource, strict_nonfinite: bool) -> Result<OpenedScan, IoError> {
    let h = read_header(&mut src)?;
    let path = src.path().to_path_buf();
    let available = src.remaining();
    let size_err = |claimed: u64, item: u64| IoError::SizeMismatch {
        path: path.clone(),
        claimed,
        what: "points".into(),
        item_bytes: item,
        available,
        offset: h.body_start as u64,
    };
    // Bound every allocation by the file size before making it.
    let min_item = match h.data {
        Data::Ascii => 2 * h.fields.iter().map(|f| f.count).sum::<usize>() as u64,
        _ => h.point_size.max(1) as u64,
    };
    let bound = match h.data {
        // LZF expands at most ~88x; allow 128x.
        Data::Compressed => u128::from(available) * 128 + 1024,
        _ => u128::from(available) + 1,
    };
    if u128::from(h.npoints) * u128::from(min_item) > bound {
        return Err(size_err(h.npoints, min_item));
    }
    let body = match h.data {
        Data::Binary => {
            let need = u128::from(h.npoints) * h.point_size as u128;
            if need > u128::from(available) {
                return Err(size_err(h.npoints, h.point_size as u64));
            }
            Body::Binary
        }
        Data::Compressed => Body::Compressed(decompress(&mut src, &h)?),
        Data::Ascii => {
            let mut tok_of = vec![0usize; h.fields.len()];
            let mut t = 0;
            for (k, f) in h.fields.iter().enumerate() {
                tok_of[k] = t;
                t += f.count;
            }
            Body::Ascii {
                line: h.data_line,
                tok_of,
                ntok: t,
                ranges: vec![(0usize, 0usize); t.min(4096)],
                vals: vec![(0.0f64, 0u32); h.fields.len()],
            }
        }
    };
    let has = |s: &[Slot]| h.wanted.iter().any(|w| s.contains(&w.1));
    let attributes = AttributeSet {
        intensity: has(&[Slot::Intensity]),
        temperature: has(&[Slot::Temperature]),
        color: has(&[Slot::Rgb]),
        normals: has(&[Slot::Nx, Slot::Ny, Slot::Nz]),
    };
    let organised = h.height > 1;
    let format = if organised {
        format!(
            "pcd {} (organised {} x {})",
            h.data.name(),
            h.width,
            h.height
        )
    } else {
        format!("pcd {}", h.data.name())
    };
    let mut info = ScanInfo::for_file(&path, src.len(), format, attributes);
    info.declared_points = Some(h.npoints);
    info.grid = organised.then_some([h.width, h.height]);
    if let Some(v) = h.viewpoint {
        info.world_from_scan = v;
        info.sensor_origin_in_world = Some(v.translation.vector.into());
    }
    // Bounded by the file size above.
    let n = h.npoints as usize;
    Ok((
        info,
        Box::new(PcdSource {
            src,
            strict: strict_nonfinite && !organised,
            h,
            next: 0,
            n,
            body,
        }),
    ))
}

/// Read and decompress a binary_compressed body: two u32 sizes, then the LZF block.
fn decompress(src: &mut ByteSource, h: &PcdHeader) -> Result<Vec<u8>, IoError> {
    let path = src.path().to_path_buf();
    let body_start = h.body_start as u64;
    let available = src.remaining();
    if available < 8 || !src.fill_to(8)? {
        return Err(IoError::Truncated {
            path,
            offset: body_start,
            message: "binary_compressed body needs 8 bytes of sizes".into(),
        });
    }
    let rd = |b: &[u8], o: usize| {
        let mut a = [0u8; 4];
        a.copy_from_slice(&b[o..o + 4]);
        u32::from_le_bytes(a)
    };
    let csize = u64::from(rd(src.buffered(), 0));
    let usize_ = u64::from(rd(src.buffered(), 4));
    let (npoints, point_size) = (h.npoints, h.point_size);
    let expect = u128::from(npoints) * point_size as u128;
    if u128::from(usize_) != expect {
        return Err(IoError::Corrupt {
            path,
            offset: body_start + 4,
            message: format!(
                "uncompressed size {usize_} differs from POINTS x point size = {npoints} x {point_size} = {expect}"
            ),
        });
    }
    if csize > available - 8 {
        return Err(IoError::SizeMismatch {
            path,
            claimed: csize,
            what: "compressed bytes".into(),
            item_bytes: 1,
            available: available - 8,
            offset: body_start + 8,
        });
    }
    if u128::from(usize_) > u128::from(csize) * 128 + 1024 {
        return Err(IoError::Corrupt {
            path,
            offset: body_start,
            message: format!(
                "uncompressed size {usize_} is impossible for {csize} LZF-compressed bytes"
            ),
        });
    }
    src.consume(8);
    if usize_ == 0 {
        return Ok(Vec::new());
    }
    // Within the file's length (checked above).
    if !src.fill_to(csize as usize)? {
        return Err(IoError::Truncated {
            path,
            offset: src.pos(),
            message: format!("the file ends inside the {csize} compressed bytes"),
        });
    }
    let raw = lzf::decompress(&src.buffered()[..csize as usize], usize_ as usize).map_err(|e| {
        IoError::Corrupt {
            path: path.clone(),
            offset: body_start + 8,
            message: format!("LZF decompression failed: {e:?}"),
        }
    })?;
    src.consume(csize as usize);
    if raw.len() as u128 != expect {
        return Err(IoError::Corrupt {
            path,
            offset: body_start + 8,
            message: format!(
                "LZF data decompressed to {} bytes, expected {expect}",
                raw.len()
            ),
        });
    }
    Ok(raw)
}

/// Value and raw bits (for packed rgb) of a field of type `ty` at byte `at` of `b`.
#[inline(always)]
fn value(b: &[u8], at: usize, ty: Scalar) -> (f64, u32) {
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
}

/// Store point `index` (ascii: from `line`, else 0), or count / refuse it when a coordinate
/// is not finite. `get` gives the value and bits of a wanted field `(field, slot, offset)`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn push_point(
    out: &mut PointCloud,
    wanted: &[(usize, Slot, usize)],
    strict: bool,
    index: usize,
    line: usize,
    dropped: &mut usize,
    path: &Path,
    get: impl Fn(usize, usize) -> (f64, u32),
) -> Result<(), IoError> {
    let mut v = RecordValues::default();
    for &(k, s, off) in wanted {
        let (x, bits) = get(k, off);
        match s {
            Slot::X => v.xyz[0] = x,
            Slot::Y => v.xyz[1] = x,
            Slot::Z => v.xyz[2] = x,
            Slot::Intensity => v.intensity = x as f32,
            Slot::Temperature => v.temperature = x as f32,
            Slot::Rgb => v.color = [(bits >> 16) as u8, (bits >> 8) as u8, bits as u8],
            Slot::Nx => v.normal[0] = x as f32,
            Slot::Ny => v.normal[1] = x as f32,
            Slot::Nz => v.normal[2] = x as f32,
        }
    }
    push_finite(out, &v, strict, dropped, path, || {
        if line > 0 {
            format!("line {line}")
        } else {
            format!("point {index}")
        }
    })
}

impl ScanSource for PcdSource {
    fn fill(
        &mut self,
        out: &mut PointCloud,
        max: usize,
        dropped: &mut usize,
    ) -> Result<bool, IoError> {
        let start = out.len();
        while out.len() - start < max && self.next < self.n {
            let want = max - (out.len() - start);
            match &mut self.body {
                Body::Binary => self.binary_block(out, want, dropped)?,
                Body::Compressed(raw) => {
                    let (h, n) = (&self.h, self.n);
                    let end = self.next + want.min(n - self.next);
                    for i in self.next..end {
                        // Column-major: field k's block starts at n × (its offset in a record).
                        push_point(
                            out,
                            &h.wanted,
                            self.strict,
                            i,
                            0,
                            dropped,
                            self.src.path(),
                            |k, off| {
                                let f: &Field = &h.fields[k];
                                value(raw, n * off + i * f.ty.size() * f.count, f.ty)
                            },
                        )?;
                    }
                    self.next = end;
                }
                Body::Ascii { .. } => {
                    if !self.ascii_line(out, dropped)? {
                        return Err(IoError::Truncated {
                            path: self.src.path().to_path_buf(),
                            offset: self.src.len(),
                            message: format!(
                                "the header promises {} points but only {} data lines follow",
                                self.n, self.next
                            ),
                        });
                    }
                }
            }
        }
        Ok(self.next >= self.n)
    }

    fn remaining_hint(&self) -> usize {
        self.n - self.next
    }
}

impl PcdSource {
    /// Decode up to `want` binary records (at most a block).
    fn binary_block(
        &mut self,
        out: &mut PointCloud,
        want: usize,
        dropped: &mut usize,
    ) -> Result<(), IoError> {
        let ps = self.h.point_size;
        let k = want
            .min(self.n - self.next)
            .min((self.src.block() / ps).max(1));
        if !self.src.fill_to(k * ps)? {
            return Err(IoError::Truncated {
                path: self.src.path().to_path_buf(),
                offset: self.src.pos(),
                message: format!("point {} of {} does not fit in the file", self.next, self.n),
            });
        }
        let (h, src) = (&self.h, &self.src);
        for (j, rec) in src.buffered()[..k * ps].chunks_exact(ps).enumerate() {
            push_point(
                out,
                &h.wanted,
                self.strict,
                self.next + j,
                0,
                dropped,
                src.path(),
                |k, off| value(rec, off, h.fields[k].ty),
            )?;
        }
        self.src.consume(k * ps);
        self.next += k;
        Ok(())
    }

    /// Read the next data line into a point; `Ok(false)` at the end of the file.
    fn ascii_line(&mut self, out: &mut PointCloud, dropped: &mut usize) -> Result<bool, IoError> {
        let Body::Ascii {
            line,
            tok_of,
            ntok,
            ranges,
            vals,
        } = &mut self.body
        else {
            return Ok(false);
        };
        loop {
            let Some((len, newline)) = self.src.line(*line + 1, MAX_LINE_BYTES)? else {
                return Ok(false);
            };
            *line += 1;
            let path = self.src.path();
            let l = &self.src.buffered()[..len];
            let used = len + usize::from(newline);
            if table::is_blank_or_comment(l) {
                self.src.consume(used);
                continue;
            }
            let found = table::split_fields(l, false, ranges);
            if found != *ntok {
                return Err(IoError::ColumnCount {
                    path: path.to_path_buf(),
                    line: *line,
                    expected: *ntok,
                    found,
                    layout: format!("PCD FIELDS {}", self.h.names.join(" ")),
                });
            }
            for &(k, s, _) in &self.h.wanted {
                let Some(&(a, b)) = ranges.get(tok_of[k]) else {
                    continue;
                };
                let text = &l[a..b];
                let Some(v) = parse_f64(text) else {
                    return Err(IoError::NotANumber {
                        path: path.to_path_buf(),
                        line: *line,
                        field: tok_of[k] + 1,
                        text: snippet(text),
                    });
                };
                let ty = self.h.fields[k].ty;
                let v = if ty == Scalar::F32 {
                    f64::from(v as f32)
                } else {
                    v
                };
                let bits = match (s, ty) {
                    (Slot::Rgb, Scalar::F32) => (v as f32).to_bits(),
                    (Slot::Rgb, _) => v as u32,
                    _ => 0,
                };
                vals[k] = (v, bits);
            }
            let vals = &*vals;
            push_point(
                out,
                &self.h.wanted,
                self.strict,
                self.next,
                *line,
                dropped,
                path,
                |k, _| vals[k],
            )?;
            self.src.consume(used);
            self.next += 1;
            return Ok(true);
        }
    }
}
