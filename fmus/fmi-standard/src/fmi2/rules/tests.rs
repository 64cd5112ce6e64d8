//! The tables of the FMI 2.0.4 specification, written out, against the functions.

use super::*;
use strum::IntoEnumIterator;

const CAUSALITIES: [Causality; 6] = [
    C::Parameter,
    C::CalculatedParameter,
    C::Input,
    C::Output,
    C::Local,
    C::Independent,
];

/// Section 2.2.7, table of causality × variability: rows constant, fixed, tunable, discrete,
/// continuous; columns parameter, calculatedParameter, input, output, local, independent.
/// A letter is the standard's case (A to E: legal), a note (a to f) marks an illegal cell.
const COMBINATIONS: [(Variability, [char; 6]); 5] = [
    (V::Constant, ['a', 'a', 'b', 'A', 'A', 'c']),
    (V::Fixed, ['A', 'B', 'd', 'e', 'B', 'c']),
    (V::Tunable, ['A', 'B', 'd', 'e', 'B', 'c']),
    (V::Discrete, ['f', 'f', 'D', 'C', 'C', 'c']),
    (V::Continuous, ['f', 'f', 'D', 'C', 'C', 'E']),
];

fn cells() -> impl Iterator<Item = (Causality, Variability, char)> {
    COMBINATIONS.into_iter().flat_map(|(v, row)| {
        CAUSALITIES
            .into_iter()
            .zip(row)
            .map(move |(c, case)| (c, v, case))
    })
}

#[test]
fn legal_combinations_follow_the_table() {
    assert_eq!(
        cells().count(),
        Causality::iter().count() * Variability::iter().count()
    );
    for (c, v, case) in cells() {
        let legal = case.is_ascii_uppercase();
        assert_eq!(check_combination(c, v).is_ok(), legal, "{c} {v}");
        if !legal {
            let message = check_combination(c, v).unwrap_err().to_string();
            assert!(
                message.contains(&format!("(note {case})")),
                "{c} {v}: {message}"
            );
        }
    }
    assert_eq!(
        check_combination(C::Input, V::Fixed).unwrap_err().to_string(),
        "causality=\"input\" with variability=\"fixed\" is not allowed by FMI 2.0 (section 2.2.7): \
         a fixed or tunable input is a parameter; declare it as one (note d)"
    );
}

/// Section 2.2.7, table of initial: case -> (default, the others allowed).
fn initials_of_case(case: char) -> &'static [Initial] {
    match case {
        'A' => &[I::Exact],
        'B' => &[I::Calculated, I::Approx],
        'C' => &[I::Calculated, I::Exact, I::Approx],
        // D (inputs), E (independent) and the illegal cells: no initial
        _ => &[],
    }
}

#[test]
fn initial_defaults_and_allowed_values_follow_the_table() {
    for (c, v, case) in cells() {
        let allowed = initials_of_case(case);
        assert_eq!(allowed_initials(c, v), allowed, "{c} {v}");
        assert_eq!(default_initial(c, v), allowed.first().copied(), "{c} {v}");
        assert_eq!(effective_initial(c, v, None), default_initial(c, v));
        for i in Initial::iter() {
            // a written attribute is in force as written
            assert_eq!(effective_initial(c, v, Some(i)), Some(i));
        }
    }
    // the cases named in the standard's text
    assert_eq!(default_initial(C::Parameter, V::Fixed), Some(I::Exact));
    assert_eq!(default_initial(C::Output, V::Constant), Some(I::Exact));
    assert_eq!(
        default_initial(C::CalculatedParameter, V::Tunable),
        Some(I::Calculated)
    );
    assert_eq!(default_initial(C::Local, V::Fixed), Some(I::Calculated));
    assert_eq!(
        default_initial(C::Output, V::Continuous),
        Some(I::Calculated)
    );
    assert_eq!(default_initial(C::Input, V::Continuous), None);
    assert_eq!(default_initial(C::Independent, V::Continuous), None);
}

#[test]
fn check_variable_applies_every_attribute_rule() {
    let real = ScalarType::Real;
    assert_eq!(check_variable(real, C::Parameter, V::Fixed, None), Ok(()));
    assert_eq!(
        check_variable(real, C::Output, V::Continuous, Some(I::Exact)),
        Ok(())
    );
    assert_eq!(
        check_variable(real, C::Parameter, V::Fixed, Some(I::Calculated)),
        Err(Violation::Initial {
            causality: C::Parameter,
            variability: V::Fixed,
            initial: I::Calculated
        })
    );
    let e = check_variable(real, C::Input, V::Continuous, Some(I::Exact)).unwrap_err();
    assert!(
        e.to_string().ends_with("it takes no initial attribute"),
        "{e}"
    );
    let e = check_variable(real, C::Local, V::Fixed, Some(I::Exact)).unwrap_err();
    assert!(
        e.to_string()
            .ends_with("it allows \"calculated\" or \"approx\""),
        "{e}"
    );
    assert_eq!(
        check_variable(ScalarType::Integer, C::Output, V::Continuous, None),
        Err(Violation::ContinuousNonReal {
            ty: ScalarType::Integer
        })
    );
    assert_eq!(
        check_variable(ScalarType::Boolean, C::Input, V::Discrete, None),
        Ok(())
    );
    assert!(check_variable(real, C::Parameter, V::Continuous, None).is_err());
}

#[test]
fn start_values_follow_initial() {
    assert_eq!(
        start_rule(C::Parameter, Some(I::Exact)),
        StartRule::Required
    );
    assert_eq!(start_rule(C::Local, Some(I::Approx)), StartRule::Required);
    assert_eq!(start_rule(C::Input, None), StartRule::Required);
    assert_eq!(
        start_rule(C::Output, Some(I::Calculated)),
        StartRule::Forbidden
    );
    assert_eq!(start_rule(C::Independent, None), StartRule::Forbidden);
}

/// Section 4.2.4: the fmi2SetXXX row of the Co-Simulation state table and its footnotes.
#[test]
fn settable_per_state_follows_the_state_machine() {
    use Phase::*;
    // (causality, variability, initial) -> settable in (Instantiated, Initialization, Step)
    let cases: &[(Causality, Variability, Option<Initial>, [bool; 3])] = &[
        (C::Parameter, V::Fixed, None, [true, true, false]),
        (C::Parameter, V::Tunable, None, [true, true, true]),
        (
            C::CalculatedParameter,
            V::Fixed,
            None,
            [false, false, false],
        ),
        (
            C::CalculatedParameter,
            V::Fixed,
            Some(I::Approx),
            [true, false, false],
        ),
        (C::Input, V::Continuous, None, [false, true, true]),
        (C::Input, V::Discrete, None, [false, true, true]),
        (C::Output, V::Continuous, None, [false, false, false]),
        (
            C::Output,
            V::Continuous,
            Some(I::Exact),
            [true, true, false],
        ),
        (
            C::Output,
            V::Continuous,
            Some(I::Approx),
            [true, false, false],
        ),
        (C::Output, V::Constant, None, [false, false, false]),
        (
            C::Local,
            V::Continuous,
            Some(I::Approx),
            [true, false, false],
        ),
        (C::Local, V::Fixed, None, [false, false, false]),
        (C::Independent, V::Continuous, None, [false, false, false]),
    ];
    for &(c, v, initial, expected) in cases {
        let i = effective_initial(c, v, initial);
        let got = [Instantiated, InitializationMode, StepMode].map(|p| may_set(p, c, v, i));
        assert_eq!(got, expected, "{c} {v} {initial:?}");
    }
}

/// Section 2.2.8: which variables the model structure lists, and the knowns.
#[test]
fn model_structure_lists() {
    assert!(is_output_unknown(C::Output));
    assert!(!is_output_unknown(C::Local));

    let initial = |c, v| effective_initial(c, v, None);
    assert!(is_initial_unknown(
        C::Output,
        initial(C::Output, V::Continuous),
        false
    ));
    assert!(!is_initial_unknown(C::Output, Some(I::Exact), false));
    assert!(is_initial_unknown(
        C::CalculatedParameter,
        initial(C::CalculatedParameter, V::Fixed),
        false
    ));
    assert!(!is_initial_unknown(
        C::Parameter,
        initial(C::Parameter, V::Fixed),
        false
    ));
    assert!(!is_initial_unknown(C::Input, None, false));
    // a continuous state (a local) with a start value is known, computed it is an unknown
    assert!(!is_initial_unknown(C::Local, Some(I::Exact), true));
    assert!(is_initial_unknown(C::Local, Some(I::Calculated), true));
    assert!(!is_initial_unknown(C::Local, Some(I::Calculated), false));

    assert!(is_known_at_communication_points(C::Input, false));
    assert!(is_known_at_communication_points(C::Independent, false));
    assert!(is_known_at_communication_points(C::Local, true));
    assert!(!is_known_at_communication_points(C::Parameter, false));
    assert!(!is_known_at_communication_points(C::Output, false));

    assert!(is_known_in_initialization(C::Input, None));
    assert!(is_known_in_initialization(C::Parameter, Some(I::Exact)));
    assert!(!is_known_in_initialization(
        C::CalculatedParameter,
        Some(I::Calculated)
    ));
    assert!(!is_known_in_initialization(C::Local, Some(I::Approx)));
}

#[test]
fn absent_dependencies_mean_every_known() {
    assert_eq!(dependencies_in_force(None, [1, 4]), [1, 4]);
    assert_eq!(
        dependencies_in_force(Some(&[]), [1, 4]),
        Vec::<usize>::new()
    );
    assert_eq!(dependencies_in_force(Some(&[4]), [1, 4]), [4]);

    // variables: 1 time, 2 u1 (input), 3 x (state), 4 y (output), 5 u2 (input)
    let causalities = [C::Independent, C::Input, C::Local, C::Output, C::Input];
    assert_eq!(input_dependencies(None, &causalities), [1, 4]);
    assert_eq!(
        input_dependencies(Some(&[]), &causalities),
        Vec::<usize>::new()
    );
    // the state and the independent variable are dropped, order and repeats do not matter,
    // out-of-range indices (0, 9) are ignored
    assert_eq!(
        input_dependencies(Some(&[5, 3, 1, 2, 5, 0, 9]), &causalities),
        [1, 4]
    );
}

#[test]
fn violation_messages() {
    let e = check_variable(ScalarType::Integer, C::Output, V::Continuous, None).unwrap_err();
    assert_eq!(
        e.to_string(),
        "a variable of type Integer cannot be continuous: FMI 2.0 (section 2.2.7) allows \
         variability=\"continuous\" only for Real"
    );
}
