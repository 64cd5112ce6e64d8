//! The vehicle data set (the Audi R8 and BMW 5 presets, derived quantities and checks) and
//! the environment.

use super::*;
use checks::{check, non_negative, positive};
use serde::{Deserialize, Serialize};
use tyre::Tyre;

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
    /// suspension wheel rate of a front corner (spring at the wheel), N/m
    #[serde(default = "default_k_susp")]
    pub k_susp_f: f64,
    /// suspension wheel rate of a rear corner, N/m
    #[serde(default = "default_k_susp")]
    pub k_susp_r: f64,
    /// vertical stiffness of one tyre, N/m
    #[serde(default = "default_k_tyre")]
    pub k_tyre: f64,
    /// aerodynamic side force: its coefficient's slope in the air's side-slip angle times the
    /// frontal area, m²/rad (side force -½ ρ CyA V v_r, ≈ -q CyA β)
    #[serde(default)]
    pub cya: f64,
    /// aerodynamic yaw moment: its coefficient's slope times frontal area and wheelbase,
    /// m³/rad (yaw moment -½ ρ CnAL V v_r; > 0: the centre of pressure ahead of the CoG, the
    /// nose turns away from the wind)
    #[serde(default)]
    pub cnal: f64,
}

fn default_k_susp() -> f64 {
    VehicleData::BMW_5.k_susp_f
}

fn default_k_tyre() -> f64 {
    VehicleData::BMW_5.k_tyre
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
        k_susp_f: 36_000.0,
        k_susp_r: 46_000.0,
        k_tyre: 300_000.0,
        cya: 3.0,
        cnal: 1.6,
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
        k_susp_f: 24_000.0,
        k_susp_r: 30_000.0,
        k_tyre: 250_000.0,
        cya: 3.5,
        cnal: 2.6,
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

    /// Vertical rate of a corner, the suspension's wheel rate in series with the tyre,
    /// k_s k_t/(k_s + k_t), N/m: front (`front`) or rear. The wheel load rises by it times the
    /// road height under the wheel ([`crate::RoadContact`]).
    pub fn corner_rate(&self, front: bool) -> f64 {
        let ks = if front { self.k_susp_f } else { self.k_susp_r };
        ks * self.k_tyre / (ks + self.k_tyre)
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
        let must_be_positive = [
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
            ("k_susp_f", self.k_susp_f, "N/m"),
            ("k_susp_r", self.k_susp_r, "N/m"),
            ("k_tyre", self.k_tyre, "N/m"),
        ];
        for (name, v, unit) in must_be_positive {
            positive(name, v, unit)?;
        }
        let must_be_non_negative = [
            ("c_roll_f", self.c_roll_f, "N.m.s/rad"),
            ("c_roll_r", self.c_roll_r, "N.m.s/rad"),
            ("k_roll_f", self.k_roll_f, "N.m/rad"),
            ("k_roll_r", self.k_roll_r, "N.m/rad"),
            ("c_pitch", self.c_pitch, "N.m.s/rad"),
            ("T_drive_max", self.t_drive_max, "N.m"),
            ("P_drive_max", self.p_drive_max, "W"),
            ("T_brake_max", self.t_brake_max, "N.m"),
            ("CdA", self.cda, "m2"),
            ("CyA", self.cya, "m2/rad"),
            ("f_roll", self.f_roll, "1"),
        ];
        for (name, v, unit) in must_be_non_negative {
            non_negative(name, v, unit)?;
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
        checks::finite("CnAL", self.cnal, "m3/rad")?;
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

/// The environment: tyres on the road surface and air.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Environment {
    /// the front wheels' tyre on this road surface
    pub tyre: Tyre,
    /// the rear wheels' tyre on this road surface
    pub tyre_rear: Tyre,
    /// air density, kg/m³
    pub rho_air: f64,
}

impl Environment {
    pub const DRY: Environment = Environment::on(Tyre::on(tyre::MagicFormula::DRY_TARMAC));

    /// The same tyre on all four wheels, air density 1.2 kg/m³.
    pub const fn on(tyre: Tyre) -> Environment {
        Environment {
            tyre,
            tyre_rear: tyre,
            rho_air: 1.2,
        }
    }

    pub fn validate(&self) -> Result<(), String> {
        if !(self.rho_air.is_finite() && self.rho_air >= 0.0) {
            return Err(format!(
                "rho_air = {} kg/m3 is invalid: must be finite and >= 0",
                self.rho_air
            ));
        }
        self.tyre.validate()?;
        self.tyre_rear.validate()
    }
}
