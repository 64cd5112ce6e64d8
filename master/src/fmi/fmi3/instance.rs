//! One instance of an FMI 3.0 FMU behind the master's [`Instance`]: its life cycle and
//! fmi3DoStep (the values are in [`super::values`], the logger in [`super::log`], the Model
//! Exchange calls in [`super::me`]).

use super::ffi::{self, Vr, DISCARD, FATAL, OK, WARNING};
use super::log::{log_message, LogEnv};
use super::Api;
use crate::crash::fmi3 as calls;
use crate::error::{Error, Result};
use crate::fmi::instance::Exchange;
use crate::fmi::instance::{Instance, StepOutcome, StepResult};
use crate::fmi::model_description::fmi3::{Fmi3Extra, Fmi3Type};
use crate::fmi::model_description::ModelDescription;
use std::ffi::{c_void, CStr, CString};
use std::sync::{Arc, Mutex};

/// One instance of an FMI 3.0 FMU (Co-Simulation or Model Exchange). Freed on drop.
pub struct Fmi3Instance {
    pub(super) api: Arc<Api>,
    pub(super) c: ffi::Instance,
    pub(super) name: String,
    pub(super) _c_name: CString,
    /// The calls a crash report names ([`crate::crash`]; the sites point into `_c_name`).
    pub(super) sites: Box<crate::crash::Sites3>,
    pub(super) env: Box<LogEnv>,
    pub(super) md: Arc<ModelDescription>,
    pub(super) extra: Arc<Fmi3Extra>,
    pub(super) tolerance: Option<f64>,
    pub(super) start: f64,
    pub(super) stop: Option<f64>,
    /// The time of the last communication point (for messages).
    pub(super) time: f64,
    /// FMU value references of the current all-Float64 call (reused).
    pub(super) vrs: Vec<Vr>,
    /// Per master value reference: the FMU's, of a scalar non-structural Float64, else
    /// [`NOT_FLOAT64`] (the fast path of get_real/set_real).
    pub(super) float64_vr: Box<[Vr]>,
    /// fmi3DoStep (a Co-Simulation instance), copied out of the API: one load on each step.
    do_step: Option<ffi::DoStep>,
}

/// In [`Fmi3Instance::float64_vr`]: not a scalar Float64 (an FMU variable with this value
/// reference takes the general path, which is as correct).
pub(super) const NOT_FLOAT64: Vr = Vr::MAX;

// SAFETY: an instance is used by one thread at a time; FMI 3.0 allows that from any thread.
unsafe impl Send for Fmi3Instance {}

impl Fmi3Instance {
    pub(super) fn new(
        api: Arc<Api>,
        md: Arc<ModelDescription>,
        c_name: CString,
        token: &CStr,
        resources: &CStr,
        logging_on: bool,
    ) -> Result<Fmi3Instance> {
        let name = c_name.to_string_lossy().into_owned();
        let extra = md
            .fmi3
            .clone()
            .ok_or_else(|| Error::invalid(format!("{name}: not an FMI 3.0 description")))?;
        let env = Box::new(LogEnv {
            name: name.clone(),
            held: Mutex::new(Vec::new()),
        });
        let env_ptr = &*env as *const LogEnv as *mut c_void;
        let sites = crate::crash::sites3(c_name.as_ptr());
        let instantiate = match api.cs {
            Some(_) => calls::INSTANTIATE_CO_SIMULATION,
            None => calls::INSTANTIATE_MODEL_EXCHANGE,
        };
        crate::crash::at(&sites[instantiate]);
        let (c, call) = match (&api.cs, &api.me) {
            // SAFETY: valid NUL-terminated strings; the environment lives (boxed) as long as
            // the instance; no intermediate variables, no intermediate-update callback.
            (Some(cs), _) => (
                unsafe {
                    (cs.instantiate)(
                        c_name.as_ptr(),
                        token.as_ptr(),
                        resources.as_ptr(),
                        false,
                        logging_on,
                        false,
                        false,
                        std::ptr::null(),
                        0,
                        env_ptr,
                        Some(log_message),
                        None,
                    )
                },
                "fmi3InstantiateCoSimulation",
            ),
            // SAFETY: as above.
            (None, Some(me)) => (
                unsafe {
                    (me.instantiate)(
                        c_name.as_ptr(),
                        token.as_ptr(),
                        resources.as_ptr(),
                        false,
                        logging_on,
                        env_ptr,
                        Some(log_message),
                    )
                },
                "fmi3InstantiateModelExchange",
            ),
            (None, None) => {
                crate::crash::leave();
                return Err(Error::invalid(format!("{name}: no interface loaded")));
            }
        };
        crate::crash::leave();
        if c.is_null() {
            return Err(Error::Fmu(format!(
                "{name}: {call} failed{}",
                env.take_held()
            )));
        }
        let float64_vr = extra
            .vars
            .iter()
            .map(|v| {
                if v.ty == Fmi3Type::Float64 && v.element.is_none() && !v.structural {
                    v.vr
                } else {
                    NOT_FLOAT64
                }
            })
            .collect();
        let do_step = api.cs.as_ref().map(|cs| cs.do_step);
        Ok(Fmi3Instance {
            api,
            c,
            name,
            _c_name: c_name,
            sites,
            env,
            md,
            extra,
            tolerance: None,
            start: 0.0,
            stop: None,
            time: 0.0,
            vrs: Vec::new(),
            float64_vr,
            do_step,
        })
    }

    #[inline(always)]
    pub(super) fn check(&self, call: &str, status: ffi::Status) -> Result<ffi::Status> {
        if status == OK {
            Ok(OK)
        } else {
            self.check_other(call, status)
        }
    }

    #[cold]
    #[inline(never)]
    fn check_other(&self, call: &str, status: ffi::Status) -> Result<ffi::Status> {
        if status == FATAL {
            self.api
                .fatal
                .store(true, std::sync::atomic::Ordering::Relaxed);
        }
        match status {
            WARNING => Ok(status),
            DISCARD if call == "fmi3DoStep" => Ok(status),
            _ => Err(Error::Fmu(format!(
                "{}: {call} returned {}{}",
                self.name,
                ffi::status_name(status),
                self.env.take_held()
            ))),
        }
    }

    /// Why a step ended other than fmi3OK with nothing set.
    #[cold]
    #[inline(never)]
    fn step_outcome(
        &mut self,
        status: ffi::Status,
        t: f64,
        h: f64,
        terminate: bool,
        early: bool,
        last: f64,
    ) -> Result<StepResult> {
        self.check("fmi3DoStep", status)?;
        // (a lastSuccessfulTime outside the step is not believed)
        let end = if last.is_finite() {
            last.clamp(t, t + h)
        } else {
            t
        };
        if terminate {
            let said = self.env.take_held();
            if !said.is_empty() {
                log::warn!(target: crate::fmi::fmi2::LOG_TARGET, "[{}] simulation ended by the FMU{said}", self.name);
            }
            self.time = end;
            return Ok(StepResult::Terminated(end));
        }
        if status == DISCARD {
            return Err(Error::Fmu(format!(
                "{}: fmi3DoStep returned fmi3Discard at t = {t} (step size {h} refused, last successful time {last}){}",
                self.name,
                self.env.take_held()
            )));
        }
        if early && end < t + h {
            return Err(Error::Fmu(format!(
                "{}: fmi3DoStep returned early at t = {end} (step from {t} to {}), although early return was not allowed",
                self.name,
                t + h
            )));
        }
        self.time = t + h;
        Ok(StepResult::Completed)
    }
}

impl Fmi3Instance {
    /// fmi3DoStep; only a status other than fmi3OK or a flag set leaves the fast path.
    #[inline(always)]
    fn step(&mut self, t: f64, h: f64) -> StepOutcome {
        let Some(do_step) = self.do_step else {
            return Err(Box::new(Error::invalid(format!(
                "{}: fmi3DoStep on a Model Exchange instance",
                self.name
            ))));
        };
        let (mut event, mut terminate, mut early, mut last) = (0u8, 0u8, 0u8, t + h);
        crate::crash::at_time(&self.sites[calls::DO_STEP], t);
        // SAFETY: valid instance; the flags are valid places to write.
        let status = unsafe {
            do_step(
                self.c,
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        if status == OK && terminate == 0 && early == 0 {
            self.time = t + h;
            Ok(StepResult::Completed)
        } else {
            self.step_outcome(status, t, h, terminate != 0, early != 0, last)
                .map_err(Box::new)
        }
    }
}

/// An FMI 3.0 Co-Simulation instance borrowed by the run loop for a run
/// ([`crate::fmi::direct`]): its exchange's value references translated to the FMU's own
/// once, and the three functions of a step copied out, so that a step is the three calls
/// and their status checks.
pub struct Fmi3Direct<'a> {
    inst: &'a mut Fmi3Instance,
    /// the FMU's value references of the exchange's inputs and outputs (all scalar Float64s)
    in_vr: Vec<Vr>,
    out_vr: Vec<Vr>,
    do_step: ffi::DoStep,
    get: ffi::Get<f64>,
    set: ffi::Set<f64>,
    /// where fmi3DoStep writes eventHandlingNeeded, terminateSimulation and earlyReturn, and
    /// lastSuccessfulTime: kept for the run, not set before every step, because stores
    /// before and after the call measurably slowed a lab model's step (QuarterCar's 3 %,
    /// `scripts/bench_fmi3.py`). A flag stays as the FMU wrote it: a set one leaves the
    /// fast path, and a lastSuccessfulTime not written is the last step's.
    flags: [u8; 3],
    last: f64,
}

impl Fmi3Instance {
    /// This Co-Simulation instance for a run's direct steps of `x` (None: Model Exchange, or
    /// an exchange with other than scalar Float64s, which the trait object's path takes).
    pub(crate) fn direct(&mut self, x: &Exchange<f64>) -> Option<Fmi3Direct<'_>> {
        let do_step = self.do_step?;
        let native = |vr: &[u32]| -> Option<Vec<Vr>> {
            vr.iter()
                .map(|&r| match self.float64_vr.get(r as usize) {
                    Some(&v) if v != NOT_FLOAT64 => Some(v),
                    _ => None,
                })
                .collect()
        };
        let (in_vr, out_vr) = (native(&x.in_vr)?, native(&x.out_vr)?);
        let (get, set) = (self.api.f.get_float64, self.api.f.set_float64);
        Some(Fmi3Direct {
            inst: self,
            in_vr,
            out_vr,
            do_step,
            get,
            set,
            flags: [0; 3],
            last: f64::NAN,
        })
    }
}

impl crate::fmi::direct::AsInstance for Fmi3Direct<'_> {
    #[inline(always)]
    fn instance(&mut self) -> &mut dyn Instance {
        &mut *self.inst
    }
}

impl crate::fmi::direct::DirectStep for Fmi3Direct<'_> {
    /// [`Instance::step_exchange`] with the value references translated already (`x`'s
    /// own are those [`Fmi3Instance::direct`] translated).
    #[inline(always)]
    fn step_exchange(&mut self, x: &Exchange<f64>, t: f64, h: f64, out: &mut [f64]) -> StepOutcome {
        let (in_vr, out_vr) = (&self.in_vr, &self.out_vr);
        let inst = &mut *self.inst;
        assert!(in_vr.len() == x.inputs.len() && out_vr.len() == out.len());
        if !in_vr.is_empty() {
            crate::crash::at(&inst.sites[calls::SET_FLOAT64]);
            // SAFETY: both arrays hold in_vr.len() elements (scalars: one value each).
            let s = unsafe {
                (self.set)(
                    inst.c,
                    in_vr.as_ptr(),
                    in_vr.len(),
                    x.inputs.as_ptr(),
                    in_vr.len(),
                )
            };
            if s != OK {
                inst.check("fmi3SetFloat64", s).map_err(Box::new)?;
            }
        }
        crate::crash::at_time(&inst.sites[calls::DO_STEP], t);
        let [event, terminate, early] = &mut self.flags;
        // SAFETY: valid instance; the flags are valid places to write.
        let status =
            unsafe { (self.do_step)(inst.c, t, h, true, event, terminate, early, &mut self.last) };
        let [_, terminate, early] = self.flags;
        // (the instance's time is set when the run ends: `run_ended`)
        let result = if status == OK && terminate == 0 && early == 0 {
            StepResult::Completed
        } else {
            inst.step_outcome(status, t, h, terminate != 0, early != 0, self.last)
                .map_err(Box::new)?
        };
        if !out_vr.is_empty() {
            crate::crash::at(&inst.sites[calls::GET_FLOAT64]);
            // SAFETY: both arrays hold out_vr.len() elements.
            let s = unsafe {
                (self.get)(
                    inst.c,
                    out_vr.as_ptr(),
                    out_vr.len(),
                    out.as_mut_ptr(),
                    out_vr.len(),
                )
            };
            if s != OK {
                inst.check("fmi3GetFloat64", s).map_err(Box::new)?;
            }
        }
        Ok(result)
    }

    fn run_ended(&mut self, t: f64) {
        self.inst.time = t;
    }
}

impl Instance for Fmi3Instance {
    fn name(&self) -> &str {
        &self.name
    }

    /// FMI 3.0 takes these with fmi3EnterInitializationMode: kept until then.
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<()> {
        self.tolerance = tolerance;
        self.start = start;
        self.stop = stop;
        self.time = start;
        Ok(())
    }

    fn enter_initialization_mode(&mut self) -> Result<()> {
        crate::crash::at(&self.sites[calls::ENTER_INITIALIZATION_MODE]);
        // SAFETY: valid instance; plain values.
        let s = unsafe {
            (self.api.f.enter_initialization_mode)(
                self.c,
                self.tolerance.is_some(),
                self.tolerance.unwrap_or(0.0),
                self.start,
                self.stop.is_some(),
                self.stop.unwrap_or(0.0),
            )
        };
        crate::crash::leave();
        self.check("fmi3EnterInitializationMode", s).map(drop)
    }

    fn exit_initialization_mode(&mut self) -> Result<()> {
        crate::crash::at(&self.sites[calls::EXIT_INITIALIZATION_MODE]);
        // SAFETY: valid instance.
        let s = unsafe { (self.api.f.exit_initialization_mode)(self.c) };
        crate::crash::leave();
        self.check("fmi3ExitInitializationMode", s).map(drop)
    }

    fn terminate(&mut self) -> Result<()> {
        crate::crash::at(&self.sites[calls::TERMINATE]);
        // SAFETY: valid instance.
        let s = unsafe { (self.api.f.terminate)(self.c) };
        crate::crash::leave();
        self.check("fmi3Terminate", s).map(drop)
    }

    fn reset(&mut self) -> Result<()> {
        crate::crash::at(&self.sites[calls::RESET]);
        // SAFETY: valid instance.
        let s = unsafe { (self.api.f.reset)(self.c) };
        crate::crash::leave();
        self.time = self.start;
        self.check("fmi3Reset", s).map(drop)
    }

    #[inline]
    fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<()> {
        self.read_real(vr, out)
    }

    #[inline]
    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        self.write_real(vr, values)
    }

    fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<()> {
        self.read_integer(vr, out)
    }

    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<()> {
        self.write_integer(vr, values)
    }

    fn get_boolean(&mut self, vr: &[u32], out: &mut [bool]) -> Result<()> {
        self.read_boolean(vr, out)
    }

    fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Result<()> {
        self.write_boolean(vr, values)
    }

    fn get_string(&mut self, vr: &[u32], out: &mut [String]) -> Result<()> {
        self.read_string(vr, out)
    }

    fn set_string(&mut self, vr: &[u32], values: &[String]) -> Result<()> {
        self.write_string(vr, values)
    }

    /// fmi3DoStep; only a status other than fmi3OK or a flag set leaves the fast path.
    #[inline]
    fn do_step(&mut self, t: f64, h: f64) -> StepOutcome {
        self.step(t, h)
    }

    /// (a Model Exchange FMU runs inside a [`crate::fmi::me::MeInstance`], which has them)
    fn may_have_extra_rows(&self) -> bool {
        false
    }

    fn direct(&mut self, x: &Exchange<f64>) -> Option<crate::fmi::direct::Direct<'_>> {
        Fmi3Instance::direct(self, x).map(crate::fmi::direct::Direct::Fmi3)
    }
}

impl Drop for Fmi3Instance {
    fn drop(&mut self) {
        if !self.api.fatal.load(std::sync::atomic::Ordering::Relaxed) {
            crate::crash::at(&self.sites[calls::FREE_INSTANCE]);
            // SAFETY: created by fmi3InstantiateCoSimulation/ModelExchange, freed exactly once.
            unsafe { (self.api.f.free_instance)(self.c) };
            crate::crash::leave();
        }
        let said = self.env.take_held();
        if !said.is_empty() {
            log::warn!(target: crate::fmi::fmi2::LOG_TARGET, "[{}]{said}", self.name);
        }
    }
}
