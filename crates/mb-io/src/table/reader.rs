//! The chunk reader of a text table: the file is read in blocks (one reused buffer, cut after
//! its last newline, the partial line carried over); each block is cut at newlines into parse
//! chunks of an eighth of a block (1 MiB), parsed in parallel with rayon into reused column
//! buffers, and handed out in order. The cuts depend on the bytes only, so points, errors and
//! line numbers are the same for any thread count. Memory: one block of text and the points
//! it decodes to. Line numbers are computed only for an error, by counting the newlines before
//! it.

use mb_core::PointCloud;
use nalgebra::Point3;
use rayon::prelude::*;

use super::{chunk_bounds, first_data_line, parse_chunk, Columns, LineErr, TableLayout};
use crate::bytes::ByteSource;
use crate::chunk::{append_range, ScanSource};
use crate::error::IoError;

/// The longest line accepted.
const MAX_LINE_BYTES: usize = 8 << 20;

/// The most bytes searched for the first data lines of a file.
const MAX_PREFIX_BYTES: usize = 64 << 20;

/// Buffer the file's start until it holds `lines` complete data lines (blank and `#` comment
/// lines do not count) or the whole file.
pub(crate) fn buffer_first_lines(src: &mut ByteSource, lines: usize) -> Result<(), IoError> {
    loop {
        let b = src.buffered();
        let mut found = 0;
        let mut at = (0, 1);
        while let Some((_, end, line)) = first_data_line(b, at.0, at.1) {
            if end >= b.len() {
                break;
            }
            found += 1;
            at = (end + 1, line + 1);
            if found == lines {
                return Ok(());
            }
        }
        if b.len() > MAX_PREFIX_BYTES {
            return Err(IoError::Content {
                path: src.path().to_path_buf(),
                line: 1,
                message: format!(
                    "no complete data line in the first {} MiB",
                    MAX_PREFIX_BYTES >> 20
                ),
            });
        }
        if !src.fill_more()? {
            return Ok(());
        }
    }
}

/// Reads a table from the cursor of `src`, whose line is `first_line` (1-based); `map` turns
/// the raw `[x, y, z]` fields into the output position (unit and frame changes).
pub(crate) struct TableReader<F> {
    src: ByteSource,
    layout: TableLayout,
    map: F,
    /// Column buffers of the parse chunks, reused from block to block.
    bufs: Vec<Columns>,
    /// `bufs[..ready]` hold the current block's points.
    ready: usize,
    /// Next point to hand out: (buffer, index).
    cursor: (usize, usize),
    /// The error that ends the current block, after its points.
    error: Option<IoError>,
    /// Line number of the next block's first line.
    line_base: usize,
    /// No block is left to parse.
    done: bool,
    /// Points and body bytes parsed so far (for the size estimate).
    parsed: (u64, u64),
}

impl<F> TableReader<F>
where
    F: Fn([f64; 3]) -> Point3<f64> + Send + Sync,
{
    pub(crate) fn new(src: ByteSource, first_line: usize, layout: TableLayout, map: F) -> Self {
        TableReader {
            src,
            layout,
            map,
            bufs: Vec::new(),
            ready: 0,
            cursor: (0, 0),
            error: None,
            line_base: first_line,
            done: false,
            parsed: (0, 0),
        }
    }

    /// Parse the next block into the column buffers; an error is kept for after its points.
    fn parse_block(&mut self, dropped: &mut usize) -> Result<(), IoError> {
        let block = self.src.block();
        let mut eof = !self.src.fill_to(block)?;
        // Cut after the block's last newline; a line longer than the block is read on.
        let cut = loop {
            let buf = self.src.buffered();
            if eof {
                break buf.len();
            }
            if let Some(p) = buf.iter().rposition(|&b| b == b'\n') {
                break p + 1;
            }
            if buf.len() >= MAX_LINE_BYTES {
                return Err(IoError::Content {
                    path: self.src.path().to_path_buf(),
                    line: self.line_base,
                    message: format!(
                        "line longer than {} MiB: not a point table",
                        MAX_LINE_BYTES >> 20
                    ),
                });
            }
            eof = !self.src.fill_more()?;
        };
        let buf = self.src.buffered();
        let body = &buf[..cut];
        let bounds = chunk_bounds(body, block / 8);
        while self.bufs.len() < bounds.len() {
            self.bufs.push(Columns::with_layout(&self.layout.targets));
        }
        let spec = &self.layout;
        let map = &self.map;
        let results: Vec<Result<(), (usize, LineErr)>> = bounds
            .par_iter()
            .zip(self.bufs.par_iter_mut())
            .map(|(&(a, b), cols)| {
                cols.clear();
                let mut off = 0;
                parse_chunk(&body[a..b], spec, map, cols, |o| off = o).map_err(|e| (a + off, e))
            })
            .collect();
        let mut ready = bounds.len();
        for (j, r) in results.into_iter().enumerate() {
            if let Err((offset, e)) = r {
                let line = self.line_base + body[..offset].iter().filter(|&&b| b == b'\n').count();
                let path = self.src.path().to_path_buf();
                self.error = Some(match e {
                    LineErr::NotANumber { field, text } => IoError::NotANumber {
                        path,
                        line,
                        field,
                        text,
                    },
                    LineErr::ColumnCount { found } => IoError::ColumnCount {
                        path,
                        line,
                        expected: self.layout.targets.len(),
                        found,
                        layout: self.layout.layout.clone(),
                    },
                    LineErr::NonFinite => IoError::NonFinite {
                        path,
                        location: format!("line {line}"),
                    },
                });
                ready = j + 1;
                break;
            }
        }
        for c in &self.bufs[..ready] {
            *dropped += c.dropped;
            self.line_base += c.lines;
            self.parsed.0 += c.cloud.len() as u64;
        }
        self.parsed.1 += cut as u64;
        self.ready = ready;
        self.cursor = (0, 0);
        self.src.consume(cut);
        self.done = self.error.is_some() || (eof && self.src.buffered().is_empty());
        Ok(())
    }
}

impl<F> ScanSource for TableReader<F>
where
    F: Fn([f64; 3]) -> Point3<f64> + Send + Sync,
{
    fn fill(
        &mut self,
        out: &mut PointCloud,
        max: usize,
        dropped: &mut usize,
    ) -> Result<bool, IoError> {
        let mut left = max;
        loop {
            while left > 0 && self.cursor.0 < self.ready {
                let cols = &self.bufs[self.cursor.0].cloud;
                let (b, i) = self.cursor;
                let k = (cols.len() - i).min(left);
                append_range(out, cols, i..i + k);
                left -= k;
                self.cursor = if i + k == cols.len() {
                    (b + 1, 0)
                } else {
                    (b, i + k)
                };
            }
            let exhausted = self.cursor.0 >= self.ready;
            if left == 0 && !(exhausted && self.done && self.error.is_none()) {
                return Ok(false);
            }
            if exhausted {
                if let Some(e) = self.error.take() {
                    return Err(e);
                }
                if self.done {
                    return Ok(true);
                }
                self.parse_block(dropped)?;
            }
        }
    }

    fn remaining_hint(&self) -> usize {
        let ready: usize = self.bufs[..self.ready]
            .iter()
            .map(|c| c.cloud.len())
            .sum::<usize>()
            .saturating_sub(
                self.bufs[..self.cursor.0.min(self.ready)]
                    .iter()
                    .map(|c| c.cloud.len())
                    .sum::<usize>()
                    + self.cursor.1,
            );
        let left = self.src.remaining();
        let estimate = match self.parsed {
            (p, b) if b > 0 => (left as f64 / b as f64 * p as f64 * 1.05) as u64,
            _ => 0,
        };
        ready + estimate.min(left / 2) as usize
    }
}
