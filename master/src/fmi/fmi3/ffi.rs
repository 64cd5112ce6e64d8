//! The FMI 3.0 C API as the master calls it (fmi3FunctionTypes.h, fmi3PlatformTypes.h): the
//! function pointer types of the functions it uses.

use std::ffi::{c_char, c_void};

pub type Instance = *mut c_void;
pub type Status = i32;
pub type Vr = u32;

pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;

// fmi3Boolean is C `bool`; what an FMU writes is read as a byte (any non-zero is true), since
// a Rust `bool` holding another bit pattern would be undefined behaviour.

/// The name of a status, for messages.
pub fn status_name(s: Status) -> String {
    match s {
        OK => "fmi3OK".into(),
        WARNING => "fmi3Warning".into(),
        DISCARD => "fmi3Discard".into(),
        ERROR => "fmi3Error".into(),
        FATAL => "fmi3Fatal".into(),
        other => format!("the invalid status {other}"),
    }
}

pub type LogMessage = unsafe extern "C" fn(
    env: *mut c_void,
    status: Status,
    category: *const c_char,
    message: *const c_char,
);
pub type IntermediateUpdate = unsafe extern "C" fn(
    env: *mut c_void,
    time: f64,
    set_requested: bool,
    get_allowed: bool,
    step_finished: bool,
    can_return_early: bool,
    early_return_requested: *mut bool,
    early_return_time: *mut f64,
);

pub type GetVersion = unsafe extern "C" fn() -> *const c_char;
pub type InstantiateCoSimulation = unsafe extern "C" fn(
    name: *const c_char,
    token: *const c_char,
    resource_path: *const c_char,
    visible: bool,
    logging_on: bool,
    event_mode_used: bool,
    early_return_allowed: bool,
    required_intermediate: *const Vr,
    n_required_intermediate: usize,
    env: *mut c_void,
    log: Option<LogMessage>,
    intermediate_update: Option<IntermediateUpdate>,
) -> Instance;
pub type FreeInstance = unsafe extern "C" fn(Instance);
pub type EnterInitializationMode = unsafe extern "C" fn(
    Instance,
    tolerance_defined: bool,
    tolerance: f64,
    start: f64,
    stop_defined: bool,
    stop: f64,
) -> Status;
pub type Plain = unsafe extern "C" fn(Instance) -> Status;
pub type DoStep = unsafe extern "C" fn(
    Instance,
    t: f64,
    h: f64,
    no_set_state_prior: bool,
    event_handling_needed: *mut u8,
    terminate: *mut u8,
    early_return: *mut u8,
    last_successful_time: *mut f64,
) -> Status;

pub type Get<T> = unsafe extern "C" fn(Instance, *const Vr, usize, *mut T, usize) -> Status;
pub type Set<T> = unsafe extern "C" fn(Instance, *const Vr, usize, *const T, usize) -> Status;
pub type GetBinary =
    unsafe extern "C" fn(Instance, *const Vr, usize, *mut usize, *mut *const u8, usize) -> Status;
pub type SetBinary = unsafe extern "C" fn(
    Instance,
    *const Vr,
    usize,
    *const usize,
    *const *const u8,
    usize,
) -> Status;

// Model Exchange (fmi3FunctionTypes.h, "Types for Functions for Model Exchange" and the
// event-mode and derivative functions it uses). Booleans written by the FMU are read as bytes.
pub type InstantiateModelExchange = unsafe extern "C" fn(
    name: *const c_char,
    token: *const c_char,
    resource_path: *const c_char,
    visible: bool,
    logging_on: bool,
    env: *mut c_void,
    log: Option<LogMessage>,
) -> Instance;
pub type UpdateDiscreteStates = unsafe extern "C" fn(
    Instance,
    discrete_states_need_update: *mut u8,
    terminate_simulation: *mut u8,
    nominals_changed: *mut u8,
    values_changed: *mut u8,
    next_event_time_defined: *mut u8,
    next_event_time: *mut f64,
) -> Status;
pub type CompletedIntegratorStep = unsafe extern "C" fn(
    Instance,
    no_set_state_prior: bool,
    enter_event_mode: *mut u8,
    terminate_simulation: *mut u8,
) -> Status;
pub type SetTime = unsafe extern "C" fn(Instance, time: f64) -> Status;
pub type SetArray = unsafe extern "C" fn(Instance, *const f64, usize) -> Status;
pub type GetArray = unsafe extern "C" fn(Instance, *mut f64, usize) -> Status;
pub type GetNumber = unsafe extern "C" fn(Instance, *mut usize) -> Status;
pub type GetDirectionalDerivative = unsafe extern "C" fn(
    Instance,
    unknowns: *const Vr,
    n_unknowns: usize,
    knowns: *const Vr,
    n_knowns: usize,
    seed: *const f64,
    n_seed: usize,
    sensitivity: *mut f64,
    n_sensitivity: usize,
) -> Status;
