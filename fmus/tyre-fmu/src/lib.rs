//! The `Tyre` FMU (lab experiment 4): Magic Formula longitudinal and lateral force with
//! combined slip and aligning torque, for the lab manual's four surfaces or custom
//! coefficients. Physics: the `tyre` crate; no states (outputs follow the inputs).

use fmi2_export::{export_fmu, DefaultExperiment, Model, ModelVariables};
use serde::{Deserialize, Serialize};
use tyre::{CombinedSlip, LoadDependence, MagicFormula, PneumaticTrail, Tyre as Physics};

fmi2_export::enumeration! {
    pub enum Surface: "Road surface: the lab manual's Magic Formula coefficients B, C, D, E (both directions)" {
        DryTarmac = 1: "dry tarmac: B 10, C 1.9, D 1, E 0.97",
        WetTarmac = 2: "wet tarmac: B 12, C 2.3, D 0.82, E 1",
        Snow = 3: "snow: B 5, C 2, D 0.3, E 1",
        Ice = 4: "ice: B 4, C 2, D 0.1, E 1",
        Custom = 5: "the parameters B, C, D, E",
        DataSet = 6: "a tyre data set: Bx, Cx, Dx, Ex (longitudinal), By, Cy, Dy, Ey (lateral), load dependence Fz0, dDx, dDy, dKx, dKy (the Vehicle's tyre_f.* / tyre_r.*)",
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
    /// Longitudinal stiffness factor Bx (> 0) [used when surface = DataSet]
    #[fmi(parameter, fixed, name = "Bx", unit = "1", start = DRY.b)]
    pub b_x: f64,
    /// Longitudinal shape factor Cx (> 1: the curve must have a peak) [used when surface = DataSet]
    #[fmi(parameter, fixed, name = "Cx", unit = "1", start = DRY.c)]
    pub c_x: f64,
    /// Longitudinal peak factor Dx at the nominal load Fz0 (> 0) [used when surface = DataSet]
    #[fmi(parameter, fixed, name = "Dx", unit = "1", start = DRY.d)]
    pub d_x: f64,
    /// Longitudinal curvature factor Ex (<= 1) [used when surface = DataSet]
    #[fmi(parameter, fixed, name = "Ex", unit = "1", start = DRY.e)]
    pub e_x: f64,
    /// Lateral stiffness factor By (> 0); cornering stiffness at Fz0 = By Cy Dy Fz0 [used when surface = DataSet]
    #[fmi(parameter, fixed, name = "By", unit = "1", start = DRY.b)]
    pub b_y: f64,
    /// Lateral shape factor Cy (> 1: the curve must have a peak) [used when surface = DataSet]
    #[fmi(parameter, fixed, name = "Cy", unit = "1", start = DRY.c)]
    pub c_y: f64,
    /// Lateral peak factor Dy at the nominal load Fz0 (> 0) [used when surface = DataSet]
    #[fmi(parameter, fixed, name = "Dy", unit = "1", start = DRY.d)]
    pub d_y: f64,
    /// Lateral curvature factor Ey (<= 1) [used when surface = DataSet]
    #[fmi(parameter, fixed, name = "Ey", unit = "1", start = DRY.e)]
    pub e_y: f64,
    /// Nominal load Fz0 of the load dependence (> 0) [used when surface = DataSet]
    #[fmi(parameter, fixed, name = "Fz0", unit = "N", start = LoadDependence::NONE.fz0)]
    pub fz0: f64,
    /// Load sensitivity of Dx: Dx(Fz) = Dx (1 + dDx (Fz - Fz0)/Fz0), the peak force held beyond its maximum; in [-1, 0], 0: none [used when surface = DataSet]
    #[fmi(parameter, fixed, name = "dDx", unit = "1", start = 0.0, min = -1.0, max = 0.0)]
    pub d_dx: f64,
    /// Load sensitivity of Dy: Dy(Fz) = Dy (1 + dDy (Fz - Fz0)/Fz0), the peak force held beyond its maximum; in [-1, 0], 0: none [used when surface = DataSet]
    #[fmi(parameter, fixed, name = "dDy", unit = "1", start = 0.0, min = -1.0, max = 0.0)]
    pub d_dy: f64,
    /// Load sensitivity of the slip stiffness: K(Fz) = Bx Cx Dx Fz (1 + dKx (Fz - Fz0)/Fz0); in [-1, 0], 0: none [used when surface = DataSet]
    #[fmi(parameter, fixed, name = "dKx", unit = "1", start = 0.0, min = -1.0, max = 0.0)]
    pub d_kx: f64,
    /// Load sensitivity of the cornering stiffness: K(Fz) = By Cy Dy Fz (1 + dKy (Fz - Fz0)/Fz0); in [-1, 0], 0: none [used when surface = DataSet]
    #[fmi(parameter, fixed, name = "dKy", unit = "1", start = 0.0, min = -1.0, max = 0.0)]
    pub d_ky: f64,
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
            Surface::Custom | Surface::DataSet => return self.custom(),
        };
        lab.curve()
    }

    /// The tyre data set of the parameters Bx..dKy and t0 (surface = DataSet).
    pub fn data_set(&self) -> Physics {
        let mf = |b, c, d, e| MagicFormula { b, c, d, e };
        Physics {
            longitudinal: mf(self.b_x, self.c_x, self.d_x, self.e_x),
            lateral: mf(self.b_y, self.c_y, self.d_y, self.e_y),
            combined_slip: self.combined_slip(),
            pneumatic_trail: PneumaticTrail { t0: self.t0 },
            load: LoadDependence {
                fz0: self.fz0,
                d_dx: self.d_dx,
                d_dy: self.d_dy,
                d_kx: self.d_kx,
                d_ky: self.d_ky,
            },
        }
    }

    fn combined_slip(&self) -> CombinedSlip {
        if self.combined_slip {
            CombinedSlip::FrictionEllipse
        } else {
            CombinedSlip::Independent
        }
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
        if self.surface == Surface::DataSet {
            return self.data_set();
        }
        let curve = self.curve();
        Physics {
            longitudinal: curve,
            lateral: curve,
            combined_slip: self.combined_slip(),
            pneumatic_trail: PneumaticTrail { t0: self.t0 },
            load: LoadDependence::NONE,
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
        // the data set likewise (its curves must have a peak)
        self.data_set().validate_data_set("")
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
