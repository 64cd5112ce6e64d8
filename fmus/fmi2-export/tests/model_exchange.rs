//! The Model Exchange export: a decay x' = (u - x)/tau declared with its derivative variable,
//! integrated through the ME functions against its closed form, the ME state machine and
//! argument checks, and the modelDescription it generates.

use fmi2_export::ffi::*;
use fmi2_export::testing::{self, Harness};
use fmi2_export::{
    abi, Context, DefaultExperiment, Integrator, Model, ModelVariables, OdeModel, StepOutcome,
};
use serde::{Deserialize, Serialize};

#[derive(ModelVariables, Clone, Serialize, Deserialize)]
struct Lag {
    #[fmi(parameter, fixed, unit = "s", start = 0.5)]
    tau: f64,
    #[fmi(parameter, fixed, start = 1.0)]
    x0: f64,
    #[fmi(input, start = 0.0)]
    u: f64,
    /// The state
    #[fmi(output, depends_on = "", nominal = 2.0)]
    x: f64,
    /// Its derivative
    #[fmi(local, name = "der(x)", derivative_of = "x")]
    der_x: f64,
    /// An output with direct feedthrough
    #[fmi(output, depends_on = "u")]
    y: f64,
    integrator: Integrator,
}

impl Model for Lag {
    const MODEL_IDENTIFIER: &'static str = "Lag";
    const DESCRIPTION: &'static str = "x' = (u - x)/tau";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(1.0);
    const DOCUMENTATION: &'static str = "<p>test</p>";

    fn initialize(&mut self, ctx: &Context) -> Result<(), String> {
        self.initialize_states(ctx);
        Ok(())
    }
    fn update_outputs(&mut self, _time: f64) {
        self.der_x = self.derivatives(0.0, &[self.x])[0];
        self.y = self.x + self.u;
    }
    fn do_step(&mut self, ctx: &Context, time: f64, step: f64) -> Result<StepOutcome, String> {
        self.integrate_step(ctx, time, step)
    }
}

impl OdeModel<1> for Lag {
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
        [(self.u - x[0]) / self.tau]
    }
    fn integrator(&mut self) -> &mut Integrator {
        &mut self.integrator
    }
}

type Fmu = Harness<Lag>;

#[test]
fn an_importer_integrating_the_derivatives_gets_the_closed_form() {
    let f = Fmu::new_me("lag");
    f.set_real("u", 0.4);
    f.init();
    f.enter_continuous_time();
    // classical RK4 through fmi2SetTime / fmi2SetContinuousStates / fmi2GetDerivatives
    let (h, mut t) = (1e-3, 0.0);
    let (_, x) = f.states(1);
    let mut x = x[0];
    let der = |t: f64, x: f64| {
        assert_eq!(f.set_time(t), Status::Ok);
        assert_eq!(f.set_states(&[x]), Status::Ok);
        let (s, dx) = f.derivatives(1);
        assert_eq!(s, Status::Ok);
        dx[0]
    };
    for _ in 0..1000 {
        let k1 = der(t, x);
        let k2 = der(t + h / 2.0, x + h / 2.0 * k1);
        let k3 = der(t + h / 2.0, x + h / 2.0 * k2);
        let k4 = der(t + h, x + h * k3);
        x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        t += h;
        let mut event = fmi2True;
        let mut terminate = fmi2True;
        let s = unsafe {
            abi::me::completed_integrator_step::<Lag, _>(f.c, fmi2True, &mut event, &mut terminate)
        };
        assert_eq!((s, event, terminate), (Status::Ok, fmi2False, fmi2False));
    }
    assert_eq!(f.set_states(&[x]), Status::Ok);
    // x = u + (x0 - u) e^(-t/tau)
    let want = 0.4 + 0.6 * (-1.0f64 / 0.5).exp();
    assert!((x - want).abs() < 1e-12, "{x} vs {want}");
    assert!((f.real("x") - want).abs() < 1e-12);
    assert!((f.real("y") - (want + 0.4)).abs() < 1e-12);
    let mut nominal = [0.0];
    let s =
        unsafe { abi::me::get_nominals_of_continuous_states::<Lag>(f.c, nominal.as_mut_ptr(), 1) };
    assert_eq!((s, nominal), (Status::Ok, [2.0]));
    assert_eq!(unsafe { abi::me::enter_event_mode::<Lag>(f.c) }, Status::Ok);
    assert_eq!(unsafe { abi::terminate::<Lag>(f.c) }, Status::Ok);
}

#[test]
fn the_me_interface_is_the_odemodel() {
    testing::check_model_exchange::<Lag, 1>(&[("u", 0.3)]);
}

#[test]
fn calls_out_of_the_me_state_order_are_refused_with_a_message() {
    let f = Fmu::new_me("lag");
    // before initialization
    assert_eq!(f.set_time(1.0), Status::Error);
    assert!(f
        .last_error()
        .contains("fmi2SetTime: not allowed in state Instantiated"));
    f.init();
    // Event Mode after initialization: no states set there, no fmi2DoStep at all
    assert_eq!(f.set_states(&[0.5]), Status::Error);
    assert!(f.last_error().contains("not allowed in state EventMode"));
    assert_eq!(f.step(0.0, 0.1), Status::Error);
    assert!(f
        .last_error()
        .contains("fmi2DoStep: not allowed in state EventMode"));
    f.enter_continuous_time();
    let mut info = fmi2EventInfo::default();
    let s = unsafe { abi::me::new_discrete_states::<Lag>(f.c, &mut info) };
    assert_eq!(s, Status::Error);
    assert!(f
        .last_error()
        .contains("fmi2NewDiscreteStates: not allowed in state ContinuousTimeMode"));
    // parameters only in Event Mode; inputs are fine
    assert_eq!(f.set_real("tau", 2.0), Status::Error);
    assert!(f.last_error().contains("cannot be set"));
    assert_eq!(f.set_real("u", 2.0), Status::Ok);
}

#[test]
fn bad_me_arguments_are_refused_with_a_message() {
    let f = Fmu::new_me("lag");
    f.init();
    f.enter_continuous_time();
    // wrong nx
    assert_eq!(f.set_states(&[0.1, 0.2]), Status::Error);
    assert!(f
        .last_error()
        .contains("nx = 2, but Lag has 1 continuous states"));
    assert_eq!(f.derivatives(3).0, Status::Error);
    assert!(f.last_error().contains("nx = 3"));
    assert_eq!(f.states(0).0, Status::Error);
    // null pointers
    let s = unsafe { abi::me::get_derivatives::<Lag>(f.c, std::ptr::null_mut(), 1) };
    assert_eq!(s, Status::Error);
    assert!(f.last_error().contains("derivatives is NULL"));
    let s = unsafe { abi::me::set_continuous_states::<Lag>(f.c, std::ptr::null(), 1) };
    assert_eq!(s, Status::Error);
    assert!(f.last_error().contains("x is NULL"));
    let s = unsafe {
        abi::me::completed_integrator_step::<Lag, fmi2Boolean>(
            f.c,
            fmi2True,
            std::ptr::null_mut(),
            std::ptr::null_mut(),
        )
    };
    assert_eq!(s, Status::Error);
    let s =
        unsafe { abi::me::get_derivatives::<Lag>(std::ptr::null_mut(), std::ptr::null_mut(), 1) };
    assert_eq!(s, Status::Error);
    // non-finite values
    assert_eq!(f.set_states(&[f64::NAN]), Status::Error);
    assert!(f.last_error().contains("(\"x\") = NaN refused"));
    assert_eq!(f.set_time(f64::INFINITY), Status::Error);
    // no event indicators
    let s = unsafe { abi::me::get_event_indicators::<Lag>(f.c, std::ptr::null_mut(), 0) };
    assert_eq!(s, Status::Ok);
    let mut z = [0.0];
    let s = unsafe { abi::me::get_event_indicators::<Lag>(f.c, z.as_mut_ptr(), 1) };
    assert_eq!(s, Status::Error);
    assert!(f.last_error().contains("no event indicators"));
}

#[test]
fn me_functions_on_a_co_simulation_instance_are_refused() {
    let f = Fmu::new("lag");
    f.init();
    assert_eq!(f.set_time(0.0), Status::Error);
    assert!(f.last_error().contains("instantiated as fmi2CoSimulation"));
    assert_eq!(f.step(0.0, 0.5), Status::Ok);
    assert!((f.real("x") - (0.0 + 1.0 * (-1.0f64).exp())).abs() < 1e-8);
}

#[test]
fn the_model_description_has_both_interfaces_and_the_derivatives() {
    let xml = fmi2_export::xml::model_description::<Lag>();
    assert!(
        xml.contains("<ModelExchange\n    modelIdentifier=\"Lag\""),
        "{xml}"
    );
    assert!(xml.contains("<CoSimulation\n    modelIdentifier=\"Lag\""));
    // der(x) is variable 5, the derivative of x (variable 4)
    assert!(xml.contains("<Real derivative=\"4\"/>"), "{xml}");
    assert!(xml.contains("<Derivatives>\n      <Unknown index=\"5\"/>\n    </Derivatives>"));
    // outputs also depend on the state; the state and its derivative are initial unknowns
    assert!(
        xml.contains("<Unknown index=\"4\" dependencies=\"4\"/>"),
        "{xml}"
    );
    assert!(
        xml.contains("<Unknown index=\"6\" dependencies=\"3 4\"/>"),
        "{xml}"
    );
    let initial = xml.split("<InitialUnknowns>").nth(1).unwrap();
    assert!(
        initial.contains("<Unknown index=\"4\"/>") && initial.contains("<Unknown index=\"5\"/>")
    );
}
