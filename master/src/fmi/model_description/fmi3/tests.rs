use super::*;

const HEAD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{t}">
  <CoSimulation modelIdentifier="M" hasEventMode="true" fixedInternalStepSize="0.001"/>"#;

fn parse(body: &str) -> Result<ModelDescription> {
    ModelDescription::parse(&format!("{HEAD}{body}</fmiModelDescription>"), "m.xml")
}

fn message(r: Result<ModelDescription>) -> String {
    match r {
        Err(e) => e.to_string(),
        Ok(_) => panic!("expected an error"),
    }
}

#[test]
fn every_type_travels_in_the_kind_that_holds_it_exactly() {
    let mut vars = String::new();
    for (k, t) in Fmi3Type::ALL.iter().enumerate() {
        let decl = if *t == Fmi3Type::Enumeration {
            r#" declaredType="E""#
        } else {
            ""
        };
        vars.push_str(&format!(
            r#"<{t} name="v{k}" valueReference="{}" causality="output"{decl}/>"#,
            100 + k
        ));
    }
    let md = parse(&format!(
        r#"<TypeDefinitions><EnumerationType name="E"><Item name="a" value="1"/></EnumerationType></TypeDefinitions>
        <ModelVariables>{vars}</ModelVariables>"#
    ))
    .unwrap();
    let x = md.fmi3.as_ref().unwrap();
    assert!(x.capabilities.has_event_mode);
    assert_eq!(x.capabilities.fixed_internal_step_size, Some(0.001));
    let kinds: Vec<VarType> = md.variables.iter().map(|v| v.ty).collect();
    use VarType as K;
    assert_eq!(
        kinds,
        [
            K::Real,
            K::Real,
            K::Integer,
            K::Integer,
            K::Integer,
            K::Integer,
            K::Integer,
            K::String,
            K::String,
            K::String,
            K::Boolean,
            K::String,
            K::String,
            K::Enumeration
        ]
    );
    // the master's value reference is the position; the FMU's is kept
    assert_eq!(md.variables[3].value_reference, 3);
    assert_eq!(x.vars[3].vr, 103);
    assert_eq!(x.vars[13].ty, Fmi3Type::Enumeration);
    assert_eq!(md.variables[13].enum_items, [("a".to_string(), 1)]);
    // FMI 3.0 default variability: continuous for floats only
    assert_eq!(md.variables[0].variability, Variability::Continuous);
    assert_eq!(md.variables[2].variability, Variability::Discrete);
}

#[test]
fn start_values_at_the_limits_of_their_type() {
    let md = parse(
        r#"<ModelVariables>
        <Int64 name="a" valueReference="1" causality="parameter" variability="fixed" start="-9223372036854775808"/>
        <UInt64 name="b" valueReference="2" causality="parameter" variability="fixed" start="18446744073709551615"/>
        <Int8 name="c" valueReference="3" causality="parameter" variability="fixed" start="-128"/>
        <Binary name="d" valueReference="4" causality="parameter" variability="fixed"><Start value="00FF"/></Binary>
        <Float32 name="e" valueReference="5" causality="parameter" variability="fixed" start="0.1"/>
        </ModelVariables>"#,
    )
    .unwrap();
    let starts: Vec<_> = md
        .variables
        .iter()
        .map(|v| v.start.clone().unwrap())
        .collect();
    assert_eq!(starts[0], StartValue::String("-9223372036854775808".into()));
    assert_eq!(starts[1], StartValue::String("18446744073709551615".into()));
    assert_eq!(starts[2], StartValue::Integer(-128));
    assert_eq!(starts[3], StartValue::String("00ff".into()));
    assert_eq!(starts[4], StartValue::Real(0.1));
    let m = message(parse(
        r#"<ModelVariables><Int8 name="c" valueReference="3" causality="parameter" variability="fixed" start="128"/></ModelVariables>"#,
    ));
    assert!(
        m.contains("start=\"128\" is not an Int8 (-128..=127)"),
        "{m}"
    );
}

#[test]
fn arrays_become_one_variable_per_element_row_major() {
    let md = parse(
        r#"<ModelVariables>
        <Float64 name="m" valueReference="7" causality="output" start="1 2 3 4 5 6"><Dimension start="2"/><Dimension valueReference="9"/></Float64>
        <UInt64 name="n" valueReference="9" causality="structuralParameter" variability="fixed" start="3"/>
        </ModelVariables>
        <ModelStructure><Output valueReference="7" dependencies="9"/></ModelStructure>"#,
    )
    .unwrap();
    let names: Vec<&str> = md.variables.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(
        names,
        ["m[1,1]", "m[1,2]", "m[1,3]", "m[2,1]", "m[2,2]", "m[2,3]", "n"]
    );
    assert_eq!(md.variables[4].start, Some(StartValue::Real(5.0)));
    let x = md.fmi3.as_ref().unwrap();
    assert_eq!(x.vars[4].element, Some((4, 6)));
    assert_eq!(x.vars[4].vr, 7);
    assert!(x.vars[6].structural);
    assert_eq!(x.vars[6].sizes, ["m"]);
    assert_eq!(md.variables[6].causality, Causality::Parameter);
    assert_eq!(x.arrays, 1);
    // every element is an output depending on n (index 7)
    assert_eq!(md.outputs.len(), 6);
    assert!(md
        .outputs
        .iter()
        .all(|u| u.dependencies.as_deref() == Some(&[7][..])));
}

#[test]
fn refused_features_name_themselves() {
    let m = message(parse(
        r#"<ModelVariables><Clock name="tick" valueReference="1" causality="input"/></ModelVariables>"#,
    ));
    assert!(m.contains("clocks") && m.contains("tick"), "{m}");
    let m = message(parse(
        r#"<ModelVariables><Float64 name="x" valueReference="1" clocks="5"/></ModelVariables>"#,
    ));
    assert!(
        m.contains("clocks") && m.contains("\"x\" is clocked"),
        "{m}"
    );
    let m = message(ModelDescription::parse(
        r#"<fmiModelDescription fmiVersion="3.0" modelName="S" instantiationToken="t"><ScheduledExecution modelIdentifier="S"/></fmiModelDescription>"#,
        "s.xml",
    ));
    assert!(m.contains("Scheduled Execution"), "{m}");
    let m = message(parse(
        r#"<ModelVariables><Float128 name="q" valueReference="1"/></ModelVariables>"#,
    ));
    assert!(m.contains("unknown type <Float128>"), "{m}");
    let m = message(parse(
        r#"<ModelVariables><Float64 name="a" valueReference="1"><Dimension valueReference="2"/></Float64>
        <UInt64 name="len" valueReference="2" causality="input"/></ModelVariables>"#,
    ));
    assert!(m.contains("fixed dimensions only"), "{m}");
}

#[test]
fn connections_by_exact_type() {
    let md = parse(
        r#"<ModelVariables>
        <Float32 name="f" valueReference="1"/><Float64 name="d" valueReference="2"/>
        <Int8 name="i8" valueReference="3"/><Int32 name="i32" valueReference="4"/>
        <Int64 name="i64" valueReference="5"/><UInt64 name="u64" valueReference="6"/>
        <Binary name="bin" valueReference="7"/><String name="s" valueReference="8"/>
        </ModelVariables>"#,
    )
    .unwrap();
    let i = |n: &str| md.variable_index(n).unwrap();
    let c = |a: &str, b: &str| connectable(&md, i(a), &md, i(b));
    assert_eq!(c("d", "d"), Ok(None));
    assert_eq!(c("f", "d"), Ok(None));
    assert!(c("d", "f").unwrap().unwrap().contains("rounded"));
    assert_eq!(c("i8", "i32"), Ok(None));
    assert!(c("i32", "i8").unwrap().unwrap().contains("-128..=127"));
    assert!(c("u64", "i64").unwrap().is_some());
    assert!(c("i64", "i32").unwrap_err().contains("as text"));
    assert_eq!(c("bin", "s").unwrap_err(), "Binary to String");
    assert_eq!(c("d", "i32").unwrap_err(), "Float64 to Int32");
}

#[test]
fn declares_fmi3_looks_at_the_root_only() {
    assert!(declares_fmi3(
        r#"<?xml version="1.0"?><fmiModelDescription fmiVersion="3.0" x="y">"#
    ));
    assert!(!declares_fmi3(
        r#"<fmiModelDescription fmiVersion="2.0"><!-- fmiVersion="3.0" -->"#
    ));
}

/// `<ModelExchange>`, `derivative` and `<ModelStructure>` fill the FMI 2.0 fields, element by
/// element for an array state: der(p)[k] is the derivative of p[k].
#[test]
fn model_exchange_states_derivatives_and_indicators() {
    let md = ModelDescription::parse(
        r#"<fmiModelDescription fmiVersion="3.0" modelName="B" instantiationToken="t">
        <ModelExchange modelIdentifier="B" providesDirectionalDerivatives="true" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="true"/>
        <ModelVariables>
          <Float64 name="time" valueReference="0" causality="independent"/>
          <Float64 name="der(p)" valueReference="2" derivative="1"><Dimension start="2"/></Float64>
          <Float64 name="p" valueReference="1" causality="output" initial="exact" start="1 2"><Dimension start="2"/></Float64>
          <Float64 name="h" valueReference="3" causality="output" initial="exact" start="1"/>
          <Float64 name="der(h)" valueReference="4" derivative="3"/>
        </ModelVariables>
        <ModelStructure>
          <Output valueReference="1"/><Output valueReference="3"/>
          <ContinuousStateDerivative valueReference="2"/>
          <ContinuousStateDerivative valueReference="4"/>
          <EventIndicator valueReference="3"/>
        </ModelStructure></fmiModelDescription>"#,
        "b.xml",
    )
    .unwrap();
    assert!(md.co_simulation.is_none());
    let me = md.model_exchange.as_ref().unwrap();
    assert_eq!(me.model_identifier, "B");
    assert!(me.provides_directional_derivative && !me.completed_integrator_step_not_needed);
    let caps = &md.fmi3.as_ref().unwrap().capabilities;
    assert!(caps.has_model_exchange && caps.me_provides_evaluate_discrete_states);
    let names: Vec<&str> = md.variables.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "time",
            "der(p)[1]",
            "der(p)[2]",
            "p[1]",
            "p[2]",
            "h",
            "der(h)"
        ]
    );
    // 1-based indices: der(p)[k] -> p[k], der(h) -> h
    let derivatives: Vec<usize> = md.derivatives.iter().map(|d| d.index).collect();
    assert_eq!(derivatives, [2, 3, 7]);
    let states: Vec<Option<u32>> = derivatives
        .iter()
        .map(|&i| md.variables[i - 1].derivative)
        .collect();
    assert_eq!(states, [Some(4), Some(5), Some(6)]);
    assert_eq!(md.number_of_event_indicators, 1);
    // without <ModelExchange providesDirectionalDerivatives> and needsCompletedIntegratorStep
    let md = ModelDescription::parse(
        r#"<fmiModelDescription fmiVersion="3.0" modelName="B" instantiationToken="t">
        <ModelExchange modelIdentifier="B"/><ModelVariables/></fmiModelDescription>"#,
        "b.xml",
    )
    .unwrap();
    let me = md.model_exchange.as_ref().unwrap();
    assert!(!me.provides_directional_derivative && me.completed_integrator_step_not_needed);
}

#[test]
fn model_exchange_mistakes_are_named() {
    let wrap = |body: &str| {
        message(ModelDescription::parse(
            &format!(
                r#"<fmiModelDescription fmiVersion="3.0" modelName="B" instantiationToken="t"><ModelExchange modelIdentifier="B"/>{body}</fmiModelDescription>"#
            ),
            "b.xml",
        ))
    };
    let m = wrap(
        r#"<ModelVariables><Float64 name="der(x)" valueReference="2" derivative="9"/></ModelVariables>"#,
    );
    assert!(m.contains("derivative=\"9\" is no variable's"), "{m}");
    let m = wrap(
        r#"<ModelVariables><Float64 name="x" valueReference="1"><Dimension start="2"/></Float64><Float64 name="der(x)" valueReference="2" derivative="1"/></ModelVariables>"#,
    );
    assert!(m.contains("not a float variable of 1 element"), "{m}");
    let m = wrap(
        r#"<ModelVariables><Float64 name="y" valueReference="2"/></ModelVariables><ModelStructure><ContinuousStateDerivative valueReference="2"/></ModelStructure>"#,
    );
    assert!(m.contains("has no derivative attribute"), "{m}");
    let m = message(ModelDescription::parse(
        r#"<fmiModelDescription fmiVersion="3.0" modelName="B" instantiationToken="t"><ModelExchange modelIdentifier="1B"/></fmiModelDescription>"#,
        "b.xml",
    ));
    assert!(m.contains("as FMI 3.0 requires"), "{m}");
}

#[test]
fn an_alias_is_its_variable_under_another_name() {
    let md = parse(
        r#"<UnitDefinitions><Unit name="m"><DisplayUnit name="mm" factor="0.001"/></Unit></UnitDefinitions>
        <ModelVariables>
        <Float64 name="u" valueReference="1" causality="input" start="3" unit="m" description="the input">
          <Alias name="u_alias"/></Float64>
        <Float32 name="y" valueReference="2" causality="output" unit="m" displayUnit="m" description="y">
          <Alias name="height" description="the height" displayUnit="mm"/><Alias name="h2"/></Float32>
        <Int16 name="a" valueReference="3" causality="output"><Dimension start="2"/><Alias name="b"/></Int16>
        </ModelVariables>
        <ModelStructure><Output valueReference="2" dependencies="1"/><Output valueReference="3"/></ModelStructure>"#,
    )
    .unwrap();
    let names: Vec<&str> = md.variables.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(
        names,
        ["u", "y", "a[1]", "a[2]", "u_alias", "height", "h2", "b[1]", "b[2]"]
    );
    let x = md.fmi3.as_ref().unwrap();
    // the alias's master vr is its own position, its FMU vr and type are its variable's
    for (alias, of) in [(4, 0), (5, 1), (6, 1), (7, 2), (8, 3)] {
        let (a, v) = (&md.variables[alias], &md.variables[of]);
        assert_eq!(a.value_reference, alias as u32);
        assert_eq!(
            (a.causality, a.variability, a.ty),
            (v.causality, v.variability, v.ty)
        );
        assert_eq!((&a.unit, &a.start), (&v.unit, &v.start));
        assert_eq!(x.vars[alias].vr, x.vars[of].vr);
        assert_eq!(x.vars[alias].ty, x.vars[of].ty);
        assert_eq!(x.vars[alias].element, x.vars[of].element);
        assert_eq!(x.vars[alias].alias_of, Some(of));
        assert_eq!(x.vars[of].alias_of, None);
    }
    // its own description and displayUnit where given, else the variable's
    assert_eq!(md.variables[4].description.as_deref(), Some("the input"));
    assert_eq!(md.variables[5].description.as_deref(), Some("the height"));
    assert_eq!(md.variables[5].display_unit.as_deref(), Some("mm"));
    assert_eq!(md.variables[6].display_unit.as_deref(), Some("m"));
    // y's alias is an output depending on u and on u's alias; so are a's element aliases
    let outputs: Vec<(usize, Option<Vec<usize>>)> = md
        .outputs
        .iter()
        .map(|u| (u.index, u.dependencies.clone()))
        .collect();
    assert_eq!(
        outputs,
        [
            (2, Some(vec![1, 5])),
            (3, None),
            (4, None),
            (6, Some(vec![1, 5])),
            (7, Some(vec![1, 5])),
            (8, None),
            (9, None)
        ]
    );
    assert_eq!(md.output_dependencies(5), [0, 4]);
    assert_eq!(md.variable_index("height"), Some(5));
}

#[test]
fn an_alias_needs_a_name_of_its_own() {
    for (body, taken) in [
        (
            r#"<Float64 name="u" valueReference="1"><Alias name="y"/></Float64><Float64 name="y" valueReference="2"/>"#,
            "\"y\" is taken (declared on line 5)",
        ),
        (
            r#"<Float64 name="u" valueReference="1"><Alias name="u"/></Float64>"#,
            "\"u\" is taken (declared on line 5)",
        ),
        (
            r#"<Float64 name="u" valueReference="1"><Alias name="x"/></Float64><Float64 name="v" valueReference="2"><Alias name="x"/></Float64>"#,
            "\"x\" is taken (declared on line 5)",
        ),
        (
            r#"<Float64 name="u" valueReference="1"><Dimension start="2"/><Alias name="w"/></Float64><Float64 name="w[2]" valueReference="2"/>"#,
            "\"w[2]\" is taken (declared on line 5)",
        ),
    ] {
        let m = message(parse(&format!(
            "\n<ModelVariables>\n{body}</ModelVariables>"
        )));
        assert!(
            m.contains("<Alias> of variable") && m.contains(taken),
            "{m}"
        );
    }
    let m = message(parse(
        r#"<ModelVariables><Float64 name="u" valueReference="1"><Alias description="d"/></Float64></ModelVariables>"#,
    ));
    assert!(m.contains("missing the required attribute \"name\""), "{m}");
    // aliases count against the element limit: 2 names of a 600 000-element array are too many
    let m = message(parse(
        r#"<ModelVariables><Float64 name="a" valueReference="1"><Dimension start="600000"/><Alias name="b"/></Float64></ModelVariables>"#,
    ));
    assert!(
        m.contains("<Alias> of variable \"a\" brings the elements of all variables past 1000000"),
        "{m}"
    );
}

#[test]
fn an_unknown_enumerated_attribute_lists_the_values_there_are() {
    let var = |attr: &str| {
        message(parse(&format!(
            r#"<ModelVariables><Float64 name="x" valueReference="1" {attr}/></ModelVariables>"#
        )))
    };
    let m = var(r#"causality="inupt""#);
    assert!(
        m.contains(r#"variable "x": causality="inupt" is not one of parameter, calculatedParameter, input, output, local, independent, structuralParameter"#),
        "{m}"
    );
    let m = var(r#"variability="sometimes""#);
    assert!(
        m.contains(r#"variable "x": variability="sometimes" is not one of constant, fixed, tunable, discrete, continuous"#),
        "{m}"
    );
    let m = var(r#"initial="guess""#);
    assert!(
        m.contains(r#"variable "x": initial="guess" is not one of exact, approx, calculated"#),
        "{m}"
    );
    // the defaults: a Float64 is continuous, an Int32 discrete; a structural parameter a parameter
    let md = parse(
        r#"<ModelVariables><Float64 name="x" valueReference="1"/><Int32 name="n" valueReference="2"/>
        <UInt64 name="s" valueReference="3" causality="structuralParameter" variability="fixed" start="2"/></ModelVariables>"#,
    )
    .unwrap();
    let v: Vec<_> = md
        .variables
        .iter()
        .map(|v| (v.causality, v.variability, v.initial))
        .collect();
    assert_eq!(
        v,
        [
            (Causality::Local, Variability::Continuous, None),
            (Causality::Local, Variability::Discrete, None),
            (Causality::Parameter, Variability::Fixed, None),
        ]
    );
}
