//! The FMI 2.0 attribute rules (from `fmi_standard`) applied to declarations: what the
//! generated modelDescription.xml says and which declarations the core refuses.

use fmi2_export::xml::model_description;
use fmi2_export::{DefaultExperiment, Model, ModelVariables};
use serde::{Deserialize, Serialize};

macro_rules! model {
    ($name:ident { $($body:tt)* }) => {
        #[derive(ModelVariables, Clone, Serialize, Deserialize)]
        struct $name { $($body)* }

        impl Model for $name {
            const MODEL_IDENTIFIER: &'static str = stringify!($name);
            const DESCRIPTION: &'static str = "test";
            const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                step_size: 0.1,
                tolerance: None,
            };
            const DOCUMENTATION: &'static str = "";
            fn update_outputs(&mut self, _time: f64) {}
        }
    };
}

model!(Legal {
    #[fmi(parameter, tunable, start = 1.0)]
    p: f64,
    #[fmi(input, start = 0)]
    n: i32,
    #[fmi(output, initial = "exact", start = 2.0)]
    y: f64,
    #[fmi(local, fixed)]
    l: f64,
});

model!(FixedInput {
    #[fmi(input, fixed, start = 0.0)]
    u: f64,
});

model!(ContinuousInteger {
    #[fmi(output, continuous)]
    n: i32,
});

model!(CalculatedParameterExact {
    #[fmi(calculated_parameter, initial = "exact", start = 1.0)]
    c: f64,
});

#[test]
fn defaults_and_start_values_follow_the_standard() {
    let xml = model_description::<Legal>();
    for expected in [
        "causality=\"parameter\" variability=\"tunable\" initial=\"exact\">\n      <Real start=\"1\"/>",
        "causality=\"input\" variability=\"discrete\">\n      <Integer start=\"0\"/>",
        "causality=\"output\" variability=\"continuous\" initial=\"exact\">\n      <Real start=\"2\"/>",
        // a local fixed: initial calculated (case B), so no start value
        "causality=\"local\" variability=\"fixed\" initial=\"calculated\">\n      <Real/>",
    ] {
        assert!(xml.contains(expected), "{expected}\nnot in\n{xml}");
    }
    // an output with initial="exact" is no initial unknown
    assert!(!xml.contains("<InitialUnknowns>"), "{xml}");
}

#[test]
#[should_panic(
    expected = "FixedInput: variable \"u\": causality=\"input\" with variability=\"fixed\" is not allowed by FMI 2.0"
)]
fn a_fixed_input_is_refused() {
    model_description::<FixedInput>();
}

#[test]
#[should_panic(expected = "a variable of type Integer cannot be continuous")]
fn a_continuous_integer_is_refused() {
    model_description::<ContinuousInteger>();
}

#[test]
#[should_panic(expected = "initial=\"exact\" is not allowed for causality=\"calculatedParameter\"")]
fn an_initial_the_combination_does_not_allow_is_refused() {
    model_description::<CalculatedParameterExact>();
}
