//! SSP 1.0's mapping transformations (`ssc:BooleanMappingTransformation`,
//! `ssc:IntegerMappingTransformation`, `ssc:EnumerationMappingTransformation`) on
//! connections: resolved once into a table of the values that cross the connection
//! ([`LinkMap`]; enumerations by their items' values), looked up at every transfer.
//!
//! A value the table does not list is an error when it reaches the connection (at run
//! time): a connection carries whatever its source computes, and handing an unlisted value
//! on unchanged would give the end a value of the start's type (an enumeration item of
//! another type, a code the table was written to translate). Parameter mappings
//! (`bindings.rs`) pass unlisted values on: a parameter set is written for many systems.
//! The table lookup is shared ([`lookup`]).

use crate::error::{Error, Result};
use crate::fmi::model_description::{ScalarVariable, VarType};
use crate::ssp::{ParameterValue, Transformation};
use crate::values::Value;

/// The table of a mapped connection: (source, target) pairs, enumerations by value.
#[derive(Debug, Clone, PartialEq)]
pub enum ValueMap {
    Boolean(Vec<(bool, bool)>),
    /// Integer and Enumeration values
    Integer(Vec<(i32, i32)>),
}

/// A connection's mapping transformation, ready for the run.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkMap {
    pub map: ValueMap,
    /// `file:line: connection a.y -> b.u: ssc:IntegerMappingTransformation`, for messages
    pub what: String,
}

/// The target `table` gives `v`, if it lists it.
pub(super) fn lookup<T: PartialEq + Clone>(table: &[(T, T)], v: &T) -> Option<T> {
    table.iter().find(|(s, _)| s == v).map(|(_, t)| t.clone())
}

impl LinkMap {
    /// Resolve the transformation `t` of a connection from `from` to `to` (variables of the
    /// same type; `ctx` names the connection): the table checked against the variables'
    /// type (and enumeration items).
    pub(super) fn new(
        t: &Transformation,
        from: &ScalarVariable,
        to: &ScalarVariable,
        ctx: &str,
    ) -> Result<LinkMap> {
        let what = format!("{ctx}: ssc:{}", t.element_name());
        let wrong = || {
            Error::invalid(format!(
                "{what} does not apply to {} values (the connection carries {} -> {})",
                from.ty, from.name, to.name
            ))
        };
        let map = match t {
            Transformation::BooleanMapping(m) => {
                if from.ty != VarType::Boolean {
                    return Err(wrong());
                }
                ValueMap::Boolean(m.clone())
            }
            Transformation::IntegerMapping(m) => {
                if !matches!(from.ty, VarType::Integer | VarType::Enumeration) {
                    return Err(wrong());
                }
                let mut table = Vec::with_capacity(m.len());
                for &(s, d) in m {
                    let Ok(d) = i32::try_from(d) else {
                        return Err(Error::invalid(format!(
                            "{what}: the target {d} is out of the range of {} values",
                            to.ty
                        )));
                    };
                    if to.ty == VarType::Enumeration && !to.enum_items.iter().any(|i| i.1 == d) {
                        return Err(Error::invalid(format!(
                            "{what}: the target {d} is no item of {}'s enumeration (items: {})",
                            to.name,
                            items(to)
                        )));
                    }
                    // a source beyond i32 never arrives
                    if let Ok(s) = i32::try_from(s) {
                        table.push((s, d));
                    }
                }
                ValueMap::Integer(table)
            }
            Transformation::EnumerationMapping(m) => {
                if from.ty != VarType::Enumeration {
                    return Err(wrong());
                }
                let item = |v: &ScalarVariable, name: &str, end: &str| {
                    v.enum_items
                        .iter()
                        .find(|i| i.0 == name)
                        .map(|i| i.1)
                        .ok_or_else(|| {
                            Error::invalid(format!(
                                "{what}: the {end} \"{name}\" is no item of {}'s enumeration (items: {})",
                                v.name,
                                items(v)
                            ))
                        })
                };
                let mut table = Vec::with_capacity(m.len());
                for (s, d) in m {
                    table.push((item(from, s, "source")?, item(to, d, "target")?));
                }
                ValueMap::Integer(table)
            }
            Transformation::Linear { .. } | Transformation::Other(_) => {
                unreachable!("only mapping transformations make a LinkMap")
            }
        };
        Ok(LinkMap { map, what })
    }

    /// The error for a value the table does not list, at time `t`.
    #[cold]
    fn unlisted(&self, v: &dyn std::fmt::Display, t: f64) -> Error {
        let listed = match &self.map {
            ValueMap::Boolean(m) => m.iter().map(|p| p.0.to_string()).collect::<Vec<_>>(),
            ValueMap::Integer(m) => m.iter().map(|p| p.0.to_string()).collect(),
        };
        let mut b = ryu::Buffer::new();
        Error::Fmu(format!(
            "{} does not map the value {v} (it maps {}), given for the step from t = {}",
            self.what,
            listed.join(", "),
            crate::values::format_real(t, &mut b)
        ))
    }

    /// `v` through an Integer (or Enumeration) table.
    #[inline]
    pub fn integer(&self, v: i32, t: f64) -> Result<i32> {
        match &self.map {
            ValueMap::Integer(m) => lookup(m, &v).ok_or_else(|| self.unlisted(&v, t)),
            ValueMap::Boolean(_) => unreachable!("an Integer connection has an Integer table"),
        }
    }

    /// `v` through a Boolean table.
    #[inline]
    pub fn boolean(&self, v: bool, t: f64) -> Result<bool> {
        match &self.map {
            ValueMap::Boolean(m) => lookup(m, &v).ok_or_else(|| self.unlisted(&v, t)),
            ValueMap::Integer(_) => unreachable!("a Boolean connection has a Boolean table"),
        }
    }

    /// A value of the connection's type through its table.
    pub fn value(&self, v: Value, t: f64) -> Result<Value> {
        Ok(match v {
            Value::Integer(i) => Value::Integer(self.integer(i, t)?),
            Value::Boolean(b) => Value::Boolean(self.boolean(b, t)?),
            other => other,
        })
    }
}

/// A parameter value sent along a connection (from a system connector a binding gives it)
/// through the connection's mapping transformation; as at run time, a value the table does
/// not list is an error.
pub(super) fn map_parameter(
    value: &ParameterValue,
    t: &Transformation,
    ctx: &str,
) -> Result<ParameterValue> {
    let unlisted = || {
        Error::invalid(format!(
            "{ctx}: ssc:{} does not map {value}",
            t.element_name()
        ))
    };
    Ok(match (t, value) {
        (Transformation::BooleanMapping(m), ParameterValue::Boolean(b)) => {
            ParameterValue::Boolean(lookup(m, b).ok_or_else(unlisted)?)
        }
        (Transformation::IntegerMapping(m), ParameterValue::Integer(i)) => {
            ParameterValue::Integer(lookup(m, i).ok_or_else(unlisted)?)
        }
        (Transformation::EnumerationMapping(m), ParameterValue::Enumeration(s)) => {
            ParameterValue::Enumeration(lookup(m, s).ok_or_else(unlisted)?)
        }
        _ => {
            return Err(Error::invalid(format!(
                "{ctx}: ssc:{} does not apply to {value}",
                t.element_name()
            )))
        }
    })
}

fn items(v: &ScalarVariable) -> String {
    if v.enum_items.is_empty() {
        return "none declared".to_string();
    }
    v.enum_items
        .iter()
        .map(|(n, k)| format!("{n}={k}"))
        .collect::<Vec<_>>()
        .join(", ")
}
