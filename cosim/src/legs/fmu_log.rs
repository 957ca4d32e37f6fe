//! The FMU's own messages, kept for the errors that report its failures. The `fmi` crate hands
//! every message an FMU logs to the `log` facade, its target the instance's name; installed as
//! the process's logger, [`FmuMessages`] keeps the last error an instance logged on the calling
//! thread (FMI calls are synchronous, so the message of a failing call arrives on the thread
//! that made it, also in a sweep's worker threads), and [`call_error`] puts it into the error.
//! Other records at warning level and above go to stderr.

use crate::error::CoSimError;
use std::cell::RefCell;
use std::collections::HashMap;

/// The `log` backend that keeps each FMU instance's last error message.
pub struct FmuMessages;

thread_local! {
    static LAST: RefCell<HashMap<String, String>> = RefCell::new(HashMap::new());
}

/// The module path the `fmi` crate's FMI 2.0 callback logs under (its target the instance).
const FMU_CALLBACK: &str = "logger";
/// The module path of its FMI 3.0 callback, whose target is the log category: the FMI 3.0
/// logger is not told the instance, so the last FMI 3.0 error of the thread is kept under
/// [`FMI3_LAST`] (the call that failed made it, synchronously, on this thread).
const FMU3_CALLBACK: &str = "fmu";
const FMI3_LAST: &str = "\0fmi3";

impl log::Log for FmuMessages {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        metadata.level() <= log::Level::Warn
    }

    fn log(&self, record: &log::Record) {
        let error = record.level() == log::Level::Error;
        if record.module_path() == Some(FMU_CALLBACK) && error {
            let message = record.args().to_string();
            LAST.with(|m| m.borrow_mut().insert(record.target().to_string(), message));
        } else if record.module_path() == Some(FMU3_CALLBACK) && error {
            let message = record.args().to_string();
            LAST.with(|m| m.borrow_mut().insert(FMI3_LAST.to_string(), message));
        } else if self.enabled(record.metadata()) {
            eprintln!("{}: {}: {}", record.level(), record.target(), record.args());
        }
    }

    fn flush(&self) {}
}

/// Installs [`FmuMessages`] as the process's logger; false if another logger was installed
/// first (its owner then sees the FMU's messages, and errors say only what failed).
pub fn install() -> bool {
    static MESSAGES: FmuMessages = FmuMessages;
    let installed = log::set_logger(&MESSAGES).is_ok();
    if installed {
        log::set_max_level(log::LevelFilter::Warn);
    }
    installed
}

/// The error of instance `instance`'s failed call, described by `what`, with the message the
/// instance logged for it (taken, so that a later error does not repeat it).
pub(crate) fn call_error(instance: &str, what: String) -> CoSimError {
    let said = LAST.with(|m| {
        let mut m = m.borrow_mut();
        m.remove(instance).or_else(|| m.remove(FMI3_LAST))
    });
    match said {
        Some(said) => CoSimError::Fmu(format!("{what} (the FMU says: {said})")),
        None => CoSimError::Fmu(what),
    }
}
