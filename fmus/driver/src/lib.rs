//! The driver of lab experiments 6-9, CarMaker's IPG Driver in small: it follows a test track
//! (the `track` crate's routes) by pure pursuit and drives a maneuver of mini-maneuver steps
//! ([`maneuver`]: the grammar) with a PI speed controller on the pedals ([`control`]).
//! [`Driver`] executes a maneuver: which step is running, when it ends, and the steering
//! and pedal commands for the car's current pose and speed.
//!
//! No dynamics besides the PI integrator: [`Driver::step`] integrates the speed error over
//! the step with the car's state held, advances the maneuver, and the commands are the
//! control laws evaluated at the car's state (direct feedthrough).

pub mod control;
pub mod maneuver;

use checks::clip;
use control::{pedals, PurePursuit, SpeedPi};
use maneuver::{End, Lateral, Longitudinal, Quantity, Step};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use track::Route;

/// What the driver sees of the car: CoG position, yaw and speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Car {
    pub x: f64,
    pub y: f64,
    pub yaw: f64,
    pub v: f64,
}

/// The driver's control settings (tunable: passed to every call).
#[derive(Debug, Clone, Copy)]
pub struct Settings {
    /// Steering; its `steer_max` also bounds fixed and sine steering.
    pub pursuit: PurePursuit,
    /// Speed control; its `deadband` splits the output into the pedals.
    pub speed: SpeedPi,
}

/// The driver's commands and what it reports about the maneuver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Commands {
    /// Road-wheel angle (rad, positive left).
    pub steer: f64,
    pub throttle: f64,
    pub brake: f64,
    /// Number of the current step from 1; 0 when the maneuver is done.
    pub step: i32,
    /// Arc length of the CoG's projection onto the route (m).
    pub s: f64,
    /// Lateral deviation of the CoG from the route, positive left (m).
    pub lat_err: f64,
    /// Target speed of the current step; 0 in pedal steps and when done (m/s).
    pub v_target: f64,
}

/// The driver's state between steps.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
struct State {
    /// Index of the current step; `steps.len()` when done.
    step: usize,
    t_entry: f64,
    s_entry: f64,
    /// Car speed at the step's start.
    v_entry: f64,
    /// Target speed a step without a longitudinal action holds.
    hold_target: f64,
    /// Integral of the speed error (PI state).
    integral: f64,
    /// Last projected arc length (the hint of the next projection).
    s: f64,
    /// Last communication step size.
    h: f64,
}

/// A maneuver being driven on a route.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Driver {
    route: Route,
    steps: Vec<Step>,
    state: State,
}

/// The time-like tolerance of end conditions: a condition met within it counts as met, so
/// `for 2 s` on a 1e-3 grid ends at exactly t_entry + 2.
fn slack(x: f64) -> f64 {
    1e-9 * x.abs().max(1.0)
}

impl Driver {
    /// Start the maneuver at `t` with the car at `car`: step 1 starts now (holding the
    /// current speed if it has no longitudinal action), and any step whose end condition
    /// already holds is passed.
    pub fn start(route: Route, steps: Vec<Step>, car: &Car, t: f64) -> Driver {
        let s = route.project_global(car.x, car.y).point.s;
        let mut d = Driver {
            route,
            state: State {
                s,
                h: 0.01,
                ..State::default()
            },
            steps,
        };
        d.state.step = d.steps.len();
        d.enter(0, car, t, s);
        d.state.hold_target = car.v.max(0.0);
        d.advance(car, t, s);
        d
    }

    pub fn route(&self) -> &Route {
        &self.route
    }

    pub fn steps(&self) -> &[Step] {
        &self.steps
    }

    /// Whether every step has ended.
    pub fn done(&self) -> bool {
        self.current().is_none()
    }

    /// The commands at `t` for the car at `car`.
    pub fn commands(&self, settings: &Settings, car: &Car, t: f64) -> Commands {
        self.commands_at(settings, car, t, self.project(car))
    }

    /// Advance from `time` to `time + step` with the car's state held (the PI integral and
    /// the maneuver's progress), and return the commands at the end of the step.
    pub fn step(&mut self, settings: &Settings, car: &Car, time: f64, step: f64) -> Commands {
        if let Some(target) = self.target(time) {
            self.state.integral =
                settings
                    .speed
                    .integrate(target - car.v, self.state.integral, step);
        }
        let t = time + step;
        self.state.h = step;
        let p = self.project(car);
        let s = p.point.s;
        self.state.s = s;
        self.advance(car, t, s);
        self.commands_at(settings, car, t, p)
    }

    fn current(&self) -> Option<&Step> {
        self.steps.get(self.state.step)
    }

    /// The target speed of the current step at `t` (None in pedal steps and when done).
    fn target(&self, t: f64) -> Option<f64> {
        let st = &self.state;
        match self.current()?.longitudinal {
            Longitudinal::Speed(v) => Some(v),
            Longitudinal::SpeedRamp(a) => Some((st.v_entry + a * (t - st.t_entry)).max(0.0)),
            Longitudinal::Hold => Some(st.hold_target),
            Longitudinal::Throttle(_) | Longitudinal::Brake(_) => None,
        }
    }

    fn window(&self, car: &Car) -> f64 {
        5.0 + 3.0 * car.v.abs() * self.state.h
    }

    fn project(&self, car: &Car) -> track::Projection {
        self.route
            .project(car.x, car.y, self.state.s, self.window(car))
    }

    fn ended(&self, step: &Step, car: &Car, t: f64, s: f64) -> bool {
        let st = &self.state;
        match step.end {
            End::Never => false,
            End::Duration(d) => t - st.t_entry >= d - slack(d),
            End::Distance(d) => s - st.s_entry >= d - slack(d),
            End::Until {
                quantity,
                at_least,
                value,
            } => {
                let q = match quantity {
                    Quantity::Time => t,
                    Quantity::Distance => s,
                    Quantity::Speed => car.v,
                };
                if at_least {
                    q >= value - slack(value)
                } else {
                    q <= value + slack(value)
                }
            }
        }
    }

    /// Start the step `index` at (t, s).
    fn enter(&mut self, index: usize, car: &Car, t: f64, s: f64) {
        let hold = self.target(t).unwrap_or(car.v.max(0.0));
        let was_pedal = self.state.step < self.steps.len() && self.target(t).is_none();
        let st = &mut self.state;
        st.step = index;
        st.t_entry = t;
        st.s_entry = s;
        st.v_entry = car.v.max(0.0);
        st.hold_target = hold;
        if was_pedal {
            st.integral = 0.0;
        }
    }

    /// Move on while the current step's end condition holds.
    fn advance(&mut self, car: &Car, t: f64, s: f64) {
        while let Some(step) = self.current().copied() {
            if !self.ended(&step, car, t, s) {
                break;
            }
            let next = self.state.step + 1;
            self.enter(next, car, t, s);
        }
    }

    /// The commands at `t` for the CoG's projection `p`.
    fn commands_at(
        &self,
        settings: &Settings,
        car: &Car,
        t: f64,
        p: track::Projection,
    ) -> Commands {
        let follow = settings
            .pursuit
            .steer(&self.route, p.point.s, car.x, car.y, car.yaw, car.v);
        let Some(step) = self.current().copied() else {
            // done (and still simulating): stop and hold the car
            return Commands {
                steer: follow,
                throttle: 0.0,
                brake: 1.0,
                step: 0,
                s: p.point.s,
                lat_err: p.lateral,
                v_target: 0.0,
            };
        };
        let smax = settings.pursuit.steer_max;
        let steer = match step.lateral {
            Lateral::Follow => follow,
            Lateral::Fixed(d) => clip(d, -smax, smax),
            Lateral::Sine {
                amplitude,
                frequency,
            } => clip(
                amplitude * (2.0 * PI * frequency * (t - self.state.t_entry)).sin(),
                -smax,
                smax,
            ),
        };
        let (throttle, brake) = match step.longitudinal {
            Longitudinal::Throttle(x) => (x, 0.0),
            Longitudinal::Brake(x) => (0.0, x),
            _ => {
                let target = self.target(t).expect("a speed step");
                let u = settings.speed.output(target - car.v, self.state.integral);
                pedals(u, settings.speed.deadband)
            }
        };
        Commands {
            steer,
            throttle,
            brake,
            step: self.state.step as i32 + 1,
            s: p.point.s,
            lat_err: p.lateral,
            v_target: self.target(t).unwrap_or(0.0),
        }
    }
}

#[cfg(test)]
mod tests;
