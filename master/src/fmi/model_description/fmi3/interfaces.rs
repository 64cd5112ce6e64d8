//! The interface elements of an FMI 3.0 description (`<CoSimulation>`, `<ModelExchange>`):
//! what only FMI 3.0 has, into its capabilities; the attributes it shares with FMI 2.0 are read
//! as FMI 2.0's are (`model_description/interfaces.rs`).

use super::{CoSimulation, Fmi3Capabilities, ModelExchange};
use crate::error::Result;
use crate::fmi::model_description::interfaces::{self, Flags};
use crate::xml::{Ctx, Element};

pub(super) fn parse_co_simulation(
    cx: &Ctx,
    el: &Element,
    caps: &mut Fmi3Capabilities,
) -> Result<CoSimulation> {
    let what = "<CoSimulation>";
    let flags = Flags::new(cx, el, what, &interfaces::FMI3);
    caps.has_event_mode = flags.get("hasEventMode")?;
    caps.provides_intermediate_update = flags.get("providesIntermediateUpdate")?;
    caps.might_return_early_from_do_step = flags.get("mightReturnEarlyFromDoStep")?;
    caps.can_return_early_after_intermediate_update =
        flags.get("canReturnEarlyAfterIntermediateUpdate")?;
    caps.provides_evaluate_discrete_states = flags.get("providesEvaluateDiscreteStates")?;
    caps.fixed_internal_step_size = cx.real(el, "fixedInternalStepSize", what)?;
    caps.recommended_intermediate_input_smoothness = cx
        .number::<i32>(
            el,
            "recommendedIntermediateInputSmoothness",
            what,
            "an integer",
        )?
        .unwrap_or(0);
    caps.provides_adjoint_derivatives = flags.get("providesAdjointDerivatives")?;
    interfaces::parse_co_simulation(cx, el, &interfaces::FMI3)
}

pub(super) fn parse_model_exchange(
    cx: &Ctx,
    el: &Element,
    caps: &mut Fmi3Capabilities,
) -> Result<ModelExchange> {
    let what = "<ModelExchange>";
    let flags = Flags::new(cx, el, what, &interfaces::FMI3);
    caps.me_provides_evaluate_discrete_states = flags.get("providesEvaluateDiscreteStates")?;
    caps.me_provides_adjoint_derivatives = flags.get("providesAdjointDerivatives")?;
    interfaces::parse_model_exchange(cx, el, &interfaces::FMI3)
}
