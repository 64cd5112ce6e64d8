//! The OSP reader on the committed MassSpringDamper model description.
use super::*;

/// The committed modelDescription of the lab's MassSpringDamper (inputs x_base, v_base;
/// outputs x, v, a).
fn msd() -> ModelDescription {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../modeldescriptions/MassSpringDamper.xml"
    );
    ModelDescription::parse(&std::fs::read_to_string(path).unwrap(), path).unwrap()
}

const GROUPS: &str = r#"<OspModelDescription version="0.1"><VariableGroups>
    <Generic name="base"><LinearDisplacement name="bx"><Variable ref="x_base"/></LinearDisplacement>
        <LinearVelocity name="bv"><Variable ref="v_base"/></LinearVelocity></Generic>
    <Generic name="mass"><LinearDisplacement name="mx"><Variable ref="x"/></LinearDisplacement>
        <LinearVelocity name="mv"><Variable name="v"/></LinearVelocity></Generic>
</VariableGroups></OspModelDescription>"#;

fn read(text: &str) -> Result<SystemStructure> {
    let groups = parse_osp_model_description(GROUPS, "g.xml").unwrap();
    let mut model = |_: &str, _: usize| {
        Ok(SimulatorModel {
            description: msd(),
            groups: Some(groups.clone()),
            groups_looked_for: "g.xml".into(),
        })
    };
    parse_osp(text, "OspSystemStructure.xml", "sys", &mut model)
}

#[test]
fn groups_nest_and_find_by_nested_name() {
    let groups = parse_osp_model_description(GROUPS, "g.xml").unwrap();
    assert_eq!(groups.len(), 2);
    assert_eq!(groups[1].groups[1].kind, "LinearVelocity");
    assert_eq!(groups[1].groups[1].variables, ["v"]); // the early `name=` spelling
    assert_eq!(find_group(&groups, "bv").unwrap().variables, ["v_base"]);
    assert!(find_group(&groups, "nothing").is_none());
}

#[test]
fn reads_simulators_connections_groups_and_the_experiment() {
    let st = read(
        r#"<OspSystemStructure version="0.1">
          <StartTime> 0.5 </StartTime><EndTime>2</EndTime><BaseStepSize>1e-4</BaseStepSize>
          <Simulators>
            <Simulator name="a" source="m.fmu" stepSize="2e-4">
              <InitialValues><InitialValue variable="k"><Real value="100"/></InitialValue>
              <InitialValue variable="x0"><Integer value="1"/></InitialValue></InitialValues>
            </Simulator>
            <Simulator name="b" source="m.fmu"/>
          </Simulators>
          <Functions><LinearTransformation name="f" factor="3"/></Functions>
          <Connections>
            <VariableGroupConnection><VariableGroup simulator="b" name="base"/>
              <VariableGroup simulator="a" name="mass"/></VariableGroupConnection>
            <SignalConnection><Signal function="f" name="out"/><Variable simulator="a" name="x_base"/></SignalConnection>
            <SignalConnection><Variable simulator="b" name="a"/><Signal function="f" name="in"/></SignalConnection>
          </Connections>
        </OspSystemStructure>"#,
    )
    .unwrap();
    let de = st.default_experiment;
    assert_eq!(
        (de.start_time, de.stop_time, de.step_size),
        (Some(0.5), Some(2.0), Some(1e-4))
    );
    let [a, b] = &st.system.components[..] else {
        panic!()
    };
    assert_eq!((a.step_size, b.step_size), (Some(2e-4), None));
    let set = a.parameter_bindings[0].values.as_ref().unwrap();
    assert_eq!(set.parameters[0].name, "k");
    assert_eq!(set.parameters[1].value, ParameterValue::Integer(1));
    let conns: Vec<String> = st
        .system
        .connections
        .iter()
        .map(|c| {
            format!(
                "{}.{} -> {}.{} {:?}",
                c.start_element.as_deref().unwrap(),
                c.start_connector,
                c.end_element.as_deref().unwrap(),
                c.end_connector,
                c.transformation
            )
        })
        .collect();
    assert_eq!(
        conns,
        [
            "a.x -> b.x_base None",
            "a.v -> b.v_base None",
            "b.a -> a.x_base Some(Linear { factor: 3.0, offset: 0.0 })",
        ]
    );
    // connected variables are declared as the FMU declares them
    let kinds: Vec<(&str, ConnectorKind)> = b
        .connectors
        .iter()
        .map(|c| (c.name.as_str(), c.kind))
        .collect();
    assert_eq!(
        kinds,
        [
            ("x_base", ConnectorKind::Input),
            ("v_base", ConnectorKind::Input),
            ("a", ConnectorKind::Output)
        ]
    );
}

#[test]
fn defaults_and_errors() {
    let st = read(r#"<OspSystemStructure><Simulators/></OspSystemStructure>"#).unwrap();
    assert_eq!(st.default_experiment.step_size, Some(DEFAULT_BASE_STEP));
    assert_eq!(st.default_experiment.stop_time, None);
    let err = |text: &str| read(text).unwrap_err().to_string();
    let e = err(
        r#"<OspSystemStructure><Simulators><Simulator name="a" source="m.fmu"/>
        <Simulator name="a" source="m.fmu"/></Simulators></OspSystemStructure>"#,
    );
    assert!(
        e.starts_with("OspSystemStructure.xml:2:9: two simulators are named \"a\""),
        "{e}"
    );
    let e = err(
        r#"<OspSystemStructure><Simulators><Simulator name="a" source="m.fmu"/></Simulators>
        <Functions><LinearTransformation name="f"/></Functions></OspSystemStructure>"#,
    );
    assert!(
        e.contains("function \"f\" has no SignalConnection to its signal in"),
        "{e}"
    );
    let e = err(r#"<OspSystemStructure><EndTime>soon</EndTime><Simulators/></OspSystemStructure>"#);
    assert!(
        e.contains("<EndTime>soon</EndTime> is not a finite number"),
        "{e}"
    );
    let e = err(r#"<SystemStructureDescription/>"#);
    assert!(e.contains("expected <OspSystemStructure>"), "{e}");
}
