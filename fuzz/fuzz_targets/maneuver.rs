//! The Driver's mini-maneuver grammar (fmus/driver/src/maneuver.rs): steps with finite
//! numbers, or an error naming a position inside (or just past) the string; never a panic.
#![no_main]

use driver::maneuver::{parse, End, Lateral, Longitudinal};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match parse(text) {
        Ok(steps) => {
            assert!(!steps.is_empty());
            for s in steps {
                let mut numbers = Vec::new();
                match s.longitudinal {
                    Longitudinal::Speed(x)
                    | Longitudinal::SpeedRamp(x)
                    | Longitudinal::Throttle(x)
                    | Longitudinal::Brake(x) => numbers.push(x),
                    Longitudinal::Hold => {}
                }
                match s.lateral {
                    Lateral::Follow => {}
                    Lateral::Fixed(x) => numbers.push(x),
                    Lateral::Sine {
                        amplitude,
                        frequency,
                    } => numbers.extend([amplitude, frequency]),
                }
                match s.end {
                    End::Until { value, .. } => numbers.push(value),
                    End::Duration(x) | End::Distance(x) => numbers.push(x),
                    End::Never => {}
                }
                assert!(numbers.iter().all(|x| x.is_finite()), "{s:?}");
            }
        }
        Err(e) => {
            assert!(e.position <= text.chars().count() + 1, "{e} in {text:?}");
            let _ = e.to_string();
        }
    }
});
