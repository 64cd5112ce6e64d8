//! A symmetric square wave (Modelica.Blocks.Sources has no `Square`; this is the +-amplitude
//! square wave of the Xcos / Simulink signal generators, with Modelica-style parameters).

use crate::EDGE_SLACK;
use checks::all_finite;
use serde::{Deserialize, Serialize};

/// `offset` before `start_time`; then, in each `period` from `start_time` on,
/// `offset + amplitude` during the first half and `offset - amplitude` during the second.
/// At an edge the value after it applies.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Square {
    pub amplitude: f64,
    /// Period in s, > 0.
    pub period: f64,
    pub offset: f64,
    pub start_time: f64,
}

impl Square {
    pub fn value(&self, t: f64) -> f64 {
        let slack = EDGE_SLACK * t.abs().max(self.period).max(1.0);
        let since = t - self.start_time;
        if since < -slack {
            return self.offset;
        }
        let count = ((since + slack) / self.period).floor().max(0.0);
        let in_period = since - count * self.period;
        if in_period < 0.5 * self.period - slack {
            self.offset + self.amplitude
        } else {
            self.offset - self.amplitude
        }
    }

    /// Parameter check: the message names the variable.
    pub fn validate(&self) -> Result<(), String> {
        all_finite(
            &[
                ("amplitude", self.amplitude),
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
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The definition, written out with exact rational times (t = i / 1000 s).
    fn definition(s: &Square, i: i64, start_ms: i64, period_ms: i64) -> f64 {
        if i < start_ms {
            s.offset
        } else if (i - start_ms) % period_ms < period_ms / 2 {
            s.offset + s.amplitude
        } else {
            s.offset - s.amplitude
        }
    }

    const S: Square = Square {
        amplitude: 2.0,
        period: 0.4,
        offset: 0.5,
        start_time: 0.3,
    };

    #[test]
    fn equals_the_definition_on_a_grid_including_every_edge() {
        // every half period (0.2 s) is a multiple of the 1 ms grid, so the grid hits
        // startTime and all edges, computed as i * 1e-3 (inexact in binary)
        for i in 0..=5000 {
            let t = i as f64 * 1e-3;
            assert_eq!(S.value(t), definition(&S, i, 300, 400), "t = {t}");
        }
    }

    #[test]
    fn edges_and_accumulated_grids() {
        assert_eq!(S.value(0.2999), 0.5);
        assert_eq!(S.value(0.3), 2.5);
        assert_eq!(S.value(0.4999), 2.5);
        assert_eq!(S.value(0.5), -1.5);
        assert_eq!(S.value(0.6999), -1.5);
        assert_eq!(S.value(0.7), 2.5);
        let h = 0.1;
        let mut t = 0.0;
        for k in 1..=50 {
            t += h;
            let expect = if k < 3 {
                0.5
            } else if (k - 3) % 4 < 2 {
                2.5
            } else {
                -1.5
            };
            assert_eq!(S.value(t), expect, "k = {k}, t = {t:?}");
        }
    }

    #[test]
    fn mean_over_a_period_is_the_offset() {
        let n = 4000;
        let mean: f64 = (0..n)
            .map(|i| S.value(S.start_time + (i as f64 + 0.5) * S.period / n as f64))
            .sum::<f64>()
            / n as f64;
        assert!((mean - S.offset).abs() < 1e-12);
    }

    #[test]
    fn validation_names_the_parameter() {
        assert!(S.validate().is_ok());
        let bad = Square { period: 0.0, ..S };
        assert!(bad.validate().unwrap_err().starts_with("period = 0 s"));
        let bad = Square { period: -1.0, ..S };
        assert!(bad.validate().unwrap_err().starts_with("period = -1 s"));
        let bad = Square {
            amplitude: f64::NAN,
            ..S
        };
        assert!(bad.validate().unwrap_err().starts_with("amplitude = NaN"));
    }
}
