//! PCD, any encoding (ascii / binary / binary_compressed): raw bytes.
#![no_main]
use libfuzzer_sys::fuzz_target;
use meshbench_fuzz::{put, read_and_check};
use mb_io::{InputFormat, ReadOptions};

fuzz_target!(|data: &[u8]| {
    let p = put("in.pcd", data);
    read_and_check(&p, Some(InputFormat::Pcd), ReadOptions::default());
});
