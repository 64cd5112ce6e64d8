//! The Model Exchange part of an instance (FMI 2.0, section 3): Event Mode, Continuous-Time
//! Mode and the functions that move the continuous states. The states and derivatives are
//! the variables the declaration names (`derivative_of`): setting the states sets those
//! fields, and the derivatives are read after `Model::update_outputs` at the current time,
//! so the importer's solver integrates the same equations as the model's own `fmi2DoStep`.

use super::State::{self, *};
use super::{Instance, Model};
use crate::ffi::Status;

/// Where each Model Exchange call is allowed (the Reference FMUs' masks).
mod allowed {
    use super::State::{self, *};
    pub const ENTER_EVENT_MODE: &[State] = &[EventMode, ContinuousTimeMode];
    pub const NEW_DISCRETE_STATES: &[State] = &[EventMode];
    pub const ENTER_CONTINUOUS_TIME_MODE: &[State] = &[EventMode];
    pub const COMPLETED_INTEGRATOR_STEP: &[State] = &[ContinuousTimeMode];
    pub const SET_TIME: &[State] = &[EventMode, ContinuousTimeMode];
    pub const SET_CONTINUOUS_STATES: &[State] = &[ContinuousTimeMode];
    pub const GET_DERIVATIVES: &[State] = &[
        InitializationMode,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ];
    pub const GET_NOMINALS: &[State] = &[
        Instantiated,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ];
}

/// What `fmi2NewDiscreteStates` reports (`fmi2EventInfo`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EventInfo {
    pub new_discrete_states_needed: bool,
    pub terminate_simulation: bool,
    pub nominals_of_continuous_states_changed: bool,
    pub values_of_continuous_states_changed: bool,
    pub next_event_time: Option<f64>,
}

impl<M: Model> Instance<M> {
    /// Whether the model declares continuous states (it exports Model Exchange).
    pub fn number_of_states(&self) -> usize {
        self.continuous.len()
    }

    /// Instantiated as `fmi2ModelExchange` (or with `fmi3InstantiateModelExchange`).
    pub(crate) fn is_model_exchange(&self) -> bool {
        self.model_exchange
    }

    /// The Model Exchange functions need an instance made for Model Exchange.
    pub(crate) fn check_model_exchange(&self, function: &str) -> Result<(), Status> {
        if self.model_exchange {
            Ok(())
        } else {
            Err(self.refuse(
                function,
                "a Model Exchange function, but this instance was instantiated as fmi2CoSimulation",
            ))
        }
    }

    fn check_me(&self, function: &str, allowed: &[State]) -> Result<(), Status> {
        self.check_model_exchange(function)?;
        self.check_state(function, allowed)
    }

    /// The arrays of states, derivatives and nominals have exactly nx elements.
    fn check_nx(&self, function: &str, what: &str, nx: usize) -> Result<(), Status> {
        let expected = self.continuous.len();
        if nx == expected {
            Ok(())
        } else {
            Err(self.refuse(
                function,
                format!(
                    "{what} = {nx}, but {} has {expected} continuous states",
                    M::MODEL_IDENTIFIER
                ),
            ))
        }
    }

    pub fn enter_event_mode(&mut self) -> Status {
        const F: &str = "fmi2EnterEventMode";
        self.logger.call(|| F.to_string());
        if let Err(s) = self.check_me(F, allowed::ENTER_EVENT_MODE) {
            return s;
        }
        self.state = EventMode;
        Status::Ok
    }

    /// No discrete states and no time or state events: the iteration ends at once.
    pub fn new_discrete_states(&mut self) -> Result<EventInfo, Status> {
        const F: &str = "fmi2NewDiscreteStates";
        self.logger.call(|| F.to_string());
        self.check_me(F, allowed::NEW_DISCRETE_STATES)?;
        Ok(EventInfo {
            terminate_simulation: self.terminated,
            ..EventInfo::default()
        })
    }

    pub fn enter_continuous_time_mode(&mut self) -> Status {
        const F: &str = "fmi2EnterContinuousTimeMode";
        self.logger.call(|| F.to_string());
        if let Err(s) = self.check_me(F, allowed::ENTER_CONTINUOUS_TIME_MODE) {
            return s;
        }
        self.state = ContinuousTimeMode;
        Status::Ok
    }

    /// (enterEventMode, terminateSimulation): neither, the models have no step events.
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), Status> {
        const F: &str = "fmi2CompletedIntegratorStep";
        self.logger.call(|| F.to_string());
        self.check_me(F, allowed::COMPLETED_INTEGRATOR_STEP)?;
        Ok((false, self.terminated))
    }

    pub fn set_time(&mut self, time: f64) -> Status {
        const F: &str = "fmi2SetTime";
        self.logger.call(|| format!("{F}(time={time})"));
        if let Err(s) = self.check_me(F, allowed::SET_TIME) {
            return s;
        }
        if !time.is_finite() {
            return self.refuse(F, format!("time = {time} is not finite"));
        }
        self.time = time;
        self.dirty = true;
        Status::Ok
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Status {
        const F: &str = "fmi2SetContinuousStates";
        if let Err(s) = self.check_me(F, allowed::SET_CONTINUOUS_STATES) {
            return s;
        }
        if let Err(s) = self.check_nx(F, "nx", x.len()) {
            return s;
        }
        if let Some((k, v)) = x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            let name = M::variables()[self.continuous[k].state].name;
            return self.refuse(
                F,
                format!("x[{k}] (\"{name}\") = {v} refused: states must be finite"),
            );
        }
        for (s, &v) in self.continuous.iter().zip(x) {
            self.model.set_real(s.state, v);
        }
        self.dirty = true;
        Status::Ok
    }

    /// The states (`derivatives = false`) or their derivatives at the current time and inputs.
    fn read_states(
        &mut self,
        function: &str,
        derivatives: bool,
        out: &mut [f64],
    ) -> Result<(), Status> {
        // fmi2GetContinuousStates has fmi2GetDerivatives' mask (the Reference FMUs')
        self.check_me(function, allowed::GET_DERIVATIVES)?;
        self.check_nx(function, "nx", out.len())?;
        self.refresh(function)?;
        for (s, o) in self.continuous.iter().zip(out.iter_mut()) {
            let index = if derivatives { s.derivative } else { s.state };
            *o = self
                .model
                .get_real(index)
                .expect("a Real, checked by the derive");
        }
        if let Some((k, v)) = out.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            let t = self.time;
            return Err(self.fail(
                function,
                format!("element {k} is {v} at t = {t}: the model left its valid range"),
            ));
        }
        Ok(())
    }

    pub fn get_derivatives(&mut self, out: &mut [f64]) -> Status {
        match self.read_states("fmi2GetDerivatives", true, out) {
            Ok(()) => Status::Ok,
            Err(s) => s,
        }
    }

    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> Status {
        match self.read_states("fmi2GetContinuousStates", false, out) {
            Ok(()) => Status::Ok,
            Err(s) => s,
        }
    }

    /// The `nominal` of each state variable as declared, else 1 (the FMI default).
    pub fn get_nominals_of_continuous_states(&mut self, out: &mut [f64]) -> Status {
        const F: &str = "fmi2GetNominalsOfContinuousStates";
        if let Err(s) = self.check_me(F, allowed::GET_NOMINALS) {
            return s;
        }
        if let Err(s) = self.check_nx(F, "nx", out.len()) {
            return s;
        }
        for (s, o) in self.continuous.iter().zip(out.iter_mut()) {
            *o = M::variables()[s.state].nominal.unwrap_or(1.0);
        }
        Status::Ok
    }

    /// Event indicators: these models have none (`numberOfEventIndicators="0"`).
    pub fn get_event_indicators(&mut self, ni: usize) -> Status {
        const F: &str = "fmi2GetEventIndicators";
        if let Err(s) = self.check_me(F, allowed::GET_DERIVATIVES) {
            return s;
        }
        if ni != 0 {
            return self.refuse(
                F,
                format!(
                    "ni = {ni}, but {} has no event indicators",
                    M::MODEL_IDENTIFIER
                ),
            );
        }
        Status::Ok
    }
}
