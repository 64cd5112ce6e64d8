//! Model Exchange import (FMI 2.0 and 3.0): an ME FMU integrated by the master, so that it looks
//! like a Co-Simulation component to the rest of it ([`MeInstance`] is an [`Instance`]:
//! `do_step` integrates from `t` to `t + h` with the inputs held).
//!
//! - [`fmu`]: what the integrator asks of the FMU ([`MeFmu`]), whatever its FMI version;
//! - [`functions`]: the FMI 2.0 ME functions of the binary (loaded with the common ones in
//!   fmi2.rs), the FMI 2.0 [`MeFmu`] (the FMI 3.0 one is in `fmi/fmi3/me.rs`);
//! - [`ode`]: the FMU as an ODE (right-hand side, Jacobian-vector product, event indicators);
//! - [`solver`]: the solvers (diffsol's BDF and Tsit5(4), forward Euler);
//! - [`events`]: state-event location and the event iteration.
//!
//! Events follow FMI 2.0 3.1: time events (nextEventTime) end an integration segment
//! exactly there; state events are sign changes of the event indicators over an accepted
//! step, located by a bracketing root finder ([`events::ROOT_TOLERANCE`]); step events come
//! from fmi2CompletedIntegratorStep. At each event the FMU enters event mode and iterates
//! fmi2NewDiscreteStates (at most [`events::MAX_EVENT_ITERATIONS`] calls); the solver then
//! restarts from the (possibly changed) states, since the right-hand side is discontinuous
//! there and a multistep history across it would be wrong. terminateSimulation ends the run
//! ([`StepResult::Terminated`]).
//!
//! Communication points do not stop the adaptive solvers (BDF, Tsit5(4)): with its inputs
//! held, the solver steps past a point and the states there are its own interpolation (the
//! step's dense output, kept in a `solver::Dense`, so that the next points inside the same
//! step cost no solver work); the FMU is set to those states, so the outputs read at the
//! point are the integrator's, and the part of the step after the point is committed to the
//! FMU (its state events, fmi2CompletedIntegratorStep) when the next communication step
//! reaches it. What still stops the solver exactly: time events, the experiment's stop time
//! (never stepped past), and inputs that changed value at a point (the solver restarts
//! there, and stops at the next point, where they will likely change again, as in a system).
//! Setting an input to the value it has changes nothing. Forward Euler's step is the
//! communication step, as fmpy's and rust-fmi's.

pub mod events;
pub mod fmu;
pub mod functions;
pub mod ode;
pub mod rows;
pub mod solver;

pub use fmu::MeFmu;
pub use solver::Solver;

use crate::error::{Error, Result};
use crate::fmi::instance::{Instance, StepOutcome, StepResult};
use crate::fmi::model_description::ModelDescription;
use ode::Ode;
use solver::{Dense, Saved, Segment};
use std::cell::RefCell;
use std::collections::VecDeque;

/// The steps a solver takes past a communication point before the segment ends (each kept
/// as a [`Dense`]): diffsol's BDF, rebuilt from its history for each segment, changes its
/// step size and order only after order + 1 steps of a size (its `n_equal_steps`), so a
/// segment ending at the first step past each point would keep the step size below the
/// communication step. The steps past the end of the run or an event are the waste.
const LOOKAHEAD_STEPS: usize = 12;

/// How Model Exchange FMUs are integrated.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct MeOptions {
    pub solver: Solver,
    /// Rows just before and after each event too ([`rows`]; one FMU alone: `cosim simulate`)
    pub event_rows: bool,
}

/// The relative tolerance when neither the run (`--tolerance`) nor the FMU's
/// DefaultExperiment gives one (fmpy's default for CVODE is 1e-5; a little tighter here, as
/// the master's results are compared at 1e-6).
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

/// What the integrator counted over a run (logged when the instance terminates).
#[derive(Debug, Clone, Copy, Default)]
pub struct Statistics {
    pub steps: u64,
    pub evaluations: u64,
    pub events: u64,
}

/// A Model Exchange FMU instance, integrated by the master.
pub struct MeInstance {
    fmu: Box<dyn MeFmu>,
    options: MeOptions,
    /// value references of the continuous states and their derivatives, in the order of the
    /// states vector (`<ModelStructure><Derivatives>`)
    state_vrs: Vec<u32>,
    derivative_vrs: Vec<u32>,
    completed_step_needed: bool,
    directional: bool,
    nz: usize,
    model_tolerance: Option<f64>,
    rtol: f64,
    time: f64,
    x: Vec<f64>,
    nominals: Vec<f64>,
    z: Vec<f64>,
    next_time_event: Option<f64>,
    /// the solver history from the last segment, when no event or input change intervened;
    /// it may be ahead of `time` (the solver stepped past the communication point)
    saved: Option<Saved>,
    /// when the solver is ahead of `time`: its last steps, whose parts after `time` are not
    /// yet committed to the FMU (events, fmi2CompletedIntegratorStep), oldest first
    dense: VecDeque<Dense>,
    /// the experiment's stop time, which the solver never steps past (FMI 2.0 2.1.6)
    stop_time: Option<f64>,
    /// an input changed value since the last step (the right-hand side jumped: restart the
    /// solver)
    inputs_changed: bool,
    initialized: bool,
    /// the model asked to end the simulation, at this time
    terminated: Option<f64>,
    /// the event rows not yet recorded, when asked for
    event_rows: Option<rows::EventRows>,
    pub stats: Statistics,
}

impl MeInstance {
    /// Wrap an instance (FMI 2.0 or 3.0) of a Model Exchange FMU described by `md`.
    pub fn new(fmu: Box<dyn MeFmu>, md: &ModelDescription, options: &MeOptions) -> Result<Self> {
        let me = md.model_exchange.as_ref().ok_or_else(|| {
            Error::invalid(format!(
                "{}: the FMU has no <ModelExchange> element",
                fmu.name()
            ))
        })?;
        let mut state_vrs = Vec::new();
        let mut derivative_vrs = Vec::new();
        for d in &md.derivatives {
            let der = &md.variables[d.index - 1];
            // checked when parsed: a listed derivative names its state, in range
            let state = der
                .derivative
                .and_then(|s| md.variables.get(s as usize - 1))
                .ok_or_else(|| {
                    Error::invalid(format!(
                        "{}: derivative \"{}\" names no state",
                        fmu.name(),
                        der.name
                    ))
                })?;
            state_vrs.push(state.value_reference);
            derivative_vrs.push(der.value_reference);
        }
        let n = state_vrs.len();
        let nz = md.number_of_event_indicators;
        let directional = fmu.has_directional_derivative();
        Ok(MeInstance {
            fmu,
            options: *options,
            state_vrs,
            derivative_vrs,
            completed_step_needed: !me.completed_integrator_step_not_needed,
            directional,
            nz,
            model_tolerance: md.default_experiment.tolerance,
            rtol: DEFAULT_TOLERANCE,
            time: 0.0,
            x: vec![0.0; n],
            nominals: vec![1.0; n],
            z: vec![0.0; nz],
            next_time_event: None,
            saved: None,
            dense: VecDeque::new(),
            stop_time: None,
            inputs_changed: false,
            initialized: false,
            terminated: None,
            event_rows: options.event_rows.then(|| rows::EventRows::new(md)),
            stats: Statistics::default(),
        })
    }

    /// Whether `t` is reached by `time` (within rounding of the communication grid).
    fn due(t: f64, time: f64) -> bool {
        t <= time + 1e-12 * time.abs().max(1.0)
    }

    /// Read states, nominals and indicators after initialization or an event.
    fn read_continuous(&mut self, states: bool, nominals: bool) -> Result<()> {
        if states && !self.x.is_empty() {
            self.fmu.get_continuous_states(&mut self.x)?;
        }
        if nominals && !self.x.is_empty() {
            self.fmu
                .get_nominals_of_continuous_states(&mut self.nominals)?;
            for v in &mut self.nominals {
                // a zero or invalid nominal would make the absolute tolerance zero
                if !(v.is_finite() && *v > 0.0) {
                    *v = 1.0;
                }
            }
        }
        self.fmu.get_event_indicators(&mut self.z)
    }

    /// The event iteration (the FMU in event mode), then back to continuous-time mode.
    fn settle(&mut self) -> Result<()> {
        let out = events::iterate(&mut *self.fmu, self.time)?;
        self.stats.events += 1;
        self.saved = None;
        self.dense.clear();
        if out.terminate {
            self.terminated = Some(self.time);
            return Ok(());
        }
        if let Some(te) = out.next_time_event {
            if te.is_nan() || te <= self.time {
                return Err(Error::Fmu(format!(
                    "{}: {} gave nextEventTime = {te}, not after the event at t = {}",
                    self.fmu.name(),
                    self.fmu.update_call(),
                    self.time
                )));
            }
        }
        self.next_time_event = out.next_time_event;
        self.fmu.enter_continuous_time_mode()?;
        self.read_continuous(
            out.states_changed || !self.initialized,
            out.nominals_changed || !self.initialized,
        )
    }

    /// An event at `self.time` with states `self.x`.
    fn event(&mut self) -> Result<()> {
        self.fmu.set_time(self.time)?;
        if !self.x.is_empty() {
            self.fmu.set_continuous_states(&self.x)?;
        }
        if let Some(rows) = self.event_rows.as_mut() {
            rows.take(&mut *self.fmu, self.time)?;
        }
        self.fmu.enter_event_mode()?;
        self.settle()?;
        if self.terminated.is_none() {
            if let Some(rows) = self.event_rows.as_mut() {
                rows.take(&mut *self.fmu, self.time)?;
            }
        }
        Ok(())
    }

    /// Integrate to `t_end`, handling the events on the way.
    fn advance(&mut self, t: f64, t_end: f64) -> Result<StepResult> {
        if (t - self.time).abs() > 1e-9 * t.abs().max(1.0) {
            return Err(Error::invalid(format!(
                "{}: a step from t = {t}, but the model is at t = {}",
                self.fmu.name(),
                self.time
            )));
        }
        self.time = t;
        // inputs that changed value at t: the right-hand side jumped there, so the solver
        // restarts from the states at t (interpolated, when it had stepped past t), and it
        // stops exactly at t_end, where they will likely change again (a component in a
        // system); with inputs held, it steps past t_end and interpolates there
        let stop_at_end = self.inputs_changed;
        if self.inputs_changed {
            self.inputs_changed = false;
            self.saved = None;
            self.dense.clear();
        }
        loop {
            if let Some(te) = self.next_time_event {
                if Self::due(te, self.time) {
                    self.event()?;
                    if let Some(tt) = self.terminated {
                        return Ok(StepResult::Terminated(tt));
                    }
                    continue;
                }
            }
            if Self::due(t_end, self.time) {
                break;
            }
            let t_stop = match self.next_time_event {
                Some(te) if te < t_end => te,
                _ => t_end,
            };
            let end = if !self.dense.is_empty() {
                self.rest_of_step(t_stop)?
            } else {
                self.segment(t_stop, t_end - t, stop_at_end)?
            };
            match end {
                End::Reached => {}
                End::Event => {
                    self.event()?;
                    if let Some(tt) = self.terminated {
                        return Ok(StepResult::Terminated(tt));
                    }
                }
                End::Terminated => {
                    self.terminated = Some(self.time);
                    return Ok(StepResult::Terminated(self.time));
                }
            }
        }
        self.time = t_end;
        // leave the FMU at the communication point (the solver's last call may have been a
        // trial point), so that its outputs are read there
        self.fmu.set_time(self.time)?;
        if !self.x.is_empty() {
            self.fmu.set_continuous_states(&self.x)?;
        }
        Ok(StepResult::Completed)
    }

    /// One integration segment from `self.time` towards `t_stop`, ending there or at the
    /// first state or step event; `self.time` and `self.x` are where it ended. Unless
    /// `stop_at_end`, the adaptive solvers step past `t_stop` (up to the next time event or
    /// the stop time, which they land on) and the states at `t_stop` are the solver's
    /// interpolation; the rest of that step, and [`LOOKAHEAD_STEPS`] in all, are kept in
    /// `self.dense`.
    fn segment(&mut self, t_stop: f64, h: f64, stop_at_end: bool) -> Result<End> {
        let n = self.x.len();
        let nz = self.nz;
        let atol: Vec<f64> = self.nominals.iter().map(|v| v * self.rtol).collect();
        let x0 = self.x.clone();
        let t_limit = if stop_at_end {
            Some(t_stop)
        } else {
            [self.next_time_event, self.stop_time]
                .into_iter()
                .flatten()
                .reduce(f64::min)
                .map(|l| l.max(t_stop))
        };
        let seg = Segment {
            solver: self.options.solver,
            t0: self.time,
            x0: &x0,
            rtol: self.rtol,
            atol: &atol,
            t_stop,
            t_limit,
            h,
        };
        let completed_needed = self.completed_step_needed;
        let saved = self.saved.take();
        let z0 = self.z.clone();
        let ode = RefCell::new(Ode::new(
            &mut *self.fmu,
            &self.state_vrs,
            &self.derivative_vrs,
            self.directional,
        ));
        let tol = 1e-12 * t_stop.abs().max(1.0);
        let ((end, t, x, z, steps, dense), saved) = solver::integrate(&ode, &seg, saved, |s| {
            let mut ahead = VecDeque::new();
            let mut x = vec![0.0; n];
            let mut z = vec![0.0; nz];
            let mut z_prev = z0;
            loop {
                let reached = match s.step() {
                    Ok(r) => r,
                    Err(e) => return Err(ode.borrow_mut().failure_at(s.t(), &e)),
                };
                let (a, t) = (s.t_prev(), s.t());
                let mut o = ode.borrow_mut();
                if let Some(e) = o.failure.take() {
                    return Err(e);
                }
                if t > t_stop + tol {
                    // past the point: the piece of the step up to it now, the rest later
                    let d = Dense::of(s, n)
                        .map_err(|e| Error::Fmu(format!("interpolation at t = {t_stop}: {e}")))?;
                    d.eval(t_stop, &mut x);
                    let (tb, end) = commit(
                        &mut o,
                        (completed_needed, a, z_prev.as_slice()),
                        t_stop,
                        &mut x,
                        &mut z,
                        |tm, out| {
                            d.eval(tm, out);
                            Ok(())
                        },
                    )?;
                    if let Some(e) = end {
                        return Ok(((e, tb, x, z, s.steps(), ahead), false));
                    }
                    drop(o);
                    ahead.push_back(d);
                    // a few steps more, for the next points (committed when they are reached)
                    let mut last = reached;
                    while !last && ahead.len() < LOOKAHEAD_STEPS {
                        last = match s.step() {
                            Ok(r) => r,
                            Err(e) => return Err(ode.borrow_mut().failure_at(s.t(), &e)),
                        };
                        if let Some(e) = ode.borrow_mut().failure.take() {
                            return Err(e);
                        }
                        ahead.push_back(Dense::of(s, n).map_err(|e| {
                            Error::Fmu(format!("interpolation at t = {}: {e}", s.t()))
                        })?);
                    }
                    return Ok(((End::Reached, tb, x, z, s.steps(), ahead), true));
                }
                s.y(&mut x);
                let (tb, end) = commit(
                    &mut o,
                    (completed_needed, a, z_prev.as_slice()),
                    t,
                    &mut x,
                    &mut z,
                    |tm, out| {
                        s.interpolate(tm, out)
                            .map_err(|e| Error::Fmu(format!("interpolation at t = {tm}: {e}")))
                    },
                )?;
                if let Some(e) = end {
                    return Ok(((e, tb, x, z, s.steps(), ahead), false));
                }
                z_prev.copy_from_slice(&z);
                if reached || t >= t_stop - tol {
                    return Ok(((End::Reached, t, x, z, s.steps(), ahead), true));
                }
            }
        })?;
        self.stats.evaluations += ode.borrow().evaluations;
        self.stats.steps += steps;
        self.saved = saved;
        self.dense = dense;
        self.time = t;
        self.x = x;
        self.z = z;
        Ok(end)
    }

    /// Commit the rest of the step the solver took past `self.time` (`self.dense`), up to
    /// `t_stop` when the step goes beyond it: no solver is needed, the states come from the
    /// step's dense output.
    fn rest_of_step(&mut self, t_stop: f64) -> Result<End> {
        let Some(d) = self.dense.front() else {
            return Ok(End::Reached);
        };
        let whole = d.t1() <= t_stop + 1e-12 * t_stop.abs().max(1.0);
        let b = if whole { d.t1() } else { t_stop };
        let mut x = vec![0.0; self.x.len()];
        let mut z = vec![0.0; self.nz];
        d.eval(b, &mut x);
        let mut ode = Ode::new(
            &mut *self.fmu,
            &self.state_vrs,
            &self.derivative_vrs,
            self.directional,
        );
        let (tb, end) = commit(
            &mut ode,
            (self.completed_step_needed, self.time, self.z.as_slice()),
            b,
            &mut x,
            &mut z,
            |tm, out| {
                d.eval(tm, out);
                Ok(())
            },
        )?;
        self.time = tb;
        self.x = x;
        self.z = z;
        match end {
            None => {
                if whole {
                    self.dense.pop_front();
                }
                Ok(End::Reached)
            }
            Some(e) => {
                self.dense.clear();
                self.saved = None;
                Ok(e)
            }
        }
    }

    /// Note whether setting `values` changes an input (the right-hand side jumps: the solver
    /// restarts). They are compared with the FMU's, so that an input set again to the value
    /// it has (a system sets every connected input at every point) costs nothing.
    fn input_set<T: PartialEq + Clone + Default>(
        &mut self,
        values: &[T],
        get: impl FnOnce(&mut dyn MeFmu, &mut [T]) -> Result<()>,
    ) {
        if !self.initialized || self.inputs_changed {
            return;
        }
        let mut now = vec![T::default(); values.len()];
        if get(&mut *self.fmu, &mut now).map_or(true, |()| now.as_slice() != values) {
            self.inputs_changed = true;
        }
    }
}

/// Commit the piece (a, b] of an accepted step to the FMU (FMI 2.0 3.2.2, after an
/// integrator step): the state events in it, located on `interp` (the step's dense output),
/// then fmi2CompletedIntegratorStep at its end. `x` holds the states at `b` and `z_a` the
/// indicators at `a`; on return `x` and `z` are those where the piece ended (`b`, or just
/// past a state event), the FMU is set there when an event or the FMU needs it, and the
/// time is returned with why the piece ended early (None: it did not).
fn commit(
    o: &mut Ode<'_>,
    (completed_needed, a, z_a): (bool, f64, &[f64]),
    b: f64,
    x: &mut [f64],
    z: &mut [f64],
    mut interp: impl FnMut(f64, &mut [f64]) -> Result<()>,
) -> Result<(f64, Option<End>)> {
    if !z.is_empty() {
        o.indicators(b, x, z)?;
        if events::any_crossed(z_a, z) {
            let mut xi = vec![0.0; x.len()];
            let (te, ze) = events::locate(a, z_a, b, z, |tm, zm| {
                interp(tm, &mut xi)?;
                o.indicators(tm, &xi, zm)
            })?;
            interp(te, x)?;
            o.set(te, x)?;
            z.copy_from_slice(&ze);
            return Ok((te, Some(End::Event)));
        }
    }
    if completed_needed {
        if z.is_empty() {
            o.set(b, x)?;
        }
        let ev = o.fmu.completed_integrator_step()?;
        if ev.terminate_simulation {
            return Ok((b, Some(End::Terminated)));
        }
        if ev.enter_event_mode {
            return Ok((b, Some(End::Event)));
        }
    }
    Ok((b, None))
}

/// How a segment ended.
enum End {
    Reached,
    Event,
    Terminated,
}

impl Instance for MeInstance {
    fn name(&self) -> &str {
        self.fmu.name()
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<()> {
        self.stop_time = stop;
        self.rtol = tolerance
            .or(self.model_tolerance)
            .filter(|t| t.is_finite() && *t > 0.0)
            .unwrap_or(DEFAULT_TOLERANCE);
        self.time = start;
        self.fmu.setup_experiment(tolerance, start, stop)
    }

    fn enter_initialization_mode(&mut self) -> Result<()> {
        self.fmu.enter_initialization_mode()
    }

    /// FMI 2.0 and 3.0 ME: initialization ends in event mode; the event iteration there
    /// settles the discrete states before integration starts.
    fn exit_initialization_mode(&mut self) -> Result<()> {
        self.fmu.exit_initialization_mode()?;
        self.fmu.check_sizes(self.x.len(), self.nz)?;
        self.settle()?;
        self.stats.events -= 1; // the initial iteration is no event
        self.initialized = true;
        Ok(())
    }

    fn terminate(&mut self) -> Result<()> {
        log::debug!(
            "{}: Model Exchange with {}: {} steps, {} derivative evaluations, {} events",
            self.fmu.name(),
            self.options.solver,
            self.stats.steps,
            self.stats.evaluations,
            self.stats.events
        );
        self.fmu.terminate()
    }

    fn reset(&mut self) -> Result<()> {
        self.fmu.reset()?;
        self.saved = None;
        self.dense.clear();
        self.initialized = false;
        self.terminated = None;
        self.next_time_event = None;
        self.inputs_changed = false;
        self.stats = Statistics::default();
        Ok(())
    }

    fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<()> {
        if self.event_rows.as_ref().is_some_and(|r| r.real(vr, out)) {
            return Ok(());
        }
        self.fmu.get_real(vr, out)
    }
    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        self.input_set(values, |f, now| f.get_real(vr, now));
        self.fmu.set_real(vr, values)
    }
    fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<()> {
        if self.event_rows.as_ref().is_some_and(|r| r.integer(vr, out)) {
            return Ok(());
        }
        self.fmu.get_integer(vr, out)
    }
    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<()> {
        self.input_set(values, |f, now| f.get_integer(vr, now));
        self.fmu.set_integer(vr, values)
    }
    fn get_boolean(&mut self, vr: &[u32], out: &mut [bool]) -> Result<()> {
        if self.event_rows.as_ref().is_some_and(|r| r.boolean(vr, out)) {
            return Ok(());
        }
        self.fmu.get_boolean(vr, out)
    }
    fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Result<()> {
        self.input_set(values, |f, now| f.get_boolean(vr, now));
        self.fmu.set_boolean(vr, values)
    }
    fn get_string(&mut self, vr: &[u32], out: &mut [String]) -> Result<()> {
        self.fmu.get_string(vr, out)
    }
    fn set_string(&mut self, vr: &[u32], values: &[String]) -> Result<()> {
        self.input_set(values, |f, now| f.get_string(vr, now));
        self.fmu.set_string(vr, values)
    }

    fn extra_rows(&self) -> usize {
        self.event_rows.as_ref().map_or(0, |r| r.len())
    }
    fn replay_extra_row(&mut self, k: Option<usize>) -> f64 {
        self.event_rows.as_mut().map_or(f64::NAN, |r| r.replay(k))
    }
    fn clear_extra_rows(&mut self) {
        if let Some(r) = self.event_rows.as_mut() {
            r.clear();
        }
    }

    fn do_step(&mut self, t: f64, h: f64) -> StepOutcome {
        if let Some(tt) = self.terminated {
            return Ok(StepResult::Terminated(tt));
        }
        let site = self.fmu.step_site().is_some();
        if let Some(site) = self.fmu.step_site() {
            crate::crash::at_time(site, t);
        }
        let r = self.advance(t, t + h);
        if site {
            crate::crash::leave();
        }
        r.map_err(Box::new)
    }
}
