//! The interface elements of an FMI 3.0 description (`<CoSimulation>`, `<ModelExchange>`) and
//! its units.

use super::{
    model_identifier, parse_base_unit, CoSimulation, Fmi3Capabilities, ModelExchange, Unit,
};
use crate::error::Result;
use crate::xml::{Ctx, Element};

pub(super) fn parse_co_simulation(
    cx: &Ctx,
    el: &Element,
    caps: &mut Fmi3Capabilities,
) -> Result<CoSimulation> {
    let what = "<CoSimulation>";
    let flag = |key: &str| -> Result<bool> { Ok(cx.boolean(el, key, what)?.unwrap_or(false)) };
    caps.has_event_mode = flag("hasEventMode")?;
    caps.provides_intermediate_update = flag("providesIntermediateUpdate")?;
    caps.might_return_early_from_do_step = flag("mightReturnEarlyFromDoStep")?;
    caps.can_return_early_after_intermediate_update =
        flag("canReturnEarlyAfterIntermediateUpdate")?;
    caps.provides_evaluate_discrete_states = flag("providesEvaluateDiscreteStates")?;
    caps.fixed_internal_step_size = cx.real(el, "fixedInternalStepSize", what)?;
    caps.recommended_intermediate_input_smoothness = cx
        .number::<i32>(
            el,
            "recommendedIntermediateInputSmoothness",
            what,
            "an integer",
        )?
        .unwrap_or(0);
    caps.provides_adjoint_derivatives = flag("providesAdjointDerivatives")?;
    Ok(CoSimulation {
        model_identifier: model_identifier(cx, el, what, "3.0")?,
        needs_execution_tool: flag("needsExecutionTool")?,
        can_handle_variable_communication_step_size: flag(
            "canHandleVariableCommunicationStepSize",
        )?,
        can_interpolate_inputs: false,
        max_output_derivative_order: cx
            .number::<u32>(el, "maxOutputDerivativeOrder", what, "an unsigned integer")?
            .unwrap_or(0),
        can_run_asynchronuously: false,
        can_be_instantiated_only_once_per_process: flag("canBeInstantiatedOnlyOncePerProcess")?,
        can_not_use_memory_management_functions: false,
        can_get_and_set_fmu_state: flag("canGetAndSetFMUState")?,
        can_serialize_fmu_state: flag("canSerializeFMUState")?,
        provides_directional_derivative: flag("providesDirectionalDerivatives")?,
    })
}

/// `<ModelExchange>`: FMI 3.0 says `needsCompletedIntegratorStep` (default false) where FMI 2.0
/// says `completedIntegratorStepNotNeeded` (default false): an FMU that is silent needs no call.
pub(super) fn parse_model_exchange(
    cx: &Ctx,
    el: &Element,
    caps: &mut Fmi3Capabilities,
) -> Result<ModelExchange> {
    let what = "<ModelExchange>";
    let flag = |key: &str| -> Result<bool> { Ok(cx.boolean(el, key, what)?.unwrap_or(false)) };
    caps.me_provides_evaluate_discrete_states = flag("providesEvaluateDiscreteStates")?;
    caps.me_provides_adjoint_derivatives = flag("providesAdjointDerivatives")?;
    Ok(ModelExchange {
        model_identifier: model_identifier(cx, el, what, "3.0")?,
        needs_execution_tool: flag("needsExecutionTool")?,
        completed_integrator_step_not_needed: !flag("needsCompletedIntegratorStep")?,
        can_be_instantiated_only_once_per_process: flag("canBeInstantiatedOnlyOncePerProcess")?,
        can_not_use_memory_management_functions: false,
        can_get_and_set_fmu_state: flag("canGetAndSetFMUState")?,
        can_serialize_fmu_state: flag("canSerializeFMUState")?,
        provides_directional_derivative: flag("providesDirectionalDerivatives")?,
    })
}

pub(super) fn parse_unit(cx: &Ctx, el: &Element) -> Result<Unit> {
    let name = cx.required(el, "name", "<Unit>")?.to_string();
    let what = format!("unit \"{name}\"");
    let base_unit = match el.child("BaseUnit") {
        Some(b) => Some(parse_base_unit(cx, b, &format!("{what} <BaseUnit>"))?),
        None => None,
    };
    let mut display_units = Vec::new();
    for d in el.children_named("DisplayUnit") {
        let dwhat = format!("{what} <DisplayUnit>");
        let dname = cx.required(d, "name", &dwhat)?.to_string();
        let factor = cx.real(d, "factor", &dwhat)?.unwrap_or(1.0);
        let offset = cx.real(d, "offset", &dwhat)?.unwrap_or(0.0);
        display_units.push((dname, factor, offset));
    }
    Ok(Unit {
        name,
        base_unit,
        display_units,
    })
}
