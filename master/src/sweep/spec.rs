//! The study spec: a TOML file (read with the `toml` crate) naming the system, the fixed
//! values, the factors, the metrics and the run settings. Every mistake is one message that
//! names the key.
//!
//! ```toml
//! name = "damping"                  # the output directory's default name
//! system = "../exp2_vibration.ssp"  # relative to this file (the command line may name it)
//! keep_csv = false                  # each case's full result CSV in cases/
//! record = ["msd.*"]                # what a kept CSV records (default: as `cosim run`)
//!
//! [run]                             # as `cosim run`'s options (default: the system's)
//! stop_time = 5.0
//! step_size = 1e-3
//!
//! [set]                             # fixed values, as --set
//! "msd.m" = 450
//!
//! [grid]                            # one factor per key, all combined (cartesian)
//! "msd.c" = { start = 500, stop = 20000, count = 40, scale = "log" }
//! "msd.k" = "20000:30000:3"         # start:stop:count[:log]
//! "msd.x0" = [0.1, 0.2]
//!
//! [[zip]]                           # factors varied together (equal lengths)
//! "a.x" = [1, 2, 3]
//! "a.y" = [10, 20, 30]
//!
//! [[list]]                          # explicit cases (one row each)
//! "tyre.surface" = "Snow"
//!
//! [montecarlo]                      # n samples, each a pure function of (seed, sample)
//! n = 200
//! seed = 1
//! "car.m" = { dist = "normal", mean = 1200, std = 50 }
//!
//! [seeds]                           # integer seeds 1..=N, {first, count} or a list
//! "road.seed" = 200
//!
//! [metrics]                         # one summary column each
//! peak = { of = "msd.x", stat = "peak", from = 0.0, to = 5.0 }
//! ```
//!
//! Variable names are `instance.variable`; TOML reads an unquoted `msd.c` as a nested table,
//! which is read back as the same name.

use super::metrics::{Direction, Metric, Stat};
use crate::error::{Error, Result};
use std::path::{Path, PathBuf};
use toml::{Table, Value};

/// A value a factor gives a variable, as the spec wrote it.
#[derive(Debug, Clone, PartialEq)]
pub enum Param {
    Real(f64),
    Int(i64),
    Bool(bool),
    Text(String),
}

impl Param {
    /// The text of `--set NAME=TEXT`: Reals in shortest round-trip form, so the variable
    /// gets exactly this number.
    pub fn text(&self) -> String {
        match self {
            Param::Real(v) => crate::values::format_real(*v, &mut ryu::Buffer::new()).to_string(),
            Param::Int(v) => v.to_string(),
            Param::Bool(v) => v.to_string(),
            Param::Text(s) => s.clone(),
        }
    }

    fn from_toml(v: &Value, key: &str) -> Result<Param> {
        Ok(match v {
            Value::Float(f) => Param::Real(*f),
            Value::Integer(i) => Param::Int(*i),
            Value::Boolean(b) => Param::Bool(*b),
            Value::String(s) => Param::Text(s.clone()),
            other => {
                return Err(Error::invalid(format!(
                    "{key}: {} is not a number, Boolean or text",
                    show(other)
                )))
            }
        })
    }
}

/// A Monte Carlo distribution.
#[derive(Debug, Clone, PartialEq)]
pub enum Dist {
    Uniform {
        low: f64,
        high: f64,
    },
    Normal {
        mean: f64,
        std: f64,
    },
    /// The exponential of a normal variable with `mu` and `sigma`.
    LogNormal {
        mu: f64,
        sigma: f64,
    },
    Choice(Vec<Param>),
}

/// A block of factors: its cases are combined with every other block's (cartesian product,
/// the first block varying slowest).
#[derive(Debug, Clone, PartialEq)]
pub enum Block {
    /// Rows of values of `names` (a grid factor, a zip group, a list, seeds).
    Rows {
        names: Vec<String>,
        rows: Vec<Vec<Param>>,
    },
    MonteCarlo {
        n: usize,
        seed: u64,
        vars: Vec<(String, Dist)>,
    },
}

impl Block {
    pub fn names(&self) -> Vec<String> {
        match self {
            Block::Rows { names, .. } => names.clone(),
            Block::MonteCarlo { vars, .. } => vars.iter().map(|(n, _)| n.clone()).collect(),
        }
    }
    pub fn len(&self) -> usize {
        match self {
            Block::Rows { rows, .. } => rows.len(),
            Block::MonteCarlo { n, .. } => *n,
        }
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Run settings, as `cosim run`'s options; None: the system's default.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RunSettings {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub step_size: Option<f64>,
    pub output_interval: Option<f64>,
    pub tolerance: Option<f64>,
    pub algorithm: Option<crate::algorithm::Algorithm>,
    pub max_steps: Option<u64>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Spec {
    pub name: String,
    /// The system, resolved against the spec's directory.
    pub system: Option<PathBuf>,
    pub keep_csv: bool,
    pub record: Vec<String>,
    pub run: RunSettings,
    pub set: Vec<(String, Param)>,
    pub blocks: Vec<Block>,
    pub metrics: Vec<Metric>,
}

const RANGE_KEYS: &[&str] = &["start", "stop", "count", "scale"];
const SEED_KEYS: &[&str] = &["first", "count"];
const DIST_KEYS: &[&str] = &[
    "dist", "low", "high", "mean", "std", "mu", "sigma", "values",
];

/// A value as a message shows it.
fn show(v: &Value) -> String {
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
fn is_leaf(t: &Table, keys: &[&str]) -> bool {
    !t.is_empty() && t.keys().all(|k| keys.contains(&k.as_str()))
}

/// `(name, value)` of a table of variables, nested tables (`msd.c = ...` unquoted) joined
/// with `.`, in document order.
fn variables<'a>(t: &'a Table, prefix: &str, keys: &[&str], out: &mut Vec<(String, &'a Value)>) {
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

fn number(v: &Value, key: &str) -> Result<f64> {
    match v {
        Value::Float(f) => Ok(*f),
        Value::Integer(i) => Ok(*i as f64),
        _ => Err(Error::invalid(format!(
            "{key}: {} is not a number",
            show(v)
        ))),
    }
}

fn finite(v: &Value, key: &str) -> Result<f64> {
    let x = number(v, key)?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Error::invalid(format!("{key}: {x} is not a finite number")))
    }
}

fn count(v: &Value, key: &str) -> Result<usize> {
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
fn range_text(s: &str, key: &str) -> Result<Vec<f64>> {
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
fn factor_values(v: &Value, key: &str) -> Result<Vec<Param>> {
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

fn seed_values(v: &Value, key: &str) -> Result<Vec<Param>> {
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

fn dist(v: &Value, key: &str) -> Result<Dist> {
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

fn table<'a>(v: &'a Value, key: &str) -> Result<&'a Table> {
    v.as_table()
        .ok_or_else(|| Error::invalid(format!("{key}: must be a table")))
}

fn direction(t: &Table, key: &str) -> Result<Direction> {
    Ok(match t.get("direction").and_then(|d| d.as_str()) {
        None | Some("either") => Direction::Either,
        Some("rising") => Direction::Rising,
        Some("falling") => Direction::Falling,
        Some(d) => {
            return Err(Error::invalid(format!(
                "{key}.direction: \"{d}\" is not rising, falling or either"
            )))
        }
    })
}

fn metric(name: &str, v: &Value) -> Result<Metric> {
    let key = format!("metrics.{name}");
    let t = table(v, &key)?;
    for k in t.keys() {
        if ![
            "of",
            "stat",
            "from",
            "to",
            "level",
            "direction",
            "band",
            "tol",
            "target",
            "when",
        ]
        .contains(&k.as_str())
        {
            return Err(Error::invalid(format!("{key}: unknown key \"{k}\"")));
        }
    }
    let of = t
        .get("of")
        .and_then(|o| o.as_str())
        .ok_or_else(|| Error::invalid(format!("{key}: needs of = \"instance.variable\"")))?;
    let opt = |k: &str| -> Result<Option<f64>> {
        t.get(k)
            .map(|x| finite(x, &format!("{key}.{k}")))
            .transpose()
    };
    let stat = match t.get("stat").and_then(|s| s.as_str()).unwrap_or("") {
        "min" => Stat::Min,
        "max" => Stat::Max,
        "peak" => Stat::Peak,
        "mean" => Stat::Mean,
        "rms" => Stat::Rms,
        "final" => Stat::Final,
        "integral" => Stat::Integral,
        "crossing" => Stat::Crossing {
            level: opt("level")?
                .ok_or_else(|| Error::invalid(format!("{key}: crossing needs a level")))?,
            direction: direction(t, &key)?,
        },
        "at_crossing" => Stat::AtCrossing {
            when: t
                .get("when")
                .and_then(|w| w.as_str())
                .ok_or_else(|| {
                    Error::invalid(format!(
                        "{key}: at_crossing needs when = \"instance.variable\" (the column that crosses)"
                    ))
                })?
                .to_string(),
            level: opt("level")?
                .ok_or_else(|| Error::invalid(format!("{key}: at_crossing needs a level")))?,
            direction: direction(t, &key)?,
        },
        "settling" => {
            let band = opt("band")?.unwrap_or(0.02);
            if band <= 0.0 {
                return Err(Error::invalid(format!("{key}.band: must be > 0")));
            }
            Stat::Settling {
                band,
                tol: opt("tol")?,
                target: opt("target")?,
            }
        }
        s => {
            return Err(Error::invalid(format!(
                "{key}.stat: \"{s}\" is not one of min, max, peak, mean, rms, final, crossing, \
                 at_crossing, settling, integral"
            )))
        }
    };
    let (from, to) = (opt("from")?, opt("to")?);
    if let (Some(a), Some(b)) = (from, to) {
        if a > b {
            return Err(Error::invalid(format!(
                "{key}: the window from {a} to {b} is empty"
            )));
        }
    }
    Ok(Metric {
        name: name.to_string(),
        of: of.to_string(),
        stat,
        from,
        to,
    })
}

impl Spec {
    /// Read a spec file; a relative `system` is taken from the file's directory.
    pub fn read(path: &Path) -> Result<Spec> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        let dir = path.parent().unwrap_or(Path::new(""));
        let stem = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "study".into());
        Spec::parse(&text, dir, &stem).map_err(|e| match e {
            Error::Invalid(m) => Error::invalid(format!("{}: {m}", path.display())),
            other => other,
        })
    }

    /// Parse a spec; `dir` resolves a relative system, `default_name` names an unnamed study.
    pub fn parse(text: &str, dir: &Path, default_name: &str) -> Result<Spec> {
        let doc: Table = text
            .parse()
            .map_err(|e: toml::de::Error| toml_error(text, &e))?;
        let mut spec = Spec {
            name: default_name.to_string(),
            system: None,
            keep_csv: false,
            record: Vec::new(),
            run: RunSettings::default(),
            set: Vec::new(),
            blocks: Vec::new(),
            metrics: Vec::new(),
        };
        for (key, v) in &doc {
            match key.as_str() {
                "name" => {
                    spec.name = v
                        .as_str()
                        .filter(|s| !s.is_empty())
                        .ok_or_else(|| Error::invalid("name: must be a non-empty text"))?
                        .to_string()
                }
                "system" => {
                    let s = v
                        .as_str()
                        .ok_or_else(|| Error::invalid("system: must be a path"))?;
                    spec.system = Some(dir.join(s));
                }
                "keep_csv" => {
                    spec.keep_csv = v
                        .as_bool()
                        .ok_or_else(|| Error::invalid("keep_csv: must be true or false"))?
                }
                "record" => {
                    let a = v
                        .as_array()
                        .ok_or_else(|| Error::invalid("record: must be a list of patterns"))?;
                    spec.record = a
                        .iter()
                        .map(|p| {
                            p.as_str()
                                .map(String::from)
                                .ok_or_else(|| Error::invalid("record: must be a list of patterns"))
                        })
                        .collect::<Result<_>>()?;
                }
                "run" => spec.run = run_settings(table(v, key)?)?,
                "set" => {
                    let mut vars = Vec::new();
                    variables(table(v, key)?, "", &[], &mut vars);
                    for (name, x) in vars {
                        let p = Param::from_toml(x, &format!("set.{name}"))?;
                        spec.set.push((name, p));
                    }
                }
                "grid" => {
                    let mut vars = Vec::new();
                    variables(table(v, key)?, "", RANGE_KEYS, &mut vars);
                    for (name, x) in vars {
                        let values = factor_values(x, &format!("grid.{name}"))?;
                        spec.blocks.push(Block::Rows {
                            names: vec![name],
                            rows: values.into_iter().map(|p| vec![p]).collect(),
                        });
                    }
                }
                "seeds" => {
                    let mut vars = Vec::new();
                    variables(table(v, key)?, "", SEED_KEYS, &mut vars);
                    for (name, x) in vars {
                        let values = seed_values(x, &format!("seeds.{name}"))?;
                        spec.blocks.push(Block::Rows {
                            names: vec![name],
                            rows: values.into_iter().map(|p| vec![p]).collect(),
                        });
                    }
                }
                "zip" => {
                    for (g, group) in tables(v, key)?.into_iter().enumerate() {
                        spec.blocks.push(zip_block(group, &format!("zip[{g}]"))?);
                    }
                }
                "list" => spec.blocks.push(list_block(tables(v, key)?)?),
                "montecarlo" => spec.blocks.push(montecarlo(table(v, key)?)?),
                "metrics" => {
                    for (name, m) in table(v, key)? {
                        spec.metrics.push(metric(name, m)?);
                    }
                }
                other => {
                    return Err(Error::invalid(format!(
                        "unknown key \"{other}\" (expected name, system, keep_csv, record, run, \
                         set, grid, zip, list, montecarlo, seeds, metrics)"
                    )))
                }
            }
        }
        // a variable given by two factors would make a case's value depend on their order
        let mut seen = std::collections::HashSet::new();
        for name in spec.blocks.iter().flat_map(Block::names) {
            if !seen.insert(name.clone()) {
                return Err(Error::invalid(format!(
                    "{name} is varied by two factors; give it one"
                )));
            }
        }
        Ok(spec)
    }
}

/// A TOML syntax error on one line: where (line:column) and what.
fn toml_error(text: &str, e: &toml::de::Error) -> Error {
    let msg = e.message().replace('\n', " ");
    match e.span() {
        Some(span) => {
            let before = &text[..span.start.min(text.len())];
            let line = before.matches('\n').count() + 1;
            let column = before.len() - before.rfind('\n').map_or(0, |p| p + 1) + 1;
            Error::invalid(format!(
                "TOML syntax at line {line}, column {column}: {msg}"
            ))
        }
        None => Error::invalid(format!("TOML syntax: {msg}")),
    }
}

fn tables<'a>(v: &'a Value, key: &str) -> Result<Vec<&'a Table>> {
    match v {
        Value::Array(a) => a.iter().map(|x| table(x, key)).collect(),
        Value::Table(t) => Ok(vec![t]),
        _ => Err(Error::invalid(format!("{key}: must be tables ([[{key}]])"))),
    }
}

fn zip_block(t: &Table, key: &str) -> Result<Block> {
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

fn list_block(cases: Vec<&Table>) -> Result<Block> {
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

fn montecarlo(t: &Table) -> Result<Block> {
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

fn run_settings(t: &Table) -> Result<RunSettings> {
    let mut r = RunSettings::default();
    for (k, v) in t {
        let key = format!("run.{k}");
        match k.as_str() {
            "start_time" => r.start_time = Some(finite(v, &key)?),
            "stop_time" => r.stop_time = Some(finite(v, &key)?),
            "step_size" => r.step_size = Some(finite(v, &key)?),
            "output_interval" => r.output_interval = Some(finite(v, &key)?),
            "tolerance" => r.tolerance = Some(finite(v, &key)?),
            "max_steps" => r.max_steps = Some(count(v, &key)? as u64),
            "algorithm" => {
                let s = v.as_str().unwrap_or("");
                r.algorithm = Some(s.parse().map_err(|_| {
                    Error::invalid(format!("{key}: \"{s}\" is not gauss-seidel or jacobi"))
                })?);
            }
            _ => {
                return Err(Error::invalid(format!(
                    "{key}: unknown (expected start_time, stop_time, step_size, \
                     output_interval, tolerance, algorithm, max_steps)"
                )))
            }
        }
    }
    Ok(r)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &str) -> Result<Spec> {
        Spec::parse(s, Path::new("/d"), "s")
    }

    #[test]
    fn ranges_are_linspace_and_geomspace() {
        let s = parse("[grid]\n\"a.x\" = \"0:1:5\"\na.y = { start = 1, stop = 100, count = 3, scale = \"log\" }\n").unwrap();
        let Block::Rows { names, rows } = &s.blocks[0] else {
            panic!()
        };
        assert_eq!(names, &["a.x"]);
        let xs: Vec<Param> = rows.iter().map(|r| r[0].clone()).collect();
        assert_eq!(xs, [0.0, 0.25, 0.5, 0.75, 1.0].map(Param::Real).to_vec());
        // the nested (unquoted) name reads back as a.y
        let Block::Rows { names, rows } = &s.blocks[1] else {
            panic!()
        };
        assert_eq!(names, &["a.y"]);
        let Param::Real(mid) = rows[1][0] else {
            panic!()
        };
        assert!((mid - 10.0).abs() < 1e-12);
        assert_eq!(rows[2][0], Param::Real(100.0));
    }

    #[test]
    fn bad_specs_name_the_key() {
        for (text, want) in [
            ("[grid]\n\"a.x\" = \"0:1:0\"\n", "empty range"),
            (
                "[grid]\n\"a.x\" = { start = 0, stop = 1, count = -3 }\n",
                "negative",
            ),
            ("[grid]\n\"a.x\" = []\n", "empty list"),
            ("[seeds]\n\"r.seed\" = -2\n", "negative"),
            (
                "[montecarlo]\nn = 3\n\"a.x\" = { dist = \"uniform\", low = 1, high = 0 }\n",
                "low < high",
            ),
            (
                "[[zip]]\n\"a.x\" = [1, 2]\n\"a.y\" = [1]\n",
                "equal lengths",
            ),
            (
                "[grid]\n\"a.x\" = [1]\n[seeds]\n\"a.x\" = 2\n",
                "two factors",
            ),
            ("colour = 1\n", "unknown key"),
            (
                "[metrics]\np = { of = \"a.x\", stat = \"median\" }\n",
                "median",
            ),
            ("[grid\n", "TOML syntax"),
        ] {
            let e = parse(text).unwrap_err().to_string();
            assert!(e.contains(want), "{text:?}: {e}");
            assert!(!e.contains('\n'), "{e}");
        }
    }

    #[test]
    fn zip_list_and_seeds() {
        let s = parse(
            "[[zip]]\n\"a.x\" = [1, 2]\n\"a.y\" = \"10:20:2\"\n[[list]]\n\"b.s\" = \"Snow\"\n[[list]]\n\"b.s\" = \"Ice\"\n[seeds]\n\"r.seed\" = { first = 5, count = 2 }\n",
        )
        .unwrap();
        assert_eq!(
            s.blocks[0],
            Block::Rows {
                names: vec!["a.x".into(), "a.y".into()],
                rows: vec![
                    vec![Param::Int(1), Param::Real(10.0)],
                    vec![Param::Int(2), Param::Real(20.0)]
                ]
            }
        );
        assert_eq!(s.blocks[1].len(), 2);
        assert_eq!(
            s.blocks[2],
            Block::Rows {
                names: vec!["r.seed".into()],
                rows: vec![vec![Param::Int(5)], vec![Param::Int(6)]]
            }
        );
    }
}
