//! Messages to the importer's `fmi2CallbackLogger`.

use crate::ffi::{fmi2CallbackLogger, fmi2ComponentEnvironment, Status};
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

pub(crate) struct Logger {
    pub callback: Option<fmi2CallbackLogger>,
    pub env: fmi2ComponentEnvironment,
    pub instance_name: CString,
    pub events: bool,
    pub calls: bool,
}

impl Logger {
    pub fn log(&self, status: Status, category: &str, message: &str) {
        let Some(cb) = self.callback else { return };
        // The message is a printf format for C loggers: escape '%' so it prints as written
        // (Python loggers such as fmpy's see the text unchanged unless it has a '%').
        let escaped = message.replace('%', "%%");
        let msg = CString::new(escaped.replace('\0', " ")).unwrap_or_default();
        let cat = CString::new(category).unwrap_or_default();
        // SAFETY: the importer gave this callback for exactly this use; all strings are
        // NUL-terminated and live until the call returns.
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
