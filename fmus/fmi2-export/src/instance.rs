//! One FMU instance: the FMI 2.0 Co-Simulation state machine and argument checks, in safe
//! Rust. The C ABI layer (`abi.rs`) only turns pointers into slices and calls in here.
//! The Model Exchange part (its modes and functions) is in `instance/me.rs`.

mod me;

use crate::ffi::Status;
use crate::logger::Logger;
use crate::model::{Context, Model, StepOutcome};
use crate::variables::{continuous_states, Causality, ContinuousState, VarType, VariableInfo};
use fmi_standard::fmi2::Phase;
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

/// The FMU state saved by `fmi2GetFMUstate` and serialized by `fmi2SerializeFMUstate`.
#[derive(Clone, Serialize, Deserialize)]
pub struct Snapshot<M> {
    model: M,
    state: State,
    time: f64,
    dirty: bool,
    terminated: bool,
}

/// Serialized FMU states start with this magic, the format version, the model identifier
/// and the GUID (each length-prefixed), so another FMU's bytes are refused.
const SNAPSHOT_MAGIC: &[u8; 6] = b"FMI2RS";
/// The version of the serialized format (and of the in-memory state tag).
const STATE_FORMAT_VERSION: u16 = 2;
/// The first word of every in-memory FMU state of this core.
const STATE_MAGIC: u64 = u64::from_le_bytes(*b"vdcFMUst");

/// What an `fmi2FMUstate` of this core points to: a tag, checked before the snapshot is used,
/// then the snapshot.
#[repr(C)]
pub(crate) struct StateBox<M> {
    tag: StateTag,
    pub(crate) snap: Snapshot<M>,
}

/// The type, version and size of a state; a state of another model (or of this model built
/// differently) has another tag.
#[repr(C)]
#[derive(Clone, Copy, PartialEq, Eq)]
struct StateTag {
    magic: u64,
    /// FNV-1a of the model identifier and the GUID.
    model: u64,
    version: u32,
    size: u32,
}

fn fnv1a(parts: &[&[u8]]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for part in parts {
        for &b in part.iter().chain(std::iter::once(&0xff)) {
            h ^= b as u64;
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    }
    h
}

impl<M: Model> StateBox<M> {
    fn tag(guid: &str) -> StateTag {
        StateTag {
            magic: STATE_MAGIC,
            model: fnv1a(&[M::MODEL_IDENTIFIER.as_bytes(), guid.as_bytes()]),
            version: STATE_FORMAT_VERSION as u32,
            size: std::mem::size_of::<StateBox<M>>() as u32,
        }
    }
}

/// Appends `bytes` with a u16 length prefix.
fn put_field(out: &mut Vec<u8>, bytes: &[u8]) {
    out.extend_from_slice(&(bytes.len().min(u16::MAX as usize) as u16).to_le_bytes());
    out.extend_from_slice(&bytes[..bytes.len().min(u16::MAX as usize)]);
}

/// Takes a u16-length-prefixed field from the front of `bytes`.
fn take_field<'a>(bytes: &mut &'a [u8]) -> Option<&'a [u8]> {
    let (len, rest) = bytes.split_first_chunk::<2>()?;
    let len = u16::from_le_bytes(*len) as usize;
    let field = rest.get(..len)?;
    *bytes = &rest[len..];
    Some(field)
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

/// Where a value reference points: its index in the table and its declaration.
fn lookup<M: Model>(vr: u32) -> Option<(usize, &'static VariableInfo)> {
    let index = (vr as usize).checked_sub(1)?;
    M::variables().get(index).map(|v| (index, v))
}

#[inline]
fn family_is_real(ty: &VarType) -> bool {
    matches!(ty, VarType::Real)
}

#[inline]
fn same_family(a: &VarType, b: &VarType) -> bool {
    a.family() == b.family()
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

    /// Check a whole `fmi2Set*` request before changing anything, so a refused call sets nothing.
    fn check_set(&self, function: &str, vrs: &[u32], family: VarType) -> Result<bool, Status> {
        self.check_state(function, allowed::SET)?;
        let mut parameters = false;
        for &vr in vrs {
            let Some((_, info)) = lookup::<M>(vr) else {
                return Err(self.refuse(
                    function,
                    format!(
                        "unknown value reference {vr} (this FMU has 1..={})",
                        M::variables().len()
                    ),
                ));
            };
            if !same_family(&info.ty, &family) {
                return Err(self.refuse(
                    function,
                    format!(
                        "value reference {vr} is \"{}\", a {} variable, not {}",
                        info.name,
                        info.ty.fmi_name(),
                        family.fmi_name()
                    ),
                ));
            }
            let phase = match self.state {
                Instantiated => Phase::Instantiated,
                InitializationMode => Phase::InitializationMode,
                _ => Phase::StepMode,
            };
            if !info.settable(phase) {
                return Err(self.refuse(
                    function,
                    format!(
                        "\"{}\" ({:?}, {:?}) cannot be set in state {:?}",
                        info.name,
                        info.causality,
                        info.variability(),
                        self.state
                    ),
                ));
            }
            // FMI 2.0 ME: in Continuous-Time Mode only continuous inputs change
            if self.state == ContinuousTimeMode
                && !(info.causality == Causality::Input && family_is_real(&info.ty))
            {
                return Err(self.refuse(
                    function,
                    format!(
                        "\"{}\" ({:?}) cannot be set in ContinuousTimeMode (only continuous inputs; enter Event Mode first)",
                        info.name, info.causality
                    ),
                ));
            }
            parameters |= info.causality == Causality::Parameter;
        }
        Ok(parameters)
    }

    /// After new parameter values between steps: keep them only if the model accepts them.
    fn commit_set(&mut self, function: &str, backup: Option<M>) -> Status {
        self.dirty = true;
        if let Some(backup) = backup {
            if let Err(e) = self.model.validate() {
                self.model = backup;
                return self.refuse(function, e);
            }
        }
        Status::Ok
    }

    fn backup_if(&self, parameters: bool) -> Option<M> {
        (parameters && matches!(self.state, StepComplete | EventMode)).then(|| self.model.clone())
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        const F: &str = "fmi2SetReal";
        let parameters = match self.check_set(F, vrs, VarType::Real) {
            Ok(p) => p,
            Err(s) => return s,
        };
        for (&vr, &v) in vrs.iter().zip(values) {
            let (_, info) = lookup::<M>(vr).expect("checked");
            if !v.is_finite() {
                return self.refuse(
                    F,
                    format!("\"{}\" = {v} refused: values must be finite", info.name),
                );
            }
            if info.min.is_some_and(|min| v < min) || info.max.is_some_and(|max| v > max) {
                return self.refuse(
                    F,
                    format!(
                        "\"{}\" = {v} is outside its range [{}, {}]",
                        info.name,
                        info.min.unwrap_or(f64::NEG_INFINITY),
                        info.max.unwrap_or(f64::INFINITY)
                    ),
                );
            }
        }
        let backup = self.backup_if(parameters);
        for (&vr, &v) in vrs.iter().zip(values) {
            self.model.set_real(vr as usize - 1, v);
        }
        self.commit_set(F, backup)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        const F: &str = "fmi2SetInteger";
        let parameters = match self.check_set(F, vrs, VarType::Integer) {
            Ok(p) => p,
            Err(s) => return s,
        };
        for (&vr, &v) in vrs.iter().zip(values) {
            let (_, info) = lookup::<M>(vr).expect("checked");
            let out_of_range = match info.ty {
                VarType::Enumeration(e) => e.item(v).is_none(),
                _ => {
                    info.min.is_some_and(|min| (v as f64) < min)
                        || info.max.is_some_and(|max| (v as f64) > max)
                }
            };
            if out_of_range {
                return self.refuse(F, format!("\"{}\" = {v} is out of range", info.name));
            }
        }
        let backup = self.backup_if(parameters);
        for (&vr, &v) in vrs.iter().zip(values) {
            self.model.set_integer(vr as usize - 1, v);
        }
        self.commit_set(F, backup)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Status {
        const F: &str = "fmi2SetBoolean";
        let parameters = match self.check_set(F, vrs, VarType::Boolean) {
            Ok(p) => p,
            Err(s) => return s,
        };
        let backup = self.backup_if(parameters);
        for (&vr, &v) in vrs.iter().zip(values) {
            self.model.set_boolean(vr as usize - 1, v);
        }
        self.commit_set(F, backup)
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Status {
        const F: &str = "fmi2SetString";
        let parameters = match self.check_set(F, vrs, VarType::String) {
            Ok(p) => p,
            Err(s) => return s,
        };
        let backup = self.backup_if(parameters);
        for (&vr, &v) in vrs.iter().zip(values) {
            self.model.set_string(vr as usize - 1, v);
        }
        self.commit_set(F, backup)
    }

    /// Common part of every `fmi2Get*`: state, freshness, and each value reference's type.
    fn check_get(&mut self, function: &str, vrs: &[u32], family: VarType) -> Result<(), Status> {
        self.check_state(function, allowed::GET)?;
        for &vr in vrs {
            match lookup::<M>(vr) {
                None => {
                    return Err(self.refuse(
                        function,
                        format!(
                            "unknown value reference {vr} (this FMU has 1..={})",
                            M::variables().len()
                        ),
                    ))
                }
                Some((_, info)) if !same_family(&info.ty, &family) => {
                    return Err(self.refuse(
                        function,
                        format!(
                            "value reference {vr} is \"{}\", a {} variable, not {}",
                            info.name,
                            info.ty.fmi_name(),
                            family.fmi_name()
                        ),
                    ))
                }
                _ => {}
            }
        }
        self.refresh(function)?;
        self.model.outputs_requested(vrs);
        Ok(())
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        if let Err(s) = self.check_get("fmi2GetReal", vrs, VarType::Real) {
            return s;
        }
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = self.model.get_real(vr as usize - 1).expect("checked");
        }
        Status::Ok
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        if let Err(s) = self.check_get("fmi2GetInteger", vrs, VarType::Integer) {
            return s;
        }
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = self.model.get_integer(vr as usize - 1).expect("checked");
        }
        Status::Ok
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Status {
        if let Err(s) = self.check_get("fmi2GetBoolean", vrs, VarType::Boolean) {
            return s;
        }
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = self.model.get_boolean(vr as usize - 1).expect("checked");
        }
        Status::Ok
    }

    /// The returned pointers stay valid until the next `fmi2GetString` on this instance.
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<&[CString], Status> {
        self.check_get("fmi2GetString", vrs, VarType::String)?;
        self.strings.clear();
        for &vr in vrs {
            let s = self.model.get_string(vr as usize - 1).expect("checked");
            self.strings
                .push(CString::new(s.replace('\0', " ")).expect("no NUL"));
        }
        Ok(&self.strings)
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

    pub fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            model: self.model.clone(),
            state: self.state,
            time: self.time,
            dirty: self.dirty,
            terminated: self.terminated,
        }
    }

    pub fn restore(&mut self, s: &Snapshot<M>) {
        self.model = s.model.clone();
        self.state = s.state;
        self.time = s.time;
        self.dirty = s.dirty;
        self.terminated = s.terminated;
    }

    /// A new tagged state holding `snap` (the caller registers its address).
    pub(crate) fn new_state(&self, snap: Snapshot<M>) -> Box<StateBox<M>> {
        Box::new(StateBox {
            tag: StateBox::<M>::tag(&self.guid),
            snap,
        })
    }

    /// `Err(message)` unless `b` carries this model's tag (type, version and size).
    pub(crate) fn check_tag(&self, b: &StateBox<M>) -> Result<(), String> {
        if b.tag == StateBox::<M>::tag(&self.guid) {
            Ok(())
        } else {
            Err(format!(
                "the FMUstate is not a state of {} (type, version or size tag mismatch)",
                M::MODEL_IDENTIFIER
            ))
        }
    }

    pub fn serialize(&self, s: &Snapshot<M>) -> Result<Vec<u8>, String> {
        let mut out = SNAPSHOT_MAGIC.to_vec();
        out.extend_from_slice(&STATE_FORMAT_VERSION.to_le_bytes());
        put_field(&mut out, M::MODEL_IDENTIFIER.as_bytes());
        put_field(&mut out, self.guid.as_bytes());
        postcard::to_extend(s, out).map_err(|e| format!("cannot serialize the FMU state: {e}"))
    }

    /// Decode serialized bytes and check them as `fmi2SetReal` checks values: every Real
    /// finite, the model's own `validate` on the parameters.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot<M>, String> {
        let not_ours = |what: String| {
            format!(
                "the bytes are not a serialized state of {} (GUID {}): {what}",
                M::MODEL_IDENTIFIER,
                self.guid
            )
        };
        let Some(mut rest) = bytes.strip_prefix(SNAPSHOT_MAGIC.as_slice()) else {
            return Err(not_ours("no FMI2RS header".into()));
        };
        let Some((version, tail)) = rest.split_first_chunk::<2>() else {
            return Err(not_ours("truncated header".into()));
        };
        let version = u16::from_le_bytes(*version);
        if version != STATE_FORMAT_VERSION {
            return Err(not_ours(format!(
                "format version {version}, this FMU writes {STATE_FORMAT_VERSION}"
            )));
        }
        rest = tail;
        let (Some(model), Some(guid)) = (take_field(&mut rest), take_field(&mut rest)) else {
            return Err(not_ours("truncated header".into()));
        };
        if model != M::MODEL_IDENTIFIER.as_bytes() || guid != self.guid.as_bytes() {
            return Err(not_ours(format!(
                "they are of model {} (GUID {})",
                String::from_utf8_lossy(model),
                String::from_utf8_lossy(guid)
            )));
        }
        let (snap, extra): (Snapshot<M>, _) = postcard::take_from_bytes(rest)
            .map_err(|e| format!("corrupt serialized FMU state: {e}"))?;
        if !extra.is_empty() {
            return Err(format!(
                "corrupt serialized FMU state: {} bytes after its end",
                extra.len()
            ));
        }
        if !snap.time.is_finite() {
            return Err(format!(
                "serialized FMU state refused: time = {} is not finite",
                snap.time
            ));
        }
        for (index, info) in M::variables().iter().enumerate() {
            if let Some(v) = snap.model.get_real(index) {
                if !v.is_finite() {
                    return Err(format!(
                        "serialized FMU state refused: \"{}\" = {v}: values must be finite",
                        info.name
                    ));
                }
            }
        }
        // before initialization ends, parameters may still be invalid: fmi2ExitInitializationMode
        // checks them
        if !matches!(snap.state, Instantiated | InitializationMode) {
            snap.model
                .validate()
                .map_err(|e| format!("serialized FMU state refused: {e}"))?;
        }
        Ok(snap)
    }
}
