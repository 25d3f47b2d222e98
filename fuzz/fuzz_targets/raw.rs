//! Raw float32 records: the first byte picks the layout and strict NaN handling, the rest is
//! the file.
#![no_main]
use libfuzzer_sys::fuzz_target;
use meshbench_fuzz::{put, read_and_check};
use mb_io::{InputFormat, ReadOptions};

const LAYOUTS: [&str; 4] = ["x,y,z", "x,y,z,intensity", "x,y,z,intensity,ring", "x,y,z,r,g,b"];

fuzz_target!(|data: &[u8]| {
    let Some((&sel, rest)) = data.split_first() else { return };
    let p = put("in.bin", rest);
    let options = ReadOptions {
        columns: Some(LAYOUTS[usize::from(sel & 3)].to_string()),
        strict_nonfinite: sel & 4 != 0,
        ..ReadOptions::default()
    };
    read_and_check(&p, Some(InputFormat::Raw), options);
});
