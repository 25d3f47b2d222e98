//! Raw float32 records in chunks: the file size must be a whole number of records; records are
//! decoded block by block. Colour fields are 0–1 floats (as SUN RGB-D stores them) and become
//! 8-bit colour (× 255, rounded, clamped) like float colour channels of PLY; `ring` and `_`
//! fields are read and discarded.

use mb_core::PointCloud;

use super::layout::{parse_layout, RawLayout, FIELD_BYTES};
use crate::bytes::ByteSource;
use crate::chunk::{push_finite, OpenedScan, RecordValues, ScanInfo, ScanSource};
use crate::error::IoError;
use crate::table::{attributes_of, to_u8, Target};

/// The chunk reader of a raw record file.
struct RawSource {
    src: ByteSource,
    layout: RawLayout,
    /// Next record and the record count.
    next: u64,
    count: u64,
    strict: bool,
}

/// Check the layout against the file size and return the scan's header with its chunk reader.
pub(crate) fn open(
    src: ByteSource,
    columns: Option<&str>,
    strict_nonfinite: bool,
) -> Result<OpenedScan, IoError> {
    let path = src.path().to_path_buf();
    let layout = parse_layout(&path, columns)?;
    let record = layout.record_bytes() as u64;
    let size = src.len();
    if !size.is_multiple_of(record) {
        return Err(IoError::RecordSize {
            path,
            size,
            record_bytes: record,
            layout: layout.name.clone(),
            records: size / record,
            leftover: size % record,
        });
    }
    let mut info = ScanInfo::for_file(
        &path,
        size,
        format!("raw float32 ({})", layout.name),
        attributes_of(&layout.targets),
    );
    info.declared_points = Some(size / record);
    Ok((
        info,
        Box::new(RawSource {
            src,
            layout,
            next: 0,
            count: size / record,
            strict: strict_nonfinite,
        }),
    ))
}

impl ScanSource for RawSource {
    fn fill(
        &mut self,
        out: &mut PointCloud,
        max: usize,
        dropped: &mut usize,
    ) -> Result<bool, IoError> {
        let start = out.len();
        let stride = self.layout.record_bytes();
        while out.len() - start < max && self.next < self.count {
            let want = (max - (out.len() - start)) as u64;
            let per_block = (self.src.block() / stride).max(1) as u64;
            let k = want.min(self.count - self.next).min(per_block) as usize;
            if !self.src.fill_to(k * stride)? {
                return Err(IoError::Truncated {
                    path: self.src.path().to_path_buf(),
                    offset: self.src.pos(),
                    message: format!(
                        "record {} of {} does not fit in the file",
                        self.next, self.count
                    ),
                });
            }
            let src = &self.src;
            for (j, rec) in src.buffered()[..k * stride]
                .chunks_exact(stride)
                .enumerate()
            {
                let index = self.next + j as u64;
                let mut v = RecordValues::default();
                for (t, field) in self
                    .layout
                    .targets
                    .iter()
                    .zip(rec.chunks_exact(FIELD_BYTES))
                {
                    let x = f32::from_le_bytes([field[0], field[1], field[2], field[3]]);
                    match t {
                        Target::X => v.xyz[0] = f64::from(x),
                        Target::Y => v.xyz[1] = f64::from(x),
                        Target::Z => v.xyz[2] = f64::from(x),
                        Target::Intensity => v.intensity = x,
                        Target::Temperature => v.temperature = x,
                        Target::R => v.color[0] = to_u8(f64::from(x) * 255.0),
                        Target::G => v.color[1] = to_u8(f64::from(x) * 255.0),
                        Target::B => v.color[2] = to_u8(f64::from(x) * 255.0),
                        Target::Nx => v.normal[0] = x,
                        Target::Ny => v.normal[1] = x,
                        Target::Nz => v.normal[2] = x,
                        Target::Skip => {}
                    }
                }
                push_finite(out, &v, self.strict, dropped, src.path(), || {
                    format!("record {index} (byte {})", index * stride as u64)
                })?;
            }
            self.src.consume(k * stride);
            self.next += k as u64;
        }
        Ok(self.next >= self.count)
    }

    fn remaining_hint(&self) -> usize {
        (self.count - self.next) as usize
    }
}
