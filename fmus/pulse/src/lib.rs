//! The `Pulse` FMU: a pulse train with the parameters of `Modelica.Blocks.Sources.Pulse`
//! (the lab's base and road excitation, experiments 2 and 3). Physics: `signals::Pulse`.

use fmi2_export::{export_fmu, DefaultExperiment, Model, ModelVariables};
use serde::{Deserialize, Serialize};

#[derive(ModelVariables, Clone, Serialize, Deserialize)]
pub struct Pulse {
    /// Height of the pulse
    #[fmi(parameter, fixed, start = 1.0)]
    pub amplitude: f64,
    /// Width of the pulse in percent of the period, in (0, 100]
    #[fmi(parameter, fixed, unit = "1", start = 50.0)]
    pub width: f64,
    /// Time of one period
    #[fmi(parameter, fixed, unit = "s", start = 1.0)]
    pub period: f64,
    /// Number of periods (< 0 means infinite)
    #[fmi(parameter, fixed, start = -1)]
    pub nperiod: i32,
    /// Offset of the output
    #[fmi(parameter, fixed, start = 0.0)]
    pub offset: f64,
    /// Output = offset for time < startTime
    #[fmi(parameter, fixed, name = "startTime", unit = "s", start = 0.0)]
    pub start_time: f64,
    /// The pulse
    #[fmi(output, depends_on = "")]
    pub y: f64,
}

impl Pulse {
    fn signal(&self) -> signals::Pulse {
        signals::Pulse {
            amplitude: self.amplitude,
            width: self.width,
            period: self.period,
            nperiod: self.nperiod,
            offset: self.offset,
            start_time: self.start_time,
        }
    }
}

impl Model for Pulse {
    const MODEL_IDENTIFIER: &'static str = "Pulse";
    const DESCRIPTION: &'static str =
        "Pulse train as Modelica.Blocks.Sources.Pulse: offset + amplitude during width % of each period from startTime, nperiod times";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(2.0);
    const DOCUMENTATION: &'static str = "<h2>Pulse</h2>
<p>As <code>Modelica.Blocks.Sources.Pulse</code>:
<code>y = offset + (amplitude if startTime + n period &lt;= t &lt; startTime + n period + width/100 period
for the n-th of the first <i>nperiod</i> periods, else 0)</code>; before <code>startTime</code>
<code>y = offset</code>. A negative <code>nperiod</code> repeats forever.</p>
<p>The output is the value at each communication point, after any edge at that instant (a
point within 1e-10 of an edge counts as past it, so <code>k*h</code> grids hit the edges they
are meant to). For the lab's one-period pulse: amplitude 0.05, width 50, period 1,
nperiod 1.</p>";

    fn validate(&self) -> Result<(), String> {
        self.signal().validate()
    }

    fn update_outputs(&mut self, time: f64) {
        self.y = self.signal().value(time);
    }
}

export_fmu!(Pulse);

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::ffi::Status;
    use fmi2_export::testing::Harness;

    #[test]
    fn samples_the_pulse_at_communication_points() {
        let f = Harness::<Pulse>::new("pulse");
        f.set_real("amplitude", 0.05);
        f.set_real("startTime", 0.5);
        let nperiod = fmi2_export::testing::vr::<Pulse>("nperiod");
        unsafe { fmi2_export::abi::set_integer::<Pulse>(f.c, &nperiod, 1, &1) };
        f.init();
        assert_eq!(f.real("y"), 0.0);
        let h = 0.01;
        for k in 0..300 {
            assert_eq!(f.step(k as f64 * h, h), Status::Ok);
            let t = (k + 1) as f64 * h;
            let expect = if (50..100).contains(&(k + 1)) {
                0.05
            } else {
                0.0
            };
            assert_eq!(f.real("y"), expect, "t = {t}");
        }
    }

    #[test]
    fn invalid_period_is_refused() {
        let f = Harness::<Pulse>::new("pulse");
        f.set_real("period", 0.0);
        f.setup(None, 0.0);
        f.enter();
        assert_eq!(f.exit(), Status::Error);
        assert!(f.last_error().contains("period = 0"));
    }
}
