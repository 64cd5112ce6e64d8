//! Parameter mappings (`.ssm`, or inline `ssm:ParameterMapping` in an SSD's
//! `ssd:ParameterMapping`): which parameter of a parameter set gives the value of which
//! parameter of the bound system or component, through which transformation.

use super::ssd::parse_transformation;
use super::*;
use crate::error::Result;
use crate::xml::{self, Ctx, Element};

/// Parses an SSP 1.0 parameter mapping file (root `ssm:ParameterMapping`).
pub fn parse_ssm(xml: &str, file: &str) -> Result<Vec<MappingEntry>> {
    let root = xml::parse(xml, file)?;
    let cx = Ctx { file };
    if root.name != "ParameterMapping" {
        return Err(cx.error(
            &root,
            format!(
                "expected <ssm:ParameterMapping> as the root element, found <{}>",
                root.name
            ),
        ));
    }
    check_root_namespace(xml, file, NS_SSM)?;
    parse_entries(&cx, &root)
}

/// The entries of an `ssm:ParameterMapping` element.
fn parse_entries(cx: &Ctx, el: &Element) -> Result<Vec<MappingEntry>> {
    let mut entries: Vec<MappingEntry> = Vec::new();
    for e in el.children_named("MappingEntry") {
        let what = "<ssm:MappingEntry>";
        let source = cx.required(e, "source", what)?.trim().to_string();
        let target = cx.required(e, "target", what)?.trim().to_string();
        if target.is_empty() {
            return Err(cx.error(e, format!("{what}: target=\"\" names no parameter")));
        }
        // one target mapped twice: which value wins would depend on the file's order
        if let Some(first) = entries.iter().find(|f| f.target == target) {
            return Err(cx.error(
                e,
                format!(
                    "{what}: target \"{target}\" is mapped twice (first on line {})",
                    first.line
                ),
            ));
        }
        entries.push(MappingEntry {
            transformation: parse_transformation(cx, e, &format!("mapping entry \"{target}\""))?,
            suppress_unit_conversion: cx
                .boolean(e, "suppressUnitConversion", what)?
                .unwrap_or(false),
            source,
            target,
            line: e.line,
        });
    }
    Ok(entries)
}

/// An `ssd:ParameterMapping` of a parameter binding: `source` (an `.ssm`, loaded later by
/// [`SspPackage::open`]) or an inline `ssm:ParameterMapping`.
pub(super) fn parse_binding_mapping(cx: &Ctx, el: &Element) -> Result<ParameterMapping> {
    if let Some(ty) = el.attr("type") {
        if ty.trim() != PARAMETER_MAPPING_TYPE {
            return Err(unsupported(
                cx.file,
                el,
                format_args!("parameter mapping of type \"{ty}\" is not supported (only \"{PARAMETER_MAPPING_TYPE}\", SSM files)"),
            ));
        }
    }
    if el.attr("sourceBase").map(str::trim) == Some("component") {
        return Err(unsupported(
            cx.file,
            el,
            "parameter mapping with sourceBase=\"component\" is not supported (only sources relative to the SSD)",
        ));
    }
    let source = el
        .attr("source")
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(str::to_string);
    let inline = match el.child("ParameterMapping") {
        Some(m) => Some(parse_entries(cx, m)?),
        None => None,
    };
    match (&source, &inline) {
        (Some(src), Some(_)) => Err(cx.error(
            el,
            format!("parameter mapping has both source=\"{src}\" and an inline <ssm:ParameterMapping>; give one"),
        )),
        (None, None) => Err(cx.error(
            el,
            "parameter mapping has neither a source attribute nor an inline <ssm:ParameterMapping>",
        )),
        _ => Ok(ParameterMapping {
            file: inline.as_ref().map(|_| cx.file.to_string()),
            source,
            entries: inline,
            line: el.line,
        }),
    }
}
