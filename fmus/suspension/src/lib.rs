//! Vibration and suspension physics shared by the FMUs.
//!
//! The models live here, apart from the FMI plumbing, so that they can be checked against
//! closed-form solutions ([`analytic`]) and linear-systems theory without an FMU in the
//! loop, and so that the FMU crates and their tests use one definition of the equations.
//!
//! All quantities are SI. Displacements are measured from static equilibrium: gravity and
//! the spring preload cancel, so they never appear in the equations of motion (only in
//! [`QuarterCar::static_wheel_load`], for reporting absolute tyre forces).
//!
//! [`ase`] is the two-mass active-suspension plant of lab experiment 10 (Quanser ASE) in the
//! lab's state-space form: the ActiveSuspension FMU simulates it and the
//! SuspensionController FMU designs its feedback for it (one parameter block, [`Ase`]).
//!
//! Everything is `Copy`, allocation-free and statically dispatched because it is evaluated
//! inside `fmi2DoStep` at very small communication steps.

use checks::{non_negative, positive};
use ode::OdeSystem;

pub mod ase;
pub use ase::Ase;

/// Single-DOF mass-spring-damper on a moving base (lab experiment 2: m = 450 kg,
/// k = 26519 N/m, c = 1000 N.s/m).
///
/// m x'' = -k (x - x_base) - c (v - v_base)
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Sdof {
    /// mass, kg
    pub m: f64,
    /// spring stiffness, N/m
    pub k: f64,
    /// viscous damping, N.s/m
    pub c: f64,
}

impl Sdof {
    pub const LAB: Sdof = Sdof {
        m: 450.0,
        k: 26519.0,
        c: 1000.0,
    };

    /// 2 sqrt(k m), N.s/m (≈ 6909.0 for [`Sdof::LAB`])
    #[inline]
    pub fn critical_damping(&self) -> f64 {
        2.0 * (self.k * self.m).sqrt()
    }

    /// ζ = c / c_critical (≈ 0.1447 for [`Sdof::LAB`])
    #[inline]
    pub fn damping_ratio(&self) -> f64 {
        self.c / self.critical_damping()
    }

    /// undamped natural frequency sqrt(k/m), rad/s
    #[inline]
    pub fn natural_frequency(&self) -> f64 {
        (self.k / self.m).sqrt()
    }

    /// x'' in m/s² for displacement x, velocity v and base motion (x_base, v_base)
    #[inline]
    pub fn acceleration(&self, x: f64, v: f64, x_base: f64, v_base: f64) -> f64 {
        (-self.k * (x - x_base) - self.c * (v - v_base)) / self.m
    }

    /// Parameter check: m > 0, k > 0, c >= 0, all finite. The message names the variable,
    /// e.g. "m = -1 kg is invalid: the mass must be > 0".
    pub fn validate(&self) -> Result<(), String> {
        positive("m", self.m, "kg")?;
        positive("k", self.k, "N/m")?;
        non_negative("c", self.c, "N.s/m")
    }
}

/// The SDOF with its base inputs held constant, as an ODE in y = [x, v].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SdofOde {
    pub p: Sdof,
    pub x_base: f64,
    pub v_base: f64,
}

impl OdeSystem<2> for SdofOde {
    #[inline]
    fn derivatives(&self, _t: f64, y: &[f64; 2]) -> [f64; 2] {
        [
            y[1],
            self.p.acceleration(y[0], y[1], self.x_base, self.v_base),
        ]
    }
}

/// Quarter car (lab experiment 3): ms = 208 kg, mu = 28 kg, ks = 18709 N/m,
/// cs = 1300 N.s/m, kt = 127200 N/m, ct = 10 N.s/m.
///
/// ms zs'' = -ks (zs - zu) - cs (vs - vu)
/// mu zu'' =  ks (zs - zu) + cs (vs - vu) - kt (zu - zr) - ct (vu - zr_dot)
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct QuarterCar {
    /// sprung (body) mass, kg
    pub ms: f64,
    /// unsprung (wheel) mass, kg
    pub mu: f64,
    /// suspension stiffness, N/m
    pub ks: f64,
    /// suspension damping, N.s/m
    pub cs: f64,
    /// tyre stiffness, N/m
    pub kt: f64,
    /// tyre damping, N.s/m
    pub ct: f64,
}

impl QuarterCar {
    pub const LAB: QuarterCar = QuarterCar {
        ms: 208.0,
        mu: 28.0,
        ks: 18709.0,
        cs: 1300.0,
        kt: 127200.0,
        ct: 10.0,
    };

    /// state order y = [zs, vs, zu, vu]; returns [zs', vs', zu', vu']
    #[inline]
    pub fn derivatives(&self, y: &[f64; 4], zr: f64, zr_dot: f64) -> [f64; 4] {
        let [zs, vs, zu, vu] = *y;
        let f_susp = self.ks * (zs - zu) + self.cs * (vs - vu);
        let f_tyre = self.kt * (zr - zu) + self.ct * (zr_dot - vu);
        [vs, -f_susp / self.ms, vu, (f_susp + f_tyre) / self.mu]
    }

    /// dynamic tyre force deviation from static load, compression positive:
    /// kt (zr - zu) + ct (zr_dot - vu), N
    #[inline]
    pub fn tyre_force_dynamic(&self, y: &[f64; 4], zr: f64, zr_dot: f64) -> f64 {
        self.kt * (zr - y[2]) + self.ct * (zr_dot - y[3])
    }

    /// static wheel load (ms + mu) g, N
    #[inline]
    pub fn static_wheel_load(&self, g: f64) -> f64 {
        (self.ms + self.mu) * g
    }

    /// The linear state space x' = A x + B u with x = [zs, vs, zu, vu], u = [zr, zr_dot],
    /// as plain row-major arrays (A, B).
    pub fn state_space(&self) -> ([[f64; 4]; 4], [[f64; 2]; 4]) {
        let QuarterCar {
            ms,
            mu,
            ks,
            cs,
            kt,
            ct,
        } = *self;
        let a = [
            [0.0, 1.0, 0.0, 0.0],
            [-ks / ms, -cs / ms, ks / ms, cs / ms],
            [0.0, 0.0, 0.0, 1.0],
            [ks / mu, cs / mu, -(ks + kt) / mu, -(cs + ct) / mu],
        ];
        let b = [[0.0, 0.0], [0.0, 0.0], [0.0, 0.0], [kt / mu, ct / mu]];
        (a, b)
    }

    /// Body-bounce and wheel-hop undamped natural frequencies (Hz), in that order.
    ///
    /// Exact eigenfrequencies of the undamped 2-DOF system, det(K - ω² M) = 0 with
    /// M = diag(ms, mu), K = [[ks, -ks], [-ks, ks + kt]], i.e.
    /// ms mu λ² - (ks mu + (ks + kt) ms) λ + ks kt = 0 for λ = ω². The larger root is
    /// taken from the quadratic formula (no cancellation), the smaller from the product of
    /// the roots, so both are accurate to rounding even when they are far apart.
    pub fn natural_frequencies_hz(&self) -> (f64, f64) {
        let a = self.ms * self.mu;
        let b = self.ks * self.mu + (self.ks + self.kt) * self.ms;
        let c = self.ks * self.kt;
        // b² - 4ac = (ks mu - (ks+kt) ms)² + 4 ks² ms mu >= 0: no rounding to a negative
        let d = self.ks * self.mu - (self.ks + self.kt) * self.ms;
        let disc = (d * d + 4.0 * self.ks * self.ks * a).sqrt();
        let lambda_hi = (b + disc) / (2.0 * a);
        let lambda_lo = c / (a * lambda_hi);
        let to_hz = |lambda: f64| lambda.sqrt() / (2.0 * core::f64::consts::PI);
        (to_hz(lambda_lo), to_hz(lambda_hi))
    }

    /// masses > 0, stiffnesses > 0, dampings >= 0, all finite; the message names the
    /// variable and its unit.
    pub fn validate(&self) -> Result<(), String> {
        positive("ms", self.ms, "kg")?;
        positive("mu", self.mu, "kg")?;
        positive("ks", self.ks, "N/m")?;
        non_negative("cs", self.cs, "N.s/m")?;
        positive("kt", self.kt, "N/m")?;
        non_negative("ct", self.ct, "N.s/m")
    }
}

/// The quarter car with its road inputs held constant, as an ODE in y = [zs, vs, zu, vu].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuarterCarOde {
    pub p: QuarterCar,
    pub zr: f64,
    pub zr_dot: f64,
}

impl OdeSystem<4> for QuarterCarOde {
    #[inline]
    fn derivatives(&self, _t: f64, y: &[f64; 4]) -> [f64; 4] {
        self.p.derivatives(y, self.zr, self.zr_dot)
    }
}

/// Closed-form references (used by tests here and by the FMU crates' tests).
///
/// The acceleration is obtained by differentiating the closed form, not from the equation
/// of motion, so the equation of motion is an independent check of the formulas.
pub mod analytic {
    /// |ζ - 1| at or below this is treated as exactly critical.
    ///
    /// Using the critical formula for ζ = 1 ± δ changes the response by O(δ) relative to
    /// its amplitude (≤ 1e-9), far below any integrator tolerance; the over-damped formula,
    /// whose two modal amplitudes grow like 1/sqrt(ζ² - 1) and cancel, loses only
    /// ~eps / sqrt(2δ) ≈ 5e-12 relative at the threshold. 1e-9 also comfortably absorbs
    /// the few-ulp rounding of c = 2 sqrt(k m) computed by a caller.
    pub const CRITICAL_THRESHOLD: f64 = 1e-9;

    /// Free response of m x'' + c x' + k x = 0 from (x0, v0): returns (x, v, a) at t.
    ///
    /// Exact for the under-damped (ζ < 1), critically damped (|ζ - 1| <=
    /// [`CRITICAL_THRESHOLD`]) and over-damped (ζ > 1) cases. Requires m > 0, k > 0, c >= 0.
    pub fn sdof_free_response(m: f64, c: f64, k: f64, x0: f64, v0: f64, t: f64) -> (f64, f64, f64) {
        let wn = (k / m).sqrt();
        let zeta = c / (2.0 * (k * m).sqrt());
        if (zeta - 1.0).abs() <= CRITICAL_THRESHOLD {
            // x = e^{σt} (A + B t), σ = -ωn; each derivative maps (A, B) -> (σA + B, σB)
            let s = -wn;
            let e = (s * t).exp();
            let (a0, b0) = (x0, v0 - s * x0);
            let (a1, b1) = (s * a0 + b0, s * b0);
            let (a2, b2) = (s * a1 + b1, s * b1);
            (e * (a0 + b0 * t), e * (a1 + b1 * t), e * (a2 + b2 * t))
        } else if zeta < 1.0 {
            // x = e^{σt} (A cos ωd t + B sin ωd t), σ = -ζωn;
            // each derivative maps (A, B) -> (σA + ωd B, σB - ωd A)
            let s = -zeta * wn;
            let wd = wn * ((1.0 - zeta) * (1.0 + zeta)).sqrt();
            let e = (s * t).exp();
            let (sin, cos) = (wd * t).sin_cos();
            let (a0, b0) = (x0, (v0 - s * x0) / wd);
            let (a1, b1) = (s * a0 + wd * b0, s * b0 - wd * a0);
            let (a2, b2) = (s * a1 + wd * b1, s * b1 - wd * a1);
            (
                e * (a0 * cos + b0 * sin),
                e * (a1 * cos + b1 * sin),
                e * (a2 * cos + b2 * sin),
            )
        } else {
            // x = C1 e^{r1 t} + C2 e^{r2 t} with the slow root r1 computed from
            // r1 r2 = ωn² to avoid cancellation at large ζ
            let q = ((zeta - 1.0) * (zeta + 1.0)).sqrt();
            let r2 = -wn * (zeta + q);
            let r1 = -wn / (zeta + q);
            let c1 = (v0 - r2 * x0) / (r1 - r2);
            let c2 = (r1 * x0 - v0) / (r1 - r2);
            let (e1, e2) = ((r1 * t).exp(), (r2 * t).exp());
            (
                c1 * e1 + c2 * e2,
                c1 * r1 * e1 + c2 * r2 * e2,
                c1 * r1 * r1 * e1 + c2 * r2 * r2 * e2,
            )
        }
    }

    /// Response to a base step: x_base jumps to `step` at t = 0 (v_base = 0), from rest at 0;
    /// i.e. x(t) = step + free response from (-step, 0). Returns (x, v, a).
    ///
    /// (The damper sees no impulse: the base velocity is taken as 0, not a Dirac.)
    pub fn sdof_base_step_response(m: f64, c: f64, k: f64, step: f64, t: f64) -> (f64, f64, f64) {
        let (x, v, a) = sdof_free_response(m, c, k, -step, 0.0, t);
        (step + x, v, a)
    }
}

#[cfg(test)]
mod tests;
