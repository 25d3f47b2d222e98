//! Binary scalar types (the PLY type names, plus the 64-bit integers PCD uses) and reading
//! one from a record, in either byte order.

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
