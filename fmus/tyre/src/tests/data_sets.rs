//! Tyre data sets: separate curves and load dependence.

use super::*;

/// A data set with a load dependence, otherwise dry tarmac.
fn loaded(d_dx: f64, d_dy: f64, d_kx: f64, d_ky: f64) -> Tyre {
    Tyre {
        load: LoadDependence {
            fz0: 4000.0,
            d_dx,
            d_dy,
            d_kx,
            d_ky,
        },
        ..Tyre::on(MagicFormula::DRY_TARMAC)
    }
}

#[test]
fn at_the_nominal_load_a_load_dependent_tyre_is_the_plain_curve() {
    let plain = Tyre::on(MagicFormula::DRY_TARMAC);
    let tyre = loaded(-0.2, -0.1, -0.3, -0.15);
    for kappa in grid(-1.0, 1.0, 40) {
        for alpha in grid(-0.5, 0.5, 20) {
            let (a, b) = (
                tyre.forces(kappa, alpha, 4000.0),
                plain.forces(kappa, alpha, 4000.0),
            );
            assert_eq!(a, b, "kappa {kappa} alpha {alpha}");
        }
    }
    // no load dependence: at_load is the tyre itself
    assert_eq!(plain.at_load(1234.0), plain);
}

/// CommonRoad's single-track tyre (vehicle 2, BMW 320i): Fy = mu C_S Fz alpha with
/// C_S = 20.89 /rad, mu = 1.048; as a data set Dy = mu, By = C_S / Cy.
#[test]
fn a_commonroad_like_set_has_the_asked_cornering_stiffness() {
    let (c_s, mu) = (20.89, 1.048);
    let cy = 1.3;
    for (d_dy, d_ky) in [(0.0, 0.0), (-0.1, -0.15), (-0.3, -0.6)] {
        let lat = MagicFormula {
            b: c_s / cy,
            c: cy,
            d: mu,
            e: -0.5,
        };
        let tyre = Tyre {
            lateral: lat,
            ..loaded(0.0, d_dy, 0.0, d_ky)
        };
        tyre.validate_data_set("").unwrap();
        for fz in [1500.0_f64, 4000.0, 6500.0] {
            // closed form: mu C_S Fz (1 + dKy (Fz - Fz0)/Fz0), held from the parabola's
            // vertex Fz* = Fz0 (d - 1)/(2 d) on (5333 N for dKy = -0.6)
            let vertex = if d_ky < 0.0 {
                4000.0 * (d_ky - 1.0) / (2.0 * d_ky)
            } else {
                f64::INFINITY
            };
            let f = fz.min(vertex);
            let asked = mu * c_s * f * (1.0 + d_ky * (f - 4000.0) / 4000.0);
            let h = 1e-7;
            let slope = (tyre.forces(0.0, h, fz).fy - tyre.forces(0.0, -h, fz).fy) / (2.0 * h);
            assert_rel(slope, asked, 1e-6, "dFy/dalpha");
            assert_rel(
                tyre.cornering_stiffness(fz),
                asked,
                1e-12,
                "cornering_stiffness",
            );
            // the peak: mu Fz (1 + dDy dfz), found by a scan of the slip angle
            let peak = grid(0.0, 1.5, 30_000)
                .map(|a| tyre.forces(0.0, a, fz).fy)
                .fold(0.0, f64::max);
            let asked_peak = mu * fz * (1.0 + d_dy * (fz - 4000.0) / 4000.0);
            assert_rel(peak, asked_peak, 1e-7, "peak Fy");
        }
    }
}

#[test]
fn the_load_dependence_is_degressive_and_never_falls() {
    // d = -0.5: vertex at Fz* = Fz0 (d - 1)/(2 d) = 1.5 Fz0 = 6000 N, peak force there
    // Fz* (1 + d (Fz* - Fz0)/Fz0) = 6000 * 0.75 = 4500 N
    let tyre = loaded(-0.5, -0.5, -0.5, -0.5);
    let peak = |fz: f64| {
        grid(0.0, 1.0, 20_000)
            .map(|k| tyre.forces(k, 0.0, fz).fx)
            .fold(0.0, f64::max)
    };
    assert_rel(peak(6000.0), 4500.0, 1e-7, "at the vertex");
    assert_rel(peak(9000.0), 4500.0, 1e-7, "held beyond it");
    assert_rel(
        tyre.slip_stiffness(9000.0),
        19.0 * 4500.0,
        1e-12,
        "slip stiffness held",
    );
    // degressive below: the force per unit load falls with the load, the force rises
    let mut last = (f64::INFINITY, 0.0);
    for fz in [500.0, 1000.0, 2000.0, 4000.0, 5000.0, 5900.0] {
        let f = peak(fz);
        assert!(f / fz < last.0 && f > last.1, "{fz}: {f}");
        last = (f / fz, f);
    }
}

#[test]
fn bad_data_sets_are_refused_by_name() {
    let no_peak = |c: f64, e: f64| Tyre {
        lateral: MagicFormula {
            b: 10.0,
            c,
            d: 1.0,
            e,
        },
        ..Tyre::on(MagicFormula::DRY_TARMAC)
    };
    // C <= 1: the curve rises monotonically; E = 1 needs C > 1.5647
    for (c, e) in [(1.0, 0.5), (0.8, -1.0), (1.5, 1.0)] {
        let err = no_peak(c, e).validate_data_set("tyre_f.").unwrap_err();
        assert!(err.starts_with(&format!("tyre_f.Cy = {c} ")), "{err}");
        assert!(err.contains("no peak"), "{err}");
    }
    assert!(no_peak(1.6, 1.0).validate_data_set("").is_ok());
    for (tyre, name) in [
        (loaded(0.1, 0.0, 0.0, 0.0), "dDx = 0.1"),
        (loaded(0.0, -1.5, 0.0, 0.0), "dDy = -1.5"),
        (loaded(0.0, 0.0, f64::NAN, 0.0), "dKx = NaN"),
        (loaded(0.0, 0.0, 0.0, 2.0), "dKy = 2"),
    ] {
        let err = tyre.validate_data_set("tyre_r.").unwrap_err();
        assert!(err.starts_with(&format!("tyre_r.{name} ")), "{err}");
    }
    let mut t = loaded(0.0, 0.0, 0.0, -0.1);
    t.load.fz0 = 0.0;
    assert!(t
        .validate_data_set("")
        .unwrap_err()
        .starts_with("Fz0 = 0 N"));
    t = Tyre::on(MagicFormula::DRY_TARMAC);
    t.longitudinal.d = -1.0;
    assert!(t.validate_data_set("").unwrap_err().starts_with("Dx = -1"));
    t = Tyre::on(MagicFormula::DRY_TARMAC);
    t.pneumatic_trail.t0 = -0.01;
    assert!(t
        .validate_data_set("x.")
        .unwrap_err()
        .starts_with("x.t0 = -0.01"));
}
