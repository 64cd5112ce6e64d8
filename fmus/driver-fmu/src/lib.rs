//! The `Driver` FMU (lab experiments 6-9): CarMaker's IPG Driver in small. It follows a test
//! track (the `track` crate's routes) by pure pursuit and drives a maneuver of mini-maneuver
//! steps (the `maneuver` string, grammar in [`driver::maneuver`]) with a PI speed controller
//! on the pedals. Its inputs are the `Vehicle` FMU's output names, its outputs the Vehicle's
//! inputs. Physics: the `driver` crate ([`driver::Driver`] executes the maneuver); this crate
//! adapts it to FMI.

use driver::control::{PurePursuit, SpeedPi};
use driver::{maneuver, Car, Commands, Settings};
use fmi2_export::checks::check;
use fmi2_export::{export_fmu, Context, DefaultExperiment, Model, ModelVariables, StepOutcome};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use track::Route;

fmi2_export::enumeration! {
    pub enum Track: "Test track (route). Every route starts at the origin heading +x: set the Vehicle's x0 = y0 = yaw0 = 0" {
        Oval = 1: "oval, counter-clockwise: straight of straight_length along +x from the origin, left half circle of radius, straight back, left half circle; lap 2 straight_length + 2 pi radius",
        Figure8 = 2: "figure eight: circle of radius counter-clockwise (centre (0, radius)), then clockwise (centre (0, -radius)), tangent at the origin (the crossing); lap 4 pi radius",
        Straight = 3: "straight of straight_length along +x from the origin (continues straight beyond its ends)",
        Circle = 4: "circle of radius, counter-clockwise from the origin, centre (0, radius); lap 2 pi radius",
    }
}

#[derive(ModelVariables, Clone, Serialize, Deserialize)]
pub struct Driver {
    /// Test track to follow; every route starts at the origin heading +x
    #[fmi(parameter, fixed, start = Track::Oval)]
    pub track: Track,
    /// Length of each straight of the Oval, and of the Straight (> 0; the Oval also takes 0 = a circle)
    #[fmi(parameter, fixed, unit = "m", start = 200.0)]
    pub straight_length: f64,
    /// Radius of the Oval's half circles, of each Figure8 circle and of the Circle (> 0)
    #[fmi(parameter, fixed, unit = "m", start = 50.0)]
    pub radius: f64,
    /// Mini-maneuver steps (default: hold 20 m/s on the route), e.g. "v=20 until t>=15; brake=1 until v<=0.01" (grammar in the documentation: per step v=, v+=, throttle=, brake=, steer=, steer_sine=A@F, follow; end: until t|s|v >=|<= X, for X s, for X m)
    #[fmi(parameter, fixed, start = "v=20")]
    pub maneuver: String,
    /// End the simulation (fmi2Discard with the terminated status, as a CarMaker TestRun ends) when the last step is done; false: hold the brake fully pressed and keep following the route
    #[fmi(parameter, fixed, start = true)]
    pub stop_at_end: bool,
    /// Wheelbase of the car, for pure pursuit: steer = atan(wheelbase * curvature) (> 0)
    #[fmi(parameter, fixed, unit = "m", start = 2.7)]
    pub wheelbase: f64,
    /// Distance from the CoG (Car.x, Car.y) back to the rear axle, the pure-pursuit reference point (0 <= lr <= wheelbase)
    #[fmi(parameter, fixed, unit = "m", start = 1.4)]
    pub lr: f64,
    /// Preview time: the pursued route point is max(preview_min, Car.v * preview_time) ahead of the CoG's projection (>= 0)
    #[fmi(parameter, tunable, unit = "s", start = 0.5)]
    pub preview_time: f64,
    /// Shortest preview distance (> 0)
    #[fmi(parameter, tunable, unit = "m", start = 4.0)]
    pub preview_min: f64,
    /// Largest road-wheel angle the driver commands, |steer| <= steer_max (0 < steer_max < pi/2)
    #[fmi(parameter, tunable, unit = "rad", start = 0.6)]
    pub steer_max: f64,
    /// Proportional gain of the speed controller: pedal per m/s of speed error (>= 0)
    #[fmi(parameter, tunable, start = 0.3)]
    pub kp: f64,
    /// Integral gain of the speed controller: pedal per m of integrated speed error (>= 0)
    #[fmi(parameter, tunable, start = 0.1)]
    pub ki: f64,
    /// Dead band of the speed controller output u: |u| <= deadband presses no pedal (0 <= deadband < 1)
    #[fmi(parameter, tunable, unit = "1", start = 0.01)]
    pub deadband: f64,
    /// Length of one lap of the route (of the route, for the Straight)
    #[fmi(calculated_parameter, fixed, unit = "m")]
    pub route_length: f64,
    /// Global x of the car's CoG (Vehicle output Car.x)
    #[fmi(input, name = "Car.x", unit = "m", start = 0.0)]
    pub car_x: f64,
    /// Global y of the car's CoG (Vehicle output Car.y)
    #[fmi(input, name = "Car.y", unit = "m", start = 0.0)]
    pub car_y: f64,
    /// Yaw angle of the car (Vehicle output Car.Yaw), from +x counter-clockwise
    #[fmi(input, name = "Car.Yaw", unit = "rad", start = 0.0)]
    pub car_yaw: f64,
    /// Speed of the car (Vehicle output Car.v)
    #[fmi(input, name = "Car.v", unit = "m/s", start = 0.0)]
    pub car_v: f64,
    /// Front road-wheel angle (positive = left) for the Vehicle's input steer
    #[fmi(output, unit = "rad", depends_on = "Car.x Car.y Car.Yaw Car.v")]
    pub steer: f64,
    /// Gas pedal 0..1 (never > 0 together with brake)
    #[fmi(output, unit = "1", depends_on = "Car.v")]
    pub throttle: f64,
    /// Brake pedal 0..1 (never > 0 together with throttle)
    #[fmi(output, unit = "1", depends_on = "Car.v")]
    pub brake: f64,
    /// Current maneuver step, 1-based; 0 = maneuver done
    #[fmi(output, name = "DM.Step", depends_on = "")]
    pub dm_step: i32,
    /// Arc length of the CoG's projection on the route, from the route start, counting laps
    #[fmi(output, name = "DM.s", unit = "m", depends_on = "Car.x Car.y")]
    pub dm_s: f64,
    /// Lateral deviation of the CoG from the route, positive = left of the direction of travel
    #[fmi(output, name = "DM.LatErr", unit = "m", depends_on = "Car.x Car.y")]
    pub dm_lat_err: f64,
    /// Target speed of the current step (v=, v+= or held); 0 in pedal steps and when done
    #[fmi(output, name = "DM.vTarget", unit = "m/s", depends_on = "")]
    pub dm_v_target: f64,

    /// The maneuver being driven, started at initialization.
    run: Option<driver::Driver>,
}

impl Driver {
    fn build_route(&self) -> Result<Route, String> {
        match self.track {
            Track::Oval => Route::oval(self.straight_length, self.radius),
            Track::Figure8 => Route::figure8(self.radius),
            Track::Straight => Route::straight(self.straight_length),
            Track::Circle => Route::circle(self.radius),
        }
    }

    fn pursuit(&self) -> PurePursuit {
        PurePursuit {
            wheelbase: self.wheelbase,
            lr: self.lr,
            preview_time: self.preview_time,
            preview_min: self.preview_min,
            steer_max: self.steer_max,
        }
    }

    fn pi(&self) -> SpeedPi {
        SpeedPi {
            kp: self.kp,
            ki: self.ki,
            deadband: self.deadband,
        }
    }

    fn settings(&self) -> Settings {
        Settings {
            pursuit: self.pursuit(),
            speed: self.pi(),
        }
    }

    fn car(&self) -> Car {
        Car {
            x: self.car_x,
            y: self.car_y,
            yaw: self.car_yaw,
            v: self.car_v,
        }
    }

    fn set_outputs(&mut self, c: Commands) {
        self.steer = c.steer;
        self.throttle = c.throttle;
        self.brake = c.brake;
        self.dm_step = c.step;
        self.dm_s = c.s;
        self.dm_lat_err = c.lat_err;
        self.dm_v_target = c.v_target;
    }
}

impl Model for Driver {
    const MODEL_IDENTIFIER: &'static str = "Driver";
    const DESCRIPTION: &'static str =
        "CarMaker-style driver (lab experiments 6-9): follows an Oval, Figure8, Straight or Circle route by pure pursuit and runs mini-maneuver steps (maneuver string) with a PI speed controller on throttle and brake";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(30.0);
    const DOCUMENTATION: &'static str = include_str!("../documentation.html");

    fn validate(&self) -> Result<(), String> {
        let min_straight = if self.track == Track::Oval { ">=" } else { ">" };
        check(
            "straight_length",
            self.straight_length,
            "m",
            if self.track == Track::Oval {
                self.straight_length >= 0.0
            } else {
                self.straight_length > 0.0
            },
            &format!("must be {min_straight} 0"),
        )?;
        check("radius", self.radius, "m", self.radius > 0.0, "must be > 0")?;
        check(
            "wheelbase",
            self.wheelbase,
            "m",
            self.wheelbase > 0.0,
            "must be > 0",
        )?;
        check(
            "lr",
            self.lr,
            "m",
            self.lr >= 0.0 && self.lr <= self.wheelbase,
            &format!("must be in [0, wheelbase = {}]", self.wheelbase),
        )?;
        check(
            "preview_time",
            self.preview_time,
            "s",
            self.preview_time >= 0.0,
            "must be >= 0",
        )?;
        check(
            "preview_min",
            self.preview_min,
            "m",
            self.preview_min > 0.0,
            "must be > 0",
        )?;
        check(
            "steer_max",
            self.steer_max,
            "rad",
            self.steer_max > 0.0 && self.steer_max < PI / 2.0,
            "must be in (0, pi/2)",
        )?;
        check("kp", self.kp, "s/m", self.kp >= 0.0, "must be >= 0")?;
        check("ki", self.ki, "1/m", self.ki >= 0.0, "must be >= 0")?;
        check(
            "deadband",
            self.deadband,
            "1",
            (0.0..1.0).contains(&self.deadband),
            "must be in [0, 1)",
        )?;
        self.build_route()?;
        maneuver::parse(&self.maneuver)
            .map_err(|e| format!("maneuver = \"{}\" is invalid: {e}", self.maneuver))?;
        Ok(())
    }

    fn initialize(&mut self, ctx: &Context) -> Result<(), String> {
        let route = self.build_route()?;
        let steps = maneuver::parse(&self.maneuver)
            .map_err(|e| format!("maneuver = \"{}\" is invalid: {e}", self.maneuver))?;
        self.route_length = route.length();
        self.run = Some(driver::Driver::start(
            route,
            steps,
            &self.car(),
            ctx.start_time,
        ));
        self.update_outputs(ctx.start_time);
        Ok(())
    }

    fn update_outputs(&mut self, time: f64) {
        let run = self.run.as_ref().expect("initialized");
        let c = run.commands(&self.settings(), &self.car(), time);
        self.set_outputs(c);
    }

    fn do_step(&mut self, _ctx: &Context, time: f64, step: f64) -> Result<StepOutcome, String> {
        let (settings, car) = (self.settings(), self.car());
        let run = self.run.as_mut().expect("initialized");
        let c = run.step(&settings, &car, time, step);
        let (done, steps) = (run.done(), run.steps().len());
        self.set_outputs(c);
        if self.stop_at_end && done {
            return Ok(StepOutcome::Terminate(format!(
                "maneuver done (all {steps} steps)"
            )));
        }
        Ok(StepOutcome::Completed)
    }
}

export_fmu!(Driver);

#[cfg(test)]
mod tests;
