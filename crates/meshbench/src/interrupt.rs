//! Interruption: SIGINT / SIGTERM stop a command between units of work (measurements, or the
//! steps of `meshbench mesh`), so every file on disk is complete when it stops.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

use anyhow::Result;

/// Returned when SIGINT/SIGTERM stopped the run between measurements: the signal's name and
/// the exit code to use (128 + signal number: 130 for SIGINT, 143 for SIGTERM).
#[derive(Debug, thiserror::Error)]
#[error("interrupted by {0}")]
pub struct Interrupted(pub &'static str, pub u8);

/// Signal state: set by the handlers, polled between units of work.
pub struct Stop {
    flag: Arc<AtomicBool>,
    which: Arc<AtomicUsize>,
}

impl Stop {
    /// Register SIGINT/SIGTERM: the first sets a flag polled by [`Stop::check`], a second one
    /// while the first is pending terminates at once.
    pub fn install() -> Result<Self> {
        let flag = Arc::new(AtomicBool::new(false));
        let which = Arc::new(AtomicUsize::new(0));
        for sig in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
            // A second signal while the first is pending terminates at once (writes are
            // atomic, so nothing is left truncated).
            signal_hook::flag::register_conditional_shutdown(sig, 128 + sig, Arc::clone(&flag))?;
            signal_hook::flag::register(sig, Arc::clone(&flag))?;
            signal_hook::flag::register_usize(sig, Arc::clone(&which), sig as usize)?;
        }
        Ok(Self { flag, which })
    }

    /// `Err(Interrupted)` once a signal has arrived.
    pub fn check(&self) -> Result<()> {
        if self.flag.load(Ordering::SeqCst) {
            let term = self.which.load(Ordering::SeqCst) == signal_hook::consts::SIGTERM as usize;
            let (name, sig) = if term {
                ("SIGTERM", signal_hook::consts::SIGTERM)
            } else {
                ("SIGINT", signal_hook::consts::SIGINT)
            };
            return Err(Interrupted(name, (128 + sig) as u8).into());
        }
        Ok(())
    }
}
