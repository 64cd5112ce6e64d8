//! Route geometry of the CarMaker-style test tracks of lab experiments 6-9.
//!
//! A [`Route`] is a planar path made of straight lines and circular arcs, parametrized by arc
//! length `s` (m). It gives the position, heading and curvature at any `s`, projects a point
//! onto the path (continuing from a previous `s`, so the figure eight's crossing is never
//! ambiguous), and knows its length and whether it is a closed loop.
//!
//! Conventions (SI, rad): global x east, y north, heading measured from +x counter-clockwise,
//! curvature positive for a left turn (counter-clockwise). **Every track starts at the origin
//! heading along +x** (pose `(0, 0, 0)`): a vehicle placed at `x0 = 0, y0 = 0, yaw0 = 0` is at
//! the route start.
//!
//! | track | pieces (from the start) | length | closed |
//! |---|---|---|---|
//! | [`Route::straight`] `(L)` | line L along +x | L | no (extended straight both ways) |
//! | [`Route::circle`] `(R)` | full circle counter-clockwise, centre (0, R) | 2 pi R | yes |
//! | [`Route::oval`] `(L, R)` | line L, left half circle R, line L back, left half circle R | 2 L + 2 pi R | yes |
//! | [`Route::figure8`] `(R)` | full circle counter-clockwise (centre (0, R)), then full circle clockwise (centre (0, -R)) | 4 pi R | yes |
//!
//! The oval runs counter-clockwise: bottom straight from (0, 0) to (L, 0), half circle about
//! (L, R) to (L, 2R), top straight back to (0, 2R), half circle about (0, R) to the start.
//! The figure eight is two tangent circles of radius R touching at the origin (the crossing);
//! the common tangent there is the x axis, so the route's heading is continuous (always +x at
//! the crossing) and only the curvature jumps from +1/R to -1/R and back.
//!
//! Arc length on a closed route is *unwrapped*: `s` keeps growing lap after lap (lap n covers
//! `[n L, (n + 1) L)`), so `s` is the distance driven along the route. An open route (the
//! straight) continues as straight lines beyond both ends, so every `s` has a point.

use checks::{clip, positive};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// A position and heading in the plane.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    pub x: f64,
    pub y: f64,
    /// rad, from +x counter-clockwise
    pub heading: f64,
}

/// A point of the route at arc length `s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoutePoint {
    pub s: f64,
    pub x: f64,
    pub y: f64,
    /// Tangent direction, wrapped to (-pi, pi].
    pub heading: f64,
    /// 1/m, positive for a left turn; 0 on lines and on an open route's extensions.
    pub curvature: f64,
}

/// The nearest route point to a given point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Projection {
    /// The route point (its `s` is the projection's arc length).
    pub point: RoutePoint,
    /// Distance from the point to the route point, >= 0.
    pub distance: f64,
    /// Signed lateral offset of the point from the route, positive to the left of the
    /// direction of travel (|lateral| = distance except at an arc's ends).
    pub lateral: f64,
}

/// A piece of a route as it is built.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Piece {
    /// A straight line of this length (m, > 0).
    Line { length: f64 },
    /// A circular arc of `radius` (m, > 0) turning through `angle` (rad, positive = left,
    /// counter-clockwise; |angle| <= 2 pi).
    Arc { radius: f64, angle: f64 },
}

/// One line or arc of a built route, starting at `s0`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    pub s0: f64,
    pub length: f64,
    pub x0: f64,
    pub y0: f64,
    pub heading0: f64,
    /// 1/m, 0 for a line.
    pub curvature: f64,
    // Derived, for the driver's projection onto the route at every step: sin and cos of
    // `heading0`; for an arc the signed radius 1/curvature, the centre, the polar angle of the
    // start seen from the centre and the circumference (0 for a line).
    sin0: f64,
    cos0: f64,
    radius: f64,
    cx: f64,
    cy: f64,
    theta0: f64,
    period: f64,
}

/// |(dx, dy)|. (Not hypot: route and car coordinates are far from overflow, and sqrt is
/// several times cheaper; the driver projects onto the route every step.)
#[inline]
fn norm(dx: f64, dy: f64) -> f64 {
    (dx * dx + dy * dy).sqrt()
}

/// Wrap an angle to (-pi, pi].
pub fn wrap_angle(a: f64) -> f64 {
    if a > -PI && a <= PI {
        return a;
    }
    let w = a.rem_euclid(2.0 * PI);
    if w > PI {
        w - 2.0 * PI
    } else {
        w
    }
}

impl Segment {
    fn new(s0: f64, length: f64, start: Pose, curvature: f64) -> Segment {
        let (sin0, cos0) = start.heading.sin_cos();
        let k = curvature;
        let radius = if k == 0.0 { 0.0 } else { 1.0 / k };
        Segment {
            s0,
            length,
            x0: start.x,
            y0: start.y,
            heading0: start.heading,
            curvature,
            sin0,
            cos0,
            radius,
            // circle: centre, polar angle theta(ds) = heading(ds) - sign(k) pi/2, d theta/ds = k
            cx: start.x - sin0 * radius,
            cy: start.y + cos0 * radius,
            theta0: start.heading - k.signum() * PI / 2.0,
            period: if k == 0.0 {
                0.0
            } else {
                2.0 * PI * radius.abs()
            },
        }
    }

    /// Position and (unwrapped) heading at `ds` from the segment start (any `ds`: the line or
    /// circle continues).
    pub fn at(&self, ds: f64) -> (f64, f64, f64) {
        let (x, y, h, _) = self.at_with_direction(ds);
        (x, y, h)
    }

    /// [`Segment::at`] and the heading's (sin, cos).
    #[inline]
    fn at_with_direction(&self, ds: f64) -> (f64, f64, f64, (f64, f64)) {
        let k = self.curvature;
        let h = self.heading0 + k * ds;
        if k == 0.0 {
            (
                self.x0 + ds * self.cos0,
                self.y0 + ds * self.sin0,
                h,
                (self.sin0, self.cos0),
            )
        } else {
            let (sin, cos) = h.sin_cos();
            (
                self.x0 + (sin - self.sin0) * self.radius,
                self.y0 - (cos - self.cos0) * self.radius,
                h,
                (sin, cos),
            )
        }
    }

    fn start(&self) -> Pose {
        Pose {
            x: self.x0,
            y: self.y0,
            heading: self.heading0,
        }
    }

    fn end(&self) -> Pose {
        let (x, y, heading) = self.at(self.length);
        Pose { x, y, heading }
    }

    /// The `ds` in `[a, b]` (a <= b, either may be infinite for a line) nearest to (px, py),
    /// and its distance.
    fn nearest(&self, px: f64, py: f64, a: f64, b: f64) -> (f64, f64) {
        let k = self.curvature;
        let dist = |ds: f64| {
            let (x, y, _) = self.at(ds);
            norm(x - px, y - py)
        };
        if k == 0.0 {
            let t = (px - self.x0) * self.cos0 + (py - self.y0) * self.sin0;
            let t = clip(t, a, b);
            return (t, dist(t));
        }
        let (cx, cy, period) = (self.cx, self.cy, self.period);
        let phi = (py - cy).atan2(px - cx);
        let base = (phi - self.theta0) * self.radius;
        let m0 = ((a - base) / period).ceil();
        if base + m0 * period <= b {
            // the foot of the perpendicular from the centre lies in [a, b]: nearest on the
            // whole circle, at distance | |P - C| - R |
            let d = (norm(px - cx, py - cy) - self.radius.abs()).abs();
            return (base + m0 * period, d);
        }
        // otherwise the distance is monotonic on [a, b]: the nearer end (a on a tie)
        let (da, db) = (dist(a), dist(b));
        if db < da {
            (b, db)
        } else {
            (a, da)
        }
    }
}

/// A route: lines and arcs joined with continuous position and heading.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Route {
    segments: Vec<Segment>,
    length: f64,
    closed: bool,
    /// the straight lines an open route continues along before its start and after its end
    /// (built once: the driver projects beyond the end every step once it gets there)
    extensions: [Segment; 2],
}

impl Route {
    /// Build a route from `start` through `pieces`. A closed route must end where it began,
    /// with the same heading (modulo 2 pi).
    pub fn from_pieces(start: Pose, pieces: &[Piece], closed: bool) -> Result<Route, String> {
        if pieces.is_empty() {
            return Err("a route needs at least one piece".into());
        }
        let mut segments = Vec::with_capacity(pieces.len());
        let mut pose = start;
        let mut s0 = 0.0;
        for (i, p) in pieces.iter().enumerate() {
            let (length, curvature) = match *p {
                Piece::Line { length } => {
                    positive(&format!("piece {}: line length", i + 1), length, "m")?;
                    (length, 0.0)
                }
                Piece::Arc { radius, angle } => {
                    positive(&format!("piece {}: arc radius", i + 1), radius, "m")?;
                    if !(angle.is_finite() && angle != 0.0 && angle.abs() <= 2.0 * PI + 1e-12) {
                        return Err(format!(
                            "piece {}: arc angle = {angle} rad is invalid: must be nonzero with |angle| <= 2 pi",
                            i + 1
                        ));
                    }
                    (radius * angle.abs(), angle.signum() / radius)
                }
            };
            let seg = Segment::new(s0, length, pose, curvature);
            pose = seg.end();
            s0 += length;
            segments.push(seg);
        }
        if closed {
            let gap = (pose.x - start.x).hypot(pose.y - start.y);
            let turn = wrap_angle(pose.heading - start.heading);
            if gap > 1e-9 * s0.max(1.0) || turn.abs() > 1e-9 {
                return Err(format!(
                    "the route does not close: it ends {gap} m from its start with a heading {turn} rad off"
                ));
            }
        }
        let (first, last) = (segments[0], segments[segments.len() - 1]);
        let extensions = [
            Segment::new(0.0, f64::INFINITY, first.start(), 0.0),
            Segment::new(s0, f64::INFINITY, last.end(), 0.0),
        ];
        Ok(Route {
            segments,
            length: s0,
            closed,
            extensions,
        })
    }

    /// A straight of `length` from the origin along +x (open; continues straight beyond both ends).
    pub fn straight(length: f64) -> Result<Route, String> {
        positive("straight_length", length, "m")?;
        Self::from_pieces(ORIGIN, &[Piece::Line { length }], false)
    }

    /// A full circle of `radius`, counter-clockwise from the origin heading +x (centre (0, R)).
    pub fn circle(radius: f64) -> Result<Route, String> {
        positive("radius", radius, "m")?;
        Self::from_pieces(
            ORIGIN,
            &[Piece::Arc {
                radius,
                angle: 2.0 * PI,
            }],
            true,
        )
    }

    /// An oval, counter-clockwise: two straights of `straight_length` joined by half circles of
    /// `radius`; starts at the beginning of the bottom straight (origin, heading +x).
    /// `straight_length = 0` gives a circle.
    pub fn oval(straight_length: f64, radius: f64) -> Result<Route, String> {
        if !(straight_length.is_finite() && straight_length >= 0.0) {
            return Err(format!(
                "straight_length = {straight_length} m is invalid: must be finite and >= 0"
            ));
        }
        positive("radius", radius, "m")?;
        let half = Piece::Arc { radius, angle: PI };
        let pieces: Vec<Piece> = if straight_length > 0.0 {
            let line = Piece::Line {
                length: straight_length,
            };
            vec![line, half, line, half]
        } else {
            vec![half, half]
        };
        Self::from_pieces(ORIGIN, &pieces, true)
    }

    /// The figure eight: a counter-clockwise circle of `radius` (centre (0, R)) then a clockwise
    /// one (centre (0, -R)), tangent at the origin, where the route starts heading +x.
    pub fn figure8(radius: f64) -> Result<Route, String> {
        positive("radius", radius, "m")?;
        Self::from_pieces(
            ORIGIN,
            &[
                Piece::Arc {
                    radius,
                    angle: 2.0 * PI,
                },
                Piece::Arc {
                    radius,
                    angle: -2.0 * PI,
                },
            ],
            true,
        )
    }

    /// Length of one lap (closed) or of the route (open), m.
    pub fn length(&self) -> f64 {
        self.length
    }

    pub fn is_closed(&self) -> bool {
        self.closed
    }

    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    /// The start pose (s = 0).
    pub fn start(&self) -> Pose {
        self.segments[0].start()
    }

    /// The segment holding lap arc length `s` in [0, length], by binary search.
    fn segment_index(&self, s: f64) -> usize {
        self.segments
            .partition_point(|g| g.s0 <= s)
            .saturating_sub(1)
    }

    /// The route point at arc length `s` (unwrapped on a closed route; extrapolated along the
    /// end tangents beyond an open route's ends).
    pub fn point(&self, s: f64) -> RoutePoint {
        self.point_with_direction(s).0
    }

    /// [`Route::point`] and the (sin, cos) of its heading.
    #[inline]
    fn point_with_direction(&self, s: f64) -> (RoutePoint, (f64, f64)) {
        let (seg, ds, curvature) = if self.closed {
            let ls = if (0.0..self.length).contains(&s) {
                s
            } else {
                s.rem_euclid(self.length)
            };
            let g = &self.segments[self.segment_index(ls)];
            (*g, ls - g.s0, g.curvature)
        } else if s < 0.0 {
            (self.extensions[0], s, 0.0)
        } else if s > self.length {
            (self.extensions[1], s - self.length, 0.0)
        } else {
            let g = &self.segments[self.segment_index(s)];
            (*g, s - g.s0, g.curvature)
        };
        let (x, y, h, direction) = seg.at_with_direction(ds);
        let point = RoutePoint {
            s,
            x,
            y,
            heading: wrap_angle(h),
            curvature,
        };
        (point, direction)
    }

    fn projection(&self, px: f64, py: f64, s: f64) -> Projection {
        let (point, (sin, cos)) = self.point_with_direction(s);
        let (dx, dy) = (px - point.x, py - point.y);
        Projection {
            point,
            distance: norm(dx, dy),
            lateral: cos * dy - sin * dx,
        }
    }

    /// The nearest route point to (px, py) with arc length in `[s_hint - window, s_hint + window]`
    /// (unwrapped on a closed route). Of equally near points the one nearest `s_hint` wins, so
    /// following a car step by step with its previous `s` as the hint never jumps across the
    /// figure eight's crossing or to the other side of a narrow loop. `window` must cover the
    /// distance driven between two calls (it is clamped to >= 1e-6 m).
    pub fn project(&self, px: f64, py: f64, s_hint: f64, window: f64) -> Projection {
        let w = window.max(1e-6);
        self.project_in(px, py, s_hint, s_hint - w, s_hint + w)
    }

    /// The nearest route point anywhere on the route (first lap of a closed route, s in
    /// [0, length)); ties go to the smallest `s`. Use it once to start, then [`Route::project`].
    pub fn project_global(&self, px: f64, py: f64) -> Projection {
        if self.closed {
            let p = self.project_in(px, py, 0.0, 0.0, self.length);
            if p.point.s >= self.length {
                // s = length is the start again
                return self.projection(px, py, p.point.s - self.length);
            }
            p
        } else {
            self.project_in(px, py, 0.0, f64::NEG_INFINITY, f64::INFINITY)
        }
    }

    fn project_in(&self, px: f64, py: f64, hint: f64, lo: f64, hi: f64) -> Projection {
        // the window holds the hint, so some segment's nearest point is at least as near
        let mut best_s = clip(hint, lo, hi);
        let mut best_d = f64::INFINITY;
        let mut consider = |(s, d): (f64, f64)| {
            let tie = 1e-9 * (1.0 + d);
            if d < best_d - tie || (d <= best_d + tie && (s - hint).abs() < (best_s - hint).abs()) {
                best_s = s;
                best_d = d;
            }
        };
        let scan = |offset: f64, g: &Segment, consider: &mut dyn FnMut((f64, f64))| {
            let a = lo.max(offset + g.s0);
            let b = hi.min(offset + g.s0 + g.length);
            if a <= b {
                let base = offset + g.s0;
                let (ds, d) = g.nearest(px, py, a - base, b - base);
                consider((base + ds, d));
            }
        };
        if self.closed {
            let m0 = (lo / self.length).floor() as i64;
            let m1 = (hi / self.length).floor() as i64;
            // a window longer than many laps only needs the laps once
            let m1 = m1.min(m0 + 2);
            for m in m0..=m1 {
                let offset = m as f64 * self.length;
                for g in &self.segments {
                    scan(offset, g, &mut consider);
                }
            }
        } else {
            for g in &self.segments {
                scan(0.0, g, &mut consider);
            }
            if lo < 0.0 {
                consider(self.extensions[0].nearest(px, py, lo, hi.min(0.0)));
            }
            if hi > self.length {
                let e = &self.extensions[1];
                let a = lo.max(self.length);
                let (ds, d) = e.nearest(px, py, a - self.length, hi - self.length);
                consider((self.length + ds, d));
            }
        }
        self.projection(px, py, best_s)
    }
}

const ORIGIN: Pose = Pose {
    x: 0.0,
    y: 0.0,
    heading: 0.0,
};

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    fn all_routes() -> Vec<(&'static str, Route)> {
        vec![
            ("straight", Route::straight(120.0).unwrap()),
            ("circle", Route::circle(40.0).unwrap()),
            ("oval", Route::oval(200.0, 50.0).unwrap()),
            ("figure8", Route::figure8(30.0).unwrap()),
        ]
    }

    #[test]
    fn lengths_are_the_closed_forms() {
        assert!(close(
            Route::circle(40.0).unwrap().length(),
            2.0 * PI * 40.0,
            1e-12
        ));
        assert!(close(
            Route::oval(200.0, 50.0).unwrap().length(),
            400.0 + 2.0 * PI * 50.0,
            1e-12
        ));
        assert!(close(
            Route::figure8(30.0).unwrap().length(),
            4.0 * PI * 30.0,
            1e-12
        ));
        assert_eq!(Route::straight(120.0).unwrap().length(), 120.0);
        assert!(close(
            Route::oval(0.0, 10.0).unwrap().length(),
            2.0 * PI * 10.0,
            1e-12
        ));
    }

    #[test]
    fn every_route_starts_at_the_origin_heading_x() {
        for (name, r) in all_routes() {
            let p = r.point(0.0);
            assert!(close(p.x, 0.0, 1e-15) && close(p.y, 0.0, 1e-15), "{name}");
            assert!(close(p.heading, 0.0, 1e-15), "{name}");
            assert_eq!(r.start(), ORIGIN);
        }
    }

    #[test]
    fn circle_points_are_on_the_circle_with_curvature_one_over_r() {
        let r = 40.0;
        let c = Route::circle(r).unwrap();
        for i in 0..100 {
            let s = i as f64 * 2.9;
            let p = c.point(s);
            // centre (0, R), angle s/R from the bottom
            let th = s / r;
            assert!(close(p.x, r * th.sin(), 1e-9), "s = {s}");
            assert!(close(p.y, r - r * th.cos(), 1e-9), "s = {s}");
            assert!(close(p.x.hypot(p.y - r), r, 1e-9));
            assert!(close(p.curvature, 1.0 / r, 1e-15));
            assert!(close(wrap_angle(p.heading - th), 0.0, 1e-12));
        }
    }

    #[test]
    fn oval_pieces_are_where_the_docs_say() {
        let (l, r) = (200.0, 50.0);
        let o = Route::oval(l, r).unwrap();
        let p = o.point(l / 2.0);
        assert!(close(p.x, l / 2.0, 1e-12) && close(p.y, 0.0, 1e-12) && p.curvature == 0.0);
        // apex of the first half circle
        let p = o.point(l + PI * r / 2.0);
        assert!(close(p.x, l + r, 1e-9) && close(p.y, r, 1e-9));
        assert!(close(p.heading, PI / 2.0, 1e-12) && close(p.curvature, 1.0 / r, 1e-15));
        // middle of the top straight, heading -x
        let p = o.point(l + PI * r + l / 2.0);
        assert!(close(p.x, l / 2.0, 1e-9) && close(p.y, 2.0 * r, 1e-9));
        assert!(close(p.heading.abs(), PI, 1e-12) && p.curvature == 0.0);
        // apex of the second half circle
        let p = o.point(2.0 * l + 1.5 * PI * r);
        assert!(close(p.x, -r, 1e-9) && close(p.y, r, 1e-9));
        assert!(close(p.heading, -PI / 2.0, 1e-12));
    }

    #[test]
    fn figure8_circles_and_curvature_signs() {
        let r = 30.0;
        let f = Route::figure8(r).unwrap();
        // first circle: left, centre (0, R); its top at s = pi R
        let p = f.point(PI * r);
        assert!(close(p.x, 0.0, 1e-9) && close(p.y, 2.0 * r, 1e-9));
        assert!(close(p.curvature, 1.0 / r, 1e-15));
        // the crossing: back at the origin heading +x after one circle
        let p = f.point(2.0 * PI * r);
        assert!(close(p.x, 0.0, 1e-9) && close(p.y, 0.0, 1e-9) && close(p.heading, 0.0, 1e-12));
        // second circle: right, centre (0, -R); its bottom at s = 3 pi R
        let p = f.point(3.0 * PI * r);
        assert!(close(p.x, 0.0, 1e-9) && close(p.y, -2.0 * r, 1e-9));
        assert!(close(p.curvature, -1.0 / r, 1e-15));
        for i in 0..188 {
            let s = 2.0 * PI * r + i as f64;
            let p = f.point(s);
            assert!(close(p.x.hypot(p.y + r), r, 1e-9));
        }
    }

    /// Position and heading are continuous at every joint, and along the route the position
    /// advances by ds in the heading direction (the parametrization is by arc length).
    #[test]
    fn heading_and_position_are_continuous_and_arc_length_parametrized() {
        for (name, r) in all_routes() {
            let laps = if r.is_closed() { 2.0 } else { 1.0 };
            let mut joints: Vec<f64> = r.segments().iter().map(|g| g.s0).collect();
            joints.push(r.length());
            for &j in &joints {
                let e = 1e-7;
                let a = r.point(j - e);
                let b = r.point(j + e);
                assert!(
                    (a.x - b.x).hypot(a.y - b.y) < 3e-7,
                    "{name}: position jumps at s = {j}"
                );
                assert!(
                    wrap_angle(a.heading - b.heading).abs() < 1e-6,
                    "{name}: heading jumps at s = {j}"
                );
            }
            let n = 20000;
            let ds = laps * r.length() / n as f64;
            for i in 0..n {
                let s = -5.0 + i as f64 * ds;
                let a = r.point(s);
                let b = r.point(s + ds);
                let chord = (b.x - a.x).hypot(b.y - a.y);
                assert!(
                    close(chord, ds, 1e-4 * ds),
                    "{name}: chord {chord} at s = {s}"
                );
                let mid = r.point(s + ds / 2.0).heading;
                let dir = (b.y - a.y).atan2(b.x - a.x);
                // exact inside a piece; a chord across a joint is off by < ds |k| / 2
                let kmax = r
                    .segments()
                    .iter()
                    .map(|g| g.curvature.abs())
                    .fold(0.0, f64::max);
                assert!(
                    wrap_angle(dir - mid).abs() < 1e-9 + ds * kmax / 2.0,
                    "{name}: heading {mid} vs chord direction {dir} at s = {s}"
                );
            }
        }
    }

    /// Curvature = d heading / ds away from joints.
    #[test]
    fn curvature_is_the_heading_derivative() {
        for (name, r) in all_routes() {
            for i in 0..500 {
                let s = 0.37 + i as f64 * r.length() / 500.0;
                let h = 1e-4;
                let dpsi = wrap_angle(r.point(s + h).heading - r.point(s - h).heading) / (2.0 * h);
                let k = r.point(s).curvature;
                let at_joint = r
                    .segments()
                    .iter()
                    .any(|g| (g.s0 - s.rem_euclid(r.length())).abs() < 2.0 * h);
                if !at_joint {
                    assert!(close(dpsi, k, 1e-6), "{name}: s = {s}: {dpsi} vs {k}");
                }
            }
        }
    }

    /// A point offset by d along the normal projects back to s with lateral = d.
    #[test]
    fn projection_of_points_offset_along_the_normal() {
        for (name, r) in all_routes() {
            let max_off: f64 = if r.is_closed() { 10.0 } else { 25.0 };
            for i in 0..400 {
                let s = 0.13 + i as f64 * r.length() / 400.0;
                let p = r.point(s);
                for &d in &[-max_off, -3.0, -0.5, 0.0, 0.5, 3.0, max_off] {
                    let (x, y) = (p.x - d * p.heading.sin(), p.y + d * p.heading.cos());
                    let q = r.project(x, y, s + 1.5, 5.0);
                    assert!(
                        close(q.point.s, s, 1e-7),
                        "{name}: s = {s}, d = {d}: projected to {}",
                        q.point.s
                    );
                    assert!(close(q.lateral, d, 1e-7), "{name}: lateral {}", q.lateral);
                    assert!(close(q.distance, d.abs(), 1e-7));
                    // globally another part of the route may be as near (the figure eight's
                    // other circle): the global projection is a nearest point, and it is this
                    // one whenever the point is nearer to it than to any other part
                    let g = r.project_global(x, y);
                    assert!(g.distance <= d.abs() + 1e-7, "{name}: global {g:?}");
                    let other = r.point(g.point.s);
                    assert!(close(other.x - g.lateral * other.heading.sin(), x, 1e-6));
                    let near_crossing = name == "figure8"
                        && (d.abs() >= 3.0 || {
                            let c = s.rem_euclid(r.length() / 2.0);
                            c < 5.0 || c > r.length() / 2.0 - 5.0
                        });
                    if !near_crossing {
                        assert!(
                            close(g.point.s, s, 1e-7),
                            "{name}: global projection of s = {s}, d = {d}: {}",
                            g.point.s
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn projection_continues_across_laps() {
        let r = Route::circle(40.0).unwrap();
        let l = r.length();
        let p = r.point(l + 3.0);
        let q = r.project(p.x, p.y, l - 1.0, 10.0);
        assert!(close(q.point.s, l + 3.0, 1e-8), "{}", q.point.s);
        let q = r.project(p.x, p.y, 5.0 * l + 1.0, 10.0);
        assert!(close(q.point.s, 5.0 * l + 3.0, 1e-8));
    }

    /// Driving through the figure eight's crossing in small steps, the projection follows the
    /// route from the first circle into the second (never back to the start of the first).
    #[test]
    fn figure8_crossing_is_not_ambiguous() {
        let rad = 30.0;
        let r = Route::figure8(rad).unwrap();
        let mut s = 0.0;
        let h = 0.05;
        let mut travelled = 0.0;
        while travelled < 3.0 * r.length() {
            travelled += h;
            let p = r.point(travelled);
            // a car 0.3 m left of the route
            let (x, y) = (p.x - 0.3 * p.heading.sin(), p.y + 0.3 * p.heading.cos());
            let q = r.project(x, y, s, 5.0);
            assert!(
                close(q.point.s, travelled, 1e-6),
                "at {travelled}: projected to {}",
                q.point.s
            );
            assert!(close(q.lateral, 0.3, 1e-6));
            s = q.point.s;
        }
        // at the crossing the global projection prefers the start
        assert_eq!(r.project_global(0.0, 0.0).point.s, 0.0);
    }

    #[test]
    fn open_route_extends_straight() {
        let r = Route::straight(100.0).unwrap();
        let p = r.point(130.0);
        assert!(close(p.x, 130.0, 1e-12) && p.y == 0.0);
        let q = r.project(150.0, -2.0, 100.0, 100.0);
        assert!(close(q.point.s, 150.0, 1e-12) && close(q.lateral, -2.0, 1e-12));
        let q = r.project_global(-20.0, 1.0);
        assert!(close(q.point.s, -20.0, 1e-12) && close(q.lateral, 1.0, 1e-12));
    }

    #[test]
    fn invalid_dimensions_are_refused_with_the_name() {
        assert!(Route::circle(0.0).unwrap_err().contains("radius = 0"));
        assert!(Route::oval(-1.0, 5.0)
            .unwrap_err()
            .contains("straight_length = -1"));
        assert!(Route::figure8(f64::NAN)
            .unwrap_err()
            .contains("radius = NaN"));
        assert!(Route::straight(-3.0)
            .unwrap_err()
            .contains("straight_length = -3"));
        let open = Route::from_pieces(ORIGIN, &[Piece::Line { length: 5.0 }], true);
        assert!(open.unwrap_err().contains("does not close"));
    }
}
