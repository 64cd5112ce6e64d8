//! The C types of `fmi3PlatformTypes.h` / `fmi3FunctionTypes.h` that the exported functions
//! use (checked against the headers fmpy ships). `fmi3Boolean` is C `bool`, one byte.

#![allow(non_camel_case_types, non_upper_case_globals)]

use std::ffi::CStr;
use std::os::raw::{c_char, c_void};

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
pub type fmi3Boolean = bool;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
pub type fmi3Clock = bool;

/// `fmi3Status`: the FMI 2.0 codes without `Pending` (the same values), so the core's
/// `Status` is returned as is; it never is `Pending` from an `fmi3*` function.
pub use crate::ffi::Status;

/// `fmi3DependencyKind` (an `int` enum).
pub type fmi3DependencyKind = std::os::raw::c_int;
/// `fmi3IntervalQualifier` (an `int` enum).
pub type fmi3IntervalQualifier = std::os::raw::c_int;

/// What `fmi3GetVersion` returns.
pub const fmi3Version: &CStr = c"3.0";

/// `fmi3LogMessageCallback`: unlike FMI 2.0's logger, no instance name and no printf format.
pub type fmi3LogMessageCallback = unsafe extern "C" fn(
    env: fmi3InstanceEnvironment,
    status: std::os::raw::c_int,
    category: fmi3String,
    message: fmi3String,
);

/// `fmi3IntermediateUpdateCallback` (never called: providesIntermediateUpdate="false").
pub type fmi3IntermediateUpdateCallback = unsafe extern "C" fn(
    env: fmi3InstanceEnvironment,
    intermediate_update_time: fmi3Float64,
    intermediate_variable_set_requested: fmi3Boolean,
    intermediate_variable_get_allowed: fmi3Boolean,
    intermediate_step_finished: fmi3Boolean,
    can_return_early: fmi3Boolean,
    early_return_requested: *mut fmi3Boolean,
    early_return_time: *mut fmi3Float64,
);

/// `fmi3ClockUpdateCallback` (Scheduled Execution, not supported).
pub type fmi3ClockUpdateCallback = unsafe extern "C" fn(env: fmi3InstanceEnvironment);
/// `fmi3LockPreemptionCallback` / `fmi3UnlockPreemptionCallback`.
pub type fmi3PreemptionCallback = unsafe extern "C" fn();
