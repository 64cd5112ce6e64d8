//! The `Gain` FMU: `Modelica.Blocks.Math.Gain`, y = k u.

use fmi2_export::{export_fmu, DefaultExperiment, Model, ModelVariables};
use serde::{Deserialize, Serialize};

#[derive(ModelVariables, Clone, Serialize, Deserialize)]
pub struct Gain {
    /// Gain value multiplied with the input (unit "1" as in Modelica; tunable: a new value shows in y at once)
    #[fmi(parameter, tunable, unit = "1", start = 1.0)]
    pub k: f64,
    /// Input signal
    #[fmi(input, start = 0.0)]
    pub u: f64,
    /// y = k u (direct feedthrough from u)
    #[fmi(output, depends_on = "u")]
    pub y: f64,
}

impl Model for Gain {
    const MODEL_IDENTIFIER: &'static str = "Gain";
    const DESCRIPTION: &'static str = "Gain as Modelica.Blocks.Math.Gain: y = k u";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(1.0);
    const DOCUMENTATION: &'static str = "<h2>Gain</h2>
<p>As <code>Modelica.Blocks.Math.Gain</code>: <code>y = k u</code>.</p>
<p><code>y</code> depends directly on <code>u</code> (declared in <code>ModelStructure</code>):
it is recomputed whenever <code>u</code> is set, also between communication steps, so a
Gauss-Seidel master that sets <code>u</code> and reads <code>y</code> before stepping gets the
new product. <code>k</code> is <i>tunable</i> and, as in Modelica, has unit <code>1</code>; <code>u</code>
and <code>y</code> carry no unit, so the block connects to signals of any unit. A
dimensional gain (e.g. kg to N) is given as a plain number: an SSP binding of <code>k</code>
with a physical unit is a unit mismatch for a strict importer. No state: any step size gives the same result;
after <code>fmi2DoStep</code> the output is <code>k u</code> with the input held over the step.</p>";

    fn validate(&self) -> Result<(), String> {
        fmi2_export::checks::all_finite(&[("k", self.k)], "")
    }

    fn update_outputs(&mut self, _time: f64) {
        self.y = self.k * self.u;
    }
}

export_fmu!(Gain);

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::ffi::Status;
    use fmi2_export::testing::Harness;

    #[test]
    fn output_is_k_times_u_before_and_after_steps() {
        let f = Harness::<Gain>::new("gain");
        assert_eq!(f.set_real("k", -3.0), Status::Ok);
        assert_eq!(f.set_real("u", 2.0), Status::Ok);
        f.init();
        assert_eq!(f.real("y"), -6.0);
        let h = 0.01;
        let mut u = 0.0;
        for i in 0..100 {
            let t = i as f64 * h;
            u = (7.0 * t).sin();
            assert_eq!(f.set_real("u", u), Status::Ok);
            // direct feedthrough: the new input shows before the step
            assert_eq!(f.real("y"), -3.0 * u);
            assert_eq!(f.step(t, h), Status::Ok);
            assert_eq!(f.real("y"), -3.0 * u, "t = {t}");
        }
        assert_eq!(f.set_real("k", 0.5), Status::Ok);
        assert_eq!(f.real("y"), 0.5 * u);
    }

    #[test]
    fn non_finite_values_are_refused_by_name() {
        let f = Harness::<Gain>::new("gain");
        assert_eq!(f.set_real("k", f64::INFINITY), Status::Error);
        assert!(f.last_error().contains("\"k\""), "{}", f.last_error());
        assert_eq!(f.set_real("u", f64::NAN), Status::Error);
        assert!(f.last_error().contains("\"u\""), "{}", f.last_error());
        let m = Gain {
            k: f64::NAN,
            u: 0.0,
            y: 0.0,
        };
        assert!(m.validate().unwrap_err().starts_with("k = NaN"));
    }
}
