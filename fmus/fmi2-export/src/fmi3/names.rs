//! FMI 3.0 names in the messages of the shared state machine (`instance.rs`), which names the
//! FMI 2.0 function and state it implements.

/// FMI 2.0 names and what an FMI 3.0 importer knows them as (longest first, so that a name
/// is never replaced by a shorter one that is its prefix).
const NAMES: &[(&str, &str)] = &[
    (
        "instantiated as fmi2CoSimulation",
        "instantiated with fmi3InstantiateCoSimulation",
    ),
    (
        "fmi2GetNominalsOfContinuousStates",
        "fmi3GetNominalsOfContinuousStates",
    ),
    ("fmi2EnterContinuousTimeMode", "fmi3EnterContinuousTimeMode"),
    ("fmi2CompletedIntegratorStep", "fmi3CompletedIntegratorStep"),
    ("fmi2SetContinuousStates", "fmi3SetContinuousStates"),
    ("fmi2GetContinuousStates", "fmi3GetContinuousStates"),
    ("fmi2GetEventIndicators", "fmi3GetEventIndicators"),
    ("fmi2NewDiscreteStates", "fmi3UpdateDiscreteStates"),
    ("fmi2GetDerivatives", "fmi3GetContinuousStateDerivatives"),
    ("fmi2EnterEventMode", "fmi3EnterEventMode"),
    ("fmi2SetTime", "fmi3SetTime"),
    ("fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState"),
    ("fmi2SerializedFMUstateSize", "fmi3SerializedFMUStateSize"),
    ("fmi2SerializeFMUstate", "fmi3SerializeFMUState"),
    ("fmi2EnterInitializationMode", "fmi3EnterInitializationMode"),
    ("fmi2ExitInitializationMode", "fmi3ExitInitializationMode"),
    ("fmi2SetupExperiment", "fmi3EnterInitializationMode"),
    ("fmi2SetDebugLogging", "fmi3SetDebugLogging"),
    ("fmi2GetFMUstate", "fmi3GetFMUState"),
    ("fmi2SetFMUstate", "fmi3SetFMUState"),
    ("fmi2FreeFMUstate", "fmi3FreeFMUState"),
    ("fmi2Instantiate", "fmi3InstantiateCoSimulation"),
    ("fmi2GetInteger", "fmi3GetInt32"),
    ("fmi2SetInteger", "fmi3SetInt32"),
    ("fmi2GetBoolean", "fmi3GetBoolean"),
    ("fmi2SetBoolean", "fmi3SetBoolean"),
    ("fmi2GetString", "fmi3GetString"),
    ("fmi2SetString", "fmi3SetString"),
    ("fmi2Terminate", "fmi3Terminate"),
    ("fmi2GetReal", "fmi3GetFloat64"),
    ("fmi2SetReal", "fmi3SetFloat64"),
    ("fmi2DoStep", "fmi3DoStep"),
    ("fmi2FreeInstance", "fmi3FreeInstance"),
    ("fmi2Reset", "fmi3Reset"),
    ("fmi2Error", "fmi3Error"),
    ("StepComplete", "StepMode"),
    ("StepFailed", "StepMode after terminateSimulation"),
    // after the function names that contain it
    ("FMUstate", "FMUState"),
];

/// `message` for an FMI 3.0 importer: a leading `fmi2Xxx: ` becomes the `fmi3*` function
/// being called (`current`), other FMI 2.0 names their FMI 3.0 counterparts.
pub fn translate(message: &str, current: Option<&str>) -> String {
    let mut out = message.to_string();
    if let Some(current) = current {
        if let Some((head, rest)) = out.split_once(": ") {
            if head.starts_with("fmi2") && !head.contains(' ') {
                out = format!("{current}: {rest}");
            }
        }
    }
    if out.contains("fmi2") || out.contains("Step") || out.contains("FMUstate") {
        for (from, to) in NAMES {
            if out.contains(from) {
                out = out.replace(from, to);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::translate;

    #[test]
    fn the_leading_function_is_the_one_called_and_states_are_fmi3_ones() {
        assert_eq!(
            translate(
                "fmi2SetInteger: \"mode\" = 7 is out of range",
                Some("fmi3SetInt64")
            ),
            "fmi3SetInt64: \"mode\" = 7 is out of range"
        );
        assert_eq!(
            translate(
                "fmi2DoStep: not allowed in state Instantiated (allowed in: StepComplete)",
                Some("fmi3DoStep")
            ),
            "fmi3DoStep: not allowed in state Instantiated (allowed in: StepMode)"
        );
        assert_eq!(
            translate(
                "never created by its fmi2GetFMUstate/fmi2DeSerializeFMUstate",
                None
            ),
            "never created by its fmi3GetFMUState/fmi3DeserializeFMUState"
        );
    }
}
