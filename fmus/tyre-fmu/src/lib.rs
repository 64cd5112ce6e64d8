//! The `Tyre` FMU (lab experiment 4): Magic Formula longitudinal and lateral force with
//! combined slip and aligning torque, for the lab manual's four surfaces or custom
//! coefficients. Physics: the `tyre` crate; no states (outputs follow the inputs).

use fmi2_export::{export_fmu, DefaultExperiment, Model, ModelVariables};
use serde::{Deserialize, Serialize};
use tyre::{CombinedSlip, MagicFormula, PneumaticTrail, Tyre as Physics};

fmi2_export::enumeration! {
    pub enum Surface: "Road surface: the lab manual's Magic Formula coefficients B, C, D, E (both directions)" {
        DryTarmac = 1: "dry tarmac: B 10, C 1.9, D 1, E 0.97",
        WetTarmac = 2: "wet tarmac: B 12, C 2.3, D 0.82, E 1",
        Snow = 3: "snow: B 5, C 2, D 0.3, E 1",
        Ice = 4: "ice: B 4, C 2, D 0.1, E 1",
        Custom = 5: "the parameters B, C, D, E",
    }
}

const DRY: MagicFormula = MagicFormula::DRY_TARMAC;

#[derive(ModelVariables, Clone, Serialize, Deserialize)]
pub struct Tyre {
    /// Road surface: selects the lab manual's coefficients (both directions), or Custom for B, C, D, E
    #[fmi(parameter, fixed, start = Surface::DryTarmac)]
    pub surface: Surface,
    /// Stiffness factor B (used when surface = Custom), > 0
    #[fmi(parameter, fixed, name = "B", unit = "1", start = DRY.b)]
    pub b: f64,
    /// Shape factor C (used when surface = Custom), > 0
    #[fmi(parameter, fixed, name = "C", unit = "1", start = DRY.c)]
    pub c: f64,
    /// Peak factor D = peak friction coefficient (used when surface = Custom), > 0
    #[fmi(parameter, fixed, name = "D", unit = "1", start = DRY.d)]
    pub d: f64,
    /// Curvature factor E (used when surface = Custom), <= 1
    #[fmi(parameter, fixed, name = "E", unit = "1", start = DRY.e)]
    pub e: f64,
    /// Combined slip by the normalized-slip friction ellipse (false: Fx from kappa alone, Fy from alpha alone)
    #[fmi(parameter, fixed, start = true)]
    pub combined_slip: bool,
    /// Pneumatic trail at zero slip (brush model: a third of the half contact length), >= 0
    #[fmi(parameter, fixed, unit = "m", start = PneumaticTrail::DEFAULT.t0)]
    pub t0: f64,
    /// Longitudinal slip (positive: driving, -1: locked wheel)
    #[fmi(input, unit = "1", start = 0.0)]
    pub kappa: f64,
    /// Slip angle (positive gives positive Fy)
    #[fmi(input, unit = "rad", start = 0.0)]
    pub alpha: f64,
    /// Vertical wheel load (<= 0: wheel lifted, no forces); start = the manual's 2000 kg * 9.81 / 4
    #[fmi(input, name = "Fz", unit = "N", start = 4905.0)]
    pub fz: f64,
    /// Longitudinal tyre force
    #[fmi(output, name = "Fx", unit = "N", depends_on = "kappa alpha Fz")]
    pub fx: f64,
    /// Lateral tyre force
    #[fmi(output, name = "Fy", unit = "N", depends_on = "kappa alpha Fz")]
    pub fy: f64,
    /// Self-aligning torque -t Fy
    #[fmi(output, name = "Mz", unit = "N.m", depends_on = "kappa alpha Fz")]
    pub mz: f64,
    /// Longitudinal friction coefficient Fx/Fz (0 when Fz <= 0)
    #[fmi(output, unit = "1", depends_on = "kappa alpha Fz")]
    pub mu_x: f64,
    /// Lateral friction coefficient Fy/Fz (0 when Fz <= 0)
    #[fmi(output, unit = "1", depends_on = "kappa alpha Fz")]
    pub mu_y: f64,
}

impl Tyre {
    /// The Magic Formula coefficients in use (both directions).
    pub fn curve(&self) -> MagicFormula {
        let lab = match self.surface {
            Surface::DryTarmac => tyre::Surface::DryTarmac,
            Surface::WetTarmac => tyre::Surface::WetTarmac,
            Surface::Snow => tyre::Surface::Snow,
            Surface::Ice => tyre::Surface::Ice,
            Surface::Custom => return self.custom(),
        };
        lab.curve()
    }

    fn custom(&self) -> MagicFormula {
        MagicFormula {
            b: self.b,
            c: self.c,
            d: self.d,
            e: self.e,
        }
    }

    pub fn physics(&self) -> Physics {
        let curve = self.curve();
        Physics {
            longitudinal: curve,
            lateral: curve,
            combined_slip: if self.combined_slip {
                CombinedSlip::FrictionEllipse
            } else {
                CombinedSlip::Independent
            },
            pneumatic_trail: PneumaticTrail { t0: self.t0 },
        }
    }
}

impl Model for Tyre {
    const MODEL_IDENTIFIER: &'static str = "Tyre";
    const DESCRIPTION: &'static str =
        "Magic Formula tyre (lab experiment 4): Fx, Fy = Fz D sin(C atan(B s - E (B s - atan(B s)))) in kappa and alpha, combined slip, aligning torque; dry/wet tarmac, snow, ice";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(1.0);
    const DOCUMENTATION: &'static str = include_str!("../documentation.html");

    fn validate(&self) -> Result<(), String> {
        // B..E are checked whatever the surface: a bad value is a mistake even while unused.
        self.custom().validate()?;
        PneumaticTrail { t0: self.t0 }.validate("t0")
    }

    fn update_outputs(&mut self, _time: f64) {
        let f = self.physics().forces(self.kappa, self.alpha, self.fz);
        self.fx = f.fx;
        self.fy = f.fy;
        self.mz = f.mz;
        self.mu_x = f.mu_x;
        self.mu_y = f.mu_y;
    }
    // No states: the default do_step gives the outputs of the held inputs at the step's end.
}

export_fmu!(Tyre);

#[cfg(test)]
mod tests;
