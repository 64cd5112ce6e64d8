//! Nested systems resolved on real FMUs (descriptions only, no binaries loaded): connections
//! through system connectors become plain links with their transformations and units
//! composed; values bound to system connectors reach the variables behind them.

use cosim::ssp::SspPackage;
use cosim::system::System;
use cosim::values::Value;

mod common;

use common::fmus;

const HEAD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="h"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:ssm="http://ssp-standard.org/SSP1/SystemStructureParameterMapping">"#;

const UNITS: &str = r#"<ssd:Units>
  <ssc:Unit name="mm"><ssc:BaseUnit m="1" factor="0.001"/></ssc:Unit>
  <ssc:Unit name="g"><ssc:BaseUnit kg="1" factor="0.001"/></ssc:Unit>
</ssd:Units>"#;

/// The system `root` (its inner XML given) with the FMUs beside it.
fn resolve(root: &str) -> (tempfile::TempDir, cosim::Result<System>) {
    let dir = tempfile::tempdir().unwrap();
    for f in ["MassSpringDamper.fmu", "QuarterCar.fmu"] {
        std::fs::copy(fmus().join(f), dir.path().join(f)).unwrap();
    }
    let ssd = format!(
        "{HEAD}\n<ssd:System name=\"root\">\n{root}\n</ssd:System>\n{UNITS}\n</ssd:SystemStructureDescription>\n"
    );
    std::fs::write(dir.path().join("SystemStructure.ssd"), ssd).unwrap();
    let sys = SspPackage::open(dir.path()).and_then(|p| System::from_ssp(&p, false));
    (dir, sys)
}

/// root { msd; sub { car } }, `sub` having an input `zr` (mm) and a parameter `mass` (kg).
fn plant(root_connectors: &str, bindings: &str, connections: &str, inner: &str) -> String {
    format!(
        r#"{root_connectors}
{bindings}
<ssd:Elements>
  <ssd:Component name="msd" source="MassSpringDamper.fmu"/>
  <ssd:System name="sub">
    <ssd:Connectors>
      <ssd:Connector name="zr" kind="input"><ssc:Real unit="mm"/></ssd:Connector>
      <ssd:Connector name="mass" kind="parameter"><ssc:Real unit="kg"/></ssd:Connector>
    </ssd:Connectors>
    <ssd:Elements><ssd:Component name="car" source="QuarterCar.fmu"/></ssd:Elements>
    <ssd:Connections>
      {inner}
    </ssd:Connections>
  </ssd:System>
</ssd:Elements>
<ssd:Connections>
  {connections}
</ssd:Connections>"#
    )
}

const INNER: &str = r#"<ssd:Connection startConnector="zr" endElement="car" endConnector="zr"/>
      <ssd:Connection startConnector="mass" endElement="car" endConnector="ms"/>"#;

#[test]
fn transformations_and_units_compose_through_system_connectors() {
    // msd.x (m) -> x2 -> sub.zr (mm) -> sub.car.zr (m): 2 * 1000 * 0.001
    let (_d, sys) = resolve(&plant(
        "",
        "",
        r#"<ssd:Connection startElement="msd" startConnector="x" endElement="sub" endConnector="zr"><ssc:LinearTransformation factor="2" offset="0.001"/></ssd:Connection>"#,
        INNER,
    ));
    let sys = sys.unwrap();
    let names: Vec<&str> = sys.instances.iter().map(|i| i.name.as_str()).collect();
    assert_eq!(names, ["msd", "sub.car"]);
    assert_eq!(sys.links.len(), 1);
    let l = &sys.links[0];
    assert_eq!(
        (sys.qualified(l.from), sys.qualified(l.to)),
        ("msd.x".to_string(), "sub.car.zr".to_string())
    );
    assert!((l.factor - 2.0).abs() < 1e-15, "{}", l.factor);
    // the offset is in the start connector's unit (m), carried through mm and back
    assert!((l.offset - 0.001).abs() < 1e-15, "{}", l.offset);
    // --set and the endpoints take the path
    let mut sys = sys;
    sys.set("sub.car.ms=250").unwrap();
    let e = sys
        .qualified_endpoint("sub.car.ms", "test")
        .expect("sub.car.ms");
    assert_eq!(sys.overrides, vec![(e, Value::Real(250.0))]);
}

#[test]
fn a_value_bound_to_a_system_connector_reaches_the_variables_behind_it() {
    // root.m_total (g) -> sub.mass (kg) -> sub.car.ms (kg); the sub-system's own binding of
    // car.ms comes first, the root's wins
    let connectors = r#"<ssd:Connectors><ssd:Connector name="m_total" kind="parameter"><ssc:Real unit="g"/></ssd:Connector></ssd:Connectors>"#;
    let bindings = r#"<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
  <ssv:Parameter name="m_total"><ssv:Real value="250000" unit="g"/></ssv:Parameter>
  <ssv:Parameter name="sub.car.mu"><ssv:Real value="31"/></ssv:Parameter>
</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>"#;
    let inner_binding = r#"<ssd:Connection startConnector="zr" endElement="car" endConnector="zr"/>
      <ssd:Connection startConnector="mass" endElement="car" endConnector="ms"/>"#;
    let root = plant(
        connectors,
        bindings,
        r#"<ssd:Connection startElement="msd" startConnector="x" endElement="sub" endConnector="zr"/>
  <ssd:Connection startConnector="m_total" endElement="sub" endConnector="mass"/>"#,
        inner_binding,
    )
    .replace(
        "<ssd:Elements><ssd:Component name=\"car\"",
        r#"<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="q"><ssv:Parameters>
  <ssv:Parameter name="car.ms"><ssv:Real value="100"/></ssv:Parameter>
</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
    <ssd:Elements><ssd:Component name="car""#,
    );
    let (_d, sys) = resolve(&root);
    let sys = sys.unwrap();
    let values: Vec<(String, Value)> = sys
        .start_values
        .iter()
        .map(|(e, v)| (sys.qualified(*e), v.clone()))
        .collect();
    assert_eq!(
        values,
        vec![
            ("sub.car.ms".to_string(), Value::Real(100.0)),
            ("sub.car.ms".to_string(), Value::Real(250.0)),
            ("sub.car.mu".to_string(), Value::Real(31.0)),
        ],
        "inner first, the root's after it (later wins)"
    );
}

fn error(root: &str) -> String {
    match resolve(root).1 {
        Ok(_) => panic!("accepted"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn system_connector_errors() {
    let to_sub = r#"<ssd:Connection startElement="msd" startConnector="x" endElement="sub" endConnector="zr"/>"#;
    // driven twice
    let twice = format!(
        "{to_sub}\n<ssd:Connection startElement=\"msd\" startConnector=\"v\" endElement=\"sub\" endConnector=\"zr\"/>"
    );
    let e = error(&plant("", "", &twice, INNER));
    assert!(e.contains("sub.zr is already driven by msd.x"), "{e}");
    // a cycle of system connectors inside the sub-system
    let cycle = r#"<ssd:Connection startConnector="zr" endConnector="mass"/>
      <ssd:Connection startConnector="mass" endConnector="zr"/>
      <ssd:Connection startConnector="zr" endElement="car" endConnector="zr"/>"#;
    let e = error(&plant("", "", "", cycle));
    assert!(e.contains("form a cycle of system connectors"), "{e}");
    // dangling: nothing drives sub.zr
    let e = error(&plant("", "", "", INNER));
    assert!(
        e.contains("dangling system connector: input connector sub.zr is not driven"),
        "{e}"
    );
    // an unknown element and an unknown connector of a sub-system
    let e = error(&plant(
        "",
        "",
        &to_sub.replace("endElement=\"sub\"", "endElement=\"subb\""),
        INNER,
    ));
    assert!(
        e.contains("there is no component \"subb\" in system \"root\" (elements: msd, sub)"),
        "{e}"
    );
    // an inline mapping to a parameter that does not exist
    let mapping = r#"<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
  <ssv:Parameter name="m"><ssv:Real value="1"/></ssv:Parameter>
</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues>
<ssd:ParameterMapping><ssm:ParameterMapping version="1.0"><ssm:MappingEntry source="m" target="sub.car.nothing"/></ssm:ParameterMapping></ssd:ParameterMapping>
</ssd:ParameterBinding></ssd:ParameterBindings>"#;
    let e = error(&plant("", mapping, to_sub, INNER));
    assert!(
        e.contains("mapping entry \"m\" -> \"sub.car.nothing\"")
            && e.contains("has no variable \"nothing\""),
        "{e}"
    );
}
