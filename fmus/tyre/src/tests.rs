//! The tyre physics against the lab manual's closed formula, written out here independently.

use super::*;
use std::f64::consts::PI;

const SURFACES: [(&str, MagicFormula); 4] = [
    ("dry", MagicFormula::DRY_TARMAC),
    ("wet", MagicFormula::WET_TARMAC),
    ("snow", MagicFormula::SNOW),
    ("ice", MagicFormula::ICE),
];

/// The manual's table, written out again (not taken from the constants).
const TABLE: [(f64, f64, f64, f64); 4] = [
    (10.0, 1.9, 1.0, 0.97),
    (12.0, 2.3, 0.82, 1.0),
    (5.0, 2.0, 0.3, 1.0),
    (4.0, 2.0, 0.1, 1.0),
];

/// Fz = mv g / 4 with the manual's mv = 2000 kg, g = 9.81, and other loads.
const LOADS: [f64; 5] = [1.0, 1000.0, 2000.0 * 9.81 / 4.0, 8000.0, 12345.678];

/// Fz·D·sin(C·atan(B·s − E·(B·s − atan(B·s)))) as printed in the lab manual.
fn manual(b: f64, c: f64, d: f64, e: f64, s: f64, fz: f64) -> f64 {
    fz * d * (c * (b * s - e * (b * s - (b * s).atan())).atan()).sin()
}

fn grid(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..=n).map(move |i| lo + (hi - lo) * i as f64 / n as f64)
}

fn assert_rel(actual: f64, expected: f64, rel: f64, what: &str) {
    let err = (actual - expected).abs();
    assert!(
        err <= rel * expected.abs() || (expected == 0.0 && actual == 0.0),
        "{what}: {actual} vs {expected} (rel error {:e})",
        err / expected.abs()
    );
}

#[test]
fn table_constants_are_the_manuals() {
    for ((name, mf), (b, c, d, e)) in SURFACES.iter().zip(TABLE) {
        assert_eq!((mf.b, mf.c, mf.d, mf.e), (b, c, d, e), "{name}");
        mf.validate().unwrap();
    }
}

#[test]
fn pure_slip_is_the_manuals_formula() {
    let mut worst: f64 = 0.0;
    for ((name, mf), (b, c, d, e)) in SURFACES.iter().zip(TABLE) {
        for combined_slip in [CombinedSlip::FrictionEllipse, CombinedSlip::Independent] {
            let tyre = Tyre {
                combined_slip,
                ..Tyre::on(*mf)
            };
            for fz in LOADS {
                for kappa in grid(-1.0, 1.0, 400) {
                    let f = tyre.forces(kappa, 0.0, fz);
                    let expect = manual(b, c, d, e, kappa, fz);
                    assert_rel(
                        f.fx,
                        expect,
                        1e-12,
                        &format!("{name} Fx(κ={kappa}, Fz={fz})"),
                    );
                    assert_eq!(f.fy, 0.0);
                    assert_eq!(f.mz, 0.0);
                    // bit for bit the single-curve formula of the library
                    assert_eq!(f.fx, mf.force(kappa, fz));
                    assert_rel(f.mu_x, expect / fz, 1e-12, "mu_x");
                    if expect != 0.0 {
                        worst = worst.max(((f.fx - expect) / expect).abs());
                    }
                }
                for alpha in grid(-2.0, 2.0, 800) {
                    let f = tyre.forces(0.0, alpha, fz);
                    let expect = manual(b, c, d, e, alpha, fz);
                    assert_rel(
                        f.fy,
                        expect,
                        1e-12,
                        &format!("{name} Fy(α={alpha}, Fz={fz})"),
                    );
                    assert_eq!(f.fx, 0.0);
                    assert_eq!(f.fy, mf.force(alpha, fz));
                    assert_rel(f.mu_y, expect / fz, 1e-12, "mu_y");
                    if expect != 0.0 {
                        worst = worst.max(((f.fy - expect) / expect).abs());
                    }
                }
            }
        }
    }
    println!("pure slip: worst relative deviation from the manual's formula {worst:e}");
}

#[test]
fn independent_mode_uses_each_slip_alone() {
    for ((name, mf), (b, c, d, e)) in SURFACES.iter().zip(TABLE) {
        let tyre = Tyre {
            combined_slip: CombinedSlip::Independent,
            ..Tyre::on(*mf)
        };
        for kappa in grid(-1.0, 1.0, 40) {
            for alpha in grid(-2.0, 2.0, 40) {
                let f = tyre.forces(kappa, alpha, 4905.0);
                assert_rel(f.fx, manual(b, c, d, e, kappa, 4905.0), 1e-12, name);
                assert_rel(f.fy, manual(b, c, d, e, alpha, 4905.0), 1e-12, name);
            }
        }
    }
}

#[test]
fn peak_force_is_d_fz() {
    let fz = 2000.0 * 9.81 / 4.0;
    for ((name, mf), (b, c, d, e)) in SURFACES.iter().zip(TABLE) {
        // fine grid over the manual's slip range
        let n = 1_000_000;
        let (mut best, mut at) = (0.0_f64, 0.0);
        for kappa in grid(0.0, 1.0, n) {
            let fx = mf.force(kappa, fz);
            if fx > best {
                (best, at) = (fx, kappa);
            }
        }
        assert_rel(best, d * fz, 1e-6, &format!("{name}: max Fx on the grid"));
        // the analytic peak: C atan(B κ* - E (B κ* - atan(B κ*))) = π/2
        let ks = mf.peak_slip().expect("a peak");
        let arg = c * (b * ks - e * (b * ks - (b * ks).atan())).atan();
        assert!(
            (arg - PI / 2.0).abs() < 1e-14,
            "{name}: C atan(...) = {arg}"
        );
        assert_rel(mf.force(ks, fz), d * fz, 1e-15, &format!("{name}: Fx(κ*)"));
        assert_rel(-mf.force(-ks, fz), d * fz, 1e-15, name);
        assert!(
            (at - ks).abs() < 1e-3,
            "{name}: grid peak at {at}, κ* = {ks}"
        );
        if e == 1.0 {
            // closed form for E = 1: atan(B κ) = tan(π/(2C))
            assert_rel(ks, (PI / (2.0 * c)).tan().tan() / b, 1e-14, name);
        }
        println!(
            "{name}: κ* = {ks:.6}, grid max {best:.9} N = D Fz (1 {:+e})",
            best / (d * fz) - 1.0
        );
    }
    // E = 0: κ* = tan(π/(2C))/B
    let mf = MagicFormula {
        e: 0.0,
        ..MagicFormula::DRY_TARMAC
    };
    assert_rel(
        mf.peak_slip().unwrap(),
        (PI / 3.8).tan() / 10.0,
        1e-14,
        "E = 0",
    );
    // no finite peak: C <= 1, or E = 1 with C atan(π/2) <= π/2
    for c in [0.5, 1.0] {
        assert_eq!(
            MagicFormula {
                c,
                ..MagicFormula::DRY_TARMAC
            }
            .peak_slip(),
            None
        );
    }
    assert_eq!(
        MagicFormula {
            c: 1.5,
            ..MagicFormula::ICE
        }
        .peak_slip(),
        None
    );
    let ok = MagicFormula {
        c: 1.6,
        ..MagicFormula::ICE
    }; // 1.6 atan(π/2) > π/2
    assert!(ok.peak_slip().is_some());
    // the lab surfaces: the peak slip of each
    let peaks: Vec<f64> = SURFACES
        .iter()
        .map(|(_, m)| m.peak_slip().unwrap())
        .collect();
    assert!(peaks.iter().all(|k| *k > 0.05 && *k < 0.5), "{peaks:?}");
}

#[test]
fn forces_are_odd_in_the_slips() {
    for (name, mf) in SURFACES {
        for combined_slip in [CombinedSlip::FrictionEllipse, CombinedSlip::Independent] {
            let tyre = Tyre {
                combined_slip,
                ..Tyre::on(mf)
            };
            for kappa in grid(0.0, 1.0, 50) {
                for alpha in grid(0.0, 2.0, 50) {
                    let p = tyre.forces(kappa, alpha, 4905.0);
                    let mk = tyre.forces(-kappa, alpha, 4905.0);
                    let ma = tyre.forces(kappa, -alpha, 4905.0);
                    assert_eq!(mk.fx, -p.fx, "{name} Fx(-κ)");
                    assert_eq!(mk.fy, p.fy, "{name} Fy(-κ)");
                    assert_eq!(mk.mz, p.mz, "{name} Mz(-κ)");
                    assert_eq!(ma.fx, p.fx, "{name} Fx(-α)");
                    assert_eq!(ma.fy, -p.fy, "{name} Fy(-α)");
                    assert_eq!(ma.mz, -p.mz, "{name} Mz(-α)");
                }
            }
        }
        for s in grid(0.0, 2.0, 1000) {
            assert_eq!(mf.shape(-s), -mf.shape(s));
        }
    }
}

/// The combined-slip formula of the documentation, written out independently.
fn combined_reference(
    lon: (f64, f64, f64, f64),
    lat: (f64, f64, f64, f64),
    k: f64,
    a: f64,
    fz: f64,
) -> (f64, f64) {
    let s = |(b, c, _d, e): (f64, f64, f64, f64), x: f64| {
        (c * (b * x - e * (b * x - (b * x).atan())).atan()).sin()
    };
    let kn = lon.0 * lon.1 * k;
    let an = lat.0 * lat.1 * a;
    let rho = (kn * kn + an * an).sqrt();
    if rho == 0.0 {
        return (0.0, 0.0);
    }
    (
        fz * lon.2 * kn / rho * s(lon, rho / (lon.0 * lon.1)),
        fz * lat.2 * an / rho * s(lat, rho / (lat.0 * lat.1)),
    )
}

#[test]
fn combined_slip_formula_and_friction_ellipse() {
    let mut worst_ellipse: f64 = 0.0;
    let mut worst_formula: f64 = 0.0;
    let mixed = [
        (TABLE[0], TABLE[0]),
        (TABLE[1], TABLE[1]),
        (TABLE[2], TABLE[2]),
        (TABLE[3], TABLE[3]),
        (TABLE[0], TABLE[2]), // different curves in x and y
        (TABLE[3], TABLE[1]),
        ((3.0, 1.2, 1.3, -2.0), (20.0, 2.6, 0.7, 0.5)), // C > 2: the sine changes sign
    ];
    for (lon, lat) in mixed {
        let mf = |(b, c, d, e)| MagicFormula { b, c, d, e };
        let tyre = Tyre {
            longitudinal: mf(lon),
            lateral: mf(lat),
            ..Tyre::on(MagicFormula::DRY_TARMAC)
        };
        tyre.validate().unwrap();
        for fz in [100.0, 4905.0] {
            for kappa in grid(-1.0, 1.0, 200) {
                for alpha in grid(-2.0, 2.0, 400) {
                    let f = tyre.forces(kappa, alpha, fz);
                    let u = (f.fx / (lon.2 * fz)).hypot(f.fy / (lat.2 * fz));
                    assert!(
                        u <= 1.0 + 1e-15,
                        "outside the ellipse: {u} at κ={kappa}, α={alpha}"
                    );
                    worst_ellipse = worst_ellipse.max(u);
                    let (fx, fy) = combined_reference(lon, lat, kappa, alpha, fz);
                    let scale = lon.2.max(lat.2) * fz;
                    let err = (f.fx - fx).abs().max((f.fy - fy).abs()) / scale;
                    assert!(
                        err < 1e-13,
                        "formula: {f:?} vs ({fx}, {fy}) at κ={kappa}, α={alpha}"
                    );
                    worst_formula = worst_formula.max(err);
                    assert!(f.mu_x.abs() <= lon.2 * (1.0 + 1e-15));
                    assert!(f.mu_y.abs() <= lat.2 * (1.0 + 1e-15));
                }
            }
        }
    }
    println!("friction ellipse: max (Fx/Fx_max)^2+(Fy/Fy_max)^2 root {worst_ellipse}; formula error {worst_formula:e} of D Fz");
}

#[test]
fn combined_slip_never_exceeds_pure_slip_on_the_lab_surfaces() {
    for (name, mf) in SURFACES {
        let tyre = Tyre::on(mf);
        for kappa in grid(-1.0, 1.0, 200) {
            let pure_x = tyre.forces(kappa, 0.0, 4905.0).fx.abs();
            for alpha in grid(-2.0, 2.0, 400) {
                let f = tyre.forces(kappa, alpha, 4905.0);
                let pure_y = tyre.forces(0.0, alpha, 4905.0).fy.abs();
                assert!(
                    f.fx.abs() <= pure_x * (1.0 + 1e-12),
                    "{name} Fx at κ={kappa}, α={alpha}"
                );
                assert!(
                    f.fy.abs() <= pure_y * (1.0 + 1e-12),
                    "{name} Fy at κ={kappa}, α={alpha}"
                );
            }
        }
        // at the peak slip of one direction, a slip in the other takes friction away
        let ks = mf.peak_slip().unwrap();
        let both = tyre.forces(ks, ks, 4905.0);
        assert!(
            both.fx < 0.8 * mf.d * 4905.0 && both.fy < 0.8 * mf.d * 4905.0,
            "{name}"
        );
        assert_rel(
            both.fx,
            both.fy,
            1e-14,
            "equal curves, equal slips: equal forces",
        );
    }
}

#[test]
fn pure_slip_limits() {
    for (name, mf) in SURFACES {
        let tyre = Tyre::on(mf);
        let fz = 4905.0;
        // zero slip: zero force; small slip: the slip stiffness B C D Fz
        assert_eq!(tyre.forces(0.0, 0.0, fz), Forces::ZERO);
        for s in [1e-9, 1e-7] {
            let f = tyre.forces(s, 0.0, fz);
            assert_rel(f.fx / s, mf.b * mf.c * mf.d * fz, 1e-6, name);
            let f = tyre.forces(0.0, s, fz);
            assert_rel(f.fy / s, mf.b * mf.c * mf.d * fz, 1e-6, name);
        }
        // large slip: the asymptote sin(C atan(inf)) = sin(C π/2) for E < 1, else sin(C atan(π/2))
        let asymptote = if mf.e < 1.0 {
            (mf.c * PI / 2.0).sin()
        } else {
            (mf.c * (PI / 2.0).atan()).sin()
        };
        let f = tyre.forces(1e12, 0.0, fz);
        assert_rel(f.fx, mf.d * fz * asymptote, 1e-6, name);
        // locked wheel (κ = -1) and full side slip are regular
        assert!(tyre.forces(-1.0, 0.0, fz).fx < 0.0);
        assert!(tyre.forces(-1.0, 2.0, fz).fx.is_finite());
        // the friction coefficients are the forces per unit load
        let f = tyre.forces(0.1, 0.05, fz);
        assert_rel(f.mu_x, f.fx / fz, 1e-15, name);
        assert_rel(f.mu_y, f.fy / fz, 1e-15, name);
    }
}

#[test]
fn no_load_no_force_and_never_nan() {
    let tyre = Tyre::on(MagicFormula::DRY_TARMAC);
    for fz in [0.0, -0.0, -1.0, -1e9, f64::NAN, f64::NEG_INFINITY] {
        for (k, a) in [(0.1, 0.0), (0.0, 0.1), (-1.0, 2.0), (1.0, -2.0)] {
            assert_eq!(tyre.forces(k, a, fz), Forces::ZERO, "Fz = {fz}");
        }
        assert_eq!(MagicFormula::DRY_TARMAC.force(0.3, fz), 0.0);
    }
    let big = [0.0, 1e-320, -1e-300, 1.0, 1e100, -1e308, f64::MAX];
    for (_, mf) in SURFACES {
        for combined_slip in [CombinedSlip::FrictionEllipse, CombinedSlip::Independent] {
            let tyre = Tyre {
                combined_slip,
                ..Tyre::on(mf)
            };
            for k in big {
                for a in big {
                    let f = tyre.forces(k, a, 4905.0);
                    for v in [f.fx, f.fy, f.mz, f.mu_x, f.mu_y] {
                        assert!(v.is_finite(), "{f:?} at κ={k}, α={a}");
                    }
                }
            }
        }
    }
}

/// Brush-model trail written out: t0 (1 - ψ)³ / (1 - ψ + ψ²/3), ψ = B C |α| / 3 < 1.
fn trail_reference(t0: f64, b: f64, c: f64, alpha: f64) -> f64 {
    let psi = b * c * alpha.abs() / 3.0;
    if psi >= 1.0 {
        0.0
    } else {
        t0 * (1.0 - psi).powi(3) / (1.0 - psi + psi * psi / 3.0)
    }
}

#[test]
fn aligning_torque_sign_and_shape() {
    for ((name, mf), (b, c, d, e)) in SURFACES.iter().zip(TABLE) {
        let tyre = Tyre::on(*mf);
        let fz = 4905.0;
        let t0 = tyre.pneumatic_trail.t0;
        assert_eq!(t0, 0.03);
        let alpha_sl = 3.0 / (b * c); // full sliding of the contact patch
        let (mut mz_peak, mut at_mz, mut at_fy, mut fy_peak) = (0.0_f64, 0.0, 0.0, 0.0_f64);
        for alpha in grid(-2.0, 2.0, 40_000) {
            let f = tyre.forces(0.0, alpha, fz);
            let expect = -trail_reference(t0, b, c, alpha) * manual(b, c, d, e, alpha, fz);
            assert!(
                (f.mz - expect).abs() <= 1e-12 * d * fz * t0,
                "{name} Mz(α={alpha})"
            );
            // Mz opposes α (turns the wheel back), vanishes from full sliding on
            if alpha > 0.0 && alpha < alpha_sl {
                assert!(f.mz < 0.0, "{name} Mz({alpha}) = {}", f.mz);
            } else if alpha.abs() >= alpha_sl {
                assert_eq!(f.mz, 0.0);
            }
            if alpha > 0.0 && -f.mz > mz_peak {
                (mz_peak, at_mz) = (-f.mz, alpha);
            }
            if alpha > 0.0 && f.fy > fy_peak {
                (fy_peak, at_fy) = (f.fy, alpha);
            }
        }
        // small α: Mz = -t0 Fy = -t0 B C D Fz α (the aligning stiffness)
        let a = 1e-8;
        assert_rel(
            tyre.forces(0.0, a, fz).mz / a,
            -t0 * b * c * d * fz,
            1e-6,
            name,
        );
        // the aligning torque peaks before the side force does
        assert!(
            at_mz < at_fy,
            "{name}: Mz peak at {at_mz}, Fy peak at {at_fy}"
        );
        assert!(mz_peak < t0 * fy_peak);
        println!("{name}: |Mz| peak {mz_peak:.2} N.m at α = {at_mz:.4} rad, Fy peak at {at_fy:.4}, full sliding at {alpha_sl:.4}");
    }
    // trail: continuous (and flat) at full sliding, t0 at zero, monotonic in between
    let tr = PneumaticTrail::DEFAULT;
    assert_eq!(tr.trail(0.0), 0.03);
    assert!(tr.trail(1.0 - 1e-6) < 1e-18);
    assert_eq!(tr.trail(1.0), 0.0);
    let mut prev = f64::INFINITY;
    for psi in grid(0.0, 1.0, 1000) {
        let t = tr.trail(psi);
        assert!(t <= prev && t >= 0.0);
        prev = t;
    }
    // no trail, no torque
    let tyre = Tyre {
        pneumatic_trail: PneumaticTrail { t0: 0.0 },
        ..Tyre::on(MagicFormula::DRY_TARMAC)
    };
    assert_eq!(tyre.forces(0.1, 0.05, 4905.0).mz, 0.0);
}

#[test]
fn longitudinal_slip_shortens_the_trail() {
    let tyre = Tyre::on(MagicFormula::DRY_TARMAC);
    let pure = tyre.forces(0.0, 0.05, 4905.0);
    let braking = tyre.forces(-0.05, 0.05, 4905.0);
    let t_pure = -pure.mz / pure.fy;
    let t_braking = -braking.mz / braking.fy;
    assert!(
        t_braking < t_pure && t_braking > 0.0,
        "{t_pure} {t_braking}"
    );
    // ψ = ρ/3 with ρ = hypot(Bx Cx κ, By Cy α): here 19·0.05·√2 / 3
    let psi: f64 = 19.0 * 0.05 * 2.0_f64.sqrt() / 3.0;
    let expect = 0.03 * (1.0 - psi).powi(3) / (1.0 - psi + psi * psi / 3.0);
    assert_rel(t_braking, expect, 1e-12, "combined trail");
}

#[test]
fn validate_names_the_parameter() {
    let dry = MagicFormula::DRY_TARMAC;
    let cases = [
        (
            MagicFormula { b: 0.0, ..dry },
            "B = 0 is invalid: the stiffness factor must be finite and > 0",
        ),
        (
            MagicFormula {
                b: f64::INFINITY,
                ..dry
            },
            "B = inf is invalid",
        ),
        (
            MagicFormula { c: -1.0, ..dry },
            "C = -1 is invalid: the shape factor must be finite and > 0",
        ),
        (
            MagicFormula { d: f64::NAN, ..dry },
            "D = NaN is invalid: the peak factor",
        ),
        (MagicFormula { d: 0.0, ..dry }, "D = 0 is invalid"),
        (
            MagicFormula { e: 1.5, ..dry },
            "E = 1.5 is invalid: the curvature factor must be finite and <= 1",
        ),
        (
            MagicFormula {
                e: f64::NEG_INFINITY,
                ..dry
            },
            "E = -inf is invalid",
        ),
    ];
    for (mf, msg) in cases {
        let err = mf.validate().unwrap_err();
        assert!(err.starts_with(msg), "{err}");
    }
    // E <= 1 includes negative values; C > 2 is allowed
    MagicFormula {
        e: -3.0,
        c: 2.5,
        ..dry
    }
    .validate()
    .unwrap();
    let err = dry.validate_named(["Bx", "Cx", "Dx", "Ex"]);
    assert!(err.is_ok());
    let err = MagicFormula { c: 0.0, ..dry }
        .validate_named(["Bx", "Cx", "Dx", "Ex"])
        .unwrap_err();
    assert!(err.starts_with("Cx = 0 is invalid"), "{err}");

    let mut tyre = Tyre::on(dry);
    tyre.validate().unwrap();
    tyre.lateral.b = -2.0;
    assert!(tyre
        .validate()
        .unwrap_err()
        .starts_with("lateral.B = -2 is invalid"));
    tyre.lateral.b = 10.0;
    tyre.longitudinal.e = 2.0;
    assert!(tyre
        .validate()
        .unwrap_err()
        .starts_with("longitudinal.E = 2 is invalid"));
    tyre.longitudinal.e = 0.97;
    tyre.pneumatic_trail.t0 = -0.01;
    assert_eq!(
        tyre.validate().unwrap_err(),
        "pneumatic_trail.t0 = -0.01 m is invalid: the pneumatic trail must be finite and >= 0"
    );
}

/// Largest |table - formula| over a dense grid of slips (and the fraction of intervals
/// the table covers).
fn table_error(mf: &MagicFormula) -> (f64, f64) {
    let table = ShapeTable::new(mf);
    let mut worst = 0.0f64;
    // slips from 1e-9 to 1e9 (log grid) and a fine linear grid over the usual range
    let log = (0..=18_000).map(|k| 10f64.powf(-9.0 + k as f64 * 1e-3));
    let lin = (0..=20_000).map(|k| k as f64 * 1e-4);
    let all: Vec<f64> = log.chain(lin).collect();
    for four in all.chunks_exact(4) {
        let x = [four[0], -four[1], four[2], -four[3]];
        let v = table.shape4(x);
        for k in 0..4 {
            assert_eq!(v[k].to_bits(), table.shape(x[k]).to_bits(), "{}", x[k]);
        }
    }
    for x in all {
        for x in [x, -x] {
            let (a, b) = (table.shape(x), mf.shape(x));
            if b.abs() > ShapeTable::TOLERANCE {
                assert_eq!(a.signum(), b.signum(), "{mf:?} x {x}: {a} vs {b}");
            }
            worst = worst.max((a - b).abs());
        }
    }
    (worst, table.coverage())
}

#[test]
fn shape_table_matches_the_formula() {
    let lab = [
        MagicFormula::DRY_TARMAC,
        MagicFormula::WET_TARMAC,
        MagicFormula::SNOW,
        MagicFormula::ICE,
    ];
    for mf in lab {
        let (err, coverage) = table_error(&mf);
        eprintln!("{mf:?}: max error {err:e}, coverage {coverage}");
        assert!(err <= 2.0 * ShapeTable::TOLERANCE, "{mf:?}: {err:e}");
        assert_eq!(coverage, 1.0, "{mf:?}");
    }
    // other coefficients, including E far below 1, E = 0 and E just below 1 (where part of
    // the table falls back to the formula)
    let mut k = 0u64;
    let mut rand = move || {
        k = k
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (k >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..40 {
        let mf = MagicFormula {
            b: 1.0 + 30.0 * rand(),
            c: 0.5 + 2.5 * rand(),
            d: 0.1 + rand(),
            e: 1.0 - 4.0 * rand() * rand(),
        };
        let (err, coverage) = table_error(&mf);
        assert!(
            err <= 2.0 * ShapeTable::TOLERANCE,
            "{mf:?}: {err:e} ({coverage})"
        );
    }
    for e in [0.999, 0.0, -10.0] {
        let mf = MagicFormula {
            e,
            ..MagicFormula::DRY_TARMAC
        };
        let (err, coverage) = table_error(&mf);
        eprintln!("E = {e}: max error {err:e}, coverage {coverage}");
        assert!(err <= 2.0 * ShapeTable::TOLERANCE, "{mf:?}: {err:e}");
    }
}

#[test]
fn shape_table_special_values() {
    let table = ShapeTable::new(&MagicFormula::DRY_TARMAC);
    let mf = MagicFormula::DRY_TARMAC;
    assert_eq!(table.shape(0.0), 0.0);
    assert!(table.shape(0.0).is_sign_positive() && table.shape(-0.0).is_sign_negative());
    for x in [1e300, -1e300, f64::INFINITY, f64::NEG_INFINITY, f64::MAX] {
        assert_eq!(table.shape(x), mf.shape(x), "{x}");
    }
    for x in [5e-324, -1e-310, 1e-200] {
        let (a, b) = (table.shape(x), mf.shape(x));
        // relative accuracy near zero slip (t q(t) with q interpolated), down to subnormals
        assert!(
            a.signum() == b.signum() && (a - b).abs() <= 1e-13 * b.abs() + 1e-322,
            "{x}: {a:e} vs {b:e}"
        );
    }
    assert!(table.shape(f64::NAN).is_nan());
    assert_eq!(table.curve(), &mf);
}

#[test]
fn every_lab_surface_has_the_manuals_coefficients() {
    let table = [
        (10.0, 1.9, 1.0, 0.97),
        (12.0, 2.3, 0.82, 1.0),
        (5.0, 2.0, 0.3, 1.0),
        (4.0, 2.0, 0.1, 1.0),
    ];
    for (surface, (b, c, d, e)) in Surface::ALL.into_iter().zip(table) {
        assert_eq!(surface.curve(), MagicFormula { b, c, d, e }, "{surface:?}");
        surface.curve().validate().unwrap();
    }
}

mod data_sets;
