//! The org.vdcosim annotations of an SSD: results, summary, isolate.

use super::*;

/// An SSD whose DefaultExperiment carries `annotations`.
fn with_experiment(annotations: &str) -> String {
    format!(
        r#"<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="r">
  <ssd:System name="r"/>
  <ssd:DefaultExperiment stopTime="2">{annotations}</ssd:DefaultExperiment>
</ssd:SystemStructureDescription>"#
    )
}

#[test]
fn results_annotation_sets_the_default_recording() {
    let ours = r#"<ssd:Annotations>
      <ssc:Annotation type="com.example"><Results outputInterval="9"/></ssc:Annotation>
      <ssc:Annotation type="org.vdcosim.results">
        <Results outputInterval="0.01">
          <Record variables="car.Brake.*"/>
          <Record variables=" car.Car.v "/>
        </Results>
      </ssc:Annotation>
    </ssd:Annotations>"#;
    let s = parse_ssd(&with_experiment(ours), "r.ssd").unwrap();
    assert_eq!(
        s.results,
        ResultSettings {
            output_interval: Some(0.01),
            record: vec!["car.Brake.*".into(), "car.Car.v".into()],
            summary: Vec::new(),
        }
    );
    assert_eq!(s.default_experiment.stop_time, Some(2.0));
    // none (only another tool's annotation): the defaults
    let other = r#"<ssc:Annotations><ssc:Annotation type="com.example"><Results outputInterval="9"/></ssc:Annotation></ssc:Annotations>"#;
    let s = parse_ssd(&with_experiment(other), "r.ssd").unwrap();
    assert_eq!(s.results, ResultSettings::default());
    // only an interval
    let interval = r#"<ssc:Annotations><ssc:Annotation type="org.vdcosim.results"><Results outputInterval="0.5"/></ssc:Annotation></ssc:Annotations>"#;
    let s = parse_ssd(&with_experiment(interval), "r.ssd").unwrap();
    assert_eq!(s.results.output_interval, Some(0.5));
    assert!(s.results.record.is_empty());
}

#[test]
fn bad_results_annotations_are_named() {
    let case = |inner: &str| {
        let a = format!(
            r#"<ssc:Annotations><ssc:Annotation type="org.vdcosim.results">{inner}</ssc:Annotation></ssc:Annotations>"#
        );
        parse_err(parse_ssd(&with_experiment(&a), "r.ssd")).3
    };
    assert!(case("<Other/>").contains("has no <Results>"));
    for dt in ["0", "-1", "INF", "NaN"] {
        let m = case(&format!(r#"<Results outputInterval="{dt}"/>"#));
        assert!(m.contains("must be a finite number > 0"), "{m}");
    }
    let m = case(r#"<Results outputInterval="x"/>"#);
    assert!(m.contains("is not a number"), "{m}");
    let m = case(r#"<Results><Record/></Results>"#);
    assert!(
        m.contains("missing the required attribute \"variables\""),
        "{m}"
    );
    let m = case(r#"<Results><Record variables=" "/></Results>"#);
    assert!(m.contains("names nothing"), "{m}");
}

#[test]
fn summary_annotation_names_the_quantities() {
    use crate::observer::{Quantity, QuantityKind};
    let a = r#"<ssc:Annotations><ssc:Annotation type="org.vdcosim.summary"><Summary>
      <Quantity kind="stopping_distance" speed="car.Car.v" brake="driver.brake" level="0.05"/>
      <Quantity kind="lap_time" name="lap 2" distance="driver.DM.s" from="377" length="376.99"/>
      <Quantity kind="max_ay" column=" car.Car.ay "/>
    </Summary></ssc:Annotation></ssc:Annotations>"#;
    let s = parse_ssd(&with_experiment(a), "r.ssd").unwrap();
    // no Record: every output is recorded, nothing to add
    assert!(s.results.record.is_empty());
    let recorded = a.replace(
        "<ssc:Annotations>",
        r#"<ssc:Annotations><ssc:Annotation type="org.vdcosim.results"><Results><Record variables="car.Car.v"/></Results></ssc:Annotation>"#,
    );
    let r = parse_ssd(&with_experiment(&recorded), "r.ssd").unwrap();
    assert_eq!(
        r.results.record,
        ["car.Car.v", "driver.brake", "driver.DM.s", "car.Car.ay"]
    );
    assert_eq!(
        s.results.summary,
        vec![
            Quantity {
                name: "stopping_distance".into(),
                kind: QuantityKind::StoppingDistance {
                    speed: "car.Car.v".into(),
                    brake: "driver.brake".into(),
                    level: 0.05,
                    standstill: 0.01,
                },
            },
            Quantity {
                name: "lap 2".into(),
                kind: QuantityKind::LapTime {
                    distance: "driver.DM.s".into(),
                    from: 377.0,
                    length: 376.99,
                },
            },
            Quantity {
                name: "max_ay".into(),
                kind: QuantityKind::MaxAy {
                    column: "car.Car.ay".into(),
                },
            },
        ]
    );
}

#[test]
fn bad_summary_annotations_are_named() {
    let case = |inner: &str| {
        let a = format!(
            r#"<ssc:Annotations><ssc:Annotation type="org.vdcosim.summary">{inner}</ssc:Annotation></ssc:Annotations>"#
        );
        parse_err(parse_ssd(&with_experiment(&a), "r.ssd")).3
    };
    let q = |quantities: &str| case(&format!("<Summary>{quantities}</Summary>"));
    assert!(case("<Other/>").contains("has no <Summary>"));
    let m = q(r#"<Quantity kind="top_speed"/>"#);
    assert!(
        m.contains("kind=\"top_speed\" is not a summary quantity"),
        "{m}"
    );
    let m = q(r#"<Quantity kind="max_ay"/>"#);
    assert!(m.contains("\"column\""), "{m}");
    let m = q(r#"<Quantity kind="max_ay" column=""/>"#);
    assert!(m.contains("names no column"), "{m}");
    let m = q(r#"<Quantity kind="mean_deceleration" speed="v" brake="b" level="-1"/>"#);
    assert!(
        m.contains("level=\"-1\" must be a finite number >= 0"),
        "{m}"
    );
    let m = q(r#"<Quantity kind="lap_time" distance="s"/>"#);
    assert!(m.contains("lap_time needs length"), "{m}");
    let m = q(r#"<Quantity kind="lap_time" distance="s" length="0"/>"#);
    assert!(
        m.contains("length=\"0\" must be a finite number > 0"),
        "{m}"
    );
    let m = q(r#"<Quantity kind="max_ay" column="a"/><Quantity kind="max_ay" column="b"/>"#);
    assert!(m.contains("a second quantity named \"max_ay\""), "{m}");
}

#[test]
fn the_isolate_annotation_marks_its_component_only() {
    let ssd = r#"<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="i">
  <ssd:System name="i"><ssd:Elements>
    <ssd:Component name="car" source="resources/Q.fmu">
      <ssd:Annotations><ssc:Annotation type="org.vdcosim.isolate"/></ssd:Annotations>
    </ssd:Component>
    <ssd:Component name="road" source="resources/R.fmu">
      <ssd:Annotations><ssc:Annotation type="com.example.isolate"/></ssd:Annotations>
    </ssd:Component>
    <ssd:Component name="other" source="resources/R.fmu"/>
  </ssd:Elements></ssd:System>
</ssd:SystemStructureDescription>"#;
    let s = parse_ssd(ssd, "i.ssd").unwrap();
    let isolated: Vec<(&str, bool)> = s
        .system
        .components
        .iter()
        .map(|c| (c.name.as_str(), c.isolate))
        .collect();
    assert_eq!(isolated, [("car", true), ("road", false), ("other", false)]);
}
