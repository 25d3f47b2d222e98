//! Reading fields with their location, and the integer codings of the columns.

use crate::compact::error::{CompactError, Place};

/// A cursor over a byte slice that names the place of every field it fails to read.
pub(crate) struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
    /// Whether offsets are in the file or in the decompressed payload.
    in_payload: bool,
    /// Offset of `bytes[0]` in its space.
    base: u64,
}

impl<'a> Reader<'a> {
    /// A reader over file bytes.
    pub(crate) fn file(bytes: &'a [u8]) -> Self {
        Self {
            bytes,
            pos: 0,
            in_payload: false,
            base: 0,
        }
    }

    /// A reader over file bytes that start at file offset `base`.
    pub(crate) fn file_at(bytes: &'a [u8], base: u64) -> Self {
        Self {
            bytes,
            pos: 0,
            in_payload: false,
            base,
        }
    }

    /// A reader over the decompressed payload.
    pub(crate) fn payload(bytes: &'a [u8]) -> Self {
        Self {
            bytes,
            pos: 0,
            in_payload: true,
            base: 0,
        }
    }

    /// The place of the next byte.
    pub(crate) fn place(&self) -> Place {
        let o = self.base + self.pos as u64;
        if self.in_payload {
            Place::Payload(o)
        } else {
            Place::File(o)
        }
    }

    /// The bytes not yet read (without consuming them).
    pub(crate) fn rest(&self) -> &'a [u8] {
        &self.bytes[self.pos..]
    }

    /// Bytes not yet read.
    pub(crate) fn remaining(&self) -> usize {
        self.bytes.len() - self.pos
    }

    /// The next `n` bytes.
    pub(crate) fn take(&mut self, n: usize, field: &'static str) -> Result<&'a [u8], CompactError> {
        if n > self.remaining() {
            return Err(CompactError::at(
                self.place(),
                field,
                format!("needs {n} bytes but only {} remain", self.remaining()),
            ));
        }
        let s = &self.bytes[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }

    /// A sub-reader over the next `n` bytes (offsets stay those of this reader's space).
    pub(crate) fn section(&mut self, n: usize, field: &'static str) -> Result<Self, CompactError> {
        let base = self.base + self.pos as u64;
        let bytes = self.take(n, field)?;
        Ok(Self {
            bytes,
            pos: 0,
            in_payload: self.in_payload,
            base,
        })
    }

    /// A little-endian fixed-width value.
    pub(crate) fn array<const N: usize>(
        &mut self,
        field: &'static str,
    ) -> Result<[u8; N], CompactError> {
        let mut a = [0u8; N];
        a.copy_from_slice(self.take(N, field)?);
        Ok(a)
    }

    pub(crate) fn u8(&mut self, field: &'static str) -> Result<u8, CompactError> {
        Ok(self.array::<1>(field)?[0])
    }

    pub(crate) fn u16(&mut self, field: &'static str) -> Result<u16, CompactError> {
        Ok(u16::from_le_bytes(self.array(field)?))
    }

    pub(crate) fn u32(&mut self, field: &'static str) -> Result<u32, CompactError> {
        Ok(u32::from_le_bytes(self.array(field)?))
    }

    pub(crate) fn u64(&mut self, field: &'static str) -> Result<u64, CompactError> {
        Ok(u64::from_le_bytes(self.array(field)?))
    }

    pub(crate) fn f64(&mut self, field: &'static str) -> Result<f64, CompactError> {
        Ok(f64::from_le_bytes(self.array(field)?))
    }

    /// An unsigned LEB128 varint of at most 64 bits.
    pub(crate) fn varint(&mut self, field: &'static str) -> Result<u64, CompactError> {
        let place = self.place();
        let mut v = 0u64;
        for shift in (0..64).step_by(7) {
            let b = self.u8(field)?;
            v |= u64::from(b & 0x7f) << shift;
            if b & 0x80 == 0 {
                if shift == 63 && b > 1 {
                    break;
                }
                return Ok(v);
            }
        }
        Err(CompactError::at(place, field, "varint longer than 64 bits"))
    }

    /// A zigzag-coded signed varint that must fit an `i32`.
    pub(crate) fn zigzag_i32(&mut self, field: &'static str) -> Result<i32, CompactError> {
        let place = self.place();
        let u = self.varint(field)?;
        let v = (u >> 1) as i64 ^ -((u & 1) as i64);
        i32::try_from(v).map_err(|_| CompactError::at(place, field, format!("{v} overflows i32")))
    }

    /// Fail unless every byte was read.
    pub(crate) fn finish(&self, field: &'static str) -> Result<(), CompactError> {
        match self.remaining() {
            0 => Ok(()),
            n => Err(CompactError::at(
                self.place(),
                field,
                format!("{n} bytes left over after the last value"),
            )),
        }
    }
}

/// Append an unsigned LEB128 varint.
pub(crate) fn put_varint(out: &mut Vec<u8>, mut v: u64) {
    while v >= 0x80 {
        out.push((v as u8) | 0x80);
        v >>= 7;
    }
    out.push(v as u8);
}

/// Append a zigzag-coded signed varint.
pub(crate) fn put_zigzag(out: &mut Vec<u8>, v: i64) {
    put_varint(out, ((v << 1) ^ (v >> 63)) as u64);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn varints_round_trip_and_reject_overlong() {
        let mut b = Vec::new();
        let vals = [
            0i64,
            1,
            -1,
            63,
            -64,
            64,
            1 << 20,
            -(1 << 30),
            i32::MAX as i64,
            i32::MIN as i64,
        ];
        for v in vals {
            put_zigzag(&mut b, v);
        }
        put_varint(&mut b, u64::MAX);
        let mut r = Reader::payload(&b);
        for v in vals {
            assert_eq!(r.zigzag_i32("v").unwrap() as i64, v);
        }
        assert_eq!(r.varint("v").unwrap(), u64::MAX);
        r.finish("v").unwrap();
        let bad = [0xffu8; 11];
        let e = Reader::payload(&bad).varint("key").unwrap_err().to_string();
        assert!(
            e.contains("byte 0 of the decompressed payload") && e.contains("`key`"),
            "{e}"
        );
        let e = Reader::file(&[1, 2]).u32("count").unwrap_err().to_string();
        assert!(e.contains("byte 0") && e.contains("needs 4 bytes"), "{e}");
    }
}
