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
    assert_eq!(
        md.model_exchange
            .as_ref()
            .map(|me| me.model_identifier.as_str()),
        Some("FullME")
    );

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
    assert_eq!(md.guid, "{911930ee-cc54-acd3-f691-648add0cdda5}");
    let cs = md.co_simulation.as_ref().unwrap();
    assert_eq!(cs.model_identifier, "QuarterCar");
    assert!(cs.can_handle_variable_communication_step_size);
    assert!(cs.can_get_and_set_fmu_state);
    assert!(!cs.can_interpolate_inputs);
    // QuarterCar exports Model Exchange too: four states, no event indicators
    let me = md.model_exchange.as_ref().unwrap();
    assert_eq!(me.model_identifier, "QuarterCar");
    assert_eq!(md.derivatives.len(), 4);
    assert_eq!(md.number_of_event_indicators, 0);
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

    for version in ["1.0", "4.0"] {
        let xml = format!("<fmiModelDescription fmiVersion=\"{version}\" modelName=\"Old\" instantiationToken=\"x\"/>");
        match ModelDescription::parse(&xml, "Old.fmu/modelDescription.xml") {
                Err(Error::Invalid(m)) => assert_eq!(
                    m,
                    format!("Old.fmu/modelDescription.xml (model \"Old\") is an FMI {version} FMU; cosim runs FMI 2.0 and 3.0 Co-Simulation FMUs")
                ),
                other => panic!("{other:?}"),
            }
    }

    // minimal document: defaults everywhere
    let md = ModelDescription::parse(&format!("{HEAD}</fmiModelDescription>"), "m.xml").unwrap();
    assert!(md.co_simulation.is_none());
    assert!(md.variables.is_empty() && md.outputs.is_empty() && md.units.is_empty());
    assert_eq!(md.default_experiment.start_time, None);
    // the error display is file:line:column: message
    let err = ModelDescription::parse("<a>\n<b></a>", "X.fmu/modelDescription.xml").unwrap_err();
    assert!(
        err.to_string()
            .starts_with("X.fmu/modelDescription.xml:2:4: "),
        "{err}"
    );
}

/// The `<ModelExchange>` capabilities, `numberOfEventIndicators` and the derivatives, which a
/// Model Exchange import needs; the CS element beside them parses as before.
#[test]
fn parses_model_exchange_capabilities_and_derivatives() {
    let xml = r#"<fmiModelDescription fmiVersion="2.0" modelName="Ball" guid="g" numberOfEventIndicators="2">
  <ModelExchange modelIdentifier="BallME" completedIntegratorStepNotNeeded="true"
    providesDirectionalDerivative="true" needsExecutionTool="false"/>
  <CoSimulation modelIdentifier="BallCS"/>
  <ModelVariables>
    <ScalarVariable name="h" valueReference="0" causality="output"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="der(h)" valueReference="1"><Real derivative="1"/></ScalarVariable>
    <ScalarVariable name="v" valueReference="2"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="der(v)" valueReference="3"><Real derivative="3"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="1"/></Outputs>
    <Derivatives><Unknown index="2"/><Unknown index="4" dependencies=""/></Derivatives>
  </ModelStructure>
</fmiModelDescription>"#;
    let md = ModelDescription::parse(xml, "ball.xml").unwrap();
    let me = md.model_exchange.as_ref().unwrap();
    assert_eq!(me.model_identifier, "BallME");
    assert!(me.completed_integrator_step_not_needed);
    assert!(me.provides_directional_derivative);
    assert!(!me.needs_execution_tool && !me.can_get_and_set_fmu_state);
    assert_eq!(
        md.co_simulation.as_ref().unwrap().model_identifier,
        "BallCS"
    );
    assert_eq!(md.number_of_event_indicators, 2);
    let ders: Vec<usize> = md.derivatives.iter().map(|d| d.index).collect();
    assert_eq!(ders, [2, 4]);
    // the states are what the derivatives point at
    let states: Vec<&str> = md
        .derivatives
        .iter()
        .map(|d| {
            md.variables[md.variables[d.index - 1].derivative.unwrap() as usize - 1]
                .name
                .as_str()
        })
        .collect();
    assert_eq!(states, ["h", "v"]);

    // a listed derivative without a derivative attribute names no state
    let bad = xml.replace(r#"<Unknown index="2"/>"#, r#"<Unknown index="3"/>"#);
    let (_, _, m) = parse_err(&bad);
    assert!(m.contains("has no derivative attribute"), "{m}");
}
