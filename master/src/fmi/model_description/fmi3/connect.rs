//! Which connections between FMI 3.0 (and FMI 2.0) variables can carry their values.

use super::{Fmi3Type, ModelDescription, VarType};

/// The exact type of variable `index` of `md`: its FMI 3.0 type, or its FMI 2.0 type spelled
/// as FMI 3.0 would (Real -> Float64, Integer -> Int32).
fn exact_type(md: &ModelDescription, index: usize) -> Fmi3Type {
    if let Some(v) = md.fmi3.as_ref().and_then(|x| x.vars.get(index)) {
        return v.ty;
    }
    match md.variables[index].ty {
        VarType::Real => Fmi3Type::Float64,
        VarType::Integer => Fmi3Type::Int32,
        VarType::Boolean => Fmi3Type::Boolean,
        VarType::String => Fmi3Type::String,
        VarType::Enumeration => Fmi3Type::Enumeration,
    }
}

/// Whether a connection from variable `from` of `fmd` to `to` of `tmd` can carry its values
/// when either is an FMI 3.0 variable: floats to floats (Float64 -> Float32 rounds), integers
/// to integers of the same kind (narrow ones: Int8..Int32, UInt8, UInt16 and FMI 2.0 Integer;
/// wide ones: UInt32, Int64, UInt64; each value range-checked when set), and otherwise equal
/// types. `Ok(Some(warning))`: it connects, but values may not fit the end's type.
pub fn connectable(
    fmd: &ModelDescription,
    from: usize,
    tmd: &ModelDescription,
    to: usize,
) -> std::result::Result<Option<String>, String> {
    if fmd.fmi3.is_none() && tmd.fmi3.is_none() {
        return Ok(None);
    }
    let (a, b) = (exact_type(fmd, from), exact_type(tmd, to));
    let float = |t: Fmi3Type| matches!(t, Fmi3Type::Float32 | Fmi3Type::Float64);
    let narrow =
        |t: Fmi3Type| t.int_range().is_some() && !t.is_wide_integer() && t != Fmi3Type::Enumeration;
    let ok = a == b
        || (float(a) && float(b))
        || (narrow(a) && narrow(b))
        || (a.is_wide_integer() && b.is_wide_integer());
    if !ok {
        let why = if (narrow(a) || a.is_wide_integer()) && (narrow(b) || b.is_wide_integer()) {
            format!("{a} to {b}: cosim moves UInt32, Int64 and UInt64 values as text, so they connect only to each other")
        } else {
            format!("{a} to {b}")
        };
        return Err(why);
    }
    Ok(match (a.int_range(), b.int_range()) {
        (Some((alo, ahi)), Some((blo, bhi))) if alo < blo || ahi > bhi => Some(format!(
            "{a} values outside {b}'s range {blo}..={bhi} will be refused when set"
        )),
        _ if a == Fmi3Type::Float64 && b == Fmi3Type::Float32 => {
            Some("Float64 values are rounded to the nearest Float32".to_string())
        }
        _ => None,
    })
}
