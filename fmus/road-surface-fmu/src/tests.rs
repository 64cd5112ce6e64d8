//! The RoadSurface FMU through its C functions (fmi2_export's Harness).

use super::*;
use fmi2_export::ffi::Status;
use fmi2_export::testing::{vr, Harness};

fn set_integer(f: &Harness<RoadSurface>, name: &str, v: i32) -> Status {
    let r = vr::<RoadSurface>(name);
    // SAFETY: one value reference and one value, both live for the call.
    unsafe { fmi2_export::abi::set_integer::<RoadSurface>(f.c, &r, 1, &v) }
}

fn set_string(f: &Harness<RoadSurface>, name: &str, v: &str) -> Status {
    let r = vr::<RoadSurface>(name);
    let c = std::ffi::CString::new(v).unwrap();
    let p = c.as_ptr();
    // SAFETY: one value reference and one NUL-terminated string, both live for the call.
    unsafe { fmi2_export::abi::set_string::<RoadSurface>(f.c, &r, 1, &p) }
}

fn pose(f: &Harness<RoadSurface>, x: f64, y: f64, yaw: f64) {
    f.set_real("Car.x", x);
    f.set_real("Car.y", y);
    f.set_real("Car.Yaw", yaw);
}

const WHEELS: [&str; 4] = ["fl", "fr", "rl", "rr"];

fn mu(f: &Harness<RoadSurface>) -> [f64; 4] {
    WHEELS.map(|w| f.real(&format!("mu_{w}")))
}

fn zr(f: &Harness<RoadSurface>) -> [f64; 4] {
    WHEELS.map(|w| f.real(&format!("zr_{w}")))
}

#[test]
fn defaults_are_the_vehicles_input_start_values() {
    let f = Harness::<RoadSurface>::new("road");
    f.init();
    for (x, y, yaw) in [(0.0, 0.0, 0.0), (150.0, 3.0, 0.4), (-20.0, 80.0, 2.0)] {
        pose(&f, x, y, yaw);
        assert_eq!(mu(&f), [1.0; 4]);
        assert_eq!(zr(&f), [0.0; 4]);
        assert_eq!((f.real("grade"), f.real("bank")), (0.0, 0.0));
    }
}

#[test]
fn split_mu_puts_the_left_wheels_on_ice() {
    let f = Harness::<RoadSurface>::new("road");
    set_integer(&f, "track", Track::Straight as i32);
    f.set_real("straight_length", 400.0);
    assert_eq!(
        set_string(&f, "patches", "ice left 50..300; wet 350..360"),
        Status::Ok
    );
    f.init();
    pose(&f, 100.0, 0.0, 0.0);
    assert_eq!(mu(&f), [0.1, 1.0, 0.1, 1.0]);
    // the car moved over to the left: all four wheels on the left half
    pose(&f, 100.0, 1.0, 0.0);
    assert_eq!(mu(&f), [0.1; 4]);
    // front wheels on the wet patch, rear ones not yet (lf = lr = 1.4875)
    pose(&f, 349.0, 0.0, 0.0);
    assert_eq!(mu(&f), [0.82, 0.82, 1.0, 1.0]);
    assert!((f.real("Road.s") - 349.0).abs() < 1e-12);
}

#[test]
fn a_bump_lies_under_the_wheels_that_reach_it() {
    let f = Harness::<RoadSurface>::new("road");
    set_integer(&f, "track", Track::Straight as i32);
    f.set_real("straight_length", 400.0);
    set_string(&f, "bumps", "h=0.05 s=200 l=0.6 right");
    f.init();
    // the front right wheel at the bump's middle (x + lf = 200.3)
    pose(&f, 200.3 - 1.4875, 0.0, 0.0);
    let z = zr(&f);
    assert!((z[1] - 0.05).abs() < 1e-12, "{z:?}");
    assert_eq!([z[0], z[2], z[3]], [0.0; 3]);
    // a quarter in: h (1 - cos(pi/2))/2 = h/2
    pose(&f, 200.15 - 1.4875, 0.0, 0.0);
    assert!((zr(&f)[1] - 0.025).abs() < 1e-12);
}

#[test]
fn ramps_and_crossfall_turn_with_the_heading() {
    let f = Harness::<RoadSurface>::new("road");
    f.set_real("radius", 100.0);
    set_string(&f, "ramps", "g=0.04 s=0 l=100");
    f.set_real("crossfall", 0.03);
    f.init();
    pose(&f, 50.0, 0.0, 0.0);
    assert!((f.real("grade") - 0.04).abs() < 1e-12 && (f.real("bank") - 0.03).abs() < 1e-12);
    // heading 0.1 rad left of the route: tan(grade) = tan G cos 0.1 + tan c sin 0.1
    pose(&f, 50.0, 0.0, 0.1);
    let (g, c) = (0.04f64.tan(), 0.03f64.tan());
    let grade = (g * 0.1f64.cos() + c * 0.1f64.sin()).atan();
    let bank = (c * 0.1f64.cos() - g * 0.1f64.sin()).atan();
    assert!((f.real("grade") - grade).abs() < 1e-12);
    assert!((f.real("bank") - bank).abs() < 1e-12);
    // past the ramp: only the crossfall
    pose(&f, 150.0, 0.0, 0.0);
    assert!(f.real("grade").abs() < 1e-15 && (f.real("bank") - 0.03).abs() < 1e-12);
}

#[test]
fn bad_parameters_are_refused_by_name() {
    for (name, value, needle) in [
        (
            "patches",
            "ice 300..200",
            "patches: item 1 \"ice 300..200\" is invalid: the patch has a negative length",
        ),
        (
            "patches",
            "mu=-1 0..10",
            "the friction scale mu = -1 must be >= 0",
        ),
        ("patches", "mu=inf 0..10", "mu = inf must be finite"),
        ("bumps", "h=0.1 s=5 l=0", "bumps: item 1"),
        (
            "ramps",
            "g=0.1 s=5",
            "ramps: item 1 \"g=0.1 s=5\" is invalid: l= is missing",
        ),
    ] {
        let f = Harness::<RoadSurface>::new("bad");
        assert_eq!(set_string(&f, name, value), Status::Ok);
        f.setup(None, 0.0);
        f.enter();
        assert_eq!(f.exit(), Status::Error, "{name} = {value}");
        let e = f.last_error();
        assert!(e.contains(needle), "{e}");
    }
    let f = Harness::<RoadSurface>::new("bad");
    f.set_real("crossfall", 0.7);
    f.setup(None, 0.0);
    f.enter();
    assert_eq!(f.exit(), Status::Error);
    assert!(f.last_error().contains("crossfall = 0.7 rad is invalid"));
}
