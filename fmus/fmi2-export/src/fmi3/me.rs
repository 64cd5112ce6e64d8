//! The FMI 3.0 Model Exchange C functions, for the models whose variables declare their
//! states' derivatives (`derivative_of`), on the FMI 2.0 Model Exchange part of the shared
//! instance (`instance/me.rs`): the same modes, masks and argument checks, under the FMI 3.0
//! names. Where the FMI 2.0 C function has the FMI 3.0 signature it does the work
//! (`crate::abi::me`); the others differ only in their out-parameters (C `bool`s, one pointer
//! each in place of `fmi2EventInfo`).
//!
//! FMI 3.0 Model Exchange has no event indicators here and no time events: the event-mode
//! iteration ends at once (`fmi3UpdateDiscreteStates`), and an instance made with
//! `fmi3InstantiateCoSimulation` refuses every Model Exchange function.

#![allow(clippy::missing_safety_doc)]

use super::abi::{reason, with_instance};
use super::ffi::*;
use crate::abi::me as fmi2_me;
use crate::model::Model;

/// `fmi3EnterEventMode`: for a Co-Simulation instance the refusal names the missing event
/// mode (`hasEventMode="false"`).
pub unsafe fn enter_event_mode<M: Model>(c: fmi3Instance) -> Status {
    const F: &str = "fmi3EnterEventMode";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if inst.is_model_exchange() {
                inst.enter_event_mode()
            } else {
                inst.refuse(F, reason::EVENT_MODE)
            }
        })
    }
}

/// `fmi3UpdateDiscreteStates` (FMI 2.0's `fmi2NewDiscreteStates`): no discrete states, no
/// time events.
pub unsafe fn update_discrete_states<M: Model>(
    c: fmi3Instance,
    discrete_states_need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_changed: *mut fmi3Boolean,
    values_changed: *mut fmi3Boolean,
    next_event_time_defined: *mut fmi3Boolean,
    next_event_time: *mut f64,
) -> Status {
    const F: &str = "fmi3UpdateDiscreteStates";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if !inst.is_model_exchange() {
                return inst.refuse(F, reason::EVENT_MODE);
            }
            if discrete_states_need_update.is_null()
                || terminate_simulation.is_null()
                || nominals_changed.is_null()
                || values_changed.is_null()
                || next_event_time_defined.is_null()
                || next_event_time.is_null()
            {
                return inst.refuse(
                    F,
                    "discreteStatesNeedUpdate, terminateSimulation, nominalsOfContinuousStatesChanged, valuesOfContinuousStatesChanged, nextEventTimeDefined or nextEventTime is NULL",
                );
            }
            match inst.new_discrete_states() {
                Ok(e) => {
                    // SAFETY: all non-null, the importer's out-parameters (FMI contract).
                    *discrete_states_need_update = e.new_discrete_states_needed;
                    *terminate_simulation = e.terminate_simulation;
                    *nominals_changed = e.nominals_of_continuous_states_changed;
                    *values_changed = e.values_of_continuous_states_changed;
                    *next_event_time_defined = e.next_event_time.is_some();
                    *next_event_time = e.next_event_time.unwrap_or(0.0);
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }
}

pub unsafe fn enter_continuous_time_mode<M: Model>(c: fmi3Instance) -> Status {
    unsafe { fmi2_me::enter_continuous_time_mode::<M>(c) }
}

/// `fmi3CompletedIntegratorStep`: FMI 2.0's, writing C `bool`s. Never an event, the
/// terminate flag when the model ended.
pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi3Instance,
    no_set_fmu_state_prior: fmi3Boolean,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> Status {
    unsafe {
        fmi2_me::completed_integrator_step::<M, bool>(
            c,
            no_set_fmu_state_prior as _,
            enter_event_mode,
            terminate_simulation,
        )
    }
}

pub unsafe fn set_time<M: Model>(c: fmi3Instance, time: f64) -> Status {
    unsafe { fmi2_me::set_time::<M>(c, time) }
}

/// `fmi3GetNumberOfContinuousStates` (`events = false`) / `fmi3GetNumberOfEventIndicators`
/// (none): what FMI 2.0 has in the description (`numberOfEventIndicators`, `<Derivatives>`).
pub unsafe fn get_number_of<M: Model>(
    c: fmi3Instance,
    function: &'static str,
    events: bool,
    n: *mut usize,
) -> Status {
    unsafe {
        with_instance::<M>(c, function, |inst| {
            if let Err(s) = inst.check_model_exchange(function) {
                return s;
            }
            if n.is_null() {
                return inst.refuse(function, "the size pointer is NULL");
            }
            // SAFETY: non-null, the importer's size_t.
            *n = if events { 0 } else { inst.number_of_states() };
            Status::Ok
        })
    }
}

/// The Model Exchange `fmi3*` symbols of `$model` (called by [`crate::__export_fmi3!`]).
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi3_model_exchange {
    ($m:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn fmi3EnterEventMode(c: fmi3Instance) -> Status {
            unsafe { $crate::fmi3::me::enter_event_mode::<$m>(c) }
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
            c: fmi3Instance,
            discrete_states_need_update: *mut fmi3Boolean,
            terminate_simulation: *mut fmi3Boolean,
            nominals_changed: *mut fmi3Boolean,
            values_changed: *mut fmi3Boolean,
            next_event_time_defined: *mut fmi3Boolean,
            next_event_time: *mut f64,
        ) -> Status {
            unsafe {
                $crate::fmi3::me::update_discrete_states::<$m>(
                    c,
                    discrete_states_need_update,
                    terminate_simulation,
                    nominals_changed,
                    values_changed,
                    next_event_time_defined,
                    next_event_time,
                )
            }
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: fmi3Instance) -> Status {
            unsafe { $crate::fmi3::me::enter_continuous_time_mode::<$m>(c) }
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
            c: fmi3Instance,
            no_set_prior: fmi3Boolean,
            enter_event_mode: *mut fmi3Boolean,
            terminate_simulation: *mut fmi3Boolean,
        ) -> Status {
            unsafe {
                $crate::fmi3::me::completed_integrator_step::<$m>(
                    c,
                    no_set_prior,
                    enter_event_mode,
                    terminate_simulation,
                )
            }
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetTime(c: fmi3Instance, time: f64) -> Status {
            unsafe { $crate::fmi3::me::set_time::<$m>(c, time) }
        }
        // FMI 2.0's functions of the same signature (pointer, length) do the work
        $crate::__fmi3_states!($m; fmi3SetContinuousStates(*const f64) => set_continuous_states);
        $crate::__fmi3_states!($m; fmi3GetContinuousStates(*mut f64) => get_continuous_states);
        $crate::__fmi3_states!($m; fmi3GetContinuousStateDerivatives(*mut f64) => get_derivatives);
        $crate::__fmi3_states!($m; fmi3GetEventIndicators(*mut f64) => get_event_indicators);
        $crate::__fmi3_states!($m;
            fmi3GetNominalsOfContinuousStates(*mut f64) => get_nominals_of_continuous_states);
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
            c: fmi3Instance,
            n: *mut usize,
        ) -> Status {
            unsafe {
                $crate::fmi3::me::get_number_of::<$m>(c, "fmi3GetNumberOfEventIndicators", true, n)
            }
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
            c: fmi3Instance,
            n: *mut usize,
        ) -> Status {
            unsafe {
                $crate::fmi3::me::get_number_of::<$m>(
                    c,
                    "fmi3GetNumberOfContinuousStates",
                    false,
                    n,
                )
            }
        }
    };
}

/// An `fmi3*` function taking one array and its length: the FMI 2.0 function `$f` of
/// `crate::abi::me`, with the FMI 3.0 names in its messages.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_states {
    ($m:ty; $name:ident($values:ty) => $f:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: $crate::fmi3::ffi::fmi3Instance,
            values: $values,
            n: usize,
        ) -> $crate::fmi3::ffi::Status {
            unsafe { $crate::abi::me::$f::<$m>(c, values, n) }
        }
    };
}
