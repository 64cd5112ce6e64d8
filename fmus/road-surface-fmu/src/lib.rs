//! The `RoadSurface` FMU (the road module of lab experiment 6's TestRun): the road under each
//! of the Vehicle's wheels — friction scale and height — and its grade and crossfall under
//! the car, from the car's pose (the Vehicle's `Car.x`, `Car.y`, `Car.Yaw`) and the test
//! track (the Driver's routes). Its outputs are the Vehicle's road inputs (`mu_fl`, ...,
//! `zr_rr`, `grade`, `bank`). Physics: [`road::surface`] (features along the route) and the
//! `track` crate (projection onto the route); this crate adapts them to FMI.
//!
//! Each wheel's contact point is the CoG's position plus the wheel's offset (lf, ±track_f/2
//! at the front; -lr, ±track_r/2 at the rear) turned by the yaw angle; it is projected onto
//! the route, whose distance s and lateral offset pick the features. The projections follow
//! the car from one call to the next (the previous distance is the hint), so the figure
//! eight's crossing never sends a wheel to the other loop (the window: 10 m beyond twice what
//! the car moved since the last call, plus the wheels' reach).

use fmi2_export::checks::check;
use fmi2_export::{export_fmu, Context, DefaultExperiment, Model, ModelVariables};
use road::surface::Surface;
use serde::{Deserialize, Serialize};
use track::Route;

fmi2_export::enumeration! {
    pub enum Track: "Test track (route), as the Driver's: every route starts at the origin heading +x" {
        Oval = 1: "oval, counter-clockwise: straight of straight_length along +x from the origin, left half circle of radius, straight back, left half circle",
        Figure8 = 2: "figure eight: circle of radius counter-clockwise (centre (0, radius)), then clockwise (centre (0, -radius))",
        Straight = 3: "straight of straight_length along +x from the origin (continues straight beyond its ends)",
        Circle = 4: "circle of radius, counter-clockwise from the origin, centre (0, radius)",
    }
}

/// Projection window around the previous distance, m, beyond twice the distance the point
/// moved since the last call (which bounds its change of route distance near the route).
const WINDOW: f64 = 10.0;

#[derive(ModelVariables, Clone, Serialize, Deserialize)]
pub struct RoadSurface {
    /// Test track (set it as the Driver's)
    #[fmi(parameter, fixed, start = Track::Oval)]
    pub track: Track,
    /// Length of each straight of the Oval, and of the Straight (> 0; the Oval also takes 0)
    #[fmi(parameter, fixed, unit = "m", start = 200.0)]
    pub straight_length: f64,
    /// Radius of the Oval's half circles, of each Figure8 circle and of the Circle (> 0)
    #[fmi(parameter, fixed, unit = "m", start = 50.0)]
    pub radius: f64,
    /// Friction patches along the route, ';'-separated: "<surface> [left|right] S0..S1" with surface dry (1), wet (0.82), snow (0.3), ice (0.1) or mu=X (X >= 0), S0 <= S1 route distances in m; later patches override earlier ones; e.g. "ice left 0..500" (split-mu)
    #[fmi(parameter, fixed, start = "")]
    pub patches: String,
    /// Bumps along the route, ';'-separated: "h=H s=S l=L [left|right]": a cosine bump of height H (m, negative: a dip) and length L > 0 from route distance S; overlapping bumps add
    #[fmi(parameter, fixed, start = "")]
    pub bumps: String,
    /// Ramps along the route, ';'-separated: "g=G s=S l=L": slope G (rad, |G| < 0.5, positive uphill) from S to S + L (they give the grade, not heights under the wheels)
    #[fmi(parameter, fixed, start = "")]
    pub ramps: String,
    /// Crossfall of the whole road, rad (positive: the left side higher), |.| < 0.5
    #[fmi(parameter, fixed, unit = "rad", start = 0.0)]
    pub crossfall: f64,
    /// Distance CoG to front axle (set it as the Vehicle's; start = BMW_5), > 0
    #[fmi(parameter, fixed, unit = "m", start = 1.4875)]
    pub lf: f64,
    /// Distance CoG to rear axle, > 0
    #[fmi(parameter, fixed, unit = "m", start = 1.4875)]
    pub lr: f64,
    /// Front track width, > 0
    #[fmi(parameter, fixed, unit = "m", start = 1.605)]
    pub track_f: f64,
    /// Rear track width, > 0
    #[fmi(parameter, fixed, unit = "m", start = 1.630)]
    pub track_r: f64,

    /// Global x position of the car's CoG (the Vehicle's Car.x)
    #[fmi(input, name = "Car.x", unit = "m", start = 0.0)]
    pub car_x: f64,
    /// Global y position of the CoG (Car.y)
    #[fmi(input, name = "Car.y", unit = "m", start = 0.0)]
    pub car_y: f64,
    /// Heading of the car (Car.Yaw)
    #[fmi(input, name = "Car.Yaw", unit = "rad", start = 0.0)]
    pub car_yaw: f64,

    /// Road friction scale under the front left wheel (the Vehicle's mu_fl)
    #[fmi(output, unit = "1", depends_on = "Car.x Car.y Car.Yaw")]
    pub mu_fl: f64,
    /// Road friction scale under the front right wheel
    #[fmi(output, unit = "1", depends_on = "Car.x Car.y Car.Yaw")]
    pub mu_fr: f64,
    /// Road friction scale under the rear left wheel
    #[fmi(output, unit = "1", depends_on = "Car.x Car.y Car.Yaw")]
    pub mu_rl: f64,
    /// Road friction scale under the rear right wheel
    #[fmi(output, unit = "1", depends_on = "Car.x Car.y Car.Yaw")]
    pub mu_rr: f64,
    /// Road height under the front left wheel (the Vehicle's zr_fl)
    #[fmi(output, unit = "m", depends_on = "Car.x Car.y Car.Yaw")]
    pub zr_fl: f64,
    /// Road height under the front right wheel
    #[fmi(output, unit = "m", depends_on = "Car.x Car.y Car.Yaw")]
    pub zr_fr: f64,
    /// Road height under the rear left wheel
    #[fmi(output, unit = "m", depends_on = "Car.x Car.y Car.Yaw")]
    pub zr_rl: f64,
    /// Road height under the rear right wheel
    #[fmi(output, unit = "m", depends_on = "Car.x Car.y Car.Yaw")]
    pub zr_rr: f64,
    /// Road slope along the car's x axis (the Vehicle's grade): atan(tan G cos dpsi + tan c sin dpsi), dpsi = Car.Yaw - route heading
    #[fmi(output, unit = "rad", depends_on = "Car.x Car.y Car.Yaw")]
    pub grade: f64,
    /// Road slope along the car's y axis, positive: left side up (the Vehicle's bank): atan(tan c cos dpsi - tan G sin dpsi)
    #[fmi(output, unit = "rad", depends_on = "Car.x Car.y Car.Yaw")]
    pub bank: f64,
    /// Route distance of the CoG's projection
    #[fmi(
        output,
        name = "Road.s",
        unit = "m",
        depends_on = "Car.x Car.y Car.Yaw"
    )]
    pub road_s: f64,
    /// Lateral offset of the CoG from the route's centre line (positive: left)
    #[fmi(
        output,
        name = "Road.LatOffset",
        unit = "m",
        depends_on = "Car.x Car.y Car.Yaw"
    )]
    pub road_lat: f64,

    /// the route and the features, built at initialization
    #[serde(skip)]
    built: Option<(Route, Surface)>,
    /// the route distances of the CoG's and the wheels' last projections (the hints), and
    /// whether there were any
    hints: [f64; 5],
    /// the CoG's position at the last projection
    last: (f64, f64),
    projected: bool,
}

impl RoadSurface {
    fn build_route(&self) -> Result<Route, String> {
        match self.track {
            Track::Oval => Route::oval(self.straight_length, self.radius),
            Track::Figure8 => Route::figure8(self.radius),
            Track::Straight => Route::straight(self.straight_length),
            Track::Circle => Route::circle(self.radius),
        }
    }

    fn surface(&self) -> Result<Surface, String> {
        Surface::parse(&self.patches, &self.bumps, &self.ramps, self.crossfall)
    }

    /// Wheel offsets from the CoG in the body frame (FL, FR, RL, RR).
    fn wheels(&self) -> [(f64, f64); 4] {
        let (a, b) = (self.lf, self.lr);
        let (tf, tr) = (0.5 * self.track_f, 0.5 * self.track_r);
        [(a, tf), (a, -tf), (-b, tr), (-b, -tr)]
    }
}

impl Model for RoadSurface {
    const MODEL_IDENTIFIER: &'static str = "RoadSurface";
    const DESCRIPTION: &'static str =
        "Road surface of a test track under the Vehicle's wheels (lab experiment 6's road module): friction patches (wet, snow, ice, split-mu), bumps and ramps along the route distance, crossfall; outputs the Vehicle's road inputs mu_*, zr_*, grade, bank";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(10.0);
    const DOCUMENTATION: &'static str = include_str!("../documentation.html");

    fn validate(&self) -> Result<(), String> {
        check(
            "straight_length",
            self.straight_length,
            "m",
            self.straight_length >= 0.0,
            "must be >= 0",
        )?;
        for (name, v) in [
            ("radius", self.radius),
            ("lf", self.lf),
            ("lr", self.lr),
            ("track_f", self.track_f),
            ("track_r", self.track_r),
        ] {
            check(name, v, "m", v > 0.0, "must be > 0")?;
        }
        self.build_route()?;
        self.surface().map(|_| ())
    }

    fn initialize(&mut self, ctx: &Context) -> Result<(), String> {
        self.built = Some((self.build_route()?, self.surface()?));
        self.projected = false;
        self.update_outputs(ctx.start_time);
        Ok(())
    }

    fn update_outputs(&mut self, _time: f64) {
        if self.built.is_none() {
            // (after a state was restored; the parameters were checked)
            match (self.build_route(), self.surface()) {
                (Ok(r), Ok(s)) => self.built = Some((r, s)),
                _ => return,
            }
        }
        let wheels = self.wheels();
        let Some((route, surface)) = &self.built else {
            return;
        };
        let (sy, cy) = self.car_yaw.sin_cos();
        let mut points = [(self.car_x, self.car_y); 5];
        for (k, (dx, dy)) in wheels.iter().enumerate() {
            points[k + 1] = (
                self.car_x + dx * cy - dy * sy,
                self.car_y + dx * sy + dy * cy,
            );
        }
        let moved = (self.car_x - self.last.0).hypot(self.car_y - self.last.1);
        // (a wheel moves at most the CoG's distance plus its offset's turn)
        let window =
            WINDOW + 2.0 * moved + 2.0 * (self.lf.max(self.lr) + self.track_f.max(self.track_r));
        self.last = (self.car_x, self.car_y);
        let mut proj = [None; 5];
        for (k, &(x, y)) in points.iter().enumerate() {
            let p = if self.projected && window.is_finite() {
                route.project(x, y, self.hints[k], window)
            } else {
                route.project_global(x, y)
            };
            self.hints[k] = p.point.s;
            proj[k] = Some(p);
        }
        self.projected = true;
        let proj = proj.map(|p| p.expect("projected"));
        let under: [road::surface::Under; 4] =
            core::array::from_fn(|i| surface.under(proj[i + 1].point.s, proj[i + 1].lateral));
        [self.mu_fl, self.mu_fr, self.mu_rl, self.mu_rr] = under.map(|u| u.mu);
        [self.zr_fl, self.zr_fr, self.zr_rl, self.zr_rr] = under.map(|u| u.height);
        let cog = proj[0];
        let dpsi = track::wrap_angle(self.car_yaw - cog.point.heading);
        (self.grade, self.bank) = surface.body_slopes(cog.point.s, dpsi);
        self.road_s = cog.point.s;
        self.road_lat = cog.lateral;
    }
    // No states of its own: the default do_step gives the outputs of the held inputs.
}

export_fmu!(RoadSurface);

#[cfg(test)]
mod tests;
