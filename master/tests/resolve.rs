//! Resolution and ordering on real FMUs (target/fmus/ from scripts/build.sh, else built by
//! the tests themselves, see common/): algebraic loops found and named, feedthrough-aware
//! Gauss-Seidel order, connection checks.

use cosim::algorithm::{loop_name, ordering, step_order, InitStep};
use cosim::ssp::SspPackage;
use cosim::system::System;

mod common;

use common::fmus;

/// A system directory with `components` (name, FMU file) and `connections` (a.x -> b.y),
/// unit conversion suppressed (the loops below connect accelerations to positions).
fn system(
    components: &[(&str, &str)],
    connections: &[(&str, &str)],
) -> (tempfile::TempDir, System) {
    let dir = tempfile::tempdir().unwrap();
    let mut elements = String::new();
    for (name, fmu) in components {
        std::fs::copy(fmus().join(fmu), dir.path().join(fmu)).unwrap();
        elements += &format!("<ssd:Component name=\"{name}\" source=\"{fmu}\"/>\n");
    }
    let mut conns = String::new();
    for (from, to) in connections {
        let (a, x) = from.split_once('.').unwrap();
        let (b, y) = to.split_once('.').unwrap();
        conns += &format!(
            "<ssd:Connection startElement=\"{a}\" startConnector=\"{x}\" endElement=\"{b}\" endConnector=\"{y}\" suppressUnitConversion=\"true\"/>\n"
        );
    }
    let ssd = format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="t" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription">
<ssd:System name="t"><ssd:Elements>{elements}</ssd:Elements><ssd:Connections>{conns}</ssd:Connections></ssd:System>
</ssd:SystemStructureDescription>"#
    );
    std::fs::write(dir.path().join("SystemStructure.ssd"), ssd).unwrap();
    let sys = System::from_ssp(&SspPackage::open(dir.path()).unwrap(), false).unwrap();
    (dir, sys)
}

#[test]
fn an_algebraic_loop_through_direct_feedthrough_is_found_and_named() {
    // MassSpringDamper.a depends directly on x_base: a1 -> x_base2, a2 -> x_base1 is a loop
    let (_d, sys) = system(
        &[
            ("m1", "MassSpringDamper.fmu"),
            ("m2", "MassSpringDamper.fmu"),
        ],
        &[("m1.a", "m2.x_base"), ("m2.a", "m1.x_base")],
    );
    let o = ordering(&sys);
    assert_eq!(o.loops, vec![vec![0, 1]]);
    // initialization solves the loop as one block
    assert_eq!(o.init, vec![InitStep::Loop(0)]);
    assert_eq!(
        loop_name(&sys, &o.loops[0]),
        "m1.a -> m2.x_base, m2.a -> m1.x_base"
    );
    // the loop's instances step together, in declaration order
    assert_eq!(step_order(&sys), vec![0, 1]);
}

#[test]
fn a_loop_through_states_is_no_algebraic_loop() {
    // x is a state: no direct feedthrough, so the same cycle is fine
    let (_d, sys) = system(
        &[
            ("m1", "MassSpringDamper.fmu"),
            ("m2", "MassSpringDamper.fmu"),
        ],
        &[("m1.x", "m2.x_base"), ("m2.a", "m1.x_base")],
    );
    let o = ordering(&sys);
    assert!(o.loops.is_empty());
    // m1.x is known first, then m2.a (which depends on m2.x_base) can be computed
    assert_eq!(o.init, vec![InitStep::Link(0), InitStep::Link(1)]);
    // Gauss-Seidel: a cycle whose consumers both have direct feedthrough (a depends on
    // x_base): no better entry point than the declaration order
    assert_eq!(step_order(&sys), vec![0, 1]);
}

#[test]
fn gauss_seidel_steps_sources_first_whatever_the_declaration_order() {
    let (_d, sys) = system(
        &[("car", "QuarterCar.fmu"), ("road", "Pulse.fmu")],
        &[("road.y", "car.zr")],
    );
    assert_eq!(step_order(&sys), vec![1, 0]);
    assert_eq!(sys.links.len(), 1);
}

#[test]
fn connections_are_checked_by_name_kind_and_type() {
    let bad = |conn: (&str, &str)| {
        let dir = tempfile::tempdir().unwrap();
        for f in ["QuarterCar.fmu", "Pulse.fmu"] {
            std::fs::copy(fmus().join(f), dir.path().join(f)).unwrap();
        }
        let (a, x) = conn.0.split_once('.').unwrap();
        let (b, y) = conn.1.split_once('.').unwrap();
        let ssd = format!(
            r#"<ssd:SystemStructureDescription version="1.0" name="t" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription">
<ssd:System name="t"><ssd:Elements><ssd:Component name="car" source="QuarterCar.fmu"/><ssd:Component name="road" source="Pulse.fmu"/></ssd:Elements>
<ssd:Connections><ssd:Connection startElement="{a}" startConnector="{x}" endElement="{b}" endConnector="{y}"/></ssd:Connections></ssd:System>
</ssd:SystemStructureDescription>"#
        );
        std::fs::write(dir.path().join("SystemStructure.ssd"), ssd).unwrap();
        match System::from_ssp(&SspPackage::open(dir.path()).unwrap(), false) {
            Ok(_) => panic!("{conn:?} accepted"),
            Err(e) => e.to_string(),
        }
    };
    assert!(bad(("road.y", "car.zs")).contains("is an output, not an input"));
    assert!(bad(("car.zr", "road.y")).contains("is an input, not an output"));
    assert!(bad(("road.nperiod", "car.zr")).contains("types differ"));
    assert!(bad(("wheel.y", "car.zr")).contains("there is no component \"wheel\""));
    assert!(bad(("road.z", "car.zr")).contains("has no variable \"z\""));
    assert!(bad(("car.acc_s", "car.zr"))
        .contains("units \"m/s2\" and \"m\" measure different quantities"));
}
