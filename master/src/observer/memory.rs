//! Results kept in memory: every row of every column, for Python, parameter studies and tests.

use super::{Column, Observer, Row};
use crate::error::Result;

/// Keeps every row: `time`, and per column its numbers (Real, Integer and Enumeration as f64,
/// Boolean 0/1) or, for String columns, its texts.
#[derive(Debug, Clone, Default)]
pub struct MemoryObserver {
    pub names: Vec<String>,
    pub time: Vec<f64>,
    /// per column, one value per row (NaN for String columns)
    pub numbers: Vec<Vec<f64>>,
    /// per column, one text per row for String columns (empty for the others)
    pub texts: Vec<Vec<String>>,
    strings: Vec<bool>,
}

impl MemoryObserver {
    pub fn new() -> MemoryObserver {
        MemoryObserver::default()
    }

    /// The numbers of the column named `name`.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        let i = self.names.iter().position(|n| n == name)?;
        Some(&self.numbers[i])
    }
}

impl Observer for MemoryObserver {
    fn start(&mut self, columns: &[Column]) -> Result<()> {
        self.names = columns.iter().map(|c| c.name.clone()).collect();
        self.strings = columns
            .iter()
            .map(|c| c.ty == crate::fmi::model_description::VarType::String)
            .collect();
        self.time.clear();
        self.numbers = vec![Vec::new(); columns.len()];
        self.texts = vec![Vec::new(); columns.len()];
        Ok(())
    }

    fn observe(&mut self, row: &Row<'_>) -> Result<()> {
        self.time.push(row.time);
        for (col, values) in self.numbers.iter_mut().enumerate() {
            values.push(row.numbers[col]);
            if self.strings[col] {
                self.texts[col].push(row.texts[col].clone());
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::model_description::VarType;

    fn col(name: &str, ty: VarType) -> Column {
        Column {
            name: name.into(),
            inst: 0,
            vr: 0,
            ty,
            scale: None,
        }
    }

    #[test]
    fn keeps_every_row() {
        let mut m = MemoryObserver::new();
        m.start(&[col("a.x", VarType::Real), col("a.s", VarType::String)])
            .unwrap();
        let texts = ["".to_string(), "one".to_string()];
        m.observe(&Row {
            time: 0.0,
            numbers: &[1.5, f64::NAN],
            texts: &texts,
        })
        .unwrap();
        let texts = ["".to_string(), "two".to_string()];
        m.observe(&Row {
            time: 0.1,
            numbers: &[-2.0, f64::NAN],
            texts: &texts,
        })
        .unwrap();
        m.finish().unwrap();
        assert_eq!(m.time, [0.0, 0.1]);
        assert_eq!(m.column("a.x").unwrap(), [1.5, -2.0]);
        assert_eq!(m.texts[1], ["one", "two"]);
        assert!(m.texts[0].is_empty());
        assert!(m.column("nope").is_none());
    }
}
