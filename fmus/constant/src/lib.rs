//! The `Constant` FMU: `Modelica.Blocks.Sources.Constant`, y = k (lab experiment 1, and a
//! fixed input for other systems).

use fmi2_export::{export_fmu, DefaultExperiment, Model, ModelVariables};
use serde::{Deserialize, Serialize};

#[derive(ModelVariables, Clone, Serialize, Deserialize)]
pub struct Constant {
    /// Constant output value (tunable: a new value shows in y at once)
    #[fmi(parameter, tunable, start = 1.0)]
    pub k: f64,
    /// y = k
    #[fmi(output, depends_on = "")]
    pub y: f64,
}

impl Model for Constant {
    const MODEL_IDENTIFIER: &'static str = "Constant";
    const DESCRIPTION: &'static str = "Constant output as Modelica.Blocks.Sources.Constant: y = k";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(1.0);
    const DOCUMENTATION: &'static str = "<h2>Constant</h2>
<p>As <code>Modelica.Blocks.Sources.Constant</code>: <code>y = k</code> at every time.</p>
<p><code>k</code> is <i>tunable</i>: a value set between communication steps is the output
from that instant on (as a Simulink Constant block with a tunable value). The FMU has no
inputs and no state; any step size gives the same result.</p>";

    fn validate(&self) -> Result<(), String> {
        fmi2_export::checks::all_finite(&[("k", self.k)], "")
    }

    fn update_outputs(&mut self, _time: f64) {
        self.y = self.k;
    }
}

export_fmu!(Constant);

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::ffi::Status;
    use fmi2_export::testing::Harness;

    #[test]
    fn output_is_k_at_every_step_and_follows_a_tuned_k() {
        let f = Harness::<Constant>::new("constant");
        f.init();
        assert_eq!(f.real("y"), 1.0);
        assert_eq!(f.set_real("k", 10.0), Status::Ok);
        assert_eq!(f.real("y"), 10.0);
        let h = 0.1;
        for i in 0..10 {
            assert_eq!(f.step(i as f64 * h, h), Status::Ok);
            assert_eq!(f.real("y"), 10.0);
        }
        assert_eq!(f.set_real("k", -2.5), Status::Ok);
        assert_eq!(f.real("y"), -2.5);
        assert_eq!(f.step(1.0, h), Status::Ok);
        assert_eq!(f.real("y"), -2.5);
    }

    #[test]
    fn start_value_before_initialization() {
        let f = Harness::<Constant>::new("constant");
        assert_eq!(f.set_real("k", 15.0), Status::Ok);
        f.init();
        assert_eq!(f.real("y"), 15.0);
    }

    #[test]
    fn non_finite_k_is_refused_by_name() {
        let f = Harness::<Constant>::new("constant");
        assert_eq!(f.set_real("k", f64::NAN), Status::Error);
        assert!(f.last_error().contains("\"k\""), "{}", f.last_error());
        let m = Constant {
            k: f64::INFINITY,
            y: 0.0,
        };
        assert!(m.validate().unwrap_err().starts_with("k = inf"));
    }
}
