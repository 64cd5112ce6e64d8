//! The FMI 3.0 C functions of both interfaces, generic over the model, on the same safe instance
//! and state machine as FMI 2.0 (`instance.rs`) and behind the same panic barrier and
//! pointer checks (`crate::abi`). `export_fmu!` instantiates each behind an `fmi3*` symbol.
//!
//! The FMI 3.0 interface adds to the declaration only what FMI 3.0 requires: the independent
//! variable `time` (value reference 0) and the types' FMI 3.0 names (Real -> Float64,
//! Integer -> Int32, Enumeration -> Int64 access). Event mode, early return, clocks,
//! configuration mode and Scheduled Execution are not supported: those calls are refused
//! with a logged message naming the feature. Model Exchange is in `me.rs`.

#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use super::ffi::*;
use super::xml;
use crate::abi::{c_str, panic_message, slice};
use crate::instance::Instance;
use crate::logger::{Callback, Logger};
use crate::model::Model;
use crate::variables::continuous_states;
use std::ffi::CString;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The value reference of the independent variable `time` (the declared ones start at 1).
pub const TIME_VR: fmi3ValueReference = 0;

pub fn get_version() -> *const c_char {
    fmi3Version.as_ptr()
}

/// Run `f` on the instance behind `c` as `function`: a panic becomes `fmi3Error` with a
/// logged message and leaves the instance in the Error state (as for FMI 2.0).
///
/// Inlined into each `fmi3*` function (each closure makes its own copy anyway): otherwise the
/// arguments travel through a closure environment on the stack, which cost `fmi3DoStep` 27
/// instructions a step (callgrind, `scripts/bench_fmi3_callgrind.sh`).
#[inline(always)]
pub unsafe fn with_instance<M: Model>(
    c: fmi3Instance,
    function: &'static str,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    if c.is_null() {
        return Status::Error;
    }
    let ptr = c as *mut Instance<M>;
    // (`function` is not recorded in the instance: see `names::SHARED`)
    // SAFETY: `c` came from our fmi3InstantiateCoSimulation (the importer's contract), and an
    // instance is never called from two threads at once (FMI 3.0, section 2.2.3).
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

/// A new instance (`model_exchange`: of `fmi3InstantiateModelExchange`), or NULL with the
/// reason logged: an empty name, a token of another binary, or what `refusal` finds first.
unsafe fn instantiate<M: Model>(
    function: &'static str,
    instance_name: fmi3String,
    token: fmi3String,
    logging_on: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
    model_exchange: bool,
    refusal: impl FnOnce() -> Option<String>,
) -> fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let name = unsafe { c_str(instance_name) };
        let logger = Logger {
            callback: log_message.map(Callback::Fmi3),
            env,
            instance_name: CString::new(name.unwrap_or("?")).unwrap_or_default(),
            events: logging_on,
            calls: false,
            fmi3_function: Some(function),
        };
        let refuse = |m: String| {
            logger.error(&format!("{function}: {m}"));
            std::ptr::null_mut()
        };
        if name.filter(|n| !n.trim().is_empty()).is_none() {
            return refuse("instanceName must be a non-empty string".into());
        }
        if let Some(m) = refusal() {
            return refuse(m);
        }
        let expected = xml::instantiation_token::<M>();
        match unsafe { c_str(token) } {
            Some(t) if t == expected => {}
            t => {
                return refuse(format!(
                    "instantiationToken {:?} does not match this binary's {expected}: modelDescription.xml and binary differ",
                    t.unwrap_or("NULL")
                ))
            }
        }
        logger.call(|| format!("{function}(instanceName=\"{}\")", name.unwrap_or("?")));
        let inst = Box::new(Instance::<M>::new(logger, expected, model_exchange));
        Box::into_raw(inst) as fmi3Instance
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// `fmi3InstantiateCoSimulation`. Refuses (NULL, with a logged message) what these FMUs
/// do not support: event mode, early return, intermediate variables.
pub unsafe fn instantiate_co_simulation<M: Model>(
    instance_name: fmi3String,
    token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    early_return_allowed: fmi3Boolean,
    _required_intermediate: *const fmi3ValueReference,
    n_required_intermediate: usize,
    env: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
    _intermediate_update: Option<fmi3IntermediateUpdateCallback>,
) -> fmi3Instance {
    let refusal = || {
        let id = M::MODEL_IDENTIFIER;
        if event_mode_used {
            Some(format!(
                "eventModeUsed = true is not supported: {id} has no event mode (hasEventMode=\"false\")"
            ))
        } else if early_return_allowed {
            Some(format!(
                "earlyReturnAllowed = true is not supported: {id} never returns early from fmi3DoStep (mightReturnEarlyFromDoStep=\"false\")"
            ))
        } else if n_required_intermediate > 0 {
            Some(format!(
                "requiredIntermediateVariables are not supported: {id} has no intermediate update (providesIntermediateUpdate=\"false\")"
            ))
        } else {
            None
        }
    };
    unsafe {
        instantiate::<M>(
            "fmi3InstantiateCoSimulation",
            instance_name,
            token,
            logging_on,
            env,
            log_message,
            false,
            refusal,
        )
    }
}

/// `fmi3InstantiateModelExchange`: for the models that declare continuous states (the
/// `<ModelExchange>` of their description); the others refuse with a logged message.
pub unsafe fn instantiate_model_exchange<M: Model>(
    instance_name: fmi3String,
    token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
) -> fmi3Instance {
    let refusal = || {
        continuous_states::<M>().is_empty().then(|| {
            format!(
                "{} is a Co-Simulation FMU only: it has no <ModelExchange> interface (use fmi3InstantiateCoSimulation)",
                M::MODEL_IDENTIFIER
            )
        })
    };
    unsafe {
        instantiate::<M>(
            "fmi3InstantiateModelExchange",
            instance_name,
            token,
            logging_on,
            env,
            log_message,
            true,
            refusal,
        )
    }
}

/// `fmi3InstantiateScheduledExecution`: NULL, with the reason logged when a logger is given.
pub unsafe fn instantiate_scheduled_execution<M: Model>(
    instance_name: fmi3String,
    env: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
) -> fmi3Instance {
    const F: &str = "fmi3InstantiateScheduledExecution";
    let _ = catch_unwind(|| {
        let name = unsafe { c_str(instance_name) }.unwrap_or(M::MODEL_IDENTIFIER);
        let logger = Logger {
            callback: log_message.map(Callback::Fmi3),
            env,
            instance_name: CString::new(name).unwrap_or_default(),
            events: false,
            calls: false,
            fmi3_function: Some(F),
        };
        logger.error(&format!(
            "{F}: {} has no Scheduled Execution interface (use fmi3InstantiateCoSimulation)",
            M::MODEL_IDENTIFIER
        ));
    });
    std::ptr::null_mut()
}

pub unsafe fn free_instance<M: Model>(c: fmi3Instance) {
    // The FMI 2.0 function does exactly this (its messages are translated by the logger).
    unsafe { crate::abi::free_instance::<M>(c) }
}

pub unsafe fn set_debug_logging<M: Model>(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> Status {
    const F: &str = "fmi3SetDebugLogging";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            let Some(cats) = slice(categories, n) else {
                return inst.refuse(F, "categories is NULL with nCategories > 0");
            };
            let mut names = Vec::with_capacity(n);
            for &p in cats {
                match c_str(p) {
                    Some(s) => names.push(s),
                    None => return inst.refuse(F, "a category is NULL or not UTF-8"),
                }
            }
            inst.set_debug_logging(logging_on, &names)
        })
    }
}

/// `fmi3EnterInitializationMode`: FMI 2.0's `fmi2SetupExperiment` and
/// `fmi2EnterInitializationMode` in one call, with the same checks.
pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: f64,
    start_time: f64,
    stop_time_defined: fmi3Boolean,
    stop_time: f64,
) -> Status {
    unsafe {
        with_instance::<M>(c, "fmi3EnterInitializationMode", |inst| {
            let s = inst.setup_experiment(
                tolerance_defined.then_some(tolerance),
                start_time,
                stop_time_defined.then_some(stop_time),
            );
            if s != Status::Ok {
                return s;
            }
            inst.enter_initialization_mode()
        })
    }
}

pub unsafe fn exit_initialization_mode<M: Model>(c: fmi3Instance) -> Status {
    unsafe {
        with_instance::<M>(c, "fmi3ExitInitializationMode", |i| {
            i.exit_initialization_mode()
        })
    }
}

pub unsafe fn terminate<M: Model>(c: fmi3Instance) -> Status {
    unsafe { with_instance::<M>(c, "fmi3Terminate", |i| i.terminate()) }
}

pub unsafe fn reset<M: Model>(c: fmi3Instance) -> Status {
    unsafe { with_instance::<M>(c, "fmi3Reset", |i| i.reset()) }
}

/// Mark the instance behind `c` as called through `function`, whose work an FMI 2.0 function
/// shared with other FMI 3.0 functions does (`names::SHARED`): the logger then heads that
/// function's messages with `function`.
#[doc(hidden)]
pub unsafe fn as_fmi3<M: Model>(c: fmi3Instance, function: &'static str) {
    if !c.is_null() {
        // SAFETY: `c` came from our fmi3Instantiate* (the importer's contract).
        unsafe { (*(c as *mut Instance<M>)).logger.fmi3_function = Some(function) };
    }
}

// The FMU-state functions are FMI 2.0's: the same checks on the same states, the same
// (translated) messages.

pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> Status {
    unsafe { crate::abi::get_fmu_state::<M>(c, state) }
}

pub unsafe fn set_fmu_state<M: Model>(c: fmi3Instance, state: fmi3FMUState) -> Status {
    unsafe { crate::abi::set_fmu_state::<M>(c, state) }
}

pub unsafe fn free_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> Status {
    unsafe { crate::abi::free_fmu_state::<M>(c, state) }
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> Status {
    unsafe { crate::abi::serialized_fmu_state_size::<M>(c, state, size) }
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> Status {
    unsafe { crate::abi::serialize_fmu_state::<M>(c, state, bytes as *mut _, size) }
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> Status {
    unsafe { crate::abi::deserialize_fmu_state::<M>(c, bytes as *const _, size, state) }
}

/// `fmi3DoStep`. A model that ends the simulation answers `fmi3OK` with
/// `terminateSimulation = true` (the step was done: `lastSuccessfulTime` is its end); the
/// importer then calls `fmi3Terminate`. Never an event, never an early return.
#[inline(always)]
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    current: f64,
    step: f64,
    _no_set_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut f64,
) -> Status {
    const F: &str = "fmi3DoStep";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            // (one test for the four: the smallest address is 0 when one is NULL)
            let least = (event_handling_needed as usize)
                .min(terminate_simulation as usize)
                .min(early_return as usize)
                .min(last_successful_time as usize);
            if least == 0 {
                return null_step_flags(inst);
            }
            // (written before the step: two pointers fewer to keep across it)
            *event_handling_needed = false;
            *early_return = false;
            let s = match inst.do_step(current, step) {
                // the model's end is the terminate flag in FMI 3.0, not a status
                Status::Discard if inst.terminated() => Status::Ok,
                s => s,
            };
            *terminate_simulation = inst.terminated();
            *last_successful_time = inst.last_successful_time();
            s
        })
    }
}

/// fmi3DoStep with a NULL where a flag is to be written: refused (out of line: the step's
/// frame stays small).
#[cold]
#[inline(never)]
fn null_step_flags<M: Model>(inst: &mut Instance<M>) -> Status {
    inst.refuse(
        "fmi3DoStep",
        "eventHandlingNeeded, terminateSimulation, earlyReturn or lastSuccessfulTime is NULL",
    )
}

/// A function of a feature these FMUs do not have: `fmi3Error` with the reason logged.
pub unsafe fn unsupported<M: Model>(
    c: fmi3Instance,
    function: &'static str,
    reason: &'static str,
) -> Status {
    unsafe { with_instance::<M>(c, function, |inst| inst.refuse(function, reason)) }
}

/// The reasons, each naming the capability attribute that says so.
pub mod reason {
    pub const EVENT_MODE: &str =
        "not supported: no event mode (hasEventMode=\"false\", instantiate with eventModeUsed = false)";
    pub const CLOCKS: &str = "not supported: this FMU has no clocks";
    pub const CONFIGURATION: &str =
        "not supported: this FMU has no structural parameters (no configuration mode)";
    pub const DIRECTIONAL: &str = "not provided (providesDirectionalDerivatives=\"false\")";
    pub const ADJOINT: &str = "not provided (providesAdjointDerivatives=\"false\")";
    pub const OUTPUT_DERIVATIVES: &str = "not provided (maxOutputDerivativeOrder=\"0\")";
    pub const DEPENDENCIES: &str =
        "not provided: the dependencies are in modelDescription.xml <ModelStructure> (providesPerElementDependencies=\"false\")";
    pub const SCHEDULED: &str =
        "not supported: this is a Co-Simulation FMU (no <ScheduledExecution> in its modelDescription.xml)";
}
