use super::*;
use nalgebra::DMatrix;
use suspension::Ase;

fn m(r: usize, c: usize, v: &[f64]) -> Matrix {
    DMatrix::from_row_slice(r, c, v)
}

fn ase_ab(p: &Ase, gain: f64) -> (Matrix, Matrix) {
    let a = p.a();
    let b = p.b_fc(gain);
    (
        DMatrix::from_column_slice(4, 4, a.as_slice()),
        DMatrix::from_column_slice(4, 1, b.as_slice()),
    )
}

fn diag(v: &[f64]) -> Matrix {
    DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(v))
}

/// Residual, symmetry, definiteness and stability: together they identify the unique
/// stabilizing solution of the CARE.
fn check_lqr(a: &Matrix, b: &Matrix, q: &Matrix, r: &Matrix) -> Lqr {
    let l = lqr(a, b, q, r).unwrap_or_else(|e| panic!("{e}"));
    assert!(l.care.residual < 1e-12, "residual {:e}", l.care.residual);
    assert!((&l.care.x - l.care.x.transpose()).norm() <= 1e-12 * l.care.x.norm());
    let ev = l.care.x.clone().symmetric_eigen().eigenvalues;
    assert!(
        ev.min() >= -1e-9 * ev.max().abs().max(1e-300),
        "X not PSD: {ev}"
    );
    assert!(is_stable(&l.poles), "{:?}", l.poles);
    let k2 = r
        .clone()
        .cholesky()
        .unwrap()
        .solve(&(b.transpose() * &l.care.x));
    assert!((&k2 - &l.k).norm() <= 1e-12 * l.k.norm().max(1e-300));
    assert!(l.care.sign_iterations >= 1 && l.care.sign_iterations < care::MAX_SIGN_ITERATIONS);
    l
}

#[test]
fn double_integrator_lqr_is_the_textbook_result() {
    // Q = I, R = 1: X = [[sqrt 3, 1], [1, sqrt 3]], K = [1, sqrt 3]
    let a = m(2, 2, &[0.0, 1.0, 0.0, 0.0]);
    let b = m(2, 1, &[0.0, 1.0]);
    let l = check_lqr(&a, &b, &Matrix::identity(2, 2), &m(1, 1, &[1.0]));
    let s3 = 3f64.sqrt();
    assert!((l.k[(0, 0)] - 1.0).abs() < 1e-13, "{}", l.k);
    assert!((l.k[(0, 1)] - s3).abs() < 1e-13, "{}", l.k);
    let x = m(2, 2, &[s3, 1.0, 1.0, s3]);
    assert!((&l.care.x - x).norm() < 1e-13);
}

#[test]
fn scalar_lqr_matches_the_closed_form() {
    // 2 a x − b² x² / r + q = 0  =>  x = r (a + sqrt(a² + b² q / r)) / b²
    for (a, b, q, r) in [
        (1.0, 1.0, 1.0, 1.0),
        (-3.0, 0.5, 10.0, 0.01),
        (2.0, 4.0, 0.0, 1.0),
        (-1.0, 1.0, 0.0, 1.0),
        (100.0, 1e-2, 1e3, 1e-4),
    ] {
        let l = check_lqr(
            &m(1, 1, &[a]),
            &m(1, 1, &[b]),
            &m(1, 1, &[q]),
            &m(1, 1, &[r]),
        );
        let x = r * (a + (a * a + b * b * q / r).sqrt()) / (b * b);
        let err = (l.care.x[(0, 0)] - x).abs() / x.abs().max(1e-300);
        assert!(
            err < 1e-12 || (x == 0.0 && l.care.x[(0, 0)].abs() < 1e-14),
            "{a} {b} {q} {r}: {err}"
        );
        assert!((l.k[(0, 0)] - b * x / r).abs() <= 1e-12 * (b * x / r).abs().max(1e-12));
    }
}

#[test]
fn active_suspension_lqr_solves_the_riccati_equation_for_many_designs() {
    let plants = [
        Ase::QUANSER,
        Ase {
            ms: 3.0,
            mus: 0.8,
            ks: 1200.0,
            kus: 3000.0,
            bs: 0.0,
            bus: 0.0,
        },
        Ase {
            ms: 250.0,
            mus: 35.0,
            ks: 20000.0,
            kus: 150000.0,
            bs: 1500.0,
            bus: 10.0,
        },
        Ase {
            ms: 1.0,
            mus: 1.0,
            ks: 1.0,
            kus: 1e4,
            bs: 0.1,
            bus: 0.0,
        },
    ];
    let weights: [(&[f64], f64); 5] = [
        (&[100.0, 100.0, 100.0, 1.0], 0.01),
        (&[1.0, 1.0, 1.0, 1.0], 1.0),
        (&[0.0, 1e4, 0.0, 0.0], 0.1),
        (&[1e6, 0.0, 1e5, 0.0], 1e-3),
        (&[450.0, 30.0, 5.0, 0.01], 0.01),
    ];
    for p in plants {
        let (a, b) = ase_ab(&p, 1.0);
        for (q, r) in weights {
            // undamped plant with a zero weight on the body velocity is still detectable
            // through x1 or x3 here; every combination must work
            let l = check_lqr(&a, &b, &diag(q), &m(1, 1, &[r]));
            assert!(
                l.care.newton_iterations <= 5,
                "{}",
                l.care.newton_iterations
            );
            println!(
                "{p:?} q {q:?} R {r}: sign iterations {}, Newton-Kleinman steps {}, residual {:.1e}, K {:.6}",
                l.care.sign_iterations, l.care.newton_iterations, l.care.residual, l.k
            );
        }
    }
}

#[test]
fn lqr_with_zero_weight_on_a_stable_plant_is_no_control() {
    let (a, b) = ase_ab(&Ase::QUANSER, 1.0);
    let l = check_lqr(&a, &b, &Matrix::zeros(4, 4), &m(1, 1, &[1.0]));
    assert!(l.k.norm() < 1e-12, "{}", l.k);
}

#[test]
fn lqr_refuses_bad_weights_and_undesignable_plants_by_reason() {
    let (a, b) = ase_ab(&Ase::QUANSER, 1.0);
    let q = diag(&[1.0, 1.0, 1.0, 1.0]);
    let e = lqr(&a, &b, &q, &m(1, 1, &[0.0])).unwrap_err();
    assert!(
        matches!(e, ControlError::InvalidArgument(_))
            && e.to_string().contains("R must be positive definite"),
        "{e}"
    );
    let e = lqr(&a, &b, &q, &m(1, 1, &[-1.0])).unwrap_err();
    assert!(e.to_string().contains("R must be positive definite"), "{e}");
    let e = lqr(&a, &b, &diag(&[1.0, -1.0, 1.0, 1.0]), &m(1, 1, &[1.0])).unwrap_err();
    assert!(
        e.to_string().contains("Q must be positive semidefinite"),
        "{e}"
    );
    let e = lqr(
        &a,
        &b,
        &m(
            4,
            4,
            &[
                1.0, 2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
            ],
        ),
        &m(1, 1, &[1.0]),
    )
    .unwrap_err();
    assert!(e.to_string().contains("Q must be symmetric"), "{e}");
    // unstable mode the input cannot reach
    let e = lqr(
        &m(2, 2, &[1.0, 0.0, 0.0, -1.0]),
        &m(2, 1, &[0.0, 1.0]),
        &Matrix::identity(2, 2),
        &m(1, 1, &[1.0]),
    )
    .unwrap_err();
    assert!(matches!(e, ControlError::NotStabilizable(_)), "{e}");
    assert!(
        e.to_string()
            .starts_with("not stabilizable: the mode s = 1"),
        "{e}"
    );
    // undamped oscillator, no weight: its modes on the imaginary axis are not seen
    let e = lqr(
        &m(2, 2, &[0.0, 1.0, -4.0, 0.0]),
        &m(2, 1, &[0.0, 1.0]),
        &Matrix::zeros(2, 2),
        &m(1, 1, &[1.0]),
    )
    .unwrap_err();
    assert!(matches!(e, ControlError::NotDetectable(_)), "{e}");
    // marginal (double integrator) with only the velocity weighted
    let e = lqr(
        &m(2, 2, &[0.0, 1.0, 0.0, 0.0]),
        &m(2, 1, &[0.0, 1.0]),
        &diag(&[0.0, 1.0]),
        &m(1, 1, &[1.0]),
    )
    .unwrap_err();
    assert!(matches!(e, ControlError::NotDetectable(_)), "{e}");
    // dimensions
    let e = lqr(&a, &b, &Matrix::identity(3, 3), &m(1, 1, &[1.0])).unwrap_err();
    assert!(e.to_string().contains("Q is 3x3"), "{e}");
}

#[test]
fn zero_input_matrix_is_uncontrollable() {
    let (a, b) = ase_ab(&Ase::QUANSER, 0.0);
    let e = check_controllable(&a, &b).unwrap_err();
    assert!(matches!(e, ControlError::Uncontrollable(_)), "{e}");
    assert!(e.to_string().contains("B is zero"), "{e}");
    let (a, b) = ase_ab(&Ase::QUANSER, 1.0);
    check_controllable(&a, &b).unwrap();
    for mode in pbh_modes(&a, &b).unwrap() {
        assert!(mode.measure > 1e-6, "{mode:?}");
    }
    let e = place(&a, &Matrix::zeros(4, 1), &[Complex::new(-1.0, 0.0); 4]).unwrap_err();
    assert!(matches!(e, ControlError::Uncontrollable(_)), "{e}");
}

#[test]
fn a_mode_decoupled_from_the_input_is_found() {
    // two identical, decoupled oscillators driven by the same force: the difference mode
    // cannot be moved
    let a = m(
        4,
        4,
        &[
            0.0, 1.0, 0.0, 0.0, -4.0, -0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -4.0, -0.1,
        ],
    );
    let b = m(4, 1, &[0.0, 1.0, 0.0, 1.0]);
    let e = check_controllable(&a, &b).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("uncontrollable: the mode s = -0.05"),
        "{e}"
    );
    let e = place(
        &a,
        &b,
        &[
            Complex::new(-1.0, 0.0),
            Complex::new(-2.0, 0.0),
            Complex::new(-3.0, 0.0),
            Complex::new(-4.0, 0.0),
        ],
    )
    .unwrap_err();
    assert!(matches!(e, ControlError::Uncontrollable(_)), "{e}");
}

#[test]
fn double_integrator_placement_is_the_textbook_result() {
    let a = m(2, 2, &[0.0, 1.0, 0.0, 0.0]);
    let b = m(2, 1, &[0.0, 1.0]);
    let p = place(&a, &b, &[Complex::new(-1.0, 0.0), Complex::new(-2.0, 0.0)]).unwrap();
    assert!(
        (p.k[(0, 0)] - 2.0).abs() < 1e-13 && (p.k[(0, 1)] - 3.0).abs() < 1e-13,
        "{}",
        p.k
    );
}

fn assert_placed(a: &Matrix, b: &Matrix, want: &[Complex<f64>], tol: f64) -> Placement {
    let p = place(a, b, want).unwrap_or_else(|e| panic!("{e}"));
    let ev = eigenvalues(&(a - b * &p.k)).unwrap();
    let mut want = want.to_vec();
    sort_poles(&mut want);
    for (g, w) in ev.iter().zip(&want) {
        assert!(
            (g - w).norm() <= tol * w.norm(),
            "placed {ev:?}, wanted {want:?}"
        );
    }
    p
}

#[test]
fn active_suspension_poles_are_placed_where_asked() {
    let c = Complex::new;
    let cases: [[Complex<f64>; 4]; 5] = [
        [
            c(-10.0, 55.0),
            c(-10.0, -55.0),
            c(-15.0, 15.0),
            c(-15.0, -15.0),
        ],
        [c(-5.0, 0.0), c(-20.0, 0.0), c(-40.0, 0.0), c(-80.0, 0.0)],
        [
            c(-3.0, 20.0),
            c(-100.0, 0.0),
            c(-3.0, -20.0),
            c(-200.0, 0.0),
        ],
        [c(-1.0, 60.0), c(-1.0, -60.0), c(-2.0, 16.0), c(-2.0, -16.0)],
        [c(-30.0, 1.0), c(-30.0, -1.0), c(-31.0, 2.0), c(-31.0, -2.0)],
    ];
    for p in [
        Ase::QUANSER,
        Ase {
            ms: 250.0,
            mus: 35.0,
            ks: 20000.0,
            kus: 150000.0,
            bs: 1500.0,
            bus: 10.0,
        },
    ] {
        let (a, b) = ase_ab(&p, 1.0);
        for want in &cases {
            let r = assert_placed(&a, &b, want, 1e-9);
            assert!(r.condition < 1e6, "condition {:e}", r.condition);
        }
    }
}

#[test]
fn repeated_poles_are_placed_to_the_accuracy_their_multiplicity_allows() {
    let (a, b) = ase_ab(&Ase::QUANSER, 1.0);
    let c = Complex::new;
    assert_placed(
        &a,
        &b,
        &[c(-20.0, 0.0), c(-20.0, 0.0), c(-30.0, 5.0), c(-30.0, -5.0)],
        1e-6,
    );
    // a four-fold pole: the closed-loop matrix is a Jordan block; its characteristic
    // polynomial must be (s + 25)^4
    let r = place(&a, &b, &[c(-25.0, 0.0); 4]).unwrap();
    let acl = &a - &b * &r.k;
    // (A_cl + 25 I)^4 = 0 by Cayley-Hamilton
    let s = &acl + Matrix::identity(4, 4) * 25.0;
    let z = &s * &s * &s * &s;
    assert!(z.norm() < 1e-8 * 25f64.powi(4), "{z}");
}

#[test]
fn poles_must_come_in_conjugate_pairs() {
    let (a, b) = ase_ab(&Ase::QUANSER, 1.0);
    let c = Complex::new;
    let e = place(
        &a,
        &b,
        &[c(-1.0, 2.0), c(-1.0, 2.0), c(-3.0, 0.0), c(-4.0, 0.0)],
    )
    .unwrap_err();
    assert!(
        e.to_string()
            .contains("conjugate pairs: pole 1 = -1 + 2j has no partner -1 - 2j"),
        "{e}"
    );
    let e = place(
        &a,
        &b,
        &[c(-1.0, 2.0), c(-1.5, -2.0), c(-3.0, 0.0), c(-4.0, 0.0)],
    )
    .unwrap_err();
    assert!(e.to_string().contains("conjugate pairs"), "{e}");
    let e = place(&a, &b, &[c(-1.0, 0.0); 3]).unwrap_err();
    assert!(
        e.to_string()
            .contains("3 poles given for a system of order 4"),
        "{e}"
    );
    let e = place(&a, &Matrix::zeros(4, 2), &[c(-1.0, 0.0); 4]).unwrap_err();
    assert!(e.to_string().contains("single input"), "{e}");
}

#[test]
fn lyapunov_solution_satisfies_its_equation() {
    let a = m(3, 3, &[-1.0, 2.0, 0.0, -3.0, -4.0, 1.0, 0.5, 0.0, -2.0]);
    let c = m(3, 3, &[2.0, 1.0, 0.0, 1.0, 3.0, 0.5, 0.0, 0.5, 1.0]);
    let x = care::lyapunov(&a, &c).unwrap();
    let res = a.transpose() * &x + &x * &a + &c;
    assert!(res.norm() < 1e-13 * c.norm(), "{res}");
}

#[test]
fn eigenvalues_of_an_oscillator() {
    // m x'' + c x' + k x = 0: s = −ζω ± jω sqrt(1 − ζ²)
    let (k, c, mass): (f64, f64, f64) = (900.0, 7.5, 2.45);
    let a = m(2, 2, &[0.0, 1.0, -k / mass, -c / mass]);
    let ev = eigenvalues(&a).unwrap();
    let w = (k / mass).sqrt();
    let z = c / (2.0 * (k * mass).sqrt());
    let want = Complex::new(-z * w, w * (1.0 - z * z).sqrt());
    assert!((ev[0] - want).norm() < 1e-12 * w, "{ev:?}");
    assert!((ev[1] - want.conj()).norm() < 1e-12 * w, "{ev:?}");
}

#[test]
fn undamped_two_mass_eigenvalues_are_the_natural_frequencies() {
    // Bs = Bus = 0: s = ±jω with det(K − ω² M) = 0, K = [[ks, −ks], [−ks, ks + kus]]
    let p = Ase {
        bs: 0.0,
        bus: 0.0,
        ..Ase::QUANSER
    };
    let (a, _) = ase_ab(&p, 1.0);
    let ev = eigenvalues(&a).unwrap();
    let (ms, mus, ks, kus) = (p.ms, p.mus, p.ks, p.kus);
    // ms mus ω⁴ − (ks mus + (ks + kus) ms) ω² + ks kus = 0
    let (qa, qb, qc) = (ms * mus, -(ks * mus + (ks + kus) * ms), ks * kus);
    let disc = (qb * qb - 4.0 * qa * qc).sqrt();
    let w_hi = ((-qb + disc) / (2.0 * qa)).sqrt();
    let w_lo = ((-qb - disc) / (2.0 * qa)).sqrt();
    let mut im: Vec<f64> = ev.iter().map(|e| e.im).collect();
    im.sort_by(f64::total_cmp);
    let want = [-w_hi, -w_lo, w_lo, w_hi];
    for (g, w) in im.iter().zip(want) {
        assert!((g - w).abs() < 1e-10 * w_hi, "{ev:?} vs {want:?}");
    }
    assert!(ev.iter().all(|e| e.re.abs() < 1e-10 * w_hi), "{ev:?}");
}
