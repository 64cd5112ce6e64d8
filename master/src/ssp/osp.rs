//! The Open Simulation Platform's system format: `OspSystemStructure.xml` and the
//! `<modelName>_OspModelDescription.xml` files that declare an FMU's variable groups, read as
//! libcosim (`osp_config_parser`) reads them, into the [`SystemStructure`] the SSD reader
//! produces, so that the rest of the system layer is shared.
//!
//! - `<Simulators>`: each `<Simulator name source stepSize>` is a component (`stepSize` its own
//!   communication step), its `<InitialValues>` an inline parameter binding.
//! - `<Connections>`: a `<VariableConnection>` of two `<Variable simulator name>` runs from the
//!   one that is an output (or calculated parameter) to the other, whichever is written first.
//!   A `<VariableGroupConnection>` of two `<VariableGroup simulator name>` connects the groups'
//!   variables pairwise, in declaration order, and their nested groups (a linear mechanical
//!   port's force and velocity) the same way, each pair in its own direction: a power bond.
//!   A `<SignalConnection>` joins a variable to a function's signal.
//! - `<Functions>`: `<LinearTransformation factor offset>` becomes the transformation of the
//!   connection from the variable on its `in` to each variable on its `out`. `Sum` and
//!   `VectorSum` (a computed element of its own, not a connection) are refused.
//! - `<StartTime>`, `<EndTime>` (or `<StopTime>`) and `<BaseStepSize>` (libcosim's default
//!   when absent: 0.1 s) make the default experiment; `<Algorithm>` must be `fixedStep`.

use std::collections::HashMap;

use super::*;
use crate::error::Result;
use crate::fmi::model_description::{Causality, ModelDescription};
use crate::xml::{self, Ctx, Element};

/// The file name `cosim run DIR` looks for when the directory has no `SystemStructure.ssd`.
pub const OSP_SYSTEM_STRUCTURE: &str = "OspSystemStructure.xml";
/// The namespace of OSP system structures.
pub const NS_OSP: &str = "http://opensimulationplatform.com/MSMI/OSPSystemStructure";
/// libcosim's base step when the configuration names none (s).
pub const DEFAULT_BASE_STEP: f64 = 0.1;

/// A variable group of an `OspModelDescription.xml`: its element name (`Force`,
/// `LinearMechanicalPort`, `Generic`...), its name, its variables and nested groups, in order.
#[derive(Debug, Clone)]
pub struct VariableGroup {
    pub kind: String,
    pub name: String,
    pub variables: Vec<String>,
    pub groups: Vec<VariableGroup>,
}

/// Parses an `OspModelDescription.xml`: the groups of its `<VariableGroups>`.
pub fn parse_osp_model_description(text: &str, file: &str) -> Result<Vec<VariableGroup>> {
    let root = xml::parse(text, file)?;
    let cx = Ctx { file };
    if root.name != "OspModelDescription" {
        return Err(cx.error(
            &root,
            format!(
                "expected <OspModelDescription> as the root element, found <{}>",
                root.name
            ),
        ));
    }
    let Some(groups) = root.child("VariableGroups") else {
        return Ok(Vec::new());
    };
    groups
        .children
        .iter()
        .map(|g| parse_group(&cx, g))
        .collect()
}

fn parse_group(cx: &Ctx, el: &Element) -> Result<VariableGroup> {
    let what = format!("<{}>", el.name);
    let mut group = VariableGroup {
        kind: el.name.clone(),
        name: cx.required(el, "name", &what)?.to_string(),
        variables: Vec::new(),
        groups: Vec::new(),
    };
    for child in &el.children {
        if child.name == "Variable" {
            // `ref` in OSP-IS; the early drafts said `name`
            let name = child
                .attr("ref")
                .or_else(|| child.attr("name"))
                .ok_or_else(|| {
                    cx.error(
                        child,
                        format!("<Variable> in {what} is missing the required attribute \"ref\""),
                    )
                })?;
            group.variables.push(name.to_string());
        } else {
            group.groups.push(parse_group(cx, child)?);
        }
    }
    Ok(group)
}

/// The group named `name`: a top-level one first, else the first nested one, depth first
/// (as libcosim finds them: a connection may name a port's force or velocity directly).
fn find_group<'g>(groups: &'g [VariableGroup], name: &str) -> Option<&'g VariableGroup> {
    groups
        .iter()
        .find(|g| g.name == name)
        .or_else(|| groups.iter().find_map(|g| find_group(&g.groups, name)))
}

/// What the reader needs to know of a simulator's FMU.
pub struct SimulatorModel {
    pub description: ModelDescription,
    /// the groups of its `<modelName>_OspModelDescription.xml`, `None` when there is none
    pub groups: Option<Vec<VariableGroup>>,
    /// where the OSP model description was looked for (for messages)
    pub groups_looked_for: String,
}

/// Parses an `OspSystemStructure.xml` (`file` in messages; `name` becomes the system's name).
/// `model` gives the FMU of a simulator from its `source` (as written) and the line of the
/// `<Simulator>`: the reader checks every variable named against it, directs connections by
/// its causalities and expands variable groups from its OSP model description.
pub fn parse_osp(
    text: &str,
    file: &str,
    name: &str,
    model: &mut dyn FnMut(&str, usize) -> Result<SimulatorModel>,
) -> Result<SystemStructure> {
    let root = xml::parse(text, file)?;
    let cx = Ctx { file };
    if root.name != "OspSystemStructure" {
        return Err(cx.error(
            &root,
            format!(
                "expected <OspSystemStructure> as the root element, found <{}>",
                root.name
            ),
        ));
    }
    let time = |tag: &str| -> Result<Option<f64>> {
        let Some(el) = root.child(tag) else {
            return Ok(None);
        };
        let v = el.text.trim();
        match v.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(Some(x)),
            _ => Err(cx.error(el, format!("<{tag}>{v}</{tag}> is not a finite number"))),
        }
    };
    let start_time = time("StartTime")?;
    let stop_time = match time("EndTime")? {
        Some(t) => Some(t),
        None => time("StopTime")?,
    };
    let base_step = time("BaseStepSize")?.unwrap_or(DEFAULT_BASE_STEP);
    if base_step <= 0.0 {
        let el = root.child("BaseStepSize").expect("given");
        return Err(cx.error(
            el,
            format!("<BaseStepSize>{base_step}</BaseStepSize> must be > 0"),
        ));
    }
    if let Some(el) = root.child("Algorithm") {
        let algorithm = el.text.trim();
        if !algorithm.is_empty() && algorithm != "fixedStep" {
            return Err(cx.error(
                el,
                format!(
                    "<Algorithm>{algorithm}</Algorithm> is not supported (cosim steps with a fixed step: fixedStep)"
                ),
            ));
        }
    }
    let simulators_el = root
        .child("Simulators")
        .ok_or_else(|| cx.error(&root, "<OspSystemStructure> has no <Simulators>"))?;

    let mut builder = Builder {
        cx: &cx,
        components: Vec::new(),
        models: Vec::new(),
        index: HashMap::new(),
        connections: Vec::new(),
    };
    for el in simulators_el.children_named("Simulator") {
        builder.add_simulator(el, model)?;
    }

    let functions = parse_functions(&cx, root.child("Functions"))?;
    // per function: the endpoint on its input, those on its output
    let mut signals: HashMap<&str, FunctionEnds> = HashMap::new();
    if let Some(connections) = root.child("Connections") {
        for c in &connections.children {
            match c.name.as_str() {
                "VariableConnection" => {
                    let [a, b] = builder.endpoints(c, "Variable")?;
                    let a = builder.variable(a)?;
                    let b = builder.variable(b)?;
                    builder.connect(c, a, b, None)?;
                }
                "VariableGroupConnection" => {
                    let [a, b] = builder.endpoints(c, "VariableGroup")?;
                    builder.connect_groups(c, a, b)?;
                }
                "SignalConnection" => {
                    let what = "<SignalConnection>";
                    let signal = c.child("Signal").ok_or_else(|| {
                        cx.error(c, format!("{what} has no <Signal function name>"))
                    })?;
                    let variable = c.child("Variable").ok_or_else(|| {
                        cx.error(c, format!("{what} has no <Variable simulator name>"))
                    })?;
                    let function = cx.required(signal, "function", "<Signal>")?;
                    let sig = cx.required(signal, "name", "<Signal>")?;
                    let Some(f) = functions.get(function) else {
                        let names: Vec<&str> = functions.keys().copied().collect();
                        return Err(cx.error(
                            signal,
                            format!(
                                "{what}: there is no function \"{function}\" (functions: {})",
                                if names.is_empty() { "none".to_string() } else { names.join(", ") }
                            ),
                        ));
                    };
                    let (inst, var) = builder.variable(variable)?;
                    let entry = signals.entry(f.name).or_default();
                    match sig {
                        "in" if entry.0.is_none() => entry.0 = Some((c, inst, var)),
                        "in" => {
                            return Err(cx.error(
                                signal,
                                format!("{what}: the signal in of function \"{function}\" is already connected (line {})", entry.0.expect("set").0.line),
                            ))
                        }
                        "out" => entry.1.push((c, inst, var)),
                        other => {
                            return Err(cx.error(
                                signal,
                                format!("{what}: a LinearTransformation function has the signals in and out, not \"{other}\""),
                            ))
                        }
                    }
                }
                "SignalGroupConnection" => {
                    return Err(cx.error(
                        c,
                        "<SignalGroupConnection> (to a VectorSum function) is not supported",
                    ))
                }
                other => {
                    return Err(cx.error(
                        c,
                        format!("<{other}> is not an OSP connection (VariableConnection, VariableGroupConnection, SignalConnection)"),
                    ))
                }
            }
        }
    }
    // each function: the connection from the variable on its input to those on its output
    let mut names: Vec<&&str> = functions.keys().collect();
    names.sort_by_key(|n| functions[**n].line);
    for name in names {
        let f = &functions[*name];
        let missing = |sig: &str| {
            Error::invalid(format!(
                "{file}:{}: function \"{name}\" has no SignalConnection to its signal {sig}",
                f.line
            ))
        };
        let (input, outputs) = signals.get(*name).cloned().unwrap_or_default();
        let (_, from_inst, from_var) = input.ok_or_else(|| missing("in"))?;
        if outputs.is_empty() {
            return Err(missing("out"));
        }
        for (el, inst, var) in outputs {
            builder.connect(
                el,
                (from_inst, from_var),
                (inst, var),
                Some(Transformation::Linear {
                    factor: f.factor,
                    offset: f.offset,
                }),
            )?;
        }
    }

    let Builder {
        components,
        connections,
        ..
    } = builder;
    let version = root.attr("version").unwrap_or("0.1").to_string();
    Ok(SystemStructure {
        name: name.to_string(),
        version,
        system: System {
            name: name.to_string(),
            connectors: Vec::new(),
            components,
            systems: Vec::new(),
            connections,
            parameter_bindings: Vec::new(),
            line: root.line,
        },
        default_experiment: DefaultExperiment {
            start_time,
            stop_time,
            tolerance: None,
            step_size: Some(base_step),
        },
        results: ResultSettings::default(),
        units: Vec::new(),
    })
}

/// A variable at a function signal: (its SignalConnection, component, variable).
type SignalEnd<'e> = (&'e Element, usize, usize);
type FunctionEnds<'e> = (Option<SignalEnd<'e>>, Vec<SignalEnd<'e>>);

struct LinearFunction<'a> {
    name: &'a str,
    factor: f64,
    offset: f64,
    line: usize,
}

fn parse_functions<'a>(
    cx: &Ctx,
    el: Option<&'a Element>,
) -> Result<HashMap<&'a str, LinearFunction<'a>>> {
    let mut functions: HashMap<&str, LinearFunction> = HashMap::new();
    for f in el.map(|e| e.children.as_slice()).unwrap_or_default() {
        let what = format!("<{}>", f.name);
        let name = cx.required(f, "name", &what)?;
        match f.name.as_str() {
            "LinearTransformation" => {}
            "Sum" | "VectorSum" => {
                return Err(cx.error(
                    f,
                    format!(
                        "{what} function \"{name}\" is not supported (cosim connects variables; LinearTransformation functions become connections)"
                    ),
                ))
            }
            other => {
                return Err(cx.error(
                    f,
                    format!("<{other}> is not an OSP function (LinearTransformation, Sum, VectorSum)"),
                ))
            }
        }
        let function = LinearFunction {
            name,
            factor: cx.real(f, "factor", &what)?.unwrap_or(1.0),
            offset: cx.real(f, "offset", &what)?.unwrap_or(0.0),
            line: f.line,
        };
        if let Some(first) = functions.insert(name, function) {
            return Err(cx.error(
                f,
                format!(
                    "two functions are named \"{name}\" (first on line {})",
                    first.line
                ),
            ));
        }
    }
    Ok(functions)
}

/// The components as they are read, and the connections between their variables.
struct Builder<'c> {
    cx: &'c Ctx<'c>,
    components: Vec<Component>,
    models: Vec<SimulatorModel>,
    index: HashMap<String, usize>,
    connections: Vec<Connection>,
}

impl Builder<'_> {
    fn add_simulator(
        &mut self,
        el: &Element,
        model: &mut dyn FnMut(&str, usize) -> Result<SimulatorModel>,
    ) -> Result<()> {
        let cx = self.cx;
        let name = cx.required(el, "name", "<Simulator>")?.to_string();
        let what = format!("<Simulator name=\"{name}\">");
        let source = cx.required(el, "source", &what)?.to_string();
        if source.trim().is_empty() {
            return Err(cx.error(el, format!("{what}: source=\"\" names no FMU")));
        }
        let step_size = cx.real(el, "stepSize", &what)?;
        if let Some(h) = step_size {
            if !(h.is_finite() && h > 0.0) {
                return Err(cx.error(
                    el,
                    format!("{what}: stepSize=\"{h}\" must be a finite number > 0"),
                ));
            }
        }
        if let Some(&first) = self.index.get(&name) {
            return Err(cx.error(
                el,
                format!(
                    "two simulators are named \"{name}\" (first on line {})",
                    self.components[first].line
                ),
            ));
        }
        let m = model(&source, el.line)?;
        let mut parameters = Vec::new();
        for iv in el
            .children_named("InitialValues")
            .flat_map(|v| v.children_named("InitialValue"))
        {
            let variable = cx.required(iv, "variable", "<InitialValue>")?;
            let ivwhat = format!("{what}: <InitialValue variable=\"{variable}\">");
            if m.description.variable(variable).is_none() {
                return Err(cx.error(
                    iv,
                    format!(
                        "{ivwhat}: the FMU ({}) has no variable \"{variable}\"",
                        m.description.model_name
                    ),
                ));
            }
            let typed = iv.children.first().ok_or_else(|| {
                cx.error(iv, format!("{ivwhat} has no value (<Real value=\"...\"/>, <Integer>, <Boolean> or <String>)"))
            })?;
            let tw = format!("<{}>", typed.name);
            let value = match typed.name.as_str() {
                "Real" => ParameterValue::Real {
                    value: cx.required_number(typed, "value", &tw, "a number")?,
                    unit: None,
                },
                "Integer" => ParameterValue::Integer(cx.required_number(
                    typed,
                    "value",
                    &tw,
                    "an integer",
                )?),
                "Boolean" => {
                    cx.required(typed, "value", &tw)?;
                    ParameterValue::Boolean(cx.boolean(typed, "value", &tw)?.expect("present"))
                }
                "String" => ParameterValue::String(cx.required(typed, "value", &tw)?.to_string()),
                other => {
                    return Err(cx.error(
                        typed,
                        format!(
                        "{ivwhat}: <{other}> is not a value type (Real, Integer, Boolean, String)"
                    ),
                    ))
                }
            };
            parameters.push(Parameter {
                name: variable.to_string(),
                value,
                line: typed.line,
            });
        }
        let parameter_bindings = if parameters.is_empty() {
            Vec::new()
        } else {
            vec![ParameterBinding {
                // the configuration itself, so that messages about a value name it
                source: Some(cx.file.to_string()),
                prefix: None,
                values: Some(ParameterSet {
                    name: None,
                    parameters,
                    units: Vec::new(),
                }),
                mapping: None,
                line: el.line,
            }]
        };
        self.index.insert(name.clone(), self.components.len());
        self.components.push(Component {
            name,
            source,
            component_type: None,
            implementation: None,
            connectors: Vec::new(),
            parameter_bindings,
            isolate: false,
            model_exchange: false,
            step_size,
            package: None,
            line: el.line,
        });
        self.models.push(m);
        Ok(())
    }

    /// The two endpoint children named `tag` of a connection.
    fn endpoints<'e>(&self, c: &'e Element, tag: &str) -> Result<[&'e Element; 2]> {
        let found: Vec<&Element> = c.children.iter().filter(|e| e.name == tag).collect();
        match found.as_slice() {
            [a, b] => Ok([*a, *b]),
            _ => Err(self.cx.error(
                c,
                format!(
                    "<{}> needs two <{tag} simulator=\"...\" name=\"...\"/>, it has {}",
                    c.name,
                    found.len()
                ),
            )),
        }
    }

    /// The simulator an endpoint names.
    fn simulator(&self, el: &Element) -> Result<usize> {
        let what = format!("<{}>", el.name);
        let simulator = self.cx.required(el, "simulator", &what)?;
        self.index.get(simulator).copied().ok_or_else(|| {
            let names: Vec<&str> = self.components.iter().map(|c| c.name.as_str()).collect();
            self.cx.error(
                el,
                format!(
                    "{what}: there is no simulator \"{simulator}\" (simulators: {})",
                    if names.is_empty() {
                        "none".to_string()
                    } else {
                        names.join(", ")
                    }
                ),
            )
        })
    }

    /// A `<Variable simulator name>` endpoint: (component, variable index in its FMU).
    fn variable(&self, el: &Element) -> Result<(usize, usize)> {
        let inst = self.simulator(el)?;
        let name = self.cx.required(el, "name", "<Variable>")?;
        self.variable_named(el, inst, name)
    }

    fn variable_named(&self, el: &Element, inst: usize, name: &str) -> Result<(usize, usize)> {
        let md = &self.models[inst].description;
        md.variable_index(name).map(|v| (inst, v)).ok_or_else(|| {
            self.cx.error(
                el,
                format!(
                    "simulator \"{}\" ({}) has no variable \"{name}\"",
                    self.components[inst].name, md.model_name
                ),
            )
        })
    }

    /// Declares the connector of a connected variable, as its FMU declares it.
    fn declare(&mut self, (inst, var): (usize, usize), line: usize) {
        let v = &self.models[inst].description.variables[var];
        let component = &mut self.components[inst];
        if component.connector(&v.name).is_some() {
            return;
        }
        let kind = match v.causality {
            Causality::Input => ConnectorKind::Input,
            Causality::Output => ConnectorKind::Output,
            Causality::Parameter => ConnectorKind::Parameter,
            Causality::CalculatedParameter => ConnectorKind::CalculatedParameter,
            _ => ConnectorKind::Local,
        };
        component.connectors.push(Connector {
            name: v.name.clone(),
            kind,
            ty: None,
            line,
        });
    }

    /// Connects two variables, from the one that is an output (or calculated parameter) to
    /// the other, as libcosim does; `transformation` keeps the order given.
    fn connect(
        &mut self,
        el: &Element,
        a: (usize, usize),
        b: (usize, usize),
        transformation: Option<Transformation>,
    ) -> Result<()> {
        let source_like = |(inst, var): (usize, usize)| {
            matches!(
                self.models[inst].description.variables[var].causality,
                Causality::Output | Causality::CalculatedParameter
            )
        };
        let (from, to) = if transformation.is_some() || source_like(a) {
            (a, b)
        } else {
            (b, a)
        };
        let (fv, tv) = (self.var(from), self.var(to));
        let qualified = |(inst, var): (usize, usize)| {
            format!(
                "{}.{}",
                self.components[inst].name, self.models[inst].description.variables[var].name
            )
        };
        if !matches!(
            fv.causality,
            Causality::Output | Causality::CalculatedParameter | Causality::Parameter
        ) || tv.causality != Causality::Input
        {
            return Err(self.cx.error(
                el,
                format!(
                    "<{}>: {} ({}) and {} ({}): a connection needs an output and an input",
                    el.name,
                    qualified(a),
                    self.var(a).causality,
                    qualified(b),
                    self.var(b).causality
                ),
            ));
        }
        if fv.ty != tv.ty {
            return Err(self.cx.error(
                el,
                format!(
                    "<{}>: types differ: {} is {}, {} is {}",
                    el.name,
                    qualified(from),
                    fv.ty,
                    qualified(to),
                    tv.ty
                ),
            ));
        }
        self.declare(from, el.line);
        self.declare(to, el.line);
        let name = |(inst, var): (usize, usize)| {
            (
                self.components[inst].name.clone(),
                self.models[inst].description.variables[var].name.clone(),
            )
        };
        let ((se, sc), (ee, ec)) = (name(from), name(to));
        self.connections.push(Connection {
            start_element: Some(se),
            start_connector: sc,
            end_element: Some(ee),
            end_connector: ec,
            suppress_unit_conversion: false,
            transformation,
            line: el.line,
        });
        Ok(())
    }

    fn var(&self, (inst, var): (usize, usize)) -> &crate::fmi::model_description::ScalarVariable {
        &self.models[inst].description.variables[var]
    }

    /// A variable group connection: the groups' variables pairwise, their nested groups
    /// pairwise (recursively), each pair directed by causality.
    fn connect_groups(&mut self, c: &Element, a: &Element, b: &Element) -> Result<()> {
        let cx = self.cx;
        let group = |el: &Element| -> Result<(usize, VariableGroup)> {
            let inst = self.simulator(el)?;
            let name = cx.required(el, "name", "<VariableGroup>")?;
            let m = &self.models[inst];
            let simulator = &self.components[inst].name;
            let Some(groups) = &m.groups else {
                return Err(cx.error(
                    el,
                    format!(
                        "simulator \"{simulator}\" has no variable groups: there is no {}_OspModelDescription.xml (looked for {})",
                        m.description.model_name, m.groups_looked_for
                    ),
                ));
            };
            let g =
                find_group(groups, name).ok_or_else(|| {
                    let mut names = Vec::new();
                    fn all<'g>(gs: &'g [VariableGroup], out: &mut Vec<&'g str>) {
                        for g in gs {
                            out.push(&g.name);
                            all(&g.groups, out);
                        }
                    }
                    all(groups, &mut names);
                    cx.error(
                        el,
                        format!(
                        "simulator \"{simulator}\" has no variable group \"{name}\" (groups: {})",
                        if names.is_empty() { "none".to_string() } else { names.join(", ") }
                    ),
                    )
                })?;
            Ok((inst, g.clone()))
        };
        let (ia, ga) = group(a)?;
        let (ib, gb) = group(b)?;
        self.connect_group_pair(c, (ia, &ga), (ib, &gb))
    }

    fn connect_group_pair(
        &mut self,
        c: &Element,
        (ia, ga): (usize, &VariableGroup),
        (ib, gb): (usize, &VariableGroup),
    ) -> Result<()> {
        let size_error = |what: &str, na: usize, nb: usize| {
            self.cx.error(
                c,
                format!(
                    "cannot connect the variable groups {}:{} and {}:{}: {na} {what} against {nb}",
                    self.components[ia].name, ga.name, self.components[ib].name, gb.name
                ),
            )
        };
        if ga.groups.len() != gb.groups.len() {
            return Err(size_error(
                "nested groups",
                ga.groups.len(),
                gb.groups.len(),
            ));
        }
        if ga.variables.len() != gb.variables.len() {
            return Err(size_error(
                "variables",
                ga.variables.len(),
                gb.variables.len(),
            ));
        }
        for (na, nb) in ga.groups.iter().zip(&gb.groups) {
            self.connect_group_pair(c, (ia, na), (ib, nb))?;
        }
        for (va, vb) in ga.variables.iter().zip(&gb.variables) {
            let a = self.variable_named(c, ia, va)?;
            let b = self.variable_named(c, ib, vb)?;
            self.connect(c, a, b, None)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests;
