//! Stopping a run cleanly on SIGINT or SIGTERM: one process-wide flag, set by the signal and
//! read by [`Runner::advance`](crate::sim::Runner::advance) before each step, so a run stops at
//! the next step boundary, closes its log as `status = interrupted` and returns what it measured
//! so far; a sweep stops starting rows and keeps its finished ones. A second signal ends the
//! process at once (exit 1), for when the clean stop itself is stuck.
//!
//! The flag is only ever set by the handlers [`install`] registers (the `arm-sim` binary does);
//! a program that embeds the library and installs nothing never sees it set.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, OnceLock};

/// Exit status of the immediate exit on a second signal.
pub const EXIT_ON_SECOND_SIGNAL: i32 = 1;

fn flag() -> &'static Arc<AtomicBool> {
    static FLAG: OnceLock<Arc<AtomicBool>> = OnceLock::new();
    FLAG.get_or_init(|| Arc::new(AtomicBool::new(false)))
}

/// Whether a stop was asked for (a SIGINT or SIGTERM arrived).
pub fn requested() -> bool {
    flag().load(Ordering::Relaxed)
}

/// Registers the handlers: the first SIGINT or SIGTERM sets the flag, a second one exits at once
/// with [`EXIT_ON_SECOND_SIGNAL`].
pub fn install() -> std::io::Result<()> {
    for signal in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        // The exit first: it acts only when the flag is already set, i.e. on the second signal
        // (signal-hook runs a signal's actions in the order they were registered).
        signal_hook::flag::register_conditional_shutdown(
            signal,
            EXIT_ON_SECOND_SIGNAL,
            Arc::clone(flag()),
        )?;
        signal_hook::flag::register(signal, Arc::clone(flag()))?;
    }
    Ok(())
}
