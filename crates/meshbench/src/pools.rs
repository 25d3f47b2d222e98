//! Thread pools: one per thread count, built once and reused, so every measurement of a run at
//! a given thread count runs on the same workers.

use std::collections::BTreeMap;

use anyhow::{bail, Context, Result};

/// Build a thread pool of `threads` workers (all cores when `None`).
pub fn pool(threads: Option<usize>) -> Result<rayon::ThreadPool> {
    let mut b = rayon::ThreadPoolBuilder::new();
    if let Some(n) = threads {
        if n == 0 {
            bail!("--threads must be at least 1");
        }
        b = b.num_threads(n);
    }
    b.build().context("cannot start the thread pool")
}

/// The pools of one run, keyed by thread count.
#[derive(Default)]
pub struct Pools {
    by_threads: BTreeMap<usize, rayon::ThreadPool>,
}

impl Pools {
    /// The pool of `threads` workers, built on first use.
    pub fn get(&mut self, threads: usize) -> Result<&rayon::ThreadPool> {
        match self.by_threads.entry(threads) {
            std::collections::btree_map::Entry::Occupied(e) => Ok(e.into_mut()),
            std::collections::btree_map::Entry::Vacant(e) => Ok(e.insert(pool(Some(threads))?)),
        }
    }
}
