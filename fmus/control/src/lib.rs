//! State-feedback design for the FMUs (lab experiment 10, active suspension).
//!
//! * [`lqr`] / [`care`]: the continuous-time linear-quadratic regulator. The algebraic
//!   Riccati equation `AᵀX + XA − XBR⁻¹BᵀX + Q = 0` is solved by the **matrix sign function**
//!   of the Hamiltonian (Newton iteration with determinant scaling, stopped on a relative-change
//!   test, never after a fixed count), then **refined by Newton–Kleinman** steps (each a
//!   Lyapunov equation, solved exactly by its Kronecker form) until the relative change of `X`
//!   reaches round-off. The result is accepted only if the Riccati residual is small and
//!   `A − BK` is stable.
//! * [`place`]: single-input pole placement by **Ackermann's formula on a scaled model** (time
//!   scaled by the geometric mean of the pole magnitudes, states scaled so the rows of the
//!   controllability matrix are balanced) with a condition-number check of that controllability
//!   matrix, and a verification of the closed-loop eigenvalues.
//! * [`pbh_modes`]: the Popov–Belevitch–Hautus test of every mode, used to reject
//!   uncontrollable designs with a message that names the mode.
//!
//! Everything allocates (dynamic matrices): it runs once, at FMU initialization.

use core::fmt;
use nalgebra::{linalg::Schur, DMatrix};

pub use nalgebra::Complex;

mod care;
mod place;

pub use care::{care, lqr, CareSolution, Lqr};
pub use place::{check_conjugate_pairs, place, Placement};

/// Dynamic real matrix.
pub type Matrix = DMatrix<f64>;

/// Why a design was refused. `Display` starts with the kind ("uncontrollable: ...").
#[derive(Debug, Clone, PartialEq)]
pub enum ControlError {
    /// Malformed arguments: dimensions, non-finite values, R not positive definite, Q not
    /// positive semidefinite, poles not in conjugate pairs.
    InvalidArgument(String),
    /// A mode of A cannot be moved by the input.
    Uncontrollable(String),
    /// An unstable (or marginal) mode of A cannot be moved by the input (LQR).
    NotStabilizable(String),
    /// An unstable (or marginal) mode of A is not seen by the weight Q (LQR).
    NotDetectable(String),
    /// An iteration did not converge or its result failed the residual check.
    NoConvergence(String),
    /// The closed loop would be unstable.
    Unstable(String),
}

impl fmt::Display for ControlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ControlError::InvalidArgument(m) => write!(f, "{m}"),
            ControlError::Uncontrollable(m) => write!(f, "uncontrollable: {m}"),
            ControlError::NotStabilizable(m) => write!(f, "not stabilizable: {m}"),
            ControlError::NotDetectable(m) => write!(f, "not detectable: {m}"),
            ControlError::NoConvergence(m) => write!(f, "no convergence: {m}"),
            ControlError::Unstable(m) => write!(f, "unstable design: {m}"),
        }
    }
}

impl std::error::Error for ControlError {}

/// A mode whose PBH measure is below this (relative to ‖[A, B]‖_F) counts as uncontrollable.
pub const PBH_TOLERANCE: f64 = 1e-9;

/// `a ± bj` formatting of a pole for messages.
pub fn fmt_pole(p: Complex<f64>) -> String {
    if p.im == 0.0 {
        format!("{}", p.re)
    } else if p.im > 0.0 {
        format!("{} + {}j", p.re, p.im)
    } else {
        format!("{} - {}j", p.re, -p.im)
    }
}

/// Sort poles: real part descending (the slowest, most dominant first), then imaginary part
/// descending (of a conjugate pair, the one with positive imaginary part first).
pub fn sort_poles(p: &mut [Complex<f64>]) {
    p.sort_by(|x, y| y.re.total_cmp(&x.re).then(y.im.total_cmp(&x.im)));
}

/// The eigenvalues of a square real matrix (real Schur form), sorted by [`sort_poles`].
pub fn eigenvalues(a: &Matrix) -> Result<Vec<Complex<f64>>, ControlError> {
    if !a.is_square() {
        return Err(ControlError::InvalidArgument(format!(
            "eigenvalues of a {}x{} matrix: it must be square",
            a.nrows(),
            a.ncols()
        )));
    }
    check_finite("A", a)?;
    // nalgebra's double-shift QR has no exceptional shifts and deflates relative to the
    // diagonal: it can stall, e.g. on undamped mechanical models (zero diagonal). A shift
    // σI (eigenvalues λ + σ) changes the iteration; it is removed afterwards.
    let b = balance(a);
    let n = b.nrows();
    let scale = b.norm();
    for shift in [0.0, 0.1, -0.13, 0.37, -0.61] {
        let sigma = shift * scale;
        let m = &b + Matrix::identity(n, n) * sigma;
        if let Some(schur) = Schur::try_new(m, f64::EPSILON, 1000) {
            let mut ev: Vec<Complex<f64>> = schur
                .complex_eigenvalues()
                .iter()
                .map(|e| e - sigma)
                .collect();
            sort_poles(&mut ev);
            return Ok(ev);
        }
    }
    Err(ControlError::NoConvergence(
        "the eigenvalue (Schur) iteration did not converge".into(),
    ))
}

/// Diagonal similarity D⁻¹ A D by powers of 2 (so exact: the eigenvalues are unchanged) that
/// makes row and column norms comparable (Parlett–Reinsch, LAPACK `gebal` without
/// permutations): eigenvalues of badly scaled matrices (entries from 1 to 1e4, as in
/// mechanical models) are computed far more accurately.
pub fn balance(a: &Matrix) -> Matrix {
    const RADIX: f64 = 2.0;
    let n = a.nrows();
    let mut m = a.clone();
    for _sweep in 0..100 {
        let mut done = true;
        for i in 0..n {
            let mut c = 0.0;
            let mut r = 0.0;
            for j in 0..n {
                if j != i {
                    c += m[(j, i)].abs();
                    r += m[(i, j)].abs();
                }
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let s = c + r;
            let mut f = 1.0;
            let mut g = r / RADIX;
            while c < g {
                f *= RADIX;
                c *= RADIX * RADIX;
            }
            g = r * RADIX;
            while c > g {
                f /= RADIX;
                c /= RADIX * RADIX;
            }
            if (c + r) / f < 0.95 * s {
                done = false;
                for j in 0..n {
                    m[(i, j)] /= f;
                    m[(j, i)] *= f;
                }
            }
        }
        if done {
            break;
        }
    }
    m
}

/// Whether every eigenvalue has a negative real part (`max Re` < 0).
pub fn is_stable(poles: &[Complex<f64>]) -> bool {
    poles.iter().all(|p| p.re < 0.0)
}

/// One mode of A with its PBH controllability measure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    pub pole: Complex<f64>,
    /// σ_min([A − λI, B]) / (‖A‖_F + ‖B‖_F): 0 for an uncontrollable mode.
    pub measure: f64,
}

/// The Popov–Belevitch–Hautus test: for every eigenvalue λ of A, the smallest singular value
/// of `[A − λI, B]`, relative to `‖A‖_F + ‖B‖_F`. A mode with a measure below
/// [`PBH_TOLERANCE`] cannot be moved by the input.
pub fn pbh_modes(a: &Matrix, b: &Matrix) -> Result<Vec<Mode>, ControlError> {
    check_dims_ab(a, b)?;
    let scale = a.norm() + b.norm();
    eigenvalues(a)?
        .into_iter()
        .map(|pole| {
            let measure = if scale == 0.0 {
                0.0
            } else {
                let m =
                    DMatrix::<Complex<f64>>::from_fn(a.nrows(), a.ncols() + b.ncols(), |i, j| {
                        if j < a.ncols() {
                            let d = if i == j { pole } else { Complex::new(0.0, 0.0) };
                            Complex::new(a[(i, j)], 0.0) - d
                        } else {
                            Complex::new(b[(i, j - a.ncols())], 0.0)
                        }
                    });
                min_singular_value(m) / scale
            };
            Ok(Mode { pole, measure })
        })
        .collect()
}

/// The first mode the input cannot move, as an [`ControlError::Uncontrollable`].
pub fn check_controllable(a: &Matrix, b: &Matrix) -> Result<(), ControlError> {
    for m in pbh_modes(a, b)? {
        if m.measure < PBH_TOLERANCE {
            return Err(ControlError::Uncontrollable(format!(
                "the mode s = {} of A cannot be moved by the input (PBH test: sigma_min([A - sI, B]) / (|A| + |B|) = {:.3e} < {PBH_TOLERANCE:e}){}",
                fmt_pole(m.pole),
                m.measure,
                if b.norm() == 0.0 { "; the input matrix B is zero" } else { "" }
            )));
        }
    }
    Ok(())
}

pub(crate) fn min_singular_value(m: DMatrix<Complex<f64>>) -> f64 {
    m.svd(false, false)
        .singular_values
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min)
}

pub(crate) fn check_finite(name: &str, m: &Matrix) -> Result<(), ControlError> {
    if m.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(ControlError::InvalidArgument(format!(
            "{name} has a non-finite entry"
        )))
    }
}

pub(crate) fn check_dims_ab(a: &Matrix, b: &Matrix) -> Result<(), ControlError> {
    if !a.is_square() || a.nrows() == 0 {
        return Err(ControlError::InvalidArgument(format!(
            "A is {}x{}: it must be square and not empty",
            a.nrows(),
            a.ncols()
        )));
    }
    if b.nrows() != a.nrows() || b.ncols() == 0 {
        return Err(ControlError::InvalidArgument(format!(
            "B is {}x{}: it must have {} rows and at least one column",
            b.nrows(),
            b.ncols(),
            a.nrows()
        )));
    }
    check_finite("A", a)?;
    check_finite("B", b)
}

/// Maximum absolute column sum.
pub(crate) fn norm1(m: &Matrix) -> f64 {
    m.column_iter()
        .map(|c| c.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests;
