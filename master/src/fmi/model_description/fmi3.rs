//! FMI 3.0 `modelDescription.xml`, read into the same [`ModelDescription`] as FMI 2.0.
//!
//! The master moves values in four kinds (Real, Integer, Boolean, String: [`VarType`]); every
//! FMI 3.0 type travels in the one that holds all its values exactly ([`Fmi3Type::carrier`]):
//! Float32/Float64 as Real, Int8..Int32, UInt8, UInt16 and Enumeration as Integer, UInt32, Int64
//! and UInt64 as their decimal text and Binary as hexadecimal text (both String). The exact type
//! of each variable is kept in [`Fmi3Extra`], so that the FMI 3.0 instance calls the right
//! `fmi3Get*`/`fmi3Set*` and checks ranges. An array with fixed dimensions becomes one variable
//! per element, `name[i]` (1-based, row-major, `name[i,j]` for two dimensions). The master's
//! value reference of an FMI 3.0 variable is its position in [`ModelDescription::variables`];
//! the FMU's own is in [`Fmi3Var::vr`].
//!
//! Model Exchange: `<ModelExchange>`, the `derivative` attributes and `<ModelStructure>`'s
//! `<ContinuousStateDerivative>` and `<EventIndicator>` fill the same fields as FMI 2.0's
//! (`model_exchange`, `ScalarVariable::derivative`, `derivatives`,
//! `number_of_event_indicators`), element by element for arrays.
//!
//! `<Alias>` children: further names of a variable, appended as master variables of their own
//! (see [`alias`]).
//!
//! Refused, each with one line naming the feature: clocks, Scheduled Execution, dimensions that
//! are not fixed.

use std::collections::HashMap;
use std::sync::Arc;

mod alias;
mod connect;
mod interfaces;
mod types;

pub use connect::connectable;
use interfaces::{parse_co_simulation, parse_model_exchange};
pub use types::{Fmi3Capabilities, Fmi3Extra, Fmi3Type, Fmi3Var};

use super::{
    enum_attr, parse_default_experiment, parse_log_categories, parse_units, Causality,
    CoSimulation, Initial, ModelDescription, ModelExchange, ScalarVariable, StartValue, Unknown,
    VarType, Variability,
};
use crate::error::{Error, Result};
use crate::xml::{Ctx, Element};

/// The type definitions (`<Float64Type>`, `<EnumerationType>`, ...) a variable may declare.
struct TypeDef {
    ty: Fmi3Type,
    unit: Option<String>,
    display_unit: Option<String>,
    min: Option<f64>,
    max: Option<f64>,
    nominal: Option<f64>,
    items: Vec<(String, i32)>,
}

/// The most scalar variables (elements of arrays counted one by one) one description may have.
pub const MAX_ELEMENTS: usize = 1_000_000;

fn refuse(file: &str, model: &str, what: String) -> Error {
    Error::invalid(format!("{file} (model \"{model}\"): {what}"))
}

/// Read an FMI 3.0 description whose root element is `root`.
pub(super) fn parse(
    root: &Element,
    cx: &Ctx,
    file: &str,
    version: String,
) -> Result<ModelDescription> {
    let what = "<fmiModelDescription>";
    let model_name = cx.required(root, "modelName", what)?.to_string();
    let guid = cx.required(root, "instantiationToken", what)?.to_string();
    let description = root.attr("description").map(str::to_string);
    let generation_tool = root.attr("generationTool").map(str::to_string);

    let mut capabilities = Fmi3Capabilities {
        has_model_exchange: root.child("ModelExchange").is_some(),
        ..Default::default()
    };
    let co_simulation = match root.child("CoSimulation") {
        Some(el) => Some(parse_co_simulation(cx, el, &mut capabilities)?),
        None => None,
    };
    let model_exchange = match root.child("ModelExchange") {
        Some(el) => Some(parse_model_exchange(cx, el, &mut capabilities)?),
        None => None,
    };
    if co_simulation.is_none() && model_exchange.is_none() {
        let offered = if root.child("ScheduledExecution").is_some() {
            "Scheduled Execution only"
        } else {
            "no interface"
        };
        return Err(refuse(
            file,
            &model_name,
            format!("an FMI 3.0 FMU with {offered}; cosim imports FMI 3.0 Co-Simulation and Model Exchange (Scheduled Execution is not supported)"),
        ));
    }

    let units = parse_units(cx, root)?;

    let mut types: HashMap<String, TypeDef> = HashMap::new();
    for defs in root.children_named("TypeDefinitions") {
        for el in &defs.children {
            let Some(base) = el.name.strip_suffix("Type") else {
                continue;
            };
            let name = cx
                .required(el, "name", &format!("<{}>", el.name))?
                .to_string();
            if base == "Clock" {
                return Err(refuse(
                    file,
                    &model_name,
                    format!("cosim does not support FMI 3.0 clocks (type definition \"{name}\")"),
                ));
            }
            let Some(ty) = Fmi3Type::from_name(base) else {
                return Err(cx.error(
                    el,
                    format!("<{}> is not an FMI 3.0 type definition", el.name),
                ));
            };
            let twhat = format!("type definition \"{name}\"");
            let mut def = TypeDef {
                ty,
                unit: el.attr("unit").map(str::to_string),
                display_unit: el.attr("displayUnit").map(str::to_string),
                min: number_attr(cx, el, "min", &twhat)?,
                max: number_attr(cx, el, "max", &twhat)?,
                nominal: cx.real(el, "nominal", &twhat)?,
                items: Vec::new(),
            };
            for item in el.children_named("Item") {
                let iname = cx.required(item, "name", &twhat)?.to_string();
                let value = cx.required_number::<i32>(item, "value", &twhat, "a 32-bit integer")?;
                def.items.push((iname, value));
            }
            types.insert(name, def);
        }
    }

    let log_categories = parse_log_categories(cx, root)?;
    let default_experiment = parse_default_experiment(cx, root)?;

    // First pass: every FMU variable with its type and vr (dimensions may name any of them).
    let decls: Vec<&Element> = root
        .children_named("ModelVariables")
        .flat_map(|v| v.children.iter())
        .collect();
    let mut by_vr: HashMap<u32, usize> = HashMap::new();
    let mut decl_vrs = Vec::with_capacity(decls.len());
    for (k, el) in decls.iter().enumerate() {
        let name = cx.required(el, "name", &format!("<{}>", el.name))?;
        if el.name == "Clock" {
            return Err(refuse(
                file,
                &model_name,
                format!("cosim does not support FMI 3.0 clocks (variable \"{name}\")"),
            ));
        }
        if Fmi3Type::from_name(&el.name).is_none() {
            return Err(cx.error(
                el,
                format!(
                    "variable \"{name}\" has the unknown type <{}> (FMI 3.0 types: {}, Clock)",
                    el.name,
                    Fmi3Type::ALL.map(|t| t.as_str()).join(", ")
                ),
            ));
        }
        if el.attr("clocks").is_some() {
            return Err(refuse(
                file,
                &model_name,
                format!("cosim does not support FMI 3.0 clocks (variable \"{name}\" is clocked)"),
            ));
        }
        let vr =
            cx.required_number::<u32>(el, "valueReference", name, "an unsigned 32-bit integer")?;
        if let Some(first) = by_vr.insert(vr, k) {
            let other = decls[first].attr("name").unwrap_or("?");
            return Err(cx.error(
                el,
                format!("variable \"{name}\": valueReference {vr} is also \"{other}\"'s"),
            ));
        }
        decl_vrs.push(vr);
    }

    let mut variables = Vec::new();
    let mut vars = Vec::new();
    let mut first_of: HashMap<u32, (usize, usize)> = HashMap::new(); // FMU vr -> master range
    let mut arrays = 0;
    let mut names: HashMap<String, usize> = HashMap::new();
    for el in &decls {
        let ty = Fmi3Type::from_name(&el.name).expect("checked above");
        let name = el.attr("name").expect("checked above").to_string();
        let what = format!("variable \"{name}\"");
        let vr =
            cx.required_number::<u32>(el, "valueReference", &what, "an unsigned 32-bit integer")?;
        let structural = el.attr("causality") == Some("structuralParameter");
        let causality = if structural {
            Causality::Parameter
        } else {
            enum_attr(cx, el, "causality", &what, ", structuralParameter")?
                .unwrap_or(Causality::Local)
        };
        // FMI 3.0: continuous is the default of Float32/Float64 only
        let variability = enum_attr(cx, el, "variability", &what, "")?.unwrap_or(
            if matches!(ty, Fmi3Type::Float32 | Fmi3Type::Float64) {
                Variability::Continuous
            } else {
                Variability::Discrete
            },
        );
        let initial = enum_attr::<Initial>(cx, el, "initial", &what, "")?;
        let declared_type = el.attr("declaredType").map(str::to_string);
        let declared = match &declared_type {
            Some(dt) => {
                let def = types.get(dt).ok_or_else(|| {
                    cx.error(
                        el,
                        format!(
                            "{what}: declaredType=\"{dt}\" is not defined in <TypeDefinitions>"
                        ),
                    )
                })?;
                if def.ty != ty {
                    return Err(cx.error(
                        el,
                        format!(
                            "{what}: declaredType=\"{dt}\" is a {} type, not {ty}",
                            def.ty
                        ),
                    ));
                }
                Some(def)
            }
            None if ty == Fmi3Type::Enumeration => {
                return Err(cx.error(
                    el,
                    format!("{what} is missing the required attribute \"declaredType\""),
                ))
            }
            None => None,
        };

        // dimensions: fixed sizes, or the start value of a structural parameter
        let mut dims: Vec<usize> = Vec::new();
        for d in el.children_named("Dimension") {
            let dwhat = format!("{what} <Dimension>");
            let size = if let Some(start) =
                cx.number::<u64>(d, "start", &dwhat, "an unsigned integer")?
            {
                start
            } else if let Some(dvr) =
                cx.number::<u32>(d, "valueReference", &dwhat, "a value reference")?
            {
                let sp = by_vr.get(&dvr).map(|&k| decls[k]).ok_or_else(|| {
                    cx.error(d, format!("{dwhat}: valueReference {dvr} is no variable's"))
                })?;
                let sp_name = sp.attr("name").unwrap_or("?").to_string();
                let fixed = sp.attr("causality") == Some("structuralParameter")
                    || sp.attr("variability") == Some("constant");
                let start = sp.attr("start").and_then(|s| s.trim().parse::<u64>().ok());
                match (fixed, start) {
                    (true, Some(n)) => n,
                    _ => {
                        return Err(cx.error(
                            d,
                            format!("{dwhat}: the size is \"{sp_name}\", which is not a structural parameter or constant with a start value; cosim supports arrays with fixed dimensions only"),
                        ))
                    }
                }
            } else {
                return Err(cx.error(d, format!("{dwhat} has neither start nor valueReference")));
            };
            dims.push(size as usize);
        }
        if !dims.is_empty() {
            arrays += 1;
        }
        // checked: a description could multiply its dimensions past usize
        let count = match dims.iter().try_fold(1usize, |n, &d| n.checked_mul(d)) {
            Some(n) if n <= MAX_ELEMENTS.saturating_sub(variables.len()) => n,
            _ => {
                return Err(cx.error(
                    el,
                    format!("{what} brings the elements of all variables past {MAX_ELEMENTS}, more than cosim takes"),
                ))
            }
        };

        // start values: one per element (space separated for arrays; String and Binary (hex) in <Start> children)
        let starts: Vec<String> = if matches!(ty, Fmi3Type::String | Fmi3Type::Binary) {
            el.children_named("Start")
                .filter_map(|s| s.attr("value").map(str::to_string))
                .collect()
        } else if let Some(s) = el.attr("start") {
            if dims.is_empty() {
                vec![s.trim().to_string()]
            } else {
                s.split_ascii_whitespace().map(str::to_string).collect()
            }
        } else {
            Vec::new()
        };
        if !starts.is_empty() && starts.len() != count && !(starts.len() == 1 && count >= 1) {
            return Err(cx.error(
                el,
                format!("{what}: {} start values for {count} elements", starts.len()),
            ));
        }

        let line = el.line;
        let unit = el
            .attr("unit")
            .map(str::to_string)
            .or_else(|| declared.and_then(|d| d.unit.clone()));
        let display_unit = el
            .attr("displayUnit")
            .map(str::to_string)
            .or_else(|| declared.and_then(|d| d.display_unit.clone()));
        let min = number_attr(cx, el, "min", &what)?.or(declared.and_then(|d| d.min));
        let max = number_attr(cx, el, "max", &what)?.or(declared.and_then(|d| d.max));
        let nominal = cx
            .real(el, "nominal", &what)?
            .or(declared.and_then(|d| d.nominal));
        let enum_items = declared.map(|d| d.items.clone()).unwrap_or_default();
        first_of.insert(vr, (variables.len(), count));
        for k in 0..count {
            let element_name = if dims.is_empty() {
                name.clone()
            } else {
                let mut rest = k;
                let mut idx = vec![0; dims.len()];
                for (j, &n) in dims.iter().enumerate().rev() {
                    idx[j] = rest % n.max(1) + 1;
                    rest /= n.max(1);
                }
                let idx: Vec<String> = idx.iter().map(|i| i.to_string()).collect();
                format!("{name}[{}]", idx.join(","))
            };
            if let Some(&first) = names.get(&element_name) {
                return Err(cx.error(
                    el,
                    format!("duplicate variable name \"{element_name}\" (first declared on line {first})"),
                ));
            }
            names.insert(element_name.clone(), line);
            let start_text = starts.get(k).or(if starts.len() == 1 {
                starts.first()
            } else {
                None
            });
            let start = match start_text {
                Some(s) => Some(start_value(cx, el, ty, s, &what)?),
                None => None,
            };
            variables.push(ScalarVariable {
                name: element_name,
                value_reference: variables.len() as u32,
                description: el.attr("description").map(str::to_string),
                causality,
                variability,
                initial,
                ty: ty.carrier(),
                declared_type: declared_type.clone(),
                unit: unit.clone(),
                display_unit: display_unit.clone(),
                start,
                min,
                max,
                nominal,
                derivative: None,
                line,
                enum_items: enum_items.clone(),
            });
            vars.push(Fmi3Var {
                ty,
                vr,
                element: (!dims.is_empty()).then_some((k, count)),
                structural,
                sizes: Vec::new(),
                alias_of: None,
            });
        }
    }
    // which arrays each structural parameter sizes (declared before or after them)
    for el in &decls {
        let name = el.attr("name").unwrap_or("?").to_string();
        for d in el.children_named("Dimension") {
            if let Some(dvr) = d
                .attr("valueReference")
                .and_then(|v| v.trim().parse::<u32>().ok())
            {
                if let Some(&(m, 1..)) = first_of.get(&dvr) {
                    if let Some(v) = vars.get_mut(m).filter(|v| !v.sizes.contains(&name)) {
                        v.sizes.push(name.clone());
                    }
                }
            }
        }
    }

    // <ModelStructure>: value references, mapped to the elements' 1-based indices
    let mut outputs = Vec::new();
    let mut derivatives = Vec::new();
    let mut initial_unknowns = Vec::new();
    let mut event_indicators = Vec::new();
    if let Some(structure) = root.child("ModelStructure") {
        for (tag, list) in [
            ("Output", &mut outputs),
            ("ContinuousStateDerivative", &mut derivatives),
            ("InitialUnknown", &mut initial_unknowns),
            ("EventIndicator", &mut event_indicators),
        ] {
            for el in structure.children_named(tag) {
                let uwhat = format!("<{tag}>");
                let vr =
                    cx.required_number::<u32>(el, "valueReference", &uwhat, "a value reference")?;
                let &(first, count) = first_of.get(&vr).ok_or_else(|| {
                    cx.error(el, format!("{uwhat}: valueReference {vr} is no variable's"))
                })?;
                let dependencies = match el.attr("dependencies") {
                    None => None,
                    Some(text) => {
                        let mut deps = Vec::new();
                        for word in text.split_ascii_whitespace() {
                            let (f, c) = word
                                .parse::<u32>()
                                .ok()
                                .and_then(|d| first_of.get(&d).copied())
                                .ok_or_else(|| {
                                    cx.error(el, format!("{uwhat} valueReference {vr}: dependencies has \"{word}\", which is no variable's value reference"))
                                })?;
                            deps.extend((f..f + c).map(|i| i + 1));
                        }
                        Some(deps)
                    }
                };
                for i in first..first + count {
                    list.push(Unknown {
                        index: i + 1,
                        dependencies: dependencies.clone(),
                    });
                }
            }
        }
    }

    // derivative="vr": each element of a derivative names the same element of its state
    for (el, &vr) in decls.iter().zip(&decl_vrs) {
        let Some(text) = el.attr("derivative") else {
            continue;
        };
        let name = el.attr("name").unwrap_or("?");
        let &(first, count) = first_of.get(&vr).expect("every declaration is mapped");
        let state = text
            .trim()
            .parse::<u32>()
            .ok()
            .and_then(|s| first_of.get(&s).copied());
        let Some((state_first, state_count)) = state else {
            return Err(cx.error(
                el,
                format!(
                    "variable \"{name}\": derivative=\"{text}\" is no variable's value reference"
                ),
            ));
        };
        if count == 0 && state_count == 0 {
            continue;
        }
        if state_count != count || vars[state_first].ty.carrier() != VarType::Real {
            return Err(cx.error(
                el,
                format!("variable \"{name}\": derivative=\"{text}\" names \"{}\", which is not a float variable of {count} element(s)", variables[state_first].name),
            ));
        }
        for k in 0..count {
            variables[first + k].derivative = Some((state_first + k + 1) as u32);
        }
    }
    if model_exchange.is_some() {
        for d in &derivatives {
            if variables[d.index - 1].derivative.is_none() {
                return Err(refuse(
                    file,
                    &model_name,
                    format!("<ContinuousStateDerivative> \"{}\" has no derivative attribute naming its state", variables[d.index - 1].name),
                ));
            }
        }
    }

    alias::add_aliases(
        cx,
        &decls,
        &decl_vrs,
        &first_of,
        &mut names,
        &mut variables,
        &mut vars,
        [&mut outputs, &mut initial_unknowns, &mut derivatives],
    )?;

    let md = ModelDescription {
        fmi_version: version,
        model_name,
        guid,
        description,
        generation_tool,
        co_simulation,
        model_exchange,
        derivatives,
        number_of_event_indicators: event_indicators.len(),
        default_experiment,
        units,
        variables,
        outputs,
        initial_unknowns,
        log_categories,
        fmi3: Some(Arc::new(Fmi3Extra {
            vars,
            capabilities,
            arrays,
        })),
    };
    Ok(md)
}

/// min/max of any numeric type as f64 (integers: exact up to 2^53).
fn number_attr(cx: &Ctx, el: &Element, key: &str, what: &str) -> Result<Option<f64>> {
    match el.attr(key) {
        None => Ok(None),
        Some(v) => {
            let t = v.trim();
            t.parse::<f64>()
                .map(Some)
                .map_err(|_| cx.error(el, format!("{what}: {key}=\"{v}\" is not a number")))
        }
    }
}

/// A start value in the variable's carrier.
fn start_value(cx: &Ctx, el: &Element, ty: Fmi3Type, s: &str, what: &str) -> Result<StartValue> {
    let bad = |kind: &str| cx.error(el, format!("{what}: start=\"{s}\" is not {kind}"));
    Ok(match ty {
        Fmi3Type::Float32 | Fmi3Type::Float64 => {
            StartValue::Real(s.parse::<f64>().map_err(|_| bad("a number"))?)
        }
        Fmi3Type::Boolean => StartValue::Boolean(match s {
            "true" | "1" => true,
            "false" | "0" => false,
            _ => return Err(bad("a boolean")),
        }),
        Fmi3Type::String => StartValue::String(s.to_string()),
        Fmi3Type::Binary => {
            let hex = s.strip_prefix("0x").unwrap_or(s);
            if !hex.len().is_multiple_of(2) || !hex.bytes().all(|b| b.is_ascii_hexdigit()) {
                return Err(bad("hexadecimal bytes"));
            }
            StartValue::String(hex.to_ascii_lowercase())
        }
        _ => {
            let (lo, hi) = ty.int_range().expect("an integer type");
            let v = s.parse::<i128>().ok().filter(|v| (lo..=hi).contains(v));
            let v = v.ok_or_else(|| bad(&format!("an {ty} ({lo}..={hi})")))?;
            if ty.is_wide_integer() {
                StartValue::String(v.to_string())
            } else {
                StartValue::Integer(v as i32)
            }
        }
    })
}

/// Whether a modelDescription.xml's root element declares FMI 3 (a cheap look, no parse).
pub fn declares_fmi3(xml: &str) -> bool {
    let Some(start) = xml.find("<fmiModelDescription") else {
        return false;
    };
    let head = &xml[start..];
    let head = &head[..head.find('>').unwrap_or(head.len())];
    ["fmiVersion=\"3.", "fmiVersion='3."]
        .iter()
        .any(|p| head.contains(p))
        || head.contains("fmiVersion = \"3.")
}

#[cfg(test)]
mod tests;
