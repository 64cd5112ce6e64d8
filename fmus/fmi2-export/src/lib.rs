//! The FMI 2.0 Co-Simulation and Model Exchange export core.
//!
//! A model is a struct with `#[derive(ModelVariables)]` and an `impl Model`; the FMU crate
//! then says `export_fmu!(TheModel);` and gets every `fmi2*` C function, the state machine,
//! argument checks, logging, panic barrier, FMU state, and a generated `modelDescription.xml`
//! (checked against the committed copy by a test the macro adds). A model whose variables
//! declare their states' derivatives (`derivative_of`, see `fmi2_export_derive`) exports
//! Model Exchange as well: `abi::me`, `instance/me.rs`, `<ModelExchange>` in `xml`.
//!
//! Layout: `variables` (the declaration), `model` (what a model implements), `checks`
//! (parameter checks, one message style), `ode_model`
//! (the core's integration of models that are ODEs), `instance` (state machine, safe), `abi`
//! (the unsafe C boundary), `xml`/`docs` (generated files), `metadata` (the generated files
//! handed to the packager by the built library), `package` (the committed copies), `fmi3`
//! (the FMI 3.0 Co-Simulation functions and modelDescription on the same instance).

pub mod abi;
/// Parameter checks with one message style (the `checks` crate, shared with the physics libraries).
pub use checks;
pub mod docs;
pub mod ffi;
pub mod fmi3;
pub mod instance;
mod logger;
pub mod metadata;
pub mod model;
pub mod ode_model;
pub mod package;
pub mod testing;
pub mod variables;
pub mod xml;

pub use fmi2_export_derive::ModelVariables;
/// The FMI vocabulary (C types, attributes, the standard's rules) the core is built on.
pub use fmi_standard;
pub use logger::LOG_CATEGORIES;
pub use model::{Context, DefaultExperiment, Model, StepOutcome};
pub use ode_model::{Integrator, OdeModel};
pub use variables::{
    continuous_states, Causality, ContinuousState, EnumType, Enumeration, Initial, ModelVariables,
    StartValue, VarType, Variability, VariableInfo,
};

/// Declare a Rust enum usable as an FMI Enumeration variable: `#[repr(i32)]`, the
/// discriminants are the FMI item values, each item has a description. It derives serde's
/// `Serialize` and `Deserialize` (it is part of the FMU state), so the crate depends on serde.
///
/// ```ignore
/// fmi2_export::enumeration! {
///     pub enum Surface: "Road surface" { DryTarmac = 1: "dry asphalt", Ice = 2: "ice" }
/// }
/// ```
#[macro_export]
macro_rules! enumeration {
    ($(#[$meta:meta])* $vis:vis enum $name:ident : $desc:literal {
        $($item:ident = $value:literal : $item_desc:literal),+ $(,)?
    }) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, ::serde::Serialize, ::serde::Deserialize)]
        #[repr(i32)]
        $vis enum $name { $($item = $value),+ }

        impl $crate::Enumeration for $name {
            const TYPE: &'static $crate::EnumType = &$crate::EnumType {
                name: stringify!($name),
                description: $desc,
                items: &[$((stringify!($item), $value, $item_desc)),+],
            };
            fn to_i32(self) -> i32 {
                self as i32
            }
            fn from_i32(value: i32) -> Option<Self> {
                match value {
                    $($value => Some($name::$item),)+
                    _ => None,
                }
            }
        }
    };
}

/// Export `$model` as an FMI 2.0 Co-Simulation FMU: the `fmi2*` symbols of the shared library
/// (and the `fmi3*` ones of its FMI 3.0 Co-Simulation FMU, see [`fmi3`]).
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        $crate::__export_fmi3!($model);
        mod __fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use super::*;
            use ::std::os::raw::{c_char, c_int};
            use $crate::abi;
            use $crate::ffi::*;
            type M = $model;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                abi::get_types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                abi::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                categories: *const fmi2String,
            ) -> Status {
                unsafe { abi::set_debug_logging::<M>(c, on, n, categories) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                fmu_type: c_int,
                guid: fmi2String,
                resources: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                unsafe {
                    abi::instantiate::<M>(
                        name, fmu_type, guid, resources, functions, visible, logging_on,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                unsafe { abi::free_instance::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tolerance_defined: fmi2Boolean,
                tolerance: f64,
                start: f64,
                stop_defined: fmi2Boolean,
                stop: f64,
            ) -> Status {
                unsafe {
                    abi::setup_experiment::<M>(
                        c,
                        tolerance_defined,
                        tolerance,
                        start,
                        stop_defined,
                        stop,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> Status {
                unsafe { abi::enter_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> Status {
                unsafe { abi::exit_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> Status {
                unsafe { abi::terminate::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> Status {
                unsafe { abi::reset::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut f64,
            ) -> Status {
                unsafe { abi::get_real::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Integer,
            ) -> Status {
                unsafe { abi::get_integer::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Boolean,
            ) -> Status {
                unsafe { abi::get_boolean::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2String,
            ) -> Status {
                unsafe { abi::get_string::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const f64,
            ) -> Status {
                unsafe { abi::set_real::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Integer,
            ) -> Status {
                unsafe { abi::set_integer::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Boolean,
            ) -> Status {
                unsafe { abi::set_boolean::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2String,
            ) -> Status {
                unsafe { abi::set_string::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> Status {
                unsafe { abi::get_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, s: fmi2FMUstate) -> Status {
                unsafe { abi::set_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> Status {
                unsafe { abi::free_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                s: fmi2FMUstate,
                size: *mut usize,
            ) -> Status {
                unsafe { abi::serialized_fmu_state_size::<M>(c, s, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
                bytes: *mut fmi2Byte,
                size: usize,
            ) -> Status {
                unsafe { abi::serialize_fmu_state::<M>(c, s, bytes, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                bytes: *const fmi2Byte,
                size: usize,
                s: *mut fmi2FMUstate,
            ) -> Status {
                unsafe { abi::deserialize_fmu_state::<M>(c, bytes, size, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _unknown: *const fmi2ValueReference,
                _n_unknown: usize,
                _known: *const fmi2ValueReference,
                _n_known: usize,
                _dv_known: *const f64,
                _dv_unknown: *mut f64,
            ) -> Status {
                unsafe { abi::get_directional_derivative::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _order: *const fmi2Integer,
                _value: *const f64,
            ) -> Status {
                unsafe { abi::set_real_input_derivatives::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _order: *const fmi2Integer,
                _value: *mut f64,
            ) -> Status {
                unsafe { abi::get_real_output_derivatives::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                current: f64,
                step: f64,
                no_set_prior: fmi2Boolean,
            ) -> Status {
                unsafe { abi::do_step::<M>(c, current, step, no_set_prior) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> Status {
                unsafe { abi::cancel_step::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                kind: c_int,
                v: *mut c_int,
            ) -> Status {
                unsafe { abi::get_status::<M>(c, kind, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                kind: c_int,
                v: *mut f64,
            ) -> Status {
                unsafe { abi::get_real_status::<M>(c, kind, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                kind: c_int,
                _v: *mut fmi2Integer,
            ) -> Status {
                unsafe { abi::get_integer_status::<M>(c, kind) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                kind: c_int,
                v: *mut fmi2Boolean,
            ) -> Status {
                unsafe { abi::get_boolean_status::<M>(c, kind, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                kind: c_int,
                _v: *mut fmi2String,
            ) -> Status {
                unsafe { abi::get_string_status::<M>(c, kind) }
            }

            /// For the packager (`fmus/fmu-package`), not for importers: see
            /// `fmi2_export::metadata`.
            #[no_mangle]
            pub unsafe extern "C" fn vdcosim_fmu_metadata(
                sink: $crate::metadata::Sink,
                ctx: *mut ::std::ffi::c_void,
            ) -> c_int {
                unsafe { $crate::metadata::export::<M>(sink, ctx) }
            }

            #[cfg(test)]
            #[test]
            fn model_description_is_committed() {
                let dir = ::std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
                if let Err(e) = $crate::package::check_committed::<M>(dir) {
                    panic!("{e}");
                }
            }
        }
        // Model Exchange (refused at fmi2Instantiate for a model without continuous states)
        $crate::__export_fmi2_model_exchange!($model);
    };
}
