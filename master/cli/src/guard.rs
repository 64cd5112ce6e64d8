//! Signals and crashes during `cosim run`/`simulate`: the only `unsafe` of the command line.
//!
//! - SIGINT, SIGTERM, SIGHUP (through `signal-hook`): the first asks the step loop to stop
//!   after the current step ([`cosim::crash::request_stop`]); the run then ends as after a
//!   failure (rows flushed, fmi2Terminate, instances freed, temporary directories removed)
//!   and `cosim` exits 128 + the signal (130, 143, 129). A second one exits at once: the
//!   buffered whole rows are written (when an FMU call is in progress, e.g. a hanging
//!   fmi2DoStep, the row loop is not touching them), the partial file is renamed to the
//!   target, one line is written and the process `_exit`s (the temporary directories stay).
//! - SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL (sigaction, on the alternate stack Rust's runtime
//!   sets up) and exit() called inside an FMU call (an `on_exit` hook): the same saving of the
//!   rows, one line naming the instance, the call and the time
//!   ([`cosim::crash::message`]), exit code 1.
//!
//! Everything done in a handler is async-signal-safe: atomics, write(2), rename(2), _exit(2).

use cosim::crash::{self, Cause, Line};
use std::ffi::{c_int, c_void, CStr};
use std::sync::atomic::{AtomicUsize, Ordering};

const STOP_SIGNALS: [c_int; 3] = [libc::SIGINT, libc::SIGTERM, libc::SIGHUP];
const CRASH_SIGNALS: [c_int; 5] = [
    libc::SIGSEGV,
    libc::SIGBUS,
    libc::SIGABRT,
    libc::SIGFPE,
    libc::SIGILL,
];

static STOP_SIGNALS_SEEN: AtomicUsize = AtomicUsize::new(0);

/// The name of a signal this module handles.
pub fn signal_name(sig: c_int) -> &'static str {
    match sig {
        libc::SIGINT => "SIGINT",
        libc::SIGTERM => "SIGTERM",
        libc::SIGHUP => "SIGHUP",
        libc::SIGSEGV => "SIGSEGV",
        libc::SIGBUS => "SIGBUS",
        libc::SIGABRT => "SIGABRT",
        libc::SIGFPE => "SIGFPE",
        libc::SIGILL => "SIGILL",
        _ => "a signal",
    }
}

/// Install the handlers (once; for `run` and `simulate`).
pub fn install() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        for sig in STOP_SIGNALS {
            // SAFETY: the action only does async-signal-safe things (see `on_stop_signal`).
            let _ = unsafe { signal_hook::low_level::register(sig, move || on_stop_signal(sig)) };
        }
        for sig in CRASH_SIGNALS {
            // SAFETY: a plain sigaction with a handler that only does async-signal-safe things;
            // SA_ONSTACK uses the alternate stack Rust's runtime installs for the main thread
            // (a stack overflow is reported, not a second fault).
            unsafe {
                let mut sa: libc::sigaction = std::mem::zeroed();
                sa.sa_sigaction = on_crash_signal as extern "C" fn(c_int) as libc::sighandler_t;
                sa.sa_flags = libc::SA_ONSTACK | libc::SA_RESETHAND;
                libc::sigemptyset(&mut sa.sa_mask);
                libc::sigaction(sig, &sa, std::ptr::null_mut());
            }
        }
        // SAFETY: registers a function that runs at exit() and only acts when an FMU call is
        // in progress (exit() called by an FMU).
        unsafe {
            on_exit(on_exit_hook, std::ptr::null_mut());
        }
    });
}

extern "C" {
    /// glibc: like atexit, with the exit status.
    fn on_exit(f: extern "C" fn(c_int, *mut c_void), arg: *mut c_void) -> c_int;
}

fn write_stderr(bytes: &[u8]) {
    let mut rest = bytes;
    while !rest.is_empty() {
        // SAFETY: a valid buffer of rest.len() bytes.
        let n = unsafe { libc::write(2, rest.as_ptr() as *const c_void, rest.len()) };
        if n <= 0 {
            break;
        }
        rest = &rest[n as usize..];
    }
}

/// Write the buffered whole rows (only while an FMU call is in progress: the row loop is not
/// touching them then) and rename the partial file to the target.
fn save_results() {
    let Some(csv) = crash::registered_csv() else {
        return;
    };
    let (p, n) = csv.buffered;
    if crash::in_fmu_call() && !p.is_null() && n > 0 {
        let mut done = 0;
        while done < n {
            // SAFETY: the writer's buffer holds n bytes of whole rows at p (see crash.rs).
            let w = unsafe { libc::write(csv.fd, p.add(done) as *const c_void, n - done) };
            if w <= 0 {
                break;
            }
            done += w as usize;
        }
    }
    // SAFETY: both are NUL-terminated paths owned by the registered writer.
    unsafe {
        libc::rename(csv.partial, csv.target);
    }
}

fn on_stop_signal(sig: c_int) {
    if STOP_SIGNALS_SEEN.fetch_add(1, Ordering::SeqCst) == 0 {
        crash::request_stop(sig);
        return;
    }
    // the second: at once
    let mut line = Line::default();
    line.push(b"error: ");
    line.push(signal_name(sig).as_bytes());
    line.push(b" again: stopped at once");
    if let Some(csv) = crash::registered_csv() {
        line.push(b"; results up to it are in ");
        // SAFETY: a NUL-terminated path owned by the registered writer.
        line.push(unsafe { CStr::from_ptr(csv.target) }.to_bytes());
    }
    save_results();
    write_stderr(line.bytes());
    // SAFETY: ends the process without running anything else.
    unsafe { libc::_exit(128 + sig) };
}

extern "C" fn on_crash_signal(sig: c_int) {
    let mut line = Line::default();
    crash::message(&mut line, &Cause::Signal(sig, signal_name(sig)));
    save_results();
    write_stderr(line.bytes());
    // SAFETY: ends the process without running anything else.
    unsafe { libc::_exit(1) };
}

extern "C" fn on_exit_hook(status: c_int, _arg: *mut c_void) {
    if !crash::this_thread_in_fmu_call() {
        return; // an ordinary end of cosim
    }
    let mut line = Line::default();
    crash::message(&mut line, &Cause::Exit(status));
    save_results();
    write_stderr(line.bytes());
    // SAFETY: ends the process without running the remaining exit handlers.
    unsafe { libc::_exit(1) };
}
