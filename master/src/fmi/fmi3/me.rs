//! The FMI 3.0 Model Exchange calls of an [`Fmi3Instance`] ([`MeFmu`], driven by
//! [`crate::fmi::me::MeInstance`]). FMI 3.0's state machine is FMI 2.0's with other names:
//! Instantiated -> InitializationMode -> (fmi3ExitInitializationMode) EventMode <->
//! ContinuousTimeMode; the event iteration is fmi3UpdateDiscreteStates, whose out-arguments
//! are fmi2EventInfo's fields. Each call is noted for a crash report ([`crate::crash`]) by its
//! own name, at the FMU's time (that of the last fmi3SetTime).

use super::ffi::{self, Vr};
use super::instance::Fmi3Instance;
use super::MeFunctions;
use crate::crash::fmi3 as calls;
use crate::error::{Error, Result};
use crate::fmi::me::fmu::{DiscreteUpdate, MeFmu, StepEvent};

impl Fmi3Instance {
    fn me(&self) -> Result<&MeFunctions> {
        self.api
            .me
            .as_ref()
            .ok_or_else(|| Error::invalid(format!("{}: not a Model Exchange instance", self.name)))
    }

    /// The Model Exchange call `call` (one of [`crate::crash::fmi3`]'s) begins, at the FMU's
    /// time; [`crate::crash::leave`] after it.
    #[inline(always)]
    fn me_call(&self, call: usize) {
        crate::crash::at_time(&self.sites[call], self.time);
    }

    fn get_array(&self, f: ffi::GetArray, call: usize, out: &mut [f64]) -> Result<()> {
        self.me_call(call);
        // SAFETY: `out` holds out.len() values to write.
        let s = unsafe { f(self.c, out.as_mut_ptr(), out.len()) };
        crate::crash::leave();
        self.check(calls::name(call), s).map(drop)
    }

    fn number(&self, f: ffi::GetNumber, call: usize) -> Result<usize> {
        let mut n = 0usize;
        self.me_call(call);
        // SAFETY: one size_t to write.
        let s = unsafe { f(self.c, &mut n) };
        crate::crash::leave();
        self.check(calls::name(call), s)?;
        Ok(n)
    }

    /// The FMU's value references of the master's `vrs` (positions in the description): one per
    /// variable, an array's elements (which come one after another) giving its reference once.
    fn fmu_vrs(&self, vrs: &[u32]) -> Result<Vec<Vr>> {
        let mut out: Vec<Vr> = Vec::with_capacity(vrs.len());
        let mut last: Option<(Vr, usize)> = None;
        for &r in vrs {
            let var = self.extra.vars.get(r as usize).ok_or_else(|| {
                Error::invalid(format!(
                    "{}: no variable has value reference {r}",
                    self.name
                ))
            })?;
            match (var.element, last) {
                (Some((k, _)), Some((vr, next))) if vr == var.vr && k == next => {
                    last = Some((vr, k + 1));
                }
                (element, _) => {
                    if element.is_some_and(|(k, _)| k != 0) {
                        return Err(Error::invalid(format!(
                            "{}: the states of array {} are not in element order",
                            self.name, self.md.variables[r as usize].name
                        )));
                    }
                    out.push(var.vr);
                    last = element.map(|_| (var.vr, 1));
                }
            }
        }
        Ok(out)
    }
}

impl MeFmu for Fmi3Instance {
    fn set_time(&mut self, t: f64) -> Result<()> {
        let f = self.me()?.set_time;
        crate::crash::at_time(&self.sites[calls::SET_TIME], t);
        // SAFETY: valid instance; a plain value.
        let s = unsafe { f(self.c, t) };
        crate::crash::leave();
        self.time = t;
        self.check("fmi3SetTime", s).map(drop)
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<()> {
        let f = self.me()?.set_continuous_states;
        self.me_call(calls::SET_CONTINUOUS_STATES);
        // SAFETY: `x` holds x.len() values.
        let s = unsafe { f(self.c, x.as_ptr(), x.len()) };
        crate::crash::leave();
        self.check("fmi3SetContinuousStates", s).map(drop)
    }

    fn get_continuous_states(&mut self, x: &mut [f64]) -> Result<()> {
        let f = self.me()?.get_continuous_states;
        self.get_array(f, calls::GET_CONTINUOUS_STATES, x)
    }

    fn get_nominals_of_continuous_states(&mut self, x: &mut [f64]) -> Result<()> {
        let f = self.me()?.get_nominals;
        self.get_array(f, calls::GET_NOMINALS_OF_CONTINUOUS_STATES, x)
    }

    fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<()> {
        let f = self.me()?.get_derivatives;
        self.get_array(f, calls::GET_CONTINUOUS_STATE_DERIVATIVES, dx)
    }

    fn get_event_indicators(&mut self, z: &mut [f64]) -> Result<()> {
        if z.is_empty() {
            return Ok(());
        }
        let f = self.me()?.get_event_indicators;
        self.get_array(f, calls::GET_EVENT_INDICATORS, z)
    }

    fn enter_event_mode(&mut self) -> Result<()> {
        let f = self.me()?.enter_event_mode;
        self.me_call(calls::ENTER_EVENT_MODE);
        // SAFETY: valid instance.
        let s = unsafe { f(self.c) };
        crate::crash::leave();
        self.check("fmi3EnterEventMode", s).map(drop)
    }

    fn update_discrete_states(&mut self) -> Result<DiscreteUpdate> {
        let f = self.me()?.update_discrete_states;
        let (mut needed, mut terminate, mut nominals, mut values, mut defined) =
            (0u8, 0u8, 0u8, 0u8, 0u8);
        let mut next = 0.0f64;
        self.me_call(calls::UPDATE_DISCRETE_STATES);
        // SAFETY: valid instance; every out-argument is a valid place to write.
        let s = unsafe {
            f(
                self.c,
                &mut needed,
                &mut terminate,
                &mut nominals,
                &mut values,
                &mut defined,
                &mut next,
            )
        };
        crate::crash::leave();
        self.check("fmi3UpdateDiscreteStates", s)?;
        Ok(DiscreteUpdate {
            needed: needed != 0,
            terminate: terminate != 0,
            nominals_changed: nominals != 0,
            values_changed: values != 0,
            next_event_time: (defined != 0).then_some(next),
        })
    }

    fn enter_continuous_time_mode(&mut self) -> Result<()> {
        let f = self.me()?.enter_continuous_time_mode;
        self.me_call(calls::ENTER_CONTINUOUS_TIME_MODE);
        // SAFETY: valid instance.
        let s = unsafe { f(self.c) };
        crate::crash::leave();
        self.check("fmi3EnterContinuousTimeMode", s).map(drop)
    }

    fn completed_integrator_step(&mut self) -> Result<StepEvent> {
        let f = self.me()?.completed_integrator_step;
        let (mut enter, mut terminate) = (0u8, 0u8);
        self.me_call(calls::COMPLETED_INTEGRATOR_STEP);
        // SAFETY: valid instance; both flags are valid places to write. The master never sets
        // an earlier FMU state (noSetFMUStatePriorToCurrentPoint = true).
        let s = unsafe { f(self.c, true, &mut enter, &mut terminate) };
        crate::crash::leave();
        self.check("fmi3CompletedIntegratorStep", s)?;
        Ok(StepEvent {
            enter_event_mode: enter != 0,
            terminate_simulation: terminate != 0,
        })
    }

    fn has_directional_derivative(&self) -> bool {
        self.api.directional.is_some()
    }

    fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<()> {
        let Some(f) = self.api.directional else {
            return Err(Error::invalid(format!(
                "{}: no fmi3GetDirectionalDerivative",
                self.name
            )));
        };
        assert_eq!(knowns.len(), dv_known.len());
        assert_eq!(unknowns.len(), dv_unknown.len());
        let (u, k) = (self.fmu_vrs(unknowns)?, self.fmu_vrs(knowns)?);
        self.me_call(calls::GET_DIRECTIONAL_DERIVATIVE);
        // SAFETY: each array holds the number of values passed with it (the seed and the
        // sensitivity one value per element of the knowns and unknowns).
        let s = unsafe {
            f(
                self.c,
                u.as_ptr(),
                u.len(),
                k.as_ptr(),
                k.len(),
                dv_known.as_ptr(),
                dv_known.len(),
                dv_unknown.as_mut_ptr(),
                dv_unknown.len(),
            )
        };
        crate::crash::leave();
        self.check("fmi3GetDirectionalDerivative", s).map(drop)
    }

    fn update_call(&self) -> &'static str {
        "fmi3UpdateDiscreteStates"
    }

    /// fmi3GetNumberOfContinuousStates and fmi3GetNumberOfEventIndicators against the
    /// description: a binary that disagrees would read and write past the master's arrays.
    fn check_sizes(&mut self, nx: usize, nz: usize) -> Result<()> {
        let me = self.me()?;
        let (fx, fz) = (
            me.get_number_of_continuous_states,
            me.get_number_of_event_indicators,
        );
        let n = self.number(fx, calls::GET_NUMBER_OF_CONTINUOUS_STATES)?;
        if n != nx {
            return Err(Error::Fmu(format!(
                "{}: the FMU has {n} continuous states (fmi3GetNumberOfContinuousStates), its modelDescription.xml declares {nx} (<ContinuousStateDerivative>)",
                self.name
            )));
        }
        let n = self.number(fz, calls::GET_NUMBER_OF_EVENT_INDICATORS)?;
        if n != nz {
            return Err(Error::Fmu(format!(
                "{}: the FMU has {n} event indicators (fmi3GetNumberOfEventIndicators), its modelDescription.xml declares {nz} (<EventIndicator>)",
                self.name
            )));
        }
        Ok(())
    }
}
