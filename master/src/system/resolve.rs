//! Resolution of an SSP, in phases: components (FMUs opened once per file), connector
//! declarations, connections (causality, types, transformations, units), then parameter
//! bindings (the components', then the system's, which win).

use super::units::{base_of, unit_conversion};
use super::{Endpoint, InstanceDecl, Isolation, Link, System};
use crate::error::{Error, Result};
use crate::fmi;
use crate::fmi::model_description::{Causality, VarType};
use crate::ssp::{self, ParameterSet, ParameterValue, SspPackage, Transformation};
use crate::values::{parse_value, with_article, Value};
use std::collections::HashMap;
use std::path::PathBuf;

/// Does a connector's `kind` agree with its FMU variable's causality?
enum Agreement {
    Yes,
    /// not as SSP 1.0 pairs them, but usable (a parameter declared an input, ...): a warning
    Loosely,
    /// the opposite direction (an output declared an input, ...): refused
    No,
}

fn kind_agrees(kind: ssp::ConnectorKind, causality: Causality) -> Agreement {
    use ssp::ConnectorKind as K;
    use Causality as C;
    match (kind, causality) {
        (K::Input, C::Input)
        | (K::Output, C::Output)
        | (K::Parameter, C::Parameter)
        | (K::CalculatedParameter, C::CalculatedParameter)
        | (K::Local, C::Local)
        | (K::Inout, C::Input | C::Output) => Agreement::Yes,
        // the opposite direction: set what the FMU computes, or read what it is given
        (
            K::Input | K::Parameter,
            C::Output | C::CalculatedParameter | C::Local | C::Independent,
        )
        | (K::Output | K::CalculatedParameter, C::Input) => Agreement::No,
        // e.g. a parameter declared an input, a local declared an output
        _ => Agreement::Loosely,
    }
}

/// How messages name the system structure description.
const FILE: &str = "SystemStructure.ssd";

impl System {
    /// Apply a parameter set whose names are `prefix` + variable (component bindings) or
    /// `component.variable` (system bindings, `inst` = None).
    fn bind(
        &mut self,
        inst: Option<usize>,
        set: &ParameterSet,
        prefix: &str,
        units: &[ssp::SspUnit],
        file: &str,
    ) -> Result<()> {
        for p in &set.parameters {
            let ctx = format!("{file}:{}: parameter \"{}\"", p.line, p.name);
            let name = p.name.strip_prefix(prefix).unwrap_or(&p.name);
            let found = match inst {
                Some(i) => {
                    let inst_name = self.instances[i].name.clone();
                    self.endpoint(&inst_name, name, &ctx)
                }
                None => match name.split_once('.') {
                    Some((c, v)) => self.endpoint(c, v, &ctx),
                    None => Err(Error::invalid(format!(
                        "{ctx}: names no component.variable"
                    ))),
                },
            };
            // SSP 1.0: parameters that match no variable are ignored; say so, a typo is likely
            let e = match found {
                Ok(e) => e,
                Err(err) => {
                    log::warn!("{err}; ignored");
                    continue;
                }
            };
            self.check_settable(e, &ctx)?;
            let var = self.variable(e);
            let mismatch = |want: &str| {
                Error::invalid(format!(
                    "{ctx}: {} is {} variable, the binding gives {want}",
                    self.qualified(e),
                    with_article(var.ty)
                ))
            };
            let value = match (&p.value, var.ty) {
                (ParameterValue::Real { value, unit }, VarType::Real) => {
                    let (f, o) = match (unit, &var.unit) {
                        (Some(pu), Some(vu)) => {
                            let md = self.md(e.inst);
                            let from = (
                                pu.as_str(),
                                base_of(md, &set.units, pu).or_else(|| base_of(md, units, pu)),
                            );
                            let to = (vu.as_str(), base_of(md, units, vu));
                            unit_conversion(from, to, &ctx)?
                        }
                        _ => (1.0, 0.0),
                    };
                    Value::Real(f * value + o)
                }
                (ParameterValue::Integer(v), VarType::Integer | VarType::Enumeration) => {
                    Value::Integer(
                        i32::try_from(*v).map_err(|_| mismatch("an out-of-range integer"))?,
                    )
                }
                (ParameterValue::Integer(v), VarType::Real) => Value::Real(*v as f64),
                (ParameterValue::Boolean(b), VarType::Boolean) => Value::Boolean(*b),
                (ParameterValue::String(s), VarType::String) => Value::String(s.clone()),
                (ParameterValue::Enumeration(s), VarType::Enumeration) => {
                    parse_value(var, s).map_err(|err| Error::invalid(format!("{ctx}: {err}")))?
                }
                (v, _) => return Err(mismatch(&v.to_string())),
            };
            self.start_values.push((e, value));
        }
        Ok(())
    }

    /// Resolve an opened SSP: open its FMUs (loading their binaries when `load`), check every
    /// connection and binding. In phases: components, connector declarations, connections,
    /// parameter bindings.
    pub fn from_ssp(pkg: &SspPackage, load: bool) -> Result<System> {
        System::from_ssp_with(pkg, load, &Isolation::default())
    }

    /// [`System::from_ssp`], isolating the components `isolation` names (see
    /// [`fmi::isolated`]).
    pub fn from_ssp_with(pkg: &SspPackage, load: bool, isolation: &Isolation) -> Result<System> {
        let st = &pkg.structure;
        let mut sys = System {
            name: st.system.name.clone(),
            fmus: Vec::new(),
            instances: Vec::new(),
            links: Vec::new(),
            start_values: Vec::new(),
            overrides: Vec::new(),
            default_experiment: st.default_experiment,
            results: st.results.clone(),
        };
        sys.add_components(pkg, load, isolation)?;
        let connector_units = sys.check_connectors(st)?;
        sys.add_connections(st, &connector_units)?;
        sys.apply_bindings(st)?;
        Ok(sys)
    }

    /// The components, each FMU file opened once.
    fn add_components(
        &mut self,
        pkg: &SspPackage,
        load: bool,
        isolation: &Isolation,
    ) -> Result<()> {
        let (st, file) = (&pkg.structure, FILE);
        let mut loaded: HashMap<(PathBuf, bool), usize> = HashMap::new();
        for c in &st.system.components {
            // `instance.variable` names columns and --set targets: a dot would be ambiguous
            if c.name.contains('.') {
                return Err(Error::invalid(format!(
                    "{file}:{}: component name \"{}\" contains \".\", which would make `instance.variable` names (result columns, --set) ambiguous; rename it",
                    c.line, c.name
                )));
            }
            if self.instance_index(&c.name).is_some() {
                return Err(Error::invalid(format!(
                    "{file}:{}: two components are named \"{}\"",
                    c.line, c.name
                )));
            }
            if let Some(t) = &c.component_type {
                if t != "application/x-fmu-sharedlibrary" && !t.is_empty() {
                    return Err(Error::invalid(format!(
                        "{file}:{}: component \"{}\" has type \"{t}\"; cosim runs FMUs (application/x-fmu-sharedlibrary)",
                        c.line, c.name
                    )));
                }
            }
            let path = pkg.source_path(c)?;
            let isolate = isolation.all || c.isolate;
            let server = match (isolate && load, &isolation.server) {
                (false, _) => None,
                (true, Some(s)) => Some(s),
                (true, None) => {
                    return Err(Error::invalid(format!(
                        "{file}:{}: component \"{}\" asks to be isolated ({}) but no FMU server was given",
                        c.line,
                        c.name,
                        ssp::ISOLATE_ANNOTATION
                    )))
                }
            };
            let key = (
                std::fs::canonicalize(&path).unwrap_or(path.clone()),
                isolate,
            );
            let fmu = match loaded.get(&key) {
                Some(&i) => i,
                None => {
                    let f =
                        fmi::open_with(&path, &c.source, load, server).map_err(|e| match e {
                            Error::Invalid(m) => {
                                Error::Invalid(format!("component \"{}\": {m}", c.name))
                            }
                            other => other,
                        })?;
                    self.fmus.push(f);
                    loaded.insert(key, self.fmus.len() - 1);
                    self.fmus.len() - 1
                }
            };
            if c.implementation.as_deref() == Some("ModelExchange") {
                return Err(Error::invalid(format!(
                    "{file}:{}: component \"{}\" asks for implementation=\"ModelExchange\"; cosim runs Co-Simulation",
                    c.line, c.name
                )));
            }
            self.instances.push(InstanceDecl {
                name: c.name.clone(),
                source: c.source.clone(),
                fmu,
                step_size: c.step_size,
            });
        }

        Ok(())
    }

    /// Connector declarations must name real variables of the right type; returns the
    /// connectors' declared units by (instance, variable name).
    fn check_connectors(
        &self,
        st: &ssp::SystemStructure,
    ) -> Result<HashMap<(usize, String), String>> {
        let file = FILE;
        let mut connector_unit: HashMap<(usize, String), String> = HashMap::new();
        for (i, c) in st.system.components.iter().enumerate() {
            for con in &c.connectors {
                let ctx = format!("{file}:{}: connector \"{}.{}\"", con.line, c.name, con.name);
                let e = self.endpoint(&c.name, &con.name, &ctx)?;
                let v = self.variable(e);
                match kind_agrees(con.kind, v.causality) {
                    Agreement::Yes => {}
                    Agreement::Loosely => log::warn!(
                        "{ctx}: kind=\"{}\" but the FMU variable is {}; used as the FMU declares it",
                        con.kind.as_str(),
                        with_article(v.causality)
                    ),
                    Agreement::No => {
                        return Err(Error::invalid(format!(
                            "{ctx}: kind=\"{}\" contradicts the FMU, whose variable is {}",
                            con.kind.as_str(),
                            with_article(v.causality)
                        )))
                    }
                }
                if let Some(ty) = &con.ty {
                    let matches = matches!(
                        (ty, v.ty),
                        (ssp::ConnectorType::Real { .. }, VarType::Real)
                            | (ssp::ConnectorType::Integer, VarType::Integer)
                            | (ssp::ConnectorType::Boolean, VarType::Boolean)
                            | (ssp::ConnectorType::String, VarType::String)
                            | (ssp::ConnectorType::Enumeration { .. }, VarType::Enumeration)
                    );
                    if !matches {
                        return Err(Error::invalid(format!(
                            "{ctx}: declared {} but the FMU variable is {}",
                            ty.name(),
                            with_article(v.ty)
                        )));
                    }
                    if let ssp::ConnectorType::Real { unit: Some(u) } = ty {
                        connector_unit.insert((i, con.name.clone()), u.clone());
                    }
                }
            }
        }

        Ok(connector_unit)
    }

    /// The connections: causality, types, transformations and unit conversion.
    fn add_connections(
        &mut self,
        st: &ssp::SystemStructure,
        connector_unit: &HashMap<(usize, String), String>,
    ) -> Result<()> {
        let file = FILE;
        // Connections through the system's own connectors are followed to their source.
        let mut via_system: HashMap<&str, (&str, &str)> = HashMap::new();
        for c in &st.system.connections {
            if let (Some(se), None) = (&c.start_element, &c.end_element) {
                via_system.insert(
                    c.end_connector.as_str(),
                    (se.as_str(), c.start_connector.as_str()),
                );
            }
        }
        for c in &st.system.connections {
            let ctx = format!(
                "{file}:{}: connection {}.{} -> {}.{}",
                c.line,
                c.start_element.as_deref().unwrap_or(&st.system.name),
                c.start_connector,
                c.end_element.as_deref().unwrap_or(&st.system.name),
                c.end_connector
            );
            let Some(end_el) = &c.end_element else {
                continue; // into a system output: an alias, nothing to transfer
            };
            let (start_el, start_con) = match &c.start_element {
                Some(e) => (e.as_str(), c.start_connector.as_str()),
                None => match via_system.get(c.start_connector.as_str()) {
                    Some(&src) => src,
                    None => {
                        log::warn!(
                            "{ctx}: system input \"{}\" is not driven; the input keeps its start value",
                            c.start_connector
                        );
                        continue;
                    }
                },
            };
            let from = self.endpoint(start_el, start_con, &ctx)?;
            let to = self.endpoint(end_el, &c.end_connector, &ctx)?;
            // SSP 1.0 connects declared connectors; tools (OMSimulator, fmpy) also accept a
            // variable of the FMU that the component does not declare: warn, as they do not
            for (element, connector) in [
                (start_el, start_con),
                (end_el.as_str(), c.end_connector.as_str()),
            ] {
                let declared = st
                    .system
                    .components
                    .iter()
                    .find(|k| k.name == element)
                    .is_none_or(|k| k.connectors.iter().any(|d| d.name == connector));
                if !declared {
                    log::warn!(
                        "{ctx}: component \"{element}\" does not declare the connector {element}.{connector}; connected to the FMU's variable"
                    );
                }
            }
            let (fv, tv) = (self.variable(from), self.variable(to));
            if !matches!(
                fv.causality,
                Causality::Output
                    | Causality::CalculatedParameter
                    | Causality::Parameter
                    | Causality::Local
            ) {
                return Err(Error::invalid(format!(
                    "{ctx}: the start {} is {}, not an output",
                    self.qualified(from),
                    with_article(fv.causality)
                )));
            }
            if tv.causality != Causality::Input {
                return Err(Error::invalid(format!(
                    "{ctx}: the end {} is {}, not an input",
                    self.qualified(to),
                    with_article(tv.causality)
                )));
            }
            if fv.ty != tv.ty {
                return Err(Error::invalid(format!(
                    "{ctx}: types differ: {} is {}, {} is {}",
                    self.qualified(from),
                    fv.ty,
                    self.qualified(to),
                    tv.ty
                )));
            }
            if let Some(prev) = self.links.iter().find(|l| l.to == to) {
                return Err(Error::invalid(format!(
                    "{ctx}: {} is already driven by {}",
                    self.qualified(to),
                    self.qualified(prev.from)
                )));
            }
            let (mut factor, mut offset) = (1.0, 0.0);
            match &c.transformation {
                None => {}
                Some(Transformation::Linear {
                    factor: f,
                    offset: o,
                }) => {
                    if fv.ty != VarType::Real {
                        return Err(Error::invalid(format!(
                            "{ctx}: a LinearTransformation needs Real connectors"
                        )));
                    }
                    (factor, offset) = (*f, *o);
                }
                Some(Transformation::Other(name)) => {
                    return Err(Error::invalid(format!(
                        "{ctx}: {name} is not supported (only ssc:LinearTransformation)"
                    )))
                }
            }
            if fv.ty == VarType::Real && !c.suppress_unit_conversion {
                let unit_of = |e: Endpoint| -> Option<String> {
                    connector_unit
                        .get(&(e.inst, self.variable(e).name.clone()))
                        .cloned()
                        .or_else(|| self.variable(e).unit.clone())
                };
                if let (Some(fu), Some(tu)) = (unit_of(from), unit_of(to)) {
                    let fb = base_of(self.md(from.inst), &st.units, &fu);
                    let tb = base_of(self.md(to.inst), &st.units, &tu);
                    let (uf, uo) = unit_conversion((&fu, fb), (&tu, tb), &ctx)?;
                    // transformation first (in the start connector's unit), then the unit change
                    offset = uf * offset + uo;
                    factor *= uf;
                }
            }
            self.links.push(Link {
                from,
                to,
                ty: fv.ty,
                factor,
                offset,
            });
        }

        Ok(())
    }

    /// Parameter bindings: each component's, then the system's.
    fn apply_bindings(&mut self, st: &ssp::SystemStructure) -> Result<()> {
        let file = FILE;
        // Parameter bindings: each component's, then the system's, which take precedence
        // (SSP 1.0: bindings higher in the hierarchy win); within a level, later ones win.
        for (i, c) in st.system.components.iter().enumerate() {
            for b in &c.parameter_bindings {
                if let Some(set) = &b.values {
                    let units = st.units.clone();
                    self.bind(
                        Some(i),
                        set,
                        b.prefix.as_deref().unwrap_or(""),
                        &units,
                        b.source.as_deref().unwrap_or(file),
                    )?;
                }
            }
        }
        for b in &st.system.parameter_bindings {
            if let Some(set) = &b.values {
                let units = st.units.clone();
                self.bind(
                    None,
                    set,
                    b.prefix.as_deref().unwrap_or(""),
                    &units,
                    b.source.as_deref().unwrap_or(file),
                )?;
            }
        }
        Ok(())
    }
}
