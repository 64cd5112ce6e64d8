//! The C types of `fmi2TypesPlatform.h` and `fmi2FunctionTypes.h` (standard platform types,
//! `fmi2TypesPlatform` = `"default"`), for an FMU exporting the functions and a master
//! calling them.
//!
//! The function-pointer types (`fmi2DoStepTYPE`, ...) return the raw [`fmi2Status`], an `int`:
//! a master calling a foreign FMU must not assume the value is one of the six codes (a
//! Rust enum holding any other value is undefined behaviour), so it converts with
//! [`Status::from_raw`]. An FMU may declare its functions as returning [`Status`], which has
//! the same ABI (`#[repr(C)]`, the size of a C enum: `int`).

#![allow(non_camel_case_types, non_snake_case, non_upper_case_globals)]

use std::ffi::CStr;
use std::os::raw::{c_char, c_int, c_uint, c_void};
use strum::{Display, EnumIter, EnumString, IntoStaticStr};

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
pub type fmi2String = *const fmi2Char;
pub type fmi2Byte = c_char;

pub const fmi2True: fmi2Boolean = 1;
pub const fmi2False: fmi2Boolean = 0;

/// What `fmi2GetTypesPlatform` returns for the standard platform types.
pub const fmi2TypesPlatform: &CStr = c"default";
/// What `fmi2GetVersion` returns.
pub const fmi2Version: &CStr = c"2.0";

/// `fmi2Status` as the C functions pass it: an `int`, see [`Status`].
pub type fmi2Status = c_int;

/// `fmi2Status` (section 2.1.3). Ordered by severity; `Display` and `FromStr` use the C
/// names (`fmi2OK`, `fmi2Error`, ...), as messages about a call quote them.
#[repr(C)]
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    PartialOrd,
    Ord,
    Hash,
    Display,
    EnumString,
    IntoStaticStr,
    EnumIter,
)]
pub enum Status {
    #[strum(serialize = "fmi2OK")]
    Ok = 0,
    #[strum(serialize = "fmi2Warning")]
    Warning = 1,
    #[strum(serialize = "fmi2Discard")]
    Discard = 2,
    #[strum(serialize = "fmi2Error")]
    Error = 3,
    #[strum(serialize = "fmi2Fatal")]
    Fatal = 4,
    #[strum(serialize = "fmi2Pending")]
    Pending = 5,
}

impl Status {
    /// The status an FMU returned, `None` for a value outside the six codes.
    pub fn from_raw(raw: fmi2Status) -> Option<Status> {
        Some(match raw {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            4 => Status::Fatal,
            5 => Status::Pending,
            _ => return None,
        })
    }

    /// The C value.
    pub fn raw(self) -> fmi2Status {
        self as fmi2Status
    }

    /// The C name (`"fmi2Error"`).
    pub fn name(self) -> &'static str {
        self.into()
    }

    /// The name of a raw status as returned by an FMU, `"an unknown status"` for a value
    /// outside the six codes (for messages: `fmi2DoStep returned fmi2Error`).
    pub fn name_of_raw(raw: fmi2Status) -> &'static str {
        Status::from_raw(raw).map_or("an unknown status", Status::name)
    }
}

impl From<Status> for fmi2Status {
    fn from(s: Status) -> fmi2Status {
        s.raw()
    }
}

/// `fmi2Type` as the C functions pass it (the `fmuType` argument of `fmi2Instantiate`).
pub type fmi2Type = c_int;
pub const fmi2ModelExchange: fmi2Type = 0;
pub const fmi2CoSimulation: fmi2Type = 1;

/// `fmi2Type`: the interface an instance is created for.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Display, EnumString, IntoStaticStr, EnumIter)]
pub enum FmuType {
    #[strum(serialize = "fmi2ModelExchange")]
    ModelExchange = 0,
    #[strum(serialize = "fmi2CoSimulation")]
    CoSimulation = 1,
}

impl FmuType {
    /// `None` for a value that is not an `fmi2Type`.
    pub fn from_raw(raw: fmi2Type) -> Option<FmuType> {
        match raw {
            fmi2ModelExchange => Some(FmuType::ModelExchange),
            fmi2CoSimulation => Some(FmuType::CoSimulation),
            _ => None,
        }
    }

    pub fn raw(self) -> fmi2Type {
        self as fmi2Type
    }
}

/// `fmi2StatusKind` as the C functions pass it (`fmi2Get*Status`).
pub type fmi2StatusKind = c_int;
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
pub const fmi2PendingStatus: fmi2StatusKind = 1;
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
pub const fmi2Terminated: fmi2StatusKind = 3;

/// `fmi2StatusKind` (section 4.2.3): what an `fmi2Get*Status` call asks for.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Display, EnumString, IntoStaticStr, EnumIter)]
pub enum StatusKind {
    /// `fmi2GetStatus`: the status of an asynchronous `fmi2DoStep`.
    #[strum(serialize = "fmi2DoStepStatus")]
    DoStepStatus = 0,
    /// `fmi2GetStringStatus`: what a pending step is doing.
    #[strum(serialize = "fmi2PendingStatus")]
    PendingStatus = 1,
    /// `fmi2GetRealStatus`: the end time of the last successful step.
    #[strum(serialize = "fmi2LastSuccessfulTime")]
    LastSuccessfulTime = 2,
    /// `fmi2GetBooleanStatus`: whether the FMU ended the simulation.
    #[strum(serialize = "fmi2Terminated")]
    Terminated = 3,
}

impl StatusKind {
    /// `None` for a value that is not an `fmi2StatusKind`.
    pub fn from_raw(raw: fmi2StatusKind) -> Option<StatusKind> {
        Some(match raw {
            fmi2DoStepStatus => StatusKind::DoStepStatus,
            fmi2PendingStatus => StatusKind::PendingStatus,
            fmi2LastSuccessfulTime => StatusKind::LastSuccessfulTime,
            fmi2Terminated => StatusKind::Terminated,
            _ => return None,
        })
    }

    pub fn raw(self) -> fmi2StatusKind {
        self as fmi2StatusKind
    }
}

/// The logger callback: C-variadic (the message is a `printf` format). Rust can call and
/// pass such a function but not define one: a master supplies it from C.
pub type fmi2CallbackLogger = unsafe extern "C" fn(
    componentEnvironment: fmi2ComponentEnvironment,
    instanceName: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
    ...
);
pub type fmi2CallbackAllocateMemory = unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void;
pub type fmi2CallbackFreeMemory = unsafe extern "C" fn(obj: *mut c_void);
pub type fmi2StepFinished =
    unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status);

/// `fmi2CallbackFunctions` (section 2.1.5). Every pointer may be null in memory an FMU
/// receives (`None`); a master must give `logger`, `allocateMemory` and `freeMemory`.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct fmi2CallbackFunctions {
    pub logger: Option<fmi2CallbackLogger>,
    pub allocateMemory: Option<fmi2CallbackAllocateMemory>,
    pub freeMemory: Option<fmi2CallbackFreeMemory>,
    pub stepFinished: Option<fmi2StepFinished>,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

// The function types of the FMI 2.0 Co-Simulation API (fmi2FunctionTypes.h), common part.
pub type fmi2GetTypesPlatformTYPE = unsafe extern "C" fn() -> *const c_char;
pub type fmi2GetVersionTYPE = unsafe extern "C" fn() -> *const c_char;
pub type fmi2SetDebugLoggingTYPE = unsafe extern "C" fn(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status;
pub type fmi2InstantiateTYPE = unsafe extern "C" fn(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component;
pub type fmi2FreeInstanceTYPE = unsafe extern "C" fn(c: fmi2Component);
pub type fmi2SetupExperimentTYPE = unsafe extern "C" fn(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status;
pub type fmi2EnterInitializationModeTYPE = unsafe extern "C" fn(c: fmi2Component) -> fmi2Status;
pub type fmi2ExitInitializationModeTYPE = unsafe extern "C" fn(c: fmi2Component) -> fmi2Status;
pub type fmi2TerminateTYPE = unsafe extern "C" fn(c: fmi2Component) -> fmi2Status;
pub type fmi2ResetTYPE = unsafe extern "C" fn(c: fmi2Component) -> fmi2Status;

pub type fmi2GetRealTYPE = unsafe extern "C" fn(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status;
pub type fmi2GetIntegerTYPE = unsafe extern "C" fn(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status;
pub type fmi2GetBooleanTYPE = unsafe extern "C" fn(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status;
pub type fmi2GetStringTYPE = unsafe extern "C" fn(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status;
pub type fmi2SetRealTYPE = unsafe extern "C" fn(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status;
pub type fmi2SetIntegerTYPE = unsafe extern "C" fn(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status;
pub type fmi2SetBooleanTYPE = unsafe extern "C" fn(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status;
pub type fmi2SetStringTYPE = unsafe extern "C" fn(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status;

pub type fmi2GetFMUstateTYPE =
    unsafe extern "C" fn(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status;
pub type fmi2SetFMUstateTYPE =
    unsafe extern "C" fn(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status;
pub type fmi2FreeFMUstateTYPE =
    unsafe extern "C" fn(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status;
pub type fmi2SerializedFMUstateSizeTYPE =
    unsafe extern "C" fn(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize) -> fmi2Status;
pub type fmi2SerializeFMUstateTYPE = unsafe extern "C" fn(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status;
pub type fmi2DeSerializeFMUstateTYPE = unsafe extern "C" fn(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status;
pub type fmi2GetDirectionalDerivativeTYPE = unsafe extern "C" fn(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status;

// Co-Simulation only.
pub type fmi2SetRealInputDerivativesTYPE = unsafe extern "C" fn(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status;
pub type fmi2GetRealOutputDerivativesTYPE = unsafe extern "C" fn(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status;
pub type fmi2DoStepTYPE = unsafe extern "C" fn(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status;
pub type fmi2CancelStepTYPE = unsafe extern "C" fn(c: fmi2Component) -> fmi2Status;
pub type fmi2GetStatusTYPE =
    unsafe extern "C" fn(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status;
pub type fmi2GetRealStatusTYPE =
    unsafe extern "C" fn(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status;
pub type fmi2GetIntegerStatusTYPE = unsafe extern "C" fn(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status;
pub type fmi2GetBooleanStatusTYPE = unsafe extern "C" fn(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status;
pub type fmi2GetStringStatusTYPE =
    unsafe extern "C" fn(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2String) -> fmi2Status;

#[cfg(test)]
mod tests {
    use super::*;
    use strum::IntoEnumIterator;

    #[test]
    fn status_codes_and_names_are_fmi2s() {
        // fmi2FunctionTypes.h: typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error,
        // fmi2Fatal, fmi2Pending } fmi2Status;
        let names = [
            "fmi2OK",
            "fmi2Warning",
            "fmi2Discard",
            "fmi2Error",
            "fmi2Fatal",
            "fmi2Pending",
        ];
        let all: Vec<Status> = Status::iter().collect();
        assert_eq!(all.len(), names.len());
        for (code, (s, name)) in all.into_iter().zip(names).enumerate() {
            assert_eq!(s.raw(), code as c_int);
            assert_eq!(Status::from_raw(code as c_int), Some(s));
            assert_eq!(s.name(), name);
            assert_eq!(s.to_string(), name);
            assert_eq!(name.parse::<Status>(), Ok(s));
            assert_eq!(Status::name_of_raw(code as c_int), name);
        }
        assert_eq!(Status::from_raw(6), None);
        assert_eq!(Status::from_raw(-1), None);
        assert_eq!(Status::name_of_raw(17), "an unknown status");
        assert!(Status::Error > Status::Warning && Status::Fatal > Status::Error);
        assert_eq!(std::mem::size_of::<Status>(), std::mem::size_of::<c_int>());
    }

    #[test]
    fn type_and_status_kind_values() {
        assert_eq!(
            FmuType::from_raw(fmi2CoSimulation),
            Some(FmuType::CoSimulation)
        );
        assert_eq!(
            FmuType::from_raw(fmi2ModelExchange),
            Some(FmuType::ModelExchange)
        );
        assert_eq!(FmuType::from_raw(2), None);
        assert_eq!(FmuType::CoSimulation.to_string(), "fmi2CoSimulation");
        for (k, raw) in StatusKind::iter().zip(0..) {
            assert_eq!(k.raw(), raw);
            assert_eq!(StatusKind::from_raw(raw), Some(k));
        }
        assert_eq!(
            StatusKind::from_raw(fmi2Terminated),
            Some(StatusKind::Terminated)
        );
        assert_eq!(
            StatusKind::LastSuccessfulTime.to_string(),
            "fmi2LastSuccessfulTime"
        );
        assert_eq!(StatusKind::from_raw(4), None);
    }

    #[test]
    fn callback_struct_has_the_c_layout() {
        // five pointers, in the order of fmi2FunctionTypes.h
        let p = std::mem::size_of::<*mut c_void>();
        assert_eq!(std::mem::size_of::<fmi2CallbackFunctions>(), 5 * p);
        assert_eq!(std::mem::offset_of!(fmi2CallbackFunctions, logger), 0);
        assert_eq!(
            std::mem::offset_of!(fmi2CallbackFunctions, allocateMemory),
            p
        );
        assert_eq!(
            std::mem::offset_of!(fmi2CallbackFunctions, freeMemory),
            2 * p
        );
        assert_eq!(
            std::mem::offset_of!(fmi2CallbackFunctions, stepFinished),
            3 * p
        );
        assert_eq!(
            std::mem::offset_of!(fmi2CallbackFunctions, componentEnvironment),
            4 * p
        );
        assert_eq!(fmi2TypesPlatform.to_str(), Ok("default"));
        assert_eq!(fmi2Version.to_str(), Ok("2.0"));
    }
}
