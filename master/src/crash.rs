//! What a front end needs to report a crash inside an FMU, kept where a signal handler or an
//! exit hook can read it without allocating or locking: the FMI call in progress (instance,
//! call, time), noted before each call by storing the address of the instance's [`Site`] for
//! it (one plain move on the step loop's hot path; fmi2DoStep also stores the time), and the
//! result CSV a [`crate::observer::CsvWriter`] registered with
//! [`crate::observer::CsvWriter::report_on_crash`] (its file descriptor, its partial and
//! target paths, and its buffered whole rows).
//!
//! The front end's handler (the `cosim` CLI's `guard.rs`) does the system calls; [`message`]
//! prepares the one line it writes, in a caller's stack buffer (the only `unsafe` here reads
//! the registered NUL-terminated names).
//! Also [`request_stop`]: a front end's signal handler asks the running loop to stop after
//! the current step.

use std::ffi::{c_char, CStr};
use std::sync::atomic::{AtomicI32, AtomicPtr, AtomicU64, AtomicUsize, Ordering};

/// The FMI calls that are tracked (index into [`CALLS`]; 0: none in progress).
pub const NONE: u8 = 0;
pub const DO_STEP: u8 = 1;
pub const GET_REAL: u8 = 2;
pub const SET_REAL: u8 = 3;
pub const INSTANTIATE: u8 = 4;
pub const TERMINATE: u8 = 5;
pub const FREE_INSTANCE: u8 = 6;
pub const SETUP_EXPERIMENT: u8 = 7;
pub const ENTER_INITIALIZATION_MODE: u8 = 8;
pub const EXIT_INITIALIZATION_MODE: u8 = 9;
pub const GET_INTEGER: u8 = 10;
pub const SET_INTEGER: u8 = 11;
pub const GET_BOOLEAN: u8 = 12;
pub const SET_BOOLEAN: u8 = 13;
pub const GET_STRING: u8 = 14;
pub const SET_STRING: u8 = 15;
pub const GET_STATUS: u8 = 16;
pub const RESET: u8 = 17;
const CALLS: [&str; 18] = [
    "",
    "fmi2DoStep",
    "fmi2GetReal",
    "fmi2SetReal",
    "fmi2Instantiate",
    "fmi2Terminate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2GetInteger",
    "fmi2SetInteger",
    "fmi2GetBoolean",
    "fmi2SetBoolean",
    "fmi2GetString",
    "fmi2SetString",
    "fmi2GetRealStatus/fmi2GetBooleanStatus",
    "fmi2Reset",
];

/// The number of tracked calls (the size of an instance's [`Sites`]).
pub const CALL_COUNT: usize = CALLS.len();

/// One FMI call of one instance, as a crash report names it. An instance keeps one per call
/// ([`Sites`]), so that noting a call is one store of its address.
pub struct Site {
    name: *const c_char,
    call: u8,
}

/// An instance's sites, indexed by the call constants.
pub type Sites = [Site; CALL_COUNT];

/// The sites of an instance named `name` (a NUL-terminated string that outlives them).
pub(crate) fn sites(name: *const c_char) -> Box<Sites> {
    Box::new(std::array::from_fn(|call| Site {
        name,
        call: call as u8,
    }))
}

/// The call in progress, or the last FMI call of the current macro step (see [`at`]).
static CURRENT: AtomicPtr<Site> = AtomicPtr::new(std::ptr::null_mut());
static TIME: AtomicU64 = AtomicU64::new(u64::MAX);

/// An FMI call begins (`site` lives as long as its instance). The hot calls (fmi2DoStep,
/// fmi2GetReal, fmi2SetReal) do not [`leave`] after themselves: the step loop's Rust code
/// between them touches no result buffer, and the sampler leaves before handing a row to
/// the observers, so one store per call is all the tracking costs.
#[inline(always)]
pub(crate) fn at(site: &Site) {
    CURRENT.store(site as *const Site as *mut Site, Ordering::Release);
}

/// An FMI call at time `t` begins.
#[inline(always)]
pub(crate) fn at_time(site: &Site, t: f64) {
    TIME.store(t.to_bits(), Ordering::Relaxed);
    at(site);
}

/// No FMI call is in progress.
#[inline(always)]
pub(crate) fn leave() {
    CURRENT.store(std::ptr::null_mut(), Ordering::Release);
}

/// Is an FMI call in progress (or, within a macro step, between two)? The result writer is
/// not touching its buffer then.
pub fn in_fmu_call() -> bool {
    !CURRENT.load(Ordering::Acquire).is_null()
}

static STOP: AtomicI32 = AtomicI32::new(0);

/// Ask the running loop to stop after the current step (a front end's signal handler calls
/// this; `code` comes back in [`crate::Error::Interrupted`]). Async-signal-safe.
pub fn request_stop(code: i32) {
    STOP.store(code, Ordering::Relaxed);
}

/// The code given to [`request_stop`], 0 when none.
#[inline(always)]
pub fn stop_requested() -> i32 {
    STOP.load(Ordering::Relaxed)
}

// The registered result CSV.
pub(crate) static CSV_FD: AtomicI32 = AtomicI32::new(-1);
pub(crate) static CSV_BUF: AtomicPtr<u8> = AtomicPtr::new(std::ptr::null_mut());
pub(crate) static CSV_LEN: AtomicUsize = AtomicUsize::new(0);
pub(crate) static CSV_PARTIAL: AtomicPtr<c_char> = AtomicPtr::new(std::ptr::null_mut());
pub(crate) static CSV_TARGET: AtomicPtr<c_char> = AtomicPtr::new(std::ptr::null_mut());

/// The registered result CSV, as a handler needs it: the open partial file's descriptor,
/// the whole rows buffered but not yet written (`buffered.0` bytes at `buffered.1`; valid to
/// read while [`in_fmu_call`]: the writer does not touch them then), and the partial and
/// target paths, NUL-terminated. None when no CSV is registered.
pub struct CrashCsv {
    pub fd: i32,
    pub buffered: (*const u8, usize),
    pub partial: *const c_char,
    pub target: *const c_char,
}

pub fn registered_csv() -> Option<CrashCsv> {
    let fd = CSV_FD.load(Ordering::Acquire);
    let partial = CSV_PARTIAL.load(Ordering::Acquire);
    let target = CSV_TARGET.load(Ordering::Acquire);
    if fd < 0 || partial.is_null() || target.is_null() {
        return None;
    }
    Some(CrashCsv {
        fd,
        buffered: (
            CSV_BUF.load(Ordering::Acquire),
            CSV_LEN.load(Ordering::Acquire),
        ),
        partial,
        target,
    })
}

/// Forget the registered CSV (its writer finished). Returns whether one was registered.
pub(crate) fn unregister_csv() -> bool {
    CSV_FD.store(-1, Ordering::Release);
    CSV_BUF.store(std::ptr::null_mut(), Ordering::Release);
    CSV_LEN.store(0, Ordering::Release);
    !CSV_PARTIAL
        .swap(std::ptr::null_mut(), Ordering::AcqRel)
        .is_null()
        | !CSV_TARGET
            .swap(std::ptr::null_mut(), Ordering::AcqRel)
            .is_null()
}

/// A fixed buffer a message is assembled in, without allocating.
pub struct Line {
    buf: [u8; 1024],
    len: usize,
}

impl Default for Line {
    fn default() -> Self {
        Line {
            buf: [0; 1024],
            len: 0,
        }
    }
}

impl Line {
    pub fn push(&mut self, s: &[u8]) {
        let n = s.len().min(self.buf.len() - 1 - self.len);
        self.buf[self.len..self.len + n].copy_from_slice(&s[..n]);
        self.len += n;
    }

    pub fn push_int(&mut self, v: i64) {
        let mut digits = [0u8; 24];
        let mut i = digits.len();
        let mut n = v.unsigned_abs();
        loop {
            i -= 1;
            digits[i] = b'0' + (n % 10) as u8;
            n /= 10;
            if n == 0 {
                break;
            }
        }
        if v < 0 {
            self.push(b"-");
        }
        self.push(&digits[i..]);
    }

    /// The text, ending in a newline.
    pub fn bytes(&mut self) -> &[u8] {
        if self.len == 0 || self.buf[self.len - 1] != b'\n' {
            self.buf[self.len] = b'\n';
            self.len += 1;
        }
        &self.buf[..self.len]
    }
}

/// What ended the process.
pub enum Cause<'a> {
    /// A signal: number and name (e.g. 11, "SIGSEGV").
    Signal(i32, &'a str),
    /// exit(status) called while an FMU call was in progress.
    Exit(i32),
}

/// The one line a crash handler writes, e.g. `error: car: the FMU crashed in fmi2DoStep
/// (signal 11 SIGSEGV) at t = 10.0; results up to it are in out.csv`. Allocation-free.
pub fn message(line: &mut Line, cause: &Cause<'_>) {
    line.push(b"error: ");
    let site = CURRENT.load(Ordering::Acquire);
    if !site.is_null() {
        // SAFETY: a site of a live instance (see `at`).
        let site = unsafe { &*site };
        let call = site.call as usize;
        let name = cstr_bytes(site.name);
        line.push(name);
        line.push(b": the FMU ");
        match cause {
            Cause::Signal(n, name) => {
                line.push(b"crashed in ");
                line.push(CALLS[call.min(CALLS.len() - 1)].as_bytes());
                line.push(b" (signal ");
                line.push_int(*n as i64);
                line.push(b" ");
                line.push(name.as_bytes());
                line.push(b")");
            }
            Cause::Exit(status) => {
                line.push(b"called exit(");
                line.push_int(*status as i64);
                line.push(b") in ");
                line.push(CALLS[call.min(CALLS.len() - 1)].as_bytes());
            }
        }
        let t = f64::from_bits(TIME.load(Ordering::Relaxed));
        if !t.is_nan() {
            line.push(b" at t = ");
            let mut b = ryu::Buffer::new();
            line.push(crate::values::format_real(t, &mut b).as_bytes());
        }
    } else {
        match cause {
            Cause::Signal(n, name) => {
                line.push(b"cosim crashed outside any FMU call (signal ");
                line.push_int(*n as i64);
                line.push(b" ");
                line.push(name.as_bytes());
                line.push(b"; please report it)");
            }
            Cause::Exit(status) => {
                line.push(b"exit(");
                line.push_int(*status as i64);
                line.push(b") called during the run");
            }
        }
    }
    if let Some(csv) = registered_csv() {
        line.push(b"; results up to it are in ");
        line.push(cstr_bytes(csv.target));
    }
}

/// The bytes of a NUL-terminated string we own (an instance's name, a registered path).
fn cstr_bytes<'a>(p: *const c_char) -> &'a [u8] {
    // The pointers stored here come from CStrings that live as long as they are registered
    // (instance names until the instance is dropped, paths until the writer finishes).
    // SAFETY: see above; non-null checked by the callers.
    unsafe { CStr::from_ptr(p).to_bytes() }
}
