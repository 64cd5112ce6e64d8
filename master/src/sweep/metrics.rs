//! The metrics of a case: one number per metric from the recorded rows of one column, within
//! a time window (`from <= t <= to`, default the whole run). NaN where the metric does not
//! exist (no crossing, never settled, no rows in the window).

/// Which way a crossing goes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Direction {
    Rising,
    Falling,
    Either,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Stat {
    Min,
    Max,
    /// The largest magnitude, max |y|.
    Peak,
    /// The arithmetic mean of the rows.
    Mean,
    /// The root mean square of the rows.
    Rms,
    /// The value in the last row.
    Final,
    /// The trapezoidal integral over time.
    Integral,
    /// The time of the first crossing of `level`, interpolated linearly between rows.
    Crossing {
        level: f64,
        direction: Direction,
    },
    /// The time from which y stays within the band around `target` (default: the final
    /// value): |y - target| <= tol, tol = `tol` if given, else `band` times the largest
    /// deviation |y - target| in the window (2 % by default, as MATLAB's stepinfo).
    Settling {
        band: f64,
        tol: Option<f64>,
        target: Option<f64>,
    },
    /// The value of the metric's column at the first crossing of `level` by the column
    /// `when` (interpolated linearly), e.g. the speed at which a wheel first lifts.
    AtCrossing {
        when: String,
        level: f64,
        direction: Direction,
    },
}

/// The first crossing of `level` by `y` in `direction`: (row before, fraction to the next).
fn first_crossing(y: &[f64], level: f64, direction: Direction) -> Option<(usize, f64)> {
    for k in 1..y.len() {
        let (a, b) = (y[k - 1] - level, y[k] - level);
        let rising = a < 0.0 && b >= 0.0;
        let falling = a > 0.0 && b <= 0.0;
        let hit = match direction {
            Direction::Rising => rising,
            Direction::Falling => falling,
            Direction::Either => rising || falling,
        };
        if hit {
            return Some((k - 1, a / (a - b)));
        }
    }
    None
}

#[derive(Debug, Clone, PartialEq)]
pub struct Metric {
    /// The summary column's name.
    pub name: String,
    /// The recorded column, `instance.variable`.
    pub of: String,
    pub stat: Stat,
    pub from: Option<f64>,
    pub to: Option<f64>,
}

impl Metric {
    /// The second column a metric reads (`when` of [`Stat::AtCrossing`]).
    pub fn other_column(&self) -> Option<&str> {
        match &self.stat {
            Stat::AtCrossing { when, .. } => Some(when),
            _ => None,
        }
    }

    /// The metric of column `y` (and `w`, its [`Metric::other_column`]) sampled at `time`.
    pub fn compute(&self, time: &[f64], y: &[f64], w: Option<&[f64]>) -> f64 {
        let from = self.from.unwrap_or(f64::NEG_INFINITY);
        let to = self.to.unwrap_or(f64::INFINITY);
        let lo = time.partition_point(|&t| t < from);
        let hi = time.partition_point(|&t| t <= to);
        if lo >= hi {
            return f64::NAN;
        }
        let (t, y) = (&time[lo..hi], &y[lo..hi]);
        let n = y.len() as f64;
        match &self.stat {
            Stat::Min => y.iter().copied().fold(f64::INFINITY, f64::min),
            Stat::Max => y.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            Stat::Peak => y.iter().fold(0.0, |m: f64, v| m.max(v.abs())),
            Stat::Mean => y.iter().sum::<f64>() / n,
            Stat::Rms => (y.iter().map(|v| v * v).sum::<f64>() / n).sqrt(),
            Stat::Final => y[y.len() - 1],
            Stat::Integral => t
                .windows(2)
                .zip(y.windows(2))
                .map(|(t, y)| 0.5 * (y[0] + y[1]) * (t[1] - t[0]))
                .sum(),
            Stat::Crossing { level, direction } => match first_crossing(y, *level, *direction) {
                Some((k, f)) => t[k] + (t[k + 1] - t[k]) * f,
                None => f64::NAN,
            },
            Stat::AtCrossing {
                level, direction, ..
            } => {
                let Some(w) = w else { return f64::NAN };
                match first_crossing(&w[lo..hi], *level, *direction) {
                    Some((k, f)) => y[k] + (y[k + 1] - y[k]) * f,
                    None => f64::NAN,
                }
            }
            Stat::Settling { band, tol, target } => {
                let target = target.unwrap_or(y[y.len() - 1]);
                let tol = tol.unwrap_or_else(|| {
                    band * y.iter().fold(0.0, |m: f64, v| m.max((v - target).abs()))
                });
                match y.iter().rposition(|v| (v - target).abs() > tol) {
                    None => t[0],
                    Some(k) if k + 1 < y.len() => t[k + 1],
                    Some(_) => f64::NAN,
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn metric(stat: Stat) -> Metric {
        Metric {
            name: "m".into(),
            of: "a.y".into(),
            stat,
            from: None,
            to: None,
        }
    }

    #[test]
    fn statistics_against_closed_forms() {
        // y = sin(2 pi t) on [0, 1], 1001 rows
        let t: Vec<f64> = (0..=1000).map(|k| k as f64 / 1000.0).collect();
        let y: Vec<f64> = t
            .iter()
            .map(|t| (2.0 * std::f64::consts::PI * t).sin())
            .collect();
        let close = |a: f64, b: f64, tol: f64| assert!((a - b).abs() < tol, "{a} vs {b}");
        close(metric(Stat::Max).compute(&t, &y, None), 1.0, 1e-12);
        close(metric(Stat::Min).compute(&t, &y, None), -1.0, 1e-12);
        close(metric(Stat::Peak).compute(&t, &y, None), 1.0, 1e-12);
        // RMS of a sine: 1/sqrt(2) (the 1001 rows count t = 0 and t = 1 both: tiny bias)
        close(
            metric(Stat::Rms).compute(&t, &y, None),
            std::f64::consts::FRAC_1_SQRT_2,
            1e-3,
        );
        close(metric(Stat::Mean).compute(&t, &y, None), 0.0, 1e-12);
        close(metric(Stat::Final).compute(&t, &y, None), 0.0, 1e-12);
        // the integral of sin^2... of sin over the first half: 1/pi
        let mut half = metric(Stat::Integral);
        half.to = Some(0.5);
        close(half.compute(&t, &y, None), 1.0 / std::f64::consts::PI, 1e-5);
        // first falling crossing of 0.5: at t = 5/12
        let cross = metric(Stat::Crossing {
            level: 0.5,
            direction: Direction::Falling,
        });
        close(cross.compute(&t, &y, None), 5.0 / 12.0, 1e-6);
        let rise = metric(Stat::Crossing {
            level: 0.5,
            direction: Direction::Rising,
        });
        close(rise.compute(&t, &y, None), 1.0 / 12.0, 1e-6);
        let never = metric(Stat::Crossing {
            level: 2.0,
            direction: Direction::Either,
        });
        assert!(never.compute(&t, &y, None).is_nan());
        let mut empty = metric(Stat::Max);
        empty.from = Some(2.0);
        assert!(empty.compute(&t, &y, None).is_nan());
    }

    #[test]
    fn settling_time_of_a_decaying_exponential() {
        // y = exp(-t): within 2 % of the largest deviation (1) from t = ln 50 on
        let t: Vec<f64> = (0..=10000).map(|k| k as f64 / 1000.0).collect();
        let y: Vec<f64> = t.iter().map(|t| (-t).exp()).collect();
        let s = metric(Stat::Settling {
            band: 0.02,
            tol: None,
            target: Some(0.0),
        });
        let ts = s.compute(&t, &y, None);
        assert!((ts - 50f64.ln()).abs() < 1.5e-3, "{ts}");
        let abs = metric(Stat::Settling {
            band: 0.02,
            tol: Some(0.1),
            target: Some(0.0),
        });
        assert!((abs.compute(&t, &y, None) - 10f64.ln()).abs() < 1.5e-3);
        // still outside at the end: not settled
        let never = metric(Stat::Settling {
            band: 0.02,
            tol: Some(1e-9),
            target: Some(0.0),
        });
        assert!(never.compute(&t, &y, None).is_nan());
    }

    #[test]
    fn value_at_the_crossing_of_another_column() {
        // v = 10 + t; a wheel lifts (w goes 0 -> 1) between t = 3.0 and 3.1: v there, at the
        // interpolated crossing of 0.5, is 13.05
        let t: Vec<f64> = (0..=50).map(|k| k as f64 / 10.0).collect();
        let v: Vec<f64> = t.iter().map(|t| 10.0 + t).collect();
        let w: Vec<f64> = t
            .iter()
            .map(|&t| if t > 3.05 { 1.0 } else { 0.0 })
            .collect();
        let m = metric(Stat::AtCrossing {
            when: "a.w".into(),
            level: 0.5,
            direction: Direction::Rising,
        });
        assert!((m.compute(&t, &v, Some(&w)) - 13.05).abs() < 1e-12);
        assert!(m.compute(&t, &v, Some(&vec![0.0; 51])).is_nan());
    }
}
