//! One results folder, one run: an exclusive OS file lock (`flock` on Unix, `LockFileEx` on
//! Windows, through `std::fs::File::try_lock`) on `.meshbench.lock` in the folder, holding
//! the owner's process id and command line.
//!
//! A second run on the same folder is refused at once, naming the first. The lock is the
//! kernel's, so it ends with the process whatever way it ends (exit, error, Ctrl-C, `kill -9`);
//! the file itself is removed when the [`OutputLock`] is dropped. A file left behind by a
//! process that could not remove it (killed) holds no lock: the next run takes it over with a
//! warning naming the pid that left it.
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
    /// running process holds it (the error names its pid and command line). A lock file left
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
            if let Some(pid) = previous.pid {
                // We hold the lock, so whoever wrote this file no longer does.
                let state = if pid_alive(pid) {
                    "which no longer holds it"
                } else {
                    "no longer running"
                };
                eprintln!(
                    "warning: taking over the stale lock of {} left by pid {pid} ({state}{})",
                    dir.display(),
                    previous
                        .command
                        .as_deref()
                        .map(|c| format!(": {c}"))
                        .unwrap_or_default()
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

/// Who wrote a lock file: its first line is the pid, its second the command line.
struct Owner {
    pid: Option<u32>,
    command: Option<String>,
}

impl Owner {
    fn describe(&self) -> String {
        match (self.pid, &self.command) {
            (Some(pid), Some(cmd)) => format!("pid {pid}: {cmd}"),
            (Some(pid), None) => format!("pid {pid}"),
            _ => "its pid is not recorded yet".to_string(),
        }
    }
}

fn read_owner(file: &mut File) -> Owner {
    let mut text = String::new();
    let _ = file
        .seek(SeekFrom::Start(0))
        .and_then(|_| file.read_to_string(&mut text));
    let mut lines = text.lines();
    let pid = lines.next().and_then(|l| l.trim().parse().ok());
    let command = lines
        .next()
        .map(str::trim)
        .filter(|c| !c.is_empty())
        .map(str::to_string);
    Owner { pid, command }
}

fn write_owner(file: &mut File) -> std::io::Result<()> {
    let command: Vec<String> = std::env::args().collect();
    file.set_len(0)?;
    file.seek(SeekFrom::Start(0))?;
    writeln!(file, "{}\n{}", std::process::id(), command.join(" "))?;
    file.sync_all()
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

/// Whether a process `pid` exists (Linux: `/proc/<pid>`; elsewhere assumed gone).
fn pid_alive(pid: u32) -> bool {
    Path::new("/proc").join(pid.to_string()).exists()
}
