//! Unit conversion between connected variables and for parameter values: by the SI base
//! units of `UnitDefinitions` (the FMU's) and `ssd:Units` / `ssv:Units` (the system's).

use crate::error::{Error, Result};
use crate::fmi::model_description::{BaseUnit, ModelDescription};
use crate::ssp;

pub(super) fn base_of(
    md: &ModelDescription,
    units: &[ssp::SspUnit],
    name: &str,
) -> Option<BaseUnit> {
    units
        .iter()
        .find(|u| u.name == name)
        .map(|u| u.base_unit.clone())
        .or_else(|| md.unit(name).and_then(|u| u.base_unit.clone()))
}

/// `(factor, offset)` taking a value in unit `from` to unit `to`.
pub(super) fn unit_conversion(
    from: (&str, Option<BaseUnit>),
    to: (&str, Option<BaseUnit>),
    what: &str,
) -> Result<(f64, f64)> {
    if from.0 == to.0 {
        return Ok((1.0, 0.0));
    }
    match (from.1, to.1) {
        (Some(a), Some(b)) if a.exponents == b.exponents => {
            // SI value = factor * v + offset on each side
            Ok((a.factor / b.factor, (a.offset - b.offset) / b.factor))
        }
        (Some(_), Some(_)) => Err(Error::invalid(format!(
            "{what}: units \"{}\" and \"{}\" measure different quantities",
            from.0, to.0
        ))),
        _ => Err(Error::invalid(format!(
            "{what}: cannot convert \"{}\" to \"{}\": a unit is not defined in UnitDefinitions or ssd:Units",
            from.0, to.0
        ))),
    }
}
