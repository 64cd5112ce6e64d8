//! Parameter values (`.ssv`, or inline `ssv:ParameterSet` in an SSD) and SSP units.

use super::*;
use crate::error::Result;
use crate::fmi::model_description::parse_base_unit;
use crate::xml::{self, Ctx, Element};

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
    check_root_namespace(xml, file, NS_SSV)?;
    parse_parameter_set(&cx, &root)
}

pub(super) fn parse_parameter_set(cx: &Ctx, el: &Element) -> Result<ParameterSet> {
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

pub(super) fn parse_units(cx: &Ctx, units: Option<&Element>) -> Result<Vec<SspUnit>> {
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
