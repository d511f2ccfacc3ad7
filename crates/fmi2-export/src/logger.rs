//! Messages to the master's logger callback: FMI 2.0's `fmi2CallbackLogger` or FMI 3.0's
//! `fmi3LogMessageCallback`, whichever the instance was made with.
//!
//! Messages are formatted in Rust. FMI 2.0's callback takes a printf format string, so the
//! message is handed over with every `%` doubled, because C masters pass it through printf;
//! FMI 3.0's takes the message itself. Errors and fatal errors are
//! always logged, status warnings unless switched off; `loggingOn` at instantiation enables
//! logEvents. logCalls, one message for every call of an exported function, is enabled only by
//! `fmi2SetDebugLogging` (by name, by logAll, or with no categories: all of them): a master
//! that instantiates with `loggingOn` and filters by level (libcosim through FMI Library does)
//! would otherwise be handed, and format, a message for every call of every step.

use std::ffi::{c_char, CStr, CString};

use fmi_sys::fmi2::{
    fmi2CallbackFunctions, fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status,
    fmi2Status_fmi2Error, fmi2Status_fmi2Fatal, fmi2Status_fmi2OK, fmi2Status_fmi2Warning,
};
use fmi_sys::fmi3::{fmi3InstanceEnvironment, fmi3LogMessageCallback, fmi3Status};

/// The categories messages are logged under. Every FMU's description declares them (and
/// `logAll`) as its LogCategories, under these names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    /// State changes and what the model did (built, retuned).
    Events,
    /// One line per call of an exported function (off until fmi2SetDebugLogging asks for it).
    Calls,
    /// Warnings.
    Warning,
    /// Refused and failed calls (always logged).
    Error,
    /// Internal errors (always logged).
    Fatal,
}

impl Category {
    /// The category's name in the description.
    pub fn name(self) -> &'static str {
        self.c_name().to_str().expect("category names are ASCII")
    }

    /// The name as the C string handed to the master (static: no allocation per message).
    fn c_name(self) -> &'static CStr {
        match self {
            Category::Events => c"logEvents",
            Category::Calls => c"logCalls",
            Category::Warning => c"logStatusWarning",
            Category::Error => c"logStatusError",
            Category::Fatal => c"logStatusFatal",
        }
    }

    const ALL: [Category; 5] = [
        Category::Events,
        Category::Calls,
        Category::Warning,
        Category::Error,
        Category::Fatal,
    ];

    fn status(self) -> fmi2Status {
        match self {
            Category::Warning => fmi2Status_fmi2Warning,
            Category::Error => fmi2Status_fmi2Error,
            Category::Fatal => fmi2Status_fmi2Fatal,
            Category::Events | Category::Calls => fmi2Status_fmi2OK,
        }
    }
}

/// The master's callback, of the FMI version the instance was made with.
#[derive(Debug)]
enum Callback {
    /// FMI 2.0: `(environment, instance name, status, category, printf format, …)`.
    Fmi2(fmi2CallbackLogger, fmi2ComponentEnvironment),
    /// FMI 3.0: `(environment, status, category, message)`.
    Fmi3(fmi3LogMessageCallback, fmi3InstanceEnvironment),
}

/// The master's callback, the instance name, and which categories are enabled.
#[derive(Debug)]
pub struct Logger {
    callback: Callback,
    instance_name: CString,
    enabled: [bool; 5],
    /// The description's LogCategories, the names fmi2SetDebugLogging accepts.
    categories: &'static [&'static str],
}

/// "logAll" switches every category; it is in the description but is not a message category.
const LOG_ALL: &str = "logAll";

impl Logger {
    /// Copies what it needs from `functions` (the master need not keep the struct alive);
    /// `categories` are the description's LogCategories.
    ///
    /// # Safety
    /// `functions` must be null or point to a valid `fmi2CallbackFunctions`.
    pub unsafe fn new(
        functions: *const fmi2CallbackFunctions,
        instance_name: CString,
        logging_on: bool,
        categories: &'static [&'static str],
    ) -> Logger {
        let callback = match functions.as_ref() {
            Some(f) => Callback::Fmi2(f.logger, f.componentEnvironment),
            None => Callback::Fmi2(None, std::ptr::null_mut()),
        };
        Logger {
            callback,
            instance_name,
            // loggingOn switches logEvents; logCalls waits for fmi2SetDebugLogging (see the
            // module's documentation); status warnings are on until the master turns them off
            // with fmi2SetDebugLogging (errors always reach it).
            enabled: [logging_on, false, true, true, true],
            categories,
        }
    }

    /// A logger calling FMI 3.0's `log_message` (None: the master logs nothing) with
    /// `environment`; `categories` are the FMI 3.0 description's LogCategories.
    pub fn new_fmi3(
        log_message: fmi3LogMessageCallback,
        environment: fmi3InstanceEnvironment,
        instance_name: CString,
        logging_on: bool,
        categories: &'static [&'static str],
    ) -> Logger {
        Logger {
            callback: Callback::Fmi3(log_message, environment),
            instance_name,
            enabled: [logging_on, false, true, true, true],
            categories,
        }
    }

    /// The FMI version of the master's callback, 2 or 3: the version the instance was made
    /// with, whose names its messages use.
    pub fn version(&self) -> u8 {
        match self.callback {
            Callback::Fmi2(..) => 2,
            Callback::Fmi3(..) => 3,
        }
    }

    /// The instance name the master gave.
    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("?")
    }

    /// fmi2SetDebugLogging: `categories` empty means all of them. Unknown names are refused
    /// (and nothing is changed), naming the first one.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), String> {
        if let Some(bad) = categories.iter().find(|c| !self.categories.contains(c)) {
            return Err(format!(
                "unknown log category \"{bad}\"; the categories are {}",
                self.categories.join(", ")
            ));
        }
        if categories.is_empty() || categories.contains(&LOG_ALL) {
            self.enabled = [on; 5];
        }
        for (i, c) in Category::ALL.iter().enumerate() {
            if categories.contains(&c.name()) {
                self.enabled[i] = on;
            }
        }
        Ok(())
    }

    /// Whether messages of `category` reach the master.
    pub fn is_enabled(&self, category: Category) -> bool {
        matches!(category, Category::Error | Category::Fatal)
            || self.enabled[Category::ALL.iter().position(|c| *c == category).unwrap()]
    }

    /// Logs `message` under `category` if that category is enabled (errors always are,
    /// warnings unless the master switched them off).
    pub fn log(&self, category: Category, message: &str) {
        if !self.is_enabled(category) {
            return;
        }
        let cat = category.c_name();
        match self.callback {
            Callback::Fmi2(Some(callback), environment) => {
                let format = printf_safe(message);
                // SAFETY: the callback is the master's, called with valid NUL-terminated
                // strings that outlive the call; the format string has no conversion, so no
                // variadic arguments.
                unsafe {
                    callback(
                        environment,
                        self.instance_name.as_ptr(),
                        category.status(),
                        cat.as_ptr(),
                        format.as_ptr(),
                    )
                }
            }
            Callback::Fmi3(Some(callback), environment) => {
                let text = CString::new(message.replace('\0', "")).expect("NUL bytes removed");
                // SAFETY: as above; FMI 3.0's message is no format string. The status codes
                // OK … Fatal have the same values in both versions.
                unsafe {
                    callback(
                        environment,
                        category.status() as fmi3Status,
                        cat.as_ptr(),
                        text.as_ptr(),
                    )
                }
            }
            Callback::Fmi2(None, _) | Callback::Fmi3(None, _) => {}
        }
    }
}

/// `message` as a printf format string that prints it unchanged: `%` doubled, NUL removed.
pub fn printf_safe(message: &str) -> CString {
    let escaped = message.replace('\0', "").replace('%', "%%");
    CString::new(escaped).expect("NUL bytes were removed")
}

/// A C string argument as text for messages (`NULL` and invalid UTF-8 made visible).
///
/// # Safety
/// `s` must be null or a valid NUL-terminated string.
pub unsafe fn c_str_lossy(s: *const c_char) -> String {
    if s.is_null() {
        "NULL".into()
    } else {
        CStr::from_ptr(s).to_string_lossy().into_owned()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CATEGORIES: &[&str] = &["logEvents", "logCalls", "logStatusWarning", "logAll"];

    #[test]
    fn logging_on_enables_events_and_calls_wait_for_set_debug_logging() {
        let name = || CString::new("x").unwrap();
        for mut logger in [
            unsafe { Logger::new(std::ptr::null(), name(), true, CATEGORIES) },
            Logger::new_fmi3(None, std::ptr::null_mut(), name(), true, CATEGORIES),
        ] {
            assert!(logger.is_enabled(Category::Events));
            assert!(logger.is_enabled(Category::Warning));
            assert!(!logger.is_enabled(Category::Calls));
            logger.set_debug_logging(true, &[]).unwrap();
            assert!(logger.is_enabled(Category::Calls));
        }
        let off = unsafe { Logger::new(std::ptr::null(), name(), false, CATEGORIES) };
        assert!(!off.is_enabled(Category::Events) && !off.is_enabled(Category::Calls));
        assert!(off.is_enabled(Category::Error));
    }
}
