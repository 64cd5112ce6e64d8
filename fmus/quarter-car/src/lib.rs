//! The `QuarterCar` FMU (lab experiment 3): sprung and unsprung mass, suspension spring and
//! damper, tyre spring and damper, driven by the road. Physics: `suspension::QuarterCar`.

use fmi2_export::{
    export_fmu, Context, DefaultExperiment, Integrator, Model, ModelVariables, OdeModel,
    StepOutcome,
};
use ode::OdeSystem;
use serde::{Deserialize, Serialize};
use suspension::{QuarterCar as Physics, QuarterCarOde};

#[derive(ModelVariables, Clone, Serialize, Deserialize)]
pub struct QuarterCar {
    /// Sprung mass (quarter of the body)
    #[fmi(parameter, fixed, unit = "kg", start = Physics::LAB.ms)]
    pub ms: f64,
    /// Unsprung mass (wheel, tyre, brake, half the suspension links)
    #[fmi(parameter, fixed, unit = "kg", start = Physics::LAB.mu)]
    pub mu: f64,
    /// Suspension spring stiffness
    #[fmi(parameter, fixed, unit = "N/m", start = Physics::LAB.ks)]
    pub ks: f64,
    /// Suspension damping (shock absorber)
    #[fmi(parameter, fixed, unit = "N.s/m", start = Physics::LAB.cs)]
    pub cs: f64,
    /// Tyre vertical stiffness
    #[fmi(parameter, fixed, unit = "N/m", start = Physics::LAB.kt)]
    pub kt: f64,
    /// Tyre vertical damping
    #[fmi(parameter, fixed, unit = "N.s/m", start = Physics::LAB.ct)]
    pub ct: f64,
    /// Gravity, for the static part of F_tyre only (displacements are from static equilibrium)
    #[fmi(parameter, fixed, unit = "m/s2", start = 9.81)]
    pub g: f64,
    /// Initial sprung-mass displacement from static equilibrium
    #[fmi(parameter, fixed, unit = "m", start = 0.0)]
    pub zs0: f64,
    /// Initial sprung-mass velocity
    #[fmi(parameter, fixed, unit = "m/s", start = 0.0)]
    pub vs0: f64,
    /// Initial unsprung-mass displacement from static equilibrium
    #[fmi(parameter, fixed, unit = "m", start = 0.0)]
    pub zu0: f64,
    /// Initial unsprung-mass velocity
    #[fmi(parameter, fixed, unit = "m/s", start = 0.0)]
    pub vu0: f64,
    /// Road height under the tyre (held over each communication step)
    #[fmi(input, unit = "m", start = 0.0)]
    pub zr: f64,
    /// Road height rate seen by the tyre damper
    #[fmi(input, unit = "m/s", start = 0.0)]
    pub zr_dot: f64,
    /// Sprung-mass (body) displacement from static equilibrium
    #[fmi(output, unit = "m", depends_on = "")]
    pub zs: f64,
    /// Unsprung-mass (wheel) displacement from static equilibrium
    #[fmi(output, unit = "m", depends_on = "")]
    pub zu: f64,
    /// Sprung-mass velocity
    #[fmi(output, unit = "m/s", depends_on = "", derivative_of = "zs")]
    pub vs: f64,
    /// Unsprung-mass velocity
    #[fmi(output, unit = "m/s", depends_on = "", derivative_of = "zu")]
    pub vu: f64,
    /// Sprung-mass (body) acceleration
    #[fmi(output, unit = "m/s2", depends_on = "", derivative_of = "vs")]
    pub acc_s: f64,
    /// Unsprung-mass (wheel) acceleration
    #[fmi(output, unit = "m/s2", depends_on = "zr zr_dot", derivative_of = "vu")]
    pub acc_u: f64,
    /// Suspension travel zs - zu (positive: extension)
    #[fmi(output, unit = "m", depends_on = "")]
    pub susp_travel: f64,
    /// Tyre deflection zu - zr (negative: compression beyond static)
    #[fmi(output, unit = "m", depends_on = "zr")]
    pub tyre_defl: f64,
    /// Vertical tyre contact force incl. static load (ms+mu) g, compression positive; < 0 means the linear model ignores a lift-off
    #[fmi(output, name = "F_tyre", unit = "N", depends_on = "zr zr_dot")]
    pub f_tyre: f64,
    /// The core's integrator (step-size controller), set up at initialization.
    integrator: Integrator,
}

impl QuarterCar {
    fn physics(&self) -> Physics {
        Physics {
            ms: self.ms,
            mu: self.mu,
            ks: self.ks,
            cs: self.cs,
            kt: self.kt,
            ct: self.ct,
        }
    }

    fn state(&self) -> [f64; 4] {
        [self.zs, self.vs, self.zu, self.vu]
    }
}

impl Model for QuarterCar {
    const MODEL_IDENTIFIER: &'static str = "QuarterCar";
    const DESCRIPTION: &'static str =
        "Quarter car (lab experiment 3): sprung and unsprung mass on suspension and tyre spring-dampers, driven by the road height";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(3.0);
    const DOCUMENTATION: &'static str = include_str!("../documentation.html");

    fn validate(&self) -> Result<(), String> {
        self.physics().validate()?;
        if !(self.g.is_finite() && self.g >= 0.0) {
            return Err(format!(
                "g = {} m/s2 is invalid: gravity must be finite and >= 0",
                self.g
            ));
        }
        Ok(())
    }

    fn initialize(&mut self, ctx: &Context) -> Result<(), String> {
        self.initialize_states(ctx);
        Ok(())
    }

    fn update_outputs(&mut self, _time: f64) {
        let p = self.physics();
        let y = self.state();
        let dy = p.derivatives(&y, self.zr, self.zr_dot);
        self.acc_s = dy[1];
        self.acc_u = dy[3];
        self.susp_travel = self.zs - self.zu;
        self.tyre_defl = self.zu - self.zr;
        self.f_tyre = p.static_wheel_load(self.g) + p.tyre_force_dynamic(&y, self.zr, self.zr_dot);
    }

    fn do_step(&mut self, ctx: &Context, time: f64, step: f64) -> Result<StepOutcome, String> {
        self.integrate_step(ctx, time, step)
    }
}

impl OdeModel<4> for QuarterCar {
    fn states(&self) -> [f64; 4] {
        self.state()
    }

    fn set_states(&mut self, x: [f64; 4]) {
        [self.zs, self.vs, self.zu, self.vu] = x;
    }

    fn start_states(&self) -> [f64; 4] {
        [self.zs0, self.vs0, self.zu0, self.vu0]
    }

    fn derivatives(&self, time: f64, x: &[f64; 4]) -> [f64; 4] {
        let ode = QuarterCarOde {
            p: self.physics(),
            zr: self.zr,
            zr_dot: self.zr_dot,
        };
        ode.derivatives(time, x)
    }

    fn integrator(&mut self) -> &mut Integrator {
        &mut self.integrator
    }
}

export_fmu!(QuarterCar);

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::ffi::Status;
    use fmi2_export::testing::Harness;
    use nalgebra::{SMatrix, Vector4};

    #[test]
    fn the_model_exchange_interface_is_the_ode_the_fmu_integrates() {
        fmi2_export::testing::check_model_exchange::<QuarterCar, 4>(&[
            ("zr", 0.01),
            ("zr_dot", 0.2),
        ]);
    }

    /// Exact step response of the linear model: zr held at `zr`, zr_dot at `zr_dot`, from rest,
    /// by the matrix exponential of the augmented system [[A, B u], [0, 0]].
    fn exact(t: f64, zr: f64, zr_dot: f64) -> Vector4<f64> {
        let (a, b) = Physics::LAB.state_space();
        let mut m = SMatrix::<f64, 5, 5>::zeros();
        for i in 0..4 {
            for j in 0..4 {
                m[(i, j)] = a[i][j] * t;
            }
            m[(i, 4)] = (b[i][0] * zr + b[i][1] * zr_dot) * t;
        }
        let e = m.exp();
        Vector4::new(e[(0, 4)], e[(1, 4)], e[(2, 4)], e[(3, 4)])
    }

    #[test]
    fn road_step_matches_the_matrix_exponential_at_any_step_size() {
        for (zr, zr_dot) in [(0.05, 0.0), (0.0, 0.2), (0.03, -0.1)] {
            for h in [1e-4, 1e-2, 0.3f64] {
                let f = Harness::<QuarterCar>::new("qc");
                f.set_real("zr", zr);
                f.set_real("zr_dot", zr_dot);
                f.init();
                let n = (1.5 / h).round() as usize;
                let every = (n / 20).max(1);
                for i in 0..n {
                    assert_eq!(f.step(i as f64 * h, h), Status::Ok);
                    if (i + 1) % every != 0 {
                        continue;
                    }
                    let x = exact((i + 1) as f64 * h, zr, zr_dot);
                    let got = Vector4::new(f.real("zs"), f.real("vs"), f.real("zu"), f.real("vu"));
                    let err = (got - x).amax();
                    assert!(err < 1e-8, "zr {zr}, zr_dot {zr_dot}, h {h}: error {err}");
                }
            }
        }
    }

    #[test]
    fn outputs_follow_their_definitions() {
        let f = Harness::<QuarterCar>::new("qc");
        f.set_real("zr", 0.05);
        f.set_real("zr_dot", 0.1);
        f.init();
        for i in 0..50 {
            f.step(i as f64 * 0.01, 0.01);
        }
        let (zs, zu, vs, vu) = (f.real("zs"), f.real("zu"), f.real("vs"), f.real("vu"));
        let p = Physics::LAB;
        assert_eq!(f.real("susp_travel"), zs - zu);
        assert_eq!(f.real("tyre_defl"), zu - 0.05);
        let f_tyre = (p.ms + p.mu) * 9.81 + p.kt * (0.05 - zu) + p.ct * (0.1 - vu);
        assert!((f.real("F_tyre") - f_tyre).abs() < 1e-9);
        // Newton on each mass with the forces written out
        let f_susp = p.ks * (zs - zu) + p.cs * (vs - vu);
        assert!((f.real("acc_s") + f_susp / p.ms).abs() < 1e-9);
        let f_dyn = f_tyre - (p.ms + p.mu) * 9.81;
        assert!((f.real("acc_u") - (f_susp + f_dyn) / p.mu).abs() < 1e-9);
    }

    #[test]
    fn at_rest_the_tyre_carries_the_static_load() {
        let f = Harness::<QuarterCar>::new("qc");
        f.init();
        assert!((f.real("F_tyre") - 236.0 * 9.81).abs() < 1e-9);
    }

    #[test]
    fn physically_invalid_parameters_are_refused_by_name() {
        for (name, value) in [("ms", 0.0), ("mu", -28.0), ("kt", 0.0), ("cs", -1.0)] {
            let f = Harness::<QuarterCar>::new("bad");
            f.set_real(name, value);
            f.setup(None, 0.0);
            f.enter();
            assert_eq!(f.exit(), Status::Error);
            let e = f.last_error();
            assert!(e.contains(&format!("{name} = ")), "{e}");
        }
    }
}
