//! 3DTK scan files: the input is `scan000.3d` of a one-scan folder with a valid pose; the
//! first byte picks reflectance-as-temperature.
#![no_main]
use libfuzzer_sys::fuzz_target;
use meshbench_fuzz::{put, read_and_check, scratch};
use mb_io::{InputFormat, ReadOptions};

fuzz_target!(|data: &[u8]| {
    let Some((&sel, rest)) = data.split_first() else { return };
    let dir = scratch().join("dtk_scan");
    let _ = std::fs::create_dir_all(&dir);
    let _ = std::fs::write(dir.join("scan000.pose"), b"0 0 0\n0 0 0\n");
    let _ = put("dtk_scan/scan000.3d", rest);
    let options = ReadOptions { reflectance_is_temperature: sel & 1 != 0, ..ReadOptions::default() };
    read_and_check(&dir, Some(InputFormat::Dtk), options);
});
