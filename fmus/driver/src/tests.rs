//! The maneuver's execution with the car state written here: steps run in order and end on
//! their conditions, speed steps use the PI controller, pedal steps are open loop, and a
//! finished maneuver holds the car.

use super::*;

const SETTINGS: Settings = Settings {
    pursuit: PurePursuit {
        wheelbase: 2.7,
        lr: 1.4,
        preview_time: 0.5,
        preview_min: 4.0,
        steer_max: 0.6,
    },
    speed: SpeedPi {
        kp: 0.3,
        ki: 0.1,
        deadband: 0.01,
    },
};

fn on_straight(x: f64, v: f64) -> Car {
    Car {
        x,
        y: 0.0,
        yaw: 0.0,
        v,
    }
}

fn start(maneuver: &str, car: &Car) -> Driver {
    let route = Route::straight(1000.0).unwrap();
    Driver::start(route, maneuver::parse(maneuver).unwrap(), car, 0.0)
}

#[test]
fn a_speed_step_drives_towards_its_target_by_pi() {
    let car = on_straight(0.0, 10.0);
    let d = start("v=20", &car);
    let c = d.commands(&SETTINGS, &car, 0.0);
    assert_eq!(c.step, 1);
    assert_eq!(c.v_target, 20.0);
    // u = kp e with no integral yet, saturated at 1
    assert_eq!((c.throttle, c.brake), (1.0, 0.0));
    let c = d.commands(&SETTINGS, &on_straight(0.0, 19.0), 0.0);
    assert!((c.throttle - 0.3).abs() < 1e-15, "{c:?}");
    // on the route, heading along it: no steering, no lateral error
    assert_eq!((c.steer, c.lat_err, c.s), (0.0, 0.0, 0.0));
}

#[test]
fn steps_end_on_their_conditions_and_then_the_car_is_held() {
    let mut d = start("v=5 until s>=10; brake=0.5 for 1 s", &on_straight(0.0, 5.0));
    let h = 0.01;
    let (mut t, mut x) = (0.0, 0.0);
    while x < 10.0 - 1e-9 {
        let c = d.step(&SETTINGS, &on_straight(x + 0.05, 5.0), t, h);
        t += h;
        x += 0.05;
        assert_eq!(c.step, if x >= 10.0 - 1e-9 { 2 } else { 1 }, "t {t} x {x}");
    }
    // the pedal step: open loop, exactly the brake asked for, for 1 s
    let c = d.commands(&SETTINGS, &on_straight(x, 5.0), t);
    assert_eq!((c.throttle, c.brake, c.v_target), (0.0, 0.5, 0.0));
    let t_brake = t;
    while !d.done() {
        d.step(&SETTINGS, &on_straight(x, 2.0), t, h);
        t += h;
    }
    assert!((t - t_brake - 1.0).abs() < 1e-9, "{t} {t_brake}");
    let c = d.commands(&SETTINGS, &on_straight(x, 2.0), t);
    assert_eq!((c.step, c.throttle, c.brake), (0, 0.0, 1.0));
}

#[test]
fn a_step_already_ended_at_the_start_is_passed() {
    let d = start("v=10 until v>=5; brake=1", &on_straight(0.0, 6.0));
    let c = d.commands(&SETTINGS, &on_straight(0.0, 6.0), 0.0);
    assert_eq!((c.step, c.brake), (2, 1.0));
}

#[test]
fn fixed_steering_is_bounded_by_steer_max() {
    let d = start("steer=1 for 2 s", &on_straight(0.0, 0.0));
    let c = d.commands(&SETTINGS, &on_straight(0.0, 0.0), 0.0);
    assert_eq!(c.steer, 0.6);
    // a step without a longitudinal action holds the speed it started with (0 here)
    assert_eq!(c.v_target, 0.0);
}
