//! The test model both export harnesses use (`core.rs` through the FMI 2.0 functions,
//! `fmi3.rs` through the FMI 3.0 ones): one declaration, as the lab models have.

use fmi2_export::{Context, DefaultExperiment, Model, ModelVariables, StepOutcome};
use serde::{Deserialize, Serialize};

fmi2_export::enumeration! {
    pub enum Shape: "How the lag's input enters" {
        Linear = 1: "u",
        Quadratic = 2: "u^2",
    }
}

/// y' = (gain * f(u) - y) / tau, solved exactly over each step (inputs held).
#[derive(ModelVariables, Clone, Serialize, Deserialize)]
pub struct Lag {
    /// Time constant
    #[fmi(parameter, fixed, unit = "s", start = 0.5)]
    tau: f64,
    #[fmi(parameter, tunable, unit = "1", start = 2.0, min = -10.0, max = 10.0)]
    gain: f64,
    #[fmi(parameter, fixed, start = Shape::Linear)]
    shape: Shape,
    /// Steps after which the model ends the simulation (0 = never)
    #[fmi(parameter, fixed, start = 0)]
    stop_after: i32,
    #[fmi(parameter, fixed, start = "lag & <co>")]
    label: String,
    #[fmi(parameter, fixed, start = false)]
    panic_on_step: bool,
    #[fmi(input, unit = "1", start = 0.0)]
    u: f64,
    #[fmi(output, unit = "1", depends_on = "")]
    y: f64,
    /// Direct feedthrough: gain * f(u) - y
    #[fmi(output, unit = "1", depends_on = "u")]
    e: f64,
    #[fmi(output, depends_on = "")]
    steps: i32,
    #[fmi(calculated_parameter, fixed, unit = "s")]
    settling: f64,
    counter: u64,
}

impl Lag {
    fn target(&self) -> f64 {
        self.gain
            * match self.shape {
                Shape::Linear => self.u,
                Shape::Quadratic => self.u * self.u,
            }
    }
}

impl Model for Lag {
    const MODEL_IDENTIFIER: &'static str = "Lag";
    const DESCRIPTION: &'static str = "First-order lag <test> & \"quotes\"";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment {
        start_time: 0.0,
        stop_time: 2.0,
        step_size: 0.01,
        tolerance: None,
    };
    const DOCUMENTATION: &'static str = "<p>test</p>";

    fn validate(&self) -> Result<(), String> {
        if self.tau > 0.0 {
            Ok(())
        } else {
            Err(format!("tau = {} s is invalid: must be > 0", self.tau))
        }
    }
    fn initialize(&mut self, _ctx: &Context) -> Result<(), String> {
        self.y = 0.0;
        self.steps = 0;
        self.settling = 4.0 * self.tau;
        self.update_outputs(0.0);
        Ok(())
    }
    fn update_outputs(&mut self, _time: f64) {
        self.e = self.target() - self.y;
    }
    fn do_step(&mut self, _ctx: &Context, _t: f64, h: f64) -> Result<StepOutcome, String> {
        if self.panic_on_step {
            panic!("deliberate test panic");
        }
        let target = self.target();
        self.y = target + (self.y - target) * (-h / self.tau).exp();
        self.steps += 1;
        self.counter += 1;
        self.update_outputs(0.0);
        if self.stop_after > 0 && self.steps >= self.stop_after {
            return Ok(StepOutcome::Terminate("stop_after reached".into()));
        }
        Ok(StepOutcome::Completed)
    }
}
