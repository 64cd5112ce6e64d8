//! Parameter checks with one message style, for `Model::validate` and the physics
//! libraries' `validate` methods:
//!
//! ```text
//! m = -1 kg is invalid: must be > 0
//! Kus = NaN N/m is invalid: must be finite
//! lr = 3 m is invalid: must be in [0, wheelbase = 2.7]
//! ```
//!
//! The message names the variable as the modelDescription does, its value and unit, and the
//! rule; a non-finite value always fails with "must be finite". Plain Rust: nothing here
//! depends on FMI.

/// The message of a refused value: `{name} = {value} {unit} is invalid: {rule}` (no unit
/// when `unit` is empty).
pub fn invalid(name: &str, value: f64, unit: &str, rule: &str) -> String {
    let space = if unit.is_empty() { "" } else { " " };
    format!("{name} = {value}{space}{unit} is invalid: {rule}")
}

/// `Ok` when `value` is finite and `ok` holds; else the message, with `rule` (e.g.
/// `"must be in [0, 1)"`) or, for a non-finite value, `"must be finite"`.
pub fn check(name: &str, value: f64, unit: &str, ok: bool, rule: &str) -> Result<(), String> {
    if !value.is_finite() {
        Err(invalid(name, value, unit, "must be finite"))
    } else if !ok {
        Err(invalid(name, value, unit, rule))
    } else {
        Ok(())
    }
}

/// `value` must be finite.
pub fn finite(name: &str, value: f64, unit: &str) -> Result<(), String> {
    check(name, value, unit, true, "")
}

/// Each value must be finite: the first that is not is named.
pub fn all_finite(values: &[(&str, f64)], unit: &str) -> Result<(), String> {
    values
        .iter()
        .try_for_each(|&(name, v)| finite(name, v, unit))
}

/// `value` must be finite and > 0.
pub fn positive(name: &str, value: f64, unit: &str) -> Result<(), String> {
    check(name, value, unit, value > 0.0, "must be > 0")
}

/// `value` must be finite and >= 0.
pub fn non_negative(name: &str, value: f64, unit: &str) -> Result<(), String> {
    check(name, value, unit, value >= 0.0, "must be >= 0")
}

/// `x` limited to `[lo, hi]`: the same value as `f64::clamp` whenever `lo <= hi`, but it never
/// panics (`f64::clamp` does on a NaN bound or `lo > hi`, which a NaN that slipped into a
/// model's state or a derived bound would trigger). A NaN `x` stays NaN; against NaN bounds
/// `x` is returned unchanged.
#[inline]
pub fn clip(x: f64, lo: f64, hi: f64) -> f64 {
    if x < lo {
        lo
    } else if x > hi {
        hi
    } else {
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clip_is_clamp_and_never_panics() {
        for &(x, lo, hi) in &[
            (0.5, 0.0, 1.0),
            (-2.0, -1.0, 1.0),
            (3.0, -1.0, 1.0),
            (0.0, -0.0, 0.0),
        ] {
            assert_eq!(clip(x, lo, hi).to_bits(), x.clamp(lo, hi).to_bits());
        }
        assert!(clip(f64::NAN, 0.0, 1.0).is_nan());
        assert_eq!(clip(0.5, f64::NAN, f64::NAN), 0.5);
        assert_eq!(clip(0.5, 1.0, -1.0), 1.0);
    }

    #[test]
    fn one_message_style() {
        assert_eq!(
            positive("m", -1.0, "kg").unwrap_err(),
            "m = -1 kg is invalid: must be > 0"
        );
        assert_eq!(
            positive("Kus", f64::NAN, "N/m").unwrap_err(),
            "Kus = NaN N/m is invalid: must be finite"
        );
        assert_eq!(
            non_negative("c", -5.0, "N.s/m").unwrap_err(),
            "c = -5 N.s/m is invalid: must be >= 0"
        );
        assert_eq!(
            finite("k", f64::INFINITY, "").unwrap_err(),
            "k = inf is invalid: must be finite"
        );
        assert_eq!(
            check("x", 2.0, "1", false, "must be in [0, 1]").unwrap_err(),
            "x = 2 1 is invalid: must be in [0, 1]"
        );
        assert!(positive("m", 1.0, "kg").is_ok());
        assert!(non_negative("c", 0.0, "N.s/m").is_ok());
        assert!(finite("k", -3.0, "").is_ok());
        assert!(check("x", 0.5, "1", true, "must be in [0, 1]").is_ok());
    }
}
