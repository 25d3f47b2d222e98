//! One results folder, one run: a second `meshbench eval` on a folder another run is writing
//! is refused at once, naming the first run's pid, host and start time; the lock goes with the
//! run (an interrupt, an error, a normal exit); a lock file left by a process that is gone is
//! taken over with a warning.

#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers outside #[test] fns

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use meshbench::out_lock::{OutputLock, LOCK_FILE};

const BIN: &str = env!("CARGO_BIN_EXE_meshbench");

/// A noisy `n × n` plane of 2 cm spacing as binary PLY.
fn plane_ply(dir: &Path, n: usize) -> PathBuf {
    let mut rng = mb_core::synth::SplitMix64::new(7);
    let mut b = format!(
        "ply\nformat binary_little_endian 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nend_header\n",
        n * n
    )
    .into_bytes();
    for i in 0..n {
        for j in 0..n {
            for c in [
                i as f32 * 0.02,
                j as f32 * 0.02,
                0.01 * rng.uniform() as f32,
            ] {
                b.extend_from_slice(&c.to_le_bytes());
            }
        }
    }
    let path = dir.join(format!("plane{n}.ply"));
    std::fs::write(&path, b).unwrap();
    path
}

fn eval_cmd(input: &Path, out: &Path, extra: &[&str]) -> Command {
    let mut c = Command::new(BIN);
    c.arg("eval")
        .arg(input)
        .args(["--quick", "--out"])
        .arg(out)
        .args(extra);
    c
}

/// This machine's host name as the lock records it.
fn host() -> String {
    gethostname::gethostname().to_string_lossy().into_owned()
}

/// Wait until the lock file names `pid` (or the child exits).
fn wait_for_lock(child: &mut Child, lock: &Path) -> bool {
    let t0 = Instant::now();
    while t0.elapsed() < Duration::from_secs(60) {
        if std::fs::read_to_string(lock)
            .is_ok_and(|s| s.lines().next() == Some(&format!("pid {}", child.id())))
        {
            return true;
        }
        if child.try_wait().unwrap().is_some() {
            return false;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    false
}

#[test]
fn a_second_run_on_the_same_folder_is_refused_at_once_naming_the_first() {
    let tmp = tempfile::tempdir().unwrap();
    // 90,000 points through two meshers and every experiment: the first run takes far
    // longer than the second needs to be refused.
    let input = plane_ply(tmp.path(), 300);
    let out = tmp.path().join("res");
    let lock = out.join(LOCK_FILE);
    let mut first = eval_cmd(&input, &out, &["--methods", "voxel-planes,marching-cubes"])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    assert!(
        wait_for_lock(&mut first, &lock),
        "the first run took no lock"
    );
    let t0 = Instant::now();
    let second = eval_cmd(&input, &out, &[]).output().unwrap();
    let took = t0.elapsed();
    let e = String::from_utf8_lossy(&second.stderr);
    println!("second run ({took:?}): {e}");
    assert!(
        first.try_wait().unwrap().is_none(),
        "the first run ended before the second was refused: the test proves nothing"
    );
    assert_eq!(second.status.code(), Some(1), "{e}");
    assert!(
        e.contains(&format!(
            "in use by another meshbench run (pid {} on host {}, started 20",
            first.id(),
            host()
        )),
        "{e}"
    );
    assert!(e.contains("Z: "), "the first run's start time, in UTC: {e}");
    assert!(e.contains(" eval "), "the first run's command line: {e}");
    assert!(took < Duration::from_secs(10), "refused after {took:?}");
    assert!(!e.contains(" done in "), "{e}");
    // The lock goes with the first run: interrupted, it exits 130 and the file is gone.
    assert!(Command::new("kill")
        .args(["-INT", &first.id().to_string()])
        .status()
        .unwrap()
        .success());
    let o = first.wait_with_output().unwrap();
    assert_eq!(
        o.status.code(),
        Some(130),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(!lock.exists(), "lock file left after an interrupt");
}

#[test]
fn a_stale_lock_of_a_dead_process_is_taken_over_with_a_warning() {
    let tmp = tempfile::tempdir().unwrap();
    let input = plane_ply(tmp.path(), 40);
    let out = tmp.path().join("res");
    std::fs::create_dir_all(&out).unwrap();
    // The pid of a process that has exited (a killed run leaves its file, not its lock).
    let mut gone = Command::new("true").spawn().unwrap();
    gone.wait().unwrap();
    let dead = gone.id();
    std::fs::write(
        out.join(LOCK_FILE),
        format!(
            "pid {dead}\nhost {}\nstarted 2026-01-02T03:04:05Z\ncommand meshbench eval old\n",
            host()
        ),
    )
    .unwrap();
    let o = eval_cmd(
        &input,
        &out,
        &[
            "--methods",
            "occupancy-cubes",
            "--skip",
            "scaling,incremental,renders",
        ],
    )
    .output()
    .unwrap();
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{e}");
    assert!(
        e.contains(&format!(
            "warning: taking over the stale lock of {} left by pid {dead} on host {}, started \
             2026-01-02T03:04:05Z: meshbench eval old (no longer running)",
            out.display(),
            host()
        )),
        "{e}"
    );
    assert!(out.join("report.md").exists());
    assert!(
        !out.join(LOCK_FILE).exists(),
        "the lock file is removed at exit"
    );
}

#[test]
fn the_lock_is_exclusive_within_one_process_too_and_released_on_drop() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("res");
    let held = OutputLock::acquire(&dir).unwrap();
    let text = std::fs::read_to_string(held.path()).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], format!("pid {}", std::process::id()));
    assert_eq!(lines[1], format!("host {}", host()));
    assert!(
        lines[2].starts_with("started 20") && lines[2].ends_with('Z'),
        "{text}"
    );
    assert!(lines[3].starts_with("command "), "{text}");
    let e = OutputLock::acquire(&dir).unwrap_err().to_string();
    assert!(
        e.contains(&format!(
            "(pid {} on host {}, started ",
            std::process::id(),
            host()
        )),
        "{e}"
    );
    drop(held);
    assert!(!dir.join(LOCK_FILE).exists());
    let again = OutputLock::acquire(&dir).unwrap();
    drop(again);
}

#[test]
fn the_lock_is_released_when_a_run_fails() {
    let tmp = tempfile::tempdir().unwrap();
    let input = plane_ply(tmp.path(), 20);
    let out = tmp.path().join("res");
    // Locked before the target is resolved, then refused: a missing input, an unknown method.
    let missing = tmp.path().join("missing.ply");
    for (target, extra) in [
        (missing.as_path(), &[][..]),
        (input.as_path(), &["--methods", "no-such-mesher"][..]),
    ] {
        let o = eval_cmd(target, &out, extra).output().unwrap();
        let e = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{e}");
        assert!(!e.contains("in use by another"), "{e}");
        assert!(
            !out.join(LOCK_FILE).exists(),
            "lock file left after the error: {e}"
        );
    }
    // And after a run that completes, the next one takes the folder without a warning.
    let run = |expect_warning: bool| {
        let o = eval_cmd(
            &input,
            &out,
            &[
                "--methods",
                "occupancy-cubes",
                "--skip",
                "scaling,incremental,renders",
            ],
        )
        .output()
        .unwrap();
        let e = String::from_utf8_lossy(&o.stderr).into_owned();
        assert!(o.status.success(), "{e}");
        assert_eq!(e.contains("stale lock"), expect_warning, "{e}");
        assert!(!out.join(LOCK_FILE).exists());
    };
    run(false);
    run(false);
}
