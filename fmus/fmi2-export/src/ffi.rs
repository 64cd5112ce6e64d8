//! The C types of `fmi2TypesPlatform.h` / `fmi2FunctionTypes.h` (standard platform types),
//! from the project's FMI vocabulary crate: `fmi_standard::fmi2::ffi`. Re-exported here so
//! an FMU crate and `export_fmu!` name them through the export core.

pub use fmi_standard::fmi2::ffi::*;

/// `fmi2EventInfo` (`fmi2FunctionTypes.h`), filled by `fmi2NewDiscreteStates` (Model Exchange).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
#[allow(non_snake_case, non_camel_case_types)]
pub struct fmi2EventInfo {
    pub newDiscreteStatesNeeded: fmi2Boolean,
    pub terminateSimulation: fmi2Boolean,
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    pub nextEventTimeDefined: fmi2Boolean,
    pub nextEventTime: f64,
}
