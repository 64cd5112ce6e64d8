//! Results and errors on their way to Python: the rows a [`MemoryObserver`] kept as a dict
//! of raw columns (`__init__.py` makes the structured array), and a [`cosim::Error`] as a
//! `SimulationError` with where it happened and the rows so far.

use crate::SimulationError;
use cosim::fmi::model_description::VarType;
use cosim::observer::{Column, MemoryObserver};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyList};

/// The FMI type of a column as `__init__.py` maps it to a NumPy dtype.
fn type_name(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Enumeration => "Enumeration",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

fn bytes_of<'py>(py: Python<'py>, values: &[f64]) -> Bound<'py, PyBytes> {
    let raw: Vec<u8> = values.iter().flat_map(|v| v.to_ne_bytes()).collect();
    PyBytes::new(py, &raw)
}

/// `{"names", "types", "time" (float64 bytes), "numbers" (float64 bytes per column),
/// "texts" (per column a list of str for String columns, else None)}`.
pub fn raw<'py>(
    py: Python<'py>,
    columns: &[Column],
    memory: &MemoryObserver,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let names: Vec<&str> = columns.iter().map(|c| c.name.as_str()).collect();
    let types: Vec<&str> = columns.iter().map(|c| type_name(c.ty)).collect();
    d.set_item("names", names)?;
    d.set_item("types", types)?;
    d.set_item("time", bytes_of(py, &memory.time))?;
    let numbers = PyList::empty(py);
    let texts = PyList::empty(py);
    // a run that failed before its first row has no columns in memory yet
    for (i, c) in columns.iter().enumerate() {
        let n = memory.numbers.get(i).map_or(&[][..], |v| v.as_slice());
        numbers.append(bytes_of(py, n))?;
        if c.ty == VarType::String {
            let t = memory.texts.get(i).cloned().unwrap_or_default();
            texts.append(t)?;
        } else {
            texts.append(py.None())?;
        }
    }
    d.set_item("numbers", numbers)?;
    d.set_item("texts", texts)?;
    Ok(d)
}

/// The instance and FMI call a message names: the library writes FMU errors as
/// `instance: fmi2Call returned ...` (and crashes of isolated FMUs as `instance: ... in
/// fmi2Call ...`).
fn location(message: &str, instances: &[String]) -> (Option<String>, Option<String>) {
    let instance = instances
        .iter()
        .filter(|n| {
            message
                .strip_prefix(n.as_str())
                .is_some_and(|rest| rest.starts_with(": "))
        })
        // the longest name that prefixes it (`car` and `car2`)
        .max_by_key(|n| n.len())
        .cloned();
    let call = message
        .split(|c: char| !c.is_ascii_alphanumeric())
        .find(|w| {
            (w.starts_with("fmi2") || w.starts_with("fmi3"))
                && w.len() > 4
                && w[4..].starts_with(|c: char| c.is_ascii_uppercase())
        })
        .map(str::to_string);
    (instance, call)
}

/// What went wrong in a run, as a `SimulationError`: `kind` is the library's error class
/// (`io`, `parse`, `invalid`, `fmu`, `interrupted`); `time` the start of the step in
/// progress (None before the stepping began); `raw` the rows so far (see [`raw`]).
pub fn error(
    py: Python<'_>,
    e: &cosim::Error,
    instances: &[String],
    time: Option<f64>,
    raw: Option<Bound<'_, PyDict>>,
) -> PyErr {
    let message = e.to_string().replace('\n', " ");
    let kind = match e {
        cosim::Error::Io { .. } => "io",
        cosim::Error::Parse { .. } => "parse",
        cosim::Error::Invalid(_) => "invalid",
        cosim::Error::Fmu(_) => "fmu",
        cosim::Error::Interrupted { .. } => "interrupted",
    };
    let (instance, call) = if matches!(e, cosim::Error::Fmu(_)) {
        location(&message, instances)
    } else {
        (None, None)
    };
    let err = SimulationError::new_err(message.clone());
    let value = err.value(py);
    let attached = (|| -> PyResult<()> {
        value.setattr("message", message)?;
        value.setattr("kind", kind)?;
        value.setattr("instance", instance)?;
        value.setattr("call", call)?;
        value.setattr("time", time)?;
        value.setattr("_raw", raw)?;
        Ok(())
    })();
    match attached {
        Ok(()) => err,
        Err(other) => other,
    }
}
