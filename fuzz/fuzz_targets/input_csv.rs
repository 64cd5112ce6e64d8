//! The input CSV of `cosim simulate --input-file` (master/src/manipulator/input.rs), read
//! against a description with Real, Integer, Boolean and String inputs: a table or an
//! error, never a panic.
#![no_main]

use cosim::fmi::model_description::ModelDescription;
use cosim::manipulator::InputTable;
use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;

const MD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="In" guid="{fuzz}">
  <CoSimulation modelIdentifier="In"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="1" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="d" valueReference="2" causality="input" variability="discrete"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="3" causality="input" variability="discrete"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="b" valueReference="4" causality="input" variability="discrete"><Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="s" valueReference="5" causality="input" variability="discrete"><String start=""/></ScalarVariable>
    <ScalarVariable name="y" valueReference="6" causality="output" variability="continuous"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="6" dependencies=""/></Outputs></ModelStructure>
</fmiModelDescription>
"#;

fn md() -> &'static ModelDescription {
    static MD_: OnceLock<ModelDescription> = OnceLock::new();
    MD_.get_or_init(|| ModelDescription::parse(MD, "In.xml").expect("the fuzz description"))
}

fuzz_target!(|data: &[u8]| {
    let _ = InputTable::parse(data, "input.csv", md());
});
