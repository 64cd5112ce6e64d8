//! The `Square` FMU: a symmetric square wave of +-amplitude around offset (lab experiment 1
//! lists a "square" source; Modelica.Blocks.Sources has none). Physics: `signals::Square`.

use fmi2_export::{export_fmu, DefaultExperiment, Model, ModelVariables};
use serde::{Deserialize, Serialize};

#[derive(ModelVariables, Clone, Serialize, Deserialize)]
pub struct Square {
    /// Amplitude: the output is offset + amplitude, then offset - amplitude
    #[fmi(parameter, fixed, start = 1.0)]
    pub amplitude: f64,
    /// Time of one period (> 0): high for the first half, low for the second
    #[fmi(parameter, fixed, unit = "s", start = 1.0)]
    pub period: f64,
    /// Offset of the output (its mean value from startTime on)
    #[fmi(parameter, fixed, start = 0.0)]
    pub offset: f64,
    /// Output = offset for time < startTime
    #[fmi(parameter, fixed, name = "startTime", unit = "s", start = 0.0)]
    pub start_time: f64,
    /// The square wave
    #[fmi(output, depends_on = "")]
    pub y: f64,
}

impl Square {
    fn signal(&self) -> signals::Square {
        signals::Square {
            amplitude: self.amplitude,
            period: self.period,
            offset: self.offset,
            start_time: self.start_time,
        }
    }
}

impl Model for Square {
    const MODEL_IDENTIFIER: &'static str = "Square";
    const DESCRIPTION: &'static str =
        "Symmetric square wave (not a Modelica block; as the Xcos/Simulink square generators): offset before startTime, then offset + amplitude for the first half of each period and offset - amplitude for the second";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(2.0);
    const DOCUMENTATION: &'static str = "<h2>Square</h2>
<p>Modelica.Blocks.Sources has no <code>Square</code> block (its relatives are
<code>Pulse</code>, <code>SawTooth</code> and <code>Trapezoid</code>). The lab's \"square\"
source is taken to be the symmetric square wave of the Xcos <code>GENSQR_f</code> and
Simulink <i>Signal Generator</i> (square) blocks, with Modelica-style parameters:</p>
<pre>
y = offset                     t &lt; startTime
y = offset + amplitude         startTime + n period &lt;= t &lt; startTime + (n + 1/2) period
y = offset - amplitude         startTime + (n + 1/2) period &lt;= t &lt; startTime + (n + 1) period
</pre>
<p>for n = 0, 1, 2, ... (forever). So the wave swings between <code>offset &#177;
amplitude</code> (peak-to-peak 2 amplitude) with mean <code>offset</code>; before
<code>startTime</code> it rests at <code>offset</code>. The same wave is
<code>Modelica.Blocks.Sources.Pulse(amplitude = 2 amplitude, width = 50, period = period,
offset = offset - amplitude, startTime = startTime)</code> from startTime on.
<code>period</code> must be &gt; 0.</p>
<p>The output is the value at each communication point, after any edge at that instant (a
point within 1e-10, relative to max(|t|, period, 1 s), of an edge counts as past it, so
<code>k*h</code> grids hit the edges they are meant to).</p>";

    fn validate(&self) -> Result<(), String> {
        self.signal().validate()
    }

    fn update_outputs(&mut self, time: f64) {
        self.y = self.signal().value(time);
    }
}

export_fmu!(Square);

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::ffi::Status;
    use fmi2_export::testing::Harness;

    #[test]
    fn samples_the_square_wave_at_communication_points() {
        let f = Harness::<Square>::new("square");
        f.set_real("amplitude", 2.0);
        f.set_real("period", 0.2);
        f.set_real("offset", 1.0);
        f.set_real("startTime", 0.3);
        f.init();
        assert_eq!(f.real("y"), 1.0);
        let h = 0.01;
        for k in 0..200 {
            assert_eq!(f.step(k as f64 * h, h), Status::Ok);
            let n = k + 1; // t = n h; startTime = 30 h, half period = 10 h
            let expect = if n < 30 {
                1.0
            } else if ((n - 30) / 10) % 2 == 0 {
                3.0
            } else {
                -1.0
            };
            assert_eq!(f.real("y"), expect, "t = {}", n as f64 * h);
        }
    }

    #[test]
    fn invalid_period_is_refused() {
        for bad in [0.0, -0.5] {
            let f = Harness::<Square>::new("square");
            f.set_real("period", bad);
            f.setup(None, 0.0);
            f.enter();
            assert_eq!(f.exit(), Status::Error);
            assert!(
                f.last_error().contains(&format!("period = {bad} s")),
                "{}",
                f.last_error()
            );
        }
    }
}
