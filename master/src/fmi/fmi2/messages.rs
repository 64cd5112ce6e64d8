//! The messages of an FMI 2.0 FMU: the C logger (`logger_shim.c` formats the variadic
//! message and calls [`sink`]) prints them, holding errors back for the failing call's
//! message, within limits.

use super::{LOG_TARGET, OK};
use fmi_standard::fmi2::Status;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::Mutex;

extern "C" {
    pub(super) fn cosim_fmi2_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        message: *const c_char,
        ...
    );
    pub(super) fn calloc(n: usize, size: usize) -> *mut c_void;
    pub(super) fn free(p: *mut c_void);
}

/// The logger's environment: where an instance's messages go. Errors are held back and
/// reported with the failing call, so the user sees one line; the rest is printed at once.
#[repr(C)]
pub(super) struct LogEnv {
    pub(super) sink:
        unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    pub(super) held: Mutex<Held>,
}

/// The most bytes of one FMU message kept or printed (the rest is cut, and said so).
pub const MAX_MESSAGE: usize = 2000;
/// The most bytes of error messages held back for one failing call (later ones are dropped,
/// and counted).
pub const MAX_HELD: usize = 8000;

/// Error messages held back until the failing call is reported, within [`MAX_HELD`].
#[derive(Default)]
pub(super) struct Held {
    messages: Vec<String>,
    bytes: usize,
    dropped: usize,
    dropped_bytes: usize,
}

impl Held {
    fn push(&mut self, message: String, full_len: usize) {
        if self.bytes + message.len() > MAX_HELD {
            self.dropped += 1;
            self.dropped_bytes += full_len;
        } else {
            self.bytes += message.len();
            self.messages.push(message);
        }
    }
}

/// At most [`MAX_MESSAGE`] bytes of a message (cut at a character boundary), saying how
/// much was cut.
fn capped(bytes: &[u8]) -> String {
    if bytes.len() <= MAX_MESSAGE {
        return String::from_utf8_lossy(bytes).into_owned();
    }
    let mut end = MAX_MESSAGE;
    while end > 0 && (bytes[end] & 0xC0) == 0x80 {
        end -= 1;
    }
    format!(
        "{}... [{} more bytes cut]",
        String::from_utf8_lossy(&bytes[..end]),
        bytes.len() - end
    )
}

impl LogEnv {
    /// The held messages as ` (FMU said: ...)`, or nothing.
    pub(super) fn take_held(&self) -> String {
        let mut held = self.held.lock().unwrap_or_else(|e| e.into_inner());
        let h = std::mem::take(&mut *held);
        if h.messages.is_empty() && h.dropped == 0 {
            String::new()
        } else {
            let mut s = format!(" (FMU said: {}", h.messages.join("; "));
            if h.dropped > 0 {
                s.push_str(&format!(
                    "; [{} more messages of {} bytes dropped]",
                    h.dropped, h.dropped_bytes
                ));
            }
            s.push(')');
            s
        }
    }
}

pub(super) unsafe extern "C" fn sink(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let _ = std::panic::catch_unwind(|| {
        // SAFETY: env is the LogEnv we registered; the strings come from the shim, non-NULL.
        let env = unsafe { &*(env as *const LogEnv) };
        let text = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
        let (instance, category) = (text(instance), text(category));
        // SAFETY: as above.
        let full = unsafe { CStr::from_ptr(message) }.to_bytes();
        let message = capped(full).replace(['\n', '\r'], " ");
        if status >= Status::Error as c_int {
            env.held
                .lock()
                .unwrap_or_else(|e| e.into_inner())
                .push(message, full.len());
        } else {
            let level = if status == OK {
                log::Level::Info
            } else {
                log::Level::Warn
            };
            log::log!(target: LOG_TARGET, level, "[{instance}] {} {category}: {message}", Status::name_of_raw(status));
        }
    });
}
