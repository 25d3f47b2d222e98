//! 3DTK pose and frames files: the input is `scan000.pose` (first byte even) or
//! `scan000.frames` (odd) next to a small valid scan.
#![no_main]
use libfuzzer_sys::fuzz_target;
use meshbench_fuzz::{put, read_and_check, scratch};
use mb_io::{InputFormat, ReadOptions};

fuzz_target!(|data: &[u8]| {
    let Some((&sel, rest)) = data.split_first() else { return };
    let dir = scratch().join(if sel & 1 == 0 { "dtk_pose" } else { "dtk_frames" });
    let _ = std::fs::create_dir_all(&dir);
    let _ = std::fs::write(dir.join("scan000.3d"), b"100 0 0\n0 100 0\n0 0 100\n50 50 50\n");
    let name = if sel & 1 == 0 { "scan000.pose" } else { "scan000.frames" };
    let _ = std::fs::write(dir.join(name), rest);
    let _ = put("unused", b"");
    read_and_check(&dir, Some(InputFormat::Dtk), ReadOptions::default());
});
