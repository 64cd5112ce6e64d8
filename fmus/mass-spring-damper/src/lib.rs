//! The `MassSpringDamper` FMU (lab experiment 2): a mass on a spring and damper whose other
//! end (the base) moves. The physics is `suspension::Sdof`; this crate only adapts it.

use fmi2_export::{
    export_fmu, Context, DefaultExperiment, Integrator, Model, ModelVariables, OdeModel,
    StepOutcome,
};
use ode::OdeSystem;
use serde::{Deserialize, Serialize};
use suspension::{Sdof, SdofOde};

#[derive(ModelVariables, Clone, Serialize, Deserialize)]
pub struct MassSpringDamper {
    /// Mass (must be > 0)
    #[fmi(parameter, fixed, unit = "kg", start = Sdof::LAB.m)]
    pub m: f64,
    /// Spring stiffness (must be > 0)
    #[fmi(parameter, fixed, unit = "N/m", start = Sdof::LAB.k)]
    pub k: f64,
    /// Damping coefficient (>= 0); c < c_critical under-damped, = critically damped, > over-damped
    #[fmi(parameter, fixed, unit = "N.s/m", start = Sdof::LAB.c)]
    pub c: f64,
    /// Initial displacement of the mass from static equilibrium
    #[fmi(parameter, fixed, unit = "m", start = 0.0)]
    pub x0: f64,
    /// Initial velocity of the mass
    #[fmi(parameter, fixed, unit = "m/s", start = 0.0)]
    pub v0: f64,
    /// Base displacement (held over each communication step)
    #[fmi(input, unit = "m", start = 0.0)]
    pub x_base: f64,
    /// Base velocity seen by the damper (leave 0 for a spring-only base drive)
    #[fmi(input, unit = "m/s", start = 0.0)]
    pub v_base: f64,
    /// Displacement of the mass from static equilibrium
    #[fmi(output, unit = "m", depends_on = "")]
    pub x: f64,
    /// Velocity of the mass
    #[fmi(output, unit = "m/s", depends_on = "", derivative_of = "x")]
    pub v: f64,
    /// Acceleration of the mass
    #[fmi(
        output,
        unit = "m/s2",
        depends_on = "x_base v_base",
        derivative_of = "v"
    )]
    pub a: f64,
    /// Critical damping 2 sqrt(k m)
    #[fmi(calculated_parameter, fixed, unit = "N.s/m")]
    pub c_critical: f64,
    /// Damping ratio c / c_critical
    #[fmi(calculated_parameter, fixed, unit = "1")]
    pub zeta: f64,
    /// The core's integrator (step-size controller), set up at initialization.
    integrator: Integrator,
}

impl MassSpringDamper {
    fn physics(&self) -> Sdof {
        Sdof {
            m: self.m,
            k: self.k,
            c: self.c,
        }
    }
}

impl Model for MassSpringDamper {
    const MODEL_IDENTIFIER: &'static str = "MassSpringDamper";
    const DESCRIPTION: &'static str =
        "Single-DOF mass-spring-damper on a moving base (lab experiment 2): m x'' = -k (x - x_base) - c (v - v_base)";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(5.0);
    const DOCUMENTATION: &'static str = include_str!("../documentation.html");

    fn validate(&self) -> Result<(), String> {
        self.physics().validate()
    }

    fn initialize(&mut self, ctx: &Context) -> Result<(), String> {
        let p = self.physics();
        self.c_critical = p.critical_damping();
        self.zeta = p.damping_ratio();
        self.initialize_states(ctx);
        Ok(())
    }

    fn update_outputs(&mut self, _time: f64) {
        self.a = self
            .physics()
            .acceleration(self.x, self.v, self.x_base, self.v_base);
    }

    fn do_step(&mut self, ctx: &Context, time: f64, step: f64) -> Result<StepOutcome, String> {
        self.integrate_step(ctx, time, step)
    }
}

impl OdeModel<2> for MassSpringDamper {
    fn states(&self) -> [f64; 2] {
        [self.x, self.v]
    }

    fn set_states(&mut self, x: [f64; 2]) {
        [self.x, self.v] = x;
    }

    fn start_states(&self) -> [f64; 2] {
        [self.x0, self.v0]
    }

    fn derivatives(&self, time: f64, x: &[f64; 2]) -> [f64; 2] {
        let ode = SdofOde {
            p: self.physics(),
            x_base: self.x_base,
            v_base: self.v_base,
        };
        ode.derivatives(time, x)
    }

    fn integrator(&mut self) -> &mut Integrator {
        &mut self.integrator
    }
}

export_fmu!(MassSpringDamper);

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::ffi::Status;
    use fmi2_export::testing::Harness;
    use suspension::analytic::sdof_base_step_response;

    /// Base step of 0.05 m through the FMU at communication step `h`, against the closed form.
    fn max_step_error(c: f64, h: f64, stop: f64) -> f64 {
        let f = Harness::<MassSpringDamper>::new("msd");
        assert_eq!(f.set_real("c", c), Status::Ok);
        assert_eq!(f.set_real("x_base", 0.05), Status::Ok);
        f.init();
        let (m, k) = (Sdof::LAB.m, Sdof::LAB.k);
        let n = (stop / h).round() as usize;
        let mut worst: f64 = 0.0;
        for i in 0..n {
            assert_eq!(f.step(i as f64 * h, h), Status::Ok);
            let t = (i + 1) as f64 * h;
            let (x, v, a) = sdof_base_step_response(m, c, k, 0.05, t);
            worst = worst
                .max((f.real("x") - x).abs())
                .max((f.real("v") - v).abs())
                .max((f.real("a") - a).abs() / 100.0);
        }
        worst
    }

    #[test]
    fn base_step_matches_closed_form_in_all_damping_regimes_and_step_sizes() {
        let critical = 2.0 * (Sdof::LAB.k * Sdof::LAB.m).sqrt();
        for c in [1000.0, critical, 15000.0] {
            for h in [1e-4, 1e-2, 0.25] {
                let e = max_step_error(c, h, 2.0);
                assert!(e < 1e-8, "c = {c}, h = {h}: error {e}");
            }
        }
    }

    #[test]
    fn the_model_exchange_interface_is_the_ode_the_fmu_integrates() {
        fmi2_export::testing::check_model_exchange::<MassSpringDamper, 2>(&[
            ("x_base", 0.02),
            ("v_base", 0.1),
        ]);
    }

    #[test]
    fn calculated_parameters_are_the_lab_values() {
        let f = Harness::<MassSpringDamper>::new("msd");
        f.init();
        // the manual: c_c = 2 m sqrt(k/m) = 6909 N.s/m (rounded)
        assert!((f.real("c_critical") - 6908.994).abs() < 1e-3);
        assert!((f.real("zeta") - 1000.0 / 6908.994).abs() < 1e-7);
    }

    #[test]
    fn direct_feedthrough_of_the_base_input() {
        let f = Harness::<MassSpringDamper>::new("msd");
        f.init();
        assert_eq!(f.real("a"), 0.0);
        f.set_real("x_base", 0.01);
        f.set_real("v_base", 0.1);
        // a = (k x_base + c v_base) / m with the mass at rest
        assert!((f.real("a") - (26519.0 * 0.01 + 1000.0 * 0.1) / 450.0).abs() < 1e-12);
        assert_eq!(f.real("x"), 0.0);
    }

    #[test]
    fn physically_invalid_parameters_are_refused_by_name() {
        for (name, value) in [("m", -1.0), ("k", 0.0), ("c", -5.0)] {
            let f = Harness::<MassSpringDamper>::new("bad");
            assert_eq!(f.set_real(name, value), Status::Ok);
            f.setup(None, 0.0);
            f.enter();
            assert_eq!(f.exit(), Status::Error);
            let e = f.last_error();
            assert!(e.contains(&format!("{name} = ")), "{e}");
        }
    }
}
