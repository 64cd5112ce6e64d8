//! Events of a Model Exchange FMU (FMI 2.0 3.1 and 3.2.2, FMI 3.0 3.1): which event indicators
//! changed sign over a step, the bracketing root finder that locates the first crossing, and
//! the event iteration (fmi2NewDiscreteStates / fmi3UpdateDiscreteStates until the FMU needs
//! no more).

use crate::error::{Error, Result};
use crate::fmi::me::fmu::MeFmu;

/// The most fmi2NewDiscreteStates (fmi3UpdateDiscreteStates) calls of one event; more is a model whose discrete states
/// never settle (an error).
pub const MAX_EVENT_ITERATIONS: usize = 100;

/// The width within which a state event is located: the bracket [a, b] around the crossing
/// is narrowed until `b - a <= ROOT_TOLERANCE * max(1, |b|)` (the event is then at `b`, the
/// first point past the crossing, as CVODE reports it).
pub const ROOT_TOLERANCE: f64 = 1e-12;

/// Whether an indicator crossed zero going from `a` to `b`: the domain `z > 0` was left or
/// entered (FMI 2.0 3.1). An indicator that starts at exactly zero has not crossed (it is
/// where the last event left it).
pub fn crossed(a: f64, b: f64) -> bool {
    (a > 0.0 && b <= 0.0) || (a < 0.0 && b >= 0.0)
}

/// Whether any indicator crossed from `za` to `zb`.
pub fn any_crossed(za: &[f64], zb: &[f64]) -> bool {
    za.iter().zip(zb).any(|(&a, &b)| crossed(a, b))
}

/// Locate the first zero crossing of the indicators in `(ta, tb]`, given their values `za`
/// at `ta` (none crossed yet) and `zb` at `tb` (some crossed), and `eval(t, z)` filling them
/// at any `t` between. Returns the time just past the first crossing and the indicators
/// there. Secant steps on the earliest crossing indicator (regula falsi), with bisection
/// whenever the same end of the bracket is kept twice in a row (the Illinois remedy for
/// one-sided convergence), so the bracket shrinks at least geometrically.
pub fn locate(
    ta: f64,
    za: &[f64],
    tb: f64,
    zb: &[f64],
    mut eval: impl FnMut(f64, &mut [f64]) -> Result<()>,
) -> Result<(f64, Vec<f64>)> {
    let (mut a, mut b) = (ta, tb);
    let (mut za, mut zb) = (za.to_vec(), zb.to_vec());
    let mut zm = vec![0.0; za.len()];
    let mut kept = 0i8; // +1: a moved last time (b kept); -1: b moved
    let mut same_end = 0;
    for _ in 0..200 {
        let width = b - a;
        let tol = ROOT_TOLERANCE * b.abs().max(1.0);
        if width <= tol {
            break;
        }
        // the earliest secant estimate among the crossing indicators
        let mut t = b;
        for (&x, &y) in za.iter().zip(&zb) {
            if crossed(x, y) && x != y {
                let frac = (x / (x - y)).clamp(0.0, 1.0);
                t = t.min(a + frac * width);
            }
        }
        if same_end >= 2 || !t.is_finite() {
            t = a + 0.5 * width;
            same_end = 0;
        }
        // keep strictly inside, so each iteration shrinks the bracket
        let margin = 0.25 * tol;
        t = t.clamp(a + margin, b - margin);
        eval(t, &mut zm)?;
        if any_crossed(&za, &zm) {
            b = t;
            std::mem::swap(&mut zb, &mut zm);
            same_end = if kept == -1 { same_end + 1 } else { 1 };
            kept = -1;
        } else {
            a = t;
            std::mem::swap(&mut za, &mut zm);
            same_end = if kept == 1 { same_end + 1 } else { 1 };
            kept = 1;
        }
    }
    Ok((b, zb))
}

/// What an event changed (the event iteration's result).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct EventOutcome {
    pub terminate: bool,
    pub states_changed: bool,
    pub nominals_changed: bool,
    pub next_time_event: Option<f64>,
}

/// The event iteration at time `t` of an FMU in event mode: fmi2NewDiscreteStates
/// (fmi3UpdateDiscreteStates) until no more are needed or the simulation is to end, at most
/// [`MAX_EVENT_ITERATIONS`] calls.
pub(crate) fn iterate(fmu: &mut dyn MeFmu, t: f64) -> Result<EventOutcome> {
    let mut out = EventOutcome::default();
    for _ in 0..MAX_EVENT_ITERATIONS {
        let info = fmu.update_discrete_states()?;
        out.states_changed |= info.values_changed;
        out.nominals_changed |= info.nominals_changed;
        out.next_time_event = info.next_event_time;
        if info.terminate {
            out.terminate = true;
            return Ok(out);
        }
        if !info.needed {
            return Ok(out);
        }
    }
    Err(Error::Fmu(format!(
        "{}: the event iteration at t = {t} did not settle: {} still needed new discrete states after {MAX_EVENT_ITERATIONS} calls",
        fmu.name(),
        fmu.update_call()
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossing_is_a_change_of_the_domain_z_positive() {
        assert!(crossed(1.0, -1.0));
        assert!(crossed(1.0, 0.0));
        assert!(crossed(-1.0, 0.0));
        assert!(crossed(-1.0, 2.0));
        assert!(
            !crossed(0.0, 1.0),
            "starting on zero is where an event left it"
        );
        assert!(!crossed(1.0, 2.0));
        assert!(!crossed(-1.0, -2.0));
    }

    /// A falling ball's height h(t) = h0 - g t^2 / 2 hits zero at sqrt(2 h0 / g): the
    /// located time is within the stated tolerance, and just past the crossing.
    #[test]
    fn locates_a_quadratic_root_to_the_stated_tolerance() {
        let (h0, g) = (1.0f64, 9.81f64);
        let exact = (2.0 * h0 / g).sqrt();
        let h = |t: f64| h0 - 0.5 * g * t * t;
        let mut calls = 0;
        let (t, z) = locate(0.0, &[h(0.0)], 1.0, &[h(1.0)], |t, z| {
            calls += 1;
            z[0] = h(t);
            Ok(())
        })
        .unwrap();
        assert!(t >= exact, "{t} is before the crossing {exact}");
        assert!(t - exact <= ROOT_TOLERANCE * 1.0 + 1e-15, "{t} vs {exact}");
        assert!(z[0] <= 0.0);
        assert!(calls < 60, "{calls} evaluations");
    }

    /// Of two indicators crossing in one step, the earlier crossing is found, even when the
    /// later one has the steeper slope (the line crosses at 0.38, the sine near 0.33).
    #[test]
    fn finds_the_earliest_of_two_crossings() {
        let f = |t: f64, z: &mut [f64]| {
            z[0] = (t * 10.0).sin() + 0.3 - t;
            z[1] = (0.38 - t) * 100.0;
        };
        let mut za = [0.0; 2];
        let mut zb = [0.0; 2];
        f(0.0, &mut za);
        f(0.4, &mut zb);
        let (t, _) = locate(0.0, &za, 0.4, &zb, |t, z| {
            f(t, z);
            Ok(())
        })
        .unwrap();
        // the first root of sin(10 t) + 0.3 - t, found by bisection independently
        let g = |t: f64| (t * 10.0).sin() + 0.3 - t;
        let (mut a, mut b) = (0.3, 0.35);
        assert!(g(a) > 0.0 && g(b) < 0.0);
        for _ in 0..100 {
            let m = 0.5 * (a + b);
            if g(m) > 0.0 {
                a = m
            } else {
                b = m
            }
        }
        assert!((t - b).abs() < 1e-11, "{t} vs {b}");
    }
}
