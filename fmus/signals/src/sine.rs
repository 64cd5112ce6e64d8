//! `Modelica.Blocks.Sources.Sine`.

use crate::EDGE_SLACK;
use checks::all_finite;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// `Modelica.Blocks.Sources.Sine`:
/// `y = offset + (if t < start_time then 0 else amplitude sin(2 pi f (t - start_time) + phase))`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Sine {
    pub amplitude: f64,
    /// Frequency in Hz.
    pub f: f64,
    /// Phase in rad at `start_time`.
    pub phase: f64,
    pub offset: f64,
    pub start_time: f64,
}

impl Sine {
    pub fn value(&self, t: f64) -> f64 {
        // The only edge is at start_time (a jump of amplitude sin(phase) when phase != 0).
        let slack = EDGE_SLACK * t.abs().max(1.0);
        let since = t - self.start_time;
        if since < -slack {
            self.offset
        } else {
            self.offset + self.amplitude * (2.0 * PI * self.f * since + self.phase).sin()
        }
    }

    /// d value / dt (0 before start_time).
    pub fn derivative(&self, t: f64) -> f64 {
        let slack = EDGE_SLACK * t.abs().max(1.0);
        let since = t - self.start_time;
        if since < -slack {
            0.0
        } else {
            let w = 2.0 * PI * self.f;
            self.amplitude * w * (w * since + self.phase).cos()
        }
    }

    /// Parameter check: the message names the variable. Any finite frequency is allowed
    /// (f = 0 gives the constant offset + amplitude sin(phase); f < 0 mirrors the wave).
    pub fn validate(&self) -> Result<(), String> {
        all_finite(
            &[
                ("amplitude", self.amplitude),
                ("f", self.f),
                ("phase", self.phase),
                ("offset", self.offset),
                ("startTime", self.start_time),
            ],
            "",
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn modelica(s: &Sine, t: f64) -> f64 {
        s.offset
            + if t < s.start_time {
                0.0
            } else {
                s.amplitude * (2.0 * PI * s.f * (t - s.start_time) + s.phase).sin()
            }
    }

    #[test]
    fn equals_the_modelica_definition_on_a_grid() {
        let s = Sine {
            amplitude: 2.0,
            f: 1.5,
            phase: 0.3,
            offset: 0.5,
            start_time: 0.25,
        };
        for i in 0..=3000 {
            let t = i as f64 * 1e-3;
            assert!((s.value(t) - modelica(&s, t)).abs() <= 1e-12, "t = {t}");
        }
        // the edge at startTime: offset before, offset + amplitude sin(phase) from it on
        assert_eq!(s.value(0.2499), 0.5);
        assert_eq!(s.value(0.25), 0.5 + 2.0 * 0.3f64.sin());
    }

    #[test]
    fn lab_sine_and_its_derivative() {
        let s = Sine {
            amplitude: 1.0,
            f: 1.0,
            phase: 0.0,
            offset: 0.0,
            start_time: 0.0,
        };
        assert_eq!(s.value(0.0), 0.0);
        assert!((s.value(0.25) - 1.0).abs() < 1e-15);
        assert!((s.value(0.5)).abs() < 1e-15);
        assert!((s.derivative(0.0) - 2.0 * PI).abs() < 1e-15);
        // central difference
        let (t, d) = (0.3, 1e-6);
        let fd = (s.value(t + d) - s.value(t - d)) / (2.0 * d);
        assert!((s.derivative(t) - fd).abs() < 1e-8);
    }

    #[test]
    fn validation_names_the_parameter() {
        let ok = Sine {
            amplitude: 1.0,
            f: 1.0,
            phase: 0.0,
            offset: 0.0,
            start_time: 0.0,
        };
        assert!(ok.validate().is_ok());
        let bad = Sine { f: f64::NAN, ..ok };
        assert!(bad.validate().unwrap_err().starts_with("f = NaN"));
        let bad = Sine {
            phase: f64::INFINITY,
            ..ok
        };
        assert!(bad.validate().unwrap_err().starts_with("phase = inf"));
    }
}
