//! The FMI 3.0 Co-Simulation C functions, generic over the model, on the same safe instance
//! and state machine as FMI 2.0 (`instance.rs`) and behind the same panic barrier and
//! pointer checks (`crate::abi`). `export_fmu!` instantiates each behind an `fmi3*` symbol.
//!
//! The FMI 3.0 interface adds to the declaration only what FMI 3.0 requires: the independent
//! variable `time` (value reference 0) and the types' FMI 3.0 names (Real -> Float64,
//! Integer -> Int32, Enumeration -> Int64 access). Event mode, early return, clocks,
//! configuration mode and Model Exchange are not supported: those calls are refused with a
//! logged message naming the feature.

#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use super::ffi::*;
use super::xml;
use crate::abi::{c_str, our_state, panic_message, slice, slice_mut, store_state};
use crate::instance::{allowed, Instance, StateBox};
use crate::logger::{Callback, Logger};
use crate::model::Model;
use crate::variables::{VarType, VariableInfo};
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
pub unsafe fn with_instance<M: Model>(
    c: fmi3Instance,
    function: &'static str,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    if c.is_null() {
        return Status::Error;
    }
    let ptr = c as *mut Instance<M>;
    // SAFETY: `c` came from our fmi3InstantiateCoSimulation (the importer's contract), and an
    // instance is never called from two threads at once (FMI 3.0, section 2.2.3).
    unsafe { (*ptr).logger.fmi3_function = Some(function) };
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

/// The FMI 3.0 type a value reference must have for a get/set function.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Float64,
    Int32,
    /// Enumerations, accessed with `fmi3GetInt64`/`fmi3SetInt64`.
    Int64,
    Boolean,
    String,
}

impl Kind {
    fn of(ty: &VarType) -> Kind {
        match ty {
            VarType::Real => Kind::Float64,
            VarType::Integer => Kind::Int32,
            VarType::Enumeration(_) => Kind::Int64,
            VarType::Boolean => Kind::Boolean,
            VarType::String => Kind::String,
        }
    }

    fn name(self) -> &'static str {
        match self {
            Kind::Float64 => "Float64",
            Kind::Int32 => "Int32",
            Kind::Int64 => "Int64 (Enumeration)",
            Kind::Boolean => "Boolean",
            Kind::String => "String",
        }
    }
}

/// The FMI 3.0 type of `vr` as this FMU declares it (`time` included).
fn kind_of<M: Model>(vr: fmi3ValueReference) -> Option<(Kind, &'static str)> {
    if vr == TIME_VR {
        return Some((Kind::Float64, "time"));
    }
    let index = (vr as usize).checked_sub(1)?;
    let info: &VariableInfo = M::variables().get(index)?;
    Some((Kind::of(&info.ty), info.name))
}

/// The checks every get/set does before the state machine sees the call: the state, then
/// `nValues` (these FMUs have scalars only: one value per value reference), then each value
/// reference's FMI 3.0 type. `time` may be read, never set.
fn check_access<M: Model>(
    inst: &Instance<M>,
    function: &str,
    states: &[crate::instance::State],
    vrs: &[fmi3ValueReference],
    n_values: usize,
    kind: Kind,
    set: bool,
) -> Result<(), Status> {
    inst.check_state(function, states)?;
    if n_values != vrs.len() {
        return Err(inst.refuse(
            function,
            format!(
                "nValues = {n_values} but nValueReferences = {} (every variable of this FMU is a scalar)",
                vrs.len()
            ),
        ));
    }
    for &vr in vrs {
        match kind_of::<M>(vr) {
            None => {
                return Err(inst.refuse(
                    function,
                    format!(
                        "unknown value reference {vr} (this FMU has 0..={})",
                        M::variables().len()
                    ),
                ))
            }
            Some((k, name)) if k != kind => {
                return Err(inst.refuse(
                    function,
                    format!(
                        "value reference {vr} is \"{name}\", a {} variable, not {}",
                        k.name(),
                        kind.name()
                    ),
                ))
            }
            _ if set && vr == TIME_VR => {
                return Err(inst.refuse(
                    function,
                    "\"time\" (value reference 0) is the independent variable: it cannot be set",
                ))
            }
            _ => {}
        }
    }
    Ok(())
}

/// A refusal for the types none of these FMUs has (Float32, Int8..UInt64 but Int32/Int64,
/// Binary, Clock): after the state check, any value reference is one of another type.
fn refuse_type<M: Model>(
    inst: &Instance<M>,
    function: &str,
    states: &[crate::instance::State],
    vrs: &[fmi3ValueReference],
    type_name: &str,
) -> Status {
    if let Err(s) = inst.check_state(function, states) {
        return s;
    }
    match vrs.first() {
        None => Status::Ok,
        Some(&vr) => match kind_of::<M>(vr) {
            None => inst.refuse(
                function,
                format!(
                    "unknown value reference {vr} (this FMU has 0..={})",
                    M::variables().len()
                ),
            ),
            Some((k, name)) => inst.refuse(
                function,
                format!(
                    "value reference {vr} is \"{name}\", a {} variable, not {type_name} (this FMU has no {type_name} variables)",
                    k.name()
                ),
            ),
        },
    }
}

const NULL_ARRAY: &str = "valueReferences or values is NULL with nValueReferences > 0";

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
    const F: &str = "fmi3InstantiateCoSimulation";
    let result = catch_unwind(|| {
        let name = unsafe { c_str(instance_name) };
        let logger = Logger {
            callback: log_message.map(Callback::Fmi3),
            env,
            instance_name: CString::new(name.unwrap_or("?")).unwrap_or_default(),
            events: logging_on,
            calls: false,
            fmi3_function: Some(F),
        };
        let refuse = |m: String| {
            logger.error(&format!("{F}: {m}"));
            std::ptr::null_mut()
        };
        if name.filter(|n| !n.trim().is_empty()).is_none() {
            return refuse("instanceName must be a non-empty string".into());
        }
        if event_mode_used {
            return refuse(format!(
                "eventModeUsed = true is not supported: {} has no event mode (hasEventMode=\"false\")",
                M::MODEL_IDENTIFIER
            ));
        }
        if early_return_allowed {
            return refuse(format!(
                "earlyReturnAllowed = true is not supported: {} never returns early from fmi3DoStep (mightReturnEarlyFromDoStep=\"false\")",
                M::MODEL_IDENTIFIER
            ));
        }
        if n_required_intermediate > 0 {
            return refuse(format!(
                "requiredIntermediateVariables are not supported: {} has no intermediate update (providesIntermediateUpdate=\"false\")",
                M::MODEL_IDENTIFIER
            ));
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
        logger.call(|| format!("{F}(instanceName=\"{}\")", name.unwrap_or("?")));
        let inst = Box::new(Instance::<M>::new(logger, expected, false));
        Box::into_raw(inst) as fmi3Instance
    });
    result.unwrap_or(std::ptr::null_mut())
}

/// `fmi3InstantiateModelExchange` / `fmi3InstantiateScheduledExecution`: NULL, with the
/// reason logged when a logger is given.
pub unsafe fn instantiate_other<M: Model>(
    function: &'static str,
    instance_name: fmi3String,
    env: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
) -> fmi3Instance {
    let _ = catch_unwind(|| {
        let name = unsafe { c_str(instance_name) }.unwrap_or(M::MODEL_IDENTIFIER);
        let logger = Logger {
            callback: log_message.map(Callback::Fmi3),
            env,
            instance_name: CString::new(name).unwrap_or_default(),
            events: false,
            calls: false,
            fmi3_function: Some(function),
        };
        logger.error(&format!(
            "{function}: {} is an FMI 3.0 Co-Simulation FMU only (use fmi3InstantiateCoSimulation)",
            M::MODEL_IDENTIFIER
        ));
    });
    std::ptr::null_mut()
}

pub unsafe fn free_instance<M: Model>(c: fmi3Instance) {
    // The FMI 2.0 function does exactly this (its messages are translated by the logger).
    unsafe {
        if !c.is_null() {
            (*(c as *mut Instance<M>)).logger.fmi3_function = Some("fmi3FreeInstance");
        }
        crate::abi::free_instance::<M>(c)
    }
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

pub unsafe fn get_float64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut f64,
    n_values: usize,
) -> Status {
    const F: &str = "fmi3GetFloat64";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            let (Some(vrs), Some(out)) = (slice(vr, n_vr), slice_mut(values, n_values)) else {
                return inst.refuse(F, NULL_ARRAY);
            };
            if let Err(s) = check_access(inst, F, allowed::GET, vrs, n_values, Kind::Float64, false)
            {
                return s;
            }
            if !vrs.contains(&TIME_VR) {
                return inst.get_real(vrs, out);
            }
            // `time` is the core's, the others the model's
            let declared: Vec<u32> = vrs.iter().copied().filter(|&v| v != TIME_VR).collect();
            let mut got = vec![0.0; declared.len()];
            let s = inst.get_real(&declared, &mut got);
            if s != Status::Ok {
                return s;
            }
            let mut got = got.into_iter();
            for (o, &v) in out.iter_mut().zip(vrs) {
                *o = if v == TIME_VR {
                    inst.time()
                } else {
                    got.next().expect("one value per declared vr")
                };
            }
            Status::Ok
        })
    }
}

pub unsafe fn set_float64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const f64,
    n_values: usize,
) -> Status {
    const F: &str = "fmi3SetFloat64";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            let (Some(vrs), Some(v)) = (slice(vr, n_vr), slice(values, n_values)) else {
                return inst.refuse(F, NULL_ARRAY);
            };
            if let Err(s) = check_access(inst, F, allowed::SET, vrs, n_values, Kind::Float64, true)
            {
                return s;
            }
            inst.set_real(vrs, v)
        })
    }
}

pub unsafe fn get_int32<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut i32,
    n_values: usize,
) -> Status {
    const F: &str = "fmi3GetInt32";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            let (Some(vrs), Some(out)) = (slice(vr, n_vr), slice_mut(values, n_values)) else {
                return inst.refuse(F, NULL_ARRAY);
            };
            if let Err(s) = check_access(inst, F, allowed::GET, vrs, n_values, Kind::Int32, false) {
                return s;
            }
            inst.get_integer(vrs, out)
        })
    }
}

pub unsafe fn set_int32<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const i32,
    n_values: usize,
) -> Status {
    const F: &str = "fmi3SetInt32";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            let (Some(vrs), Some(v)) = (slice(vr, n_vr), slice(values, n_values)) else {
                return inst.refuse(F, NULL_ARRAY);
            };
            if let Err(s) = check_access(inst, F, allowed::SET, vrs, n_values, Kind::Int32, true) {
                return s;
            }
            inst.set_integer(vrs, v)
        })
    }
}

/// `fmi3GetInt64`: the Enumeration variables (FMI 3.0 accesses them as Int64).
pub unsafe fn get_int64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut i64,
    n_values: usize,
) -> Status {
    const F: &str = "fmi3GetInt64";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            let (Some(vrs), Some(out)) = (slice(vr, n_vr), slice_mut(values, n_values)) else {
                return inst.refuse(F, NULL_ARRAY);
            };
            if let Err(s) = check_access(inst, F, allowed::GET, vrs, n_values, Kind::Int64, false) {
                return s;
            }
            let mut got = vec![0i32; vrs.len()];
            let s = inst.get_integer(vrs, &mut got);
            if s == Status::Ok {
                for (o, g) in out.iter_mut().zip(got) {
                    *o = g as i64;
                }
            }
            s
        })
    }
}

/// `fmi3SetInt64`: the Enumeration variables; a value outside the items (or outside i32) is
/// refused like `fmi2SetInteger` refuses it.
pub unsafe fn set_int64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const i64,
    n_values: usize,
) -> Status {
    const F: &str = "fmi3SetInt64";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            let (Some(vrs), Some(v)) = (slice(vr, n_vr), slice(values, n_values)) else {
                return inst.refuse(F, NULL_ARRAY);
            };
            if let Err(s) = check_access(inst, F, allowed::SET, vrs, n_values, Kind::Int64, true) {
                return s;
            }
            let mut narrow = Vec::with_capacity(v.len());
            for (&vr, &x) in vrs.iter().zip(v) {
                match i32::try_from(x) {
                    Ok(x) => narrow.push(x),
                    Err(_) => {
                        let name = kind_of::<M>(vr).map_or("?", |k| k.1);
                        return inst.refuse(F, format!("\"{name}\" = {x} is out of range"));
                    }
                }
            }
            inst.set_integer(vrs, &narrow)
        })
    }
}

pub unsafe fn get_boolean<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut fmi3Boolean,
    n_values: usize,
) -> Status {
    const F: &str = "fmi3GetBoolean";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            let (Some(vrs), Some(out)) = (slice(vr, n_vr), slice_mut(values, n_values)) else {
                return inst.refuse(F, NULL_ARRAY);
            };
            if let Err(s) = check_access(inst, F, allowed::GET, vrs, n_values, Kind::Boolean, false)
            {
                return s;
            }
            inst.get_boolean(vrs, out)
        })
    }
}

pub unsafe fn set_boolean<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const u8,
    n_values: usize,
) -> Status {
    const F: &str = "fmi3SetBoolean";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            // read as bytes: a C `bool` from the importer that is not 0 or 1 is not UB here
            let (Some(vrs), Some(v)) = (slice(vr, n_vr), slice(values, n_values)) else {
                return inst.refuse(F, NULL_ARRAY);
            };
            if let Err(s) = check_access(inst, F, allowed::SET, vrs, n_values, Kind::Boolean, true)
            {
                return s;
            }
            let b: Vec<bool> = v.iter().map(|&x| x != 0).collect();
            inst.set_boolean(vrs, &b)
        })
    }
}

pub unsafe fn get_string<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut fmi3String,
    n_values: usize,
) -> Status {
    const F: &str = "fmi3GetString";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            let (Some(vrs), Some(out)) = (slice(vr, n_vr), slice_mut(values, n_values)) else {
                return inst.refuse(F, NULL_ARRAY);
            };
            if let Err(s) = check_access(inst, F, allowed::GET, vrs, n_values, Kind::String, false)
            {
                return s;
            }
            match inst.get_string(vrs) {
                Ok(strings) => {
                    for (o, s) in out.iter_mut().zip(strings) {
                        *o = s.as_ptr();
                    }
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }
}

pub unsafe fn set_string<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const fmi3String,
    n_values: usize,
) -> Status {
    const F: &str = "fmi3SetString";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            let (Some(vrs), Some(v)) = (slice(vr, n_vr), slice(values, n_values)) else {
                return inst.refuse(F, NULL_ARRAY);
            };
            if let Err(s) = check_access(inst, F, allowed::SET, vrs, n_values, Kind::String, true) {
                return s;
            }
            let mut strings = Vec::with_capacity(v.len());
            for &p in v {
                match c_str(p) {
                    Some(s) => strings.push(s),
                    None => return inst.refuse(F, "a value is NULL or not UTF-8"),
                }
            }
            inst.set_string(vrs, &strings)
        })
    }
}

/// `fmi3Get*`/`fmi3Set*` of a type none of these FMUs has.
pub unsafe fn access_absent_type<M: Model>(
    c: fmi3Instance,
    function: &'static str,
    type_name: &'static str,
    set: bool,
    vr: *const fmi3ValueReference,
    n_vr: usize,
) -> Status {
    unsafe {
        with_instance::<M>(c, function, |inst| {
            let Some(vrs) = slice(vr, n_vr) else {
                return inst.refuse(
                    function,
                    "valueReferences is NULL with nValueReferences > 0",
                );
            };
            let states = if set { allowed::SET } else { allowed::GET };
            refuse_type(inst, function, states, vrs, type_name)
        })
    }
}

pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> Status {
    const F: &str = "fmi3GetFMUState";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if let Err(s) = inst.check_state(F, allowed::FREE_RESET_STATE) {
                return s;
            }
            if state.is_null() {
                return inst.refuse(F, "FMUState is NULL");
            }
            let snap = inst.snapshot();
            store_state(inst, F, state, snap)
        })
    }
}

pub unsafe fn set_fmu_state<M: Model>(c: fmi3Instance, state: fmi3FMUState) -> Status {
    const F: &str = "fmi3SetFMUState";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if let Err(s) = inst.check_state(F, allowed::FREE_RESET_STATE) {
                return s;
            }
            if state.is_null() {
                return inst.refuse(F, "FMUState is NULL");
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

pub unsafe fn free_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> Status {
    const F: &str = "fmi3FreeFMUState";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if state.is_null() {
                return inst.refuse(F, "FMUState is NULL");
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
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> Status {
    const F: &str = "fmi3SerializedFMUStateSize";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if state.is_null() || size.is_null() {
                return inst.refuse(F, "FMUState or size is NULL");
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
    c: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> Status {
    const F: &str = "fmi3SerializeFMUState";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if state.is_null() || bytes.is_null() {
                return inst.refuse(F, "FMUState or serializedState is NULL");
            }
            let b = match our_state::<M>(inst, F, state) {
                Ok(b) => b,
                Err(s) => return s,
            };
            match inst.serialize(&b.snap) {
                Ok(data) if data.len() <= size => {
                    std::ptr::copy_nonoverlapping(data.as_ptr(), bytes, data.len());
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
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> Status {
    const F: &str = "fmi3DeserializeFMUState";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            let Some(data) = slice(bytes, size) else {
                return inst.refuse(F, "serializedState is NULL");
            };
            if state.is_null() {
                return inst.refuse(F, "FMUState is NULL");
            }
            match inst.deserialize(data) {
                Ok(snap) => store_state(inst, F, state, snap),
                Err(e) => inst.refuse(F, e),
            }
        })
    }
}

/// `fmi3DoStep`. A model that ends the simulation answers `fmi3OK` with
/// `terminateSimulation = true` (the step was done: `lastSuccessfulTime` is its end); the
/// importer then calls `fmi3Terminate`. Never an event, never an early return.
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
            if event_handling_needed.is_null()
                || terminate_simulation.is_null()
                || early_return.is_null()
                || last_successful_time.is_null()
            {
                return inst.refuse(
                    F,
                    "eventHandlingNeeded, terminateSimulation, earlyReturn or lastSuccessfulTime is NULL",
                );
            }
            let s = match inst.do_step(current, step) {
                // the model's end is the terminate flag in FMI 3.0, not a status
                Status::Discard if inst.terminated() => Status::Ok,
                s => s,
            };
            *event_handling_needed = false;
            *early_return = false;
            *terminate_simulation = inst.terminated();
            *last_successful_time = inst.last_successful_time();
            s
        })
    }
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
    pub const MODEL_EXCHANGE: &str =
        "not supported: this is a Co-Simulation FMU (no <ModelExchange> in its modelDescription.xml)";
    pub const SCHEDULED: &str =
        "not supported: this is a Co-Simulation FMU (no <ScheduledExecution> in its modelDescription.xml)";
}
