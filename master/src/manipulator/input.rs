//! Input signals from a CSV file (`cosim simulate --input-file`): a manipulator that sets
//! the FMU's inputs before each step, as fmpy does for Co-Simulation FMUs: continuous Real
//! inputs interpolated linearly, discrete ones held; at a repeated time (a jump) the value
//! after the jump; before the first / after the last row the first / last value.

use super::Manipulator;
use crate::error::{Error, Result};
use crate::fmi::model_description::{Causality, ModelDescription, VarType, Variability};
use crate::fmi::Instance;
use std::path::Path;

struct Signal {
    vr: u32,
    ty: VarType,
    discrete: bool,
    values: Vec<f64>,
}

impl Signal {
    /// The input `name` of `md`, checked (`file` names the table in messages).
    fn new(name: &str, file: &str, md: &ModelDescription) -> Result<Signal> {
        let Some(v) = md.variable(name) else {
            return Err(Error::invalid(format!(
                "{}: column \"{name}\" is not a variable of {}",
                file, md.model_name
            )));
        };
        if v.causality != Causality::Input {
            return Err(Error::invalid(format!(
                "{}: column \"{name}\" is not an input of {} (it is {})",
                file,
                md.model_name,
                crate::values::with_article(v.causality)
            )));
        }
        if v.ty == VarType::String {
            return Err(Error::invalid(format!(
                "{}: String input \"{name}\" cannot come from an input file",
                file
            )));
        }
        Ok(Signal {
            vr: v.value_reference,
            ty: v.ty,
            discrete: v.ty != VarType::Real
                || matches!(v.variability, Variability::Discrete | Variability::Tunable),
            values: Vec::new(),
        })
    }
}

pub struct InputTable {
    times: Vec<f64>,
    signals: Vec<Signal>,
}

/// Relative closeness used for "the same time" (as numpy.isclose does for fmpy).
fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-8 + 1e-5 * b.abs()
}

impl InputTable {
    pub fn read(path: &Path, md: &ModelDescription) -> Result<InputTable> {
        let file = std::fs::File::open(path).map_err(|e| Error::io(path, e))?;
        Self::parse(file, &path.display().to_string(), md)
    }

    /// Read an input table from `reader` (CSV text); `file` names it in messages.
    pub fn parse(
        reader: impl std::io::Read,
        file: &str,
        md: &ModelDescription,
    ) -> Result<InputTable> {
        let mut r = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .from_reader(reader);
        let header = r
            .headers()
            .map_err(|e| Error::invalid(format!("{}: {e}", file)))?
            .clone();
        if header.get(0).map(|h| h.trim_matches('"')) != Some("time") {
            return Err(Error::invalid(format!(
                "{}: the first column must be \"time\"",
                file
            )));
        }
        let mut signals = Vec::new();
        for name in header.iter().skip(1) {
            signals.push(Signal::new(name.trim_matches('"'), file, md)?);
        }
        let mut times = Vec::new();
        for (row, rec) in r.records().enumerate() {
            let line = row + 2;
            let rec = rec.map_err(|e| Error::invalid(format!("{}: {e}", file)))?;
            if rec.len() != signals.len() + 1 {
                return Err(Error::invalid(format!(
                    "{}:{line}: {} values, the header has {}",
                    file,
                    rec.len(),
                    signals.len() + 1
                )));
            }
            let num = |s: &str| -> Result<f64> {
                match s {
                    "true" => Ok(1.0),
                    "false" => Ok(0.0),
                    _ => s.parse::<f64>().map_err(|_| {
                        Error::invalid(format!("{}:{line}: \"{s}\" is not a number", file))
                    }),
                }
            };
            let t = num(&rec[0])?;
            if times.last().is_some_and(|&last| t < last) {
                return Err(Error::invalid(format!(
                    "{}:{line}: time {t} goes backwards",
                    file
                )));
            }
            times.push(t);
            for (s, cell) in signals.iter_mut().zip(rec.iter().skip(1)) {
                s.values.push(num(cell)?);
            }
        }
        if times.is_empty() {
            return Err(Error::invalid(format!("{}: no rows", file)));
        }
        Ok(InputTable { times, signals })
    }

    /// An input table from columns already in memory (the Python package's input arrays):
    /// `times`, and for each of `names` its values (Boolean as 0/1), checked as [`Self::parse`]
    /// checks a file; `label` names the table in messages.
    pub fn from_columns(
        label: &str,
        times: Vec<f64>,
        columns: Vec<(String, Vec<f64>)>,
        md: &ModelDescription,
    ) -> Result<InputTable> {
        if times.is_empty() {
            return Err(Error::invalid(format!("{label}: no rows")));
        }
        if let Some(k) = times.iter().position(|t| !t.is_finite()) {
            return Err(Error::invalid(format!(
                "{label}: row {}: time {} is not finite",
                k + 1,
                times[k]
            )));
        }
        if let Some(k) = times.windows(2).position(|w| w[1] < w[0]) {
            return Err(Error::invalid(format!(
                "{label}: row {}: time {} goes backwards",
                k + 2,
                times[k + 1]
            )));
        }
        let mut signals = Vec::with_capacity(columns.len());
        for (name, values) in columns {
            if values.len() != times.len() {
                return Err(Error::invalid(format!(
                    "{label}: column \"{name}\" has {} values for {} times",
                    values.len(),
                    times.len()
                )));
            }
            let mut s = Signal::new(&name, label, md)?;
            s.values = values;
            signals.push(s);
        }
        Ok(InputTable { times, signals })
    }

    /// The value of signal `s` at `time` (after any jump at `time`).
    fn value(&self, s: &Signal, time: f64) -> f64 {
        let t = &self.times;
        let n = t.len();
        // first index with t[i] >= time
        let i0 = t.partition_point(|&x| x < time);
        if i0 == 0 {
            return s.values[0];
        }
        if i0 == n {
            return s.values[n - 1];
        }
        if s.discrete {
            let mut i = i0 - 1;
            while i + 1 < n && (t[i + 1] < time || close(time, t[i + 1])) {
                i += 1;
            }
            return s.values[i];
        }
        if close(time, t[i0]) && i0 < n - 1 && close(t[i0], t[i0 + 1]) {
            let mut i = i0;
            while i < n - 1 && close(t[i], t[i + 1]) {
                i += 1;
            }
            return s.values[i];
        }
        let (a, b) = (i0 - 1, i0);
        let w0 = (t[b] - time) / (t[b] - t[a]);
        w0 * s.values[a] + (1.0 - w0) * s.values[b]
    }
}

impl Manipulator for InputTable {
    fn apply(&mut self, t: f64, instances: &mut [Box<dyn Instance>]) -> Result<()> {
        let inst = &mut instances[0];
        for s in &self.signals {
            let v = self.value(s, t);
            match s.ty {
                VarType::Real => inst.set_real(&[s.vr], &[v])?,
                VarType::Integer | VarType::Enumeration => {
                    inst.set_integer(&[s.vr], &[v.round() as i32])?
                }
                VarType::Boolean => inst.set_boolean(&[s.vr], &[v != 0.0])?,
                VarType::String => {}
            }
        }
        Ok(())
    }
}
