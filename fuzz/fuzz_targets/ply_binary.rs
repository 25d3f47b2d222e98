//! PLY, binary: the first input byte picks little or big endian; the rest follows the
//! `format` line (header rest + body). Also reads the same bytes strictly (NaN = error).
#![no_main]
use libfuzzer_sys::fuzz_target;
use meshbench_fuzz::{put, read_and_check};
use mb_io::{InputFormat, ReadOptions};

fuzz_target!(|data: &[u8]| {
    let Some((&sel, rest)) = data.split_first() else { return };
    let mut bytes = if sel & 1 == 0 {
        b"ply\nformat binary_little_endian 1.0\n".to_vec()
    } else {
        b"ply\nformat binary_big_endian 1.0\n".to_vec()
    };
    bytes.extend_from_slice(rest);
    let p = put("in.ply", &bytes);
    let strict = sel & 2 != 0;
    read_and_check(
        &p,
        Some(InputFormat::Ply),
        ReadOptions { strict_nonfinite: strict, ..ReadOptions::default() },
    );
});
