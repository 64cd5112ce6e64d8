//! Resolution of an SSP, in phases: the hierarchy flattened (`flatten.rs`), components
//! (FMUs opened once per file), connector declarations, connections (followed through system
//! connectors; causality, types, transformations, units), then parameter bindings
//! (`bindings.rs`: inner levels first, the outer ones win).

use super::flatten::{Flat, Port};
use super::mapping::LinkMap;
use super::units::{base_of, unit_conversion};
use super::{Endpoint, InstanceDecl, Isolation, Link, System};
use crate::error::{Error, Result};
use crate::fmi;
use crate::fmi::model_description::{BaseUnit, Causality, VarType};
use crate::ssp::{self, SspPackage, Transformation};
use crate::values::with_article;
use std::collections::{HashMap, HashSet};
use std::path::PathBuf;
use std::sync::Arc;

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

/// Where a connection's value comes from, once followed back through system connectors.
pub(super) struct Chain {
    /// the connections from the source to the consumer (indices into `Flat::connections`)
    pub hops: Vec<usize>,
    /// the source: a variable, or a system connector nothing drives
    pub source: Port,
}

/// Connector units by (instance, variable name), as the components declare them.
pub(super) type ConnectorUnits = HashMap<(usize, String), String>;

impl System {
    /// Resolve an opened SSP: open its FMUs (loading their binaries when `load`), check every
    /// connection and binding. In phases: the hierarchy flattened, components, connector
    /// declarations, connections, parameter bindings.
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
            connectors: Vec::new(),
            start_values: Vec::new(),
            overrides: Vec::new(),
            default_experiment: st.default_experiment,
            results: st.results.clone(),
        };
        let flat = Flat::new(pkg)?;
        sys.add_components(&flat, load, isolation)?;
        let connector_units = sys.check_connectors(&flat)?;
        let assignments = sys.assignments(&flat)?;
        let bound: HashSet<&Port> = assignments.iter().map(|a| &a.target).collect();
        let driver = sys.add_connections(&flat, &connector_units, &bound)?;
        sys.add_system_connectors(&flat, &connector_units, &driver);
        sys.apply_assignments(&flat, &connector_units, &assignments)?;
        Ok(sys)
    }

    /// The FMU components, each FMU file opened once.
    fn add_components(&mut self, flat: &Flat, load: bool, isolation: &Isolation) -> Result<()> {
        let mut loaded: HashMap<(PathBuf, bool, Option<fmi::Interface>), usize> = HashMap::new();
        for fc in &flat.components {
            let (c, file) = (fc.comp, &fc.file);
            if let Some(t) = &c.component_type {
                if t.trim() != ssp::FMU_TYPE && !t.trim().is_empty() {
                    return Err(Error::invalid(format!(
                        "{file}:{}: component \"{}\" has type \"{t}\"; cosim runs FMUs ({}) and SSPs ({})",
                        c.line,
                        fc.path,
                        ssp::FMU_TYPE,
                        ssp::SSP_TYPE
                    )));
                }
            }
            let path = fc.pkg.source_path(c)?;
            let isolate = isolation.all || c.isolate;
            let server = match (isolate && load, &isolation.server) {
                (false, _) => None,
                (true, Some(s)) => Some(s),
                (true, None) => {
                    return Err(Error::invalid(format!(
                        "{file}:{}: component \"{}\" asks to be isolated ({}) but no FMU server was given",
                        c.line,
                        fc.path,
                        ssp::ISOLATE_ANNOTATION
                    )))
                }
            };
            // SSP's implementation attribute ("any" by default), or the component annotation
            let want = match c.implementation.as_deref() {
                Some("ModelExchange") => Some(fmi::Interface::ModelExchange),
                Some("CoSimulation") => Some(fmi::Interface::CoSimulation),
                _ if c.model_exchange => Some(fmi::Interface::ModelExchange),
                _ => None,
            };
            let key = (
                std::fs::canonicalize(&path).unwrap_or(path.clone()),
                isolate,
                want,
            );
            let fmu = match loaded.get(&key) {
                Some(&i) => i,
                None => {
                    let f = fmi::open_as(
                        &path,
                        &c.source,
                        load,
                        server,
                        want,
                        fmi::MeOptions::default(),
                    )
                    .map_err(|e| match e {
                        Error::Invalid(m) => {
                            Error::Invalid(format!("component \"{}\": {m}", fc.path))
                        }
                        other => other,
                    })?;
                    self.fmus.push(f);
                    loaded.insert(key, self.fmus.len() - 1);
                    self.fmus.len() - 1
                }
            };
            self.instances.push(InstanceDecl {
                name: fc.path.clone(),
                source: c.source.clone(),
                fmu,
                step_size: c.step_size,
            });
        }
        Ok(())
    }

    /// The variable `var` of instance `inst` (an index), or an error naming what is missing.
    pub(super) fn var_endpoint(&self, inst: usize, var: &str, context: &str) -> Result<Endpoint> {
        let md = self.md(inst);
        match md.variables.iter().position(|v| v.name == var) {
            Some(v) => Ok(Endpoint { inst, var: v }),
            None => Err(Error::invalid(format!(
                "{context}: component \"{}\" ({}) has no variable \"{var}\"",
                self.instances[inst].name, md.model_name
            ))),
        }
    }

    /// Connector declarations must name real variables of the right type; returns the
    /// connectors' declared units by (instance, variable name).
    fn check_connectors(&self, flat: &Flat) -> Result<ConnectorUnits> {
        let mut connector_unit = ConnectorUnits::new();
        for (i, fc) in flat.components.iter().enumerate() {
            for con in &fc.comp.connectors {
                let ctx = format!(
                    "{}:{}: connector \"{}.{}\"",
                    fc.file, con.line, fc.path, con.name
                );
                let e = self.var_endpoint(i, &con.name, &ctx)?;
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
                    if !type_matches(ty, v.ty) {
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

    /// The unit of a port: a system connector's declared unit; a component connector's
    /// declared unit, else its FMU variable's.
    pub(super) fn port_unit(
        &self,
        flat: &Flat,
        units: &ConnectorUnits,
        p: &Port,
    ) -> Option<String> {
        match p {
            Port::Sys(s, c) => match flat.systems[*s].connector(c).and_then(|k| k.ty.as_ref()) {
                Some(ssp::ConnectorType::Real { unit }) => unit.clone(),
                _ => None,
            },
            Port::Var(i, v) => units.get(&(*i, v.clone())).cloned().or_else(|| {
                let md = self.md(*i);
                md.variables
                    .iter()
                    .find(|x| x.name == *v)
                    .and_then(|x| x.unit.clone())
            }),
        }
    }

    /// The SI base of unit `name`: from `ssd_units` (the SSD's), the FMU of `inst`, else any
    /// FMU of the system.
    pub(super) fn unit_base(
        &self,
        ssd_units: &[ssp::SspUnit],
        inst: Option<usize>,
        name: &str,
    ) -> Option<BaseUnit> {
        let mds = inst
            .map(|i| self.md(i))
            .into_iter()
            .chain(self.fmus.iter().map(|f| f.description()));
        let mut found = None;
        for md in mds {
            found = base_of(md, ssd_units, name);
            if found.is_some() {
                break;
            }
        }
        found
    }

    /// `(factor, offset)` of one hop of a connection from a value in unit `cur` (updated to
    /// the unit at the hop's end): the transformation, then the unit conversion.
    pub(super) fn hop(
        &self,
        flat: &Flat,
        units: &ConnectorUnits,
        k: usize,
        real: bool,
        cur: &mut Option<String>,
        ctx: &str,
    ) -> Result<(f64, f64)> {
        let fc = &flat.connections[k];
        let c = fc.conn;
        let (mut factor, mut offset) = (1.0, 0.0);
        match &c.transformation {
            None => {}
            Some(Transformation::Linear {
                factor: f,
                offset: o,
            }) => {
                if !real {
                    return Err(Error::invalid(format!(
                        "{ctx}: a LinearTransformation needs Real connectors"
                    )));
                }
                (factor, offset) = (*f, *o);
            }
            Some(Transformation::Other(name)) => {
                return Err(Error::invalid(format!(
                    "{ctx}: ssc:{name} is not a transformation of SSP 1.0"
                )))
            }
            Some(t) if real => {
                let what = t.element_name();
                return Err(Error::invalid(format!(
                    "{ctx}: ssc:{what} does not apply to Real connectors (ssc:LinearTransformation does)"
                )));
            }
            // a mapping table: resolved by the caller with the variables at both ends
            Some(_) => {}
        }
        if real {
            let target = self.port_unit(flat, units, &fc.to);
            if !c.suppress_unit_conversion {
                if let (Some(fu), Some(tu)) = (cur.as_deref(), target.as_deref()) {
                    let ssd_units = flat.systems[fc.sys].units;
                    let inst_of = |p: &Port| match p {
                        Port::Var(i, _) => Some(*i),
                        Port::Sys(..) => None,
                    };
                    let fb = self.unit_base(ssd_units, inst_of(&fc.from), fu);
                    let tb = self.unit_base(ssd_units, inst_of(&fc.to), tu);
                    let (uf, uo) = unit_conversion((fu, fb), (tu, tb), ctx)?;
                    // transformation first (in the start connector's unit), then the unit change
                    offset = uf * offset + uo;
                    factor *= uf;
                }
                if target.is_some() {
                    *cur = target;
                }
            } else {
                // no conversion: the value is taken to be in the end's unit
                *cur = target.or(cur.take());
            }
        }
        Ok((factor, offset))
    }

    /// Follow the connection `k` back through system connectors to its source.
    fn chain(flat: &Flat, driver: &HashMap<&Port, usize>, k: usize, ctx: &str) -> Result<Chain> {
        let mut hops = vec![k];
        let mut source = &flat.connections[k].from;
        while let Port::Sys(..) = source {
            let Some(&d) = driver.get(source) else { break };
            if hops.contains(&d) {
                return Err(Error::invalid(format!(
                    "{ctx}: the connections through {} form a cycle of system connectors",
                    flat.port_name(source)
                )));
            }
            hops.push(d);
            source = &flat.connections[d].from;
        }
        hops.reverse();
        Ok(Chain {
            hops,
            source: source.clone(),
        })
    }

    /// The connections: followed through system connectors from variable to variable, then
    /// checked for causality, types, transformations and units.
    /// Returns the connection that drives each system connector.
    fn add_connections<'f>(
        &mut self,
        flat: &'f Flat,
        units: &ConnectorUnits,
        bound: &HashSet<&Port>,
    ) -> Result<HashMap<&'f Port, usize>> {
        // who drives each system connector, and who reads it
        let mut driver: HashMap<&Port, usize> = HashMap::new();
        let mut read: HashSet<&Port> = HashSet::new();
        for (k, fc) in flat.connections.iter().enumerate() {
            if let Port::Sys(..) = fc.from {
                read.insert(&fc.from);
            }
            if let Port::Sys(..) = fc.to {
                if let Some(&prev) = driver.get(&fc.to) {
                    return Err(Error::invalid(format!(
                        "{}: {} is already driven by {}",
                        flat.connection_context(fc.sys, fc.conn),
                        flat.port_name(&fc.to),
                        flat.port_name(&flat.connections[prev].from)
                    )));
                }
                driver.insert(&fc.to, k);
            }
        }
        for (k, fc) in flat.connections.iter().enumerate() {
            let ctx = flat.connection_context(fc.sys, fc.conn);
            let Port::Var(to_inst, to_var) = &fc.to else {
                // into a system connector: a dead end loses nothing, but is likely a mistake
                if let Port::Sys(s, c) = &fc.to {
                    if *s != 0 && !read.contains(&fc.to) {
                        log::warn!(
                            "{ctx}: {} \"{c}\" of {} leads nowhere (nothing is connected to it on the other side)",
                            connector_kind(flat, &fc.to),
                            flat.systems[*s].label()
                        );
                    }
                }
                continue;
            };
            let chain = System::chain(flat, &driver, k, &ctx)?;
            let to = self.var_endpoint(*to_inst, to_var, &ctx)?;
            self.warn_undeclared(flat, &fc.to, &ctx);
            let (from_inst, from_var) = match &chain.source {
                Port::Var(i, v) => (*i, v.as_str()),
                Port::Sys(..) => {
                    // no link: the value comes from the bindings, given at the start
                    self.check_system_source(flat, &chain, to, bound, &ctx)?;
                    continue;
                }
            };
            let from = self.var_endpoint(from_inst, from_var, &ctx)?;
            self.warn_undeclared(flat, &chain.source, &ctx);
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
            // FMI 3.0 types (and their mix with FMI 2.0): what connects, what may not fit
            match crate::fmi::model_description::fmi3::connectable(
                self.md(from.inst),
                from.var,
                self.md(to.inst),
                to.var,
            ) {
                Err(why) => {
                    return Err(Error::invalid(format!(
                        "{ctx}: {} cannot drive {}: {why}",
                        self.qualified(from),
                        self.qualified(to)
                    )))
                }
                Ok(Some(warning)) => log::warn!(
                    "{ctx}: {} -> {}: {warning}",
                    self.qualified(from),
                    self.qualified(to)
                ),
                Ok(None) => {}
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
            self.check_chain_types(flat, &chain, fv.ty, &ctx)?;
            // an FMI 3.0 alias is the same variable: one driver for it and its other names
            let root = self.root(to);
            if let Some(prev) = self.links.iter().find(|l| self.root(l.to) == root) {
                let through = if prev.to == to {
                    String::new()
                } else {
                    format!(
                        " (through {}, another name of the same FMU variable)",
                        self.qualified(prev.to)
                    )
                };
                return Err(Error::invalid(format!(
                    "{ctx}: {} is already driven by {}{through}",
                    self.qualified(to),
                    self.qualified(prev.from)
                )));
            }
            let real = fv.ty == VarType::Real;
            let mut cur = if real {
                self.port_unit(flat, units, &chain.source)
            } else {
                None
            };
            let (mut factor, mut offset) = (1.0, 0.0);
            let mut map: Option<(usize, LinkMap)> = None;
            for &h in &chain.hops {
                let hctx =
                    flat.connection_context(flat.connections[h].sys, flat.connections[h].conn);
                let (f, o) = self.hop(flat, units, h, real, &mut cur, &hctx)?;
                if chain.hops.len() == 1 {
                    (factor, offset) = (f, o);
                } else {
                    offset = f * offset + o;
                    factor *= f;
                }
                if let Some(t) = &flat.connections[h].conn.transformation {
                    if matches!(t, Transformation::Linear { .. }) {
                        continue;
                    }
                    if let Some((first, _)) = &map {
                        let fc0 = &flat.connections[*first];
                        return Err(Error::invalid(format!(
                            "{hctx}: a second mapping transformation on the way from {} to {} (the first: {}); give the value one table",
                            self.qualified(from),
                            self.qualified(to),
                            flat.connection_context(fc0.sys, fc0.conn)
                        )));
                    }
                    let lm = LinkMap::new(t, self.variable(from), self.variable(to), &hctx)?;
                    map = Some((h, lm));
                }
            }
            self.links.push(Link {
                from,
                to,
                ty: fv.ty,
                factor,
                offset,
                map: map.map(|(_, m)| Arc::new(m)),
            });
        }
        Ok(driver)
    }

    /// The system connectors a variable drives, as recordable columns (see
    /// [`super::SystemConnector`]). A connector whose value passes a mapping transformation,
    /// or that a name of a variable column already names, is left out.
    fn add_system_connectors(
        &mut self,
        flat: &Flat,
        units: &ConnectorUnits,
        driver: &HashMap<&Port, usize>,
    ) {
        let mut ports: Vec<(&Port, usize)> = driver.iter().map(|(p, &k)| (*p, k)).collect();
        ports.sort_by_key(|&(_, k)| k);
        for (port, k) in ports {
            let ctx = flat.connection_context(flat.connections[k].sys, flat.connections[k].conn);
            let Ok(chain) = System::chain(flat, driver, k, &ctx) else {
                continue;
            };
            let Port::Var(i, v) = &chain.source else {
                continue;
            };
            let Ok(source) = self.var_endpoint(*i, v, &ctx) else {
                continue;
            };
            let real = self.variable(source).ty == VarType::Real;
            let mut cur = if real {
                self.port_unit(flat, units, &chain.source)
            } else {
                None
            };
            let (mut factor, mut offset) = (1.0, 0.0);
            let mut ok = true;
            for &h in &chain.hops {
                let t = &flat.connections[h].conn.transformation;
                if t.as_ref()
                    .is_some_and(|t| !matches!(t, Transformation::Linear { .. }))
                {
                    ok = false;
                    break;
                }
                match self.hop(flat, units, h, real, &mut cur, &ctx) {
                    Ok((f, o)) => {
                        offset = f * offset + o;
                        factor *= f;
                    }
                    Err(_) => {
                        ok = false;
                        break;
                    }
                }
            }
            let name = flat.port_name(port);
            if !ok || self.qualified_endpoint(&name, "").is_ok() {
                continue;
            }
            self.connectors.push(super::SystemConnector {
                name,
                source,
                factor,
                offset,
            });
        }
    }

    /// SSP 1.0 connects declared connectors; tools (OMSimulator, fmpy) also accept a variable
    /// of the FMU that the component does not declare: warn, as they do not.
    fn warn_undeclared(&self, flat: &Flat, p: &Port, ctx: &str) {
        if let Port::Var(i, v) = p {
            let fc = &flat.components[*i];
            if fc.comp.connector(v).is_none() {
                log::warn!(
                    "{ctx}: component \"{}\" does not declare the connector {}.{v}; connected to the FMU's variable",
                    fc.path, fc.path
                );
            }
        }
    }

    /// A system connector's declared type must agree with the variables it carries.
    fn check_chain_types(&self, flat: &Flat, chain: &Chain, ty: VarType, ctx: &str) -> Result<()> {
        let ports = chain
            .hops
            .iter()
            .map(|&h| &flat.connections[h].to)
            .chain(std::iter::once(&chain.source));
        for p in ports {
            if let Port::Sys(s, c) = p {
                if let Some(t) = flat.systems[*s].connector(c).and_then(|k| k.ty.as_ref()) {
                    if !type_matches(t, ty) {
                        return Err(Error::invalid(format!(
                            "{ctx}: {} is declared {} but carries {} value",
                            flat.port_name(p),
                            t.name(),
                            with_article(ty)
                        )));
                    }
                }
            }
        }
        Ok(())
    }

    /// A connection whose source is a system connector that nothing drives: its value comes
    /// from the parameter bindings (applied later); a root input nobody binds keeps the
    /// consumer's start value; a nested one is a dangling connector.
    fn check_system_source(
        &self,
        flat: &Flat,
        chain: &Chain,
        to: Endpoint,
        bound: &HashSet<&Port>,
        ctx: &str,
    ) -> Result<()> {
        let tv = self.variable(to);
        if !matches!(tv.causality, Causality::Input | Causality::Parameter) {
            return Err(Error::invalid(format!(
                "{ctx}: the end {} is {}, not an input or a parameter",
                self.qualified(to),
                with_article(tv.causality)
            )));
        }
        self.check_chain_types(flat, chain, tv.ty, ctx)?;
        let Port::Sys(s, c) = &chain.source else {
            unreachable!("a system connector")
        };
        if bound.contains(&chain.source) {
            return Ok(());
        }
        let kind = flat.systems[*s].connector(c).map(|k| k.kind);
        let parameter = matches!(
            kind,
            Some(ssp::ConnectorKind::Parameter | ssp::ConnectorKind::CalculatedParameter)
        );
        if *s == 0 || parameter {
            let what = if parameter { "parameter" } else { "input" };
            log::warn!(
                "{ctx}: system {what} \"{}\" is not driven and no parameter binding gives it a value; {} keeps its start value",
                flat.port_name(&chain.source),
                self.qualified(to)
            );
            return Ok(());
        }
        Err(Error::invalid(format!(
            "{ctx}: dangling system connector: {} {} is not driven (no connection reaches it and no parameter binding gives it a value), so {} would get no value",
            connector_kind(flat, &chain.source),
            flat.port_name(&chain.source),
            self.qualified(to)
        )))
    }
}

/// `input connector`, `output connector`, ... for messages.
fn connector_kind(flat: &Flat, p: &Port) -> String {
    match p {
        Port::Sys(s, c) => match flat.systems[*s].connector(c) {
            Some(k) => format!("{} connector", k.kind.as_str()),
            None => "connector".to_string(),
        },
        Port::Var(..) => "variable".to_string(),
    }
}

pub(super) fn type_matches(ty: &ssp::ConnectorType, v: VarType) -> bool {
    matches!(
        (ty, v),
        (ssp::ConnectorType::Real { .. }, VarType::Real)
            | (ssp::ConnectorType::Integer, VarType::Integer)
            | (ssp::ConnectorType::Boolean, VarType::Boolean)
            | (ssp::ConnectorType::String, VarType::String)
            | (ssp::ConnectorType::Enumeration { .. }, VarType::Enumeration)
    )
}
