//! The FMI 2.0 Model Exchange functions (fmi2FunctionTypes.h, section 3.2.1): their C types,
//! loaded with the common functions' loader (`fmi2_api!` in fmi2.rs), and the integrator's
//! calls ([`MeFmu`]) on an [`Fmi2Instance`] of a Model Exchange FMU, whose status checks they
//! share.

#![allow(non_camel_case_types, non_snake_case)]

use crate::error::{Error, Result};
use crate::fmi::fmi2::{fmi2_api, Component, Fmi2Instance};
use crate::fmi::me::fmu::{DiscreteUpdate, MeFmu, StepEvent};
use std::ffi::c_int;

type Status = c_int;
type Boolean = c_int;

/// fmi2EventInfo (FMI 2.0 3.2.2).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct fmi2EventInfo {
    pub newDiscreteStatesNeeded: Boolean,
    pub terminateSimulation: Boolean,
    pub nominalsOfContinuousStatesChanged: Boolean,
    pub valuesOfContinuousStatesChanged: Boolean,
    pub nextEventTimeDefined: Boolean,
    pub nextEventTime: f64,
}

pub type fmi2EnterEventModeTYPE = unsafe extern "C" fn(c: Component) -> Status;
pub type fmi2NewDiscreteStatesTYPE =
    unsafe extern "C" fn(c: Component, info: *mut fmi2EventInfo) -> Status;
pub type fmi2EnterContinuousTimeModeTYPE = unsafe extern "C" fn(c: Component) -> Status;
pub type fmi2CompletedIntegratorStepTYPE = unsafe extern "C" fn(
    c: Component,
    noSetFMUStatePriorToCurrentPoint: Boolean,
    enterEventMode: *mut Boolean,
    terminateSimulation: *mut Boolean,
) -> Status;
pub type fmi2SetTimeTYPE = unsafe extern "C" fn(c: Component, time: f64) -> Status;
pub type fmi2SetContinuousStatesTYPE =
    unsafe extern "C" fn(c: Component, x: *const f64, nx: usize) -> Status;
pub type fmi2GetArrayTYPE = unsafe extern "C" fn(c: Component, out: *mut f64, n: usize) -> Status;

fmi2_api! {
    /// The FMI 2.0 Model Exchange functions (besides the common ones).
    MeFunctions {
    enter_event_mode: b"fmi2EnterEventMode\0": fmi2EnterEventModeTYPE;
    new_discrete_states: b"fmi2NewDiscreteStates\0": fmi2NewDiscreteStatesTYPE;
    enter_continuous_time_mode: b"fmi2EnterContinuousTimeMode\0": fmi2EnterContinuousTimeModeTYPE;
    completed_integrator_step: b"fmi2CompletedIntegratorStep\0": fmi2CompletedIntegratorStepTYPE;
    set_time: b"fmi2SetTime\0": fmi2SetTimeTYPE;
    set_continuous_states: b"fmi2SetContinuousStates\0": fmi2SetContinuousStatesTYPE;
    get_derivatives: b"fmi2GetDerivatives\0": fmi2GetArrayTYPE;
    get_event_indicators: b"fmi2GetEventIndicators\0": fmi2GetArrayTYPE;
    get_continuous_states: b"fmi2GetContinuousStates\0": fmi2GetArrayTYPE;
    get_nominals_of_continuous_states: b"fmi2GetNominalsOfContinuousStates\0": fmi2GetArrayTYPE;
    }
}

impl Fmi2Instance {
    fn me(&self) -> Result<&MeFunctions> {
        self.api.me.as_ref().ok_or_else(|| {
            Error::invalid(format!(
                "{}: not a Model Exchange instance",
                self.name_str()
            ))
        })
    }

    fn name_str(&self) -> &str {
        crate::fmi::Instance::name(self)
    }
}

impl MeFmu for Fmi2Instance {
    fn enter_event_mode(&mut self) -> Result<()> {
        let f = self.me()?.enter_event_mode;
        // SAFETY: valid instance.
        let s = unsafe { f(self.c) };
        self.check("fmi2EnterEventMode", s).map(drop)
    }

    fn update_discrete_states(&mut self) -> Result<DiscreteUpdate> {
        let f = self.me()?.new_discrete_states;
        let mut info = fmi2EventInfo::default();
        // SAFETY: valid instance; `info` is a valid fmi2EventInfo to write.
        let s = unsafe { f(self.c, &mut info) };
        self.check("fmi2NewDiscreteStates", s)?;
        Ok(DiscreteUpdate {
            needed: info.newDiscreteStatesNeeded != 0,
            terminate: info.terminateSimulation != 0,
            nominals_changed: info.nominalsOfContinuousStatesChanged != 0,
            values_changed: info.valuesOfContinuousStatesChanged != 0,
            next_event_time: (info.nextEventTimeDefined != 0).then_some(info.nextEventTime),
        })
    }

    fn update_call(&self) -> &'static str {
        "fmi2NewDiscreteStates"
    }

    fn step_site(&self) -> Option<&crate::crash::Site> {
        Some(&self.sites[crate::crash::DO_STEP as usize])
    }

    fn enter_continuous_time_mode(&mut self) -> Result<()> {
        let f = self.me()?.enter_continuous_time_mode;
        // SAFETY: valid instance.
        let s = unsafe { f(self.c) };
        self.check("fmi2EnterContinuousTimeMode", s).map(drop)
    }

    fn completed_integrator_step(&mut self) -> Result<StepEvent> {
        let f = self.me()?.completed_integrator_step;
        let (mut enter, mut terminate): (Boolean, Boolean) = (0, 0);
        // SAFETY: valid instance; both flags are valid fmi2Booleans to write. The master
        // never sets an earlier FMU state (noSetFMUStatePriorToCurrentPoint = true).
        let s = unsafe { f(self.c, 1, &mut enter, &mut terminate) };
        self.check("fmi2CompletedIntegratorStep", s)?;
        Ok(StepEvent {
            enter_event_mode: enter != 0,
            terminate_simulation: terminate != 0,
        })
    }

    fn set_time(&mut self, t: f64) -> Result<()> {
        let f = self.me()?.set_time;
        // SAFETY: valid instance; a plain value.
        let s = unsafe { f(self.c, t) };
        self.check("fmi2SetTime", s).map(drop)
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<()> {
        let f = self.me()?.set_continuous_states;
        // SAFETY: `x` holds x.len() values.
        let s = unsafe { f(self.c, x.as_ptr(), x.len()) };
        self.check("fmi2SetContinuousStates", s).map(drop)
    }

    fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<()> {
        let f = self.me()?.get_derivatives;
        // SAFETY: `dx` holds dx.len() values to write.
        let s = unsafe { f(self.c, dx.as_mut_ptr(), dx.len()) };
        self.check("fmi2GetDerivatives", s).map(drop)
    }

    fn get_event_indicators(&mut self, z: &mut [f64]) -> Result<()> {
        if z.is_empty() {
            return Ok(());
        }
        let f = self.me()?.get_event_indicators;
        // SAFETY: `z` holds z.len() values to write.
        let s = unsafe { f(self.c, z.as_mut_ptr(), z.len()) };
        self.check("fmi2GetEventIndicators", s).map(drop)
    }

    fn get_continuous_states(&mut self, x: &mut [f64]) -> Result<()> {
        let f = self.me()?.get_continuous_states;
        // SAFETY: `x` holds x.len() values to write.
        let s = unsafe { f(self.c, x.as_mut_ptr(), x.len()) };
        self.check("fmi2GetContinuousStates", s).map(drop)
    }

    fn get_nominals_of_continuous_states(&mut self, x: &mut [f64]) -> Result<()> {
        let f = self.me()?.get_nominals_of_continuous_states;
        // SAFETY: `x` holds x.len() values to write.
        let s = unsafe { f(self.c, x.as_mut_ptr(), x.len()) };
        self.check("fmi2GetNominalsOfContinuousStates", s).map(drop)
    }

    /// Whether fmi2GetDirectionalDerivative is there (and the FMU says it provides it).
    fn has_directional_derivative(&self) -> bool {
        self.api.opt.directional_derivative.is_some()
    }

    /// `dv_unknown = (d unknowns / d knowns) · dv_known` (fmi2GetDirectionalDerivative).
    fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<()> {
        let Some(f) = self.api.opt.directional_derivative else {
            return Err(Error::invalid(format!(
                "{}: no fmi2GetDirectionalDerivative",
                self.name_str()
            )));
        };
        assert_eq!(knowns.len(), dv_known.len());
        assert_eq!(unknowns.len(), dv_unknown.len());
        // SAFETY: each array holds the number of values passed with it.
        let s = unsafe {
            f(
                self.c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                dv_known.as_ptr(),
                dv_unknown.as_mut_ptr(),
            )
        };
        self.check("fmi2GetDirectionalDerivative", s).map(drop)
    }
}
