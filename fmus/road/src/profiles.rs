//! The deterministic profiles of the lab manual (experiment 5) and the road-type presets.

use checks::{finite, positive};
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// Distances this close to an edge of a [`Square`] or [`Pulse`] (relative to the length
/// scale) count as past it, so that a distance accumulated as `s0 + k v h` lands on the edge
/// it is meant to hit despite rounding.
const EDGE_SLACK: f64 = 1e-10;

/// Sine road `h(s) = h0 sin(2 pi s / L + phase)`; at a constant speed `v` (s = v t) this is
/// the manual's `h0 sin(omega t + phase)` with `omega = 2 pi v / L`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Sine {
    /// Amplitude h0 (m)
    pub h0: f64,
    /// Wavelength L of the irregularity (m), > 0
    pub wavelength: f64,
    /// Phase epsilon (rad)
    pub phase: f64,
}

impl Sine {
    pub fn height(&self, s: f64) -> f64 {
        self.h0 * (TAU * s / self.wavelength + self.phase).sin()
    }

    /// dh/ds
    pub fn slope(&self, s: f64) -> f64 {
        self.h0 * TAU / self.wavelength * (TAU * s / self.wavelength + self.phase).cos()
    }

    /// The time frequency `omega = 2 pi v / L` (rad/s) of the excitation at speed `v`.
    pub fn omega(&self, v: f64) -> f64 {
        TAU * v / self.wavelength
    }

    pub fn validate(&self) -> Result<(), String> {
        finite("h0", self.h0, "m")?;
        positive("L", self.wavelength, "m")?;
        finite("phase", self.phase, "rad")
    }
}

/// The manual's harmonic road, a signal in **time**:
/// `h(t) = b0 + sum_{k=1..6} b_k sin(k omega t + eps_k)`.
///
/// The manual writes `sin(omega t + eps_k)` for every term but calls the terms harmonics
/// "with different frequencies": the k-th harmonic has the frequency `k omega`. Its case is
/// b0 = 0, all eps_k = 0, omega = 1 rad/s, order 6.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Harmonics {
    /// Constant part b0 (m)
    pub b0: f64,
    /// Amplitudes b1..b6 (m)
    pub b: [f64; 6],
    /// Phases eps1..eps6 (rad)
    pub eps: [f64; 6],
    /// Fundamental frequency omega (rad/s), > 0
    pub omega: f64,
}

impl Harmonics {
    /// h(t)
    pub fn height(&self, t: f64) -> f64 {
        let mut h = self.b0;
        for k in 0..6 {
            h += self.b[k] * ((k + 1) as f64 * self.omega * t + self.eps[k]).sin();
        }
        h
    }

    /// dh/dt
    pub fn rate(&self, t: f64) -> f64 {
        let mut r = 0.0;
        for k in 0..6 {
            let w = (k + 1) as f64 * self.omega;
            r += self.b[k] * w * (w * t + self.eps[k]).cos();
        }
        r
    }

    pub fn validate(&self) -> Result<(), String> {
        finite("b0", self.b0, "m")?;
        for k in 0..6 {
            finite(&format!("b{}", k + 1), self.b[k], "m")?;
            finite(&format!("eps{}", k + 1), self.eps[k], "rad")?;
        }
        positive("omega", self.omega, "rad/s")
    }
}

fn slack(s: f64, length: f64) -> f64 {
    EDGE_SLACK * s.abs().max(length).max(1.0)
}

/// Periodic rectangular road (a train of planks): height `h0` over the first half of each
/// period `L` from the distance `start` on, 0 over the second half and before `start`
/// (`Modelica.Blocks.Sources.Pulse` with width 50 %, in space). The slope is 0 (the edges
/// are steps, not differentiated).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Square {
    pub h0: f64,
    /// Period L (m), > 0
    pub wavelength: f64,
    /// Distance of the first rising edge (m)
    pub start: f64,
}

impl Square {
    pub fn height(&self, s: f64) -> f64 {
        let eps = slack(s, self.wavelength);
        let x = s - self.start;
        if x < -eps {
            return 0.0;
        }
        let count = ((x + eps) / self.wavelength).floor().max(0.0);
        if x - count * self.wavelength < 0.5 * self.wavelength - eps {
            self.h0
        } else {
            0.0
        }
    }

    pub fn validate(&self) -> Result<(), String> {
        finite("h0", self.h0, "m")?;
        positive("L", self.wavelength, "m")?;
        finite("s_start", self.start, "m")
    }
}

/// One rectangular bump (or, with `h0 < 0`, a pothole): height `h0` for
/// `start <= s < start + L`, 0 elsewhere (the lab's experiment-3 pulse, in space). The slope
/// is 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pulse {
    pub h0: f64,
    /// Length L of the bump (m), > 0
    pub length: f64,
    /// Distance of the rising edge (m)
    pub start: f64,
}

impl Pulse {
    pub fn height(&self, s: f64) -> f64 {
        let eps = slack(s, self.length);
        let x = s - self.start;
        if x >= -eps && x < self.length - eps {
            self.h0
        } else {
            0.0
        }
    }

    pub fn validate(&self) -> Result<(), String> {
        finite("h0", self.h0, "m")?;
        positive("L", self.length, "m")?;
        finite("s_start", self.start, "m")
    }
}

/// The road types of the lab manual's table, as sine roads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum RoadType {
    /// Motorway / highway: h0 10-20 mm, L 10-15 m
    Motorway,
    /// Urban road (asphalt / concrete): h0 10-20 mm, L 1.0-2.0 m
    Urban,
    /// Pavement (cobbles): h0 30-40 mm, L 0.15-0.30 m
    Cobbles,
    /// Off-road: h0 50-70 mm, L 0.10-0.15 m
    Offroad,
}

impl RoadType {
    pub const ALL: [RoadType; 4] = [
        RoadType::Motorway,
        RoadType::Urban,
        RoadType::Cobbles,
        RoadType::Offroad,
    ];

    /// The manual's ranges: ((h0 min, h0 max) (m), (L min, L max) (m)).
    pub const fn ranges(self) -> ((f64, f64), (f64, f64)) {
        match self {
            RoadType::Motorway => ((0.010, 0.020), (10.0, 15.0)),
            RoadType::Urban => ((0.010, 0.020), (1.0, 2.0)),
            RoadType::Cobbles => ((0.030, 0.040), (0.15, 0.30)),
            RoadType::Offroad => ((0.050, 0.070), (0.10, 0.15)),
        }
    }

    /// The preset: a sine road with the midpoints of the manual's ranges, phase 0
    /// (motorway 15 mm / 12.5 m, urban 15 mm / 1.5 m, cobbles 35 mm / 0.225 m,
    /// off-road 60 mm / 0.125 m).
    pub const fn sine(self) -> Sine {
        let (h0, wavelength) = match self {
            RoadType::Motorway => (0.015, 12.5),
            RoadType::Urban => (0.015, 1.5),
            RoadType::Cobbles => (0.035, 0.225),
            RoadType::Offroad => (0.060, 0.125),
        };
        Sine {
            h0,
            wavelength,
            phase: 0.0,
        }
    }
}
