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

/// The FMI 2.0 functions that do the work of several FMI 3.0 ones, with those FMI 3.0 ones:
/// only for these does a message's leading name need the function being called
/// (`Logger::fmi3_function`); every other FMI 2.0 name has one FMI 3.0 counterpart (`NAMES`).
/// So only the FMI 3.0 functions listed here record themselves (`abi::as_fmi3`), and the
/// others, `fmi3DoStep` and `fmi3Get/SetFloat64` among them, write nothing to the instance
/// before they run (a store per call measurably slowed a lab model's fmi3DoStep by 3 %).
pub const SHARED: &[(&str, &[&str])] = &[
    ("fmi2GetInteger", &["fmi3GetInt32", "fmi3GetInt64"]),
    ("fmi2SetInteger", &["fmi3SetInt32", "fmi3SetInt64"]),
    (
        "fmi2Instantiate",
        &[
            "fmi3InstantiateCoSimulation",
            "fmi3InstantiateModelExchange",
        ],
    ),
];

/// `message` for an FMI 3.0 importer: a leading `fmi2Xxx` (before `: ` or `(`) that does the
/// work of several FMI 3.0 functions becomes the one being called (`current`, when it is one
/// of them); every FMI 2.0 name becomes its FMI 3.0 counterpart.
pub fn translate(message: &str, current: Option<&str>) -> String {
    let mut out = message.to_string();
    let head_len = message
        .find(|c: char| !c.is_ascii_alphanumeric())
        .unwrap_or(message.len());
    let (head, rest) = message.split_at(head_len);
    if rest.starts_with(": ") || rest.starts_with('(') {
        let called = SHARED
            .iter()
            .find(|(fmi2, _)| *fmi2 == head)
            .and_then(|(_, fmi3)| fmi3.iter().find(|f| Some(**f) == current));
        if let Some(called) = called {
            out = format!("{called}{rest}");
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

    #[test]
    fn a_function_recorded_earlier_names_only_the_messages_of_its_own_fmi2_worker() {
        // fmi3DoStep records nothing: the last recorded function (fmi3GetInt64) stays, and
        // does not head fmi2DoStep's message
        assert_eq!(
            translate("fmi2DoStep: step size 0 refused", Some("fmi3GetInt64")),
            "fmi3DoStep: step size 0 refused"
        );
        assert_eq!(
            translate("fmi2GetReal: \"x\" not computed", Some("fmi3SetInt64")),
            "fmi3GetFloat64: \"x\" not computed"
        );
        assert_eq!(
            translate("fmi2GetInteger(vr=[3])", Some("fmi3GetInt64")),
            "fmi3GetInt64(vr=[3])"
        );
        // without a recorded function of its own, the FMI 2.0 name's first counterpart
        assert_eq!(
            translate("fmi2SetInteger: bad", Some("fmi3Terminate")),
            "fmi3SetInt32: bad"
        );
        assert_eq!(
            translate("fmi2Instantiate: no", Some("fmi3InstantiateModelExchange")),
            "fmi3InstantiateModelExchange: no"
        );
    }
}
