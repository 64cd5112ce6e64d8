//! The C types of `fmi2TypesPlatform.h` / `fmi2FunctionTypes.h` (standard platform types),
//! from the project's FMI vocabulary crate: `fmi_standard::fmi2::ffi`. Re-exported here so
//! an FMU crate and `export_fmu!` name them through the export core.

pub use fmi_standard::fmi2::ffi::*;
