//! Load dependence of the tyre: a degressive peak friction and slip stiffness, as a tyre data
//! set gives them (MF-Tyre's PDX1/PDX2 and PKX1/PKX2 forms without the exponential).
//!
//! With the normalized load change dfz = (Fz - Fz0)/Fz0, each direction's peak factor and slip
//! stiffness per unit load scale by a factor λ(Fz) that falls linearly with the load:
//!
//! ```text
//! D(Fz)      = D λ(dD, Fz)                    peak force      Fz D(Fz)
//! K(Fz) / Fz = B C D λ(dK, Fz)                slip stiffness  K(Fz) = B C D Fz λ(dK, Fz)
//! λ(d, Fz)   = 1 + d dfz                      for Fz <= Fz*,  d in [-1, 0]
//! λ(d, Fz)   = λ(d, Fz*) Fz*/Fz               above:  Fz* = Fz0 (d - 1)/(2 d)
//! ```
//!
//! so the force Fz λ rises less than in proportion to the load (degressive) and, past the
//! vertex Fz* of that parabola, stays at its maximum instead of falling (C¹ at Fz*). For
//! d = -0.1, Fz* = 5.5 Fz0. The curve's B follows from the two: B(Fz) = B λ(dK)/λ(dD); C and E
//! stay. With every d = 0 the tyre is the load-independent curve, evaluated by the same code
//! as before (bit for bit). d > 0 (progressive) and d < -1 are refused.

use crate::MagicFormula;
use serde::{Deserialize, Serialize};

/// The load dependence of a tyre data set (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LoadDependence {
    /// Nominal load Fz0, N (> 0)
    pub fz0: f64,
    /// Load sensitivity of the longitudinal peak factor Dx (PDX2-like), in [-1, 0]
    pub d_dx: f64,
    /// Load sensitivity of the lateral peak factor Dy (PDY2-like), in [-1, 0]
    pub d_dy: f64,
    /// Load sensitivity of the longitudinal slip stiffness per unit load, in [-1, 0]
    pub d_kx: f64,
    /// Load sensitivity of the cornering stiffness per unit load, in [-1, 0]
    pub d_ky: f64,
}

impl Default for LoadDependence {
    fn default() -> Self {
        LoadDependence::NONE
    }
}

impl LoadDependence {
    /// No load dependence (the lab manual's tyre: forces in proportion to the load), nominal
    /// load 4000 N (unused).
    pub const NONE: LoadDependence = LoadDependence {
        fz0: 4000.0,
        d_dx: 0.0,
        d_dy: 0.0,
        d_kx: 0.0,
        d_ky: 0.0,
    };

    /// Whether every sensitivity is zero (the forces are then linear in the load).
    #[inline]
    pub fn is_none(&self) -> bool {
        self.d_dx == 0.0 && self.d_dy == 0.0 && self.d_kx == 0.0 && self.d_ky == 0.0
    }

    /// λ(d, Fz) of the module documentation; 1 for d = 0.
    #[inline]
    pub fn factor(&self, d: f64, fz: f64) -> f64 {
        if d == 0.0 {
            return 1.0;
        }
        let vertex = self.fz0 * (d - 1.0) / (2.0 * d);
        if fz <= vertex {
            1.0 + d * (fz - self.fz0) / self.fz0
        } else {
            (1.0 + d * (vertex - self.fz0) / self.fz0) * vertex / fz
        }
    }

    /// The longitudinal and lateral curves at load `fz` (> 0): D and B scaled as documented.
    #[inline]
    pub fn curves_at(
        &self,
        lon: &MagicFormula,
        lat: &MagicFormula,
        fz: f64,
    ) -> (MagicFormula, MagicFormula) {
        let scale = |mf: &MagicFormula, dd: f64, dk: f64| {
            let (ld, lk) = (self.factor(dd, fz), self.factor(dk, fz));
            MagicFormula {
                b: mf.b * lk / ld,
                d: mf.d * ld,
                ..*mf
            }
        };
        (
            scale(lon, self.d_dx, self.d_kx),
            scale(lat, self.d_dy, self.d_ky),
        )
    }

    /// Checks Fz0 > 0 and each sensitivity in [-1, 0], naming them `{prefix}Fz0`,
    /// `{prefix}dDx`, `{prefix}dDy`, `{prefix}dKx`, `{prefix}dKy`.
    pub fn validate(&self, prefix: &str) -> Result<(), String> {
        checks::positive(&format!("{prefix}Fz0"), self.fz0, "N")?;
        for (name, d) in [
            ("dDx", self.d_dx),
            ("dDy", self.d_dy),
            ("dKx", self.d_kx),
            ("dKy", self.d_ky),
        ] {
            checks::check(
                &format!("{prefix}{name}"),
                d,
                "1",
                (-1.0..=0.0).contains(&d),
                "the load sensitivity must be in [-1, 0] (degressive: 0 is none)",
            )?;
        }
        Ok(())
    }
}
