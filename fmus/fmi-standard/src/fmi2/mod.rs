//! FMI 2.0 (Co-Simulation; Model Exchange types join here when it is supported).
//!
//! Section numbers in the documentation refer to the FMI 2.0.4 specification.

mod attributes;
pub mod ffi;
pub mod rules;

pub use attributes::{Causality, Initial, ScalarType, Variability};
pub use ffi::{FmuType, Status, StatusKind};
pub use rules::{Phase, StartRule, Violation};

/// The error of parsing an attribute value (`"parameter".parse::<Causality>()`): the
/// string is none of the spellings the standard allows.
pub use strum::ParseError;
