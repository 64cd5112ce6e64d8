use super::analytic::{sdof_base_step_response, sdof_free_response, CRITICAL_THRESHOLD};
use super::*;
use nalgebra::{Matrix4, SMatrix, SVector, Vector2, Vector4};
use ode::Dopri5;
use std::f64::consts::PI;

const RTOL: f64 = 1e-10;
const ATOL: f64 = 1e-12;

/// Evenly spaced sample times over [0, t_end], n intervals.
fn grid(t_end: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..=n).map(move |i| t_end * i as f64 / n as f64)
}

// ---------------------------------------------------------------- SDOF parameters

#[test]
fn lab_sdof_constants() {
    let p = Sdof::LAB;
    let cc = p.critical_damping();
    // 2 sqrt(26519 * 450) = 6908.994...; the lab manual rounds to 6909
    assert!((cc - 6908.994138).abs() < 1e-5, "{cc}");
    assert_eq!(cc.round(), 6909.0);
    let zeta = p.damping_ratio();
    assert!((zeta - 0.1447).abs() < 5e-5, "{zeta}");
    let wn = p.natural_frequency();
    assert!((wn * wn - 26519.0 / 450.0).abs() < 1e-12);
    assert!((wn - 7.67666).abs() < 1e-5, "{wn}");
    assert_eq!(p.validate(), Ok(()));
}

#[test]
fn sdof_acceleration_signs_and_ode_wrapper() {
    let p = Sdof::LAB;
    // base displaced up by 0.05 m with the mass at rest: the spring pulls the mass up
    let a = p.acceleration(0.0, 0.0, 0.05, 0.0);
    assert!((a - 26519.0 * 0.05 / 450.0).abs() < 1e-12);
    // mass moving up relative to the base: the damper pushes it down
    let a = p.acceleration(0.0, 1.0, 0.0, 0.0);
    assert!((a + 1000.0 / 450.0).abs() < 1e-12);
    let sys = SdofOde {
        p,
        x_base: 0.01,
        v_base: -0.2,
    };
    let d = sys.derivatives(0.0, &[0.03, 0.5]);
    assert_eq!(d[0], 0.5);
    assert!((d[1] - (-26519.0 * 0.02 - 1000.0 * 0.7) / 450.0).abs() < 1e-12);
}

// ---------------------------------------------------------------- analytic references

#[test]
fn analytic_matches_hand_derived_solutions() {
    for t in grid(6.0, 60) {
        // undamped, m = k = 1: x = cos t
        let (x, v, a) = sdof_free_response(1.0, 0.0, 1.0, 1.0, 0.0, t);
        assert!((x - t.cos()).abs() < 1e-14 && (v + t.sin()).abs() < 1e-14);
        assert!((a + t.cos()).abs() < 1e-14);
        // critical, m = k = 1, c = 2: x = (1 + t) e^-t
        let (x, v, a) = sdof_free_response(1.0, 2.0, 1.0, 1.0, 0.0, t);
        let e = (-t).exp();
        assert!((x - (1.0 + t) * e).abs() < 1e-15);
        assert!((v + t * e).abs() < 1e-15);
        assert!((a - (t - 1.0) * e).abs() < 1e-15);
        // over-damped, m = 1, c = 5, k = 4 (roots -1, -4): x = 4/3 e^-t - 1/3 e^-4t
        let (x, v, a) = sdof_free_response(1.0, 5.0, 4.0, 1.0, 0.0, t);
        let e4 = (-4.0 * t).exp();
        assert!((x - (4.0 / 3.0 * e - e4 / 3.0)).abs() < 1e-15);
        assert!((v - (-4.0 / 3.0 * e + 4.0 / 3.0 * e4)).abs() < 1e-15);
        assert!((a - (4.0 / 3.0 * e - 16.0 / 3.0 * e4)).abs() < 1e-14);
        // under-damped, m = 1, c = 1.2, k = 1 (ζ = 0.6, ωd = 0.8), from v0 = 0.8:
        // x = e^{-0.6 t} sin(0.8 t)
        let (x, _, _) = sdof_free_response(1.0, 1.2, 1.0, 0.0, 0.8, t);
        assert!((x - (-0.6 * t).exp() * (0.8 * t).sin()).abs() < 1e-15);
    }
}

/// (m, c, k, x0, v0) cases spanning the three regimes, with LAB-like magnitudes.
fn regime_cases() -> Vec<(&'static str, f64, f64, f64, f64, f64)> {
    let (m, k) = (450.0f64, 26519.0f64);
    let cc = 2.0 * (k * m).sqrt();
    vec![
        ("under-damped LAB", m, 1000.0, k, 0.05, -0.3),
        ("undamped", m, 0.0, k, -0.02, 0.4),
        ("critical", m, cc, k, 0.05, 0.2),
        ("near-critical below", m, cc * (1.0 - 1e-6), k, 0.05, 0.2),
        ("near-critical above", m, cc * (1.0 + 1e-6), k, 0.05, 0.2),
        ("over-damped", m, 15000.0, k, -0.05, 1.0),
        ("heavily over-damped", m, 200.0 * cc, k, 0.05, 0.0),
    ]
}

#[test]
fn analytic_satisfies_equation_of_motion() {
    for (name, m, c, k, x0, v0) in regime_cases() {
        // initial conditions (near critical on the over-damped side the two modal
        // amplitudes cancel, costing ~eps / sqrt(ζ² - 1) relative)
        let wn = (k / m).sqrt();
        let (x, v, _) = sdof_free_response(m, c, k, x0, v0, 0.0);
        let v_scale = x0.abs() * wn + v0.abs();
        assert!((x - x0).abs() < 1e-12 * x0.abs(), "{name}: x(0) = {x}");
        assert!((v - v0).abs() < 1e-12 * v_scale, "{name}: v(0) = {v}");
        // force scale for the residual
        let scale = k * x0.abs() + (k * m).sqrt() * v0.abs();
        let mut worst = 0.0f64;
        for t in grid(5.0, 2000) {
            let (x, v, a) = sdof_free_response(m, c, k, x0, v0, t);
            worst = worst.max((m * a + c * v + k * x).abs() / scale);
        }
        eprintln!("{name}: max |m a + c v + k x| / force scale = {worst:e}");
        assert!(worst < 1e-12, "{name}: residual {worst:e}");
    }
}

#[test]
fn analytic_derivatives_match_finite_differences() {
    let h = 1e-5;
    for (name, m, c, k, x0, v0) in regime_cases() {
        let wn = (k / m).sqrt();
        let v_scale = x0.abs() * wn + v0.abs();
        let mut worst = 0.0f64;
        for t in grid(3.0, 300).skip(1) {
            let f = |t| sdof_free_response(m, c, k, x0, v0, t);
            let (xp, vp, _) = f(t + h);
            let (xm, vm, _) = f(t - h);
            let (_, v, a) = f(t);
            worst = worst
                .max(((xp - xm) / (2.0 * h) - v).abs() / v_scale)
                .max(((vp - vm) / (2.0 * h) - a).abs() / (v_scale * wn));
        }
        eprintln!("{name}: central-difference mismatch / scale = {worst:e}");
        assert!(worst < 1e-7, "{name}: {worst:e}");
    }
}

#[test]
fn analytic_energy_balance() {
    // d/dt (½ m v² + ½ k x²) = -c v², checked pointwise by central differences and
    // globally: E(T) - E(0) = -∫ c v² dt by composite Simpson
    for (name, m, c, k, x0, v0) in regime_cases() {
        let energy = |t: f64| {
            let (x, v, _) = sdof_free_response(m, c, k, x0, v0, t);
            0.5 * m * v * v + 0.5 * k * x * x
        };
        let power = |t: f64| {
            let (_, v, _) = sdof_free_response(m, c, k, x0, v0, t);
            c * v * v
        };
        let e0 = energy(0.0);
        let h = 2e-6;
        let mut worst_rate = 0.0f64;
        // the fastest decay rate sets the scale of dE/dt
        let rate_scale = e0 * (c / m + (k / m).sqrt());
        for t in grid(3.0, 300).skip(1) {
            let rate = (energy(t + h) - energy(t - h)) / (2.0 * h);
            worst_rate = worst_rate.max((rate + power(t)).abs() / rate_scale);
        }
        // fine enough for the ~1.2e4 1/s energy decay of the heavily over-damped fast mode
        let (t_end, n) = (2.0, 400_000);
        let dt = t_end / n as f64;
        let mut integral = power(0.0) + power(t_end);
        for i in 1..n {
            integral += power(i as f64 * dt) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        integral *= dt / 3.0;
        let balance = (energy(t_end) - e0 + integral).abs() / e0;
        eprintln!("{name}: energy rate mismatch {worst_rate:e}, global balance {balance:e}");
        assert!(worst_rate < 1e-8, "{name}: {worst_rate:e}");
        assert!(balance < 1e-11, "{name}: {balance:e}");
    }
}

#[test]
fn analytic_is_continuous_across_critical_damping() {
    let (m, k) = (450.0f64, 26519.0f64);
    let cc = 2.0 * (k * m).sqrt();
    for t in grid(3.0, 60) {
        let crit = sdof_free_response(m, cc, k, 0.05, 0.2, t);
        // just outside the threshold on both sides: the regime formulas must agree with
        // the critical one to O(δ) and not lose precision to cancellation
        for &delta in &[-3.0 * CRITICAL_THRESHOLD, 3.0 * CRITICAL_THRESHOLD] {
            let near = sdof_free_response(m, cc * (1.0 + delta), k, 0.05, 0.2, t);
            assert!(
                (near.0 - crit.0).abs() < 1e-9,
                "t {t} δ {delta}: {near:?} vs {crit:?}"
            );
            assert!((near.1 - crit.1).abs() < 1e-8, "t {t} δ {delta}");
        }
        // and further out the difference shrinks linearly with δ
        for &delta in &[-1e-4, 1e-4] {
            let near = sdof_free_response(m, cc * (1.0 + delta), k, 0.05, 0.2, t);
            assert!((near.0 - crit.0).abs() < 1e-4 * 0.1, "t {t} δ {delta}");
        }
    }
}

#[test]
fn base_step_response_starts_at_rest_and_settles_on_the_step() {
    let p = Sdof::LAB;
    let (x, v, a) = sdof_base_step_response(p.m, p.c, p.k, 0.05, 0.0);
    assert!(x.abs() < 1e-17 && v.abs() < 1e-15);
    // at t = 0+ only the spring acts: a = k step / m
    assert!((a - p.k * 0.05 / p.m).abs() < 1e-12, "{a}");
    let (x, v, _) = sdof_base_step_response(p.m, p.c, p.k, 0.05, 30.0);
    assert!((x - 0.05).abs() < 1e-12 && v.abs() < 1e-11);
    // first overshoot of an under-damped step: 1 + exp(-ζπ/sqrt(1-ζ²)) at t = π/ωd
    let zeta = p.damping_ratio();
    let wd = p.natural_frequency() * (1.0 - zeta * zeta).sqrt();
    let (x, v, _) = sdof_base_step_response(p.m, p.c, p.k, 0.05, PI / wd);
    let overshoot = 1.0 + (-zeta * PI / (1.0 - zeta * zeta).sqrt()).exp();
    assert!((x - 0.05 * overshoot).abs() < 1e-14, "{x}");
    assert!(v.abs() < 1e-13);
}

// ---------------------------------------------------------------- SDOF integration

#[test]
fn sdof_dopri5_matches_analytic_base_step() {
    let (m, k) = (Sdof::LAB.m, Sdof::LAB.k);
    let cc = Sdof::LAB.critical_damping();
    let step = 0.05;
    for (name, c) in [
        ("under-damped", 1000.0),
        ("critical", cc),
        ("over-damped", 15000.0),
    ] {
        let sys = SdofOde {
            p: Sdof { m, k, c },
            x_base: step,
            v_base: 0.0,
        };
        // 0.01 s communication grid, compared at every point
        let mut ig = Dopri5::new(RTOL, ATOL);
        let mut y = [0.0, 0.0];
        let (mut err_x, mut err_v) = (0.0f64, 0.0f64);
        let n = 500;
        for i in 1..=n {
            let (ta, tb) = (5.0 * (i - 1) as f64 / n as f64, 5.0 * i as f64 / n as f64);
            ig.integrate(&sys, ta, tb, &mut y).unwrap();
            let (x, v, _) = sdof_base_step_response(m, c, k, step, tb);
            err_x = err_x.max((y[0] - x).abs());
            err_v = err_v.max((y[1] - v).abs());
        }
        // and the whole 5 s in one call
        let mut y1 = [0.0, 0.0];
        Dopri5::new(RTOL, ATOL)
            .integrate(&sys, 0.0, 5.0, &mut y1)
            .unwrap();
        let (x, _, _) = sdof_base_step_response(m, c, k, step, 5.0);
        let err_one = (y1[0] - x).abs();
        eprintln!(
            "SDOF {name} (c = {c:.3}): max |x err| {err_x:e} m, max |v err| {err_v:e} m/s, \
             one 5 s call {err_one:e} m"
        );
        assert!(err_x < 1e-8, "{name}: {err_x:e}");
        assert!(err_v < 1e-7, "{name}: {err_v:e}");
        assert!(err_one < 1e-8, "{name}: {err_one:e}");
    }
}

#[test]
fn sdof_dopri5_input_jump_between_calls_and_mixed_intervals() {
    // The FMU pattern: the integrator persists across calls, the base input jumps while
    // the controller's proposal is large (the system sat at rest), and the importer
    // mixes very short and long communication steps.
    let p = Sdof::LAB;
    let step = 0.05;
    let mut ig = Dopri5::new(RTOL, ATOL);
    let mut y = [0.0, 0.0];
    let mut sys = SdofOde {
        p,
        x_base: 0.0,
        v_base: 0.0,
    };
    let mut t = 0.0;
    for _ in 0..100 {
        ig.integrate(&sys, t, t + 0.01, &mut y).unwrap();
        t += 0.01;
    }
    assert_eq!(y, [0.0, 0.0]);
    let t_jump = t;
    sys.x_base = step;
    let intervals = [1e-6, 1e-4, 1e-4, 0.5, 1e-6, 2e-3, 1.3, 1e-5, 0.7, 1e-4, 1.0];
    let mut worst = 0.0f64;
    let mut total = ode::StepStats::default();
    for &dt in intervals.iter().cycle().take(40) {
        let s = ig.integrate(&sys, t, t + dt, &mut y).unwrap();
        total.accepted += s.accepted;
        total.rejected += s.rejected;
        t += dt;
        let (x, _, _) = sdof_base_step_response(p.m, p.c, p.k, step, t - t_jump);
        worst = worst.max((y[0] - x).abs());
    }
    eprintln!("input jump + mixed intervals: max |x err| {worst:e} m over {total:?}");
    assert!(worst < 1e-8, "{worst:e}");
}

#[test]
fn sdof_validate_names_the_variable() {
    let ok = Sdof::LAB;
    assert_eq!(Sdof { c: 0.0, ..ok }.validate(), Ok(()));
    assert_eq!(
        Sdof { m: -1.0, ..ok }.validate(),
        Err("m = -1 kg is invalid: must be > 0".to_string())
    );
    let cases = [
        (Sdof { m: 0.0, ..ok }, "m = 0 kg"),
        (Sdof { m: f64::NAN, ..ok }, "m = NaN kg"),
        (Sdof { k: 0.0, ..ok }, "k = 0 N/m"),
        (Sdof { k: -5.0, ..ok }, "k = -5 N/m"),
        (
            Sdof {
                k: f64::INFINITY,
                ..ok
            },
            "k = inf N/m",
        ),
        (Sdof { c: -1.0, ..ok }, "c = -1 N.s/m"),
        (Sdof { c: f64::NAN, ..ok }, "c = NaN N.s/m"),
    ];
    for (p, expected) in cases {
        let msg = p.validate().unwrap_err();
        assert!(msg.starts_with(expected), "{msg}");
        assert!(msg.contains("is invalid"), "{msg}");
    }
    assert!(Sdof { m: f64::NAN, ..ok }
        .validate()
        .unwrap_err()
        .contains("finite"));
}

// ---------------------------------------------------------------- quarter car

fn to_na(p: &QuarterCar) -> (Matrix4<f64>, SMatrix<f64, 4, 2>) {
    let (a, b) = p.state_space();
    (
        Matrix4::from_fn(|i, j| a[i][j]),
        SMatrix::<f64, 4, 2>::from_fn(|i, j| b[i][j]),
    )
}

#[test]
fn quarter_car_derivatives_agree_with_state_space() {
    let p = QuarterCar::LAB;
    let (a, b) = to_na(&p);
    // deterministic pseudo-random states and inputs
    let mut seed = 12345u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    for _ in 0..100 {
        let y = [0.1 * rnd(), rnd(), 0.1 * rnd(), rnd()];
        let (zr, zr_dot) = (0.1 * rnd(), rnd());
        let d = p.derivatives(&y, zr, zr_dot);
        let d_ss = a * Vector4::from(y) + b * Vector2::new(zr, zr_dot);
        for i in 0..4 {
            assert!(
                (d[i] - d_ss[i]).abs() <= 1e-12 * (1.0 + d_ss[i].abs()),
                "{d:?} vs {d_ss}"
            );
        }
        // tyre force appears in the wheel equation: mu zu'' = f_susp_on_wheel + F_tyre
        let f_susp = p.ks * (y[0] - y[2]) + p.cs * (y[1] - y[3]);
        assert!((p.mu * d[3] - f_susp - p.tyre_force_dynamic(&y, zr, zr_dot)).abs() < 1e-9);
        let sys = QuarterCarOde { p, zr, zr_dot };
        assert_eq!(sys.derivatives(0.0, &y), d);
    }
}

#[test]
fn quarter_car_static_equilibrium_follows_the_road() {
    let p = QuarterCar::LAB;
    let zr = 0.05;
    // A x = -B u solved independently by LU gives x = [zr, 0, zr, 0]
    let (a, b) = to_na(&p);
    let x = a.lu().solve(&(-b * Vector2::new(zr, 0.0))).unwrap();
    assert!((x - Vector4::new(zr, 0.0, zr, 0.0)).norm() < 1e-15, "{x}");
    // the equations have zero derivative there, and no dynamic tyre force
    let y_eq = [zr, 0.0, zr, 0.0];
    assert_eq!(p.derivatives(&y_eq, zr, 0.0), [0.0; 4]);
    assert_eq!(p.tyre_force_dynamic(&y_eq, zr, 0.0), 0.0);
    // and a long simulation settles there
    let sys = QuarterCarOde { p, zr, zr_dot: 0.0 };
    let mut y = [0.0; 4];
    Dopri5::new(RTOL, ATOL)
        .integrate(&sys, 0.0, 30.0, &mut y)
        .unwrap();
    assert!(
        (y[0] - zr).abs() < 1e-10 && (y[2] - zr).abs() < 1e-10,
        "{y:?}"
    );
    assert!(y[1].abs() < 1e-9 && y[3].abs() < 1e-9, "{y:?}");
    assert!(p.tyre_force_dynamic(&y, zr, 0.0).abs() < 1e-5);
    // static load: 236 kg * 9.81
    assert!((p.static_wheel_load(9.81) - 2315.16).abs() < 1e-9);
}

#[test]
fn quarter_car_dopri5_matches_matrix_exponential() {
    let p = QuarterCar::LAB;
    let (a, b) = to_na(&p);
    let (zr, zr_dot) = (0.05, 0.0);
    // augmented system z = [x; 1]: z' = [[A, B u], [0, 0]] z, so z(t) = e^{M t} z(0)
    let bu = b * Vector2::new(zr, zr_dot);
    let mut aug = SMatrix::<f64, 5, 5>::zeros();
    aug.fixed_view_mut::<4, 4>(0, 0).copy_from(&a);
    aug.fixed_view_mut::<4, 1>(0, 4).copy_from(&bu);
    let dt = 0.01;
    let step_map = (aug * dt).exp();
    // reference sanity: 300 propagated steps agree with one exponential over 3 s
    let mut z = SVector::<f64, 5>::new(0.0, 0.0, 0.0, 0.0, 1.0);
    for _ in 0..300 {
        z = step_map * z;
    }
    let z_direct = (aug * 3.0).exp() * SVector::<f64, 5>::new(0.0, 0.0, 0.0, 0.0, 1.0);
    assert!((z - z_direct).norm() < 1e-10, "{}", (z - z_direct).norm());

    let sys = QuarterCarOde { p, zr, zr_dot };
    let mut ig = Dopri5::new(RTOL, ATOL);
    let mut y = [0.0; 4];
    let mut z = SVector::<f64, 5>::new(0.0, 0.0, 0.0, 0.0, 1.0);
    let (mut err_z, mut err_v, mut max_v) = (0.0f64, 0.0f64, 0.0f64);
    for i in 1..=300 {
        ig.integrate(&sys, (i - 1) as f64 * dt, i as f64 * dt, &mut y)
            .unwrap();
        z = step_map * z;
        err_z = err_z.max((y[0] - z[0]).abs()).max((y[2] - z[2]).abs());
        err_v = err_v.max((y[1] - z[1]).abs()).max((y[3] - z[3]).abs());
        max_v = max_v.max(z[3].abs());
    }
    eprintln!(
        "quarter car step 0.05 m, 0..3 s: max displacement error {err_z:e} m, \
         max velocity error {err_v:e} m/s (peak wheel velocity {max_v:.3} m/s)"
    );
    assert!(err_z < 1e-8, "{err_z:e}");
    assert!(err_v < 1e-7, "{err_v:e}");
}

#[test]
fn quarter_car_natural_frequencies_are_exact_eigenfrequencies() {
    let lab = QuarterCar::LAB;
    let cases = [
        lab,
        QuarterCar {
            ms: 400.0,
            mu: 45.0,
            ks: 25000.0,
            cs: 0.0,
            kt: 200000.0,
            ct: 0.0,
        },
        // equal masses and a stiff suspension: modes strongly coupled, approximations poor
        QuarterCar {
            ms: 50.0,
            mu: 50.0,
            ks: 100000.0,
            cs: 0.0,
            kt: 100000.0,
            ct: 0.0,
        },
    ];
    for p in cases {
        let (f_body, f_wheel) = p.natural_frequencies_hz();
        let undamped = QuarterCar {
            cs: 0.0,
            ct: 0.0,
            ..p
        };
        let (a, _) = to_na(&undamped);
        // eigenvalues of the undamped A are ±iω
        let mut w: Vec<f64> = a
            .complex_eigenvalues()
            .iter()
            .map(|l| {
                assert!(l.re.abs() < 1e-9 * l.im.abs().max(1.0), "{l}");
                l.im.abs() / (2.0 * PI)
            })
            .collect();
        w.sort_by(f64::total_cmp);
        eprintln!("{p:?}: ({f_body}, {f_wheel}) Hz, eigen {w:?}");
        assert!((w[0] - w[1]).abs() < 1e-9 * w[1] && (w[2] - w[3]).abs() < 1e-9 * w[3]);
        assert!((f_body - w[0]).abs() < 1e-9 * w[0], "{f_body} vs {}", w[0]);
        assert!(
            (f_wheel - w[2]).abs() < 1e-9 * w[2],
            "{f_wheel} vs {}",
            w[2]
        );
    }
    // LAB values, and they are not the textbook two-mass approximations
    let (f_body, f_wheel) = lab.natural_frequencies_hz();
    assert!((f_body - 1.40776).abs() < 1e-5, "{f_body}");
    assert!((f_wheel - 11.50190).abs() < 1e-5, "{f_wheel}");
    let approx_body = (lab.ks * lab.kt / (lab.ks + lab.kt) / lab.ms).sqrt() / (2.0 * PI);
    let approx_wheel = ((lab.ks + lab.kt) / lab.mu).sqrt() / (2.0 * PI);
    assert!((f_body - approx_body).abs() > 1e-3);
    assert!((f_wheel - approx_wheel).abs() > 1e-2);
}

#[test]
fn quarter_car_validate_names_the_variable() {
    let ok = QuarterCar::LAB;
    assert_eq!(ok.validate(), Ok(()));
    assert_eq!(
        QuarterCar {
            cs: 0.0,
            ct: 0.0,
            ..ok
        }
        .validate(),
        Ok(())
    );
    let cases = [
        (
            QuarterCar { ms: -1.0, ..ok },
            "ms = -1 kg is invalid: must be > 0",
        ),
        (QuarterCar { ms: 0.0, ..ok }, "ms = 0 kg is invalid"),
        (QuarterCar { mu: 0.0, ..ok }, "mu = 0 kg is invalid"),
        (QuarterCar { mu: f64::NAN, ..ok }, "mu = NaN kg is invalid"),
        (QuarterCar { ks: 0.0, ..ok }, "ks = 0 N/m is invalid"),
        (QuarterCar { kt: 0.0, ..ok }, "kt = 0 N/m is invalid"),
        (QuarterCar { kt: f64::NAN, ..ok }, "kt = NaN N/m is invalid"),
        (QuarterCar { cs: -1.0, ..ok }, "cs = -1 N.s/m is invalid"),
        (QuarterCar { ct: -0.5, ..ok }, "ct = -0.5 N.s/m is invalid"),
        (
            QuarterCar {
                ct: f64::INFINITY,
                ..ok
            },
            "ct = inf N.s/m is invalid",
        ),
    ];
    for (p, expected) in cases {
        let msg = p.validate().unwrap_err();
        assert!(msg.starts_with(expected), "{msg}");
    }
}
