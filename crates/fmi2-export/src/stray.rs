//! Where a message about a call on a component that is no live instance goes: such a call
//! has no logger of its own, and nothing may be read through its component.
//!
//! The choice: the logger of the most recently instantiated instance of the same FMU that is
//! still live (its callback and componentEnvironment, under its instance name, as an error),
//! because that is the master that loaded the FMU and the one most likely to have made the
//! call; with no live instance left (a call after the last fmi2FreeInstance), standard error,
//! prefixed with the model identifier. The message itself names the function and the handle.

use std::sync::{Arc, Mutex};

use crate::logger::{Category, Logger};

/// A copy of an instance's logger, callable from the thread that made the stray call.
struct Shared(Logger);

// SAFETY: a Logger holds the master's callback and componentEnvironment, which the master
// gave for its instance; the glue only calls the callback with them, as the instance's own
// calls do, and this copy is never changed after it is made.
unsafe impl Send for Shared {}
unsafe impl Sync for Shared {}

/// The loggers of the live instances, oldest first, with their handles.
struct Loggers(Vec<(usize, Arc<Shared>)>);

static LOGGERS: Mutex<Loggers> = Mutex::new(Loggers(Vec::new()));

fn loggers() -> std::sync::MutexGuard<'static, Loggers> {
    // A Vec left by a panicking thread is still a valid list.
    LOGGERS.lock().unwrap_or_else(|e| e.into_inner())
}

/// Records `logger` (a copy of the instance's, with the master's callback) for the live
/// instance `handle`.
pub(crate) fn register(handle: usize, logger: Logger) {
    loggers().0.push((handle, Arc::new(Shared(logger))));
}

/// Forgets the logger of `handle`, freed.
pub(crate) fn unregister(handle: usize) {
    loggers().0.retain(|(h, _)| *h != handle);
}

/// Logs `message` as an error through the most recent live instance's logger, else to
/// standard error. `is_ours` tells the handles of the calling FMU's instances (a process may
/// link several FMUs of the glue).
pub(crate) fn log(model_identifier: &str, is_ours: impl Fn(usize) -> bool, message: &str) {
    let logger = loggers()
        .0
        .iter()
        .rev()
        .find(|(h, _)| is_ours(*h))
        .map(|(_, l)| Arc::clone(l));
    // Called without the lock held: the master's callback may call back into the FMU.
    match logger {
        Some(l) => l.0.log(Category::Error, message),
        None => eprintln!("{model_identifier}: {message}"),
    }
}
