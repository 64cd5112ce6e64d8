//! The FMI 2.0 C functions, generic over the model. `export_fmu!` instantiates each one
//! behind a `#[no_mangle] extern "C"` symbol. This is the only place that touches raw
//! pointers; every function runs behind a panic barrier and checks every pointer.

#![allow(non_snake_case, clippy::missing_safety_doc)]

pub mod me;

use crate::ffi::*;
use crate::instance::{allowed, Instance, Snapshot, StateBox};
use crate::logger::Logger;
use crate::model::Model;
use crate::variables::continuous_states;
use crate::xml;
use std::ffi::{CStr, CString};
use std::os::raw::{c_char, c_int};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub fn get_types_platform() -> *const c_char {
    fmi2TypesPlatform.as_ptr()
}

pub fn get_version() -> *const c_char {
    fmi2Version.as_ptr()
}

pub(crate) fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Run `f` on the instance behind `c`; a panic becomes `fmi2Error` with a logged message
/// and leaves the instance in the Error state.
pub(crate) unsafe fn with_instance<M: Model>(
    c: fmi2Component,
    function: &str,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    if c.is_null() {
        return Status::Error;
    }
    let ptr = c as *mut Instance<M>;
    // SAFETY: `c` came from our fmi2Instantiate (the importer's contract), and an instance
    // is never called from two threads at once (FMI 2.0, section 2.1.4).
    match catch_unwind(AssertUnwindSafe(|| f(unsafe { &mut *ptr }))) {
        Ok(s) => s,
        Err(p) => {
            // SAFETY: as above; the closure's borrow ended with the unwind.
            let inst = unsafe { &mut *ptr };
            inst.fail(
                function,
                format!("internal error (panic): {}", panic_message(&*p)),
            )
        }
    }
}

/// A C array argument: NULL is fine only when it is empty.
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the importer passes n valid elements (FMI contract); NULL was checked.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

pub(crate) unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: as for `slice`.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

pub(crate) unsafe fn c_str<'a>(p: fmi2String) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        // SAFETY: NUL-terminated string from the importer.
        unsafe { CStr::from_ptr(p) }.to_str().ok()
    }
}

pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: c_int,
    guid: fmi2String,
    _resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-null, points to the importer's callback struct; we keep a copy.
        let functions = unsafe { *functions };
        let name = unsafe { c_str(instance_name) };
        let mut logger = Logger {
            callback: functions.logger.map(crate::logger::Callback::Fmi2),
            env: functions.componentEnvironment,
            instance_name: CString::new(name.unwrap_or("?")).unwrap_or_default(),
            events: logging_on != fmi2False,
            calls: false,
            fmi3_function: None,
        };
        let refuse = |logger: &Logger, m: String| {
            logger.error(&format!("fmi2Instantiate: {m}"));
            std::ptr::null_mut()
        };
        let Some(name) = name.filter(|n| !n.trim().is_empty()) else {
            logger.instance_name = CString::new(M::MODEL_IDENTIFIER).unwrap_or_default();
            return refuse(&logger, "instanceName must be a non-empty string".into());
        };
        // Model Exchange for the models whose variables declare their states' derivatives
        let model_exchange = match FmuType::from_raw(fmu_type) {
            Some(FmuType::CoSimulation) => false,
            Some(FmuType::ModelExchange) if !continuous_states::<M>().is_empty() => true,
            Some(FmuType::ModelExchange) => {
                return refuse(
                    &logger,
                    format!(
                        "{} is a Co-Simulation FMU only: it has no <ModelExchange> interface (fmuType = fmi2ModelExchange requested)",
                        M::MODEL_IDENTIFIER
                    ),
                )
            }
            None => {
                return refuse(
                    &logger,
                    format!("fmuType = {fmu_type} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"),
                )
            }
        };
        let expected = xml::guid::<M>();
        match unsafe { c_str(guid) } {
            Some(g) if g == expected => {}
            g => {
                return refuse(
                    &logger,
                    format!(
                        "fmuGUID {:?} does not match this binary's {expected}: modelDescription.xml and binary differ",
                        g.unwrap_or("NULL")
                    ),
                )
            }
        }
        logger.call(|| format!("fmi2Instantiate(instanceName=\"{name}\")"));
        let inst = Box::new(Instance::<M>::new(logger, expected, model_exchange));
        Box::into_raw(inst) as fmi2Component
    });
    result.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(|| {
        // SAFETY: created by Box::into_raw in instantiate; freed once (importer's contract).
        let inst = unsafe { Box::from_raw(c as *mut Instance<M>) };
        if !allowed::FREE_RESET_STATE.contains(&inst.state) {
            inst.logger
                .warning("fmi2FreeInstance: called in an unexpected state; freed anyway");
        }
        // the FMU states the importer did not free go with the instance
        for &p in &inst.states {
            // SAFETY: registered live states, created by Box::into_raw and not yet freed.
            drop(unsafe { Box::from_raw(p as *mut StateBox<M>) });
        }
        drop(inst);
    });
}

pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetDebugLogging", |inst| {
            let Some(cats) = slice(categories, n) else {
                return inst.refuse("fmi2SetDebugLogging", "categories is NULL");
            };
            let mut names = Vec::with_capacity(n);
            for &p in cats {
                match c_str(p) {
                    Some(s) => names.push(s),
                    None => {
                        return inst
                            .refuse("fmi2SetDebugLogging", "a category is NULL or not UTF-8")
                    }
                }
            }
            inst.set_debug_logging(logging_on != fmi2False, &names)
        })
    }
}

pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: f64,
    start_time: f64,
    stop_time_defined: fmi2Boolean,
    stop_time: f64,
) -> Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetupExperiment", |inst| {
            inst.setup_experiment(
                (tolerance_defined != fmi2False).then_some(tolerance),
                start_time,
                (stop_time_defined != fmi2False).then_some(stop_time),
            )
        })
    }
}

pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> Status {
    unsafe {
        with_instance::<M>(c, "fmi2EnterInitializationMode", |i| {
            i.enter_initialization_mode()
        })
    }
}

pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> Status {
    unsafe {
        with_instance::<M>(c, "fmi2ExitInitializationMode", |i| {
            i.exit_initialization_mode()
        })
    }
}

pub unsafe fn terminate<M: Model>(c: fmi2Component) -> Status {
    unsafe { with_instance::<M>(c, "fmi2Terminate", |i| i.terminate()) }
}

pub unsafe fn reset<M: Model>(c: fmi2Component) -> Status {
    unsafe { with_instance::<M>(c, "fmi2Reset", |i| i.reset()) }
}

const NULL_ARRAY: &str = "vr or value is NULL with nvr > 0";

pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut f64,
) -> Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetReal", |inst| {
            match (slice(vr, n), slice_mut(value, n)) {
                (Some(vr), Some(out)) => inst.get_real(vr, out),
                _ => inst.refuse("fmi2GetReal", NULL_ARRAY),
            }
        })
    }
}

pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Integer,
) -> Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetInteger", |inst| {
            match (slice(vr, n), slice_mut(value, n)) {
                (Some(vr), Some(out)) => inst.get_integer(vr, out),
                _ => inst.refuse("fmi2GetInteger", NULL_ARRAY),
            }
        })
    }
}

pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetBoolean", |inst| {
            match (slice(vr, n), slice_mut(value, n)) {
                (Some(vr), Some(out)) => {
                    let mut b = vec![false; n];
                    let s = inst.get_boolean(vr, &mut b);
                    if s == Status::Ok {
                        for (o, v) in out.iter_mut().zip(b) {
                            *o = if v { fmi2True } else { fmi2False };
                        }
                    }
                    s
                }
                _ => inst.refuse("fmi2GetBoolean", NULL_ARRAY),
            }
        })
    }
}

pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetString", |inst| {
            match (slice(vr, n), slice_mut(value, n)) {
                (Some(vr), Some(out)) => match inst.get_string(vr) {
                    Ok(strings) => {
                        for (o, s) in out.iter_mut().zip(strings) {
                            *o = s.as_ptr();
                        }
                        Status::Ok
                    }
                    Err(s) => s,
                },
                _ => inst.refuse("fmi2GetString", NULL_ARRAY),
            }
        })
    }
}

pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const f64,
) -> Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetReal", |inst| {
            match (slice(vr, n), slice(value, n)) {
                (Some(vr), Some(v)) => inst.set_real(vr, v),
                _ => inst.refuse("fmi2SetReal", NULL_ARRAY),
            }
        })
    }
}

pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetInteger", |inst| {
            match (slice(vr, n), slice(value, n)) {
                (Some(vr), Some(v)) => inst.set_integer(vr, v),
                _ => inst.refuse("fmi2SetInteger", NULL_ARRAY),
            }
        })
    }
}

pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetBoolean", |inst| {
            match (slice(vr, n), slice(value, n)) {
                (Some(vr), Some(v)) => {
                    let b: Vec<bool> = v.iter().map(|&x| x != fmi2False).collect();
                    inst.set_boolean(vr, &b)
                }
                _ => inst.refuse("fmi2SetBoolean", NULL_ARRAY),
            }
        })
    }
}

pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetString", |inst| {
            match (slice(vr, n), slice(value, n)) {
                (Some(vr), Some(v)) => {
                    let mut strings = Vec::with_capacity(n);
                    for &p in v {
                        match c_str(p) {
                            Some(s) => strings.push(s),
                            None => {
                                return inst.refuse("fmi2SetString", "a value is NULL or not UTF-8")
                            }
                        }
                    }
                    inst.set_string(vr, &strings)
                }
                _ => inst.refuse("fmi2SetString", NULL_ARRAY),
            }
        })
    }
}

/// The state behind `state` if this instance created it and it is still live (checked
/// before the pointer is touched), and it carries this model's tag; else the refusal.
pub(crate) unsafe fn our_state<'a, M: Model>(
    inst: &Instance<M>,
    function: &str,
    state: fmi2FMUstate,
) -> Result<&'a mut StateBox<M>, Status> {
    if !inst.states.contains(&(state as usize)) {
        return Err(inst.refuse(
            function,
            format!(
                "FMUstate {state:p} is not a live state of this instance \
                 (never created by its fmi2GetFMUstate/fmi2DeSerializeFMUstate, already freed, \
                 or another FMU's)"
            ),
        ));
    }
    // SAFETY: the address is one of our live `Box<StateBox<M>>`s (registered at creation,
    // removed when freed).
    let b = unsafe { &mut *(state as *mut StateBox<M>) };
    inst.check_tag(b).map_err(|e| inst.refuse(function, e))?;
    Ok(b)
}

/// Store `snap` in `*state`: a new registered state when it is NULL, else the existing one
/// (which must be ours).
pub(crate) unsafe fn store_state<M: Model>(
    inst: &mut Instance<M>,
    function: &str,
    state: *mut fmi2FMUstate,
    snap: Snapshot<M>,
) -> Status {
    unsafe {
        if (*state).is_null() {
            let p = Box::into_raw(inst.new_state(snap));
            inst.states.insert(p as usize);
            *state = p as fmi2FMUstate;
        } else {
            // FMI 2.0: a non-NULL state is one of ours to overwrite.
            match our_state::<M>(inst, function, *state) {
                Ok(b) => b.snap = snap,
                Err(s) => return s,
            }
        }
    }
    Status::Ok
}

pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> Status {
    const F: &str = "fmi2GetFMUstate";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if let Err(s) = inst.check_state(F, allowed::FREE_RESET_STATE) {
                return s;
            }
            if state.is_null() {
                return inst.refuse(F, "FMUstate is NULL");
            }
            let snap = inst.snapshot();
            store_state(inst, F, state, snap)
        })
    }
}

pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> Status {
    const F: &str = "fmi2SetFMUstate";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if let Err(s) = inst.check_state(F, allowed::FREE_RESET_STATE) {
                return s;
            }
            if state.is_null() {
                return inst.refuse(F, "FMUstate is NULL");
            }
            match our_state::<M>(inst, F, state) {
                Ok(b) => {
                    let snap = b.snap.clone();
                    inst.restore(&snap);
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }
}

pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> Status {
    const F: &str = "fmi2FreeFMUstate";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if state.is_null() {
                return inst.refuse(F, "FMUstate is NULL");
            }
            if !(*state).is_null() {
                if let Err(s) = our_state::<M>(inst, F, *state) {
                    return s;
                }
                inst.states.remove(&(*state as usize));
                drop(Box::from_raw((*state) as *mut StateBox<M>));
                *state = std::ptr::null_mut();
            }
            Status::Ok
        })
    }
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if state.is_null() || size.is_null() {
                return inst.refuse(F, "FMUstate or size is NULL");
            }
            let b = match our_state::<M>(inst, F, state) {
                Ok(b) => b,
                Err(s) => return s,
            };
            match inst.serialize(&b.snap) {
                Ok(bytes) => {
                    *size = bytes.len();
                    Status::Ok
                }
                Err(e) => inst.refuse(F, e),
            }
        })
    }
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> Status {
    const F: &str = "fmi2SerializeFMUstate";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if state.is_null() || bytes.is_null() {
                return inst.refuse(F, "FMUstate or serializedState is NULL");
            }
            let b = match our_state::<M>(inst, F, state) {
                Ok(b) => b,
                Err(s) => return s,
            };
            match inst.serialize(&b.snap) {
                Ok(data) if data.len() <= size => {
                    std::ptr::copy_nonoverlapping(data.as_ptr(), bytes as *mut u8, data.len());
                    Status::Ok
                }
                Ok(data) => {
                    inst.refuse(F, format!("buffer of {size} bytes, {} needed", data.len()))
                }
                Err(e) => inst.refuse(F, e),
            }
        })
    }
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            let Some(data) = slice(bytes as *const u8, size) else {
                return inst.refuse(F, "serializedState is NULL");
            };
            if state.is_null() {
                return inst.refuse(F, "FMUstate is NULL");
            }
            match inst.deserialize(data) {
                Ok(snap) => store_state(inst, F, state, snap),
                Err(e) => inst.refuse(F, e),
            }
        })
    }
}

pub unsafe fn get_directional_derivative<M: Model>(c: fmi2Component) -> Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetDirectionalDerivative", |inst| {
            inst.refuse(
                "fmi2GetDirectionalDerivative",
                "not provided (providesDirectionalDerivative=\"false\")",
            )
        })
    }
}

pub unsafe fn set_real_input_derivatives<M: Model>(c: fmi2Component) -> Status {
    const F: &str = "fmi2SetRealInputDerivatives";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if let Err(s) = inst.check_state(F, allowed::INPUT_DERIVATIVES) {
                return s;
            }
            inst.refuse(
                F,
                "inputs are held over a step (canInterpolateInputs=\"false\")",
            )
        })
    }
}

pub unsafe fn get_real_output_derivatives<M: Model>(c: fmi2Component) -> Status {
    const F: &str = "fmi2GetRealOutputDerivatives";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if let Err(s) = inst.check_state(F, allowed::OUTPUT_DERIVATIVES) {
                return s;
            }
            inst.refuse(F, "not provided (maxOutputDerivativeOrder=\"0\")")
        })
    }
}

pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    current: f64,
    step: f64,
    _no_set_prior: fmi2Boolean,
) -> Status {
    unsafe { with_instance::<M>(c, "fmi2DoStep", |i| i.do_step(current, step)) }
}

pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> Status {
    unsafe {
        with_instance::<M>(c, "fmi2CancelStep", |inst| {
            inst.refuse(
                "fmi2CancelStep",
                "no step in progress: fmi2DoStep never returns fmi2Pending here",
            )
        })
    }
}

/// Shared by the `fmi2Get*Status` functions: the state check and the one answer each has.
unsafe fn status_query<M: Model>(
    c: fmi2Component,
    function: &str,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    unsafe {
        with_instance::<M>(c, function, |inst| {
            if let Err(s) = inst.check_state(function, allowed::GET_STATUS) {
                return s;
            }
            f(inst)
        })
    }
}

pub unsafe fn get_status<M: Model>(c: fmi2Component, _kind: c_int, _value: *mut c_int) -> Status {
    const F: &str = "fmi2GetStatus";
    unsafe {
        status_query::<M>(c, F, |inst| {
            inst.refuse(
                F,
                "no asynchronous step: fmi2DoStep never returns fmi2Pending here",
            )
        })
    }
}

pub unsafe fn get_real_status<M: Model>(c: fmi2Component, kind: c_int, value: *mut f64) -> Status {
    const F: &str = "fmi2GetRealStatus";
    unsafe {
        status_query::<M>(c, F, |inst| {
            if kind != fmi2LastSuccessfulTime {
                return inst.refuse(F, format!("status kind {kind} has no Real value"));
            }
            if value.is_null() {
                return inst.refuse(F, "value is NULL");
            }
            *value = inst.last_successful_time();
            Status::Ok
        })
    }
}

pub unsafe fn get_integer_status<M: Model>(c: fmi2Component, kind: c_int) -> Status {
    const F: &str = "fmi2GetIntegerStatus";
    unsafe {
        status_query::<M>(c, F, |inst| {
            inst.refuse(F, format!("status kind {kind} has no Integer value"))
        })
    }
}

pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Boolean,
) -> Status {
    const F: &str = "fmi2GetBooleanStatus";
    unsafe {
        status_query::<M>(c, F, |inst| {
            if kind != fmi2Terminated {
                return inst.refuse(F, format!("status kind {kind} has no Boolean value"));
            }
            if value.is_null() {
                return inst.refuse(F, "value is NULL");
            }
            *value = if inst.terminated() {
                fmi2True
            } else {
                fmi2False
            };
            Status::Ok
        })
    }
}

pub unsafe fn get_string_status<M: Model>(c: fmi2Component, kind: c_int) -> Status {
    const F: &str = "fmi2GetStringStatus";
    unsafe {
        status_query::<M>(c, F, |inst| {
            inst.refuse(F, format!("status kind {kind} has no String value"))
        })
    }
}
