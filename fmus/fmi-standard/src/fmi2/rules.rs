//! The rules of FMI 2.0 that follow from a variable's attributes, as pure functions:
//!
//! - the legal causality × variability combinations and the `initial` each allows, with its
//!   default (section 2.2.7, the two tables after the definition of `initial`):
//!   [`check_combination`], [`allowed_initials`], [`default_initial`],
//!   [`effective_initial`], [`check_variable`], [`start_rule`];
//! - which variables `fmi2Set*` may set in which state of a Co-Simulation slave (section
//!   4.2.4, the state-machine table and its footnotes): [`may_set`];
//! - the model structure (section 2.2.8): which variables are listed as `Outputs` and
//!   `InitialUnknowns`, what an absent `dependencies` attribute means:
//!   [`is_output_unknown`], [`is_initial_unknown`], [`is_known_at_communication_points`],
//!   [`is_known_in_initialization`], [`dependencies_in_force`], [`input_dependencies`].

use super::attributes::{Causality, Initial, ScalarType, Variability};
use std::fmt;

use Causality as C;
use Initial as I;
use Variability as V;

/// A declaration FMI 2.0 does not allow. `Display` says why, citing the standard.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Violation {
    /// The causality × variability combination is one the table of section 2.2.7 forbids.
    Combination {
        causality: Causality,
        variability: Variability,
    },
    /// `initial` is given where the combination does not allow that value (or none at all).
    Initial {
        causality: Causality,
        variability: Variability,
        initial: Initial,
    },
    /// `variability="continuous"` on a variable that is not a Real.
    ContinuousNonReal { ty: ScalarType },
}

/// Why the table of section 2.2.7 forbids a combination (its notes a to f).
fn combination_reason(c: Causality, v: Variability) -> &'static str {
    match (c, v) {
        (C::Parameter | C::CalculatedParameter, V::Constant) => {
            "a constant is not a parameter; declare it as an output or local (note a)"
        }
        (C::Input, V::Constant) => "an input cannot be constant (note b)",
        (C::Independent, _) => "the independent variable is continuous (note c)",
        (C::Input, V::Fixed | V::Tunable) => {
            "a fixed or tunable input is a parameter; declare it as one (note d)"
        }
        (C::Output, V::Fixed | V::Tunable) => {
            "a fixed or tunable output is a calculatedParameter; declare it as one (note e)"
        }
        (C::Parameter | C::CalculatedParameter, V::Discrete | V::Continuous) => {
            "parameters are fixed or tunable; a value that changes is an input or output (note f)"
        }
        _ => "",
    }
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Violation::Combination {
                causality,
                variability,
            } => write!(
                f,
                "causality=\"{causality}\" with variability=\"{variability}\" is not allowed by FMI 2.0 (section 2.2.7): {}",
                combination_reason(causality, variability)
            ),
            Violation::Initial {
                causality,
                variability,
                initial,
            } => {
                let allowed = allowed_initials(causality, variability);
                write!(
                    f,
                    "initial=\"{initial}\" is not allowed for causality=\"{causality}\" with variability=\"{variability}\" by FMI 2.0 (section 2.2.7): "
                )?;
                if allowed.is_empty() {
                    f.write_str("it takes no initial attribute")
                } else {
                    let names: Vec<String> =
                        allowed.iter().map(|i| format!("\"{i}\"")).collect();
                    write!(f, "it allows {}", names.join(" or "))
                }
            }
            Violation::ContinuousNonReal { ty } => write!(
                f,
                "a variable of type {ty} cannot be continuous: FMI 2.0 (section 2.2.7) allows variability=\"continuous\" only for Real"
            ),
        }
    }
}

impl std::error::Error for Violation {}

/// Whether FMI 2.0 allows the combination (section 2.2.7, table of causality × variability:
/// constant outputs and locals; fixed and tunable parameters, calculated parameters and
/// locals; discrete and continuous inputs, outputs and locals; the continuous independent
/// variable).
pub fn check_combination(causality: Causality, variability: Variability) -> Result<(), Violation> {
    let legal = match causality {
        C::Parameter | C::CalculatedParameter => matches!(variability, V::Fixed | V::Tunable),
        C::Input => matches!(variability, V::Discrete | V::Continuous),
        C::Output => matches!(variability, V::Constant | V::Discrete | V::Continuous),
        C::Local => true,
        C::Independent => variability == V::Continuous,
    };
    if legal {
        Ok(())
    } else {
        Err(Violation::Combination {
            causality,
            variability,
        })
    }
}

/// The values `initial` may take for a legal combination, the default first (section 2.2.7,
/// table of initial: cases A to E); empty where the attribute must be absent (inputs, the
/// independent variable) or the combination is illegal.
pub fn allowed_initials(causality: Causality, variability: Variability) -> &'static [Initial] {
    if check_combination(causality, variability).is_err() {
        return &[];
    }
    match (causality, variability) {
        // A
        (C::Output | C::Local, V::Constant) | (C::Parameter, _) => &[I::Exact],
        // B
        (C::CalculatedParameter | C::Local, V::Fixed | V::Tunable) => &[I::Calculated, I::Approx],
        // C
        (C::Output | C::Local, V::Discrete | V::Continuous) => {
            &[I::Calculated, I::Exact, I::Approx]
        }
        // D (inputs), E (independent)
        _ => &[],
    }
}

/// The `initial` an absent attribute means (section 2.2.7): `exact` for constants and
/// parameters (A), `calculated` for calculated parameters and the other locals and outputs
/// (B, C); `None` for inputs and the independent variable (D, E), which take no `initial`,
/// and for illegal combinations.
pub fn default_initial(causality: Causality, variability: Variability) -> Option<Initial> {
    allowed_initials(causality, variability).first().copied()
}

/// The `initial` in force: the attribute as written, else [`default_initial`].
pub fn effective_initial(
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
) -> Option<Initial> {
    initial.or_else(|| default_initial(causality, variability))
}

/// Every attribute rule of section 2.2.7 for one variable: the combination is legal, a
/// written `initial` is one it allows, and only Reals are continuous.
pub fn check_variable(
    ty: ScalarType,
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
) -> Result<(), Violation> {
    check_combination(causality, variability)?;
    if let Some(initial) = initial {
        if !allowed_initials(causality, variability).contains(&initial) {
            return Err(Violation::Initial {
                causality,
                variability,
                initial,
            });
        }
    }
    if variability == V::Continuous && ty != ScalarType::Real {
        return Err(Violation::ContinuousNonReal { ty });
    }
    Ok(())
}

/// Whether a variable carries a `start` attribute (section 2.2.7, `initial`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StartRule {
    /// initial = exact or approx, or an input: a start value must be given.
    Required,
    /// initial = calculated, or the independent variable: a start value must not be given.
    Forbidden,
}

/// The start-value rule for a variable, from its causality and its [`effective_initial`].
pub fn start_rule(causality: Causality, effective_initial: Option<Initial>) -> StartRule {
    if causality == C::Input || matches!(effective_initial, Some(I::Exact | I::Approx)) {
        StartRule::Required
    } else {
        StartRule::Forbidden
    }
}

/// The states of a Co-Simulation slave in which `fmi2Set*` may be called (section 4.2.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Phase {
    /// After `fmi2Instantiate` (and `fmi2SetupExperiment`), before
    /// `fmi2EnterInitializationMode`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Initialized, between steps (`stepComplete`).
    StepMode,
}

/// Whether `fmi2Set*` may set a variable in `phase`, from its causality, variability and
/// [`effective_initial`] (section 4.2.4, footnotes of the `fmi2SetXXX` row):
///
/// 1. Instantiated: variability ≠ constant and initial = exact or approx;
/// 2. Initialization Mode: variability ≠ constant and initial = exact, or an input;
/// 3. step mode: an input, or a tunable parameter.
///
/// FMI 2.0 leaves inputs out of 1 (FMI 3.0 allows them there); an FMU may accept them
/// earlier than this says, an importer should not rely on it.
pub fn may_set(
    phase: Phase,
    causality: Causality,
    variability: Variability,
    effective_initial: Option<Initial>,
) -> bool {
    match phase {
        Phase::Instantiated => {
            variability != V::Constant && matches!(effective_initial, Some(I::Exact | I::Approx))
        }
        Phase::InitializationMode => {
            variability != V::Constant
                && (effective_initial == Some(I::Exact) || causality == C::Input)
        }
        Phase::StepMode => {
            causality == C::Input || (causality == C::Parameter && variability == V::Tunable)
        }
    }
}

/// Whether a variable is listed in `ModelStructure/Outputs` (section 2.2.8: every output).
pub fn is_output_unknown(causality: Causality) -> bool {
    causality == C::Output
}

/// Whether a variable is listed in `ModelStructure/InitialUnknowns` (section 2.2.8): the
/// outputs with initial = approx or calculated, the calculated parameters, and the
/// continuous-time states and their derivatives with initial = approx or calculated
/// (`is_state_or_derivative`: listed in `ModelStructure/Derivatives`, Model Exchange).
pub fn is_initial_unknown(
    causality: Causality,
    effective_initial: Option<Initial>,
    is_state_or_derivative: bool,
) -> bool {
    let not_exact = matches!(effective_initial, Some(I::Approx | I::Calculated));
    causality == C::CalculatedParameter
        || (causality == C::Output && not_exact)
        || (is_state_or_derivative && not_exact)
}

/// Whether a variable is a known that an `Outputs` or `Derivatives` unknown may depend on
/// (section 2.2.8): the inputs, the independent variable and the continuous-time states.
pub fn is_known_at_communication_points(causality: Causality, is_continuous_state: bool) -> bool {
    matches!(causality, C::Input | C::Independent) || is_continuous_state
}

/// Whether a variable is a known that an `InitialUnknowns` unknown may depend on (section
/// 2.2.8): the inputs, the independent variable, and the variables initialized with their
/// start value (initial = exact).
pub fn is_known_in_initialization(
    causality: Causality,
    effective_initial: Option<Initial>,
) -> bool {
    matches!(causality, C::Input | C::Independent) || effective_initial == Some(I::Exact)
}

/// The dependencies in force for an unknown: the `dependencies` attribute as written (its
/// indices, as given), or, when it is absent, every known (section 2.2.8: "if not present, it
/// must be assumed that the unknown depends on all knowns"; present and empty means none).
pub fn dependencies_in_force(
    dependencies: Option<&[usize]>,
    knowns: impl IntoIterator<Item = usize>,
) -> Vec<usize> {
    match dependencies {
        Some(d) => d.to_vec(),
        None => knowns.into_iter().collect(),
    }
}

/// The inputs an output depends on directly (its direct feedthrough), for ordering a
/// co-simulation: 0-based indices into `causalities` (the model variables in order),
/// ascending and without repeats. `dependencies` is the `Unknown@dependencies` attribute:
/// 1-based indices as in the XML, `None` when absent (then: every input). Dependencies on
/// knowns other than inputs (states, the independent variable) and indices out of range are
/// left out.
pub fn input_dependencies(dependencies: Option<&[usize]>, causalities: &[Causality]) -> Vec<usize> {
    let is_input = |i: usize| causalities.get(i) == Some(&C::Input);
    match dependencies {
        Some(d) => {
            let mut inputs: Vec<usize> = d
                .iter()
                .filter_map(|i| i.checked_sub(1))
                .filter(|&i| is_input(i))
                .collect();
            inputs.sort_unstable();
            inputs.dedup();
            inputs
        }
        None => (0..causalities.len()).filter(|&i| is_input(i)).collect(),
    }
}

#[cfg(test)]
mod tests;
