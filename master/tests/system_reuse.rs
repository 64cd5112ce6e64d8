//! A `System` runs again after `reset` and as a `clone` exactly as it ran fresh (bit for
//! bit), and values set on one do not leak into the other. Runs real FMUs (see common/).

mod common;

use cosim::algorithm::{self, Algorithm, RunOptions};
use cosim::observer::{MemoryObserver, Observer, SummaryObserver};
use cosim::ssp::SspPackage;
use cosim::system::System;

/// road (Pulse, a 0.05 m step at 0.1 s) -> car (QuarterCar), with a parameter binding.
fn quarter_car() -> (tempfile::TempDir, System) {
    let dir = tempfile::tempdir().unwrap();
    for f in ["QuarterCar.fmu", "Pulse.fmu"] {
        std::fs::copy(common::fmus().join(f), dir.path().join(f)).unwrap();
    }
    let ssd = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="qc"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
<ssd:System name="qc">
  <ssd:Elements>
    <ssd:Component name="road" source="Pulse.fmu">
      <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
        <ssv:ParameterSet version="1.0" name="road"><ssv:Parameters>
          <ssv:Parameter name="amplitude"><ssv:Real value="0.05"/></ssv:Parameter>
          <ssv:Parameter name="width"><ssv:Real value="100"/></ssv:Parameter>
          <ssv:Parameter name="startTime"><ssv:Real value="0.1"/></ssv:Parameter>
        </ssv:Parameters></ssv:ParameterSet>
      </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
    </ssd:Component>
    <ssd:Component name="car" source="QuarterCar.fmu"/>
  </ssd:Elements>
  <ssd:Connections>
    <ssd:Connection startElement="road" startConnector="y" endElement="car" endConnector="zr"/>
  </ssd:Connections>
</ssd:System>
</ssd:SystemStructureDescription>"#;
    std::fs::write(dir.path().join("SystemStructure.ssd"), ssd).unwrap();
    let sys = System::from_ssp(&SspPackage::open(dir.path()).unwrap(), true).unwrap();
    (dir, sys)
}

/// Every output, every step, 0.5 s at 1 ms, kept in memory.
fn run(sys: &System) -> MemoryObserver {
    let opts = RunOptions {
        start: 0.0,
        stop: 0.5,
        step: 1e-3,
        output_interval: 1e-3,
        algorithm: Algorithm::GaussSeidel,
        tolerance: None,
        max_steps: None,
        loop_tolerance: None,
        loop_max_iterations: None,
    };
    let columns = algorithm::columns(sys, &[], true).unwrap();
    let mut memory = MemoryObserver::new();
    let mut summary = SummaryObserver::new();
    let observers: &mut [&mut dyn Observer] = &mut [&mut memory, &mut summary];
    let s = algorithm::run(sys, &opts, &columns, observers, None).unwrap();
    assert_eq!(s.rows, 501);
    // the summary observer saw the same rows
    let zs = summary.summary("car.zs").unwrap();
    let kept = memory.column("car.zs").unwrap();
    assert_eq!(zs.rows, kept.len());
    assert_eq!(zs.last.to_bits(), kept[kept.len() - 1].to_bits());
    assert_eq!(
        zs.max,
        kept.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
    );
    memory
}

fn bits(m: &MemoryObserver) -> Vec<Vec<u64>> {
    let mut all = vec![m.time.iter().map(|t| t.to_bits()).collect::<Vec<_>>()];
    all.extend(
        m.numbers
            .iter()
            .map(|c| c.iter().map(|x| x.to_bits()).collect()),
    );
    all
}

#[test]
fn a_run_after_reset_or_on_a_clone_equals_a_fresh_run_bit_for_bit() {
    let (_d, mut sys) = quarter_car();
    let fresh = bits(&run(&sys));
    assert_eq!(bits(&run(&sys)), fresh, "a second run of the same system");

    sys.set("car.ms=250").unwrap();
    sys.set("road.amplitude=0.08").unwrap();
    let changed = bits(&run(&sys));
    assert_ne!(changed, fresh, "the values set change the results");

    let clone = sys.clone();
    sys.reset();
    assert_eq!(bits(&run(&sys)), fresh, "after reset");
    assert_eq!(
        bits(&run(&clone)),
        changed,
        "the clone keeps the values set"
    );

    let mut other = sys.clone();
    other.set("car.ms=300").unwrap();
    assert_eq!(
        bits(&run(&sys)),
        fresh,
        "setting on a clone leaves the original"
    );
    other.reset();
    assert_eq!(bits(&run(&other)), fresh, "a clone reset");
}

#[test]
fn a_later_value_for_the_same_variable_replaces_the_earlier() {
    let (_d, mut sys) = quarter_car();
    sys.set("car.ms=250").unwrap();
    sys.set("car.ms=208").unwrap();
    assert_eq!(sys.overrides.len(), 1);
    let (_d2, fresh) = quarter_car();
    // QuarterCar's default ms is 208: setting it back gives the fresh results
    assert_eq!(bits(&run(&sys)), bits(&run(&fresh)));
}
