//! Messages to the importer's `fmi2CallbackLogger` or `fmi3LogMessageCallback`.

use crate::ffi::{fmi2CallbackLogger, fmi2ComponentEnvironment, Status};
use crate::fmi3::ffi::fmi3LogMessageCallback;
use std::ffi::CString;

/// Log categories the FMUs declare. Errors and warnings always reach the logger (a failing
/// call is never silent); `logEvents` and `logCalls` are debug output, off unless asked for.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logEvents",
        "Debug: initialization, termination, solver statistics",
    ),
    (
        "logCalls",
        "Debug: every FMI function call with its arguments",
    ),
    ("logStatusWarning", "Warnings (always logged)"),
    (
        "logStatusError",
        "Errors: the reason of every fmi2Error (always logged)",
    ),
];

/// The importer's logging function, of the FMI version the instance was created through.
#[derive(Clone, Copy)]
pub(crate) enum Callback {
    Fmi2(fmi2CallbackLogger),
    Fmi3(fmi3LogMessageCallback),
}

pub(crate) struct Logger {
    pub callback: Option<Callback>,
    pub env: fmi2ComponentEnvironment,
    pub instance_name: CString,
    pub events: bool,
    pub calls: bool,
    /// The `fmi3*` function being called, set by the FMI 3.0 layer for its messages.
    pub fmi3_function: Option<&'static str>,
}

impl Logger {
    pub fn log(&self, status: Status, category: &str, message: &str) {
        let Some(cb) = self.callback else { return };
        let cat = CString::new(category).unwrap_or_default();
        match cb {
            Callback::Fmi2(cb) => {
                // The message is a printf format for C loggers: escape '%' so it prints as
                // written (Python loggers such as fmpy's see the text unchanged unless it has a '%').
                let escaped = message.replace('%', "%%");
                let msg = CString::new(escaped.replace('\0', " ")).unwrap_or_default();
                // SAFETY: the importer gave this callback for exactly this use; all strings
                // are NUL-terminated and live until the call returns.
                unsafe {
                    cb(
                        self.env,
                        self.instance_name.as_ptr(),
                        status.raw(),
                        cat.as_ptr(),
                        msg.as_ptr(),
                    )
                }
            }
            Callback::Fmi3(cb) => {
                // The state machine names the FMI 2.0 function it implements: an FMI 3.0
                // importer reads the name of the function it called.
                let message = crate::fmi3::names::translate(message, self.fmi3_function);
                let msg = CString::new(message.replace('\0', " ")).unwrap_or_default();
                // SAFETY: as above (FMI 3.0's callback has no instance name and no format).
                unsafe { cb(self.env, status.raw(), cat.as_ptr(), msg.as_ptr()) }
            }
        }
    }

    pub fn error(&self, message: &str) {
        self.log(Status::Error, "logStatusError", message)
    }

    pub fn warning(&self, message: &str) {
        self.log(Status::Warning, "logStatusWarning", message)
    }

    pub fn event(&self, message: &str) {
        if self.events {
            self.log(Status::Ok, "logEvents", message)
        }
    }

    pub fn call(&self, message: impl FnOnce() -> String) {
        if self.calls {
            self.log(Status::Ok, "logCalls", &message())
        }
    }

    /// `fmi2SetDebugLogging`: the named categories (all when none are named) on or off.
    pub fn set_debug(&mut self, on: bool, categories: &[&str]) -> Result<(), String> {
        for c in categories {
            if !LOG_CATEGORIES.iter().any(|(n, _)| n == c) {
                let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                return Err(format!(
                    "unknown log category \"{c}\" (known: {})",
                    known.join(", ")
                ));
            }
        }
        let all = categories.is_empty();
        if all || categories.contains(&"logEvents") {
            self.events = on;
        }
        if all || categories.contains(&"logCalls") {
            self.calls = on;
        }
        Ok(())
    }
}
