//! Per-column statistics of a run (min, max, mean, RMS, final value), for parameter studies
//! that keep one line per run instead of every row.

use super::{Column, Observer, Row};
use crate::error::Result;
use crate::fmi::model_description::VarType;

/// The statistics of one column over the rows of a run (String columns are left out).
#[derive(Debug, Clone, PartialEq)]
pub struct ColumnSummary {
    pub name: String,
    pub rows: usize,
    pub min: f64,
    pub max: f64,
    /// the arithmetic mean of the rows
    pub mean: f64,
    /// the root mean square of the rows
    pub rms: f64,
    /// the value in the last row
    pub last: f64,
}

#[derive(Debug, Clone)]
struct Accumulator {
    name: String,
    col: usize,
    rows: usize,
    min: f64,
    max: f64,
    sum: f64,
    sum_squares: f64,
    last: f64,
}

/// Accumulates [`ColumnSummary`]s while a run goes; nothing is kept per row.
#[derive(Debug, Clone, Default)]
pub struct SummaryObserver {
    columns: Vec<Accumulator>,
}

impl SummaryObserver {
    pub fn new() -> SummaryObserver {
        SummaryObserver::default()
    }

    /// The statistics of every numeric column, in column order (NaN for a run without rows).
    pub fn summaries(&self) -> Vec<ColumnSummary> {
        self.columns
            .iter()
            .map(|a| {
                let n = a.rows as f64;
                let (mean, rms) = if a.rows == 0 {
                    (f64::NAN, f64::NAN)
                } else {
                    (a.sum / n, (a.sum_squares / n).sqrt())
                };
                ColumnSummary {
                    name: a.name.clone(),
                    rows: a.rows,
                    min: if a.rows == 0 { f64::NAN } else { a.min },
                    max: if a.rows == 0 { f64::NAN } else { a.max },
                    mean,
                    rms,
                    last: a.last,
                }
            })
            .collect()
    }

    /// The statistics of the column named `name`.
    pub fn summary(&self, name: &str) -> Option<ColumnSummary> {
        self.summaries().into_iter().find(|s| s.name == name)
    }
}

impl Observer for SummaryObserver {
    fn start(&mut self, columns: &[Column]) -> Result<()> {
        self.columns = columns
            .iter()
            .enumerate()
            .filter(|(_, c)| c.ty != VarType::String)
            .map(|(col, c)| Accumulator {
                name: c.name.clone(),
                col,
                rows: 0,
                min: f64::INFINITY,
                max: f64::NEG_INFINITY,
                sum: 0.0,
                sum_squares: 0.0,
                last: f64::NAN,
            })
            .collect();
        Ok(())
    }

    fn observe(&mut self, row: &Row<'_>) -> Result<()> {
        for a in &mut self.columns {
            let x = row.numbers[a.col];
            a.rows += 1;
            a.min = a.min.min(x);
            a.max = a.max.max(x);
            a.sum += x;
            a.sum_squares += x * x;
            a.last = x;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn min_max_mean_rms_final() {
        let mut s = SummaryObserver::new();
        let cols = [
            Column {
                name: "a.x".into(),
                inst: 0,
                vr: 1,
                ty: VarType::Real,
                scale: None,
            },
            Column {
                name: "a.s".into(),
                inst: 0,
                vr: 2,
                ty: VarType::String,
                scale: None,
            },
            Column {
                name: "a.n".into(),
                inst: 0,
                vr: 3,
                ty: VarType::Integer,
                scale: None,
            },
        ];
        s.start(&cols).unwrap();
        let texts = vec![String::new(); 3];
        for (t, x, n) in [(0.0, 3.0, 1.0), (0.1, -4.0, 2.0), (0.2, 1.0, 3.0)] {
            s.observe(&Row {
                time: t,
                numbers: &[x, f64::NAN, n],
                texts: &texts,
            })
            .unwrap();
        }
        let x = s.summary("a.x").unwrap();
        assert_eq!((x.rows, x.min, x.max, x.last), (3, -4.0, 3.0, 1.0));
        assert_eq!(x.mean, 0.0);
        assert!((x.rms - (26.0f64 / 3.0).sqrt()).abs() < 1e-15);
        assert!(
            s.summary("a.s").is_none(),
            "String columns have no statistics"
        );
        let n = s.summary("a.n").unwrap();
        assert_eq!((n.mean, n.last), (2.0, 3.0));
    }

    #[test]
    fn no_rows_gives_nan() {
        let mut s = SummaryObserver::new();
        s.start(&[Column {
            name: "x".into(),
            inst: 0,
            vr: 0,
            ty: VarType::Real,
            scale: None,
        }])
        .unwrap();
        let x = s.summary("x").unwrap();
        assert_eq!(x.rows, 0);
        assert!(x.min.is_nan() && x.mean.is_nan() && x.rms.is_nan() && x.last.is_nan());
    }
}
