//! PLY, ascii: the fuzz input follows `ply\nformat ascii 1.0\n` (header rest + body).
#![no_main]
use libfuzzer_sys::fuzz_target;
use meshbench_fuzz::{put, read_and_check};
use mb_io::{InputFormat, ReadOptions};

fuzz_target!(|data: &[u8]| {
    let mut bytes = b"ply\nformat ascii 1.0\n".to_vec();
    bytes.extend_from_slice(data);
    let p = put("in.ply", &bytes);
    read_and_check(&p, Some(InputFormat::Ply), ReadOptions::default());
});
