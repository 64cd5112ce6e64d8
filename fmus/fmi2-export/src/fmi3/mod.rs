//! FMI 3.0 Co-Simulation and Model Exchange export of the same models: `abi` (the `fmi3*`
//! C functions on the shared state machine), `access` (the get/set functions), `me` (Model
//! Exchange, for the models that declare continuous states), `xml` (the FMI 3.0 modelDescription.xml), `names` (FMI 3.0 names
//! in the shared messages), `ffi` (the C types). `export_fmu!` exports the `fmi3*` symbols
//! next to the `fmi2*` ones (the names differ, so one library serves both versions); the
//! packager puts it into `<ModelIdentifier>.fmu` twice: FMI 2.0 and FMI 3.0.

pub mod abi;
pub mod access;
pub mod ffi;
pub mod me;
pub mod names;
pub mod xml;

/// The `fmi3*` symbols of `$model` (called by [`crate::export_fmu!`]).
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi3 {
    ($model:ty) => {
        mod __fmi3_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
            use super::*;
            use ::std::os::raw::c_char;
            use $crate::fmi3::abi::{self, reason};
            use $crate::fmi3::ffi::*;
            type M = $model;

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                abi::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                c: fmi3Instance,
                on: fmi3Boolean,
                n: usize,
                categories: *const fmi3String,
            ) -> Status {
                unsafe { abi::set_debug_logging::<M>(c, on, n, categories) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: fmi3String,
                token: fmi3String,
                resources: fmi3String,
                visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                event_mode_used: fmi3Boolean,
                early_return_allowed: fmi3Boolean,
                required: *const fmi3ValueReference,
                n_required: usize,
                env: fmi3InstanceEnvironment,
                log: Option<fmi3LogMessageCallback>,
                intermediate: Option<fmi3IntermediateUpdateCallback>,
            ) -> fmi3Instance {
                unsafe {
                    abi::instantiate_co_simulation::<M>(
                        name,
                        token,
                        resources,
                        visible,
                        logging_on,
                        event_mode_used,
                        early_return_allowed,
                        required,
                        n_required,
                        env,
                        log,
                        intermediate,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                name: fmi3String,
                token: fmi3String,
                resources: fmi3String,
                visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                log: Option<fmi3LogMessageCallback>,
            ) -> fmi3Instance {
                unsafe {
                    abi::instantiate_model_exchange::<M>(
                        name, token, resources, visible, logging_on, env, log,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                name: fmi3String,
                _token: fmi3String,
                _resources: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                log: Option<fmi3LogMessageCallback>,
                _clock_update: Option<fmi3ClockUpdateCallback>,
                _lock: Option<fmi3PreemptionCallback>,
                _unlock: Option<fmi3PreemptionCallback>,
            ) -> fmi3Instance {
                unsafe { abi::instantiate_scheduled_execution::<M>(name, env, log) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
                unsafe { abi::free_instance::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                c: fmi3Instance,
                tolerance_defined: fmi3Boolean,
                tolerance: f64,
                start: f64,
                stop_defined: fmi3Boolean,
                stop: f64,
            ) -> Status {
                unsafe {
                    abi::enter_initialization_mode::<M>(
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
            pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> Status {
                unsafe { abi::exit_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> Status {
                unsafe { abi::terminate::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> Status {
                unsafe { abi::reset::<M>(c) }
            }
            $crate::__fmi3_get_set!(M; fmi3GetFloat64(*mut f64) => get_float64);
            $crate::__fmi3_get_set!(M; fmi3SetFloat64(*const f64) => set_float64);
            $crate::__fmi3_get_set!(M; fmi3GetInt32(*mut i32) => get_int32);
            $crate::__fmi3_get_set!(M; fmi3SetInt32(*const i32) => set_int32);
            $crate::__fmi3_get_set!(M; fmi3GetInt64(*mut i64) => get_int64);
            $crate::__fmi3_get_set!(M; fmi3SetInt64(*const i64) => set_int64);
            $crate::__fmi3_get_set!(M; fmi3GetBoolean(*mut fmi3Boolean) => get_boolean);
            $crate::__fmi3_get_set!(M; fmi3SetBoolean(*const u8) => set_boolean);
            $crate::__fmi3_get_set!(M; fmi3GetString(*mut fmi3String) => get_string);
            $crate::__fmi3_get_set!(M; fmi3SetString(*const fmi3String) => set_string);

            // the types none of these FMUs has
            $crate::__fmi3_absent!(M; fmi3GetFloat32, "Float32", false; _v: *mut fmi3Float32, _n: usize);
            $crate::__fmi3_absent!(M; fmi3SetFloat32, "Float32", true; _v: *const fmi3Float32, _n: usize);
            $crate::__fmi3_absent!(M; fmi3GetInt8, "Int8", false; _v: *mut fmi3Int8, _n: usize);
            $crate::__fmi3_absent!(M; fmi3SetInt8, "Int8", true; _v: *const fmi3Int8, _n: usize);
            $crate::__fmi3_absent!(M; fmi3GetUInt8, "UInt8", false; _v: *mut fmi3UInt8, _n: usize);
            $crate::__fmi3_absent!(M; fmi3SetUInt8, "UInt8", true; _v: *const fmi3UInt8, _n: usize);
            $crate::__fmi3_absent!(M; fmi3GetInt16, "Int16", false; _v: *mut fmi3Int16, _n: usize);
            $crate::__fmi3_absent!(M; fmi3SetInt16, "Int16", true; _v: *const fmi3Int16, _n: usize);
            $crate::__fmi3_absent!(M; fmi3GetUInt16, "UInt16", false; _v: *mut fmi3UInt16, _n: usize);
            $crate::__fmi3_absent!(M; fmi3SetUInt16, "UInt16", true; _v: *const fmi3UInt16, _n: usize);
            $crate::__fmi3_absent!(M; fmi3GetUInt32, "UInt32", false; _v: *mut fmi3UInt32, _n: usize);
            $crate::__fmi3_absent!(M; fmi3SetUInt32, "UInt32", true; _v: *const fmi3UInt32, _n: usize);
            $crate::__fmi3_absent!(M; fmi3GetUInt64, "UInt64", false; _v: *mut fmi3UInt64, _n: usize);
            $crate::__fmi3_absent!(M; fmi3SetUInt64, "UInt64", true; _v: *const fmi3UInt64, _n: usize);
            $crate::__fmi3_absent!(M; fmi3GetBinary, "Binary", false;
                _sizes: *mut usize, _v: *mut fmi3Binary, _n: usize);
            $crate::__fmi3_absent!(M; fmi3SetBinary, "Binary", true;
                _sizes: *const usize, _v: *const fmi3Binary, _n: usize);

            // the features these FMUs do not have
            $crate::__fmi3_unsupported!(M; fmi3GetClock(
                _vr: *const fmi3ValueReference, _n_vr: usize, _v: *mut fmi3Clock) => CLOCKS);
            $crate::__fmi3_unsupported!(M; fmi3SetClock(
                _vr: *const fmi3ValueReference, _n_vr: usize, _v: *const fmi3Clock) => CLOCKS);
            $crate::__fmi3_unsupported!(M; fmi3GetIntervalDecimal(
                _vr: *const fmi3ValueReference, _n_vr: usize, _intervals: *mut f64,
                _qualifiers: *mut fmi3IntervalQualifier) => CLOCKS);
            $crate::__fmi3_unsupported!(M; fmi3GetIntervalFraction(
                _vr: *const fmi3ValueReference, _n_vr: usize, _counters: *mut u64,
                _resolutions: *mut u64, _qualifiers: *mut fmi3IntervalQualifier) => CLOCKS);
            $crate::__fmi3_unsupported!(M; fmi3GetShiftDecimal(
                _vr: *const fmi3ValueReference, _n_vr: usize, _shifts: *mut f64) => CLOCKS);
            $crate::__fmi3_unsupported!(M; fmi3GetShiftFraction(
                _vr: *const fmi3ValueReference, _n_vr: usize, _counters: *mut u64,
                _resolutions: *mut u64) => CLOCKS);
            $crate::__fmi3_unsupported!(M; fmi3SetIntervalDecimal(
                _vr: *const fmi3ValueReference, _n_vr: usize, _intervals: *const f64) => CLOCKS);
            $crate::__fmi3_unsupported!(M; fmi3SetIntervalFraction(
                _vr: *const fmi3ValueReference, _n_vr: usize, _counters: *const u64,
                _resolutions: *const u64) => CLOCKS);
            $crate::__fmi3_unsupported!(M; fmi3SetShiftDecimal(
                _vr: *const fmi3ValueReference, _n_vr: usize, _shifts: *const f64) => CLOCKS);
            $crate::__fmi3_unsupported!(M; fmi3SetShiftFraction(
                _vr: *const fmi3ValueReference, _n_vr: usize, _counters: *const u64,
                _resolutions: *const u64) => CLOCKS);
            $crate::__fmi3_unsupported!(M; fmi3GetNumberOfVariableDependencies(
                _vr: fmi3ValueReference, _n: *mut usize) => DEPENDENCIES);
            $crate::__fmi3_unsupported!(M; fmi3GetVariableDependencies(
                _dependent: fmi3ValueReference, _element_indices_of_dependent: *mut usize,
                _independents: *mut fmi3ValueReference,
                _element_indices_of_independents: *mut usize, _kinds: *mut fmi3DependencyKind,
                _n: usize) => DEPENDENCIES);
            $crate::__fmi3_unsupported!(M; fmi3GetDirectionalDerivative(
                _unknowns: *const fmi3ValueReference, _n_unknowns: usize,
                _knowns: *const fmi3ValueReference, _n_knowns: usize, _seed: *const f64,
                _n_seed: usize, _sensitivity: *mut f64, _n_sensitivity: usize) => DIRECTIONAL);
            $crate::__fmi3_unsupported!(M; fmi3GetAdjointDerivative(
                _unknowns: *const fmi3ValueReference, _n_unknowns: usize,
                _knowns: *const fmi3ValueReference, _n_knowns: usize, _seed: *const f64,
                _n_seed: usize, _sensitivity: *mut f64, _n_sensitivity: usize) => ADJOINT);
            $crate::__fmi3_unsupported!(M; fmi3GetOutputDerivatives(
                _vr: *const fmi3ValueReference, _n_vr: usize, _orders: *const i32,
                _values: *mut f64, _n_values: usize) => OUTPUT_DERIVATIVES);
            $crate::__fmi3_unsupported!(M; fmi3EnterStepMode() => EVENT_MODE);
            $crate::__fmi3_unsupported!(M; fmi3EvaluateDiscreteStates() => EVENT_MODE);
            $crate::__fmi3_unsupported!(M; fmi3EnterConfigurationMode() => CONFIGURATION);
            $crate::__fmi3_unsupported!(M; fmi3ExitConfigurationMode() => CONFIGURATION);
            $crate::__fmi3_unsupported!(M; fmi3ActivateModelPartition(
                _clock: fmi3ValueReference, _time: f64) => SCHEDULED);

            // Model Exchange (refused at instantiation for a model without continuous states)
            $crate::__export_fmi3_model_exchange!(M);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(
                c: fmi3Instance,
                s: *mut fmi3FMUState,
            ) -> Status {
                unsafe { abi::get_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(c: fmi3Instance, s: fmi3FMUState) -> Status {
                unsafe { abi::set_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(
                c: fmi3Instance,
                s: *mut fmi3FMUState,
            ) -> Status {
                unsafe { abi::free_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                c: fmi3Instance,
                s: fmi3FMUState,
                size: *mut usize,
            ) -> Status {
                unsafe { abi::serialized_fmu_state_size::<M>(c, s, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                c: fmi3Instance,
                s: fmi3FMUState,
                bytes: *mut fmi3Byte,
                size: usize,
            ) -> Status {
                unsafe { abi::serialize_fmu_state::<M>(c, s, bytes, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                c: fmi3Instance,
                bytes: *const fmi3Byte,
                size: usize,
                s: *mut fmi3FMUState,
            ) -> Status {
                unsafe { abi::deserialize_fmu_state::<M>(c, bytes, size, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                c: fmi3Instance,
                current: f64,
                step: f64,
                no_set_prior: fmi3Boolean,
                event_handling_needed: *mut fmi3Boolean,
                terminate_simulation: *mut fmi3Boolean,
                early_return: *mut fmi3Boolean,
                last_successful_time: *mut f64,
            ) -> Status {
                unsafe {
                    abi::do_step::<M>(
                        c,
                        current,
                        step,
                        no_set_prior,
                        event_handling_needed,
                        terminate_simulation,
                        early_return,
                        last_successful_time,
                    )
                }
            }
            #[cfg(test)]
            #[test]
            fn fmi3_model_description_is_committed() {
                let dir = ::std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
                if let Err(e) = $crate::package::check_committed_fmi3::<M>(dir) {
                    panic!("{e}");
                }
            }
        }
    };
}

/// `fmi3Get<Type>`/`fmi3Set<Type>` of `$m` calling `fmi3::access::$f`.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_get_set {
    ($m:ty; $name:ident($values:ty) => $f:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: $crate::fmi3::ffi::fmi3Instance,
            vr: *const $crate::fmi3::ffi::fmi3ValueReference,
            n_vr: usize,
            values: $values,
            n_values: usize,
        ) -> $crate::fmi3::ffi::Status {
            unsafe { $crate::fmi3::access::$f::<$m>(c, vr, n_vr, values, n_values) }
        }
    };
}

/// `fmi3Get<Type>`/`fmi3Set<Type>` of a type `$m` has no variable of: refused, naming the
/// type of the value reference asked for.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_absent {
    ($m:ty; $name:ident, $type_name:literal, $set:literal; $($arg:ident: $t:ty),*) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: $crate::fmi3::ffi::fmi3Instance,
            vr: *const $crate::fmi3::ffi::fmi3ValueReference,
            n_vr: usize,
            $($arg: $t),*
        ) -> $crate::fmi3::ffi::Status {
            unsafe {
                $crate::fmi3::access::access_absent_type::<$m>(
                    c,
                    stringify!($name),
                    $type_name,
                    $set,
                    vr,
                    n_vr,
                )
            }
        }
    };
}

/// An `fmi3*` function of a feature `$m` does not have: `fmi3Error` with `reason::$reason`.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_unsupported {
    ($m:ty; $name:ident($($arg:ident: $t:ty),*) => $reason:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: $crate::fmi3::ffi::fmi3Instance,
            $($arg: $t),*
        ) -> $crate::fmi3::ffi::Status {
            unsafe {
                $crate::fmi3::abi::unsupported::<$m>(
                    c,
                    stringify!($name),
                    $crate::fmi3::abi::reason::$reason,
                )
            }
        }
    };
}
