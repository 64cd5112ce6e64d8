//! The equations of motion: loads, slips, tyre forces and the derivatives of the state.

use super::*;
use checks::clip;
use core::cell::Cell;
use serde::{Deserialize, Serialize};
use wide::{f64x4, CmpGe};

/// Driver inputs (clipped when used: throttle and brake to [0, 1], steer to ±steer_max) and
/// the road under the wheels.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// front road-wheel angle, rad, positive to the left
    pub steer: f64,
    pub throttle: f64,
    pub brake: f64,
    /// the road under the wheels ([`RoadContact::FLAT`]: flat, the tyres' own friction)
    #[serde(default)]
    pub road: RoadContact,
    /// the wind's velocity over the ground (global x, y), m/s
    #[serde(default)]
    pub wind: [f64; 2],
}

impl Default for Inputs {
    fn default() -> Self {
        Inputs {
            steer: 0.0,
            throttle: 0.0,
            brake: 0.0,
            road: RoadContact::FLAT,
            wind: [0.0; 2],
        }
    }
}

/// The road under each wheel (FL, FR, RL, RR) and under the car.
///
/// - `mu`: friction scale of the road under the wheel (MF-Tyre's λμ): the peak factors Dx, Dy
///   of the wheel's tyre are multiplied by it and B divided by it, so the peak force scales and
///   the slip stiffnesses stay (a wet or icy road makes the tyre slide earlier, not softer).
///   0 gives no force; >= 0.
/// - `zr`: road height under the wheel, m (positive: a bump). It compresses the corner's
///   vertical compliance (the suspension's wheel rate in series with the tyre,
///   [`VehicleData::corner_rate`]) with the body held where it is, so the wheel load rises by
///   k_c zr (down to 0: a dip can lift the wheel). The body has no heave state and the extra
///   loads make no roll or pitch moment: the model of an obstacle passed faster than the body
///   can follow (its heave period, about 1 s) but slower than the wheel hops (about 0.1 s).
/// - `grade`, `bank`: the road's slope under the car along the body's x axis (positive: nose
///   up) and y axis (positive: left side up), rad; gravity then pulls with -m g sin(grade)
///   along x and -m g sin(bank) along y (the loads keep m g: small angles). Roll and pitch
///   follow the tyre forces (the accelerations without gravity).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RoadContact {
    pub mu: [f64; 4],
    pub zr: [f64; 4],
    pub grade: f64,
    pub bank: f64,
}

impl Default for RoadContact {
    fn default() -> Self {
        RoadContact::FLAT
    }
}

impl RoadContact {
    /// Flat, level road with the tyres' own friction.
    pub const FLAT: RoadContact = RoadContact {
        mu: [1.0; 4],
        zr: [0.0; 4],
        grade: 0.0,
        bank: 0.0,
    };

    /// Checks the values, naming them as the Vehicle FMU's inputs (`mu_fl`, ..., `zr_rr`,
    /// `grade`, `bank`).
    pub fn validate(&self) -> Result<(), String> {
        // (checked at every step: the names are formatted only for a message)
        let fine = self.mu.iter().all(|m| m.is_finite() && *m >= 0.0)
            && self.zr.iter().all(|z| z.is_finite())
            && self.grade.abs() < 1.0
            && self.bank.abs() < 1.0;
        if fine {
            return Ok(());
        }
        const WHEELS: [&str; 4] = ["fl", "fr", "rl", "rr"];
        for (i, w) in WHEELS.iter().enumerate() {
            checks::non_negative(&format!("mu_{w}"), self.mu[i], "1")?;
            checks::finite(&format!("zr_{w}"), self.zr[i], "m")?;
        }
        for (name, v) in [("grade", self.grade), ("bank", self.bank)] {
            checks::check(name, v, "rad", v.abs() < 1.0, "must be in (-1, 1) rad")?;
        }
        Ok(())
    }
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
pub(crate) fn sat(x: f64) -> f64 {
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
pub(crate) fn sin_cos_small(x: f64) -> (f64, f64) {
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

/// Fixed-point passes between loads and friction for load-dependent tyres ([`Vehicle::eval_into`]).
pub const LOAD_PASSES: usize = 2;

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
    /// the road under the wheels
    pub road: RoadContact,
    /// `road.mu` is 1 everywhere (the tyres' own friction)
    unit_friction: bool,
    /// `road` is flat and level (no heights, grade or bank)
    level: bool,
    /// the wind over the ground (global x, y), m/s; `calm`: none
    pub wind: [f64; 2],
    calm: bool,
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
            && self.road == o.road
            && self.wind == o.wind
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
    /// vertical rate of each wheel's corner (VehicleData::corner_rate), N/m
    corner_rate: [f64; 4],
    /// ½ ρ CdA, ½ ρ, f_roll R
    half_rho_cda: f64,
    half_rho: f64,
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
            tyres: TyreModel::axles(env.tyre, env.tyre_rear),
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
            corner_rate: [
                data.corner_rate(true),
                data.corner_rate(true),
                data.corner_rate(false),
                data.corner_rate(false),
            ],
            half_rho_cda: 0.5 * env.rho_air * data.cda,
            half_rho: 0.5 * env.rho_air,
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
        let steer = clip(u.steer, -d.steer_max, d.steer_max);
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
            road: u.road,
            unit_friction: u.road.mu == [1.0; 4],
            level: u.road.zr == [0.0; 4] && u.road.grade == 0.0 && u.road.bank == 0.0,
            wind: u.wind,
            calm: u.wind == [0.0; 2],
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

        // slips and load-independent friction coefficients (the general path: friction that
        // depends on the load or on the road's friction scale, below)
        let general = !p.held && (self.tyres.load_dependent() || !p.unit_friction);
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
            if !general {
                let (mx, my, psi) = self.tyres.friction4(&kappa, &alpha);
                for i in 0..4 {
                    mu[i] = [mx[i], my[i]];
                    trail[i] = self.tyres.trail(i).trail(psi[i]);
                }
            }
        }

        // vertical loads: longitudinal transfer through the pitch springs and dampers
        let pitch_moment = d.k_pitch * theta + d.c_pitch * thetad;
        let mg = self.mg;
        let wf = clip(self.wf_static + pitch_moment * self.inv_l, 0.0, mg);
        let wr = mg - wf;
        // lateral transfer per axle: ΔF = q (g_l (W/2 - ΔF) + g_r (W/2 + ΔF)) + elastic,
        // g the body-frame lateral friction coefficient of a wheel, q = h_rc / track
        let elastic_f = (d.k_roll_f * phi + d.c_roll_f * phid) * self.inv_tf;
        let elastic_r = (d.k_roll_r * phi + d.c_roll_r * phid) * self.inv_tr;
        let ctx = LoadCtx {
            sc: &sc,
            wf,
            wr,
            elastic_f,
            elastic_r,
        };
        let mut fz = self.loads(&mu, &ctx, p);
        if general {
            self.general_friction(&kappa, &alpha, &mut mu, &mut trail, &mut fz, &ctx, p);
        }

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
        // the accelerations from the tyre forces and drag alone (the body's roll and pitch)
        let (mut spec_x, mut spec_y) = (0.0, 0.0);
        let (ax, ay) = if p.held {
            (0.0, 0.0)
        } else {
            let (sy, cy) = p.yaw_sin_cos(y[S_YAW]);
            let (mut ax, mut ay);
            if p.calm {
                let drag = self.half_rho_cda * vx * vx.abs();
                ax = (sum_x - drag) * self.inv_m;
                ay = sum_y * self.inv_m;
            } else {
                let (drag, side, moment) = self.wind_forces(vx, vy, sy, cy, p.wind);
                sum_mz += moment;
                ax = (sum_x - drag) * self.inv_m;
                ay = (sum_y + side) * self.inv_m;
            }
            (spec_x, spec_y) = (ax, sum_y * self.inv_m);
            if !p.level {
                // gravity on a sloped road: in the kinematic accelerations, not in the
                // forces on the sprung body (roll and pitch follow the tyre forces)
                ax -= G * p.road.grade.sin();
                ay -= G * p.road.bank.sin();
            }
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
        dy[S_ROLLVEL] = (self.m_hp * (spec_y + G * phi) - self.k_roll * phi - self.c_roll * phid)
            * self.inv_ixx;
        dy[S_PITCH] = thetad;
        dy[S_PITCHVEL] = (self.m_h * (G * theta - spec_x) - pitch_moment) * self.inv_iyy;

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

/// What the vertical loads of one evaluation depend on besides the friction coefficients.
struct LoadCtx<'a> {
    /// sine and cosine of each wheel's steer angle
    sc: &'a [(f64, f64); 4],
    /// axle loads (pitch transfer included), N
    wf: f64,
    wr: f64,
    /// elastic lateral transfer of each axle (roll stiffness and damping), N
    elastic_f: f64,
    elastic_r: f64,
}

impl Vehicle {
    /// The wheel loads for the friction coefficients `mu`: the lateral transfer per axle,
    /// ΔF = q (g_l (W/2 - ΔF) + g_r (W/2 + ΔF)) + elastic (g the body-frame lateral friction
    /// coefficient of a wheel, q = h_rc / track), then the road heights.
    #[inline(always)]
    fn loads(&self, mu: &[[f64; 2]; 4], c: &LoadCtx, p: &Prepared) -> [f64; 4] {
        let sc = c.sc;
        let g_lat = |i: usize| mu[i][0] * sc[i].0 + mu[i][1] * sc[i].1;
        let axle = |w: f64, gl: f64, gr: f64, q: f64, elastic: f64| {
            let half = 0.5 * w;
            let den = (1.0 - q * (gr - gl)).max(0.1);
            // `half` comes from the state: `clip`, not `clamp`, which panics on NaN
            let df = clip((q * (gl + gr) * half + elastic) / den, -half, half);
            (half - df, half + df)
        };
        let (fz_fl, fz_fr) = axle(c.wf, g_lat(FL), g_lat(FR), self.q_f, c.elastic_f);
        let (fz_rl, fz_rr) = axle(c.wr, g_lat(RL), g_lat(RR), self.q_r, c.elastic_r);
        let mut fz = [fz_fl, fz_fr, fz_rl, fz_rr];
        if !p.level {
            // the road height compresses the corner's compliance (RoadContact)
            for ((f, k), z) in fz.iter_mut().zip(self.corner_rate).zip(p.road.zr) {
                let v = *f + k * z;
                *f = if v < 0.0 { 0.0 } else { v };
            }
        }
        fz
    }

    /// Drag, side force and yaw moment of the air moving at `wind` (global x, y) over the
    /// ground, for the body velocity (vx, vy) at heading (sin, cos) = (sy, cy): the air's
    /// velocity relative to the car in the body frame (u_r, v_r), drag from u_r, side force
    /// and yaw moment from V v_r (≈ V² β, β the air's side slip). The side force acts at the
    /// CoG's height, so the body rolls with the tyre forces alone. (Out of line: still air
    /// never comes here.)
    #[cold]
    #[inline(never)]
    fn wind_forces(&self, vx: f64, vy: f64, sy: f64, cy: f64, wind: [f64; 2]) -> (f64, f64, f64) {
        let d = &self.data;
        let [wx, wy] = wind;
        let u_r = vx - (wx * cy + wy * sy);
        let v_r = vy - (wy * cy - wx * sy);
        let speed = (u_r * u_r + v_r * v_r).sqrt();
        (
            self.half_rho_cda * u_r * u_r.abs(),
            -self.half_rho * d.cya * speed * v_r,
            -self.half_rho * d.cnal * speed * v_r,
        )
    }

    /// Friction that depends on the loads (load-dependent tyres), which depend on it through
    /// the geometric transfer (a contraction by about q dμ/dFz Fz, a few %): from the loads
    /// without geometric transfer (μ = 0), fixed-point passes, then the forces from the
    /// friction at the last loads. Load-independent friction (only a road friction scale):
    /// one evaluation, then the loads from it exactly. (Out of line: the usual tyre on the
    /// usual road never comes here.)
    #[cold]
    #[inline(never)]
    #[allow(clippy::too_many_arguments)]
    fn general_friction(
        &self,
        kappa: &[f64; 4],
        alpha: &[f64; 4],
        mu: &mut [[f64; 2]; 4],
        trail: &mut [f64; 4],
        fz: &mut [f64; 4],
        c: &LoadCtx,
        p: &Prepared,
    ) {
        let load_dependent = self.tyres.load_dependent();
        let passes = if load_dependent { LOAD_PASSES } else { 0 };
        for pass in 0..=passes {
            let (mx, my, psi) = self.tyres.friction4_road(kappa, alpha, fz, &p.road.mu);
            for i in 0..4 {
                mu[i] = [mx[i], my[i]];
                trail[i] = self.tyres.trail(i).trail(psi[i]);
            }
            if pass < passes {
                *fz = self.loads(mu, c, p);
            }
        }
        if !load_dependent {
            *fz = self.loads(mu, c, p);
        }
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
