//! Order and step: initialization in dependency order, then a fixed-step master, Gauss-Seidel
//! (feedthrough-aware topological order, newest values) or Jacobi (all from the same instant).

use crate::error::{Error, Result};
use crate::fmu::{Instance, StepResult};
use crate::model_description::{Causality, VarType};
use crate::observer::{Column, CsvRecorder};
use crate::system::{Endpoint, Link, System};
use crate::values::Value;
use std::time::Instant;

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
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
    pub progress: bool,
}

/// How a run ended (results are on disk either way).
#[derive(Debug, Clone, PartialEq)]
pub struct RunSummary {
    pub rows: usize,
    pub end_time: f64,
    /// Set when an FMU ended the simulation early: (instance, time).
    pub terminated_by: Option<(String, f64)>,
    /// Wall-clock time of the stepping (after initialization, before the final flush).
    pub stepping: std::time::Duration,
}

/// A source of a connection: which cached output and how to transform it.
#[derive(Debug, Clone, Copy)]
struct Source {
    inst: usize,
    index: usize,
    factor: f64,
    offset: f64,
}

/// Per instance: outputs read after every step (connection sources), inputs set before.
#[derive(Default)]
struct Ports {
    out_real_vr: Vec<u32>,
    out_real: Vec<f64>,
    out_int_vr: Vec<u32>,
    out_int: Vec<i32>,
    out_bool_vr: Vec<u32>,
    out_bool: Vec<i32>,
    out_str_vr: Vec<u32>,
    out_str: Vec<String>,
    in_real_vr: Vec<u32>,
    in_real: Vec<f64>,
    in_real_src: Vec<Source>,
    in_int_vr: Vec<u32>,
    in_int: Vec<i32>,
    in_int_src: Vec<Source>,
    in_bool_vr: Vec<u32>,
    in_bool: Vec<i32>,
    in_bool_src: Vec<Source>,
    in_str_vr: Vec<u32>,
    in_str: Vec<String>,
    in_str_src: Vec<Source>,
    /// Whether there is anything to set / read at all (skipped otherwise).
    has_inputs: bool,
    has_outputs: bool,
}

fn push_unique(vrs: &mut Vec<u32>, vr: u32) -> usize {
    match vrs.iter().position(|&v| v == vr) {
        Some(i) => i,
        None => {
            vrs.push(vr);
            vrs.len() - 1
        }
    }
}

fn build_ports(sys: &System) -> Vec<Ports> {
    let mut ports: Vec<Ports> = (0..sys.instances.len()).map(|_| Ports::default()).collect();
    for l in &sys.links {
        let vr_from = sys.variable(l.from).value_reference;
        let vr_to = sys.variable(l.to).value_reference;
        let p = &mut ports[l.from.inst];
        let index = match l.ty {
            VarType::Real => push_unique(&mut p.out_real_vr, vr_from),
            VarType::Integer | VarType::Enumeration => push_unique(&mut p.out_int_vr, vr_from),
            VarType::Boolean => push_unique(&mut p.out_bool_vr, vr_from),
            VarType::String => push_unique(&mut p.out_str_vr, vr_from),
        };
        let src = Source {
            inst: l.from.inst,
            index,
            factor: l.factor,
            offset: l.offset,
        };
        let q = &mut ports[l.to.inst];
        match l.ty {
            VarType::Real => {
                q.in_real_vr.push(vr_to);
                q.in_real_src.push(src);
            }
            VarType::Integer | VarType::Enumeration => {
                q.in_int_vr.push(vr_to);
                q.in_int_src.push(src);
            }
            VarType::Boolean => {
                q.in_bool_vr.push(vr_to);
                q.in_bool_src.push(src);
            }
            VarType::String => {
                q.in_str_vr.push(vr_to);
                q.in_str_src.push(src);
            }
        }
    }
    for p in &mut ports {
        p.out_real = vec![0.0; p.out_real_vr.len()];
        p.out_int = vec![0; p.out_int_vr.len()];
        p.out_bool = vec![0; p.out_bool_vr.len()];
        p.out_str = vec![String::new(); p.out_str_vr.len()];
        p.in_real = vec![0.0; p.in_real_vr.len()];
        p.in_int = vec![0; p.in_int_vr.len()];
        p.in_bool = vec![0; p.in_bool_vr.len()];
        p.in_str = vec![String::new(); p.in_str_vr.len()];
        p.has_inputs = !(p.in_real_vr.is_empty()
            && p.in_int_vr.is_empty()
            && p.in_bool_vr.is_empty()
            && p.in_str_vr.is_empty());
        p.has_outputs = !(p.out_real_vr.is_empty()
            && p.out_int_vr.is_empty()
            && p.out_bool_vr.is_empty()
            && p.out_str_vr.is_empty());
    }
    ports
}

/// Whether output `out` of an instance depends directly on its input `input`.
fn feeds_through(sys: &System, out: Endpoint, input: Endpoint) -> bool {
    out.inst == input.inst
        && sys.variable(out).causality == Causality::Output
        && sys
            .md(out.inst)
            .output_dependencies(out.var)
            .contains(&input.var)
}

/// Connections in an order where each source is computed before it is read, or the loop of
/// direct feedthrough that makes this impossible, by name.
pub fn initialization_order(sys: &System) -> Result<Vec<usize>> {
    let n = sys.links.len();
    // edge i -> j: link j's source depends directly on link i's destination
    let mut after: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut indegree = vec![0usize; n];
    for (i, li) in sys.links.iter().enumerate() {
        for (j, lj) in sys.links.iter().enumerate() {
            if feeds_through(sys, lj.from, li.to) {
                after[i].push(j);
                indegree[j] += 1;
            }
        }
    }
    let mut order = Vec::with_capacity(n);
    let mut ready: Vec<usize> = (0..n).rev().filter(|&i| indegree[i] == 0).collect();
    while let Some(i) = ready.pop() {
        order.push(i);
        for &j in after[i].iter().rev() {
            indegree[j] -= 1;
            if indegree[j] == 0 {
                ready.push(j);
            }
        }
    }
    if order.len() == n {
        return Ok(order);
    }
    // Walk back along unresolved links to show one loop.
    let mut at = (0..n).find(|&j| indegree[j] > 0).expect("a link in a loop");
    let mut path = vec![at];
    loop {
        let prev = (0..n)
            .find(|&i| indegree[i] > 0 && after[i].contains(&at))
            .expect("a predecessor in the loop");
        if let Some(pos) = path.iter().position(|&p| p == prev) {
            path.drain(..pos);
            break;
        }
        path.push(prev);
        at = prev;
    }
    path.reverse();
    let names: Vec<String> = path
        .iter()
        .map(|&i| {
            let l = &sys.links[i];
            format!("{} -> {}", sys.qualified(l.from), sys.qualified(l.to))
        })
        .collect();
    Err(Error::invalid(format!(
        "algebraic loop through direct feedthrough: {}; cosim does not iterate loops: break it with a component without direct feedthrough",
        names.join(", ")
    )))
}

/// Gauss-Seidel order of the instances: sources before the instances they feed, cycles
/// entered where the fed input has no direct feedthrough.
pub fn step_order(sys: &System) -> Vec<usize> {
    let n = sys.instances.len();
    let strong = |l: &Link| {
        sys.md(l.to.inst)
            .variables
            .iter()
            .enumerate()
            .any(|(v, _)| {
                feeds_through(
                    sys,
                    Endpoint {
                        inst: l.to.inst,
                        var: v,
                    },
                    l.to,
                )
            })
    };
    let mut done = vec![false; n];
    let mut order = Vec::with_capacity(n);
    while order.len() < n {
        let pending = |i: usize, only_strong: bool| {
            sys.links.iter().any(|l| {
                l.to.inst == i
                    && l.from.inst != i
                    && !done[l.from.inst]
                    && (!only_strong || strong(l))
            })
        };
        let next = (0..n)
            .find(|&i| !done[i] && !pending(i, false))
            .or_else(|| (0..n).find(|&i| !done[i] && !pending(i, true)))
            .or_else(|| (0..n).find(|&i| !done[i]))
            .expect("an instance left");
        done[next] = true;
        order.push(next);
    }
    order
}

/// A running system: the instances with their ports.
pub struct Run {
    pub instances: Vec<Instance>,
    ports: Vec<Ports>,
    order: Vec<usize>,
    algorithm: Algorithm,
    /// The first instance that ended the simulation, and when.
    pub ended: Option<(usize, f64)>,
}

fn set_value(inst: &mut Instance, vr: u32, v: &Value) -> Result<()> {
    match v {
        Value::Real(x) => inst.set_real(&[vr], &[*x]),
        Value::Integer(x) => inst.set_integer(&[vr], &[*x]),
        Value::Boolean(x) => inst.set_boolean(&[vr], &[*x as i32]),
        Value::String(x) => inst.set_string(&[vr], std::slice::from_ref(x)),
    }
}

/// Copy one connection's current source value into its destination.
fn transfer(sys: &System, instances: &mut [Instance], l: &Link) -> Result<()> {
    let vr_from = sys.variable(l.from).value_reference;
    let vr_to = sys.variable(l.to).value_reference;
    let value = match l.ty {
        VarType::Real => {
            let mut v = [0.0];
            instances[l.from.inst].get_real(&[vr_from], &mut v)?;
            Value::Real(l.factor * v[0] + l.offset)
        }
        VarType::Integer | VarType::Enumeration => {
            let mut v = [0];
            instances[l.from.inst].get_integer(&[vr_from], &mut v)?;
            Value::Integer(v[0])
        }
        VarType::Boolean => {
            let mut v = [0];
            instances[l.from.inst].get_boolean(&[vr_from], &mut v)?;
            Value::Boolean(v[0] != 0)
        }
        VarType::String => {
            let v = instances[l.from.inst].get_string(&[vr_from])?;
            Value::String(v.into_iter().next().unwrap_or_default())
        }
    };
    set_value(&mut instances[l.to.inst], vr_to, &value)
}

impl Run {
    /// Instantiate, apply start values, initialize in dependency order.
    pub fn initialize<'m>(
        sys: &System,
        opts: &RunOptions,
        manipulator: Option<&mut (dyn Manipulator + 'm)>,
    ) -> Result<Run> {
        let init_order = initialization_order(sys)?;
        let mut instances = Vec::with_capacity(sys.instances.len());
        for d in &sys.instances {
            instances.push(sys.fmus[d.fmu].instantiate(&d.name, false)?);
        }
        for inst in &mut instances {
            inst.setup_experiment(opts.tolerance, opts.start, Some(opts.stop))?;
        }
        for (e, v) in &sys.start_values {
            set_value(&mut instances[e.inst], sys.variable(*e).value_reference, v)?;
        }
        if let Some(m) = manipulator {
            m.apply(opts.start, &mut instances)?;
        }
        for inst in &mut instances {
            inst.enter_initialization_mode()?;
        }
        for &i in &init_order {
            transfer(sys, &mut instances, &sys.links[i])?;
        }
        for inst in &mut instances {
            inst.exit_initialization_mode()?;
        }
        let mut run = Run {
            instances,
            ports: build_ports(sys),
            order: step_order(sys),
            algorithm: opts.algorithm,
            ended: None,
        };
        for i in 0..run.instances.len() {
            run.read_outputs(i)?;
        }
        Ok(run)
    }

    #[inline]
    fn read_outputs(&mut self, i: usize) -> Result<()> {
        let p = &mut self.ports[i];
        let inst = &mut self.instances[i];
        if !p.out_real_vr.is_empty() {
            inst.get_real(&p.out_real_vr, &mut p.out_real)?;
        }
        if !p.out_int_vr.is_empty() {
            inst.get_integer(&p.out_int_vr, &mut p.out_int)?;
        }
        if !p.out_bool_vr.is_empty() {
            inst.get_boolean(&p.out_bool_vr, &mut p.out_bool)?;
        }
        if !p.out_str_vr.is_empty() {
            p.out_str = inst.get_string(&p.out_str_vr)?;
        }
        Ok(())
    }

    /// Set instance `i`'s inputs from the cached outputs of their sources.
    #[inline]
    fn write_inputs(&mut self, i: usize) -> Result<()> {
        let (before, rest) = self.ports.split_at_mut(i);
        let (p, after) = rest.split_first_mut().expect("instance index");
        let source = |s: &Source| -> &Ports {
            if s.inst < i {
                &before[s.inst]
            } else {
                &after[s.inst - i - 1]
            }
        };
        // a self-connection reads this instance's own cached outputs
        macro_rules! gather {
            ($src:ident, $vals:ident, $out:ident, $conv:expr) => {
                for (k, s) in p.$src.iter().enumerate() {
                    let v = if s.inst == i {
                        p.$out[s.index]
                    } else {
                        source(s).$out[s.index]
                    };
                    p.$vals[k] = $conv(v, s);
                }
            };
        }
        let inst = &mut self.instances[i];
        if !p.in_real_vr.is_empty() {
            gather!(in_real_src, in_real, out_real, |v: f64, s: &Source| s
                .factor
                * v
                + s.offset);
            inst.set_real(&p.in_real_vr, &p.in_real)?;
        }
        if !p.in_int_vr.is_empty() {
            gather!(in_int_src, in_int, out_int, |v: i32, _: &Source| v);
            inst.set_integer(&p.in_int_vr, &p.in_int)?;
        }
        if !p.in_bool_vr.is_empty() {
            gather!(in_bool_src, in_bool, out_bool, |v: i32, _: &Source| v);
            inst.set_boolean(&p.in_bool_vr, &p.in_bool)?;
        }
        if !p.in_str_vr.is_empty() {
            for k in 0..p.in_str_src.len() {
                let s = p.in_str_src[k];
                p.in_str[k] = if s.inst == i {
                    p.out_str[s.index].clone()
                } else {
                    source(&s).out_str[s.index].clone()
                };
            }
            inst.set_string(&p.in_str_vr, &p.in_str)?;
        }
        Ok(())
    }

    /// One macro step from `t` to `t + h`. An FMU that ends the simulation is noted in
    /// `ended` (the first one, with its time); the step is still completed by the others.
    #[inline]
    pub fn step(&mut self, t: f64, h: f64) -> Result<()> {
        match self.algorithm {
            Algorithm::GaussSeidel => {
                for k in 0..self.order.len() {
                    let i = self.order[k];
                    if self.ports[i].has_inputs {
                        self.write_inputs(i)?;
                    }
                    self.advance(i, t, h)?;
                    if self.ports[i].has_outputs {
                        self.read_outputs(i)?;
                    }
                }
            }
            Algorithm::Jacobi => {
                for i in 0..self.instances.len() {
                    if self.ports[i].has_inputs {
                        self.write_inputs(i)?;
                    }
                }
                for i in 0..self.instances.len() {
                    self.advance(i, t, h)?;
                }
                for i in 0..self.instances.len() {
                    if self.ports[i].has_outputs {
                        self.read_outputs(i)?;
                    }
                }
            }
        }
        Ok(())
    }

    /// fmi2DoStep of instance `i`; only a status other than fmi2OK leaves the fast path.
    #[inline(always)]
    fn advance(&mut self, i: usize, t: f64, h: f64) -> Result<()> {
        let status = self.instances[i].do_step_status(t, h);
        if status != 0 {
            self.not_ok(i, status, t, h)?;
        }
        Ok(())
    }

    #[cold]
    #[inline(never)]
    fn not_ok(&mut self, i: usize, status: i32, t: f64, h: f64) -> Result<()> {
        if let StepResult::Terminated(at) = self.instances[i].step_outcome(status, t, h)? {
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

/// The columns recorded: `patterns` (globs on `instance.variable`) or every output.
pub fn columns(sys: &System, patterns: &[String], qualified: bool) -> Result<Vec<Column>> {
    let mut cols = Vec::new();
    for p in patterns {
        if !sys.instances.iter().enumerate().any(|(i, _)| {
            sys.md(i)
                .variables
                .iter()
                .enumerate()
                .any(|(v, _)| glob_match(p, &name_of(sys, Endpoint { inst: i, var: v }, qualified)))
        }) {
            return Err(Error::invalid(format!("--record {p}: matches no variable")));
        }
    }
    for (i, _) in sys.instances.iter().enumerate() {
        for (v, var) in sys.md(i).variables.iter().enumerate() {
            let e = Endpoint { inst: i, var: v };
            let name = name_of(sys, e, qualified);
            let take = if patterns.is_empty() {
                var.causality == Causality::Output
            } else {
                patterns.iter().any(|p| glob_match(p, &name))
            };
            if take {
                cols.push(Column {
                    name,
                    inst: i,
                    vr: var.value_reference,
                    ty: var.ty,
                });
            }
        }
    }
    Ok(cols)
}

fn name_of(sys: &System, e: Endpoint, qualified: bool) -> String {
    if qualified {
        sys.qualified(e)
    } else {
        sys.variable(e).name.clone()
    }
}

/// `*` any run, `?` any one character; everything else literal.
pub fn glob_match(pattern: &str, text: &str) -> bool {
    let (p, t): (Vec<char>, Vec<char>) = (pattern.chars().collect(), text.chars().collect());
    let (mut pi, mut ti, mut star, mut mark) = (0, 0, None, 0);
    while ti < t.len() {
        if pi < p.len() && (p[pi] == '?' || p[pi] == t[ti]) {
            pi += 1;
            ti += 1;
        } else if pi < p.len() && p[pi] == '*' {
            star = Some(pi);
            mark = ti;
            pi += 1;
        } else if let Some(s) = star {
            pi = s + 1;
            mark += 1;
            ti = mark;
        } else {
            return false;
        }
    }
    while pi < p.len() && p[pi] == '*' {
        pi += 1;
    }
    pi == p.len()
}

/// Something that sets inputs from outside before each step (`cosim simulate --input-file`).
pub trait Manipulator {
    fn apply(&mut self, t: f64, instances: &mut [Instance]) -> Result<()>;
}

/// Run to the end, writing rows; on failure the rows so far are flushed and the error names
/// the instance and call.
pub fn run(
    sys: &System,
    opts: &RunOptions,
    recorder: &mut CsvRecorder,
    manipulator: Option<&mut dyn Manipulator>,
) -> Result<RunSummary> {
    let result = run_to_end(sys, opts, recorder, manipulator);
    let flushed = recorder.flush();
    let summary = result?;
    flushed?;
    Ok(summary)
}

fn run_to_end(
    sys: &System,
    opts: &RunOptions,
    recorder: &mut CsvRecorder,
    mut manipulator: Option<&mut dyn Manipulator>,
) -> Result<RunSummary> {
    let g = grid(opts)?;
    let mut run = Run::initialize(sys, opts, manipulator.as_deref_mut())?;
    recorder.sample(opts.start, &mut run.instances)?;
    let started = Instant::now();
    let mut bar: Option<indicatif::ProgressBar> = None;
    let (start, step, stop, n) = (opts.start, opts.step, opts.stop, g.n);
    let mut t = start;
    // countdowns instead of a division per step: this loop is the master's hot path
    let mut until_row = g.every;
    let mut until_progress = 4096usize;
    let mut terminated_by = None;
    for k in 0..n {
        // (i64 -> f64 is one instruction; usize -> f64 is a dozen)
        let next = if k + 1 == n {
            stop
        } else {
            start + (k as i64 + 1) as f64 * step
        };
        if let Some(m) = manipulator.as_deref_mut() {
            m.apply(t, &mut run.instances)?;
        }
        run.step(t, next - t)?;
        if let Some((i, at)) = run.ended {
            // a last row only for a step the FMU completed: it may have stopped at t already
            if at > t + 1e-12 * t.abs().max(1.0) {
                t = at.min(next);
                recorder.sample(t, &mut run.instances)?;
            }
            terminated_by = Some((sys.instances[i].name.clone(), at));
            break;
        }
        t = next;
        until_row -= 1;
        if until_row == 0 || k + 1 == n {
            recorder.sample(t, &mut run.instances)?;
            until_row = g.every;
        }
        until_progress -= 1;
        if until_progress == 0 {
            until_progress = 4096;
            if opts.progress {
                progress(&mut bar, started, k + 1, n);
            }
        }
    }
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let stepping = started.elapsed();
    // also when an FMU asked to end the simulation: end it on every instance (as fmpy does)
    run.terminate()?;
    Ok(RunSummary {
        rows: recorder.rows(),
        end_time: t,
        terminated_by,
        stepping,
    })
}

/// A progress bar on a terminal, only once a run has taken more than a second.
fn progress(bar: &mut Option<indicatif::ProgressBar>, started: Instant, done: usize, total: usize) {
    use std::io::IsTerminal;
    if bar.is_none() {
        if started.elapsed().as_secs_f64() < 1.0 || !std::io::stderr().is_terminal() {
            return;
        }
        let b = indicatif::ProgressBar::new(total as u64);
        b.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {percent:>3}% {elapsed} (eta {eta})")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        *bar = Some(b);
    }
    if let Some(b) = bar {
        b.set_position(done as u64);
    }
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
            progress: false,
        }
    }

    #[test]
    fn glob_patterns() {
        assert!(glob_match("car.*", "car.zs"));
        assert!(glob_match("*.zs", "car.zs"));
        assert!(glob_match("c?r.z*", "car.zu"));
        assert!(glob_match("*", "anything"));
        assert!(!glob_match("car.*", "road.y"));
        assert!(!glob_match("car.z", "car.zs"));
        assert!(glob_match("a*b*c", "aXXbYYc"));
        assert!(!glob_match("a*b*c", "aXXbYY"));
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
}
