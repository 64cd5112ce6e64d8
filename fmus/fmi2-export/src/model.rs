//! What a model provides: its physics, in plain safe Rust. Everything FMI-specific (state
//! machine, argument checks, logging, value references) is the core's business.

use crate::ModelVariables;
use serde::{de::DeserializeOwned, Serialize};

/// `DefaultExperiment` of the modelDescription.
#[derive(Debug, Clone, Copy)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
    pub tolerance: Option<f64>,
}

impl DefaultExperiment {
    /// The lab's experiment: from 0 to `stop_time` s at a 1 ms communication step, the
    /// tolerance left to the FMU (its internal solver's default).
    pub const fn until(stop_time: f64) -> Self {
        DefaultExperiment {
            start_time: 0.0,
            stop_time,
            step_size: 1e-3,
            tolerance: None,
        }
    }
}

/// The experiment as set up by the importer, plus a way to log events.
pub struct Context<'a> {
    /// `fmi2SetupExperiment`'s tolerance when defined: the model's internal solver should use it.
    pub tolerance: Option<f64>,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub(crate) log: &'a dyn Fn(&str),
}

impl Context<'_> {
    /// The relative tolerance for an internal solver: the importer's if it gave one, else `default`.
    pub fn relative_tolerance(&self, default: f64) -> f64 {
        match self.tolerance {
            Some(t) if t.is_finite() && t > 0.0 => t,
            _ => default,
        }
    }

    /// A message in the `logEvents` category (shown when the importer turned debug logging on).
    pub fn log_event(&self, message: &str) {
        (self.log)(message)
    }
}

/// How a step ended, when it did not fail.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// The whole communication step was done.
    Completed,
    /// The model reached its end: `fmi2Discard`, terminated with the reason logged.
    Terminate(String),
}

/// A model behind an FMI 2.0 Co-Simulation FMU. The variables come from
/// `#[derive(ModelVariables)]`; the FMU state (`fmi2GetFMUstate`, serialization) is the whole
/// struct, so internal fields must be `Clone` + serde.
pub trait Model: ModelVariables + Clone + Serialize + DeserializeOwned + 'static {
    /// The `modelIdentifier` (and `modelName`): the name of the shared library and the `.fmu`.
    const MODEL_IDENTIFIER: &'static str;
    /// One line for `fmiModelDescription/@description`.
    const DESCRIPTION: &'static str;
    const DEFAULT_EXPERIMENT: DefaultExperiment;
    /// An HTML fragment (equations, assumptions, sources) for `documentation/index.html`;
    /// the variable table is appended by the core.
    const DOCUMENTATION: &'static str;

    /// Check the parameters; on failure the message names the variable, its value and the rule.
    fn validate(&self) -> Result<(), String> {
        Ok(())
    }

    /// Set the states from their start values and compute calculated parameters and outputs.
    /// Called in Initialization Mode whenever values are read after a change, and at
    /// `fmi2ExitInitializationMode`: it must be repeatable (depend only on parameters and inputs).
    /// The default suits a model without states: its outputs at the start time.
    fn initialize(&mut self, ctx: &Context) -> Result<(), String> {
        self.update_outputs(ctx.start_time);
        Ok(())
    }

    /// Recompute outputs after inputs changed between steps (direct feedthrough).
    fn update_outputs(&mut self, time: f64);

    /// Called by every fmi2Get* with the value references it reads, after
    /// [`Model::update_outputs`]: a model whose outputs are expensive to compute (the
    /// vehicle's tyre forces) can leave them to this and compute them only when read.
    fn outputs_requested(&mut self, _value_references: &[u32]) {}

    /// Advance from `time` to `time + step` with the inputs held, and update the outputs.
    /// The default suits a model without states: its outputs at the end of the step.
    fn do_step(&mut self, _ctx: &Context, time: f64, step: f64) -> Result<StepOutcome, String> {
        self.update_outputs(time + step);
        Ok(StepOutcome::Completed)
    }
}
