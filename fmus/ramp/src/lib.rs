//! The `Ramp` FMU: `Modelica.Blocks.Sources.Ramp` (lab experiment 1; a ramp input for other
//! systems). Physics: `signals::Ramp`.

use fmi2_export::{export_fmu, DefaultExperiment, Model, ModelVariables};
use serde::{Deserialize, Serialize};

#[derive(ModelVariables, Clone, Serialize, Deserialize)]
pub struct Ramp {
    /// Height of the ramp
    #[fmi(parameter, fixed, start = 1.0)]
    pub height: f64,
    /// Duration of the ramp (>= 0; 0 gives a step of height at startTime)
    #[fmi(parameter, fixed, unit = "s", start = 2.0)]
    pub duration: f64,
    /// Offset of the output
    #[fmi(parameter, fixed, start = 0.0)]
    pub offset: f64,
    /// Output = offset for time < startTime
    #[fmi(parameter, fixed, name = "startTime", unit = "s", start = 0.0)]
    pub start_time: f64,
    /// The ramp
    #[fmi(output, depends_on = "")]
    pub y: f64,
}

impl Ramp {
    fn signal(&self) -> signals::Ramp {
        signals::Ramp {
            height: self.height,
            duration: self.duration,
            offset: self.offset,
            start_time: self.start_time,
        }
    }
}

impl Model for Ramp {
    const MODEL_IDENTIFIER: &'static str = "Ramp";
    const DESCRIPTION: &'static str =
        "Ramp as Modelica.Blocks.Sources.Ramp: offset, rising by height over duration from startTime (duration = 0: a step)";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(3.0);
    const DOCUMENTATION: &'static str = "<h2>Ramp</h2>
<p>As <code>Modelica.Blocks.Sources.Ramp</code>:</p>
<pre>
y = offset                                            t &lt; startTime
y = offset + height (t - startTime) / duration        startTime &lt;= t &lt; startTime + duration
y = offset + height                                   t &gt;= startTime + duration
</pre>
<p><code>duration = 0</code> is allowed and gives a <b>step</b> of <code>height</code> at
<code>startTime</code> (Modelica asks for <code>duration &gt; 0</code> in its documentation,
but its equations then never take the ramp branch, which is this step); a negative
<code>duration</code> is refused.</p>
<p>The output is the value at each communication point. For the step, a point within 1e-10
(relative to max(|t|, duration, 1 s)) of <code>startTime</code> counts as past it, so
<code>k*h</code> grids hit the step they are meant to (as the Pulse FMU); for
<code>duration &gt; 0</code> the line is continuous and this changes nothing measurable.</p>";

    fn validate(&self) -> Result<(), String> {
        self.signal().validate()
    }

    fn update_outputs(&mut self, time: f64) {
        self.y = self.signal().value(time);
    }
}

export_fmu!(Ramp);

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::ffi::Status;
    use fmi2_export::testing::Harness;

    fn run(params: &[(&str, f64)], h: f64, n: usize) -> Vec<f64> {
        let f = Harness::<Ramp>::new("ramp");
        for &(name, v) in params {
            assert_eq!(f.set_real(name, v), Status::Ok);
        }
        f.init();
        let mut y = vec![f.real("y")];
        for i in 0..n {
            assert_eq!(f.step(i as f64 * h, h), Status::Ok);
            y.push(f.real("y"));
        }
        y
    }

    #[test]
    fn samples_the_ramp_at_communication_points() {
        let (height, duration, offset, start) = (4.0, 0.5, -1.0, 0.2);
        let p = [
            ("height", height),
            ("duration", duration),
            ("offset", offset),
            ("startTime", start),
        ];
        let h = 0.01;
        for (i, y) in run(&p, h, 100).into_iter().enumerate() {
            let t = i as f64 * h;
            let expect = if t < start {
                offset
            } else if t < start + duration {
                offset + height * (t - start) / duration
            } else {
                offset + height
            };
            assert!((y - expect).abs() < 1e-12, "t = {t}: {y} vs {expect}");
        }
    }

    #[test]
    fn default_ramp_and_zero_duration_step() {
        let y = run(&[], 0.5, 6);
        assert_eq!(y, vec![0.0, 0.25, 0.5, 0.75, 1.0, 1.0, 1.0]);
        let y = run(&[("duration", 0.0), ("startTime", 0.3)], 0.1, 5);
        assert_eq!(y, vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0]);
    }

    #[test]
    fn negative_duration_is_refused() {
        let f = Harness::<Ramp>::new("ramp");
        f.set_real("duration", -1.0);
        f.setup(None, 0.0);
        f.enter();
        assert_eq!(f.exit(), Status::Error);
        assert!(
            f.last_error().contains("duration = -1 s"),
            "{}",
            f.last_error()
        );
    }
}
