//! Running work on the pool with the GIL released, interruptible by Ctrl-C.
//!
//! Python handles SIGINT by setting a flag that only the interpreter thread acts on, so a call
//! that computes for a minute in Rust would ignore Ctrl-C until it returns. [`interruptible`]
//! runs owned work on a helper thread and wakes every [`POLL`] to let Python check its signals;
//! on Ctrl-C the call raises `KeyboardInterrupt` at once. The meshers have no cancellation
//! point, so the abandoned computation finishes on its helper thread and its result is dropped.
//! [`detached`] is for work that borrows the caller's arrays (zero-copy): it cannot outlive the
//! call, so it runs to its end and the interrupt is raised right after.

use std::sync::mpsc::{self, RecvTimeoutError};
use std::time::Duration;

use pyo3::panic::PanicException;
use pyo3::prelude::*;

use crate::threads;

/// How often a waiting call lets Python look for Ctrl-C.
const POLL: Duration = Duration::from_millis(50);

/// Run `work` on the module's pool with the GIL released; `KeyboardInterrupt` (or any
/// exception a signal handler raises) ends the call within [`POLL`].
pub fn interruptible<T: Send + 'static>(
    py: Python<'_>,
    work: impl FnOnce() -> T + Send + 'static,
) -> PyResult<T> {
    let pool = threads::pool()?;
    let (tx, rx) = mpsc::channel();
    let helper = std::thread::Builder::new()
        .name("meshbench-call".into())
        .spawn(move || {
            // The receiver is gone only when the caller was interrupted: nothing to tell.
            let _ = tx.send(pool.install(work));
        })
        .map_err(|e| {
            pyo3::exceptions::PyRuntimeError::new_err(format!("cannot start a thread: {e}"))
        })?;
    let mut rx = rx;
    loop {
        let (back, got) = py.detach(move || {
            let got = rx.recv_timeout(POLL);
            (rx, got)
        });
        rx = back;
        match got {
            Ok(value) => {
                // The helper has sent its last message; joining only reaps it.
                let _ = helper.join();
                return Ok(value);
            }
            Err(RecvTimeoutError::Timeout) => py.check_signals()?,
            Err(RecvTimeoutError::Disconnected) => {
                let message = match helper.join() {
                    Err(payload) => panic_message(payload.as_ref()),
                    Ok(()) => "the worker thread ended without a result".to_string(),
                };
                return Err(PanicException::new_err(message));
            }
        }
    }
}

/// Run `work` on the module's pool with the GIL released (work that borrows the caller's
/// arrays; Ctrl-C takes effect when it returns).
pub fn detached<T: Send>(py: Python<'_>, work: impl FnOnce() -> T + Send) -> PyResult<T> {
    let pool = threads::pool()?;
    Ok(py.detach(|| pool.install(work)))
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        format!("internal error (a bug; please report it): {s}")
    } else if let Some(s) = payload.downcast_ref::<String>() {
        format!("internal error (a bug; please report it): {s}")
    } else {
        "internal error (a bug; please report it)".to_string()
    }
}
