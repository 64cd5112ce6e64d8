//! What a front end needs to report a crash inside an FMU, kept where a signal handler or an
//! exit hook can read it without allocating or locking: the FMI call in progress (instance,
//! call, time) of each thread, noted before each call by storing the address of the
//! instance's [`Site`] for it in the thread's own slot (one thread-local store on the step
//! loop's hot path, to a cache line no other thread writes; fmi2DoStep and fmi3DoStep also
//! store the time; a site names the call in its FMI version's terms, e.g. fmi3GetFloat64),
//! and the
//! result CSV a [`crate::observer::CsvWriter`] registered with
//! [`crate::observer::CsvWriter::report_on_crash`] (its file descriptor, its partial and
//! target paths, and its buffered whole rows).
//!
//! The front end's handler (the `cosim` CLI's `guard.rs`) does the system calls; [`message`]
//! prepares the one line it writes, in a caller's stack buffer (the only `unsafe` here reads
//! the registered NUL-terminated names).
//! Also [`request_stop`]: a front end's signal handler asks the running loop to stop after
//! the current step.

use std::cell::Cell;
use std::ffi::{c_char, CStr};
use std::sync::atomic::{AtomicBool, AtomicI32, AtomicPtr, AtomicU64, AtomicUsize, Ordering};

/// The FMI 2.0 calls that are tracked (index into an FMI 2.0 instance's [`Sites`]).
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

/// The number of tracked FMI 2.0 calls (the size of an FMI 2.0 instance's [`Sites`]).
pub const CALL_COUNT: usize = CALLS.len();

/// The FMI 3.0 calls that are tracked: indices into an FMI 3.0 instance's [`Sites3`], each
/// named by the function's own name ([`fmi3::name`]; the same name the instance's error
/// messages use).
pub mod fmi3 {
    macro_rules! calls {
        ($($konst:ident = $name:literal,)*) => {
            #[allow(non_camel_case_types, clippy::upper_case_acronyms)]
            #[repr(usize)]
            enum Index { $($konst,)* }
            $(pub const $konst: usize = Index::$konst as usize;)*
            pub(super) const CALLS: [&str; [$($name),*].len()] = [$($name),*];
        };
    }
    calls! {
        DO_STEP = "fmi3DoStep",
        GET_FLOAT64 = "fmi3GetFloat64",
        SET_FLOAT64 = "fmi3SetFloat64",
        INSTANTIATE_CO_SIMULATION = "fmi3InstantiateCoSimulation",
        INSTANTIATE_MODEL_EXCHANGE = "fmi3InstantiateModelExchange",
        ENTER_INITIALIZATION_MODE = "fmi3EnterInitializationMode",
        EXIT_INITIALIZATION_MODE = "fmi3ExitInitializationMode",
        TERMINATE = "fmi3Terminate",
        RESET = "fmi3Reset",
        FREE_INSTANCE = "fmi3FreeInstance",
        GET_FLOAT32 = "fmi3GetFloat32",
        SET_FLOAT32 = "fmi3SetFloat32",
        GET_INT8 = "fmi3GetInt8",
        SET_INT8 = "fmi3SetInt8",
        GET_UINT8 = "fmi3GetUInt8",
        SET_UINT8 = "fmi3SetUInt8",
        GET_INT16 = "fmi3GetInt16",
        SET_INT16 = "fmi3SetInt16",
        GET_UINT16 = "fmi3GetUInt16",
        SET_UINT16 = "fmi3SetUInt16",
        GET_INT32 = "fmi3GetInt32",
        SET_INT32 = "fmi3SetInt32",
        GET_UINT32 = "fmi3GetUInt32",
        SET_UINT32 = "fmi3SetUInt32",
        GET_INT64 = "fmi3GetInt64",
        SET_INT64 = "fmi3SetInt64",
        GET_UINT64 = "fmi3GetUInt64",
        SET_UINT64 = "fmi3SetUInt64",
        GET_BOOLEAN = "fmi3GetBoolean",
        SET_BOOLEAN = "fmi3SetBoolean",
        GET_STRING = "fmi3GetString",
        SET_STRING = "fmi3SetString",
        GET_BINARY = "fmi3GetBinary",
        SET_BINARY = "fmi3SetBinary",
        // Model Exchange
        SET_TIME = "fmi3SetTime",
        SET_CONTINUOUS_STATES = "fmi3SetContinuousStates",
        GET_CONTINUOUS_STATES = "fmi3GetContinuousStates",
        GET_NOMINALS_OF_CONTINUOUS_STATES = "fmi3GetNominalsOfContinuousStates",
        GET_CONTINUOUS_STATE_DERIVATIVES = "fmi3GetContinuousStateDerivatives",
        GET_EVENT_INDICATORS = "fmi3GetEventIndicators",
        ENTER_EVENT_MODE = "fmi3EnterEventMode",
        UPDATE_DISCRETE_STATES = "fmi3UpdateDiscreteStates",
        ENTER_CONTINUOUS_TIME_MODE = "fmi3EnterContinuousTimeMode",
        COMPLETED_INTEGRATOR_STEP = "fmi3CompletedIntegratorStep",
        GET_DIRECTIONAL_DERIVATIVE = "fmi3GetDirectionalDerivative",
        GET_NUMBER_OF_CONTINUOUS_STATES = "fmi3GetNumberOfContinuousStates",
        GET_NUMBER_OF_EVENT_INDICATORS = "fmi3GetNumberOfEventIndicators",
    }

    /// The number of tracked FMI 3.0 calls (the size of an FMI 3.0 instance's sites).
    pub const CALL_COUNT: usize = CALLS.len();

    /// The FMI 3.0 function of `call` (one of the constants above).
    #[inline(always)]
    pub fn name(call: usize) -> &'static str {
        CALLS[call.min(CALL_COUNT - 1)]
    }
}

/// One FMI call of one instance, as a crash report names it. An instance keeps one per call
/// ([`Sites`], [`Sites3`]), so that noting a call is one store of its address.
pub struct Site {
    name: *const c_char,
    /// the FMI function (of the instance's FMI version)
    call: &'static str,
}

/// An FMI 2.0 instance's sites, indexed by the FMI 2.0 call constants.
pub type Sites = [Site; CALL_COUNT];

/// An FMI 3.0 instance's sites, indexed by the constants of [`fmi3`].
pub type Sites3 = [Site; fmi3::CALL_COUNT];

/// The sites of the calls `calls` of an instance named `name` (a NUL-terminated string that
/// outlives them).
fn sites_of<const N: usize>(name: *const c_char, calls: &[&'static str; N]) -> Box<[Site; N]> {
    enter();
    Box::new(std::array::from_fn(|call| Site {
        name,
        call: calls[call],
    }))
}

/// The sites of an FMI 2.0 instance named `name` (a NUL-terminated string that outlives
/// them).
pub(crate) fn sites(name: *const c_char) -> Box<Sites> {
    sites_of(name, &CALLS)
}

/// The sites of an FMI 3.0 instance named `name` (a NUL-terminated string that outlives
/// them).
pub(crate) fn sites3(name: *const c_char) -> Box<Sites3> {
    sites_of(name, &fmi3::CALLS)
}

/// One thread's call in progress, or its last FMI call of the current macro step (see
/// [`at`]), and the time of its last fmi2DoStep or fmi3DoStep. Each slot has cache lines of its own: the
/// threads of a parameter study store into theirs on every FMI call, and a shared line would
/// move between the cores on every store.
#[repr(align(128))]
struct Slot {
    current: AtomicPtr<Site>,
    time: AtomicU64,
    /// taken by a live thread (slot 0, the shared one, never is)
    taken: AtomicBool,
}

impl Slot {
    const fn new() -> Slot {
        Slot {
            current: AtomicPtr::new(std::ptr::null_mut()),
            time: AtomicU64::new(u64::MAX),
            taken: AtomicBool::new(false),
        }
    }
}

/// The slots of the threads that call FMUs. Written only by their own threads; read by a
/// handler (the crashing thread's own slot, or, from another thread such as the one a signal
/// lands on, all of them). Slot 0 is shared by the threads that have not taken one ([`enter`])
/// and those beyond the last slot: still correct, as the one global slot was, only slower.
const SLOTS: usize = 256;
static REGISTRY: [Slot; SLOTS] = [const { Slot::new() }; SLOTS];

thread_local! {
    /// This thread's slot. A plain `Cell` with a constant initialiser: on the hot path one
    /// thread-local load and one store, no lazy initialisation; readable in a signal handler.
    static MINE: Cell<&'static Slot> = const { Cell::new(&REGISTRY[0]) };
    /// Gives the slot back when the thread ends (touched only when one is taken).
    static RELEASE: Release = const { Release };
}

struct Release;

impl Drop for Release {
    fn drop(&mut self) {
        let Ok(mine) = MINE.try_with(Cell::get) else {
            return;
        };
        // A thread ends between FMI calls. One in a call is in exit() called by its FMU
        // (glibc runs the thread-local destructors before the exit hooks): its slot stays, so
        // that the exit hook still sees the call.
        if !std::ptr::eq(mine, &REGISTRY[0]) && mine.current.load(Ordering::Acquire).is_null() {
            let _ = MINE.try_with(|m| m.set(&REGISTRY[0]));
            mine.time.store(u64::MAX, Ordering::Relaxed);
            mine.taken.store(false, Ordering::Release);
        }
    }
}

/// Give this thread a slot of its own (when it has none and one is free), so that its FMI
/// calls store to a cache line no other thread writes. Called where a thread starts calling
/// FMUs: an instantiation ([`sites`]), a study's worker.
pub fn enter() {
    if !std::ptr::eq(MINE.with(Cell::get), &REGISTRY[0]) {
        return;
    }
    let free = REGISTRY[1..].iter().find(|s| {
        s.taken
            .compare_exchange(false, true, Ordering::AcqRel, Ordering::Relaxed)
            .is_ok()
    });
    if let Some(s) = free {
        // a thread being torn down cannot register the destructor: the slot stays taken
        if RELEASE.try_with(|_| ()).is_ok() {
            MINE.with(|m| m.set(s));
        }
    }
}

/// This thread's slot.
#[inline(always)]
fn slot() -> &'static Slot {
    MINE.with(Cell::get)
}

/// The index of this thread's slot (taking one), for a writer that registers itself.
pub(crate) fn this_thread() -> usize {
    enter();
    let mine = slot();
    REGISTRY
        .iter()
        .position(|s| std::ptr::eq(s, mine))
        .unwrap_or(0)
}

/// An FMI call begins (`site` lives as long as its instance). The hot calls (fmi2DoStep,
/// fmi2GetReal, fmi2SetReal; fmi3DoStep and the all-Float64 fmi3GetFloat64, fmi3SetFloat64)
/// do not [`leave`] after themselves: the step loop's Rust code
/// between them touches no result buffer, and the sampler leaves before handing a row to
/// the observers, so one thread-local store per call is all the tracking costs.
#[inline(always)]
pub(crate) fn at(site: &Site) {
    slot()
        .current
        .store(site as *const Site as *mut Site, Ordering::Release);
}

/// An FMI call at time `t` begins.
#[inline(always)]
pub(crate) fn at_time(site: &Site, t: f64) {
    let s = slot();
    s.time.store(t.to_bits(), Ordering::Relaxed);
    s.current
        .store(site as *const Site as *mut Site, Ordering::Release);
}

/// No FMI call is in progress on this thread.
#[inline(always)]
pub(crate) fn leave() {
    slot()
        .current
        .store(std::ptr::null_mut(), Ordering::Release);
}

/// The thread that writes the registered CSV (see [`registered_csv`]); 0: none registered.
pub(crate) static CSV_THREAD: AtomicUsize = AtomicUsize::new(0);

/// Is the thread that writes the registered result CSV in an FMU call (or, within a macro
/// step, between two)? Its writer is not touching its buffer then. Without a registered CSV:
/// is any thread? Async-signal-safe; callable from any thread (a signal thread's handler).
pub fn in_fmu_call() -> bool {
    match CSV_THREAD.load(Ordering::Acquire) {
        0 => any_site().is_some(),
        k => !REGISTRY[k.min(SLOTS - 1)]
            .current
            .load(Ordering::Acquire)
            .is_null(),
    }
}

/// Is this thread in an FMU call (e.g. exit() called by an FMU)? Or, when this thread has
/// never called an FMU (a thread of the FMU's own), any thread?
pub fn this_thread_in_fmu_call() -> bool {
    site_here().is_some()
}

/// The first slot with a call in progress.
fn any_site() -> Option<(*const Site, u64)> {
    REGISTRY.iter().find_map(|s| {
        let p = s.current.load(Ordering::Acquire);
        (!p.is_null()).then(|| (p as *const Site, s.time.load(Ordering::Relaxed)))
    })
}

/// The call this thread is in; for a thread without a slot of its own, any thread's.
fn site_here() -> Option<(*const Site, u64)> {
    // `try_with`: a handler may run while the thread's locals are being torn down
    match MINE.try_with(Cell::get) {
        Ok(s) if !std::ptr::eq(s, &REGISTRY[0]) => {
            let p = s.current.load(Ordering::Acquire);
            (!p.is_null()).then(|| (p as *const Site, s.time.load(Ordering::Relaxed)))
        }
        _ => any_site(),
    }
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
    CSV_THREAD.store(0, Ordering::Release);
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
    if let Some((site, time)) = site_here() {
        // SAFETY: a site of a live instance (see `at`).
        let site = unsafe { &*site };
        let name = cstr_bytes(site.name);
        line.push(name);
        line.push(b": the FMU ");
        match cause {
            Cause::Signal(n, name) => {
                line.push(b"crashed in ");
                line.push(site.call.as_bytes());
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
                line.push(site.call.as_bytes());
            }
        }
        let t = f64::from_bits(time);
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

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::{Arc, Barrier};

    fn text(cause: &Cause<'_>) -> String {
        let mut line = Line::default();
        message(&mut line, cause);
        String::from_utf8_lossy(line.bytes()).into_owned()
    }

    /// Two threads in FMI calls at once: each one's report names its own call and time, and
    /// another thread (a signal's) sees that one is in progress.
    #[test]
    fn each_thread_reports_its_own_call() {
        let both = Arc::new(Barrier::new(3));
        let left = Arc::new(Barrier::new(3));
        let worker = |name: &'static str, call: u8, t: f64| {
            let (both, left) = (both.clone(), left.clone());
            std::thread::spawn(move || {
                let c = std::ffi::CString::new(name).unwrap();
                let sites = sites(c.as_ptr());
                at_time(&sites[call as usize], t);
                both.wait(); // both threads are in their calls
                let inside = text(&Cause::Signal(11, "SIGSEGV"));
                assert!(this_thread_in_fmu_call());
                both.wait();
                leave();
                let outside = text(&Cause::Signal(11, "SIGSEGV"));
                assert!(!this_thread_in_fmu_call());
                left.wait();
                (inside, outside)
            })
        };
        let a = worker("alpha", DO_STEP, 1.5);
        let b = worker("beta", GET_REAL, 0.25);
        both.wait();
        assert!(any_site().is_some(), "seen from another thread");
        both.wait();
        left.wait();
        let (a_in, a_out) = a.join().unwrap();
        let (b_in, b_out) = b.join().unwrap();
        assert!(
            a_in.starts_with(
                "error: alpha: the FMU crashed in fmi2DoStep (signal 11 SIGSEGV) at t = 1.5"
            ),
            "{a_in}"
        );
        assert!(
            b_in.starts_with(
                "error: beta: the FMU crashed in fmi2GetReal (signal 11 SIGSEGV) at t = 0.25"
            ),
            "{b_in}"
        );
        for out in [a_out, b_out] {
            assert!(out.contains("outside any FMU call"), "{out}");
        }
    }

    /// An FMI 3.0 instance's sites name FMI 3.0 functions, each by its own name; an FMI 2.0
    /// instance's FMI 2.0 ones, on the same thread one after the other.
    #[test]
    fn sites_name_the_calls_of_their_fmi_version() {
        std::thread::spawn(|| {
            let c = std::ffi::CString::new("car").unwrap();
            let (two, three) = (sites(c.as_ptr()), sites3(c.as_ptr()));
            let report = |site: &Site, t: Option<f64>| {
                match t {
                    Some(t) => at_time(site, t),
                    None => at(site),
                }
                let r = text(&Cause::Exit(3));
                leave();
                r
            };
            assert_eq!(
                report(&three[fmi3::DO_STEP], Some(2.5)),
                "error: car: the FMU called exit(3) in fmi3DoStep at t = 2.5\n"
            );
            // a call without a time of its own reports the last step's
            assert_eq!(
                report(&three[fmi3::GET_FLOAT64], None),
                "error: car: the FMU called exit(3) in fmi3GetFloat64 at t = 2.5\n"
            );
            assert_eq!(
                report(&two[DO_STEP as usize], Some(0.5)),
                "error: car: the FMU called exit(3) in fmi2DoStep at t = 0.5\n"
            );
            for (k, name) in fmi3::CALLS.iter().enumerate() {
                assert_eq!(fmi3::name(k), *name);
                assert!(
                    name.starts_with("fmi3") && !name[4..].contains("fmi"),
                    "{name}"
                );
                let r = report(&three[k], None);
                assert!(r.contains(&format!(" in {name} at t")), "{r}");
            }
            let unique: std::collections::HashSet<_> = fmi3::CALLS.iter().collect();
            assert_eq!(unique.len(), fmi3::CALL_COUNT, "one site per function");
        })
        .join()
        .unwrap();
    }

    /// A thread's slot is given back when it ends, so that threads started one after another
    /// (study after study) do not run out of slots.
    #[test]
    fn slots_are_reused_after_their_threads_end() {
        let first = std::thread::spawn(this_thread).join().unwrap();
        assert_ne!(first, 0);
        for _ in 0..2 * SLOTS {
            let k = std::thread::spawn(this_thread).join().unwrap();
            assert_ne!(k, 0, "ran out of slots");
        }
    }
}
