//! Cost of the model: `cargo run --release -p vehicle --example bench [eval|cruise|brake]`.
//!
//! `eval`: one evaluation of the derivatives; `cruise`: 60 s at 30 m/s in 1 ms steps with a
//! slowly varying steer (`CONST=1`: constant inputs); `brake`: full braking from 30 m/s to a
//! stop and standing. `STEPS=n` changes the number of 1 ms steps.
use std::time::Instant;
use vehicle::*;

fn main() {
    let which = std::env::args().nth(1).unwrap_or_default();
    let v = Vehicle::new(VehicleData::BMW_5, Environment::DRY).unwrap();
    if which.is_empty() || which == "eval" {
        let mut y = v.initial_state(0.0, 0.0, 0.0, 30.0);
        let p = v.prepare(&Inputs {
            steer: 0.02,
            throttle: 0.1,
            brake: 0.0,
            ..Inputs::default()
        });
        let n = 5_000_000;
        let t = Instant::now();
        let mut acc = 0.0;
        for k in 0..n {
            y[S_VY] = (k % 7) as f64 * 1e-3;
            acc += v.eval_prepared(std::hint::black_box(&y), &p).dy[S_R];
        }
        println!(
            "eval: {:.1} ns ({acc})",
            t.elapsed().as_nanos() as f64 / n as f64
        );
    }
    let constant = std::env::var_os("CONST").is_some();
    for (name, brake, v0) in [("cruise", 0.0, 30.0), ("brake", 1.0, 30.0)] {
        if !(which.is_empty() || which == name) {
            continue;
        }
        let mut sim = Simulation::new(v.clone(), v.initial_state(0.0, 0.0, 0.0, v0), RTOL);
        let t = Instant::now();
        let mut evals = 0;
        let steps: usize = std::env::var("STEPS")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(60_000);
        for k in 0..steps {
            let steer = if constant {
                0.0
            } else {
                0.01 * (k as f64 * 1e-3).sin()
            };
            let s = sim
                .step(
                    Inputs {
                        steer,
                        throttle: 0.0,
                        brake,
                        ..Inputs::default()
                    },
                    1e-3,
                )
                .unwrap();
            evals += s.evaluations;
        }
        let dt = t.elapsed().as_secs_f64();
        println!(
            "{name}: {steps} steps in {:.3} s: RTF {:.0}, {:.2} evaluations/step, {:.0} ns/step",
            dt,
            60.0 / dt,
            evals as f64 / steps as f64,
            dt * 1e9 / steps as f64
        );
    }
}
