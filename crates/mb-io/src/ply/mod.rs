//! Stanford PLY: the header model shared by the readers and writers. The header parser is in
//! [`header`], the record reader in [`body`], the chunked cloud reader in [`cloud`], the mesh
//! reader in [`mesh`], the writers in [`write`] and [`points_writer`] (binary records
//! encoded in parallel: [`records_writer`]). See the crate doc for
//! why this is written here rather than taken from `ply-rs-bw`.

use std::path::Path;

use nalgebra::Vector3;

use crate::error::IoError;

pub(crate) use crate::bytes::scalar::{read_scalar, Scalar};

pub(crate) mod body;
pub(crate) mod cloud;
pub(crate) mod header;
pub(crate) mod mesh;
pub(crate) mod points_writer;
pub(crate) mod records_writer;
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
