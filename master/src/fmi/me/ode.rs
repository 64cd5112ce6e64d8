//! A Model Exchange FMU seen as an ODE `dx/dt = f(t, x)` (its inputs held): the right-hand
//! side, the Jacobian-vector product the implicit solvers need, and the event indicators.
//! The solvers call these through closures that cannot fail, so the first FMU error is kept
//! here (and NaN returned, which makes the solver give up) and reported by the caller.

use crate::error::{Error, Result};
use crate::fmi::me::fmu::MeFmu;

/// The ODE of one instance during one integration segment.
pub(crate) struct Ode<'m> {
    pub fmu: &'m mut dyn MeFmu,
    /// value references of the states and of their derivatives (in the states vector order),
    /// for fmi2GetDirectionalDerivative
    pub state_vrs: &'m [u32],
    pub derivative_vrs: &'m [u32],
    /// use fmi2GetDirectionalDerivative for J·v (else finite differences)
    pub directional: bool,
    /// the first error of an FMU call made by the solver
    pub failure: Option<Error>,
    /// right-hand side evaluations (fmi2GetDerivatives calls)
    pub evaluations: u64,
    x_work: Vec<f64>,
    f_work: Vec<f64>,
    /// the solver's last right-hand side (t, x, f(t, x)): the base point of the finite
    /// differences, which diffsol asks for at a point it has just evaluated (n columns of
    /// the Jacobian then cost n evaluations, not 2n)
    base: Option<(f64, Vec<f64>, Vec<f64>)>,
}

impl<'m> Ode<'m> {
    pub fn new(
        fmu: &'m mut dyn MeFmu,
        state_vrs: &'m [u32],
        derivative_vrs: &'m [u32],
        directional: bool,
    ) -> Self {
        let n = state_vrs.len();
        Ode {
            fmu,
            state_vrs,
            derivative_vrs,
            directional,
            failure: None,
            evaluations: 0,
            x_work: vec![0.0; n],
            f_work: vec![0.0; n],
            base: None,
        }
    }

    /// Set time and states.
    pub fn set(&mut self, t: f64, x: &[f64]) -> Result<()> {
        self.fmu.set_time(t)?;
        if !x.is_empty() {
            self.fmu.set_continuous_states(x)?;
        }
        Ok(())
    }

    fn try_rhs(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<()> {
        self.set(t, x)?;
        self.evaluations += 1;
        if dx.is_empty() {
            return Ok(());
        }
        self.fmu.get_derivatives(dx)
    }

    /// `dx = f(t, x)`; on an FMU error NaN (the error kept).
    pub fn rhs(&mut self, t: f64, x: &[f64], dx: &mut [f64]) {
        match self.try_rhs(t, x, dx) {
            Ok(()) => self.keep_base(t, x, dx),
            Err(e) => self.fail(e, dx),
        }
    }

    fn keep_base(&mut self, t: f64, x: &[f64], f: &[f64]) {
        match &mut self.base {
            Some((bt, bx, bf)) => {
                *bt = t;
                bx.copy_from_slice(x);
                bf.copy_from_slice(f);
            }
            None => self.base = Some((t, x.to_vec(), f.to_vec())),
        }
    }

    fn fail(&mut self, e: Error, out: &mut [f64]) {
        self.failure.get_or_insert(e);
        out.fill(f64::NAN);
    }

    /// `y = (∂f/∂x)(t, x) · v`: from fmi2GetDirectionalDerivative when the FMU provides it,
    /// else a forward difference along `v` (one evaluation, two when f(t, x) is not the last
    /// one the solver made; step sqrt(ε)·(1 + |x|)/|v|).
    pub fn jac_vec(&mut self, t: f64, x: &[f64], v: &[f64], y: &mut [f64]) {
        let r = if self.directional {
            self.set(t, x).and_then(|()| {
                self.fmu
                    .get_directional_derivative(self.derivative_vrs, self.state_vrs, v, y)
            })
        } else {
            self.finite_difference(t, x, v, y)
        };
        if let Err(e) = r {
            self.fail(e, y);
        }
    }

    fn finite_difference(&mut self, t: f64, x: &[f64], v: &[f64], y: &mut [f64]) -> Result<()> {
        let vnorm = v.iter().fold(0.0f64, |m, a| m.max(a.abs()));
        if vnorm == 0.0 {
            y.fill(0.0);
            return Ok(());
        }
        let xnorm = x.iter().fold(0.0f64, |m, a| m.max(a.abs()));
        let eps = f64::EPSILON.sqrt() * (1.0 + xnorm) / vnorm;
        let mut xw = std::mem::take(&mut self.x_work);
        let mut fw = std::mem::take(&mut self.f_work);
        for ((w, a), b) in xw.iter_mut().zip(x).zip(v) {
            *w = a + eps * b;
        }
        let cached = match &self.base {
            Some((bt, bx, bf)) if *bt == t && bx.as_slice() == x => {
                fw.copy_from_slice(bf);
                true
            }
            _ => false,
        };
        let r = self.try_rhs(t, &xw, y).and_then(|()| {
            if cached {
                return Ok(());
            }
            self.try_rhs(t, x, &mut fw)?;
            self.keep_base(t, x, &fw);
            Ok(())
        });
        for (o, f0) in y.iter_mut().zip(&fw) {
            *o = (*o - f0) / eps;
        }
        self.x_work = xw;
        self.f_work = fw;
        r
    }

    /// The event indicators at `(t, x)`.
    pub fn indicators(&mut self, t: f64, x: &[f64], z: &mut [f64]) -> Result<()> {
        self.set(t, x)?;
        self.fmu.get_event_indicators(z)
    }

    /// The kept error, or one saying what the solver said at `t`.
    pub fn failure_at(&mut self, t: f64, solver_said: &str) -> Error {
        match self.failure.take() {
            Some(e) => e,
            None => Error::Fmu(format!(
                "{}: the solver failed at t = {t}: {solver_said}",
                self.fmu.name()
            )),
        }
    }
}
