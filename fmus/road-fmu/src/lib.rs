//! The `Road` FMU (lab experiment 5; the road input of experiments 3 and 10): the road height
//! under a tyre moving at the speed `v`. Physics: the `road` crate.

use fmi2_export::{export_fmu, Context, DefaultExperiment, Model, ModelVariables, StepOutcome};
use serde::{Deserialize, Serialize};

fmi2_export::enumeration! {
    #[allow(clippy::upper_case_acronyms)]
    pub enum RoadProfile: "Road profile" {
        Sine = 1: "h0 sin(2 pi s / L + phase)",
        Harmonics = 2: "b0 + sum_k b_k sin(k omega t + eps_k), k = 1..6, a signal in time",
        ISO8608 = 3: "ISO 8608 random road of class iso_class, from seed",
        Square = 4: "h0 over the first half of each period L from s_start on, else 0",
        Pulse = 5: "one bump: h0 for s_start <= s < s_start + L, else 0",
        Flat = 6: "zr = 0",
    }
}

fmi2_export::enumeration! {
    pub enum RoadType: "Road-type preset of the Sine profile (lab manual's table, midpoints)" {
        Custom = 1: "h0 and L as set",
        Motorway = 2: "motorway / highway: h0 = 15 mm, L = 12.5 m (10-20 mm, 10-15 m)",
        Urban = 3: "urban road, asphalt / concrete: h0 = 15 mm, L = 1.5 m (10-20 mm, 1.0-2.0 m)",
        Cobbles = 4: "pavement, cobbles: h0 = 35 mm, L = 0.225 m (30-40 mm, 0.15-0.30 m)",
        Offroad = 5: "off-road: h0 = 60 mm, L = 0.125 m (50-70 mm, 0.10-0.15 m)",
    }
}

fmi2_export::enumeration! {
    pub enum IsoClass: "ISO 8608 road class, G_d(n0 = 0.1 cycles/m) = 16e-6 * 4^(k-1) m3" {
        A = 1: "very good, G_d(n0) = 16e-6 m3",
        B = 2: "good, G_d(n0) = 64e-6 m3",
        C = 3: "average, G_d(n0) = 256e-6 m3",
        D = 4: "poor, G_d(n0) = 1024e-6 m3",
        E = 5: "very poor, G_d(n0) = 4096e-6 m3",
        F = 6: "G_d(n0) = 16384e-6 m3",
        G = 7: "G_d(n0) = 65536e-6 m3",
        H = 8: "G_d(n0) = 262144e-6 m3",
    }
}

#[derive(ModelVariables, Clone, Serialize, Deserialize)]
pub struct Road {
    /// Road profile
    #[fmi(parameter, fixed, start = RoadProfile::Sine)]
    pub profile: RoadProfile,
    /// Road-type preset: other than Custom, it replaces h0 and L by the preset's (profile must be Sine)
    #[fmi(parameter, fixed, start = RoadType::Custom)]
    pub road_type: RoadType,
    /// Amplitude of the Sine, height of the Square and Pulse (road_type Custom)
    #[fmi(parameter, fixed, unit = "m", start = 0.015)]
    pub h0: f64,
    /// Wavelength of the Sine, period of the Square, length of the Pulse (road_type Custom), > 0
    #[fmi(parameter, fixed, name = "L", unit = "m", start = 1.5)]
    pub wavelength: f64,
    /// Phase of the Sine
    #[fmi(parameter, fixed, unit = "rad", start = 0.0)]
    pub phase: f64,
    /// Distance where the Square and the Pulse begin
    #[fmi(parameter, fixed, unit = "m", start = 5.0)]
    pub s_start: f64,
    /// Harmonics: constant part
    #[fmi(parameter, fixed, unit = "m", start = 0.0)]
    pub b0: f64,
    /// Harmonics: amplitude of the 1st harmonic (frequency omega)
    #[fmi(parameter, fixed, unit = "m", start = 0.01)]
    pub b1: f64,
    /// Harmonics: amplitude of the 2nd harmonic (frequency 2 omega)
    #[fmi(parameter, fixed, unit = "m", start = 0.01)]
    pub b2: f64,
    /// Harmonics: amplitude of the 3rd harmonic (frequency 3 omega)
    #[fmi(parameter, fixed, unit = "m", start = 0.01)]
    pub b3: f64,
    /// Harmonics: amplitude of the 4th harmonic (frequency 4 omega)
    #[fmi(parameter, fixed, unit = "m", start = 0.01)]
    pub b4: f64,
    /// Harmonics: amplitude of the 5th harmonic (frequency 5 omega)
    #[fmi(parameter, fixed, unit = "m", start = 0.01)]
    pub b5: f64,
    /// Harmonics: amplitude of the 6th harmonic (frequency 6 omega)
    #[fmi(parameter, fixed, unit = "m", start = 0.01)]
    pub b6: f64,
    /// Harmonics: phase of the 1st harmonic
    #[fmi(parameter, fixed, unit = "rad", start = 0.0)]
    pub eps1: f64,
    /// Harmonics: phase of the 2nd harmonic
    #[fmi(parameter, fixed, unit = "rad", start = 0.0)]
    pub eps2: f64,
    /// Harmonics: phase of the 3rd harmonic
    #[fmi(parameter, fixed, unit = "rad", start = 0.0)]
    pub eps3: f64,
    /// Harmonics: phase of the 4th harmonic
    #[fmi(parameter, fixed, unit = "rad", start = 0.0)]
    pub eps4: f64,
    /// Harmonics: phase of the 5th harmonic
    #[fmi(parameter, fixed, unit = "rad", start = 0.0)]
    pub eps5: f64,
    /// Harmonics: phase of the 6th harmonic
    #[fmi(parameter, fixed, unit = "rad", start = 0.0)]
    pub eps6: f64,
    /// Harmonics: fundamental frequency (in time), > 0
    #[fmi(parameter, fixed, unit = "rad/s", start = 1.0)]
    pub omega: f64,
    /// ISO 8608 road class
    #[fmi(parameter, fixed, start = IsoClass::C)]
    pub iso_class: IsoClass,
    /// ISO 8608: seed of the random phases (same seed, same road)
    #[fmi(parameter, fixed, start = 1)]
    pub seed: i32,
    /// Travelled distance at the start time
    #[fmi(parameter, fixed, unit = "m", start = 0.0)]
    pub s0: f64,
    /// Vehicle speed (held over each communication step; may be negative, reversing)
    #[fmi(input, unit = "m/s", start = 10.0)]
    pub v: f64,
    /// Road height under the tyre
    #[fmi(output, unit = "m", depends_on = "")]
    pub zr: f64,
    /// Road height rate: v dh/ds (dh/dt for Harmonics)
    #[fmi(output, unit = "m/s", depends_on = "v")]
    pub zr_dot: f64,
    /// Travelled distance s = s0 + integral of v dt
    #[fmi(output, unit = "m", depends_on = "")]
    pub s: f64,
    /// Amplitude / height in use: h0, or the road_type preset's
    #[fmi(calculated_parameter, fixed, unit = "m")]
    pub h0_used: f64,
    /// Wavelength / length in use: L, or the road_type preset's
    #[fmi(calculated_parameter, fixed, name = "L_used", unit = "m")]
    pub l_used: f64,
    /// ISO 8608: G_d(n0) of iso_class
    #[fmi(calculated_parameter, fixed, name = "Gd_n0", unit = "m3")]
    pub gd_n0: f64,
    /// ISO 8608: RMS height of the profile of iso_class, sqrt of the PSD integral over 0.011..2.83 cycles/m
    #[fmi(calculated_parameter, fixed, unit = "m")]
    pub zr_rms_iso: f64,
    /// The profile, built at initialization.
    road: Option<road::Profile>,
}

impl Road {
    /// h0 and L after the road_type preset.
    fn sine_parameters(&self) -> (f64, f64) {
        let preset = match self.road_type {
            RoadType::Custom => return (self.h0, self.wavelength),
            RoadType::Motorway => road::RoadType::Motorway,
            RoadType::Urban => road::RoadType::Urban,
            RoadType::Cobbles => road::RoadType::Cobbles,
            RoadType::Offroad => road::RoadType::Offroad,
        };
        let s = preset.sine();
        (s.h0, s.wavelength)
    }

    fn iso_class(&self) -> road::IsoClass {
        road::IsoClass::from_number(self.iso_class as i32).expect("the enumerations agree")
    }

    /// The 32-bit seed, sign-extended to the generator's 64 bits.
    fn seed64(&self) -> u64 {
        i64::from(self.seed) as u64
    }

    /// The profile of the parameters (the ISO table is built here: call once).
    fn build(&self) -> road::Profile {
        let (h0, wavelength) = self.sine_parameters();
        match self.profile {
            RoadProfile::Sine => road::Profile::Sine(road::Sine {
                h0,
                wavelength,
                phase: self.phase,
            }),
            RoadProfile::Harmonics => road::Profile::Harmonics(road::Harmonics {
                b0: self.b0,
                b: [self.b1, self.b2, self.b3, self.b4, self.b5, self.b6],
                eps: [
                    self.eps1, self.eps2, self.eps3, self.eps4, self.eps5, self.eps6,
                ],
                omega: self.omega,
            }),
            RoadProfile::ISO8608 => {
                road::Profile::Iso8608(road::Iso8608::new(self.iso_class(), self.seed64()))
            }
            RoadProfile::Square => road::Profile::Square(road::Square {
                h0,
                wavelength,
                start: self.s_start,
            }),
            RoadProfile::Pulse => road::Profile::Pulse(road::Pulse {
                h0,
                length: wavelength,
                start: self.s_start,
            }),
            RoadProfile::Flat => road::Profile::Flat,
        }
    }

    /// The parameters the profile uses, as a profile without the ISO table, for checks.
    fn check_profile(&self) -> road::Profile {
        match self.profile {
            RoadProfile::ISO8608 => road::Profile::Flat,
            _ => self.build(),
        }
    }
}

impl Model for Road {
    const MODEL_IDENTIFIER: &'static str = "Road";
    const DESCRIPTION: &'static str =
        "Road profile under a tyre at speed v (lab experiment 5): sine with road-type presets, six harmonics, ISO 8608 random road, square, pulse or flat; zr(s), zr_dot = v dzr/ds, s = integral of v dt";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(10.0);
    const DOCUMENTATION: &'static str = include_str!("../documentation.html");

    fn validate(&self) -> Result<(), String> {
        if self.road_type != RoadType::Custom && self.profile != RoadProfile::Sine {
            return Err(format!(
                "road_type = {:?} is invalid with profile = {:?}: the road-type presets are sine roads (set profile = Sine, or road_type = Custom)",
                self.road_type, self.profile
            ));
        }
        if !self.s0.is_finite() {
            return Err(format!("s0 = {} m is invalid: must be finite", self.s0));
        }
        self.check_profile().validate()
    }

    fn initialize(&mut self, ctx: &Context) -> Result<(), String> {
        let (h0, wavelength) = self.sine_parameters();
        self.h0_used = h0;
        self.l_used = wavelength;
        let class = self.iso_class();
        self.gd_n0 = class.gd_n0();
        self.zr_rms_iso = class.rms();
        self.s = self.s0;
        self.road = Some(self.build());
        self.update_outputs(ctx.start_time);
        Ok(())
    }

    fn update_outputs(&mut self, time: f64) {
        if self.road.is_none() {
            self.road = Some(self.build());
        }
        let r = self
            .road
            .as_ref()
            .expect("built")
            .sample(self.s, self.v, time);
        self.zr = r.zr;
        self.zr_dot = r.zr_dot;
    }

    fn do_step(&mut self, _ctx: &Context, time: f64, step: f64) -> Result<StepOutcome, String> {
        // v is held over the step: the distance grows exactly linearly.
        self.s += self.v * step;
        self.update_outputs(time + step);
        Ok(StepOutcome::Completed)
    }
}

export_fmu!(Road);

#[cfg(test)]
mod tests;
