use super::*;
use core::cell::Cell;
use std::f64::consts::PI;

/// y_i' = -lambda_i y_i, exact: y_i(t) = y_i(0) exp(-lambda_i t)
struct Decay {
    lambda: [f64; 3],
}
impl OdeSystem<3> for Decay {
    fn derivatives(&self, _t: f64, y: &[f64; 3]) -> [f64; 3] {
        core::array::from_fn(|i| -self.lambda[i] * y[i])
    }
}

/// x'' = -w^2 x as y = [x, v]; exact from (1, 0): x = cos(w t), v = -w sin(w t)
struct Oscillator {
    w: f64,
}
impl OdeSystem<2> for Oscillator {
    fn derivatives(&self, _t: f64, y: &[f64; 2]) -> [f64; 2] {
        [y[1], -self.w * self.w * y[0]]
    }
}
impl Oscillator {
    fn exact(&self, t: f64) -> [f64; 2] {
        [(self.w * t).cos(), -self.w * (self.w * t).sin()]
    }
}

/// Wraps a system and records the largest time it was evaluated at, and the call count.
struct Recording<S> {
    inner: S,
    max_t: Cell<f64>,
    calls: Cell<u32>,
}
impl<S> Recording<S> {
    fn new(inner: S) -> Self {
        Recording {
            inner,
            max_t: Cell::new(f64::NEG_INFINITY),
            calls: Cell::new(0),
        }
    }
}
impl<const N: usize, S: OdeSystem<N>> OdeSystem<N> for Recording<S> {
    fn derivatives(&self, t: f64, y: &[f64; N]) -> [f64; N] {
        self.max_t.set(self.max_t.get().max(t));
        self.calls.set(self.calls.get() + 1);
        self.inner.derivatives(t, y)
    }
}

fn max_abs_diff<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

const OSC_W: f64 = 2.0 * PI * 1.3;

/// Largest error relative to y0 of `ig` on the three decays, compared at every point of a
/// communication grid of 0.05 s over 5 s (relative to the initial amplitude: the atol floor
/// makes late relative errors of the tiny fast component meaningless).
fn decay_error<M: EmbeddedPair>(mut ig: Adaptive<M>) -> f64 {
    let sys = Decay {
        lambda: [0.5, 2.0, 10.0],
    };
    let y0 = [1.0, -3.0, 2.0];
    let mut y = y0;
    let mut max_rel = 0.0f64;
    for n in 1..=100 {
        let (ta, tb) = ((n - 1) as f64 * 0.05, n as f64 * 0.05);
        ig.integrate(&sys, ta, tb, &mut y).unwrap();
        for i in 0..3 {
            let exact = y0[i] * (-sys.lambda[i] * tb).exp();
            max_rel = max_rel.max((y[i] - exact).abs() / y0[i].abs());
        }
    }
    max_rel
}

#[test]
fn dopri5_exponential_decay_matches_closed_form() {
    let max_rel = decay_error(Dopri5::new(1e-10, 1e-12));
    eprintln!("decay: max error relative to y0 = {max_rel:e}");
    assert!(max_rel < 1e-8, "{max_rel:e}");
}

#[test]
fn dopri5_harmonic_oscillator_matches_closed_form() {
    let sys = Oscillator { w: OSC_W };
    let mut y = [1.0, 0.0];
    let mut ig = Dopri5::new(1e-10, 1e-12);
    let mut max_err = 0.0f64;
    for n in 1..=1000 {
        let (ta, tb) = ((n - 1) as f64 * 0.01, n as f64 * 0.01);
        ig.integrate(&sys, ta, tb, &mut y).unwrap();
        let ex = sys.exact(tb);
        max_err = max_err
            .max((y[0] - ex[0]).abs())
            .max((y[1] - ex[1]).abs() / OSC_W);
    }
    eprintln!("oscillator (13 periods, 0.01 s grid): max error = {max_err:e}");
    assert!(max_err < 1e-8, "{max_err:e}");
}

#[test]
fn dopri5_long_interval_in_one_call() {
    let sys = Oscillator { w: OSC_W };
    let mut y = [1.0, 0.0];
    let mut ig = Dopri5::new(1e-10, 1e-12);
    let stats = ig.integrate(&sys, 0.0, 10.0, &mut y).unwrap();
    let err = max_abs_diff(&y, &sys.exact(10.0)) / OSC_W;
    eprintln!("oscillator, one 10 s call: error = {err:e}, {stats:?}");
    assert!(err < 1e-8, "{err:e}");
    assert!(stats.accepted > 10);
}

#[test]
fn dopri5_very_short_interval() {
    let sys = Oscillator { w: OSC_W };
    for &start in &[0.0, 0.37, 1000.0] {
        let mut y = sys.exact(start);
        let mut ig = Dopri5::new(1e-10, 1e-12);
        ig.integrate(&sys, start, start + 1e-6, &mut y).unwrap();
        let err = max_abs_diff(&y, &sys.exact(start + 1e-6));
        // at t = 1000 the time grid itself only resolves ~1e-13 s
        assert!(err < 1e-10, "start {start}: {err:e}");
    }
}

#[test]
fn dopri5_global_error_follows_tolerance() {
    let sys = Oscillator { w: OSC_W };
    let mut previous = f64::INFINITY;
    for &tol in &[1e-4, 1e-6, 1e-8, 1e-10] {
        let mut y = [1.0, 0.0];
        let mut ig = Dopri5::new(tol, tol * 1e-2);
        ig.integrate(&sys, 0.0, 5.0, &mut y).unwrap();
        let err = max_abs_diff(&y, &sys.exact(5.0)) / OSC_W;
        eprintln!("tol {tol:e}: error {err:e}");
        assert!(err < 200.0 * tol, "tol {tol:e}: error {err:e}");
        assert!(err < previous);
        previous = err;
    }
}

#[test]
fn dopri5_lands_exactly_on_t1_and_never_evaluates_beyond() {
    let sys = Recording::new(Oscillator { w: OSC_W });
    let mut ig = Dopri5::new(1e-8, 1e-10);
    let mut y = [1.0, 0.0];
    // awkward end points, including ones not representable as short decimal
    let ends = [0.1, 0.3, 1.0 / 3.0, 0.7, 2.0 / 3.0 + 0.5, 2.9];
    let mut t = 0.0;
    for &t1 in &ends {
        let before = sys.calls.get();
        ig.integrate(&sys, t, t1, &mut y).unwrap();
        assert_eq!(sys.max_t.get(), t1, "evaluated beyond t1 or never at t1");
        assert!(sys.calls.get() > before);
        t = t1;
    }
    let err = max_abs_diff(&y, &sys.inner.exact(2.9)) / OSC_W;
    assert!(err < 1e-6, "{err:e}");
}

#[test]
fn dopri5_many_tiny_calls_match_one_big_call_and_stay_cheap() {
    let sys = Oscillator { w: OSC_W };
    let (rtol, atol) = (1e-10, 1e-12);

    let mut y_big = [1.0, 0.0];
    Dopri5::new(rtol, atol)
        .integrate(&sys, 0.0, 1.0, &mut y_big)
        .unwrap();

    let mut y = [1.0, 0.0];
    let mut ig = Dopri5::new(rtol, atol);
    // warm up over a normal interval so the controller has a proposal
    let warm = ig.integrate(&sys, 0.0, 0.2, &mut y).unwrap();
    let h_before = ig.h_next;
    assert!(
        h_before > 1e-4,
        "proposal {h_before:e} is already below the tiny step"
    );
    let dt = 1e-4;
    let mut total = StepStats::default();
    for n in 0..8000 {
        let ta = 0.2 + n as f64 * dt;
        let tb = if n == 7999 {
            1.0
        } else {
            0.2 + (n + 1) as f64 * dt
        };
        let s = ig.integrate(&sys, ta, tb, &mut y).unwrap();
        total.accepted += s.accepted;
        total.rejected += s.rejected;
        total.evaluations += s.evaluations;
    }
    let diff = max_abs_diff(&y, &y_big) / OSC_W;
    let err = max_abs_diff(&y, &sys.exact(1.0)) / OSC_W;
    eprintln!(
        "tiny calls vs one call: diff {diff:e}, error vs exact {err:e}, warm-up {warm:?}, \
         tiny calls {total:?}, h_next {h_before:e} -> {:e}",
        ig.h_next
    );
    assert!(diff < 1e-8, "{diff:e}");
    assert!(err < 1e-8, "{err:e}");
    // one step per call (7 evaluations: fresh k1 plus 6 stages), no rejections
    assert_eq!(total.accepted, 8000);
    assert_eq!(total.rejected, 0);
    assert_eq!(total.evaluations, 7 * 8000);
    // the proposal was not shrunk to the tiny interval
    assert!(ig.h_next > 10.0 * dt, "{:e}", ig.h_next);
}

#[test]
fn dopri5_tiny_call_keeps_the_proposal() {
    let sys = Oscillator { w: OSC_W };
    let mut ig = Dopri5::new(1e-8, 1e-10);
    let mut y = [1.0, 0.0];
    ig.integrate(&sys, 0.0, 1.0, &mut y).unwrap();
    let (ig_at_1, y_at_1) = (ig, y);
    let h = ig.h_next;
    ig.integrate(&sys, 1.0, 1.0 + 1e-6, &mut y).unwrap();
    assert_eq!(ig.h_next, h);
    // the next long call costs the same as without the tiny call in between
    let with_tiny = ig.integrate(&sys, 1.0 + 1e-6, 2.0, &mut y).unwrap();
    let (mut ig2, mut y2) = (ig_at_1, y_at_1);
    let without = ig2.integrate(&sys, 1.0, 2.0, &mut y2).unwrap();
    eprintln!("after a tiny call: {with_tiny:?}; without it: {without:?}");
    assert!(
        with_tiny.accepted + with_tiny.rejected <= without.accepted + without.rejected + 1,
        "{with_tiny:?} vs {without:?}"
    );
    assert!(max_abs_diff(&y, &y2) / OSC_W < 1e-7);
}

#[test]
fn dopri5_max_step_is_respected() {
    let sys = Recording::new(Decay {
        lambda: [0.1, 0.1, 0.1],
    });
    let mut ig = Dopri5::new(1e-6, 1e-9).with_max_step(0.01);
    let mut y = [1.0; 3];
    let s = ig.integrate(&sys, 0.0, 1.0, &mut y).unwrap();
    assert!(s.accepted >= 100, "{s:?}");
    assert!(ig.h_next <= 0.01);
}

#[test]
fn dopri5_counts_evaluations() {
    let sys = Recording::new(Oscillator { w: OSC_W });
    let mut ig = Dopri5::new(1e-8, 1e-10);
    let mut y = [1.0, 0.0];
    // first call: 1 (k1) + 1 (initial step probe) + 6 per attempted step
    let s = ig.integrate(&sys, 0.0, 1.0, &mut y).unwrap();
    assert_eq!(s.evaluations, sys.calls.get());
    assert_eq!(s.evaluations, 2 + 6 * (s.accepted + s.rejected));
    // later calls: no probe
    let s = ig.integrate(&sys, 1.0, 2.0, &mut y).unwrap();
    assert_eq!(s.evaluations, 1 + 6 * (s.accepted + s.rejected));
}

#[test]
fn dopri5_no_op_and_invalid_arguments() {
    let sys = Recording::new(Oscillator { w: OSC_W });
    let mut ig = Dopri5::new(1e-8, 1e-10);
    let mut y = [1.0, 0.0];
    assert_eq!(
        ig.integrate(&sys, 1.0, 1.0, &mut y),
        Ok(StepStats::default())
    );
    assert_eq!(sys.calls.get(), 0);
    assert_eq!(y, [1.0, 0.0]);

    let bad = |e: Result<StepStats, OdeError>, name: &str| match e {
        Err(OdeError::InvalidArgument { name: n, .. }) => assert_eq!(n, name),
        other => panic!("expected invalid {name}, got {other:?}"),
    };
    bad(ig.integrate(&sys, 1.0, 0.5, &mut y), "t1");
    bad(ig.integrate(&sys, f64::NAN, 0.5, &mut y), "t0");
    bad(ig.integrate(&sys, 0.0, f64::INFINITY, &mut y), "t1");
    bad(
        Dopri5::new(-1e-6, 1e-9).integrate(&sys, 0.0, 1.0, &mut y),
        "rtol",
    );
    bad(
        Dopri5::new(1e-6, 0.0).integrate(&sys, 0.0, 1.0, &mut y),
        "atol",
    );
    bad(
        Dopri5::new(1e-6, 1e-9)
            .with_max_step(0.0)
            .integrate(&sys, 0.0, 1.0, &mut y),
        "max_step",
    );
    let mut d = Dopri5::new(1e-6, 1e-9);
    d.h_next = f64::NAN;
    bad(d.integrate(&sys, 0.0, 1.0, &mut y), "h_next");
    assert_eq!(sys.calls.get(), 0);
    let msg = Dopri5::new(-1.0, 1e-9)
        .integrate(&sys, 0.0, 1.0, &mut y)
        .unwrap_err()
        .to_string();
    assert!(msg.starts_with("rtol = -1 is invalid"), "{msg}");
}

#[test]
fn non_finite_derivatives_are_errors() {
    // NaN right away
    let nan = FnOde(|_t: f64, _y: &[f64; 2]| [f64::NAN, 0.0]);
    let mut y = [1.0, 0.0];
    let e = Dopri5::new(1e-8, 1e-10)
        .integrate(&nan, 0.0, 1.0, &mut y)
        .unwrap_err();
    assert_eq!(e, OdeError::NonFiniteDerivative { t: 0.0 });
    assert_eq!(e.to_string(), "derivative became non-finite at t = 0");
    assert_eq!(y, [1.0, 0.0]);
    assert_eq!(
        rk4(&nan, 0.0, 1.0, &mut y, 0.1),
        Err(OdeError::NonFiniteDerivative { t: 0.0 })
    );

    // NaN after t = 0.5: the integrator must stop there with the last good state
    let late = FnOde(|t: f64, y: &[f64; 1]| if t > 0.5 { [f64::NAN] } else { [-y[0]] });
    let mut y = [1.0];
    let e = Dopri5::new(1e-8, 1e-10)
        .integrate(&late, 0.0, 1.0, &mut y)
        .unwrap_err();
    match e {
        OdeError::NonFiniteDerivative { t } => {
            assert!(t > 0.49 && t <= 0.5, "{t}");
            assert!((y[0] - (-t).exp()).abs() < 1e-7, "state {y:?} at {t}");
        }
        other => panic!("{other:?}"),
    }
    let mut y = [1.0];
    match rk4(&late, 0.0, 1.0, &mut y, 0.01) {
        Err(OdeError::NonFiniteDerivative { t }) => assert!((t - 0.5).abs() < 0.011, "{t}"),
        other => panic!("{other:?}"),
    }
    assert!(y[0].is_finite());

    // non-finite initial state
    let osc = Oscillator { w: 1.0 };
    let mut y = [f64::INFINITY, 0.0];
    let e = Dopri5::new(1e-8, 1e-10)
        .integrate(&osc, 1.2, 2.0, &mut y)
        .unwrap_err();
    assert_eq!(e.to_string(), "state became non-finite at t = 1.2");
    assert_eq!(
        rk4(&osc, 1.2, 2.0, &mut y, 0.1),
        Err(OdeError::NonFiniteState { t: 1.2 })
    );
}

#[test]
fn finite_time_blow_up_is_an_error_not_garbage() {
    // y' = y^2, y(0) = 1: y = 1 / (1 - t) blows up at t = 1 (the numerical solution
    // may get a hair past it before the step size collapses)
    let sys = FnOde(|_t: f64, y: &[f64; 1]| [y[0] * y[0]]);
    let mut y = [1.0];
    let e = Dopri5::new(1e-8, 1e-10)
        .integrate(&sys, 0.0, 2.0, &mut y)
        .unwrap_err();
    eprintln!("blow-up: {e} (y = {y:?})");
    assert!(y[0].is_finite());
    match e {
        OdeError::StepSizeUnderflow { t, .. }
        | OdeError::TooManySteps { t, .. }
        | OdeError::NonFiniteDerivative { t }
        | OdeError::NonFiniteState { t } => assert!(t < 1.001 && t > 0.99, "{t}"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn too_many_steps_is_reported() {
    // stiff decay: explicit stability limits h to ~3e-7, so 10 s needs > 1e6 steps
    let sys = FnOde(|_t: f64, y: &[f64; 1]| [-1e7 * y[0]]);
    let mut y = [1.0];
    let e = Dopri5::new(1e-6, 1e-9)
        .integrate(&sys, 0.0, 10.0, &mut y)
        .unwrap_err();
    assert!(
        matches!(
            e,
            OdeError::TooManySteps {
                limit: MAX_STEPS,
                ..
            }
        ),
        "{e:?}"
    );
    assert!(e.to_string().contains("1000000"));
    assert_eq!(
        rk4(&sys, 0.0, 10.0, &mut y, 1e-6),
        Err(OdeError::TooManySteps {
            t: 0.0,
            limit: MAX_STEPS
        })
    );
}

#[test]
fn rk4_is_fourth_order() {
    let sys = Oscillator { w: 2.0 };
    let t1 = 2.0;
    let errors: Vec<f64> = [0.1, 0.05, 0.025, 0.0125]
        .iter()
        .map(|&h| {
            let mut y = [1.0, 0.0];
            rk4(&sys, 0.0, t1, &mut y, h).unwrap();
            max_abs_diff(&y, &sys.exact(t1))
        })
        .collect();
    for w in errors.windows(2) {
        let ratio = w[0] / w[1];
        eprintln!("rk4 error {:e} -> {:e}: ratio {ratio:.3}", w[0], w[1]);
        assert!((14.0..18.0).contains(&ratio), "ratio {ratio}");
    }
}

#[test]
fn rk4_lands_on_t1_with_a_shortened_last_step() {
    // y = [t, t^2/2, t^4]: RK4 integrates polynomials up to degree 4 in t exactly
    let sys = Recording::new(FnOde(|t: f64, _y: &[f64; 3]| [1.0, t, 4.0 * t * t * t]));
    let mut y = [0.0; 3];
    rk4(&sys, 0.0, 1.0, &mut y, 0.3).unwrap();
    // 0.3, 0.3, 0.3, 0.1: four steps of four evaluations
    assert_eq!(sys.calls.get(), 16);
    assert_eq!(sys.max_t.get(), 1.0);
    assert!((y[0] - 1.0).abs() < 1e-15);
    assert!((y[1] - 0.5).abs() < 1e-15);
    assert!((y[2] - 1.0).abs() < 1e-14);

    // an interval that is an integer multiple of max_h up to rounding: no sliver step
    let sys = Recording::new(FnOde(|_t: f64, _y: &[f64; 1]| [1.0]));
    let mut y = [0.0];
    rk4(&sys, 0.0, 0.3, &mut y, 0.1).unwrap();
    assert_eq!(sys.calls.get(), 12);
    assert_eq!(sys.max_t.get(), 0.3);

    // infinite max_h: one step
    let sys = Recording::new(FnOde(|_t: f64, _y: &[f64; 1]| [1.0]));
    rk4(&sys, 0.0, 5.0, &mut y, f64::INFINITY).unwrap();
    assert_eq!(sys.calls.get(), 4);

    // no-op and invalid step
    assert_eq!(rk4(&sys, 1.0, 1.0, &mut y, 0.1), Ok(()));
    assert!(matches!(
        rk4(&sys, 0.0, 1.0, &mut y, 0.0),
        Err(OdeError::InvalidArgument { name: "max_h", .. })
    ));
    assert!(matches!(
        rk4(&sys, 1.0, 0.0, &mut y, 0.1),
        Err(OdeError::InvalidArgument { name: "t1", .. })
    ));
}

#[test]
fn reset_forgets_the_step_history() {
    let sys = Oscillator { w: OSC_W };
    let mut ig = Dopri5::new(1e-8, 1e-10);
    let mut y = [1.0, 0.0];
    ig.integrate(&sys, 0.0, 1.0, &mut y).unwrap();
    assert!(ig.h_next > 0.0);
    ig.reset();
    assert_eq!(ig, Dopri5::new(1e-8, 1e-10));
}

#[test]
fn dopri5_state_round_trips_through_serde() {
    // the FMUs snapshot the integrator (fmi2GetFMUstate); the private controller memory
    // and an infinite max_step must survive, so a restored run continues identically
    let sys = Oscillator { w: OSC_W };
    let mut ig = Dopri5::new(1e-9, 1e-11);
    let mut y = [1.0, 0.0];
    ig.integrate(&sys, 0.0, 0.77, &mut y).unwrap();
    let bytes = postcard::to_allocvec(&ig).unwrap();
    let mut restored: Dopri5 = postcard::from_bytes(&bytes).unwrap();
    assert_eq!(restored, ig);
    assert_eq!(restored.max_step, f64::INFINITY);
    let mut y2 = y;
    let a = ig.integrate(&sys, 0.77, 2.0, &mut y).unwrap();
    let b = restored.integrate(&sys, 0.77, 2.0, &mut y2).unwrap();
    assert_eq!((a, y), (b, y2));
}

#[test]
fn kutta3_matches_closed_forms_and_follows_the_tolerance() {
    let max_rel = decay_error(Kutta3::new(1e-9, 1e-12));
    eprintln!("kutta3 decay: max error relative to y0 = {max_rel:e}");
    assert!(max_rel < 1e-7, "{max_rel:e}");

    let sys = Oscillator { w: OSC_W };
    let mut previous = f64::INFINITY;
    for &tol in &[1e-4, 1e-6, 1e-8] {
        let mut y = [1.0, 0.0];
        let mut ig = Kutta3::new(tol, tol * 1e-2);
        ig.integrate(&sys, 0.0, 5.0, &mut y).unwrap();
        let err = max_abs_diff(&y, &sys.exact(5.0)) / OSC_W;
        eprintln!("kutta3 tol {tol:e}: error {err:e}");
        assert!(err < 200.0 * tol, "tol {tol:e}: error {err:e}");
        assert!(err < previous);
        previous = err;
    }
}

/// One step's error is O(h⁴) (3rd order); the estimate, the 3rd- minus the 2nd-order
/// (midpoint) solution, is O(h³) and close to the midpoint rule's error.
#[test]
fn kutta3_orders_of_the_step_and_of_the_estimate() {
    let sys = Oscillator { w: OSC_W };
    let y0 = [1.0, 0.0];
    let k1 = sys.derivatives(0.0, &y0);
    let mut prev: Option<(f64, f64)> = None;
    for h in [0.02, 0.01, 0.005, 0.0025] {
        let a = Kutta32::attempt(&sys, 0.0, h, h, &y0, &k1);
        let exact = sys.exact(h);
        let local = max_abs_diff(&a.y, &exact);
        let est = a.err.iter().fold(0.0f64, |m, e| m.max(e.abs()));
        let second: [f64; 2] = core::array::from_fn(|i| a.y[i] - a.err[i]);
        let err2 = max_abs_diff(&second, &exact);
        assert!(
            (err2 - est).abs() <= 0.1 * est,
            "h {h}: {err2:e} vs {est:e}"
        );
        if let Some((l, e)) = prev {
            let (p_local, p_est) = ((l / local).log2(), (e / est).log2());
            eprintln!("kutta3 h {h}: local order {p_local:.3}, estimate order {p_est:.3}");
            assert!((p_local - 4.0).abs() < 0.15, "{p_local}");
            assert!((p_est - 3.0).abs() < 0.1, "{p_est}");
        }
        prev = Some((local, est));
    }
}

#[test]
fn kutta3_counts_evaluations_and_lands_on_t1() {
    // short calls: 3 evaluations each (k1 afresh, two more stages), none beyond t1
    let sys = Recording::new(Oscillator { w: OSC_W });
    let mut ig = Kutta3::new(1e-4, 1e-7);
    let mut y = [1.0, 0.0];
    ig.integrate(&sys, 0.0, 0.2, &mut y).unwrap();
    assert!(ig.h_next > 2e-3, "{:e}", ig.h_next);
    let calls = sys.calls.get();
    for n in 0..800 {
        let (ta, tb) = (0.2 + n as f64 * 1e-3, 0.2 + (n + 1) as f64 * 1e-3);
        let s = ig.integrate(&sys, ta, tb, &mut y).unwrap();
        assert_eq!((s.accepted, s.rejected, s.evaluations), (1, 0, 3));
        assert_eq!(sys.max_t.get(), tb);
    }
    assert_eq!(sys.calls.get() - calls, 3 * 800);
    let err = max_abs_diff(&y, &sys.inner.exact(1.0)) / OSC_W;
    assert!(err < 1e-3, "{err:e}");
    // a long call: k1 at the start and after every accepted step but the last, 2 per attempt
    let sys = Recording::new(Oscillator { w: OSC_W });
    let mut ig = Kutta3::new(1e-8, 1e-10);
    let mut y = [1.0, 0.0];
    ig.integrate(&sys, 0.0, 0.5, &mut y).unwrap();
    let s = ig.integrate(&sys, 0.5, 2.0, &mut y).unwrap();
    assert!(s.accepted > 10);
    let first = sys.calls.get() - s.evaluations;
    assert_eq!(s.evaluations, s.accepted + 2 * (s.accepted + s.rejected));
    assert!(first > 0);
    let err = max_abs_diff(&y, &sys.inner.exact(2.0)) / OSC_W;
    assert!(err < 1e-6, "{err:e}");
}
