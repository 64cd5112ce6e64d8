//! The study spec: a TOML file (read with the `toml` crate) naming the system, the fixed
//! values, the factors, the metrics and the run settings. Every mistake is one message that
//! names the key.
//!
//! ```toml
//! name = "damping"                  # the output directory's default name
//! system = "../exp2_vibration.ssp"  # relative to this file (the command line may name it)
//! keep_csv = false                  # each case's full result CSV in cases/
//! record = ["msd.*"]                # what a kept CSV records (default: as `cosim run`)
//! summary = true                    # the system's summary quantities join the metrics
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

use super::metrics::Metric;
use crate::error::{Error, Result};
use std::path::{Path, PathBuf};
use toml::{Table, Value};

mod blocks;
mod metric;
mod values;

use blocks::{list_block, montecarlo, tables, zip_block};
use metric::metric;
pub use values::range;
use values::*;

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
    /// The system's summary quantities (a TestRun's stopping distance, lap time, ...) join
    /// the metrics (default true).
    pub summary: bool,
    pub record: Vec<String>,
    pub run: RunSettings,
    pub set: Vec<(String, Param)>,
    pub blocks: Vec<Block>,
    pub metrics: Vec<Metric>,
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
            summary: true,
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
                "summary" => {
                    spec.summary = v
                        .as_bool()
                        .ok_or_else(|| Error::invalid("summary: must be true or false"))?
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
                        "unknown key \"{other}\" (expected name, system, keep_csv, summary, record, run, \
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
mod tests;
