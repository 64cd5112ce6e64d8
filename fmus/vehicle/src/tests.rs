//! Physics tests: every expected value is a closed formula written here from the vehicle
//! data (static loads, the linear single-track model, the steady-state load transfer, the
//! roll-corrected static stability factor, the tyre library's own forces).

use super::*;
use tyre::MagicFormula;

const DRY: MagicFormula = MagicFormula::DRY_TARMAC;

fn vehicle(data: VehicleData) -> Vehicle {
    Vehicle::new(data, Environment::DRY).unwrap()
}

fn sum_fz(e: &Eval) -> f64 {
    e.fz.iter().sum()
}

/// A PI speed controller on the throttle (and the brake for negative demand), as a test driver.
struct SpeedController {
    v_ref: f64,
    integral: f64,
}

impl SpeedController {
    fn new(v_ref: f64) -> Self {
        SpeedController {
            v_ref,
            integral: 0.0,
        }
    }
    fn inputs(&mut self, sim: &Simulation, steer: f64, h: f64) -> Inputs {
        let e = self.v_ref - sim.speed();
        self.integral = (self.integral + e * h).clamp(-2.0, 2.0);
        let u = 0.3 * e + 0.1 * self.integral;
        Inputs {
            steer,
            throttle: u.max(0.0),
            brake: (-u).max(0.0),
            ..Inputs::default()
        }
    }
}

/// Run `seconds` of steady cornering at `v` with steer `steer`; returns the simulation.
fn steady_corner(
    data: VehicleData,
    v: f64,
    steer: impl Fn(f64) -> f64,
    seconds: f64,
) -> Simulation {
    let car = vehicle(data);
    let mut sim = Simulation::new(car.clone(), car.initial_state(0.0, 0.0, 0.0, v), RTOL);
    let mut ctl = SpeedController::new(v);
    let h = 1e-3;
    let n = (seconds / h).round() as usize;
    for k in 0..n {
        let u = ctl.inputs(&sim, steer(k as f64 * h), h);
        sim.step(u, h).unwrap();
        let e = sim.eval(&u);
        assert!((sum_fz(&e) - data.mass * G).abs() < 1e-6 * data.mass * G);
    }
    sim
}

#[test]
fn presets_are_valid_and_have_the_published_geometry() {
    for (d, l, m) in [
        (VehicleData::AUDI_R8, 2.650, 1630.0),
        (VehicleData::BMW_5, 2.975, 1605.0),
    ] {
        d.validate().unwrap();
        assert!((d.wheelbase() - l).abs() < 1e-12);
        assert_eq!(d.mass, m);
    }
    assert_eq!(VehicleData::AUDI_R8.drive, Drive::Awd);
    assert_eq!(VehicleData::BMW_5.drive, Drive::Rwd);
}

#[test]
fn static_loads_sum_to_the_weight_and_split_by_the_wheelbase() {
    for data in [VehicleData::AUDI_R8, VehicleData::BMW_5] {
        let car = vehicle(data);
        let mut sim = Simulation::new(car.clone(), car.initial_state(3.0, -2.0, 0.7, 0.0), RTOL);
        let u = Inputs::default();
        for _ in 0..2000 {
            sim.step(u, 1e-3).unwrap();
        }
        let e = sim.eval(&u);
        let w = data.mass * G;
        assert!((sum_fz(&e) - w).abs() <= 0.005 * w, "{:?}", e.fz);
        let l = data.lf + data.lr;
        let front = (e.fz[FL] + e.fz[FR]) / w;
        assert!((front - data.lr / l).abs() < 1e-9, "{front}");
        assert_eq!(e.fz[FL], e.fz[FR]);
        assert_eq!(e.fz[RL], e.fz[RR]);
        // nothing moved
        assert_eq!(sim.state[S_X], 3.0);
        assert_eq!(sim.state[S_Y], -2.0);
        assert!(e.dy.iter().all(|d| d.abs() < 1e-12), "{:?}", e.dy);
    }
}

#[test]
fn one_curve_friction_equals_the_tyre_library() {
    let surfaces = [
        MagicFormula::DRY_TARMAC,
        MagicFormula::WET_TARMAC,
        MagicFormula::SNOW,
        MagicFormula::ICE,
    ];
    let slips = [
        -50.0, -1.0, -0.3, -0.1, -0.02, -1e-6, 0.0, 1e-9, 0.01, 0.08, 0.2, 1.0, 333.0,
    ];
    let angles = [
        -1.5, -0.4, -0.1, -0.01, 0.0, 1e-8, 0.003, 0.05, 0.15, 0.7, 1.5,
    ];
    for mf in surfaces {
        let t = Tyre::on(mf);
        let model = TyreModel::new(t);
        for &k in &slips {
            for a in angles.chunks(4) {
                let mut alpha = [0.0; 4];
                alpha[..a.len()].copy_from_slice(a);
                let (mx, my, psi) = model.friction4(&[k; 4], &alpha);
                for i in 0..4 {
                    let fz = 4000.0;
                    let lib = t.forces(k, alpha[i], fz);
                    let trail = t.pneumatic_trail.trail(psi[i]);
                    let fy = fz * my[i];
                    for (ours, theirs) in
                        [(fz * mx[i], lib.fx), (fy, lib.fy), (-trail * fy, lib.mz)]
                    {
                        assert!(
                            (ours - theirs).abs() <= 1e-11 * fz,
                            "{mf:?} kappa {k} alpha {}: {ours} vs {theirs}",
                            alpha[i]
                        );
                    }
                }
            }
        }
    }
    // another tyre (different curves): the library itself
    let mut t = Tyre::on(DRY);
    t.lateral = MagicFormula::SNOW;
    let (mx, my, _) = TyreModel::new(t).friction4(&[0.05; 4], &[0.02; 4]);
    let (lx, ly, _) = t.friction(0.05, 0.02);
    assert_eq!((mx[0], my[3]), (lx, ly));
}

/// The linear single-track model from the same data: axle cornering stiffness B C D Fz
/// (static axle loads), force points shifted back by the tyre's pneumatic trail t0, roll
/// steer ε times the roll gradient. Returns the understeer gradient in rad/(m/s²).
fn linear_understeer(d: &VehicleData) -> f64 {
    let l = d.lf + d.lr;
    let m = d.mass;
    let t0 = 0.03;
    let cs = DRY.b * DRY.c * DRY.d;
    let c_f = cs * m * 9.81 * d.lr / l;
    let c_r = cs * m * 9.81 * d.lf / l;
    let h_rc = (d.h_rc_f * d.lr + d.h_rc_r * d.lf) / l;
    let hp = d.h_cg - h_rc;
    let roll_gradient = m * hp / (d.k_roll_f + d.k_roll_r - m * 9.81 * hp);
    m / l * ((d.lr + t0) / c_f - (d.lf - t0) / c_r)
        + (d.roll_steer_f + d.roll_steer_r) * roll_gradient
}

#[test]
fn steady_cornering_matches_the_linear_single_track_model() {
    let mut no_roll_steer = VehicleData::BMW_5;
    no_roll_steer.roll_steer_f = 0.0;
    no_roll_steer.roll_steer_r = 0.0;
    for (data, v, steer) in [
        (VehicleData::BMW_5, 15.0, 0.02),
        (no_roll_steer, 15.0, 0.02),
        (VehicleData::AUDI_R8, 15.0, -0.015),
        (VehicleData::BMW_5, 25.0, 0.006),
    ] {
        let sim = steady_corner(data, v, |_| steer, 20.0);
        let u = Inputs {
            steer,
            throttle: 0.0,
            brake: 0.0,
            ..Inputs::default()
        };
        let e = sim.eval(&u);
        let speed = sim.speed();
        let r = sim.state[S_R];
        let l = data.lf + data.lr;
        let k = linear_understeer(&data);
        // δ = L/R + K ay with ay = v r, R = v / r  =>  r = δ v / (L + K v²)
        let r_lin = steer * speed / (l + k * speed * speed);
        assert!(
            (r - r_lin).abs() < 0.03 * r_lin.abs(),
            "v {v} steer {steer}: yaw rate {r} vs linear {r_lin} (K = {k})"
        );
        // and the steer angle the linear model needs for the measured yaw rate
        let steer_lin = l * r / speed + k * speed * r;
        assert!((steer - steer_lin).abs() < 0.03 * steer.abs());
        // settled: ay = v² / R = v r
        assert!(
            (e.ay - speed * r).abs() < 0.03 * e.ay.abs(),
            "{} vs {}",
            e.ay,
            speed * r
        );
        assert!(e.ay.abs() < 0.3 * G, "low lateral acceleration: {}", e.ay);
        assert!(e.dy[S_R].abs() < 1e-4 && e.dy[S_VY].abs() < 1e-3);
        assert!((speed - v).abs() < 0.05);
    }
}

#[test]
fn understeer_grows_with_roll_steer() {
    // the same corner: roll steer needs more steer for the same yaw rate (understeer)
    let mut neutral = VehicleData::BMW_5;
    neutral.roll_steer_f = 0.0;
    neutral.roll_steer_r = 0.0;
    let r_with = steady_corner(VehicleData::BMW_5, 20.0, |_| 0.03, 15.0).state[S_R];
    let r_without = steady_corner(neutral, 20.0, |_| 0.03, 15.0).state[S_R];
    assert!(r_with < r_without, "{r_with} {r_without}");
}

/// Brake fully from `v0` on dry tarmac until stopped and `hold` seconds more.
fn brake_to_stop(data: VehicleData, v0: f64) {
    let car = vehicle(data);
    let mut sim = Simulation::new(car.clone(), car.initial_state(0.0, 0.0, 0.0, v0), RTOL);
    let u = Inputs {
        steer: 0.0,
        throttle: 0.0,
        brake: 1.0,
        ..Inputs::default()
    };
    let h = 1e-3;
    let mut t_stop = None;
    let mut k = 0;
    while k < 20_000 {
        sim.step(u, h).unwrap();
        k += 1;
        for i in 0..4 {
            assert!(
                sim.state[S_OMEGA + i] >= 0.0,
                "wheel {i} at {} s: {}",
                k as f64 * h,
                sim.state[S_OMEGA + i]
            );
        }
        assert!(sim.state[S_VX] >= 0.0);
        let e = sim.eval(&u);
        assert!((sum_fz(&e) - data.mass * G).abs() < 1e-6 * data.mass * G);
        if t_stop.is_none() && sim.speed() == 0.0 {
            t_stop = Some(k as f64 * h);
        }
        if let Some(t) = t_stop {
            if k as f64 * h > t + 5.0 {
                break;
            }
        }
    }
    let t_stop = t_stop.expect("the car stops");
    let distance = sim.state[S_X];
    let a_mean = v0 / t_stop;
    let mu = DRY.d;
    assert!(a_mean <= mu * G, "{a_mean}");
    if v0 > 20.0 {
        // the locked-wheel friction of dry tarmac is 0.91
        assert!(a_mean > 0.85 * G, "{a_mean}");
    }
    eprintln!("{v0} m/s: stop after {t_stop} s, {distance} m, mean deceleration {a_mean}");
    let expected = v0 * v0 / (2.0 * a_mean);
    assert!(
        (distance - expected).abs() < 0.1 * expected,
        "stopping distance {distance} vs v²/(2 a_mean) = {expected}"
    );
    // stopped and stays stopped: 5 s later nothing moves
    assert!(sim.held);
    assert_eq!(sim.speed(), 0.0);
    assert_eq!(sim.state[S_X], distance);
    assert!((0..4).all(|i| sim.state[S_OMEGA + i] == 0.0));
    assert!(sim.state[S_DIST] >= distance);
}

#[test]
fn full_braking_on_dry_tarmac_stops_within_the_friction_limit() {
    brake_to_stop(VehicleData::BMW_5, 30.0);
    brake_to_stop(VehicleData::AUDI_R8, 30.0);
    brake_to_stop(VehicleData::BMW_5, 5.0);
}

#[test]
fn braking_pitches_the_nose_down_and_loads_the_front() {
    let car = vehicle(VehicleData::BMW_5);
    let mut sim = Simulation::new(car.clone(), car.initial_state(0.0, 0.0, 0.0, 30.0), RTOL);
    let u = Inputs {
        steer: 0.0,
        throttle: 0.0,
        brake: 0.6,
        ..Inputs::default()
    };
    for _ in 0..1500 {
        sim.step(u, 1e-3).unwrap();
    }
    let e = sim.eval(&u);
    assert!(e.ax < -3.0);
    assert!(sim.state[S_PITCH] > 0.0);
    let d = VehicleData::BMW_5;
    // settled pitch: the transfer m |ax| h / L plus the pitch angle's gravity moment m g h θ / L
    let transfer = (e.fz[FL] + e.fz[FR]) - d.mass * G * d.lr / d.wheelbase();
    let expected = d.mass * d.h_cg * (-e.ax + G * sim.state[S_PITCH]) / d.wheelbase();
    assert!(
        (transfer - expected).abs() < 0.02 * expected,
        "{transfer} vs {expected}"
    );
}

#[test]
fn lateral_load_transfer_follows_the_roll_model() {
    let d = VehicleData::BMW_5;
    for steer in [0.05, -0.05] {
        // 20 m/s, steer 0.05: ay ≈ 6 m/s² (moderate)
        let sim = steady_corner(d, 20.0, |_| steer, 12.0);
        let u = Inputs {
            steer,
            throttle: 0.0,
            brake: 0.0,
            ..Inputs::default()
        };
        let e = sim.eval(&u);
        let phi = sim.state[S_ROLL];
        assert!(e.ay.abs() > 3.0 && e.ay.abs() < 7.0, "{}", e.ay);
        assert_eq!(phi.signum(), e.ay.signum(), "roll follows ay");
        // outer wheels (right in a left turn) carry more
        let outer_more = |l: usize, r: usize| (e.fz[r] - e.fz[l]) * e.ay.signum() > 0.0;
        assert!(outer_more(FL, FR) && outer_more(RL, RR), "{:?}", e.fz);
        // steady state: Milliken's transfer from the measured ay
        let l = d.lf + d.lr;
        let h_rc = (d.h_rc_f * d.lr + d.h_rc_r * d.lf) / l;
        let hp = d.h_cg - h_rc;
        let k = d.k_roll_f + d.k_roll_r;
        let m = d.mass;
        let phi_ss = m * e.ay * hp / (k - m * 9.81 * hp);
        assert!(
            (phi - phi_ss).abs() < 0.03 * phi_ss.abs(),
            "{phi} vs {phi_ss}"
        );
        let df =
            m * e.ay / d.track_f * (d.lr / l * d.h_rc_f + d.k_roll_f * hp / (k - m * 9.81 * hp));
        let dr =
            m * e.ay / d.track_r * (d.lf / l * d.h_rc_r + d.k_roll_r * hp / (k - m * 9.81 * hp));
        let df_model = 0.5 * (e.fz[FR] - e.fz[FL]);
        let dr_model = 0.5 * (e.fz[RR] - e.fz[RL]);
        assert!(
            (df_model - df).abs() < 0.05 * df.abs(),
            "front {df_model} vs {df}"
        );
        assert!(
            (dr_model - dr).abs() < 0.05 * dr.abs(),
            "rear {dr_model} vs {dr}"
        );
        // the library's own helper agrees
        let (hf, hr) = d.steady_lateral_transfer(e.ay);
        assert!((hf - df).abs() < 1e-9 * df.abs() && (hr - dr).abs() < 1e-9 * dr.abs());
    }
}

/// A tall, narrow, symmetric vehicle (van-like) that lifts its inner wheels below the
/// friction limit of dry tarmac: both axles carry the same share of load and of roll
/// stiffness, so both inner wheels lift at once.
fn high_cog() -> VehicleData {
    VehicleData {
        mass: 2000.0,
        lf: 1.5,
        lr: 1.5,
        track_f: 1.5,
        track_r: 1.5,
        h_cg: 1.0,
        h_rc_f: 0.1,
        h_rc_r: 0.1,
        k_roll_f: 120_000.0,
        k_roll_r: 120_000.0,
        c_roll_f: 8000.0,
        c_roll_r: 8000.0,
        roll_steer_f: 0.0,
        roll_steer_r: 0.0,
        ..VehicleData::BMW_5
    }
}

#[test]
fn inner_wheels_lift_at_the_roll_corrected_static_stability_factor() {
    let d = high_cog();
    // steer ramp at 20 m/s: ay grows by about 0.4 m/s² per second (quasi-static)
    let car = vehicle(d);
    let v = 20.0;
    let mut sim = Simulation::new(car.clone(), car.initial_state(0.0, 0.0, 0.0, v), RTOL);
    let mut ctl = SpeedController::new(v);
    let h = 1e-3;
    // (ay at the first lift, ay when both inner wheels are off)
    let mut lift_ay: (Option<f64>, Option<f64>) = (None, None);
    for k in 0..150_000 {
        let steer = 0.0025 * k as f64 * h;
        let u = ctl.inputs(&sim, steer, h);
        sim.step(u, h).unwrap();
        let e = sim.eval(&u);
        assert!((sum_fz(&e) - d.mass * G).abs() < 1e-6 * d.mass * G);
        if e.lifted > 0 {
            // only inner (left) wheels lift
            assert!(e.fz[FR] > 0.0 && e.fz[RR] > 0.0, "{:?}", e.fz);
            lift_ay.0.get_or_insert(e.ay);
        }
        if e.lifted == 2 {
            assert!(e.fz[FL] == 0.0 && e.fz[RL] == 0.0, "{:?}", e.fz);
            lift_ay.1 = Some(e.ay);
            break;
        }
    }
    let ay = lift_ay.0.expect("an inner wheel lifts");
    let ay2 = lift_ay.1.expect("both inner wheels lift");
    // rigid vehicle: ay/g = t/(2h) (the static stability factor); the body's roll moves the
    // CoG outwards, which acts like a higher CoG: h_eff = h + m g h'² / (Kφ - m g h')
    let (m, g) = (d.mass, 9.81);
    let t = d.track_f;
    let hp = d.h_cg - d.h_rc_f;
    let k = d.k_roll_f + d.k_roll_r;
    let h_eff = d.h_cg + m * g * hp * hp / (k - m * g * hp);
    let expected = g * t / (2.0 * h_eff);
    let ssf = t / (2.0 * d.h_cg);
    assert!(expected < ssf * g);
    for ay in [ay, ay2] {
        assert!(
            (ay - expected).abs() < 0.03 * expected,
            "lift at ay = {ay} (SSF g = {}, roll-corrected {expected})",
            ssf * g
        );
    }
    assert!((d.lift_lateral_acceleration() - expected).abs() < 1e-9 * expected);
}

#[test]
fn starts_from_standstill_and_reaches_a_plausible_speed() {
    for data in [VehicleData::AUDI_R8, VehicleData::BMW_5] {
        let car = vehicle(data);
        let mut sim = Simulation::new(car.clone(), car.initial_state(0.0, 0.0, 0.0, 0.0), RTOL);
        let u = Inputs {
            steer: 0.0,
            throttle: 0.5,
            brake: 0.0,
            ..Inputs::default()
        };
        for _ in 0..5000 {
            sim.step(u, 1e-3).unwrap();
            let e = sim.eval(&u);
            assert!(e.kappa.iter().chain(&e.alpha).all(|s| s.is_finite()));
        }
        let v = sim.speed();
        // 5 s at half throttle: well under the traction limit, more than a crawl
        assert!(v > 10.0 && v < 0.8 * G * 5.0, "{v}");
        assert!(
            sim.state[S_PITCH] < 0.0,
            "squat: nose up under acceleration"
        );
        assert!(!sim.held);
    }
}

#[test]
fn hold_releases_when_the_drive_torque_exceeds_the_brake() {
    let car = vehicle(VehicleData::BMW_5);
    let mut sim = Simulation::new(car.clone(), car.initial_state(0.0, 0.0, 0.0, 0.0), RTOL);
    let mut u = Inputs {
        steer: 0.1,
        throttle: 0.3,
        brake: 0.5,
        ..Inputs::default()
    };
    // rear: 0.5 × 7900 × 0.3 / 2 = 592 N m of brake against 0.3 × 4400 / 2 = 660 N m drive
    sim.step(u, 1e-3).unwrap();
    assert!(!sim.held);
    u.brake = 1.0;
    let mut sim = Simulation::new(car.clone(), car.initial_state(0.0, 0.0, 0.0, 0.0), RTOL);
    for _ in 0..100 {
        sim.step(u, 1e-3).unwrap();
    }
    assert!(sim.held);
    assert_eq!(sim.speed(), 0.0);
    u.brake = 0.0;
    for _ in 0..1000 {
        sim.step(u, 1e-3).unwrap();
    }
    assert!(!sim.held && sim.speed() > 1.0);
}

#[test]
fn slip_denominator_is_smooth_and_positive() {
    assert_eq!(slip_denominator(0.0), V_EPS);
    assert_eq!(slip_denominator(-7.0), 7.0);
    let a = slip_denominator(2.0 * V_EPS - 1e-9);
    assert!((a - 2.0 * V_EPS).abs() < 1e-8);
    // C¹: slope 1 at the joint
    let s = (slip_denominator(2.0 * V_EPS) - slip_denominator(2.0 * V_EPS - 1e-6)) / 1e-6;
    assert!((s - 1.0).abs() < 1e-5);
}

#[test]
fn invalid_data_is_named() {
    type Case = (&'static str, fn(&mut VehicleData));
    let cases: [Case; 8] = [
        ("mass = -1", |d| d.mass = -1.0),
        ("Izz = 0", |d| d.izz = 0.0),
        ("lf = NaN", |d| d.lf = f64::NAN),
        ("h_rc_f = 0.6", |d| d.h_rc_f = 0.6),
        ("brake_front_share = 1.2", |d| d.brake_front_share = 1.2),
        ("k_roll_f = 100", |d| {
            d.k_roll_f = 100.0;
            d.k_roll_r = 100.0
        }),
        ("k_pitch = 10", |d| d.k_pitch = 10.0),
        ("steer_max = 2", |d| d.steer_max = 2.0),
    ];
    for (needle, f) in cases {
        let mut d = VehicleData::BMW_5;
        f(&mut d);
        let e = d.validate().unwrap_err();
        assert!(e.starts_with(needle), "{e}");
    }
    let env = Environment {
        rho_air: -1.0,
        ..Environment::DRY
    };
    assert!(env.validate().unwrap_err().starts_with("rho_air = -1"));
}

#[test]
fn small_angle_sin_cos_equals_libm() {
    for k in -3000..=3000 {
        let x = k as f64 * 5e-5; // to ±0.15: all three branches
        let (s, c) = super::sin_cos_small(x);
        assert!(
            (s - x.sin()).abs() <= 2e-17 + 2.3e-16 * x.abs(),
            "{x}: {s} vs {}",
            x.sin()
        );
        assert!((c - x.cos()).abs() <= 2.3e-16, "{x}: {c} vs {}", x.cos());
    }
}

#[test]
fn a_nan_state_gives_nan_not_a_panic() {
    // the load transfer limits its result by bounds taken from the state: f64::clamp would
    // panic on a NaN bound
    let v = vehicle(VehicleData::BMW_5);
    let mut y = v.initial_state(0.0, 0.0, 0.0, 10.0);
    for k in 0..y.len() {
        let mut bad = y;
        bad[k] = f64::NAN;
        let _ = v.eval(&bad, &Inputs::default());
    }
    y[0] = f64::INFINITY;
    let _ = v.eval(
        &y,
        &Inputs {
            steer: f64::NAN,
            throttle: f64::NAN,
            brake: f64::NAN,
            ..Inputs::default()
        },
    );
}

// ---- the road under the wheels ------------------------------------------------------------

/// Brake with `pedal` from 15 m/s on a straight with the road friction `mu` under the wheels,
/// steer held at 0, to a stop: (stopping distance, yaw rate after 0.3 s, yaw rate at its
/// largest magnitude).
fn brake_on(mu: [f64; 4], pedal: f64) -> (f64, f64, f64) {
    let car = vehicle(VehicleData::BMW_5);
    let mut sim = Simulation::new(car.clone(), car.initial_state(0.0, 0.0, 0.0, 15.0), RTOL);
    let u = Inputs {
        brake: pedal,
        road: RoadContact {
            mu,
            ..RoadContact::FLAT
        },
        ..Inputs::default()
    };
    let (mut r_early, mut r_max) = (0.0, 0.0f64);
    for k in 0..150_000 {
        sim.step(u, 1e-3).unwrap();
        if k == 299 {
            r_early = sim.state[S_R];
        }
        if sim.state[S_R].abs() > r_max.abs() {
            r_max = sim.state[S_R];
        }
        if sim.speed() < 1e-3 {
            break;
        }
    }
    assert!(
        sim.speed() < 1e-3,
        "stopped: {mu:?} v {} r {} t {}",
        sim.speed(),
        sim.state[S_R],
        sim.time
    );
    (sim.state[S_DIST], r_early, r_max)
}

#[test]
fn split_mu_braking_stops_between_dry_and_ice_and_yaws_towards_the_grip() {
    let pedal = 0.5;
    let (dry, r_dry, _) = brake_on([1.0; 4], pedal);
    let (ice, _, _) = brake_on([0.1; 4], pedal);
    // left wheels on ice (mu 0.1 of the dry tarmac's), right wheels on dry tarmac
    let (split, r_split, r_peak) = brake_on([0.1, 1.0, 0.1, 1.0], pedal);
    eprintln!("stopping: dry {dry:.2} m, split {split:.2} m, ice {ice:.2} m; yaw rate {r_split:.4} rad/s at 0.3 s, peak {r_peak:.4}");
    assert!(
        dry < split && split < ice,
        "dry {dry} split {split} ice {ice}"
    );
    // the dry (right) wheels brake harder: the moment -y Fx of the right wheels (y < 0,
    // Fx < 0) is negative, so the car yaws clockwise (to the right, towards the grip)
    assert!(r_split < -1e-3 && r_peak < 0.0, "{r_split} {r_peak}");
    assert_eq!(r_dry, 0.0, "symmetric braking does not yaw");
    // on ice (the dry curve's peak scaled to 0.1) the deceleration is below 0.1 g: the
    // wheels lock and slide on the curve's tail
    assert!(ice > 15.0 * 15.0 / (2.0 * 0.1 * G), "{ice}");
}

#[test]
fn road_friction_scale_scales_the_peak_and_keeps_the_slip_stiffness() {
    let t = Tyre::on(DRY);
    let ice = t.with_friction_scale(0.1);
    // peak factor 0.1 D, initial slope B C D unchanged
    assert!((ice.longitudinal.d - 0.1).abs() < 1e-15);
    assert!((ice.lateral.slope() * ice.lateral.d - DRY.slope() * DRY.d).abs() < 1e-12);
    assert_eq!(t.with_friction_scale(1.0), t);
}

#[test]
fn a_bump_raises_the_wheel_load_by_the_corner_rate_times_its_height() {
    let data = VehicleData::BMW_5;
    let car = vehicle(data);
    let mut sim = Simulation::new(car.clone(), car.initial_state(0.0, 0.0, 0.0, 20.0), RTOL);
    let flat = Inputs {
        steer: 0.02,
        ..Inputs::default()
    };
    for _ in 0..500 {
        sim.step(flat, 1e-3).unwrap();
    }
    // the corner's series rate, written out: k_s k_t / (k_s + k_t)
    let k_front = 24_000.0 * 250_000.0 / (24_000.0 + 250_000.0);
    let k_rear = 30_000.0 * 250_000.0 / (30_000.0 + 250_000.0);
    let base = car.eval(&sim.state, &flat);
    for (wheel, h, k) in [
        (FL, 0.03, k_front),
        (RR, 0.05, k_rear),
        (FR, -0.01, k_front),
    ] {
        let mut zr = [0.0; 4];
        zr[wheel] = h;
        let bump = Inputs {
            road: RoadContact {
                zr,
                ..RoadContact::FLAT
            },
            ..flat
        };
        let e = car.eval(&sim.state, &bump);
        let rise = e.fz[wheel] - base.fz[wheel];
        assert!(
            (rise - k * h).abs() < 1e-9 * k * h.abs(),
            "wheel {wheel}: {rise} vs {}",
            k * h
        );
        for other in (0..4).filter(|&i| i != wheel) {
            assert_eq!(e.fz[other], base.fz[other]);
        }
        // and the tyre forces of that wheel follow its load (the lab tyre: in proportion)
        assert!((e.fy[wheel] / e.fz[wheel] - base.fy[wheel] / base.fz[wheel]).abs() < 1e-12);
    }
    // a dip deeper than the load lifts the wheel
    let mut zr = [0.0; 4];
    zr[FL] = -1.0;
    let dip = Inputs {
        road: RoadContact {
            zr,
            ..RoadContact::FLAT
        },
        ..flat
    };
    assert_eq!(car.eval(&sim.state, &dip).fz[FL], 0.0);
}

#[test]
fn grade_and_bank_add_gravity_to_the_accelerations() {
    let car = vehicle(VehicleData::BMW_5);
    let y = car.initial_state(0.0, 0.0, 0.0, 15.0);
    let level = car.eval(&y, &Inputs::default());
    let sloped = Inputs {
        road: RoadContact {
            grade: 0.05,
            bank: -0.03,
            ..RoadContact::FLAT
        },
        ..Inputs::default()
    };
    let e = car.eval(&y, &sloped);
    assert!((e.ax - (level.ax - G * 0.05f64.sin())).abs() < 1e-12);
    assert!((e.ay - (level.ay + G * 0.03f64.sin())).abs() < 1e-12);
    // roll and pitch follow the tyre forces, which the slope does not change here
    assert_eq!(e.dy[S_ROLLVEL], level.dy[S_ROLLVEL]);
    assert_eq!(e.dy[S_PITCHVEL], level.dy[S_PITCHVEL]);
}

#[test]
fn bad_road_values_are_named() {
    for (road, needle) in [
        (
            RoadContact {
                mu: [1.0, -0.1, 1.0, 1.0],
                ..RoadContact::FLAT
            },
            "mu_fr = -0.1",
        ),
        (
            RoadContact {
                mu: [1.0, 1.0, f64::NAN, 1.0],
                ..RoadContact::FLAT
            },
            "mu_rl = NaN",
        ),
        (
            RoadContact {
                zr: [0.0, 0.0, 0.0, f64::INFINITY],
                ..RoadContact::FLAT
            },
            "zr_rr = inf",
        ),
        (
            RoadContact {
                bank: 1.2,
                ..RoadContact::FLAT
            },
            "bank = 1.2",
        ),
    ] {
        let e = road.validate().unwrap_err();
        assert!(e.starts_with(needle), "{e}");
    }
    assert!(RoadContact::FLAT.validate().is_ok());
}

// ---- wind -------------------------------------------------------------------------------

#[test]
fn wind_acts_through_drag_side_force_and_yaw_moment() {
    let data = VehicleData::BMW_5;
    let car = vehicle(data);
    let (v, yaw) = (20.0, 0.3);
    let y = car.initial_state(0.0, 0.0, yaw, v);
    let calm = car.eval(&y, &Inputs::default());
    let rho = 1.2;
    // a headwind of 10 m/s (blowing towards -heading): drag ½ ρ CdA (v + w)² instead of v²
    let head = Inputs {
        wind: [-10.0 * yaw.cos(), -10.0 * yaw.sin()],
        ..Inputs::default()
    };
    let e = car.eval(&y, &head);
    let extra = 0.5 * rho * data.cda * ((v + 10.0).powi(2) - v * v) / data.mass;
    assert!(
        (calm.ax - e.ax - extra).abs() < 1e-12,
        "{} {}",
        calm.ax - e.ax,
        extra
    );
    assert!((e.ay - calm.ay).abs() < 1e-12 && (e.dy[S_R] - calm.dy[S_R]).abs() < 1e-12);
    // a crosswind of 8 m/s from the car's left (blowing towards its -y): v_r = 8, V² = v² + 64
    let cross = Inputs {
        wind: [8.0 * yaw.sin(), -8.0 * yaw.cos()],
        ..Inputs::default()
    };
    let e = car.eval(&y, &cross);
    let speed = (v * v + 64.0f64).sqrt();
    let side = -0.5 * rho * data.cya * speed * 8.0;
    let moment = -0.5 * rho * data.cnal * speed * 8.0;
    assert!((e.ay - calm.ay - side / data.mass).abs() < 1e-12);
    assert!((e.dy[S_R] - calm.dy[S_R] - moment / data.izz).abs() < 1e-12);
    assert!(
        side < 0.0 && moment < 0.0,
        "pushed to the right, nose turned away from the wind"
    );
    // drag still from the longitudinal relative speed (v: the wind is square to the car)
    assert!((e.ax - calm.ax).abs() < 1e-12);
    // the body rolls with the tyre forces (unchanged at this state)
    assert_eq!(e.dy[S_ROLLVEL], calm.dy[S_ROLLVEL]);
}
