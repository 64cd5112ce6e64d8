//! Typed values crossing the master: start values, `--set`, parameter bindings, CSV cells.

use crate::error::{Error, Result};
use crate::fmi::model_description::{ScalarVariable, VarType};
use crate::fmi::Instance;

/// A value for one variable, in the variable's FMI base type.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    /// Integer and Enumeration variables.
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// Parse `text` as a value of `var` (enumerations accept an item name or its number).
pub fn parse_value(var: &ScalarVariable, text: &str) -> Result<Value> {
    let t = text.trim();
    let bad = |what: &str| {
        Error::invalid(format!(
            "\"{text}\" is not {what} (the value of {}, {} variable)",
            var.name,
            with_article(var.ty)
        ))
    };
    Ok(match var.ty {
        VarType::Real => Value::Real(t.parse::<f64>().map_err(|_| bad("a number"))?),
        VarType::Integer => Value::Integer(t.parse::<i32>().map_err(|_| bad("an integer"))?),
        VarType::Boolean => Value::Boolean(match t {
            "true" | "1" => true,
            "false" | "0" => false,
            _ => return Err(bad("a Boolean (true, false, 1 or 0)")),
        }),
        VarType::String => Value::String(text.to_string()),
        VarType::Enumeration => {
            if let Some((_, v)) = var.enum_items.iter().find(|(n, _)| n == t) {
                Value::Integer(*v)
            } else if let Ok(v) = t.parse::<i32>() {
                if !var.enum_items.is_empty() && !var.enum_items.iter().any(|(_, x)| *x == v) {
                    return Err(bad("an item of the enumeration"));
                }
                Value::Integer(v)
            } else {
                let names: Vec<&str> = var.enum_items.iter().map(|(n, _)| n.as_str()).collect();
                return Err(bad(&format!("one of {}", names.join(", "))));
            }
        }
    })
}

/// Split `INSTANCE.VAR=VALUE` (or `VAR=VALUE` when `with_instance` is false).
pub fn split_assignment(arg: &str, with_instance: bool) -> Result<(Option<&str>, &str, &str)> {
    let Some((name, value)) = arg.split_once('=') else {
        return Err(Error::invalid(format!("\"{arg}\" is not NAME=VALUE")));
    };
    if !with_instance {
        return Ok((None, name.trim(), value));
    }
    match name.split_once('.') {
        Some((inst, var)) if !inst.is_empty() && !var.is_empty() => {
            Ok((Some(inst.trim()), var.trim(), value))
        }
        _ => Err(Error::invalid(format!(
            "\"{arg}\" is not INSTANCE.VARIABLE=VALUE"
        ))),
    }
}

/// Shortest text that reads back to the same f64 (full precision, fast).
#[inline]
pub fn format_real(v: f64, buf: &mut ryu::Buffer) -> &str {
    if v.is_finite() {
        let s = buf.format_finite(v);
        // ryu writes "1.0"; keep it, it round-trips and reads as a float everywhere.
        s
    } else if v.is_nan() {
        "nan"
    } else if v > 0.0 {
        "inf"
    } else {
        "-inf"
    }
}

/// The four kinds of values an instance reads and writes in batches (Enumeration travels as
/// Integer), each with its Rust type: code over values is written once, generic over the
/// kind, instead of once per FMI type.
pub trait ValueKind: 'static {
    type V: Clone + Default + std::fmt::Debug;
    fn get(inst: &mut dyn Instance, vr: &[u32], out: &mut [Self::V]) -> Result<()>;
    fn set(inst: &mut dyn Instance, vr: &[u32], values: &[Self::V]) -> Result<()>;
}

/// Real values (`f64`).
pub struct RealKind;
/// Integer and Enumeration values (`i32`).
pub struct IntegerKind;
/// Boolean values (`bool`).
pub struct BooleanKind;
/// String values.
pub struct StringKind;

macro_rules! value_kind {
    ($kind:ident, $v:ty, $get:ident, $set:ident) => {
        impl ValueKind for $kind {
            type V = $v;
            #[inline]
            fn get(inst: &mut dyn Instance, vr: &[u32], out: &mut [$v]) -> Result<()> {
                inst.$get(vr, out)
            }
            #[inline]
            fn set(inst: &mut dyn Instance, vr: &[u32], values: &[$v]) -> Result<()> {
                inst.$set(vr, values)
            }
        }
    };
}
value_kind!(RealKind, f64, get_real, set_real);
value_kind!(IntegerKind, i32, get_integer, set_integer);
value_kind!(BooleanKind, bool, get_boolean, set_boolean);
value_kind!(StringKind, String, get_string, set_string);

impl Value {
    /// Set this value on `vr` of `inst`.
    pub fn apply(&self, inst: &mut dyn Instance, vr: u32) -> Result<()> {
        match self {
            Value::Real(x) => inst.set_real(&[vr], &[*x]),
            Value::Integer(x) => inst.set_integer(&[vr], &[*x]),
            Value::Boolean(x) => inst.set_boolean(&[vr], &[*x]),
            Value::String(x) => inst.set_string(&[vr], std::slice::from_ref(x)),
        }
    }
}

impl std::fmt::Display for Value {
    /// As a user writes it: `0.05`, `3`, `true`, `"text"`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Real(x) => write!(f, "{x}"),
            Value::Integer(x) => write!(f, "{x}"),
            Value::Boolean(x) => write!(f, "{x}"),
            Value::String(x) => write!(f, "\"{x}\""),
        }
    }
}

/// `word` with its indefinite article, for messages: "an input", "a parameter".
pub fn with_article(word: impl std::fmt::Display) -> String {
    let word = word.to_string();
    let vowel = word
        .chars()
        .next()
        .is_some_and(|c| "aeiouAEIOU".contains(c));
    format!("{} {word}", if vowel { "an" } else { "a" })
}
