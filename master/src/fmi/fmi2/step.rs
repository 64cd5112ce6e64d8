//! An FMI 2.0 Co-Simulation instance's step: fmi2DoStep, alone or with the fmi2SetReal before
//! and the fmi2GetReal after it in one call (the step loop's hot path, fmi2OK kept in line),
//! and what a status other than fmi2OK means (fmi2Discard: refused, or the end of the
//! simulation).

use super::{Fmi2Instance, DISCARD, LOG_TARGET, OK};
use crate::error::{Error, Result};
use crate::fmi::instance::{StepOutcome, StepResult};
use fmi_standard::fmi2::ffi::{fmi2LastSuccessfulTime, fmi2Terminated};
use std::ffi::c_int;

impl Fmi2Instance {
    /// What a non-OK status of fmi2DoStep means.
    #[cold]
    #[inline(never)]
    fn step_outcome(&mut self, status: c_int, t: f64, h: f64) -> Result<StepResult> {
        if self.api.me.is_some() {
            return Err(Error::invalid(format!(
                "{}: a Model Exchange instance has no fmi2DoStep",
                self.name
            )));
        }
        if self.check("fmi2DoStep", status)? != DISCARD {
            return Ok(StepResult::Completed);
        }
        self.ended(t, h)
    }

    /// After fmi2Discard: did the FMU end the simulation (and when), or refuse the step?
    fn ended(&mut self, t: f64, h: f64) -> Result<StepResult> {
        let mut end = t;
        if let Some(f) = self.api.opt.get_real_status {
            let mut last = t;
            crate::crash::at(&self.sites[crate::crash::GET_STATUS as usize]);
            // SAFETY: valid instance; `last` is a valid fmi2Real to write.
            let status = unsafe { f(self.c, fmi2LastSuccessfulTime, &mut last) };
            crate::crash::leave();
            if status == OK && last.is_finite() {
                end = last;
            }
        }
        if let Some(f) = self.api.opt.get_boolean_status {
            let mut terminated: c_int = 0;
            // A Discard without fmi2Terminated means the step could not be completed.
            crate::crash::at(&self.sites[crate::crash::GET_STATUS as usize]);
            // SAFETY: valid instance; `terminated` is a valid fmi2Boolean to write.
            let status = unsafe { f(self.c, fmi2Terminated, &mut terminated) };
            crate::crash::leave();
            if status == OK && terminated == 0 {
                return Err(Error::Fmu(format!(
                    "{}: fmi2DoStep returned fmi2Discard at t = {t} (step size {h} refused){}",
                    self.name,
                    self.env.take_held()
                )));
            }
        }
        // Messages held back with a Discard are worth showing.
        let said = self.env.take_held();
        if !said.is_empty() {
            log::warn!(target: LOG_TARGET, "[{}] simulation ended by the FMU{said}", self.name);
        }
        Ok(StepResult::Terminated(end))
    }

    /// fmi2DoStep; only a status other than fmi2OK leaves the fast path.
    #[inline(always)]
    pub(super) fn fmi2_do_step(&mut self, t: f64, h: f64) -> StepOutcome {
        crate::crash::at_time(&self.sites[crate::crash::DO_STEP as usize], t);
        // SAFETY: valid instance; plain values.
        let status = unsafe { (self.do_step)(self.c, t, h, 1) };
        if status == OK {
            Ok(StepResult::Completed)
        } else {
            self.step_outcome(status, t, h).map_err(Box::new)
        }
    }
}

impl Fmi2Instance {
    /// A master's whole step of this instance (see [`Instance::step_real`]): fmi2SetReal,
    /// fmi2DoStep and fmi2GetReal with nothing between them but the status checks; every
    /// status other than fmi2OK is handled out of line.
    #[inline(always)]
    pub(crate) fn real_step(
        &mut self,
        in_vr: &[u32],
        inputs: &[f64],
        t: f64,
        h: f64,
        out_vr: &[u32],
        outputs: &mut [f64],
    ) -> StepOutcome {
        assert!(in_vr.len() == inputs.len() && out_vr.len() == outputs.len());
        if !in_vr.is_empty() {
            crate::crash::at(&self.sites[crate::crash::SET_REAL as usize]);
            // SAFETY: both arrays hold in_vr.len() elements.
            let s =
                unsafe { (self.set_real)(self.c, in_vr.as_ptr(), in_vr.len(), inputs.as_ptr()) };
            if s != OK {
                self.check("fmi2SetReal", s).map_err(Box::new)?;
            }
        }
        crate::crash::at_time(&self.sites[crate::crash::DO_STEP as usize], t);
        // SAFETY: valid instance; plain values.
        let status = unsafe { (self.do_step)(self.c, t, h, 1) };
        let result = if status == OK {
            StepResult::Completed
        } else {
            self.step_outcome(status, t, h).map_err(Box::new)?
        };
        if !out_vr.is_empty() {
            crate::crash::at(&self.sites[crate::crash::GET_REAL as usize]);
            // SAFETY: both arrays hold out_vr.len() elements.
            let s = unsafe {
                (self.get_real)(self.c, out_vr.as_ptr(), out_vr.len(), outputs.as_mut_ptr())
            };
            if s != OK {
                self.check("fmi2GetReal", s).map_err(Box::new)?;
            }
        }
        Ok(result)
    }
}
