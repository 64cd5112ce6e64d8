//! Summary quantities of a TestRun as CarMaker reports them (stopping distance, mean
//! deceleration, maximum lateral acceleration, lap time, maximum lateral deviation), computed
//! from the recorded columns after the run. A system names them in its SSD
//! (`crate::ssp::SUMMARY_ANNOTATION`); the definitions are in the README ("Summary quantities").

use super::{Column, Observer, Row};
use crate::error::Result;

/// One quantity a TestRun asks for.
#[derive(Debug, Clone, PartialEq)]
pub struct Quantity {
    /// the name printed and written (default: the kind's)
    pub name: String,
    pub kind: QuantityKind,
}

/// What a quantity measures, and from which columns (`instance.variable`).
#[derive(Debug, Clone, PartialEq)]
pub enum QuantityKind {
    /// Distance travelled (trapezoidal integral of `speed` over the rows) from the brake onset
    /// (the first row with `brake` > `level`) to standstill (the first row after it with
    /// `speed` <= `standstill`).
    StoppingDistance {
        speed: String,
        brake: String,
        level: f64,
        standstill: f64,
    },
    /// (speed at the onset - speed at standstill) / (time from the onset to standstill), with
    /// onset and standstill as for the stopping distance.
    MeanDeceleration {
        speed: String,
        brake: String,
        level: f64,
        standstill: f64,
    },
    /// max |column| over the rows (`max_ay`: the lateral acceleration).
    MaxAy { column: String },
    /// max |column| over the rows (`max_lateral_deviation`: the Driver's lateral error).
    MaxLateralDeviation { column: String },
    /// Time for the travelled `distance` column to grow from `from` to `from + length`, both
    /// crossings interpolated linearly between rows.
    LapTime {
        distance: String,
        from: f64,
        length: f64,
    },
}

impl QuantityKind {
    /// The kind's name in the annotation.
    pub fn keyword(&self) -> &'static str {
        match self {
            QuantityKind::StoppingDistance { .. } => "stopping_distance",
            QuantityKind::MeanDeceleration { .. } => "mean_deceleration",
            QuantityKind::MaxAy { .. } => "max_ay",
            QuantityKind::MaxLateralDeviation { .. } => "max_lateral_deviation",
            QuantityKind::LapTime { .. } => "lap_time",
        }
    }

    pub fn unit(&self) -> &'static str {
        match self {
            QuantityKind::StoppingDistance { .. } | QuantityKind::MaxLateralDeviation { .. } => "m",
            QuantityKind::MeanDeceleration { .. } | QuantityKind::MaxAy { .. } => "m/s2",
            QuantityKind::LapTime { .. } => "s",
        }
    }

    /// The columns it reads.
    pub fn columns(&self) -> Vec<&str> {
        match self {
            QuantityKind::StoppingDistance { speed, brake, .. }
            | QuantityKind::MeanDeceleration { speed, brake, .. } => vec![speed, brake],
            QuantityKind::MaxAy { column } | QuantityKind::MaxLateralDeviation { column } => {
                vec![column]
            }
            QuantityKind::LapTime { distance, .. } => vec![distance],
        }
    }
}

/// A computed quantity; `value` is NaN when the run did not get there (no brake onset, no
/// standstill, the lap not completed), with `note` saying why.
#[derive(Debug, Clone, PartialEq)]
pub struct QuantityValue {
    pub name: String,
    pub kind: &'static str,
    pub value: f64,
    pub unit: &'static str,
    pub note: String,
}

/// Keeps the time and the columns the quantities read, then computes them.
#[derive(Debug, Clone, Default)]
pub struct QuantitiesObserver {
    quantities: Vec<Quantity>,
    /// per needed column: its name and index in the row (None: not recorded)
    needed: Vec<(String, Option<usize>)>,
    time: Vec<f64>,
    values: Vec<Vec<f64>>,
}

impl QuantitiesObserver {
    pub fn new(quantities: &[Quantity]) -> QuantitiesObserver {
        QuantitiesObserver {
            quantities: quantities.to_vec(),
            ..Default::default()
        }
    }

    /// The names of the columns the quantities need recorded.
    pub fn needed_columns(quantities: &[Quantity]) -> Vec<String> {
        let mut names: Vec<String> = Vec::new();
        for q in quantities {
            for c in q.kind.columns() {
                if !names.iter().any(|n| n == c) {
                    names.push(c.to_string());
                }
            }
        }
        names
    }

    fn series(&self, name: &str) -> &[f64] {
        let i = self.needed.iter().position(|(n, _)| n == name);
        &self.values[i.expect("start() lists every needed column")]
    }

    /// The first column `q` reads that the run does not record.
    fn missing<'q>(&self, q: &'q Quantity) -> Option<&'q str> {
        q.kind
            .columns()
            .into_iter()
            .find(|c| self.needed.iter().any(|(n, i)| n == c && i.is_none()))
    }

    /// The quantities, in the order the system names them.
    pub fn values(&self) -> Vec<QuantityValue> {
        self.quantities
            .iter()
            .map(|q| {
                let not_recorded;
                let (value, note) = match &q.kind {
                    _ if self.missing(q).is_some() => {
                        not_recorded = format!("{} is not recorded", self.missing(q).unwrap_or(""));
                        (f64::NAN, not_recorded.as_str())
                    }
                    QuantityKind::StoppingDistance {
                        speed,
                        brake,
                        level,
                        standstill,
                    } => match braking(
                        &self.time,
                        self.series(speed),
                        self.series(brake),
                        *level,
                        *standstill,
                    ) {
                        Ok((i0, i1)) => (trapezoid(&self.time, self.series(speed), i0, i1), ""),
                        Err(why) => (f64::NAN, why),
                    },
                    QuantityKind::MeanDeceleration {
                        speed,
                        brake,
                        level,
                        standstill,
                    } => {
                        let v = self.series(speed);
                        match braking(&self.time, v, self.series(brake), *level, *standstill) {
                            Ok((i0, i1)) if i1 > i0 => {
                                ((v[i0] - v[i1]) / (self.time[i1] - self.time[i0]), "")
                            }
                            Ok(_) => (f64::NAN, "standstill at the brake onset"),
                            Err(why) => (f64::NAN, why),
                        }
                    }
                    QuantityKind::MaxAy { column }
                    | QuantityKind::MaxLateralDeviation { column } => {
                        let m = self
                            .series(column)
                            .iter()
                            .filter(|v| v.is_finite())
                            .fold(f64::NAN, |m, v| m.max(v.abs()));
                        (m, if m.is_nan() { "no finite values" } else { "" })
                    }
                    QuantityKind::LapTime {
                        distance,
                        from,
                        length,
                    } => {
                        let d = self.series(distance);
                        match (
                            crossing(&self.time, d, *from),
                            crossing(&self.time, d, from + length),
                        ) {
                            (Some(a), Some(b)) => (b - a, ""),
                            _ => (f64::NAN, "the lap was not completed"),
                        }
                    }
                };
                QuantityValue {
                    name: q.name.clone(),
                    kind: q.kind.keyword(),
                    value,
                    unit: q.kind.unit(),
                    note: note.to_string(),
                }
            })
            .collect()
    }
}

/// The rows of the brake onset and of standstill after it.
fn braking(
    time: &[f64],
    speed: &[f64],
    brake: &[f64],
    level: f64,
    standstill: f64,
) -> std::result::Result<(usize, usize), &'static str> {
    let i0 = brake
        .iter()
        .position(|b| *b > level)
        .ok_or("the brake never exceeds its level")?;
    let i1 = (i0..time.len())
        .find(|&i| speed[i].abs() <= standstill)
        .ok_or("no standstill after the brake onset")?;
    Ok((i0, i1))
}

/// The trapezoidal integral of `y` over `t` from row `i0` to row `i1`.
fn trapezoid(t: &[f64], y: &[f64], i0: usize, i1: usize) -> f64 {
    (i0..i1)
        .map(|i| 0.5 * (y[i] + y[i + 1]) * (t[i + 1] - t[i]))
        .sum()
}

/// The first time `y` reaches `level` (from below or at a row), interpolated linearly.
fn crossing(t: &[f64], y: &[f64], level: f64) -> Option<f64> {
    if y.first().is_some_and(|y0| *y0 >= level) {
        return Some(t[0]);
    }
    (1..t.len()).find_map(|i| {
        (y[i - 1] < level && y[i] >= level)
            .then(|| t[i - 1] + (level - y[i - 1]) / (y[i] - y[i - 1]) * (t[i] - t[i - 1]))
    })
}

impl Observer for QuantitiesObserver {
    fn start(&mut self, columns: &[Column]) -> Result<()> {
        self.needed.clear();
        for name in Self::needed_columns(&self.quantities) {
            // a run recording less (`--record`) reports the quantity as not available
            let i = columns.iter().position(|c| c.name == name);
            self.needed.push((name, i));
        }
        self.values = vec![Vec::new(); self.needed.len()];
        self.time.clear();
        Ok(())
    }

    fn observe(&mut self, row: &Row<'_>) -> Result<()> {
        self.time.push(row.time);
        for ((_, i), v) in self.needed.iter().zip(self.values.iter_mut()) {
            v.push(i.map_or(f64::NAN, |i| row.numbers[i]));
        }
        Ok(())
    }
}

/// The `<output>.summary.csv` text: `quantity,kind,value,unit,note`.
pub fn summary_csv(values: &[QuantityValue]) -> String {
    let mut s = String::from("quantity,kind,value,unit,note\n");
    for v in values {
        s.push_str(&format!(
            "{},{},{},{},{}\n",
            csv_cell(&v.name),
            v.kind,
            v.value,
            v.unit,
            csv_cell(&v.note)
        ));
    }
    s
}

fn csv_cell(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(q: QuantityKind, names: &[&str], rows: &[(f64, Vec<f64>)]) -> QuantityValue {
        let quantity = Quantity {
            name: q.keyword().into(),
            kind: q,
        };
        let mut o = QuantitiesObserver::new(&[quantity]);
        let cols: Vec<Column> = names
            .iter()
            .enumerate()
            .map(|(i, n)| Column {
                name: n.to_string(),
                inst: 0,
                vr: i as u32,
                ty: crate::fmi::model_description::VarType::Real,
                scale: None,
            })
            .collect();
        o.start(&cols).unwrap();
        let texts = vec![String::new(); names.len()];
        for (t, v) in rows {
            o.observe(&Row {
                time: *t,
                numbers: v,
                texts: &texts,
            })
            .unwrap();
        }
        o.values().remove(0)
    }

    /// Constant deceleration a from v0 after t0: distance v0^2 / (2 a), exact for the
    /// trapezoid when the stop falls on a row.
    #[test]
    fn braking_at_constant_deceleration_matches_the_closed_form() {
        let (v0, a, t0, dt) = (20.0, 8.0, 1.0, 0.005);
        let rows: Vec<(f64, Vec<f64>)> = (0..=1000)
            .map(|i| {
                let t = i as f64 * dt;
                let braking = t > t0 - 1e-12;
                let v = if braking {
                    (v0 - a * (t - t0)).max(0.0)
                } else {
                    v0
                };
                (t, vec![v, if braking { 0.5 } else { 0.0 }])
            })
            .collect();
        let speed = "car.v".to_string();
        let brake = "drv.brake".to_string();
        let sd = run(
            QuantityKind::StoppingDistance {
                speed: speed.clone(),
                brake: brake.clone(),
                level: 0.01,
                standstill: 1e-9,
            },
            &["car.v", "drv.brake"],
            &rows,
        );
        assert!((sd.value - v0 * v0 / (2.0 * a)).abs() < 1e-9, "{sd:?}");
        let md = run(
            QuantityKind::MeanDeceleration {
                speed,
                brake,
                level: 0.01,
                standstill: 1e-9,
            },
            &["car.v", "drv.brake"],
            &rows,
        );
        assert!((md.value - a).abs() < 1e-9, "{md:?}");
    }

    #[test]
    fn no_onset_gives_nan_and_says_why() {
        let rows = vec![(0.0, vec![1.0, 0.0]), (1.0, vec![1.0, 0.0])];
        let v = run(
            QuantityKind::StoppingDistance {
                speed: "v".into(),
                brake: "b".into(),
                level: 0.01,
                standstill: 0.01,
            },
            &["v", "b"],
            &rows,
        );
        assert!(v.value.is_nan());
        assert_eq!(v.note, "the brake never exceeds its level");
    }

    /// Distance 10 t: the lap of 25 m from 5 m takes 2.5 s.
    #[test]
    fn lap_time_interpolates_both_crossings() {
        let rows: Vec<(f64, Vec<f64>)> = (0..=40)
            .map(|i| (i as f64 * 0.1, vec![10.0 * i as f64 * 0.1]))
            .collect();
        let v = run(
            QuantityKind::LapTime {
                distance: "d".into(),
                from: 5.0,
                length: 25.0,
            },
            &["d"],
            &rows,
        );
        assert!((v.value - 2.5).abs() < 1e-12, "{v:?}");
        let short = run(
            QuantityKind::LapTime {
                distance: "d".into(),
                from: 5.0,
                length: 50.0,
            },
            &["d"],
            &rows,
        );
        assert!(short.value.is_nan());
    }

    #[test]
    fn maxima_take_the_absolute_value() {
        let rows = vec![
            (0.0, vec![1.0]),
            (0.1, vec![-3.5]),
            (0.2, vec![2.0]),
            (0.3, vec![f64::NAN]),
        ];
        let v = run(
            QuantityKind::MaxAy {
                column: "ay".into(),
            },
            &["ay"],
            &rows,
        );
        assert_eq!(v.value, 3.5);
    }

    #[test]
    fn a_column_not_recorded_gives_nan() {
        let q = Quantity {
            name: "sd".into(),
            kind: QuantityKind::MaxAy {
                column: "car.ay".into(),
            },
        };
        let mut o = QuantitiesObserver::new(&[q]);
        o.start(&[]).unwrap();
        o.observe(&Row {
            time: 0.0,
            numbers: &[],
            texts: &[],
        })
        .unwrap();
        let v = o.values().remove(0);
        assert!(v.value.is_nan());
        assert_eq!(v.note, "car.ay is not recorded");
    }
}
