//! FMI 2.0 `modelDescription.xml`: the variables, capabilities, units and model structure of an FMU.
//!
//! [`ModelDescription::parse`] reads any FMI 2.0 model description (Co-Simulation and/or Model
//! Exchange). Malformed XML and schema violations are reported as [`Error::Parse`] with the
//! 1-based line and column of the offending markup; an FMU of another FMI version is refused with
//! [`Error::Invalid`]. Elements the master does not need (vendor annotations, source files,
//! derivatives of the model structure, ...) are skipped.

use std::collections::HashMap;

use crate::error::{Error, Result};
use crate::xml::{self, Ctx, Element};
use strum::VariantNames;

/// The variable attributes of the shared FMI vocabulary, spelled as in the XML.
pub use fmi_standard::fmi2::{Causality, Initial, ScalarType as VarType, Variability};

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
        fmi_standard::fmi2::rules::effective_initial(self.causality, self.variability, self.initial)
    }
}

/// The `<ModelExchange>` element (missing boolean attributes are `false`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ModelExchange {
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    pub completed_integrator_step_not_needed: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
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
    pub model_exchange: Option<ModelExchange>,
    /// `numberOfEventIndicators` (0 when absent)
    pub number_of_event_indicators: usize,
    pub default_experiment: DefaultExperiment,
    pub units: Vec<Unit>,
    pub variables: Vec<ScalarVariable>,
    pub outputs: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
    /// `<ModelStructure><Derivatives>`: the state derivatives, in the order of the continuous
    /// states vector (FMI 2.0 3.2.2: the states are the variables they are derivatives of)
    pub derivatives: Vec<Unknown>,
    pub log_categories: Vec<String>,
    /// FMI 3.0 only: the exact types, array elements and capabilities ([`fmi3`]).
    pub fmi3: Option<std::sync::Arc<fmi3::Fmi3Extra>>,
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
        if fmi_version.starts_with("3.") {
            return fmi3::parse(&root, &cx, file, fmi_version);
        }
        if !fmi_version.starts_with("2.") {
            let model = match root.attr("modelName") {
                Some(name) => format!(" (model \"{name}\")"),
                None => String::new(),
            };
            return Err(Error::invalid(format!(
                "{file}{model} is an FMI {fmi_version} FMU; cosim runs FMI 2.0 and 3.0 Co-Simulation FMUs"
            )));
        }
        let model_name = cx.required(&root, "modelName", what)?.to_string();
        let guid = cx.required(&root, "guid", what)?.to_string();
        let description = root.attr("description").map(str::to_string);
        let generation_tool = root.attr("generationTool").map(str::to_string);

        let co_simulation = match root.child("CoSimulation") {
            Some(el) => Some(interfaces::parse_co_simulation(&cx, el, &interfaces::FMI2)?),
            None => None,
        };
        let model_exchange = match root.child("ModelExchange") {
            Some(el) => Some(interfaces::parse_model_exchange(
                &cx,
                el,
                &interfaces::FMI2,
            )?),
            None => None,
        };
        let number_of_event_indicators = cx
            .number::<usize>(
                &root,
                "numberOfEventIndicators",
                what,
                "an unsigned integer",
            )?
            .unwrap_or(0);

        let units = parse_units(&cx, &root)?;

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

        let log_categories = parse_log_categories(&cx, &root)?;
        let default_experiment = parse_default_experiment(&cx, &root)?;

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
        let mut derivatives = Vec::new();
        if let Some(structure) = root.child("ModelStructure") {
            for list in structure.children_named("Derivatives") {
                for el in list.children_named("Unknown") {
                    let unknown = parse_unknown(&cx, el, variables.len(), "Derivatives")?;
                    // the state is what the derivative is the derivative of
                    let var = &variables[unknown.index - 1];
                    if var.derivative.is_none() {
                        return Err(cx.error(
                            el,
                            format!(
                                "<Derivatives> lists variable \"{}\", which has no derivative attribute (FMI 2.0 3.2.2: a derivative names its state)",
                                var.name
                            ),
                        ));
                    }
                    derivatives.push(unknown);
                }
            }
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
            number_of_event_indicators,
            default_experiment,
            units,
            variables,
            outputs,
            initial_unknowns,
            derivatives,
            log_categories,
            fmi3: None,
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

/// `<UnitDefinitions>` (alike in FMI 2.0 and 3.0, as are the next two).
fn parse_units(cx: &Ctx, root: &Element) -> Result<Vec<Unit>> {
    let mut units = Vec::new();
    for defs in root.children_named("UnitDefinitions") {
        for el in defs.children_named("Unit") {
            units.push(parse_unit(cx, el)?);
        }
    }
    Ok(units)
}

/// `<LogCategories>`: the names.
fn parse_log_categories(cx: &Ctx, root: &Element) -> Result<Vec<String>> {
    let mut log_categories = Vec::new();
    for cats in root.children_named("LogCategories") {
        for el in cats.children_named("Category") {
            log_categories.push(cx.required(el, "name", "<Category>")?.to_string());
        }
    }
    Ok(log_categories)
}

fn parse_default_experiment(cx: &Ctx, root: &Element) -> Result<DefaultExperiment> {
    Ok(match root.child("DefaultExperiment") {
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
        if let Ok(ty) = child.name.parse::<VarType>() {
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

/// An enumerated attribute of a variable (`causality`, `variability`, `initial`), None when
/// absent; a value that is none of `T`'s (nor of `also`, listed after them) is refused.
fn enum_attr<T: std::str::FromStr + VariantNames>(
    cx: &Ctx,
    el: &Element,
    key: &str,
    what: &str,
    also: &str,
) -> Result<Option<T>> {
    let Some(s) = el.attr(key) else {
        return Ok(None);
    };
    match s.trim().parse::<T>() {
        Ok(v) => Ok(Some(v)),
        Err(_) => Err(cx.error(
            el,
            format!(
                "{what}: {key}=\"{s}\" is not one of {}{also}",
                T::VARIANTS.join(", ")
            ),
        )),
    }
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
    let causality = enum_attr(cx, el, "causality", &what, "")?.unwrap_or(Causality::Local);
    let variability =
        enum_attr(cx, el, "variability", &what, "")?.unwrap_or(Variability::Continuous);
    let initial = enum_attr::<Initial>(cx, el, "initial", &what, "")?;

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

pub mod fmi3;
mod interfaces;

#[cfg(test)]
mod tests;
