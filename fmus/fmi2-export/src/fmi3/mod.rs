//! FMI 3.0 Co-Simulation export of the same models: `abi` (the `fmi3*` C functions on the
//! shared state machine), `xml` (the FMI 3.0 modelDescription.xml), `names` (FMI 3.0 names
//! in the shared messages), `ffi` (the C types). `export_fmu!` exports the `fmi3*` symbols
//! next to the `fmi2*` ones (the names differ, so one library serves both versions); the
//! packager puts it into `<ModelIdentifier>.fmu` twice: FMI 2.0 and FMI 3.0.

pub mod abi;
pub mod ffi;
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
                _token: fmi3String,
                _resources: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                log: Option<fmi3LogMessageCallback>,
            ) -> fmi3Instance {
                unsafe {
                    abi::instantiate_other::<M>("fmi3InstantiateModelExchange", name, env, log)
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
                unsafe {
                    abi::instantiate_other::<M>("fmi3InstantiateScheduledExecution", name, env, log)
                }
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
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                values: *mut f64,
                n_values: usize,
            ) -> Status {
                unsafe { abi::get_float64::<M>(c, vr, n_vr, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                values: *const f64,
                n_values: usize,
            ) -> Status {
                unsafe { abi::set_float64::<M>(c, vr, n_vr, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                values: *mut i32,
                n_values: usize,
            ) -> Status {
                unsafe { abi::get_int32::<M>(c, vr, n_vr, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                values: *const i32,
                n_values: usize,
            ) -> Status {
                unsafe { abi::set_int32::<M>(c, vr, n_vr, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                values: *mut i64,
                n_values: usize,
            ) -> Status {
                unsafe { abi::get_int64::<M>(c, vr, n_vr, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                values: *const i64,
                n_values: usize,
            ) -> Status {
                unsafe { abi::set_int64::<M>(c, vr, n_vr, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBoolean(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                values: *mut fmi3Boolean,
                n_values: usize,
            ) -> Status {
                unsafe { abi::get_boolean::<M>(c, vr, n_vr, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBoolean(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                values: *const u8,
                n_values: usize,
            ) -> Status {
                unsafe { abi::set_boolean::<M>(c, vr, n_vr, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetString(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                values: *mut fmi3String,
                n_values: usize,
            ) -> Status {
                unsafe { abi::get_string::<M>(c, vr, n_vr, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetString(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                values: *const fmi3String,
                n_values: usize,
            ) -> Status {
                unsafe { abi::set_string::<M>(c, vr, n_vr, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                _values: *mut fmi3Float32,
                _n_values: usize,
            ) -> Status {
                unsafe {
                    abi::access_absent_type::<M>(c, "fmi3GetFloat32", "Float32", false, vr, n_vr)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                _values: *const fmi3Float32,
                _n_values: usize,
            ) -> Status {
                unsafe {
                    abi::access_absent_type::<M>(c, "fmi3SetFloat32", "Float32", true, vr, n_vr)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt8(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                _values: *mut fmi3Int8,
                _n_values: usize,
            ) -> Status {
                unsafe { abi::access_absent_type::<M>(c, "fmi3GetInt8", "Int8", false, vr, n_vr) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt8(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                _values: *const fmi3Int8,
                _n_values: usize,
            ) -> Status {
                unsafe { abi::access_absent_type::<M>(c, "fmi3SetInt8", "Int8", true, vr, n_vr) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt8(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                _values: *mut fmi3UInt8,
                _n_values: usize,
            ) -> Status {
                unsafe { abi::access_absent_type::<M>(c, "fmi3GetUInt8", "UInt8", false, vr, n_vr) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt8(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                _values: *const fmi3UInt8,
                _n_values: usize,
            ) -> Status {
                unsafe { abi::access_absent_type::<M>(c, "fmi3SetUInt8", "UInt8", true, vr, n_vr) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt16(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                _values: *mut fmi3Int16,
                _n_values: usize,
            ) -> Status {
                unsafe { abi::access_absent_type::<M>(c, "fmi3GetInt16", "Int16", false, vr, n_vr) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt16(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                _values: *const fmi3Int16,
                _n_values: usize,
            ) -> Status {
                unsafe { abi::access_absent_type::<M>(c, "fmi3SetInt16", "Int16", true, vr, n_vr) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt16(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                _values: *mut fmi3UInt16,
                _n_values: usize,
            ) -> Status {
                unsafe {
                    abi::access_absent_type::<M>(c, "fmi3GetUInt16", "UInt16", false, vr, n_vr)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt16(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                _values: *const fmi3UInt16,
                _n_values: usize,
            ) -> Status {
                unsafe {
                    abi::access_absent_type::<M>(c, "fmi3SetUInt16", "UInt16", true, vr, n_vr)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                _values: *mut fmi3UInt32,
                _n_values: usize,
            ) -> Status {
                unsafe {
                    abi::access_absent_type::<M>(c, "fmi3GetUInt32", "UInt32", false, vr, n_vr)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                _values: *const fmi3UInt32,
                _n_values: usize,
            ) -> Status {
                unsafe {
                    abi::access_absent_type::<M>(c, "fmi3SetUInt32", "UInt32", true, vr, n_vr)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                _values: *mut fmi3UInt64,
                _n_values: usize,
            ) -> Status {
                unsafe {
                    abi::access_absent_type::<M>(c, "fmi3GetUInt64", "UInt64", false, vr, n_vr)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                _values: *const fmi3UInt64,
                _n_values: usize,
            ) -> Status {
                unsafe {
                    abi::access_absent_type::<M>(c, "fmi3SetUInt64", "UInt64", true, vr, n_vr)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                _sizes: *mut usize,
                _values: *mut fmi3Binary,
                _n_values: usize,
            ) -> Status {
                unsafe {
                    abi::access_absent_type::<M>(c, "fmi3GetBinary", "Binary", false, vr, n_vr)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                _sizes: *const usize,
                _values: *const fmi3Binary,
                _n_values: usize,
            ) -> Status {
                unsafe {
                    abi::access_absent_type::<M>(c, "fmi3SetBinary", "Binary", true, vr, n_vr)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n_vr: usize,
                _values: *mut fmi3Clock,
            ) -> Status {
                unsafe { abi::unsupported::<M>(c, "fmi3GetClock", reason::CLOCKS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n_vr: usize,
                _values: *const fmi3Clock,
            ) -> Status {
                unsafe { abi::unsupported::<M>(c, "fmi3SetClock", reason::CLOCKS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                c: fmi3Instance,
                _vr: fmi3ValueReference,
                _n: *mut usize,
            ) -> Status {
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3GetNumberOfVariableDependencies",
                        reason::DEPENDENCIES,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                c: fmi3Instance,
                _dependent: fmi3ValueReference,
                _element_indices_of_dependent: *mut usize,
                _independents: *mut fmi3ValueReference,
                _element_indices_of_independents: *mut usize,
                _kinds: *mut fmi3DependencyKind,
                _n: usize,
            ) -> Status {
                unsafe {
                    abi::unsupported::<M>(c, "fmi3GetVariableDependencies", reason::DEPENDENCIES)
                }
            }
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
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                c: fmi3Instance,
                _unknowns: *const fmi3ValueReference,
                _n_unknowns: usize,
                _knowns: *const fmi3ValueReference,
                _n_knowns: usize,
                _seed: *const f64,
                _n_seed: usize,
                _sensitivity: *mut f64,
                _n_sensitivity: usize,
            ) -> Status {
                unsafe {
                    abi::unsupported::<M>(c, "fmi3GetDirectionalDerivative", reason::DIRECTIONAL)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
                c: fmi3Instance,
                _unknowns: *const fmi3ValueReference,
                _n_unknowns: usize,
                _knowns: *const fmi3ValueReference,
                _n_knowns: usize,
                _seed: *const f64,
                _n_seed: usize,
                _sensitivity: *mut f64,
                _n_sensitivity: usize,
            ) -> Status {
                unsafe { abi::unsupported::<M>(c, "fmi3GetAdjointDerivative", reason::ADJOINT) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterEventMode(c: fmi3Instance) -> Status {
                unsafe { abi::unsupported::<M>(c, "fmi3EnterEventMode", reason::EVENT_MODE) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterStepMode(c: fmi3Instance) -> Status {
                unsafe { abi::unsupported::<M>(c, "fmi3EnterStepMode", reason::EVENT_MODE) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> Status {
                unsafe {
                    abi::unsupported::<M>(c, "fmi3EvaluateDiscreteStates", reason::EVENT_MODE)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: fmi3Instance) -> Status {
                unsafe {
                    abi::unsupported::<M>(c, "fmi3EnterConfigurationMode", reason::CONFIGURATION)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: fmi3Instance) -> Status {
                unsafe {
                    abi::unsupported::<M>(c, "fmi3ExitConfigurationMode", reason::CONFIGURATION)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: fmi3Instance) -> Status {
                unsafe {
                    abi::unsupported::<M>(c, "fmi3EnterContinuousTimeMode", reason::MODEL_EXCHANGE)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n_vr: usize,
                _intervals: *mut f64,
                _qualifiers: *mut fmi3IntervalQualifier,
            ) -> Status {
                unsafe { abi::unsupported::<M>(c, "fmi3GetIntervalDecimal", reason::CLOCKS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n_vr: usize,
                _counters: *mut u64,
                _resolutions: *mut u64,
                _qualifiers: *mut fmi3IntervalQualifier,
            ) -> Status {
                unsafe { abi::unsupported::<M>(c, "fmi3GetIntervalFraction", reason::CLOCKS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n_vr: usize,
                _shifts: *mut f64,
            ) -> Status {
                unsafe { abi::unsupported::<M>(c, "fmi3GetShiftDecimal", reason::CLOCKS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n_vr: usize,
                _counters: *mut u64,
                _resolutions: *mut u64,
            ) -> Status {
                unsafe { abi::unsupported::<M>(c, "fmi3GetShiftFraction", reason::CLOCKS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n_vr: usize,
                _intervals: *const f64,
            ) -> Status {
                unsafe { abi::unsupported::<M>(c, "fmi3SetIntervalDecimal", reason::CLOCKS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n_vr: usize,
                _counters: *const u64,
                _resolutions: *const u64,
            ) -> Status {
                unsafe { abi::unsupported::<M>(c, "fmi3SetIntervalFraction", reason::CLOCKS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n_vr: usize,
                _shifts: *const f64,
            ) -> Status {
                unsafe { abi::unsupported::<M>(c, "fmi3SetShiftDecimal", reason::CLOCKS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n_vr: usize,
                _counters: *const u64,
                _resolutions: *const u64,
            ) -> Status {
                unsafe { abi::unsupported::<M>(c, "fmi3SetShiftFraction", reason::CLOCKS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                c: fmi3Instance,
                _discrete_states_need_update: *mut fmi3Boolean,
                _terminate_simulation: *mut fmi3Boolean,
                _nominals_changed: *mut fmi3Boolean,
                _values_changed: *mut fmi3Boolean,
                _next_event_time_defined: *mut fmi3Boolean,
                _next_event_time: *mut f64,
            ) -> Status {
                unsafe { abi::unsupported::<M>(c, "fmi3UpdateDiscreteStates", reason::EVENT_MODE) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                c: fmi3Instance,
                _no_set_prior: fmi3Boolean,
                _enter_event_mode: *mut fmi3Boolean,
                _terminate_simulation: *mut fmi3Boolean,
            ) -> Status {
                unsafe {
                    abi::unsupported::<M>(c, "fmi3CompletedIntegratorStep", reason::MODEL_EXCHANGE)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetTime(c: fmi3Instance, _time: f64) -> Status {
                unsafe { abi::unsupported::<M>(c, "fmi3SetTime", reason::MODEL_EXCHANGE) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                c: fmi3Instance,
                _values: *const f64,
                _n: usize,
            ) -> Status {
                unsafe {
                    abi::unsupported::<M>(c, "fmi3SetContinuousStates", reason::MODEL_EXCHANGE)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
                c: fmi3Instance,
                _values: *mut f64,
                _n: usize,
            ) -> Status {
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3GetContinuousStateDerivatives",
                        reason::MODEL_EXCHANGE,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetEventIndicators(
                c: fmi3Instance,
                _values: *mut f64,
                _n: usize,
            ) -> Status {
                unsafe {
                    abi::unsupported::<M>(c, "fmi3GetEventIndicators", reason::MODEL_EXCHANGE)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStates(
                c: fmi3Instance,
                _values: *mut f64,
                _n: usize,
            ) -> Status {
                unsafe {
                    abi::unsupported::<M>(c, "fmi3GetContinuousStates", reason::MODEL_EXCHANGE)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
                c: fmi3Instance,
                _values: *mut f64,
                _n: usize,
            ) -> Status {
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3GetNominalsOfContinuousStates",
                        reason::MODEL_EXCHANGE,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
                c: fmi3Instance,
                _n: *mut usize,
            ) -> Status {
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3GetNumberOfEventIndicators",
                        reason::MODEL_EXCHANGE,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
                c: fmi3Instance,
                _n: *mut usize,
            ) -> Status {
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3GetNumberOfContinuousStates",
                        reason::MODEL_EXCHANGE,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _n_vr: usize,
                _orders: *const i32,
                _values: *mut f64,
                _n_values: usize,
            ) -> Status {
                unsafe {
                    abi::unsupported::<M>(c, "fmi3GetOutputDerivatives", reason::OUTPUT_DERIVATIVES)
                }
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
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(
                c: fmi3Instance,
                _clock: fmi3ValueReference,
                _time: f64,
            ) -> Status {
                unsafe { abi::unsupported::<M>(c, "fmi3ActivateModelPartition", reason::SCHEDULED) }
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
