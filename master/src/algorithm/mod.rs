//! Order and step: initialization in dependency order, then a fixed-step master, Gauss-Seidel
//! (feedthrough-aware topological order, newest values) or Jacobi (all from the same instant).
//! The instances are [`Instance`] trait objects; values cross connections through the typed
//! port table ([`ports`]); what is recorded goes to [`Observer`]s.

mod loops;
mod order;
mod ports;
mod rates;
mod run_loop;

use run_loop::run_to_end;

pub use crate::manipulator::Manipulator;
pub use crate::observer::select::{columns, glob_match};
pub use loops::{
    loop_name, LoopLimits, DEFAULT_LOOP_MAX_ITERATIONS, DEFAULT_LOOP_TOLERANCE, MAX_RELAXATION,
    MIN_RELAXATION,
};
pub use order::{ordering, step_order, step_order_with, InitStep, Ordering};
pub use rates::factors;

use crate::error::{Error, Result};
use crate::fmi::{Instance, StepResult};
use crate::observer::{Column, Observer, Sampler};
use crate::system::System;
use std::time::Instant;

/// The co-simulation algorithm, spelled as on the command line (`gauss-seidel`, `jacobi`).
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    strum::Display,
    strum::EnumString,
    strum::VariantNames,
    strum::EnumIter,
)]
#[strum(serialize_all = "kebab-case")]
pub enum Algorithm {
    GaussSeidel,
    Jacobi,
}

#[derive(Debug, Clone)]
pub struct RunOptions {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
    /// Multiple of `step` at which rows are written.
    pub output_interval: f64,
    pub algorithm: Algorithm,
    /// Passed to every FMU's fmi2SetupExperiment (None: the FMUs' own default).
    pub tolerance: Option<f64>,
    /// The most steps a run may take (None: [`DEFAULT_MAX_STEPS`]); more are refused up front.
    pub max_steps: Option<u64>,
    /// Relative tolerance of algebraic-loop iteration (None: [`DEFAULT_LOOP_TOLERANCE`]).
    pub loop_tolerance: Option<f64>,
    /// The most iterations per loop and communication point (None:
    /// [`DEFAULT_LOOP_MAX_ITERATIONS`]).
    pub loop_max_iterations: Option<usize>,
}

impl Default for RunOptions {
    /// 0 to 1 s at 1e-3 s, a row every step, Gauss-Seidel, every limit at its default.
    fn default() -> Self {
        RunOptions {
            start: 0.0,
            stop: 1.0,
            step: 1e-3,
            output_interval: 1e-3,
            algorithm: Algorithm::GaussSeidel,
            tolerance: None,
            max_steps: None,
            loop_tolerance: None,
            loop_max_iterations: None,
        }
    }
}

/// The times a user gives a run; each `None` takes the system's default (see
/// [`RunOptions::for_system`]).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Times {
    pub start: Option<f64>,
    pub stop: Option<f64>,
    pub step: Option<f64>,
    pub output_interval: Option<f64>,
}

impl RunOptions {
    /// The options of a run of `sys` as `cosim run` defaults them, one rule for the CLI, the
    /// Python package and parameter studies: start and stop from the system's
    /// DefaultExperiment (else 0 and start + 1 s), the step from it, else the smallest
    /// DefaultExperiment stepSize of the FMUs, else 1e-3 s; a row every step unless the
    /// system's results annotation says otherwise. Everything else at its default.
    pub fn for_system(sys: &System, t: Times) -> RunOptions {
        let de = sys.default_experiment;
        let fmu_step = sys
            .fmus
            .iter()
            .filter_map(|f| f.description().default_experiment.step_size)
            .filter(|s| s.is_finite() && *s > 0.0)
            .fold(None, |m: Option<f64>, s| Some(m.map_or(s, |m| m.min(s))));
        let start = t.start.or(de.start_time).unwrap_or(0.0);
        let stop = t.stop.or(de.stop_time).unwrap_or(start + 1.0);
        let step = t.step.or(de.step_size).or(fmu_step).unwrap_or(1e-3);
        RunOptions {
            start,
            stop,
            step,
            output_interval: t
                .output_interval
                .or(sys.results.output_interval)
                .unwrap_or(step),
            ..RunOptions::default()
        }
    }

    /// How algebraic loops are iterated.
    pub fn loop_limits(&self) -> LoopLimits {
        let d = LoopLimits::default();
        LoopLimits {
            tolerance: self.loop_tolerance.unwrap_or(d.tolerance),
            max_iterations: self.loop_max_iterations.unwrap_or(d.max_iterations),
        }
    }
}

/// The most steps a run takes unless [`RunOptions::max_steps`] says otherwise: 1e8 (at a
/// microsecond a step, two minutes; with a row every step, gigabytes of CSV).
pub const DEFAULT_MAX_STEPS: u64 = 100_000_000;

/// How a run ended (what was recorded went to the observers either way).
#[derive(Debug, Clone, PartialEq)]
pub struct RunSummary {
    pub rows: usize,
    pub end_time: f64,
    /// Set when an FMU ended the simulation early: (instance, time).
    pub terminated_by: Option<(String, f64)>,
    /// Wall-clock time of the stepping (after initialization, before the final flush).
    pub stepping: std::time::Duration,
}

/// A running system: the instances with their ports.
pub struct Run {
    pub instances: Vec<Box<dyn Instance>>,
    ports: ports::PortTable,
    order: Vec<usize>,
    algorithm: Algorithm,
    /// The first instance that ended the simulation, and when.
    pub ended: Option<(usize, f64)>,
    /// How a step is taken, decided once.
    mode: Mode,
    /// The loops iterated while stepping (Gauss-Seidel), and after which position of
    /// `order` each is solved.
    loops: Vec<loops::Loop>,
    solve_after: Vec<Vec<usize>>,
    limits: LoopLimits,
    /// Each instance's step in base steps, and when its current window began.
    factors: Vec<usize>,
    window_start: Vec<f64>,
    /// Base steps taken, and how many the run has (the last window ends with it).
    step_index: usize,
    steps: usize,
}

/// How a [`Run`] steps: the general step (multi-rate instances or loops iterated while
/// stepping: [`rates`]) or, for a single-rate system without them, the plain step of the
/// algorithm, Gauss-Seidel's in one walk over the Real port table when only Reals cross the
/// connections.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Mode {
    RealGaussSeidel,
    GaussSeidel,
    Jacobi,
    General,
}

/// What a run is made of beyond its instances: the dependency order, the loops, the rates;
/// checked before anything is instantiated.
pub struct Plan {
    pub ordering: Ordering,
    pub factors: Vec<usize>,
    pub limits: LoopLimits,
}

/// Plan a run of `sys`: an error for a non-integer rate or bad loop limits.
pub fn plan(sys: &System, opts: &RunOptions) -> Result<Plan> {
    let limits = opts.loop_limits();
    limits.check()?;
    let factors = factors(sys, opts.step)?;
    let ordering = ordering(sys);
    Ok(Plan {
        ordering,
        factors,
        limits,
    })
}

/// [`plan`], and name every algebraic loop once (log, info): what a command line does
/// before it writes anything.
pub fn check(sys: &System, opts: &RunOptions) -> Result<Plan> {
    let p = plan(sys, opts)?;
    let l = p.limits;
    for lp in &p.ordering.loops {
        let multi_rate = lp.iter().any(|&l| {
            let link = &sys.links[l];
            p.factors[link.from.inst] > 1 || p.factors[link.to.inst] > 1
        });
        let how = match opts.algorithm {
            Algorithm::GaussSeidel if multi_rate => {
                "iterated at initialization and at every base step; its members with a step \
                 size of their own take its values at their own communication points only, \
                 their outputs held in between"
            }
            Algorithm::GaussSeidel => "iterated at initialization and at every communication point",
            Algorithm::Jacobi => {
                "iterated at initialization; jacobi then takes every input from the previous \
                 communication point"
            }
        };
        log::info!(
            "algebraic loop {}: {how} (tolerance {:e} relative + {:e} absolute, at most {} \
             iterations)",
            loop_name(sys, lp),
            l.tolerance,
            l.tolerance * 1e-2,
            l.max_iterations
        );
    }
    Ok(p)
}

/// Copy one connection's current source value (at time `t`) into its destination.
fn transfer(
    sys: &System,
    instances: &mut [Box<dyn Instance>],
    l: &crate::system::Link,
    t: f64,
) -> Result<()> {
    use crate::values::Value;
    let vr_from = sys.variable(l.from).value_reference;
    let vr_to = sys.variable(l.to).value_reference;
    let value = match loops::read_value(instances[l.from.inst].as_mut(), vr_from, l.ty)? {
        Value::Real(v) => Value::Real(l.factor * v + l.offset),
        other => match &l.map {
            Some(m) => m.value(other, t)?,
            None => other,
        },
    };
    value.apply(instances[l.to.inst].as_mut(), vr_to)
}

impl Run {
    /// Instantiate, apply start values, initialize in dependency order.
    pub fn initialize<'m>(
        sys: &System,
        opts: &RunOptions,
        manipulator: Option<&mut (dyn Manipulator + 'm)>,
    ) -> Result<Run> {
        let plan = plan(sys, opts)?;
        let mut instances = Vec::with_capacity(sys.instances.len());
        for d in &sys.instances {
            instances.push(sys.fmus[d.fmu].instantiate(&d.name, false)?);
        }
        for inst in &mut instances {
            inst.setup_experiment(opts.tolerance, opts.start, Some(opts.stop))?;
        }
        for (e, v) in sys.all_start_values() {
            v.apply(instances[e.inst].as_mut(), sys.variable(*e).value_reference)?;
        }
        if let Some(m) = manipulator {
            m.apply(opts.start, &mut instances)?;
        }
        for inst in &mut instances {
            inst.enter_initialization_mode()?;
        }
        let order = step_order_with(sys, &plan.ordering.loops);
        let mut ports = ports::build(sys, &order);
        let mut lps: Vec<loops::Loop> = plan
            .ordering
            .loops
            .iter()
            .map(|l| loops::Loop::new(sys, l, &ports))
            .collect();
        for step in &plan.ordering.init {
            match *step {
                InitStep::Link(i) => transfer(sys, &mut instances, &sys.links[i], opts.start)?,
                InitStep::Loop(k) => {
                    let lp = &mut lps[k];
                    for &s in lp.sources() {
                        ports.read_outputs(s, instances[s].as_mut())?;
                    }
                    match lp.solve(
                        &mut instances,
                        &mut ports,
                        opts.start,
                        true,
                        &plan.limits,
                        &|_| false,
                    ) {
                        Ok(()) => {}
                        // jacobi runs any system (as libcosim does): it goes on from there
                        Err(Error::Fmu(m)) if opts.algorithm == Algorithm::Jacobi => {
                            log::warn!("{m}; jacobi goes on from the last iterate")
                        }
                        Err(e) => return Err(e),
                    }
                }
            }
        }
        for inst in &mut instances {
            inst.exit_initialization_mode()?;
        }
        // the loops Gauss-Seidel iterates, each after the last of its instances has stepped
        let mut solve_after = vec![Vec::new(); order.len()];
        if opts.algorithm == Algorithm::GaussSeidel {
            for (k, lp) in lps.iter().enumerate() {
                let last = order
                    .iter()
                    .rposition(|i| lp.instances.contains(i))
                    .expect("a loop's instances are stepped");
                solve_after[last].push(k);
            }
        } else {
            lps.clear();
        }
        // mapped connections are set by the general step only
        let mode =
            if !(lps.is_empty() && plan.factors.iter().all(|&d| d == 1)) || ports.has_mapped() {
                Mode::General
            } else if opts.algorithm == Algorithm::Jacobi {
                Mode::Jacobi
            } else if ports.all_real {
                Mode::RealGaussSeidel
            } else {
                Mode::GaussSeidel
            };
        let n = instances.len();
        let mut run = Run {
            instances,
            ports,
            order,
            algorithm: opts.algorithm,
            ended: None,
            mode,
            loops: lps,
            solve_after,
            limits: plan.limits,
            factors: plan.factors,
            window_start: vec![opts.start; n],
            step_index: 0,
            steps: usize::MAX,
        };
        for i in 0..run.instances.len() {
            run.read_outputs(i)?;
        }
        Ok(run)
    }

    #[inline]
    fn read_outputs(&mut self, i: usize) -> Result<()> {
        self.ports.read_outputs(i, self.instances[i].as_mut())
    }

    #[inline]
    fn write_inputs(&mut self, i: usize) -> Result<()> {
        self.ports.write_inputs(i, self.instances[i].as_mut())
    }

    /// One macro step from `t` to `t + h`. An FMU that ends the simulation is noted in
    /// `ended` (the first one, with its time); the step is still completed by the others.
    #[inline]
    pub fn step(&mut self, t: f64, h: f64) -> Result<()> {
        match self.mode {
            Mode::RealGaussSeidel => self
                .ports
                .step_real_all(&mut self.instances, t, h, &mut self.ended)
                .map_err(|e| *e)?,
            Mode::GaussSeidel => {
                for k in 0..self.order.len() {
                    let i = self.order[k];
                    let f = self.ports.flags(i);
                    if f.real_only {
                        let inst = self.instances[i].as_mut();
                        if let StepResult::Terminated(at) =
                            self.ports.step_real(i, inst, t, h).map_err(|e| *e)?
                        {
                            self.ended.get_or_insert((i, at));
                        }
                        continue;
                    }
                    if f.has_inputs {
                        self.write_inputs(i)?;
                    }
                    self.advance(i, t, h)?;
                    if f.has_outputs {
                        self.read_outputs(i)?;
                    }
                }
            }
            Mode::Jacobi => {
                for i in 0..self.instances.len() {
                    if self.ports.flags(i).has_inputs {
                        self.write_inputs(i)?;
                    }
                }
                for i in 0..self.instances.len() {
                    self.advance(i, t, h)?;
                }
                for i in 0..self.instances.len() {
                    if self.ports.flags(i).has_outputs {
                        self.read_outputs(i)?;
                    }
                }
            }
            Mode::General => self.step_general(t, h)?,
        }
        Ok(())
    }

    /// One step of instance `i`.
    #[inline(always)]
    fn advance(&mut self, i: usize, t: f64, h: f64) -> Result<()> {
        if let StepResult::Terminated(at) = self.instances[i].do_step(t, h).map_err(|e| *e)? {
            self.ended.get_or_insert((i, at));
        }
        Ok(())
    }

    pub fn terminate(&mut self) -> Result<()> {
        for inst in &mut self.instances {
            inst.terminate()?;
        }
        Ok(())
    }
}

/// The communication grid: `n` steps of `step` (the last one shortened to land on `stop`),
/// a row every `every` steps.
#[derive(Debug)]
pub struct Grid {
    pub n: usize,
    pub every: usize,
}

pub fn grid(opts: &RunOptions) -> Result<Grid> {
    let RunOptions {
        start,
        stop,
        step,
        output_interval,
        ..
    } = *opts;
    for (name, v) in [
        ("start time", start),
        ("stop time", stop),
        ("step size", step),
    ] {
        if !v.is_finite() {
            return Err(Error::invalid(format!("the {name} {v} is not finite")));
        }
    }
    if step <= 0.0 {
        return Err(Error::invalid(format!(
            "the step size must be > 0 (got {step})"
        )));
    }
    if stop < start {
        return Err(Error::invalid(format!(
            "the stop time {stop} is before the start time {start}"
        )));
    }
    let ratio = output_interval / step;
    let every = ratio.round();
    if !(every >= 1.0 && (ratio - every).abs() <= 1e-9 * every) {
        return Err(Error::invalid(format!(
            "the output interval {output_interval} must be a whole multiple of the step size {step}"
        )));
    }
    let steps = (stop - start) / step;
    let max = opts.max_steps.unwrap_or(DEFAULT_MAX_STEPS);
    if steps.round() > max as f64 {
        let asked = if steps < 1e15 {
            format!("{}", steps.round())
        } else {
            // four significant digits: 1e21, 1.234e300
            let s = format!("{steps:.3e}");
            let (mantissa, exponent) = s.split_once('e').unwrap_or((&s, "0"));
            let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
            format!("{mantissa}e{exponent}")
        };
        return Err(Error::invalid(format!(
            "the run would take {asked} steps ({} s at a step size of {} s), more than the \
             limit of {max}; raise it with --max-steps (or use a larger step size)",
            crate::values::format_real(stop - start, &mut ryu::Buffer::new()),
            crate::values::format_real(step, &mut ryu::Buffer::new())
        )));
    }
    // a step lost in rounding would never advance the time (t + h == t)
    for t in [start, stop] {
        if t + step == t {
            let mut b = ryu::Buffer::new();
            let mut b2 = ryu::Buffer::new();
            return Err(Error::invalid(format!(
                "the step size {} is lost in rounding at t = {} (t + h == t in floating point); \
                 use a larger step size or a start time nearer 0",
                crate::values::format_real(step, &mut b),
                crate::values::format_real(t, &mut b2)
            )));
        }
    }
    let whole = steps.round();
    let n = if (steps - whole).abs() <= 1e-9 * whole.max(1.0) {
        whole
    } else {
        steps.ceil()
    };
    Ok(Grid {
        n: n as usize,
        every: every as usize,
    })
}

/// Run to the end, handing the recorded `columns` to the `observers` at the start and every
/// output interval; on failure the observers still finish (the CSV so far is flushed) and
/// the error names the instance and call.
pub fn run(
    sys: &System,
    opts: &RunOptions,
    columns: &[Column],
    observers: &mut [&mut dyn Observer],
    manipulator: Option<&mut dyn Manipulator>,
) -> Result<RunSummary> {
    let result = observers
        .iter_mut()
        .try_for_each(|o| o.start(columns))
        .and_then(|()| run_to_end(sys, opts, columns, observers, manipulator));
    // no FMI call in progress any more: the observers finish (see crate::crash)
    crate::crash::leave();
    let mut finished = Ok(());
    for o in observers.iter_mut() {
        let f = o.finish();
        if finished.is_ok() {
            finished = f;
        }
    }
    let summary = result?;
    finished?;
    Ok(summary)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn opts(start: f64, stop: f64, step: f64, interval: f64) -> RunOptions {
        RunOptions {
            start,
            stop,
            step,
            output_interval: interval,
            algorithm: Algorithm::GaussSeidel,
            tolerance: None,
            max_steps: None,
            loop_tolerance: None,
            loop_max_iterations: None,
        }
    }

    #[test]
    fn grid_counts_steps_and_rows() {
        let g = grid(&opts(0.0, 3.0, 1e-3, 1e-3)).unwrap();
        assert_eq!((g.n, g.every), (3000, 1));
        let g = grid(&opts(0.0, 1.0, 0.1, 0.5)).unwrap();
        assert_eq!((g.n, g.every), (10, 5));
        // not a whole number of steps: the last one is shortened
        let g = grid(&opts(0.0, 1.05, 0.1, 0.1)).unwrap();
        assert_eq!(g.n, 11);
        assert!(grid(&opts(0.0, 1.0, 0.1, 0.15))
            .unwrap_err()
            .to_string()
            .contains("whole multiple"));
        assert!(grid(&opts(1.0, 0.0, 0.1, 0.1)).is_err());
        assert!(grid(&opts(0.0, 1.0, 0.0, 0.1)).is_err());
        assert!(grid(&opts(0.0, f64::NAN, 0.1, 0.1)).is_err());
    }

    #[test]
    fn grid_refuses_unbounded_work() {
        let e = grid(&opts(0.0, 1e12, 1e-9, 1e-9)).unwrap_err().to_string();
        assert!(e.contains("1e21 steps") && e.contains("--max-steps"), "{e}");
        let e = grid(&opts(0.0, 1.0, 1e-300, 1e-300))
            .unwrap_err()
            .to_string();
        assert!(e.contains("1e300 steps"), "{e}");
        let mut o = opts(0.0, 1.0, 1e-4, 1e-4);
        o.max_steps = Some(1000);
        let e = grid(&o).unwrap_err().to_string();
        assert!(
            e.contains("10000 steps") && e.contains("limit of 1000"),
            "{e}"
        );
        o.step = 1e-3;
        o.output_interval = 1e-3;
        assert_eq!(grid(&o).unwrap().n, 1000);
        let e = grid(&opts(1e16, 1.00000000001e16, 1.0, 1.0))
            .unwrap_err()
            .to_string();
        assert!(e.contains("step size 1.0") && e.contains("t = 1e16"), "{e}");
    }
}
