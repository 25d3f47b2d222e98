//! The worker thread pool every call of the module runs in, and how to size it.

use std::sync::{Arc, Mutex};

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;

/// The pool of the module's calls: `None` until the first call (or `set_threads`) builds it.
static POOL: Mutex<Option<Arc<rayon::ThreadPool>>> = Mutex::new(None);

fn build(threads: Option<usize>) -> PyResult<Arc<rayon::ThreadPool>> {
    if threads == Some(0) {
        return Err(PyValueError::new_err(
            "threads must be at least 1 (or None for every core)",
        ));
    }
    // The command line's pool builder, so `threads=None` means what `--threads` unset means.
    meshbench::pools::pool(threads)
        .map(Arc::new)
        .map_err(|e| PyRuntimeError::new_err(format!("{e:#}")))
}

/// The pool, built on first use with one worker per core (or `RAYON_NUM_THREADS`).
pub fn pool() -> PyResult<Arc<rayon::ThreadPool>> {
    let mut slot = POOL
        .lock()
        .map_err(|_| PyRuntimeError::new_err("the thread-pool lock was poisoned by a panic"))?;
    if let Some(p) = slot.as_ref() {
        return Ok(Arc::clone(p));
    }
    let p = build(None)?;
    *slot = Some(Arc::clone(&p));
    Ok(p)
}

/// Set the number of worker threads every later call uses (`None`: one per core). Results do
/// not depend on it: every mesher gives the same mesh on any thread count.
#[pyfunction]
#[pyo3(signature = (threads=None))]
pub fn set_threads(threads: Option<usize>) -> PyResult<()> {
    let p = build(threads)?;
    let mut slot = POOL
        .lock()
        .map_err(|_| PyRuntimeError::new_err("the thread-pool lock was poisoned by a panic"))?;
    *slot = Some(p);
    Ok(())
}

/// The number of worker threads calls run on.
#[pyfunction]
pub fn get_threads() -> PyResult<usize> {
    Ok(pool()?.current_num_threads())
}
