//! XYZ / TXT / CSV text: the first byte picks the column handling (auto, a header-like spec,
//! strict NaN), the rest is the file.
#![no_main]
use libfuzzer_sys::fuzz_target;
use meshbench_fuzz::{put, read_and_check};
use mb_io::{InputFormat, ReadOptions};

const SPECS: [Option<&str>; 4] = [None, Some("x,y,z"), Some("x,y,z,intensity,_,temperature"), Some("_,x,y,z,red,green,blue")];

fuzz_target!(|data: &[u8]| {
    let Some((&sel, rest)) = data.split_first() else { return };
    let name = if sel & 8 != 0 { "in.csv" } else { "in.xyz" };
    let p = put(name, rest);
    let options = ReadOptions {
        columns: SPECS[(sel & 3) as usize].map(str::to_string),
        strict_nonfinite: sel & 4 != 0,
        ..ReadOptions::default()
    };
    read_and_check(&p, Some(InputFormat::Xyz), options);
});
