//! The four wheels' tyre forces at once, in SIMD lanes, from tables of the curve.

use std::sync::Arc;
use tyre::{OddTable, ShapeTable, Tyre};
use wide::f64x4;

/// The tyres of the four wheels (one data set per axle), with what makes their evaluation fast.
///
/// For the usual tyre (one curve in both directions, friction-ellipse combined slip) both
/// forces come from one evaluation of the curve at the resultant normalized slip
/// ρ = B C sqrt(κ² + α²): μx = D S(ρ/(B C)) B C κ/ρ, μy = D S(ρ/(B C)) B C α/ρ, which is the
/// library's formula (its per-direction evaluations `D S(s r)/r` at s r = ±ρ/(B C) coincide
/// because S is odd; the unit tests check the two agree), the four wheels at once in SIMD lanes, and the curve from a
/// [`ShapeTable`] (within 1e-13 of the formula): libm's atan, atan and sin were most of
/// the vehicle's cost. A lane with zero or non-finite slip, and any other tyre, takes the
/// library's path, as do different front and rear tyres and load-dependent ones
/// ([`TyreModel::friction4_road`]). The slip angles' atan comes from a table too ([`OddTable`], within
/// [`ATAN_TOLERANCE`] of libm's, which it falls back on beyond |tan α| = 6).
#[derive(Debug, Clone, PartialEq)]
pub struct TyreModel {
    /// the front axle's tyre
    pub tyre: Tyre,
    /// the rear axle's tyre
    pub rear: Tyre,
    /// the curve's table when the fast path applies
    table: Option<Arc<ShapeTable>>,
    /// whether a tyre's friction depends on its load
    load_dependent: bool,
    /// each wheel's pneumatic trail
    trails: [tyre::PneumaticTrail; 4],
    atan: Arc<OddTable>,
}

/// Largest difference of the slip angles' atan from libm's, rad.
pub const ATAN_TOLERANCE: f64 = 4e-15;

impl TyreModel {
    /// The same tyre on all four wheels.
    pub fn new(tyre: Tyre) -> TyreModel {
        TyreModel::axles(tyre, tyre)
    }

    /// `front` on the front wheels, `rear` on the rear wheels.
    pub fn axles(front: Tyre, rear: Tyre) -> TyreModel {
        let tyre = front;
        // (without load dependence, its nominal load does not matter)
        let same = |a: &Tyre, b: &Tyre| {
            a.longitudinal == b.longitudinal
                && a.lateral == b.lateral
                && a.combined_slip == b.combined_slip
                && a.pneumatic_trail == b.pneumatic_trail
                && a.load.is_none()
                && b.load.is_none()
        };
        let uniform = tyre.combined_slip == tyre::CombinedSlip::FrictionEllipse
            && tyre.longitudinal == tyre.lateral
            && same(&front, &rear);
        TyreModel {
            tyre,
            rear,
            load_dependent: !(front.load.is_none() && rear.load.is_none()),
            trails: [
                front.pneumatic_trail,
                front.pneumatic_trail,
                rear.pneumatic_trail,
                rear.pneumatic_trail,
            ],
            table: uniform.then(|| Arc::new(ShapeTable::new(&tyre.lateral))),
            atan: Arc::new(OddTable::new(f64::atan, 1.0, ATAN_TOLERANCE)),
        }
    }

    /// atan of each lane (the slip angles from tan α).
    #[inline]
    pub fn atan4(&self, z: [f64; 4]) -> [f64; 4] {
        let (mut v, answered) = self.atan.eval4(z);
        for k in 0..4 {
            if !answered[k] {
                v[k] = z[k].atan();
            }
        }
        v
    }

    /// The tyre of wheel i (FL, FR: front; RL, RR: rear).
    #[inline(always)]
    pub fn of(&self, i: usize) -> &Tyre {
        if i < 2 {
            &self.tyre
        } else {
            &self.rear
        }
    }

    /// Whether a tyre's friction depends on its load (then [`TyreModel::friction4_road`]).
    #[inline(always)]
    pub fn load_dependent(&self) -> bool {
        self.load_dependent
    }

    /// The pneumatic trail of wheel i's tyre.
    #[inline(always)]
    pub fn trail(&self, i: usize) -> &tyre::PneumaticTrail {
        &self.trails[i]
    }

    /// [`Tyre::friction`] of the four wheels at their loads `fz` on a road of friction scale
    /// `scale` (the tyre of [`Tyre::at_load`], then [`Tyre::with_friction_scale`]; scale 0:
    /// no friction): (μx, μy, ψ) per wheel.
    pub fn friction4_road(
        &self,
        kappa: &[f64; 4],
        alpha: &[f64; 4],
        fz: &[f64; 4],
        scale: &[f64; 4],
    ) -> ([f64; 4], [f64; 4], [f64; 4]) {
        let mut out = ([0.0; 4], [0.0; 4], [0.0; 4]);
        for i in 0..4 {
            if scale[i] > 0.0 {
                let t = self.of(i).at_load(fz[i]).with_friction_scale(scale[i]);
                (out.0[i], out.1[i], out.2[i]) = t.friction(kappa[i], alpha[i]);
            }
        }
        out
    }

    /// [`Tyre::friction`] of the four wheels: (μx, μy, ψ) per wheel (for a load-dependent
    /// tyre: at its nominal load).
    #[inline]
    pub fn friction4(&self, kappa: &[f64; 4], alpha: &[f64; 4]) -> ([f64; 4], [f64; 4], [f64; 4]) {
        let tyre = &self.tyre;
        let mut out = ([0.0; 4], [0.0; 4], [0.0; 4]);
        let Some(table) = &self.table else {
            for i in 0..4 {
                (out.0[i], out.1[i], out.2[i]) = self.of(i).friction(kappa[i], alpha[i]);
            }
            return out;
        };
        let mf = table.curve();
        // x = ρ/(B C) = sqrt(κ² + α²) directly, and 1/x beside the table lookup rather than a
        // division after it: this chain of dependent operations is the vehicle's critical path
        let (k, a) = (f64x4::from(*kappa), f64x4::from(*alpha));
        let x = (k * k + a * a).sqrt();
        let inv_x = f64x4::ONE / x;
        let shape = f64x4::from(table.shape4(x.to_array()));
        let f = f64x4::splat(mf.d) * shape;
        let (mx, my, psi) = (
            (f * (k * inv_x)).to_array(),
            (f * (a * inv_x)).to_array(),
            (x * f64x4::splat(mf.slope() / 3.0)).to_array(),
        );
        let rho = x.to_array();
        for i in 0..4 {
            out.0[i] = mx[i];
            out.1[i] = my[i];
            out.2[i] = psi[i];
            if !(rho[i] > 0.0 && rho[i] < f64::INFINITY) {
                // zero slip, or a non-finite one: let the library decide
                (out.0[i], out.1[i], out.2[i]) = tyre.friction(kappa[i], alpha[i]);
            }
        }
        out
    }
}
