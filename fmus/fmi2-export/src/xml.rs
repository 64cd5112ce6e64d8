//! `modelDescription.xml` generated from the variable table, and the GUID derived from it;
//! and the parts the FMI 3.0 writer (`fmi3/xml.rs`) shares: units, enumeration types, log
//! categories, the default experiment, the common variable attributes and start values, the
//! output dependencies and initial unknowns of `<ModelStructure>`.

use crate::logger::LOG_CATEGORIES;
use crate::model::Model;
use crate::variables::{
    continuous_states, Causality, ContinuousState, EnumType, StartValue, VarType, VariableInfo,
};
use fmi_standard::fmi2::rules::{self, StartRule};
use std::fmt::Write;

/// SI decomposition of the units the models use: (name, [kg, m, s, A, K, mol, cd, rad], factor).
/// `UnitDefinitions` is written from this table; an unknown unit is a bug caught by the tests.
const UNITS: &[(&str, [i32; 8], f64)] = &[
    ("1", [0, 0, 0, 0, 0, 0, 0, 0], 1.0),
    ("kg", [1, 0, 0, 0, 0, 0, 0, 0], 1.0),
    ("m", [0, 1, 0, 0, 0, 0, 0, 0], 1.0),
    ("s", [0, 0, 1, 0, 0, 0, 0, 0], 1.0),
    ("m/s", [0, 1, -1, 0, 0, 0, 0, 0], 1.0),
    ("m/s2", [0, 1, -2, 0, 0, 0, 0, 0], 1.0),
    ("N", [1, 1, -2, 0, 0, 0, 0, 0], 1.0),
    ("N/m", [1, 0, -2, 0, 0, 0, 0, 0], 1.0),
    ("N.s/m", [1, 0, -1, 0, 0, 0, 0, 0], 1.0),
    ("N.m", [1, 2, -2, 0, 0, 0, 0, 0], 1.0),
    ("kg.m2", [1, 2, 0, 0, 0, 0, 0, 0], 1.0),
    ("Hz", [0, 0, -1, 0, 0, 0, 0, 0], 1.0),
    ("rad", [0, 0, 0, 0, 0, 0, 0, 1], 1.0),
    ("rad/s", [0, 0, -1, 0, 0, 0, 0, 1], 1.0),
    ("rad/s2", [0, 0, -2, 0, 0, 0, 0, 1], 1.0),
    (
        "deg",
        [0, 0, 0, 0, 0, 0, 0, 1],
        std::f64::consts::PI / 180.0,
    ),
    ("km/h", [0, 1, -1, 0, 0, 0, 0, 0], 1.0 / 3.6),
    ("W", [1, 2, -3, 0, 0, 0, 0, 0], 1.0),
    ("m3", [0, 3, 0, 0, 0, 0, 0, 0], 1.0),
    ("m2", [0, 2, 0, 0, 0, 0, 0, 0], 1.0),
    ("m2/rad", [0, 2, 0, 0, 0, 0, 0, -1], 1.0),
    ("m3/rad", [0, 3, 0, 0, 0, 0, 0, -1], 1.0),
    ("K", [0, 0, 0, 0, 1, 0, 0, 0], 1.0),
    ("Pa", [1, -1, -2, 0, 0, 0, 0, 0], 1.0),
    ("kg/m3", [1, -3, 0, 0, 0, 0, 0, 0], 1.0),
    ("N.m/rad", [1, 2, -2, 0, 0, 0, 0, -1], 1.0),
    ("N.m.s/rad", [1, 2, -1, 0, 0, 0, 0, -1], 1.0),
];
const BASE: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\n' | '\r' | '\t' => out.push(' '),
            c => out.push(c),
        }
    }
    out
}

/// Shortest decimal that round-trips (Rust's `{}` for f64 does exactly that).
pub(crate) fn real(v: f64) -> String {
    format!("{v}")
}

pub(crate) fn unit_definition(name: &str) -> String {
    let Some((_, exps, factor)) = UNITS.iter().find(|(n, _, _)| *n == name) else {
        panic!("unit \"{name}\" is not in fmi2-export's unit table (xml.rs UNITS): add it");
    };
    let mut base = String::new();
    for (e, b) in exps.iter().zip(BASE) {
        if *e != 0 {
            let _ = write!(base, " {b}=\"{e}\"");
        }
    }
    if *factor != 1.0 {
        let _ = write!(base, " factor=\"{}\"", real(*factor));
    }
    format!(
        "    <Unit name=\"{}\">\n      <BaseUnit{base}/>\n    </Unit>\n",
        escape(name)
    )
}

/// The units the variables name, after `first`, each once, in order of appearance.
pub(crate) fn units<M: Model>(first: &[&'static str]) -> Vec<&'static str> {
    let mut units = first.to_vec();
    for v in M::variables() {
        for u in [v.unit, v.display_unit].into_iter().flatten() {
            if !units.contains(&u) {
                units.push(u);
            }
        }
    }
    units
}

/// `<UnitDefinitions>` of `units` (nothing when there are none): the same in FMI 2.0 and 3.0.
pub(crate) fn write_unit_definitions(x: &mut String, units: &[&str]) {
    if units.is_empty() {
        return;
    }
    x.push_str("  <UnitDefinitions>\n");
    for u in units {
        x.push_str(&unit_definition(u));
    }
    x.push_str("  </UnitDefinitions>\n");
}

/// The enumeration types the variables use, each once, in order of appearance.
pub(crate) fn enum_types<M: Model>() -> Vec<&'static EnumType> {
    let mut enums: Vec<&EnumType> = Vec::new();
    for v in M::variables() {
        if let VarType::Enumeration(e) = v.ty {
            if !enums.iter().any(|k| k.name == e.name) {
                enums.push(e);
            }
        }
    }
    enums
}

/// `<LogCategories>`, each description passed through `describe` (FMI 3.0 names its status).
pub(crate) fn write_log_categories(x: &mut String, describe: impl Fn(&str) -> String) {
    x.push_str("  <LogCategories>\n");
    for (name, desc) in LOG_CATEGORIES {
        let _ = writeln!(
            x,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            escape(&describe(desc))
        );
    }
    x.push_str("  </LogCategories>\n");
}

pub(crate) fn write_default_experiment<M: Model>(x: &mut String) {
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
}

/// The attributes every variable element has in both versions, after its value reference:
/// description, causality, variability, initial.
pub(crate) fn write_common_attributes(x: &mut String, v: &VariableInfo) {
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
}

/// A `min`/`max`/`nominal` value as the variable's type writes it.
pub(crate) fn bound(v: &VariableInfo, n: f64) -> String {
    match v.ty {
        VarType::Real => real(n),
        _ => format!("{}", n as i64),
    }
}

/// The start value where FMI 2.0 and 3.0 allow one: initial exact or approx, and inputs.
pub(crate) fn start_value(v: &VariableInfo) -> Option<StartValue> {
    (rules::start_rule(v.causality, v.initial()) == StartRule::Required)
        .then_some(v.start)
        .flatten()
}

/// The checked declaration of variable `v` (a broken one is a bug of the model crate).
pub(crate) fn check_variable<M: Model>(v: &VariableInfo) {
    if let Err(e) = v.check() {
        panic!("{}: variable \"{}\": {e}", M::MODEL_IDENTIFIER, v.name);
    }
}

/// The value references an output (index `i`) depends on, when it declares `depends_on`:
/// its inputs and, for Model Exchange, the continuous states (a state output of itself
/// alone, any other, conservatively, of all of them; a Co-Simulation importer skips them).
pub(crate) fn output_dependencies<M: Model>(
    i: usize,
    states: &[ContinuousState],
) -> Option<Vec<usize>> {
    let vars = M::variables();
    let deps = vars[i].depends_on?;
    let mut idx: Vec<usize> = deps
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
                vars[i].name
            );
            j + 1
        })
        .collect();
    if states.iter().any(|s| s.state == i) {
        idx.push(i + 1);
    } else {
        idx.extend(states.iter().map(|s| s.state + 1));
    }
    idx.sort_unstable();
    idx.dedup();
    Some(idx)
}

/// The indices of the outputs (`<Outputs>` / `<Output>`).
pub(crate) fn outputs<M: Model>() -> Vec<usize> {
    let vars = M::variables();
    (0..vars.len())
        .filter(|&i| rules::is_output_unknown(vars[i].causality))
        .collect()
}

/// The indices of the initial unknowns: without `dependencies`, each may depend on every
/// parameter and input (the default of both versions).
pub(crate) fn initial_unknowns<M: Model>(states: &[ContinuousState]) -> Vec<usize> {
    let vars = M::variables();
    let is_state_or_derivative =
        |i: usize| states.iter().any(|s| s.state == i || s.derivative == i);
    (0..vars.len())
        .filter(|&i| {
            rules::is_initial_unknown(
                vars[i].causality,
                vars[i].initial(),
                is_state_or_derivative(i),
            )
        })
        .collect()
}

fn join(idx: &[usize]) -> String {
    let idx: Vec<String> = idx.iter().map(usize::to_string).collect();
    idx.join(" ")
}

/// The XML without the GUID (the GUID is a hash of this text).
fn body<M: Model>(guid: &str) -> String {
    let vars = M::variables();
    let states = continuous_states::<M>();
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription\n  fmiVersion=\"2.0\"\n  modelName=\"{id}\"\n  guid=\"{guid}\"\n  description=\"{desc}\"\n  version=\"{ver}\"\n  generationTool=\"vdcosim fmi2-export {ver}\"\n  variableNamingConvention=\"structured\"\n  numberOfEventIndicators=\"0\">",
        id = M::MODEL_IDENTIFIER,
        desc = escape(M::DESCRIPTION),
        ver = env!("CARGO_PKG_VERSION"),
    );
    // The models whose variables declare derivatives are ODEs the importer may integrate.
    if !states.is_empty() {
        let _ = writeln!(
            x,
            "  <ModelExchange\n    modelIdentifier=\"{}\"\n    needsExecutionTool=\"false\"\n    completedIntegratorStepNotNeeded=\"true\"\n    canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canNotUseMemoryManagementFunctions=\"true\"\n    canGetAndSetFMUstate=\"true\"\n    canSerializeFMUstate=\"true\"\n    providesDirectionalDerivative=\"false\"/>",
            M::MODEL_IDENTIFIER
        );
    }
    let _ = writeln!(
        x,
        "  <CoSimulation\n    modelIdentifier=\"{}\"\n    needsExecutionTool=\"false\"\n    canHandleVariableCommunicationStepSize=\"true\"\n    canInterpolateInputs=\"false\"\n    maxOutputDerivativeOrder=\"0\"\n    canRunAsynchronuously=\"false\"\n    canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canNotUseMemoryManagementFunctions=\"true\"\n    canGetAndSetFMUstate=\"true\"\n    canSerializeFMUstate=\"true\"\n    providesDirectionalDerivative=\"false\"/>",
        M::MODEL_IDENTIFIER
    );

    write_unit_definitions(&mut x, &units::<M>(&[]));

    let enums = enum_types::<M>();
    if !enums.is_empty() {
        x.push_str("  <TypeDefinitions>\n");
        for e in &enums {
            let _ = writeln!(
                x,
                "    <SimpleType name=\"{}\" description=\"{}\">\n      <Enumeration>",
                escape(e.name),
                escape(e.description)
            );
            for (name, value, desc) in e.items {
                let _ = writeln!(
                    x,
                    "        <Item name=\"{}\" value=\"{value}\" description=\"{}\"/>",
                    escape(name),
                    escape(desc)
                );
            }
            x.push_str("      </Enumeration>\n    </SimpleType>\n");
        }
        x.push_str("  </TypeDefinitions>\n");
    }

    write_log_categories(&mut x, str::to_string);
    write_default_experiment::<M>(&mut x);

    x.push_str("  <ModelVariables>\n");
    for (i, v) in vars.iter().enumerate() {
        check_variable::<M>(v);
        let vr = i + 1;
        let _ = writeln!(x, "    <!-- {vr} -->");
        let _ = write!(
            x,
            "    <ScalarVariable name=\"{}\" valueReference=\"{vr}\"",
            escape(v.name)
        );
        write_common_attributes(&mut x, v);
        x.push_str(">\n");
        let mut attrs = String::new();
        if let VarType::Enumeration(e) = v.ty {
            let _ = write!(attrs, " declaredType=\"{}\"", escape(e.name));
        }
        for (key, val) in [("unit", v.unit), ("displayUnit", v.display_unit)] {
            if let Some(u) = val {
                let _ = write!(attrs, " {key}=\"{}\"", escape(u));
            }
        }
        for (key, val) in [("min", v.min), ("max", v.max), ("nominal", v.nominal)] {
            if let Some(n) = val {
                let _ = write!(attrs, " {key}=\"{}\"", bound(v, n));
            }
        }
        match start_value(v) {
            Some(StartValue::Real(s)) => {
                let _ = write!(attrs, " start=\"{}\"", real(s));
            }
            Some(StartValue::Integer(s)) => {
                let _ = write!(attrs, " start=\"{s}\"");
            }
            Some(StartValue::Boolean(s)) => {
                let _ = write!(attrs, " start=\"{s}\"");
            }
            Some(StartValue::String(s)) => {
                let _ = write!(attrs, " start=\"{}\"", escape(s));
            }
            None => {}
        }
        if let Some(state) = v.derivative_of {
            let j = M::index_of(state).expect("checked by derive");
            let _ = write!(attrs, " derivative=\"{}\"", j + 1);
        }
        let tag = v.ty.scalar_type();
        let _ = writeln!(x, "      <{tag}{attrs}/>\n    </ScalarVariable>");
    }
    x.push_str("  </ModelVariables>\n");

    x.push_str("  <ModelStructure>\n");
    let outputs = outputs::<M>();
    if !outputs.is_empty() {
        x.push_str("    <Outputs>\n");
        for &i in &outputs {
            let _ = write!(x, "      <Unknown index=\"{}\"", i + 1);
            if let Some(idx) = output_dependencies::<M>(i, &states) {
                let _ = write!(x, " dependencies=\"{}\"", join(&idx));
            }
            x.push_str("/>\n");
        }
        x.push_str("    </Outputs>\n");
    }
    if !states.is_empty() {
        // No `dependencies`: each derivative may depend on every state and input.
        x.push_str("    <Derivatives>\n");
        for s in &states {
            let _ = writeln!(x, "      <Unknown index=\"{}\"/>", s.derivative + 1);
        }
        x.push_str("    </Derivatives>\n");
    }
    let initial_unknowns = initial_unknowns::<M>(&states);
    if !initial_unknowns.is_empty() {
        x.push_str("    <InitialUnknowns>\n");
        for i in initial_unknowns {
            let _ = writeln!(x, "      <Unknown index=\"{}\"/>", i + 1);
        }
        x.push_str("    </InitialUnknowns>\n");
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

/// 128-bit FNV-1a, enough to tell two interfaces apart.
pub(crate) fn fnv1a128(data: &[u8]) -> u128 {
    let mut h: u128 = 0x6c62272e07bb014262b821756295c58d;
    for &b in data {
        h ^= b as u128;
        h = h.wrapping_mul(0x0000000001000000000000000000013B);
    }
    h
}

/// A hash of `text` in GUID form, `{8-4-4-4-12}` hex digits: the FMI 2.0 GUID and the FMI 3.0
/// instantiation token.
pub(crate) fn hash_token(text: &str) -> String {
    let h = fnv1a128(text.as_bytes()).to_be_bytes();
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

/// The GUID: a hash of the description, so the binary and its modelDescription.xml agree
/// exactly when they come from the same declaration, and it changes with the interface.
pub fn guid<M: Model>() -> String {
    hash_token(&body::<M>(""))
}

/// The complete `modelDescription.xml`.
pub fn model_description<M: Model>() -> String {
    body::<M>(&guid::<M>())
}
