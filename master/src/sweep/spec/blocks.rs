//! The blocks of cases a spec names besides the grid: `[[zip]]` groups, the `[[list]]` and
//! the `[montecarlo]` samples.

use super::values::*;
use super::{Block, Param};
use crate::error::{Error, Result};
use toml::{Table, Value};

pub(super) fn tables<'a>(v: &'a Value, key: &str) -> Result<Vec<&'a Table>> {
    match v {
        Value::Array(a) => a.iter().map(|x| table(x, key)).collect(),
        Value::Table(t) => Ok(vec![t]),
        _ => Err(Error::invalid(format!("{key}: must be tables ([[{key}]])"))),
    }
}

pub(super) fn zip_block(t: &Table, key: &str) -> Result<Block> {
    let mut vars = Vec::new();
    variables(t, "", RANGE_KEYS, &mut vars);
    if vars.is_empty() {
        return Err(Error::invalid(format!("{key}: names no variables")));
    }
    let mut columns = Vec::new();
    let mut names = Vec::new();
    for (name, x) in vars {
        let values = factor_values(x, &format!("{key}.{name}"))?;
        if let Some(first) = columns.first().map(|c: &Vec<Param>| c.len()) {
            if values.len() != first {
                return Err(Error::invalid(format!(
                    "{key}.{name}: {} values, but {} has {first} (zipped factors need equal \
                     lengths)",
                    values.len(),
                    names[0]
                )));
            }
        }
        names.push(name);
        columns.push(values);
    }
    let rows = (0..columns[0].len())
        .map(|r| columns.iter().map(|c| c[r].clone()).collect())
        .collect();
    Ok(Block::Rows { names, rows })
}

pub(super) fn list_block(cases: Vec<&Table>) -> Result<Block> {
    let mut names: Vec<String> = Vec::new();
    let mut rows = Vec::new();
    for (i, t) in cases.into_iter().enumerate() {
        let mut vars = Vec::new();
        variables(t, "", &[], &mut vars);
        let these: Vec<String> = vars.iter().map(|(n, _)| n.clone()).collect();
        if i == 0 {
            if these.is_empty() {
                return Err(Error::invalid("list[0]: names no variables"));
            }
            names = these.clone();
        } else {
            let mut a = these.clone();
            let mut b = names.clone();
            a.sort();
            b.sort();
            if a != b {
                return Err(Error::invalid(format!(
                    "list[{i}]: names {} but list[0] names {} (every case of a list gives the \
                     same variables)",
                    these.join(", "),
                    names.join(", ")
                )));
            }
        }
        let mut row = Vec::new();
        for n in &names {
            let (_, x) = vars.iter().find(|(m, _)| m == n).expect("checked above");
            row.push(Param::from_toml(x, &format!("list[{i}].{n}"))?);
        }
        rows.push(row);
    }
    if rows.is_empty() {
        return Err(Error::invalid("list: has no cases"));
    }
    Ok(Block::Rows { names, rows })
}

pub(super) fn montecarlo(t: &Table) -> Result<Block> {
    let n = t
        .get("n")
        .ok_or_else(|| Error::invalid("montecarlo: needs n, the number of samples"))?;
    let n = count(n, "montecarlo.n")?;
    let seed = match t.get("seed") {
        None => 0,
        Some(Value::Integer(s)) if *s >= 0 => *s as u64,
        Some(o) => {
            return Err(Error::invalid(format!(
                "montecarlo.seed: {} is not a whole number >= 0",
                show(o)
            )))
        }
    };
    let mut rest = t.clone();
    rest.remove("n");
    rest.remove("seed");
    let mut vars = Vec::new();
    variables(&rest, "", DIST_KEYS, &mut vars);
    if vars.is_empty() {
        return Err(Error::invalid("montecarlo: names no variables"));
    }
    let vars = vars
        .into_iter()
        .map(|(name, v)| {
            let d = dist(v, &format!("montecarlo.{name}"))?;
            Ok((name, d))
        })
        .collect::<Result<_>>()?;
    Ok(Block::MonteCarlo { n, seed, vars })
}
