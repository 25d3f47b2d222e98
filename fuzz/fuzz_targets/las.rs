//! LAS (through the `las` crate): raw bytes.
//!
//! mb-io wraps the third-party `las` parser in `catch_unwind` and turns its panics into an
//! error (las 0.11.2 overflows in `Header::offset_to_end_of_points` on a lying header). The
//! libFuzzer panic hook would abort on those caught panics too, so this target restores the
//! default hook: a panic that escapes `read_input` still aborts (libfuzzer-sys catches it at
//! the FFI boundary), a caught one is the error path the user sees.
#![no_main]
use libfuzzer_sys::fuzz_target;
use meshbench_fuzz::{put, read_and_check};
use mb_io::{InputFormat, ReadOptions};

fuzz_target!(|data: &[u8]| {
    static HOOK: std::sync::Once = std::sync::Once::new();
    HOOK.call_once(|| {
        let _ = std::panic::take_hook();
    });
    let p = put("in.las", data);
    read_and_check(&p, Some(InputFormat::Las), ReadOptions::default());
});
