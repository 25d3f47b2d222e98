//! PCD binary_compressed, structure-aware: a fixed valid-looking header whose FIELDS / SIZE /
//! TYPE / COUNT / WIDTH / HEIGHT come from the first input bytes, then `DATA
//! binary_compressed` and the rest of the input as the (compressed size, size, LZF) body.
#![no_main]
use libfuzzer_sys::fuzz_target;
use meshbench_fuzz::{put, read_and_check};
use mb_io::{InputFormat, ReadOptions};

const LAYOUTS: [(&str, &str, &str, &str); 4] = [
    ("x y z", "4 4 4", "F F F", "1 1 1"),
    ("x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1"),
    ("x y z rgb", "4 4 4 4", "F F F U", "1 1 1 1"),
    ("x y z normal_x _", "8 8 8 4 1", "F F F F U", "1 1 1 1 3"),
];

fuzz_target!(|data: &[u8]| {
    if data.len() < 3 {
        return;
    }
    let (fields, size, ty, count) = LAYOUTS[(data[0] & 3) as usize];
    let width = u16::from_le_bytes([data[1], data[2]]) as u32 % 5000;
    let height = if data[0] & 4 != 0 { 2 } else { 1 };
    let header = format!(
        "# .PCD v0.7\nVERSION 0.7\nFIELDS {fields}\nSIZE {size}\nTYPE {ty}\nCOUNT {count}\n\
         WIDTH {width}\nHEIGHT {height}\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {}\nDATA binary_compressed\n",
        width * height
    );
    let mut bytes = header.into_bytes();
    bytes.extend_from_slice(&data[3..]);
    let p = put("in.pcd", &bytes);
    read_and_check(&p, Some(InputFormat::Pcd), ReadOptions::default());
});
