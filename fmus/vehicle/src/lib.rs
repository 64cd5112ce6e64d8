//! Four-wheel vehicle handling model (lab experiments 6–9, the CarMaker virtual vehicle):
//! a planar rigid body (longitudinal, lateral, yaw) carrying a sprung body that rolls and
//! pitches, four wheels with spin dynamics, Magic Formula tyres (the `tyre` crate) with
//! combined slip, per-wheel vertical loads from static weight plus longitudinal and lateral
//! load transfer, drive and brake torques, aerodynamic drag and rolling resistance.
//!
//! Axes and signs are ISO 8855: x forward, y left, z up; yaw ψ and yaw rate r positive to the
//! left (counter-clockwise seen from above); roll φ positive about +x (right side down, so
//! φ has the sign of the lateral acceleration in a steady turn); pitch θ positive about +y
//! (nose down, so θ > 0 under braking). Wheels are indexed [`FL`], [`FR`], [`RL`], [`RR`].
//!
//! # Equations (state `y`, see the `S_*` indices)
//!
//! Body (planar, CoG, body frame), with ΣFx, ΣFy the tyre forces in the body frame:
//! ```text
//! m (vx' - vy r) = ΣFx - ½ ρ CdA vx |vx|          ax = vx' - vy r
//! m (vy' + vx r) = ΣFy                              ay = vy' + vx r
//! Izz r'         = Σ (x_i Fy_i - y_i Fx_i) + Σ Mz_i
//! x' = vx cos ψ - vy sin ψ,   y' = vx sin ψ + vy cos ψ,   ψ' = r,   s' = sqrt(vx² + vy²)
//! ```
//! Roll of the sprung body about the roll axis (height h_rc = (h_rc_f lr + h_rc_r lf)/L at
//! the CoG, arm h' = h - h_rc) and pitch about a pitch axis at ground level (no anti-dive /
//! anti-squat geometry), both driven by the CoG accelerations (small angles):
//! ```text
//! Ixx φ'' = m ay h' + m g h' φ - (Kφf + Kφr) φ - (Cφf + Cφr) φ'
//! Iyy θ'' = -m ax h + m g h θ - Kθ θ - Cθ θ'
//! ```
//! Wheels (radius R, spin inertia J), Fx_w the longitudinal tyre force in the wheel frame:
//! ```text
//! J ω_i' = T_drive,i - T_brake,i sat(ω_i/ω_b) - R Fx_w,i - f_r Fz_i R sat(ω_i R / v_rr)
//! ```
//! # Vertical loads (Milliken & Milliken, *Race Car Vehicle Dynamics*, ch. 18; Gillespie,
//! *Fundamentals of Vehicle Dynamics*, ch. 7)
//!
//! ```text
//! W_f = m g lr/L + (Kθ θ + Cθ θ')/L,    W_r = m g lf/L - (Kθ θ + Cθ θ')/L
//! ΔF_a = (Fy_a h_rc,a + Kφa φ + Cφa φ') / t_a          (a = front, rear axle)
//! Fz_left = W_a/2 - ΔF_a,   Fz_right = W_a/2 + ΔF_a
//! ```
//! Fy_a is the lateral (body-frame) force of the axle's tyres, acting at the axle's roll
//! centre: the geometric ("direct") transfer; the elastic transfer goes through the roll
//! stiffness and damping of that axle. In steady state Fy_f = m ay lr/L and this is the
//! textbook ΔF_f = m ay / t_f · (lr/L h_rc_f + Kφf h'/(Kφ - m g h')). Because the lab tyre
//! is linear in the load (F = Fz μ(κ, α)), the loop Fz → Fy → ΔF is solved exactly: the
//! friction coefficients are computed first, then ΔF_a from a scalar linear equation.
//! ΔF_a is limited to ±W_a/2 (the inner wheel lifts, Fz = 0, the outer wheel carries the
//! axle) and W_a to [0, m g], so ΣFz = m g always (no heave: flat road, no aerodynamic lift).
//!
//! # Tyre slips (well-behaved down to standstill)
//!
//! The contact-point velocity of wheel i at (x_i, y_i), in the wheel frame (steer δ_i):
//! ```text
//! v_x = (vx - r y_i) cos δ_i + (vy + r x_i) sin δ_i,   v_y = -(vx - r y_i) sin δ_i + (vy + r x_i) cos δ_i
//! κ = (ω R - v_x) / V,   α = atan(-v_y / V),   V = |v_x| for |v_x| >= 2 v_ε,  v_ε + v_x²/(4 v_ε) below
//! ```
//! The denominator V is |v_x| blended (C¹) into the constant v_ε = [`V_EPS`] near standstill,
//! so there is no division by zero and below 2 v_ε the tyre acts as a stiff viscous damper
//! (F ≈ C_κ (ωR - v_x)/v_ε): the car comes to rest without oscillating. The brake and
//! rolling-resistance friction are continuous (sat, linear below ω_b = [`OMEGA_BRAKE`] and
//! [`V_ROLL`]); static friction — a wheel locked by its brake, a car held at standstill — is
//! decided at the start of each step ([`Simulation`]), so a car braked to a stop stops
//! exactly, stays stopped, and its wheel speeds never go negative.
//!
//! Front wheels steer by δ - ε_f φ, rear wheels by ε_r φ (roll steer, ε > 0 understeers).
//!
//! # Cost
//!
//! A step is one step of Kutta's third-order method with its embedded midpoint estimate
//! ([`ode::Kutta3`], rtol [`RTOL`]) whenever the communication step is shorter than the
//! integrator's proposal (at 1 ms it proposes several ms): 3 evaluations. The first is the
//! evaluation the static-friction decisions need at the step's start anyway. Nothing is
//! evaluated at the new state until an output that needs it is asked for
//! ([`Simulation::outputs`]): a driver in the loop reads only states (pose and speed). The
//! tyre evaluation is the cost: see [`TyreModel`]. `cargo run --release -p vehicle
//! --example bench` measures it.

use core::cell::Cell;
use serde::{Deserialize, Serialize};
use std::sync::Arc;
use tyre::{OddTable, ShapeTable, Tyre};
use wide::{f64x4, CmpGe};

/// Gravity, m/s² (the lab manual's value).
pub const G: f64 = 9.81;
/// Slip-denominator floor v_ε, m/s: V = |v_x| above 2 v_ε.
pub const V_EPS: f64 = 1.0;
/// Brake friction: sat(ω/ω_b) with ω_b in rad/s (viscous below, Coulomb above).
pub const OMEGA_BRAKE: f64 = 1.0;
/// Rolling resistance: sat(ω R / v_rr) with v_rr in m/s.
pub const V_ROLL: f64 = 0.1;

/// Wheel indices.
pub const FL: usize = 0;
pub const FR: usize = 1;
pub const RL: usize = 2;
pub const RR: usize = 3;

/// State indices.
pub const S_X: usize = 0;
pub const S_Y: usize = 1;
pub const S_YAW: usize = 2;
pub const S_VX: usize = 3;
pub const S_VY: usize = 4;
pub const S_R: usize = 5;
pub const S_ROLL: usize = 6;
pub const S_ROLLVEL: usize = 7;
pub const S_PITCH: usize = 8;
pub const S_PITCHVEL: usize = 9;
/// ω of wheel i is `S_OMEGA + i`.
pub const S_OMEGA: usize = 10;
pub const S_DIST: usize = 14;
/// Number of states.
pub const N: usize = 15;

/// Which wheels are driven.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Drive {
    /// rear wheels, open differential (equal torque left and right)
    Rwd,
    /// front wheels, open differential
    Fwd,
    /// all wheels: `drive_front_share` of the torque to the front axle, open differentials
    Awd,
}

/// The vehicle data set (everything but the environment and the initial state).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct VehicleData {
    /// mass, kg
    pub mass: f64,
    /// roll inertia of the body about its CoG, kg m²
    pub ixx: f64,
    /// pitch inertia about the CoG, kg m²
    pub iyy: f64,
    /// yaw inertia about the CoG, kg m²
    pub izz: f64,
    /// CoG to front axle, m
    pub lf: f64,
    /// CoG to rear axle, m
    pub lr: f64,
    /// front track, m
    pub track_f: f64,
    /// rear track, m
    pub track_r: f64,
    /// CoG height, m
    pub h_cg: f64,
    /// front roll-centre height, m
    pub h_rc_f: f64,
    /// rear roll-centre height, m
    pub h_rc_r: f64,
    /// front roll stiffness (springs + anti-roll bar), N m/rad
    pub k_roll_f: f64,
    /// rear roll stiffness, N m/rad
    pub k_roll_r: f64,
    /// front roll damping, N m s/rad
    pub c_roll_f: f64,
    /// rear roll damping, N m s/rad
    pub c_roll_r: f64,
    /// pitch stiffness, N m/rad
    pub k_pitch: f64,
    /// pitch damping, N m s/rad
    pub c_pitch: f64,
    /// effective rolling radius, m
    pub r_wheel: f64,
    /// spin inertia of one wheel (tyre, rim, brake disc, hub), kg m²
    pub j_wheel: f64,
    pub drive: Drive,
    /// drive torque at full throttle, all driven wheels together, N m
    pub t_drive_max: f64,
    /// drive power at the wheels at full throttle, W (torque = min(T, P/ω))
    pub p_drive_max: f64,
    /// share of the drive torque on the front axle for AWD, 0..1
    pub drive_front_share: f64,
    /// brake torque at full pedal, all wheels together, N m
    pub t_brake_max: f64,
    /// share of the brake torque on the front axle, 0..1
    pub brake_front_share: f64,
    /// drag coefficient times frontal area, m²
    pub cda: f64,
    /// rolling resistance coefficient
    pub f_roll: f64,
    /// road-wheel steer angle limit, rad
    pub steer_max: f64,
    /// front roll steer: front wheels steer by -roll_steer_f φ (> 0: roll understeer)
    pub roll_steer_f: f64,
    /// rear roll steer: rear wheels steer by +roll_steer_r φ (> 0: roll understeer)
    pub roll_steer_r: f64,
}

impl VehicleData {
    /// Audi R8 V10 plus (type 4S, 2015). See the FMU documentation for the sources.
    pub const AUDI_R8: VehicleData = VehicleData {
        mass: 1630.0,
        ixx: 510.0,
        iyy: 2340.0,
        izz: 2540.0,
        lf: 1.484,
        lr: 1.166,
        track_f: 1.638,
        track_r: 1.599,
        h_cg: 0.45,
        h_rc_f: 0.06,
        h_rc_r: 0.09,
        k_roll_f: 107_000.0,
        k_roll_r: 87_000.0,
        c_roll_f: 4300.0,
        c_roll_r: 3500.0,
        k_pitch: 357_000.0,
        c_pitch: 22_900.0,
        r_wheel: 0.33,
        j_wheel: 1.4,
        drive: Drive::Awd,
        t_drive_max: 6000.0,
        p_drive_max: 382_000.0,
        drive_front_share: 0.3,
        t_brake_max: 7900.0,
        brake_front_share: 0.62,
        cda: 0.79,
        f_roll: 0.012,
        steer_max: 0.48,
        roll_steer_f: 0.05,
        roll_steer_r: 0.03,
    };

    /// BMW 5 Series 530i (G30, 2017). See the FMU documentation for the sources.
    pub const BMW_5: VehicleData = VehicleData {
        mass: 1605.0,
        ixx: 640.0,
        iyy: 2940.0,
        izz: 3200.0,
        lf: 1.4875,
        lr: 1.4875,
        track_f: 1.605,
        track_r: 1.630,
        h_cg: 0.53,
        h_rc_f: 0.07,
        h_rc_r: 0.12,
        k_roll_f: 71_800.0,
        k_roll_r: 47_900.0,
        c_roll_f: 4100.0,
        c_roll_r: 2700.0,
        k_pitch: 237_000.0,
        c_pitch: 20_800.0,
        r_wheel: 0.333,
        j_wheel: 1.2,
        drive: Drive::Rwd,
        t_drive_max: 4400.0,
        p_drive_max: 166_500.0,
        drive_front_share: 0.4,
        t_brake_max: 7900.0,
        brake_front_share: 0.70,
        cda: 0.58,
        f_roll: 0.010,
        steer_max: 0.52,
        roll_steer_f: 0.08,
        roll_steer_r: 0.05,
    };

    /// Wheelbase lf + lr, m.
    pub fn wheelbase(&self) -> f64 {
        self.lf + self.lr
    }

    /// Roll-axis height under the CoG, m.
    pub fn h_roll_axis(&self) -> f64 {
        (self.h_rc_f * self.lr + self.h_rc_r * self.lf) / self.wheelbase()
    }

    /// CoG height above the roll axis h', m.
    pub fn roll_arm(&self) -> f64 {
        self.h_cg - self.h_roll_axis()
    }

    /// Steady-state roll angle per lateral acceleration, rad/(m/s²): m h'/(Kφ - m g h').
    pub fn roll_gradient(&self) -> f64 {
        let mh = self.mass * self.roll_arm();
        mh / (self.k_roll_f + self.k_roll_r - mh * G)
    }

    /// Static load of one front wheel, N.
    pub fn fz_static_front(&self) -> f64 {
        0.5 * self.mass * G * self.lr / self.wheelbase()
    }

    /// Static load of one rear wheel, N.
    pub fn fz_static_rear(&self) -> f64 {
        0.5 * self.mass * G * self.lf / self.wheelbase()
    }

    /// Quasi-steady lateral load transfer (N, from the inner to the outer wheel) on the
    /// front and rear axle at lateral acceleration `ay` (axle side forces m ay lr/L, m ay lf/L).
    pub fn steady_lateral_transfer(&self, ay: f64) -> (f64, f64) {
        let m = self.mass;
        let l = self.wheelbase();
        let phi = self.roll_gradient() * ay;
        (
            (m * ay * self.lr / l * self.h_rc_f + self.k_roll_f * phi) / self.track_f,
            (m * ay * self.lf / l * self.h_rc_r + self.k_roll_r * phi) / self.track_r,
        )
    }

    /// The quasi-steady lateral acceleration at which the first inner wheel lifts (m/s²):
    /// the smaller of the two axles' W_a / 2 / (ΔF_a per unit ay).
    pub fn lift_lateral_acceleration(&self) -> f64 {
        let (df, dr) = self.steady_lateral_transfer(1.0);
        (self.fz_static_front() / df).min(self.fz_static_rear() / dr)
    }

    /// Checks the data; the message names the variable as the FMU does.
    pub fn validate(&self) -> Result<(), String> {
        fn check(name: &str, v: f64, unit: &str, ok: bool, rule: &str) -> Result<(), String> {
            if v.is_finite() && ok {
                Ok(())
            } else {
                Err(format!("{name} = {v} {unit} is invalid: {rule}"))
            }
        }
        let positive = [
            ("mass", self.mass, "kg"),
            ("Ixx", self.ixx, "kg.m2"),
            ("Iyy", self.iyy, "kg.m2"),
            ("Izz", self.izz, "kg.m2"),
            ("lf", self.lf, "m"),
            ("lr", self.lr, "m"),
            ("track_f", self.track_f, "m"),
            ("track_r", self.track_r, "m"),
            ("h_cg", self.h_cg, "m"),
            ("r_wheel", self.r_wheel, "m"),
            ("J_wheel", self.j_wheel, "kg.m2"),
            ("steer_max", self.steer_max, "rad"),
        ];
        for (name, v, unit) in positive {
            check(name, v, unit, v > 0.0, "must be finite and > 0")?;
        }
        let non_negative = [
            ("c_roll_f", self.c_roll_f, "N.m.s/rad"),
            ("c_roll_r", self.c_roll_r, "N.m.s/rad"),
            ("k_roll_f", self.k_roll_f, "N.m/rad"),
            ("k_roll_r", self.k_roll_r, "N.m/rad"),
            ("c_pitch", self.c_pitch, "N.m.s/rad"),
            ("T_drive_max", self.t_drive_max, "N.m"),
            ("P_drive_max", self.p_drive_max, "W"),
            ("T_brake_max", self.t_brake_max, "N.m"),
            ("CdA", self.cda, "m2"),
            ("f_roll", self.f_roll, "1"),
        ];
        for (name, v, unit) in non_negative {
            check(name, v, unit, v >= 0.0, "must be finite and >= 0")?;
        }
        for (name, v) in [
            ("drive_front_share", self.drive_front_share),
            ("brake_front_share", self.brake_front_share),
        ] {
            check(name, v, "", (0.0..=1.0).contains(&v), "must be in [0, 1]")?;
        }
        for (name, v) in [("h_rc_f", self.h_rc_f), ("h_rc_r", self.h_rc_r)] {
            check(
                name,
                v,
                "m",
                (0.0..self.h_cg).contains(&v),
                "the roll centre must be at or above the ground and below the CoG (0 <= h_rc < h_cg)",
            )?;
        }
        if self.steer_max >= 1.5 {
            return Err(format!(
                "steer_max = {} rad is invalid: must be < 1.5 rad",
                self.steer_max
            ));
        }
        for (name, v) in [
            ("roll_steer_f", self.roll_steer_f),
            ("roll_steer_r", self.roll_steer_r),
        ] {
            check(name, v, "1", v.abs() <= 1.0, "must be in [-1, 1]")?;
        }
        let mgh = self.mass * G * self.roll_arm();
        let k_roll = self.k_roll_f + self.k_roll_r;
        if k_roll <= mgh {
            return Err(format!(
                "k_roll_f = {} N.m/rad is invalid: k_roll_f + k_roll_r = {k_roll} must exceed \
                 m g h' = {mgh:.1} N.m/rad (else the body falls over statically)",
                self.k_roll_f
            ));
        }
        let mgh = self.mass * G * self.h_cg;
        if !(self.k_pitch.is_finite() && self.k_pitch > mgh) {
            return Err(format!(
                "k_pitch = {} N.m/rad is invalid: must exceed m g h_cg = {mgh:.1} N.m/rad",
                self.k_pitch
            ));
        }
        Ok(())
    }
}

/// The environment: tyre/road and air.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Environment {
    /// the tyre on this road surface (same tyre on all four wheels)
    pub tyre: Tyre,
    /// air density, kg/m³
    pub rho_air: f64,
}

impl Environment {
    pub const DRY: Environment = Environment {
        tyre: Tyre::on(tyre::MagicFormula::DRY_TARMAC),
        rho_air: 1.2,
    };

    pub fn validate(&self) -> Result<(), String> {
        if !(self.rho_air.is_finite() && self.rho_air >= 0.0) {
            return Err(format!(
                "rho_air = {} kg/m3 is invalid: must be finite and >= 0",
                self.rho_air
            ));
        }
        self.tyre.validate()
    }
}

/// Driver inputs (clipped when used: throttle and brake to [0, 1], steer to ±steer_max).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Inputs {
    /// front road-wheel angle, rad, positive to the left
    pub steer: f64,
    pub throttle: f64,
    pub brake: f64,
}

/// Everything computed from a state and the inputs (derivatives and the outputs).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Eval {
    pub dy: [f64; N],
    /// body-frame accelerations of the CoG (incl. centripetal), m/s²
    pub ax: f64,
    pub ay: f64,
    /// tyre forces in the wheel frame, N
    pub fx: [f64; 4],
    pub fy: [f64; 4],
    pub fz: [f64; 4],
    /// aligning torques, N m
    pub mz: [f64; 4],
    pub kappa: [f64; 4],
    pub alpha: [f64; 4],
    /// caliper torque (pedal × max × share / 2), N m, >= 0
    pub brake_torque: [f64; 4],
    /// drive torque on each wheel, N m
    pub drive_torque: [f64; 4],
    /// the steer angle used (after the limit), rad
    pub steer: f64,
    /// number of wheels with Fz = 0
    pub lifted: u32,
}

#[inline(always)]
fn sat(x: f64) -> f64 {
    x.clamp(-1.0, 1.0)
}

/// |v| blended C¹ into v_ε at standstill: |v| for |v| >= 2 v_ε, else v_ε + v²/(4 v_ε).
#[inline(always)]
pub fn slip_denominator(v: f64) -> f64 {
    let a = v.abs();
    if a >= 2.0 * V_EPS {
        a
    } else {
        V_EPS + v * v / (4.0 * V_EPS)
    }
}

/// sin and cos of a small angle x by their Taylor series, else libm: to the last bit or two
/// (five terms for |x| < 0.1; three below 0.01, where the usual angles are: roll steer and
/// the yaw change within a step).
#[inline(always)]
fn sin_cos_small(x: f64) -> (f64, f64) {
    let a = x.abs();
    let x2 = x * x;
    if a < 0.01 {
        let s = x * (1.0 - x2 * (1.0 / 6.0) * (1.0 - x2 * (1.0 / 20.0)));
        let c = 1.0 - x2 * 0.5 * (1.0 - x2 * (1.0 / 12.0) * (1.0 - x2 * (1.0 / 30.0)));
        (s, c)
    } else if a < 0.1 {
        let s = x
            * (1.0
                - x2 * (1.0 / 6.0)
                    * (1.0
                        - x2 * (1.0 / 20.0)
                            * (1.0 - x2 * (1.0 / 42.0) * (1.0 - x2 * (1.0 / 72.0)))));
        let c = 1.0
            - x2 * 0.5
                * (1.0
                    - x2 * (1.0 / 12.0)
                        * (1.0
                            - x2 * (1.0 / 30.0)
                                * (1.0 - x2 * (1.0 / 56.0) * (1.0 - x2 * (1.0 / 90.0)))));
        (s, c)
    } else {
        x.sin_cos()
    }
}

/// Speed below which a car whose brakes hold against the drive torque is taken to stand
/// still (static friction: the hold mode of [`Simulation`]), m/s.
pub const V_HOLD: f64 = 1e-3;

/// The inputs of one communication step, prepared (clipped, trigonometry and torques).
/// (Equality ignores the yaw reference, which only speeds up the trigonometry.)
#[derive(Debug, Clone, Copy, Default)]
pub struct Prepared {
    /// a yaw angle near the step's (its start), with its sine and cosine: sin/cos of the yaw
    /// come from the series of the small difference
    yaw_ref: f64,
    sin_yaw_ref: f64,
    cos_yaw_ref: f64,
    /// steer angle after the limit, rad, and its sine and cosine
    pub steer: f64,
    sin_steer: f64,
    cos_steer: f64,
    /// throttle × T_drive_max and throttle × P_drive_max
    drive_torque: f64,
    drive_power: f64,
    /// caliper torque of each wheel, N m
    pub brake_torque: [f64; 4],
    /// standing still, held by static friction: only roll and pitch move
    pub held: bool,
    /// wheels held at ω = 0 by the static friction of their brakes
    pub locked: [bool; 4],
}

impl PartialEq for Prepared {
    fn eq(&self, o: &Prepared) -> bool {
        self.steer == o.steer
            && self.sin_steer == o.sin_steer
            && self.cos_steer == o.cos_steer
            && self.drive_torque == o.drive_torque
            && self.drive_power == o.drive_power
            && self.brake_torque == o.brake_torque
            && self.held == o.held
            && self.locked == o.locked
    }
}

impl Prepared {
    /// Use `yaw` as the reference for the yaw trigonometry.
    pub fn with_yaw_reference(mut self, yaw: f64) -> Prepared {
        self.yaw_ref = yaw;
        (self.sin_yaw_ref, self.cos_yaw_ref) = yaw.sin_cos();
        self
    }

    /// sin and cos of `yaw`.
    #[inline(always)]
    fn yaw_sin_cos(&self, yaw: f64) -> (f64, f64) {
        let d = yaw - self.yaw_ref;
        if d.abs() < 0.1 {
            let (sd, cd) = sin_cos_small(d);
            (
                self.sin_yaw_ref * cd + self.cos_yaw_ref * sd,
                self.cos_yaw_ref * cd - self.sin_yaw_ref * sd,
            )
        } else {
            yaw.sin_cos()
        }
    }

    /// The drive torque of each wheel at standstill, N m.
    fn standstill_drive(&self, share: &[f64; 4]) -> [f64; 4] {
        core::array::from_fn(|i| share[i] * self.drive_torque)
    }
}

/// The tyre of the four wheels, with what makes their evaluation fast.
///
/// For the usual tyre (one curve in both directions, friction-ellipse combined slip) both
/// forces come from one evaluation of the curve at the resultant normalized slip
/// ρ = B C sqrt(κ² + α²): μx = D S(ρ/(B C)) B C κ/ρ, μy = D S(ρ/(B C)) B C α/ρ, which is the
/// library's formula (its per-direction evaluations `D S(s r)/r` at s r = ±ρ/(B C) coincide
/// because S is odd; the unit tests check the two agree), the four wheels at once in SIMD lanes, and the curve from a
/// [`ShapeTable`] (within 1e-13 of the formula): libm's atan, atan and sin were most of
/// the vehicle's cost. A lane with zero or non-finite slip, and any other tyre, takes the
/// library's path. The slip angles' atan comes from a table too ([`OddTable`], within
/// [`ATAN_TOLERANCE`] of libm's, which it falls back on beyond |tan α| = 6).
#[derive(Debug, Clone, PartialEq)]
pub struct TyreModel {
    pub tyre: Tyre,
    /// the curve's table when the fast path applies
    table: Option<Arc<ShapeTable>>,
    atan: Arc<OddTable>,
}

/// Largest difference of the slip angles' atan from libm's, rad.
pub const ATAN_TOLERANCE: f64 = 4e-15;

impl TyreModel {
    pub fn new(tyre: Tyre) -> TyreModel {
        let uniform = tyre.combined_slip == tyre::CombinedSlip::FrictionEllipse
            && tyre.longitudinal == tyre.lateral;
        TyreModel {
            tyre,
            table: uniform.then(|| Arc::new(ShapeTable::new(&tyre.lateral))),
            atan: Arc::new(OddTable::new(f64::atan, 1.0, ATAN_TOLERANCE)),
        }
    }

    /// atan of each lane (the slip angles from tan α).
    #[inline]
    pub fn atan4(&self, z: [f64; 4]) -> [f64; 4] {
        let (mut v, answered) = self.atan.eval4(z);
        for k in 0..4 {
            if !answered[k] {
                v[k] = z[k].atan();
            }
        }
        v
    }

    /// [`Tyre::friction`] of the four wheels: (μx, μy, ψ) per wheel.
    #[inline]
    pub fn friction4(&self, kappa: &[f64; 4], alpha: &[f64; 4]) -> ([f64; 4], [f64; 4], [f64; 4]) {
        let tyre = &self.tyre;
        let mut out = ([0.0; 4], [0.0; 4], [0.0; 4]);
        let Some(table) = &self.table else {
            for i in 0..4 {
                (out.0[i], out.1[i], out.2[i]) = tyre.friction(kappa[i], alpha[i]);
            }
            return out;
        };
        let mf = table.curve();
        // x = ρ/(B C) = sqrt(κ² + α²) directly, and 1/x beside the table lookup rather than a
        // division after it: this chain of dependent operations is the vehicle's critical path
        let (k, a) = (f64x4::from(*kappa), f64x4::from(*alpha));
        let x = (k * k + a * a).sqrt();
        let inv_x = f64x4::ONE / x;
        let shape = f64x4::from(table.shape4(x.to_array()));
        let f = f64x4::splat(mf.d) * shape;
        let (mx, my, psi) = (
            (f * (k * inv_x)).to_array(),
            (f * (a * inv_x)).to_array(),
            (x * f64x4::splat(mf.slope() / 3.0)).to_array(),
        );
        let rho = x.to_array();
        for i in 0..4 {
            out.0[i] = mx[i];
            out.1[i] = my[i];
            out.2[i] = psi[i];
            if !(rho[i] > 0.0 && rho[i] < f64::INFINITY) {
                // zero slip, or a non-finite one: let the library decide
                (out.0[i], out.1[i], out.2[i]) = tyre.friction(kappa[i], alpha[i]);
            }
        }
        out
    }
}

/// The model: vehicle data and environment with the derived constants. (Serialized as its
/// data and environment; the rest is derived again.)
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "VehicleSpec", into = "VehicleSpec")]
pub struct Vehicle {
    pub data: VehicleData,
    pub env: Environment,
    /// the environment's tyre, prepared for fast evaluation
    tyres: TyreModel,
    /// wheel positions relative to the CoG (x forward, y left), m
    pos: [[f64; 2]; 4],
    pos_x: [f64; 4],
    pos_y: [f64; 4],
    /// drive torque share of each wheel
    drive_share: [f64; 4],
    /// brake torque share of each wheel
    brake_share: [f64; 4],
    /// 1 / J_wheel, 1 / m, 1 / Izz, 1 / Ixx, 1 / Iyy
    inv_j: f64,
    inv_m: f64,
    inv_izz: f64,
    inv_ixx: f64,
    inv_iyy: f64,
    /// h_rc / track of each axle and 1 / track
    q_f: f64,
    q_r: f64,
    inv_tf: f64,
    inv_tr: f64,
    /// m g, 1 / L, static front-axle load
    mg: f64,
    inv_l: f64,
    wf_static: f64,
    /// m h', m h_cg, total roll stiffness and damping
    m_hp: f64,
    m_h: f64,
    k_roll: f64,
    c_roll: f64,
    /// ½ ρ CdA, f_roll R
    half_rho_cda: f64,
    roll_torque: f64,
}

/// What a [`Vehicle`] is made from (its serialized form).
#[derive(Serialize, Deserialize)]
struct VehicleSpec {
    data: VehicleData,
    env: Environment,
}

impl From<Vehicle> for VehicleSpec {
    fn from(v: Vehicle) -> VehicleSpec {
        VehicleSpec {
            data: v.data,
            env: v.env,
        }
    }
}

impl TryFrom<VehicleSpec> for Vehicle {
    type Error = String;
    fn try_from(s: VehicleSpec) -> Result<Vehicle, String> {
        Vehicle::new(s.data, s.env)
    }
}

impl Vehicle {
    pub fn new(data: VehicleData, env: Environment) -> Result<Vehicle, String> {
        data.validate()?;
        env.validate()?;
        let (a, b) = (data.lf, data.lr);
        let (tf, tr) = (0.5 * data.track_f, 0.5 * data.track_r);
        let l = data.wheelbase();
        let s = data.drive_front_share;
        let drive_share = match data.drive {
            Drive::Rwd => [0.0, 0.0, 0.5, 0.5],
            Drive::Fwd => [0.5, 0.5, 0.0, 0.0],
            Drive::Awd => [0.5 * s, 0.5 * s, 0.5 * (1.0 - s), 0.5 * (1.0 - s)],
        };
        let bf = data.brake_front_share;
        Ok(Vehicle {
            data,
            env,
            tyres: TyreModel::new(env.tyre),
            pos: [[a, tf], [a, -tf], [-b, tr], [-b, -tr]],
            pos_x: [a, a, -b, -b],
            pos_y: [tf, -tf, tr, -tr],
            drive_share,
            brake_share: [0.5 * bf, 0.5 * bf, 0.5 * (1.0 - bf), 0.5 * (1.0 - bf)],
            inv_j: 1.0 / data.j_wheel,
            inv_m: 1.0 / data.mass,
            inv_izz: 1.0 / data.izz,
            inv_ixx: 1.0 / data.ixx,
            inv_iyy: 1.0 / data.iyy,
            q_f: data.h_rc_f / data.track_f,
            q_r: data.h_rc_r / data.track_r,
            inv_tf: 1.0 / data.track_f,
            inv_tr: 1.0 / data.track_r,
            mg: data.mass * G,
            inv_l: 1.0 / l,
            wf_static: data.mass * G * data.lr / l,
            m_hp: data.mass * data.roll_arm(),
            m_h: data.mass * data.h_cg,
            k_roll: data.k_roll_f + data.k_roll_r,
            c_roll: data.c_roll_f + data.c_roll_r,
            half_rho_cda: 0.5 * env.rho_air * data.cda,
            roll_torque: data.f_roll * data.r_wheel,
        })
    }

    /// Wheel i's position relative to the CoG (x, y), m.
    pub fn wheel_position(&self, i: usize) -> [f64; 2] {
        self.pos[i]
    }

    /// The state at rest (or rolling straight at `v0` with the wheels spinning at v0/R),
    /// at (x0, y0) heading `yaw0`.
    pub fn initial_state(&self, x0: f64, y0: f64, yaw0: f64, v0: f64) -> [f64; N] {
        let mut y = [0.0; N];
        y[S_X] = x0;
        y[S_Y] = y0;
        y[S_YAW] = yaw0;
        y[S_VX] = v0;
        for i in 0..4 {
            y[S_OMEGA + i] = v0 / self.data.r_wheel;
        }
        y
    }

    /// The caliper torque of each wheel (pedal × max × share), N m.
    pub fn brake_torques(&self, u: &Inputs) -> [f64; 4] {
        let brake = u.brake.clamp(0.0, 1.0) * self.data.t_brake_max;
        core::array::from_fn(|i| brake * self.brake_share[i])
    }

    /// Clip the inputs and compute what stays constant over a step.
    pub fn prepare(&self, u: &Inputs) -> Prepared {
        let d = &self.data;
        let steer = u.steer.clamp(-d.steer_max, d.steer_max);
        let (sin_steer, cos_steer) = sin_cos_small(steer);
        let throttle = u.throttle.clamp(0.0, 1.0);
        Prepared {
            yaw_ref: 0.0,
            sin_yaw_ref: 0.0,
            cos_yaw_ref: 1.0,
            steer,
            sin_steer,
            cos_steer,
            drive_torque: throttle * d.t_drive_max,
            drive_power: throttle * d.p_drive_max,
            brake_torque: self.brake_torques(u),
            held: false,
            locked: [false; 4],
        }
    }

    /// Whether the brakes hold the car against the drive torque at standstill (on every wheel
    /// the caliper torque is at least the drive torque; true with neither pedal pressed).
    pub fn brakes_hold(&self, p: &Prepared) -> bool {
        let drive = p.standstill_drive(&self.drive_share);
        (0..4).all(|i| p.brake_torque[i] >= drive[i])
    }

    /// Whether the state is at rest within [`V_HOLD`] (every point of the car and every wheel
    /// circumference slower than V_HOLD).
    pub fn at_rest(&self, y: &[f64; N]) -> bool {
        let d = &self.data;
        let reach = d.lf.max(d.lr) + 0.5 * d.track_f.max(d.track_r);
        y[S_VX].abs() < V_HOLD
            && y[S_VY].abs() < V_HOLD
            && y[S_R].abs() * reach < V_HOLD
            && (0..4).all(|i| (y[S_OMEGA + i] * d.r_wheel).abs() < V_HOLD)
    }

    /// Drive torque of each wheel: throttle min(T_max, P_max / ω), ω the share-weighted
    /// driven wheel speed.
    #[inline]
    pub fn drive_torques(&self, y: &[f64; N], p: &Prepared) -> [f64; 4] {
        let share = &self.drive_share;
        let mut drive_torque = [0.0; 4];
        if p.drive_torque > 0.0 {
            let w_drive = share[0] * y[S_OMEGA].abs()
                + share[1] * y[S_OMEGA + 1].abs()
                + share[2] * y[S_OMEGA + 2].abs()
                + share[3] * y[S_OMEGA + 3].abs();
            let torque = if p.drive_power < p.drive_torque * w_drive {
                p.drive_power / w_drive
            } else {
                p.drive_torque
            };
            for i in 0..4 {
                drive_torque[i] = share[i] * torque;
            }
        }
        drive_torque
    }

    /// Derivatives and every algebraic quantity at state `y` with the raw inputs `u`.
    pub fn eval(&self, y: &[f64; N], u: &Inputs) -> Eval {
        self.eval_prepared(y, &self.prepare(u))
    }

    /// Derivatives and every algebraic quantity at state `y` with prepared inputs.
    #[inline]
    pub fn eval_prepared(&self, y: &[f64; N], p: &Prepared) -> Eval {
        let mut e = Eval::default();
        self.eval_into(y, p, &mut e);
        e
    }

    /// [`Vehicle::eval_prepared`] into `out` (the integrator's stages write their evaluation
    /// in place instead of copying it).
    #[inline]
    pub fn eval_into(&self, y: &[f64; N], p: &Prepared, out: &mut Eval) {
        let d = &self.data;
        let tyre = &self.env.tyre;
        let (vx, vy, r) = (y[S_VX], y[S_VY], y[S_R]);
        let (phi, phid, theta, thetad) = (y[S_ROLL], y[S_ROLLVEL], y[S_PITCH], y[S_PITCHVEL]);

        // steer angles: front δ - ε_f φ, rear ε_r φ
        let (sx, cx) = sin_cos_small(d.roll_steer_f * phi);
        let (sf, cf) = (
            p.sin_steer * cx - p.cos_steer * sx,
            p.cos_steer * cx + p.sin_steer * sx,
        );
        let (sr, cr) = sin_cos_small(d.roll_steer_r * phi);
        let sc = [(sf, cf), (sf, cf), (sr, cr), (sr, cr)];

        // slips and load-independent friction coefficients
        let rw = d.r_wheel;
        let mut kappa = [0.0; 4];
        let mut alpha = [0.0; 4];
        let mut mu = [[0.0; 2]; 4];
        let mut trail = [0.0; 4];
        if !p.held {
            // contact-point velocities in the wheel frames, four wheels at once
            let px = f64x4::from(self.pos_x);
            let py = f64x4::from(self.pos_y);
            let sv = f64x4::from([sf, sf, sr, sr]);
            let cv = f64x4::from([cf, cf, cr, cr]);
            let vxc = f64x4::splat(vx) - py * r;
            let vyc = f64x4::splat(vy) + px * r;
            let vxw = vxc * cv + vyc * sv;
            let vyw = vyc * cv - vxc * sv;
            // slip denominator: |v| above 2 v_eps, v_eps + v²/(4 v_eps) below (C¹)
            let a = vxw.abs();
            let den = a
                .cmp_ge(f64x4::splat(2.0 * V_EPS))
                .blend(a, vxw * vxw * (0.25 / V_EPS) + V_EPS);
            let inv = f64x4::ONE / den;
            let omega = f64x4::from([y[S_OMEGA], y[S_OMEGA + 1], y[S_OMEGA + 2], y[S_OMEGA + 3]]);
            kappa = ((omega * rw - vxw) * inv).to_array();
            alpha = self.tyres.atan4((-vyw * inv).to_array());
            let (mx, my, psi) = self.tyres.friction4(&kappa, &alpha);
            for i in 0..4 {
                mu[i] = [mx[i], my[i]];
                trail[i] = tyre.pneumatic_trail.trail(psi[i]);
            }
        }

        // vertical loads: longitudinal transfer through the pitch springs and dampers
        let pitch_moment = d.k_pitch * theta + d.c_pitch * thetad;
        let mg = self.mg;
        let wf = (self.wf_static + pitch_moment * self.inv_l).clamp(0.0, mg);
        let wr = mg - wf;
        // lateral transfer per axle: ΔF = q (g_l (W/2 - ΔF) + g_r (W/2 + ΔF)) + elastic,
        // g the body-frame lateral friction coefficient of a wheel, q = h_rc / track
        let g_lat = |i: usize| mu[i][0] * sc[i].0 + mu[i][1] * sc[i].1;
        let axle = |w: f64, gl: f64, gr: f64, q: f64, elastic: f64| {
            let half = 0.5 * w;
            let den = (1.0 - q * (gr - gl)).max(0.1);
            let df = ((q * (gl + gr) * half + elastic) / den).clamp(-half, half);
            (half - df, half + df)
        };
        let (fz_fl, fz_fr) = axle(
            wf,
            g_lat(FL),
            g_lat(FR),
            self.q_f,
            (d.k_roll_f * phi + d.c_roll_f * phid) * self.inv_tf,
        );
        let (fz_rl, fz_rr) = axle(
            wr,
            g_lat(RL),
            g_lat(RR),
            self.q_r,
            (d.k_roll_r * phi + d.c_roll_r * phid) * self.inv_tr,
        );
        let fz = [fz_fl, fz_fr, fz_rl, fz_rr];

        let share = &self.drive_share;
        let drive_torque = self.drive_torques(y, p);

        let mut dy = [0.0; N];
        let mut fx = [0.0; 4];
        let mut fy = [0.0; 4];
        let mut mz = [0.0; 4];
        let mut lifted = 0;
        let (mut sum_x, mut sum_y, mut sum_mz) = (0.0, 0.0, 0.0);
        for i in 0..4 {
            if fz[i] <= 0.0 {
                lifted += 1;
            }
            if p.held {
                continue;
            }
            let (s, c) = sc[i];
            fx[i] = fz[i] * mu[i][0];
            fy[i] = fz[i] * mu[i][1];
            mz[i] = 0.0 - trail[i] * fy[i];
            let bx = fx[i] * c - fy[i] * s;
            let by = fx[i] * s + fy[i] * c;
            let [px, py] = self.pos[i];
            sum_x += bx;
            sum_y += by;
            sum_mz += px * by - py * bx + mz[i];
            let w = y[S_OMEGA + i];
            let t_roll = self.roll_torque * fz[i] * sat(w * rw / V_ROLL);
            dy[S_OMEGA + i] = if p.locked[i] {
                0.0
            } else {
                (drive_torque[i] - p.brake_torque[i] * sat(w / OMEGA_BRAKE) - rw * fx[i] - t_roll)
                    * self.inv_j
            };
        }
        let (ax, ay) = if p.held {
            (0.0, 0.0)
        } else {
            let drag = self.half_rho_cda * vx * vx.abs();
            let ax = (sum_x - drag) * self.inv_m;
            let ay = sum_y * self.inv_m;
            let (sy, cy) = p.yaw_sin_cos(y[S_YAW]);
            dy[S_X] = vx * cy - vy * sy;
            dy[S_Y] = vx * sy + vy * cy;
            dy[S_YAW] = r;
            dy[S_VX] = ax + vy * r;
            dy[S_VY] = ay - vx * r;
            dy[S_R] = sum_mz * self.inv_izz;
            dy[S_DIST] = (vx * vx + vy * vy).sqrt();
            (ax, ay)
        };
        dy[S_ROLL] = phid;
        dy[S_ROLLVEL] =
            (self.m_hp * (ay + G * phi) - self.k_roll * phi - self.c_roll * phid) * self.inv_ixx;
        dy[S_PITCH] = thetad;
        dy[S_PITCHVEL] = (self.m_h * (G * theta - ax) - pitch_moment) * self.inv_iyy;

        *out = Eval {
            dy,
            ax,
            ay,
            fx,
            fy,
            fz,
            mz,
            kappa,
            alpha,
            brake_torque: p.brake_torque,
            drive_torque: if p.held {
                p.standstill_drive(share)
            } else {
                drive_torque
            },
            steer: p.steer,
            lifted,
        };
    }
}

/// The vehicle with inputs held, as an ODE. `seed`: the derivative already known at the
/// state the integration starts from (the evaluation the static-friction decisions made),
/// returned for the first evaluation when the state matches exactly.
///
/// The stages need only the derivatives: the rest of each [`Eval`] is not kept (the
/// compiler drops its stores).
pub struct VehicleOde<'a> {
    pub vehicle: &'a Vehicle,
    pub inputs: Prepared,
    pub seed: Option<([f64; N], [f64; N])>,
    first: Cell<bool>,
}

impl<'a> VehicleOde<'a> {
    pub fn new(vehicle: &'a Vehicle, inputs: Prepared) -> Self {
        VehicleOde {
            vehicle,
            inputs,
            seed: None,
            first: Cell::new(true),
        }
    }
}

impl ode::OdeSystem<N> for VehicleOde<'_> {
    #[inline]
    fn derivatives(&self, _t: f64, y: &[f64; N]) -> [f64; N] {
        if self.first.replace(false) {
            if let Some((ys, dy)) = &self.seed {
                if ys == y {
                    return *dy;
                }
            }
        }
        self.vehicle.eval_prepared(y, &self.inputs).dy
    }
}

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

#[cfg(test)]
mod tests;
