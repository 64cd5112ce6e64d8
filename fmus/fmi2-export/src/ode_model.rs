//! Models that are ODEs: the core integrates them over a communication step.
//!
//! A model with continuous states implements [`OdeModel`] (its states, their derivatives and,
//! through [`Model::update_outputs`], its outputs: what a Model Exchange export needs too) and
//! keeps an [`Integrator`] field. Its `Model::initialize` ends in
//! [`OdeModel::initialize_states`] and its `Model::do_step` is [`OdeModel::integrate_step`]:
//! the adaptive Dormand-Prince 5(4) runs with the relative tolerance given to
//! `fmi2SetupExperiment`, or [`ode::FMU_DEFAULT_RTOL`] when none is given (absolute floor
//! [`ode::FMU_ATOL`]), inputs held over the step.

use crate::model::{Context, Model, StepOutcome};
use ode::{Dopri5, OdeSystem, FMU_ATOL, FMU_DEFAULT_RTOL};
use serde::{Deserialize, Serialize};

/// The step-size controller of an [`OdeModel`]'s integration (part of the FMU state).
/// [`OdeModel::initialize_states`] sets it up from the experiment; before that it is
/// never used (the state machine allows no step before initialization).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Integrator(Dopri5);

impl Integrator {
    /// Dormand-Prince 5(4) with the experiment's relative tolerance (or the default).
    pub fn for_experiment(ctx: &Context) -> Self {
        Integrator(Dopri5::new(
            ctx.relative_tolerance(FMU_DEFAULT_RTOL),
            FMU_ATOL,
        ))
    }

    /// The relative tolerance in use.
    pub fn relative_tolerance(&self) -> f64 {
        self.0.rtol
    }
}

impl Default for Integrator {
    /// A fresh instance's controller, replaced at initialization.
    fn default() -> Self {
        Integrator(Dopri5::new(FMU_DEFAULT_RTOL, FMU_ATOL))
    }
}

/// A model whose behaviour is dx/dt = f(t, x, u) with `N` continuous states x, inputs u held
/// over a communication step, and outputs computed from x and u by [`Model::update_outputs`].
pub trait OdeModel<const N: usize>: Model {
    /// The continuous states (what `fmi2GetContinuousStates` returns).
    fn states(&self) -> [f64; N];
    /// Set the continuous states (`fmi2SetContinuousStates`).
    fn set_states(&mut self, x: [f64; N]);
    /// The states at the start time, from the parameters.
    fn start_states(&self) -> [f64; N];
    /// dx/dt at `time` for states `x` and the inputs as set (`fmi2GetDerivatives`).
    fn derivatives(&self, time: f64, x: &[f64; N]) -> [f64; N];
    /// The integrator field of the model.
    fn integrator(&mut self) -> &mut Integrator;

    /// The end of `Model::initialize`: the start states, the integrator set up with the
    /// experiment's tolerance, and the outputs at the start time.
    fn initialize_states(&mut self, ctx: &Context) {
        self.set_states(self.start_states());
        *self.integrator() = Integrator::for_experiment(ctx);
        self.update_outputs(ctx.start_time);
    }

    /// `Model::do_step`: integrate from `time` to `time + step` with the inputs held, then
    /// update the outputs.
    fn integrate_step(
        &mut self,
        _ctx: &Context,
        time: f64,
        step: f64,
    ) -> Result<StepOutcome, String> {
        let mut x = self.states();
        let mut integrator = *self.integrator();
        let result = integrator
            .0
            .integrate(&AsOde(&*self), time, time + step, &mut x);
        *self.integrator() = integrator;
        result.map_err(|e| e.to_string())?;
        self.set_states(x);
        self.update_outputs(time + step);
        Ok(StepOutcome::Completed)
    }
}

/// An [`OdeModel`] with its inputs as set, as the integrator's system.
struct AsOde<'a, M>(&'a M);

impl<const N: usize, M: OdeModel<N>> OdeSystem<N> for AsOde<'_, M> {
    #[inline(always)]
    fn derivatives(&self, t: f64, y: &[f64; N]) -> [f64; N] {
        self.0.derivatives(t, y)
    }
}
