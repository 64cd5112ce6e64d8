//! The solvers that integrate a Model Exchange FMU between events, behind one [`Stepper`]
//! interface: diffsol's variable-order BDF (stiff; CVODE's method, what fmpy and OMSimulator
//! use by default) and its explicit Tsitouras 5(4) Runge-Kutta (non-stiff), both adaptive,
//! and a fixed-step forward Euler (fmpy's `Euler`). A model without states needs no solver:
//! time only advances.

use crate::error::{Error, Result};
use crate::fmi::me::ode::Ode;
use diffsol::{BdfState, OdeBuilder, OdeSolverMethod, OdeSolverStopReason, RkState};
use std::cell::RefCell;

type M = diffsol::NalgebraMat<f64>;
type V = diffsol::NalgebraVec<f64>;
type LS = diffsol::NalgebraLU<f64>;

/// The solver of a Model Exchange FMU (`--solver`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Solver {
    /// variable-order (1-5) BDF with Newton iterations on a dense LU (stiff systems)
    #[default]
    Bdf,
    /// explicit adaptive Runge-Kutta, Tsitouras 5(4) (non-stiff systems)
    Rk45,
    /// forward Euler with the communication step size (or less, to land on events)
    Euler,
}

impl std::str::FromStr for Solver {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s.to_ascii_lowercase().as_str() {
            "bdf" | "cvode" => Ok(Solver::Bdf),
            "rk45" | "tsit45" => Ok(Solver::Rk45),
            "euler" => Ok(Solver::Euler),
            _ => Err(format!("unknown solver \"{s}\" (bdf, rk45 or euler)")),
        }
    }
}

impl std::fmt::Display for Solver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Solver::Bdf => "bdf",
            Solver::Rk45 => "rk45",
            Solver::Euler => "euler",
        })
    }
}

/// A solver's history, kept between communication steps when no event intervened (so that
/// BDF keeps its order and step size rather than restarting at order 1).
pub(crate) enum Saved {
    Bdf(BdfState<V>),
    Rk(RkState<V>),
}

/// An integrator stepping towards a stop time.
pub(crate) trait Stepper {
    /// One accepted step; true when it ended at the time it must not pass (the adaptive
    /// solvers' `t_limit`, Euler's `t_stop`).
    fn step(&mut self) -> std::result::Result<bool, String>;
    /// The time reached.
    fn t(&self) -> f64;
    /// The time of the step before (where interpolation starts).
    fn t_prev(&self) -> f64;
    /// The states reached.
    fn y(&self, out: &mut [f64]);
    /// The states at `t` in [t_prev, t].
    fn interpolate(&self, t: f64, out: &mut [f64]) -> std::result::Result<(), String>;
    /// Steps taken.
    fn steps(&self) -> u64;
}

/// What one integration segment starts from and where it stops.
pub(crate) struct Segment<'s> {
    pub solver: Solver,
    pub t0: f64,
    pub x0: &'s [f64],
    pub rtol: f64,
    pub atol: &'s [f64],
    /// where the segment's results are wanted (a communication point or a time event)
    pub t_stop: f64,
    /// the time the adaptive solvers must not step past (`t_stop` itself, or the next time
    /// event, or the experiment's stop time; None: no bound). Euler and a model without
    /// states always stop at `t_stop`.
    pub t_limit: Option<f64>,
    /// the communication step: Euler's step, the adaptive solvers' first step bound
    pub h: f64,
}

/// Run `body` with a stepper for `seg` (continuing `saved` when given); `body` says whether
/// the history is worth keeping for the next segment (no event ended this one).
pub(crate) fn integrate<R>(
    ode: &RefCell<Ode<'_>>,
    seg: &Segment<'_>,
    saved: Option<Saved>,
    body: impl FnOnce(&mut dyn Stepper) -> Result<(R, bool)>,
) -> Result<(R, Option<Saved>)> {
    let n = seg.x0.len();
    if n == 0 {
        let mut s = Jump::new(seg);
        return Ok((body(&mut s)?.0, None));
    }
    if seg.solver == Solver::Euler {
        let mut s = Euler::new(ode, seg);
        return Ok((body(&mut s)?.0, None));
    }
    let x0 = seg.x0.to_vec();
    let mut problem = OdeBuilder::<M>::new()
        .t0(seg.t0)
        .h0(seg.h.min(seg.t_stop - seg.t0).max(f64::EPSILON))
        .rtol(seg.rtol)
        .atol(seg.atol.iter().copied())
        .rhs_implicit(
            |x: &[f64], _p: &[f64], t: f64, y: &mut [f64]| ode.borrow_mut().rhs(t, x, y),
            |x: &[f64], _p: &[f64], t: f64, v: &[f64], y: &mut [f64]| {
                ode.borrow_mut().jac_vec(t, x, v, y)
            },
        )
        .init(
            move |_p: &[f64], _t: f64, y: &mut [f64]| y.copy_from_slice(&x0),
            n,
        )
        .build()
        .map_err(|e| solver_error(ode, seg.t0, &e.to_string()))?;
    // the run's own step limits (--max-steps) bound the work; diffsol's default (5000 steps
    // a solver) would end long segments
    problem.ode_options.max_number_timesteps = usize::MAX;
    match seg.solver {
        Solver::Bdf => {
            let solver = match saved {
                Some(Saved::Bdf(state)) => problem.bdf_solver::<LS>(state),
                _ => problem.bdf::<LS>(),
            }
            .map_err(|e| solver_error(ode, seg.t0, &e.to_string()))?;
            let mut s =
                Diffsol::new(solver, seg.t_limit).map_err(|e| solver_error(ode, seg.t0, &e))?;
            let (r, keep) = body(&mut s)?;
            Ok((r, keep.then(|| Saved::Bdf(s.solver.into_state()))))
        }
        _ => {
            let solver = match saved {
                Some(Saved::Rk(state)) => problem.tsit45_solver(state),
                _ => problem.tsit45(),
            }
            .map_err(|e| solver_error(ode, seg.t0, &e.to_string()))?;
            let mut s =
                Diffsol::new(solver, seg.t_limit).map_err(|e| solver_error(ode, seg.t0, &e))?;
            let (r, keep) = body(&mut s)?;
            Ok((r, keep.then(|| Saved::Rk(s.solver.into_state()))))
        }
    }
}

fn solver_error(ode: &RefCell<Ode<'_>>, t: f64, said: &str) -> Error {
    ode.borrow_mut().failure_at(t, said)
}

/// A diffsol solver.
struct Diffsol<'a, Eqn, S> {
    solver: S,
    t_prev: f64,
    steps: u64,
    _eqn: std::marker::PhantomData<&'a Eqn>,
}

impl<'a, Eqn, S> Diffsol<'a, Eqn, S>
where
    Eqn: diffsol::OdeEquations<T = f64, V = V> + 'a,
    S: OdeSolverMethod<'a, Eqn>,
{
    fn new(mut solver: S, t_limit: Option<f64>) -> std::result::Result<Self, String> {
        let t_prev = solver.state().t;
        if let Some(t_limit) = t_limit {
            solver.set_stop_time(t_limit).map_err(|e| e.to_string())?;
        }
        Ok(Diffsol {
            solver,
            t_prev,
            steps: 0,
            _eqn: std::marker::PhantomData,
        })
    }
}

impl<'a, Eqn, S> Stepper for Diffsol<'a, Eqn, S>
where
    Eqn: diffsol::OdeEquations<T = f64, V = V> + 'a,
    S: OdeSolverMethod<'a, Eqn>,
{
    fn step(&mut self) -> std::result::Result<bool, String> {
        self.t_prev = self.solver.state().t;
        let r = self.solver.step().map_err(|e| e.to_string())?;
        self.steps += 1;
        Ok(matches!(r, OdeSolverStopReason::TstopReached))
    }
    fn t(&self) -> f64 {
        self.solver.state().t
    }
    fn t_prev(&self) -> f64 {
        self.t_prev
    }
    fn y(&self, out: &mut [f64]) {
        let y = self.solver.state().y;
        for (i, o) in out.iter_mut().enumerate() {
            *o = y[i];
        }
    }
    fn interpolate(&self, t: f64, out: &mut [f64]) -> std::result::Result<(), String> {
        if t >= self.t() {
            self.y(out);
            return Ok(());
        }
        let y = self.solver.interpolate(t).map_err(|e| e.to_string())?;
        for (i, o) in out.iter_mut().enumerate() {
            *o = y[i];
        }
        Ok(())
    }
    fn steps(&self) -> u64 {
        self.steps
    }
}

/// Forward Euler with a fixed step (shortened to land on the stop time).
struct Euler<'r, 'm> {
    ode: &'r RefCell<Ode<'m>>,
    h: f64,
    t_stop: f64,
    t: f64,
    t_prev: f64,
    y: Vec<f64>,
    y_prev: Vec<f64>,
    dy: Vec<f64>,
    steps: u64,
}

impl<'r, 'm> Euler<'r, 'm> {
    fn new(ode: &'r RefCell<Ode<'m>>, seg: &Segment<'_>) -> Self {
        Euler {
            ode,
            h: seg.h,
            t_stop: seg.t_stop,
            t: seg.t0,
            t_prev: seg.t0,
            y: seg.x0.to_vec(),
            y_prev: seg.x0.to_vec(),
            dy: vec![0.0; seg.x0.len()],
            steps: 0,
        }
    }
}

/// Whether `t` is the stop time, within rounding (so that a step does not end a few ulps
/// short of it and leave a sliver).
fn at_stop(t: f64, t_stop: f64) -> bool {
    t >= t_stop - 1e-12 * t_stop.abs().max(1.0)
}

impl Stepper for Euler<'_, '_> {
    fn step(&mut self) -> std::result::Result<bool, String> {
        let mut t_next = self.t + self.h;
        if at_stop(t_next, self.t_stop) {
            t_next = self.t_stop;
        }
        self.ode.borrow_mut().rhs(self.t, &self.y, &mut self.dy);
        if self.dy.iter().any(|d| !d.is_finite()) {
            return Err("the derivatives are not finite".into());
        }
        self.y_prev.copy_from_slice(&self.y);
        let dt = t_next - self.t;
        for (y, d) in self.y.iter_mut().zip(&self.dy) {
            *y += dt * d;
        }
        self.t_prev = self.t;
        self.t = t_next;
        self.steps += 1;
        Ok(t_next == self.t_stop)
    }
    fn t(&self) -> f64 {
        self.t
    }
    fn t_prev(&self) -> f64 {
        self.t_prev
    }
    fn y(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.y);
    }
    fn interpolate(&self, t: f64, out: &mut [f64]) -> std::result::Result<(), String> {
        let w = if self.t > self.t_prev {
            (t - self.t_prev) / (self.t - self.t_prev)
        } else {
            1.0
        };
        for ((o, a), b) in out.iter_mut().zip(&self.y_prev).zip(&self.y) {
            *o = a + w * (b - a);
        }
        Ok(())
    }
    fn steps(&self) -> u64 {
        self.steps
    }
}

/// No states: one step to the stop time.
struct Jump {
    t: f64,
    t_prev: f64,
    t_stop: f64,
    steps: u64,
}

impl Jump {
    fn new(seg: &Segment<'_>) -> Self {
        Jump {
            t: seg.t0,
            t_prev: seg.t0,
            t_stop: seg.t_stop,
            steps: 0,
        }
    }
}

impl Stepper for Jump {
    fn step(&mut self) -> std::result::Result<bool, String> {
        self.t_prev = self.t;
        self.t = self.t_stop;
        self.steps += 1;
        Ok(true)
    }
    fn t(&self) -> f64 {
        self.t
    }
    fn t_prev(&self) -> f64 {
        self.t_prev
    }
    fn y(&self, _out: &mut [f64]) {}
    fn interpolate(&self, _t: f64, _out: &mut [f64]) -> std::result::Result<(), String> {
        Ok(())
    }
    fn steps(&self) -> u64 {
        self.steps
    }
}

/// The number of points a [`Dense`] samples its step at.
const NODES: usize = 6;
/// The barycentric weights of the Chebyshev-Lobatto points (Berrut and Trefethen 2004, 5.4).
const WEIGHTS: [f64; NODES] = [0.5, -1.0, 1.0, -1.0, 1.0, -0.5];

/// The dense output of one accepted step of a solver, kept after the solver is gone, so that
/// the communication points inside a step taken past them are served without a solver (and
/// without an FMU call). diffsol's interpolants are polynomials in t of degree at most 5
/// (BDF's is of its order, at most 5; Tsitouras 5(4)'s of degree 4 in θ; Euler's linear), so
/// their values at the step's 6 Chebyshev-Lobatto points determine them: the barycentric
/// Lagrange form through those values is the solver's own interpolant, to rounding (the
/// Lebesgue constant of these points is below 2.5), not an approximation of it.
pub(crate) struct Dense {
    nodes: [f64; NODES],
    /// the states at the nodes, node after node
    values: Vec<f64>,
}

impl Dense {
    /// The last step of `s`, from `s.t_prev()` to `s.t()`.
    pub fn of(s: &dyn Stepper, n: usize) -> std::result::Result<Dense, String> {
        let (t0, t1) = (s.t_prev(), s.t());
        let mut nodes = [0.0; NODES];
        let mut values = vec![0.0; NODES * n];
        for (j, (node, out)) in nodes
            .iter_mut()
            .zip(values.chunks_mut(n.max(1)))
            .enumerate()
        {
            if j == 0 {
                *node = t0;
            } else if j == NODES - 1 {
                *node = t1;
            } else {
                let c = -(std::f64::consts::PI * j as f64 / (NODES - 1) as f64).cos();
                *node = 0.5 * (t0 + t1) + 0.5 * (t1 - t0) * c;
            }
            if n == 0 {
                continue;
            }
            if j == NODES - 1 {
                s.y(out);
            } else {
                s.interpolate(*node, out)?;
            }
        }
        Ok(Dense { nodes, values })
    }

    /// Where the step starts.
    #[cfg(test)]
    pub fn t0(&self) -> f64 {
        self.nodes[0]
    }

    /// Where the step ends (the solver's time).
    pub fn t1(&self) -> f64 {
        self.nodes[NODES - 1]
    }

    /// The states at `t` in [t0, t1].
    pub fn eval(&self, t: f64, out: &mut [f64]) {
        let n = out.len();
        if n == 0 {
            return;
        }
        if let Some(j) = self.nodes.iter().position(|&x| x == t) {
            out.copy_from_slice(&self.values[j * n..(j + 1) * n]);
            return;
        }
        out.fill(0.0);
        let mut den = 0.0;
        for (j, (&node, w)) in self.nodes.iter().zip(WEIGHTS).enumerate() {
            let w = w / (t - node);
            den += w;
            for (o, v) in out.iter_mut().zip(&self.values[j * n..(j + 1) * n]) {
                *o += w * v;
            }
        }
        for o in out.iter_mut() {
            *o /= den;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A stepper whose step is a given polynomial (what the solvers' interpolants are).
    struct Poly {
        t0: f64,
        t1: f64,
        f: fn(f64) -> [f64; 2],
    }

    impl Stepper for Poly {
        fn step(&mut self) -> std::result::Result<bool, String> {
            Ok(true)
        }
        fn t(&self) -> f64 {
            self.t1
        }
        fn t_prev(&self) -> f64 {
            self.t0
        }
        fn y(&self, out: &mut [f64]) {
            out.copy_from_slice(&(self.f)(self.t1));
        }
        fn interpolate(&self, t: f64, out: &mut [f64]) -> std::result::Result<(), String> {
            out.copy_from_slice(&(self.f)(t));
            Ok(())
        }
        fn steps(&self) -> u64 {
            1
        }
    }

    #[test]
    fn dense_output_reproduces_a_polynomial_of_degree_five() {
        // degree 5 (BDF at order 5) and 4, on a step far from t = 0 as in a long run
        let f = |t: f64| {
            let u = t - 7.3;
            [
                1.0 - 2.0 * u + 3.0 * u.powi(2) - 40.0 * u.powi(3) + 500.0 * u.powi(4)
                    - 6e3 * u.powi(5),
                0.25 * u.powi(4) - u,
            ]
        };
        let s = Poly {
            t0: 7.3,
            t1: 7.45,
            f,
        };
        let d = Dense::of(&s, 2).unwrap();
        assert_eq!((d.t0(), d.t1()), (7.3, 7.45));
        let mut out = [0.0; 2];
        for k in 0..=100 {
            let t = 7.3 + 0.15 * k as f64 / 100.0;
            d.eval(t, &mut out);
            let want = f(t);
            for (o, w) in out.iter().zip(want) {
                assert!(
                    (o - w).abs() <= 1e-13 * (1.0 + w.abs()),
                    "t = {t}: {o} vs {w}"
                );
            }
        }
        // the end is the step's own value (to rounding: with optimization the compiler may
        // fold the polynomial here differently from the call inside Dense::of)
        let mut end = [0.0; 2];
        s.y(&mut end);
        d.eval(7.45, &mut out);
        for (o, w) in out.iter().zip(end) {
            assert!((o - w).abs() <= 1e-15 * (1.0 + w.abs()), "{o} vs {w}");
        }
    }

    #[test]
    fn dense_output_is_not_exact_beyond_degree_five() {
        // the check above can fail: a degree-6 term is not reproduced
        let f = |t: f64| [t.powi(6), 0.0];
        let s = Poly {
            t0: 0.0,
            t1: 1.0,
            f,
        };
        let d = Dense::of(&s, 2).unwrap();
        let mut out = [0.0; 2];
        d.eval(0.5, &mut out);
        assert!((out[0] - 0.5f64.powi(6)).abs() > 1e-4, "{}", out[0]);
    }
}
