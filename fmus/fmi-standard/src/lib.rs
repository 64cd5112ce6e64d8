//! The FMI vocabulary of vdcosim: what the standard defines, once, for both sides.
//!
//! The export core (`fmi2-export`) and the master (`cosim`) both speak FMI; the types and
//! rules of the standard live here so that neither writes them again:
//!
//! - [`fmi2::ffi`]: the C types of `fmi2TypesPlatform.h` / `fmi2FunctionTypes.h`: the
//!   status codes ([`fmi2::Status`], with their names such as `fmi2Error`), the typedefs,
//!   `fmi2CallbackFunctions` and the function-pointer types of the Co-Simulation API;
//! - the variable attributes ([`fmi2::Causality`], [`fmi2::Variability`],
//!   [`fmi2::Initial`], [`fmi2::ScalarType`]), parsed from and displayed as their
//!   `modelDescription.xml` spelling;
//! - [`fmi2::rules`]: the standard's tables as pure functions: the default `initial`, the
//!   legal combinations, which variables may be set in which state, the default
//!   dependencies of the model structure.
//!
//! One module per FMI version: `fmi2` now, `fmi3` beside it when FMI 3.0 comes.
//!
//! ```
//! use fmi_standard::fmi2::{rules, Causality, Initial, Phase, Status, Variability};
//!
//! // reading a ScalarVariable's attributes
//! let causality: Causality = "calculatedParameter".parse().unwrap();
//! let variability = Variability::default(); // attribute absent: continuous
//! assert!(rules::check_combination(causality, variability).is_err());
//!
//! let initial = rules::effective_initial(Causality::Parameter, Variability::Tunable, None);
//! assert_eq!(initial, Some(Initial::Exact));
//! assert!(rules::may_set(Phase::StepMode, Causality::Parameter, Variability::Tunable, initial));
//!
//! // a status returned by an FMU, for a message
//! assert_eq!(Status::name_of_raw(3), "fmi2Error");
//! assert_eq!(Status::from_raw(2), Some(Status::Discard));
//! ```

pub mod fmi2;
