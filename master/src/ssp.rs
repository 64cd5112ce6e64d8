//! SSP 1.0: system structure descriptions (`.ssd`), parameter values (`.ssv`) and packages (`.ssp`).
//!
//! [`parse_ssd`] and [`parse_ssv`] read the XML; elements are matched on their local names, so any
//! namespace prefix (or none) works. [`SspPackage::open`] opens a `.ssp` archive, a bare `.ssd`
//! file or a directory holding `SystemStructure.ssd`, loads the external `.ssv` files of the
//! parameter bindings and checks that every component's source exists.
//!
//! What the master does not support is refused with [`Error::Invalid`] naming the file and line:
//! nested systems, signal dictionaries, parameter mappings, binary parameter values, parameter
//! bindings of another type or with `sourceBase="component"`.

use std::fs;
use std::io;
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::model_description::xml::{self, Ctx, Element};
use crate::model_description::{parse_base_unit, BaseUnit, DefaultExperiment};

/// The name of the system structure description in an SSP (archive or directory).
pub const SYSTEM_STRUCTURE: &str = "SystemStructure.ssd";

/// The only parameter binding type supported (SSP 1.0's default).
pub const PARAMETER_SET_TYPE: &str = "application/x-ssp-parameter-set";

crate::model_description::xml_enum! {
    /// `ssd:Connector@kind`.
    pub enum ConnectorKind {
        Input => "input",
        Output => "output",
        Inout => "inout",
        Parameter => "parameter",
        CalculatedParameter => "calculatedParameter",
        Local => "local",
    }
}

/// The type child of a connector (`ssc:Real`, ...).
#[derive(Debug, Clone, PartialEq)]
pub enum ConnectorType {
    Real {
        unit: Option<String>,
    },
    Integer,
    Boolean,
    String,
    /// `name` refers to an `ssc:Enumeration` of the SSD
    Enumeration {
        name: Option<String>,
    },
    Binary,
}

#[derive(Debug, Clone)]
pub struct Connector {
    pub name: String,
    pub kind: ConnectorKind,
    /// `None` when the connector has no type element (the type then comes from the FMU)
    pub ty: Option<ConnectorType>,
    pub line: usize,
}

/// The transformation of a connection.
#[derive(Debug, Clone, PartialEq)]
pub enum Transformation {
    /// `ssc:LinearTransformation`: end = factor * start + offset (defaults 1 and 0)
    Linear { factor: f64, offset: f64 },
    /// another `ssc:*Transformation` (BooleanMapping, IntegerMapping, EnumerationMapping...): its
    /// local element name, for the resolver to report as unsupported
    Other(String),
}

#[derive(Debug, Clone)]
pub struct Connection {
    /// `None`: a connector of the system itself
    pub start_element: Option<String>,
    pub start_connector: String,
    /// `None`: a connector of the system itself
    pub end_element: Option<String>,
    pub end_connector: String,
    pub suppress_unit_conversion: bool,
    pub transformation: Option<Transformation>,
    pub line: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub enum ParameterValue {
    Real {
        value: f64,
        unit: Option<String>,
    },
    Integer(i64),
    Boolean(bool),
    String(String),
    /// the item name
    Enumeration(String),
}

#[derive(Debug, Clone)]
pub struct Parameter {
    pub name: String,
    pub value: ParameterValue,
    pub line: usize,
}

/// An `ssv:ParameterSet` (a `.ssv` file or inline in `ssd:ParameterValues`).
#[derive(Debug, Clone)]
pub struct ParameterSet {
    pub name: Option<String>,
    pub parameters: Vec<Parameter>,
    /// its `ssv:Units`
    pub units: Vec<SspUnit>,
}

#[derive(Debug, Clone)]
pub struct ParameterBinding {
    /// external `.ssv`, as written (relative to the SSD); `None` for inline values (an empty
    /// `source=""` counts as absent)
    pub source: Option<String>,
    /// as written; `None` when absent
    pub prefix: Option<String>,
    /// inline `ssd:ParameterValues/ssv:ParameterSet`, or the external file once loaded by
    /// [`SspPackage::open`] (`None` for an external binding straight from [`parse_ssd`])
    pub values: Option<ParameterSet>,
    pub line: usize,
}

#[derive(Debug, Clone)]
pub struct Component {
    pub name: String,
    /// as written (see [`SspPackage::source_path`] for the file)
    pub source: String,
    /// `type` as written (SSP's default when absent: "application/x-fmu-sharedlibrary")
    pub component_type: Option<String>,
    /// as written: "any" (the default), "CoSimulation" or "ModelExchange"
    pub implementation: Option<String>,
    pub connectors: Vec<Connector>,
    pub parameter_bindings: Vec<ParameterBinding>,
    pub line: usize,
}

impl Component {
    pub fn connector(&self, name: &str) -> Option<&Connector> {
        self.connectors.iter().find(|c| c.name == name)
    }
}

/// An `ssc:Unit`.
#[derive(Debug, Clone)]
pub struct SspUnit {
    pub name: String,
    pub base_unit: BaseUnit,
}

#[derive(Debug, Clone)]
pub struct System {
    pub name: String,
    pub connectors: Vec<Connector>,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    pub parameter_bindings: Vec<ParameterBinding>,
}

impl System {
    pub fn component(&self, name: &str) -> Option<&Component> {
        self.components.iter().find(|c| c.name == name)
    }

    pub fn connector(&self, name: &str) -> Option<&Connector> {
        self.connectors.iter().find(|c| c.name == name)
    }
}

#[derive(Debug, Clone)]
pub struct SystemStructure {
    pub name: String,
    pub version: String,
    pub system: System,
    /// start/stop from `ssd:DefaultExperiment`; tolerance and step size are always `None`
    pub default_experiment: DefaultExperiment,
    /// what to record by default: the [`RESULTS_ANNOTATION`] of `ssd:DefaultExperiment`
    pub results: ResultSettings,
    /// `ssd:Units`
    pub units: Vec<SspUnit>,
}

/// The type of the `ssc:Annotation` in `ssd:DefaultExperiment` that says what a run records
/// by default (as a CarMaker TestRun names its output quantities; SSP 1.0 leaves results to
/// the tool, and tools put such settings in their own annotation there, as OMSimulator does):
///
/// ```xml
/// <ssd:DefaultExperiment startTime="0" stopTime="60">
///   <ssd:Annotations>
///     <ssc:Annotation type="org.vdcosim.results">
///       <Results outputInterval="0.01">
///         <Record variables="car.Brake.*"/>
///         <Record variables="car.Car.v"/>
///       </Results>
///     </ssc:Annotation>
///   </ssd:Annotations>
/// </ssd:DefaultExperiment>
/// ```
///
/// `outputInterval` (s, optional) and the `Record` globs on `instance.variable` stand in for
/// `--output-interval` and `--record` when those are not given.
pub const RESULTS_ANNOTATION: &str = "org.vdcosim.results";

/// A system's default result settings (see [`RESULTS_ANNOTATION`]).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ResultSettings {
    pub output_interval: Option<f64>,
    pub record: Vec<String>,
}

fn parse_results(cx: &Ctx, experiment: &Element) -> Result<ResultSettings> {
    let ours = experiment
        .children_named("Annotations")
        .flat_map(|a| a.children_named("Annotation"))
        .filter(|a| a.attr("type") == Some(RESULTS_ANNOTATION));
    let mut settings = ResultSettings::default();
    for annotation in ours {
        let what = format!("<ssc:Annotation type=\"{RESULTS_ANNOTATION}\">");
        let results = annotation
            .child("Results")
            .ok_or_else(|| cx.error(annotation, format!("{what} has no <Results>")))?;
        if let Some(dt) = cx.real(results, "outputInterval", "<Results>")? {
            if !(dt.is_finite() && dt > 0.0) {
                return Err(cx.error(
                    results,
                    format!("<Results>: outputInterval=\"{dt}\" must be a finite number > 0"),
                ));
            }
            settings.output_interval = Some(dt);
        }
        for r in results.children_named("Record") {
            let pattern = cx.required(r, "variables", "<Record>")?.trim();
            if pattern.is_empty() {
                return Err(cx.error(r, "<Record>: variables=\"\" names nothing"));
            }
            settings.record.push(pattern.to_string());
        }
    }
    Ok(settings)
}

impl SystemStructure {
    pub fn unit(&self, name: &str) -> Option<&SspUnit> {
        self.units.iter().find(|u| u.name == name)
    }
}

/// An `Error::Invalid` naming file and line.
fn unsupported(file: &str, el: &Element, message: impl std::fmt::Display) -> Error {
    Error::invalid(format!("{file}:{}: {message}", el.line))
}

/// Parses an SSP 1.0 system structure description; `file` names the source in errors.
pub fn parse_ssd(xml: &str, file: &str) -> Result<SystemStructure> {
    let root = xml::parse(xml, file)?;
    let cx = Ctx { file };
    if root.name != "SystemStructureDescription" {
        return Err(cx.error(
            &root,
            format!(
                "expected <ssd:SystemStructureDescription> as the root element, found <{}>",
                root.name
            ),
        ));
    }
    let what = "<ssd:SystemStructureDescription>";
    let version = cx.required(&root, "version", what)?.to_string();
    let name = cx.required(&root, "name", what)?.to_string();
    let system_el = root.child("System").ok_or_else(|| {
        cx.error(
            &root,
            format!("system structure \"{name}\" has no <ssd:System>"),
        )
    })?;
    let system = parse_system(&cx, system_el)?;
    let default_experiment = match root.child("DefaultExperiment") {
        Some(el) => DefaultExperiment {
            start_time: cx.real(el, "startTime", "<ssd:DefaultExperiment>")?,
            stop_time: cx.real(el, "stopTime", "<ssd:DefaultExperiment>")?,
            tolerance: None,
            step_size: None,
        },
        None => DefaultExperiment::default(),
    };
    let results = match root.child("DefaultExperiment") {
        Some(el) => parse_results(&cx, el)?,
        None => ResultSettings::default(),
    };
    let units = parse_units(&cx, root.child("Units"))?;
    Ok(SystemStructure {
        name,
        version,
        system,
        default_experiment,
        results,
        units,
    })
}

/// Parses an SSP 1.0 parameter values file (root `ssv:ParameterSet`).
pub fn parse_ssv(xml: &str, file: &str) -> Result<ParameterSet> {
    let root = xml::parse(xml, file)?;
    let cx = Ctx { file };
    if root.name != "ParameterSet" {
        return Err(cx.error(
            &root,
            format!(
                "expected <ssv:ParameterSet> as the root element, found <{}>",
                root.name
            ),
        ));
    }
    parse_parameter_set(&cx, &root)
}

fn parse_system(cx: &Ctx, el: &Element) -> Result<System> {
    let name = cx.required(el, "name", "<ssd:System>")?.to_string();
    let connectors = parse_connectors(cx, el)?;
    let mut components = Vec::new();
    for elements in el.children_named("Elements") {
        for child in &elements.children {
            match child.name.as_str() {
                "Component" => {
                    let component = parse_component(cx, child)?;
                    if let Some(first) = components
                        .iter()
                        .find(|c: &&Component| c.name == component.name)
                    {
                        return Err(cx.error(
                            child,
                            format!(
                                "system \"{name}\" has two elements named \"{}\" (first on line {})",
                                component.name, first.line
                            ),
                        ));
                    }
                    components.push(component);
                }
                "System" => {
                    let inner = child.attr("name").unwrap_or("(unnamed)");
                    return Err(unsupported(
                        cx.file,
                        child,
                        format_args!(
                            "system \"{name}\" contains the system \"{inner}\": nested systems are not supported (flatten it into the top-level ssd:System)"
                        ),
                    ));
                }
                "SignalDictionaryReference" => {
                    let inner = child.attr("name").unwrap_or("(unnamed)");
                    return Err(unsupported(
                        cx.file,
                        child,
                        format_args!(
                            "system \"{name}\": signal dictionary reference \"{inner}\": signal dictionaries are not supported"
                        ),
                    ));
                }
                _ => {} // annotations, vendor extensions
            }
        }
    }
    let mut connections = Vec::new();
    for list in el.children_named("Connections") {
        for c in list.children_named("Connection") {
            connections.push(parse_connection(cx, c)?);
        }
    }
    let parameter_bindings = parse_bindings(cx, el)?;
    Ok(System {
        name,
        connectors,
        components,
        connections,
        parameter_bindings,
    })
}

fn parse_connectors(cx: &Ctx, owner: &Element) -> Result<Vec<Connector>> {
    let mut connectors: Vec<Connector> = Vec::new();
    for list in owner.children_named("Connectors") {
        for el in list.children_named("Connector") {
            let connector = parse_connector(cx, el)?;
            if let Some(first) = connectors.iter().find(|c| c.name == connector.name) {
                return Err(cx.error(
                    el,
                    format!(
                        "two connectors named \"{}\" (first on line {})",
                        connector.name, first.line
                    ),
                ));
            }
            connectors.push(connector);
        }
    }
    Ok(connectors)
}

fn parse_connector(cx: &Ctx, el: &Element) -> Result<Connector> {
    let name = cx.required(el, "name", "<ssd:Connector>")?.to_string();
    let what = format!("connector \"{name}\"");
    let kind_str = cx.required(el, "kind", &what)?;
    let kind = ConnectorKind::from_xml(kind_str.trim()).ok_or_else(|| {
        cx.error(
            el,
            format!("{what}: kind=\"{kind_str}\" is not one of input, output, inout, parameter, calculatedParameter, local"),
        )
    })?;
    let mut ty = None;
    for child in &el.children {
        let t = match child.name.as_str() {
            "Real" => ConnectorType::Real {
                unit: child.attr("unit").map(str::to_string),
            },
            "Integer" => ConnectorType::Integer,
            "Boolean" => ConnectorType::Boolean,
            "String" => ConnectorType::String,
            "Enumeration" => ConnectorType::Enumeration {
                name: child.attr("name").map(str::to_string),
            },
            "Binary" => ConnectorType::Binary,
            _ => continue, // geometry, annotations
        };
        if ty.is_some() {
            return Err(cx.error(child, format!("{what} has two type elements")));
        }
        ty = Some(t);
    }
    Ok(Connector {
        name,
        kind,
        ty,
        line: el.line,
    })
}

fn parse_component(cx: &Ctx, el: &Element) -> Result<Component> {
    let name = cx.required(el, "name", "<ssd:Component>")?.to_string();
    let what = format!("component \"{name}\"");
    let source = cx.required(el, "source", &what)?.to_string();
    Ok(Component {
        source,
        component_type: el.attr("type").map(str::to_string),
        implementation: el.attr("implementation").map(str::to_string),
        connectors: parse_connectors(cx, el)?,
        parameter_bindings: parse_bindings(cx, el)?,
        line: el.line,
        name,
    })
}

fn parse_bindings(cx: &Ctx, owner: &Element) -> Result<Vec<ParameterBinding>> {
    let mut bindings = Vec::new();
    for list in owner.children_named("ParameterBindings") {
        for el in list.children_named("ParameterBinding") {
            bindings.push(parse_binding(cx, el)?);
        }
    }
    Ok(bindings)
}

fn parse_binding(cx: &Ctx, el: &Element) -> Result<ParameterBinding> {
    let source = el
        .attr("source")
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(str::to_string);
    if let Some(ty) = el.attr("type") {
        if ty.trim() != PARAMETER_SET_TYPE {
            return Err(unsupported(
                cx.file,
                el,
                format_args!("parameter binding of type \"{ty}\" is not supported (only \"{PARAMETER_SET_TYPE}\", SSV files)"),
            ));
        }
    }
    if el.attr("sourceBase").map(str::trim) == Some("component") {
        return Err(unsupported(
            cx.file,
            el,
            "parameter binding with sourceBase=\"component\" is not supported (only sources relative to the SSD)",
        ));
    }
    if let Some(mapping) = el.child("ParameterMapping") {
        return Err(unsupported(
            cx.file,
            mapping,
            "parameter mappings (ssd:ParameterMapping) are not supported",
        ));
    }
    let values = match el.child("ParameterValues") {
        Some(pv) => {
            let set = pv
                .child("ParameterSet")
                .ok_or_else(|| cx.error(pv, "<ssd:ParameterValues> has no <ssv:ParameterSet>"))?;
            Some(parse_parameter_set(cx, set)?)
        }
        None => None,
    };
    match (&source, &values) {
        (Some(src), Some(_)) => Err(cx.error(
            el,
            format!("parameter binding has both source=\"{src}\" and inline <ssd:ParameterValues>; give one"),
        )),
        (None, None) => Err(cx.error(
            el,
            "parameter binding has neither a source attribute nor inline <ssd:ParameterValues>",
        )),
        _ => Ok(ParameterBinding {
            source,
            prefix: el.attr("prefix").map(str::to_string),
            values,
            line: el.line,
        }),
    }
}

fn parse_parameter_set(cx: &Ctx, el: &Element) -> Result<ParameterSet> {
    let mut parameters: Vec<Parameter> = Vec::new();
    for list in el.children_named("Parameters") {
        for p in list.children_named("Parameter") {
            let parameter = parse_parameter(cx, p)?;
            if let Some(first) = parameters.iter().find(|q| q.name == parameter.name) {
                return Err(cx.error(
                    p,
                    format!(
                        "parameter \"{}\" is given twice (first on line {})",
                        parameter.name, first.line
                    ),
                ));
            }
            parameters.push(parameter);
        }
    }
    Ok(ParameterSet {
        name: el.attr("name").map(str::to_string),
        parameters,
        units: parse_units(cx, el.child("Units"))?,
    })
}

fn parse_parameter(cx: &Ctx, el: &Element) -> Result<Parameter> {
    let name = cx.required(el, "name", "<ssv:Parameter>")?.to_string();
    let what = format!("parameter \"{name}\"");
    let mut value = None;
    for child in &el.children {
        let twhat = format!("{what} <ssv:{}>", child.name);
        let v = match child.name.as_str() {
            "Real" => ParameterValue::Real {
                value: cx.required_number::<f64>(child, "value", &twhat, "a number")?,
                unit: child.attr("unit").map(str::to_string),
            },
            "Integer" => ParameterValue::Integer(cx.required_number::<i64>(
                child,
                "value",
                &twhat,
                "an integer",
            )?),
            "Boolean" => {
                cx.required(child, "value", &twhat)?;
                ParameterValue::Boolean(cx.boolean(child, "value", &twhat)?.expect("present"))
            }
            "String" => ParameterValue::String(cx.required(child, "value", &twhat)?.to_string()),
            "Enumeration" => {
                ParameterValue::Enumeration(cx.required(child, "value", &twhat)?.to_string())
            }
            "Binary" => {
                return Err(unsupported(
                    cx.file,
                    child,
                    format_args!("{what}: binary parameter values are not supported"),
                ))
            }
            _ => continue, // annotations
        };
        if value.is_some() {
            return Err(cx.error(child, format!("{what} has two values")));
        }
        value = Some(v);
    }
    let value = value.ok_or_else(|| {
        cx.error(
            el,
            format!("{what} has no value (one of <ssv:Real>, <ssv:Integer>, <ssv:Boolean>, <ssv:String>, <ssv:Enumeration>)"),
        )
    })?;
    Ok(Parameter {
        name,
        value,
        line: el.line,
    })
}

fn parse_connection(cx: &Ctx, el: &Element) -> Result<Connection> {
    let what = "<ssd:Connection>";
    let element = |key: &str| {
        el.attr(key)
            .map(str::trim)
            .filter(|s| !s.is_empty())
            .map(str::to_string)
    };
    let mut transformation = None;
    for child in &el.children {
        let t = if child.name == "LinearTransformation" {
            let twhat = "<ssc:LinearTransformation>";
            Transformation::Linear {
                factor: cx.real(child, "factor", twhat)?.unwrap_or(1.0),
                offset: cx.real(child, "offset", twhat)?.unwrap_or(0.0),
            }
        } else if child.name.ends_with("Transformation") {
            Transformation::Other(child.name.clone())
        } else {
            continue; // geometry, annotations
        };
        if transformation.is_some() {
            return Err(cx.error(child, "connection has two transformations"));
        }
        transformation = Some(t);
    }
    Ok(Connection {
        start_element: element("startElement"),
        start_connector: cx.required(el, "startConnector", what)?.to_string(),
        end_element: element("endElement"),
        end_connector: cx.required(el, "endConnector", what)?.to_string(),
        suppress_unit_conversion: cx
            .boolean(el, "suppressUnitConversion", what)?
            .unwrap_or(false),
        transformation,
        line: el.line,
    })
}

fn parse_units(cx: &Ctx, units: Option<&Element>) -> Result<Vec<SspUnit>> {
    let mut out = Vec::new();
    for el in units.into_iter().flat_map(|u| u.children_named("Unit")) {
        let name = cx.required(el, "name", "<ssc:Unit>")?.to_string();
        let what = format!("unit \"{name}\"");
        let base = el
            .child("BaseUnit")
            .ok_or_else(|| cx.error(el, format!("{what} has no <ssc:BaseUnit>")))?;
        out.push(SspUnit {
            base_unit: parse_base_unit(cx, base, &format!("{what} <ssc:BaseUnit>"))?,
            name,
        });
    }
    Ok(out)
}

/// An SSP opened from disk.
#[derive(Debug)]
pub struct SspPackage {
    pub structure: SystemStructure,
    /// absolute directory the SSD's relative references resolve against (for an archive: the
    /// private directory it was extracted to, removed when the package is dropped)
    pub root: PathBuf,
    /// set for a `.ssp` archive: its references must stay inside it (no absolute paths, no
    /// `..` out of it, no symbolic link leading out), so an archive reaches no other file
    confined: bool,
    _temp: Option<tempfile::TempDir>,
}

impl SspPackage {
    /// Opens a `.ssp` archive (extracted to a private temporary directory), a bare `.ssd` file
    /// (by its extension), or a directory containing `SystemStructure.ssd`. External `.ssv`
    /// parameter bindings are loaded into their `values`, and every component's source is
    /// checked to exist (see [`SspPackage::source_path`]).
    pub fn open(path: &Path) -> Result<SspPackage> {
        let meta = fs::metadata(path).map_err(|e| Error::io(path, e))?;
        // `label` joins a path inside the package to what errors call it
        let (ssd_path, root, temp, label_base) = if meta.is_dir() {
            let ssd = path.join(SYSTEM_STRUCTURE);
            if !ssd.is_file() {
                return Err(Error::invalid(format!(
                    "{} has no {SYSTEM_STRUCTURE} (a directory SSP needs it at the top level)",
                    path.display()
                )));
            }
            (ssd, path.to_path_buf(), None, path.to_path_buf())
        } else if path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("ssd"))
        {
            let dir = match path.parent() {
                Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
                _ => PathBuf::from("."),
            };
            (path.to_path_buf(), dir.clone(), None, dir)
        } else {
            let temp = tempfile::Builder::new()
                .prefix("cosim-ssp-")
                .tempdir()
                .map_err(|e| Error::io(std::env::temp_dir(), e))?;
            crate::archive::extract_zip(
                path,
                &path.display().to_string(),
                temp.path(),
                "an SSP archive",
            )?;
            let ssd = temp.path().join(SYSTEM_STRUCTURE);
            if !ssd.is_file() {
                return Err(Error::invalid(format!(
                    "{} has no {SYSTEM_STRUCTURE} (an SSP archive needs it at the top level)",
                    path.display()
                )));
            }
            (
                ssd,
                temp.path().to_path_buf(),
                Some(temp),
                path.to_path_buf(),
            )
        };
        let root = root.canonicalize().map_err(|e| Error::io(&root, e))?;
        let confined = temp.is_some();
        let label = |p: &Path| -> String {
            match p.strip_prefix(&root) {
                Ok(rel) => label_base.join(rel).display().to_string(),
                Err(_) => p.display().to_string(),
            }
        };
        let ssd_path = root.join(ssd_path.file_name().expect("a file name"));
        let mut structure = parse_ssd(&read_text(&ssd_path)?, &label(&ssd_path))?;

        let ssd_label = label(&ssd_path);
        let system = &mut structure.system;
        let bindings = system.parameter_bindings.iter_mut().chain(
            system
                .components
                .iter_mut()
                .flat_map(|c| c.parameter_bindings.iter_mut()),
        );
        for binding in bindings {
            let (Some(source), None) = (&binding.source, &binding.values) else {
                continue;
            };
            let file = resolve_reference(&root, source, confined).map_err(|why| {
                Error::invalid(format!(
                    "{ssd_label}:{}: parameter binding source \"{source}\": {why}",
                    binding.line
                ))
            })?;
            if !file.is_file() {
                return Err(Error::invalid(format!(
                    "{ssd_label}:{}: parameter binding source \"{source}\" not found (looked for {})",
                    binding.line,
                    file.display()
                )));
            }
            binding.values = Some(parse_ssv(&read_text(&file)?, &label(&file))?);
        }

        let package = SspPackage {
            structure,
            root,
            confined,
            _temp: temp,
        };
        for component in &package.structure.system.components {
            package.source_path(component)?;
        }
        Ok(package)
    }

    /// The absolute path of a component's source: a reference relative to [`SspPackage::root`]
    /// (`resources/X.fmu`, `./resources/X.fmu`, percent-encoded or not), an absolute path, or a
    /// `file:` URI. Errors when it names another scheme or no existing file.
    pub fn source_path(&self, component: &Component) -> Result<PathBuf> {
        let source = &component.source;
        let path = resolve_reference(&self.root, source, self.confined).map_err(|why| {
            Error::invalid(format!(
                "component \"{}\" (line {}): source \"{source}\": {why}",
                component.name, component.line
            ))
        })?;
        if !path.is_file() {
            return Err(Error::invalid(format!(
                "component \"{}\" (line {}): source \"{source}\" not found (looked for {})",
                component.name,
                component.line,
                path.display()
            )));
        }
        Ok(path)
    }
}

fn read_text(path: &Path) -> Result<String> {
    let bytes = fs::read(path).map_err(|e| Error::io(path, e))?;
    String::from_utf8(bytes).map_err(|_| {
        Error::io(
            path,
            io::Error::new(io::ErrorKind::InvalidData, "not UTF-8 text"),
        )
    })
}

/// Decodes `%XX` escapes; `None` when an escape is malformed or the result is not UTF-8.
fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = s.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// A URI scheme (`http:`, `file:`), not a Windows drive letter.
fn scheme(reference: &str) -> Option<&str> {
    let colon = reference.find(':')?;
    let scheme = &reference[..colon];
    let valid = scheme.len() > 1
        && scheme.starts_with(|c: char| c.is_ascii_alphabetic())
        && scheme
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '+' | '-' | '.'));
    valid.then_some(scheme)
}

/// Resolves a URI reference of the SSD against `root`; the error says why it cannot be a file.
/// With `confined` (an archive) the file must lie inside `root` (see [`confine`]).
fn resolve_reference(
    root: &Path,
    reference: &str,
    confined: bool,
) -> std::result::Result<PathBuf, String> {
    let path = resolve_unconfined(root, reference)?;
    if confined {
        confine(root, &path)?;
    }
    Ok(path)
}

/// Refuses a path that leaves the archive extracted at `root` (canonical): lexically, by
/// `..` past the top, or, once it exists, by a symbolic link.
fn confine(root: &Path, path: &Path) -> std::result::Result<(), String> {
    let outside = || {
        Err(
            "it points outside the SSP archive; an archive's references must stay inside it"
                .to_string(),
        )
    };
    let Ok(relative) = path.strip_prefix(root) else {
        return outside();
    };
    let mut depth = 0usize;
    for part in relative.components() {
        match part {
            std::path::Component::Normal(_) => depth += 1,
            std::path::Component::ParentDir if depth == 0 => return outside(),
            std::path::Component::ParentDir => depth -= 1,
            _ => {}
        }
    }
    match path.canonicalize() {
        Ok(real) if !real.starts_with(root) => outside(),
        _ => Ok(()),
    }
}

fn resolve_unconfined(root: &Path, reference: &str) -> std::result::Result<PathBuf, String> {
    let reference = reference.trim();
    if reference.is_empty() {
        return Err("empty reference".into());
    }
    let (path, encoded) = match scheme(reference) {
        Some(s) if s.eq_ignore_ascii_case("file") => {
            let rest = &reference[s.len() + 1..];
            let path = match rest.strip_prefix("//") {
                Some(after) => {
                    let slash = after.find('/').unwrap_or(after.len());
                    let host = &after[..slash];
                    if !host.is_empty() && !host.eq_ignore_ascii_case("localhost") {
                        return Err(format!(
                            "file URI on host \"{host}\" (only local files are supported)"
                        ));
                    }
                    &after[slash..]
                }
                None => rest,
            };
            // file:///C:/x on Windows
            #[cfg(windows)]
            let path = match path.as_bytes() {
                [b'/', d, b':', ..] if d.is_ascii_alphabetic() => &path[1..],
                _ => path,
            };
            let decoded = percent_decode(path)
                .ok_or_else(|| format!("bad percent-encoding in \"{path}\""))?;
            (root.join(decoded), None)
        }
        Some(s) => {
            return Err(format!(
            "the scheme \"{s}:\" is not supported (use a path relative to the SSD or a file: URI)"
        ))
        }
        None => (root.join(reference), percent_decode(reference)),
    };
    // A relative reference is a URI too: fall back to its percent-decoded form.
    if !path.exists() {
        if let Some(decoded) = encoded.filter(|d| d != reference) {
            let alt = root.join(decoded);
            if alt.exists() {
                return Ok(normalize(&alt));
            }
        }
    }
    Ok(normalize(&path))
}

/// Drops `.` components (keeps `..`: the path may go through symbolic links).
fn normalize(path: &Path) -> PathBuf {
    path.components()
        .filter(|c| !matches!(c, std::path::Component::CurDir))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    const SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    version="1.0" name="QuarterCarTest">
  <ssd:System name="Root" description="top">
    <ssd:Connectors>
      <ssd:Connector name="road" kind="input"><ssc:Real unit="mm"/></ssd:Connector>
      <ssd:Connector name="acc" kind="output"><ssc:Real/></ssd:Connector>
      <ssd:Connector name="n" kind="parameter"><ssc:Integer/></ssd:Connector>
      <ssd:Connector name="b" kind="calculatedParameter"><ssc:Boolean/></ssd:Connector>
      <ssd:Connector name="s" kind="inout"><ssc:String/></ssd:Connector>
      <ssd:Connector name="e" kind="local"><ssc:Enumeration name="Mode"/></ssd:Connector>
      <ssd:Connector name="bin" kind="input"><ssc:Binary mime-type="application/octet-stream"/></ssd:Connector>
      <ssd:Connector name="untyped" kind="output">
        <ssd:ConnectorGeometry x="0" y="0.5"/>
      </ssd:Connector>
    </ssd:Connectors>
    <ssd:ParameterBindings>
      <ssd:ParameterBinding source="system.ssv"/>
    </ssd:ParameterBindings>
    <ssd:Elements>
      <ssd:Component name="car" source="resources/QuarterCar.fmu" type="application/x-fmu-sharedlibrary" implementation="CoSimulation">
        <ssd:Connectors>
          <ssd:Connector name="zr" kind="input"><ssc:Real unit="m"/></ssd:Connector>
          <ssd:Connector name="acc_s" kind="output"><ssc:Real unit="m/s2"/></ssd:Connector>
          <ssd:Connector name="ms" kind="parameter"/>
        </ssd:Connectors>
        <ssd:ElementGeometry x1="0" y1="0" x2="1" y2="1"/>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding type="application/x-ssp-parameter-set" prefix="car.">
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="inline">
                <ssv:Parameters>
                  <ssv:Parameter name="car.ms"><ssv:Real value="250.5" unit="kg"/></ssv:Parameter>
                  <ssv:Parameter name="car.n"><ssv:Integer value="-12345678901"/></ssv:Parameter>
                  <ssv:Parameter name="car.on"><ssv:Boolean value="true"/></ssv:Parameter>
                  <ssv:Parameter name="car.off"><ssv:Boolean value="0"/></ssv:Parameter>
                  <ssv:Parameter name="car.label"><ssv:String value="a &amp; b"/></ssv:Parameter>
                  <ssv:Parameter name="car.mode"><ssv:Enumeration value="Drive"/>
                    <ssc:Annotations><ssc:Annotation type="x"><foo/></ssc:Annotation></ssc:Annotations>
                  </ssv:Parameter>
                </ssv:Parameters>
                <ssv:Units>
                  <ssc:Unit name="kg"><ssc:BaseUnit kg="1"/></ssc:Unit>
                </ssv:Units>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
          <ssd:ParameterBinding source="./params/car.ssv"/>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="road" source="resources/Road.fmu"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="road" startConnector="z" endElement="car" endConnector="zr">
        <ssc:LinearTransformation factor="0.001"/>
      </ssd:Connection>
      <ssd:Connection startElement="car" startConnector="acc_s" endConnector="acc" suppressUnitConversion="true">
        <ssc:LinearTransformation offset="-9.81"/>
        <ssd:ConnectionGeometry pointsX="0 1" pointsY="0 1"/>
      </ssd:Connection>
      <ssd:Connection startConnector="road" endElement="road" endConnector="offset">
        <ssc:LinearTransformation factor="2" offset="1e-3"/>
      </ssd:Connection>
      <ssd:Connection startElement="road" startConnector="mode" endElement="car" endConnector="mode">
        <ssc:EnumerationMappingTransformation><ssc:MapEntry source="A" target="B"/></ssc:EnumerationMappingTransformation>
      </ssd:Connection>
      <ssd:Connection startElement="" startConnector="n" endElement="car" endConnector="n"/>
    </ssd:Connections>
    <ssd:SystemGeometry x1="0" y1="0" x2="10" y2="10"/>
  </ssd:System>
  <ssd:Enumerations>
    <ssc:Enumeration name="Mode"><ssc:Item name="Drive" value="1"/></ssc:Enumeration>
  </ssd:Enumerations>
  <ssd:Units>
    <ssc:Unit name="m/s2"><ssc:BaseUnit m="1" s="-2"/></ssc:Unit>
    <ssc:Unit name="mm"><ssc:BaseUnit m="1" factor="0.001"/></ssc:Unit>
    <ssc:Unit name="degC"><ssc:BaseUnit K="1" offset="273.15"/></ssc:Unit>
  </ssd:Units>
  <ssd:DefaultExperiment startTime="0.5" stopTime="3">
    <ssc:Annotations/>
  </ssd:DefaultExperiment>
  <ssc:Annotations>
    <ssc:Annotation type="com.example"><Whatever/></ssc:Annotation>
  </ssc:Annotations>
</ssd:SystemStructureDescription>
"#;

    const CAR_SSV: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="car">
  <ssv:Parameters>
    <ssv:Parameter name="ks"><ssv:Real value="20000"/></ssv:Parameter>
    <ssv:Parameter name="cs"><ssv:Real value="1.5" unit="kN.s/m"/></ssv:Parameter>
  </ssv:Parameters>
  <ssv:Units>
    <ssc:Unit xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" name="kN.s/m"><ssc:BaseUnit kg="1" s="-1" factor="1000"/></ssc:Unit>
  </ssv:Units>
</ssv:ParameterSet>
"#;

    const SYSTEM_SSV: &str = r#"<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="sys">
  <ssv:Parameters><ssv:Parameter name="car.kt"><ssv:Real value="1e5"/></ssv:Parameter></ssv:Parameters>
</ssv:ParameterSet>"#;

    fn parse_err(result: Result<impl std::fmt::Debug>) -> (String, usize, usize, String) {
        match result {
            Err(Error::Parse {
                file,
                line,
                column,
                message,
            }) => (file, line, column, message),
            other => panic!("expected a parse error, got {other:?}"),
        }
    }

    fn invalid(result: Result<impl std::fmt::Debug>) -> String {
        match result {
            Err(Error::Invalid(message)) => message,
            other => panic!("expected Error::Invalid, got {other:?}"),
        }
    }

    /// An SSD whose DefaultExperiment carries `annotations`.
    fn with_experiment(annotations: &str) -> String {
        format!(
            r#"<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="r">
  <ssd:System name="r"/>
  <ssd:DefaultExperiment stopTime="2">{annotations}</ssd:DefaultExperiment>
</ssd:SystemStructureDescription>"#
        )
    }

    #[test]
    fn results_annotation_sets_the_default_recording() {
        let ours = r#"<ssd:Annotations>
      <ssc:Annotation type="com.example"><Results outputInterval="9"/></ssc:Annotation>
      <ssc:Annotation type="org.vdcosim.results">
        <Results outputInterval="0.01">
          <Record variables="car.Brake.*"/>
          <Record variables=" car.Car.v "/>
        </Results>
      </ssc:Annotation>
    </ssd:Annotations>"#;
        let s = parse_ssd(&with_experiment(ours), "r.ssd").unwrap();
        assert_eq!(
            s.results,
            ResultSettings {
                output_interval: Some(0.01),
                record: vec!["car.Brake.*".into(), "car.Car.v".into()],
            }
        );
        assert_eq!(s.default_experiment.stop_time, Some(2.0));
        // none (only another tool's annotation): the defaults
        let other = r#"<ssc:Annotations><ssc:Annotation type="com.example"><Results outputInterval="9"/></ssc:Annotation></ssc:Annotations>"#;
        let s = parse_ssd(&with_experiment(other), "r.ssd").unwrap();
        assert_eq!(s.results, ResultSettings::default());
        // only an interval
        let interval = r#"<ssc:Annotations><ssc:Annotation type="org.vdcosim.results"><Results outputInterval="0.5"/></ssc:Annotation></ssc:Annotations>"#;
        let s = parse_ssd(&with_experiment(interval), "r.ssd").unwrap();
        assert_eq!(s.results.output_interval, Some(0.5));
        assert!(s.results.record.is_empty());
    }

    #[test]
    fn bad_results_annotations_are_named() {
        let case = |inner: &str| {
            let a = format!(
                r#"<ssc:Annotations><ssc:Annotation type="org.vdcosim.results">{inner}</ssc:Annotation></ssc:Annotations>"#
            );
            parse_err(parse_ssd(&with_experiment(&a), "r.ssd")).3
        };
        assert!(case("<Other/>").contains("has no <Results>"));
        for dt in ["0", "-1", "INF", "NaN"] {
            let m = case(&format!(r#"<Results outputInterval="{dt}"/>"#));
            assert!(m.contains("must be a finite number > 0"), "{m}");
        }
        let m = case(r#"<Results outputInterval="x"/>"#);
        assert!(m.contains("is not a number"), "{m}");
        let m = case(r#"<Results><Record/></Results>"#);
        assert!(
            m.contains("missing the required attribute \"variables\""),
            "{m}"
        );
        let m = case(r#"<Results><Record variables=" "/></Results>"#);
        assert!(m.contains("names nothing"), "{m}");
    }

    #[test]
    fn parses_every_element() {
        let s = parse_ssd(SSD, "test.ssd").unwrap();
        assert_eq!(s.name, "QuarterCarTest");
        assert_eq!(s.version, "1.0");
        assert_eq!(s.default_experiment.start_time, Some(0.5));
        assert_eq!(s.default_experiment.stop_time, Some(3.0));
        assert_eq!(s.default_experiment.step_size, None);
        assert_eq!(s.default_experiment.tolerance, None);

        assert_eq!(s.units.len(), 3);
        assert_eq!(s.units[0].name, "m/s2");
        assert_eq!(s.units[0].base_unit.exponents, [0, 1, -2, 0, 0, 0, 0, 0]);
        let mm = &s.unit("mm").unwrap().base_unit;
        assert_eq!((mm.factor, mm.offset), (0.001, 0.0));
        let degc = &s.unit("degC").unwrap().base_unit;
        assert_eq!(degc.exponents, [0, 0, 0, 0, 1, 0, 0, 0]);
        assert_eq!((degc.factor, degc.offset), (1.0, 273.15));

        let sys = &s.system;
        assert_eq!(sys.name, "Root");
        let kinds: Vec<(&str, ConnectorKind, Option<ConnectorType>)> = sys
            .connectors
            .iter()
            .map(|c| (c.name.as_str(), c.kind, c.ty.clone()))
            .collect();
        use ConnectorKind as K;
        assert_eq!(
            kinds,
            [
                (
                    "road",
                    K::Input,
                    Some(ConnectorType::Real {
                        unit: Some("mm".into())
                    })
                ),
                ("acc", K::Output, Some(ConnectorType::Real { unit: None })),
                ("n", K::Parameter, Some(ConnectorType::Integer)),
                ("b", K::CalculatedParameter, Some(ConnectorType::Boolean)),
                ("s", K::Inout, Some(ConnectorType::String)),
                (
                    "e",
                    K::Local,
                    Some(ConnectorType::Enumeration {
                        name: Some("Mode".into())
                    })
                ),
                ("bin", K::Input, Some(ConnectorType::Binary)),
                ("untyped", K::Output, None),
            ]
        );
        assert_eq!(sys.connectors[0].line, 8);
        assert_eq!(sys.connector("acc").unwrap().line, 9);

        assert_eq!(sys.parameter_bindings.len(), 1);
        assert_eq!(
            sys.parameter_bindings[0].source.as_deref(),
            Some("system.ssv")
        );
        assert!(sys.parameter_bindings[0].values.is_none());
        assert_eq!(sys.parameter_bindings[0].line, 20);

        assert_eq!(sys.components.len(), 2);
        let car = sys.component("car").unwrap();
        assert_eq!(car.source, "resources/QuarterCar.fmu");
        assert_eq!(
            car.component_type.as_deref(),
            Some("application/x-fmu-sharedlibrary")
        );
        assert_eq!(car.implementation.as_deref(), Some("CoSimulation"));
        assert_eq!(car.line, 23);
        assert_eq!(car.connectors.len(), 3);
        assert_eq!(car.connector("ms").unwrap().kind, K::Parameter);
        assert_eq!(car.connector("ms").unwrap().ty, None);
        assert_eq!(
            car.connector("acc_s").unwrap().ty,
            Some(ConnectorType::Real {
                unit: Some("m/s2".into())
            })
        );

        assert_eq!(car.parameter_bindings.len(), 2);
        let inline = &car.parameter_bindings[0];
        assert_eq!(inline.source, None);
        assert_eq!(inline.prefix.as_deref(), Some("car."));
        let set = inline.values.as_ref().unwrap();
        assert_eq!(set.name.as_deref(), Some("inline"));
        let values: Vec<(&str, &ParameterValue)> = set
            .parameters
            .iter()
            .map(|p| (p.name.as_str(), &p.value))
            .collect();
        assert_eq!(
            values,
            [
                (
                    "car.ms",
                    &ParameterValue::Real {
                        value: 250.5,
                        unit: Some("kg".into())
                    }
                ),
                ("car.n", &ParameterValue::Integer(-12345678901)),
                ("car.on", &ParameterValue::Boolean(true)),
                ("car.off", &ParameterValue::Boolean(false)),
                ("car.label", &ParameterValue::String("a & b".into())),
                ("car.mode", &ParameterValue::Enumeration("Drive".into())),
            ]
        );
        assert_eq!(set.parameters[0].line, 35);
        assert_eq!(set.units.len(), 1);
        assert_eq!(set.units[0].name, "kg");
        assert_eq!(set.units[0].base_unit.exponents, [1, 0, 0, 0, 0, 0, 0, 0]);
        let external = &car.parameter_bindings[1];
        assert_eq!(external.source.as_deref(), Some("./params/car.ssv"));
        assert_eq!(external.prefix, None);
        assert!(external.values.is_none());

        let road = sys.component("road").unwrap();
        assert_eq!(road.component_type, None);
        assert_eq!(road.implementation, None);
        assert!(road.connectors.is_empty() && road.parameter_bindings.is_empty());

        let c = &sys.connections;
        assert_eq!(c.len(), 5);
        assert_eq!(c[0].start_element.as_deref(), Some("road"));
        assert_eq!(c[0].start_connector, "z");
        assert_eq!(c[0].end_element.as_deref(), Some("car"));
        assert_eq!(c[0].end_connector, "zr");
        assert!(!c[0].suppress_unit_conversion);
        assert_eq!(
            c[0].transformation,
            Some(Transformation::Linear {
                factor: 0.001,
                offset: 0.0
            })
        );
        assert_eq!(c[0].line, 56);
        assert_eq!(c[1].end_element, None);
        assert!(c[1].suppress_unit_conversion);
        assert_eq!(
            c[1].transformation,
            Some(Transformation::Linear {
                factor: 1.0,
                offset: -9.81
            })
        );
        assert_eq!(c[2].start_element, None);
        assert_eq!(
            c[2].transformation,
            Some(Transformation::Linear {
                factor: 2.0,
                offset: 1e-3
            })
        );
        assert_eq!(
            c[3].transformation,
            Some(Transformation::Other(
                "EnumerationMappingTransformation".into()
            ))
        );
        assert_eq!(c[4].start_element, None, "startElement=\"\" is the system");
        assert_eq!(c[4].transformation, None);
    }

    #[test]
    fn any_prefix_or_none() {
        let xml = r#"<SystemStructureDescription xmlns="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:c="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="plain">
  <System name="S">
    <Elements><Component name="a" source="a.fmu"><Connectors><Connector name="y" kind="output"><c:Real unit="m"/></Connector></Connectors></Component></Elements>
    <Connections><Connection startElement="a" startConnector="y" endConnector="out"><c:LinearTransformation/></Connection></Connections>
  </System>
</SystemStructureDescription>"#;
        let s = parse_ssd(xml, "plain.ssd").unwrap();
        assert_eq!(
            s.system.components[0].connectors[0].ty,
            Some(ConnectorType::Real {
                unit: Some("m".into())
            })
        );
        assert_eq!(
            s.system.connections[0].transformation,
            Some(Transformation::Linear {
                factor: 1.0,
                offset: 0.0
            })
        );
        assert_eq!(s.default_experiment.start_time, None);
        assert!(s.units.is_empty());
    }

    #[test]
    fn parses_ssv_files() {
        let set = parse_ssv(CAR_SSV, "car.ssv").unwrap();
        assert_eq!(set.name.as_deref(), Some("car"));
        assert_eq!(set.parameters.len(), 2);
        assert_eq!(
            set.parameters[0].value,
            ParameterValue::Real {
                value: 20000.0,
                unit: None
            }
        );
        assert_eq!(set.parameters[1].line, 5);
        assert_eq!(set.units[0].base_unit.factor, 1000.0);

        let (file, line, column, message) =
            parse_err(parse_ssv("<ssv:ParameterSet>\n  <ssv:Parameters>\n    <ssv:Parameter name=\"x\"><ssv:Real/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>", "p.ssv"));
        assert_eq!((file.as_str(), line, column), ("p.ssv", 3, 29));
        assert_eq!(
            message,
            "parameter \"x\" <ssv:Real> is missing the required attribute \"value\""
        );
        let (_, line, column, message) = parse_err(parse_ssv(
            "<ssv:ParameterSet>\n<ssv:Parameters>\n<ssv:Parameter name=\"x\"/>\n</ssv:Parameters></ssv:ParameterSet>",
            "p.ssv",
        ));
        assert_eq!((line, column), (3, 1));
        assert!(
            message.contains("parameter \"x\" has no value"),
            "{message}"
        );
        let (_, _, _, message) = parse_err(parse_ssv(
            "<ssv:ParameterSet><ssv:Parameters><ssv:Parameter name=\"x\"><ssv:Integer value=\"1.5\"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>",
            "p.ssv",
        ));
        assert_eq!(
            message,
            "parameter \"x\" <ssv:Integer>: value=\"1.5\" is not an integer"
        );
        let (_, _, _, message) = parse_err(parse_ssv(
            "<ssv:ParameterSet><ssv:Parameters><ssv:Parameter name=\"x\"><ssv:Real value=\"1\"/></ssv:Parameter><ssv:Parameter name=\"x\"><ssv:Real value=\"2\"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>",
            "p.ssv",
        ));
        assert!(message.contains("given twice"), "{message}");
        let message = invalid(parse_ssv(
            "<ssv:ParameterSet>\n<ssv:Parameters><ssv:Parameter name=\"x\"><ssv:Binary value=\"00\"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>",
            "p.ssv",
        ));
        assert_eq!(
            message,
            "p.ssv:2: parameter \"x\": binary parameter values are not supported"
        );
        let (_, _, _, message) = parse_err(parse_ssv(SSD, "x.ssv"));
        assert!(message.contains("expected <ssv:ParameterSet>"), "{message}");
    }

    #[test]
    fn ssd_errors_name_file_line_and_column() {
        // malformed XML
        let broken = SSD.replace(
            "</ssd:Connectors>\n    <ssd:ParameterBindings>",
            "</ssd:Connector>\n    <ssd:ParameterBindings>",
        );
        let (file, line, column, message) = parse_err(parse_ssd(&broken, "sys.ssd"));
        assert_eq!((file.as_str(), line, column), ("sys.ssd", 18, 5));
        assert!(message.contains("</ssd:Connectors>"), "{message}");
        let (_, line, column, _) = parse_err(parse_ssd("<ssd:SystemStructureDescription version=\"1.0\" name=\"x\">\n  <ssd:System name=\"s\" name=\"t\"/>\n</ssd:SystemStructureDescription>", "d.ssd"));
        assert_eq!((line, column), (2, 24));

        // missing and bad attributes
        let doc = |body: &str| {
            format!("<ssd:SystemStructureDescription version=\"1.0\" name=\"x\">\n<ssd:System name=\"S\">\n{body}\n</ssd:System></ssd:SystemStructureDescription>")
        };
        let (_, line, column, message) = parse_err(parse_ssd(
            &doc("<ssd:Elements>\n  <ssd:Component name=\"c\"/></ssd:Elements>"),
            "d.ssd",
        ));
        assert_eq!((line, column), (4, 3));
        assert_eq!(
            message,
            "component \"c\" is missing the required attribute \"source\""
        );
        let (_, line, _, message) = parse_err(parse_ssd(
            &doc("<ssd:Connectors><ssd:Connector name=\"u\"/></ssd:Connectors>"),
            "d.ssd",
        ));
        assert_eq!(line, 3);
        assert_eq!(
            message,
            "connector \"u\" is missing the required attribute \"kind\""
        );
        let (_, _, _, message) = parse_err(parse_ssd(
            &doc("<ssd:Connectors><ssd:Connector name=\"u\" kind=\"in\"/></ssd:Connectors>"),
            "d.ssd",
        ));
        assert!(
            message.starts_with("connector \"u\": kind=\"in\" is not one of input"),
            "{message}"
        );
        let (_, _, _, message) = parse_err(parse_ssd(&doc("<ssd:Connections><ssd:Connection startElement=\"a\" startConnector=\"y\" endElement=\"b\"/></ssd:Connections>"), "d.ssd"));
        assert_eq!(
            message,
            "<ssd:Connection> is missing the required attribute \"endConnector\""
        );
        let (_, _, _, message) = parse_err(parse_ssd(&doc("<ssd:Connections><ssd:Connection startConnector=\"y\" endConnector=\"z\" suppressUnitConversion=\"yes\"/></ssd:Connections>"), "d.ssd"));
        assert!(
            message.contains("suppressUnitConversion=\"yes\" is not a boolean"),
            "{message}"
        );
        let (_, _, _, message) = parse_err(parse_ssd(&doc("<ssd:Connections><ssd:Connection startConnector=\"y\" endConnector=\"z\"><ssc:LinearTransformation factor=\"x\"/></ssd:Connection></ssd:Connections>"), "d.ssd"));
        assert_eq!(
            message,
            "<ssc:LinearTransformation>: factor=\"x\" is not a number"
        );
        let (_, _, _, message) = parse_err(parse_ssd(&doc("<ssd:Elements><ssd:Component name=\"c\" source=\"c.fmu\"/><ssd:Component name=\"c\" source=\"d.fmu\"/></ssd:Elements>"), "d.ssd"));
        assert!(message.contains("two elements named \"c\""), "{message}");
        let (_, line, _, message) = parse_err(parse_ssd(&doc("<ssd:ParameterBindings>\n<ssd:ParameterBinding prefix=\"x\"/></ssd:ParameterBindings>"), "d.ssd"));
        assert_eq!(line, 4);
        assert!(message.contains("neither a source"), "{message}");
        let (_, _, _, message) = parse_err(parse_ssd(&doc("<ssd:ParameterBindings><ssd:ParameterBinding source=\"a.ssv\"><ssd:ParameterValues><ssv:ParameterSet version=\"1.0\" name=\"p\"/></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>"), "d.ssd"));
        assert!(
            message.contains("both source=\"a.ssv\" and inline"),
            "{message}"
        );
        let (_, _, _, message) = parse_err(parse_ssd(
            "<ssd:SystemStructureDescription version=\"1.0\" name=\"x\"/>",
            "d.ssd",
        ));
        assert_eq!(message, "system structure \"x\" has no <ssd:System>");
        let (_, _, _, message) = parse_err(parse_ssd(
            "<ssd:SystemStructureDescription name=\"x\"/>",
            "d.ssd",
        ));
        assert!(message.contains("\"version\""), "{message}");
        let (_, _, _, message) = parse_err(parse_ssd("<ssd:SystemStructureDescription version=\"1.0\" name=\"x\"><ssd:System name=\"s\"/><ssd:Units><ssc:Unit name=\"m\"/></ssd:Units></ssd:SystemStructureDescription>", "d.ssd"));
        assert_eq!(message, "unit \"m\" has no <ssc:BaseUnit>");
        let (_, _, _, message) = parse_err(parse_ssd(CAR_SSV, "d.ssd"));
        assert!(
            message.contains("expected <ssd:SystemStructureDescription>"),
            "{message}"
        );

        // unsupported features
        let message = invalid(parse_ssd(&doc("<ssd:Elements>\n<ssd:Component name=\"c\" source=\"c.fmu\"/>\n  <ssd:System name=\"Inner\"/>\n</ssd:Elements>"), "d.ssd"));
        assert_eq!(message, "d.ssd:5: system \"S\" contains the system \"Inner\": nested systems are not supported (flatten it into the top-level ssd:System)");
        let message = invalid(parse_ssd(&doc("<ssd:Elements><ssd:SignalDictionaryReference name=\"sd\" dictionary=\"d\"/></ssd:Elements>"), "d.ssd"));
        assert!(
            message.contains("signal dictionaries are not supported"),
            "{message}"
        );
        let message = invalid(parse_ssd(&doc("<ssd:ParameterBindings><ssd:ParameterBinding source=\"a.ssv\"><ssd:ParameterMapping source=\"m.ssm\"/></ssd:ParameterBinding></ssd:ParameterBindings>"), "d.ssd"));
        assert!(
            message.starts_with("d.ssd:3: parameter mappings"),
            "{message}"
        );
        let message = invalid(parse_ssd(&doc("<ssd:ParameterBindings><ssd:ParameterBinding source=\"a.xml\" type=\"application/xml\"/></ssd:ParameterBindings>"), "d.ssd"));
        assert!(
            message.contains("type \"application/xml\" is not supported"),
            "{message}"
        );
        let message = invalid(parse_ssd(&doc("<ssd:ParameterBindings><ssd:ParameterBinding source=\"a.ssv\" sourceBase=\"component\"/></ssd:ParameterBindings>"), "d.ssd"));
        assert!(message.contains("sourceBase=\"component\""), "{message}");
    }

    /// Lays out an SSP directory: SystemStructure.ssd, the two .ssv files, two dummy FMUs.
    fn write_ssp_dir(dir: &Path) {
        fs::create_dir_all(dir.join("resources")).unwrap();
        fs::create_dir_all(dir.join("params")).unwrap();
        fs::write(dir.join(SYSTEM_STRUCTURE), SSD).unwrap();
        fs::write(dir.join("system.ssv"), SYSTEM_SSV).unwrap();
        fs::write(dir.join("params/car.ssv"), CAR_SSV).unwrap();
        fs::write(dir.join("resources/QuarterCar.fmu"), "not really an fmu").unwrap();
        fs::write(dir.join("resources/Road.fmu"), "nor this").unwrap();
    }

    fn check_loaded(package: &SspPackage) {
        assert!(package.root.is_absolute());
        let sys = &package.structure.system;
        let system_set = sys.parameter_bindings[0].values.as_ref().unwrap();
        assert_eq!(system_set.name.as_deref(), Some("sys"));
        assert_eq!(system_set.parameters[0].name, "car.kt");
        let car = sys.component("car").unwrap();
        assert_eq!(
            car.parameter_bindings[0]
                .values
                .as_ref()
                .unwrap()
                .name
                .as_deref(),
            Some("inline")
        );
        let external = car.parameter_bindings[1].values.as_ref().unwrap();
        assert_eq!(external.name.as_deref(), Some("car"));
        assert_eq!(
            external.parameters[1].value,
            ParameterValue::Real {
                value: 1.5,
                unit: Some("kN.s/m".into())
            }
        );
        let fmu = package.source_path(car).unwrap();
        assert_eq!(fmu, package.root.join("resources/QuarterCar.fmu"));
        assert_eq!(fs::read_to_string(&fmu).unwrap(), "not really an fmu");
    }

    #[test]
    fn opens_a_directory_and_a_bare_ssd() {
        let temp = tempfile::tempdir().unwrap();
        write_ssp_dir(temp.path());
        let package = SspPackage::open(temp.path()).unwrap();
        check_loaded(&package);
        assert_eq!(package.root, temp.path().canonicalize().unwrap());
        let package = SspPackage::open(&temp.path().join(SYSTEM_STRUCTURE)).unwrap();
        check_loaded(&package);

        // other spellings of a component source
        let mut car = package.structure.system.component("car").unwrap().clone();
        let expected = package.root.join("resources/QuarterCar.fmu");
        for source in [
            "./resources/QuarterCar.fmu".to_string(),
            "resources/./QuarterCar.fmu".to_string(),
            "res%6Furces/QuarterCar.fmu".to_string(),
            format!("file://{}", expected.display()),
            format!("file:{}", expected.display()),
            format!("file://localhost{}", expected.display()),
            "file:resources/QuarterCar.fmu".to_string(),
            expected.display().to_string(),
        ] {
            car.source = source.clone();
            assert_eq!(package.source_path(&car).unwrap(), expected, "{source}");
        }
        car.source = "http://example.com/QuarterCar.fmu".into();
        let message = invalid(package.source_path(&car));
        assert!(
            message.contains("the scheme \"http:\" is not supported"),
            "{message}"
        );
        car.source = "file://server/share/x.fmu".into();
        assert!(invalid(package.source_path(&car)).contains("host \"server\""));
        car.source = "resources/Missing.fmu".into();
        let message = invalid(package.source_path(&car));
        assert!(message.starts_with("component \"car\" (line 23): source \"resources/Missing.fmu\" not found (looked for /"), "{message}");

        // a missing FMU or .ssv is reported by open
        fs::remove_file(temp.path().join("resources/Road.fmu")).unwrap();
        let message = invalid(SspPackage::open(temp.path()));
        assert!(message.contains("component \"road\""), "{message}");
        fs::write(temp.path().join("resources/Road.fmu"), "").unwrap();
        fs::remove_file(temp.path().join("params/car.ssv")).unwrap();
        let message = invalid(SspPackage::open(temp.path()));
        assert!(
            message.contains(":50: parameter binding source \"./params/car.ssv\" not found"),
            "{message}"
        );
        // errors in an .ssv name that file
        fs::write(
            temp.path().join("params/car.ssv"),
            "<ssv:ParameterSet>\n<oops></ssv:ParameterSet>",
        )
        .unwrap();
        let (file, line, column, _) = parse_err(SspPackage::open(temp.path()));
        assert_eq!(
            file,
            temp.path().join("params/car.ssv").display().to_string()
        );
        assert_eq!((line, column), (2, 7));

        // a directory without SystemStructure.ssd
        let empty = tempfile::tempdir().unwrap();
        let message = invalid(SspPackage::open(empty.path()));
        assert!(
            message.ends_with(
                "has no SystemStructure.ssd (a directory SSP needs it at the top level)"
            ),
            "{message}"
        );
        // a path that does not exist
        assert!(matches!(
            SspPackage::open(&empty.path().join("nope.ssp")),
            Err(Error::Io { .. })
        ));
    }

    fn write_zip(path: &Path, entries: &[(&str, &[u8])]) {
        let mut zip = zip::ZipWriter::new(fs::File::create(path).unwrap());
        let options = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        for (name, data) in entries {
            if name.ends_with('/') {
                zip.add_directory(*name, options).unwrap();
            } else {
                zip.start_file(*name, options).unwrap();
                zip.write_all(data).unwrap();
            }
        }
        zip.finish().unwrap();
    }

    #[test]
    fn opens_an_ssp_archive() {
        let temp = tempfile::tempdir().unwrap();
        let ssp = temp.path().join("QuarterCar.ssp");
        write_zip(
            &ssp,
            &[
                (SYSTEM_STRUCTURE, SSD.as_bytes()),
                ("system.ssv", SYSTEM_SSV.as_bytes()),
                ("params/", b""),
                ("params/car.ssv", CAR_SSV.as_bytes()),
                ("resources/QuarterCar.fmu", b"not really an fmu"),
                ("resources/Road.fmu", b"nor this"),
            ],
        );
        let package = SspPackage::open(&ssp).unwrap();
        check_loaded(&package);
        let root = package.root.clone();
        assert!(
            !root.starts_with(temp.path()),
            "extracted to a private directory"
        );
        assert!(root.join("params/car.ssv").is_file());
        drop(package);
        assert!(
            !root.exists(),
            "the extracted files are removed with the package"
        );

        // errors inside the archive name archive/entry
        let bad = temp.path().join("Bad.ssp");
        write_zip(&bad, &[(SYSTEM_STRUCTURE, b"<ssd:SystemStructureDescription version=\"1.0\" name=\"x\">\n <ssd:System/></ssd:SystemStructureDescription>")]);
        let (file, line, column, message) = parse_err(SspPackage::open(&bad));
        assert_eq!(file, format!("{}/SystemStructure.ssd", bad.display()));
        assert_eq!((line, column), (2, 2));
        assert!(message.contains("\"name\""), "{message}");
    }

    #[test]
    fn refuses_bad_archives() {
        let temp = tempfile::tempdir().unwrap();
        let not_zip = temp.path().join("text.ssp");
        fs::write(
            &not_zip,
            "just some text, long enough to look like something\n".repeat(20),
        )
        .unwrap();
        assert_eq!(
            invalid(SspPackage::open(&not_zip)),
            format!(
                "{} is not an SSP archive (not a zip file)",
                not_zip.display()
            )
        );
        let empty_file = temp.path().join("empty.ssp");
        fs::write(&empty_file, "").unwrap();
        assert!(invalid(SspPackage::open(&empty_file))
            .ends_with("is not an SSP archive (not a zip file)"));

        let no_ssd = temp.path().join("NoSsd.ssp");
        write_zip(
            &no_ssd,
            &[("Other.ssd", SSD.as_bytes()), ("resources/", b"")],
        );
        assert_eq!(
            invalid(SspPackage::open(&no_ssd)),
            format!(
                "{} has no SystemStructure.ssd (an SSP archive needs it at the top level)",
                no_ssd.display()
            )
        );

        for evil in [
            "../evil.txt",
            "resources/../../evil.txt",
            "/tmp/evil-absolute.txt",
            "..\\evil.txt",
        ] {
            let slip = temp.path().join("inner/Slip.ssp");
            fs::create_dir_all(slip.parent().unwrap()).unwrap();
            write_zip(
                &slip,
                &[(SYSTEM_STRUCTURE, SSD.as_bytes()), (evil, b"gotcha")],
            );
            let message = invalid(SspPackage::open(&slip));
            assert_eq!(
                message,
                format!(
                    "{}: entry \"{evil}\" points outside the archive; refusing to extract it",
                    slip.display()
                )
            );
            assert!(!temp.path().join("evil.txt").exists());
            assert!(!temp.path().join("inner/evil.txt").exists());
        }
        assert!(!Path::new("/tmp/evil-absolute.txt").exists());
    }

    #[test]
    fn archive_references_stay_inside_the_archive() {
        let temp = tempfile::tempdir().unwrap();
        // a real file outside the archive that each reference below would reach
        let outside = temp.path().join("outside.fmu");
        fs::write(&outside, "outside").unwrap();
        let outside_ssv = temp.path().join("outside.ssv");
        fs::write(&outside_ssv, CAR_SSV).unwrap();
        let up = "../".repeat(40);
        let rel = |p: &Path| format!("{up}{}", p.display().to_string().trim_start_matches('/'));
        let cases = [
            ("resources/QuarterCar.fmu", outside.display().to_string()),
            (
                "resources/QuarterCar.fmu",
                format!("file://{}", outside.display()),
            ),
            ("resources/QuarterCar.fmu", rel(&outside)),
            (
                "resources/QuarterCar.fmu",
                "resources/../../QuarterCar.fmu".into(),
            ),
            ("./params/car.ssv", outside_ssv.display().to_string()),
            ("./params/car.ssv", rel(&outside_ssv)),
        ];
        for (reference, evil) in cases {
            let ssd = SSD.replace(&format!("\"{reference}\""), &format!("\"{evil}\""));
            assert_ne!(ssd, SSD);
            let ssp = temp.path().join("Reach.ssp");
            write_zip(
                &ssp,
                &[
                    (SYSTEM_STRUCTURE, ssd.as_bytes()),
                    ("system.ssv", SYSTEM_SSV.as_bytes()),
                    ("params/car.ssv", CAR_SSV.as_bytes()),
                    ("resources/QuarterCar.fmu", b"fmu"),
                    ("resources/Road.fmu", b"fmu"),
                ],
            );
            let message = invalid(SspPackage::open(&ssp));
            assert!(
                message.contains(&format!(
                    "source \"{evil}\": it points outside the SSP archive"
                )),
                "{message}"
            );
            // the same SSD as a directory is the user's own tree: outside files may be named
            let dir = temp.path().join("dir");
            let _ = fs::remove_dir_all(&dir);
            fs::create_dir_all(dir.join("params")).unwrap();
            fs::create_dir_all(dir.join("resources")).unwrap();
            fs::write(dir.join(SYSTEM_STRUCTURE), &ssd).unwrap();
            fs::write(dir.join("system.ssv"), SYSTEM_SSV).unwrap();
            fs::write(dir.join("params/car.ssv"), CAR_SSV).unwrap();
            fs::write(dir.join("resources/Road.fmu"), "fmu").unwrap();
            fs::write(dir.join("resources/QuarterCar.fmu"), "fmu").unwrap();
            if !evil.starts_with("resources/..") {
                SspPackage::open(&dir).unwrap();
            }
        }
    }
}
