//! The road surface of a test track (the `RoadSurface` FMU): what the road is under each wheel
//! and under the car, from the car's pose and the route.
//!
//! Features are laid out along the route distance s (the arc length of the route of the
//! `track` crate) and, for a side, by the sign of the lateral offset from the route's centre
//! line (left: positive, as the route's direction of travel sees it):
//!
//! - **friction patches** `<surface> [left|right] S0..S1`: the friction scale μ of the road
//!   (1 elsewhere) from s = S0 to S1; `dry` 1, `wet` 0.82, `snow` 0.3, `ice` 0.1 (the lab
//!   manual's peak factors D relative to dry tarmac's) or `mu=X` (X >= 0). A later patch
//!   overrides an earlier one where both apply; `left`/`right` make a split-μ road.
//! - **bumps** `h=H s=S l=L [left|right]`: a cosine bump H (1 - cos(2π (s - S)/L))/2 of height
//!   H (negative: a dip) and length L from S; overlapping bumps add. They give the road height
//!   under each wheel.
//! - **ramps** `g=G s=S l=L`: the road rises with slope G (rad, positive uphill in the
//!   direction of travel) from S to S + L. Ramps give the grade; they are not heights under
//!   the wheels (the body follows a ramp, see the vehicle's road model).
//! - a constant **crossfall** c (rad, positive: the left side of the road higher).
//!
//! Under a car of heading ψ on the route (tangent heading ψ_r, Δψ = ψ - ψ_r), with the
//! route's slope G along its tangent and c across it, the slopes along the body axes are
//! `tan(grade) = G' cos Δψ + c' sin Δψ` and `tan(bank) = -G' sin Δψ + c' cos Δψ`
//! (G' = tan G, c' = tan c).
//!
//! Items are separated by `;`; an empty string has none. Errors name the parameter and the
//! item.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Which side of the route's centre line a feature covers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Side {
    Both,
    /// lateral offset > 0 (and 0: the centre line belongs to the left)
    Left,
    /// lateral offset < 0
    Right,
}

impl Side {
    fn covers(self, lateral: f64) -> bool {
        match self {
            Side::Both => true,
            Side::Left => lateral >= 0.0,
            Side::Right => lateral < 0.0,
        }
    }
}

/// A friction patch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Patch {
    pub mu: f64,
    pub side: Side,
    pub s0: f64,
    pub s1: f64,
}

/// A cosine bump (or dip).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Bump {
    pub height: f64,
    pub s: f64,
    pub length: f64,
    pub side: Side,
}

impl Bump {
    /// Height at route distance `s`.
    pub fn height_at(&self, s: f64) -> f64 {
        let u = (s - self.s) / self.length;
        if (0.0..=1.0).contains(&u) {
            0.5 * self.height * (1.0 - (2.0 * PI * u).cos())
        } else {
            0.0
        }
    }
}

/// A ramp: slope `grade` (rad) from `s` to `s + length`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Ramp {
    pub grade: f64,
    pub s: f64,
    pub length: f64,
}

/// The road surface: features along the route.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Surface {
    pub patches: Vec<Patch>,
    pub bumps: Vec<Bump>,
    pub ramps: Vec<Ramp>,
    /// rad, positive: the left side higher
    pub crossfall: f64,
}

/// The road under one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Under {
    pub mu: f64,
    pub height: f64,
}

impl Surface {
    /// Parses the three feature lists (parameters `patches`, `bumps`, `ramps`) and checks the
    /// crossfall (`crossfall`, |c| < 0.5 rad).
    pub fn parse(
        patches: &str,
        bumps: &str,
        ramps: &str,
        crossfall: f64,
    ) -> Result<Surface, String> {
        checks::check(
            "crossfall",
            crossfall,
            "rad",
            crossfall.abs() < 0.5,
            "must be in (-0.5, 0.5) rad",
        )?;
        Ok(Surface {
            patches: items(patches)
                .map(|(k, item)| parse_patch(item).map_err(|e| bad("patches", k, item, &e)))
                .collect::<Result<_, _>>()?,
            bumps: items(bumps)
                .map(|(k, item)| parse_bump(item).map_err(|e| bad("bumps", k, item, &e)))
                .collect::<Result<_, _>>()?,
            ramps: items(ramps)
                .map(|(k, item)| parse_ramp(item).map_err(|e| bad("ramps", k, item, &e)))
                .collect::<Result<_, _>>()?,
            crossfall,
        })
    }

    /// The road at route distance `s`, lateral offset `lateral`.
    pub fn under(&self, s: f64, lateral: f64) -> Under {
        let mut mu = 1.0;
        for p in &self.patches {
            if s >= p.s0 && s <= p.s1 && p.side.covers(lateral) {
                mu = p.mu;
            }
        }
        let mut height = 0.0;
        for b in &self.bumps {
            if b.side.covers(lateral) {
                height += b.height_at(s);
            }
        }
        Under { mu, height }
    }

    /// The route's slope along its tangent at `s`, rad (the ramps'; overlapping ramps add).
    pub fn route_grade(&self, s: f64) -> f64 {
        self.ramps
            .iter()
            .filter(|r| s >= r.s && s < r.s + r.length)
            .map(|r| r.grade)
            .sum()
    }

    /// (grade, bank) along the body axes of a car heading `dpsi` (rad) off the route's
    /// tangent at `s` (module documentation).
    pub fn body_slopes(&self, s: f64, dpsi: f64) -> (f64, f64) {
        let (g, c) = (self.route_grade(s).tan(), self.crossfall.tan());
        if g == 0.0 && c == 0.0 {
            return (0.0, 0.0);
        }
        let (sd, cd) = dpsi.sin_cos();
        ((g * cd + c * sd).atan(), (c * cd - g * sd).atan())
    }
}

fn items(list: &str) -> impl Iterator<Item = (usize, &str)> {
    list.split(';')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .enumerate()
        .map(|(k, s)| (k + 1, s))
}

fn bad(param: &str, k: usize, item: &str, why: &str) -> String {
    format!("{param}: item {k} \"{item}\" is invalid: {why}")
}

fn number(text: &str, what: &str) -> Result<f64, String> {
    let v: f64 = text
        .parse()
        .map_err(|_| format!("{what} \"{text}\" is not a number"))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{what} = {v} must be finite"))
    }
}

fn side(word: &str) -> Option<Side> {
    match word {
        "left" => Some(Side::Left),
        "right" => Some(Side::Right),
        "both" => Some(Side::Both),
        _ => None,
    }
}

/// `<surface> [left|right|both] S0..S1`
fn parse_patch(item: &str) -> Result<Patch, String> {
    let words: Vec<&str> = item.split_whitespace().collect();
    let (surface, side_word, range) = match words.as_slice() {
        [s, r] => (*s, None, *r),
        [s, d, r] => (*s, Some(*d), *r),
        _ => {
            return Err(
                "expected \"<surface> [left|right] S0..S1\", e.g. \"ice left 100..150\"".into(),
            )
        }
    };
    let mu = match surface {
        "dry" => 1.0,
        "wet" => 0.82,
        "snow" => 0.3,
        "ice" => 0.1,
        _ => match surface.strip_prefix("mu=") {
            Some(v) => {
                let mu = number(v, "mu")?;
                if mu < 0.0 {
                    return Err(format!("the friction scale mu = {mu} must be >= 0"));
                }
                mu
            }
            None => {
                return Err(format!(
                    "unknown surface \"{surface}\" (dry, wet, snow, ice or mu=X)"
                ))
            }
        },
    };
    let side = match side_word {
        None => Side::Both,
        Some(w) => side(w).ok_or_else(|| format!("unknown side \"{w}\" (left, right or both)"))?,
    };
    let (a, b) = range
        .split_once("..")
        .ok_or_else(|| format!("expected a range S0..S1, found \"{range}\""))?;
    let (s0, s1) = (number(a, "S0")?, number(b, "S1")?);
    if s1 < s0 {
        return Err(format!(
            "the patch has a negative length ({s0}..{s1}: {} m)",
            s1 - s0
        ));
    }
    Ok(Patch { mu, side, s0, s1 })
}

/// key=value words and an optional side.
fn keyed(item: &str, keys: &[&str]) -> Result<(Vec<f64>, Side), String> {
    let mut values = vec![None; keys.len()];
    let mut sd = Side::Both;
    for w in item.split_whitespace() {
        if let Some(s) = side(w) {
            sd = s;
            continue;
        }
        let (k, v) = w
            .split_once('=')
            .ok_or_else(|| format!("expected key=value, found \"{w}\""))?;
        let i = keys
            .iter()
            .position(|&key| key == k)
            .ok_or_else(|| format!("unknown key \"{k}\" (expected {})", keys.join(", ")))?;
        values[i] = Some(number(v, k)?);
    }
    let values = values
        .into_iter()
        .zip(keys)
        .map(|(v, k)| v.ok_or_else(|| format!("{k}= is missing")))
        .collect::<Result<Vec<f64>, String>>()?;
    Ok((values, sd))
}

/// `h=H s=S l=L [left|right]`
fn parse_bump(item: &str) -> Result<Bump, String> {
    let (v, side) = keyed(item, &["h", "s", "l"])?;
    if v[2] <= 0.0 {
        return Err(format!("the bump's length l = {} must be > 0", v[2]));
    }
    Ok(Bump {
        height: v[0],
        s: v[1],
        length: v[2],
        side,
    })
}

/// `g=G s=S l=L`
fn parse_ramp(item: &str) -> Result<Ramp, String> {
    let (v, side) = keyed(item, &["g", "s", "l"])?;
    if side != Side::Both {
        return Err("a ramp covers the whole road (no side)".into());
    }
    if v[2] <= 0.0 {
        return Err(format!("the ramp's length l = {} must be > 0", v[2]));
    }
    if v[0].abs() >= 0.5 {
        return Err(format!(
            "the ramp's slope g = {} must be in (-0.5, 0.5) rad",
            v[0]
        ));
    }
    Ok(Ramp {
        grade: v[0],
        s: v[1],
        length: v[2],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn patches_bumps_and_ramps_parse_and_apply() {
        let s = Surface::parse(
            "wet 100..150; ice left 120..130; mu=0.5 right 0..10",
            "h=0.05 s=200 l=0.5; h=-0.02 s=200 l=1 right",
            "g=0.1 s=300 l=50",
            0.02,
        )
        .unwrap();
        assert_eq!(s.under(50.0, 1.0).mu, 1.0);
        assert_eq!(s.under(110.0, 1.0).mu, 0.82);
        assert_eq!(s.under(125.0, 0.8).mu, 0.1, "the later patch wins");
        assert_eq!(s.under(125.0, -0.8).mu, 0.82, "ice on the left only");
        assert_eq!(s.under(5.0, -0.5).mu, 0.5);
        assert_eq!(s.under(5.0, 0.5).mu, 1.0);
        // the cosine bump: full height at its middle, zero at its ends
        assert!((s.under(200.25, 0.5).height - 0.05).abs() < 1e-15);
        assert_eq!(s.under(200.0, 0.5).height, 0.0);
        let both = 0.05 * 0.5 * (1.0 - (2.0 * PI * 0.2).cos())
            - 0.02 * 0.5 * (1.0 - (2.0 * PI * 0.1).cos());
        assert!((s.under(200.1, -0.5).height - both).abs() < 1e-12);
        assert_eq!(s.route_grade(320.0), 0.1);
        assert_eq!(s.route_grade(350.0), 0.0);
        // heading along the route: grade and bank are the route's; across it they swap
        let (g, b) = s.body_slopes(320.0, 0.0);
        assert!((g - 0.1).abs() < 1e-15 && (b - 0.02).abs() < 1e-15);
        let (g, b) = s.body_slopes(320.0, PI / 2.0);
        assert!((g - 0.02).abs() < 1e-12 && (b + 0.1).abs() < 1e-12);
        assert_eq!(Surface::default().body_slopes(0.0, 0.3), (0.0, 0.0));
    }

    #[test]
    fn bad_items_are_named() {
        for (p, b, r, c, needle) in [
            ("ice 150..100", "", "", 0.0, "patches: item 1 \"ice 150..100\" is invalid: the patch has a negative length"),
            ("wet 0..1; mu=-0.5 0..10", "", "", 0.0, "patches: item 2 \"mu=-0.5 0..10\" is invalid: the friction scale mu = -0.5 must be >= 0"),
            ("mu=nan 0..1", "", "", 0.0, "mu = NaN must be finite"),
            ("gravel 0..1", "", "", 0.0, "unknown surface \"gravel\""),
            ("ice up 0..1", "", "", 0.0, "unknown side \"up\""),
            ("", "h=0.1 s=3", "", 0.0, "bumps: item 1 \"h=0.1 s=3\" is invalid: l= is missing"),
            ("", "h=0.1 s=3 l=-1", "", 0.0, "l = -1 must be > 0"),
            ("", "", "g=0.7 s=0 l=10", 0.0, "ramps: item 1"),
            ("", "", "", 0.6, "crossfall = 0.6 rad is invalid"),
        ] {
            let e = Surface::parse(p, b, r, c).unwrap_err();
            assert!(e.contains(needle), "{e}");
        }
        assert_eq!(
            Surface::parse(" ; ", "", "", 0.0).unwrap(),
            Surface::default()
        );
    }
}
