//! ODE integrators for the FMUs.
//!
//! The FMUs advance their physics inside `fmi2DoStep`, which importers call with
//! communication steps anywhere from microseconds to seconds, often millions of times.
//! Two consequences shape this crate:
//!
//! * Everything works on fixed-size arrays (`[f64; N]`) and generic systems, so a step
//!   allocates nothing and every call to the model is statically dispatched (and usually
//!   inlined).
//! * The adaptive integrator ([`Adaptive`]) keeps its step-size proposal between calls. A
//!   communication step shorter than that proposal costs exactly one Runge–Kutta step,
//!   and the proposal is *not* shrunk to the short interval, so the next longer interval
//!   starts at the step the error controller actually wants. Accuracy therefore does not
//!   depend on how the importer slices time.
//!
//! Two embedded pairs share the controller: [`Dopri5`] (Dormand–Prince 5(4), for tight
//! tolerances) and [`Kutta3`] (Kutta's third-order method with the midpoint rule embedded:
//! three evaluations, none at the new state, for a model in a loop whose inputs change every
//! step at a moderate tolerance).
//!
//! [`rk4`] is the fixed-step reference: its error behaviour is predictable (4th order),
//! which makes it useful for convergence checks and for importers that want
//! deterministic cost per step.
//!
//! ```
//! use ode::{Dopri5, OdeSystem};
//!
//! /// y' = -y
//! struct Decay;
//! impl OdeSystem<1> for Decay {
//!     fn derivatives(&self, _t: f64, y: &[f64; 1]) -> [f64; 1] {
//!         [-y[0]]
//!     }
//! }
//!
//! let mut ig = Dopri5::new(1e-10, 1e-12); // lives as long as the FMU instance
//! let mut y = [1.0];
//! for i in 0..10_000 {
//!     // one communication step of 1e-4 s per fmi2DoStep
//!     ig.integrate(&Decay, i as f64 * 1e-4, (i + 1) as f64 * 1e-4, &mut y)?;
//! }
//! assert!((y[0] - (-1.0f64).exp()).abs() < 1e-9);
//! # Ok::<(), ode::OdeError>(())
//! ```

use core::fmt;

/// A system dy/dt = f(t, y) with N states.
pub trait OdeSystem<const N: usize> {
    fn derivatives(&self, t: f64, y: &[f64; N]) -> [f64; N];
}

impl<const N: usize, S: OdeSystem<N> + ?Sized> OdeSystem<N> for &S {
    #[inline(always)]
    fn derivatives(&self, t: f64, y: &[f64; N]) -> [f64; N] {
        (**self).derivatives(t, y)
    }
}

/// Adapter turning a closure `|t, y| -> dy/dt` into an [`OdeSystem`].
///
/// (A blanket impl for closures would conflict with downstream impls; the wrapper is free.)
#[derive(Debug, Clone, Copy)]
pub struct FnOde<F>(pub F);

impl<const N: usize, F: Fn(f64, &[f64; N]) -> [f64; N]> OdeSystem<N> for FnOde<F> {
    #[inline(always)]
    fn derivatives(&self, t: f64, y: &[f64; N]) -> [f64; N] {
        (self.0)(t, y)
    }
}

/// Upper bound on the number of internal steps (accepted + rejected) in one call of
/// [`Dopri5::integrate`] or [`rk4`]. It exists to turn a runaway (e.g. a model that
/// has become violently stiff) into an error instead of a hang.
pub const MAX_STEPS: u32 = 1_000_000;

/// The FMUs' relative tolerance when the importer gives none (fmi2SetupExperiment): tight
/// enough that results do not depend on the communication step to 1e-8 and better.
pub const FMU_DEFAULT_RTOL: f64 = 1e-9;
/// The FMUs' absolute tolerance floor (their states are metres and metres per second).
pub const FMU_ATOL: f64 = 1e-12;

/// Counters for one call of [`Dopri5::integrate`].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StepStats {
    /// accepted steps
    pub accepted: u32,
    /// steps rejected by the error test (or because they produced non-finite values)
    pub rejected: u32,
    /// calls of [`OdeSystem::derivatives`]
    pub evaluations: u32,
}

/// Why an integration failed.
///
/// In every variant `t` is the time of the last finite, accepted state: the state array
/// passed to the integrator is left holding that state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum OdeError {
    /// An argument is out of range (negative tolerance, `t1 < t0`, NaN time, ...).
    InvalidArgument {
        name: &'static str,
        value: f64,
        requirement: &'static str,
    },
    /// The error controller asked for a step too small to advance `t` in floating point.
    StepSizeUnderflow { t: f64, h: f64 },
    /// More than `limit` internal steps were needed within one call.
    TooManySteps { t: f64, limit: u32 },
    /// The system returned NaN or an infinity.
    NonFiniteDerivative { t: f64 },
    /// The state is (or would become) NaN or infinite.
    NonFiniteState { t: f64 },
}

impl fmt::Display for OdeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            OdeError::InvalidArgument {
                name,
                value,
                requirement,
            } => write!(f, "{name} = {value} is invalid: {requirement}"),
            OdeError::StepSizeUnderflow { t, h } => write!(
                f,
                "step size underflow at t = {t} (h = {h:e}): the system is too stiff \
                 or discontinuous for the requested tolerances"
            ),
            OdeError::TooManySteps { t, limit } => write!(
                f,
                "more than {limit} internal steps needed, stopped at t = {t}: the system is \
                 too stiff for an explicit method or the tolerances are too tight"
            ),
            OdeError::NonFiniteDerivative { t } => {
                write!(f, "derivative became non-finite at t = {t}")
            }
            OdeError::NonFiniteState { t } => write!(f, "state became non-finite at t = {t}"),
        }
    }
}

impl std::error::Error for OdeError {}

#[inline(always)]
fn all_finite<const N: usize>(v: &[f64; N]) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn check_interval(t0: f64, t1: f64) -> Result<(), OdeError> {
    if !t0.is_finite() {
        return Err(OdeError::InvalidArgument {
            name: "t0",
            value: t0,
            requirement: "the start time must be finite",
        });
    }
    if !t1.is_finite() || t1 < t0 {
        return Err(OdeError::InvalidArgument {
            name: "t1",
            value: t1,
            requirement: "the end time must be finite and >= t0",
        });
    }
    Ok(())
}

/// One attempted step of an embedded Runge–Kutta pair.
#[derive(Debug, Clone, Copy)]
pub struct Attempt<const N: usize> {
    /// the new state (the higher-order solution, local extrapolation)
    pub y: [f64; N],
    /// the derivative at the new state (the last stage: first same as last); unused (zero)
    /// for a pair without that property
    pub k_last: [f64; N],
    /// the error estimate, higher- minus lower-order solution, in the units of the state
    pub err: [f64; N],
    /// whether every stage derivative computed in the attempt is finite
    pub derivatives_finite: bool,
}

/// An embedded explicit Runge–Kutta pair with the first-same-as-last property: the
/// method half of [`Adaptive`] (the controller is shared).
pub trait EmbeddedPair {
    /// Order of the local error estimate (the lower order + 1): the controller's exponent
    /// is its inverse.
    const ERROR_ORDER: i32;
    /// Derivative evaluations per attempt (the first stage comes from the previous one).
    const EVALUATIONS: u32;
    /// Whether the last stage is the derivative at the new state (first same as last): then
    /// it is the next step's first stage; otherwise that is evaluated afresh.
    const FSAL: bool = true;
    /// One step of size `hs` from (t, y) with k1 = f(t, y); the last stage is evaluated at
    /// `t_new` (t + hs, or the interval's end exactly).
    fn attempt<const N: usize, S: OdeSystem<N>>(
        sys: &S,
        t: f64,
        hs: f64,
        t_new: f64,
        y: &[f64; N],
        k1: &[f64; N],
    ) -> Attempt<N>;
}

/// Dormand–Prince 5(4) (Hairer, Nørsett & Wanner, *Solving ODEs I*, table 5.2): 6
/// evaluations per step, 7 when the inputs changed since the last call.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct DormandPrince54;

impl EmbeddedPair for DormandPrince54 {
    const ERROR_ORDER: i32 = 5;
    const EVALUATIONS: u32 = 6;

    #[inline(always)]
    fn attempt<const N: usize, S: OdeSystem<N>>(
        sys: &S,
        t: f64,
        hs: f64,
        t_new: f64,
        y: &[f64; N],
        k1: &[f64; N],
    ) -> Attempt<N> {
        const C2: f64 = 1.0 / 5.0;
        const C3: f64 = 3.0 / 10.0;
        const C4: f64 = 4.0 / 5.0;
        const C5: f64 = 8.0 / 9.0;
        const A21: f64 = 1.0 / 5.0;
        const A31: f64 = 3.0 / 40.0;
        const A32: f64 = 9.0 / 40.0;
        const A41: f64 = 44.0 / 45.0;
        const A42: f64 = -56.0 / 15.0;
        const A43: f64 = 32.0 / 9.0;
        const A51: f64 = 19372.0 / 6561.0;
        const A52: f64 = -25360.0 / 2187.0;
        const A53: f64 = 64448.0 / 6561.0;
        const A54: f64 = -212.0 / 729.0;
        const A61: f64 = 9017.0 / 3168.0;
        const A62: f64 = -355.0 / 33.0;
        const A63: f64 = 46732.0 / 5247.0;
        const A64: f64 = 49.0 / 176.0;
        const A65: f64 = -5103.0 / 18656.0;
        // 5th-order weights (= row 7, which makes the method FSAL)
        const B1: f64 = 35.0 / 384.0;
        const B3: f64 = 500.0 / 1113.0;
        const B4: f64 = 125.0 / 192.0;
        const B5: f64 = -2187.0 / 6784.0;
        const B6: f64 = 11.0 / 84.0;
        // error weights: 5th-order minus embedded 4th-order solution
        const E1: f64 = 71.0 / 57600.0;
        const E3: f64 = -71.0 / 16695.0;
        const E4: f64 = 71.0 / 1920.0;
        const E5: f64 = -17253.0 / 339200.0;
        const E6: f64 = 22.0 / 525.0;
        const E7: f64 = -1.0 / 40.0;

        let y2: [f64; N] = core::array::from_fn(|i| y[i] + hs * (A21 * k1[i]));
        let k2 = sys.derivatives(t + C2 * hs, &y2);
        let y3: [f64; N] = core::array::from_fn(|i| y[i] + hs * (A31 * k1[i] + A32 * k2[i]));
        let k3 = sys.derivatives(t + C3 * hs, &y3);
        let y4: [f64; N] =
            core::array::from_fn(|i| y[i] + hs * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]));
        let k4 = sys.derivatives(t + C4 * hs, &y4);
        let y5: [f64; N] = core::array::from_fn(|i| {
            y[i] + hs * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i])
        });
        let k5 = sys.derivatives(t + C5 * hs, &y5);
        let y6: [f64; N] = core::array::from_fn(|i| {
            y[i] + hs * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i])
        });
        let k6 = sys.derivatives(t_new, &y6);
        let y_new: [f64; N] = core::array::from_fn(|i| {
            y[i] + hs * (B1 * k1[i] + B3 * k3[i] + B4 * k4[i] + B5 * k5[i] + B6 * k6[i])
        });
        let k7 = sys.derivatives(t_new, &y_new);
        let err = core::array::from_fn(|i| {
            hs * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i])
        });
        Attempt {
            y: y_new,
            k_last: k7,
            err,
            derivatives_finite: [&k2, &k3, &k4, &k5, &k6, &k7].iter().all(|k| all_finite(k)),
        }
    }
}

/// Kutta's third-order method with the midpoint rule as the embedded second-order one (the
/// same three stages): 3 evaluations per step, and none at the new state. Where inputs
/// change at every communication step (a driver in the loop) this is one evaluation fewer
/// than a 3(2) pair with the first-same-as-last property (Bogacki–Shampine, MATLAB's
/// `ode23`), whose fourth stage is the derivative at the new state: a model that computes its
/// outputs only when they are read saves it.
///
/// ```text
/// k1 = f(t, y),  k2 = f(t + h/2, y + h/2 k1),  k3 = f(t + h, y + h (2 k2 - k1))
/// y3 = y + h/6 (k1 + 4 k2 + k3),   y2 = y + h k2,   error = y3 - y2 = h/6 (k1 - 2 k2 + k3)
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Kutta32;

impl EmbeddedPair for Kutta32 {
    const ERROR_ORDER: i32 = 3;
    const EVALUATIONS: u32 = 2;
    const FSAL: bool = false;

    #[inline(always)]
    fn attempt<const N: usize, S: OdeSystem<N>>(
        sys: &S,
        t: f64,
        hs: f64,
        t_new: f64,
        y: &[f64; N],
        k1: &[f64; N],
    ) -> Attempt<N> {
        let y2: [f64; N] = core::array::from_fn(|i| y[i] + hs * (0.5 * k1[i]));
        let k2 = sys.derivatives(t + 0.5 * hs, &y2);
        let y3: [f64; N] = core::array::from_fn(|i| y[i] + hs * (2.0 * k2[i] - k1[i]));
        let k3 = sys.derivatives(t_new, &y3);
        let y_new: [f64; N] =
            core::array::from_fn(|i| y[i] + hs * (1.0 / 6.0) * (k1[i] + 4.0 * k2[i] + k3[i]));
        let err = core::array::from_fn(|i| hs * (1.0 / 6.0) * (k1[i] - 2.0 * k2[i] + k3[i]));
        Attempt {
            y: y_new,
            k_last: [0.0; N],
            err,
            derivatives_finite: all_finite(&k2) && all_finite(&k3),
        }
    }
}

// Step-size controller constants, as in Hairer's DOPRI5 defaults.
/// safety factor
const SAFE: f64 = 0.9;
/// largest shrink per step: h_new >= h / 5
const MAX_SHRINK: f64 = 5.0;
/// largest growth per step: h_new <= 10 h
const MIN_FAC: f64 = 0.1;
/// floor for the remembered error of the previous step
const ERR_OLD_MIN: f64 = 1e-4;
/// Below this, the error norm of a step shortened to hit t1 is not used to shrink the
/// standing proposal. The round-off part of the estimate is about
/// 0.2 eps (h L) / rtol (L the Lipschitz constant, h L < ~3 for stability), i.e. below
/// 1e-4 for any rtol >= 1e-12, so errors above 1e-3 are genuine truncation error.
const TRUST_ERR: f64 = 1e-3;

fn default_err_old() -> f64 {
    ERR_OLD_MIN
}

/// Adaptive Dormand–Prince 5(4): the FMUs' default integrator.
pub type Dopri5 = Adaptive<DormandPrince54>;
/// Adaptive Kutta 3(2).
pub type Kutta3 = Adaptive<Kutta32>;

/// Adaptive embedded Runge–Kutta integrator with Hairer's DOPRI5 step-size controller
/// (PI control with β = 0.2/k for an error of order k — Hairer's 0.04 for Dormand–Prince —
/// safety 0.9, step ratio limited to [0.2, 10], FSAL within a call).
///
/// The struct is the integrator's whole memory: copy it into an FMU state snapshot and the
/// integration resumes exactly. Construct it with [`Adaptive::new`] (it has private
/// controller state) and then set `max_step` / `h_next` as needed.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(bound = "")]
pub struct Adaptive<M> {
    /// relative tolerance (>= 0)
    pub rtol: f64,
    /// absolute tolerance (> 0, in the units of the state)
    pub atol: f64,
    /// hard cap on the internal step (f64::INFINITY = none)
    pub max_step: f64,
    /// the step size the controller proposes next; persisted across calls so consecutive
    /// communication steps don't restart from a tiny step. 0.0 = choose an initial step automatically.
    pub h_next: f64,
    /// error norm of the last accepted step (for the PI controller), floored at 1e-4
    #[serde(default = "default_err_old")]
    err_old: f64,
    #[serde(skip)]
    method: core::marker::PhantomData<M>,
}

impl<M: EmbeddedPair> Adaptive<M> {
    /// PI stabilisation exponent β
    const BETA: f64 = 0.2 / M::ERROR_ORDER as f64;
    /// error exponent 1/k - 0.75 β
    const EXPO1: f64 = 1.0 / M::ERROR_ORDER as f64 - 0.75 * Self::BETA;

    pub fn new(rtol: f64, atol: f64) -> Self {
        Adaptive {
            rtol,
            atol,
            max_step: f64::INFINITY,
            h_next: 0.0,
            err_old: ERR_OLD_MIN,
            method: core::marker::PhantomData,
        }
    }

    /// Builder-style setter for [`Adaptive::max_step`].
    pub fn with_max_step(mut self, max_step: f64) -> Self {
        self.max_step = max_step;
        self
    }

    /// Forget the step-size history (e.g. after a discontinuous change of the state or of
    /// the inputs, or on `fmi2Reset`): the next call chooses its initial step afresh.
    pub fn reset(&mut self) {
        self.h_next = 0.0;
        self.err_old = ERR_OLD_MIN;
    }

    fn check_settings(&self) -> Result<(), OdeError> {
        if !(self.rtol.is_finite() && self.rtol >= 0.0) {
            return Err(OdeError::InvalidArgument {
                name: "rtol",
                value: self.rtol,
                requirement: "the relative tolerance must be finite and >= 0",
            });
        }
        if !(self.atol.is_finite() && self.atol > 0.0) {
            return Err(OdeError::InvalidArgument {
                name: "atol",
                value: self.atol,
                requirement: "the absolute tolerance must be finite and > 0",
            });
        }
        // NaN fails the comparison; +inf is allowed (no cap)
        if self.max_step.is_nan() || self.max_step <= 0.0 {
            return Err(OdeError::InvalidArgument {
                name: "max_step",
                value: self.max_step,
                requirement: "the maximum step must be > 0 (f64::INFINITY for none)",
            });
        }
        if !(self.h_next.is_finite() && self.h_next >= 0.0) {
            return Err(OdeError::InvalidArgument {
                name: "h_next",
                value: self.h_next,
                requirement: "the proposed step must be finite and >= 0 (0 = automatic)",
            });
        }
        Ok(())
    }

    /// Hairer's initial step heuristic (HNW I, II.4), with RMS norms. Costs one evaluation.
    fn initial_step<const N: usize, S: OdeSystem<N>>(
        &self,
        sys: &S,
        t0: f64,
        y0: &[f64; N],
        f0: &[f64; N],
        stats: &mut StepStats,
    ) -> f64 {
        let inv_n = 1.0 / N.max(1) as f64;
        let mut dnf = 0.0;
        let mut dny = 0.0;
        for i in 0..N {
            let sk = self.atol + self.rtol * y0[i].abs();
            dnf += (f0[i] / sk).powi(2);
            dny += (y0[i] / sk).powi(2);
        }
        dnf *= inv_n;
        dny *= inv_n;
        let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
            1e-6
        } else {
            (dny / dnf).sqrt() * 0.01
        };
        h = h.min(self.max_step);
        let y1: [f64; N] = core::array::from_fn(|i| y0[i] + h * f0[i]);
        let f1 = sys.derivatives(t0 + h, &y1);
        stats.evaluations += 1;
        let mut der2 = 0.0;
        for i in 0..N {
            let sk = self.atol + self.rtol * y0[i].abs();
            der2 += ((f1[i] - f0[i]) / sk).powi(2);
        }
        let der2 = (der2 * inv_n).sqrt() / h;
        if !der2.is_finite() {
            // the probe went somewhere bad: start cautiously and let the controller work
            return h;
        }
        let der12 = der2.max(dnf.sqrt());
        let h1 = if der12 <= 1e-15 {
            (h * 1e-3).max(1e-6)
        } else {
            (0.01 / der12).powf(1.0 / M::ERROR_ORDER as f64)
        };
        (100.0 * h).min(h1).min(self.max_step)
    }

    /// Integrate from t0 to t1 (t1 >= t0; t1 == t0 is a no-op), y updated in place, landing
    /// exactly on t1.
    ///
    /// The system is never evaluated beyond t1. Because inputs may change between calls,
    /// the first derivative is always re-evaluated at t0 (FSAL is used only within a call),
    /// so a call costs at least `M::EVALUATIONS + 1` evaluations (7 for Dormand–Prince, 3 for
    /// Kutta). On error, `y` holds the last accepted state
    /// (at the error's `t`).
    pub fn integrate<const N: usize, S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        t0: f64,
        t1: f64,
        y: &mut [f64; N],
    ) -> Result<StepStats, OdeError> {
        check_interval(t0, t1)?;
        self.check_settings()?;
        let mut stats = StepStats::default();
        if t1 == t0 {
            return Ok(stats);
        }
        if !all_finite(y) {
            return Err(OdeError::NonFiniteState { t: t0 });
        }
        let mut k1 = sys.derivatives(t0, y);
        stats.evaluations += 1;
        if !all_finite(&k1) {
            return Err(OdeError::NonFiniteDerivative { t: t0 });
        }

        let mut h = if self.h_next > 0.0 {
            self.h_next
        } else {
            self.initial_step(sys, t0, y, &k1, &mut stats)
        };
        h = h.min(self.max_step);
        let mut err_old = if self.err_old.is_finite() {
            self.err_old.max(ERR_OLD_MIN)
        } else {
            ERR_OLD_MIN
        };
        let (rtol, atol) = (self.rtol, self.atol);
        let inv_n = 1.0 / N.max(1) as f64;
        let mut t = t0;
        let mut rejected_last = false;
        // what caused the most recent rejection, if it was not the error test
        let mut trouble: Option<OdeError> = None;

        loop {
            if stats.accepted + stats.rejected >= MAX_STEPS {
                return Err(OdeError::TooManySteps {
                    t,
                    limit: MAX_STEPS,
                });
            }
            let remaining = t1 - t;
            // Stretch by up to 1 % rather than leave a sliver of a step at the end.
            let last = h * 1.01 >= remaining;
            let hs = if last { remaining } else { h };
            if !last && (h <= 10.0 * f64::EPSILON * t.abs() || h < f64::MIN_POSITIVE) {
                return Err(trouble.unwrap_or(OdeError::StepSizeUnderflow { t, h }));
            }

            // the last step is evaluated exactly at t1, never beyond
            let t_new = if last { t1 } else { t + hs };
            let step = M::attempt(sys, t, hs, t_new, y, &k1);
            stats.evaluations += M::EVALUATIONS;
            let y_new = step.y;

            // RMS of err / (atol + rtol max|y|), in four partial sums (vectorizes)
            let ratio: [f64; N] = core::array::from_fn(|i| {
                step.err[i] / (atol + rtol * y[i].abs().max(y_new[i].abs()))
            });
            let mut part = [0.0; 4];
            for (i, r) in ratio.iter().enumerate() {
                part[i % 4] += r * r;
            }
            let err = (((part[0] + part[1]) + (part[2] + part[3])) * inv_n).sqrt();

            // Non-finite values: treat as a failed step and retry with the largest shrink.
            // If the controller cannot get past it, the underflow check above reports it.
            if !all_finite(&y_new) || !err.is_finite() {
                trouble = Some(if step.derivatives_finite {
                    OdeError::NonFiniteState { t }
                } else {
                    OdeError::NonFiniteDerivative { t }
                });
                stats.rejected += 1;
                rejected_last = true;
                h = hs / MAX_SHRINK;
                continue;
            }

            if err <= 1.0 {
                // accepted
                // (1e-9: a proposal grown to 10 hs by the growth limit misses 10 hs by
                // rounding, and hs = t1 - t varies in the last bits)
                let h_new = if last && hs < h && err < TRUST_ERR && 10.0 * hs <= h * (1.0 + 1e-9) {
                    // Fast path of the rule below for communication steps much shorter
                    // than the proposal (the common case inside fmi2DoStep): the result
                    // is h whatever the controller says (to 1e-9), so skip the powf calls.
                    h
                } else {
                    // err^EXPO1 / err_old^BETA in one exp (err = 0 gives 0)
                    let fac = (Self::EXPO1 * err.ln() - Self::BETA * err_old.ln()).exp() / SAFE;
                    let mut h_new = hs / fac.clamp(MIN_FAC, MAX_SHRINK);
                    if rejected_last {
                        h_new = h_new.min(hs);
                    }
                    if last && hs < h {
                        // The step was shortened to land on t1. Its controller output is
                        // at most 10 hs, which would shrink the proposal for the next call
                        // to the communication interval. Keep the standing proposal h (it
                        // passed the error test on full steps) unless this step's error,
                        // extrapolated without the growth limit, says h is too large
                        // *and* that error is well above the round-off floor of the
                        // estimate (a tiny step's error estimate is mostly round-off,
                        // which would wrongly shrink h).
                        let extrapolated = hs / fac.min(MAX_SHRINK);
                        h_new = if extrapolated >= h || err < TRUST_ERR {
                            h.max(h_new)
                        } else {
                            extrapolated
                        };
                    }
                    h_new
                };
                err_old = err.max(ERR_OLD_MIN);
                stats.accepted += 1;
                rejected_last = false;
                trouble = None;
                *y = y_new;
                if last {
                    self.h_next = h_new.min(self.max_step);
                    self.err_old = err_old;
                    return Ok(stats);
                }
                t += hs;
                h = h_new.min(self.max_step);
                k1 = if M::FSAL {
                    step.k_last
                } else {
                    stats.evaluations += 1;
                    let k = sys.derivatives(t, y);
                    if !all_finite(&k) {
                        return Err(OdeError::NonFiniteDerivative { t });
                    }
                    k
                };
            } else {
                // rejected by the error test
                stats.rejected += 1;
                rejected_last = true;
                trouble = None;
                h = hs / (err.powf(Self::EXPO1) / SAFE).min(MAX_SHRINK);
            }
        }
    }
}

/// Classic fixed-step RK4 from t0 to t1 with internal steps no larger than max_h (the last
/// step shortened to land on t1).
///
/// `max_h = f64::INFINITY` means one step. If `(t1 - t0) / max_h` is within a relative 1e-9
/// of an integer n, exactly n steps are taken (the last one then being at most 1e-9
/// relative longer than max_h) rather than leaving a rounding sliver. On error, `y` holds
/// the state at the error's `t`.
pub fn rk4<const N: usize, S: OdeSystem<N>>(
    sys: &S,
    t0: f64,
    t1: f64,
    y: &mut [f64; N],
    max_h: f64,
) -> Result<(), OdeError> {
    check_interval(t0, t1)?;
    if max_h.is_nan() || max_h <= 0.0 {
        return Err(OdeError::InvalidArgument {
            name: "max_h",
            value: max_h,
            requirement: "the maximum step must be > 0",
        });
    }
    if t1 == t0 {
        return Ok(());
    }
    if !all_finite(y) {
        return Err(OdeError::NonFiniteState { t: t0 });
    }
    let ratio = (t1 - t0) / max_h;
    if ratio > MAX_STEPS as f64 {
        return Err(OdeError::TooManySteps {
            t: t0,
            limit: MAX_STEPS,
        });
    }
    let floor = ratio.floor();
    let n = if floor >= 1.0 && ratio - floor <= 1e-9 * ratio {
        floor
    } else {
        ratio.ceil().max(1.0)
    } as u32;

    let mut ta = t0;
    for i in 1..=n {
        let tb = if i == n { t1 } else { t0 + i as f64 * max_h };
        let h = tb - ta;
        let k1 = sys.derivatives(ta, y);
        let y2: [f64; N] = core::array::from_fn(|j| y[j] + 0.5 * h * k1[j]);
        let k2 = sys.derivatives(ta + 0.5 * h, &y2);
        let y3: [f64; N] = core::array::from_fn(|j| y[j] + 0.5 * h * k2[j]);
        let k3 = sys.derivatives(ta + 0.5 * h, &y3);
        let y4: [f64; N] = core::array::from_fn(|j| y[j] + h * k3[j]);
        let k4 = sys.derivatives(tb, &y4);
        if !(all_finite(&k1) && all_finite(&k2) && all_finite(&k3) && all_finite(&k4)) {
            return Err(OdeError::NonFiniteDerivative { t: ta });
        }
        let y_new: [f64; N] =
            core::array::from_fn(|j| y[j] + h / 6.0 * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j]));
        if !all_finite(&y_new) {
            return Err(OdeError::NonFiniteState { t: ta });
        }
        *y = y_new;
        ta = tb;
    }
    Ok(())
}

#[cfg(test)]
mod tests;
