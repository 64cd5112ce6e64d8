//! What the Model Exchange integrator asks of an FMU, whatever its FMI version: [`MeFmu`],
//! implemented for FMI 2.0 ([`super::functions`]) and FMI 3.0 (`fmi/fmi3/me.rs`). Everything
//! else (values, initialization, termination) goes through the common [`Instance`].

use crate::error::Result;
use crate::fmi::instance::Instance;

/// What fmi2CompletedIntegratorStep / fmi3CompletedIntegratorStep say.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StepEvent {
    pub enter_event_mode: bool,
    pub terminate_simulation: bool,
}

/// What one round of the event iteration says (fmi2NewDiscreteStates' fmi2EventInfo,
/// fmi3UpdateDiscreteStates' out-arguments).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DiscreteUpdate {
    /// newDiscreteStatesNeeded (FMI 2.0), discreteStatesNeedUpdate (FMI 3.0)
    pub needed: bool,
    pub terminate: bool,
    pub nominals_changed: bool,
    pub values_changed: bool,
    pub next_event_time: Option<f64>,
}

/// A Model Exchange instance as the integrator drives it. The value references of
/// [`MeFmu::get_directional_derivative`] are the master's (`ScalarVariable::value_reference`).
pub trait MeFmu: Instance {
    fn set_time(&mut self, t: f64) -> Result<()>;
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<()>;
    fn get_continuous_states(&mut self, x: &mut [f64]) -> Result<()>;
    fn get_nominals_of_continuous_states(&mut self, x: &mut [f64]) -> Result<()>;
    fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<()>;
    /// Nothing to do (and no call) when `z` is empty.
    fn get_event_indicators(&mut self, z: &mut [f64]) -> Result<()>;
    fn enter_event_mode(&mut self) -> Result<()>;
    /// One round of the event iteration.
    fn update_discrete_states(&mut self) -> Result<DiscreteUpdate>;
    fn enter_continuous_time_mode(&mut self) -> Result<()>;
    fn completed_integrator_step(&mut self) -> Result<StepEvent>;
    /// Whether the FMU declares and exports its directional derivatives.
    fn has_directional_derivative(&self) -> bool;
    /// `dv_unknown = (d unknowns / d knowns) · dv_known`.
    fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<()>;
    /// The name of [`MeFmu::update_discrete_states`]'s FMI call, for messages.
    fn update_call(&self) -> &'static str;
    /// After initialization: that the binary has the `nx` states and `nz` event indicators
    /// its description declares, where the FMI version can ask it (FMI 3.0).
    fn check_sizes(&mut self, _nx: usize, _nz: usize) -> Result<()> {
        Ok(())
    }
    /// Where a crash inside a step is reported ([`crate::crash`]), where the version has one.
    fn step_site(&self) -> Option<&crate::crash::Site> {
        None
    }
}
