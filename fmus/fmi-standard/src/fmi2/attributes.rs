//! The attributes of a `ScalarVariable` (section 2.2.7), spelled as in `modelDescription.xml`:
//! `"calculatedParameter".parse::<Causality>()`, `Causality::Input.to_string() == "input"`,
//! `Causality::VARIANTS` for "one of ..." messages. `Default` is the value an absent
//! attribute means.

use strum::{Display, EnumIter, EnumString, IntoStaticStr, VariantNames};

/// `ScalarVariable@causality`; absent means `local`.
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Hash,
    Default,
    Display,
    EnumString,
    IntoStaticStr,
    EnumIter,
    VariantNames,
)]
#[strum(serialize_all = "camelCase")]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    #[default]
    Local,
    Independent,
}

/// `ScalarVariable@variability`; absent means `continuous`.
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Hash,
    Default,
    Display,
    EnumString,
    IntoStaticStr,
    EnumIter,
    VariantNames,
)]
#[strum(serialize_all = "camelCase")]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    #[default]
    Continuous,
}

/// `ScalarVariable@initial`; when absent, [`crate::fmi2::rules::default_initial`] tells.
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Hash,
    Display,
    EnumString,
    IntoStaticStr,
    EnumIter,
    VariantNames,
)]
#[strum(serialize_all = "camelCase")]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// The type element of a `ScalarVariable` (`<Real>`, `<Integer>`, ...).
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Hash,
    Display,
    EnumString,
    IntoStaticStr,
    EnumIter,
    VariantNames,
)]
pub enum ScalarType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

macro_rules! as_str {
    ($($t:ty),*) => {$(
        impl $t {
            /// The spelling in `modelDescription.xml`.
            pub fn as_str(self) -> &'static str {
                self.into()
            }

            /// Every spelling, in the schema's order (for "is not one of ..." messages),
            /// without the caller importing strum's `VariantNames`.
            pub fn spellings() -> &'static [&'static str] {
                <Self as VariantNames>::VARIANTS
            }
        }
    )*};
}
as_str!(Causality, Variability, Initial, ScalarType);

impl ScalarType {
    /// The type of the `fmi2Get*`/`fmi2Set*` functions that access it: an Enumeration is
    /// read and written as an Integer (section 2.2.7).
    pub fn function_type(self) -> ScalarType {
        match self {
            ScalarType::Enumeration => ScalarType::Integer,
            other => other,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use strum::IntoEnumIterator;

    /// Each enum's spellings, in the order of the schema (fmi2ScalarVariable.xsd).
    fn check<T>(spellings: &[&str])
    where
        T: IntoEnumIterator + std::fmt::Display + std::str::FromStr + PartialEq + std::fmt::Debug,
        T: VariantNames,
        <T as std::str::FromStr>::Err: std::fmt::Debug,
    {
        let all: Vec<T> = T::iter().collect();
        assert_eq!(all.len(), spellings.len());
        assert_eq!(T::VARIANTS, spellings);
        for (v, s) in all.into_iter().zip(spellings) {
            assert_eq!(v.to_string(), *s);
            assert_eq!(s.parse::<T>().unwrap(), v);
        }
    }

    #[test]
    fn spellings_are_the_schemas() {
        check::<Causality>(&[
            "parameter",
            "calculatedParameter",
            "input",
            "output",
            "local",
            "independent",
        ]);
        check::<Variability>(&["constant", "fixed", "tunable", "discrete", "continuous"]);
        check::<Initial>(&["exact", "approx", "calculated"]);
        check::<ScalarType>(&["Real", "Integer", "Boolean", "String", "Enumeration"]);
        assert_eq!(
            Causality::CalculatedParameter.as_str(),
            "calculatedParameter"
        );
        assert_eq!(ScalarType::Enumeration.as_str(), "Enumeration");
        assert_eq!(Initial::spellings(), ["exact", "approx", "calculated"]);
        assert_eq!(
            Causality::spellings().join(", "),
            "parameter, calculatedParameter, input, output, local, independent"
        );
    }

    #[test]
    fn parsing_is_exact() {
        // XML attribute values are case-sensitive and untrimmed.
        for bad in ["Parameter", " input", "calculated_parameter", "", "params"] {
            assert!(bad.parse::<Causality>().is_err(), "{bad:?}");
        }
        assert!("Continuous".parse::<Variability>().is_err());
        assert!("real".parse::<ScalarType>().is_err());
    }

    #[test]
    fn absent_attributes_mean_the_schema_defaults() {
        // fmi2ScalarVariable.xsd: causality default="local", variability default="continuous"
        assert_eq!(Causality::default(), Causality::Local);
        assert_eq!(Variability::default(), Variability::Continuous);
    }

    #[test]
    fn enumerations_are_accessed_as_integers() {
        assert_eq!(ScalarType::Enumeration.function_type(), ScalarType::Integer);
        for t in [
            ScalarType::Real,
            ScalarType::Integer,
            ScalarType::Boolean,
            ScalarType::String,
        ] {
            assert_eq!(t.function_type(), t);
        }
    }
}
