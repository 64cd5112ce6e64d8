//! The `Sine` FMU: `Modelica.Blocks.Sources.Sine` (lab experiment 1: the sine wave to
//! differentiate). Physics: `signals::Sine`.

use fmi2_export::{export_fmu, DefaultExperiment, Model, ModelVariables};
use serde::{Deserialize, Serialize};

#[derive(ModelVariables, Clone, Serialize, Deserialize)]
pub struct Sine {
    /// Amplitude of the sine wave
    #[fmi(parameter, fixed, start = 1.0)]
    pub amplitude: f64,
    /// Frequency of the sine wave
    #[fmi(parameter, fixed, unit = "Hz", start = 1.0)]
    pub f: f64,
    /// Phase of the sine wave at startTime
    #[fmi(parameter, fixed, unit = "rad", start = 0.0)]
    pub phase: f64,
    /// Offset of the output
    #[fmi(parameter, fixed, start = 0.0)]
    pub offset: f64,
    /// Output = offset for time < startTime
    #[fmi(parameter, fixed, name = "startTime", unit = "s", start = 0.0)]
    pub start_time: f64,
    /// offset + amplitude sin(2 pi f (time - startTime) + phase) from startTime on
    #[fmi(output, depends_on = "")]
    pub y: f64,
}

impl Sine {
    fn signal(&self) -> signals::Sine {
        signals::Sine {
            amplitude: self.amplitude,
            f: self.f,
            phase: self.phase,
            offset: self.offset,
            start_time: self.start_time,
        }
    }
}

impl Model for Sine {
    const MODEL_IDENTIFIER: &'static str = "Sine";
    const DESCRIPTION: &'static str =
        "Sine wave as Modelica.Blocks.Sources.Sine: offset + amplitude sin(2 pi f (time - startTime) + phase) from startTime, offset before";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(2.0);
    const DOCUMENTATION: &'static str = "<h2>Sine</h2>
<p>As <code>Modelica.Blocks.Sources.Sine</code>:</p>
<pre>
y = offset + (if time &lt; startTime then 0
              else amplitude sin(2 pi f (time - startTime) + phase))
</pre>
<p><code>f</code> in Hz, <code>phase</code> in rad. Any finite value of each parameter is
allowed (f = 0 gives the constant <code>offset + amplitude sin(phase)</code> from
<code>startTime</code> on). The output is the value at each communication point; with a
non-zero <code>phase</code> the wave jumps at <code>startTime</code>, and a point within
1e-10 (relative to max(|t|, 1 s)) of it counts as past the jump, so <code>k*h</code> grids
hit it.</p>";

    fn validate(&self) -> Result<(), String> {
        self.signal().validate()
    }

    fn update_outputs(&mut self, time: f64) {
        self.y = self.signal().value(time);
    }
}

export_fmu!(Sine);

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::ffi::Status;
    use fmi2_export::testing::Harness;
    use std::f64::consts::PI;

    #[test]
    fn samples_the_sine_at_communication_points() {
        let (a, f, phase, offset, start) = (2.0, 1.5, 0.4, 0.5, 0.25);
        let h = 0.01;
        let fmu = Harness::<Sine>::new("sine");
        for (name, v) in [
            ("amplitude", a),
            ("f", f),
            ("phase", phase),
            ("offset", offset),
            ("startTime", start),
        ] {
            assert_eq!(fmu.set_real(name, v), Status::Ok);
        }
        fmu.init();
        assert_eq!(fmu.real("y"), offset);
        for i in 0..200 {
            assert_eq!(fmu.step(i as f64 * h, h), Status::Ok);
            let t = (i + 1) as f64 * h;
            let expect = offset
                + if t < start - 1e-12 {
                    0.0
                } else {
                    a * (2.0 * PI * f * (t - start) + phase).sin()
                };
            assert!((fmu.real("y") - expect).abs() < 1e-12, "t = {t}");
        }
    }

    #[test]
    fn non_finite_parameters_are_refused_by_name() {
        let fmu = Harness::<Sine>::new("sine");
        assert_eq!(fmu.set_real("f", f64::NAN), Status::Error);
        assert!(fmu.last_error().contains("\"f\""), "{}", fmu.last_error());
        let m = Sine {
            amplitude: 1.0,
            f: 1.0,
            phase: f64::INFINITY,
            offset: 0.0,
            start_time: 0.0,
            y: 0.0,
        };
        assert!(m.validate().unwrap_err().starts_with("phase = inf"));
    }
}
