//! The system: from an SSP (or a single FMU) to instances, typed connections between
//! variables, unit conversions and start values, checked before anything runs
//! ([`resolve`]); then the values a user gives on top ([`System::set`]), which
//! [`System::reset`] takes back.
//!
//! Instances are named by their path from the root system, joined with `.` (`car` at the
//! top, `vehicle.car` in the nested system `vehicle`), variables as `instance.variable`
//! (`vehicle.car.zs`). The hierarchy is flattened on the way (`flatten.rs`): a run sees
//! instances and links only.

mod bindings;
mod flatten;
mod mapping;
mod resolve;
mod units;

use crate::error::{Error, Result};
use crate::fmi::model_description::{
    Causality, DefaultExperiment, Initial, ModelDescription, ScalarVariable, VarType, Variability,
};
use crate::fmi::Model;
use crate::ssp;
use crate::values::{parse_value, split_assignment, Value};
use std::sync::Arc;

/// A variable of an instance: indices into `System::instances` and its FMU's variables.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Endpoint {
    pub inst: usize,
    pub var: usize,
}

pub use mapping::{LinkMap, ValueMap};

/// A resolved connection. Real values arrive as `factor * value + offset` (the connection's
/// LinearTransformation followed by unit conversion); other types are copied, or looked up
/// in the connection's mapping transformation (`map`).
#[derive(Debug, Clone)]
pub struct Link {
    pub from: Endpoint,
    pub to: Endpoint,
    pub ty: VarType,
    pub factor: f64,
    pub offset: f64,
    /// an Integer, Enumeration or Boolean connection's mapping table (SSP 1.0's
    /// `ssc:*MappingTransformation`), else None
    pub map: Option<Arc<LinkMap>>,
}

/// A connector of a system (a nested one, or the root) that a variable drives, directly or
/// through other connectors: recordable as a result column named by its path (`sub.out`;
/// at the root the system's name, `Root.out`), as OMSimulator records system connectors.
/// The column reads the source variable; nothing is computed for a connector not recorded.
#[derive(Debug, Clone)]
pub struct SystemConnector {
    pub name: String,
    pub source: Endpoint,
    /// Real values arrive as `factor * source + offset` (the transformations and unit
    /// conversions on the way to the connector)
    pub factor: f64,
    pub offset: f64,
}

#[derive(Debug, Clone)]
pub struct InstanceDecl {
    pub name: String,
    /// Where the FMU came from, as the system names it.
    pub source: String,
    /// Index into `System::fmus`.
    pub fmu: usize,
    /// The instance's own communication step (s); None: the run's base step.
    pub step_size: Option<f64>,
}

/// Which components of a system run isolated (in FMU server processes), and how to start
/// the servers.
#[derive(Debug, Clone, Default)]
pub struct Isolation {
    /// How to start an FMU server; needed when any component is isolated.
    pub server: Option<crate::fmi::IsolateOptions>,
    /// Every component, not only those with the [`ssp::ISOLATE_ANNOTATION`].
    pub all: bool,
}

/// A resolved system. Cloning is cheap (the FMUs are shared) and gives an independent
/// system: values set on the clone do not reach the original.
#[derive(Clone)]
pub struct System {
    pub name: String,
    /// Each distinct FMU file, loaded once and shared by its instances.
    pub fmus: Vec<Arc<dyn Model>>,
    pub instances: Vec<InstanceDecl>,
    pub links: Vec<Link>,
    /// The system connectors a variable drives (result columns when recorded).
    pub connectors: Vec<SystemConnector>,
    /// The system's own values (parameter bindings), applied in order before
    /// initialization (later ones win).
    pub start_values: Vec<(Endpoint, Value)>,
    /// Values given on top of the system's ([`System::set`], [`System::set_value`]): applied
    /// after `start_values`, one per variable; [`System::reset`] removes them.
    pub overrides: Vec<(Endpoint, Value)>,
    pub default_experiment: DefaultExperiment,
    /// what a run records when the command line does not say (the SSD's results annotation)
    pub results: ssp::ResultSettings,
}

impl System {
    pub fn md(&self, inst: usize) -> &ModelDescription {
        self.fmus[self.instances[inst].fmu].description()
    }

    pub fn variable(&self, e: Endpoint) -> &ScalarVariable {
        &self.md(e.inst).variables[e.var]
    }

    /// The variable an FMI 3.0 `<Alias>` stands for, else `e` itself: two endpoints are one
    /// FMU variable when their roots are equal.
    pub fn root(&self, e: Endpoint) -> Endpoint {
        let alias_of = self
            .md(e.inst)
            .fmi3
            .as_ref()
            .and_then(|x| x.vars.get(e.var))
            .and_then(|v| v.alias_of);
        Endpoint {
            inst: e.inst,
            var: alias_of.unwrap_or(e.var),
        }
    }

    /// `instance.variable` as used in result columns.
    pub fn qualified(&self, e: Endpoint) -> String {
        format!("{}.{}", self.instances[e.inst].name, self.variable(e).name)
    }

    pub fn instance_index(&self, name: &str) -> Option<usize> {
        self.instances.iter().position(|i| i.name == name)
    }

    /// The variable `var` of instance `inst`, or an error naming what is missing.
    pub fn endpoint(&self, inst: &str, var: &str, context: &str) -> Result<Endpoint> {
        let Some(i) = self.instance_index(inst) else {
            let names: Vec<&str> = self.instances.iter().map(|i| i.name.as_str()).collect();
            return Err(Error::invalid(format!(
                "{context}: there is no component \"{inst}\" (components: {})",
                names.join(", ")
            )));
        };
        let md = self.md(i);
        match md.variables.iter().position(|v| v.name == var) {
            Some(v) => Ok(Endpoint { inst: i, var: v }),
            None => Err(Error::invalid(format!(
                "{context}: component \"{inst}\" ({}) has no variable \"{var}\"",
                md.model_name
            ))),
        }
    }

    /// A system of one FMU (for `cosim simulate`), the instance named after the model.
    pub fn single(fmu: Arc<dyn Model>) -> System {
        let name = fmu.description().model_name.clone();
        let de = fmu.description().default_experiment;
        let source = fmu.path().display().to_string();
        System {
            name: name.clone(),
            fmus: vec![fmu],
            instances: vec![InstanceDecl {
                name,
                source,
                fmu: 0,
                step_size: None,
            }],
            links: Vec::new(),
            connectors: Vec::new(),
            start_values: Vec::new(),
            overrides: Vec::new(),
            default_experiment: de,
            results: ssp::ResultSettings::default(),
        }
    }

    /// Check that `var` may get a start value before initialization.
    fn check_settable(&self, e: Endpoint, context: &str) -> Result<()> {
        let v = self.variable(e);
        let ok = v.variability != Variability::Constant
            && (v.causality == Causality::Input
                || matches!(
                    v.effective_initial(),
                    Some(Initial::Exact | Initial::Approx)
                ));
        if ok {
            Ok(())
        } else {
            Err(Error::invalid(format!(
                "{context}: {} ({}, {}) cannot be given a value",
                self.qualified(e),
                v.causality,
                v.variability
            )))
        }
    }

    /// The variable `path.variable` (`sub.car.zs`): the longest instance name that is a
    /// prefix of it names the instance (variable names may hold dots too: `Car.v`).
    pub fn qualified_endpoint(&self, name: &str, context: &str) -> Result<Endpoint> {
        let inst = self
            .instances
            .iter()
            .filter(|i| {
                name.strip_prefix(i.name.as_str())
                    .is_some_and(|rest| rest.len() > 1 && rest.starts_with('.'))
            })
            .max_by_key(|i| i.name.len());
        match inst {
            Some(i) => self.endpoint(&i.name.clone(), &name[i.name.len() + 1..], context),
            None => {
                let (inst, var) = name.split_once('.').unwrap_or((name, ""));
                self.endpoint(inst, var, context)
            }
        }
    }

    /// `--set INSTANCE.VAR=VALUE` (INSTANCE a path for nested systems: `sub.car.ms=200`).
    pub fn set(&mut self, assignment: &str) -> Result<()> {
        let (inst, var, value) = split_assignment(assignment, true)?;
        let ctx = format!("--set {assignment}");
        let e = self.qualified_endpoint(&format!("{}.{var}", inst.unwrap_or_default()), &ctx)?;
        self.check_settable(e, &ctx)?;
        let v = parse_value(self.variable(e), value)
            .map_err(|err| Error::invalid(format!("{ctx}: {err}")))?;
        self.set_value(e, v);
        Ok(())
    }

    /// Give `e` the value `v` on top of the system's values (a later value for the same
    /// variable replaces the earlier one).
    pub fn set_value(&mut self, e: Endpoint, v: Value) {
        match self.overrides.iter_mut().find(|(o, _)| *o == e) {
            Some(slot) => slot.1 = v,
            None => self.overrides.push((e, v)),
        }
    }

    /// Take back every value given with [`System::set`] / [`System::set_value`]: the system
    /// runs as resolved.
    pub fn reset(&mut self) {
        self.overrides.clear();
    }

    /// Every start value in the order applied: the system's, then the ones set on top.
    pub fn all_start_values(&self) -> impl Iterator<Item = &(Endpoint, Value)> {
        self.start_values.iter().chain(&self.overrides)
    }
}
