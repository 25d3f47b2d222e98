//! Stanford PLY: the header model shared by the readers and writers. The header parser is in
//! [`header`], the record reader in [`body`], the mesh reader in [`mesh`], the writers in
//! [`write`] and [`points_writer`]; the cloud reader is a chunk reader in `stream::ply`. See
//! the crate doc for why this is written here rather than taken from `ply-rs-bw`.

use std::path::Path;

use nalgebra::Vector3;

use crate::error::IoError;

pub(crate) mod body;
pub(crate) mod header;
pub(crate) mod mesh;
pub(crate) mod points_writer;
pub(crate) mod write;

/// Body encoding.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Encoding {
    Ascii,
    BinaryLe,
    BinaryBe,
}

impl Encoding {
    pub(crate) fn name(self) -> &'static str {
        match self {
            Encoding::Ascii => "ascii",
            Encoding::BinaryLe => "binary_little_endian",
            Encoding::BinaryBe => "binary_big_endian",
        }
    }
}

/// A scalar type (PLY names, plus the 64-bit integers PCD uses).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    I64,
    U64,
    F32,
    F64,
}

impl Scalar {
    pub(crate) fn from_ply(name: &str) -> Option<Scalar> {
        Some(match name {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }

    pub(crate) fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::I64 | Scalar::U64 | Scalar::F64 => 8,
        }
    }

    pub(crate) fn is_float(self) -> bool {
        matches!(self, Scalar::F32 | Scalar::F64)
    }
}

/// Read a scalar at `off`. The caller guarantees `off + ty.size() <= b.len()`.
#[inline(always)]
pub(crate) fn read_scalar(b: &[u8], off: usize, ty: Scalar, be: bool) -> f64 {
    macro_rules! rd {
        ($t:ty, $n:expr) => {{
            let mut a = [0u8; $n];
            a.copy_from_slice(&b[off..off + $n]);
            if be {
                <$t>::from_be_bytes(a)
            } else {
                <$t>::from_le_bytes(a)
            }
        }};
    }
    match ty {
        Scalar::I8 => f64::from(b[off] as i8),
        Scalar::U8 => f64::from(b[off]),
        Scalar::I16 => f64::from(rd!(i16, 2)),
        Scalar::U16 => f64::from(rd!(u16, 2)),
        Scalar::I32 => f64::from(rd!(i32, 4)),
        Scalar::U32 => f64::from(rd!(u32, 4)),
        Scalar::I64 => rd!(i64, 8) as f64,
        Scalar::U64 => rd!(u64, 8) as f64,
        Scalar::F32 => f64::from(rd!(f32, 4)),
        Scalar::F64 => rd!(f64, 8),
    }
}

/// A property's kind.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kind {
    Scalar(Scalar),
    List { count: Scalar, item: Scalar },
}

/// A property.
#[derive(Debug, Clone)]
pub(crate) struct Property {
    pub name: String,
    pub kind: Kind,
}

/// An element.
#[derive(Debug, Clone)]
pub(crate) struct Element {
    pub name: String,
    pub count: u64,
    pub props: Vec<Property>,
}

impl Element {
    /// Record size when all properties are scalars.
    pub(crate) fn fixed_size(&self) -> Option<usize> {
        self.props
            .iter()
            .map(|p| match p.kind {
                Kind::Scalar(s) => Some(s.size()),
                Kind::List { .. } => None,
            })
            .sum()
    }

    /// The fewest bytes one record can take (lists empty).
    pub(crate) fn min_size(&self) -> usize {
        self.props
            .iter()
            .map(|p| match p.kind {
                Kind::Scalar(s) => s.size(),
                Kind::List { count, .. } => count.size(),
            })
            .sum()
    }
}

/// A parsed header.
#[derive(Debug, Clone)]
pub(crate) struct Header {
    pub encoding: Encoding,
    pub elements: Vec<Element>,
    /// Byte offset of the body.
    pub body: usize,
    /// Number of header lines (the body's first line is `lines + 1`).
    pub lines: usize,
    /// `comment georef_offset X Y Z`.
    pub georef: Option<Vector3<f64>>,
}

pub(crate) fn header_err(path: &Path, line: usize, message: impl Into<String>) -> IoError {
    IoError::Header {
        path: path.to_path_buf(),
        line,
        message: message.into(),
    }
}

/// Colour scale for a channel type: floats are 0..1, 16-bit are 0..65535, others 0..255.
pub(crate) fn color_scale(s: Scalar) -> f64 {
    match s {
        Scalar::F32 | Scalar::F64 => 255.0,
        Scalar::U16 | Scalar::I16 => 1.0 / 257.0,
        _ => 1.0,
    }
}
