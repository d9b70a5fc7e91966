//! Ctrl-C during a run: the run stops at the next check (every 65,536 cycles, or every time
//! slice in functional mode) and reports like `--stop-cycle` — the cycle, and the PC,
//! instruction and source line of every thread still running — with the partial image and
//! statistics, then exits with code 130. That is how a kernel that seems to hang (a runaway
//! loop, a thread waiting for a flag no one sets) shows where it is. A second Ctrl-C ends the
//! process at once (the handler restores the default action).

use std::sync::atomic::{AtomicBool, Ordering};

static REQUESTED: AtomicBool = AtomicBool::new(false);
/// The signal that asked to stop (SIGINT 2 or SIGTERM 15), 0 if none.
static SIGNAL: std::sync::atomic::AtomicI32 = std::sync::atomic::AtomicI32::new(0);

/// The exit code after a run stopped by a signal: 128 + the signal (130 Ctrl-C, 143 SIGTERM).
pub fn exit_code() -> i32 {
    128 + SIGNAL.load(Ordering::Relaxed).max(2)
}

/// How the run was stopped, for messages: `Ctrl-C` or `SIGTERM`.
pub fn what() -> &'static str {
    if SIGNAL.load(Ordering::Relaxed) == 15 { "SIGTERM" } else { "Ctrl-C" }
}

/// Whether Ctrl-C was pressed since [`install`].
#[inline]
pub fn requested() -> bool {
    REQUESTED.load(Ordering::Relaxed)
}

/// Route SIGINT and SIGTERM (Slurm, `timeout`) to [`requested`] (Unix; elsewhere Ctrl-C keeps
/// its default action).
pub fn install() {
    #[cfg(unix)]
    sys::install();
}

#[cfg(unix)]
mod sys {
    use super::{REQUESTED, SIGNAL};
    use std::sync::atomic::Ordering;

    const SIGINT: i32 = 2;
    const SIGTERM: i32 = 15;
    const SIG_DFL: usize = 0;

    unsafe extern "C" {
        // POSIX `signal`; the handler is passed as an address (a `sighandler_t`)
        fn signal(signum: i32, handler: usize) -> usize;
    }

    extern "C" fn on_sigint(sig: i32) {
        // only async-signal-safe work here: atomic stores and `signal` itself
        SIGNAL.store(sig, Ordering::Relaxed);
        REQUESTED.store(true, Ordering::Relaxed);
        // SAFETY: restoring the default action of the signal, as POSIX allows in a handler
        unsafe {
            signal(sig, SIG_DFL);
        }
    }

    pub fn install() {
        // SAFETY: installs a handler that only stores to an atomic and resets itself
        unsafe {
            signal(SIGINT, on_sigint as extern "C" fn(i32) as usize);
            signal(SIGTERM, on_sigint as extern "C" fn(i32) as usize);
        }
    }
}
