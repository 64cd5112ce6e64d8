//! The driver's control laws, as plain functions: pure pursuit steering and the PI speed
//! controller with its pedal split.

use checks::clip;
use track::Route;

/// Pure pursuit settings.
#[derive(Debug, Clone, Copy)]
pub struct PurePursuit {
    /// Wheelbase (m): steer = atan(wheelbase * curvature).
    pub wheelbase: f64,
    /// Distance from the CoG back to the rear axle (m): the pursuit's reference point.
    pub lr: f64,
    /// Preview distance = max(preview_min, v * preview_time), measured along the route from
    /// the CoG's projection.
    pub preview_time: f64,
    pub preview_min: f64,
    /// |steer| <= steer_max (rad).
    pub steer_max: f64,
}

impl PurePursuit {
    pub fn preview(&self, v: f64) -> f64 {
        (v.max(0.0) * self.preview_time).max(self.preview_min)
    }

    /// Road-wheel angle (rad, positive left) for a car at CoG (x, y) with yaw `yaw` and speed
    /// `v`, whose CoG projects to the route at `s`: the circle through the rear axle, tangent to
    /// the car's heading, through the route point `preview(v)` ahead; curvature 2 l_y / l^2
    /// with (l_x, l_y) that point in the car's frame from the rear axle.
    pub fn steer(&self, route: &Route, s: f64, x: f64, y: f64, yaw: f64, v: f64) -> f64 {
        let target = route.point(s + self.preview(v));
        let (c, sn) = (yaw.cos(), yaw.sin());
        let (qx, qy) = (x - self.lr * c, y - self.lr * sn);
        let (dx, dy) = (target.x - qx, target.y - qy);
        let lx = c * dx + sn * dy;
        let ly = -sn * dx + c * dy;
        let l2 = (lx * lx + ly * ly).max(1e-6);
        let curvature = 2.0 * ly / l2;
        clip(
            (self.wheelbase * curvature).atan(),
            -self.steer_max,
            self.steer_max,
        )
    }
}

/// PI speed controller settings: u = kp e + ki I, e = v_target - v, I = integral of e.
#[derive(Debug, Clone, Copy)]
pub struct SpeedPi {
    pub kp: f64,
    pub ki: f64,
    /// |u| <= deadband gives neither throttle nor brake.
    pub deadband: f64,
}

impl SpeedPi {
    /// The controller output u in [-1, 1] (positive: throttle, negative: brake).
    pub fn output(&self, error: f64, integral: f64) -> f64 {
        (self.kp * error + self.ki * integral).clamp(-1.0, 1.0)
    }

    /// The integral after a step of `h` with `error` held, with anti-windup: it does not grow
    /// while the output is saturated in the direction of the error, and |ki I| <= 1.
    pub fn integrate(&self, error: f64, integral: f64, h: f64) -> f64 {
        let raw = self.kp * error + self.ki * integral;
        let saturated = (raw >= 1.0 && error > 0.0) || (raw <= -1.0 && error < 0.0);
        let i = if saturated {
            integral
        } else {
            integral + error * h
        };
        if self.ki > 0.0 {
            clip(i, -1.0 / self.ki, 1.0 / self.ki)
        } else {
            0.0
        }
    }
}

/// (throttle, brake) from a controller output u in [-1, 1]: never both > 0.
pub fn pedals(u: f64, deadband: f64) -> (f64, f64) {
    if u > deadband {
        (u.min(1.0), 0.0)
    } else if u < -deadband {
        (0.0, (-u).min(1.0))
    } else {
        (0.0, 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nan_never_panics_in_a_limit() {
        // f64::clamp panics on NaN bounds; a NaN that reaches a limit must not
        let nan = PurePursuit {
            steer_max: f64::NAN,
            ..PP
        };
        let route = Route::straight(1000.0).unwrap();
        let _ = nan.steer(&route, 10.0, 10.0, -1.0, 0.0, 10.0);
        let _ = PP.steer(&route, f64::NAN, f64::NAN, f64::NAN, f64::NAN, f64::NAN);
        let pi = SpeedPi {
            kp: 1.0,
            ki: f64::MIN_POSITIVE / 4.0,
            deadband: 0.0,
        };
        let _ = pi.integrate(f64::NAN, f64::NAN, 0.1);
        let _ = pi.output(f64::NAN, 0.0);
    }

    const PP: PurePursuit = PurePursuit {
        wheelbase: 2.7,
        lr: 1.5,
        preview_time: 0.5,
        preview_min: 4.0,
        steer_max: 0.5,
    };

    #[test]
    fn on_a_circle_the_steer_is_the_kinematic_ackermann_angle() {
        // rear axle on the circle, heading tangent: the pursuit circle is the route itself
        let r = 40.0;
        let route = Route::circle(r).unwrap();
        for &s in &[0.0, 10.0, 77.0, 200.0] {
            let p = route.point(s);
            // the CoG is lr ahead of the rear axle along the heading; the car's rear axle at s
            let (x, y) = (p.x + PP.lr * p.heading.cos(), p.y + PP.lr * p.heading.sin());
            let proj = route.project(x, y, s, 10.0);
            // preview measured from the CoG's projection: the target is still on the circle
            let d = PP.steer(&route, proj.point.s, x, y, p.heading, 15.0);
            assert!((d - (PP.wheelbase / r).atan()).abs() < 1e-9, "{d}");
        }
    }

    #[test]
    fn steers_towards_the_route_and_respects_the_limit() {
        let route = Route::straight(1000.0).unwrap();
        // 1 m right of the route heading along it: steer left
        assert!(PP.steer(&route, 10.0, 10.0, -1.0, 0.0, 10.0) > 0.0);
        assert!(PP.steer(&route, 10.0, 10.0, 1.0, 0.0, 10.0) < 0.0);
        // on the route: straight ahead
        assert_eq!(PP.steer(&route, 10.0, 10.0, 0.0, 0.0, 10.0), 0.0);
        // far off: clamped
        let tight = PurePursuit {
            steer_max: 0.1,
            ..PP
        };
        assert_eq!(tight.steer(&route, 10.0, 10.0, -30.0, 0.0, 10.0), 0.1);
        assert_eq!(tight.steer(&route, 10.0, 10.0, 30.0, 0.0, 10.0), -0.1);
        // pointing 90 degrees left of the route: steer right
        assert!(PP.steer(&route, 10.0, 10.0, 0.0, 1.5, 10.0) < 0.0);
    }

    #[test]
    fn pedals_are_never_both_pressed() {
        for i in -300..=300 {
            let u = i as f64 / 100.0;
            let (t, b) = pedals(u, 0.01);
            assert!(t == 0.0 || b == 0.0);
            assert!((0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&b));
            if u.abs() <= 0.01 {
                assert_eq!((t, b), (0.0, 0.0));
            }
        }
    }

    #[test]
    fn anti_windup_holds_the_integral_while_saturated() {
        let pi = SpeedPi {
            kp: 0.5,
            ki: 0.1,
            deadband: 0.0,
        };
        assert_eq!(pi.integrate(10.0, 0.0, 0.1), 0.0); // kp e = 5: saturated
        assert_eq!(pi.integrate(-10.0, 0.0, 0.1), 0.0);
        assert!((pi.integrate(1.0, 0.0, 0.1) - 0.1).abs() < 1e-15);
        // unwinding is always allowed
        assert!((pi.integrate(-1.0, 9.0, 0.1) - 8.9).abs() < 1e-12);
        let i_only = SpeedPi { kp: 0.0, ..pi };
        assert_eq!(i_only.integrate(0.5, 9.99, 1.0), 10.0); // |ki I| <= 1
    }
}
