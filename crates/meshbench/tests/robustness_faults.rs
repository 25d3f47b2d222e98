//! Robustness (issue 8): faults while writing. Runs the `meshbench` binary on a small
//! generated PLY and checks that an unwritable output, a full disk (a small tmpfs, or a
//! file-size limit) and an interrupted eval (SIGINT / SIGTERM mid-run) leave every file that
//! is there complete and parseable, no truncated file and no stray temporary file, that the
//! exit code says what happened, and that a rerun completes.
//!
//! tmpfs cases need `mount` (root); they are skipped with a printed notice where it fails.

#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers outside #[test] fns

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_meshbench");

/// Two perpendicular planes, 5,200 points, binary PLY: an eval --quick of it takes ~5 s.
fn small_ply(dir: &Path) -> PathBuf {
    let mut rng = mb_core::synth::SplitMix64::new(1);
    let mut pts = Vec::new();
    for i in 0..60 {
        for j in 0..60 {
            pts.push([
                i as f32 * 0.02,
                j as f32 * 0.02,
                0.01 * rng.uniform() as f32,
            ]);
        }
    }
    for i in 0..40 {
        for j in 0..40 {
            pts.push([
                i as f32 * 0.02,
                0.005 * rng.uniform() as f32,
                j as f32 * 0.02,
            ]);
        }
    }
    let mut b = format!(
        "ply\nformat binary_little_endian 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nend_header\n",
        pts.len()
    )
    .into_bytes();
    for p in &pts {
        for c in p {
            b.extend_from_slice(&c.to_le_bytes());
        }
    }
    let path = dir.join("small.ply");
    std::fs::write(&path, b).unwrap();
    path
}

/// The arguments of `meshbench mesh INPUT -o OUT --voxel-size S`, then `extra`.
fn mesh_args(input: &Path, out: &Path, voxel_size: &str, extra: &[&str]) -> Vec<String> {
    let mut v = vec![
        "mesh".to_string(),
        input.display().to_string(),
        "-o".into(),
        out.display().to_string(),
        "--voxel-size".into(),
        voxel_size.into(),
    ];
    v.extend(extra.iter().map(|a| a.to_string()));
    v
}

/// The arguments of `meshbench eval INPUT --quick --out OUT`.
fn eval_args(input: &Path, out: &Path) -> Vec<String> {
    vec![
        "eval".to_string(),
        input.display().to_string(),
        "--quick".into(),
        "--out".into(),
        out.display().to_string(),
    ]
}

/// Extra `mesh` arguments: the marching-cubes mesher (its output is big enough to fill a small disk).
const MARCHING_CUBES: &[&str] = &["--method", "marching-cubes"];

fn run(args: &[String]) -> Output {
    Command::new(BIN).args(args).output().unwrap()
}

/// Run under a file-size limit (`ulimit -f`, KiB in bash).
fn run_fsize_limited(kib: u64, args: &[String]) -> Output {
    Command::new("bash")
        .arg("-c")
        .arg(format!("ulimit -f {kib}; exec \"$0\" \"$@\""))
        .arg(BIN)
        .args(args)
        .output()
        .unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
    if let Ok(rd) = std::fs::read_dir(dir) {
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(&p, out);
            } else {
                out.push(p);
            }
        }
    }
}

fn files(dir: &Path) -> Vec<PathBuf> {
    let mut v = Vec::new();
    walk(dir, &mut v);
    v.sort();
    v
}

/// Every file under `dir` is complete: no temporary files; results.csv parses with the
/// documented header and rows of the right width; each row's mesh exists and parses; PNGs end
/// with IEND; SVGs end with `</svg>`; PLYs parse. Returns the number of CSV data rows.
fn assert_intact(dir: &Path) -> usize {
    let all = files(dir);
    let stray: Vec<_> = all
        .iter()
        .filter(|p| {
            p.file_name()
                .is_some_and(|n| n.to_string_lossy().ends_with(".tmp"))
        })
        .collect();
    assert!(stray.is_empty(), "stray temporary files: {stray:?}");
    assert_complete(dir, &all)
}

/// Like [`assert_intact`] but tolerates hidden `*.tmp` files (a forced exit inside an atomic
/// write cannot clean up); every visible file must still be complete.
fn assert_complete_ignoring_tmp(dir: &Path) -> usize {
    let all: Vec<PathBuf> = files(dir)
        .into_iter()
        .filter(|p| !p.to_string_lossy().ends_with(".tmp"))
        .collect();
    assert_complete(dir, &all)
}

fn assert_complete(dir: &Path, all: &[PathBuf]) -> usize {
    let mut rows = 0;
    let csv_path = dir.join("results.csv");
    if csv_path.exists() {
        let mut r = csv::Reader::from_path(&csv_path).unwrap();
        let header = r.headers().unwrap().clone();
        assert_eq!(header.get(0), Some("experiment"));
        let mesh_col = header
            .iter()
            .position(|h| h == "mesh_path")
            .expect("mesh_path column");
        let status_col = header
            .iter()
            .position(|h| h == "status")
            .expect("status column");
        for rec in r.records() {
            let rec = rec.unwrap_or_else(|e| panic!("results.csv does not parse: {e}"));
            assert_eq!(rec.len(), header.len(), "short row in results.csv");
            assert!(
                matches!(rec.get(status_col), Some("ok") | Some("failed")),
                "{rec:?}"
            );
            let m = rec.get(mesh_col).unwrap();
            if !m.is_empty() {
                let p = dir.join(m);
                assert!(p.exists(), "row names a mesh that is not there: {m}");
            }
            rows += 1;
        }
    }
    for p in all {
        let name = p.display().to_string();
        let bytes = std::fs::read(p).unwrap();
        if name.ends_with(".ply") {
            mb_io::read_mesh_ply(p).unwrap_or_else(|e| panic!("{name} does not parse: {e}"));
        } else if name.ends_with(".png") {
            assert!(
                bytes.starts_with(b"\x89PNG") && bytes.ends_with(b"IEND\xaeB`\x82"),
                "truncated PNG {name}"
            );
        } else if name.ends_with(".svg") {
            assert!(
                String::from_utf8_lossy(&bytes)
                    .trim_end()
                    .ends_with("</svg>"),
                "truncated SVG {name}"
            );
        } else if name.ends_with(".md") {
            assert!(!bytes.is_empty(), "empty {name}");
        }
    }
    rows
}

/// A tmpfs mounted for the test, unmounted on drop.
struct Tmpfs(PathBuf);

impl Tmpfs {
    fn mount(dir: &Path, options: &str) -> Option<Tmpfs> {
        std::fs::create_dir_all(dir).ok()?;
        let ok = Command::new("mount")
            .args(["-t", "tmpfs", "-o", options, "tmpfs"])
            .arg(dir)
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success());
        if ok {
            Some(Tmpfs(dir.to_path_buf()))
        } else {
            println!(
                "skipping: cannot mount a tmpfs at {} (needs root)",
                dir.display()
            );
            None
        }
    }

    fn remount(&self, options: &str) {
        let s = Command::new("mount")
            .args(["-o", &format!("remount,{options}")])
            .arg(&self.0)
            .status()
            .unwrap();
        assert!(s.success());
    }
}

impl Drop for Tmpfs {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg(&self.0).status();
    }
}

#[test]
fn mesh_into_an_unwritable_place_fails_cleanly() {
    let tmp = tempfile::tempdir().unwrap();
    let input = small_ply(tmp.path());
    let file = tmp.path().join("file.txt");
    std::fs::write(&file, "not a folder").unwrap();
    let out = file.join("out.ply");
    let o = run(&mesh_args(&input, &out, "0.05", &[]));
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("out.ply"), "the error names the output: {e}");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "not a folder");
    // a read-only file system (root ignores permission bits, not a ro mount)
    if let Some(ro) = Tmpfs::mount(&tmp.path().join("ro"), "size=1m,ro") {
        let out = ro.0.join("out.ply");
        let o = run(&mesh_args(&input, &out, "0.05", &[]));
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{e}");
        assert!(e.to_lowercase().contains("read-only"), "{e}");
        assert!(files(&ro.0).is_empty());
    }
}

#[test]
fn eval_into_an_unwritable_folder_fails_cleanly() {
    let tmp = tempfile::tempdir().unwrap();
    let input = small_ply(tmp.path());
    let file = tmp.path().join("file.txt");
    std::fs::write(&file, "x").unwrap();
    let out = file.join("res");
    let o = run(&eval_args(&input, &out));
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("cannot create the results folder"), "{e}");
    if let Some(ro) = Tmpfs::mount(&tmp.path().join("ro"), "size=1m,ro") {
        let out = ro.0.join("res");
        let o = run(&eval_args(&input, &out));
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
        assert!(files(&ro.0).is_empty());
    }
}

#[test]
fn mesh_on_a_full_disk_leaves_no_partial_ply() {
    let tmp = tempfile::tempdir().unwrap();
    let input = small_ply(tmp.path());
    let Some(fs) = Tmpfs::mount(&tmp.path().join("full"), "size=64k") else {
        return;
    };
    let out = fs.0.join("out.ply");
    let o = run(&mesh_args(&input, &out, "0.02", MARCHING_CUBES));
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("No space left"), "{e}");
    assert!(files(&fs.0).is_empty(), "left behind: {:?}", files(&fs.0));
    // more room: the rerun completes
    fs.remount("size=16m");
    let o = run(&mesh_args(&input, &out, "0.02", MARCHING_CUBES));
    assert!(o.status.success(), "{}", stderr(&o));
    mb_io::read_mesh_ply(&out).unwrap();
}

/// Regression: under `ulimit -f` the kernel sends SIGXFSZ, whose default action killed the
/// process mid-write and left `.out.ply.XXXXXX.tmp` behind (exit 153). The binary now catches
/// SIGXFSZ, so the write fails with EFBIG ("File too large") and the temp file is removed.
#[test]
fn mesh_over_a_file_size_limit_fails_cleanly() {
    let tmp = tempfile::tempdir().unwrap();
    let input = small_ply(tmp.path());
    let dir = tmp.path().join("out");
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("out.ply");
    let o = run_fsize_limited(8, &mesh_args(&input, &out, "0.02", MARCHING_CUBES));
    let e = stderr(&o);
    assert_eq!(
        o.status.code(),
        Some(1),
        "killed by a signal? {:?} {e}",
        o.status
    );
    assert!(e.contains("File too large"), "{e}");
    assert!(files(&dir).is_empty(), "left behind: {:?}", files(&dir));
}

#[test]
fn eval_on_a_full_disk_keeps_what_was_written_and_reruns() {
    let tmp = tempfile::tempdir().unwrap();
    let input = small_ply(tmp.path());
    let Some(fs) = Tmpfs::mount(&tmp.path().join("full"), "size=200k") else {
        return;
    };
    let out = fs.0.join("res");
    let o = run(&eval_args(&input, &out));
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("No space left"), "{e}");
    let rows = assert_intact(&out);
    println!(
        "full disk: {rows} rows kept; error: {}",
        e.lines().last().unwrap_or("")
    );
    fs.remount("size=64m");
    let o = run(&eval_args(&input, &out));
    assert!(o.status.success(), "rerun: {}", stderr(&o));
    assert!(assert_intact(&out) > rows);
    assert!(out.join("report.md").exists());
}

#[test]
fn eval_over_a_file_size_limit_fails_cleanly() {
    let tmp = tempfile::tempdir().unwrap();
    let input = small_ply(tmp.path());
    let out = tmp.path().join("res");
    let o = run_fsize_limited(40, &eval_args(&input, &out));
    let e = stderr(&o);
    assert_eq!(
        o.status.code(),
        Some(1),
        "killed by a signal? {:?} {e}",
        o.status
    );
    assert!(e.contains("File too large"), "{e}");
    assert_intact(&out);
}

fn spawn_eval(input: &Path, out: &Path) -> Child {
    Command::new(BIN)
        .args(eval_args(input, out))
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Wait until results.csv holds at least `rows` data rows (or the child exits).
fn wait_rows(child: &mut Child, csv: &Path, rows: usize) {
    let t0 = Instant::now();
    while t0.elapsed() < Duration::from_secs(120) {
        if let Ok(s) = std::fs::read_to_string(csv) {
            if s.lines().count() > rows {
                return;
            }
        }
        if child.try_wait().unwrap().is_some() {
            return;
        }
        std::thread::sleep(Duration::from_millis(10));
    }
}

/// Send `SIG<sig>` to the child; whether `kill` succeeded (the child may have exited).
fn signal(child: &Child, sig: &str) -> bool {
    Command::new("kill")
        .args([&format!("-{sig}"), &child.id().to_string()])
        .status()
        .is_ok_and(|s| s.success())
}

fn interrupted_eval(sig: &str, twice: bool) -> (Option<i32>, String, PathBuf, tempfile::TempDir) {
    let tmp = tempfile::tempdir().unwrap();
    let input = small_ply(tmp.path());
    let out = tmp.path().join("res");
    let mut child = spawn_eval(&input, &out);
    wait_rows(&mut child, &out.join("results.csv"), 2);
    assert!(signal(&child, sig));
    if twice {
        std::thread::sleep(Duration::from_millis(5));
        signal(&child, sig);
    }
    let o = child.wait_with_output().unwrap();
    (o.status.code(), stderr(&o), out, tmp)
}

#[test]
fn eval_interrupted_by_sigint_keeps_results_and_reruns() {
    let (code, e, out, tmp) = interrupted_eval("INT", false);
    assert_eq!(code, Some(130), "{e}");
    assert!(e.contains("interrupted by SIGINT"), "{e}");
    let rows = assert_intact(&out);
    assert!(rows >= 2, "{rows}");
    assert!(
        out.join("report.md").exists(),
        "an interrupted run still writes its report"
    );
    let input = tmp.path().join("small.ply");
    let o = run(&eval_args(&input, &out));
    assert!(o.status.success(), "rerun: {}", stderr(&o));
    assert!(assert_intact(&out) > rows);
}

/// SIGTERM is reported as such and exits 143 (128 + 15).
#[test]
fn eval_interrupted_by_sigterm_keeps_results_and_reruns() {
    let (code, e, out, tmp) = interrupted_eval("TERM", false);
    assert_eq!(code, Some(143), "{e}");
    assert!(e.contains("interrupted by SIGTERM"), "{e}");
    let rows = assert_intact(&out);
    assert!(rows >= 2);
    let input = tmp.path().join("small.ply");
    let o = run(&eval_args(&input, &out));
    assert!(o.status.success(), "rerun: {}", stderr(&o));
    assert_intact(&out);
}

/// A second SIGINT exits at once (128 + 2); what is on disk is still complete.
#[test]
fn eval_interrupted_twice_exits_at_once_with_files_intact() {
    let (code, e, out, _tmp) = interrupted_eval("INT", true);
    assert_eq!(code, Some(130), "{e}");
    let rows = assert_complete_ignoring_tmp(&out);
    assert!(rows >= 2);
}

/// `meshbench mesh` killed by SIGINT at any moment (it has no handler: the default action
/// ends it) never leaves a truncated output: the PLY is absent or complete. A stray hidden
/// `.out.ply.*.tmp` can remain when the signal lands inside the atomic write (reported, not
/// asserted).
#[test]
fn mesh_interrupted_at_any_moment_leaves_no_truncated_ply() {
    let tmp = tempfile::tempdir().unwrap();
    let input = small_ply(tmp.path());
    let mut strays = 0;
    for delay_ms in [5u64, 20, 40, 80, 120, 200, 300] {
        let dir = tmp.path().join(format!("d{delay_ms}"));
        std::fs::create_dir_all(&dir).unwrap();
        let out = dir.join("out.ply");
        let child = Command::new(BIN)
            .args(mesh_args(
                &input,
                &out,
                "0.01",
                &["--method", "marching-cubes", "--ascii"],
            ))
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(Duration::from_millis(delay_ms));
        signal(&child, "INT");
        let o = child.wait_with_output().unwrap();
        if out.exists() {
            mb_io::read_mesh_ply(&out)
                .unwrap_or_else(|e| panic!("truncated output after {delay_ms} ms: {e}"));
        }
        strays += files(&dir)
            .iter()
            .filter(|p| p.to_string_lossy().ends_with(".tmp"))
            .count();
        println!(
            "SIGINT after {delay_ms} ms: status {:?}, output {}",
            o.status,
            if out.exists() { "complete" } else { "absent" }
        );
    }
    println!("stray temporary files: {strays}");
}
