//! Piecewise-polynomial tables of odd functions, for functions a model evaluates millions
//! of times with fixed parameters ([`crate::ShapeTable`]; the vehicle's slip-angle atan).

use wide::{f64x4, CmpLt};

/// Intervals of a table.
const INTERVALS: usize = 128;
/// Coefficients per interval (degree 7).
const COEFFICIENTS: usize = 8;

/// An odd function f (f(-u) = -f(u), f(0) = 0, smooth on [0, ∞) with a smooth approach to
/// its limit) as a piecewise polynomial, checked against f when built.
///
/// With t = |u|/(|u| + k) ∈ [0, 1) (k the `scale`), f(u) = sign(u) t q(t): q is interpolated
/// on 128 equal intervals of t by degree-7 polynomials at Chebyshev nodes, evaluated in
/// Estrin's scheme. t q makes the table exactly 0 at u = 0 and keeps its relative accuracy
/// at small u. Each interval is compared with f at 33 points when the table is built; an
/// interval that misses the tolerance is marked, and [`OddTable::eval`] returns `None`
/// there, at t = 1 (|u| beyond about 1e16 k) and for NaN: the caller evaluates f.
#[derive(Debug, Clone, PartialEq)]
pub struct OddTable {
    scale: f64,
    /// monomial coefficients in the interval's local variable s ∈ [-1, 1]; NaN first
    /// coefficient: the interval is not used
    coefficients: Box<[[f64; COEFFICIENTS]; INTERVALS]>,
}

impl OddTable {
    /// The table of `f` with map scale `scale` (> 0; about where f bends) and `tolerance`
    /// (absolute).
    pub fn new(f: impl Fn(f64) -> f64, scale: f64, tolerance: f64) -> OddTable {
        let n = INTERVALS as f64;
        let exact = |t: f64| f(scale * t / (1.0 - t));
        let mut coefficients = Box::new([[0.0; COEFFICIENTS]; INTERVALS]);
        for (i, c) in coefficients.iter_mut().enumerate() {
            let (lo, hi) = (i as f64 / n, (i + 1) as f64 / n);
            let at = |s: f64| 0.5 * (lo + hi) + 0.5 * (hi - lo) * s;
            // q(t) = f / t at the Chebyshev nodes (interior points: t > 0)
            *c = interpolate(|s| exact(at(s)) / at(s));
            let good = (0..=32).all(|k| {
                let t = at(k as f64 / 16.0 - 1.0);
                t >= 1.0 || (t * eval_poly(c, k as f64 / 16.0 - 1.0) - exact(t)).abs() <= tolerance
            });
            if !good {
                c[0] = f64::NAN;
            }
        }
        OddTable {
            scale,
            coefficients,
        }
    }

    /// Fraction of the intervals that use the polynomials.
    pub fn coverage(&self) -> f64 {
        let good = self.coefficients.iter().filter(|c| !c[0].is_nan()).count();
        good as f64 / INTERVALS as f64
    }

    /// f(u) from the table, `None` where the table does not cover u.
    #[inline]
    pub fn eval(&self, u: f64) -> Option<f64> {
        let a = u.abs();
        let t = a / (a + self.scale);
        // t < 1 also excludes NaN
        if t < 1.0 {
            let pos = t * INTERVALS as f64;
            // (via i32: f64 -> usize takes several instructions more)
            let i = (pos as i32).min(INTERVALS as i32 - 1);
            let c = &self.coefficients[i as usize];
            if !c[0].is_nan() {
                let v = t * eval_poly(c, 2.0 * (pos - i as f64) - 1.0);
                // odd (q itself may be negative)
                return Some(if u.is_sign_negative() { -v } else { v });
            }
        }
        None
    }

    /// [`OddTable::eval`] of four values at once (SIMD), and which of them the table answered
    /// (`false`: the value is meaningless, evaluate f).
    #[inline(always)]
    pub fn eval4(&self, u: [f64; 4]) -> ([f64; 4], [bool; 4]) {
        let uv = f64x4::from(u);
        let a = uv.abs();
        let t = a / (a + f64x4::splat(self.scale));
        let pos = (t * f64x4::splat(INTERVALS as f64)).to_array();
        let inside = t.cmp_lt(f64x4::ONE).move_mask();
        let mut index = [0usize; 4];
        let mut s = [0.0; 4];
        for k in 0..4 {
            // NaN and t >= 1 land in the last interval; `inside` discards them
            let i = (pos[k] as i32).min(INTERVALS as i32 - 1);
            index[k] = i as usize;
            s[k] = 2.0 * (pos[k] - i as f64) - 1.0;
        }
        let rows = index.map(|i| &self.coefficients[i]);
        let c = |j: usize| f64x4::from([rows[0][j], rows[1][j], rows[2][j], rows[3][j]]);
        let s = f64x4::from(s);
        let s2 = s * s;
        let s4 = s2 * s2;
        let lo = (c(0) + c(1) * s) + s2 * (c(2) + c(3) * s);
        let hi = (c(4) + c(5) * s) + s2 * (c(6) + c(7) * s);
        let v = (t * (lo + s4 * hi)).to_array();
        let mut out = [0.0; 4];
        let mut answered = [false; 4];
        for k in 0..4 {
            out[k] = if u[k].is_sign_negative() { -v[k] } else { v[k] };
            answered[k] = inside & (1 << k) != 0 && !rows[k][0].is_nan();
        }
        (out, answered)
    }
}

/// Degree-7 interpolant of f at the Chebyshev nodes of [-1, 1], as monomial coefficients.
fn interpolate(f: impl Fn(f64) -> f64) -> [f64; COEFFICIENTS] {
    const M: usize = COEFFICIENTS;
    let theta = |k: usize| std::f64::consts::PI * (2 * k + 1) as f64 / (2 * M) as f64;
    let values: [f64; M] = core::array::from_fn(|k| f(theta(k).cos()));
    // Chebyshev coefficients a_j = 2/M Σ f_k cos(j θ_k) (a_0 halved)
    let a: [f64; M] = core::array::from_fn(|j| {
        let sum: f64 = (0..M)
            .map(|k| values[k] * (j as f64 * theta(k)).cos())
            .sum();
        sum * 2.0 / M as f64 * if j == 0 { 0.5 } else { 1.0 }
    });
    // monomial form: T_0 = 1, T_1 = s, T_{j+1} = 2 s T_j - T_{j-1}
    let mut out = [0.0; M];
    let (mut prev, mut cur) = ([0.0; M], [0.0; M]);
    prev[0] = 1.0;
    cur[1] = 1.0;
    for (j, &aj) in a.iter().enumerate() {
        let tj = match j {
            0 => prev,
            1 => cur,
            _ => {
                let mut next = [0.0; M];
                for k in 0..M {
                    next[k] = if k > 0 { 2.0 * cur[k - 1] } else { 0.0 } - prev[k];
                }
                (prev, cur) = (cur, next);
                next
            }
        };
        for k in 0..M {
            out[k] += aj * tj[k];
        }
    }
    out
}

/// c0 + c1 s + ... + c7 s⁷ in Estrin's scheme (a shorter dependency chain than Horner's).
#[inline(always)]
fn eval_poly(c: &[f64; COEFFICIENTS], s: f64) -> f64 {
    let s2 = s * s;
    let s4 = s2 * s2;
    let lo = (c[0] + c[1] * s) + s2 * (c[2] + c[3] * s);
    let hi = (c[4] + c[5] * s) + s2 * (c[6] + c[7] * s);
    lo + s4 * hi
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Largest |table - f| on a dense grid (where the table answers), and the coverage.
    fn check(table: &OddTable, f: impl Fn(f64) -> f64) -> f64 {
        let mut worst = 0.0f64;
        let log = (0..=20_000).map(|k| 10f64.powf(-10.0 + k as f64 * 1e-3));
        let lin = (0..=20_000).map(|k| k as f64 * 2e-4);
        for u in log.chain(lin) {
            for u in [u, -u] {
                if let Some(v) = table.eval(u) {
                    worst = worst.max((v - f(u)).abs());
                }
            }
        }
        worst
    }

    #[test]
    fn atan_and_tanh_tables() {
        let atan = OddTable::new(f64::atan, 1.0, 4e-15);
        let err = check(&atan, f64::atan);
        eprintln!("atan: max error {err:e}, coverage {}", atan.coverage());
        assert!(err <= 8e-15, "{err:e}");
        // to |u| = 6 at least (t = 6/7); beyond, the rounding of q t nears the tolerance
        assert!(atan.coverage() >= 6.0 / 7.0, "{}", atan.coverage());
        let tanh = OddTable::new(f64::tanh, 2.0, 1e-14);
        let err = check(&tanh, f64::tanh);
        eprintln!("tanh: max error {err:e}, coverage {}", tanh.coverage());
        assert!(err <= 2e-14, "{err:e}");
        assert_eq!(tanh.coverage(), 1.0);
    }

    /// eval4 is eval, lane by lane, bit for bit.
    #[test]
    fn four_lanes_equal_one() {
        let atan = OddTable::new(f64::atan, 1.0, 4e-15);
        let kink = OddTable::new(|u: f64| u.clamp(-1.3, 1.3), 1.0, 1e-12);
        let mut values: Vec<f64> = (0..4000).map(|k| (k as f64 - 2000.0) * 7.3e-3).collect();
        values.extend([
            0.0,
            -0.0,
            f64::NAN,
            f64::INFINITY,
            -1e300,
            1e-300,
            1.3,
            50.0,
        ]);
        for table in [&atan, &kink] {
            for chunk in values.chunks(4) {
                let mut u = [0.25; 4];
                u[..chunk.len()].copy_from_slice(chunk);
                let (v, ok) = table.eval4(u);
                for k in 0..4 {
                    match table.eval(u[k]) {
                        Some(one) => {
                            assert!(ok[k], "{}", u[k]);
                            assert_eq!(v[k].to_bits(), one.to_bits(), "{}", u[k]);
                        }
                        None => assert!(!ok[k], "{}", u[k]),
                    }
                }
            }
        }
    }

    #[test]
    fn special_values_and_refused_intervals() {
        let atan = OddTable::new(f64::atan, 1.0, 4e-15);
        assert_eq!(atan.eval(0.0), Some(0.0));
        assert!(atan.eval(-0.0).unwrap().is_sign_negative());
        assert_eq!(atan.eval(f64::NAN), None);
        assert_eq!(atan.eval(f64::INFINITY), None);
        assert_eq!(atan.eval(1e300), None);
        // a function the polynomials cannot follow (a kink at u = 1.3, inside an interval):
        // that interval is refused, the others answer
        let kink = |u: f64| u.clamp(-1.3, 1.3);
        let table = OddTable::new(kink, 1.0, 1e-12);
        assert!(
            table.coverage() < 1.0 && table.coverage() > 0.9,
            "{}",
            table.coverage()
        );
        assert_eq!(table.eval(1.3), None);
        assert!((table.eval(1.0).unwrap() - 1.0).abs() <= 1e-12);
        assert!(check(&table, kink) <= 1e-12);
    }
}
