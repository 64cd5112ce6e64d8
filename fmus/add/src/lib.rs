//! The `Add` FMU: `Modelica.Blocks.Math.Add`, y = k1 u1 + k2 u2 (lab experiment 1:
//! "addition of two numbers").

use fmi2_export::{export_fmu, DefaultExperiment, Model, ModelVariables};
use serde::{Deserialize, Serialize};

#[derive(ModelVariables, Clone, Serialize, Deserialize)]
pub struct Add {
    /// Gain of input u1 (dimensionless, tunable)
    #[fmi(parameter, tunable, unit = "1", start = 1.0)]
    pub k1: f64,
    /// Gain of input u2 (dimensionless, tunable)
    #[fmi(parameter, tunable, unit = "1", start = 1.0)]
    pub k2: f64,
    /// First input
    #[fmi(input, start = 0.0)]
    pub u1: f64,
    /// Second input
    #[fmi(input, start = 0.0)]
    pub u2: f64,
    /// y = k1 u1 + k2 u2 (direct feedthrough from u1 and u2)
    #[fmi(output, depends_on = "u1 u2")]
    pub y: f64,
}

impl Model for Add {
    const MODEL_IDENTIFIER: &'static str = "Add";
    const DESCRIPTION: &'static str = "Sum as Modelica.Blocks.Math.Add: y = k1 u1 + k2 u2";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(1.0);
    const DOCUMENTATION: &'static str = "<h2>Add</h2>
<p>As <code>Modelica.Blocks.Math.Add</code>: <code>y = k1 u1 + k2 u2</code>
(k1 = k2 = 1: the sum; k2 = -1: the difference).</p>
<p><code>y</code> depends directly on both inputs (declared in <code>ModelStructure</code>)
and is recomputed whenever an input or a (tunable) gain is set, also between communication
steps. No state: any step size gives the same result. The gains are dimensionless (unit
<code>1</code>: u1, u2 and y share one unit); the signals carry no unit, so the block connects to
signals of any unit.</p>";

    fn validate(&self) -> Result<(), String> {
        fmi2_export::checks::all_finite(&[("k1", self.k1), ("k2", self.k2)], "")
    }

    fn update_outputs(&mut self, _time: f64) {
        self.y = self.k1 * self.u1 + self.k2 * self.u2;
    }
}

export_fmu!(Add);

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::ffi::Status;
    use fmi2_export::testing::Harness;

    #[test]
    fn adds_the_lab_numbers() {
        let f = Harness::<Add>::new("add");
        f.set_real("u1", 10.0);
        f.set_real("u2", 15.0);
        f.init();
        assert_eq!(f.real("y"), 25.0);
        for i in 0..10 {
            assert_eq!(f.step(i as f64 * 0.1, 0.1), Status::Ok);
            assert_eq!(f.real("y"), 25.0);
        }
    }

    #[test]
    fn weighted_sum_follows_inputs_and_gains_between_steps() {
        let f = Harness::<Add>::new("add");
        f.set_real("k1", 2.0);
        f.set_real("k2", -0.5);
        f.init();
        assert_eq!(f.real("y"), 0.0);
        let h = 0.01;
        let (mut u1, mut u2) = (0.0, 0.0);
        for i in 0..50 {
            let t = i as f64 * h;
            (u1, u2) = (t.cos(), 3.0 * t);
            f.set_real("u1", u1);
            f.set_real("u2", u2);
            assert_eq!(f.real("y"), 2.0 * u1 - 0.5 * u2);
            assert_eq!(f.step(t, h), Status::Ok);
            assert_eq!(f.real("y"), 2.0 * u1 - 0.5 * u2);
        }
        assert_eq!(f.set_real("k2", 1.0), Status::Ok);
        assert_eq!(f.real("y"), 2.0 * u1 + u2);
    }

    #[test]
    fn non_finite_gains_are_refused_by_name() {
        let f = Harness::<Add>::new("add");
        assert_eq!(f.set_real("k2", f64::NAN), Status::Error);
        assert!(f.last_error().contains("\"k2\""), "{}", f.last_error());
        let m = Add {
            k1: f64::INFINITY,
            k2: 1.0,
            u1: 0.0,
            u2: 0.0,
            y: 0.0,
        };
        assert!(m.validate().unwrap_err().starts_with("k1 = inf"));
    }
}
