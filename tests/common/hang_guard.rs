//! A hang guard for calls that must return: a watchdog thread that aborts
//! the test process, naming the call, if one has not returned after a
//! generous limit. It is not a speed bound: the limit is far from a normal
//! call's duration (milliseconds), so a shared, loaded machine does not trip
//! it; what is asserted about the work a call does is asserted by counting
//! the work. (A hung call cannot be interrupted, hence the abort; the
//! message is written to the real stderr, past the test harness's capture.)
#![allow(dead_code)]

use std::io::Write;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// The default limit: a minute, against calls that take milliseconds.
pub const HANG_LIMIT: Duration = Duration::from_secs(60);

/// The call being watched: when it began, and what it is.
type Current = Arc<Mutex<Option<(Instant, String)>>>;

/// Watches one call at a time ([`Watchdog::watch`]) until dropped.
pub struct Watchdog {
    current: Current,
    stop: Arc<AtomicBool>,
    pub limit: Duration,
}

impl Watchdog {
    pub fn new(limit: Duration) -> Self {
        let current: Current = Arc::default();
        let stop = Arc::new(AtomicBool::new(false));
        let (watched, stopped) = (current.clone(), stop.clone());
        let poll = (limit / 20).clamp(Duration::from_millis(10), Duration::from_secs(1));
        std::thread::spawn(move || {
            while !stopped.load(Ordering::Relaxed) {
                std::thread::sleep(poll);
                let hung = match &*watched.lock().unwrap_or_else(|e| e.into_inner()) {
                    Some((started, what)) if started.elapsed() > limit => Some(what.clone()),
                    _ => None,
                };
                if let Some(what) = hung {
                    let _ = writeln!(std::io::stderr(), "hang guard: {what} has not returned after {limit:?}; aborting");
                    std::process::abort();
                }
            }
        });
        Watchdog { current, stop, limit }
    }

    /// Runs `f`, aborting the process if it has not returned after the limit.
    pub fn watch<T>(&self, what: impl Into<String>, f: impl FnOnce() -> T) -> T {
        /// Clears the watched call on return and on unwinding.
        struct Clear<'a>(&'a Current);
        impl Drop for Clear<'_> {
            fn drop(&mut self) {
                *self.0.lock().unwrap_or_else(|e| e.into_inner()) = None;
            }
        }
        *self.current.lock().unwrap_or_else(|e| e.into_inner()) = Some((Instant::now(), what.into()));
        let _clear = Clear(&self.current);
        f()
    }
}

impl Drop for Watchdog {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
    }
}

/// Runs `f` under a [`Watchdog`] with [`HANG_LIMIT`].
pub fn returns<T>(what: impl Into<String>, f: impl FnOnce() -> T) -> T {
    Watchdog::new(HANG_LIMIT).watch(what, f)
}
