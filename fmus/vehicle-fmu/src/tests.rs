//! FMU-level tests through the same C functions an importer calls (`Harness`).

use super::*;
use fmi2_export::ffi::{fmi2FMUstate, Status};
use fmi2_export::testing::{vr, Harness};
use fmi2_export::{Causality, ModelVariables};

const G: f64 = 9.81;

fn set_integer(f: &Harness<Vehicle>, name: &str, v: i32) -> Status {
    let r = vr::<Vehicle>(name);
    // SAFETY: one value reference and one value, both live for the call.
    unsafe { fmi2_export::abi::set_integer::<Vehicle>(f.c, &r, 1, &v) }
}

fn get_integer(f: &Harness<Vehicle>, name: &str) -> i32 {
    let r = vr::<Vehicle>(name);
    let mut v = -1;
    // SAFETY: as above.
    let s = unsafe { fmi2_export::abi::get_integer::<Vehicle>(f.c, &r, 1, &mut v) };
    assert_eq!(s, Status::Ok, "{:?}", f.messages());
    v
}

fn run(f: &Harness<Vehicle>, t0: f64, seconds: f64, h: f64) -> f64 {
    let n = (seconds / h).round() as usize;
    for k in 0..n {
        assert_eq!(
            f.step(t0 + k as f64 * h, h),
            Status::Ok,
            "{:?}",
            f.messages()
        );
    }
    t0 + n as f64 * h
}

const CARMAKER_OUTPUTS: &[&str] = &[
    "Car.x",
    "Car.y",
    "Car.Yaw",
    "Car.v",
    "Car.vx",
    "Car.vy",
    "Car.ax",
    "Car.ay",
    "Car.YawRate",
    "Car.SideSlip",
    "Car.roll",
    "Car.rollvel",
    "Car.pitch",
    "Car.Distance",
    "Car.WheelLift",
    "Car.WheelLiftMax",
];

#[test]
fn the_interface_has_the_carmaker_names() {
    let vars = Vehicle::variables();
    let find = |n: &str| {
        vars.iter()
            .find(|v| v.name == n)
            .unwrap_or_else(|| panic!("no variable {n}"))
    };
    for n in ["steer", "throttle", "brake"] {
        assert_eq!(find(n).causality, Causality::Input);
    }
    let mut outputs: Vec<String> = CARMAKER_OUTPUTS.iter().map(|s| s.to_string()).collect();
    for w in ["fl", "fr", "rl", "rr"] {
        for q in ["Fx", "Fy", "Fz"] {
            outputs.push(format!("Car.{q}{w}"));
        }
    }
    for w in ["FL", "FR", "RL", "RR"] {
        outputs.push(format!("Car.WheelSpd_{w}"));
        outputs.push(format!("Car.LongSlip{w}"));
        outputs.push(format!("Car.SlipAngle{w}"));
        outputs.push(format!("Brake.Trq_{w}_Tot"));
    }
    for n in &outputs {
        assert_eq!(find(n).causality, Causality::Output, "{n}");
    }
    for n in [
        "preset",
        "surface",
        "drive",
        "mass",
        "Ixx",
        "Iyy",
        "Izz",
        "lf",
        "lr",
        "track_f",
        "track_r",
        "h_cg",
        "h_rc_f",
        "h_rc_r",
        "k_roll_f",
        "k_roll_r",
        "c_roll_f",
        "c_roll_r",
        "k_pitch",
        "c_pitch",
        "r_wheel",
        "J_wheel",
        "T_drive_max",
        "P_drive_max",
        "T_brake_max",
        "brake_front_share",
        "CdA",
        "rho_air",
        "f_roll",
        "steer_max",
        "x0",
        "y0",
        "yaw0",
        "v0",
    ] {
        assert_eq!(find(n).causality, Causality::Parameter, "{n}");
    }
    // SI units on the angles and rates
    assert_eq!(find("steer").unit, Some("rad"));
    assert_eq!(find("Car.YawRate").unit, Some("rad/s"));
    assert_eq!(find("Car.ay").unit, Some("m/s2"));
}

#[test]
fn presets_select_their_data_and_custom_uses_the_parameters() {
    let fz_front = |d: &VehicleData| d.mass * G * d.lr / (2.0 * (d.lf + d.lr));
    // default: BMW_5
    let f = Harness::<Vehicle>::new("bmw");
    f.init();
    assert!((f.real("Fz_static_f") - fz_front(&VehicleData::BMW_5)).abs() < 1e-9);
    assert!((f.real("wheelbase") - 2.975).abs() < 1e-12);

    let f = Harness::<Vehicle>::new("r8");
    assert_eq!(
        set_integer(&f, "preset", Preset::Audi_R8 as i32),
        Status::Ok
    );
    // the individual parameters are ignored (but checked) with a built-in preset
    f.set_real("mass", 999.0);
    f.init();
    assert!((f.real("Fz_static_f") - fz_front(&VehicleData::AUDI_R8)).abs() < 1e-9);
    assert!((f.real("wheelbase") - 2.65).abs() < 1e-12);
    assert_eq!(get_integer(&f, "preset"), Preset::Audi_R8 as i32);
    // static loads at rest
    let sum: f64 = ["fl", "fr", "rl", "rr"]
        .iter()
        .map(|w| f.real(&format!("Car.Fz{w}")))
        .sum();
    assert!((sum - 1630.0 * G).abs() < 1e-6);

    let f = Harness::<Vehicle>::new("custom");
    assert_eq!(set_integer(&f, "preset", Preset::Custom as i32), Status::Ok);
    f.set_real("mass", 1000.0);
    f.set_real("lf", 1.0);
    f.set_real("lr", 1.5);
    f.init();
    assert!((f.real("Fz_static_f") - 1000.0 * G * 1.5 / 5.0).abs() < 1e-9);
    assert!((f.real("Fz_static_r") - 1000.0 * G * 1.0 / 5.0).abs() < 1e-9);
}

#[test]
fn physically_invalid_parameters_are_refused_by_name() {
    for (name, value) in [
        ("mass", -1.0),
        ("Izz", 0.0),
        ("track_f", f64::INFINITY),
        ("h_rc_r", 2.0),
        ("brake_front_share", -0.1),
        ("rho_air", -1.0),
        ("J_wheel", 0.0),
        ("k_pitch", 1.0),
    ] {
        // refused with the built-in preset too: a wrong value is a mistake even while unused
        for preset in [Preset::BMW_5, Preset::Custom] {
            let f = Harness::<Vehicle>::new("bad");
            set_integer(&f, "preset", preset as i32);
            let s = f.set_real(name, value);
            if s != Status::Ok {
                // non-finite values are refused by the core at fmi2SetReal already
                assert!(!value.is_finite(), "{name}");
                continue;
            }
            f.setup(None, 0.0);
            f.enter();
            assert_eq!(f.exit(), Status::Error, "{name} = {value}");
            let e = f.last_error();
            assert!(e.contains(&format!("{name} = ")), "{e}");
        }
    }
    // an enumeration value outside the items
    let f = Harness::<Vehicle>::new("bad");
    assert_ne!(set_integer(&f, "surface", 9), Status::Ok);
}

#[test]
fn straight_line_coast_down() {
    let f = Harness::<Vehicle>::new("car");
    f.set_real("v0", 20.0);
    f.set_real("yaw0", std::f64::consts::FRAC_PI_2);
    f.set_real("x0", 5.0);
    f.set_real("y0", -3.0);
    f.init();
    assert_eq!(f.real("Car.v"), 20.0);
    assert!((f.real("Car.WheelSpd_RL") - 20.0 / VehicleData::BMW_5.r_wheel).abs() < 1e-12);
    let t = run(&f, 0.0, 2.0, 1e-3);
    assert!((t - 2.0).abs() < 1e-12);
    // heading north: the car moves along +y only
    let y = f.real("Car.y") + 3.0;
    assert!((f.real("Car.x") - 5.0).abs() < 1e-9);
    assert!(y > 39.0 && y < 40.0, "{y}");
    assert!((f.real("Car.Distance") - y).abs() < 1e-6);
    assert!((f.real("Car.Yaw") - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    assert_eq!(f.real("Car.YawRate"), 0.0);
    // coasting: drag and rolling resistance (the rotating wheels add J/r² to the mass)
    let d = VehicleData::BMW_5;
    let v = f.real("Car.v");
    let expected = (0.5 * 1.2 * d.cda * v * v + d.f_roll * d.mass * G)
        / (d.mass + 4.0 * d.j_wheel / (d.r_wheel * d.r_wheel));
    let ax = f.real("Car.ax");
    assert!(
        (ax + expected).abs() < 0.01 * expected,
        "{ax} vs -{expected}"
    );
    assert!(f.real("Car.pitch") > 0.0, "decelerating: nose down");
    assert_eq!(get_integer(&f, "Car.WheelLift"), 0);
}

#[test]
fn steering_left_turns_left_and_rolls_right_side_down() {
    let f = Harness::<Vehicle>::new("car");
    f.set_real("v0", 20.0);
    f.init();
    f.set_real("steer", 0.03);
    // the steer acts at once on the slip angles (direct feedthrough)
    assert!(f.real("Car.SlipAngleFL") > 0.0);
    assert!(f.real("Car.ay") > 0.0);
    run(&f, 0.0, 3.0, 1e-3);
    assert!(f.real("Car.YawRate") > 0.0);
    assert!(f.real("Car.ay") > 0.0);
    assert!(f.real("Car.roll") > 0.0);
    assert!(f.real("Car.Fzfr") > f.real("Car.Fzfl"));
    assert!(f.real("Car.Fzrr") > f.real("Car.Fzrl"));
    assert!(f.real("Car.Fyfl") > 0.0 && f.real("Car.Fyrr") > 0.0);
    assert!(f.real("Car.y") > 0.0);
    // steer limit
    f.set_real("steer", 5.0);
    let s = f.real("Car.SlipAngleFL");
    f.set_real("steer", VehicleData::BMW_5.steer_max);
    assert_eq!(f.real("Car.SlipAngleFL"), s);
}

#[test]
fn brake_pedal_gives_the_caliper_torques_and_stops_the_car() {
    let f = Harness::<Vehicle>::new("car");
    f.set_real("v0", 15.0);
    f.init();
    f.set_real("brake", 0.5);
    let d = VehicleData::BMW_5;
    let front = 0.5 * d.t_brake_max * d.brake_front_share / 2.0;
    let rear = 0.5 * d.t_brake_max * (1.0 - d.brake_front_share) / 2.0;
    assert!((f.real("Brake.Trq_FL_Tot") - front).abs() < 1e-9);
    assert!((f.real("Brake.Trq_RR_Tot") - rear).abs() < 1e-9);
    f.set_real("brake", 3.0); // clipped to 1
    assert!((f.real("Brake.Trq_FR_Tot") - 2.0 * front).abs() < 1e-9);
    run(&f, 0.0, 4.0, 1e-3);
    assert_eq!(f.real("Car.v"), 0.0);
    for w in ["FL", "FR", "RL", "RR"] {
        assert_eq!(f.real(&format!("Car.WheelSpd_{w}")), 0.0);
    }
    let x = f.real("Car.x");
    assert!(x > 0.9 * 15.0 * 15.0 / (2.0 * G) && x < 1.2 * 15.0 * 15.0 / (2.0 * 0.9 * G));
}

#[test]
fn fmu_state_round_trip_continues_identically() {
    let f = Harness::<Vehicle>::new("car");
    f.set_real("v0", 25.0);
    f.init();
    f.set_real("steer", 0.02);
    f.set_real("throttle", 0.2);
    run(&f, 0.0, 0.5, 1e-3);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: s is a valid out pointer; the state is freed below.
    assert_eq!(
        unsafe { fmi2_export::abi::get_fmu_state::<Vehicle>(f.c, &mut s) },
        Status::Ok
    );
    run(&f, 0.5, 0.5, 1e-3);
    let a = (f.real("Car.x"), f.real("Car.Yaw"), f.real("Car.Fzfr"));
    // SAFETY: s came from get_fmu_state of this instance.
    assert_eq!(
        unsafe { fmi2_export::abi::set_fmu_state::<Vehicle>(f.c, s) },
        Status::Ok
    );
    run(&f, 0.5, 0.5, 1e-3);
    let b = (f.real("Car.x"), f.real("Car.Yaw"), f.real("Car.Fzfr"));
    assert_eq!(a, b);
    // SAFETY: as above; freed once.
    unsafe { fmi2_export::abi::free_fmu_state::<Vehicle>(f.c, &mut s) };
}

/// A Custom vehicle that lifts a wheel well below its sliding limit: a van-like CoG of 1.1 m
/// on narrow 1.45 m tracks, at 20 m/s, initialized.
fn high_cog_van(roll_steer: bool) -> Harness<Vehicle> {
    let f = Harness::<Vehicle>::new("van");
    set_integer(&f, "preset", Preset::Custom as i32);
    f.set_real("h_cg", 1.1);
    f.set_real("track_f", 1.45);
    f.set_real("track_r", 1.45);
    if !roll_steer {
        f.set_real("roll_steer_f", 0.0);
        f.set_real("roll_steer_r", 0.0);
    }
    f.set_real("v0", 20.0);
    f.init();
    f
}

#[test]
fn lift_counter_on_a_high_cog_custom_vehicle() {
    let f = high_cog_van(false);
    assert!(f.real("ay_lift") < f.real("SSF") * G);
    let mut t = 0.0;
    let mut lifted_at = None;
    for k in 0..8000 {
        f.set_real("steer", 0.00003 * k as f64);
        f.set_real("throttle", 0.1 + 0.02 * (20.0 - f.real("Car.v")));
        assert_eq!(f.step(t, 1e-3), Status::Ok);
        t += 1e-3;
        if get_integer(&f, "Car.WheelLift") > 0 {
            lifted_at = Some(f.real("Car.ay"));
            break;
        }
    }
    let ay = lifted_at.expect("a wheel lifts");
    assert!(
        (ay - f.real("ay_lift")).abs() < 0.05 * f.real("ay_lift"),
        "{ay}"
    );
    assert!(get_integer(&f, "Car.WheelLiftMax") >= 1);
    assert!(f.real("Car.Fzfl") == 0.0 || f.real("Car.Fzrl") == 0.0);
}

/// The tyre outputs are computed when read: reading them at every step or only at the end
/// gives the same values (the evaluation at the current state), and the lift maximum still
/// covers every communication point.
#[test]
fn outputs_computed_when_read_equal_outputs_read_every_step() {
    let drive = |read_every_step: bool| {
        let f = high_cog_van(true);
        let mut t = 0.0;
        let mut lift_seen = 0;
        for k in 0..3000 {
            // a steer ramp into lift and back out
            let steer = 0.12 * (std::f64::consts::PI * k as f64 / 3000.0).sin();
            f.set_real("steer", steer);
            f.set_real("throttle", 0.1 + 0.02 * (20.0 - f.real("Car.v")));
            assert_eq!(f.step(t, 1e-3), Status::Ok);
            t += 1e-3;
            if read_every_step {
                lift_seen = lift_seen.max(get_integer(&f, "Car.WheelLift"));
                assert!(f.real("Car.Fzfl") >= 0.0);
            }
        }
        let names = [
            "Car.Fxfl",
            "Car.Fyrr",
            "Car.Fzfr",
            "Car.ay",
            "Car.SlipAngleRL",
        ];
        let values: Vec<u64> = names.iter().map(|n| f.real(n).to_bits()).collect();
        (values, get_integer(&f, "Car.WheelLiftMax"), lift_seen)
    };
    let (every, max_every, seen) = drive(true);
    let (at_end, max_at_end, _) = drive(false);
    assert_eq!(every, at_end);
    assert!(seen >= 1, "the scenario lifts a wheel");
    assert_eq!(max_every, seen);
    assert_eq!(max_at_end, seen);
}

/// Reading the outputs never changes the simulation, also where it decides wheel locks and
/// holds (full braking to a stop and standing).
#[test]
fn reading_outputs_does_not_change_a_braking_run() {
    let drive = |read_every_step: bool| {
        let f = Harness::<Vehicle>::new("car");
        f.set_real("v0", 20.0);
        f.init();
        let mut t = 0.0;
        for k in 0..4000 {
            // a pedal and a steer that change at every step, so the outputs' evaluation
            // (last step's inputs) differs from the step's own
            f.set_real("steer", 0.05 * (k as f64 * 0.37).sin());
            let pedal = 0.6 + 0.4 * (k as f64 * 0.21).sin();
            f.set_real("brake", if k < 200 { 0.0 } else { pedal });
            assert_eq!(f.step(t, 1e-3), Status::Ok);
            t += 1e-3;
            if read_every_step {
                assert!(f.real("Car.Fzfl") > 0.0 && f.real("Car.Fxrr") <= 1e4);
            }
        }
        [
            "Car.x",
            "Car.y",
            "Car.Yaw",
            "Car.v",
            "Car.WheelSpd_FL",
            "Car.pitch",
        ]
        .map(|n| f.real(n).to_bits())
    };
    let (every, never) = (drive(true), drive(false));
    assert_eq!(every, never);
    assert_eq!(f64::from_bits(never[3]), 0.0, "stopped and held");
}

/// A cornering-and-braking run; every output that depends on the tyres, bit for bit.
fn corner_and_brake(setup: impl Fn(&Harness<Vehicle>)) -> Vec<u64> {
    let f = Harness::<Vehicle>::new("car");
    f.set_real("v0", 20.0);
    setup(&f);
    f.init();
    let mut t = 0.0;
    let mut out = Vec::new();
    for k in 0..3000 {
        f.set_real("steer", 0.04 * (k as f64 * 0.004).sin());
        f.set_real("brake", if k < 1500 { 0.0 } else { 0.7 });
        assert_eq!(f.step(t, 1e-3), Status::Ok, "{:?}", f.messages());
        t += 1e-3;
        if k % 100 == 0 {
            for n in [
                "Car.x", "Car.y", "Car.ay", "Car.Fyfl", "Car.Fxrr", "Car.Fzfr",
            ] {
                out.push(f.real(n).to_bits());
            }
        }
    }
    out
}

/// Set a per-axle data set equal to a surface's coefficients (both directions).
fn set_data_set(f: &Harness<Vehicle>, axle: &str, mf: tyre::MagicFormula, t0: f64) {
    for (dir, _) in [("x", ()), ("y", ())] {
        for (n, v) in [("B", mf.b), ("C", mf.c), ("D", mf.d), ("E", mf.e)] {
            assert_eq!(f.set_real(&format!("tyre_{axle}.{n}{dir}"), v), Status::Ok);
        }
    }
    assert_eq!(f.set_real(&format!("tyre_{axle}.t0"), t0), Status::Ok);
}

#[test]
fn a_custom_data_set_equal_to_a_surface_gives_its_results_bit_for_bit() {
    for (surface, mf) in [
        (Surface::DryTarmac, tyre::MagicFormula::DRY_TARMAC),
        (Surface::WetTarmac, tyre::MagicFormula::WET_TARMAC),
        (Surface::Snow, tyre::MagicFormula::SNOW),
    ] {
        let preset = corner_and_brake(|f| {
            set_integer(f, "surface", surface as i32);
        });
        let custom = corner_and_brake(|f| {
            set_integer(f, "surface", Surface::Custom as i32);
            set_data_set(f, "f", mf, 0.03);
            set_data_set(f, "r", mf, 0.03);
            // a load dependence's nominal load changes nothing while the sensitivities are 0
            f.set_real("tyre_r.Fz0", 5500.0);
        });
        assert_eq!(preset, custom, "{surface:?}");
    }
    // the start values are dry tarmac
    let dry = corner_and_brake(|_| {});
    let custom = corner_and_brake(|f| {
        set_integer(f, "surface", Surface::Custom as i32);
    });
    assert_eq!(dry, custom);
    // and a different rear tyre changes the result
    let wet_rear = corner_and_brake(|f| {
        set_integer(f, "surface", Surface::Custom as i32);
        set_data_set(f, "r", tyre::MagicFormula::WET_TARMAC, 0.03);
    });
    assert_ne!(dry, wet_rear);
}

/// CommonRoad's BMW 320i tyre (Fy = mu C_S Fz alpha, C_S = 20.89 /rad, mu = 1.048) as a data
/// set: the calculated understeer gradient is the linear single-track model's with that
/// cornering stiffness, and the steady-state yaw rate follows it.
#[test]
fn a_commonroad_like_data_set_gives_the_asked_cornering_stiffness() {
    let (c_s, mu, cy) = (20.89, 1.048, 1.3);
    let f = Harness::<Vehicle>::new("car");
    set_integer(&f, "surface", Surface::Custom as i32);
    for axle in ["f", "r"] {
        for (n, v) in [("By", c_s / cy), ("Cy", cy), ("Dy", mu), ("Ey", -0.5)] {
            assert_eq!(f.set_real(&format!("tyre_{axle}.{n}"), v), Status::Ok);
        }
    }
    f.set_real("v0", 15.0);
    f.init();
    let d = VehicleData::BMW_5;
    let (l, m) = (d.lf + d.lr, d.mass);
    let c_f = mu * c_s * m * G * d.lr / l;
    let c_r = mu * c_s * m * G * d.lf / l;
    let mh = m * (d.h_cg - (d.h_rc_f * d.lr + d.h_rc_r * d.lf) / l);
    let roll_gradient = mh / (d.k_roll_f + d.k_roll_r - mh * G);
    let k = m / l * ((d.lr + 0.03) / c_f - (d.lf - 0.03) / c_r)
        + (d.roll_steer_f + d.roll_steer_r) * roll_gradient;
    let got = f.real("understeer_per_g");
    assert!(
        (got - k * G).abs() < 1e-12 * (k * G).abs(),
        "{got} vs {}",
        k * G
    );
    // steady state at a small steer, speed held by the throttle: r = steer v / (L + K v²)
    let steer = 0.02;
    f.set_real("steer", steer);
    let mut t = 0.0;
    for _ in 0..15_000 {
        let e = 15.0 - f.real("Car.v");
        f.set_real("throttle", (0.3 * e).clamp(0.0, 1.0));
        assert_eq!(f.step(t, 1e-3), Status::Ok);
        t += 1e-3;
    }
    let (v, r) = (f.real("Car.v"), f.real("Car.YawRate"));
    let r_lin = steer * v / (l + k * v * v);
    assert!((r - r_lin).abs() < 0.03 * r_lin, "{r} vs {r_lin}");
}

#[test]
fn bad_tyre_data_sets_are_refused_by_name() {
    for (name, value, needle) in [
        ("tyre_f.Cy", 1.0, "has no peak"),
        ("tyre_r.Cx", 1.5, "has no peak"), // with E = 0.97 < 1 a peak exists only for C > 1
        ("tyre_r.dDx", 0.2, "must be in [-1, 0]"),
        ("tyre_f.dKy", -1.5, "must be in [-1, 0]"),
        ("tyre_f.Fz0", 0.0, "must be > 0"),
        ("tyre_r.Dy", -1.0, "must be finite and > 0"),
        ("tyre_f.t0", -0.01, "must be finite and >= 0"),
    ] {
        // checked whatever the surface
        for surface in [Surface::DryTarmac, Surface::Custom] {
            let f = Harness::<Vehicle>::new("bad");
            set_integer(&f, "surface", surface as i32);
            if name == "tyre_r.Cx" {
                f.set_real("tyre_r.Ex", 1.0);
            }
            // outside a declared range (the sensitivities' [-1, 0]): refused at fmi2SetReal
            if f.set_real(name, value) != Status::Ok {
                let e = f.last_error();
                assert!(e.contains(name) && e.contains(&format!("{value}")), "{e}");
                continue;
            }
            f.setup(None, 0.0);
            f.enter();
            assert_eq!(f.exit(), Status::Error, "{name} = {value}");
            let e = f.last_error();
            assert!(e.contains(&format!("{name} = {value}")), "{e}");
            assert!(e.contains(needle), "{e}");
        }
    }
}

/// A load-dependent data set: the loads still sum to the weight, and each wheel's forces are
/// the tyre library's at that wheel's slips and load (the load dependence applied at the
/// load the vehicle reports).
#[test]
fn a_load_dependent_data_set_keeps_the_weight_and_uses_the_wheel_loads() {
    let f = Harness::<Vehicle>::new("car");
    set_integer(&f, "surface", Surface::Custom as i32);
    let (d_dy, d_ky, d_dx) = (-0.3, -0.2, -0.1);
    for axle in ["f", "r"] {
        f.set_real(&format!("tyre_{axle}.dDy"), d_dy);
        f.set_real(&format!("tyre_{axle}.dKy"), d_ky);
        f.set_real(&format!("tyre_{axle}.dDx"), d_dx);
    }
    f.set_real("tyre_r.Fz0", 3000.0);
    f.set_real("v0", 20.0);
    f.init();
    f.set_real("steer", 0.06);
    f.set_real("brake", 0.2);
    run(&f, 0.0, 1.5, 1e-3);
    let mut tyre = tyre::Tyre::on(tyre::MagicFormula::DRY_TARMAC);
    tyre.load.d_dy = d_dy;
    tyre.load.d_ky = d_ky;
    tyre.load.d_dx = d_dx;
    let mut sum = 0.0;
    for (w, fz0) in [
        ("fl", 4000.0),
        ("fr", 4000.0),
        ("rl", 3000.0),
        ("rr", 3000.0),
    ] {
        let fz = f.real(&format!("Car.Fz{w}"));
        sum += fz;
        let up = w.to_uppercase();
        let kappa = f.real(&format!("Car.LongSlip{up}"));
        let alpha = f.real(&format!("Car.SlipAngle{up}"));
        tyre.load.fz0 = fz0;
        let lib = tyre.forces(kappa, alpha, fz);
        let (fx, fy) = (f.real(&format!("Car.Fx{w}")), f.real(&format!("Car.Fy{w}")));
        assert!(
            (fx - lib.fx).abs() <= 1e-9 * fz && (fy - lib.fy).abs() <= 1e-9 * fz,
            "{w}"
        );
        // and it differs from the load-independent tyre at that load
        let plain = tyre::Tyre::on(tyre::MagicFormula::DRY_TARMAC).forces(kappa, alpha, fz);
        assert!((plain.fy - fy).abs() > 1.0, "{w}: {fy} {}", plain.fy);
    }
    assert!((sum - VehicleData::BMW_5.mass * G).abs() < 1e-6, "{sum}");
}

#[test]
fn air_density_from_temperature_and_pressure() {
    let f = Harness::<Vehicle>::new("car");
    f.init();
    assert_eq!(f.real("rho_air_used"), 1.2);
    let f = Harness::<Vehicle>::new("car");
    let r = vr::<Vehicle>("air_from_state");
    let on = 1;
    // SAFETY: one value reference and one value, both live for the call.
    unsafe { fmi2_export::abi::set_boolean::<Vehicle>(f.c, &r, 1, &on) };
    f.set_real("T_air", 273.15 - 10.0);
    f.set_real("p_air", 95_000.0);
    f.init();
    // ideal gas, dry air: p / (R T), R = 287.05 J/(kg K)
    let rho = 95_000.0 / (287.05 * 263.15);
    assert!(
        (f.real("rho_air_used") - rho).abs() < 1e-12,
        "{}",
        f.real("rho_air_used")
    );
    let f = Harness::<Vehicle>::new("bad");
    f.set_real("T_air", -5.0);
    f.setup(None, 0.0);
    f.enter();
    assert_eq!(f.exit(), Status::Error);
    assert!(
        f.last_error().contains("T_air = -5 K"),
        "{}",
        f.last_error()
    );
}

#[test]
fn bad_road_and_wind_inputs_are_refused_at_the_step_by_name() {
    for (name, value) in [("mu_rl", -0.5), ("bank", 1.5), ("wind_speed", -3.0)] {
        let f = Harness::<Vehicle>::new("car");
        f.set_real("v0", 10.0);
        f.init();
        assert_eq!(f.step(0.0, 1e-3), Status::Ok);
        // below a declared minimum (mu_*, wind_speed) fmi2SetReal refuses it, else the step
        if f.set_real(name, value) == Status::Ok {
            assert_eq!(f.step(1e-3, 1e-3), Status::Error, "{name}");
            assert!(f.last_error().contains(&format!("{name} = {value}")));
        }
        let e = f.last_error();
        assert!(e.contains(name) && e.contains(&format!("{value}")), "{e}");
    }
}
