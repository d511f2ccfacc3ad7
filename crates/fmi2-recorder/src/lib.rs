//! The master's logger for in-process tests of any of the project's FMUs (it links none of
//! them): fmi-sys's variadic C callback, which formats each message with the C
//! library's `vsnprintf` exactly as a C master would, and a `log::Log` that keeps what it
//! forwards, per instance name.
//!
//! fmi-sys hands each message to the `log` crate with the instance name as the record's target
//! and the status as its level (fmi2Error and fmi2Fatal both as [`log::Level::Error`]); it drops
//! the category. Tests run in parallel in one process and share the one global logger, so each
//! instance gets a unique name ([`unique_name`]) and reads only its own messages.

use std::cell::Cell;
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, MutexGuard, Once};

use fmi_sys::fmi2::{fmi2CallbackFunctions, logger::callback_logger_handler};
pub use log::Level;
use log::{Log, Metadata, Record};

/// One message the FMU logged, as the master received it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Message {
    /// The status the FMU logged it with: `Error` for fmi2Error and fmi2Fatal, `Warn` for
    /// fmi2Warning, `Info` for fmi2OK, `Trace` for fmi2Discard.
    pub level: Level,
    /// The text after printf formatting.
    pub text: String,
}

impl Message {
    /// Whether the FMU logged it with fmi2Error (or fmi2Fatal).
    pub fn is_error(&self) -> bool {
        self.level == Level::Error
    }
}

/// Messages by instance name.
// A BTreeMap, not a HashMap: its pointers point at the start of its nodes, so valgrind sees the
// table as still reachable at exit, where a HashMap's interior pointer reads as possibly lost.
static MESSAGES: Mutex<Option<BTreeMap<String, Vec<Message>>>> = Mutex::new(None);

thread_local! {
    /// Error messages logged on this thread, whatever the instance name (for an instance
    /// whose name the FMU never got, e.g. a NULL `instanceName`).
    static ERRORS_HERE: Cell<usize> = const { Cell::new(0) };
}

struct Recorder;

impl Log for Recorder {
    fn enabled(&self, _: &Metadata) -> bool {
        true
    }

    fn log(&self, record: &Record) {
        let message = Message {
            level: record.level(),
            text: record.args().to_string(),
        };
        if message.is_error() {
            ERRORS_HERE.with(|n| n.set(n.get() + 1));
        }
        // Only watched names are kept: messages of names no one reads (a NULL instanceName,
        // other masters in the process) would pile up over a long fuzzing campaign.
        if let Some(v) = table().as_mut().and_then(|t| t.get_mut(record.target())) {
            v.push(message);
        }
    }

    fn flush(&self) {}
}

fn table() -> MutexGuard<'static, Option<BTreeMap<String, Vec<Message>>>> {
    // A test that panicked while holding the lock leaves the table usable for the others.
    MESSAGES
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Installs the recorder as the process's `log` logger (once; later calls do nothing).
///
/// # Panics
/// If another logger was installed first: the recorder would then see no message.
pub fn install() {
    static INSTALL: Once = Once::new();
    INSTALL.call_once(|| {
        log::set_logger(&Recorder).expect("another `log` logger is installed");
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// Callbacks whose logger is fmi-sys's C handler; installs the recorder.
pub fn callbacks() -> fmi2CallbackFunctions {
    install();
    fmi2CallbackFunctions {
        logger: Some(callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

/// `prefix` made unique in this process, for an instance name, and [`watch`]ed.
pub fn unique_name(prefix: &str) -> String {
    static NEXT: AtomicUsize = AtomicUsize::new(0);
    let name = format!("{prefix}#{}", NEXT.fetch_add(1, Ordering::Relaxed));
    watch(&name);
    name
}

/// Starts keeping the messages logged under `name` (before instantiating under it).
pub fn watch(name: &str) {
    table()
        .get_or_insert_with(BTreeMap::new)
        .entry(name.to_owned())
        .or_default();
}

/// Every message logged under `name` so far.
pub fn messages(name: &str) -> Vec<Message> {
    table()
        .as_ref()
        .and_then(|t| t.get(name).cloned())
        .unwrap_or_default()
}

/// How many messages were logged under `name`.
pub fn count(name: &str) -> usize {
    table()
        .as_ref()
        .and_then(|t| t.get(name).map(Vec::len))
        .unwrap_or(0)
}

/// The messages logged under `name` after the first `mark`.
pub fn since(name: &str, mark: usize) -> Vec<Message> {
    table()
        .as_ref()
        .and_then(|t| {
            t.get(name)
                .and_then(|v| v.get(mark..))
                .map(<[Message]>::to_vec)
        })
        .unwrap_or_default()
}

/// Forgets the messages of `name` after the first `len` (all of them with 0).
pub fn truncate(name: &str, len: usize) {
    if let Some(v) = table().as_mut().and_then(|t| t.get_mut(name)) {
        v.truncate(len);
    }
}

/// Forgets `name` and its messages (when its instance is freed: the table stays small).
pub fn forget(name: &str) {
    if let Some(t) = table().as_mut() {
        t.remove(name);
    }
}

/// Error messages logged on this thread so far, under any name.
pub fn errors_on_this_thread() -> usize {
    ERRORS_HERE.with(Cell::get)
}

/// The texts of the messages instance `name` logged so far.
pub fn texts(name: &str) -> Vec<String> {
    messages(name).into_iter().map(|m| m.text).collect()
}
