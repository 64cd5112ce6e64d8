//! Parameter studies (`cosim sweep`): a [`Spec`] (TOML) names factors and metrics; [`Cases`]
//! maps case `i` to its parameters (a pure function of the spec); a [`Study`] runs a case as
//! `cosim run` with the same `--set` line would, on workers that reuse their instances
//! ([`pool`]); [`runner`] spreads the cases over local workers, [`summary`] writes one row per
//! case (CSV as they finish, then sorted CSV and Parquet), [`emit`] writes cluster job files
//! (Slurm job arrays, Kubernetes Indexed Jobs) that run shards of the study.

pub mod cases;
pub mod emit;
pub mod metrics;
pub mod pool;
pub mod runner;
pub mod spec;
pub mod summary;

pub use cases::Cases;
pub use spec::{Param, Spec};

use crate::algorithm::{self, RunOptions};
use crate::error::{Error, Result};
use crate::observer::{Column, CsvWriter, Observer, Row};
use crate::system::{Endpoint, System};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The run options of a study, defaulted from the system exactly as `cosim run` defaults
/// them (the DefaultExperiment, else the FMUs' smallest step, else 1e-3).
pub fn run_options(sys: &System, r: &spec::RunSettings) -> RunOptions {
    let times = algorithm::Times {
        start: r.start_time,
        stop: r.stop_time,
        step: r.step_size,
        output_interval: r.output_interval,
    };
    RunOptions {
        algorithm: r.algorithm.unwrap_or(algorithm::Algorithm::GaussSeidel),
        tolerance: r.tolerance,
        max_steps: r.max_steps,
        ..RunOptions::for_system(sys, times)
    }
}

/// The summary columns that are not parameters or metrics.
pub const FIXED_COLUMNS: [&str; 4] = ["index", "status", "message", "wall_time"];

/// A study over a system: the spec, its cases, the system with its FMUs loaded (or only
/// described, enough to list and check the cases).
pub struct Study {
    pub spec: Spec,
    pub cases: Cases,
    /// The system as the command line named it.
    pub system_path: PathBuf,
    sys: System,
    pub opts: RunOptions,
    /// What a case records: first the columns of its CSV (as `cosim run` would record),
    /// then the metric columns not among them.
    columns: Vec<Column>,
    csv_columns: usize,
    /// per metric, its column (and the other column it reads)
    metric_columns: Vec<(usize, Option<usize>)>,
    /// The `--record` patterns of the equivalent `cosim run` (empty: the system's default).
    record: Vec<String>,
    /// The system's summary quantities that join the metrics (after the spec's).
    quantities: Vec<crate::observer::Quantity>,
    /// The metric columns of the summary: the spec's metrics, then the quantities.
    pub metric_names: Vec<String>,
    /// Options of the equivalent `cosim run` line beyond the run settings (`--isolate`).
    pub run_args: Vec<String>,
    /// The system's package, unpacked as long as the study runs.
    package: Option<crate::ssp::SspPackage>,
    pools: Vec<Arc<pool::Pooled>>,
}

/// A case's outcome.
#[derive(Debug, Clone, PartialEq)]
pub enum Status {
    Ok,
    Failed(String),
}

#[derive(Debug, Clone)]
pub struct CaseResult {
    pub index: usize,
    pub status: Status,
    /// per metric (empty when the case failed)
    pub metrics: Vec<f64>,
    /// seconds, set-up to last row
    pub wall: f64,
}

/// The index in `columns` of the column `of` (added when not there yet), for metric `metric`.
fn column_index(sys: &System, columns: &mut Vec<Column>, metric: &str, of: &str) -> Result<usize> {
    if let Some(k) = columns.iter().position(|c| c.name == of) {
        return Ok(k);
    }
    let c = column_named(sys, of).ok_or_else(|| {
        Error::invalid(format!(
            "metrics.{metric}: there is no variable {of} in the system"
        ))
    })?;
    if c.ty == crate::fmi::model_description::VarType::String {
        return Err(Error::invalid(format!(
            "metrics.{metric}: {of} is a String variable"
        )));
    }
    columns.push(c);
    Ok(columns.len() - 1)
}

/// Add the column `of` a summary quantity reads (when not there yet).
fn quantity_column(sys: &System, columns: &mut Vec<Column>, what: &str, of: &str) -> Result<()> {
    if columns.iter().any(|c| c.name == of) {
        return Ok(());
    }
    let c = column_named(sys, of).ok_or_else(|| {
        Error::invalid(format!("{what}: there is no variable {of} in the system"))
    })?;
    columns.push(c);
    Ok(())
}

/// The recorded column `name` (`instance.variable`), whatever its causality.
fn column_named(sys: &System, name: &str) -> Option<Column> {
    for (i, d) in sys.instances.iter().enumerate() {
        let Some(var) = name
            .strip_prefix(d.name.as_str())
            .and_then(|r| r.strip_prefix('.'))
        else {
            continue;
        };
        if let Some(v) = sys.md(i).variables.iter().position(|x| x.name == var) {
            let e = Endpoint { inst: i, var: v };
            let sv = sys.variable(e);
            return Some(Column {
                name: name.to_string(),
                inst: i,
                vr: sv.value_reference,
                ty: sv.ty,
                scale: None,
            });
        }
    }
    None
}

impl Study {
    /// Resolve `spec` over the system at `system_path`; `load`: load the FMUs (to run).
    /// Every case's values are checked against the system here (an unknown variable, a value
    /// of the wrong type), before anything runs.
    pub fn open(system_path: &Path, spec: Spec, load: bool) -> Result<Study> {
        Study::open_with(
            system_path,
            spec,
            load,
            &crate::system::Isolation::default(),
        )
    }

    /// [`Study::open`] with FMUs in server processes as `isolation` says (see
    /// [`crate::fmi::isolated`]): a crash or a hang of an isolated FMU fails its case only.
    pub fn open_with(
        system_path: &Path,
        spec: Spec,
        load: bool,
        isolation: &crate::system::Isolation,
    ) -> Result<Study> {
        let pkg = crate::ssp::SspPackage::open(system_path)?;
        let sys = System::from_ssp_with(&pkg, load, isolation)?;
        let mut study = Study::with_system(system_path, spec, sys)?;
        // an isolated FMU's server opens the FMU in the unpacked package at each instantiation
        study.package = Some(pkg);
        Ok(study)
    }

    /// [`Study::open`] over a system already resolved.
    pub fn with_system(system_path: &Path, spec: Spec, mut sys: System) -> Result<Study> {
        let cases = Cases::new(&spec)?;
        // every FMU's instances are reused between cases
        let pools: Vec<Arc<pool::Pooled>> = sys
            .fmus
            .iter()
            .map(|m| Arc::new(pool::Pooled::new(m.clone())))
            .collect();
        sys.fmus = pools
            .iter()
            .map(|p| p.clone() as Arc<dyn crate::fmi::Model>)
            .collect();
        let opts = run_options(&sys, &spec.run);
        algorithm::grid(&opts).map_err(|e| Error::invalid(format!("the study's run: {e}")))?;
        let study_record = spec.record.clone();
        let record = if spec.record.is_empty() {
            sys.results.record.clone()
        } else {
            spec.record.clone()
        };
        let mut columns = crate::observer::columns(&sys, &record, true)?;
        let csv_columns = columns.len();
        let mut metric_columns = Vec::new();
        let mut names: Vec<&str> = FIXED_COLUMNS.to_vec();
        names.extend(cases.names.iter().map(String::as_str));
        for m in &spec.metrics {
            if names.contains(&m.name.as_str()) {
                return Err(Error::invalid(format!(
                    "metrics.{}: the name is taken by another summary column",
                    m.name
                )));
            }
            names.push(&m.name);
            let k = column_index(&sys, &mut columns, &m.name, &m.of)?;
            let w = match m.other_column() {
                Some(w) => Some(column_index(&sys, &mut columns, &m.name, w)?),
                None => None,
            };
            metric_columns.push((k, w));
        }
        // a TestRun's summary quantities, as `cosim run` writes them to <output>.summary.csv
        let quantities = if spec.summary {
            sys.results.summary.clone()
        } else {
            Vec::new()
        };
        for q in &quantities {
            if names.contains(&q.name.as_str()) {
                return Err(Error::invalid(format!(
                    "the system's summary quantity \"{}\" has the name of another summary \
                     column (rename the metric, or set summary = false)",
                    q.name
                )));
            }
            names.push(&q.name);
            for c in q.kind.columns() {
                let what = format!("the system's summary quantity \"{}\"", q.name);
                quantity_column(&sys, &mut columns, &what, c)?;
            }
        }
        let metric_names = names[FIXED_COLUMNS.len() + cases.names.len()..]
            .iter()
            .map(|s| s.to_string())
            .collect();
        let study = Study {
            spec,
            cases,
            system_path: system_path.to_path_buf(),
            sys,
            opts,
            columns,
            csv_columns,
            metric_columns,
            record: study_record,
            quantities,
            metric_names,
            run_args: Vec::new(),
            package: None,
            pools,
        };
        study.check_cases()?;
        Ok(study)
    }

    /// `NAME=TEXT` of every value case `i` gives: the fixed ones, then its parameters.
    pub fn assignments(&self, i: usize) -> Vec<String> {
        let fixed = self
            .spec
            .set
            .iter()
            .map(|(n, p)| format!("{n}={}", p.text()));
        let varied = self
            .cases
            .names
            .iter()
            .zip(self.cases.case(i))
            .map(|(n, p)| format!("{n}={}", p.text()));
        fixed.chain(varied).collect()
    }

    /// The system with case `i`'s values.
    fn system_for(&self, i: usize) -> Result<System> {
        let mut sys = self.sys.clone();
        for a in self.assignments(i) {
            sys.set(&a)?;
        }
        Ok(sys)
    }

    /// Check every case's values against the system (names, types, settability).
    fn check_cases(&self) -> Result<()> {
        let mut sys = self.sys.clone();
        // the fixed values once, then each distinct row of each block once would do; the
        // cases themselves are cheap to check (no FMU is touched)
        for i in 0..self.cases.len().min(100_000) {
            sys.reset();
            for a in self.assignments(i) {
                sys.set(&a).map_err(|e| match e {
                    Error::Invalid(m) => Error::invalid(format!("case {i}: {m}")),
                    o => o,
                })?;
            }
        }
        Ok(())
    }

    /// The `cosim run` command line that computes case `i` alone, writing `output`.
    pub fn run_line(&self, i: usize, output: &Path) -> String {
        let mut b = ryu::Buffer::new();
        let mut real = |v: f64| crate::values::format_real(v, &mut b).to_string();
        let mut args = vec![
            "cosim".to_string(),
            "run".into(),
            self.system_path.display().to_string(),
            "--start-time".into(),
            real(self.opts.start),
            "--stop-time".into(),
            real(self.opts.stop),
            "--step-size".into(),
            real(self.opts.step),
            "--output-interval".into(),
            real(self.opts.output_interval),
        ];
        if let Some(t) = self.opts.tolerance {
            args.extend(["--tolerance".into(), real(t)]);
        }
        if let Some(n) = self.opts.max_steps {
            args.extend(["--max-steps".into(), n.to_string()]);
        }
        if self.opts.algorithm != algorithm::Algorithm::GaussSeidel {
            args.extend(["--algorithm".into(), self.opts.algorithm.to_string()]);
        }
        for p in &self.record {
            args.extend(["--record".into(), p.clone()]);
        }
        args.extend(self.run_args.iter().cloned());
        for a in self.assignments(i) {
            args.extend(["--set".into(), a]);
        }
        args.extend(["--output".into(), output.display().to_string()]);
        args.iter()
            .map(|a| shell_quote(a))
            .collect::<Vec<_>>()
            .join(" ")
    }

    /// The file name of case `i`'s CSV: `case-<i>.csv`, zero-padded to the study's size.
    pub fn case_file(&self, i: usize) -> String {
        let width = (self.cases.len() - 1).max(1).to_string().len();
        format!("case-{i:0width$}.csv")
    }

    /// Run case `i` (writing its CSV to `csv` when given). A failure of the case is its
    /// [`Status::Failed`]; an `Err` is an interruption (a signal), which ends the study.
    pub fn run_case(&self, i: usize, csv: Option<&Path>) -> Result<CaseResult> {
        let started = std::time::Instant::now();
        let outcome = self.try_case(i, csv);
        let wall = started.elapsed().as_secs_f64();
        match outcome {
            Ok(metrics) => Ok(CaseResult {
                index: i,
                status: Status::Ok,
                metrics,
                wall,
            }),
            Err(e @ Error::Interrupted { .. }) => Err(e),
            Err(e) => Ok(CaseResult {
                index: i,
                status: Status::Failed(e.to_string().replace('\n', " ")),
                metrics: Vec::new(),
                wall,
            }),
        }
    }

    fn try_case(&self, i: usize, csv: Option<&Path>) -> Result<Vec<f64>> {
        let sys = self.system_for(i)?;
        let mut keep = Keep::new(self.columns.len(), &self.metric_columns);
        let mut writer = match csv {
            Some(p) => Some(CsvWriter::create(p, &self.columns[..self.csv_columns])?),
            None => None,
        };
        let mut prefix = writer.as_mut().map(|w| Prefix {
            inner: w,
            n: self.csv_columns,
        });
        let mut quantities = crate::observer::QuantitiesObserver::new(&self.quantities);
        let mut observers: Vec<&mut dyn Observer> = vec![&mut keep];
        if let Some(p) = prefix.as_mut() {
            observers.push(p);
        }
        if !self.quantities.is_empty() {
            observers.push(&mut quantities);
        }
        algorithm::run(&sys, &self.opts, &self.columns, &mut observers, None)?;
        let metrics = self
            .spec
            .metrics
            .iter()
            .zip(&self.metric_columns)
            .map(|(m, &(k, w))| {
                let w = w.map(|w| keep.values[w].as_slice());
                m.compute(&keep.time, &keep.values[k], w)
            });
        let quantities = quantities.values();
        Ok(metrics.chain(quantities.iter().map(|q| q.value)).collect())
    }

    /// (instances made, instances reused) by the pooled FMUs so far.
    pub fn instance_counts(&self) -> (usize, usize) {
        self.pools.iter().fold((0, 0), |(a, b), p| {
            let (x, y) = p.counts();
            (a + x, b + y)
        })
    }
}

/// Quote `s` for a POSIX shell when it needs it.
pub fn shell_quote(s: &str) -> String {
    let plain = !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_./=:+,@%".contains(c));
    if plain {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', "'\\''"))
    }
}

/// Keeps the time and the columns the metrics read (the others stay empty).
struct Keep {
    cols: Vec<usize>,
    time: Vec<f64>,
    values: Vec<Vec<f64>>,
}

impl Keep {
    fn new(columns: usize, metrics: &[(usize, Option<usize>)]) -> Keep {
        let mut cols: Vec<usize> = metrics
            .iter()
            .flat_map(|&(k, w)| std::iter::once(k).chain(w))
            .collect();
        cols.sort_unstable();
        cols.dedup();
        Keep {
            cols,
            time: Vec::new(),
            values: vec![Vec::new(); columns],
        }
    }
}

impl Observer for Keep {
    fn observe(&mut self, row: &Row<'_>) -> Result<()> {
        self.time.push(row.time);
        for &c in &self.cols {
            self.values[c].push(row.numbers[c]);
        }
        Ok(())
    }
}

/// Hands the first `n` columns of each row to `inner` (the case CSV records what `cosim run`
/// would; the metric columns after them are the study's).
struct Prefix<'a> {
    inner: &'a mut CsvWriter,
    n: usize,
}

impl Observer for Prefix<'_> {
    fn start(&mut self, columns: &[Column]) -> Result<()> {
        self.inner.start(&columns[..self.n])
    }
    fn observe(&mut self, row: &Row<'_>) -> Result<()> {
        self.inner.observe(&Row {
            time: row.time,
            numbers: &row.numbers[..self.n],
            texts: &row.texts[..self.n],
        })
    }
    fn finish(&mut self) -> Result<()> {
        self.inner.finish()
    }
}
