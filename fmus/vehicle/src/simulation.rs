//! Integration over a communication step: Kutta's third-order method, static friction
//! (wheel lock and hold), outputs evaluated on demand.

use super::dynamics::sat;
use super::*;
use serde::{Deserialize, Serialize};

/// A vehicle with its state and integrator: the thing an FMU or a test steps.
///
/// Static friction is handled at the start of each step (a communication point):
/// * wheel lock: a wheel turning slower than [`OMEGA_BRAKE`] whose caliper torque can hold
///   the torque the tyre, the drive and the rolling resistance put on it is locked (ω = 0
///   exactly, ω' = 0) and stays so until that torque exceeds the caliper torque;
/// * hold: a car [at rest](Vehicle::at_rest) whose [brakes hold](Vehicle::brakes_hold) is
///   clamped to rest — velocities and wheel speeds exactly 0 — and stays so, only its body
///   rolling and pitching, until a drive torque exceeds the brake torque on some wheel.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Simulation {
    pub vehicle: Vehicle,
    pub state: [f64; N],
    pub time: f64,
    pub solver: ode::Kutta3,
    /// standing still, held by static friction
    pub held: bool,
    /// wheels locked by their brakes
    pub locked: [bool; 4],
    /// the largest number of lifted wheels at the start of a step so far (with the step's
    /// inputs; the outputs' evaluations do not count, so reading them changes nothing)
    #[serde(default)]
    pub lifted_max: u32,
    /// the evaluation at the current state (made for the static-friction decisions or for
    /// the outputs)
    #[serde(skip)]
    last: Option<Cache>,
}

/// An evaluation at [`Simulation::state`], with the prepared inputs it was made with and,
/// when known, the raw inputs they were prepared from.
#[derive(Debug, Clone, Copy)]
struct Cache {
    prepared: Prepared,
    eval: Eval,
    inputs: Option<Inputs>,
}

/// Default relative tolerance of the integrator.
pub const RTOL: f64 = 1e-6;
/// Absolute tolerance (states in m, m/s, rad, rad/s).
pub const ATOL: f64 = 1e-6;

impl Simulation {
    pub fn new(vehicle: Vehicle, state: [f64; N], rtol: f64) -> Simulation {
        Simulation {
            vehicle,
            state,
            time: 0.0,
            solver: ode::Kutta3::new(rtol, ATOL),
            held: false,
            locked: [false; 4],
            lifted_max: 0,
            last: None,
        }
    }

    /// Make sure the cache holds the evaluation at the current state with `p` (prepared
    /// from `inputs`).
    fn fill_cache(&mut self, p: &Prepared, inputs: Inputs) {
        match &mut self.last {
            Some(c) if c.prepared == *p => c.inputs = Some(inputs),
            _ => {
                let c = self.last.insert(Cache {
                    prepared: *p,
                    eval: Eval::default(),
                    inputs: Some(inputs),
                });
                self.vehicle.eval_into(&self.state, p, &mut c.eval);
            }
        }
    }

    /// The prepared inputs with the static-friction modes decided (and the state clamped on
    /// entering them).
    fn prepare(&mut self, inputs: &Inputs) -> Prepared {
        let car = &self.vehicle;
        let mut p = car.prepare(inputs).with_yaw_reference(self.state[S_YAW]);
        let hold = car.brakes_hold(&p);
        if self.held && !hold {
            self.held = false;
            self.solver.reset();
        } else if !self.held && hold && car.at_rest(&self.state) {
            self.held = true;
            self.locked = [false; 4];
            for i in [
                S_VX,
                S_VY,
                S_R,
                S_OMEGA,
                S_OMEGA + 1,
                S_OMEGA + 2,
                S_OMEGA + 3,
            ] {
                self.state[i] = 0.0;
            }
            self.last = None;
            self.solver.reset();
        }
        p.held = self.held;
        if !self.held {
            // wheel locks, from the tyre forces at this state with the new inputs: always
            // the same evaluation, whether or not the outputs (with the last step's inputs)
            // were read, so results never depend on what an importer reads. It is also the
            // integrator's first stage when no lock changes.
            let mut q = p;
            q.locked = self.locked;
            let e = match &self.last {
                Some(c) if c.prepared == q => &c.eval,
                _ => {
                    // evaluated in place: the cache is several hundred bytes
                    let c = self.last.insert(Cache {
                        prepared: q,
                        eval: Eval::default(),
                        inputs: None,
                    });
                    car.eval_into(&self.state, &q, &mut c.eval);
                    self.lifted_max = self.lifted_max.max(c.eval.lifted);
                    &c.eval
                }
            };
            let drive = car.drive_torques(&self.state, &p);
            let d = &car.data;
            let mut changed = false;
            for (i, drive_i) in drive.into_iter().enumerate() {
                let w = self.state[S_OMEGA + i];
                let spin = w * d.r_wheel / V_ROLL;
                let react =
                    drive_i - d.r_wheel * e.fx[i] - d.f_roll * d.r_wheel * e.fz[i] * sat(spin);
                let holds = react.abs() <= p.brake_torque[i] && p.brake_torque[i] > 0.0;
                if self.locked[i] && !holds {
                    self.locked[i] = false;
                    changed = true;
                } else if !self.locked[i] && holds && w.abs() < OMEGA_BRAKE {
                    self.locked[i] = true;
                    self.state[S_OMEGA + i] = 0.0;
                    changed = true;
                }
            }
            if changed {
                self.solver.reset();
            }
        }
        p.locked = self.locked;
        p
    }

    /// Advance by `h` with the inputs held.
    pub fn step(&mut self, inputs: Inputs, h: f64) -> Result<ode::StepStats, ode::OdeError> {
        let prepared = self.prepare(&inputs);
        let mut sys = VehicleOde::new(&self.vehicle, prepared);
        if let Some(c) = &self.last {
            if c.prepared == prepared {
                sys.seed = Some((self.state, c.eval.dy));
            }
        }
        let t0 = self.time;
        let result = self.solver.integrate(&sys, t0, t0 + h, &mut self.state);
        // the outputs' evaluation at the new state is made when they are read
        self.last = None;
        let stats = result?;
        self.time = t0 + h;
        Ok(stats)
    }

    /// The prepared inputs an evaluation at the current state uses (the static-friction
    /// modes as they stand).
    fn prepare_current(&self, inputs: &Inputs) -> Prepared {
        let mut p = self.vehicle.prepare(inputs);
        p.held = self.held && self.vehicle.brakes_hold(&p);
        p.locked = self.locked;
        p
    }

    /// Everything at the current state with `inputs` (the static-friction modes as they stand).
    pub fn eval(&self, inputs: &Inputs) -> Eval {
        if let Some(c) = &self.last {
            if c.inputs.as_ref() == Some(inputs) {
                return c.eval;
            }
        }
        let p = self.prepare_current(inputs);
        match &self.last {
            Some(c) if c.prepared == p => c.eval,
            _ => self.vehicle.eval_prepared(&self.state, &p),
        }
    }

    /// [`Simulation::eval`], kept (the outputs after a step cost nothing: the integrator's
    /// last stage is at the new state).
    pub fn outputs(&mut self, inputs: &Inputs) -> &Eval {
        let hit = matches!(&self.last, Some(c) if c.inputs.as_ref() == Some(inputs));
        if !hit {
            let p = self.prepare_current(inputs);
            self.fill_cache(&p, *inputs);
        }
        &self.last.as_ref().expect("filled").eval
    }

    /// Speed magnitude, m/s.
    pub fn speed(&self) -> f64 {
        self.state[S_VX].hypot(self.state[S_VY])
    }
}
