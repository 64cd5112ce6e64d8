//! The core's integration of an `OdeModel`: a decay x' = -x/tau + u with output y = 2 x,
//! against its closed form, with the importer's tolerance or the default.

use fmi2_export::ffi::Status;
use fmi2_export::testing::Harness;
use fmi2_export::{
    Context, DefaultExperiment, Integrator, Model, ModelVariables, OdeModel, StepOutcome,
};
use serde::{Deserialize, Serialize};

#[derive(ModelVariables, Clone, Serialize, Deserialize)]
struct Decay {
    #[fmi(parameter, fixed, unit = "s", start = 0.5)]
    tau: f64,
    #[fmi(parameter, fixed, start = 1.0)]
    x0: f64,
    #[fmi(input, start = 0.0)]
    u: f64,
    #[fmi(output, depends_on = "")]
    x: f64,
    #[fmi(output, depends_on = "")]
    y: f64,
    /// The relative tolerance the integrator was set up with (to check it)
    #[fmi(output, depends_on = "")]
    rtol: f64,
    integrator: Integrator,
}

impl Model for Decay {
    const MODEL_IDENTIFIER: &'static str = "Decay";
    const DESCRIPTION: &'static str = "x' = -x/tau + u";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(1.0);
    const DOCUMENTATION: &'static str = "<p>test</p>";

    fn initialize(&mut self, ctx: &Context) -> Result<(), String> {
        self.initialize_states(ctx);
        self.rtol = self.integrator.relative_tolerance();
        Ok(())
    }

    fn update_outputs(&mut self, _time: f64) {
        self.y = 2.0 * self.x;
    }

    fn do_step(&mut self, ctx: &Context, time: f64, step: f64) -> Result<StepOutcome, String> {
        self.integrate_step(ctx, time, step)
    }
}

impl OdeModel<1> for Decay {
    fn states(&self) -> [f64; 1] {
        [self.x]
    }
    fn set_states(&mut self, x: [f64; 1]) {
        self.x = x[0];
    }
    fn start_states(&self) -> [f64; 1] {
        [self.x0]
    }
    fn derivatives(&self, _time: f64, x: &[f64; 1]) -> [f64; 1] {
        [-x[0] / self.tau + self.u]
    }
    fn integrator(&mut self) -> &mut Integrator {
        &mut self.integrator
    }
}

#[test]
fn the_core_integrates_the_ode_and_updates_the_outputs() {
    let f = Harness::<Decay>::new("decay");
    f.set_real("u", 0.4);
    f.init();
    assert_eq!((f.real("x"), f.real("y")), (1.0, 2.0));
    let h = 0.05;
    for i in 0..20 {
        assert_eq!(f.step(i as f64 * h, h), Status::Ok);
        let t = (i + 1) as f64 * h;
        // x = x_inf + (x0 - x_inf) e^(-t/tau), x_inf = u tau
        let want = 0.2 + 0.8 * (-t / 0.5f64).exp();
        assert!((f.real("x") - want).abs() < 1e-9, "t {t}");
        assert_eq!(f.real("y"), 2.0 * f.real("x"));
    }
}

#[test]
fn the_integrator_uses_the_experiments_tolerance_else_the_default() {
    let f = Harness::<Decay>::new("decay");
    f.init();
    assert_eq!(f.real("rtol"), ode::FMU_DEFAULT_RTOL);
    let f = Harness::<Decay>::new("decay");
    assert_eq!(f.setup(Some(1e-4), 0.0), Status::Ok);
    assert_eq!(f.enter(), Status::Ok);
    assert_eq!(f.exit(), Status::Ok);
    assert_eq!(f.real("rtol"), 1e-4);
    // a looser tolerance, a (slightly) different but still close result
    f.step(0.0, 1.0);
    assert!((f.real("x") - (-2.0f64).exp()).abs() < 1e-3);
}
