//! `Modelica.Blocks.Continuous.Derivative`: the approximate differentiator k s / (T s + 1).

use checks::all_finite;
use serde::{Deserialize, Serialize};

/// How the state starts (`Modelica.Blocks.Types.Init`, same item numbers).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum DerivativeInit {
    /// No initial equation: the state starts at its start value `x_start` (what Modelica
    /// tools do with `NoInit`).
    NoInit = 1,
    /// der(x) = 0: x = u(start), so y(start) = 0.
    SteadyState = 2,
    /// x = x_start.
    InitialState = 3,
    /// y = y_start: x = u(start) - y_start T / k.
    InitialOutput = 4,
}

/// The filter `y = k s / (T s + 1) u` in the state form of Modelica:
/// `der(x) = (u - x) / T`, `y = (k / T) (u - x)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Derivative {
    /// Gain k.
    pub k: f64,
    /// Time constant T in s, > 0.
    pub time_constant: f64,
}

impl Derivative {
    /// Output for state `x` and input `u` (direct feedthrough from `u`).
    pub fn output(&self, x: f64, u: f64) -> f64 {
        self.k / self.time_constant * (u - x)
    }

    /// The state after `h` seconds with `u` held: `u + (x - u) exp(-h / T)`, the exact
    /// solution of der(x) = (u - x) / T (exact for a zero-order-hold input).
    pub fn step(&self, x: f64, u: f64, h: f64) -> f64 {
        u + (x - u) * (-h / self.time_constant).exp()
    }

    /// The initial state for input `u0`.
    pub fn initial_state(
        &self,
        init: DerivativeInit,
        u0: f64,
        x_start: f64,
        y_start: f64,
    ) -> Result<f64, String> {
        match init {
            DerivativeInit::NoInit | DerivativeInit::InitialState => Ok(x_start),
            DerivativeInit::SteadyState => Ok(u0),
            DerivativeInit::InitialOutput => {
                if self.k != 0.0 {
                    Ok(u0 - y_start * self.time_constant / self.k)
                } else if y_start == 0.0 {
                    Ok(u0)
                } else {
                    Err(format!(
                        "y_start = {y_start} is invalid: with k = 0 the output is always 0"
                    ))
                }
            }
        }
    }

    /// Parameter check: the message names the variable.
    pub fn validate(&self) -> Result<(), String> {
        all_finite(&[("k", self.k), ("T", self.time_constant)], "")?;
        if self.time_constant <= 0.0 {
            return Err(format!(
                "T = {} s is invalid: must be > 0 (T = 0 would be an ideal differentiator, \
                 which a block sampled at communication points cannot realise; a T much \
                 smaller than the time scale of u, e.g. the default 0.01 s, approximates it)",
                self.time_constant
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const D: Derivative = Derivative {
        k: 2.0,
        time_constant: 0.05,
    };

    /// Run the discretization from x0 with the held inputs `u(n)` over steps of `h`;
    /// (x, y) at the end of each step, y computed with the input held during that step.
    fn simulate(
        d: &Derivative,
        x0: f64,
        h: f64,
        n: usize,
        u: impl Fn(usize) -> f64,
    ) -> Vec<(f64, f64)> {
        let mut x = x0;
        (0..n)
            .map(|i| {
                x = d.step(x, u(i), h);
                (x, d.output(x, u(i)))
            })
            .collect()
    }

    #[test]
    fn step_response_is_exact_for_any_step_size() {
        // closed form of k s/(T s + 1) for u = U from t = 0, x(0) = 0:
        // x = U (1 - exp(-t/T)), y = k U / T exp(-t/T)
        let big_u = 0.7;
        for h in [1e-4_f64, 1e-3, 0.01, 0.2] {
            let n = (1.0 / h).round() as usize;
            for (i, (x, y)) in simulate(&D, 0.0, h, n, |_| big_u).into_iter().enumerate() {
                let t = (i + 1) as f64 * h;
                let e = (-t / D.time_constant).exp();
                assert!((x - big_u * (1.0 - e)).abs() <= 1e-12, "h = {h}, t = {t}");
                let y_exact = D.k * big_u / D.time_constant * e;
                assert!(
                    (y - y_exact).abs() <= 1e-12 * D.k * big_u / D.time_constant,
                    "h = {h}, t = {t}"
                );
            }
        }
    }

    #[test]
    fn staircase_is_the_superposition_of_closed_form_step_responses() {
        // u held at r t_n on [t_n, t_n + h): a sum of steps of r h at t_1, t_2, ...
        let (r, h, n) = (3.0, 0.01, 200);
        let tc = D.time_constant;
        let out = simulate(&D, 0.0, h, n, |i| r * i as f64 * h);
        for (i, &(x, y)) in out.iter().enumerate() {
            let t = (i + 1) as f64 * h;
            let (mut xs, mut ys) = (0.0, 0.0);
            for j in 1..=i {
                let since = t - j as f64 * h;
                xs += r * h * (1.0 - (-since / tc).exp());
                ys += D.k * r * h / tc * (-since / tc).exp();
            }
            assert!((x - xs).abs() <= 1e-12, "t = {t}");
            assert!((y - ys).abs() <= 1e-11, "t = {t}");
        }
    }

    #[test]
    fn sampled_ramp_converges_to_the_closed_form_ramp_response() {
        // closed form for u = r t, x(0) = 0: x = r (t - T) + r T exp(-t/T),
        // y = k r (1 - exp(-t/T)). Holding u at the step's end value r t_(n+1) over a step
        // puts y at most (k/T) r h (1 - exp(-h/T)) / (h/T) ~ k r h / T... from it: first order.
        let r = 3.0;
        let tc = D.time_constant;
        let mut errors = vec![];
        for h in [1e-3_f64, 1e-4, 1e-5] {
            let n = (0.5 / h).round() as usize;
            let out = simulate(&D, 0.0, h, n, |i| r * (i + 1) as f64 * h);
            let worst = out
                .iter()
                .enumerate()
                .map(|(i, &(_, y))| {
                    let t = (i + 1) as f64 * h;
                    (y - D.k * r * (1.0 - (-t / tc).exp())).abs()
                })
                .fold(0.0, f64::max);
            assert!(worst <= D.k * r * h / tc, "h = {h}: {worst}");
            errors.push(worst);
        }
        // ten times smaller steps, ten times smaller error
        for w in errors.windows(2) {
            let ratio = w[0] / w[1];
            assert!((ratio - 10.0).abs() < 0.5, "{errors:?}");
        }
        // the steady state is k r: the derivative of the ramp times k
        let h = 1e-3;
        let out = simulate(&D, 0.0, h, 2000, |i| r * (i + 1) as f64 * h);
        let y_end = out.last().unwrap().1;
        let a = (-h / tc).exp();
        // exact steady state of the sampled system: (k/T) r h a / (1 - a)
        assert!((y_end - D.k / tc * r * h * a / (1.0 - a)).abs() < 1e-10);
    }

    #[test]
    fn initialization_variants() {
        assert_eq!(
            D.initial_state(DerivativeInit::SteadyState, 0.3, 9.0, 9.0),
            Ok(0.3)
        );
        assert_eq!(
            D.initial_state(DerivativeInit::InitialState, 0.3, 9.0, 1.0),
            Ok(9.0)
        );
        assert_eq!(
            D.initial_state(DerivativeInit::NoInit, 0.3, 9.0, 1.0),
            Ok(9.0)
        );
        let x = D
            .initial_state(DerivativeInit::InitialOutput, 0.3, 9.0, 1.5)
            .unwrap();
        assert!((D.output(x, 0.3) - 1.5).abs() < 1e-13);
        let zero = Derivative { k: 0.0, ..D };
        assert_eq!(
            zero.initial_state(DerivativeInit::InitialOutput, 0.3, 9.0, 0.0),
            Ok(0.3)
        );
        assert!(zero
            .initial_state(DerivativeInit::InitialOutput, 0.3, 9.0, 1.0)
            .unwrap_err()
            .starts_with("y_start = 1"));
    }

    #[test]
    fn validation_names_the_parameter() {
        assert!(D.validate().is_ok());
        let bad = Derivative {
            time_constant: 0.0,
            ..D
        };
        assert!(bad
            .validate()
            .unwrap_err()
            .starts_with("T = 0 s is invalid: must be > 0"));
        let bad = Derivative {
            time_constant: -0.1,
            ..D
        };
        assert!(bad.validate().unwrap_err().starts_with("T = -0.1 s"));
        let bad = Derivative { k: f64::NAN, ..D };
        assert!(bad.validate().unwrap_err().starts_with("k = NaN"));
    }
}
