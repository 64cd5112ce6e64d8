//! One FMU instance: the FMI 2.0 Co-Simulation state machine and argument checks, in safe
//! Rust. The C ABI layer (`abi.rs`) only turns pointers into slices and calls in here.
//! The Model Exchange part (its modes and functions) is in `instance/me.rs`, the variable
//! accessors (`fmi2Get*`/`fmi2Set*`) in `instance/access.rs`, the FMU state (snapshots, tags,
//! serialization) in `instance/state.rs`.

mod access;
mod me;
mod state;

pub use state::Snapshot;
pub(crate) use state::StateBox;

use crate::ffi::Status;
use crate::logger::Logger;
use crate::model::{Context, Model, StepOutcome};
use crate::variables::{continuous_states, ContinuousState};
use serde::{Deserialize, Serialize};
use std::collections::HashSet;
use std::ffi::CString;

/// The states of FMI 2.0 CS (section 4.2.4) and ME (section 3.2.3). `StepInProgress`/
/// `StepCanceled` never occur: these FMUs step synchronously.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    /// Model Exchange: after initialization and `fmi2EnterEventMode`.
    EventMode,
    /// Model Exchange: between `fmi2EnterContinuousTimeMode` and the next event.
    ContinuousTimeMode,
}

use State::*;

/// Where each call is allowed (the Reference FMUs' masks; the ME-only ones in `instance/me.rs`).
pub(crate) mod allowed {
    use super::State::{self, *};
    pub const FREE_RESET_STATE: &[State] = &[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
        EventMode,
        ContinuousTimeMode,
    ];
    pub const SET_DEBUG_LOGGING: &[State] = FREE_RESET_STATE;
    pub const SETUP_EXPERIMENT: &[State] = &[Instantiated];
    pub const ENTER_INIT: &[State] = &[Instantiated];
    pub const EXIT_INIT: &[State] = &[InitializationMode];
    pub const TERMINATE: &[State] = &[StepComplete, StepFailed, EventMode, ContinuousTimeMode];
    pub const GET: &[State] = &[
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
        EventMode,
        ContinuousTimeMode,
    ];
    pub const SET: &[State] = &[
        Instantiated,
        InitializationMode,
        StepComplete,
        EventMode,
        ContinuousTimeMode,
    ];
    pub const INPUT_DERIVATIVES: &[State] = &[Instantiated, InitializationMode, StepComplete];
    pub const OUTPUT_DERIVATIVES: &[State] = &[StepComplete, StepFailed, Terminated, Error];
    pub const DO_STEP: &[State] = &[StepComplete];
    pub const GET_STATUS: &[State] = &[StepComplete, StepFailed, Terminated];
}

pub struct Instance<M: Model> {
    pub(crate) logger: Logger,
    guid: String,
    pub(crate) state: State,
    model: M,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    tolerance: Option<f64>,
    /// Parameters or inputs changed since outputs were last computed.
    dirty: bool,
    /// The model asked to end the simulation (`fmi2Terminated` status).
    terminated: bool,
    /// Keeps the strings handed out by `fmi2GetString` alive until the next call.
    strings: Vec<CString>,
    /// The addresses of the live FMU states this instance created (`fmi2GetFMUstate`,
    /// `fmi2DeSerializeFMUstate`): any other pointer is refused before it is touched.
    pub(crate) states: HashSet<usize>,
    /// Instantiated as `fmi2ModelExchange`: initialization ends in Event Mode, no `fmi2DoStep`.
    model_exchange: bool,
    /// The continuous states (Model Exchange), from the declaration.
    continuous: Vec<ContinuousState>,
}

impl<M: Model> Instance<M> {
    pub(crate) fn new(logger: Logger, guid: String, model_exchange: bool) -> Self {
        Instance {
            logger,
            guid,
            state: Instantiated,
            model: M::from_start_values(),
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            dirty: true,
            terminated: false,
            strings: Vec::new(),
            states: HashSet::new(),
            model_exchange,
            continuous: continuous_states::<M>(),
        }
    }

    pub fn model(&self) -> &M {
        &self.model
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    /// Log `function: message` as an error and return `fmi2Error`; the state is kept
    /// (a refused call changes nothing).
    pub(crate) fn refuse(&self, function: &str, message: impl AsRef<str>) -> Status {
        self.logger
            .error(&format!("{function}: {}", message.as_ref()));
        Status::Error
    }

    /// Log an error of the model and move to the Error state.
    pub(crate) fn fail(&mut self, function: &str, message: impl AsRef<str>) -> Status {
        self.state = Error;
        self.refuse(function, message)
    }

    pub(crate) fn check_state(&self, function: &str, allowed: &[State]) -> Result<(), Status> {
        if allowed.contains(&self.state) {
            Ok(())
        } else {
            let names: Vec<String> = allowed.iter().map(|s| format!("{s:?}")).collect();
            Err(self.refuse(
                function,
                format!(
                    "not allowed in state {:?} (allowed in: {})",
                    self.state,
                    names.join(", ")
                ),
            ))
        }
    }

    fn context(&self) -> (Option<f64>, f64, Option<f64>) {
        (self.tolerance, self.start_time, self.stop_time)
    }

    fn with_context<R>(&mut self, f: impl FnOnce(&mut M, &Context) -> R) -> R {
        let (tolerance, start_time, stop_time) = self.context();
        let logger = &self.logger;
        let log = |m: &str| logger.event(m);
        let ctx = Context {
            tolerance,
            start_time,
            stop_time,
            log: &log,
        };
        f(&mut self.model, &ctx)
    }

    /// Bring outputs and calculated parameters up to date before they are read.
    fn refresh(&mut self, function: &str) -> Result<(), Status> {
        if !self.dirty {
            return Ok(());
        }
        match self.state {
            InitializationMode => {
                if let Err(e) = self.model.validate() {
                    return Err(self.refuse(function, e));
                }
                if let Err(e) = self.with_context(|m, ctx| m.initialize(ctx)) {
                    return Err(self.fail(function, e));
                }
            }
            StepComplete | EventMode | ContinuousTimeMode => {
                let t = self.time;
                self.model.update_outputs(t);
            }
            _ => return Ok(()),
        }
        self.dirty = false;
        Ok(())
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        const F: &str = "fmi2SetDebugLogging";
        if let Err(s) = self.check_state(F, allowed::SET_DEBUG_LOGGING) {
            return s;
        }
        match self.logger.set_debug(on, categories) {
            Ok(()) => Status::Ok,
            Err(e) => self.refuse(F, e),
        }
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Status {
        const F: &str = "fmi2SetupExperiment";
        self.logger.call(|| {
            format!("{F}(tolerance={tolerance:?}, startTime={start_time}, stopTime={stop_time:?})")
        });
        if let Err(s) = self.check_state(F, allowed::SETUP_EXPERIMENT) {
            return s;
        }
        if !start_time.is_finite() {
            return self.refuse(F, format!("startTime = {start_time} is not finite"));
        }
        if let Some(t) = tolerance {
            if !(t.is_finite() && t > 0.0) {
                return self.refuse(F, format!("tolerance = {t} must be finite and > 0"));
            }
        }
        if let Some(stop) = stop_time {
            if !(stop.is_finite() && stop >= start_time) {
                return self.refuse(
                    F,
                    format!("stopTime = {stop} must be finite and >= startTime = {start_time}"),
                );
            }
        }
        self.tolerance = tolerance;
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.time = start_time;
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        const F: &str = "fmi2EnterInitializationMode";
        self.logger.call(|| F.to_string());
        if let Err(s) = self.check_state(F, allowed::ENTER_INIT) {
            return s;
        }
        self.state = InitializationMode;
        self.dirty = true;
        Status::Ok
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        const F: &str = "fmi2ExitInitializationMode";
        self.logger.call(|| F.to_string());
        if let Err(s) = self.check_state(F, allowed::EXIT_INIT) {
            return s;
        }
        // Always recompute: initialization is final only here.
        self.dirty = true;
        if let Err(s) = self.refresh(F) {
            return s;
        }
        self.state = if self.model_exchange {
            EventMode
        } else {
            StepComplete
        };
        self.logger
            .event(&format!("initialized at t = {}", self.time));
        Status::Ok
    }

    pub fn terminate(&mut self) -> Status {
        const F: &str = "fmi2Terminate";
        self.logger.call(|| F.to_string());
        if let Err(s) = self.check_state(F, allowed::TERMINATE) {
            return s;
        }
        self.state = Terminated;
        self.logger
            .event(&format!("terminated at t = {}", self.time));
        Status::Ok
    }

    pub fn reset(&mut self) -> Status {
        const F: &str = "fmi2Reset";
        self.logger.call(|| F.to_string());
        if let Err(s) = self.check_state(F, allowed::FREE_RESET_STATE) {
            return s;
        }
        self.model = M::from_start_values();
        self.state = Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.tolerance = None;
        self.dirty = true;
        self.terminated = false;
        Status::Ok
    }

    pub fn do_step(&mut self, current: f64, step: f64) -> Status {
        const F: &str = "fmi2DoStep";
        self.logger.call(|| {
            format!("{F}(currentCommunicationPoint={current}, communicationStepSize={step})")
        });
        if let Err(s) = self.check_state(F, allowed::DO_STEP) {
            return s;
        }
        if !(step.is_finite() && step > 0.0) {
            return self.refuse(
                F,
                format!("communicationStepSize = {step} must be finite and > 0"),
            );
        }
        // The FMU cannot jump in time: the master must continue where the last step ended.
        let slack = 1e-9 * self.time.abs().max(step).max(1e-3);
        if !current.is_finite() || (current - self.time).abs() > slack {
            return self.refuse(
                F,
                format!(
                    "currentCommunicationPoint = {current} but this instance is at t = {}",
                    self.time
                ),
            );
        }
        let end = current + step;
        if let Some(stop) = self.stop_time {
            if end > stop + 1e-9 * stop.abs().max(step).max(1e-3) {
                return self.refuse(
                    F,
                    format!("a step to t = {end} goes beyond stopTime = {stop}"),
                );
            }
        }
        let result = self.with_context(|m, ctx| m.do_step(ctx, current, step));
        match result {
            Ok(StepOutcome::Completed) => {
                self.time = end;
                self.dirty = false;
                Status::Ok
            }
            Ok(StepOutcome::Terminate(reason)) => {
                self.time = end;
                self.dirty = false;
                self.terminated = true;
                self.state = StepFailed;
                self.logger
                    .warning(&format!("{F}: simulation ends at t = {end}: {reason}"));
                Status::Discard
            }
            Err(e) => self.fail(F, format!("step from t = {current} failed: {e}")),
        }
    }

    pub fn last_successful_time(&self) -> f64 {
        self.time
    }

    pub fn terminated(&self) -> bool {
        self.terminated
    }
}
