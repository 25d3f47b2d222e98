//! Binary records encoded on every thread and written in order: a mesh's records are encoded
//! window by window, each window's blocks in parallel, while the previous window is written,
//! so the bytes are those of one thread encoding record after record.

use std::io::Write;

use rayon::prelude::*;

/// Records per block one thread encodes at a time.
const BLOCK: usize = 1 << 15;
/// Blocks per window: the memory in flight is two windows of encoded blocks (a few MB).
const WINDOW_BLOCKS: usize = 8;

/// Write records `0..n` to `w`, record `i` encoded by `encode(i, out)` appending its bytes.
pub(crate) fn write_records<W, F>(w: &mut W, n: usize, encode: F) -> std::io::Result<()>
where
    W: Write + Send,
    F: Fn(usize, &mut Vec<u8>) + Sync,
{
    // Each window's blocks are encoded into the buffers the window before last was written
    // from, so the buffers are allocated once.
    let encode_window = |start: usize, blocks: &mut Vec<Vec<u8>>| {
        let end = (start + BLOCK * WINDOW_BLOCKS).min(n);
        blocks.resize_with(WINDOW_BLOCKS, Vec::new);
        blocks.par_iter_mut().enumerate().for_each(|(k, out)| {
            out.clear();
            let first = start + k * BLOCK;
            for i in first..(first + BLOCK).min(end) {
                encode(i, out);
            }
        });
    };
    let mut encoded: Vec<Vec<u8>> = Vec::new();
    let mut spare: Vec<Vec<u8>> = Vec::new();
    let mut start = 0;
    while start < n {
        let (written, ()) = rayon::join(
            || encoded.iter().try_for_each(|b| w.write_all(b)),
            || encode_window(start, &mut spare),
        );
        written?;
        std::mem::swap(&mut encoded, &mut spare);
        start += BLOCK * WINDOW_BLOCKS;
    }
    encoded.iter().try_for_each(|b| w.write_all(b))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Brute force: one thread encoding record after record gives the same bytes, for counts
    /// around the block and window sizes.
    #[test]
    fn parallel_records_are_the_serial_bytes() {
        let encode = |i: usize, out: &mut Vec<u8>| {
            out.extend_from_slice(&(i as u32).to_le_bytes());
            out.extend(std::iter::repeat_n(i as u8, i % 3));
        };
        for n in [
            0,
            1,
            5,
            BLOCK - 1,
            BLOCK,
            BLOCK * WINDOW_BLOCKS + 7,
            3 * BLOCK * WINDOW_BLOCKS,
        ] {
            let mut expected = Vec::new();
            for i in 0..n {
                encode(i, &mut expected);
            }
            let mut got = Vec::new();
            write_records(&mut got, n, encode).unwrap_or_else(|e| panic!("{e}"));
            assert!(got == expected, "{n} records");
        }
    }
}
