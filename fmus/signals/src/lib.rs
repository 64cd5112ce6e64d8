//! Signal sources with the parameters and semantics of `Modelica.Blocks.Sources` (Pulse,
//! Sine, Ramp, and a symmetric Square wave), evaluated at a time instant (the FMUs sample
//! them at communication points), and the `Modelica.Blocks.Continuous.Derivative` filter
//! k s/(T s + 1) with its exact discretization for an input held over a step.

use serde::{Deserialize, Serialize};

mod derivative;
mod ramp;
mod sine;
mod square;

pub use derivative::{Derivative, DerivativeInit};
pub use ramp::Ramp;
pub use sine::Sine;
pub use square::Square;

/// Times this close to an edge (relative to the time scale) count as past it, so that a
/// communication point computed as `start + k*h` lands on the edge it is meant to hit.
const EDGE_SLACK: f64 = 1e-10;

/// `Modelica.Blocks.Sources.Pulse`: `offset`, plus `amplitude` during the first `width`
/// percent of each `period` from `start_time` on, for `nperiod` periods (< 0: forever).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pulse {
    pub amplitude: f64,
    /// Percent of the period the pulse is high, 0 < width <= 100.
    pub width: f64,
    pub period: f64,
    /// Number of periods; < 0 for an unbounded train.
    pub nperiod: i32,
    pub offset: f64,
    pub start_time: f64,
}

impl Pulse {
    pub fn value(&self, t: f64) -> f64 {
        let slack = EDGE_SLACK * t.abs().max(self.period).max(1.0);
        let since = t - self.start_time;
        if since < -slack || self.nperiod == 0 {
            return self.offset;
        }
        let count = ((since + slack) / self.period).floor().max(0.0);
        if self.nperiod > 0 && count >= self.nperiod as f64 {
            return self.offset;
        }
        let in_period = since - count * self.period;
        let high = self.period * self.width / 100.0;
        if in_period < high - slack {
            self.offset + self.amplitude
        } else {
            self.offset
        }
    }

    /// Parameter check: the message names the variable.
    pub fn validate(&self) -> Result<(), String> {
        checks::all_finite(
            &[
                ("amplitude", self.amplitude),
                ("width", self.width),
                ("period", self.period),
                ("offset", self.offset),
                ("startTime", self.start_time),
            ],
            "",
        )?;
        if self.period <= 0.0 {
            return Err(format!(
                "period = {} s is invalid: must be > 0",
                self.period
            ));
        }
        if !(self.width > 0.0 && self.width <= 100.0) {
            return Err(format!(
                "width = {} % is invalid: must be in (0, 100]",
                self.width
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const LAB: Pulse = Pulse {
        amplitude: 0.05,
        width: 50.0,
        period: 1.0,
        nperiod: 1,
        offset: 0.0,
        start_time: 0.5,
    };

    #[test]
    fn one_period_pulse_as_in_the_lab() {
        assert_eq!(LAB.value(0.0), 0.0);
        assert_eq!(LAB.value(0.4999), 0.0);
        assert_eq!(LAB.value(0.5), 0.05);
        assert_eq!(LAB.value(0.75), 0.05);
        assert_eq!(LAB.value(0.9999), 0.05);
        assert_eq!(LAB.value(1.0), 0.0);
        // one period only
        assert_eq!(LAB.value(1.6), 0.0);
        assert_eq!(LAB.value(10.5), 0.0);
    }

    #[test]
    fn edges_hit_by_accumulated_communication_points() {
        // 0.1 * 5 and 0.1 * 10 are not exactly 0.5 and 1.0 in binary
        let h = 0.1;
        let at = |k: i32| LAB.value(k as f64 * h);
        assert_eq!(at(5), 0.05);
        assert_eq!(at(9), 0.05);
        assert_eq!(at(10), 0.0);
        let mut t = 0.0;
        for _ in 0..5 {
            t += h;
        }
        assert_eq!(LAB.value(t), 0.05, "t = {t:?}");
    }

    #[test]
    fn unbounded_train_with_offset() {
        let p = Pulse {
            amplitude: 2.0,
            width: 25.0,
            period: 0.4,
            nperiod: -1,
            offset: -1.0,
            start_time: 0.0,
        };
        for k in 0..50 {
            let t0 = k as f64 * 0.4;
            assert_eq!(p.value(t0 + 0.05), 1.0, "k = {k}");
            assert_eq!(p.value(t0 + 0.2), -1.0, "k = {k}");
        }
        assert_eq!(p.value(-0.1), -1.0);
    }

    #[test]
    fn validation_names_the_parameter() {
        let mut p = LAB;
        p.period = 0.0;
        assert!(p.validate().unwrap_err().starts_with("period = 0"));
        p = LAB;
        p.width = 120.0;
        assert!(p.validate().unwrap_err().starts_with("width = 120"));
        assert!(LAB.validate().is_ok());
    }
}
