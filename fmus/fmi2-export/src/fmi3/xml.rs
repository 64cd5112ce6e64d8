//! The FMI 3.0 `modelDescription.xml`, generated from the same variable table as the FMI 2.0
//! one (`crate::xml`), and the instantiation token derived from it.
//!
//! What differs from FMI 2.0: one element per variable named by its FMI 3.0 type (`Float64`,
//! `Int32`, `Boolean`, `String` with a `<Start>` child, `Enumeration`), `EnumerationType`
//! type definitions, the independent variable `time` (value reference 0, which FMI 3.0
//! requires), and `<ModelStructure>` naming value references (`<Output>`,
//! `<ContinuousStateDerivative>`, `<InitialUnknown>`). Value references are those of FMI 2.0.
//! A model with continuous states has `<ModelExchange>` too, its derivatives the
//! `derivative` attribute, as in FMI 2.0.

use super::abi::TIME_VR;
use crate::model::Model;
use crate::variables::{continuous_states, StartValue, VarType};
use crate::xml::{
    bound, check_variable, enum_types, escape, hash_token, initial_unknowns, output_dependencies,
    outputs, real, start_value, units, write_common_attributes, write_default_experiment,
    write_log_categories, write_unit_definitions,
};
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
    let states = continuous_states::<M>();
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription\n  fmiVersion=\"3.0\"\n  modelName=\"{id}\"\n  instantiationToken=\"{token}\"\n  description=\"{desc}\"\n  version=\"{ver}\"\n  generationTool=\"vdcosim fmi2-export {ver}\"\n  variableNamingConvention=\"structured\">",
        id = M::MODEL_IDENTIFIER,
        desc = escape(M::DESCRIPTION),
        ver = env!("CARGO_PKG_VERSION"),
    );
    // The models whose variables declare derivatives are ODEs the importer may integrate
    // (as in FMI 2.0): no event indicators, no event mode of their own, no time events.
    if !states.is_empty() {
        let _ = writeln!(
            x,
            "  <ModelExchange\n    modelIdentifier=\"{}\"\n    needsExecutionTool=\"false\"\n    canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canGetAndSetFMUState=\"true\"\n    canSerializeFMUState=\"true\"\n    providesDirectionalDerivatives=\"false\"\n    providesAdjointDerivatives=\"false\"\n    providesPerElementDependencies=\"false\"\n    needsCompletedIntegratorStep=\"false\"\n    providesEvaluateDiscreteStates=\"false\"/>",
            M::MODEL_IDENTIFIER
        );
    }
    // Capabilities: what the FMI 2.0 export has, and no event mode, early return,
    // intermediate update or clocks.
    let _ = writeln!(
        x,
        "  <CoSimulation\n    modelIdentifier=\"{}\"\n    needsExecutionTool=\"false\"\n    canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canGetAndSetFMUState=\"true\"\n    canSerializeFMUState=\"true\"\n    providesDirectionalDerivatives=\"false\"\n    providesAdjointDerivatives=\"false\"\n    providesPerElementDependencies=\"false\"\n    canHandleVariableCommunicationStepSize=\"true\"\n    maxOutputDerivativeOrder=\"0\"\n    providesIntermediateUpdate=\"false\"\n    mightReturnEarlyFromDoStep=\"false\"\n    canReturnEarlyAfterIntermediateUpdate=\"false\"\n    hasEventMode=\"false\"\n    providesEvaluateDiscreteStates=\"false\"/>",
        M::MODEL_IDENTIFIER
    );

    // "s" first: the unit of `time`
    write_unit_definitions(&mut x, &units::<M>(&["s"]));

    let enums = enum_types::<M>();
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

    write_log_categories(&mut x, |d| d.replace("fmi2Error", "fmi3Error"));
    write_default_experiment::<M>(&mut x);

    x.push_str("  <ModelVariables>\n");
    let _ = writeln!(
        x,
        "    <Float64 name=\"time\" valueReference=\"{TIME_VR}\" description=\"Simulation time\" causality=\"independent\" variability=\"continuous\" unit=\"s\"/>"
    );
    for (i, v) in vars.iter().enumerate() {
        check_variable::<M>(v);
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
        write_common_attributes(&mut x, v);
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
                let _ = write!(x, " {key}=\"{}\"", bound(v, n));
            }
        }
        if let Some(state) = v.derivative_of {
            let j = M::index_of(state).expect("checked by derive");
            let _ = write!(x, " derivative=\"{}\"", j + 1);
        }
        // A String's start is a child element.
        match start_value(v) {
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
    for i in outputs::<M>() {
        let _ = write!(x, "    <Output valueReference=\"{}\"", i + 1);
        if let Some(idx) = output_dependencies::<M>(i, &states) {
            let idx: Vec<String> = idx.iter().map(usize::to_string).collect();
            let _ = write!(x, " dependencies=\"{}\"", idx.join(" "));
        }
        x.push_str("/>\n");
    }
    // No `dependencies`: each derivative may depend on every state and input.
    for s in &states {
        let _ = writeln!(
            x,
            "    <ContinuousStateDerivative valueReference=\"{}\"/>",
            s.derivative + 1
        );
    }
    for i in initial_unknowns::<M>(&states) {
        let _ = writeln!(x, "    <InitialUnknown valueReference=\"{}\"/>", i + 1);
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

/// The instantiation token: a hash of the description, as the FMI 2.0 GUID is, so the binary
/// and its modelDescription.xml agree exactly when they come from the same declaration.
pub fn instantiation_token<M: Model>() -> String {
    hash_token(&body::<M>(""))
}

/// The complete FMI 3.0 `modelDescription.xml`.
pub fn model_description<M: Model>() -> String {
    body::<M>(&instantiation_token::<M>())
}
