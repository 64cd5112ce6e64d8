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
//! Modules: `data` (the vehicle data set, its presets and checks, the environment),
//! `dynamics` (the equations: loads, slips, forces, derivatives), `tyres` (the four-wheel
//! tyre evaluation in SIMD lanes), `simulation` (integration over a communication step,
//! static friction, outputs on demand).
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

mod data;
mod dynamics;
mod simulation;
mod tyres;

pub use data::{Drive, Environment, VehicleData};
pub use dynamics::*;
pub use simulation::*;
pub use tyres::*;
#[cfg(test)]
use {dynamics::sin_cos_small, tyre::Tyre};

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

#[cfg(test)]
mod tests;
