//! SSP 1.0: system structure descriptions (`.ssd`), parameter values (`.ssv`) and packages
//! (`.ssp`, with their variants); and the Open Simulation Platform's `OspSystemStructure.xml`
//! ([`parse_osp`]), read into the same [`SystemStructure`].
//!
//! [`parse_ssd`] and [`parse_ssv`] read the XML; elements are matched on their local names, so any
//! namespace prefix (or none) works. [`SspPackage::open`] opens a `.ssp` archive, a bare `.ssd`
//! file or a directory holding `SystemStructure.ssd`, loads the external `.ssv` files of the
//! parameter bindings and checks that every component's source exists.
//!
//! Systems nest (`ssd:System` in `ssd:Elements`, and components that are `.ssp` packages);
//! parameter bindings carry their mappings (`.ssm`, [`parse_ssm`], or inline). The resolver
//! (`system/flatten.rs`) flattens the hierarchy.
//!
//! What the master does not support is refused with [`Error::Invalid`] naming the file and line:
//! signal dictionaries, binary parameter values, parameter bindings of another type or with
//! `sourceBase="component"`.

mod load;
mod osp;
mod package;
mod ssd;
mod ssm;
mod ssv;
mod uri;

pub use osp::{
    parse_osp, parse_osp_model_description, SimulatorModel, VariableGroup, DEFAULT_BASE_STEP,
    NS_OSP, OSP_SYSTEM_STRUCTURE,
};
pub use package::{SspPackage, Variant};
pub use ssd::parse_ssd;
pub use ssm::parse_ssm;
pub use ssv::parse_ssv;

use crate::error::Error;
use crate::fmi::model_description::{BaseUnit, DefaultExperiment};
use crate::xml::Element;

/// The namespace of SSP 1.0 system structure descriptions (`ssd:`).
pub const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
/// The namespace of SSP 1.0 parameter values (`ssv:`).
pub const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
/// The namespace of SSP 1.0 parameter mappings (`ssm:`).
pub const NS_SSM: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterMapping";

/// Check the namespace of the root element of the SSP document `text` (`file` in messages):
/// another namespace than `expected` is refused (it is not this kind of SSP 1.0 document, as
/// schema validation would say); none at all (or an undeclared prefix) is read with a warning.
/// Malformed XML is left for the parser to report.
pub(crate) fn check_root_namespace(text: &str, file: &str, expected: &str) -> crate::Result<()> {
    use quick_xml::events::Event;
    use quick_xml::name::ResolveResult;
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut reader = quick_xml::NsReader::from_str(text);
    loop {
        match reader.read_resolved_event() {
            Ok((ns, Event::Start(e) | Event::Empty(e))) => {
                let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                return match ns {
                    ResolveResult::Bound(ns) if ns.as_ref() == expected.as_bytes() => Ok(()),
                    ResolveResult::Bound(ns) => Err(Error::invalid(format!(
                        "{file}: the root element <{name}> is in the namespace \"{}\", not SSP 1.0's \"{expected}\"",
                        String::from_utf8_lossy(ns.as_ref())
                    ))),
                    _ => {
                        log::warn!(
                            "{file}: the root element <{name}> has no namespace (SSP 1.0 puts it in \"{expected}\"); read anyway"
                        );
                        Ok(())
                    }
                };
            }
            Ok((_, Event::Eof)) | Err(_) => return Ok(()),
            Ok(_) => {}
        }
    }
}

/// The name of the system structure description in an SSP (archive or directory).
pub const SYSTEM_STRUCTURE: &str = "SystemStructure.ssd";

/// The only parameter binding type supported (SSP 1.0's default).
pub const PARAMETER_SET_TYPE: &str = "application/x-ssp-parameter-set";

/// The only parameter mapping type supported (SSP 1.0's default).
pub const PARAMETER_MAPPING_TYPE: &str = "application/x-ssp-parameter-mapping";

/// The component type of an FMU (SSP 1.0's default).
pub const FMU_TYPE: &str = "application/x-fmu-sharedlibrary";

/// The component type of an SSP inside an SSP: it runs as a nested system.
pub const SSP_TYPE: &str = "application/x-ssp-package";

/// `ssd:Connector@kind`, spelled as in the SSD.
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    strum::Display,
    strum::EnumString,
    strum::IntoStaticStr,
    strum::VariantNames,
)]
#[strum(serialize_all = "camelCase")]
pub enum ConnectorKind {
    Input,
    Output,
    Inout,
    Parameter,
    CalculatedParameter,
    Local,
}

impl ConnectorKind {
    /// The spelling in the SSD.
    pub fn as_str(self) -> &'static str {
        self.into()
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

impl ConnectorType {
    /// The type as the SSD spells it (`Real`, without the `ssc:` prefix).
    pub fn name(&self) -> &'static str {
        match self {
            ConnectorType::Real { .. } => "Real",
            ConnectorType::Integer => "Integer",
            ConnectorType::Boolean => "Boolean",
            ConnectorType::String => "String",
            ConnectorType::Enumeration { .. } => "Enumeration",
            ConnectorType::Binary => "Binary",
        }
    }
}

#[derive(Debug, Clone)]
pub struct Connector {
    pub name: String,
    pub kind: ConnectorKind,
    /// `None` when the connector has no type element (the type then comes from the FMU)
    pub ty: Option<ConnectorType>,
    pub line: usize,
}

/// The transformation of a connection or a parameter mapping entry.
#[derive(Debug, Clone, PartialEq)]
pub enum Transformation {
    /// `ssc:LinearTransformation`: end = factor * start + offset (defaults 1 and 0)
    Linear { factor: f64, offset: f64 },
    /// `ssc:BooleanMappingTransformation`: (source, target) pairs of its `ssc:MapEntry`s
    BooleanMapping(Vec<(bool, bool)>),
    /// `ssc:IntegerMappingTransformation`: (source, target) pairs
    IntegerMapping(Vec<(i64, i64)>),
    /// `ssc:EnumerationMappingTransformation`: (source, target) item names
    EnumerationMapping(Vec<(String, String)>),
    /// another `ssc:*Transformation`: its local element name, for the resolver to report as
    /// unsupported
    Other(String),
}

impl Transformation {
    /// The element name, as the SSD spells it without the prefix.
    pub fn element_name(&self) -> &str {
        match self {
            Transformation::Linear { .. } => "LinearTransformation",
            Transformation::BooleanMapping(_) => "BooleanMappingTransformation",
            Transformation::IntegerMapping(_) => "IntegerMappingTransformation",
            Transformation::EnumerationMapping(_) => "EnumerationMappingTransformation",
            Transformation::Other(name) => name,
        }
    }
}

/// An `ssm:MappingEntry`: the parameter `source` of the parameter set gives the value of
/// `target` (a name in the bound system or component), through the transformation.
#[derive(Debug, Clone)]
pub struct MappingEntry {
    pub source: String,
    pub target: String,
    pub suppress_unit_conversion: bool,
    pub transformation: Option<Transformation>,
    pub line: usize,
}

/// An `ssd:ParameterMapping`: an external `.ssm` or inline `ssm:ParameterMapping`.
#[derive(Debug, Clone)]
pub struct ParameterMapping {
    /// external `.ssm`, as written; `None` for an inline mapping
    pub source: Option<String>,
    /// the inline entries, or the external file's once loaded by [`SspPackage::open`]
    pub entries: Option<Vec<MappingEntry>>,
    /// the file the entries come from, for messages (the `.ssm`, or the SSD when inline)
    pub file: Option<String>,
    pub line: usize,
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

impl std::fmt::Display for ParameterValue {
    /// As a user writes it, with its type: `a Real 0.05 m`, `an Integer 3`, `a String "x"`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ParameterValue::Real { value, unit: None } => write!(f, "a Real {value}"),
            ParameterValue::Real {
                value,
                unit: Some(u),
            } => write!(f, "a Real {value} {u}"),
            ParameterValue::Integer(v) => write!(f, "an Integer {v}"),
            ParameterValue::Boolean(v) => write!(f, "a Boolean {v}"),
            ParameterValue::String(v) => write!(f, "a String \"{v}\""),
            ParameterValue::Enumeration(v) => write!(f, "an Enumeration {v}"),
        }
    }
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
    /// its `ssd:ParameterMapping`
    pub mapping: Option<ParameterMapping>,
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
    /// the component carries the [`ISOLATE_ANNOTATION`]
    pub isolate: bool,
    /// the component carries the [`MODEL_EXCHANGE_ANNOTATION`]
    pub model_exchange: bool,
    /// The component's own communication step (s), when the system gives one (an OSP
    /// `stepSize`, or the [`OSP_ANNOTATION`]'s `StepSizeHint`); None: the run's base step.
    pub step_size: Option<f64>,
    /// for a component of type [`SSP_TYPE`]: the SSP it names, opened by [`SspPackage::open`]
    pub package: Option<std::sync::Arc<SspPackage>>,
    pub line: usize,
}

/// The type of the `ssc:Annotation` on an `ssd:Component` that asks for the component's FMU
/// to run in a process of its own (see `fmi::isolated`), so that its crash or hang ends the
/// run with an error instead of taking the master down:
///
/// ```xml
/// <ssd:Component name="car" source="resources/QuarterCar.fmu">
///   <ssd:Annotations>
///     <ssc:Annotation type="org.vdcosim.isolate"/>
///   </ssd:Annotations>
/// </ssd:Component>
/// ```
///
/// It has no content; the caller says how to start the process (`cosim` does it itself).
pub const ISOLATE_ANNOTATION: &str = "org.vdcosim.isolate";

/// The type of the `ssc:Annotation` on an `ssd:Component` that asks for its FMU's Model
/// Exchange interface (integrated by the master, see `fmi::me`) when the FMU offers both, as
/// SSP's own `implementation="ModelExchange"` does:
///
/// ```xml
/// <ssd:Component name="car" source="resources/QuarterCar.fmu">
///   <ssd:Annotations>
///     <ssc:Annotation type="org.vdcosim.modelexchange"/>
///   </ssd:Annotations>
/// </ssd:Component>
/// ```
pub const MODEL_EXCHANGE_ANNOTATION: &str = "org.vdcosim.modelexchange";

/// The type of the Open Simulation Platform's `ssc:Annotation` (as libcosim reads it): on an
/// `ssd:Component`, `<osp:StepSizeHint value="0.01"/>` gives the component its own step
/// size ([`Component::step_size`]); on the `ssd:DefaultExperiment`,
/// `<osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.001"/></osp:Algorithm>` the base
/// step. The `osp` prefix stands for `http://opensimulationplatform.com/SSP/OSPAnnotations`.
pub const OSP_ANNOTATION: &str = "com.opensimulationplatform";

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
    /// the systems nested in this one (`ssd:System` in its `ssd:Elements`)
    pub systems: Vec<System>,
    pub connections: Vec<Connection>,
    pub parameter_bindings: Vec<ParameterBinding>,
    pub line: usize,
}

impl System {
    pub fn connector(&self, name: &str) -> Option<&Connector> {
        self.connectors.iter().find(|c| c.name == name)
    }

    /// Its components and those of the systems nested in it, depth first (not those inside
    /// nested SSP packages).
    pub fn all_components(&self) -> Box<dyn Iterator<Item = &Component> + '_> {
        Box::new(
            self.components
                .iter()
                .chain(self.systems.iter().flat_map(|s| s.all_components())),
        )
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
    /// the summary quantities a run reports ([`SUMMARY_ANNOTATION`])
    pub summary: Vec<crate::observer::Quantity>,
}

/// The type of the `ssc:Annotation` in `ssd:DefaultExperiment` naming the summary quantities
/// a run prints and writes to `<output>.summary.csv` (as CarMaker reports them):
///
/// ```xml
/// <ssc:Annotation type="org.vdcosim.summary">
///   <Summary>
///     <Quantity kind="stopping_distance" speed="car.Car.v" brake="driver.brake" level="0.01"
///               standstill="0.01"/>
///     <Quantity kind="mean_deceleration" speed="car.Car.v" brake="driver.brake"/>
///     <Quantity kind="max_ay" column="car.Car.ay"/>
///     <Quantity kind="max_lateral_deviation" column="driver.DM.LatErr"/>
///     <Quantity kind="lap_time" distance="car.Car.Distance" from="0" length="557.08"/>
///   </Summary>
/// </ssc:Annotation>
/// ```
///
/// `name` (optional) renames a quantity; when the results annotation names what to record,
/// the quantities' columns are added to its `record`. See [`crate::observer::QuantityKind`] for the definitions.
pub const SUMMARY_ANNOTATION: &str = "org.vdcosim.summary";

impl SystemStructure {
    pub fn unit(&self, name: &str) -> Option<&SspUnit> {
        self.units.iter().find(|u| u.name == name)
    }
}

/// An `Error::Invalid` naming file and line.
pub(super) fn unsupported(file: &str, el: &Element, message: impl std::fmt::Display) -> Error {
    Error::invalid(format!("{file}:{}: {message}", el.line))
}

#[cfg(test)]
mod tests;
