//! The `SuspensionController` FMU (lab experiment 10): full-state feedback
//! `Fc = -K x` for the `ActiveSuspension` plant, with the gain from manual tuning, pole
//! placement or LQR, as in the three tabs of the Quanser ASE VI. The design model (the plant
//! parameters) is part of the controller's parameters; K is designed at initialization.
//! Design algorithms: the `control` crate.

use control::{
    check_controllable, eigenvalues, fmt_pole, is_stable, lqr, place, Complex, ControlError, Matrix,
};
use fmi2_export::checks::finite;
use fmi2_export::{export_fmu, Context, DefaultExperiment, Model, ModelVariables};
use serde::{Deserialize, Serialize};
use suspension::Ase;

fmi2_export::enumeration! {
    #[allow(clippy::upper_case_acronyms)]
    pub enum ControlMode: "How the feedback gain K is chosen" {
        Off = 1: "no control: Fc = 0 (the passive suspension)",
        ManualGain = 2: "K = (K1_manual, K2_manual, K3_manual, K4_manual)",
        PolePlacement = 3: "K places the closed-loop poles of the design model at p1..p4 (Ackermann on a scaled model)",
        LQR = 4: "K minimises the integral of x'Qx + R Fc^2 with Q = diag(q1..q4) (continuous algebraic Riccati equation)",
    }
}

#[derive(ModelVariables, Clone, Serialize, Deserialize)]
pub struct SuspensionController {
    /// How the feedback gain K is chosen
    #[fmi(parameter, fixed, start = ControlMode::LQR)]
    pub mode: ControlMode,
    /// Design model: sprung mass (as the ActiveSuspension plant's Ms)
    #[fmi(parameter, fixed, name = "Ms", unit = "kg", start = Ase::QUANSER.ms)]
    pub ms: f64,
    /// Design model: unsprung mass
    #[fmi(parameter, fixed, name = "Mus", unit = "kg", start = Ase::QUANSER.mus)]
    pub mus: f64,
    /// Design model: suspension stiffness
    #[fmi(parameter, fixed, name = "Ks", unit = "N/m", start = Ase::QUANSER.ks)]
    pub ks: f64,
    /// Design model: tyre stiffness
    #[fmi(parameter, fixed, name = "Kus", unit = "N/m", start = Ase::QUANSER.kus)]
    pub kus: f64,
    /// Design model: suspension damping
    #[fmi(parameter, fixed, name = "Bs", unit = "N.s/m", start = Ase::QUANSER.bs)]
    pub bs: f64,
    /// Design model: tyre damping
    #[fmi(parameter, fixed, name = "Bus", unit = "N.s/m", start = Ase::QUANSER.bus)]
    pub bus: f64,
    /// Design model: actuator force per unit of commanded Fc (scales the Fc column of B; 0 = no actuator authority, uncontrollable)
    #[fmi(parameter, fixed, unit = "1", start = 1.0)]
    pub actuator_gain: f64,
    /// ManualGain: feedback gain on the suspension travel x1 (Fc = -(K1 x1 + K2 x2 + K3 x3 + K4 x4))
    #[fmi(parameter, fixed, name = "K1_manual", unit = "N/m", start = 5.5)]
    pub k1_manual: f64,
    /// ManualGain: feedback gain on the body velocity x2 (Fc = -(K1 x1 + K2 x2 + K3 x3 + K4 x4))
    #[fmi(parameter, fixed, name = "K2_manual", unit = "N.s/m", start = 93.0)]
    pub k2_manual: f64,
    /// ManualGain: feedback gain on the tyre deflection x3 (Fc = -(K1 x1 + K2 x2 + K3 x3 + K4 x4))
    #[fmi(parameter, fixed, name = "K3_manual", unit = "N/m", start = -44.0)]
    pub k3_manual: f64,
    /// ManualGain: feedback gain on the tyre velocity x4 (Fc = -(K1 x1 + K2 x2 + K3 x3 + K4 x4))
    #[fmi(parameter, fixed, name = "K4_manual", unit = "N.s/m", start = 3.7)]
    pub k4_manual: f64,
    /// PolePlacement: real part of the desired closed-loop pole p1
    #[fmi(parameter, fixed, unit = "rad/s", start = -10.0)]
    pub p1_re: f64,
    /// PolePlacement: imaginary part of the desired closed-loop pole p1 (complex poles in conjugate pairs)
    #[fmi(parameter, fixed, unit = "rad/s", start = 55.0)]
    pub p1_im: f64,
    /// PolePlacement: real part of the desired closed-loop pole p2
    #[fmi(parameter, fixed, unit = "rad/s", start = -10.0)]
    pub p2_re: f64,
    /// PolePlacement: imaginary part of the desired closed-loop pole p2 (complex poles in conjugate pairs)
    #[fmi(parameter, fixed, unit = "rad/s", start = -55.0)]
    pub p2_im: f64,
    /// PolePlacement: real part of the desired closed-loop pole p3
    #[fmi(parameter, fixed, unit = "rad/s", start = -15.0)]
    pub p3_re: f64,
    /// PolePlacement: imaginary part of the desired closed-loop pole p3 (complex poles in conjugate pairs)
    #[fmi(parameter, fixed, unit = "rad/s", start = 15.0)]
    pub p3_im: f64,
    /// PolePlacement: real part of the desired closed-loop pole p4
    #[fmi(parameter, fixed, unit = "rad/s", start = -15.0)]
    pub p4_re: f64,
    /// PolePlacement: imaginary part of the desired closed-loop pole p4 (complex poles in conjugate pairs)
    #[fmi(parameter, fixed, unit = "rad/s", start = -15.0)]
    pub p4_im: f64,
    /// LQR: state weight q1 = Q(1,1) on the suspension travel x1 (Q = diag(q1..q4), >= 0)
    #[fmi(parameter, fixed, start = 100.0)]
    pub q1: f64,
    /// LQR: state weight q2 = Q(2,2) on the body velocity x2 (Q = diag(q1..q4), >= 0)
    #[fmi(parameter, fixed, start = 100.0)]
    pub q2: f64,
    /// LQR: state weight q3 = Q(3,3) on the tyre deflection x3 (Q = diag(q1..q4), >= 0)
    #[fmi(parameter, fixed, start = 100.0)]
    pub q3: f64,
    /// LQR: state weight q4 = Q(4,4) on the tyre velocity x4 (Q = diag(q1..q4), >= 0)
    #[fmi(parameter, fixed, start = 1.0)]
    pub q4: f64,
    /// LQR: control weight R on Fc^2 (> 0)
    #[fmi(parameter, fixed, name = "R", start = 0.01)]
    pub r: f64,
    /// Actuator force limit: |Fc| <= Fc_max (0 = no limit); the poles are those of the unlimited design
    #[fmi(parameter, fixed, name = "Fc_max", unit = "N", start = 0.0)]
    pub fc_max: f64,
    /// Measured state: suspension travel x1
    #[fmi(input, unit = "m", start = 0.0)]
    pub x1: f64,
    /// Measured state: body velocity x2
    #[fmi(input, unit = "m/s", start = 0.0)]
    pub x2: f64,
    /// Measured state: tyre deflection x3
    #[fmi(input, unit = "m", start = 0.0)]
    pub x3: f64,
    /// Measured state: tyre velocity x4
    #[fmi(input, unit = "m/s", start = 0.0)]
    pub x4: f64,
    /// Actuator force command Fc = -(K1 x1 + K2 x2 + K3 x3 + K4 x4), limited to +-Fc_max; positive pushes body and tyre apart
    #[fmi(output, name = "Fc", unit = "N", depends_on = "x1 x2 x3 x4")]
    pub fc: f64,
    /// Feedback gain in use on the suspension travel x1: designed (PolePlacement, LQR), K1_manual (ManualGain) or 0 (Off)
    #[fmi(calculated_parameter, fixed, name = "K1", unit = "N/m")]
    pub k1: f64,
    /// Feedback gain in use on the body velocity x2: designed (PolePlacement, LQR), K2_manual (ManualGain) or 0 (Off)
    #[fmi(calculated_parameter, fixed, name = "K2", unit = "N.s/m")]
    pub k2: f64,
    /// Feedback gain in use on the tyre deflection x3: designed (PolePlacement, LQR), K3_manual (ManualGain) or 0 (Off)
    #[fmi(calculated_parameter, fixed, name = "K3", unit = "N/m")]
    pub k3: f64,
    /// Feedback gain in use on the tyre velocity x4: designed (PolePlacement, LQR), K4_manual (ManualGain) or 0 (Off)
    #[fmi(calculated_parameter, fixed, name = "K4", unit = "N.s/m")]
    pub k4: f64,
    /// Closed-loop pole 1 of the design model (eigenvalue of A - B K; sorted by real part, then imaginary part, descending): real part
    #[fmi(calculated_parameter, fixed, unit = "rad/s")]
    pub pole1_re: f64,
    /// Closed-loop pole 1: imaginary part
    #[fmi(calculated_parameter, fixed, unit = "rad/s")]
    pub pole1_im: f64,
    /// Closed-loop pole 2 of the design model (eigenvalue of A - B K; sorted by real part, then imaginary part, descending): real part
    #[fmi(calculated_parameter, fixed, unit = "rad/s")]
    pub pole2_re: f64,
    /// Closed-loop pole 2: imaginary part
    #[fmi(calculated_parameter, fixed, unit = "rad/s")]
    pub pole2_im: f64,
    /// Closed-loop pole 3 of the design model (eigenvalue of A - B K; sorted by real part, then imaginary part, descending): real part
    #[fmi(calculated_parameter, fixed, unit = "rad/s")]
    pub pole3_re: f64,
    /// Closed-loop pole 3: imaginary part
    #[fmi(calculated_parameter, fixed, unit = "rad/s")]
    pub pole3_im: f64,
    /// Closed-loop pole 4 of the design model (eigenvalue of A - B K; sorted by real part, then imaginary part, descending): real part
    #[fmi(calculated_parameter, fixed, unit = "rad/s")]
    pub pole4_re: f64,
    /// Closed-loop pole 4: imaginary part
    #[fmi(calculated_parameter, fixed, unit = "rad/s")]
    pub pole4_im: f64,
}

impl SuspensionController {
    fn plant(&self) -> Ase {
        Ase {
            ms: self.ms,
            mus: self.mus,
            ks: self.ks,
            kus: self.kus,
            bs: self.bs,
            bus: self.bus,
        }
    }

    fn requested_poles(&self) -> [Complex<f64>; 4] {
        [
            Complex::new(self.p1_re, self.p1_im),
            Complex::new(self.p2_re, self.p2_im),
            Complex::new(self.p3_re, self.p3_im),
            Complex::new(self.p4_re, self.p4_im),
        ]
    }

    fn manual_gain(&self) -> [f64; 4] {
        [
            self.k1_manual,
            self.k2_manual,
            self.k3_manual,
            self.k4_manual,
        ]
    }

    /// A and the Fc column of B of the design model.
    fn design_model(&self) -> (Matrix, Matrix) {
        let p = self.plant();
        let a = p.a();
        let b = p.b_fc(self.actuator_gain);
        (
            Matrix::from_column_slice(4, 4, a.as_slice()),
            Matrix::from_column_slice(4, 1, b.as_slice()),
        )
    }

    /// K and the closed-loop poles for the mode, or the reason there is no (stable) design.
    fn design(&self, ctx: &Context) -> Result<([f64; 4], Vec<Complex<f64>>), String> {
        let (a, b) = self.design_model();
        let mode = self.mode;
        let fail = |e: ControlError| {
            let hint = if self.actuator_gain == 0.0 {
                " (actuator_gain = 0: the actuator has no authority)"
            } else {
                ""
            };
            format!("{mode:?} design: {e}{hint}")
        };
        let gain = |k: &Matrix| [k[(0, 0)], k[(0, 1)], k[(0, 2)], k[(0, 3)]];
        match mode {
            ControlMode::Off => Ok(([0.0; 4], eigenvalues(&a).map_err(fail)?)),
            ControlMode::ManualGain => {
                let k = self.manual_gain();
                let km = Matrix::from_row_slice(1, 4, &k);
                let poles = eigenvalues(&(&a - &b * km)).map_err(fail)?;
                if !is_stable(&poles) {
                    return Err(fail(ControlError::Unstable(format!(
                        "K = [{}, {}, {}, {}] gives the design model the closed-loop pole s = {} (real part >= 0)",
                        k[0],
                        k[1],
                        k[2],
                        k[3],
                        fmt_pole(poles[0])
                    ))));
                }
                Ok((k, poles))
            }
            ControlMode::PolePlacement => {
                check_controllable(&a, &b).map_err(fail)?;
                let p = place(&a, &b, &self.requested_poles()).map_err(fail)?;
                ctx.log_event(&format!(
                    "PolePlacement: K = {:?}, condition number of the scaled controllability matrix {:.3e}, largest pole error {:.3e}",
                    gain(&p.k),
                    p.condition,
                    p.max_pole_error
                ));
                Ok((gain(&p.k), p.poles))
            }
            ControlMode::LQR => {
                check_controllable(&a, &b).map_err(fail)?;
                let q = Matrix::from_diagonal(&nalgebra::DVector::from_row_slice(&[
                    self.q1, self.q2, self.q3, self.q4,
                ]));
                let r = Matrix::from_element(1, 1, self.r);
                let l = lqr(&a, &b, &q, &r).map_err(fail)?;
                ctx.log_event(&format!(
                    "LQR: K = {:?}; Riccati equation by the matrix sign function ({} iterations) and Newton-Kleinman refinement ({} steps), relative residual {:.3e}",
                    gain(&l.k),
                    l.care.sign_iterations,
                    l.care.newton_iterations,
                    l.care.residual
                ));
                Ok((gain(&l.k), l.poles))
            }
        }
    }
}

impl Model for SuspensionController {
    const MODEL_IDENTIFIER: &'static str = "SuspensionController";
    const DESCRIPTION: &'static str =
        "Full-state feedback Fc = -K x for the active suspension (lab experiment 10): K off, manual, by pole placement or by LQR on the design model; K and the closed-loop poles as calculated parameters";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(5.0);
    const DOCUMENTATION: &'static str = include_str!("../documentation.html");

    fn validate(&self) -> Result<(), String> {
        self.plant().validate()?;
        finite("actuator_gain", self.actuator_gain, "")?;
        finite("Fc_max", self.fc_max, "N")?;
        if self.fc_max < 0.0 {
            return Err(format!(
                "Fc_max = {} N is invalid: the force limit must be >= 0 (0 = no limit)",
                self.fc_max
            ));
        }
        for (i, k) in self.manual_gain().iter().enumerate() {
            finite(&format!("K{}_manual", i + 1), *k, "")?;
        }
        match self.mode {
            ControlMode::LQR => {
                for (i, q) in [self.q1, self.q2, self.q3, self.q4].iter().enumerate() {
                    if !(q.is_finite() && *q >= 0.0) {
                        return Err(format!(
                            "q{} = {q} is invalid: Q = diag(q1..q4) must be positive semidefinite (finite q >= 0)",
                            i + 1
                        ));
                    }
                }
                if !(self.r.is_finite() && self.r > 0.0) {
                    return Err(format!(
                        "R = {} is invalid: the control weight must be finite and > 0 (positive definite)",
                        self.r
                    ));
                }
            }
            ControlMode::PolePlacement => {
                let poles = self.requested_poles();
                for (i, p) in poles.iter().enumerate() {
                    finite(&format!("p{}_re", i + 1), p.re, "rad/s")?;
                    finite(&format!("p{}_im", i + 1), p.im, "rad/s")?;
                    if p.re >= 0.0 {
                        return Err(format!(
                            "p{}_re = {} rad/s is invalid: the requested pole p{} = {} must have a negative real part (unstable design)",
                            i + 1,
                            p.re,
                            i + 1,
                            fmt_pole(*p)
                        ));
                    }
                }
                control::check_conjugate_pairs(&poles).map_err(|e| {
                    format!("p1..p4 are invalid: {e} (set p_re and p_im of both poles of a pair)")
                })?;
            }
            ControlMode::Off | ControlMode::ManualGain => {}
        }
        Ok(())
    }

    fn initialize(&mut self, ctx: &Context) -> Result<(), String> {
        let (k, poles) = self.design(ctx)?;
        [self.k1, self.k2, self.k3, self.k4] = k;
        let parts: Vec<(f64, f64)> = poles.iter().map(|p| (p.re, p.im)).collect();
        [
            (self.pole1_re, self.pole1_im),
            (self.pole2_re, self.pole2_im),
            (self.pole3_re, self.pole3_im),
            (self.pole4_re, self.pole4_im),
        ] = [parts[0], parts[1], parts[2], parts[3]];
        self.update_outputs(ctx.start_time);
        Ok(())
    }

    fn update_outputs(&mut self, _time: f64) {
        let f = -(self.k1 * self.x1 + self.k2 * self.x2 + self.k3 * self.x3 + self.k4 * self.x4);
        // no "-0" (Off mode: exactly 0 N)
        let f = if f == 0.0 { 0.0 } else { f };
        self.fc = if self.fc_max > 0.0 {
            f.clamp(-self.fc_max, self.fc_max)
        } else {
            f
        };
    }
}

export_fmu!(SuspensionController);

#[cfg(test)]
mod tests;
