//! The system structure description (`.ssd`): system, components, connectors, connections,
//! parameter bindings, units and the default experiment.

use super::ssv::{parse_parameter_set, parse_units};
use super::*;
use crate::error::Result;
use crate::xml::{self, Ctx, Element};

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
    check_root_namespace(xml, file, NS_SSD)?;
    let what = "<ssd:SystemStructureDescription>";
    let version = cx.required(&root, "version", what)?.to_string();
    let name = cx.required(&root, "name", what)?.to_string();
    let system_el = root.child("System").ok_or_else(|| {
        cx.error(
            &root,
            format!("system structure \"{name}\" has no <ssd:System>"),
        )
    })?;
    if let Some(dicts) = root.child("SignalDictionaries") {
        return Err(unsupported(
            file,
            dicts,
            "signal dictionaries (ssd:SignalDictionaries) are not supported: connect the signals with ssd:Connection",
        ));
    }
    let system = parse_system(&cx, system_el, 0)?;
    let default_experiment = match root.child("DefaultExperiment") {
        Some(el) => DefaultExperiment {
            start_time: cx.real(el, "startTime", "<ssd:DefaultExperiment>")?,
            stop_time: cx.real(el, "stopTime", "<ssd:DefaultExperiment>")?,
            tolerance: None,
            step_size: osp_base_step(&cx, el)?,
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
    let summaries = experiment
        .children_named("Annotations")
        .flat_map(|a| a.children_named("Annotation"))
        .filter(|a| a.attr("type") == Some(SUMMARY_ANNOTATION));
    for annotation in summaries {
        let summary = annotation.child("Summary").ok_or_else(|| {
            cx.error(
                annotation,
                format!("<ssc:Annotation type=\"{SUMMARY_ANNOTATION}\"> has no <Summary>"),
            )
        })?;
        for q in summary.children_named("Quantity") {
            let quantity = parse_quantity(cx, q)?;
            if settings.summary.iter().any(|o| o.name == quantity.name) {
                return Err(cx.error(
                    q,
                    format!("<Quantity>: a second quantity named \"{}\"", quantity.name),
                ));
            }
            settings.summary.push(quantity);
        }
    }
    // the system's own recording includes what its summary quantities read (no Record:
    // every output is recorded already)
    if !settings.record.is_empty() {
        for c in crate::observer::QuantitiesObserver::needed_columns(&settings.summary) {
            if !settings.record.contains(&c) {
                settings.record.push(c);
            }
        }
    }
    Ok(settings)
}

/// One `<Quantity>` of the [`SUMMARY_ANNOTATION`].
fn parse_quantity(cx: &Ctx, q: &Element) -> Result<crate::observer::Quantity> {
    use crate::observer::QuantityKind as K;
    let what = "<Quantity>";
    let kind = cx.required(q, "kind", what)?;
    let column = |key: &str| -> Result<String> {
        let c = cx.required(q, key, what)?.trim();
        if c.is_empty() {
            return Err(cx.error(q, format!("{what}: {key}=\"\" names no column")));
        }
        Ok(c.to_string())
    };
    let number = |key: &str, default: f64, min: f64| -> Result<f64> {
        let v = cx.real(q, key, what)?.unwrap_or(default);
        if !(v.is_finite() && v >= min) {
            return Err(cx.error(
                q,
                format!("{what}: {key}=\"{v}\" must be a finite number >= {min}"),
            ));
        }
        Ok(v)
    };
    let kind = match kind {
        "stopping_distance" | "mean_deceleration" => {
            let (speed, brake) = (column("speed")?, column("brake")?);
            let (level, standstill) = (
                number("level", 0.01, 0.0)?,
                number("standstill", 0.01, 0.0)?,
            );
            if kind == "stopping_distance" {
                K::StoppingDistance {
                    speed,
                    brake,
                    level,
                    standstill,
                }
            } else {
                K::MeanDeceleration {
                    speed,
                    brake,
                    level,
                    standstill,
                }
            }
        }
        "max_ay" => K::MaxAy {
            column: column("column")?,
        },
        "max_lateral_deviation" => K::MaxLateralDeviation {
            column: column("column")?,
        },
        "lap_time" => {
            let length = cx
                .real(q, "length", what)?
                .ok_or_else(|| cx.error(q, format!("{what}: lap_time needs length=\"...\" (m)")))?;
            if !(length.is_finite() && length > 0.0) {
                return Err(cx.error(
                    q,
                    format!("{what}: length=\"{length}\" must be a finite number > 0"),
                ));
            }
            K::LapTime {
                distance: column("distance")?,
                from: number("from", 0.0, f64::MIN)?,
                length,
            }
        }
        other => {
            return Err(cx.error(
                q,
                format!(
                    "{what}: kind=\"{other}\" is not a summary quantity (stopping_distance, \
                     mean_deceleration, max_ay, max_lateral_deviation, lap_time)"
                ),
            ))
        }
    };
    let name = match q.attr("name") {
        Some(n) if n.trim().is_empty() => {
            return Err(cx.error(q, format!("{what}: name=\"\" is empty")))
        }
        Some(n) => n.trim().to_string(),
        None => kind.keyword().to_string(),
    };
    Ok(crate::observer::Quantity { name, kind })
}

/// Deeper nesting than this is refused (a recursion limit, far beyond what tools write).
const MAX_DEPTH: usize = 64;

fn parse_system(cx: &Ctx, el: &Element, depth: usize) -> Result<System> {
    let name = cx.required(el, "name", "<ssd:System>")?.to_string();
    if depth > MAX_DEPTH {
        return Err(cx.error(
            el,
            format!("system \"{name}\" is nested more than {MAX_DEPTH} levels deep"),
        ));
    }
    let connectors = parse_connectors(cx, el)?;
    let mut components: Vec<Component> = Vec::new();
    let mut systems: Vec<System> = Vec::new();
    for elements in el.children_named("Elements") {
        for child in &elements.children {
            let (element, line) = match child.name.as_str() {
                "Component" => {
                    let component = parse_component(cx, child)?;
                    let e = (component.name.clone(), component.line);
                    components.push(component);
                    e
                }
                "System" => {
                    let system = parse_system(cx, child, depth + 1)?;
                    let e = (system.name.clone(), system.line);
                    systems.push(system);
                    e
                }
                "SignalDictionaryReference" => {
                    let inner = child.attr("name").unwrap_or("(unnamed)");
                    return Err(unsupported(
                        cx.file,
                        child,
                        format_args!(
                            "system \"{name}\": signal dictionary reference \"{inner}\": signal dictionaries are not supported (connect the signals with ssd:Connection)"
                        ),
                    ));
                }
                _ => continue, // annotations, vendor extensions
            };
            let mut same = components
                .iter()
                .map(|c| (&c.name, c.line))
                .chain(systems.iter().map(|s| (&s.name, s.line)))
                .filter(|(n, _)| **n == element)
                .map(|(_, l)| l);
            if let (Some(first), Some(_)) = (same.next(), same.next()) {
                let first = first.min(line);
                return Err(cx.error(
                    child,
                    format!(
                        "system \"{name}\" has two elements named \"{element}\" (first on line {first})"
                    ),
                ));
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
        systems,
        connections,
        parameter_bindings,
        line: el.line,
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
    let kind = kind_str.trim().parse::<ConnectorKind>().map_err(|_| {
        cx.error(
            el,
            format!(
                "{what}: kind=\"{kind_str}\" is not one of {}",
                <ConnectorKind as strum::VariantNames>::VARIANTS.join(", ")
            ),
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
        isolate: el
            .children_named("Annotations")
            .flat_map(|a| a.children_named("Annotation"))
            .any(|a| a.attr("type") == Some(ISOLATE_ANNOTATION)),
        model_exchange: el
            .children_named("Annotations")
            .flat_map(|a| a.children_named("Annotation"))
            .any(|a| a.attr("type") == Some(MODEL_EXCHANGE_ANNOTATION)),
        step_size: osp_step_size_hint(cx, el, &what)?,
        package: None,
        line: el.line,
        name,
    })
}

/// The `ssc:Annotation`s of type [`OSP_ANNOTATION`] under `owner`'s `ssd:Annotations`.
fn osp_annotations(owner: &Element) -> impl Iterator<Item = &Element> {
    owner
        .children_named("Annotations")
        .flat_map(|a| a.children_named("Annotation"))
        .filter(|a| a.attr("type") == Some(OSP_ANNOTATION))
}

fn positive_step(cx: &Ctx, el: &Element, key: &str, what: &str) -> Result<Option<f64>> {
    match cx.real(el, key, what)? {
        Some(v) if !(v.is_finite() && v > 0.0) => Err(cx.error(
            el,
            format!("{what}: {key}=\"{v}\" must be a finite number > 0"),
        )),
        v => Ok(v),
    }
}

/// A component's own step size as libcosim reads it: `<osp:StepSizeHint value="0.01"/>` in
/// its OSP annotation.
fn osp_step_size_hint(cx: &Ctx, el: &Element, what: &str) -> Result<Option<f64>> {
    let mut step = None;
    for a in osp_annotations(el) {
        for hint in a.children_named("StepSizeHint") {
            let w = format!("{what}: <osp:StepSizeHint>");
            step = Some(
                positive_step(cx, hint, "value", &w)?
                    .ok_or_else(|| cx.error(hint, format!("{w} has no value")))?,
            );
        }
    }
    Ok(step)
}

/// The base step of the OSP annotation on the default experiment:
/// `<osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.01"/></osp:Algorithm>`.
fn osp_base_step(cx: &Ctx, experiment: &Element) -> Result<Option<f64>> {
    let mut step = None;
    for a in osp_annotations(experiment) {
        for algorithm in a.children_named("Algorithm") {
            for fixed in algorithm.children_named("FixedStepAlgorithm") {
                step = positive_step(cx, fixed, "baseStepSize", "<osp:FixedStepAlgorithm>")?;
            }
        }
    }
    Ok(step)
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
    let mapping = match el.child("ParameterMapping") {
        Some(m) => Some(super::ssm::parse_binding_mapping(cx, m)?),
        None => None,
    };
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
            mapping,
            line: el.line,
        }),
    }
}

fn parse_connection(cx: &Ctx, el: &Element) -> Result<Connection> {
    let what = "<ssd:Connection>";
    let element = |key: &str| {
        el.attr(key)
            .map(str::trim)
            .filter(|s| !s.is_empty())
            .map(str::to_string)
    };
    let transformation = parse_transformation(cx, el, "connection")?;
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

/// The transformation child of a connection or mapping entry (`what` in messages), if any.
pub(super) fn parse_transformation(
    cx: &Ctx,
    el: &Element,
    what: &str,
) -> Result<Option<Transformation>> {
    let mut transformation = None;
    for child in &el.children {
        let twhat = format!("<ssc:{}>", child.name);
        let t = match child.name.as_str() {
            "LinearTransformation" => Transformation::Linear {
                factor: cx.real(child, "factor", &twhat)?.unwrap_or(1.0),
                offset: cx.real(child, "offset", &twhat)?.unwrap_or(0.0),
            },
            "BooleanMappingTransformation" => {
                Transformation::BooleanMapping(map_entries(cx, child, &twhat, |e, key| {
                    cx.required(e, key, &twhat)?;
                    Ok(cx.boolean(e, key, &twhat)?.expect("present"))
                })?)
            }
            "IntegerMappingTransformation" => {
                Transformation::IntegerMapping(map_entries(cx, child, &twhat, |e, key| {
                    cx.required_number::<i64>(e, key, &twhat, "an integer")
                })?)
            }
            "EnumerationMappingTransformation" => {
                Transformation::EnumerationMapping(map_entries(cx, child, &twhat, |e, key| {
                    Ok(cx.required(e, key, &twhat)?.trim().to_string())
                })?)
            }
            n if n.ends_with("Transformation") => Transformation::Other(n.to_string()),
            _ => continue, // geometry, annotations
        };
        if transformation.is_some() {
            return Err(cx.error(child, format!("{what} has two transformations")));
        }
        transformation = Some(t);
    }
    Ok(transformation)
}

/// The `ssc:MapEntry` (source, target) pairs of a mapping transformation; a source given
/// twice is refused (the table would be ambiguous).
fn map_entries<T: PartialEq + std::fmt::Debug>(
    cx: &Ctx,
    el: &Element,
    what: &str,
    value: impl Fn(&Element, &str) -> Result<T>,
) -> Result<Vec<(T, T)>> {
    let mut out: Vec<(T, T)> = Vec::new();
    for e in el.children_named("MapEntry") {
        let (source, target) = (value(e, "source")?, value(e, "target")?);
        if out.iter().any(|(s, _)| *s == source) {
            return Err(cx.error(e, format!("{what}: source {source:?} is mapped twice")));
        }
        out.push((source, target));
    }
    if out.is_empty() {
        return Err(cx.error(el, format!("{what} has no <ssc:MapEntry>")));
    }
    Ok(out)
}
