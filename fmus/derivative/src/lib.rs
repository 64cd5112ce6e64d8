//! The `Derivative` FMU: `Modelica.Blocks.Continuous.Derivative`, the approximate
//! differentiator k s / (T s + 1) (lab experiment 1: differentiation of a sine wave).
//! Physics: `signals::Derivative`.

use fmi2_export::{export_fmu, Context, DefaultExperiment, Model, ModelVariables, StepOutcome};
use serde::{Deserialize, Serialize};
use signals::DerivativeInit;

fmi2_export::enumeration! {
    pub enum Init: "Type of initialization (Modelica.Blocks.Types.Init)" {
        NoInit = 1: "No initial equation: x starts at x_start",
        SteadyState = 2: "Steady state: der(x) = 0, i.e. x = u and y = 0 at the start",
        InitialState = 3: "Initial state: x = x_start",
        InitialOutput = 4: "Initial output: y = y_start, i.e. x = u - y_start T / k",
    }
}

#[derive(ModelVariables, Clone, Serialize, Deserialize)]
pub struct Derivative {
    /// Gain
    #[fmi(parameter, fixed, unit = "1", start = 1.0)]
    pub k: f64,
    /// Time constant (> 0; T -> 0 is the ideal derivative)
    #[fmi(parameter, fixed, name = "T", unit = "s", start = 0.01)]
    pub time_constant: f64,
    /// Type of initialization (default SteadyState: y = 0 at the start, unlike Modelica's NoInit)
    #[fmi(parameter, fixed, name = "initType", start = Init::SteadyState)]
    pub init_type: Init,
    /// Initial value of the state x (initType NoInit or InitialState)
    #[fmi(parameter, fixed, start = 0.0)]
    pub x_start: f64,
    /// Initial value of the output y (initType InitialOutput)
    #[fmi(parameter, fixed, start = 0.0)]
    pub y_start: f64,
    /// Input signal (held over each communication step)
    #[fmi(input, start = 0.0)]
    pub u: f64,
    /// Approximate derivative k/T (u - x) of u (direct feedthrough from u)
    #[fmi(output, depends_on = "u")]
    pub y: f64,
    /// State of the block: der(x) = (u - x)/T
    #[fmi(local)]
    pub x: f64,
    /// Time derivative of the state, (u - x)/T (for Model Exchange)
    #[fmi(local, name = "der(x)", derivative_of = "x")]
    pub der_x: f64,
}

impl Derivative {
    fn filter(&self) -> signals::Derivative {
        signals::Derivative {
            k: self.k,
            time_constant: self.time_constant,
        }
    }
}

impl Model for Derivative {
    const MODEL_IDENTIFIER: &'static str = "Derivative";
    const DESCRIPTION: &'static str =
        "Approximate derivative as Modelica.Blocks.Continuous.Derivative: y = k s/(T s + 1) u, integrated exactly for an input held over each step";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(1.0);
    const DOCUMENTATION: &'static str = include_str!("../documentation.html");

    fn validate(&self) -> Result<(), String> {
        self.filter().validate()?;
        fmi2_export::checks::all_finite(&[("x_start", self.x_start), ("y_start", self.y_start)], "")
    }

    fn initialize(&mut self, ctx: &Context) -> Result<(), String> {
        let init = match self.init_type {
            Init::NoInit => DerivativeInit::NoInit,
            Init::SteadyState => DerivativeInit::SteadyState,
            Init::InitialState => DerivativeInit::InitialState,
            Init::InitialOutput => DerivativeInit::InitialOutput,
        };
        self.x = self
            .filter()
            .initial_state(init, self.u, self.x_start, self.y_start)?;
        self.update_outputs(ctx.start_time);
        Ok(())
    }

    fn update_outputs(&mut self, _time: f64) {
        self.y = self.filter().output(self.x, self.u);
        self.der_x = (self.u - self.x) / self.time_constant;
    }

    fn do_step(&mut self, _ctx: &Context, time: f64, step: f64) -> Result<StepOutcome, String> {
        self.x = self.filter().step(self.x, self.u, step);
        self.update_outputs(time + step);
        Ok(StepOutcome::Completed)
    }
}

export_fmu!(Derivative);

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::ffi::Status;
    use fmi2_export::testing::{vr, Harness};

    fn set_init(f: &Harness<Derivative>, init: Init) {
        let r = vr::<Derivative>("initType");
        let v = init as i32;
        assert_eq!(
            unsafe { fmi2_export::abi::set_integer::<Derivative>(f.c, &r, 1, &v) },
            Status::Ok
        );
    }

    #[test]
    fn step_input_gives_the_closed_form_impulse_like_response() {
        // u steps from 0 (at initialization) to U: y = k U / T exp(-t/T), exactly
        let (k, tc, big_u) = (2.0, 0.05, 0.7);
        let f = Harness::<Derivative>::new("der");
        f.set_real("k", k);
        f.set_real("T", tc);
        f.init();
        assert_eq!(f.real("y"), 0.0);
        assert_eq!(f.set_real("u", big_u), Status::Ok);
        // direct feedthrough: the jump shows at once
        assert!((f.real("y") - k * big_u / tc).abs() < 1e-12);
        let h = 0.01;
        for i in 0..100 {
            assert_eq!(f.step(i as f64 * h, h), Status::Ok);
            let t = (i + 1) as f64 * h;
            let exact = k * big_u / tc * (-t / tc).exp();
            assert!((f.real("y") - exact).abs() < 1e-12, "t = {t}");
            let x = f.real("x");
            assert!(
                (x - big_u * (1.0 - (-t / tc).exp())).abs() < 1e-13,
                "t = {t}"
            );
        }
    }

    #[test]
    fn model_exchange_state_and_derivative_are_the_filters() {
        // der(x) = (u - x)/T, y = k (u - x)/T, from the state the importer sets
        let f = Harness::<Derivative>::new_me("der");
        f.set_real("k", 2.0);
        f.init();
        f.enter_continuous_time();
        assert_eq!(f.set_real("u", 0.7), Status::Ok);
        assert_eq!(f.set_states(&[0.2]), Status::Ok);
        let (s, dx) = f.derivatives(1);
        assert_eq!(s, Status::Ok);
        assert!((dx[0] - 0.5 / 0.01).abs() < 1e-12, "{dx:?}");
        assert!((f.real("y") - 2.0 * 0.5 / 0.01).abs() < 1e-12);
        assert_eq!(f.states(1), (Status::Ok, vec![0.2]));
    }

    #[test]
    fn steady_state_initialization_starts_at_y_zero_with_x_u() {
        let f = Harness::<Derivative>::new("der");
        f.set_real("u", 3.0);
        f.set_real("x_start", 5.0); // ignored by SteadyState
        f.init();
        assert_eq!(f.real("x"), 3.0);
        assert_eq!(f.real("y"), 0.0);
        // held u: nothing moves
        assert_eq!(f.step(0.0, 0.1), Status::Ok);
        assert_eq!(f.real("y"), 0.0);
    }

    #[test]
    fn other_initializations() {
        let f = Harness::<Derivative>::new("der");
        set_init(&f, Init::InitialState);
        f.set_real("u", 1.0);
        f.set_real("x_start", 0.25);
        f.init();
        assert_eq!(f.real("x"), 0.25);
        assert!((f.real("y") - 75.0).abs() < 1e-12);

        let f = Harness::<Derivative>::new("der");
        set_init(&f, Init::InitialOutput);
        f.set_real("u", 1.0);
        f.set_real("k", 2.0);
        f.set_real("y_start", 4.0);
        f.init();
        assert!((f.real("y") - 4.0).abs() < 1e-12);
        assert!((f.real("x") - (1.0 - 4.0 * 0.01 / 2.0)).abs() < 1e-15);
    }

    #[test]
    fn zero_time_constant_is_refused_with_a_clear_message() {
        for bad in [0.0, -0.01] {
            let f = Harness::<Derivative>::new("der");
            f.set_real("T", bad);
            f.setup(None, 0.0);
            f.enter();
            assert_eq!(f.exit(), Status::Error);
            let e = f.last_error();
            assert!(
                e.contains(&format!("T = {bad} s is invalid: must be > 0")),
                "{e}"
            );
        }
    }

    #[test]
    fn unreachable_initial_output_is_refused() {
        let f = Harness::<Derivative>::new("der");
        set_init(&f, Init::InitialOutput);
        f.set_real("k", 0.0);
        f.set_real("y_start", 1.0);
        f.setup(None, 0.0);
        f.enter();
        assert_eq!(f.exit(), Status::Error);
        assert!(f.last_error().contains("y_start = 1"), "{}", f.last_error());
    }
}
