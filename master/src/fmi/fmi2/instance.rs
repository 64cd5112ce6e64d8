//! An FMI 2.0 instance's life: instantiated with our callbacks, set up, initialized,
//! terminated, reset and freed; every call's status checked the same way.

use super::messages::{calloc, cosim_fmi2_logger, free, sink, Held, LogEnv};
use super::{Api, Component, Fmu, DISCARD, FATAL, LOG_TARGET, OK, WARNING};
use crate::error::{Error, Result};
use crate::fmi::instance::{Exchange, Instance, StepOutcome};
use crate::fmi::model::Interface;
use fmi_standard::fmi2::ffi::{self, fmi2CallbackFunctions, fmi2CoSimulation, fmi2ModelExchange};
use fmi_standard::fmi2::Status;
use std::ffi::{c_char, c_int, c_void, CString};
use std::sync::{Arc, Mutex};

impl Fmu {
    /// Create an instance named `name` (for a Model Exchange FMU, integrated by
    /// [`crate::fmi::me::MeInstance`]).
    pub fn instantiate(&self, name: &str, logging_on: bool) -> Result<Box<dyn Instance>> {
        let inner = self.instantiate_fmi2(name, logging_on)?;
        Ok(match self.interface {
            Interface::CoSimulation => Box::new(inner),
            Interface::ModelExchange => Box::new(crate::fmi::me::MeInstance::new(
                Box::new(inner),
                &self.md,
                &self.me_options,
            )?),
        })
    }

    /// The bare FMI 2.0 instance, of this FMU's interface.
    pub(crate) fn instantiate_fmi2(&self, name: &str, logging_on: bool) -> Result<Fmi2Instance> {
        let Some(api) = &self.api else {
            return Err(Error::invalid(format!(
                "{}: the binary is not loaded",
                self.path.display()
            )));
        };
        let env = Box::new(LogEnv {
            sink,
            held: Mutex::new(Held::default()),
        });
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(cosim_fmi2_logger),
            allocateMemory: Some(calloc),
            freeMemory: Some(free),
            stepFinished: None,
            componentEnvironment: &*env as *const LogEnv as *mut c_void,
        });
        let c_name = CString::new(name)
            .map_err(|_| Error::invalid(format!("instance name {name:?} contains NUL")))?;
        let guid = CString::new(self.md.guid.as_str()).unwrap_or_default();
        let uri = CString::new(self.resources_uri.as_str()).unwrap_or_default();
        let sites = crate::crash::sites(c_name.as_ptr());
        crate::crash::at(&sites[crate::crash::INSTANTIATE as usize]);
        // SAFETY: all pointers are valid NUL-terminated strings / our callback struct, which
        // lives (boxed) as long as the instance.
        let c = unsafe {
            (api.f.instantiate)(
                c_name.as_ptr(),
                match self.interface {
                    Interface::CoSimulation => fmi2CoSimulation,
                    Interface::ModelExchange => fmi2ModelExchange,
                },
                guid.as_ptr(),
                uri.as_ptr(),
                &*callbacks,
                0,
                logging_on as c_int,
            )
        };
        crate::crash::leave();
        if c.is_null() {
            let said = env.take_held();
            return Err(Error::Fmu(format!(
                "{name}: fmi2Instantiate of {} failed{said}",
                self.path.display()
            )));
        }
        Ok(Fmi2Instance {
            set_real: api.f.set_real,
            do_step: api.do_step,
            get_real: api.f.get_real,
            api: api.clone(),
            c,
            name: name.to_string(),
            _c_name: c_name,
            sites,
            env,
            _callbacks: callbacks,
            booleans: Vec::new(),
            strings: Vec::new(),
        })
    }
}

/// One instance of an FMI 2.0 Co-Simulation FMU. Freed on drop.
pub struct Fmi2Instance {
    pub(crate) api: Arc<Api>,
    pub(crate) c: Component,
    /// The functions of a step, copied from the `Api` (resolved at load): one load each
    /// on the hot path.
    pub(super) set_real: ffi::fmi2SetRealTYPE,
    pub(super) do_step: ffi::fmi2DoStepTYPE,
    pub(super) get_real: ffi::fmi2GetRealTYPE,
    pub(super) name: String,
    /// The name for a crash report ([`crate::crash`]; the sites point into it), and the calls
    /// it names.
    _c_name: CString,
    pub(crate) sites: Box<crate::crash::Sites>,
    pub(super) env: Box<LogEnv>,
    _callbacks: Box<fmi2CallbackFunctions>,
    /// fmi2Boolean values of the current boolean call (reused: no allocation per call)
    pub(super) booleans: Vec<c_int>,
    /// the pointers of the current string call
    pub(super) strings: Vec<*const c_char>,
}

// SAFETY: an instance is used by one thread at a time; FMI 2.0 allows moving it between
// threads (the raw pointers are the FMU's and ours, owned by this value).
unsafe impl Send for Fmi2Instance {}

impl Fmi2Instance {
    /// Map a status to a result; fmi2Error/fmi2Fatal/fmi2Pending name the instance and call.
    /// fmi2OK is the hot path (every call of every step): everything else is out of line.
    #[inline(always)]
    pub(crate) fn check(&self, call: &'static str, status: c_int) -> Result<c_int> {
        if status == OK {
            Ok(OK)
        } else {
            self.check_other(call, status)
        }
    }

    #[cold]
    #[inline(never)]
    fn check_other(&self, call: &'static str, status: c_int) -> Result<c_int> {
        if status == FATAL {
            self.api
                .fatal
                .store(true, std::sync::atomic::Ordering::Relaxed);
        }
        match status {
            WARNING => Ok(status),
            DISCARD if call == "fmi2DoStep" => Ok(status),
            _ => Err(Error::Fmu(format!(
                "{}: {call} returned {}{}",
                self.name,
                Status::name_of_raw(status),
                self.env.take_held()
            ))),
        }
    }
}

impl Instance for Fmi2Instance {
    fn name(&self) -> &str {
        &self.name
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<()> {
        crate::crash::at(&self.sites[crate::crash::SETUP_EXPERIMENT as usize]);
        // SAFETY: valid instance; plain values.
        let s = unsafe {
            (self.api.f.setup_experiment)(
                self.c,
                tolerance.is_some() as c_int,
                tolerance.unwrap_or(0.0),
                start,
                stop.is_some() as c_int,
                stop.unwrap_or(0.0),
            )
        };
        crate::crash::leave();
        self.check("fmi2SetupExperiment", s).map(drop)
    }

    fn enter_initialization_mode(&mut self) -> Result<()> {
        crate::crash::at(&self.sites[crate::crash::ENTER_INITIALIZATION_MODE as usize]);
        // SAFETY: valid instance.
        let s = unsafe { (self.api.f.enter_initialization_mode)(self.c) };
        crate::crash::leave();
        self.check("fmi2EnterInitializationMode", s).map(drop)
    }

    fn exit_initialization_mode(&mut self) -> Result<()> {
        crate::crash::at(&self.sites[crate::crash::EXIT_INITIALIZATION_MODE as usize]);
        // SAFETY: valid instance.
        let s = unsafe { (self.api.f.exit_initialization_mode)(self.c) };
        crate::crash::leave();
        self.check("fmi2ExitInitializationMode", s).map(drop)
    }

    fn terminate(&mut self) -> Result<()> {
        crate::crash::at(&self.sites[crate::crash::TERMINATE as usize]);
        // SAFETY: valid instance.
        let s = unsafe { (self.api.f.terminate)(self.c) };
        crate::crash::leave();
        self.check("fmi2Terminate", s).map(drop)
    }

    fn reset(&mut self) -> Result<()> {
        let Some(f) = self.api.opt.reset else {
            return Err(Error::invalid(format!(
                "{}: the FMU has no fmi2Reset",
                self.name
            )));
        };
        crate::crash::at(&self.sites[crate::crash::RESET as usize]);
        // SAFETY: valid instance.
        let s = unsafe { f(self.c) };
        crate::crash::leave();
        self.check("fmi2Reset", s).map(drop)
    }

    #[inline]
    fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<()> {
        self.fmi2_get_real(vr, out)
    }

    #[inline]
    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        self.fmi2_set_real(vr, values)
    }

    fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<()> {
        self.fmi2_get_integer(vr, out)
    }

    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<()> {
        self.fmi2_set_integer(vr, values)
    }

    fn get_boolean(&mut self, vr: &[u32], out: &mut [bool]) -> Result<()> {
        self.fmi2_get_boolean(vr, out)
    }

    fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Result<()> {
        self.fmi2_set_boolean(vr, values)
    }

    fn get_string(&mut self, vr: &[u32], out: &mut [String]) -> Result<()> {
        self.fmi2_get_string(vr, out)
    }

    fn set_string(&mut self, vr: &[u32], values: &[String]) -> Result<()> {
        self.fmi2_set_string(vr, values)
    }

    #[inline]
    fn step_real(
        &mut self,
        in_vr: &[u32],
        inputs: &[f64],
        t: f64,
        h: f64,
        out_vr: &[u32],
        outputs: &mut [f64],
    ) -> StepOutcome {
        self.real_step(in_vr, inputs, t, h, out_vr, outputs)
    }

    #[inline]
    fn step_exchange(
        &mut self,
        x: &Exchange<f64>,
        t: f64,
        h: f64,
        outputs: &mut [f64],
    ) -> StepOutcome {
        self.real_step(&x.in_vr, &x.inputs, t, h, &x.out_vr, outputs)
    }

    /// (a Model Exchange FMU runs inside a [`crate::fmi::me::MeInstance`], which has them)
    fn may_have_extra_rows(&self) -> bool {
        false
    }

    fn direct(&mut self, _x: &Exchange<f64>) -> Option<crate::fmi::direct::Direct<'_>> {
        if self.api.me.is_none() {
            Some(crate::fmi::direct::Direct::Fmi2(self))
        } else {
            None
        }
    }

    /// fmi2DoStep; only a status other than fmi2OK leaves the fast path.
    #[inline]
    fn do_step(&mut self, t: f64, h: f64) -> StepOutcome {
        self.fmi2_do_step(t, h)
    }
}

impl Drop for Fmi2Instance {
    fn drop(&mut self) {
        if !self.api.fatal.load(std::sync::atomic::Ordering::Relaxed) {
            crate::crash::at(&self.sites[crate::crash::FREE_INSTANCE as usize]);
            // SAFETY: created by fmi2Instantiate, freed exactly once.
            unsafe { (self.api.f.free_instance)(self.c) };
            crate::crash::leave();
        }
        let said = self.env.take_held();
        if !said.is_empty() {
            log::warn!(target: LOG_TARGET, "[{}]{said}", self.name);
        }
    }
}
