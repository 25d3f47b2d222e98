//! The PLY body: element records read one at a time from a [`ByteSource`] (ascii lines or
//! binary records with lists), size claims checked against the file before anything is
//! allocated.

use super::{read_scalar, Element, Encoding, Header, Kind, Scalar};
use crate::bytes::ByteSource;
use crate::error::{snippet, IoError};
use crate::num::parse_f64;

/// The longest ascii line accepted (a face line of a million-gon is about 10 MiB).
const MAX_LINE_BYTES: usize = 64 << 20;

/// A cursor over the body.
pub(crate) struct Body {
    pub src: ByteSource,
    /// 1-based line number of the cursor (ascii).
    pub line: usize,
    pub enc: Encoding,
}

impl Body {
    /// The body after `h`, whose header `src` has already consumed.
    pub(crate) fn new(src: ByteSource, h: &Header) -> Self {
        Body {
            src,
            line: h.lines + 1,
            enc: h.encoding,
        }
    }

    /// Bytes of the file after the cursor.
    pub(crate) fn remaining(&self) -> u64 {
        self.src.remaining()
    }

    /// Refuse an element whose count cannot fit in the rest of the file (before allocating).
    pub(crate) fn check_claim(&self, el: &Element, what: &str) -> Result<(), IoError> {
        let per = match self.enc {
            // Every ascii value takes at least one character and one separator.
            Encoding::Ascii => 2 * el.props.len().max(1) as u64,
            _ => el.min_size().max(1) as u64,
        };
        let avail = self.remaining();
        let need = u128::from(el.count) * u128::from(per);
        // Ascii: the last value may lack its trailing newline.
        let slack = if self.enc == Encoding::Ascii { 1 } else { 0 };
        if need > u128::from(avail) + slack {
            return Err(IoError::SizeMismatch {
                path: self.src.path().to_path_buf(),
                claimed: el.count,
                what: format!("{what} (element '{}')", el.name),
                item_bytes: per,
                available: avail,
                offset: self.src.pos(),
            });
        }
        Ok(())
    }

    /// The error for a record that does not fit in the file.
    pub(crate) fn truncated(&self, el: &Element, index: u64) -> IoError {
        IoError::Truncated {
            path: self.src.path().to_path_buf(),
            offset: self.src.pos(),
            message: format!(
                "element '{}' record {index} of {} does not fit in the file",
                el.name, el.count
            ),
        }
    }

    /// Read one record. Scalars go into `vals[prop]`; list items of property `list_prop` go
    /// into `list`; other lists are skipped.
    pub(crate) fn record(
        &mut self,
        el: &Element,
        index: u64,
        vals: &mut [f64],
        list_prop: Option<usize>,
        list: &mut Vec<f64>,
    ) -> Result<(), IoError> {
        list.clear();
        match self.enc {
            Encoding::Ascii => self.record_ascii(el, vals, list_prop, list),
            enc => self.record_binary(el, index, enc == Encoding::BinaryBe, vals, list_prop, list),
        }
    }

    fn record_binary(
        &mut self,
        el: &Element,
        index: u64,
        be: bool,
        vals: &mut [f64],
        list_prop: Option<usize>,
        list: &mut Vec<f64>,
    ) -> Result<(), IoError> {
        for (k, p) in el.props.iter().enumerate() {
            match p.kind {
                Kind::Scalar(s) => {
                    if !self.src.fill_to(s.size())? {
                        return Err(self.truncated(el, index));
                    }
                    vals[k] = read_scalar(self.src.buffered(), 0, s, be);
                    self.src.consume(s.size());
                }
                Kind::List { count, item } => {
                    if !self.src.fill_to(count.size())? {
                        return Err(self.truncated(el, index));
                    }
                    let n = read_scalar(self.src.buffered(), 0, count, be);
                    if n < 0.0 {
                        return Err(IoError::Corrupt {
                            path: self.src.path().to_path_buf(),
                            offset: self.src.pos(),
                            message: format!(
                                "element '{}' record {index}: negative list length {n}",
                                el.name
                            ),
                        });
                    }
                    self.src.consume(count.size());
                    let bytes_needed = n as u64 * item.size() as u64;
                    if bytes_needed > self.remaining() {
                        return Err(self.truncated(el, index));
                    }
                    if list_prop == Some(k) {
                        // Within the file's length (checked above).
                        if !self.src.fill_to(bytes_needed as usize)? {
                            return Err(self.truncated(el, index));
                        }
                        let b = self.src.buffered();
                        list.extend(
                            (0..n as usize).map(|j| read_scalar(b, j * item.size(), item, be)),
                        );
                        self.src.consume(bytes_needed as usize);
                    } else if !self.src.skip(bytes_needed)? {
                        return Err(self.truncated(el, index));
                    }
                }
            }
        }
        Ok(())
    }

    fn record_ascii(
        &mut self,
        el: &Element,
        vals: &mut [f64],
        list_prop: Option<usize>,
        list: &mut Vec<f64>,
    ) -> Result<(), IoError> {
        // Skip blank lines.
        let (len, newline) = loop {
            let Some((len, newline)) = self.src.line(self.line, MAX_LINE_BYTES)? else {
                return Err(IoError::Truncated {
                    path: self.src.path().to_path_buf(),
                    offset: self.src.pos(),
                    message: format!(
                        "line {}: the file ends before all {} '{}' elements were read",
                        self.line, el.count, el.name
                    ),
                });
            };
            if self.src.buffered()[..len]
                .iter()
                .all(|b| b.is_ascii_whitespace())
            {
                self.src.consume(len + usize::from(newline));
                self.line += 1;
                continue;
            }
            break (len, newline);
        };
        let line_no = self.line;
        let parsed = parse_ascii_record(
            self.src.path(),
            &self.src.buffered()[..len],
            line_no,
            el,
            vals,
            list_prop,
            list,
        );
        self.src.consume(len + usize::from(newline));
        self.line += 1;
        parsed
    }

    /// Skip a whole element.
    pub(crate) fn skip(&mut self, el: &Element) -> Result<(), IoError> {
        self.check_claim(el, "records")?;
        if self.enc != Encoding::Ascii {
            if let Some(sz) = el.fixed_size() {
                // Within the file's length (checked by check_claim).
                if !self.src.skip(el.count * sz as u64)? {
                    return Err(self.truncated(el, el.count));
                }
                return Ok(());
            }
        }
        let mut vals = vec![0.0; el.props.len()];
        let mut list = Vec::new();
        for i in 0..el.count {
            self.record(el, i, &mut vals, None, &mut list)?;
        }
        Ok(())
    }
}

/// Parse the values of one ascii record line.
fn parse_ascii_record(
    path: &std::path::Path,
    line: &[u8],
    line_no: usize,
    el: &Element,
    vals: &mut [f64],
    list_prop: Option<usize>,
    list: &mut Vec<f64>,
) -> Result<(), IoError> {
    let mut toks = line
        .split(|b| b.is_ascii_whitespace())
        .filter(|t| !t.is_empty());
    let mut field = 0usize;
    let mut next = |what: &str| -> Result<f64, IoError> {
        field += 1;
        let Some(t) = toks.next() else {
            return Err(IoError::Content {
                path: path.to_path_buf(),
                line: line_no,
                message: format!(
                    "element '{}': field {field} ({what}) is missing (too few values on the line)",
                    el.name
                ),
            });
        };
        parse_f64(t).ok_or_else(|| IoError::NotANumber {
            path: path.to_path_buf(),
            line: line_no,
            field,
            text: snippet(t),
        })
    };
    for (k, p) in el.props.iter().enumerate() {
        match p.kind {
            // A declared float is a float: round to f32 as a binary file would.
            Kind::Scalar(Scalar::F32) => vals[k] = f64::from(next(&p.name)? as f32),
            Kind::Scalar(_) => vals[k] = next(&p.name)?,
            Kind::List { .. } => {
                let n = next(&p.name)?;
                if !(n >= 0.0 && n.fract() == 0.0 && n <= 1e6) {
                    return Err(IoError::Content {
                        path: path.to_path_buf(),
                        line: line_no,
                        message: format!("list '{}' has invalid length {n}", p.name),
                    });
                }
                for _ in 0..n as usize {
                    let v = next(&p.name)?;
                    if list_prop == Some(k) {
                        list.push(v);
                    }
                }
            }
        }
    }
    Ok(())
}
