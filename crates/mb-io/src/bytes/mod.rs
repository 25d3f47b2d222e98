//! The readers' view of a file: a forward-only byte source with one bounded, reused look-ahead
//! buffer, and the byte counter behind [`Progress`](crate::chunk::Progress).

use std::io::{Read, Seek, SeekFrom};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use crate::error::IoError;

pub(crate) mod scalar;

/// Bytes read from the file per block (the look-ahead buffer holds about one block).
pub(crate) const BLOCK_BYTES: usize = 8 << 20;

/// Anything a reader can read from: a file, or bytes in memory (tests, fuzzing).
pub(crate) trait ReadSeek: Read + Seek + Send + Sync {}
impl<T: Read + Seek + Send + Sync> ReadSeek for T {}

/// A reader that records the furthest byte it reached (`base` + its own position) in a shared
/// counter, so another thread can draw a progress bar by bytes read.
pub(crate) struct Tracked<R> {
    inner: R,
    base: u64,
    pos: u64,
    consumed: Arc<AtomicU64>,
}

impl<R> Tracked<R> {
    /// `base` is the offset of this file within the whole input (3DTK folders are several).
    pub(crate) fn new(inner: R, base: u64, consumed: Arc<AtomicU64>) -> Self {
        Tracked {
            inner,
            base,
            pos: 0,
            consumed,
        }
    }
}

impl<R: Read> Read for Tracked<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.pos += n as u64;
        self.consumed
            .fetch_max(self.base + self.pos, Ordering::Relaxed);
        Ok(n)
    }
}

impl<R: Seek> Seek for Tracked<R> {
    fn seek(&mut self, to: SeekFrom) -> std::io::Result<u64> {
        self.pos = self.inner.seek(to)?;
        Ok(self.pos)
    }
}

/// A forward-only cursor over a file of known length with a look-ahead buffer that is filled
/// on demand and compacted (the consumed prefix dropped) before each refill, so it never holds
/// much more than the largest look-ahead asked for.
pub(crate) struct ByteSource {
    path: PathBuf,
    src: Box<dyn ReadSeek>,
    buf: Vec<u8>,
    /// Index in `buf` of the cursor.
    head: usize,
    /// File offset of `buf[0]`.
    base: u64,
    /// File length (from the file system; the source may turn out shorter).
    len: u64,
    eof: bool,
    /// Bytes per refill (a test knob; [`BLOCK_BYTES`] otherwise).
    block: usize,
}

impl ByteSource {
    pub(crate) fn new(path: &Path, src: Box<dyn ReadSeek>, len: u64, block: usize) -> Self {
        ByteSource {
            path: path.to_path_buf(),
            src,
            buf: Vec::new(),
            head: 0,
            base: 0,
            len,
            eof: false,
            block: block.max(1),
        }
    }

    /// The file (for error messages).
    pub(crate) fn path(&self) -> &Path {
        &self.path
    }

    /// Bytes per refill.
    pub(crate) fn block(&self) -> usize {
        self.block
    }

    /// File offset of the cursor.
    pub(crate) fn pos(&self) -> u64 {
        self.base + self.head as u64
    }

    /// File length.
    pub(crate) fn len(&self) -> u64 {
        self.len
    }

    /// Bytes of the file after the cursor.
    pub(crate) fn remaining(&self) -> u64 {
        self.len.saturating_sub(self.pos())
    }

    /// The buffered bytes at the cursor.
    #[inline]
    pub(crate) fn buffered(&self) -> &[u8] {
        &self.buf[self.head..]
    }

    /// Move the cursor `n` bytes on (`n` ≤ `buffered().len()`).
    #[inline]
    pub(crate) fn consume(&mut self, n: usize) {
        self.head = (self.head + n).min(self.buf.len());
    }

    fn read_err(&self, source: std::io::Error) -> IoError {
        IoError::Read {
            path: self.path.clone(),
            source,
        }
    }

    /// Drop the consumed prefix and read at least `want` more bytes unless the input ends.
    fn refill(&mut self, want: usize) -> Result<(), IoError> {
        if self.head > 0 {
            self.buf.drain(..self.head);
            self.base += self.head as u64;
            self.head = 0;
        }
        let mut left = want as u64;
        while left > 0 && !self.eof {
            let got = (&mut self.src)
                .take(left)
                .read_to_end(&mut self.buf)
                .map_err(|e| self.read_err(e))? as u64;
            if got == 0 {
                self.eof = true;
            }
            left = left.saturating_sub(got);
        }
        Ok(())
    }

    /// Make at least `n` bytes available at the cursor; `Ok(false)` when the input ends first
    /// (then everything left is buffered).
    #[inline]
    pub(crate) fn fill_to(&mut self, n: usize) -> Result<bool, IoError> {
        if self.buffered().len() >= n {
            return Ok(true);
        }
        let have = self.buffered().len();
        self.refill((n - have).max(self.block))?;
        Ok(self.buffered().len() >= n)
    }

    /// Read one more block; `Ok(false)` when nothing more could be read.
    pub(crate) fn fill_more(&mut self) -> Result<bool, IoError> {
        let have = self.buffered().len();
        self.refill(self.block)?;
        Ok(self.buffered().len() > have)
    }

    /// Skip `n` bytes without keeping them; `Ok(false)` when the input ends first.
    pub(crate) fn skip(&mut self, n: u64) -> Result<bool, IoError> {
        let have = self.buffered().len() as u64;
        if n <= have {
            self.consume(n as usize);
            return Ok(true);
        }
        self.base += self.buf.len() as u64;
        self.buf.clear();
        self.head = 0;
        let want = n - have;
        let got = std::io::copy(&mut (&mut self.src).take(want), &mut std::io::sink())
            .map_err(|e| self.read_err(e))?;
        self.base += got;
        Ok(got == want)
    }

    /// Parse a header at the cursor from a growing prefix of the input (64 KiB, doubled up
    /// to `max` bytes): `parse(path, prefix, complete)` returns the header and its length, or
    /// `None` to ask for more (`complete`: the prefix is the rest of the input). The cursor
    /// moves past the header; `Ok(None)` when `max` bytes did not hold it.
    pub(crate) fn read_header<T>(
        &mut self,
        max: usize,
        mut parse: impl FnMut(&Path, &[u8], bool) -> Result<Option<(T, usize)>, IoError>,
    ) -> Result<Option<T>, IoError> {
        let mut want = (64 << 10).min(max);
        loop {
            let complete = !self.fill_to(want)?;
            if let Some((header, len)) = parse(&self.path, self.buffered(), complete)? {
                self.consume(len);
                return Ok(Some(header));
            }
            if want >= max {
                return Ok(None);
            }
            want = (want * 2).min(max);
        }
    }

    /// The next line at the cursor: `(length without the newline, whether a newline follows)`,
    /// or `None` at the end of the input. A line longer than `max_line` bytes is an error at
    /// 1-based `line`.
    pub(crate) fn line(
        &mut self,
        line: usize,
        max_line: usize,
    ) -> Result<Option<(usize, bool)>, IoError> {
        let mut searched = 0;
        loop {
            let b = self.buffered();
            if let Some(p) = b[searched..].iter().position(|&c| c == b'\n') {
                return Ok(Some((searched + p, true)));
            }
            searched = b.len();
            if searched > max_line {
                return Err(IoError::Content {
                    path: self.path.clone(),
                    line,
                    message: format!("line longer than {} MiB", max_line >> 20),
                });
            }
            if !self.fill_more()? {
                let n = self.buffered().len();
                return Ok((n > 0).then_some((n, false)));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    fn source(bytes: &[u8], block: usize) -> ByteSource {
        let len = bytes.len() as u64;
        ByteSource::new(
            Path::new("mem"),
            Box::new(std::io::Cursor::new(bytes.to_vec())),
            len,
            block,
        )
    }

    #[test]
    fn fill_consume_skip_and_lines_across_tiny_blocks() {
        let data: Vec<u8> = b"ab\ncdef\n\nlast".to_vec();
        for block in [1, 2, 3, 64] {
            let mut s = source(&data, block);
            assert_eq!(s.line(1, 1 << 20).unwrap(), Some((2, true)));
            assert_eq!(&s.buffered()[..2], b"ab");
            s.consume(3);
            assert!(s.fill_to(4).unwrap());
            assert_eq!(&s.buffered()[..4], b"cdef");
            assert!(s.skip(6).unwrap());
            assert_eq!(s.pos(), 9);
            assert_eq!(s.line(4, 1 << 20).unwrap(), Some((4, false)));
            assert!(!s.fill_to(5).unwrap());
            s.consume(4);
            assert!(!s.fill_to(1).unwrap());
            assert_eq!(s.line(4, 1 << 20).unwrap(), None);
            assert!(!s.skip(1).unwrap());
        }
    }

    #[test]
    fn tracked_reader_counts_the_furthest_byte() {
        let c = Arc::new(AtomicU64::new(0));
        let mut t = Tracked::new(std::io::Cursor::new(vec![0u8; 100]), 1000, c.clone());
        let mut b = [0u8; 40];
        t.read_exact(&mut b).unwrap();
        assert_eq!(c.load(Ordering::Relaxed), 1040);
        t.seek(SeekFrom::Start(0)).unwrap();
        t.read_exact(&mut b[..10]).unwrap();
        assert_eq!(c.load(Ordering::Relaxed), 1040);
    }
}
