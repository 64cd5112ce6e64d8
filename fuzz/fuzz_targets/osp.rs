//! An OSP configuration and an OSP model description (master/src/ssp/osp.rs): a system or an
//! error, never a panic. Every simulator is the lab's MassSpringDamper with the variable groups
//! of a fixed OspModelDescription, so connections and groups resolve against a real model.
#![no_main]

use cosim::fmi::model_description::ModelDescription;
use cosim::ssp::{parse_osp, parse_osp_model_description, SimulatorModel};
use libfuzzer_sys::fuzz_target;

const MSD: &str = include_str!("../../modeldescriptions/MassSpringDamper.xml");
const GROUPS: &str = r#"<OspModelDescription><VariableGroups>
  <Generic name="base"><LinearDisplacement name="bx"><Variable ref="x_base"/></LinearDisplacement>
    <LinearVelocity name="bv"><Variable ref="v_base"/></LinearVelocity></Generic>
  <Generic name="mass"><LinearDisplacement name="mx"><Variable ref="x"/></LinearDisplacement>
    <LinearVelocity name="mv"><Variable ref="v"/></LinearVelocity></Generic>
</VariableGroups></OspModelDescription>"#;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let _ = parse_osp_model_description(text, "X_OspModelDescription.xml");
    let md = ModelDescription::parse(MSD, "MassSpringDamper.xml").expect("the committed one");
    let groups = parse_osp_model_description(GROUPS, "groups.xml").expect("valid");
    let mut model = |_: &str, _: usize| {
        Ok(SimulatorModel {
            description: md.clone(),
            groups: Some(groups.clone()),
            groups_looked_for: "groups.xml".into(),
        })
    };
    let _ = parse_osp(text, "OspSystemStructure.xml", "fuzz", &mut model);
});
