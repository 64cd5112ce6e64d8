//! FMI 2.0 `modelDescription.xml`: the variables, capabilities, units and model structure of an FMU.
//!
//! [`ModelDescription::parse`] reads any FMI 2.0 model description (Co-Simulation and/or Model
//! Exchange). Malformed XML and schema violations are reported as [`Error::Parse`] with the
//! 1-based line and column of the offending markup; an FMU of another FMI version is refused with
//! [`Error::Invalid`]. Elements the master does not need (vendor annotations, source files,
//! derivatives of the model structure, ...) are skipped.

use std::collections::HashMap;

use crate::error::{Error, Result};
use xml::{Ctx, Element};

/// An enum spelled by fixed strings in the XML: `as_str`, `from_xml` and `Display` from one
/// table of `Variant => "spelling"`.
macro_rules! xml_enum {
    ($(#[$meta:meta])* $vis:vis enum $name:ident { $($variant:ident => $text:literal),+ $(,)? }) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        $vis enum $name { $($variant),+ }

        impl $name {
            /// The spelling in the XML.
            pub fn as_str(self) -> &'static str {
                match self { $($name::$variant => $text),+ }
            }

            #[allow(dead_code)]
            pub(crate) fn from_xml(s: &str) -> Option<Self> {
                match s { $($text => Some($name::$variant),)+ _ => None }
            }
        }

        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.as_str())
            }
        }
    };
}
pub(crate) use xml_enum;

xml_enum! {
    /// `ScalarVariable@causality`.
    pub enum Causality {
        Parameter => "parameter",
        CalculatedParameter => "calculatedParameter",
        Input => "input",
        Output => "output",
        Local => "local",
        Independent => "independent",
    }
}

xml_enum! {
    /// `ScalarVariable@variability`.
    pub enum Variability {
        Constant => "constant",
        Fixed => "fixed",
        Tunable => "tunable",
        Discrete => "discrete",
        Continuous => "continuous",
    }
}

xml_enum! {
    /// `ScalarVariable@initial`.
    pub enum Initial {
        Exact => "exact",
        Approx => "approx",
        Calculated => "calculated",
    }
}

xml_enum! {
    /// The type element of a ScalarVariable.
    pub enum VarType {
        Real => "Real",
        Integer => "Integer",
        Boolean => "Boolean",
        String => "String",
        Enumeration => "Enumeration",
    }
}

/// A `start` attribute. Enumeration starts are `Integer`.
#[derive(Debug, Clone, PartialEq)]
pub enum StartValue {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

#[derive(Debug, Clone)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub description: Option<String>,
    /// default `Local`
    pub causality: Causality,
    /// default `Continuous`
    pub variability: Variability,
    /// as written (see [`ScalarVariable::effective_initial`])
    pub initial: Option<Initial>,
    pub ty: VarType,
    pub declared_type: Option<String>,
    /// the attribute, else the declared type's unit (Real only)
    pub unit: Option<String>,
    /// the attribute, else the declared type's (Real only)
    pub display_unit: Option<String>,
    pub start: Option<StartValue>,
    /// min/max/nominal: the attribute, else the declared type's (Integer and Enumeration bounds as f64)
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub nominal: Option<f64>,
    /// `Real@derivative`: 1-based index into the model variables (checked to be in range)
    pub derivative: Option<u32>,
    /// source line of the `<ScalarVariable>`
    pub line: usize,
    /// the items `(name, value)` of the declared enumeration type when `ty == Enumeration`, else empty
    pub enum_items: Vec<(String, i32)>,
}

impl ScalarVariable {
    /// The `initial` in force: the attribute, else FMI 2.0's default for the causality ×
    /// variability combination (FMI 2.0 section 2.2.7): `Exact` for the cases A (constant
    /// outputs and locals, fixed/tunable parameters), `Calculated` for B (fixed/tunable
    /// calculated parameters and locals) and C (discrete/continuous outputs and locals), `None`
    /// for inputs and the independent variable (D, E) and for combinations the standard forbids.
    pub fn effective_initial(&self) -> Option<Initial> {
        if self.initial.is_some() {
            return self.initial;
        }
        use Causality as C;
        use Variability as V;
        match (self.variability, self.causality) {
            (V::Constant, C::Output | C::Local) => Some(Initial::Exact),
            (V::Fixed | V::Tunable, C::Parameter) => Some(Initial::Exact),
            (V::Fixed | V::Tunable, C::CalculatedParameter | C::Local) => Some(Initial::Calculated),
            (V::Discrete | V::Continuous, C::Output | C::Local) => Some(Initial::Calculated),
            _ => None,
        }
    }
}

/// The `<CoSimulation>` element (missing boolean attributes are `false`).
#[derive(Debug, Clone, Default)]
pub struct CoSimulation {
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    pub can_run_asynchronuously: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
}

#[derive(Debug, Clone, Copy, Default)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

/// SI base-unit exponents and the affine conversion `value_SI = factor * value + offset`.
#[derive(Debug, Clone, PartialEq)]
pub struct BaseUnit {
    /// kg m s A K mol cd rad
    pub exponents: [i32; 8],
    pub factor: f64,
    pub offset: f64,
}

impl Default for BaseUnit {
    fn default() -> Self {
        BaseUnit {
            exponents: [0; 8],
            factor: 1.0,
            offset: 0.0,
        }
    }
}

/// The attribute names of [`BaseUnit::exponents`], in order.
pub const BASE_UNIT_EXPONENTS: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

#[derive(Debug, Clone)]
pub struct Unit {
    pub name: String,
    pub base_unit: Option<BaseUnit>,
    /// name, factor, offset
    pub display_units: Vec<(String, f64, f64)>,
}

#[derive(Debug, Clone)]
pub struct Unknown {
    /// 1-based into variables (checked to be in range)
    pub index: usize,
    /// 1-based indices (checked to be in range); `None` = attribute absent (depends on all knowns)
    pub dependencies: Option<Vec<usize>>,
}

#[derive(Debug, Clone)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    pub description: Option<String>,
    pub generation_tool: Option<String>,
    pub co_simulation: Option<CoSimulation>,
    /// the `<ModelExchange>` element's modelIdentifier
    pub model_exchange: Option<String>,
    pub default_experiment: DefaultExperiment,
    pub units: Vec<Unit>,
    pub variables: Vec<ScalarVariable>,
    pub outputs: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
    pub log_categories: Vec<String>,
}

/// A `<SimpleType>` of `<TypeDefinitions>`.
struct SimpleType {
    ty: VarType,
    unit: Option<String>,
    display_unit: Option<String>,
    min: Option<f64>,
    max: Option<f64>,
    nominal: Option<f64>,
    items: Vec<(String, i32)>,
}

impl ModelDescription {
    /// Parses a modelDescription.xml; `file` names the source in error messages
    /// (e.g. "QuarterCar.fmu/modelDescription.xml").
    pub fn parse(xml: &str, file: &str) -> Result<ModelDescription> {
        let root = xml::parse(xml, file)?;
        let cx = Ctx { file };
        if root.name != "fmiModelDescription" {
            return Err(cx.error(
                &root,
                format!(
                    "expected <fmiModelDescription> as the root element, found <{}>",
                    root.name
                ),
            ));
        }
        let what = "<fmiModelDescription>";
        let fmi_version = cx.required(&root, "fmiVersion", what)?.trim().to_string();
        if !fmi_version.starts_with("2.") {
            let model = match root.attr("modelName") {
                Some(name) => format!(" (model \"{name}\")"),
                None => String::new(),
            };
            return Err(Error::invalid(format!(
                "{file}{model} is an FMI {fmi_version} FMU; cosim runs FMI 2.0 Co-Simulation FMUs"
            )));
        }
        let model_name = cx.required(&root, "modelName", what)?.to_string();
        let guid = cx.required(&root, "guid", what)?.to_string();
        let description = root.attr("description").map(str::to_string);
        let generation_tool = root.attr("generationTool").map(str::to_string);

        let co_simulation = match root.child("CoSimulation") {
            Some(el) => Some(parse_co_simulation(&cx, el)?),
            None => None,
        };
        let model_exchange = match root.child("ModelExchange") {
            Some(el) => Some(model_identifier(&cx, el, "<ModelExchange>")?),
            None => None,
        };

        let mut units = Vec::new();
        for defs in root.children_named("UnitDefinitions") {
            for el in defs.children_named("Unit") {
                units.push(parse_unit(&cx, el)?);
            }
        }

        let mut types: HashMap<String, SimpleType> = HashMap::new();
        for defs in root.children_named("TypeDefinitions") {
            for el in defs.children_named("SimpleType") {
                let name = cx.required(el, "name", "<SimpleType>")?.to_string();
                if types.contains_key(&name) {
                    return Err(cx.error(el, format!("SimpleType \"{name}\" is defined twice")));
                }
                let simple = parse_simple_type(&cx, el, &name)?;
                types.insert(name, simple);
            }
        }

        let mut log_categories = Vec::new();
        for cats in root.children_named("LogCategories") {
            for el in cats.children_named("Category") {
                log_categories.push(cx.required(el, "name", "<Category>")?.to_string());
            }
        }

        let default_experiment = match root.child("DefaultExperiment") {
            Some(el) => {
                let what = "<DefaultExperiment>";
                DefaultExperiment {
                    start_time: cx.real(el, "startTime", what)?,
                    stop_time: cx.real(el, "stopTime", what)?,
                    tolerance: cx.real(el, "tolerance", what)?,
                    step_size: cx.real(el, "stepSize", what)?,
                }
            }
            None => DefaultExperiment::default(),
        };

        let mut variables = Vec::new();
        let mut first_line: HashMap<String, usize> = HashMap::new();
        for vars in root.children_named("ModelVariables") {
            for el in vars.children_named("ScalarVariable") {
                let var = parse_variable(&cx, el, &types)?;
                if let Some(line) = first_line.get(&var.name) {
                    return Err(cx.error(
                        el,
                        format!(
                            "duplicate variable name \"{}\" (first declared on line {line})",
                            var.name
                        ),
                    ));
                }
                first_line.insert(var.name.clone(), var.line);
                variables.push(var);
            }
        }
        // Real@derivative must point at a variable (it is an index, checked only now that all are known).
        for (var, el) in variables.iter().zip(
            root.children_named("ModelVariables")
                .flat_map(|v| v.children_named("ScalarVariable")),
        ) {
            if let Some(d) = var.derivative {
                if d == 0 || d as usize > variables.len() {
                    let ty_el = el.children.iter().find(|c| c.name == "Real").unwrap_or(el);
                    return Err(cx.error(
                        ty_el,
                        format!(
                            "variable \"{}\": derivative=\"{d}\" is not the index of a variable (1..={})",
                            var.name,
                            variables.len()
                        ),
                    ));
                }
            }
        }

        let mut outputs = Vec::new();
        let mut initial_unknowns = Vec::new();
        if let Some(structure) = root.child("ModelStructure") {
            for list in structure.children_named("Outputs") {
                for el in list.children_named("Unknown") {
                    outputs.push(parse_unknown(&cx, el, variables.len(), "Outputs")?);
                }
            }
            for list in structure.children_named("InitialUnknowns") {
                for el in list.children_named("Unknown") {
                    initial_unknowns.push(parse_unknown(
                        &cx,
                        el,
                        variables.len(),
                        "InitialUnknowns",
                    )?);
                }
            }
        }

        Ok(ModelDescription {
            fmi_version,
            model_name,
            guid,
            description,
            generation_tool,
            co_simulation,
            model_exchange,
            default_experiment,
            units,
            variables,
            outputs,
            initial_unknowns,
            log_categories,
        })
    }

    /// The variable named `name`.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The 0-based index of the variable named `name`.
    pub fn variable_index(&self, name: &str) -> Option<usize> {
        self.variables.iter().position(|v| v.name == name)
    }

    /// The unit definition named `name`.
    pub fn unit(&self, name: &str) -> Option<&Unit> {
        self.units.iter().find(|u| u.name == name)
    }

    /// For output `index` (0-based into variables): the 0-based indices of the inputs it depends
    /// on directly, ascending (all inputs when the `dependencies` attribute is absent or the
    /// output is not listed in `<ModelStructure><Outputs>`). Dependencies on states and other
    /// non-inputs are left out.
    pub fn output_dependencies(&self, index: usize) -> Vec<usize> {
        let is_input = |i: usize| {
            self.variables
                .get(i)
                .is_some_and(|v| v.causality == Causality::Input)
        };
        let listed = self
            .outputs
            .iter()
            .find(|u| u.index == index + 1)
            .and_then(|u| u.dependencies.as_ref());
        match listed {
            Some(deps) => {
                let mut inputs: Vec<usize> = deps
                    .iter()
                    .filter_map(|d| d.checked_sub(1))
                    .filter(|&i| is_input(i))
                    .collect();
                inputs.sort_unstable();
                inputs.dedup();
                inputs
            }
            None => (0..self.variables.len()).filter(|&i| is_input(i)).collect(),
        }
    }
}

/// A `modelIdentifier`: FMI 2.0 (2.2.1) requires a C identifier, since it names the binary
/// and prefixes its functions. Anything else (`../x`, `/abs/lib`) would let the description
/// choose a library outside the FMU, so it is refused here, before any path is built.
fn model_identifier(cx: &Ctx, el: &Element, what: &str) -> Result<String> {
    let id = cx.required(el, "modelIdentifier", what)?;
    let mut chars = id.chars();
    let valid = chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !valid {
        return Err(cx.error(
            el,
            format!("{what} modelIdentifier \"{id}\" is not a C identifier (letters, digits and _, not starting with a digit), as FMI 2.0 requires"),
        ));
    }
    Ok(id.to_string())
}

fn parse_co_simulation(cx: &Ctx, el: &Element) -> Result<CoSimulation> {
    let what = "<CoSimulation>";
    let flag = |key: &str| -> Result<bool> { Ok(cx.boolean(el, key, what)?.unwrap_or(false)) };
    Ok(CoSimulation {
        model_identifier: model_identifier(cx, el, what)?,
        needs_execution_tool: flag("needsExecutionTool")?,
        can_handle_variable_communication_step_size: flag(
            "canHandleVariableCommunicationStepSize",
        )?,
        can_interpolate_inputs: flag("canInterpolateInputs")?,
        max_output_derivative_order: cx
            .number::<u32>(el, "maxOutputDerivativeOrder", what, "an unsigned integer")?
            .unwrap_or(0),
        can_run_asynchronuously: flag("canRunAsynchronuously")?,
        can_be_instantiated_only_once_per_process: flag("canBeInstantiatedOnlyOncePerProcess")?,
        can_not_use_memory_management_functions: flag("canNotUseMemoryManagementFunctions")?,
        can_get_and_set_fmu_state: flag("canGetAndSetFMUstate")?,
        can_serialize_fmu_state: flag("canSerializeFMUstate")?,
        provides_directional_derivative: flag("providesDirectionalDerivative")?,
    })
}

/// `<BaseUnit kg=".." m=".." ... factor=".." offset=".."/>` (shared with the SSP parser).
pub(crate) fn parse_base_unit(cx: &Ctx, el: &Element, what: &str) -> Result<BaseUnit> {
    let mut exponents = [0i32; 8];
    for (exponent, key) in exponents.iter_mut().zip(BASE_UNIT_EXPONENTS) {
        *exponent = cx.number::<i32>(el, key, what, "an integer")?.unwrap_or(0);
    }
    Ok(BaseUnit {
        exponents,
        factor: cx.real(el, "factor", what)?.unwrap_or(1.0),
        offset: cx.real(el, "offset", what)?.unwrap_or(0.0),
    })
}

fn parse_unit(cx: &Ctx, el: &Element) -> Result<Unit> {
    let name = cx.required(el, "name", "<Unit>")?.to_string();
    let what = format!("unit \"{name}\"");
    let base_unit = match el.child("BaseUnit") {
        Some(b) => Some(parse_base_unit(cx, b, &format!("{what} <BaseUnit>"))?),
        None => None,
    };
    let mut display_units = Vec::new();
    for d in el.children_named("DisplayUnit") {
        let dwhat = format!("{what} <DisplayUnit>");
        let dname = cx.required(d, "name", &dwhat)?.to_string();
        let factor = cx.real(d, "factor", &dwhat)?.unwrap_or(1.0);
        let offset = cx.real(d, "offset", &dwhat)?.unwrap_or(0.0);
        display_units.push((dname, factor, offset));
    }
    Ok(Unit {
        name,
        base_unit,
        display_units,
    })
}

/// The one type element (Real, Integer, ...) among `el`'s children.
fn type_element<'e>(cx: &Ctx, el: &'e Element, what: &str) -> Result<(VarType, &'e Element)> {
    let mut found: Option<(VarType, &Element)> = None;
    for child in &el.children {
        if let Some(ty) = VarType::from_xml(&child.name) {
            if let Some((first, _)) = found {
                return Err(cx.error(
                    child,
                    format!("{what} has two type elements (<{first}> and <{ty}>)"),
                ));
            }
            found = Some((ty, child));
        }
    }
    found.ok_or_else(|| {
        cx.error(
            el,
            format!(
                "{what} has no type element (one of <Real>, <Integer>, <Boolean>, <String>, <Enumeration>)"
            ),
        )
    })
}

fn parse_simple_type(cx: &Ctx, el: &Element, name: &str) -> Result<SimpleType> {
    let what = format!("SimpleType \"{name}\"");
    let (ty, t) = type_element(cx, el, &what)?;
    let twhat = format!("{what} <{ty}>");
    let mut simple = SimpleType {
        ty,
        unit: None,
        display_unit: None,
        min: None,
        max: None,
        nominal: None,
        items: Vec::new(),
    };
    match ty {
        VarType::Real => {
            simple.unit = t.attr("unit").map(str::to_string);
            simple.display_unit = t.attr("displayUnit").map(str::to_string);
            simple.min = cx.real(t, "min", &twhat)?;
            simple.max = cx.real(t, "max", &twhat)?;
            simple.nominal = cx.real(t, "nominal", &twhat)?;
        }
        VarType::Integer | VarType::Enumeration => {
            simple.min = cx
                .number::<i32>(t, "min", &twhat, "an integer")?
                .map(f64::from);
            simple.max = cx
                .number::<i32>(t, "max", &twhat, "an integer")?
                .map(f64::from);
        }
        VarType::Boolean | VarType::String => {}
    }
    if ty == VarType::Enumeration {
        for item in t.children_named("Item") {
            let iwhat = format!("{what} <Item>");
            let iname = cx.required(item, "name", &iwhat)?.to_string();
            let value = cx.required_number::<i32>(item, "value", &iwhat, "an integer")?;
            simple.items.push((iname, value));
        }
    }
    Ok(simple)
}

fn parse_variable(
    cx: &Ctx,
    el: &Element,
    types: &HashMap<String, SimpleType>,
) -> Result<ScalarVariable> {
    let name = cx.required(el, "name", "<ScalarVariable>")?.to_string();
    let what = format!("ScalarVariable \"{name}\"");
    let value_reference =
        cx.required_number::<u32>(el, "valueReference", &what, "an unsigned 32-bit integer")?;
    let causality = match el.attr("causality") {
        None => Causality::Local,
        Some(s) => Causality::from_xml(s.trim()).ok_or_else(|| {
            cx.error(el, format!("{what}: causality=\"{s}\" is not one of parameter, calculatedParameter, input, output, local, independent"))
        })?,
    };
    let variability = match el.attr("variability") {
        None => Variability::Continuous,
        Some(s) => Variability::from_xml(s.trim()).ok_or_else(|| {
            cx.error(el, format!("{what}: variability=\"{s}\" is not one of constant, fixed, tunable, discrete, continuous"))
        })?,
    };
    let initial = match el.attr("initial") {
        None => None,
        Some(s) => Some(Initial::from_xml(s.trim()).ok_or_else(|| {
            cx.error(
                el,
                format!("{what}: initial=\"{s}\" is not one of exact, approx, calculated"),
            )
        })?),
    };

    let (ty, t) = type_element(cx, el, &what)?;
    let twhat = format!("{what} <{ty}>");
    let declared_type = t.attr("declaredType").map(str::to_string);
    let declared = match &declared_type {
        Some(dt) => {
            let simple = types.get(dt).ok_or_else(|| {
                cx.error(
                    t,
                    format!("{twhat}: declaredType=\"{dt}\" is not defined in <TypeDefinitions>"),
                )
            })?;
            if simple.ty != ty {
                return Err(cx.error(
                    t,
                    format!(
                        "{twhat}: declaredType=\"{dt}\" is a {} type, not {ty}",
                        simple.ty
                    ),
                ));
            }
            Some(simple)
        }
        None if ty == VarType::Enumeration => {
            return Err(cx.error(
                t,
                format!("{twhat} is missing the required attribute \"declaredType\""),
            ))
        }
        None => None,
    };

    let mut var = ScalarVariable {
        name,
        value_reference,
        description: el.attr("description").map(str::to_string),
        causality,
        variability,
        initial,
        ty,
        declared_type: declared_type.clone(),
        unit: None,
        display_unit: None,
        start: None,
        min: None,
        max: None,
        nominal: None,
        derivative: None,
        line: el.line,
        enum_items: Vec::new(),
    };
    match ty {
        VarType::Real => {
            var.unit = t.attr("unit").map(str::to_string);
            var.display_unit = t.attr("displayUnit").map(str::to_string);
            var.min = cx.real(t, "min", &twhat)?;
            var.max = cx.real(t, "max", &twhat)?;
            var.nominal = cx.real(t, "nominal", &twhat)?;
            var.start = cx.real(t, "start", &twhat)?.map(StartValue::Real);
            var.derivative = cx.number::<u32>(t, "derivative", &twhat, "an unsigned integer")?;
        }
        VarType::Integer | VarType::Enumeration => {
            var.min = cx
                .number::<i32>(t, "min", &twhat, "an integer")?
                .map(f64::from);
            var.max = cx
                .number::<i32>(t, "max", &twhat, "an integer")?
                .map(f64::from);
            var.start = cx
                .number::<i32>(t, "start", &twhat, "an integer")?
                .map(StartValue::Integer);
        }
        VarType::Boolean => {
            var.start = cx.boolean(t, "start", &twhat)?.map(StartValue::Boolean);
        }
        VarType::String => {
            var.start = t.attr("start").map(|s| StartValue::String(s.to_string()));
        }
    }
    if let Some(simple) = declared {
        var.unit = var.unit.or_else(|| simple.unit.clone());
        var.display_unit = var.display_unit.or_else(|| simple.display_unit.clone());
        var.min = var.min.or(simple.min);
        var.max = var.max.or(simple.max);
        var.nominal = var.nominal.or(simple.nominal);
        var.enum_items = simple.items.clone();
    }
    Ok(var)
}

fn parse_unknown(cx: &Ctx, el: &Element, n: usize, list: &str) -> Result<Unknown> {
    let what = format!("<{list}> <Unknown>");
    let index = cx.required_number::<usize>(el, "index", &what, "an unsigned integer")?;
    if index == 0 || index > n {
        return Err(cx.error(
            el,
            format!("{what}: index=\"{index}\" is not the index of a variable (1..={n})"),
        ));
    }
    let dependencies = match el.attr("dependencies") {
        None => None,
        Some(list) => {
            let mut deps = Vec::new();
            for word in list.split_ascii_whitespace() {
                let d = word.parse::<usize>().ok().filter(|&d| d >= 1 && d <= n);
                match d {
                    Some(d) => deps.push(d),
                    None => {
                        return Err(cx.error(
                            el,
                            format!(
                                "{what} index=\"{index}\": dependencies=\"{list}\" has \"{word}\", which is not the index of a variable (1..={n})"
                            ),
                        ))
                    }
                }
            }
            Some(deps)
        }
    };
    Ok(Unknown {
        index,
        dependencies,
    })
}

/// A small XML tree built with quick-xml, with source positions; shared with the SSP parser.
pub(crate) mod xml {
    use std::borrow::Cow;
    use std::str::FromStr;

    use quick_xml::events::attributes::AttrError;
    use quick_xml::events::{BytesStart, Event};
    use quick_xml::Reader;

    use crate::error::{Error, Result};

    /// An element: its local name (prefix dropped), attributes (raw name, unescaped value),
    /// child elements, and the 1-based line/column of its `<`. Text is not kept.
    #[derive(Debug, Clone)]
    pub(crate) struct Element {
        pub name: String,
        pub attrs: Vec<(String, String)>,
        pub children: Vec<Element>,
        pub line: usize,
        pub column: usize,
    }

    impl Element {
        /// The attribute `key` (exact, unprefixed name).
        pub fn attr(&self, key: &str) -> Option<&str> {
            self.attrs
                .iter()
                .find(|(k, _)| k == key)
                .map(|(_, v)| v.as_str())
        }

        /// The first child with local name `name`.
        pub fn child(&self, name: &str) -> Option<&Element> {
            self.children.iter().find(|c| c.name == name)
        }

        /// The children with local name `name`.
        pub fn children_named<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Element> {
            self.children.iter().filter(move |c| c.name == name)
        }
    }

    /// Error helpers bound to a file name.
    pub(crate) struct Ctx<'a> {
        pub file: &'a str,
    }

    impl Ctx<'_> {
        /// An [`Error::Parse`] at `el`.
        pub fn error(&self, el: &Element, message: impl Into<String>) -> Error {
            Error::Parse {
                file: self.file.to_string(),
                line: el.line,
                column: el.column,
                message: message.into(),
            }
        }

        /// The attribute `key`, which must be present; `what` describes `el` in the message.
        pub fn required<'e>(&self, el: &'e Element, key: &str, what: &str) -> Result<&'e str> {
            el.attr(key).ok_or_else(|| {
                self.error(
                    el,
                    format!("{what} is missing the required attribute \"{key}\""),
                )
            })
        }

        /// The attribute `key` parsed as a `T` (`kind` says what it should be, e.g. "an integer").
        pub fn number<T: FromStr>(
            &self,
            el: &Element,
            key: &str,
            what: &str,
            kind: &str,
        ) -> Result<Option<T>> {
            match el.attr(key) {
                None => Ok(None),
                Some(v) => v
                    .trim()
                    .parse::<T>()
                    .map(Some)
                    .map_err(|_| self.error(el, format!("{what}: {key}=\"{v}\" is not {kind}"))),
            }
        }

        pub fn required_number<T: FromStr>(
            &self,
            el: &Element,
            key: &str,
            what: &str,
            kind: &str,
        ) -> Result<T> {
            self.required(el, key, what)?;
            Ok(self.number(el, key, what, kind)?.expect("checked present"))
        }

        /// An xs:double attribute (also INF, -INF, NaN).
        pub fn real(&self, el: &Element, key: &str, what: &str) -> Result<Option<f64>> {
            self.number::<f64>(el, key, what, "a number")
        }

        /// An xs:boolean attribute: true/false/1/0.
        pub fn boolean(&self, el: &Element, key: &str, what: &str) -> Result<Option<bool>> {
            match el.attr(key) {
                None => Ok(None),
                Some(v) => match v.trim() {
                    "true" | "1" => Ok(Some(true)),
                    "false" | "0" => Ok(Some(false)),
                    _ => Err(self.error(
                        el,
                        format!("{what}: {key}=\"{v}\" is not a boolean (true, false, 1 or 0)"),
                    )),
                },
            }
        }
    }

    /// Byte offset -> 1-based (line, column); columns count characters.
    struct Positions<'a> {
        text: &'a [u8],
        line_starts: Vec<usize>,
    }

    impl<'a> Positions<'a> {
        fn new(text: &'a str) -> Self {
            let mut line_starts = vec![0];
            line_starts.extend(
                text.bytes()
                    .enumerate()
                    .filter(|&(_, b)| b == b'\n')
                    .map(|(i, _)| i + 1),
            );
            Positions {
                text: text.as_bytes(),
                line_starts,
            }
        }

        fn line_col(&self, pos: usize) -> (usize, usize) {
            let pos = pos.min(self.text.len());
            let line = self.line_starts.partition_point(|&s| s <= pos);
            let start = self.line_starts[line - 1];
            let column = self.text[start..pos]
                .iter()
                .filter(|&&b| b & 0xC0 != 0x80)
                .count()
                + 1;
            (line, column)
        }
    }

    fn attr_error_message(err: &AttrError) -> &'static str {
        match err {
            AttrError::ExpectedEq(_) => {
                "an attribute name must be followed by `=` and a quoted value"
            }
            AttrError::ExpectedValue(_) => "an attribute value is missing after `=`",
            AttrError::UnquotedValue(_) => "an attribute value must be enclosed in `\"` or `'`",
            AttrError::ExpectedQuote(_, _) => "an attribute value is not closed by its quote",
            AttrError::Duplicated(_, _) => "duplicate attribute",
        }
    }

    fn attr_error_pos(err: &AttrError) -> usize {
        match *err {
            AttrError::ExpectedEq(p)
            | AttrError::ExpectedValue(p)
            | AttrError::UnquotedValue(p)
            | AttrError::ExpectedQuote(p, _)
            | AttrError::Duplicated(p, _) => p,
        }
    }

    /// Parses `text` into its root element. `file` names the source in errors.
    pub(crate) fn parse(text: &str, file: &str) -> Result<Element> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let positions = Positions::new(text);
        let error_at = |pos: usize, message: String| {
            let (line, column) = positions.line_col(pos);
            Error::Parse {
                file: file.to_string(),
                line,
                column,
                message,
            }
        };

        let element = |e: &BytesStart, start: usize| -> Result<Element> {
            let (line, column) = positions.line_col(start);
            let name = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
            if name.is_empty() || name.starts_with(|c: char| c.is_whitespace()) {
                return Err(error_at(
                    start,
                    "a `<` must be followed by an element name".into(),
                ));
            }
            let mut attrs = Vec::new();
            for attr in e.attributes() {
                let attr = attr.map_err(|err| {
                    let pos = start + 1 + attr_error_pos(&err);
                    error_at(pos, format!("<{name}>: {}", attr_error_message(&err)))
                })?;
                let key = String::from_utf8_lossy(attr.key.as_ref()).into_owned();
                if key == "xmlns" || key.starts_with("xmlns:") {
                    continue;
                }
                let value = attr.unescape_value().map_err(|err| {
                    error_at(
                        start,
                        format!("<{name}> attribute {key}: {err} (XML knows &lt; &gt; &amp; &apos; &quot; and &#...;)"),
                    )
                })?;
                attrs.push((key, value.into_owned()));
            }
            Ok(Element {
                name,
                attrs,
                children: Vec::new(),
                line,
                column,
            })
        };

        let mut reader = Reader::from_str(text);
        let mut stack: Vec<Element> = Vec::new();
        let mut root: Option<Element> = None;
        loop {
            let before = reader.buffer_position() as usize;
            // where the markup of the next event starts (events other than text start at `<`)
            let markup_start = |before: usize| {
                text[before..]
                    .find('<')
                    .map_or(before, |offset| before + offset)
            };
            let event = reader
                .read_event()
                .map_err(|err| error_at(reader.error_position() as usize, err.to_string()))?;
            let closed = match event {
                Event::Start(ref e) | Event::Empty(ref e) => {
                    let start = markup_start(before);
                    if stack.is_empty() && root.is_some() {
                        return Err(error_at(
                            start,
                            "a second root element (an XML document has exactly one)".into(),
                        ));
                    }
                    let el = element(e, start)?;
                    if matches!(event, Event::Start(_)) {
                        stack.push(el);
                        None
                    } else {
                        Some(el)
                    }
                }
                // quick-xml checks that end tags match their start tags
                Event::End(_) => stack.pop(),
                Event::Text(t) => {
                    if stack.is_empty() {
                        if !t.iter().all(|b| b.is_ascii_whitespace()) {
                            return Err(error_at(before, "text outside the root element".into()));
                        }
                    } else if let Err(err) = t.unescape().map(|_: Cow<str>| ()) {
                        return Err(error_at(
                            before,
                            format!("{err} (XML knows &lt; &gt; &amp; &apos; &quot; and &#...;)"),
                        ));
                    }
                    None
                }
                Event::Eof => {
                    if let Some(open) = stack.last() {
                        return Err(error_at(
                            text.len(),
                            format!(
                                "unexpected end of document: <{}> (line {}, column {}) is not closed",
                                open.name, open.line, open.column
                            ),
                        ));
                    }
                    break;
                }
                _ => None, // comments, CDATA, declarations, processing instructions, DOCTYPE
            };
            if let Some(el) = closed {
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None => root = Some(el),
                }
            }
        }
        root.ok_or_else(|| error_at(text.len(), "no root element (empty document)".into()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse_err(xml: &str) -> (usize, usize, String) {
        match ModelDescription::parse(xml, "test.xml") {
            Err(Error::Parse {
                file,
                line,
                column,
                message,
            }) => {
                assert_eq!(file, "test.xml");
                (line, column, message)
            }
            Err(other) => panic!("expected a parse error, got {other:?}"),
            Ok(_) => panic!("expected a parse error, got a model description"),
        }
    }

    /// A model description with every feature the parser knows.
    const FULL: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<!-- a hand-written model description -->
<fmiModelDescription xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  fmiVersion="2.0" modelName="Full &amp; Complete" guid="{1234}"
  description="Tests &lt;everything&gt; &#x263A;" generationTool="hand">
  <ModelExchange modelIdentifier="FullME"/>
  <CoSimulation modelIdentifier="FullCS" needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="1" canInterpolateInputs="true"
    maxOutputDerivativeOrder="2" canRunAsynchronuously="0"
    canBeInstantiatedOnlyOncePerProcess="true" canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true" canSerializeFMUstate="false" providesDirectionalDerivative="true">
    <SourceFiles><File name="a.c"/></SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232" offset="0"/>
    </Unit>
    <Unit name="degC"><BaseUnit K="1" offset="273.15"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2" A="0" mol="0" cd="0" factor="1"/></Unit>
    <Unit name="dimensionless"/>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="AngularVelocity">
      <Real quantity="AngularVelocity" unit="rad/s" displayUnit="rpm" min="-1000" max="1000" nominal="100"/>
    </SimpleType>
    <SimpleType name="Gear"><Integer min="-1" max="6"/></SimpleType>
    <SimpleType name="Mode" description="operating mode">
      <Enumeration>
        <Item name="Off" value="0"/>
        <Item name="Idle" value="1" description="engine idling"/>
        <Item name="Drive" value="5"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logAll"/>
    <Category name="logError" description="errors"/>
  </LogCategories>
  <DefaultExperiment startTime="0.5" stopTime="10" tolerance="1e-6" stepSize="0.01"/>
  <VendorAnnotations><Tool name="x"><Anything deep="yes"><Deeper/></Anything></Tool></VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="1" causality="input" description="speed">
      <Real declaredType="AngularVelocity" start="3.5"/>
    </ScalarVariable>
    <ScalarVariable name="omega_override" valueReference="2" causality="output">
      <Real declaredType="AngularVelocity" unit="N" displayUnit="deg/s" min="-1" max="INF"/>
    </ScalarVariable>
    <ScalarVariable name="gear" valueReference="3" causality="parameter" variability="tunable" initial="exact">
      <Integer declaredType="Gear" start="-1" max="5"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="4" causality="input" variability="discrete">
      <Enumeration declaredType="Mode" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="on" valueReference="5" causality="calculatedParameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="label" valueReference="6" causality="parameter" variability="fixed">
      <String start="a &quot;quoted&quot; &lt;label&gt;"/>
      <Annotations/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="7">
      <Real start="1" initial-not-an-attr="ignored"/>
    </ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="8" initial="approx">
      <Real derivative="8"/>
    </ScalarVariable>
    <ScalarVariable name="pi" valueReference="9" causality="output" variability="constant">
      <Real start="3.14159"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="10" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="flag" valueReference="11" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies="2 8 5"/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11"/>
    </Outputs>
    <Derivatives>
      <Unknown index="9" dependencies="8"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="3" dependencies="2 5" dependenciesKind="dependent dependent"/>
      <Unknown index="9"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"#;

    #[test]
    fn parses_every_feature() {
        let md = ModelDescription::parse(FULL, "full.xml").unwrap();
        assert_eq!(md.fmi_version, "2.0");
        assert_eq!(md.model_name, "Full & Complete");
        assert_eq!(md.guid, "{1234}");
        assert_eq!(
            md.description.as_deref(),
            Some("Tests <everything> \u{263A}")
        );
        assert_eq!(md.generation_tool.as_deref(), Some("hand"));
        assert_eq!(md.model_exchange.as_deref(), Some("FullME"));

        let cs = md.co_simulation.as_ref().unwrap();
        assert_eq!(cs.model_identifier, "FullCS");
        assert!(!cs.needs_execution_tool);
        assert!(cs.can_handle_variable_communication_step_size);
        assert!(cs.can_interpolate_inputs);
        assert_eq!(cs.max_output_derivative_order, 2);
        assert!(!cs.can_run_asynchronuously);
        assert!(cs.can_be_instantiated_only_once_per_process);
        assert!(cs.can_not_use_memory_management_functions);
        assert!(cs.can_get_and_set_fmu_state);
        assert!(!cs.can_serialize_fmu_state);
        assert!(cs.provides_directional_derivative);

        let de = md.default_experiment;
        assert_eq!(de.start_time, Some(0.5));
        assert_eq!(de.stop_time, Some(10.0));
        assert_eq!(de.tolerance, Some(1e-6));
        assert_eq!(de.step_size, Some(0.01));

        assert_eq!(md.units.len(), 4);
        let rads = md.unit("rad/s").unwrap();
        assert_eq!(
            rads.base_unit,
            Some(BaseUnit {
                exponents: [0, 0, -1, 0, 0, 0, 0, 1],
                factor: 1.0,
                offset: 0.0
            })
        );
        assert_eq!(rads.display_units.len(), 2);
        assert_eq!(
            rads.display_units[0],
            ("rpm".to_string(), 9.549296585513721, 0.0)
        );
        assert_eq!(rads.display_units[1].0, "deg/s");
        let degc = md.unit("degC").unwrap().base_unit.clone().unwrap();
        assert_eq!(degc.exponents, [0, 0, 0, 0, 1, 0, 0, 0]);
        assert_eq!((degc.factor, degc.offset), (1.0, 273.15));
        assert_eq!(
            md.unit("N").unwrap().base_unit.as_ref().unwrap().exponents,
            [1, 1, -2, 0, 0, 0, 0, 0]
        );
        assert!(md.unit("dimensionless").unwrap().base_unit.is_none());
        assert!(md.unit("nope").is_none());

        assert_eq!(md.log_categories, ["logAll", "logError"]);
        assert_eq!(md.variables.len(), 12);

        let time = md.variable("time").unwrap();
        assert_eq!(time.causality, Causality::Independent);
        assert_eq!(time.variability, Variability::Continuous);
        assert_eq!(time.ty, VarType::Real);
        assert_eq!(time.start, None);
        assert_eq!(time.effective_initial(), None);
        assert_eq!(time.line, 43);

        let omega = md.variable("omega").unwrap();
        assert_eq!(omega.value_reference, 1);
        assert_eq!(omega.description.as_deref(), Some("speed"));
        assert_eq!(omega.causality, Causality::Input);
        assert_eq!(omega.variability, Variability::Continuous);
        assert_eq!(omega.declared_type.as_deref(), Some("AngularVelocity"));
        assert_eq!(omega.unit.as_deref(), Some("rad/s"));
        assert_eq!(omega.display_unit.as_deref(), Some("rpm"));
        assert_eq!(
            (omega.min, omega.max, omega.nominal),
            (Some(-1000.0), Some(1000.0), Some(100.0))
        );
        assert_eq!(omega.start, Some(StartValue::Real(3.5)));
        assert_eq!(omega.initial, None);
        assert_eq!(omega.effective_initial(), None);

        // the variable's own attributes win over the declared type's
        let over = md.variable("omega_override").unwrap();
        assert_eq!(over.unit.as_deref(), Some("N"));
        assert_eq!(over.display_unit.as_deref(), Some("deg/s"));
        assert_eq!(over.min, Some(-1.0));
        assert_eq!(over.max, Some(f64::INFINITY));
        assert_eq!(over.nominal, Some(100.0));
        assert_eq!(over.effective_initial(), Some(Initial::Calculated));

        let gear = md.variable("gear").unwrap();
        assert_eq!(gear.ty, VarType::Integer);
        assert_eq!(gear.causality, Causality::Parameter);
        assert_eq!(gear.variability, Variability::Tunable);
        assert_eq!(gear.initial, Some(Initial::Exact));
        assert_eq!(gear.start, Some(StartValue::Integer(-1)));
        assert_eq!((gear.min, gear.max), (Some(-1.0), Some(5.0)));
        assert_eq!(gear.unit, None);

        let mode = md.variable("mode").unwrap();
        assert_eq!(mode.ty, VarType::Enumeration);
        assert_eq!(mode.variability, Variability::Discrete);
        assert_eq!(mode.start, Some(StartValue::Integer(5)));
        assert_eq!(
            mode.enum_items,
            [
                ("Off".to_string(), 0),
                ("Idle".to_string(), 1),
                ("Drive".to_string(), 5)
            ]
        );

        let on = md.variable("on").unwrap();
        assert_eq!(on.ty, VarType::Boolean);
        assert_eq!(on.causality, Causality::CalculatedParameter);
        assert_eq!(on.start, Some(StartValue::Boolean(true)));
        assert_eq!(on.effective_initial(), Some(Initial::Calculated));

        let label = md.variable("label").unwrap();
        assert_eq!(label.ty, VarType::String);
        assert_eq!(
            label.start,
            Some(StartValue::String("a \"quoted\" <label>".into()))
        );
        assert_eq!(label.effective_initial(), Some(Initial::Exact));

        let x = md.variable("x").unwrap();
        assert_eq!(x.causality, Causality::Local);
        assert_eq!(x.variability, Variability::Continuous);
        assert_eq!(x.effective_initial(), Some(Initial::Calculated));
        assert!(x.enum_items.is_empty());
        let der = md.variable("der(x)").unwrap();
        assert_eq!(der.derivative, Some(8));
        assert_eq!(md.variables[der.derivative.unwrap() as usize - 1].name, "x");
        assert_eq!(der.initial, Some(Initial::Approx));
        assert_eq!(der.effective_initial(), Some(Initial::Approx));

        let pi = md.variable("pi").unwrap();
        assert_eq!(pi.effective_initial(), Some(Initial::Exact));
        assert!(md.variable("nope").is_none());
        assert_eq!(md.variable_index("y"), Some(10));

        // model structure
        assert_eq!(md.outputs.len(), 3);
        assert_eq!(md.outputs[0].index, 3);
        assert_eq!(md.outputs[0].dependencies.as_deref(), Some(&[2, 8, 5][..]));
        assert_eq!(md.outputs[1].dependencies.as_deref(), Some(&[][..]));
        assert_eq!(md.outputs[2].dependencies, None);
        assert_eq!(md.initial_unknowns.len(), 2);
        assert_eq!(
            md.initial_unknowns[0].dependencies.as_deref(),
            Some(&[2, 5][..])
        );
        assert_eq!(md.initial_unknowns[1].index, 9);
        assert_eq!(md.initial_unknowns[1].dependencies, None);

        // inputs are omega (1) and mode (4), 0-based
        assert_eq!(md.output_dependencies(2), [1, 4]); // the state der(x) (8) is dropped
        assert_eq!(md.output_dependencies(9), Vec::<usize>::new()); // dependencies=""
        assert_eq!(md.output_dependencies(10), [1, 4]); // attribute absent
        assert_eq!(md.output_dependencies(8), [1, 4]); // not listed
    }

    fn var(causality: Causality, variability: Variability) -> ScalarVariable {
        ScalarVariable {
            name: "v".into(),
            value_reference: 0,
            description: None,
            causality,
            variability,
            initial: None,
            ty: VarType::Real,
            declared_type: None,
            unit: None,
            display_unit: None,
            start: None,
            min: None,
            max: None,
            nominal: None,
            derivative: None,
            line: 1,
            enum_items: Vec::new(),
        }
    }

    #[test]
    fn effective_initial_follows_the_fmi2_table() {
        use Causality::*;
        use Initial::*;
        use Variability::*;
        let causalities = [
            Parameter,
            CalculatedParameter,
            Input,
            Output,
            Local,
            Independent,
        ];
        // rows: constant, fixed, tunable, discrete, continuous; columns as `causalities`
        let table: [(Variability, [Option<Initial>; 6]); 5] = [
            (Constant, [None, None, None, Some(Exact), Some(Exact), None]),
            (
                Fixed,
                [
                    Some(Exact),
                    Some(Calculated),
                    None,
                    None,
                    Some(Calculated),
                    None,
                ],
            ),
            (
                Tunable,
                [
                    Some(Exact),
                    Some(Calculated),
                    None,
                    None,
                    Some(Calculated),
                    None,
                ],
            ),
            (
                Discrete,
                [None, None, None, Some(Calculated), Some(Calculated), None],
            ),
            (
                Continuous,
                [None, None, None, Some(Calculated), Some(Calculated), None],
            ),
        ];
        for (variability, row) in table {
            for (causality, expected) in causalities.into_iter().zip(row) {
                assert_eq!(
                    var(causality, variability).effective_initial(),
                    expected,
                    "{causality} {variability}"
                );
            }
        }
        // a written attribute wins
        let mut v = var(Output, Continuous);
        v.initial = Some(Exact);
        assert_eq!(v.effective_initial(), Some(Exact));
        let mut v = var(CalculatedParameter, Fixed);
        v.initial = Some(Approx);
        assert_eq!(v.effective_initial(), Some(Approx));
    }

    fn project_file(name: &str) -> (String, String) {
        let path = format!("{}/../modeldescriptions/{name}", env!("CARGO_MANIFEST_DIR"));
        let xml = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        (xml, format!("modeldescriptions/{name}"))
    }

    #[test]
    fn parses_the_project_quarter_car() {
        let (xml, file) = project_file("QuarterCar.xml");
        let md = ModelDescription::parse(&xml, &file).unwrap();
        assert_eq!(md.model_name, "QuarterCar");
        assert_eq!(md.guid, "{4ece4c61-3f45-278f-c4a5-cfd9dc1cb628}");
        let cs = md.co_simulation.as_ref().unwrap();
        assert_eq!(cs.model_identifier, "QuarterCar");
        assert!(cs.can_handle_variable_communication_step_size);
        assert!(cs.can_get_and_set_fmu_state);
        assert!(!cs.can_interpolate_inputs);
        assert!(md.model_exchange.is_none());
        assert_eq!(md.default_experiment.stop_time, Some(3.0));
        assert_eq!(md.default_experiment.step_size, Some(0.001));
        assert_eq!(md.default_experiment.tolerance, None);
        assert_eq!(md.variables.len(), 22);
        assert_eq!(md.log_categories.len(), 4);
        assert_eq!(
            md.unit("N").unwrap().base_unit.as_ref().unwrap().exponents,
            [1, 1, -2, 0, 0, 0, 0, 0]
        );

        let zr = md.variable_index("zr").unwrap();
        let zr_dot = md.variable_index("zr_dot").unwrap();
        assert_eq!(md.variables[zr].causality, Causality::Input);
        assert_eq!(md.variables[zr].unit.as_deref(), Some("m"));
        let acc_u = md.variable_index("acc_u").unwrap();
        assert_eq!(md.variables[acc_u].causality, Causality::Output);
        assert_eq!(md.variables[acc_u].value_reference, 19);
        assert_eq!(md.output_dependencies(acc_u), [zr, zr_dot]);
        let tyre_defl = md.variable_index("tyre_defl").unwrap();
        assert_eq!(md.output_dependencies(tyre_defl), [zr]);
        let zs = md.variable_index("zs").unwrap();
        assert!(md.output_dependencies(zs).is_empty());

        let ms = md.variable("ms").unwrap();
        assert_eq!(ms.causality, Causality::Parameter);
        assert_eq!(ms.variability, Variability::Fixed);
        assert_eq!(ms.start, Some(StartValue::Real(208.0)));
        assert_eq!(ms.effective_initial(), Some(Initial::Exact));
        let f = md.variable("F_tyre").unwrap();
        assert!(f.description.as_deref().unwrap().contains("; < 0 means"));
        assert_eq!(md.initial_unknowns.len(), 9);
    }

    #[test]
    fn parses_the_project_mass_spring_damper() {
        let (xml, file) = project_file("MassSpringDamper.xml");
        let md = ModelDescription::parse(&xml, &file).unwrap();
        assert_eq!(md.model_name, "MassSpringDamper");
        assert_eq!(md.variables.len(), 12);
        let a = md.variable_index("a").unwrap();
        let inputs: Vec<usize> = ["x_base", "v_base"]
            .iter()
            .map(|n| md.variable_index(n).unwrap())
            .collect();
        assert_eq!(md.output_dependencies(a), inputs);
        assert!(md
            .output_dependencies(md.variable_index("x").unwrap())
            .is_empty());
        let zeta = md.variable("zeta").unwrap();
        assert_eq!(zeta.causality, Causality::CalculatedParameter);
        assert_eq!(zeta.unit.as_deref(), Some("1"));
        assert_eq!(zeta.effective_initial(), Some(Initial::Calculated));
        assert_eq!(md.unit("1").unwrap().base_unit, Some(BaseUnit::default()));
        assert!(md.description.unwrap().contains("m x'' = -k"));
    }

    const HEAD: &str = "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"g\">\n";

    #[test]
    fn malformed_xml_reports_line_and_column() {
        // mismatched end tag: at its `<`
        let (l, c, m) = parse_err(
            "<fmiModelDescription>\n  <ModelVariables>\n  </ModelVariable>\n</fmiModelDescription>",
        );
        assert_eq!((l, c), (3, 3), "{m}");
        assert!(m.contains("ModelVariables"), "{m}");
        // tag never closed
        let (l, c, _) = parse_err("<a>\n\n    <b x=\"1\"");
        assert_eq!((l, c), (3, 5));
        // unquoted attribute value: at the value
        let (l, c, m) = parse_err("<a>\n <b x=1/></a>");
        assert_eq!((l, c), (2, 7), "{m}");
        // duplicate attribute: at the second one
        let (l, c, m) = parse_err("<a>\n<b x='1' x='2'/></a>");
        assert_eq!((l, c), (2, 10), "{m}");
        assert!(m.contains("duplicate"), "{m}");
        // unknown entity in an attribute: at the element
        let (l, c, m) = parse_err("<a>\n  <b x='&nbsp;'/></a>");
        assert_eq!((l, c), (2, 3), "{m}");
        assert!(m.contains("nbsp"), "{m}");
        // unclosed element at the end of the document
        let (l, c, m) = parse_err("<a>\n  <b>\n</b>\n");
        assert_eq!((l, c), (4, 1), "{m}");
        assert!(m.contains("<a> (line 1, column 1) is not closed"), "{m}");
        // stray end tag
        let (l, c, _) = parse_err("<a/>\n  </b>");
        assert_eq!((l, c), (2, 3));
        // second root
        let (l, c, _) = parse_err("<a/>\n <b/>");
        assert_eq!((l, c), (2, 2));
        // columns count characters, not bytes
        let (l, c, _) = parse_err("<a d='äöü'>\n<b d='ü'></c></a>");
        assert_eq!((l, c), (2, 10));
        // CRLF line ends
        let (l, c, _) = parse_err("<a>\r\n\r\n  <b></c></a>");
        assert_eq!((l, c), (3, 6));
        // empty document
        let (l, _, m) = parse_err("<?xml version=\"1.0\"?>\n");
        assert_eq!(l, 2);
        assert!(m.contains("no root element"), "{m}");
    }

    #[test]
    fn schema_errors_name_the_attribute_and_element() {
        let doc = |vars: &str| {
            format!("{HEAD}<ModelVariables>\n{vars}</ModelVariables>\n</fmiModelDescription>\n")
        };

        let (l, c, m) = parse_err(&doc(
            "  <ScalarVariable valueReference=\"1\"><Real/></ScalarVariable>\n",
        ));
        assert_eq!((l, c), (3, 3));
        assert_eq!(
            m,
            "<ScalarVariable> is missing the required attribute \"name\""
        );

        let (l, c, m) = parse_err(&doc(
            "<ScalarVariable name=\"v\"><Real/></ScalarVariable>\n",
        ));
        assert_eq!((l, c), (3, 1));
        assert_eq!(
            m,
            "ScalarVariable \"v\" is missing the required attribute \"valueReference\""
        );

        let (l, c, m) = parse_err(&doc(
            "\n    <ScalarVariable name=\"v\" valueReference=\"x1\"><Real/></ScalarVariable>\n",
        ));
        assert_eq!((l, c), (4, 5));
        assert_eq!(
            m,
            "ScalarVariable \"v\": valueReference=\"x1\" is not an unsigned 32-bit integer"
        );

        let (_, _, m) = parse_err(&doc(
            "<ScalarVariable name=\"v\" valueReference=\"-1\"><Real/></ScalarVariable>\n",
        ));
        assert!(m.contains("valueReference=\"-1\""), "{m}");

        let (l, c, m) = parse_err(&doc("<ScalarVariable name=\"v\" valueReference=\"1\" causality=\"inupt\"><Real/></ScalarVariable>\n"));
        assert_eq!((l, c), (3, 1));
        assert!(
            m.contains("causality=\"inupt\" is not one of parameter"),
            "{m}"
        );

        let (_, _, m) = parse_err(&doc("<ScalarVariable name=\"v\" valueReference=\"1\" variability=\"sometimes\"><Real/></ScalarVariable>\n"));
        assert!(m.contains("variability=\"sometimes\""), "{m}");
        let (_, _, m) = parse_err(&doc("<ScalarVariable name=\"v\" valueReference=\"1\" initial=\"guess\"><Real/></ScalarVariable>\n"));
        assert!(m.contains("initial=\"guess\""), "{m}");

        let (l, c, m) = parse_err(&doc("  <ScalarVariable name=\"v\" valueReference=\"1\">\n    <Annotations/>\n  </ScalarVariable>\n"));
        assert_eq!((l, c), (3, 3));
        assert!(
            m.contains("ScalarVariable \"v\" has no type element"),
            "{m}"
        );

        let (l, c, m) = parse_err(&doc("<ScalarVariable name=\"v\" valueReference=\"1\">\n  <Real start=\"1.0.0\"/>\n</ScalarVariable>\n"));
        assert_eq!((l, c), (4, 3));
        assert_eq!(
            m,
            "ScalarVariable \"v\" <Real>: start=\"1.0.0\" is not a number"
        );

        let (_, _, m) = parse_err(&doc("<ScalarVariable name=\"v\" valueReference=\"1\"><Boolean start=\"yes\"/></ScalarVariable>\n"));
        assert!(m.contains("start=\"yes\" is not a boolean"), "{m}");
        let (_, _, m) = parse_err(&doc("<ScalarVariable name=\"v\" valueReference=\"1\"><Integer start=\"2.5\"/></ScalarVariable>\n"));
        assert!(m.contains("start=\"2.5\" is not an integer"), "{m}");
        let (_, _, m) = parse_err(&doc(
            "<ScalarVariable name=\"v\" valueReference=\"1\"><Real/><Integer/></ScalarVariable>\n",
        ));
        assert!(m.contains("two type elements"), "{m}");
        let (_, _, m) = parse_err(&doc(
            "<ScalarVariable name=\"v\" valueReference=\"1\"><Enumeration/></ScalarVariable>\n",
        ));
        assert!(m.contains("\"declaredType\""), "{m}");
        let (_, _, m) = parse_err(&doc("<ScalarVariable name=\"v\" valueReference=\"1\"><Real declaredType=\"T\"/></ScalarVariable>\n"));
        assert!(m.contains("declaredType=\"T\" is not defined"), "{m}");
        let (_, _, m) = parse_err(&doc("<ScalarVariable name=\"v\" valueReference=\"1\"><Real derivative=\"2\"/></ScalarVariable>\n"));
        assert!(
            m.contains("derivative=\"2\" is not the index of a variable (1..=1)"),
            "{m}"
        );

        let (l, _, m) = parse_err(&doc("<ScalarVariable name=\"v\" valueReference=\"1\"><Real/></ScalarVariable>\n<ScalarVariable name=\"v\" valueReference=\"2\"><Real/></ScalarVariable>\n"));
        assert_eq!(l, 4);
        assert!(
            m.contains("duplicate variable name \"v\" (first declared on line 3)"),
            "{m}"
        );

        // model structure indices are checked
        let structure = |s: &str| {
            format!("{HEAD}<ModelVariables><ScalarVariable name=\"v\" valueReference=\"1\" causality=\"output\"><Real/></ScalarVariable></ModelVariables>\n<ModelStructure><Outputs>\n{s}</Outputs></ModelStructure></fmiModelDescription>")
        };
        let (l, c, m) = parse_err(&structure("  <Unknown index=\"2\"/>\n"));
        assert_eq!((l, c), (4, 3));
        assert!(
            m.contains("index=\"2\" is not the index of a variable"),
            "{m}"
        );
        let (_, _, m) = parse_err(&structure("<Unknown index=\"1\" dependencies=\"1 x\"/>\n"));
        assert!(m.contains("\"x\""), "{m}");
        let (_, _, m) = parse_err(&structure("<Unknown/>\n"));
        assert!(m.contains("required attribute \"index\""), "{m}");
    }

    #[test]
    fn root_attributes_and_fmi_version() {
        let (l, c, m) = parse_err(
            "<?xml version=\"1.0\"?>\n <fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\"/>",
        );
        assert_eq!((l, c), (2, 2));
        assert_eq!(
            m,
            "<fmiModelDescription> is missing the required attribute \"guid\""
        );
        let (_, _, m) = parse_err("<fmiModelDescription modelName=\"M\" guid=\"g\"/>");
        assert!(m.contains("\"fmiVersion\""), "{m}");
        let (_, _, m) = parse_err("<fmiModelDescription fmiVersion=\"2.0\" guid=\"g\"/>");
        assert!(m.contains("\"modelName\""), "{m}");
        let (_, _, m) = parse_err("<modelDescription/>");
        assert!(m.contains("expected <fmiModelDescription>"), "{m}");
        let (_, _, m) = parse_err(&format!(
            "{HEAD}<CoSimulation canGetAndSetFMUstate=\"true\"/></fmiModelDescription>"
        ));
        assert!(
            m.contains("<CoSimulation> is missing the required attribute \"modelIdentifier\""),
            "{m}"
        );
        let (_, _, m) = parse_err(&format!("{HEAD}<CoSimulation modelIdentifier=\"M\" canGetAndSetFMUstate=\"yes\"/></fmiModelDescription>"));
        assert!(
            m.contains("canGetAndSetFMUstate=\"yes\" is not a boolean"),
            "{m}"
        );

        // the identifier names the binary: only a C identifier, never a path
        for (element, id) in [
            ("CoSimulation", "../../../tmp/evil"),
            ("CoSimulation", "/usr/lib/evil"),
            ("CoSimulation", "9lives"),
            ("CoSimulation", ""),
            ("CoSimulation", "a.b"),
            ("ModelExchange", "..\\evil"),
        ] {
            let (_, _, m) = parse_err(&format!(
                "{HEAD}<{element} modelIdentifier=\"{id}\"/></fmiModelDescription>"
            ));
            assert!(
                m.contains(&format!(
                    "<{element}> modelIdentifier \"{id}\" is not a C identifier"
                )),
                "{m}"
            );
        }
        for id in ["M", "_m9", "Quarter_Car2"] {
            let md = ModelDescription::parse(
                &format!("{HEAD}<CoSimulation modelIdentifier=\"{id}\"/></fmiModelDescription>"),
                "m.xml",
            )
            .unwrap();
            assert_eq!(md.co_simulation.unwrap().model_identifier, id);
        }

        for version in ["3.0", "1.0"] {
            let xml = format!("<fmiModelDescription fmiVersion=\"{version}\" modelName=\"Old\" instantiationToken=\"x\"/>");
            match ModelDescription::parse(&xml, "Old.fmu/modelDescription.xml") {
                Err(Error::Invalid(m)) => assert_eq!(
                    m,
                    format!("Old.fmu/modelDescription.xml (model \"Old\") is an FMI {version} FMU; cosim runs FMI 2.0 Co-Simulation FMUs")
                ),
                other => panic!("{other:?}"),
            }
        }

        // minimal document: defaults everywhere
        let md =
            ModelDescription::parse(&format!("{HEAD}</fmiModelDescription>"), "m.xml").unwrap();
        assert!(md.co_simulation.is_none());
        assert!(md.variables.is_empty() && md.outputs.is_empty() && md.units.is_empty());
        assert_eq!(md.default_experiment.start_time, None);
        // the error display is file:line:column: message
        let err =
            ModelDescription::parse("<a>\n<b></a>", "X.fmu/modelDescription.xml").unwrap_err();
        assert!(
            err.to_string()
                .starts_with("X.fmu/modelDescription.xml:2:4: "),
            "{err}"
        );
    }
}
