//! The command line: `cosim run`, `cosim simulate`, `cosim sweep`, `cosim info`, `cosim plot`.

use crate::info;
use crate::progress::ProgressBar;
use clap::{Args, Parser, Subcommand, ValueEnum};
use cosim::algorithm::{self, RunOptions, RunSummary};
use cosim::fmi::Fmu;
use cosim::manipulator::{InputTable, Manipulator};
use cosim::observer::{CsvWriter, Observer, QuantitiesObserver, QuantityValue};
use cosim::ssp::SspPackage;
use cosim::system::System;
use cosim::values::{parse_value, split_assignment};
use cosim::{Error, Result};
use std::path::{Path, PathBuf};

/// `--algorithm`: the library's [`algorithm::Algorithm`], spelled the same.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Algorithm {
    GaussSeidel,
    Jacobi,
}

impl From<Algorithm> for algorithm::Algorithm {
    fn from(a: Algorithm) -> Self {
        match a {
            Algorithm::GaussSeidel => algorithm::Algorithm::GaussSeidel,
            Algorithm::Jacobi => algorithm::Algorithm::Jacobi,
        }
    }
}

#[derive(Parser, Debug)]
#[command(
    name = "cosim",
    version,
    about = "Run FMI 2.0 Co-Simulation FMUs and SSP 1.0 systems of them",
    long_about = "Run FMI 2.0 Co-Simulation FMUs and SSP 1.0 systems of them.\n\n\
Results are CSV: `time`, then one column per recorded variable (`instance.variable` for a \
system, `variable` for a single FMU), every number in full precision."
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Args, Debug, Clone)]
pub struct TimeArgs {
    /// Start time in s [default: the DefaultExperiment's, else 0]
    #[arg(long, allow_negative_numbers = true)]
    pub start_time: Option<f64>,
    /// Stop time in s [default: the DefaultExperiment's, else 1]
    #[arg(long, allow_negative_numbers = true)]
    pub stop_time: Option<f64>,
    /// Communication step size in s [default: the smallest DefaultExperiment stepSize of the
    /// FMUs, else 1e-3]
    #[arg(long, allow_negative_numbers = true)]
    pub step_size: Option<f64>,
    /// Time between result rows in s, a multiple of the step size [default: the system's
    /// results annotation's, else the step size]
    #[arg(long, allow_negative_numbers = true)]
    pub output_interval: Option<f64>,
    /// Relative tolerance passed to the FMUs' fmi2SetupExperiment [default: none, each FMU
    /// uses its own]
    #[arg(long, allow_negative_numbers = true)]
    pub tolerance: Option<f64>,
    /// The most steps the run may take; more are refused up front [default: 100000000]
    #[arg(long, value_name = "N")]
    pub max_steps: Option<u64>,
    /// No progress bar
    #[arg(long, short)]
    pub quiet: bool,
}

/// How a Model Exchange FMU is run (`fmi::me`).
#[derive(Args, Debug, Clone)]
pub struct MeArgs {
    /// The FMI interface: cs or me [default: Co-Simulation when the FMU offers it, else Model
    /// Exchange]
    #[arg(long, value_name = "cs|me")]
    pub interface: Option<cosim::fmi::Interface>,
    /// The solver of a Model Exchange FMU: bdf (variable-order BDF, for stiff systems, as
    /// fmpy's default CVODE), rk45 (explicit adaptive Tsitouras 5(4)) or euler (forward
    /// Euler with the step size); --tolerance is its relative tolerance [default: bdf]
    #[arg(long, value_name = "bdf|rk45|euler")]
    pub solver: Option<cosim::fmi::Solver>,
    /// Rows just before and just after each event of a Model Exchange FMU too, as fmpy's
    /// record_events (between the communication-point rows, at the event times)
    #[arg(long)]
    pub event_rows: bool,
}

/// How algebraic loops are iterated (`algorithm::LoopLimits`).
#[derive(Args, Debug, Clone)]
pub struct LoopArgs {
    /// Relative tolerance of algebraic-loop iteration: a loop is solved when no input
    /// changes by more than TOL x |value| + TOL/100 [default: 1e-10]
    #[arg(long, value_name = "TOL", allow_negative_numbers = true)]
    pub loop_tolerance: Option<f64>,
    /// The most iterations per algebraic loop and communication point [default: 100]
    #[arg(long, value_name = "N")]
    pub loop_max_iterations: Option<usize>,
}

/// Isolation: FMUs in processes of their own (`fmi::isolated`).
#[derive(Args, Debug, Clone)]
pub struct IsolateArgs {
    /// Run every FMU in a process of its own, so that its crash or hang ends the run with an
    /// error naming the call (components annotated org.vdcosim.isolate always are)
    #[arg(long)]
    pub isolate: bool,
    /// Fail a call of an isolated FMU that has not returned after this many seconds (and
    /// kill its process) [default: no limit]
    #[arg(long, value_name = "SECONDS")]
    pub call_timeout: Option<f64>,
}

/// The hidden subcommand that serves an isolated FMU: `cosim __fmu-server SIZE RATIO`, the
/// archive limits of the parent (see [`server_limits`]).
pub const SERVER_COMMAND: &str = "__fmu-server";

/// The archive limits a server was started with (its arguments after the subcommand).
pub fn server_limits(args: &[std::ffi::OsString]) -> Option<cosim::archive::Limits> {
    let [size, ratio] = args else { return None };
    Some(cosim::archive::Limits {
        max_unpacked_size: size.to_str()?.parse().ok()?,
        max_compression_ratio: ratio.to_str()?.parse().ok()?,
    })
}

impl IsolateArgs {
    /// The isolation asked for; the servers unpack their FMU under the same archive `limits`.
    pub(crate) fn isolation(&self, limits: &LimitArgs) -> Result<cosim::system::Isolation> {
        let call_timeout = match self.call_timeout {
            None => None,
            Some(s) if s.is_finite() && s > 0.0 => Some(std::time::Duration::from_secs_f64(s)),
            Some(s) => {
                return Err(Error::invalid(format!(
                    "--call-timeout {s}: must be a finite number of seconds > 0"
                )))
            }
        };
        let program = std::env::current_exe()
            .map_err(|e| Error::invalid(format!("cannot find the cosim executable: {e}")))?;
        Ok(cosim::system::Isolation {
            server: Some(cosim::fmi::IsolateOptions {
                program,
                args: vec![
                    SERVER_COMMAND.into(),
                    limits.max_unpacked_size.to_string().into(),
                    limits.max_compression_ratio.to_string().into(),
                ],
                call_timeout,
            }),
            all: self.isolate,
        })
    }
}

/// Limits against zip bombs, for every archive opened (.ssp, .fmu).
#[derive(Args, Debug, Clone)]
pub struct LimitArgs {
    /// Most bytes one archive (.ssp, .fmu) may unpack to, in all; suffixes K, M, G, T
    /// (binary)
    #[arg(long, value_name = "SIZE", default_value = "1G", value_parser = cosim::archive::parse_size)]
    pub max_unpacked_size: u64,
    /// Largest unpacked/compressed size ratio of an archive entry above 1 MiB unpacked
    #[arg(long, value_name = "N", default_value_t = 200.0, value_parser = ratio)]
    pub max_compression_ratio: f64,
}

fn ratio(text: &str) -> std::result::Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(r) if r.is_finite() && r >= 1.0 => Ok(r),
        _ => Err(format!(
            "\"{text}\" is not a ratio (a number of at least 1)"
        )),
    }
}

impl LimitArgs {
    /// Make these the limits of every archive opened from now on.
    pub(crate) fn apply(&self) {
        cosim::archive::set_limits(cosim::archive::Limits {
            max_unpacked_size: self.max_unpacked_size,
            max_compression_ratio: self.max_compression_ratio,
        });
    }
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Run a system: a .ssp archive, a .ssd file, an OSP OspSystemStructure.xml or a directory
    /// with SystemStructure.ssd (or OspSystemStructure.xml)
    Run {
        /// The system: a .ssp archive, a .ssd file, an OspSystemStructure.xml or a directory
        /// holding one of them
        system: PathBuf,
        /// Run this variant of an .ssp archive or directory instead of SystemStructure.ssd:
        /// a file name (with or without .ssd) or the system name inside (`cosim info` lists
        /// them)
        #[arg(long, value_name = "NAME")]
        variant: Option<String>,
        #[command(flatten)]
        time: TimeArgs,
        /// Result file [default: <system name>.csv in the current directory]
        #[arg(long, short)]
        output: Option<PathBuf>,
        /// Record the variables matching this glob on `instance.variable` (repeatable)
        /// [default: what the system's results annotation names, else every output]
        #[arg(long, value_name = "PATTERN")]
        record: Vec<String>,
        /// Record every output of every instance (whatever the system's results annotation
        /// names)
        #[arg(long, conflicts_with = "record")]
        every_output: bool,
        /// Give a start value / parameter, e.g. --set car.ms=250 (repeatable)
        #[arg(long, value_name = "INSTANCE.VAR=VALUE")]
        set: Vec<String>,
        /// Co-simulation algorithm
        #[arg(long, value_enum, default_value_t = Algorithm::GaussSeidel)]
        algorithm: Algorithm,
        #[command(flatten)]
        loops: LoopArgs,
        #[command(flatten)]
        isolate: IsolateArgs,
        #[command(flatten)]
        limits: LimitArgs,
    },
    /// Simulate a single FMU (like fmusim or fmpy simulate)
    Simulate {
        /// The FMU (FMI 2.0 Co-Simulation or Model Exchange, linux64 binary)
        fmu: PathBuf,
        #[command(flatten)]
        time: TimeArgs,
        /// Start value of a variable, e.g. --start-value c=6909 (repeatable)
        #[arg(long, value_name = "NAME=VALUE")]
        start_value: Vec<String>,
        /// Input signals: CSV with `time` and input names; continuous inputs interpolated
        /// linearly, discrete ones held
        #[arg(long)]
        input_file: Option<PathBuf>,
        /// Result file [default: <model name>.csv in the current directory]
        #[arg(long)]
        output_file: Option<PathBuf>,
        /// Record the variables matching this glob (repeatable) [default: every output]
        #[arg(long, value_name = "PATTERN")]
        record: Vec<String>,
        #[command(flatten)]
        me: MeArgs,
        #[command(flatten)]
        isolate: IsolateArgs,
        #[command(flatten)]
        limits: LimitArgs,
    },
    /// Plot a result CSV as PNG or SVG: --y columns in one panel, --panel patterns stacked,
    /// else one panel per column; against time or --x
    Plot {
        /// A result CSV (`time`, then columns)
        csv: PathBuf,
        /// The image, .png or .svg [default: the CSV's name with .png]
        #[arg(long, short)]
        output: Option<PathBuf>,
        /// The column on the x axis [default: time]
        #[arg(long, value_name = "COLUMN")]
        x: Option<String>,
        /// Columns (globs) drawn together in one panel (repeatable)
        #[arg(long, value_name = "PATTERN")]
        y: Vec<String>,
        /// Columns (glob) drawn in a panel of their own, stacked (repeatable)
        #[arg(long, value_name = "PATTERN")]
        panel: Vec<String>,
        /// A title above the panels
        #[arg(long)]
        title: Option<String>,
        /// Take the axis units from this FMU or system (the one that produced the CSV)
        #[arg(long, value_name = "FMU|SYSTEM")]
        units_from: Option<PathBuf>,
        /// A study summary (`cosim sweep`): one series per value of this column
        #[arg(long, value_name = "COLUMN")]
        group: Option<String>,
        /// A study summary: draw the Pareto front of --x and --y (both smaller is better)
        #[arg(long)]
        pareto: bool,
        /// A study summary: a histogram of this column
        #[arg(long, value_name = "COLUMN", conflicts_with_all = ["x", "y", "pareto", "group"])]
        hist: Option<String>,
        /// The histogram's number of bins
        #[arg(long, default_value_t = 20, value_parser = clap::value_parser!(u32).range(1..=10000))]
        bins: u32,
        /// A TestRun's top view (PNG or SVG, -o; default <csv>.track.png): route, patches, the
        /// driven path (Car.x, Car.y) coloured by --color, a marker every --markers seconds
        #[arg(long, conflicts_with_all = ["x", "y", "panel", "group", "pareto", "hist"])]
        track: bool,
        /// A TestRun's animation: the car moving along the track with its tyre forces (a GIF)
        #[arg(long, value_name = "GIF", conflicts_with_all = ["x", "y", "panel", "group", "pareto", "hist", "track", "output"])]
        animate: Option<PathBuf>,
        /// The system that produced the CSV (--track, --animate: the route and the friction
        /// patches)
        #[arg(long, value_name = "SYSTEM")]
        system: Option<PathBuf>,
        /// --track, --animate: the column that colours the path [default: Car.v]
        #[arg(long, value_name = "COLUMN")]
        color: Option<String>,
        /// --track: a marker every this many seconds (0: none)
        #[arg(long, value_name = "SECONDS", default_value_t = 5.0)]
        markers: f64,
        /// --animate: frames per second
        #[arg(long, default_value_t = 10, value_parser = clap::value_parser!(u32).range(1..=100))]
        fps: u32,
        /// --animate: length of the GIF in seconds; the run plays over it [default: the
        /// simulated time, at most 20 s]
        #[arg(long, value_name = "SECONDS")]
        duration: Option<f64>,
        /// --animate: width of the view around the car, m
        #[arg(long, value_name = "METRES", default_value_t = 40.0)]
        view: f64,
    },
    /// Run a parameter study: a system over grids, lists and Monte Carlo samples (a TOML
    /// spec), on every core or as shards of a cluster job; one summary row per case
    Sweep(crate::sweep::SweepArgs),
    /// Describe an FMU or a system: variables, capabilities, instances, connections
    Info {
        /// An .fmu, or a system (.ssp, .ssd, OspSystemStructure.xml, directory)
        path: PathBuf,
        /// Describe this variant of an .ssp archive or directory (see `cosim run --variant`)
        #[arg(long, value_name = "NAME")]
        variant: Option<String>,
        #[command(flatten)]
        limits: LimitArgs,
    },
}

fn options(sys: &System, t: &TimeArgs, algorithm: Algorithm) -> (RunOptions, bool) {
    let times = algorithm::Times {
        start: t.start_time,
        stop: t.stop_time,
        step: t.step_size,
        output_interval: t.output_interval,
    };
    let opts = RunOptions {
        algorithm: algorithm.into(),
        tolerance: t.tolerance,
        max_steps: t.max_steps,
        ..RunOptions::for_system(sys, times)
    };
    (opts, !t.quiet)
}

fn default_output(name: &str) -> PathBuf {
    let safe: String = name
        .chars()
        .map(|c| {
            if c.is_alphanumeric() || "-_.".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect();
    PathBuf::from(format!("{safe}.csv"))
}

fn report(path: &Path, columns: usize, start: f64, summary: &RunSummary) -> String {
    let mut s = format!(
        "wrote {}: {} rows x {} columns, t = {}",
        path.display(),
        summary.rows,
        columns + 1,
        summary.end_time
    );
    if let Some((inst, at)) = &summary.terminated_by {
        s.push_str(&format!(" (ended early by {inst} at t = {at})"));
    }
    // the real-time factor, as CarMaker shows it: simulated time per second of stepping
    let wall = summary.stepping.as_secs_f64();
    let simulated = summary.end_time - start;
    if wall > 0.0 && simulated > 0.0 {
        let took = if wall < 10.0 {
            format!("{:.1} ms", wall * 1e3)
        } else {
            format!("{wall:.1} s")
        };
        s.push_str(&format!(
            "; stepping took {took}, {:.0}x real time",
            simulated / wall
        ));
    }
    s
}

/// May `output` be written? Its directory must exist (cosim creates none), and it must not
/// be one of the `inputs` (the same file after canonicalization, or a hard link to it).
pub fn check_output(output: &Path, inputs: &[PathBuf]) -> Result<()> {
    let dir = match output.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    if !dir.is_dir() {
        let why = if dir.exists() {
            "is not a directory"
        } else {
            "does not exist (cosim creates no directories: make it first)"
        };
        return Err(Error::invalid(format!(
            "cannot write {}: {} {why}",
            output.display(),
            dir.display()
        )));
    }
    let canonical = output
        .canonicalize()
        .ok()
        .or_else(|| Some(dir.canonicalize().ok()?.join(output.file_name()?)));
    let meta = std::fs::metadata(output).ok();
    for input in inputs {
        let same_path = canonical.is_some() && input.canonicalize().ok() == canonical;
        #[cfg(unix)]
        let same_file = {
            use std::os::unix::fs::MetadataExt;
            match (&meta, std::fs::metadata(input)) {
                (Some(o), Ok(i)) => o.is_file() && o.dev() == i.dev() && o.ino() == i.ino(),
                _ => false,
            }
        };
        #[cfg(not(unix))]
        let same_file = false;
        if same_path || same_file {
            return Err(Error::invalid(format!(
                "{} is an input of this run ({}); refusing to overwrite it",
                output.display(),
                input.display()
            )));
        }
    }
    Ok(())
}

fn execute(
    sys: &System,
    (opts, progress): &(RunOptions, bool),
    output: &Path,
    inputs: &[PathBuf],
    record: &[String],
    qualified: bool,
    manipulator: Option<&mut dyn Manipulator>,
) -> Result<String> {
    // everything that can be checked before a file is written
    check_output(output, inputs)?;
    algorithm::grid(opts)?;
    algorithm::check(sys, opts)?;
    let columns = cosim::observer::columns(sys, record, qualified)?;
    let mut quantities = QuantitiesObserver::new(&sys.results.summary);
    let mut csv = CsvWriter::create(output, &columns)?;
    csv.report_on_crash();
    let mut bar = ProgressBar::new();
    let mut observers: Vec<&mut dyn Observer> = vec![&mut csv];
    if !sys.results.summary.is_empty() {
        observers.push(&mut quantities);
    }
    if *progress {
        observers.push(&mut bar);
    }
    let summary =
        algorithm::run(sys, opts, &columns, &mut observers, manipulator).map_err(|e| match e {
            Error::Fmu(m) => Error::Fmu(format!(
                "{m}; results up to the failure are in {}",
                output.display()
            )),
            Error::Interrupted { code, message } => Error::Interrupted {
                code,
                message: format!(
                    "{}; results up to it are in {}",
                    message.replacen(
                        "interrupted",
                        &format!("interrupted by {}", crate::guard::signal_name(code)),
                        1
                    ),
                    output.display()
                ),
            },
            other => other,
        })?;
    let mut text = report(csv.path(), columns.len(), opts.start, &summary);
    if !sys.results.summary.is_empty() {
        text.push_str(&summary_quantities(output, &quantities.values())?);
    }
    Ok(text)
}

/// Writes `<output>.summary.csv` and returns the quantities as printed lines.
fn summary_quantities(output: &Path, values: &[QuantityValue]) -> Result<String> {
    let path = output.with_extension("summary.csv");
    std::fs::write(&path, cosim::observer::quantities::summary_csv(values))
        .map_err(|e| Error::io(&path, e))?;
    let width = values.iter().map(|v| v.name.len()).max().unwrap_or(0);
    let mut s = format!("\nsummary ({}):", path.display());
    for v in values {
        s.push_str(&format!("\n  {:width$}  ", v.name));
        if v.value.is_nan() {
            s.push_str(&format!("-  ({})", v.note));
        } else {
            s.push_str(&format!("{:.4} {}", v.value, v.unit));
        }
    }
    Ok(s)
}

/// Open an SSP system; `load`: load the FMUs' binaries too (not needed to describe it).
fn load_system(path: &Path, load: bool) -> Result<System> {
    let pkg = SspPackage::open(path)?;
    System::from_ssp(&pkg, load)
}

/// Column name -> unit of the variables of an FMU (`variable`) or a system
/// (`instance.variable`).
fn units_of(path: &Path) -> Result<std::collections::HashMap<String, String>> {
    let mut units = std::collections::HashMap::new();
    if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("fmu"))
    {
        for v in Fmu::read_model_description(path)?.variables {
            if let Some(u) = v.unit {
                units.insert(v.name, u);
            }
        }
    } else {
        let sys = load_system(path, false)?;
        for (i, d) in sys.instances.iter().enumerate() {
            for v in &sys.md(i).variables {
                if let Some(u) = &v.unit {
                    units.insert(format!("{}.{}", d.name, v.name), u.clone());
                }
            }
        }
    }
    Ok(units)
}

/// Run one command; the returned text goes to stdout.
pub fn run(cli: Cli) -> Result<String> {
    match cli.command {
        Command::Run {
            system,
            variant,
            time,
            output,
            record,
            every_output,
            set,
            algorithm,
            loops,
            isolate,
            limits,
        } => {
            crate::guard::install();
            limits.apply();
            let pkg = SspPackage::open_variant(&system, variant.as_deref())?;
            let mut sys = System::from_ssp_with(&pkg, true, &isolate.isolation(&limits)?)?;
            let mut inputs = pkg.input_files();
            inputs.push(system.clone());
            for s in &set {
                sys.set(s)?;
            }
            let mut opts = options(&sys, &time, algorithm);
            opts.0.loop_tolerance = loops.loop_tolerance;
            opts.0.loop_max_iterations = loops.loop_max_iterations;
            let output = output.unwrap_or_else(|| default_output(&sys.name));
            // the system's own choice unless the command line makes one (no patterns: every
            // output)
            // the system's own choice (with the columns its summary quantities read) unless
            // the command line makes one
            let record = if record.is_empty() && !every_output {
                sys.results.record.clone()
            } else {
                record
            };
            execute(&sys, &opts, &output, &inputs, &record, true, None)
        }
        Command::Simulate {
            fmu,
            time,
            start_value,
            input_file,
            output_file,
            record,
            me,
            isolate,
            limits,
        } => {
            crate::guard::install();
            limits.apply();
            let isolation = isolate.isolation(&limits)?;
            let server = isolation.server.as_ref().filter(|_| isolation.all);
            let label = fmu.display().to_string();
            let me_options = cosim::fmi::MeOptions {
                solver: me.solver.unwrap_or_default(),
                event_rows: me.event_rows,
            };
            let mut sys = System::single(cosim::fmi::open_as(
                &fmu,
                &label,
                true,
                server,
                me.interface,
                me_options,
            )?);
            for a in &start_value {
                let (_, name, value) = split_assignment(a, false)?;
                let inst = sys.instances[0].name.clone();
                let e = sys.endpoint(&inst, name, &format!("--start-value {a}"))?;
                let v = parse_value(sys.variable(e), value)
                    .map_err(|err| Error::invalid(format!("--start-value {a}: {err}")))?;
                sys.set_value(e, v);
            }
            let mut input = match &input_file {
                Some(p) => Some(InputTable::read(p, sys.md(0))?),
                None => None,
            };
            let opts = options(&sys, &time, Algorithm::GaussSeidel);
            let output = output_file.unwrap_or_else(|| default_output(&sys.name));
            let inputs: Vec<PathBuf> = std::iter::once(fmu).chain(input_file).collect();
            execute(
                &sys,
                &opts,
                &output,
                &inputs,
                &record,
                false,
                input.as_mut().map(|i| i as &mut dyn Manipulator),
            )
        }
        Command::Plot {
            csv,
            output,
            x,
            y,
            panel,
            title,
            units_from,
            group,
            pareto,
            hist,
            bins,
            track,
            animate,
            system,
            color,
            markers,
            fps,
            duration,
            view,
        } => {
            if track || animate.is_some() {
                let spec = crate::plot_track::TrackSpec {
                    system,
                    color,
                    markers,
                    title,
                };
                return match animate {
                    Some(gif) => crate::plot_track::animate(
                        &csv,
                        &gif,
                        &crate::plot_track::AnimateSpec {
                            track: spec,
                            fps,
                            duration,
                            view,
                        },
                    ),
                    None => {
                        let out = output.unwrap_or_else(|| csv.with_extension("track.png"));
                        crate::plot_track::plot_track(&csv, &out, &spec)
                    }
                };
            }
            if system.is_some() || color.is_some() {
                return Err(Error::invalid(
                    "--system and --color are for --track and --animate",
                ));
            }
            let units = match &units_from {
                Some(p) => units_of(p)?,
                None => Default::default(),
            };
            let png = output.unwrap_or_else(|| csv.with_extension("png"));
            if crate::plot_summary::is_summary(&csv) {
                let spec = crate::plot_summary::SummaryPlot {
                    x,
                    y,
                    group,
                    pareto,
                    hist,
                    bins: bins as usize,
                    title,
                    units,
                };
                return crate::plot_summary::plot(&csv, &png, &spec);
            }
            if group.is_some() || pareto || hist.is_some() {
                return Err(Error::invalid(format!(
                    "{}: --group, --pareto and --hist are for a study summary (cosim sweep's \
                     summary.csv)",
                    csv.display()
                )));
            }
            let spec = crate::plot::PlotSpec {
                x,
                y,
                panels: panel,
                title,
                units,
            };
            crate::plot::plot(&csv, &png, &spec)
        }
        Command::Sweep(args) => crate::sweep::sweep(args),
        Command::Info {
            path,
            variant,
            limits,
        } => {
            limits.apply();
            let is_fmu = path
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("fmu"));
            if is_fmu {
                if let Some(v) = &variant {
                    return Err(Error::invalid(format!(
                        "--variant {v}: {} is an FMU; variants are the .ssd files of an .ssp archive or a directory",
                        path.display()
                    )));
                }
                let md = Fmu::read_model_description(&path)?;
                Ok(info::describe_fmu(&path.display().to_string(), &md))
            } else {
                let pkg = SspPackage::open_variant(&path, variant.as_deref())?;
                let sys = System::from_ssp(&pkg, false)?;
                let mut text = info::describe_system(&path.display().to_string(), &sys)?;
                text.push_str(&info::describe_variants(&pkg));
                Ok(text)
            }
        }
    }
}
