//! Road profiles for the vehicle-dynamics lab (experiment 5, the road input of experiments 3
//! and 10), in plain Rust; the `Road` FMU (crate `road-fmu`) only adapts them.
//!
//! A profile is a function of the **travelled distance** `s` (so it stays the same road in
//! space whatever the speed history): the height `zr = h(s)`, the slope `dh/ds` and the
//! height rate seen by a tyre moving at speed `v`, `zr_dot = v dh/ds`. The one exception is
//! the manual's harmonic excitation, which the manual defines in **time**:
//! `h(t) = b0 + sum_k b_k sin(k omega t + eps_k)`, `zr_dot = dh/dt` ([`Harmonics`]).
//!
//! - [`Sine`]: `h0 sin(2 pi s / L + eps)` (`= h0 sin(omega t + eps)`, `omega = 2 pi v / L`
//!   at constant v), with the manual's road-type presets [`RoadType`];
//! - [`Harmonics`]: the manual's six harmonics, in time;
//! - [`Square`], [`Pulse`]: a plank train / one bump of height h0 and length L from a start
//!   distance;
//! - [`Iso8608`]: ISO 8608 random roads of class A-H, deterministic from a seed;
//! - `Flat`: 0.
//!
//! Nothing allocates per evaluation (the ISO road allocates its table once, when built).

mod iso8608;
mod profiles;
pub mod rng;
pub mod surface;

pub use iso8608::{Iso8608, IsoClass, Line, COMPONENTS, N0, N_MAX, N_MIN};
pub use profiles::{Harmonics, Pulse, RoadType, Sine, Square};

use serde::{Deserialize, Serialize};

/// The road as the tyre sees it at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Road height (m)
    pub zr: f64,
    /// Road height rate (m/s): `v dh/ds`, or `dh/dt` for the time-domain [`Harmonics`]
    pub zr_dot: f64,
}

/// Any of the profiles.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Profile {
    Sine(Sine),
    Harmonics(Harmonics),
    Iso8608(Iso8608),
    Square(Square),
    Pulse(Pulse),
    Flat,
}

impl Profile {
    /// Whether the profile is a function of the distance (all but [`Harmonics`]).
    pub fn is_spatial(&self) -> bool {
        !matches!(self, Profile::Harmonics(_))
    }

    /// Road height at the distance `s` (m) and time `t` (s) (`t` matters for Harmonics only,
    /// `s` for all the others).
    pub fn height(&self, s: f64, t: f64) -> f64 {
        match self {
            Profile::Sine(p) => p.height(s),
            Profile::Harmonics(p) => p.height(t),
            Profile::Iso8608(p) => p.height(s),
            Profile::Square(p) => p.height(s),
            Profile::Pulse(p) => p.height(s),
            Profile::Flat => 0.0,
        }
    }

    /// The slope dh/ds of a spatial profile (0 on the flat parts of Square and Pulse, whose
    /// edges are steps); `None` for the time-domain Harmonics.
    pub fn slope(&self, s: f64) -> Option<f64> {
        match self {
            Profile::Sine(p) => Some(p.slope(s)),
            Profile::Harmonics(_) => None,
            Profile::Iso8608(p) => Some(p.slope(s)),
            Profile::Square(_) | Profile::Pulse(_) | Profile::Flat => Some(0.0),
        }
    }

    /// Height and height rate at distance `s`, speed `v` (m/s) and time `t`:
    /// `zr_dot = v dh/ds` (spatial profiles) or `dh/dt` (Harmonics).
    pub fn sample(&self, s: f64, v: f64, t: f64) -> Sample {
        let (zr, zr_dot) = match self {
            Profile::Sine(p) => (p.height(s), v * p.slope(s)),
            Profile::Harmonics(p) => (p.height(t), p.rate(t)),
            Profile::Iso8608(p) => {
                let (h, d) = p.height_and_slope(s);
                (h, v * d)
            }
            Profile::Square(p) => (p.height(s), 0.0),
            Profile::Pulse(p) => (p.height(s), 0.0),
            Profile::Flat => (0.0, 0.0),
        };
        Sample { zr, zr_dot }
    }

    /// Parameter check; the message names the parameter as the Road FMU calls it.
    pub fn validate(&self) -> Result<(), String> {
        match self {
            Profile::Sine(p) => p.validate(),
            Profile::Harmonics(p) => p.validate(),
            Profile::Square(p) => p.validate(),
            Profile::Pulse(p) => p.validate(),
            Profile::Iso8608(_) | Profile::Flat => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests;
