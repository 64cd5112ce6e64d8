//! The logger callback of FMI 3.0 instances: errors are held back and reported with the
//! failing call; other messages go to the log.

use super::ffi::{self, OK};
use std::ffi::{c_char, c_void, CStr};
use std::sync::Mutex;

/// Where an instance's messages go: errors are held back and reported with the failing call.
pub(super) struct LogEnv {
    pub(super) name: String,
    pub(super) held: Mutex<Vec<String>>,
}

/// The most bytes of one message kept.
const MAX_MESSAGE: usize = 2000;
/// The most messages held for one failing call.
const MAX_HELD: usize = 8;

pub(super) unsafe extern "C" fn log_message(
    env: *mut c_void,
    status: ffi::Status,
    category: *const c_char,
    message: *const c_char,
) {
    let _ = std::panic::catch_unwind(|| {
        if env.is_null() {
            return;
        }
        // SAFETY: env is the LogEnv registered with this instance, alive as long as it.
        let env = unsafe { &*(env as *const LogEnv) };
        let text = |p: *const c_char| {
            if p.is_null() {
                String::new()
            } else {
                // SAFETY: a NUL-terminated string from the FMU, checked non-null.
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            }
        };
        let mut message = text(message).replace(['\n', '\r'], " ");
        if message.len() > MAX_MESSAGE {
            let mut end = MAX_MESSAGE;
            while !message.is_char_boundary(end) {
                end -= 1;
            }
            message.truncate(end);
            message.push_str("... [cut]");
        }
        if status >= ffi::ERROR {
            let mut held = env.held.lock().unwrap_or_else(|e| e.into_inner());
            if held.len() < MAX_HELD {
                held.push(message);
            }
        } else {
            let level = if status == OK {
                log::Level::Info
            } else {
                log::Level::Warn
            };
            log::log!(target: crate::fmi::fmi2::LOG_TARGET, level, "[{}] {} {}: {message}", env.name, ffi::status_name(status), text(category));
        }
    });
}

impl LogEnv {
    pub(super) fn take_held(&self) -> String {
        let mut held = self.held.lock().unwrap_or_else(|e| e.into_inner());
        let h = std::mem::take(&mut *held);
        if h.is_empty() {
            String::new()
        } else {
            format!(" (FMU said: {})", h.join("; "))
        }
    }
}
