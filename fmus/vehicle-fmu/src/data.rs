//! The Vehicle's data: the vehicle data set, tyres and environment from the parameters, the
//! inputs, and the outputs computed from the state.

use super::*;

impl Vehicle {
    /// The individual vehicle-data parameters (the Custom data set).
    pub fn custom(&self) -> VehicleData {
        VehicleData {
            drive: match self.drive {
                Drive::RWD => vehicle::Drive::Rwd,
                Drive::FWD => vehicle::Drive::Fwd,
                Drive::AWD => vehicle::Drive::Awd,
            },
            mass: self.mass,
            ixx: self.ixx,
            iyy: self.iyy,
            izz: self.izz,
            lf: self.lf,
            lr: self.lr,
            track_f: self.track_f,
            track_r: self.track_r,
            h_cg: self.h_cg,
            h_rc_f: self.h_rc_f,
            h_rc_r: self.h_rc_r,
            k_roll_f: self.k_roll_f,
            k_roll_r: self.k_roll_r,
            c_roll_f: self.c_roll_f,
            c_roll_r: self.c_roll_r,
            k_pitch: self.k_pitch,
            c_pitch: self.c_pitch,
            r_wheel: self.r_wheel,
            j_wheel: self.j_wheel,
            t_drive_max: self.t_drive_max,
            p_drive_max: self.p_drive_max,
            drive_front_share: self.drive_front_share,
            t_brake_max: self.t_brake_max,
            brake_front_share: self.brake_front_share,
            cda: self.cda,
            f_roll: self.f_roll,
            steer_max: self.steer_max,
            roll_steer_f: self.roll_steer_f,
            roll_steer_r: self.roll_steer_r,
            k_susp_f: self.k_susp_f,
            k_susp_r: self.k_susp_r,
            k_tyre: self.k_tyre,
            cya: self.cya,
            cnal: self.cnal,
        }
    }

    /// The vehicle data set in use.
    pub fn data(&self) -> VehicleData {
        match self.preset {
            Preset::Audi_R8 => VehicleData::AUDI_R8,
            Preset::BMW_5 => VehicleData::BMW_5,
            Preset::Custom => self.custom(),
        }
    }

    /// The tyre data set of one axle from the tyre_f.* (`front`) or tyre_r.* parameters.
    pub fn tyre_data_set(&self, front: bool) -> Tyre {
        let v = if front {
            [
                self.tyre_f_b_x,
                self.tyre_f_c_x,
                self.tyre_f_d_x,
                self.tyre_f_e_x,
                self.tyre_f_b_y,
                self.tyre_f_c_y,
                self.tyre_f_d_y,
                self.tyre_f_e_y,
                self.tyre_f_fz0,
                self.tyre_f_d_dx,
                self.tyre_f_d_dy,
                self.tyre_f_d_kx,
                self.tyre_f_d_ky,
                self.tyre_f_t0,
            ]
        } else {
            [
                self.tyre_r_b_x,
                self.tyre_r_c_x,
                self.tyre_r_d_x,
                self.tyre_r_e_x,
                self.tyre_r_b_y,
                self.tyre_r_c_y,
                self.tyre_r_d_y,
                self.tyre_r_e_y,
                self.tyre_r_fz0,
                self.tyre_r_d_dx,
                self.tyre_r_d_dy,
                self.tyre_r_d_kx,
                self.tyre_r_d_ky,
                self.tyre_r_t0,
            ]
        };
        let mf = |i: usize| MagicFormula {
            b: v[i],
            c: v[i + 1],
            d: v[i + 2],
            e: v[i + 3],
        };
        Tyre {
            longitudinal: mf(0),
            lateral: mf(4),
            combined_slip: CombinedSlip::FrictionEllipse,
            pneumatic_trail: PneumaticTrail { t0: v[13] },
            load: LoadDependence {
                fz0: v[8],
                d_dx: v[9],
                d_dy: v[10],
                d_kx: v[11],
                d_ky: v[12],
            },
        }
    }

    pub fn environment(&self) -> Environment {
        let surface = match self.surface {
            Surface::DryTarmac => tyre::Surface::DryTarmac,
            Surface::WetTarmac => tyre::Surface::WetTarmac,
            Surface::Snow => tyre::Surface::Snow,
            Surface::Ice => tyre::Surface::Ice,
            Surface::Custom => {
                return Environment {
                    tyre: self.tyre_data_set(true),
                    tyre_rear: self.tyre_data_set(false),
                    rho_air: self.air_density(),
                }
            }
        };
        Environment {
            rho_air: self.air_density(),
            ..Environment::on(Tyre::on(surface.curve()))
        }
    }

    /// The outputs of [`EVALUATED`], from the evaluation at the current state.
    pub(super) fn update_evaluated_outputs(&mut self) {
        let inputs = self.inputs();
        let Some(sim) = &mut self.sim else { return };
        let lifted_max = sim.lifted_max;
        let e = sim.outputs(&inputs);
        self.car_ax = e.ax;
        self.car_ay = e.ay;
        [self.fx_fl, self.fx_fr, self.fx_rl, self.fx_rr] = e.fx;
        [self.fy_fl, self.fy_fr, self.fy_rl, self.fy_rr] = e.fy;
        [self.fz_fl, self.fz_fr, self.fz_rl, self.fz_rr] = e.fz;
        [
            self.long_slip_fl,
            self.long_slip_fr,
            self.long_slip_rl,
            self.long_slip_rr,
        ] = e.kappa;
        [
            self.slip_angle_fl,
            self.slip_angle_fr,
            self.slip_angle_rl,
            self.slip_angle_rr,
        ] = e.alpha;
        self.wheel_lift = e.lifted as i32;
        // the steps' count and the current state's (reading changes neither)
        self.wheel_lift_max = lifted_max.max(e.lifted) as i32;
        self.stale = false;
    }

    pub(super) fn inputs(&self) -> Inputs {
        Inputs {
            steer: self.steer,
            throttle: self.throttle,
            brake: self.brake,
            road: RoadContact {
                mu: [self.mu_fl, self.mu_fr, self.mu_rl, self.mu_rr],
                zr: [self.zr_fl, self.zr_fr, self.zr_rl, self.zr_rr],
                grade: self.grade,
                bank: self.bank,
            },
            wind: if self.wind_speed == 0.0 {
                [0.0; 2]
            } else {
                let (s, c) = self.wind_direction.sin_cos();
                [self.wind_speed * c, self.wind_speed * s]
            },
        }
    }

    /// The air density in use.
    pub fn air_density(&self) -> f64 {
        if self.air_from_state {
            self.p_air / (R_AIR * self.t_air)
        } else {
            self.rho_air
        }
    }
}

/// Understeer gradient of the linear single-track model, rad per m/s² (see the documentation).
/// Axle cornering stiffness from each axle's tyre at its static wheel load (with its load
/// dependence), force points shifted back by each tyre's pneumatic trail.
pub fn understeer_gradient(d: &VehicleData, env: &Environment) -> f64 {
    let l = d.wheelbase();
    let m = d.mass;
    let (front, rear) = (&env.tyre, &env.tyre_rear);
    let (t0_f, t0_r) = (front.pneumatic_trail.t0, rear.pneumatic_trail.t0);
    let axle = |t: &Tyre, share: f64, fz_wheel: f64| {
        let lat = t.lateral;
        lat.slope() * lat.d * m * vehicle::G * share / l * t.load.factor(t.load.d_ky, fz_wheel)
    };
    let c_f = axle(front, d.lr, d.fz_static_front());
    let c_r = axle(rear, d.lf, d.fz_static_rear());
    m / l * ((d.lr + t0_f) / c_f - (d.lf - t0_r) / c_r)
        + (d.roll_steer_f + d.roll_steer_r) * d.roll_gradient()
}
