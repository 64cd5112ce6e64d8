//! `Modelica.Blocks.Sources.Ramp`.

use crate::EDGE_SLACK;
use checks::all_finite;
use serde::{Deserialize, Serialize};

/// `Modelica.Blocks.Sources.Ramp`: `offset` until `start_time`, then a straight line rising
/// by `height` over `duration`, then `offset + height`. `duration = 0` is a step of `height`
/// at `start_time` (as in Modelica, where the ramp branch is then never taken).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Ramp {
    pub height: f64,
    /// Duration of the ramp, >= 0 (0: a step).
    pub duration: f64,
    pub offset: f64,
    pub start_time: f64,
}

impl Ramp {
    pub fn value(&self, t: f64) -> f64 {
        // Only the step (duration 0) has an edge; the slack makes a k*h grid point that is
        // meant to be start_time hit it. For duration > 0 the line is continuous at both
        // ends, so the slack changes y by at most 1e-10 * height * scale / duration.
        let slack = EDGE_SLACK * t.abs().max(self.duration).max(1.0);
        let since = t - self.start_time;
        if since < -slack {
            self.offset
        } else if since >= self.duration - slack {
            self.offset + self.height
        } else {
            self.offset + self.height * since.max(0.0) / self.duration
        }
    }

    /// Parameter check: the message names the variable.
    pub fn validate(&self) -> Result<(), String> {
        all_finite(
            &[
                ("height", self.height),
                ("duration", self.duration),
                ("offset", self.offset),
                ("startTime", self.start_time),
            ],
            "",
        )?;
        if self.duration < 0.0 {
            return Err(format!(
                "duration = {} s is invalid: must be >= 0 (0 gives a step at startTime)",
                self.duration
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The definition of Modelica.Blocks.Sources.Ramp, written out.
    fn modelica(r: &Ramp, t: f64) -> f64 {
        r.offset
            + if t < r.start_time {
                0.0
            } else if t < r.start_time + r.duration {
                (t - r.start_time) * r.height / r.duration
            } else {
                r.height
            }
    }

    const R: Ramp = Ramp {
        height: 2.5,
        duration: 2.0,
        offset: -1.0,
        start_time: 0.5,
    };

    #[test]
    fn equals_the_modelica_definition_on_a_grid() {
        for i in 0..=4000 {
            let t = i as f64 * 1e-3;
            assert!((R.value(t) - modelica(&R, t)).abs() <= 1e-12, "t = {t}");
        }
    }

    #[test]
    fn edges() {
        assert_eq!(R.value(0.0), -1.0);
        assert_eq!(R.value(0.5), -1.0);
        assert_eq!(R.value(0.49), -1.0);
        assert_eq!(R.value(1.5), -1.0 + 1.25);
        assert_eq!(R.value(2.5), 1.5);
        assert_eq!(R.value(1e6), 1.5);
        assert_eq!(R.value(-3.0), -1.0);
        // just before the end: on the line
        let t = 2.5 - 1e-6;
        assert!((R.value(t) - modelica(&R, t)).abs() < 1e-15);
    }

    #[test]
    fn zero_duration_is_a_step_at_start_time() {
        let step = Ramp { duration: 0.0, ..R };
        assert_eq!(step.value(0.4999), -1.0);
        assert_eq!(step.value(0.5), 1.5);
        assert_eq!(step.value(0.6), 1.5);
        // a grid point meant to be 0.5: 5 * 0.1 accumulated
        let mut t = 0.0;
        for _ in 0..5 {
            t += 0.1;
        }
        assert_eq!(step.value(t), 1.5, "t = {t:?}");
        assert!(step.validate().is_ok());
    }

    #[test]
    fn validation_names_the_parameter() {
        let r = Ramp {
            duration: -1.0,
            ..R
        };
        assert!(r.validate().unwrap_err().starts_with("duration = -1 s"));
        let r = Ramp {
            height: f64::NAN,
            ..R
        };
        assert!(r.validate().unwrap_err().starts_with("height = NaN"));
        let r = Ramp {
            start_time: f64::INFINITY,
            ..R
        };
        assert!(r.validate().unwrap_err().starts_with("startTime = inf"));
        assert!(R.validate().is_ok());
    }
}
