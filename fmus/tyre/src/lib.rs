//! Magic Formula tyre (lab experiment 4): longitudinal and lateral force from Pacejka's
//! Magic Formula in the lab manual's four-coefficient form, combined slip, and the
//! self-aligning torque from a pneumatic trail.
//!
//! ```text
//! F = Fz D sin(C atan(B s - E (B s - atan(B s))))        s = κ (Fx) or α in rad (Fy)
//! ```
//!
//! # Sign conventions
//!
//! Axes as ISO 8855 (x forward, y to the left, z up), slips as in Pacejka's *Tire and Vehicle
//! Dynamics* (the lab manual's plots): longitudinal slip κ = (Ω r_e - V_x)/|V_x| is positive
//! when driving (Fx > 0 pushes the vehicle forward) and -1 for a locked wheel; the slip
//! angle α (rad) is positive when the wheel heads to the left of its velocity
//! (tan α = -V_y/|V_x|) and gives a positive (leftward) Fy. The aligning torque
//! Mz = -t Fy turns the wheel back towards α = 0, so it is negative for positive α.
//!
//! # Combined slip: normalized-slip friction ellipse
//!
//! With both slips present the forces share the friction available. Each slip is normalized
//! by its curve's initial slope (the linear-range force relative to the peak force,
//! B C s = (slip stiffness B C D Fz) s / (D Fz)):
//!
//! ```text
//! κn = Bx Cx κ,   αn = By Cy α,   ρ = sqrt(κn² + αn²)
//! Fx = Fz Dx (κn/ρ) Sx(ρ/(Bx Cx)),   Fy = Fz Dy (αn/ρ) Sy(ρ/(By Cy))     (S: the shape)
//! ```
//!
//! i.e. each curve is evaluated at the resultant slip ρ (in its own units) and the force is
//! pointed along the normalized slip vector. This is Pacejka's similarity method for combined
//! slip (*Tire and Vehicle Dynamics*, ch. 4), with the practical slips κ, α in place of the
//! theoretical σx, σy (so that pure slip is the manual's formula exactly, and κ = -1 is
//! regular) and the normalization by slip stiffness of the brush model. Because |S| <= 1 and
//! (κn/ρ)² + (αn/ρ)² = 1, (Fx/(Dx Fz))² + (Fy/(Dy Fz))² <= 1 for every κ, α: the force stays
//! inside the friction ellipse. For α = 0 the weight κn/ρ is exactly 1 and Fx is the
//! pure-slip [`MagicFormula::force`] bit for bit (likewise Fy for κ = 0).
//! [`CombinedSlip::Independent`] turns the coupling off (each force from its own slip only, as
//! in the manual's separate sweeps).
//!
//! # Aligning torque: brush-model pneumatic trail
//!
//! ```text
//! Mz = -t Fy,   t = t0 (1 - ψ)³ / (1 - ψ + ψ²/3) for ψ < 1,  t = 0 for ψ >= 1,   ψ = ρ/3
//! ```
//!
//! This is the brush model's trail (Pacejka, ch. 3: t = -Mz/Fy with ψ = θ|σ|), with the
//! brush's θ = C_Fα/(3 μ Fz) matched to the Magic Formula's cornering stiffness By Cy Dy Fz
//! and friction Dy, so ψ = By Cy |α| / 3 in pure side slip: the trail is t0 (a third of the
//! half contact length) at α = 0, shrinks as the contact patch starts to slide, and is zero
//! from full sliding (|α| >= 3/(By Cy)) on. Under combined slip ψ = ρ/3: longitudinal slip
//! makes the patch slide earlier too (like MF-Tyre's equivalent slip angle for the trail).
//! Default t0 = 0.03 m (a = 0.09 m, a passenger-car contact patch of 18 cm).
//!
//! # Tyre data sets: separate curves and load dependence
//!
//! A [`Tyre`] has its own longitudinal and lateral curve and, optionally, a
//! [`LoadDependence`] (degressive peak friction and slip stiffness, see [`load`]): the
//! curves are then those at the wheel's load, and the forces are no longer in proportion
//! to it. The lab's surfaces are named data sets ([`Tyre::on`]).
//!
//! Fz <= 0 (wheel lifted) gives zero forces and torque. Everything is `Copy` and free of
//! allocation.

use serde::{Deserialize, Serialize};
use std::f64::consts::FRAC_PI_2;

pub mod load;
pub mod table;
pub use load::LoadDependence;
pub use table::OddTable;

/// |B x| beyond this is clamped: the curve is at its asymptote long before, and it keeps
/// `(1 - E) B x + E atan(B x)` free of 0 * inf for any finite inputs.
const BX_LIMIT: f64 = 1e200;

/// The lab manual's road surfaces, each with its Magic Formula coefficients (the same curve
/// in both directions): the table the Tyre and Vehicle FMUs select from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Surface {
    DryTarmac,
    WetTarmac,
    Snow,
    Ice,
}

impl Surface {
    pub const ALL: [Surface; 4] = [
        Surface::DryTarmac,
        Surface::WetTarmac,
        Surface::Snow,
        Surface::Ice,
    ];

    /// The manual's coefficients B, C, D, E for this surface.
    pub const fn curve(self) -> MagicFormula {
        match self {
            Surface::DryTarmac => MagicFormula::DRY_TARMAC,
            Surface::WetTarmac => MagicFormula::WET_TARMAC,
            Surface::Snow => MagicFormula::SNOW,
            Surface::Ice => MagicFormula::ICE,
        }
    }
}

/// The Magic Formula with four coefficients, as in the lab manual:
/// `F = Fz D sin(C atan(B s - E (B s - atan(B s))))`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MagicFormula {
    /// Stiffness factor (per unit slip; per rad for α), > 0
    pub b: f64,
    /// Shape factor, > 0 (the curve has a peak when C > 1; C > 2 makes it change sign at
    /// large slip unless E = 1)
    pub c: f64,
    /// Peak factor: the peak friction coefficient, F_max = D Fz, > 0
    pub d: f64,
    /// Curvature factor, <= 1 (keeps the argument of the sine monotonic in the slip)
    pub e: f64,
}

impl MagicFormula {
    /// Lab manual, dry tarmac: B 10, C 1.9, D 1, E 0.97
    pub const DRY_TARMAC: MagicFormula = MagicFormula {
        b: 10.0,
        c: 1.9,
        d: 1.0,
        e: 0.97,
    };
    /// Lab manual, wet tarmac: B 12, C 2.3, D 0.82, E 1
    pub const WET_TARMAC: MagicFormula = MagicFormula {
        b: 12.0,
        c: 2.3,
        d: 0.82,
        e: 1.0,
    };
    /// Lab manual, snow: B 5, C 2, D 0.3, E 1
    pub const SNOW: MagicFormula = MagicFormula {
        b: 5.0,
        c: 2.0,
        d: 0.3,
        e: 1.0,
    };
    /// Lab manual, ice: B 4, C 2, D 0.1, E 1
    pub const ICE: MagicFormula = MagicFormula {
        b: 4.0,
        c: 2.0,
        d: 0.1,
        e: 1.0,
    };

    /// The normalized curve `sin(C atan(B x - E (B x - atan(B x))))`, in [-1, 1]; odd in x.
    ///
    /// The argument is evaluated as `(1 - E) B x + E atan(B x)`, the same expression without
    /// the cancellation of `B x - atan(B x)` at large slip (for E = 1 and B x = 1e13 the
    /// printed form loses 3 digits); over the lab's slip range both agree to ~1e-15.
    #[inline]
    pub fn shape(&self, x: f64) -> f64 {
        let bx = (self.b * x).clamp(-BX_LIMIT, BX_LIMIT);
        (self.c * Self::phi(self.e, bx).atan()).sin()
    }

    /// `B x - E (B x - atan(B x))` in terms of u = B x, without cancellation.
    #[inline]
    fn phi(e: f64, u: f64) -> f64 {
        (1.0 - e) * u + e * u.atan()
    }

    /// The friction coefficient F/Fz at slip `slip`: `D shape(slip)`.
    #[inline]
    pub fn mu(&self, slip: f64) -> f64 {
        self.d * self.shape(slip)
    }

    /// The pure-slip force `Fz D shape(slip)` in N; 0 when `fz <= 0` (wheel lifted).
    #[inline]
    pub fn force(&self, slip: f64, fz: f64) -> f64 {
        if fz > 0.0 {
            fz * self.mu(slip)
        } else {
            0.0
        }
    }

    /// B C: the initial slope of [`MagicFormula::shape`]; the slip stiffness is `B C D Fz`.
    #[inline]
    pub fn slope(&self) -> f64 {
        self.b * self.c
    }

    /// The positive slip where the force peaks at exactly `D Fz`, i.e. where
    /// `C atan(B s - E (B s - atan(B s))) = π/2`; `None` when the curve has no finite peak
    /// (C <= 1, or E = 1 with C atan(π/2) <= π/2: it then rises towards its asymptote).
    /// For E = 1 it is `tan(tan(π/(2C)))/B`, for E = 0 `tan(π/(2C))/B`.
    pub fn peak_slip(&self) -> Option<f64> {
        if !(self.c > 1.0 && self.b > 0.0 && self.e <= 1.0) {
            return None;
        }
        // The argument of the outer atan, in u = B s; increasing for E <= 1.
        let phi = |u: f64| Self::phi(self.e, u);
        let target = (FRAC_PI_2 / self.c).tan();
        if self.e == 1.0 && target >= FRAC_PI_2 {
            return None; // sup phi = π/2 for E = 1
        }
        let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
        while phi(hi) < target {
            lo = hi;
            hi *= 2.0;
            if hi > BX_LIMIT {
                return None;
            }
        }
        // bisection down to adjacent doubles
        loop {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if phi(mid) < target {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let u = if target - phi(lo) <= phi(hi) - target {
            lo
        } else {
            hi
        };
        Some(u / self.b)
    }

    /// Checks the coefficients, naming them `B`, `C`, `D`, `E` in the message.
    pub fn validate(&self) -> Result<(), String> {
        self.validate_named(["B", "C", "D", "E"])
    }

    /// Checks the coefficients (B, C, D > 0, E <= 1, all finite), naming them as given
    /// (e.g. the FMU variables they came from).
    pub fn validate_named(&self, names: [&str; 4]) -> Result<(), String> {
        let positive = [
            (names[0], self.b, "stiffness factor"),
            (names[1], self.c, "shape factor"),
            (names[2], self.d, "peak factor (friction coefficient)"),
        ];
        for (name, v, what) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!(
                    "{name} = {v} is invalid: the {what} must be finite and > 0"
                ));
            }
        }
        if !(self.e.is_finite() && self.e <= 1.0) {
            return Err(format!(
                "{} = {} is invalid: the curvature factor must be finite and <= 1 (E > 1 folds the curve back)",
                names[3], self.e
            ));
        }
        Ok(())
    }
}

/// [`MagicFormula::shape`] as a piecewise polynomial ([`OddTable`]), for models that evaluate
/// one curve millions of times (the vehicle: four wheels, several integrator stages per
/// step). Within [`ShapeTable::TOLERANCE`] of the formula and about four times faster than
/// its atan, atan and sin.
///
/// The table is over u = |B x|. For E < 1 the curve has a second, slow scale: (1 - E) u
/// overtakes E atan(u) at u ≈ E π / (2 (1 - E)); the map's scale k is that value, limited
/// to [1, 8], which keeps the map's pole away from t = 1 (for dry tarmac, E = 0.97, it
/// takes the intervals the polynomials cover from 94 % to 100 %). Intervals that miss the
/// tolerance (E just below 1), |B x| beyond about 1e16 and NaN use the formula.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeTable {
    curve: MagicFormula,
    table: OddTable,
}

impl ShapeTable {
    /// Largest difference from [`MagicFormula::shape`] (whose range is [-1, 1]) accepted on
    /// an interval of the table.
    pub const TOLERANCE: f64 = 1e-13;

    pub fn new(curve: &MagicFormula) -> ShapeTable {
        let curve = *curve;
        let e = curve.e;
        let scale = if e < 1.0 && e > 0.0 {
            (e * FRAC_PI_2 / (1.0 - e)).clamp(1.0, 8.0)
        } else {
            1.0
        };
        let b = curve.b;
        ShapeTable {
            curve,
            table: OddTable::new(|u| curve.shape(u / b), scale, Self::TOLERANCE),
        }
    }

    /// The curve the table was built from.
    pub fn curve(&self) -> &MagicFormula {
        &self.curve
    }

    /// Fraction of the intervals that use the polynomials (1 for the lab surfaces).
    pub fn coverage(&self) -> f64 {
        self.table.coverage()
    }

    /// [`MagicFormula::shape`]`(x)` within [`ShapeTable::TOLERANCE`].
    #[inline]
    pub fn shape(&self, x: f64) -> f64 {
        match self.table.eval(self.curve.b * x) {
            Some(v) => v,
            None => self.curve.shape(x),
        }
    }

    /// [`ShapeTable::shape`] of four slips at once (SIMD).
    #[inline(always)]
    pub fn shape4(&self, x: [f64; 4]) -> [f64; 4] {
        let b = self.curve.b;
        let (mut v, answered) = self.table.eval4([b * x[0], b * x[1], b * x[2], b * x[3]]);
        for k in 0..4 {
            if !answered[k] {
                v[k] = self.curve.shape(x[k]);
            }
        }
        v
    }
}

/// How longitudinal and lateral slip interact.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum CombinedSlip {
    /// Normalized-slip friction ellipse (see the crate documentation).
    FrictionEllipse,
    /// No coupling: Fx from κ alone, Fy from α alone (may leave the friction ellipse).
    Independent,
}

/// Pneumatic trail of the brush model: `t0 (1 - ψ)³ / (1 - ψ + ψ²/3)`, 0 from ψ = 1 on.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PneumaticTrail {
    /// Trail at zero slip, m (a third of the half contact length), >= 0
    pub t0: f64,
}

impl PneumaticTrail {
    /// t0 = 0.03 m.
    pub const DEFAULT: PneumaticTrail = PneumaticTrail { t0: 0.03 };

    /// The trail in m at the sliding measure ψ >= 0 (ψ = By Cy |α| / 3 in pure side slip).
    #[inline]
    pub fn trail(&self, psi: f64) -> f64 {
        let psi = psi.abs();
        if psi < 1.0 {
            let r = 1.0 - psi;
            self.t0 * (r * r * r) / (1.0 - psi + psi * psi / 3.0)
        } else {
            0.0
        }
    }

    pub fn validate(&self, name: &str) -> Result<(), String> {
        if self.t0.is_finite() && self.t0 >= 0.0 {
            Ok(())
        } else {
            Err(format!(
                "{name} = {} m is invalid: the pneumatic trail must be finite and >= 0",
                self.t0
            ))
        }
    }
}

/// Tyre forces at the contact point (ISO 8855 axes, see the crate documentation).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Forces {
    /// Longitudinal force, N (positive: driving)
    pub fx: f64,
    /// Lateral force, N (positive for positive α)
    pub fy: f64,
    /// Self-aligning torque -t Fy, N.m
    pub mz: f64,
    /// Fx/Fz (0 when Fz <= 0)
    pub mu_x: f64,
    /// Fy/Fz (0 when Fz <= 0)
    pub mu_y: f64,
}

impl Forces {
    pub const ZERO: Forces = Forces {
        fx: 0.0,
        fy: 0.0,
        mz: 0.0,
        mu_x: 0.0,
        mu_y: 0.0,
    };
}

/// A tyre: a longitudinal and a lateral Magic Formula, their combination, the trail.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Tyre {
    pub longitudinal: MagicFormula,
    pub lateral: MagicFormula,
    pub combined_slip: CombinedSlip,
    pub pneumatic_trail: PneumaticTrail,
    /// load dependence of the peak factors and slip stiffnesses ([`LoadDependence::NONE`]:
    /// the forces are in proportion to the load)
    #[serde(default)]
    pub load: LoadDependence,
}

impl Tyre {
    /// The same curve in both directions (as the lab manual's table), friction-ellipse
    /// combined slip, t0 = 0.03 m.
    pub const fn on(surface: MagicFormula) -> Tyre {
        Tyre {
            longitudinal: surface,
            lateral: surface,
            combined_slip: CombinedSlip::FrictionEllipse,
            pneumatic_trail: PneumaticTrail::DEFAULT,
            load: LoadDependence::NONE,
        }
    }

    /// The load-independent tyre equal to this one at load `fz` (> 0): its curves are those
    /// of [`LoadDependence::curves_at`]. Without load dependence, the tyre itself.
    #[inline]
    pub fn at_load(&self, fz: f64) -> Tyre {
        if self.load.is_none() {
            return *self;
        }
        let (longitudinal, lateral) = self.load.curves_at(&self.longitudinal, &self.lateral, fz);
        Tyre {
            longitudinal,
            lateral,
            load: LoadDependence::NONE,
            ..*self
        }
    }

    /// The tyre on a road of friction scale `s` (> 0; MF-Tyre's λμ): both peak factors D
    /// multiplied by s and both B divided by it, so the peak forces scale and the slip
    /// stiffnesses B C D Fz stay. s = 1: the tyre itself.
    #[inline]
    pub fn with_friction_scale(&self, s: f64) -> Tyre {
        if s == 1.0 {
            return *self;
        }
        let scale = |mf: &MagicFormula| MagicFormula {
            b: mf.b / s,
            d: mf.d * s,
            ..*mf
        };
        Tyre {
            longitudinal: scale(&self.longitudinal),
            lateral: scale(&self.lateral),
            ..*self
        }
    }

    /// Cornering stiffness dFy/dα at α = 0, κ = 0 and load `fz`, N/rad:
    /// By Cy Dy Fz λ(dKy, Fz).
    pub fn cornering_stiffness(&self, fz: f64) -> f64 {
        let lat = self.lateral;
        lat.b * lat.c * lat.d * fz * self.load.factor(self.load.d_ky, fz)
    }

    /// Longitudinal slip stiffness dFx/dκ at κ = 0, α = 0 and load `fz`, N:
    /// Bx Cx Dx Fz λ(dKx, Fz).
    pub fn slip_stiffness(&self, fz: f64) -> f64 {
        let lon = self.longitudinal;
        lon.b * lon.c * lon.d * fz * self.load.factor(self.load.d_kx, fz)
    }

    /// Friction coefficients (Fx/Fz, Fy/Fz) and the sliding measure ψ of the trail at
    /// longitudinal slip `kappa` and slip angle `alpha` (rad), independent of the load.
    #[inline]
    pub fn friction(&self, kappa: f64, alpha: f64) -> (f64, f64, f64) {
        let (lon, lat) = (&self.longitudinal, &self.lateral);
        let kn = lon.slope() * kappa;
        let an = lat.slope() * alpha;
        match self.combined_slip {
            CombinedSlip::Independent => (lon.mu(kappa), lat.mu(alpha), an.abs() / 3.0),
            CombinedSlip::FrictionEllipse => {
                // r = ρ/|κn|: exactly 1 for α = 0, so pure slip is the plain formula.
                let weighted = |mf: &MagicFormula, slip: f64, own: f64, other: f64| {
                    if slip == 0.0 {
                        return 0.0;
                    }
                    let r = 1.0_f64.hypot(other / own);
                    if r.is_finite() {
                        mf.d * mf.shape(slip * r) / r
                    } else {
                        0.0 // own slip negligible against the other
                    }
                };
                (
                    weighted(lon, kappa, kn, an),
                    weighted(lat, alpha, an, kn),
                    kn.hypot(an) / 3.0,
                )
            }
        }
    }

    /// Fx, Fy, Mz and the friction coefficients at longitudinal slip `kappa` (1), slip
    /// angle `alpha` (rad) and wheel load `fz` (N); all zero when `fz <= 0` (or NaN).
    #[inline]
    pub fn forces(&self, kappa: f64, alpha: f64, fz: f64) -> Forces {
        if fz.is_nan() || fz <= 0.0 {
            return Forces::ZERO;
        }
        if !self.load.is_none() {
            return self.at_load(fz).forces(kappa, alpha, fz);
        }
        let (mu_x, mu_y, psi) = self.friction(kappa, alpha);
        let fy = fz * mu_y;
        Forces {
            fx: fz * mu_x,
            fy,
            // 0 - t Fy: +0 rather than -0 without side force
            mz: 0.0 - self.pneumatic_trail.trail(psi) * fy,
            mu_x,
            mu_y,
        }
    }

    /// Checks both curves, the trail and the load dependence; the message names `longitudinal.B`, ...,
    /// `lateral.E`, `pneumatic_trail.t0`, `Fz0`, `dDx`, ...
    pub fn validate(&self) -> Result<(), String> {
        self.longitudinal.validate_named([
            "longitudinal.B",
            "longitudinal.C",
            "longitudinal.D",
            "longitudinal.E",
        ])?;
        self.lateral
            .validate_named(["lateral.B", "lateral.C", "lateral.D", "lateral.E"])?;
        self.pneumatic_trail.validate("pneumatic_trail.t0")?;
        self.load.validate("")
    }

    /// Checks a tyre data set as the FMUs name its variables: `{prefix}Bx`, `{prefix}Cx`,
    /// `{prefix}Dx`, `{prefix}Ex`, `{prefix}By`, ..., `{prefix}t0`, `{prefix}Fz0`,
    /// `{prefix}dDx`, ... Besides the coefficients' own ranges, each curve must have a peak
    /// ([`MagicFormula::peak_slip`]): a data set describes a tyre that saturates and slides.
    pub fn validate_data_set(&self, prefix: &str) -> Result<(), String> {
        for (mf, axis, what) in [
            (&self.longitudinal, "x", "longitudinal"),
            (&self.lateral, "y", "lateral"),
        ] {
            let names = ["B", "C", "D", "E"].map(|n| format!("{prefix}{n}{axis}"));
            mf.validate_named([&names[0], &names[1], &names[2], &names[3]])?;
            if mf.peak_slip().is_none() {
                return Err(format!(
                    "{} = {} is invalid: the {what} curve (B {}, C {}, D {}, E {}) has no peak \
                     (the force never saturates: the curve needs C > 1, and C > 1.5647 when \
                     E = 1)",
                    names[1], mf.c, mf.b, mf.c, mf.d, mf.e
                ));
            }
        }
        self.pneumatic_trail.validate(&format!("{prefix}t0"))?;
        self.load.validate(prefix)
    }
}

#[cfg(test)]
mod tests;
