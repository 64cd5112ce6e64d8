//! The FMI 2.0 Model Exchange C functions, generic over the model (`export_fmu!` gives each
//! a symbol). Same rules as the Co-Simulation ones: every pointer checked, behind the panic
//! barrier, refusals logged.

use super::{slice, slice_mut, with_instance};
use crate::ffi::*;
use crate::model::Model;

fn boolean(b: bool) -> fmi2Boolean {
    if b {
        fmi2True
    } else {
        fmi2False
    }
}

pub unsafe fn enter_event_mode<M: Model>(c: fmi2Component) -> Status {
    unsafe { with_instance::<M>(c, "fmi2EnterEventMode", |i| i.enter_event_mode()) }
}

pub unsafe fn new_discrete_states<M: Model>(
    c: fmi2Component,
    event_info: *mut fmi2EventInfo,
) -> Status {
    const F: &str = "fmi2NewDiscreteStates";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if event_info.is_null() {
                return inst.refuse(F, "fmi2EventInfo is NULL");
            }
            match inst.new_discrete_states() {
                Ok(e) => {
                    // SAFETY: non-null, the importer's fmi2EventInfo (FMI contract).
                    let out = &mut *event_info;
                    *out = fmi2EventInfo {
                        newDiscreteStatesNeeded: boolean(e.new_discrete_states_needed),
                        terminateSimulation: boolean(e.terminate_simulation),
                        nominalsOfContinuousStatesChanged: boolean(
                            e.nominals_of_continuous_states_changed,
                        ),
                        valuesOfContinuousStatesChanged: boolean(
                            e.values_of_continuous_states_changed,
                        ),
                        nextEventTimeDefined: boolean(e.next_event_time.is_some()),
                        nextEventTime: e.next_event_time.unwrap_or(0.0),
                    };
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }
}

pub unsafe fn enter_continuous_time_mode<M: Model>(c: fmi2Component) -> Status {
    unsafe {
        with_instance::<M>(c, "fmi2EnterContinuousTimeMode", |i| {
            i.enter_continuous_time_mode()
        })
    }
}

/// `fmi2CompletedIntegratorStep`, and `fmi3CompletedIntegratorStep` with `B` = C `bool`.
pub unsafe fn completed_integrator_step<M: Model, B: From<bool>>(
    c: fmi2Component,
    _no_set_fmu_state_prior: fmi2Boolean,
    enter_event_mode: *mut B,
    terminate_simulation: *mut B,
) -> Status {
    const F: &str = "fmi2CompletedIntegratorStep";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if enter_event_mode.is_null() || terminate_simulation.is_null() {
                return inst.refuse(F, "enterEventMode or terminateSimulation is NULL");
            }
            match inst.completed_integrator_step() {
                Ok((event, terminate)) => {
                    // SAFETY: both non-null, the importer's booleans.
                    *enter_event_mode = B::from(event);
                    *terminate_simulation = B::from(terminate);
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }
}

pub unsafe fn set_time<M: Model>(c: fmi2Component, time: f64) -> Status {
    unsafe { with_instance::<M>(c, "fmi2SetTime", |i| i.set_time(time)) }
}

pub unsafe fn set_continuous_states<M: Model>(
    c: fmi2Component,
    x: *const f64,
    nx: usize,
) -> Status {
    const F: &str = "fmi2SetContinuousStates";
    unsafe {
        with_instance::<M>(c, F, |inst| match slice(x, nx) {
            Some(x) => inst.set_continuous_states(x),
            None => inst.refuse(F, "x is NULL with nx > 0"),
        })
    }
}

pub unsafe fn get_derivatives<M: Model>(c: fmi2Component, dx: *mut f64, nx: usize) -> Status {
    const F: &str = "fmi2GetDerivatives";
    unsafe {
        with_instance::<M>(c, F, |inst| match slice_mut(dx, nx) {
            Some(out) => inst.get_derivatives(out),
            None => inst.refuse(F, "derivatives is NULL with nx > 0"),
        })
    }
}

pub unsafe fn get_event_indicators<M: Model>(c: fmi2Component, z: *mut f64, ni: usize) -> Status {
    const F: &str = "fmi2GetEventIndicators";
    unsafe {
        with_instance::<M>(c, F, |inst| match slice_mut(z, ni) {
            Some(_) => inst.get_event_indicators(ni),
            None => inst.refuse(F, "eventIndicators is NULL with ni > 0"),
        })
    }
}

pub unsafe fn get_continuous_states<M: Model>(c: fmi2Component, x: *mut f64, nx: usize) -> Status {
    const F: &str = "fmi2GetContinuousStates";
    unsafe {
        with_instance::<M>(c, F, |inst| match slice_mut(x, nx) {
            Some(out) => inst.get_continuous_states(out),
            None => inst.refuse(F, "x is NULL with nx > 0"),
        })
    }
}

pub unsafe fn get_nominals_of_continuous_states<M: Model>(
    c: fmi2Component,
    x_nominal: *mut f64,
    nx: usize,
) -> Status {
    const F: &str = "fmi2GetNominalsOfContinuousStates";
    unsafe {
        with_instance::<M>(c, F, |inst| match slice_mut(x_nominal, nx) {
            Some(out) => inst.get_nominals_of_continuous_states(out),
            None => inst.refuse(F, "x_nominal is NULL with nx > 0"),
        })
    }
}

/// The Model Exchange symbols of `$model` (called by `export_fmu!`).
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi2_model_exchange {
    ($model:ty) => {
        mod __fmi2_me_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use super::*;
            use $crate::abi::me;
            use $crate::ffi::*;
            type M = $model;

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> Status {
                unsafe { me::enter_event_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: fmi2Component,
                event_info: *mut fmi2EventInfo,
            ) -> Status {
                unsafe { me::new_discrete_states::<M>(c, event_info) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> Status {
                unsafe { me::enter_continuous_time_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                no_set_prior: fmi2Boolean,
                enter_event_mode: *mut fmi2Boolean,
                terminate_simulation: *mut fmi2Boolean,
            ) -> Status {
                unsafe {
                    me::completed_integrator_step::<M, _>(
                        c,
                        no_set_prior,
                        enter_event_mode,
                        terminate_simulation,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: f64) -> Status {
                unsafe { me::set_time::<M>(c, time) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: fmi2Component,
                x: *const f64,
                nx: usize,
            ) -> Status {
                unsafe { me::set_continuous_states::<M>(c, x, nx) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: fmi2Component,
                dx: *mut f64,
                nx: usize,
            ) -> Status {
                unsafe { me::get_derivatives::<M>(c, dx, nx) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: fmi2Component,
                z: *mut f64,
                ni: usize,
            ) -> Status {
                unsafe { me::get_event_indicators::<M>(c, z, ni) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: fmi2Component,
                x: *mut f64,
                nx: usize,
            ) -> Status {
                unsafe { me::get_continuous_states::<M>(c, x, nx) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component,
                x_nominal: *mut f64,
                nx: usize,
            ) -> Status {
                unsafe { me::get_nominals_of_continuous_states::<M>(c, x_nominal, nx) }
            }
        }
    };
}
