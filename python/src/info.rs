//! `vdcosim.info(path)`: what `cosim info` prints, as a dict. An FMU: model, capabilities,
//! default experiment, variables (FMI 3.0 aliases naming their variable). A system: instances
//! (each with its FMU's description and multiple of the base step), connections (with their
//! mapping tables), algebraic loops, system connectors, parameter values, default experiment
//! and results annotation. Nothing is
//! loaded (no binaries), as for `cosim info`.

use crate::results;
use cosim::fmi::model_description::{DefaultExperiment, ModelDescription, StartValue};
use cosim::fmi::Fmu;
use cosim::values::Value;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::path::PathBuf;

fn experiment<'py>(py: Python<'py>, de: &DefaultExperiment) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("start_time", de.start_time)?;
    d.set_item("stop_time", de.stop_time)?;
    d.set_item("step_size", de.step_size)?;
    d.set_item("tolerance", de.tolerance)?;
    Ok(d)
}

fn start<'py>(py: Python<'py>, s: &Option<StartValue>) -> PyResult<PyObject> {
    Ok(match s {
        None => py.None(),
        Some(StartValue::Real(x)) => x.into_pyobject(py)?.into_any().unbind(),
        Some(StartValue::Integer(x)) => x.into_pyobject(py)?.into_any().unbind(),
        Some(StartValue::Boolean(x)) => x.into_pyobject(py)?.to_owned().into_any().unbind(),
        Some(StartValue::String(x)) => x.into_pyobject(py)?.into_any().unbind(),
    })
}

fn value<'py>(py: Python<'py>, v: &Value) -> PyResult<PyObject> {
    Ok(match v {
        Value::Real(x) => x.into_pyobject(py)?.into_any().unbind(),
        Value::Integer(x) => x.into_pyobject(py)?.into_any().unbind(),
        Value::Boolean(x) => x.into_pyobject(py)?.to_owned().into_any().unbind(),
        Value::String(x) => x.into_pyobject(py)?.into_any().unbind(),
    })
}

fn describe_fmu<'py>(
    py: Python<'py>,
    path: &str,
    md: &ModelDescription,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("kind", "fmu")?;
    d.set_item("path", path)?;
    d.set_item("model_name", &md.model_name)?;
    d.set_item("fmi_version", &md.fmi_version)?;
    d.set_item("guid", &md.guid)?;
    d.set_item("description", &md.description)?;
    d.set_item("generation_tool", &md.generation_tool)?;
    match &md.co_simulation {
        Some(cs) => {
            let c = PyDict::new(py);
            c.set_item("model_identifier", &cs.model_identifier)?;
            c.set_item(
                "can_handle_variable_communication_step_size",
                cs.can_handle_variable_communication_step_size,
            )?;
            c.set_item("can_interpolate_inputs", cs.can_interpolate_inputs)?;
            c.set_item("can_get_and_set_fmu_state", cs.can_get_and_set_fmu_state)?;
            c.set_item("can_serialize_fmu_state", cs.can_serialize_fmu_state)?;
            c.set_item(
                "provides_directional_derivative",
                cs.provides_directional_derivative,
            )?;
            c.set_item(
                "can_be_instantiated_only_once_per_process",
                cs.can_be_instantiated_only_once_per_process,
            )?;
            c.set_item("needs_execution_tool", cs.needs_execution_tool)?;
            d.set_item("co_simulation", c)?;
        }
        None => d.set_item("co_simulation", py.None())?,
    }
    // the ME modelIdentifier, as before the capabilities were parsed
    d.set_item(
        "model_exchange",
        md.model_exchange.as_ref().map(|me| &me.model_identifier),
    )?;
    d.set_item(
        "default_experiment",
        experiment(py, &md.default_experiment)?,
    )?;
    let vars = PyList::empty(py);
    for (i, v) in md.variables.iter().enumerate() {
        let x = PyDict::new(py);
        x.set_item("name", &v.name)?;
        x.set_item("value_reference", v.value_reference)?;
        x.set_item("causality", v.causality.to_string())?;
        x.set_item("variability", v.variability.to_string())?;
        x.set_item("type", v.ty.to_string())?;
        x.set_item("unit", &v.unit)?;
        x.set_item("start", start(py, &v.start)?)?;
        x.set_item("description", &v.description)?;
        // FMI 3.0 <Alias>: the variable this name stands for (None: a variable of its own)
        let alias_of = md
            .fmi3
            .as_ref()
            .and_then(|f| f.vars.get(i))
            .and_then(|f| f.alias_of)
            .map(|of| md.variables[of].name.as_str());
        x.set_item("alias_of", alias_of)?;
        vars.append(x)?;
    }
    d.set_item("variables", vars)?;
    Ok(d)
}

/// `info(path)`: an `.fmu`, or a system (`.ssp`, `.ssd`, directory).
#[pyfunction]
pub fn info(py: Python<'_>, path: PathBuf) -> PyResult<Bound<'_, PyDict>> {
    let shown = path.display().to_string();
    let is_fmu = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("fmu"));
    if is_fmu {
        let md = py
            .allow_threads(|| Fmu::read_model_description(&path))
            .map_err(|e| results::error(py, &e, &[], None, None))?;
        return describe_fmu(py, &shown, &md);
    }
    let sys = py
        .allow_threads(|| {
            let pkg = cosim::ssp::SspPackage::open(&path)?;
            cosim::system::System::from_ssp(&pkg, false)
        })
        .map_err(|e| results::error(py, &e, &[], None, None))?;
    let d = PyDict::new(py);
    d.set_item("kind", "system")?;
    d.set_item("path", &shown)?;
    d.set_item("name", &sys.name)?;
    d.set_item(
        "default_experiment",
        experiment(py, &sys.default_experiment)?,
    )?;
    let r = PyDict::new(py);
    r.set_item("record", sys.results.record.clone())?;
    r.set_item("output_interval", sys.results.output_interval)?;
    d.set_item("results", r)?;
    // multi-rate: the base step a run takes by default and each instance's multiple of it
    let base = cosim::algorithm::RunOptions::for_system(&sys, Default::default()).step;
    let factors = cosim::algorithm::factors(&sys, base);
    d.set_item("base_step", base)?;
    d.set_item("rate_error", factors.as_ref().err().map(|e| e.to_string()))?;
    let instances = PyDict::new(py);
    for (i, inst) in sys.instances.iter().enumerate() {
        let x = describe_fmu(py, &inst.source, sys.md(i))?;
        x.set_item("kind", "instance")?;
        x.set_item("name", &inst.name)?;
        x.set_item("source", &inst.source)?;
        x.set_item("step_size", inst.step_size)?;
        x.set_item("base_steps", factors.as_ref().ok().map(|k| k[i]))?;
        instances.set_item(&inst.name, x)?;
    }
    d.set_item("instances", instances)?;
    let links = PyList::empty(py);
    for l in &sys.links {
        let x = PyDict::new(py);
        x.set_item("from", sys.qualified(l.from))?;
        x.set_item("to", sys.qualified(l.to))?;
        x.set_item("type", l.ty.to_string())?;
        x.set_item("factor", l.factor)?;
        x.set_item("offset", l.offset)?;
        // a mapping transformation: source value -> target value
        let map = match &l.map {
            None => None,
            Some(m) => {
                let table = PyDict::new(py);
                match &m.map {
                    cosim::system::ValueMap::Boolean(p) => {
                        for (a, b) in p {
                            table.set_item(a, b)?;
                        }
                    }
                    cosim::system::ValueMap::Integer(p) => {
                        for (a, b) in p {
                            table.set_item(a, b)?;
                        }
                    }
                }
                Some(table)
            }
        };
        x.set_item("map", map)?;
        links.append(x)?;
    }
    d.set_item("connections", links)?;
    // the algebraic loops, each as its connections (from, to), as `cosim info` lists them
    let loops = PyList::empty(py);
    for lp in cosim::algorithm::ordering(&sys).loops {
        let pairs: Vec<(String, String)> = lp
            .iter()
            .map(|&k| {
                (
                    sys.qualified(sys.links[k].from),
                    sys.qualified(sys.links[k].to),
                )
            })
            .collect();
        loops.append(pairs)?;
    }
    d.set_item("loops", loops)?;
    let connectors = PyList::empty(py);
    for c in &sys.connectors {
        let x = PyDict::new(py);
        x.set_item("name", &c.name)?;
        x.set_item("source", sys.qualified(c.source))?;
        x.set_item("factor", c.factor)?;
        x.set_item("offset", c.offset)?;
        connectors.append(x)?;
    }
    d.set_item("connectors", connectors)?;
    let params = PyDict::new(py);
    for (e, v) in &sys.start_values {
        params.set_item(sys.qualified(*e), value(py, v)?)?;
    }
    d.set_item("parameters", params)?;
    Ok(d)
}
