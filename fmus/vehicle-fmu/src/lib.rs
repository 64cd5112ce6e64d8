//! The `Vehicle` FMU (lab experiments 6–9): the CarMaker-style virtual vehicle — a
//! four-wheel handling model with roll, pitch, wheel spin and Magic Formula tyres, with
//! CarMaker's output names (`Car.ay`, `Car.roll`, `Car.Fzfl`, `Brake.Trq_FL_Tot`, ...).
//! Physics: the `vehicle` crate; this crate adapts it to FMI.
//!
//! Parameters: `preset` selects a built-in vehicle data set (`Audi_R8`, `BMW_5`) or
//! `Custom`, which uses the individual vehicle-data parameters (their start values are the
//! BMW_5 data). The environment (`surface`, `rho_air`) and the initial state (`x0`, `y0`,
//! `yaw0`, `v0`) are used whatever the preset.

use fmi2_export::{export_fmu, Context, DefaultExperiment, Model, ModelVariables, StepOutcome};
use serde::{Deserialize, Serialize};
use tyre::{CombinedSlip, LoadDependence, MagicFormula, PneumaticTrail, Tyre};
use vehicle::{Environment, Inputs, RoadContact, Simulation, VehicleData};

const DRY: MagicFormula = MagicFormula::DRY_TARMAC;

/// Specific gas constant of dry air, J/(kg K).
pub const R_AIR: f64 = 287.05;

fmi2_export::enumeration! {
    #[allow(non_camel_case_types)]
    pub enum Preset: "Vehicle data set: a built-in one, or Custom for the individual vehicle-data parameters" {
        Audi_R8 = 1: "Audi R8 V10 plus (type 4S, 2015), AWD: the car of lab experiment 7",
        BMW_5 = 2: "BMW 530i (G30, 2017), RWD: the car of lab experiments 8 and 9",
        Custom = 3: "the individual parameters mass, Ixx, ..., roll_steer_r",
    }
}

fmi2_export::enumeration! {
    pub enum Surface: "Road surface: the lab manual's Magic Formula coefficients B, C, D, E (both directions, all four tyres), or Custom for a tyre data set per axle" {
        DryTarmac = 1: "dry tarmac: B 10, C 1.9, D 1, E 0.97",
        WetTarmac = 2: "wet tarmac: B 12, C 2.3, D 0.82, E 1",
        Snow = 3: "snow: B 5, C 2, D 0.3, E 1",
        Ice = 4: "ice: B 4, C 2, D 0.1, E 1",
        Custom = 5: "the tyre data set of each axle: tyre_f.* on the front wheels, tyre_r.* on the rear wheels",
    }
}

fmi2_export::enumeration! {
    #[allow(clippy::upper_case_acronyms)]
    pub enum Drive: "Driven wheels (open differentials: equal torque left and right)" {
        RWD = 1: "rear-wheel drive",
        FWD = 2: "front-wheel drive",
        AWD = 3: "all-wheel drive, drive_front_share of the torque on the front axle",
    }
}

#[derive(ModelVariables, Clone, Serialize, Deserialize)]
pub struct Vehicle {
    /// Vehicle data set: Audi_R8 or BMW_5 use the built-in data and ignore the individual vehicle-data parameters (which are still checked); Custom uses them
    #[fmi(parameter, fixed, start = Preset::BMW_5)]
    pub preset: Preset,
    /// Vehicle mass incl. driver (> 0) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "mass", unit = "kg", start = VehicleData::BMW_5.mass)]
    pub mass: f64,
    /// Roll inertia of the body about its CoG (> 0) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "Ixx", unit = "kg.m2", start = VehicleData::BMW_5.ixx)]
    pub ixx: f64,
    /// Pitch inertia about the CoG (> 0) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "Iyy", unit = "kg.m2", start = VehicleData::BMW_5.iyy)]
    pub iyy: f64,
    /// Yaw inertia about the CoG (> 0) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "Izz", unit = "kg.m2", start = VehicleData::BMW_5.izz)]
    pub izz: f64,
    /// Distance CoG to front axle (> 0) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "lf", unit = "m", start = VehicleData::BMW_5.lf)]
    pub lf: f64,
    /// Distance CoG to rear axle (> 0); wheelbase = lf + lr [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "lr", unit = "m", start = VehicleData::BMW_5.lr)]
    pub lr: f64,
    /// Front track width (> 0) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "track_f", unit = "m", start = VehicleData::BMW_5.track_f)]
    pub track_f: f64,
    /// Rear track width (> 0) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "track_r", unit = "m", start = VehicleData::BMW_5.track_r)]
    pub track_r: f64,
    /// CoG height above ground (> 0) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "h_cg", unit = "m", start = VehicleData::BMW_5.h_cg)]
    pub h_cg: f64,
    /// Front roll-centre height (0 <= h_rc_f < h_cg) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "h_rc_f", unit = "m", start = VehicleData::BMW_5.h_rc_f)]
    pub h_rc_f: f64,
    /// Rear roll-centre height (0 <= h_rc_r < h_cg) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "h_rc_r", unit = "m", start = VehicleData::BMW_5.h_rc_r)]
    pub h_rc_r: f64,
    /// Front roll stiffness, springs + anti-roll bar (>= 0; k_roll_f + k_roll_r > m g h') [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "k_roll_f", unit = "N.m/rad", start = VehicleData::BMW_5.k_roll_f)]
    pub k_roll_f: f64,
    /// Rear roll stiffness, springs + anti-roll bar (>= 0) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "k_roll_r", unit = "N.m/rad", start = VehicleData::BMW_5.k_roll_r)]
    pub k_roll_r: f64,
    /// Front roll damping (>= 0) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "c_roll_f", unit = "N.m.s/rad", start = VehicleData::BMW_5.c_roll_f)]
    pub c_roll_f: f64,
    /// Rear roll damping (>= 0) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "c_roll_r", unit = "N.m.s/rad", start = VehicleData::BMW_5.c_roll_r)]
    pub c_roll_r: f64,
    /// Pitch stiffness of the suspension (> m g h_cg) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "k_pitch", unit = "N.m/rad", start = VehicleData::BMW_5.k_pitch)]
    pub k_pitch: f64,
    /// Pitch damping (>= 0) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "c_pitch", unit = "N.m.s/rad", start = VehicleData::BMW_5.c_pitch)]
    pub c_pitch: f64,
    /// Effective rolling radius of the wheels (> 0) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "r_wheel", unit = "m", start = VehicleData::BMW_5.r_wheel)]
    pub r_wheel: f64,
    /// Spin inertia of one wheel: tyre, rim, brake disc, hub (> 0) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "J_wheel", unit = "kg.m2", start = VehicleData::BMW_5.j_wheel)]
    pub j_wheel: f64,
    /// Driven wheels (Custom data set; start = BMW_5: RWD)
    #[fmi(parameter, fixed, start = Drive::RWD)]
    pub drive: Drive,
    /// Drive torque at the wheels at full throttle, all driven wheels together (>= 0) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "T_drive_max", unit = "N.m", start = VehicleData::BMW_5.t_drive_max)]
    pub t_drive_max: f64,
    /// Drive power at the wheels at full throttle: torque = throttle min(T_drive_max, P_drive_max/omega) (>= 0) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "P_drive_max", unit = "W", start = VehicleData::BMW_5.p_drive_max)]
    pub p_drive_max: f64,
    /// Share of the drive torque on the front axle when drive = AWD (0..1) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "drive_front_share", unit = "1", start = VehicleData::BMW_5.drive_front_share)]
    pub drive_front_share: f64,
    /// Brake torque at full pedal, all wheels together (>= 0) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "T_brake_max", unit = "N.m", start = VehicleData::BMW_5.t_brake_max)]
    pub t_brake_max: f64,
    /// Share of the brake torque on the front axle (0..1), split equally left/right [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "brake_front_share", unit = "1", start = VehicleData::BMW_5.brake_front_share)]
    pub brake_front_share: f64,
    /// Aerodynamic drag coefficient times frontal area (>= 0) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "CdA", unit = "m2", start = VehicleData::BMW_5.cda)]
    pub cda: f64,
    /// Rolling resistance coefficient (>= 0) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "f_roll", unit = "1", start = VehicleData::BMW_5.f_roll)]
    pub f_roll: f64,
    /// Suspension wheel rate of a front corner (spring rate at the wheel), > 0; with k_tyre it sets how a road height under the wheel loads it [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "k_susp_f", unit = "N/m", start = VehicleData::BMW_5.k_susp_f)]
    pub k_susp_f: f64,
    /// Suspension wheel rate of a rear corner, > 0 [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "k_susp_r", unit = "N/m", start = VehicleData::BMW_5.k_susp_r)]
    pub k_susp_r: f64,
    /// Vertical stiffness of one tyre, > 0: a corner's rate is k_susp k_tyre / (k_susp + k_tyre) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "k_tyre", unit = "N/m", start = VehicleData::BMW_5.k_tyre)]
    pub k_tyre: f64,
    /// Aerodynamic side force: slope of its coefficient in the air's side-slip angle times frontal area, >= 0: side force -0.5 rho CyA V v_r (about -q CyA beta) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "CyA", unit = "m2/rad", start = VehicleData::BMW_5.cya)]
    pub cya: f64,
    /// Aerodynamic yaw moment: slope of its coefficient times frontal area and wheelbase (> 0: centre of pressure ahead of the CoG, the nose turns away from the wind): yaw moment -0.5 rho CnAL V v_r [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "CnAL", unit = "m3/rad", start = VehicleData::BMW_5.cnal)]
    pub cnal: f64,
    /// Road-wheel steer angle limit: steer is clipped to +-steer_max (0 < steer_max < 1.5) [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "steer_max", unit = "rad", start = VehicleData::BMW_5.steer_max)]
    pub steer_max: f64,
    /// Front roll steer: the front wheels steer by -roll_steer_f * roll (> 0: roll understeer), |.| <= 1 [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "roll_steer_f", unit = "1", start = VehicleData::BMW_5.roll_steer_f)]
    pub roll_steer_f: f64,
    /// Rear roll steer: the rear wheels steer by +roll_steer_r * roll (> 0: roll understeer), |.| <= 1 [Custom data set; start = BMW_5]
    #[fmi(parameter, fixed, name = "roll_steer_r", unit = "1", start = VehicleData::BMW_5.roll_steer_r)]
    pub roll_steer_r: f64,
    /// Road surface of all four tyres (used with every preset); Custom: the tyre data sets tyre_f.* and tyre_r.*
    #[fmi(parameter, fixed, start = Surface::DryTarmac)]
    pub surface: Surface,
    /// Tyre data set, front axle: Longitudinal stiffness factor Bx (> 0) [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_f.Bx", unit = "1", start = DRY.b)]
    pub tyre_f_b_x: f64,
    /// Tyre data set, front axle: Longitudinal shape factor Cx (> 1: the curve must have a peak) [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_f.Cx", unit = "1", start = DRY.c)]
    pub tyre_f_c_x: f64,
    /// Tyre data set, front axle: Longitudinal peak factor Dx at the nominal load Fz0 (peak friction coefficient, > 0) [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_f.Dx", unit = "1", start = DRY.d)]
    pub tyre_f_d_x: f64,
    /// Tyre data set, front axle: Longitudinal curvature factor Ex (<= 1) [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_f.Ex", unit = "1", start = DRY.e)]
    pub tyre_f_e_x: f64,
    /// Tyre data set, front axle: Lateral stiffness factor By (> 0); cornering stiffness at Fz0 = By Cy Dy Fz0 [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_f.By", unit = "1", start = DRY.b)]
    pub tyre_f_b_y: f64,
    /// Tyre data set, front axle: Lateral shape factor Cy (> 1: the curve must have a peak) [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_f.Cy", unit = "1", start = DRY.c)]
    pub tyre_f_c_y: f64,
    /// Tyre data set, front axle: Lateral peak factor Dy at the nominal load Fz0 (peak friction coefficient, > 0) [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_f.Dy", unit = "1", start = DRY.d)]
    pub tyre_f_d_y: f64,
    /// Tyre data set, front axle: Lateral curvature factor Ey (<= 1) [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_f.Ey", unit = "1", start = DRY.e)]
    pub tyre_f_e_y: f64,
    /// Tyre data set, front axle: Nominal load Fz0 of the load dependence (> 0) [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_f.Fz0", unit = "N", start = LoadDependence::NONE.fz0)]
    pub tyre_f_fz0: f64,
    /// Tyre data set, front axle: Load sensitivity of Dx: Dx(Fz) = Dx (1 + dDx (Fz - Fz0)/Fz0), the peak force held beyond its maximum; in [-1, 0], 0: none [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_f.dDx", unit = "1", start = 0.0, min = -1.0, max = 0.0)]
    pub tyre_f_d_dx: f64,
    /// Tyre data set, front axle: Load sensitivity of Dy: Dy(Fz) = Dy (1 + dDy (Fz - Fz0)/Fz0), the peak force held beyond its maximum; in [-1, 0], 0: none [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_f.dDy", unit = "1", start = 0.0, min = -1.0, max = 0.0)]
    pub tyre_f_d_dy: f64,
    /// Tyre data set, front axle: Load sensitivity of the longitudinal slip stiffness: K(Fz) = Bx Cx Dx Fz (1 + dKx (Fz - Fz0)/Fz0); in [-1, 0], 0: none [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_f.dKx", unit = "1", start = 0.0, min = -1.0, max = 0.0)]
    pub tyre_f_d_kx: f64,
    /// Tyre data set, front axle: Load sensitivity of the cornering stiffness: K(Fz) = By Cy Dy Fz (1 + dKy (Fz - Fz0)/Fz0); in [-1, 0], 0: none [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_f.dKy", unit = "1", start = 0.0, min = -1.0, max = 0.0)]
    pub tyre_f_d_ky: f64,
    /// Tyre data set, front axle: Pneumatic trail at zero slip (brush model; Mz = -t Fy), >= 0 [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_f.t0", unit = "m", start = PneumaticTrail::DEFAULT.t0)]
    pub tyre_f_t0: f64,
    /// Tyre data set, rear axle: Longitudinal stiffness factor Bx (> 0) [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_r.Bx", unit = "1", start = DRY.b)]
    pub tyre_r_b_x: f64,
    /// Tyre data set, rear axle: Longitudinal shape factor Cx (> 1: the curve must have a peak) [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_r.Cx", unit = "1", start = DRY.c)]
    pub tyre_r_c_x: f64,
    /// Tyre data set, rear axle: Longitudinal peak factor Dx at the nominal load Fz0 (peak friction coefficient, > 0) [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_r.Dx", unit = "1", start = DRY.d)]
    pub tyre_r_d_x: f64,
    /// Tyre data set, rear axle: Longitudinal curvature factor Ex (<= 1) [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_r.Ex", unit = "1", start = DRY.e)]
    pub tyre_r_e_x: f64,
    /// Tyre data set, rear axle: Lateral stiffness factor By (> 0); cornering stiffness at Fz0 = By Cy Dy Fz0 [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_r.By", unit = "1", start = DRY.b)]
    pub tyre_r_b_y: f64,
    /// Tyre data set, rear axle: Lateral shape factor Cy (> 1: the curve must have a peak) [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_r.Cy", unit = "1", start = DRY.c)]
    pub tyre_r_c_y: f64,
    /// Tyre data set, rear axle: Lateral peak factor Dy at the nominal load Fz0 (peak friction coefficient, > 0) [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_r.Dy", unit = "1", start = DRY.d)]
    pub tyre_r_d_y: f64,
    /// Tyre data set, rear axle: Lateral curvature factor Ey (<= 1) [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_r.Ey", unit = "1", start = DRY.e)]
    pub tyre_r_e_y: f64,
    /// Tyre data set, rear axle: Nominal load Fz0 of the load dependence (> 0) [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_r.Fz0", unit = "N", start = LoadDependence::NONE.fz0)]
    pub tyre_r_fz0: f64,
    /// Tyre data set, rear axle: Load sensitivity of Dx: Dx(Fz) = Dx (1 + dDx (Fz - Fz0)/Fz0), the peak force held beyond its maximum; in [-1, 0], 0: none [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_r.dDx", unit = "1", start = 0.0, min = -1.0, max = 0.0)]
    pub tyre_r_d_dx: f64,
    /// Tyre data set, rear axle: Load sensitivity of Dy: Dy(Fz) = Dy (1 + dDy (Fz - Fz0)/Fz0), the peak force held beyond its maximum; in [-1, 0], 0: none [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_r.dDy", unit = "1", start = 0.0, min = -1.0, max = 0.0)]
    pub tyre_r_d_dy: f64,
    /// Tyre data set, rear axle: Load sensitivity of the longitudinal slip stiffness: K(Fz) = Bx Cx Dx Fz (1 + dKx (Fz - Fz0)/Fz0); in [-1, 0], 0: none [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_r.dKx", unit = "1", start = 0.0, min = -1.0, max = 0.0)]
    pub tyre_r_d_kx: f64,
    /// Tyre data set, rear axle: Load sensitivity of the cornering stiffness: K(Fz) = By Cy Dy Fz (1 + dKy (Fz - Fz0)/Fz0); in [-1, 0], 0: none [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_r.dKy", unit = "1", start = 0.0, min = -1.0, max = 0.0)]
    pub tyre_r_d_ky: f64,
    /// Tyre data set, rear axle: Pneumatic trail at zero slip (brush model; Mz = -t Fy), >= 0 [used when surface = Custom]
    #[fmi(parameter, fixed, name = "tyre_r.t0", unit = "m", start = PneumaticTrail::DEFAULT.t0)]
    pub tyre_r_t0: f64,
    /// Air density (used with every preset), >= 0; ignored when air_from_state
    #[fmi(parameter, fixed, unit = "kg/m3", start = 1.2)]
    pub rho_air: f64,
    /// Take the air density from T_air and p_air (ideal gas, dry air: rho = p_air / (287.05 T_air)) instead of rho_air
    #[fmi(parameter, fixed, start = false)]
    pub air_from_state: bool,
    /// Air temperature (> 0), used when air_from_state
    #[fmi(parameter, fixed, name = "T_air", unit = "K", start = 293.15)]
    pub t_air: f64,
    /// Air pressure (> 0), used when air_from_state
    #[fmi(parameter, fixed, unit = "Pa", start = 101325.0)]
    pub p_air: f64,
    /// Air density in use (rho_air, or p_air / (287.05 T_air))
    #[fmi(calculated_parameter, fixed, name = "rho_air_used", unit = "kg/m3")]
    pub rho_air_used: f64,
    /// Initial x position of the CoG (global frame)
    #[fmi(parameter, fixed, unit = "m", start = 0.0)]
    pub x0: f64,
    /// Initial y position of the CoG (global frame)
    #[fmi(parameter, fixed, unit = "m", start = 0.0)]
    pub y0: f64,
    /// Initial heading (yaw angle, counter-clockwise from the global x axis)
    #[fmi(parameter, fixed, unit = "rad", start = 0.0)]
    pub yaw0: f64,
    /// Initial forward speed; the wheels start spinning at v0 / r_wheel
    #[fmi(parameter, fixed, unit = "m/s", start = 0.0)]
    pub v0: f64,

    /// Front road-wheel steer angle, positive = left turn (clipped to +-steer_max)
    #[fmi(input, unit = "rad", start = 0.0)]
    pub steer: f64,
    /// Accelerator pedal 0..1 (clipped)
    #[fmi(input, unit = "1", start = 0.0)]
    pub throttle: f64,
    /// Brake pedal 0..1 (clipped): brake torque = brake * T_brake_max, split by brake_front_share
    #[fmi(input, unit = "1", start = 0.0)]
    pub brake: f64,
    /// Road friction scale under the front left wheel (>= 0; 1: the tyre's own friction): its peak factors Dx, Dy times it, B divided by it (MF-Tyre's lambda_mu: the peak force scales, the slip stiffness stays)
    #[fmi(input, unit = "1", start = 1.0, min = 0.0)]
    pub mu_fl: f64,
    /// Road friction scale under the front right wheel (>= 0; 1: the tyre's own friction): its peak factors Dx, Dy times it, B divided by it (MF-Tyre's lambda_mu: the peak force scales, the slip stiffness stays)
    #[fmi(input, unit = "1", start = 1.0, min = 0.0)]
    pub mu_fr: f64,
    /// Road friction scale under the rear left wheel (>= 0; 1: the tyre's own friction): its peak factors Dx, Dy times it, B divided by it (MF-Tyre's lambda_mu: the peak force scales, the slip stiffness stays)
    #[fmi(input, unit = "1", start = 1.0, min = 0.0)]
    pub mu_rl: f64,
    /// Road friction scale under the rear right wheel (>= 0; 1: the tyre's own friction): its peak factors Dx, Dy times it, B divided by it (MF-Tyre's lambda_mu: the peak force scales, the slip stiffness stays)
    #[fmi(input, unit = "1", start = 1.0, min = 0.0)]
    pub mu_rr: f64,
    /// Road height under the front left wheel (positive: a bump): the wheel load rises by k_susp k_tyre/(k_susp + k_tyre) times it, the body not following (no heave state; a dip can lift the wheel)
    #[fmi(input, unit = "m", start = 0.0)]
    pub zr_fl: f64,
    /// Road height under the front right wheel (positive: a bump): the wheel load rises by k_susp k_tyre/(k_susp + k_tyre) times it, the body not following (no heave state; a dip can lift the wheel)
    #[fmi(input, unit = "m", start = 0.0)]
    pub zr_fr: f64,
    /// Road height under the rear left wheel (positive: a bump): the wheel load rises by k_susp k_tyre/(k_susp + k_tyre) times it, the body not following (no heave state; a dip can lift the wheel)
    #[fmi(input, unit = "m", start = 0.0)]
    pub zr_rl: f64,
    /// Road height under the rear right wheel (positive: a bump): the wheel load rises by k_susp k_tyre/(k_susp + k_tyre) times it, the body not following (no heave state; a dip can lift the wheel)
    #[fmi(input, unit = "m", start = 0.0)]
    pub zr_rr: f64,
    /// Wind speed over the ground (>= 0)
    #[fmi(input, unit = "m/s", start = 0.0, min = 0.0)]
    pub wind_speed: f64,
    /// Direction the wind blows towards, global frame, counter-clockwise from +x (-pi/2: a wind from the left of a car heading +x)
    #[fmi(input, unit = "rad", start = 0.0)]
    pub wind_direction: f64,
    /// Road slope under the car along the body x axis (positive: nose up), |.| < 1: gravity adds -g sin(grade) to Car.ax
    #[fmi(input, unit = "rad", start = 0.0)]
    pub grade: f64,
    /// Road slope under the car along the body y axis (positive: left side up, a crossfall), |.| < 1: gravity adds -g sin(bank) to Car.ay
    #[fmi(input, unit = "rad", start = 0.0)]
    pub bank: f64,

    /// Global x position of the CoG
    #[fmi(output, name = "Car.x", unit = "m", depends_on = "")]
    pub car_x: f64,
    /// Global y position of the CoG
    #[fmi(output, name = "Car.y", unit = "m", depends_on = "")]
    pub car_y: f64,
    /// Yaw angle (heading), counter-clockwise from the global x axis; continuous (not wrapped to +-pi)
    #[fmi(output, name = "Car.Yaw", unit = "rad", depends_on = "")]
    pub car_yaw: f64,
    /// Speed magnitude sqrt(vx^2 + vy^2)
    #[fmi(output, name = "Car.v", unit = "m/s", depends_on = "")]
    pub car_v: f64,
    /// Longitudinal velocity of the CoG, body frame
    #[fmi(output, name = "Car.vx", unit = "m/s", depends_on = "")]
    pub car_vx: f64,
    /// Lateral velocity of the CoG, body frame (positive to the left)
    #[fmi(output, name = "Car.vy", unit = "m/s", depends_on = "")]
    pub car_vy: f64,
    /// Longitudinal acceleration of the CoG, body frame: vx' - vy r
    #[fmi(
        output,
        name = "Car.ax",
        unit = "m/s2",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr grade"
    )]
    pub car_ax: f64,
    /// Lateral acceleration of the CoG, body frame, incl. centripetal: vy' + vx r
    #[fmi(
        output,
        name = "Car.ay",
        unit = "m/s2",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr bank"
    )]
    pub car_ay: f64,
    /// Yaw rate r (positive to the left)
    #[fmi(output, name = "Car.YawRate", unit = "rad/s", depends_on = "")]
    pub car_yaw_rate: f64,
    /// Body side slip angle atan2(vy, vx)
    #[fmi(output, name = "Car.SideSlip", unit = "rad", depends_on = "")]
    pub car_side_slip: f64,
    /// Roll angle of the body (positive: right side down, i.e. positive in a left turn)
    #[fmi(output, name = "Car.roll", unit = "rad", depends_on = "")]
    pub car_roll: f64,
    /// Roll rate of the body
    #[fmi(output, name = "Car.rollvel", unit = "rad/s", depends_on = "")]
    pub car_rollvel: f64,
    /// Pitch angle of the body (positive: nose down, i.e. positive when braking)
    #[fmi(output, name = "Car.pitch", unit = "rad", depends_on = "")]
    pub car_pitch: f64,
    /// Pitch rate of the body
    #[fmi(output, name = "Car.pitchvel", unit = "rad/s", depends_on = "")]
    pub car_pitchvel: f64,
    /// Distance travelled (integral of Car.v)
    #[fmi(output, name = "Car.Distance", unit = "m", depends_on = "")]
    pub car_distance: f64,
    /// Longitudinal tyre force, front left, wheel frame (positive: driving)
    #[fmi(
        output,
        name = "Car.Fxfl",
        unit = "N",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub fx_fl: f64,
    /// Longitudinal tyre force, front right, wheel frame (positive: driving)
    #[fmi(
        output,
        name = "Car.Fxfr",
        unit = "N",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub fx_fr: f64,
    /// Longitudinal tyre force, rear left, wheel frame (positive: driving)
    #[fmi(
        output,
        name = "Car.Fxrl",
        unit = "N",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub fx_rl: f64,
    /// Longitudinal tyre force, rear right, wheel frame (positive: driving)
    #[fmi(
        output,
        name = "Car.Fxrr",
        unit = "N",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub fx_rr: f64,
    /// Lateral tyre force, front left, wheel frame (positive: to the left)
    #[fmi(
        output,
        name = "Car.Fyfl",
        unit = "N",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub fy_fl: f64,
    /// Lateral tyre force, front right, wheel frame (positive: to the left)
    #[fmi(
        output,
        name = "Car.Fyfr",
        unit = "N",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub fy_fr: f64,
    /// Lateral tyre force, rear left, wheel frame (positive: to the left)
    #[fmi(
        output,
        name = "Car.Fyrl",
        unit = "N",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub fy_rl: f64,
    /// Lateral tyre force, rear right, wheel frame (positive: to the left)
    #[fmi(
        output,
        name = "Car.Fyrr",
        unit = "N",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub fy_rr: f64,
    /// Vertical tyre load, front left (0: wheel lifted)
    #[fmi(
        output,
        name = "Car.Fzfl",
        unit = "N",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub fz_fl: f64,
    /// Vertical tyre load, front right (0: wheel lifted)
    #[fmi(
        output,
        name = "Car.Fzfr",
        unit = "N",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub fz_fr: f64,
    /// Vertical tyre load, rear left (0: wheel lifted)
    #[fmi(
        output,
        name = "Car.Fzrl",
        unit = "N",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub fz_rl: f64,
    /// Vertical tyre load, rear right (0: wheel lifted)
    #[fmi(
        output,
        name = "Car.Fzrr",
        unit = "N",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub fz_rr: f64,
    /// Wheel spin speed, front left
    #[fmi(output, name = "Car.WheelSpd_FL", unit = "rad/s", depends_on = "")]
    pub wheel_spd_fl: f64,
    /// Wheel spin speed, front right
    #[fmi(output, name = "Car.WheelSpd_FR", unit = "rad/s", depends_on = "")]
    pub wheel_spd_fr: f64,
    /// Wheel spin speed, rear left
    #[fmi(output, name = "Car.WheelSpd_RL", unit = "rad/s", depends_on = "")]
    pub wheel_spd_rl: f64,
    /// Wheel spin speed, rear right
    #[fmi(output, name = "Car.WheelSpd_RR", unit = "rad/s", depends_on = "")]
    pub wheel_spd_rr: f64,
    /// Longitudinal slip kappa = (omega r - v_x)/V, front left (positive: driving, -1: locked)
    #[fmi(
        output,
        name = "Car.LongSlipFL",
        unit = "1",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub long_slip_fl: f64,
    /// Longitudinal slip kappa = (omega r - v_x)/V, front right (positive: driving, -1: locked)
    #[fmi(
        output,
        name = "Car.LongSlipFR",
        unit = "1",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub long_slip_fr: f64,
    /// Longitudinal slip kappa = (omega r - v_x)/V, rear left (positive: driving, -1: locked)
    #[fmi(
        output,
        name = "Car.LongSlipRL",
        unit = "1",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub long_slip_rl: f64,
    /// Longitudinal slip kappa = (omega r - v_x)/V, rear right (positive: driving, -1: locked)
    #[fmi(
        output,
        name = "Car.LongSlipRR",
        unit = "1",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub long_slip_rr: f64,
    /// Slip angle alpha = atan(-v_y/V), front left (positive gives positive Fy)
    #[fmi(
        output,
        name = "Car.SlipAngleFL",
        unit = "rad",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub slip_angle_fl: f64,
    /// Slip angle alpha = atan(-v_y/V), front right (positive gives positive Fy)
    #[fmi(
        output,
        name = "Car.SlipAngleFR",
        unit = "rad",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub slip_angle_fr: f64,
    /// Slip angle alpha = atan(-v_y/V), rear left (positive gives positive Fy)
    #[fmi(
        output,
        name = "Car.SlipAngleRL",
        unit = "rad",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub slip_angle_rl: f64,
    /// Slip angle alpha = atan(-v_y/V), rear right (positive gives positive Fy)
    #[fmi(
        output,
        name = "Car.SlipAngleRR",
        unit = "rad",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub slip_angle_rr: f64,
    /// Brake (caliper) torque, front left: brake * T_brake_max * axle share / 2 (>= 0)
    #[fmi(output, name = "Brake.Trq_FL_Tot", unit = "N.m", depends_on = "brake")]
    pub brake_trq_fl: f64,
    /// Brake (caliper) torque, front right: brake * T_brake_max * axle share / 2 (>= 0)
    #[fmi(output, name = "Brake.Trq_FR_Tot", unit = "N.m", depends_on = "brake")]
    pub brake_trq_fr: f64,
    /// Brake (caliper) torque, rear left: brake * T_brake_max * axle share / 2 (>= 0)
    #[fmi(output, name = "Brake.Trq_RL_Tot", unit = "N.m", depends_on = "brake")]
    pub brake_trq_rl: f64,
    /// Brake (caliper) torque, rear right: brake * T_brake_max * axle share / 2 (>= 0)
    #[fmi(output, name = "Brake.Trq_RR_Tot", unit = "N.m", depends_on = "brake")]
    pub brake_trq_rr: f64,
    /// Number of wheels lifted off the ground (Fz = 0) now
    #[fmi(
        output,
        name = "Car.WheelLift",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub wheel_lift: i32,
    /// Largest Car.WheelLift seen at any communication point since initialization
    #[fmi(
        output,
        name = "Car.WheelLiftMax",
        depends_on = "steer mu_fl mu_fr mu_rl mu_rr zr_fl zr_fr zr_rl zr_rr"
    )]
    pub wheel_lift_max: i32,

    /// Wheelbase lf + lr of the data set in use
    #[fmi(calculated_parameter, fixed, unit = "m")]
    pub wheelbase: f64,
    /// Static load of one front wheel, m g lr / (2 L)
    #[fmi(calculated_parameter, fixed, name = "Fz_static_f", unit = "N")]
    pub fz_static_f: f64,
    /// Static load of one rear wheel, m g lf / (2 L)
    #[fmi(calculated_parameter, fixed, name = "Fz_static_r", unit = "N")]
    pub fz_static_r: f64,
    /// Static stability factor (track_f + track_r) / (4 h_cg): rigid-vehicle rollover threshold in g
    #[fmi(calculated_parameter, fixed, name = "SSF", unit = "1")]
    pub ssf: f64,
    /// Quasi-steady lateral acceleration at which the first inner wheel lifts (roll and roll centres included)
    #[fmi(calculated_parameter, fixed, unit = "m/s2")]
    pub ay_lift: f64,
    /// Steady-state roll angle at ay = 1 g: m g h' / (k_roll_f + k_roll_r - m g h')
    #[fmi(calculated_parameter, fixed, unit = "rad")]
    pub roll_per_g: f64,
    /// Understeer gradient of the linear single-track model at 1 g: steer - L/R at ay = 1 g (tyres with trail, roll steer)
    #[fmi(calculated_parameter, fixed, unit = "rad")]
    pub understeer_per_g: f64,

    /// The simulation (vehicle, state, integrator), created at initialization.
    sim: Option<Simulation>,
    /// The outputs from the tyre forces (everything but states and brake torques) are behind
    /// the state: computed when read ([`Model::outputs_requested`]), since an evaluation of
    /// the model costs as much as a third of a step.
    stale: bool,
    /// Car.SideSlip (an atan2) is behind the state likewise
    side_slip_stale: bool,
    /// by value reference - 1: which of the above the variable needs (built on first use)
    #[serde(skip)]
    lazy: Vec<Lazy>,
}

/// What reading a variable needs first.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Lazy {
    Nothing,
    SideSlip,
    Evaluation,
}

/// The outputs that need an evaluation of the model (tyre forces, slips, accelerations,
/// wheel lift); the others are states or follow from the inputs alone.
const EVALUATED: &[&str] = &[
    "Car.ax",
    "Car.ay",
    "Car.Fxfl",
    "Car.Fxfr",
    "Car.Fxrl",
    "Car.Fxrr",
    "Car.Fyfl",
    "Car.Fyfr",
    "Car.Fyrl",
    "Car.Fyrr",
    "Car.Fzfl",
    "Car.Fzfr",
    "Car.Fzrl",
    "Car.Fzrr",
    "Car.LongSlipFL",
    "Car.LongSlipFR",
    "Car.LongSlipRL",
    "Car.LongSlipRR",
    "Car.SlipAngleFL",
    "Car.SlipAngleFR",
    "Car.SlipAngleRL",
    "Car.SlipAngleRR",
    "Car.WheelLift",
    "Car.WheelLiftMax",
];

impl Model for Vehicle {
    const MODEL_IDENTIFIER: &'static str = "Vehicle";
    const DESCRIPTION: &'static str =
        "CarMaker-style virtual vehicle (lab experiments 6-9): four-wheel handling model with roll, pitch, wheel spin, Magic Formula tyres, load transfer; Audi_R8 / BMW_5 / Custom data sets";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(10.0);
    const DOCUMENTATION: &'static str = include_str!("../documentation.html");

    fn validate(&self) -> Result<(), String> {
        // the Custom data are checked whatever the preset: a bad value is a mistake even while unused
        self.custom().validate()?;
        // the tyre data sets likewise, by their variables' names
        self.tyre_data_set(true).validate_data_set("tyre_f.")?;
        self.tyre_data_set(false).validate_data_set("tyre_r.")?;
        for (name, v, unit) in [("T_air", self.t_air, "K"), ("p_air", self.p_air, "Pa")] {
            fmi2_export::checks::positive(name, v, unit)?;
        }
        self.environment().validate()?;
        for (name, v, unit) in [
            ("x0", self.x0, "m"),
            ("y0", self.y0, "m"),
            ("yaw0", self.yaw0, "rad"),
            ("v0", self.v0, "m/s"),
        ] {
            if !v.is_finite() {
                return Err(format!("{name} = {v} {unit} is invalid: must be finite"));
            }
        }
        Ok(())
    }

    fn initialize(&mut self, ctx: &Context) -> Result<(), String> {
        let data = self.data();
        let env = self.environment();
        let model = vehicle::Vehicle::new(data, env)?;
        let y = model.initial_state(self.x0, self.y0, self.yaw0, self.v0);
        let mut sim = Simulation::new(model, y, ctx.relative_tolerance(vehicle::RTOL));
        sim.time = ctx.start_time;
        self.sim = Some(sim);
        self.wheelbase = data.wheelbase();
        self.fz_static_f = data.fz_static_front();
        self.fz_static_r = data.fz_static_rear();
        self.ssf = (data.track_f + data.track_r) / (4.0 * data.h_cg);
        self.ay_lift = data.lift_lateral_acceleration();
        self.roll_per_g = data.roll_gradient() * vehicle::G;
        self.understeer_per_g = understeer_gradient(&data, &env) * vehicle::G;
        self.rho_air_used = env.rho_air;
        self.update_outputs(ctx.start_time);
        Ok(())
    }

    fn update_outputs(&mut self, _time: f64) {
        let inputs = self.inputs();
        let Some(sim) = &self.sim else { return };
        let y = sim.state;
        use vehicle::*;
        self.car_x = y[S_X];
        self.car_y = y[S_Y];
        self.car_yaw = y[S_YAW];
        self.car_vx = y[S_VX];
        self.car_vy = y[S_VY];
        self.car_v = (y[S_VX] * y[S_VX] + y[S_VY] * y[S_VY]).sqrt();
        self.car_yaw_rate = y[S_R];
        self.car_roll = y[S_ROLL];
        self.car_rollvel = y[S_ROLLVEL];
        self.car_pitch = y[S_PITCH];
        self.car_pitchvel = y[S_PITCHVEL];
        self.car_distance = y[S_DIST];
        self.wheel_spd_fl = y[S_OMEGA];
        self.wheel_spd_fr = y[S_OMEGA + 1];
        self.wheel_spd_rl = y[S_OMEGA + 2];
        self.wheel_spd_rr = y[S_OMEGA + 3];
        [
            self.brake_trq_fl,
            self.brake_trq_fr,
            self.brake_trq_rl,
            self.brake_trq_rr,
        ] = sim.vehicle.brake_torques(&inputs);
        self.stale = true;
        self.side_slip_stale = true;
    }

    fn outputs_requested(&mut self, value_references: &[u32]) {
        if !(self.stale || self.side_slip_stale) {
            return;
        }
        if self.lazy.is_empty() {
            self.lazy = Self::variables()
                .iter()
                .map(|v| match v.name {
                    "Car.SideSlip" => Lazy::SideSlip,
                    n if EVALUATED.contains(&n) => Lazy::Evaluation,
                    _ => Lazy::Nothing,
                })
                .collect();
        }
        // (the value references were checked by the caller: 1..=number of variables)
        for &vr in value_references {
            match self.lazy[vr as usize - 1] {
                Lazy::Evaluation if self.stale => self.update_evaluated_outputs(),
                Lazy::SideSlip if self.side_slip_stale => {
                    if let Some(sim) = &self.sim {
                        let y = sim.state;
                        self.car_side_slip = y[vehicle::S_VY].atan2(y[vehicle::S_VX]);
                    }
                    self.side_slip_stale = false;
                }
                _ => {}
            }
        }
    }

    fn do_step(&mut self, _ctx: &Context, time: f64, step: f64) -> Result<StepOutcome, String> {
        let inputs = self.inputs();
        let sim = self
            .sim
            .as_mut()
            .ok_or_else(|| "the model is not initialized".to_string())?;
        // the road and wind inputs (the core refuses non-finite values already)
        inputs.road.validate()?;
        if self.wind_speed < 0.0 {
            return Err(fmi2_export::checks::invalid(
                "wind_speed",
                self.wind_speed,
                "m/s",
                "must be >= 0 (wind_direction gives the direction)",
            ));
        }
        sim.time = time;
        sim.step(inputs, step).map_err(|e| e.to_string())?;
        self.update_outputs(time + step);
        Ok(StepOutcome::Completed)
    }
}

export_fmu!(Vehicle);

mod data;
pub use data::understeer_gradient;

#[cfg(test)]
mod tests;
