//! The values of one key: numbers, counts, ranges, a factor's values, seeds and
//! distributions, and the names of a table of variables.

use super::{Dist, Param};
use crate::error::{Error, Result};
use toml::{Table, Value};

pub(super) const RANGE_KEYS: &[&str] = &["start", "stop", "count", "scale"];
pub(super) const SEED_KEYS: &[&str] = &["first", "count"];
pub(super) const DIST_KEYS: &[&str] = &[
    "dist", "low", "high", "mean", "std", "mu", "sigma", "values",
];

/// A value as a message shows it.
pub(super) fn show(v: &Value) -> String {
    match v {
        Value::String(s) => format!("\"{s}\""),
        Value::Integer(i) => i.to_string(),
        Value::Float(f) => f.to_string(),
        Value::Boolean(b) => b.to_string(),
        Value::Datetime(d) => d.to_string(),
        Value::Array(_) => "a list".into(),
        Value::Table(_) => "a table".into(),
    }
}

/// Is `t` a value spec (its keys among `keys`) rather than a level of a dotted name?
pub(super) fn is_leaf(t: &Table, keys: &[&str]) -> bool {
    !t.is_empty() && t.keys().all(|k| keys.contains(&k.as_str()))
}

/// `(name, value)` of a table of variables, nested tables (`msd.c = ...` unquoted) joined
/// with `.`, in document order.
pub(super) fn variables<'a>(
    t: &'a Table,
    prefix: &str,
    keys: &[&str],
    out: &mut Vec<(String, &'a Value)>,
) {
    for (k, v) in t {
        let name = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        match v {
            Value::Table(inner) if !is_leaf(inner, keys) => variables(inner, &name, keys, out),
            _ => out.push((name, v)),
        }
    }
}

pub(super) fn number(v: &Value, key: &str) -> Result<f64> {
    match v {
        Value::Float(f) => Ok(*f),
        Value::Integer(i) => Ok(*i as f64),
        _ => Err(Error::invalid(format!(
            "{key}: {} is not a number",
            show(v)
        ))),
    }
}

pub(super) fn finite(v: &Value, key: &str) -> Result<f64> {
    let x = number(v, key)?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Error::invalid(format!("{key}: {x} is not a finite number")))
    }
}

pub(super) fn count(v: &Value, key: &str) -> Result<usize> {
    match v {
        Value::Integer(i) if *i < 0 => {
            Err(Error::invalid(format!("{key}: the count {i} is negative")))
        }
        Value::Integer(0) => Err(Error::invalid(format!(
            "{key}: the count is 0, an empty range"
        ))),
        Value::Integer(i) => Ok(*i as usize),
        _ => Err(Error::invalid(format!(
            "{key}: {} is not a whole number of values",
            show(v)
        ))),
    }
}

/// `count` values from `start` to `stop` (both included), evenly spaced, or evenly on a log
/// scale (as numpy's linspace and geomspace).
pub fn range(start: f64, stop: f64, n: usize, log: bool, key: &str) -> Result<Vec<f64>> {
    if log && (start <= 0.0 || stop <= 0.0) {
        return Err(Error::invalid(format!(
            "{key}: a log range needs start and stop > 0 (got {start}:{stop})"
        )));
    }
    if n == 1 {
        return Ok(vec![start]);
    }
    let last = (n - 1) as f64;
    Ok((0..n)
        .map(|k| {
            if k == 0 {
                start
            } else if k == n - 1 {
                stop
            } else if log {
                let (a, b) = (start.ln(), stop.ln());
                (a + (b - a) * k as f64 / last).exp()
            } else {
                start + (stop - start) * k as f64 / last
            }
        })
        .collect())
}

/// `start:stop:count[:log|:lin]`
pub(super) fn range_text(s: &str, key: &str) -> Result<Vec<f64>> {
    let parts: Vec<&str> = s.split(':').map(str::trim).collect();
    let bad = || {
        Error::invalid(format!(
            "{key}: \"{s}\" is not start:stop:count (optionally :log)"
        ))
    };
    let (log, parts) = match parts.as_slice() {
        [a, b, c] => (false, [*a, *b, *c]),
        [a, b, c, "log"] => (true, [*a, *b, *c]),
        [a, b, c, "lin"] => (false, [*a, *b, *c]),
        _ => return Err(bad()),
    };
    let start: f64 = parts[0].parse().map_err(|_| bad())?;
    let stop: f64 = parts[1].parse().map_err(|_| bad())?;
    let n: i64 = parts[2].parse().map_err(|_| bad())?;
    let n = count(&Value::Integer(n), key)?;
    if !start.is_finite() || !stop.is_finite() {
        return Err(bad());
    }
    range(start, stop, n, log, key)
}

/// A factor's values: a list, `start:stop:count[:log]`, or {start, stop, count, scale}.
pub(super) fn factor_values(v: &Value, key: &str) -> Result<Vec<Param>> {
    let values = match v {
        Value::Array(a) => {
            if a.is_empty() {
                return Err(Error::invalid(format!("{key}: an empty list of values")));
            }
            return a
                .iter()
                .enumerate()
                .map(|(i, x)| Param::from_toml(x, &format!("{key}[{i}]")))
                .collect();
        }
        Value::String(s) => range_text(s, key)?,
        Value::Table(t) => {
            let get = |k: &str| {
                t.get(k).ok_or_else(|| {
                    Error::invalid(format!("{key}: a range needs start, stop and count"))
                })
            };
            let start = finite(get("start")?, &format!("{key}.start"))?;
            let stop = finite(get("stop")?, &format!("{key}.stop"))?;
            let n = count(get("count")?, &format!("{key}.count"))?;
            let log = match t.get("scale").map(|s| s.as_str()) {
                None | Some(Some("lin")) | Some(Some("linear")) => false,
                Some(Some("log")) => true,
                Some(_) => {
                    return Err(Error::invalid(format!(
                        "{key}.scale: must be \"lin\" or \"log\""
                    )))
                }
            };
            range(start, stop, n, log, key)?
        }
        other => {
            return Err(Error::invalid(format!(
                "{key}: {} is not a list, a start:stop:count range or a range table",
                show(other)
            )))
        }
    };
    Ok(values.into_iter().map(Param::Real).collect())
}

pub(super) fn seed_values(v: &Value, key: &str) -> Result<Vec<Param>> {
    match v {
        Value::Integer(_) => {
            let n = count(v, key)? as i64;
            Ok((1..=n).map(Param::Int).collect())
        }
        Value::Table(t) => {
            let first = match t.get("first") {
                Some(Value::Integer(i)) => *i,
                None => 1,
                Some(o) => {
                    return Err(Error::invalid(format!(
                        "{key}.first: {} is not an integer",
                        show(o)
                    )))
                }
            };
            let n = t
                .get("count")
                .ok_or_else(|| Error::invalid(format!("{key}: seeds need a count")))?;
            let n = count(n, &format!("{key}.count"))? as i64;
            Ok((first..first + n).map(Param::Int).collect())
        }
        Value::Array(_) => factor_values(v, key),
        other => Err(Error::invalid(format!(
            "{key}: {} is not a number of seeds, {{first, count}} or a list",
            show(other)
        ))),
    }
}

pub(super) fn dist(v: &Value, key: &str) -> Result<Dist> {
    let Value::Table(t) = v else {
        return Err(Error::invalid(format!(
            "{key}: a distribution is a table, e.g. {{ dist = \"uniform\", low = 0, high = 1 }}"
        )));
    };
    let get = |k: &str| -> Result<f64> {
        let x = t
            .get(k)
            .ok_or_else(|| Error::invalid(format!("{key}: this distribution needs {k}")))?;
        finite(x, &format!("{key}.{k}"))
    };
    let kind = t.get("dist").and_then(|d| d.as_str()).unwrap_or("");
    let d = match kind {
        "uniform" => {
            let (low, high) = (get("low")?, get("high")?);
            if low >= high {
                return Err(Error::invalid(format!(
                    "{key}: uniform needs low < high (got {low}, {high})"
                )));
            }
            Dist::Uniform { low, high }
        }
        "normal" => {
            let (mean, std) = (get("mean")?, get("std")?);
            if std < 0.0 {
                return Err(Error::invalid(format!("{key}: std {std} is negative")));
            }
            Dist::Normal { mean, std }
        }
        "lognormal" => {
            let (mu, sigma) = (get("mu")?, get("sigma")?);
            if sigma < 0.0 {
                return Err(Error::invalid(format!("{key}: sigma {sigma} is negative")));
            }
            Dist::LogNormal { mu, sigma }
        }
        "choice" => match t.get("values") {
            Some(Value::Array(a)) if !a.is_empty() => Dist::Choice(
                a.iter()
                    .enumerate()
                    .map(|(i, x)| Param::from_toml(x, &format!("{key}.values[{i}]")))
                    .collect::<Result<_>>()?,
            ),
            _ => {
                return Err(Error::invalid(format!(
                    "{key}: choice needs a non-empty list of values"
                )))
            }
        },
        _ => {
            return Err(Error::invalid(format!(
                "{key}: dist must be uniform, normal, lognormal or choice"
            )))
        }
    };
    Ok(d)
}

pub(super) fn table<'a>(v: &'a Value, key: &str) -> Result<&'a Table> {
    v.as_table()
        .ok_or_else(|| Error::invalid(format!("{key}: must be a table")))
}
