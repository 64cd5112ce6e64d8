//! The hierarchy of an SSP flattened: every system (nested `ssd:System`s and components that
//! are SSPs) gets its path from the root (`""`, `sub`, `sub.inner`), every FMU component its
//! instance name (`sub.inner.car`), and every connection its two ports, a variable of a
//! component or a connector of a system. Resolution (`resolve.rs`) then follows connections
//! through system connectors from variable to variable, so a run has plain links between
//! instances and stepping costs nothing extra for the hierarchy.

use std::collections::HashMap;

use crate::error::{Error, Result};
use crate::ssp::{self, Component, Connection, Connector, ParameterBinding, SspPackage, SspUnit};

/// Where a connection starts or ends.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub(super) enum Port {
    /// a variable of the component (index into [`Flat::components`])
    Var(usize, String),
    /// a connector of the system (index into [`Flat::systems`])
    Sys(usize, String),
}

pub(super) enum Elem {
    Comp(usize),
    Sys(usize),
}

pub(super) struct FlatSystem<'a> {
    /// from the root, joined with `.`; `""` for the root
    pub path: String,
    /// the SSD's name for it (the component's name for an SSP component)
    pub name: String,
    pub connectors: &'a [Connector],
    /// the SSD that describes it, as messages name it
    pub file: String,
    /// the `ssd:Units` of that SSD
    pub units: &'a [SspUnit],
    pub elements: HashMap<&'a str, Elem>,
}

impl FlatSystem<'_> {
    pub fn connector(&self, name: &str) -> Option<&Connector> {
        self.connectors.iter().find(|c| c.name == name)
    }

    /// `sub.inner.name` (`name` at the root).
    pub fn qualify(&self, name: &str) -> String {
        if self.path.is_empty() {
            name.to_string()
        } else {
            format!("{}.{name}", self.path)
        }
    }

    /// As messages name the system: `system "sub.inner"` (`system "Root"` at the root).
    pub fn label(&self) -> String {
        if self.path.is_empty() {
            format!("system \"{}\"", self.name)
        } else {
            format!("system \"{}\"", self.path)
        }
    }
}

pub(super) struct FlatComponent<'a> {
    /// the instance name: its path from the root
    pub path: String,
    pub comp: &'a Component,
    /// the package whose root its source is relative to
    pub pkg: &'a SspPackage,
    /// the SSD that describes it, as messages name it
    pub file: String,
    /// the `ssd:Units` of that SSD
    pub units: &'a [SspUnit],
}

pub(super) struct FlatConnection<'a> {
    /// the system it belongs to
    pub sys: usize,
    pub conn: &'a Connection,
    pub from: Port,
    pub to: Port,
}

/// Whose parameters a binding sets.
#[derive(Clone, Copy)]
pub(super) enum Owner {
    Component(usize),
    System(usize),
}

pub(super) struct FlatBinding<'a> {
    pub owner: Owner,
    pub binding: &'a ParameterBinding,
    /// the SSD it is written in
    pub file: String,
}

pub(super) struct Flat<'a> {
    /// the root first, then depth first in document order
    pub systems: Vec<FlatSystem<'a>>,
    /// in document order, depth first: the instances' order
    pub components: Vec<FlatComponent<'a>>,
    pub connections: Vec<FlatConnection<'a>>,
    /// in the order they apply: inner levels first, so that the outer ones win (SSP 1.0:
    /// bindings higher in the hierarchy take precedence)
    pub bindings: Vec<FlatBinding<'a>>,
}

/// How messages name the top SSD.
pub(super) const FILE: &str = "SystemStructure.ssd";

impl<'a> Flat<'a> {
    pub fn new(pkg: &'a SspPackage) -> Result<Flat<'a>> {
        let mut flat = Flat {
            systems: Vec::new(),
            components: Vec::new(),
            connections: Vec::new(),
            bindings: Vec::new(),
        };
        let st = &pkg.structure;
        flat.visit(
            &st.system,
            pkg,
            String::new(),
            st.system.name.clone(),
            FILE.to_string(),
            &st.units,
        )?;
        Ok(flat)
    }

    fn visit(
        &mut self,
        sys: &'a ssp::System,
        pkg: &'a SspPackage,
        path: String,
        name: String,
        file: String,
        units: &'a [SspUnit],
    ) -> Result<usize> {
        let me = self.systems.len();
        self.systems.push(FlatSystem {
            path,
            name,
            connectors: &sys.connectors,
            file: file.clone(),
            units,
            elements: HashMap::new(),
        });
        // document order: components and systems interleaved as written
        let mut order: Vec<(usize, std::result::Result<&'a Component, &'a ssp::System>)> = sys
            .components
            .iter()
            .map(|c| (c.line, Ok(c)))
            .chain(sys.systems.iter().map(|s| (s.line, Err(s))))
            .collect();
        order.sort_by_key(|(line, _)| *line);
        for (line, element) in order {
            let element_name = match element {
                Ok(c) => &c.name,
                Err(s) => &s.name,
            };
            // `instance.variable` names columns and --set targets: a dot would be ambiguous
            if element_name.contains('.') {
                return Err(Error::invalid(format!(
                    "{file}:{line}: {} \"{element_name}\" contains \".\", which would make `instance.variable` names (result columns, --set) ambiguous; rename it",
                    if element.is_ok() { "component name" } else { "system name" }
                )));
            }
            if self.systems[me]
                .elements
                .contains_key(element_name.as_str())
            {
                return Err(Error::invalid(format!(
                    "{file}:{line}: two components are named \"{element_name}\""
                )));
            }
            let child_path = self.systems[me].qualify(element_name);
            let entry = match element {
                Ok(c) => match &c.package {
                    Some(inner) => {
                        let ist = &inner.structure;
                        for con in &c.connectors {
                            if !ist.system.connectors.iter().any(|k| k.name == con.name) {
                                return Err(Error::invalid(format!(
                                    "{file}:{}: connector \"{}.{}\": the system of the SSP \"{}\" has no connector \"{}\"",
                                    con.line, c.name, con.name, c.source, con.name
                                )));
                            }
                        }
                        let inner_file = format!("{}/{}", c.source, ssp::SYSTEM_STRUCTURE);
                        let s = self.visit(
                            &ist.system,
                            inner,
                            child_path,
                            c.name.clone(),
                            inner_file,
                            &ist.units,
                        )?;
                        // the component's bindings are the outer level's: after the inner ones
                        for b in &c.parameter_bindings {
                            self.bindings.push(FlatBinding {
                                owner: Owner::System(s),
                                binding: b,
                                file: file.clone(),
                            });
                        }
                        Elem::Sys(s)
                    }
                    None => {
                        let i = self.components.len();
                        self.components.push(FlatComponent {
                            path: child_path,
                            comp: c,
                            pkg,
                            file: file.clone(),
                            units,
                        });
                        for b in &c.parameter_bindings {
                            self.bindings.push(FlatBinding {
                                owner: Owner::Component(i),
                                binding: b,
                                file: file.clone(),
                            });
                        }
                        Elem::Comp(i)
                    }
                },
                Err(s) => Elem::Sys(self.visit(
                    s,
                    pkg,
                    child_path,
                    s.name.clone(),
                    file.clone(),
                    units,
                )?),
            };
            self.systems[me].elements.insert(element_name, entry);
        }
        for b in &sys.parameter_bindings {
            self.bindings.push(FlatBinding {
                owner: Owner::System(me),
                binding: b,
                file: file.clone(),
            });
        }
        for c in &sys.connections {
            let ctx = self.connection_context(me, c);
            let from = self.port(me, c.start_element.as_deref(), &c.start_connector, &ctx)?;
            let to = self.port(me, c.end_element.as_deref(), &c.end_connector, &ctx)?;
            self.connections.push(FlatConnection {
                sys: me,
                conn: c,
                from,
                to,
            });
        }
        Ok(me)
    }

    /// `file:line: connection a.x -> b.y` with the elements' paths from the root.
    pub fn connection_context(&self, sys: usize, c: &Connection) -> String {
        let s = &self.systems[sys];
        let end = |e: &Option<String>, con: &str| match e {
            Some(e) => format!("{}.{con}", s.qualify(e)),
            None if s.path.is_empty() => format!("{}.{con}", s.name),
            None => format!("{}.{con}", s.path),
        };
        format!(
            "{}:{}: connection {} -> {}",
            s.file,
            c.line,
            end(&c.start_element, &c.start_connector),
            end(&c.end_element, &c.end_connector)
        )
    }

    fn port(&self, sys: usize, element: Option<&str>, connector: &str, ctx: &str) -> Result<Port> {
        let s = &self.systems[sys];
        let system_port = |t: usize| {
            let target = &self.systems[t];
            match target.connector(connector) {
                Some(_) => Ok(Port::Sys(t, connector.to_string())),
                None => {
                    let names: Vec<&str> =
                        target.connectors.iter().map(|c| c.name.as_str()).collect();
                    Err(Error::invalid(format!(
                        "{ctx}: {} has no connector \"{connector}\" (its connectors: {})",
                        target.label(),
                        if names.is_empty() {
                            "none".to_string()
                        } else {
                            names.join(", ")
                        }
                    )))
                }
            }
        };
        match element {
            None => system_port(sys),
            Some(e) => match s.elements.get(e) {
                Some(Elem::Comp(i)) => Ok(Port::Var(*i, connector.to_string())),
                Some(Elem::Sys(t)) => system_port(*t),
                None => {
                    let mut names: Vec<&str> = s.elements.keys().copied().collect();
                    names.sort_unstable();
                    Err(Error::invalid(format!(
                        "{ctx}: there is no component \"{e}\" in {} (elements: {})",
                        s.label(),
                        names.join(", ")
                    )))
                }
            },
        }
    }

    /// The target a parameter name reaches from system `sys`: a connector of it, or
    /// `element.rest` (a variable `rest` of a component, or `rest` again in a subsystem).
    pub fn target(&self, sys: usize, name: &str) -> Option<Port> {
        let s = &self.systems[sys];
        if s.connector(name).is_some() {
            return Some(Port::Sys(sys, name.to_string()));
        }
        let (head, rest) = name.split_once('.')?;
        match s.elements.get(head)? {
            Elem::Comp(i) => Some(Port::Var(*i, rest.to_string())),
            Elem::Sys(t) => self.target(*t, rest),
        }
    }

    /// As messages name a port: `sub.car.zr`, `sub.Input_1`, `Root.Input_1`.
    pub fn port_name(&self, p: &Port) -> String {
        match p {
            Port::Var(i, v) => format!("{}.{v}", self.components[*i].path),
            Port::Sys(s, c) if self.systems[*s].path.is_empty() => {
                format!("{}.{c}", self.systems[*s].name)
            }
            Port::Sys(s, c) => format!("{}.{c}", self.systems[*s].path),
        }
    }
}
