//! The two-mass active suspension of lab experiment 10 (Quanser Active Suspension
//! Experiment, "ASE"): sprung mass `Ms` (vehicle body, top plate) on the suspension spring
//! `Ks` and damper `Bs`, unsprung mass `Mus` (tyre, middle plate) on the tyre spring `Kus`
//! and damper `Bus`, which rest on the road (bottom plate) at height `zr`. The actuator force
//! `Fc` acts between body and tyre, **positive pushing them apart** (body up, tyre down).
//!
//! ```text
//! Ms  zs''  = −Ks (zs − zus) − Bs (zs' − zus') + Fc
//! Mus zus'' =  Ks (zs − zus) + Bs (zs' − zus') − Kus (zus − zr) − Bus (zus' − zr') − Fc
//! ```
//!
//! State-space form of the lab (x1 = zs − zus suspension travel, x2 = zs', x3 = zus − zr
//! tyre deflection, x4 = zus'), `x' = A x + B [zr'; Fc]`:
//!
//! ```text
//!     [   0        1        0        −1          ]       [  0        0     ]
//! A = [ −Ks/Ms   −Bs/Ms     0       Bs/Ms        ]   B = [  0       1/Ms   ]
//!     [   0        0        0         1          ]       [ −1        0     ]
//!     [ Ks/Mus   Bs/Mus  −Kus/Mus −(Bs+Bus)/Mus  ]       [ Bus/Mus −1/Mus  ]
//! ```
//!
//! The first column of B is the road rate, the second the control force (as in the Quanser
//! VI, "the second column in the B matrix corresponds to the control action Fc").

use checks::{non_negative, positive};
use nalgebra::{Matrix4, Matrix4x2, Matrix4x3, Vector4};
use serde::{Deserialize, Serialize};

/// Parameters of the plant (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Ase {
    /// sprung mass, kg
    pub ms: f64,
    /// unsprung mass, kg
    pub mus: f64,
    /// suspension stiffness, N/m
    pub ks: f64,
    /// tyre stiffness, N/m
    pub kus: f64,
    /// suspension damping, N.s/m
    pub bs: f64,
    /// tyre damping, N.s/m
    pub bus: f64,
}

impl Ase {
    /// The order of magnitude of the Quanser Active Suspension rig, as quoted in issue 6 (the
    /// lab manual gives no values): Ms = 2.45 kg, Mus = 1 kg, Ks = 900 N/m, Kus = 2500 N/m,
    /// Bs = 7.5 N.s/m, Bus = 5 N.s/m.
    pub const QUANSER: Ase = Ase {
        ms: 2.45,
        mus: 1.0,
        ks: 900.0,
        kus: 2500.0,
        bs: 7.5,
        bus: 5.0,
    };

    /// Masses and stiffnesses finite and > 0, dampings finite and >= 0; the message names
    /// the variable (`Ms`, `Mus`, `Ks`, `Kus`, `Bs`, `Bus`).
    pub fn validate(&self) -> Result<(), String> {
        positive("Ms", self.ms, "kg")?;
        positive("Mus", self.mus, "kg")?;
        positive("Ks", self.ks, "N/m")?;
        positive("Kus", self.kus, "N/m")?;
        non_negative("Bs", self.bs, "N.s/m")?;
        non_negative("Bus", self.bus, "N.s/m")
    }

    /// A of x' = A x + B [zr'; Fc].
    pub fn a(&self) -> Matrix4<f64> {
        let Ase {
            ms,
            mus,
            ks,
            kus,
            bs,
            bus,
        } = *self;
        Matrix4::new(
            0.0,
            1.0,
            0.0,
            -1.0,
            -ks / ms,
            -bs / ms,
            0.0,
            bs / ms,
            0.0,
            0.0,
            0.0,
            1.0,
            ks / mus,
            bs / mus,
            -kus / mus,
            -(bs + bus) / mus,
        )
    }

    /// B of x' = A x + B [zr'; Fc]: column 1 the road rate, column 2 the control force.
    pub fn b(&self) -> Matrix4x2<f64> {
        Matrix4x2::new(
            0.0,
            0.0,
            0.0,
            1.0 / self.ms,
            -1.0,
            0.0,
            self.bus / self.mus,
            -1.0 / self.mus,
        )
    }

    /// The control-force column of B, scaled by the actuator gain (force per unit command).
    pub fn b_fc(&self, actuator_gain: f64) -> Vector4<f64> {
        Vector4::new(0.0, 1.0 / self.ms, 0.0, -1.0 / self.mus) * actuator_gain
    }

    /// The same plant in absolute coordinates y = [zs, zs', zus, zus'] with the inputs
    /// u = [zr, zr', Fc]: y' = Aa y + Ba u. This form also holds for a road height with
    /// jumps (a square road), where zr' has no finite value.
    pub fn absolute(&self) -> (Matrix4<f64>, Matrix4x3<f64>) {
        let Ase {
            ms,
            mus,
            ks,
            kus,
            bs,
            bus,
        } = *self;
        let a = Matrix4::new(
            0.0,
            1.0,
            0.0,
            0.0,
            -ks / ms,
            -bs / ms,
            ks / ms,
            bs / ms,
            0.0,
            0.0,
            0.0,
            1.0,
            ks / mus,
            bs / mus,
            -(ks + kus) / mus,
            -(bs + bus) / mus,
        );
        let b = Matrix4x3::new(
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            1.0 / ms,
            0.0,
            0.0,
            0.0,
            kus / mus,
            bus / mus,
            -1.0 / mus,
        );
        (a, b)
    }

    /// Sprung-mass acceleration zs'' from the states and the control force.
    pub fn acc_s(&self, x: &[f64; 4], fc: f64) -> f64 {
        (-self.ks * x[0] - self.bs * (x[1] - x[3]) + fc) / self.ms
    }

    /// Unsprung-mass acceleration zus'' from the states, the road height rate and the
    /// control force (the last row of [`Ase::absolute`]).
    pub fn acc_us(&self, x: &[f64; 4], zr_dot: f64, fc: f64) -> f64 {
        (self.ks * x[0] + self.bs * (x[1] - x[3])
            - self.kus * x[2]
            - self.bus * (x[3] - zr_dot)
            - fc)
            / self.mus
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_space_form_matches_the_equations_of_motion() {
        let p = Ase {
            ms: 2.0,
            mus: 0.7,
            ks: 800.0,
            kus: 3000.0,
            bs: 6.0,
            bus: 4.0,
        };
        let (aa, ba) = p.absolute();
        let (a, b) = (p.a(), p.b());
        for (y, u) in [
            ([0.01, -0.2, 0.003, 0.5], [0.002, 0.3, 1.5]),
            ([-0.02, 0.1, 0.01, -0.4], [-0.01, -0.2, -3.0]),
        ] {
            let (zs, vs, zus, vus) = (y[0], y[1], y[2], y[3]);
            let (zr, zr_dot, fc) = (u[0], u[1], u[2]);
            // Newton on each mass, written out
            let f_susp = p.ks * (zs - zus) + p.bs * (vs - vus);
            let f_tyre = p.kus * (zus - zr) + p.bus * (vus - zr_dot);
            let acc_s = (-f_susp + fc) / p.ms;
            let acc_us = (f_susp - f_tyre - fc) / p.mus;
            let dy = aa * Vector4::from(y) + ba * nalgebra::Vector3::from(u);
            let want = Vector4::new(vs, acc_s, vus, acc_us);
            assert!((dy - want).amax() < 1e-12, "{dy} vs {want}");
            let x = Vector4::new(zs - zus, vs, zus - zr, vus);
            let dx = a * x + b * nalgebra::Vector2::new(zr_dot, fc);
            let want_x = Vector4::new(vs - vus, acc_s, vus - zr_dot, acc_us);
            assert!((dx - want_x).amax() < 1e-12, "{dx} vs {want_x}");
            assert!((p.acc_s(&[x[0], x[1], x[2], x[3]], fc) - acc_s).abs() < 1e-12);
            let x = [x[0], x[1], x[2], x[3]];
            assert!((p.acc_us(&x, zr_dot, fc) - acc_us).abs() < 1e-12);
        }
        assert_eq!(
            Ase::QUANSER.b_fc(1.0),
            Vector4::new(b[(0, 1)], 1.0 / 2.45, b[(2, 1)], -1.0)
        );
    }

    #[test]
    fn plant_parameters_are_checked_by_name() {
        Ase::QUANSER.validate().unwrap();
        for (name, p) in [
            (
                "Ms = 0 kg",
                Ase {
                    ms: 0.0,
                    ..Ase::QUANSER
                },
            ),
            (
                "Mus = -1 kg",
                Ase {
                    mus: -1.0,
                    ..Ase::QUANSER
                },
            ),
            (
                "Ks = 0 N/m",
                Ase {
                    ks: 0.0,
                    ..Ase::QUANSER
                },
            ),
            (
                "Kus = NaN N/m",
                Ase {
                    kus: f64::NAN,
                    ..Ase::QUANSER
                },
            ),
            (
                "Bs = -1 N.s/m",
                Ase {
                    bs: -1.0,
                    ..Ase::QUANSER
                },
            ),
            (
                "Bus = -0.5 N.s/m",
                Ase {
                    bus: -0.5,
                    ..Ase::QUANSER
                },
            ),
        ] {
            let e = p.validate().unwrap_err();
            assert!(e.starts_with(name), "{e}");
        }
    }
}
