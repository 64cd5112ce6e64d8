use super::*;
use crate::error::{Error, Result};

/// Lookups the tests use (the master itself walks the lists).
impl System {
    pub(super) fn component(&self, name: &str) -> Option<&Component> {
        self.components.iter().find(|c| c.name == name)
    }
}

pub(super) const SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    version="1.0" name="QuarterCarTest">
  <ssd:System name="Root" description="top">
    <ssd:Connectors>
      <ssd:Connector name="road" kind="input"><ssc:Real unit="mm"/></ssd:Connector>
      <ssd:Connector name="acc" kind="output"><ssc:Real/></ssd:Connector>
      <ssd:Connector name="n" kind="parameter"><ssc:Integer/></ssd:Connector>
      <ssd:Connector name="b" kind="calculatedParameter"><ssc:Boolean/></ssd:Connector>
      <ssd:Connector name="s" kind="inout"><ssc:String/></ssd:Connector>
      <ssd:Connector name="e" kind="local"><ssc:Enumeration name="Mode"/></ssd:Connector>
      <ssd:Connector name="bin" kind="input"><ssc:Binary mime-type="application/octet-stream"/></ssd:Connector>
      <ssd:Connector name="untyped" kind="output">
        <ssd:ConnectorGeometry x="0" y="0.5"/>
      </ssd:Connector>
    </ssd:Connectors>
    <ssd:ParameterBindings>
      <ssd:ParameterBinding source="system.ssv"/>
    </ssd:ParameterBindings>
    <ssd:Elements>
      <ssd:Component name="car" source="resources/QuarterCar.fmu" type="application/x-fmu-sharedlibrary" implementation="CoSimulation">
        <ssd:Connectors>
          <ssd:Connector name="zr" kind="input"><ssc:Real unit="m"/></ssd:Connector>
          <ssd:Connector name="acc_s" kind="output"><ssc:Real unit="m/s2"/></ssd:Connector>
          <ssd:Connector name="ms" kind="parameter"/>
        </ssd:Connectors>
        <ssd:ElementGeometry x1="0" y1="0" x2="1" y2="1"/>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding type="application/x-ssp-parameter-set" prefix="car.">
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="inline">
                <ssv:Parameters>
                  <ssv:Parameter name="car.ms"><ssv:Real value="250.5" unit="kg"/></ssv:Parameter>
                  <ssv:Parameter name="car.n"><ssv:Integer value="-12345678901"/></ssv:Parameter>
                  <ssv:Parameter name="car.on"><ssv:Boolean value="true"/></ssv:Parameter>
                  <ssv:Parameter name="car.off"><ssv:Boolean value="0"/></ssv:Parameter>
                  <ssv:Parameter name="car.label"><ssv:String value="a &amp; b"/></ssv:Parameter>
                  <ssv:Parameter name="car.mode"><ssv:Enumeration value="Drive"/>
                    <ssc:Annotations><ssc:Annotation type="x"><foo/></ssc:Annotation></ssc:Annotations>
                  </ssv:Parameter>
                </ssv:Parameters>
                <ssv:Units>
                  <ssc:Unit name="kg"><ssc:BaseUnit kg="1"/></ssc:Unit>
                </ssv:Units>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
          <ssd:ParameterBinding source="./params/car.ssv"/>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="road" source="resources/Road.fmu"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="road" startConnector="z" endElement="car" endConnector="zr">
        <ssc:LinearTransformation factor="0.001"/>
      </ssd:Connection>
      <ssd:Connection startElement="car" startConnector="acc_s" endConnector="acc" suppressUnitConversion="true">
        <ssc:LinearTransformation offset="-9.81"/>
        <ssd:ConnectionGeometry pointsX="0 1" pointsY="0 1"/>
      </ssd:Connection>
      <ssd:Connection startConnector="road" endElement="road" endConnector="offset">
        <ssc:LinearTransformation factor="2" offset="1e-3"/>
      </ssd:Connection>
      <ssd:Connection startElement="road" startConnector="mode" endElement="car" endConnector="mode">
        <ssc:EnumerationMappingTransformation><ssc:MapEntry source="A" target="B"/></ssc:EnumerationMappingTransformation>
      </ssd:Connection>
      <ssd:Connection startElement="" startConnector="n" endElement="car" endConnector="n"/>
    </ssd:Connections>
    <ssd:SystemGeometry x1="0" y1="0" x2="10" y2="10"/>
  </ssd:System>
  <ssd:Enumerations>
    <ssc:Enumeration name="Mode"><ssc:Item name="Drive" value="1"/></ssc:Enumeration>
  </ssd:Enumerations>
  <ssd:Units>
    <ssc:Unit name="m/s2"><ssc:BaseUnit m="1" s="-2"/></ssc:Unit>
    <ssc:Unit name="mm"><ssc:BaseUnit m="1" factor="0.001"/></ssc:Unit>
    <ssc:Unit name="degC"><ssc:BaseUnit K="1" offset="273.15"/></ssc:Unit>
  </ssd:Units>
  <ssd:DefaultExperiment startTime="0.5" stopTime="3">
    <ssc:Annotations/>
  </ssd:DefaultExperiment>
  <ssc:Annotations>
    <ssc:Annotation type="com.example"><Whatever/></ssc:Annotation>
  </ssc:Annotations>
</ssd:SystemStructureDescription>
"#;

pub(super) const CAR_SSV: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="car">
  <ssv:Parameters>
    <ssv:Parameter name="ks"><ssv:Real value="20000"/></ssv:Parameter>
    <ssv:Parameter name="cs"><ssv:Real value="1.5" unit="kN.s/m"/></ssv:Parameter>
  </ssv:Parameters>
  <ssv:Units>
    <ssc:Unit xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" name="kN.s/m"><ssc:BaseUnit kg="1" s="-1" factor="1000"/></ssc:Unit>
  </ssv:Units>
</ssv:ParameterSet>
"#;

pub(super) const SYSTEM_SSV: &str = r#"<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="sys">
  <ssv:Parameters><ssv:Parameter name="car.kt"><ssv:Real value="1e5"/></ssv:Parameter></ssv:Parameters>
</ssv:ParameterSet>"#;

pub(super) fn parse_err(result: Result<impl std::fmt::Debug>) -> (String, usize, usize, String) {
    match result {
        Err(Error::Parse {
            file,
            line,
            column,
            message,
        }) => (file, line, column, message),
        other => panic!("expected a parse error, got {other:?}"),
    }
}

pub(super) fn invalid(result: Result<impl std::fmt::Debug>) -> String {
    match result {
        Err(Error::Invalid(message)) => message,
        other => panic!("expected Error::Invalid, got {other:?}"),
    }
}

#[test]
fn parses_every_element() {
    let s = parse_ssd(SSD, "test.ssd").unwrap();
    assert_eq!(s.name, "QuarterCarTest");
    assert_eq!(s.version, "1.0");
    assert_eq!(s.default_experiment.start_time, Some(0.5));
    assert_eq!(s.default_experiment.stop_time, Some(3.0));
    assert_eq!(s.default_experiment.step_size, None);
    assert_eq!(s.default_experiment.tolerance, None);

    assert_eq!(s.units.len(), 3);
    assert_eq!(s.units[0].name, "m/s2");
    assert_eq!(s.units[0].base_unit.exponents, [0, 1, -2, 0, 0, 0, 0, 0]);
    let mm = &s.unit("mm").unwrap().base_unit;
    assert_eq!((mm.factor, mm.offset), (0.001, 0.0));
    let degc = &s.unit("degC").unwrap().base_unit;
    assert_eq!(degc.exponents, [0, 0, 0, 0, 1, 0, 0, 0]);
    assert_eq!((degc.factor, degc.offset), (1.0, 273.15));

    let sys = &s.system;
    assert_eq!(sys.name, "Root");
    let kinds: Vec<(&str, ConnectorKind, Option<ConnectorType>)> = sys
        .connectors
        .iter()
        .map(|c| (c.name.as_str(), c.kind, c.ty.clone()))
        .collect();
    use ConnectorKind as K;
    assert_eq!(
        kinds,
        [
            (
                "road",
                K::Input,
                Some(ConnectorType::Real {
                    unit: Some("mm".into())
                })
            ),
            ("acc", K::Output, Some(ConnectorType::Real { unit: None })),
            ("n", K::Parameter, Some(ConnectorType::Integer)),
            ("b", K::CalculatedParameter, Some(ConnectorType::Boolean)),
            ("s", K::Inout, Some(ConnectorType::String)),
            (
                "e",
                K::Local,
                Some(ConnectorType::Enumeration {
                    name: Some("Mode".into())
                })
            ),
            ("bin", K::Input, Some(ConnectorType::Binary)),
            ("untyped", K::Output, None),
        ]
    );
    assert_eq!(sys.connectors[0].line, 8);
    assert_eq!(sys.connector("acc").unwrap().line, 9);

    assert_eq!(sys.parameter_bindings.len(), 1);
    assert_eq!(
        sys.parameter_bindings[0].source.as_deref(),
        Some("system.ssv")
    );
    assert!(sys.parameter_bindings[0].values.is_none());
    assert_eq!(sys.parameter_bindings[0].line, 20);

    assert_eq!(sys.components.len(), 2);
    let car = sys.component("car").unwrap();
    assert_eq!(car.source, "resources/QuarterCar.fmu");
    assert_eq!(
        car.component_type.as_deref(),
        Some("application/x-fmu-sharedlibrary")
    );
    assert_eq!(car.implementation.as_deref(), Some("CoSimulation"));
    assert_eq!(car.line, 23);
    assert_eq!(car.connectors.len(), 3);
    assert_eq!(car.connector("ms").unwrap().kind, K::Parameter);
    assert_eq!(car.connector("ms").unwrap().ty, None);
    assert_eq!(
        car.connector("acc_s").unwrap().ty,
        Some(ConnectorType::Real {
            unit: Some("m/s2".into())
        })
    );

    assert_eq!(car.parameter_bindings.len(), 2);
    let inline = &car.parameter_bindings[0];
    assert_eq!(inline.source, None);
    assert_eq!(inline.prefix.as_deref(), Some("car."));
    let set = inline.values.as_ref().unwrap();
    assert_eq!(set.name.as_deref(), Some("inline"));
    let values: Vec<(&str, &ParameterValue)> = set
        .parameters
        .iter()
        .map(|p| (p.name.as_str(), &p.value))
        .collect();
    assert_eq!(
        values,
        [
            (
                "car.ms",
                &ParameterValue::Real {
                    value: 250.5,
                    unit: Some("kg".into())
                }
            ),
            ("car.n", &ParameterValue::Integer(-12345678901)),
            ("car.on", &ParameterValue::Boolean(true)),
            ("car.off", &ParameterValue::Boolean(false)),
            ("car.label", &ParameterValue::String("a & b".into())),
            ("car.mode", &ParameterValue::Enumeration("Drive".into())),
        ]
    );
    assert_eq!(set.parameters[0].line, 35);
    assert_eq!(set.units.len(), 1);
    assert_eq!(set.units[0].name, "kg");
    assert_eq!(set.units[0].base_unit.exponents, [1, 0, 0, 0, 0, 0, 0, 0]);
    let external = &car.parameter_bindings[1];
    assert_eq!(external.source.as_deref(), Some("./params/car.ssv"));
    assert_eq!(external.prefix, None);
    assert!(external.values.is_none());

    let road = sys.component("road").unwrap();
    assert_eq!(road.component_type, None);
    assert_eq!(road.implementation, None);
    assert!(road.connectors.is_empty() && road.parameter_bindings.is_empty());

    let c = &sys.connections;
    assert_eq!(c.len(), 5);
    assert_eq!(c[0].start_element.as_deref(), Some("road"));
    assert_eq!(c[0].start_connector, "z");
    assert_eq!(c[0].end_element.as_deref(), Some("car"));
    assert_eq!(c[0].end_connector, "zr");
    assert!(!c[0].suppress_unit_conversion);
    assert_eq!(
        c[0].transformation,
        Some(Transformation::Linear {
            factor: 0.001,
            offset: 0.0
        })
    );
    assert_eq!(c[0].line, 56);
    assert_eq!(c[1].end_element, None);
    assert!(c[1].suppress_unit_conversion);
    assert_eq!(
        c[1].transformation,
        Some(Transformation::Linear {
            factor: 1.0,
            offset: -9.81
        })
    );
    assert_eq!(c[2].start_element, None);
    assert_eq!(
        c[2].transformation,
        Some(Transformation::Linear {
            factor: 2.0,
            offset: 1e-3
        })
    );
    assert_eq!(
        c[3].transformation,
        Some(Transformation::EnumerationMapping(vec![(
            "A".into(),
            "B".into()
        )]))
    );
    assert_eq!(c[4].start_element, None, "startElement=\"\" is the system");
    assert_eq!(c[4].transformation, None);
}

#[test]
fn any_prefix_or_none() {
    let xml = r#"<SystemStructureDescription xmlns="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:c="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="plain">
  <System name="S">
    <Elements><Component name="a" source="a.fmu"><Connectors><Connector name="y" kind="output"><c:Real unit="m"/></Connector></Connectors></Component></Elements>
    <Connections><Connection startElement="a" startConnector="y" endConnector="out"><c:LinearTransformation/></Connection></Connections>
  </System>
</SystemStructureDescription>"#;
    let s = parse_ssd(xml, "plain.ssd").unwrap();
    assert_eq!(
        s.system.components[0].connectors[0].ty,
        Some(ConnectorType::Real {
            unit: Some("m".into())
        })
    );
    assert_eq!(
        s.system.connections[0].transformation,
        Some(Transformation::Linear {
            factor: 1.0,
            offset: 0.0
        })
    );
    assert_eq!(s.default_experiment.start_time, None);
    assert!(s.units.is_empty());
}

#[test]
fn parses_ssv_files() {
    let set = parse_ssv(CAR_SSV, "car.ssv").unwrap();
    assert_eq!(set.name.as_deref(), Some("car"));
    assert_eq!(set.parameters.len(), 2);
    assert_eq!(
        set.parameters[0].value,
        ParameterValue::Real {
            value: 20000.0,
            unit: None
        }
    );
    assert_eq!(set.parameters[1].line, 5);
    assert_eq!(set.units[0].base_unit.factor, 1000.0);

    let (file, line, column, message) =
            parse_err(parse_ssv("<ssv:ParameterSet>\n  <ssv:Parameters>\n    <ssv:Parameter name=\"x\"><ssv:Real/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>", "p.ssv"));
    assert_eq!((file.as_str(), line, column), ("p.ssv", 3, 29));
    assert_eq!(
        message,
        "parameter \"x\" <ssv:Real> is missing the required attribute \"value\""
    );
    let (_, line, column, message) = parse_err(parse_ssv(
            "<ssv:ParameterSet>\n<ssv:Parameters>\n<ssv:Parameter name=\"x\"/>\n</ssv:Parameters></ssv:ParameterSet>",
            "p.ssv",
        ));
    assert_eq!((line, column), (3, 1));
    assert!(
        message.contains("parameter \"x\" has no value"),
        "{message}"
    );
    let (_, _, _, message) = parse_err(parse_ssv(
            "<ssv:ParameterSet><ssv:Parameters><ssv:Parameter name=\"x\"><ssv:Integer value=\"1.5\"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>",
            "p.ssv",
        ));
    assert_eq!(
        message,
        "parameter \"x\" <ssv:Integer>: value=\"1.5\" is not an integer"
    );
    let (_, _, _, message) = parse_err(parse_ssv(
            "<ssv:ParameterSet><ssv:Parameters><ssv:Parameter name=\"x\"><ssv:Real value=\"1\"/></ssv:Parameter><ssv:Parameter name=\"x\"><ssv:Real value=\"2\"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>",
            "p.ssv",
        ));
    assert!(message.contains("given twice"), "{message}");
    let message = invalid(parse_ssv(
            "<ssv:ParameterSet>\n<ssv:Parameters><ssv:Parameter name=\"x\"><ssv:Binary value=\"00\"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>",
            "p.ssv",
        ));
    assert_eq!(
        message,
        "p.ssv:2: parameter \"x\": binary parameter values are not supported"
    );
    let (_, _, _, message) = parse_err(parse_ssv(SSD, "x.ssv"));
    assert!(message.contains("expected <ssv:ParameterSet>"), "{message}");
}

#[test]
fn ssd_errors_name_file_line_and_column() {
    // malformed XML
    let broken = SSD.replace(
        "</ssd:Connectors>\n    <ssd:ParameterBindings>",
        "</ssd:Connector>\n    <ssd:ParameterBindings>",
    );
    let (file, line, column, message) = parse_err(parse_ssd(&broken, "sys.ssd"));
    assert_eq!((file.as_str(), line, column), ("sys.ssd", 18, 5));
    assert!(message.contains("</ssd:Connectors>"), "{message}");
    let (_, line, column, _) = parse_err(parse_ssd("<ssd:SystemStructureDescription version=\"1.0\" name=\"x\">\n  <ssd:System name=\"s\" name=\"t\"/>\n</ssd:SystemStructureDescription>", "d.ssd"));
    assert_eq!((line, column), (2, 24));

    // missing and bad attributes
    let doc = |body: &str| {
        format!("<ssd:SystemStructureDescription version=\"1.0\" name=\"x\">\n<ssd:System name=\"S\">\n{body}\n</ssd:System></ssd:SystemStructureDescription>")
    };
    let (_, line, column, message) = parse_err(parse_ssd(
        &doc("<ssd:Elements>\n  <ssd:Component name=\"c\"/></ssd:Elements>"),
        "d.ssd",
    ));
    assert_eq!((line, column), (4, 3));
    assert_eq!(
        message,
        "component \"c\" is missing the required attribute \"source\""
    );
    let (_, line, _, message) = parse_err(parse_ssd(
        &doc("<ssd:Connectors><ssd:Connector name=\"u\"/></ssd:Connectors>"),
        "d.ssd",
    ));
    assert_eq!(line, 3);
    assert_eq!(
        message,
        "connector \"u\" is missing the required attribute \"kind\""
    );
    let (_, _, _, message) = parse_err(parse_ssd(
        &doc("<ssd:Connectors><ssd:Connector name=\"u\" kind=\"in\"/></ssd:Connectors>"),
        "d.ssd",
    ));
    assert!(
        message.starts_with("connector \"u\": kind=\"in\" is not one of input"),
        "{message}"
    );
    let (_, _, _, message) = parse_err(parse_ssd(&doc("<ssd:Connections><ssd:Connection startElement=\"a\" startConnector=\"y\" endElement=\"b\"/></ssd:Connections>"), "d.ssd"));
    assert_eq!(
        message,
        "<ssd:Connection> is missing the required attribute \"endConnector\""
    );
    let (_, _, _, message) = parse_err(parse_ssd(&doc("<ssd:Connections><ssd:Connection startConnector=\"y\" endConnector=\"z\" suppressUnitConversion=\"yes\"/></ssd:Connections>"), "d.ssd"));
    assert!(
        message.contains("suppressUnitConversion=\"yes\" is not a boolean"),
        "{message}"
    );
    let (_, _, _, message) = parse_err(parse_ssd(&doc("<ssd:Connections><ssd:Connection startConnector=\"y\" endConnector=\"z\"><ssc:LinearTransformation factor=\"x\"/></ssd:Connection></ssd:Connections>"), "d.ssd"));
    assert_eq!(
        message,
        "<ssc:LinearTransformation>: factor=\"x\" is not a number"
    );
    let (_, _, _, message) = parse_err(parse_ssd(&doc("<ssd:Elements><ssd:Component name=\"c\" source=\"c.fmu\"/><ssd:Component name=\"c\" source=\"d.fmu\"/></ssd:Elements>"), "d.ssd"));
    assert!(message.contains("two elements named \"c\""), "{message}");
    let (_, line, _, message) = parse_err(parse_ssd(
        &doc(
            "<ssd:ParameterBindings>\n<ssd:ParameterBinding prefix=\"x\"/></ssd:ParameterBindings>",
        ),
        "d.ssd",
    ));
    assert_eq!(line, 4);
    assert!(message.contains("neither a source"), "{message}");
    let (_, _, _, message) = parse_err(parse_ssd(&doc("<ssd:ParameterBindings><ssd:ParameterBinding source=\"a.ssv\"><ssd:ParameterValues><ssv:ParameterSet version=\"1.0\" name=\"p\"/></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>"), "d.ssd"));
    assert!(
        message.contains("both source=\"a.ssv\" and inline"),
        "{message}"
    );
    let (_, _, _, message) = parse_err(parse_ssd(
        "<ssd:SystemStructureDescription version=\"1.0\" name=\"x\"/>",
        "d.ssd",
    ));
    assert_eq!(message, "system structure \"x\" has no <ssd:System>");
    let (_, _, _, message) = parse_err(parse_ssd(
        "<ssd:SystemStructureDescription name=\"x\"/>",
        "d.ssd",
    ));
    assert!(message.contains("\"version\""), "{message}");
    let (_, _, _, message) = parse_err(parse_ssd("<ssd:SystemStructureDescription version=\"1.0\" name=\"x\"><ssd:System name=\"s\"/><ssd:Units><ssc:Unit name=\"m\"/></ssd:Units></ssd:SystemStructureDescription>", "d.ssd"));
    assert_eq!(message, "unit \"m\" has no <ssc:BaseUnit>");
    let (_, _, _, message) = parse_err(parse_ssd(CAR_SSV, "d.ssd"));
    assert!(
        message.contains("expected <ssd:SystemStructureDescription>"),
        "{message}"
    );

    // two elements of one name, a component and a system
    let (_, line, _, message) = parse_err(parse_ssd(&doc("<ssd:Elements>\n<ssd:Component name=\"c\" source=\"c.fmu\"/>\n  <ssd:System name=\"c\"/>\n</ssd:Elements>"), "d.ssd"));
    assert_eq!(line, 5);
    assert_eq!(
        message,
        "system \"S\" has two elements named \"c\" (first on line 4)"
    );
    // unsupported features
    let message = invalid(parse_ssd(&doc("<ssd:Elements><ssd:SignalDictionaryReference name=\"sd\" dictionary=\"d\"/></ssd:Elements>"), "d.ssd"));
    assert!(
        message.contains("signal dictionaries are not supported"),
        "{message}"
    );
    let message = invalid(parse_ssd(&doc("<ssd:ParameterBindings><ssd:ParameterBinding source=\"a.ssv\"><ssd:ParameterMapping type=\"text/csv\" source=\"m.csv\"/></ssd:ParameterBinding></ssd:ParameterBindings>"), "d.ssd"));
    assert!(
        message.starts_with("d.ssd:3: parameter mapping of type \"text/csv\""),
        "{message}"
    );
    let message = invalid(parse_ssd(&doc("<ssd:ParameterBindings><ssd:ParameterBinding source=\"a.xml\" type=\"application/xml\"/></ssd:ParameterBindings>"), "d.ssd"));
    assert!(
        message.contains("type \"application/xml\" is not supported"),
        "{message}"
    );
    let message = invalid(parse_ssd(&doc("<ssd:ParameterBindings><ssd:ParameterBinding source=\"a.ssv\" sourceBase=\"component\"/></ssd:ParameterBindings>"), "d.ssd"));
    assert!(message.contains("sourceBase=\"component\""), "{message}");
}

#[test]
fn root_namespaces_are_checked() {
    let ssd = |ns: &str| {
        format!("<ssd:SystemStructureDescription xmlns:ssd=\"{ns}\" version=\"1.0\" name=\"x\"><ssd:System name=\"s\"/></ssd:SystemStructureDescription>")
    };
    assert!(parse_ssd(&ssd(NS_SSD), "d.ssd").is_ok());
    let message = invalid(parse_ssd(&ssd("http://example.com/ssd"), "d.ssd"));
    assert!(
        message.contains("d.ssd: the root element <ssd:SystemStructureDescription> is in the namespace \"http://example.com/ssd\""),
        "{message}"
    );
    // none at all: read (with a warning)
    assert!(parse_ssd(
        "<SystemStructureDescription version=\"1.0\" name=\"x\"><System name=\"s\"/></SystemStructureDescription>",
        "d.ssd"
    )
    .is_ok());
    let ssv = format!("<ssv:ParameterSet xmlns:ssv=\"{NS_SSD}\" version=\"1.0\" name=\"p\"/>");
    assert!(invalid(parse_ssv(&ssv, "p.ssv")).contains(NS_SSV));
}

#[test]
fn nested_systems_and_parameter_mappings() {
    let ssd = format!(
        r#"<ssd:SystemStructureDescription xmlns:ssd="{NS_SSD}" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssm="{NS_SSM}" version="1.0" name="h">
  <ssd:System name="root">
    <ssd:Connectors><ssd:Connector name="k" kind="parameter"><ssc:Real/></ssd:Connector></ssd:Connectors>
    <ssd:ParameterBindings>
      <ssd:ParameterBinding source="p.ssv"><ssd:ParameterMapping source="m.ssm"/></ssd:ParameterBinding>
      <ssd:ParameterBinding source="q.ssv">
        <ssd:ParameterMapping><ssm:ParameterMapping version="1.0">
          <ssm:MappingEntry source="a" target="sub.x" suppressUnitConversion="true"><ssc:LinearTransformation factor="2"/></ssm:MappingEntry>
          <ssm:MappingEntry source="b" target="sub.g.on"><ssc:BooleanMappingTransformation><ssc:MapEntry source="true" target="false"/><ssc:MapEntry source="false" target="true"/></ssc:BooleanMappingTransformation></ssm:MappingEntry>
          <ssm:MappingEntry source="n" target="sub.g.n"><ssc:IntegerMappingTransformation><ssc:MapEntry source="1" target="10"/></ssc:IntegerMappingTransformation></ssm:MappingEntry>
        </ssm:ParameterMapping></ssd:ParameterMapping>
      </ssd:ParameterBinding>
    </ssd:ParameterBindings>
    <ssd:Elements>
      <ssd:System name="sub">
        <ssd:Connectors><ssd:Connector name="x" kind="input"/></ssd:Connectors>
        <ssd:Elements><ssd:System name="deeper"/><ssd:Component name="g" source="g.fmu"/></ssd:Elements>
      </ssd:System>
    </ssd:Elements>
  </ssd:System>
</ssd:SystemStructureDescription>"#
    );
    let st = parse_ssd(&ssd, "h.ssd").unwrap();
    let root = &st.system;
    assert_eq!(root.systems.len(), 1);
    let sub = &root.systems[0];
    assert_eq!(sub.name, "sub");
    assert_eq!(sub.systems[0].name, "deeper");
    assert_eq!(sub.components[0].name, "g");
    assert_eq!(sub.connector("x").unwrap().kind, ConnectorKind::Input);
    assert_eq!(root.all_components().count(), 1);
    let m = root.parameter_bindings[0].mapping.as_ref().unwrap();
    assert_eq!(m.source.as_deref(), Some("m.ssm"));
    assert!(
        m.entries.is_none(),
        "an external mapping is loaded by SspPackage::open"
    );
    let entries = root.parameter_bindings[1]
        .mapping
        .as_ref()
        .unwrap()
        .entries
        .as_ref()
        .unwrap();
    assert_eq!(entries.len(), 3);
    assert_eq!(
        (entries[0].source.as_str(), entries[0].target.as_str()),
        ("a", "sub.x")
    );
    assert!(entries[0].suppress_unit_conversion);
    assert_eq!(
        entries[0].transformation,
        Some(Transformation::Linear {
            factor: 2.0,
            offset: 0.0
        })
    );
    assert_eq!(
        entries[1].transformation,
        Some(Transformation::BooleanMapping(vec![
            (true, false),
            (false, true)
        ]))
    );
    assert_eq!(
        entries[2].transformation,
        Some(Transformation::IntegerMapping(vec![(1, 10)]))
    );

    let ssm = format!(
        r#"<ssm:ParameterMapping xmlns:ssm="{NS_SSM}" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0">
  <ssm:MappingEntry source="s" target="t1"/>
  <ssm:MappingEntry source="s" target="t2"><ssc:EnumerationMappingTransformation><ssc:MapEntry source="Dry" target="Wet"/></ssc:EnumerationMappingTransformation></ssm:MappingEntry>
</ssm:ParameterMapping>"#
    );
    let e = parse_ssm(&ssm, "m.ssm").unwrap();
    assert_eq!(e.len(), 2);
    assert_eq!(e[1].line, 3);
    assert_eq!(
        e[1].transformation,
        Some(Transformation::EnumerationMapping(vec![(
            "Dry".into(),
            "Wet".into()
        )]))
    );
    // one target twice, an empty table, the wrong root, a foreign namespace
    let twice = ssm.replace("target=\"t2\"", "target=\"t1\"");
    let (_, _, _, message) = parse_err(parse_ssm(&twice, "m.ssm"));
    assert!(
        message.contains("target \"t1\" is mapped twice (first on line 2)"),
        "{message}"
    );
    let empty = ssm.replace("<ssc:MapEntry source=\"Dry\" target=\"Wet\"/>", "");
    let (_, line, _, message) = parse_err(parse_ssm(&empty, "m.ssm"));
    assert_eq!(line, 3);
    assert!(message.contains("has no <ssc:MapEntry>"), "{message}");
    let (_, _, _, message) = parse_err(parse_ssm(SSD, "m.ssm"));
    assert!(
        message.contains("expected <ssm:ParameterMapping>"),
        "{message}"
    );
    let message = invalid(parse_ssm(&ssm.replace(NS_SSM, NS_SSV), "m.ssm"));
    assert!(message.contains("not SSP 1.0's"), "{message}");
}

mod annotations;
