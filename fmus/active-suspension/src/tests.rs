use super::*;
use fmi2_export::ffi::Status;
use fmi2_export::testing::Harness;
use nalgebra::{Matrix4, SMatrix};

const P: Ase = Ase::QUANSER;

fn states(f: &Harness<ActiveSuspension>) -> Vector4<f64> {
    Vector4::new(f.real("x1"), f.real("x2"), f.real("x3"), f.real("x4"))
}

/// exp(A t) x0 + ∫ exp(A s) ds B u (u = [zr_dot, Fc] constant) by the augmented exponential.
fn exact(p: &Ase, t: f64, x0: Vector4<f64>, zr_dot: f64, fc: f64) -> Vector4<f64> {
    let mut m = SMatrix::<f64, 5, 5>::zeros();
    let bu = p.b() * nalgebra::Vector2::new(zr_dot, fc);
    m.fixed_view_mut::<4, 4>(0, 0).copy_from(&(p.a() * t));
    m.fixed_view_mut::<4, 1>(0, 4).copy_from(&(bu * t));
    let e = m.exp();
    e.fixed_view::<4, 4>(0, 0) * x0 + e.fixed_view::<4, 1>(0, 4).into_owned()
}

fn run(f: &Harness<ActiveSuspension>, h: f64, stop: f64, mut check: impl FnMut(f64, Vector4<f64>)) {
    let n = (stop / h).round() as usize;
    let every = (n / 200).max(1);
    for i in 0..n {
        assert_eq!(f.step(i as f64 * h, h), Status::Ok, "{:?}", f.messages());
        if (i + 1) % every == 0 {
            check((i + 1) as f64 * h, states(f));
        }
    }
}

#[test]
fn free_response_is_the_matrix_exponential_solution_at_any_step_size() {
    let x0 = Vector4::new(0.01, -0.05, 0.002, 0.1);
    for h in [1e-4, 1e-3, 0.02, 0.5] {
        let f = Harness::<ActiveSuspension>::new("as");
        for (i, name) in ["x1_0", "x2_0", "x3_0", "x4_0"].iter().enumerate() {
            f.set_real(name, x0[i]);
        }
        f.init();
        assert!((states(&f) - x0).amax() == 0.0);
        let mut worst: f64 = 0.0;
        run(&f, h, 2.0, |t, x| {
            let err = (x - exact(&P, t, x0, 0.0, 0.0)).amax();
            worst = worst.max(err);
        });
        assert!(worst < 1e-12, "h = {h}: error {worst:e}");
    }
}

#[test]
fn constant_force_response_is_exact() {
    let f = Harness::<ActiveSuspension>::new("as");
    f.set_real("Fc", 2.0);
    f.init();
    let mut worst: f64 = 0.0;
    run(&f, 1e-3, 2.0, |t, x| {
        worst = worst.max((x - exact(&P, t, Vector4::zeros(), 0.0, 2.0)).amax());
    });
    assert!(worst < 1e-12, "{worst:e}");
    // steady state: the force stretches the suspension by Fc / Ks; the tyre carries no
    // extra load (the force is internal to the two masses)
    f.step(2.0, 20.0);
    assert!((f.real("x1") - 2.0 / P.ks).abs() < 1e-9, "{}", f.real("x1"));
    assert!(f.real("x3").abs() < 1e-9, "{}", f.real("x3"));
}

#[test]
fn a_road_step_jumps_the_tyre_deflection_then_the_plant_responds_freely() {
    let f = Harness::<ActiveSuspension>::new("as");
    f.init();
    // the road rises by 1 cm between steps: x3 = zus - zr jumps at once
    assert_eq!(f.set_real("zr", 0.01), Status::Ok);
    assert_eq!(f.real("x3"), -0.01);
    let x0 = Vector4::new(0.0, 0.0, -0.01, 0.0);
    let mut worst: f64 = 0.0;
    run(&f, 1e-3, 3.0, |t, x| {
        worst = worst.max((x - exact(&P, t, x0, 0.0, 0.0)).amax());
    });
    assert!(worst < 1e-12, "{worst:e}");
    assert!((f.real("zs") - f.real("zus") - f.real("x1")).abs() == 0.0);
    assert!((f.real("zus") - 0.01 - f.real("x3")).abs() == 0.0);
}

#[test]
fn road_rate_drives_the_tyre_damper_like_the_state_space_form() {
    // a ramp road zr = v t with zr_dot = v, sampled finely: converges to the state-space
    // solution with u = [v, 0] (zr held per step, hence first order in h)
    let v = 0.05;
    let f = Harness::<ActiveSuspension>::new("as");
    f.set_real("zr_dot", v);
    f.init();
    let h = 1e-5;
    for i in 0..50_000 {
        f.set_real("zr", (i as f64 + 0.5) * h * v);
        f.step(i as f64 * h, h);
    }
    f.set_real("zr", 0.5 * v);
    let err = (states(&f) - exact(&P, 0.5, Vector4::zeros(), v, 0.0)).amax();
    assert!(err < 1e-8, "{err:e}");
}

#[test]
fn a_and_b_are_the_calculated_parameters() {
    let p = Ase {
        ms: 2.0,
        mus: 0.7,
        ks: 800.0,
        kus: 3000.0,
        bs: 6.0,
        bus: 4.0,
    };
    let f = Harness::<ActiveSuspension>::new("as");
    for (n, v) in [
        ("Ms", p.ms),
        ("Mus", p.mus),
        ("Ks", p.ks),
        ("Kus", p.kus),
        ("Bs", p.bs),
        ("Bus", p.bus),
    ] {
        f.set_real(n, v);
    }
    f.init();
    // written out from the equations of motion
    let a = Matrix4::new(
        0.0,
        1.0,
        0.0,
        -1.0,
        -800.0 / 2.0,
        -6.0 / 2.0,
        0.0,
        6.0 / 2.0,
        0.0,
        0.0,
        0.0,
        1.0,
        800.0 / 0.7,
        6.0 / 0.7,
        -3000.0 / 0.7,
        -10.0 / 0.7,
    );
    let b = [
        [0.0, 0.0],
        [0.0, 1.0 / 2.0],
        [-1.0, 0.0],
        [4.0 / 0.7, -1.0 / 0.7],
    ];
    for i in 0..4 {
        for j in 0..4 {
            let got = f.real(&format!("A{}{}", i + 1, j + 1));
            assert!(
                (got - a[(i, j)]).abs() <= 1e-15 * a[(i, j)].abs(),
                "A{}{}",
                i + 1,
                j + 1
            );
        }
        for (j, want) in b[i].iter().enumerate() {
            let got = f.real(&format!("B{}{}", i + 1, j + 1));
            assert!(
                (got - want).abs() <= 1e-15 * want.abs(),
                "B{}{}",
                i + 1,
                j + 1
            );
        }
    }
}

#[test]
fn acc_s_follows_the_force_at_once() {
    let f = Harness::<ActiveSuspension>::new("as");
    f.set_real("x1_0", 0.004);
    f.set_real("x4_0", 0.2);
    f.init();
    for i in 0..20 {
        f.step(i as f64 * 1e-3, 1e-3);
    }
    let before = f.real("acc_s");
    assert_eq!(f.set_real("Fc", 4.9), Status::Ok);
    let after = f.real("acc_s");
    assert!(
        (after - before - 4.9 / P.ms).abs() < 1e-12,
        "{before} {after}"
    );
    let x = states(&f);
    let want = (-P.ks * x[0] - P.bs * (x[1] - x[3]) + 4.9) / P.ms;
    assert!((after - want).abs() < 1e-12);
    // the road does not reach the body directly
    f.set_real("zr", 0.01);
    f.set_real("zr_dot", 1.0);
    assert_eq!(f.real("acc_s"), after);
}

#[test]
fn at_rest_it_stays_at_rest() {
    let f = Harness::<ActiveSuspension>::new("as");
    f.set_real("zr", 0.03);
    f.init();
    run(&f, 0.01, 1.0, |_, x| assert!(x.amax() < 1e-14, "{x}"));
    assert!((f.real("zs") - 0.03).abs() < 1e-15 && (f.real("zus") - 0.03).abs() < 1e-15);
    assert!(f.real("acc_s").abs() < 1e-10, "{}", f.real("acc_s"));
}

#[test]
fn physically_invalid_parameters_are_refused_by_name() {
    for (name, value) in [
        ("Ms", 0.0),
        ("Mus", -1.0),
        ("Ks", 0.0),
        ("Kus", -5.0),
        ("Bs", -1.0),
        ("Bus", -0.1),
    ] {
        let f = Harness::<ActiveSuspension>::new("bad");
        f.set_real(name, value);
        f.setup(None, 0.0);
        f.enter();
        assert_eq!(f.exit(), Status::Error);
        let e = f.last_error();
        assert!(e.contains(&format!("{name} = {value}")), "{e}");
    }
}

#[test]
fn the_model_exchange_interface_is_the_plants_absolute_form() {
    // fmi2GetDerivatives of the states (zs, zus, x2, x4) against y' = Aa y + Ba u
    let f = Harness::<ActiveSuspension>::new_me("ase");
    f.init();
    f.enter_continuous_time();
    let (zr, zr_dot, fc) = (0.004, -0.3, 1.5);
    for (name, v) in [("zr", zr), ("zr_dot", zr_dot), ("Fc", fc)] {
        assert_eq!(f.set_real(name, v), Status::Ok);
    }
    let (zs, zus, vs, vus) = (0.01, -0.002, 0.2, -0.5);
    // the order of ModelStructure/Derivatives: x2 (der zs), x4 (der zus), acc_s, acc_us
    assert_eq!(f.set_states(&[zs, zus, vs, vus]), Status::Ok);
    let (s, dx) = f.derivatives(4);
    assert_eq!(s, Status::Ok, "{:?}", f.messages());
    let (aa, ba) = P.absolute();
    let dy = aa * Vector4::new(zs, vs, zus, vus) + ba * nalgebra::Vector3::new(zr, zr_dot, fc);
    let want = [dy[0], dy[2], dy[1], dy[3]];
    for k in 0..4 {
        assert!((dx[k] - want[k]).abs() < 1e-12, "{k}: {dx:?} vs {want:?}");
    }
    assert!((f.real("x1") - (zs - zus)).abs() < 1e-15);
    assert!((f.real("x3") - (zus - zr)).abs() < 1e-15);
}
