//! Cost of a Driver step through its C functions, as a master makes it at 1 kHz:
//! `cargo run --release -p driver-fmu --example step_cost`. The car is placed exactly on the
//! oval of experiment 7 at 25 m/s; one step is fmi2SetReal (pose, speed), fmi2DoStep and
//! fmi2GetReal (steer, throttle, brake).
use driver_fmu::Driver;
use fmi2_export::testing::{vr, Harness};
use std::time::Instant;

fn main() {
    let f = Harness::<Driver>::new("driver");
    let track = vr::<Driver>("track");
    // SAFETY: one value reference and one value. (Oval is the enumeration's first item.)
    unsafe { fmi2_export::abi::set_integer::<Driver>(f.c, &track, 1, &1) };
    f.set_real("straight_length", 300.0);
    f.set_real("radius", 100.0);
    f.init();
    let route = track::Route::oval(300.0, 100.0).unwrap();
    let inputs = ["Car.x", "Car.y", "Car.Yaw", "Car.v"].map(vr::<Driver>);
    let outputs = ["steer", "throttle", "brake"].map(vr::<Driver>);
    let (h, v) = (1e-3, 25.0);
    let steps = 38_464;
    let mut out = [0.0; 3];
    let mut acc = 0.0;
    let t0 = Instant::now();
    for k in 0..steps {
        let p = route.point(v * k as f64 * h);
        let values = [p.x, p.y, p.heading, v];
        // SAFETY: the arrays hold as many values as value references, and live for the calls.
        unsafe {
            fmi2_export::abi::set_real::<Driver>(f.c, inputs.as_ptr(), 4, values.as_ptr());
            fmi2_export::abi::do_step::<Driver>(f.c, k as f64 * h, h, 1);
            fmi2_export::abi::get_real::<Driver>(f.c, outputs.as_ptr(), 3, out.as_mut_ptr());
        }
        acc += out[0];
    }
    let dt = t0.elapsed().as_secs_f64();
    println!(
        "driver: {steps} steps in {:.1} ms, {:.0} ns/step (incl. placing the car: one route point) ({acc:.3})",
        dt * 1e3,
        dt * 1e9 / steps as f64
    );
}
