//! The interface elements (`<CoSimulation>`, `<ModelExchange>`) of an FMI 2.0 or FMI 3.0
//! description, read into the same [`CoSimulation`] and [`ModelExchange`]: the versions share
//! most attributes, a few spelled differently ([`Spelling`]). What only FMI 3.0 has is read by
//! `fmi3/interfaces.rs` into its capabilities.

use super::{CoSimulation, ModelExchange};
use crate::error::Result;
use crate::xml::{Ctx, Element};

/// How a version spells the attributes of its interface elements.
pub(super) struct Spelling {
    /// "2.0", "3.0" (for messages).
    fmi: &'static str,
    /// FMI 2.0's canInterpolateInputs, canRunAsynchronuously,
    /// canNotUseMemoryManagementFunctions and completedIntegratorStepNotNeeded (FMI 3.0 has
    /// none of the first three, and says needsCompletedIntegratorStep).
    fmi2: bool,
    get_and_set_state: &'static str,
    serialize_state: &'static str,
    directional_derivative: &'static str,
}

pub(super) const FMI2: Spelling = Spelling {
    fmi: "2.0",
    fmi2: true,
    get_and_set_state: "canGetAndSetFMUstate",
    serialize_state: "canSerializeFMUstate",
    directional_derivative: "providesDirectionalDerivative",
};

pub(super) const FMI3: Spelling = Spelling {
    fmi: "3.0",
    fmi2: false,
    get_and_set_state: "canGetAndSetFMUState",
    serialize_state: "canSerializeFMUState",
    directional_derivative: "providesDirectionalDerivatives",
};

/// The boolean attributes of one interface element (a missing one is false).
pub(super) struct Flags<'a> {
    cx: &'a Ctx<'a>,
    el: &'a Element,
    what: &'static str,
    fmi2: bool,
}

impl<'a> Flags<'a> {
    /// Of `el` (named `what` in messages), an element of a description of version `v`.
    pub(super) fn new(cx: &'a Ctx<'a>, el: &'a Element, what: &'static str, v: &Spelling) -> Self {
        Flags {
            cx,
            el,
            what,
            fmi2: v.fmi2,
        }
    }

    pub(super) fn get(&self, key: &str) -> Result<bool> {
        Ok(self.cx.boolean(self.el, key, self.what)?.unwrap_or(false))
    }

    /// An attribute only FMI 2.0 has: false in FMI 3.0.
    fn fmi2_only(&self, key: &str) -> Result<bool> {
        if self.fmi2 {
            self.get(key)
        } else {
            Ok(false)
        }
    }
}

pub(super) fn parse_co_simulation(cx: &Ctx, el: &Element, v: &Spelling) -> Result<CoSimulation> {
    let what = "<CoSimulation>";
    let flags = Flags::new(cx, el, what, v);
    Ok(CoSimulation {
        model_identifier: model_identifier(cx, el, what, v.fmi)?,
        needs_execution_tool: flags.get("needsExecutionTool")?,
        can_handle_variable_communication_step_size: flags
            .get("canHandleVariableCommunicationStepSize")?,
        can_interpolate_inputs: flags.fmi2_only("canInterpolateInputs")?,
        max_output_derivative_order: cx
            .number::<u32>(el, "maxOutputDerivativeOrder", what, "an unsigned integer")?
            .unwrap_or(0),
        can_run_asynchronuously: flags.fmi2_only("canRunAsynchronuously")?,
        can_be_instantiated_only_once_per_process: flags
            .get("canBeInstantiatedOnlyOncePerProcess")?,
        can_not_use_memory_management_functions: flags
            .fmi2_only("canNotUseMemoryManagementFunctions")?,
        can_get_and_set_fmu_state: flags.get(v.get_and_set_state)?,
        can_serialize_fmu_state: flags.get(v.serialize_state)?,
        provides_directional_derivative: flags.get(v.directional_derivative)?,
    })
}

/// `<ModelExchange>`: FMI 3.0 says `needsCompletedIntegratorStep` (default false) where FMI 2.0
/// says `completedIntegratorStepNotNeeded` (default false): an FMU that is silent needs no call.
pub(super) fn parse_model_exchange(cx: &Ctx, el: &Element, v: &Spelling) -> Result<ModelExchange> {
    let what = "<ModelExchange>";
    let flags = Flags::new(cx, el, what, v);
    Ok(ModelExchange {
        model_identifier: model_identifier(cx, el, what, v.fmi)?,
        needs_execution_tool: flags.get("needsExecutionTool")?,
        completed_integrator_step_not_needed: if v.fmi2 {
            flags.get("completedIntegratorStepNotNeeded")?
        } else {
            !flags.get("needsCompletedIntegratorStep")?
        },
        can_be_instantiated_only_once_per_process: flags
            .get("canBeInstantiatedOnlyOncePerProcess")?,
        can_not_use_memory_management_functions: flags
            .fmi2_only("canNotUseMemoryManagementFunctions")?,
        can_get_and_set_fmu_state: flags.get(v.get_and_set_state)?,
        can_serialize_fmu_state: flags.get(v.serialize_state)?,
        provides_directional_derivative: flags.get(v.directional_derivative)?,
    })
}

/// A `modelIdentifier`: FMI 2.0 (2.2.1) and FMI 3.0 (2.4.1) require a C identifier, since it
/// names the binary and prefixes its functions. Anything else (`../x`, `/abs/lib`) would let
/// the description choose a library outside the FMU, so it is refused here, before any path is
/// built. `fmi` is the version that requires it ("2.0", "3.0"), for the message.
pub(super) fn model_identifier(cx: &Ctx, el: &Element, what: &str, fmi: &str) -> Result<String> {
    let id = cx.required(el, "modelIdentifier", what)?;
    let mut chars = id.chars();
    let valid = chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !valid {
        return Err(cx.error(
            el,
            format!("{what} modelIdentifier \"{id}\" is not a C identifier (letters, digits and _, not starting with a digit), as FMI {fmi} requires"),
        ));
    }
    Ok(id.to_string())
}

#[cfg(test)]
mod tests {
    use super::super::{CoSimulation, ModelDescription, ModelExchange};

    /// Every attribute in FMI 3.0's spelling, set, and those FMI 3.0 does not have.
    const ALL3: &str = r#"canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" canInterpolateInputs="true" canRunAsynchronuously="true" canNotUseMemoryManagementFunctions="true""#;
    /// The state and derivative attributes in FMI 2.0's spelling, set.
    const ALL2: &str = r#"canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true""#;

    /// Both interface elements with `attributes`, in a description of FMI `version`.
    fn interfaces(version: &str, attributes: &str) -> (CoSimulation, ModelExchange) {
        let token = if version.starts_with('3') {
            "instantiationToken"
        } else {
            "guid"
        };
        let xml = format!(
            r#"<fmiModelDescription fmiVersion="{version}" modelName="M" {token}="t"><CoSimulation modelIdentifier="M" {attributes}/><ModelExchange modelIdentifier="M" {attributes}/><ModelVariables/><ModelStructure/></fmiModelDescription>"#
        );
        let md = ModelDescription::parse(&xml, "m.xml").expect("a valid description");
        (md.co_simulation.unwrap(), md.model_exchange.unwrap())
    }

    /// (get and set state, serialize state, directional derivatives) of both elements.
    fn state_flags(cs: &CoSimulation, me: &ModelExchange) -> [bool; 6] {
        [
            cs.can_get_and_set_fmu_state,
            cs.can_serialize_fmu_state,
            cs.provides_directional_derivative,
            me.can_get_and_set_fmu_state,
            me.can_serialize_fmu_state,
            me.provides_directional_derivative,
        ]
    }

    #[test]
    fn each_version_reads_its_own_spelling() {
        let (cs, me) = interfaces("3.0", ALL3);
        assert_eq!(state_flags(&cs, &me), [true; 6]);
        // attributes FMI 3.0 does not have are not read
        assert!(!cs.can_interpolate_inputs && !cs.can_run_asynchronuously);
        assert!(!cs.can_not_use_memory_management_functions);
        assert!(!me.can_not_use_memory_management_functions);
        // FMI 3.0 has needsCompletedIntegratorStep (absent: not needed)
        assert!(me.completed_integrator_step_not_needed);

        let (cs, me) = interfaces("2.0", ALL3);
        assert_eq!(state_flags(&cs, &me), [false; 6]);
        assert!(cs.can_interpolate_inputs && cs.can_run_asynchronuously);
        assert!(me.can_not_use_memory_management_functions);
        // FMI 2.0 has completedIntegratorStepNotNeeded (absent: needed)
        assert!(!me.completed_integrator_step_not_needed);

        let (cs, me) = interfaces("2.0", ALL2);
        assert_eq!(state_flags(&cs, &me), [true; 6]);
        let (cs, me) = interfaces("3.0", ALL2);
        assert_eq!(state_flags(&cs, &me), [false; 6]);
    }
}
