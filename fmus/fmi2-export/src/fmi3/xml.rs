//! The FMI 3.0 `modelDescription.xml`, generated from the same variable table as the FMI 2.0
//! one (`crate::xml`), and the instantiation token derived from it.
//!
//! What differs from FMI 2.0: one element per variable named by its FMI 3.0 type (`Float64`,
//! `Int32`, `Boolean`, `String` with a `<Start>` child, `Enumeration`), `EnumerationType`
//! type definitions, the independent variable `time` (value reference 0, which FMI 3.0
//! requires), and `<ModelStructure>` naming value references (`<Output>`,
//! `<InitialUnknown>`). Value references are those of FMI 2.0.

use super::abi::TIME_VR;
use crate::logger::LOG_CATEGORIES;
use crate::model::Model;
use crate::variables::{Causality, EnumType, StartValue, VarType};
use crate::xml::{escape, fnv1a128, real, unit_definition};
use fmi_standard::fmi2::rules::{self, StartRule};
use std::fmt::Write;

/// The FMI 3.0 element of a declared type.
fn element(ty: &VarType) -> &'static str {
    match ty {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
        VarType::Enumeration(_) => "Enumeration",
    }
}

/// The XML with `token` as instantiationToken (the token is a hash of the text without it).
fn body<M: Model>(token: &str) -> String {
    let vars = M::variables();
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription\n  fmiVersion=\"3.0\"\n  modelName=\"{id}\"\n  instantiationToken=\"{token}\"\n  description=\"{desc}\"\n  version=\"{ver}\"\n  generationTool=\"vdcosim fmi2-export {ver}\"\n  variableNamingConvention=\"structured\">",
        id = M::MODEL_IDENTIFIER,
        desc = escape(M::DESCRIPTION),
        ver = env!("CARGO_PKG_VERSION"),
    );
    // Capabilities: what the FMI 2.0 export has, and no event mode, early return,
    // intermediate update or clocks.
    let _ = writeln!(
        x,
        "  <CoSimulation\n    modelIdentifier=\"{}\"\n    needsExecutionTool=\"false\"\n    canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canGetAndSetFMUState=\"true\"\n    canSerializeFMUState=\"true\"\n    providesDirectionalDerivatives=\"false\"\n    providesAdjointDerivatives=\"false\"\n    providesPerElementDependencies=\"false\"\n    canHandleVariableCommunicationStepSize=\"true\"\n    maxOutputDerivativeOrder=\"0\"\n    providesIntermediateUpdate=\"false\"\n    mightReturnEarlyFromDoStep=\"false\"\n    canReturnEarlyAfterIntermediateUpdate=\"false\"\n    hasEventMode=\"false\"\n    providesEvaluateDiscreteStates=\"false\"/>",
        M::MODEL_IDENTIFIER
    );

    // "s" first: the unit of `time`
    let mut units: Vec<&str> = vec!["s"];
    for v in vars {
        for u in [v.unit, v.display_unit].into_iter().flatten() {
            if !units.contains(&u) {
                units.push(u);
            }
        }
    }
    x.push_str("  <UnitDefinitions>\n");
    for u in &units {
        x.push_str(&unit_definition(u));
    }
    x.push_str("  </UnitDefinitions>\n");

    let mut enums: Vec<&EnumType> = Vec::new();
    for v in vars {
        if let VarType::Enumeration(e) = v.ty {
            if !enums.iter().any(|k| k.name == e.name) {
                enums.push(e);
            }
        }
    }
    if !enums.is_empty() {
        x.push_str("  <TypeDefinitions>\n");
        for e in &enums {
            let _ = writeln!(
                x,
                "    <EnumerationType name=\"{}\" description=\"{}\">",
                escape(e.name),
                escape(e.description)
            );
            for (name, value, desc) in e.items {
                let _ = writeln!(
                    x,
                    "      <Item name=\"{}\" value=\"{value}\" description=\"{}\"/>",
                    escape(name),
                    escape(desc)
                );
            }
            x.push_str("    </EnumerationType>\n");
        }
        x.push_str("  </TypeDefinitions>\n");
    }

    x.push_str("  <LogCategories>\n");
    for (name, desc) in LOG_CATEGORIES {
        let _ = writeln!(
            x,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            escape(&desc.replace("fmi2Error", "fmi3Error"))
        );
    }
    x.push_str("  </LogCategories>\n");

    let de = M::DEFAULT_EXPERIMENT;
    let _ = write!(
        x,
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{}\"",
        real(de.start_time),
        real(de.stop_time),
        real(de.step_size)
    );
    if let Some(t) = de.tolerance {
        let _ = write!(x, " tolerance=\"{}\"", real(t));
    }
    x.push_str("/>\n");

    x.push_str("  <ModelVariables>\n");
    let _ = writeln!(
        x,
        "    <Float64 name=\"time\" valueReference=\"{TIME_VR}\" description=\"Simulation time\" causality=\"independent\" variability=\"continuous\" unit=\"s\"/>"
    );
    for (i, v) in vars.iter().enumerate() {
        if let Err(e) = v.check() {
            panic!("{}: variable \"{}\": {e}", M::MODEL_IDENTIFIER, v.name);
        }
        assert!(
            v.name != "time",
            "{}: \"time\" is the independent variable of the FMI 3.0 description",
            M::MODEL_IDENTIFIER
        );
        let tag = element(&v.ty);
        let _ = write!(
            x,
            "    <{tag} name=\"{}\" valueReference=\"{}\"",
            escape(v.name),
            i + 1
        );
        if !v.description.is_empty() {
            let _ = write!(x, " description=\"{}\"", escape(v.description));
        }
        let _ = write!(
            x,
            " causality=\"{}\" variability=\"{}\"",
            v.causality,
            v.variability()
        );
        if let Some(init) = v.initial() {
            let _ = write!(x, " initial=\"{init}\"");
        }
        if let VarType::Enumeration(e) = v.ty {
            let _ = write!(x, " declaredType=\"{}\"", escape(e.name));
        }
        if matches!(v.ty, VarType::Real) {
            for (key, val) in [("unit", v.unit), ("displayUnit", v.display_unit)] {
                if let Some(u) = val {
                    let _ = write!(x, " {key}=\"{}\"", escape(u));
                }
            }
        }
        let bounds: &[(&str, Option<f64>)] = match v.ty {
            VarType::Real => &[("min", v.min), ("max", v.max), ("nominal", v.nominal)],
            VarType::Integer | VarType::Enumeration(_) => &[("min", v.min), ("max", v.max)],
            _ => &[],
        };
        for &(key, val) in bounds {
            if let Some(n) = val {
                let shown = match v.ty {
                    VarType::Real => real(n),
                    _ => format!("{}", n as i64),
                };
                let _ = write!(x, " {key}=\"{shown}\"");
            }
        }
        // Start values where FMI 3.0 allows them (the FMI 2.0 rule): initial exact or
        // approx, and inputs. A String's start is a child element.
        let start = (rules::start_rule(v.causality, v.initial()) == StartRule::Required)
            .then_some(v.start)
            .flatten();
        match start {
            Some(StartValue::Real(s)) => {
                let _ = writeln!(x, " start=\"{}\"/>", real(s));
            }
            Some(StartValue::Integer(s)) => {
                let _ = writeln!(x, " start=\"{s}\"/>");
            }
            Some(StartValue::Boolean(s)) => {
                let _ = writeln!(x, " start=\"{s}\"/>");
            }
            Some(StartValue::String(s)) => {
                let _ = writeln!(x, ">\n      <Start value=\"{}\"/>\n    </{tag}>", escape(s));
            }
            None => x.push_str("/>\n"),
        }
    }
    x.push_str("  </ModelVariables>\n");

    x.push_str("  <ModelStructure>\n");
    for (i, v) in vars.iter().enumerate() {
        if !rules::is_output_unknown(v.causality) {
            continue;
        }
        let _ = write!(x, "    <Output valueReference=\"{}\"", i + 1);
        if let Some(deps) = v.depends_on {
            let refs: Vec<String> = deps
                .iter()
                .map(|d| {
                    let j = vars
                        .iter()
                        .position(|w| w.name == *d)
                        .expect("checked by derive");
                    assert!(
                        vars[j].causality == Causality::Input,
                        "{}: output \"{}\" depends_on \"{d}\", which is not an input",
                        M::MODEL_IDENTIFIER,
                        v.name
                    );
                    (j + 1).to_string()
                })
                .collect();
            let _ = write!(x, " dependencies=\"{}\"", refs.join(" "));
        }
        x.push_str("/>\n");
    }
    for (i, v) in vars.iter().enumerate() {
        // No `dependencies`: each may depend on every parameter and input.
        if rules::is_initial_unknown(v.causality, v.initial(), false) {
            let _ = writeln!(x, "    <InitialUnknown valueReference=\"{}\"/>", i + 1);
        }
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

/// The instantiation token: a hash of the description, as the FMI 2.0 GUID is, so the binary
/// and its modelDescription.xml agree exactly when they come from the same declaration.
pub fn instantiation_token<M: Model>() -> String {
    let h = fnv1a128(body::<M>("").as_bytes()).to_be_bytes();
    let hex: String = h.iter().map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// The complete FMI 3.0 `modelDescription.xml`.
pub fn model_description<M: Model>() -> String {
    body::<M>(&instantiation_token::<M>())
}
