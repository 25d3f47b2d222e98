//! Streaming against the whole-file read on the same bytes: the first input byte picks the
//! format (PLY, PCD, XYZ, LAS, raw records, a 3DTK scan), the chunk size (1, 7, 100, 4096) and
//! strict NaN handling; the rest is the file. Both reads must give the same error, or the same
//! points bit for bit; every chunk must be within the chunk size and valid.
#![no_main]
use libfuzzer_sys::fuzz_target;
use meshbench_fuzz::{check_loaded, put, same_loaded, scratch, stream_collect};
use mb_io::{read_input, InputFormat, ReadOptions};

const CHUNKS: [usize; 4] = [1, 7, 100, 4096];

fuzz_target!(|data: &[u8]| {
    static HOOK: std::sync::Once = std::sync::Once::new();
    // The las crate's panics are caught and reported as errors (see the las target).
    HOOK.call_once(|| {
        let _ = std::panic::take_hook();
    });
    let Some((&sel, rest)) = data.split_first() else { return };
    let (format, path, columns) = match sel % 6 {
        0 => (InputFormat::Ply, put("s.ply", rest), None),
        1 => (InputFormat::Pcd, put("s.pcd", rest), None),
        2 => (InputFormat::Xyz, put("s.xyz", rest), None),
        3 => (InputFormat::Las, put("s.las", rest), None),
        4 => (InputFormat::Raw, put("s.bin", rest), Some(if sel & 0x40 != 0 { "x,y,z,r,g,b" } else { "x,y,z,intensity" })),
        _ => {
            let dir = scratch().join("stream_dtk");
            let _ = std::fs::create_dir_all(&dir);
            let _ = std::fs::write(dir.join("scan000.pose"), b"10 0 -5\n0 30 0\n");
            let _ = put("stream_dtk/scan000.3d", rest);
            (InputFormat::Dtk, dir, None)
        }
    };
    let options = ReadOptions {
        format: Some(format),
        columns: columns.map(str::to_string),
        strict_nonfinite: sel & 0x20 != 0,
        ..ReadOptions::default()
    };
    let chunk = CHUNKS[usize::from((sel >> 3) & 3)];
    let whole = read_input(&path, &options);
    let streamed = stream_collect(&path, &options, chunk);
    match (&whole, &streamed) {
        (Ok(a), Ok(b)) => {
            check_loaded(a);
            assert!(same_loaded(a, b), "streamed in chunks of {chunk} differs from the whole read");
        }
        (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string()),
        (a, b) => panic!("whole {:?} but streamed {:?}", a.as_ref().err(), b.as_ref().err()),
    }
});
