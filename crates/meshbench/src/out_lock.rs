//! One results folder, one run: an exclusive OS file lock (`flock` on Unix, `LockFileEx` on
//! Windows, through `std::fs::File::try_lock`) on `.meshbench.lock` in the folder, holding
//! the owner's process id, host, start time (UTC) and command line, one `key value` line each.
//!
//! A second run on the same folder is refused at once, naming the first. The lock is the
//! kernel's, so it ends with the process whatever way it ends (exit, error, Ctrl-C, `kill -9`);
//! the file itself is removed when the [`OutputLock`] is dropped. A file left behind by a
//! process that could not remove it (killed) holds no lock: the next run takes it over with a
//! warning naming the process that left it.
//!
//! The lock file is the one file not written through `mb_atomic::write`: a rename would put a
//! new inode at the path and the lock, which belongs to the open inode, would no longer guard it.

use std::fs::{File, OpenOptions, TryLockError};
use std::io::{Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};

/// Name of the lock file inside a results folder.
pub const LOCK_FILE: &str = ".meshbench.lock";

/// The held lock of a results folder; released (and its file removed) on drop.
#[derive(Debug)]
pub struct OutputLock {
    file: File,
    path: PathBuf,
}

impl OutputLock {
    /// Create `dir` if needed and lock it for this process, or fail at once when another
    /// running process holds it (the error names its pid, host, start time and command line). A lock file left
    /// by a process that is gone is taken over with a warning on stderr.
    pub fn acquire(dir: &Path) -> Result<Self> {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("cannot create the results folder {}", dir.display()))?;
        let path = dir.join(LOCK_FILE);
        // Another run may remove the file between our open and our lock (it was releasing
        // it): then the lock we got is on an unlinked inode, so open the path again.
        for _ in 0..100 {
            let mut file = OpenOptions::new()
                .read(true)
                .write(true)
                .create(true)
                .truncate(false)
                .open(&path)
                .with_context(|| format!("cannot open the lock file {}", path.display()))?;
            match file.try_lock() {
                Ok(()) => {}
                Err(TryLockError::WouldBlock) => {
                    let owner = read_owner(&mut file);
                    bail!(
                        "the results folder {} is in use by another meshbench run ({}): wait \
                         for it to finish or give another --out (lock file {})",
                        dir.display(),
                        owner.describe(),
                        path.display()
                    );
                }
                Err(TryLockError::Error(e)) => {
                    return Err(e).with_context(|| format!("cannot lock {}", path.display()));
                }
            }
            if !same_file(&file, &path) {
                continue;
            }
            let previous = read_owner(&mut file);
            if previous.pid.is_some() {
                // We hold the lock, so whoever wrote this file no longer does.
                let state = match (previous.pid, &previous.host) {
                    (_, Some(h)) if *h != this_host() => "its lock is no longer held",
                    (Some(pid), _) if pid_alive(pid) => "it no longer holds the lock",
                    _ => "no longer running",
                };
                eprintln!(
                    "warning: taking over the stale lock of {} left by {} ({state})",
                    dir.display(),
                    previous.describe()
                );
            }
            write_owner(&mut file)
                .with_context(|| format!("cannot write the lock file {}", path.display()))?;
            return Ok(Self { file, path });
        }
        bail!(
            "cannot lock {}: the lock file keeps being replaced",
            path.display()
        )
    }

    /// The lock file's path.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for OutputLock {
    fn drop(&mut self) {
        // Remove while still holding the lock, so a run that opens the path after this sees
        // a new file; one that opened the old file re-opens (see `acquire`).
        let _ = std::fs::remove_file(&self.path);
        let _ = self.file.unlock();
    }
}

/// Who wrote a lock file (see the module documentation for its lines).
#[derive(Debug, Default, PartialEq)]
struct Owner {
    pid: Option<u32>,
    host: Option<String>,
    started: Option<String>,
    command: Option<String>,
}

impl Owner {
    /// This process, started now.
    fn this_process() -> Self {
        let command: Vec<String> = std::env::args().collect();
        Self {
            pid: Some(std::process::id()),
            host: Some(this_host()),
            started: Some(chrono::Utc::now().to_rfc3339_opts(chrono::SecondsFormat::Secs, true)),
            command: Some(command.join(" ")),
        }
    }

    /// The lock file's text.
    fn to_text(&self) -> String {
        let mut text = String::new();
        for (key, value) in [
            ("pid", self.pid.map(|p| p.to_string())),
            ("host", self.host.clone()),
            ("started", self.started.clone()),
            ("command", self.command.clone()),
        ] {
            if let Some(v) = value {
                // One line per field: a line break in a value would start a field of its own.
                text.push_str(&format!("{key} {}\n", v.replace(['\n', '\r'], " ")));
            }
        }
        text
    }

    /// Read the fields back; unknown or damaged lines are ignored (the file is advisory:
    /// the OS lock decides).
    fn parse(text: &str) -> Self {
        let mut owner = Self::default();
        for line in text.lines() {
            let (key, value) = line.split_once(' ').unwrap_or((line, ""));
            let value = value.trim();
            let set = || (!value.is_empty()).then(|| value.to_string());
            match key {
                "pid" => owner.pid = value.parse().ok(),
                "host" => owner.host = set(),
                "started" => owner.started = set(),
                "command" => owner.command = set(),
                _ => {}
            }
        }
        owner
    }

    /// `pid 123 on host h, started 2026-01-02T03:04:05Z: meshbench eval …`, as far as known.
    fn describe(&self) -> String {
        let Some(pid) = self.pid else {
            return "its pid is not recorded yet".to_string();
        };
        let mut d = format!("pid {pid}");
        if let Some(h) = &self.host {
            d.push_str(&format!(" on host {h}"));
        }
        if let Some(t) = &self.started {
            d.push_str(&format!(", started {t}"));
        }
        if let Some(c) = &self.command {
            d.push_str(&format!(": {c}"));
        }
        d
    }
}

fn read_owner(file: &mut File) -> Owner {
    let mut text = String::new();
    let _ = file
        .seek(SeekFrom::Start(0))
        .and_then(|_| file.read_to_string(&mut text));
    Owner::parse(&text)
}

fn write_owner(file: &mut File) -> std::io::Result<()> {
    file.set_len(0)?;
    file.seek(SeekFrom::Start(0))?;
    file.write_all(Owner::this_process().to_text().as_bytes())?;
    file.sync_all()
}

/// This machine's host name (`gethostname`), lossily as text.
fn this_host() -> String {
    gethostname::gethostname().to_string_lossy().into_owned()
}

/// Whether the open `file` is the file at `path` now (same device and inode).
#[cfg(unix)]
fn same_file(file: &File, path: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (file.metadata(), std::fs::metadata(path)) {
        (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
        _ => false,
    }
}

/// Elsewhere an open file cannot be removed, so it is the file at its path.
#[cfg(not(unix))]
fn same_file(_file: &File, _path: &Path) -> bool {
    true
}

/// Whether a process `pid` exists on this host (Linux: `/proc/<pid>`; elsewhere assumed gone).
fn pid_alive(pid: u32) -> bool {
    Path::new("/proc").join(pid.to_string()).exists()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_owner_round_trips_and_is_described_in_full() {
        let me = Owner::this_process();
        let back = Owner::parse(&me.to_text());
        assert_eq!(back, me);
        let d = Owner {
            pid: Some(42),
            host: Some("survey-7".into()),
            started: Some("2026-01-02T03:04:05Z".into()),
            command: Some("meshbench eval x\nforged 1".into()),
        };
        let text = d.to_text();
        assert_eq!(text.lines().count(), 4, "{text}");
        assert_eq!(
            Owner::parse(&text).describe(),
            "pid 42 on host survey-7, started 2026-01-02T03:04:05Z: meshbench eval x forged 1"
        );
        assert_eq!(
            Owner::parse("garbage\n").describe(),
            "its pid is not recorded yet"
        );
        assert_eq!(Owner::parse("pid 7\n").describe(), "pid 7");
    }
}
