//! The `ActiveSuspension` FMU (lab experiment 10): the two-mass plant of the Quanser Active
//! Suspension Experiment in the lab's state-space form, with the actuator force `Fc` between
//! body and tyre. Physics: `suspension::ase`.

use fmi2_export::{export_fmu, Context, DefaultExperiment, Model, ModelVariables, StepOutcome};
use nalgebra::{SMatrix, Vector3, Vector4};
use serde::{Deserialize, Serialize};
use suspension::Ase;

#[derive(ModelVariables, Clone, Serialize, Deserialize)]
pub struct ActiveSuspension {
    /// Sprung mass (vehicle body, top plate); default of the Quanser ASE's order (issue 6)
    #[fmi(parameter, fixed, name = "Ms", unit = "kg", start = Ase::QUANSER.ms)]
    pub ms: f64,
    /// Unsprung mass (tyre, middle plate)
    #[fmi(parameter, fixed, name = "Mus", unit = "kg", start = Ase::QUANSER.mus)]
    pub mus: f64,
    /// Suspension spring stiffness (between body and tyre)
    #[fmi(parameter, fixed, name = "Ks", unit = "N/m", start = Ase::QUANSER.ks)]
    pub ks: f64,
    /// Tyre spring stiffness (between tyre and road)
    #[fmi(parameter, fixed, name = "Kus", unit = "N/m", start = Ase::QUANSER.kus)]
    pub kus: f64,
    /// Suspension damping (between body and tyre)
    #[fmi(parameter, fixed, name = "Bs", unit = "N.s/m", start = Ase::QUANSER.bs)]
    pub bs: f64,
    /// Tyre damping (between tyre and road)
    #[fmi(parameter, fixed, name = "Bus", unit = "N.s/m", start = Ase::QUANSER.bus)]
    pub bus: f64,
    /// Initial suspension travel x1 = zs - zus (from static equilibrium)
    #[fmi(parameter, fixed, unit = "m", start = 0.0)]
    pub x1_0: f64,
    /// Initial body velocity x2
    #[fmi(parameter, fixed, unit = "m/s", start = 0.0)]
    pub x2_0: f64,
    /// Initial tyre deflection x3 = zus - zr (relative to the road height zr at the start time)
    #[fmi(parameter, fixed, unit = "m", start = 0.0)]
    pub x3_0: f64,
    /// Initial tyre (wheel) velocity x4
    #[fmi(parameter, fixed, unit = "m/s", start = 0.0)]
    pub x4_0: f64,
    /// Road height under the tyre (held over each communication step; may jump, e.g. a square road)
    #[fmi(input, unit = "m", start = 0.0)]
    pub zr: f64,
    /// Road height rate, seen by the tyre damper Bus (0 for a piecewise-constant road)
    #[fmi(input, unit = "m/s", start = 0.0)]
    pub zr_dot: f64,
    /// Actuator force between body and tyre, positive pushing them apart (body up, tyre down)
    #[fmi(input, name = "Fc", unit = "N", start = 0.0)]
    pub fc: f64,
    /// State x1 = zs - zus: suspension travel (positive: extension)
    #[fmi(output, unit = "m", depends_on = "")]
    pub x1: f64,
    /// State x2 = d zs/dt: body (sprung-mass) velocity
    #[fmi(output, unit = "m/s", depends_on = "", derivative_of = "zs")]
    pub x2: f64,
    /// State x3 = zus - zr: tyre deflection (negative: compression beyond static)
    #[fmi(output, unit = "m", depends_on = "zr")]
    pub x3: f64,
    /// State x4 = d zus/dt: tyre (unsprung-mass) velocity
    #[fmi(output, unit = "m/s", depends_on = "", derivative_of = "zus")]
    pub x4: f64,
    /// Body (sprung-mass, top plate) position from static equilibrium
    #[fmi(output, unit = "m", depends_on = "")]
    pub zs: f64,
    /// Tyre (unsprung-mass, middle plate) position from static equilibrium
    #[fmi(output, unit = "m", depends_on = "")]
    pub zus: f64,
    /// Body (sprung-mass) acceleration (-Ks x1 - Bs (x2 - x4) + Fc) / Ms
    #[fmi(output, unit = "m/s2", depends_on = "Fc", derivative_of = "x2")]
    pub acc_s: f64,
    /// Tyre (unsprung-mass) acceleration (Ks x1 + Bs (x2 - x4) - Kus x3 - Bus (x4 - zr_dot) - Fc) / Mus: the derivative of x4 for Model Exchange
    #[fmi(local, unit = "m/s2", derivative_of = "x4")]
    pub acc_us: f64,
    /// State matrix entry A(row 1, column 1) = 0 (1/s): d x1/dt per unit of x1
    #[fmi(calculated_parameter, fixed, name = "A11")]
    pub a11: f64,
    /// State matrix entry A(row 1, column 2) = 1 (1): d x1/dt per unit of x2
    #[fmi(calculated_parameter, fixed, name = "A12")]
    pub a12: f64,
    /// State matrix entry A(row 1, column 3) = 0 (1/s): d x1/dt per unit of x3
    #[fmi(calculated_parameter, fixed, name = "A13")]
    pub a13: f64,
    /// State matrix entry A(row 1, column 4) = -1 (1): d x1/dt per unit of x4
    #[fmi(calculated_parameter, fixed, name = "A14")]
    pub a14: f64,
    /// State matrix entry A(row 2, column 1) = -Ks/Ms (1/s2): d x2/dt per unit of x1
    #[fmi(calculated_parameter, fixed, name = "A21")]
    pub a21: f64,
    /// State matrix entry A(row 2, column 2) = -Bs/Ms (1/s): d x2/dt per unit of x2
    #[fmi(calculated_parameter, fixed, name = "A22")]
    pub a22: f64,
    /// State matrix entry A(row 2, column 3) = 0 (1/s2): d x2/dt per unit of x3
    #[fmi(calculated_parameter, fixed, name = "A23")]
    pub a23: f64,
    /// State matrix entry A(row 2, column 4) = Bs/Ms (1/s): d x2/dt per unit of x4
    #[fmi(calculated_parameter, fixed, name = "A24")]
    pub a24: f64,
    /// State matrix entry A(row 3, column 1) = 0 (1/s): d x3/dt per unit of x1
    #[fmi(calculated_parameter, fixed, name = "A31")]
    pub a31: f64,
    /// State matrix entry A(row 3, column 2) = 0 (1): d x3/dt per unit of x2
    #[fmi(calculated_parameter, fixed, name = "A32")]
    pub a32: f64,
    /// State matrix entry A(row 3, column 3) = 0 (1/s): d x3/dt per unit of x3
    #[fmi(calculated_parameter, fixed, name = "A33")]
    pub a33: f64,
    /// State matrix entry A(row 3, column 4) = 1 (1): d x3/dt per unit of x4
    #[fmi(calculated_parameter, fixed, name = "A34")]
    pub a34: f64,
    /// State matrix entry A(row 4, column 1) = Ks/Mus (1/s2): d x4/dt per unit of x1
    #[fmi(calculated_parameter, fixed, name = "A41")]
    pub a41: f64,
    /// State matrix entry A(row 4, column 2) = Bs/Mus (1/s): d x4/dt per unit of x2
    #[fmi(calculated_parameter, fixed, name = "A42")]
    pub a42: f64,
    /// State matrix entry A(row 4, column 3) = -Kus/Mus (1/s2): d x4/dt per unit of x3
    #[fmi(calculated_parameter, fixed, name = "A43")]
    pub a43: f64,
    /// State matrix entry A(row 4, column 4) = -(Bs+Bus)/Mus (1/s): d x4/dt per unit of x4
    #[fmi(calculated_parameter, fixed, name = "A44")]
    pub a44: f64,
    /// Input matrix entry B(row 1, column 1) = 0 (1): d x1/dt per unit of zr_dot (column 1 zr_dot, column 2 Fc)
    #[fmi(calculated_parameter, fixed, name = "B11")]
    pub b11: f64,
    /// Input matrix entry B(row 1, column 2) = 0 (m/(N.s)): d x1/dt per unit of Fc (column 1 zr_dot, column 2 Fc)
    #[fmi(calculated_parameter, fixed, name = "B12")]
    pub b12: f64,
    /// Input matrix entry B(row 2, column 1) = 0 (1/s): d x2/dt per unit of zr_dot (column 1 zr_dot, column 2 Fc)
    #[fmi(calculated_parameter, fixed, name = "B21")]
    pub b21: f64,
    /// Input matrix entry B(row 2, column 2) = 1/Ms (1/kg): d x2/dt per unit of Fc (column 1 zr_dot, column 2 Fc)
    #[fmi(calculated_parameter, fixed, name = "B22")]
    pub b22: f64,
    /// Input matrix entry B(row 3, column 1) = -1 (1): d x3/dt per unit of zr_dot (column 1 zr_dot, column 2 Fc)
    #[fmi(calculated_parameter, fixed, name = "B31")]
    pub b31: f64,
    /// Input matrix entry B(row 3, column 2) = 0 (m/(N.s)): d x3/dt per unit of Fc (column 1 zr_dot, column 2 Fc)
    #[fmi(calculated_parameter, fixed, name = "B32")]
    pub b32: f64,
    /// Input matrix entry B(row 4, column 1) = Bus/Mus (1/s): d x4/dt per unit of zr_dot (column 1 zr_dot, column 2 Fc)
    #[fmi(calculated_parameter, fixed, name = "B41")]
    pub b41: f64,
    /// Input matrix entry B(row 4, column 2) = -1/Mus (1/kg): d x4/dt per unit of Fc (column 1 zr_dot, column 2 Fc)
    #[fmi(calculated_parameter, fixed, name = "B42")]
    pub b42: f64,
    /// Exact discretization for the last step size (not part of the FMU state: recomputed).
    #[serde(skip)]
    discrete: Option<Discrete>,
}

/// y(t + h) = phi y(t) + gamma u for inputs u = [zr, zr_dot, Fc] held over the step.
#[derive(Clone)]
struct Discrete {
    h: f64,
    phi: SMatrix<f64, 4, 4>,
    gamma: SMatrix<f64, 4, 3>,
}

impl ActiveSuspension {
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

    /// The absolute state y = [zs, zs', zus, zus'].
    fn y(&self) -> Vector4<f64> {
        Vector4::new(self.zs, self.x2, self.zus, self.x4)
    }

    fn set_y(&mut self, y: &Vector4<f64>) {
        self.zs = y[0];
        self.x2 = y[1];
        self.zus = y[2];
        self.x4 = y[3];
    }

    fn discretize(&self, h: f64) -> Discrete {
        let (aa, ba) = self.plant().absolute();
        let mut m = SMatrix::<f64, 7, 7>::zeros();
        m.fixed_view_mut::<4, 4>(0, 0).copy_from(&(aa * h));
        m.fixed_view_mut::<4, 3>(0, 4).copy_from(&(ba * h));
        let e = m.exp();
        Discrete {
            h,
            phi: e.fixed_view::<4, 4>(0, 0).into_owned(),
            gamma: e.fixed_view::<4, 3>(0, 4).into_owned(),
        }
    }
}

impl Model for ActiveSuspension {
    const MODEL_IDENTIFIER: &'static str = "ActiveSuspension";
    const DESCRIPTION: &'static str =
        "Active suspension plant (lab experiment 10, Quanser ASE-like): sprung and unsprung mass, suspension and tyre spring-dampers, actuator force Fc between body and tyre; states x1..x4, A and B as calculated parameters";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(5.0);
    const DOCUMENTATION: &'static str = include_str!("../documentation.html");

    fn validate(&self) -> Result<(), String> {
        self.plant().validate()?;
        for (name, v, unit) in [
            ("x1_0", self.x1_0, "m"),
            ("x2_0", self.x2_0, "m/s"),
            ("x3_0", self.x3_0, "m"),
            ("x4_0", self.x4_0, "m/s"),
        ] {
            if !v.is_finite() {
                return Err(format!("{name} = {v} {unit} is invalid: must be finite"));
            }
        }
        Ok(())
    }

    fn initialize(&mut self, ctx: &Context) -> Result<(), String> {
        let p = self.plant();
        let (a, b) = (p.a(), p.b());
        self.a11 = a[(0, 0)];
        self.a12 = a[(0, 1)];
        self.a13 = a[(0, 2)];
        self.a14 = a[(0, 3)];
        self.a21 = a[(1, 0)];
        self.a22 = a[(1, 1)];
        self.a23 = a[(1, 2)];
        self.a24 = a[(1, 3)];
        self.a31 = a[(2, 0)];
        self.a32 = a[(2, 1)];
        self.a33 = a[(2, 2)];
        self.a34 = a[(2, 3)];
        self.a41 = a[(3, 0)];
        self.a42 = a[(3, 1)];
        self.a43 = a[(3, 2)];
        self.a44 = a[(3, 3)];
        self.b11 = b[(0, 0)];
        self.b12 = b[(0, 1)];
        self.b21 = b[(1, 0)];
        self.b22 = b[(1, 1)];
        self.b31 = b[(2, 0)];
        self.b32 = b[(2, 1)];
        self.b41 = b[(3, 0)];
        self.b42 = b[(3, 1)];
        self.zus = self.x3_0 + self.zr;
        self.zs = self.x1_0 + self.zus;
        self.x2 = self.x2_0;
        self.x4 = self.x4_0;
        self.discrete = None;
        self.update_outputs(ctx.start_time);
        Ok(())
    }

    fn update_outputs(&mut self, _time: f64) {
        self.x1 = self.zs - self.zus;
        self.x3 = self.zus - self.zr;
        let x = [self.x1, self.x2, self.x3, self.x4];
        self.acc_s = self.plant().acc_s(&x, self.fc);
        self.acc_us = self.plant().acc_us(&x, self.zr_dot, self.fc);
    }

    fn do_step(&mut self, _ctx: &Context, time: f64, step: f64) -> Result<StepOutcome, String> {
        if self.discrete.as_ref().is_none_or(|d| d.h != step) {
            self.discrete = Some(self.discretize(step));
        }
        let d = self.discrete.as_ref().expect("just set");
        let y = d.phi * self.y() + d.gamma * Vector3::new(self.zr, self.zr_dot, self.fc);
        if !y.iter().all(|v| v.is_finite()) {
            return Err("the state became non-finite".into());
        }
        self.set_y(&y);
        self.update_outputs(time + step);
        Ok(StepOutcome::Completed)
    }
}

export_fmu!(ActiveSuspension);

#[cfg(test)]
mod tests;
