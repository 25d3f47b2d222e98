//! PLY point clouds in chunks: the `vertex` element, read block by block (binary records of
//! fixed size, both endiannesses) or record by record (ascii lines, records with lists).
//! Elements before `vertex` are skipped, everything after it is ignored.

use std::path::Path;

use mb_core::{AttributeSet, PointCloud};
use nalgebra::{Point3, Vector3};

use super::body::Body;
use super::header::read_header;
use super::{color_scale, header_err, Element, Encoding, Kind};
use crate::bytes::scalar::{read_scalar, Scalar};
use crate::bytes::ByteSource;
use crate::chunk::{push_finite, OpenedScan, RecordValues, ScanInfo, ScanSource};
use crate::error::IoError;
use crate::table::{self, Target};

/// The attribute a vertex property feeds.
fn vertex_target(name: &str) -> Option<Target> {
    Some(match name {
        "x" => Target::X,
        "y" => Target::Y,
        "z" => Target::Z,
        "intensity" | "scalar_intensity" | "reflectance" | "scalar_reflectance" => {
            Target::Intensity
        }
        "temperature" | "scalar_temperature" => Target::Temperature,
        "red" | "diffuse_red" | "r" => Target::R,
        "green" | "diffuse_green" | "g" => Target::G,
        "blue" | "diffuse_blue" | "b" => Target::B,
        "nx" | "normal_x" => Target::Nx,
        "ny" | "normal_y" => Target::Ny,
        "nz" | "normal_z" => Target::Nz,
        _ => return None,
    })
}

/// Where one wanted scalar lives.
#[derive(Clone, Copy)]
struct Want {
    prop: usize,
    target: Target,
    scale: f64,
}

/// Byte offsets and types of the properties of a fixed-size binary record.
struct FixedLayout {
    stride: usize,
    offsets: Vec<usize>,
    types: Vec<Scalar>,
    big_endian: bool,
}

/// The chunk reader of a PLY cloud.
struct PlySource {
    body: Body,
    el: Element,
    wants: Vec<Want>,
    fixed: Option<FixedLayout>,
    /// Next vertex record.
    next: u64,
    strict: bool,
    vals: Vec<f64>,
    list: Vec<f64>,
}

/// Read the header, skip the elements before `vertex`, check its claimed count against the
/// file, and return the scan's header with its chunk reader.
pub(crate) fn open(mut src: ByteSource, strict: bool) -> Result<OpenedScan, IoError> {
    let h = read_header(&mut src)?;
    let (path, len) = (src.path().to_path_buf(), src.len());
    let mut body = Body::new(src, &h);
    let Some(vi) = h.elements.iter().position(|e| e.name == "vertex") else {
        return Err(header_err(
            &path,
            h.lines,
            "no 'element vertex' in the header",
        ));
    };
    for el in &h.elements[..vi] {
        body.skip(el)?;
    }
    let el = h.elements[vi].clone();
    body.check_claim(&el, "vertices")?;
    let mut wants = Vec::new();
    for (k, p) in el.props.iter().enumerate() {
        if let (Some(t), Kind::Scalar(s)) = (vertex_target(&p.name), p.kind) {
            let scale = if matches!(t, Target::R | Target::G | Target::B) {
                color_scale(s)
            } else {
                1.0
            };
            if !wants.iter().any(|w: &Want| w.target == t) {
                wants.push(Want {
                    prop: k,
                    target: t,
                    scale,
                });
            }
        }
    }
    for (axis, t) in [("x", Target::X), ("y", Target::Y), ("z", Target::Z)] {
        if !wants.iter().any(|w| w.target == t) {
            return Err(header_err(
                &path,
                h.lines,
                format!("element 'vertex' has no scalar property '{axis}'"),
            ));
        }
    }
    let has = |ts: &[Target]| wants.iter().any(|w| ts.contains(&w.target));
    let attributes = AttributeSet {
        intensity: has(&[Target::Intensity]),
        temperature: has(&[Target::Temperature]),
        color: has(&[Target::R, Target::G, Target::B]),
        normals: has(&[Target::Nx, Target::Ny, Target::Nz]),
    };
    let fixed = match (h.encoding, el.fixed_size()) {
        (Encoding::BinaryLe | Encoding::BinaryBe, Some(stride)) if stride > 0 => {
            let mut offsets = vec![0usize; el.props.len()];
            let mut types = vec![Scalar::U8; el.props.len()];
            let mut o = 0;
            for (k, p) in el.props.iter().enumerate() {
                offsets[k] = o;
                if let Kind::Scalar(s) = p.kind {
                    types[k] = s;
                    o += s.size();
                }
            }
            Some(FixedLayout {
                stride,
                offsets,
                types,
                big_endian: h.encoding == Encoding::BinaryBe,
            })
        }
        _ => None,
    };
    let mut info = ScanInfo::for_file(&path, len, format!("ply {}", h.encoding.name()), attributes);
    info.declared_points = Some(el.count);
    info.georef_offset = h.georef.unwrap_or_else(Vector3::zeros);
    let n = el.props.len();
    Ok((
        info,
        Box::new(PlySource {
            body,
            el,
            wants,
            fixed,
            next: 0,
            strict,
            vals: vec![0.0; n],
            list: Vec::new(),
        }),
    ))
}

/// The record offsets of x, y and z when they are little-endian floats and nothing else of
/// the record is kept.
fn xyz_f32_le(lay: &FixedLayout, wants: &[Want]) -> Option<[usize; 3]> {
    if lay.big_endian {
        return None;
    }
    let mut off = [None; 3];
    for w in wants {
        let axis = match w.target {
            Target::X => 0,
            Target::Y => 1,
            Target::Z => 2,
            Target::Skip => continue,
            _ => return None,
        };
        if lay.types[w.prop] != Scalar::F32 {
            return None;
        }
        off[axis] = Some(lay.offsets[w.prop]);
    }
    Some([off[0]?, off[1]?, off[2]?])
}

/// Store vertex `index` (or count / refuse it when a coordinate is not finite).
#[inline(always)]
fn push_vertex(
    out: &mut PointCloud,
    wants: &[Want],
    index: u64,
    strict: bool,
    dropped: &mut usize,
    path: &Path,
    get: impl Fn(usize) -> f64,
) -> Result<(), IoError> {
    let mut v = RecordValues::default();
    for w in wants {
        let x = get(w.prop);
        match w.target {
            Target::X => v.xyz[0] = x,
            Target::Y => v.xyz[1] = x,
            Target::Z => v.xyz[2] = x,
            Target::Intensity => v.intensity = x as f32,
            Target::Temperature => v.temperature = x as f32,
            Target::R => v.color[0] = table::to_u8(x * w.scale),
            Target::G => v.color[1] = table::to_u8(x * w.scale),
            Target::B => v.color[2] = table::to_u8(x * w.scale),
            Target::Nx => v.normal[0] = x as f32,
            Target::Ny => v.normal[1] = x as f32,
            Target::Nz => v.normal[2] = x as f32,
            Target::Skip => {}
        }
    }
    push_finite(out, &v, strict, dropped, path, || format!("vertex {index}"))
}

impl ScanSource for PlySource {
    fn fill(
        &mut self,
        out: &mut PointCloud,
        max: usize,
        dropped: &mut usize,
    ) -> Result<bool, IoError> {
        let start = out.len();
        let count = self.el.count;
        while out.len() - start < max && self.next < count {
            let want = (max - (out.len() - start)) as u64;
            match &self.fixed {
                Some(lay) => {
                    // A block of whole records, decoded in place.
                    let per_block = (self.body.src.block() / lay.stride).max(1) as u64;
                    let k = want.min(count - self.next).min(per_block) as usize;
                    let bytes = k * lay.stride;
                    if !self.body.src.fill_to(bytes)? {
                        let whole = self.body.src.buffered().len() / lay.stride;
                        self.body.src.consume(whole * lay.stride);
                        return Err(self.body.truncated(&self.el, self.next + whole as u64));
                    }
                    let src = &self.body.src;
                    let be = lay.big_endian;
                    let plain = xyz_f32_le(lay, &self.wants)
                        .filter(|_| out.attributes() == AttributeSet::default());
                    if let Some(off) = plain {
                        // The common layout (little-endian float x, y, z and nothing else
                        // kept): the same values as `push_vertex`, without its per-property
                        // dispatch.
                        for (j, rec) in src.buffered()[..bytes].chunks_exact(lay.stride).enumerate()
                        {
                            let p = off.map(|o| {
                                f64::from(f32::from_le_bytes([
                                    rec[o],
                                    rec[o + 1],
                                    rec[o + 2],
                                    rec[o + 3],
                                ]))
                            });
                            if p.iter().all(|c| c.is_finite()) {
                                out.positions.push(Point3::from(p));
                            } else if self.strict {
                                return Err(IoError::NonFinite {
                                    path: src.path().to_path_buf(),
                                    location: format!("vertex {}", self.next + j as u64),
                                });
                            } else {
                                *dropped += 1;
                            }
                        }
                        self.body.src.consume(bytes);
                        self.next += k as u64;
                        continue;
                    }
                    for (j, rec) in src.buffered()[..bytes].chunks_exact(lay.stride).enumerate() {
                        push_vertex(
                            out,
                            &self.wants,
                            self.next + j as u64,
                            self.strict,
                            dropped,
                            src.path(),
                            |p| read_scalar(rec, lay.offsets[p], lay.types[p], be),
                        )?;
                    }
                    self.body.src.consume(bytes);
                    self.next += k as u64;
                }
                None => {
                    self.body
                        .record(&self.el, self.next, &mut self.vals, None, &mut self.list)?;
                    let vals = &self.vals;
                    push_vertex(
                        out,
                        &self.wants,
                        self.next,
                        self.strict,
                        dropped,
                        self.body.src.path(),
                        |p| vals[p],
                    )?;
                    self.next += 1;
                }
            }
        }
        Ok(self.next >= count)
    }

    fn remaining_hint(&self) -> usize {
        (self.el.count - self.next) as usize
    }
}
