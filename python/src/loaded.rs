//! A system loaded once (an SSP system, or one FMU as `cosim simulate` wraps it): whole runs
//! as `cosim run`/`simulate` make them, with the GIL released, and step-wise control
//! (initialize, step, get, set) over the library's [`Run`].
//!
//! Ctrl-C: Python runs its signal handlers only in the main thread, holding the GIL, so a
//! run that released the GIL checks for them itself now and then (a [`Hook`], the run's
//! manipulator, every few steps takes the GIL for `PyErr_CheckSignals`). A pending
//! KeyboardInterrupt asks the library's loop to stop after the step
//! ([`cosim::crash::request_stop`], as the CLI's SIGINT handler does): the instances are
//! terminated and freed, the temporary directories removed, and the KeyboardInterrupt is
//! raised with the rows so far.

use crate::results;
use cosim::algorithm::{self, Algorithm, Run, RunOptions};
use cosim::fmi::Instance;
use cosim::manipulator::{InputTable, Manipulator};
use cosim::observer::{MemoryObserver, Observer};
use cosim::system::{Endpoint, System};
use cosim::values::{parse_value, split_assignment, Value};
use cosim::Error;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;
use std::str::FromStr;
use std::sync::{Mutex, PoisonError};
use std::time::{Duration, Instant};

/// How often a running loop looks for Ctrl-C: about every 20 ms of stepping.
const SIGNAL_CHECK_INTERVAL: Duration = Duration::from_millis(20);

/// A system, loaded once.
#[pyclass(module = "vdcosim._vdcosim")]
pub struct Loaded {
    sys: System,
    /// one FMU (`cosim simulate`): columns and names are `variable`, not `instance.variable`
    single: bool,
    /// (in a Mutex only because a pyclass must be Sync; &mut self reaches it unlocked)
    stepping: Mutex<Option<Stepping>>,
}

fn slot(m: &mut Mutex<Option<Stepping>>) -> &mut Option<Stepping> {
    m.get_mut().unwrap_or_else(PoisonError::into_inner)
}

/// A run driven step by step from Python.
struct Stepping {
    run: Run,
    time: f64,
}

/// The run's manipulator: the input table (if any), the step's start time (for error
/// reports) and the look for Ctrl-C.
struct Hook<'a> {
    input: Option<&'a mut InputTable>,
    time: Option<f64>,
    countdown: u32,
    last_check: Instant,
    interrupt: Option<PyErr>,
}

impl Hook<'_> {
    fn new(input: Option<&mut InputTable>) -> Hook<'_> {
        Hook {
            input,
            time: None,
            countdown: 0,
            last_check: Instant::now(),
            interrupt: None,
        }
    }
}

impl Manipulator for Hook<'_> {
    fn apply(&mut self, t: f64, instances: &mut [Box<dyn Instance>]) -> cosim::Result<()> {
        self.time = Some(t);
        if let Some(input) = self.input.as_deref_mut() {
            input.apply(t, instances)?;
        }
        // a clock read every 64 steps, the GIL every SIGNAL_CHECK_INTERVAL
        if self.countdown == 0 {
            self.countdown = 64;
            if self.interrupt.is_none() && self.last_check.elapsed() >= SIGNAL_CHECK_INTERVAL {
                self.last_check = Instant::now();
                if let Err(e) = Python::with_gil(|py| py.check_signals()) {
                    self.interrupt = Some(e);
                    cosim::crash::request_stop(libc::SIGINT);
                }
            }
        }
        self.countdown -= 1;
        Ok(())
    }
}

/// The times a caller gives (None: the system's default, as `cosim run` takes it).
type Times = cosim::algorithm::Times;

/// One FMU's inputs from Python: the times, and per input its name and values.
type InputColumns = (Vec<f64>, Vec<(String, Vec<f64>)>);

/// The run options `cosim run`/`simulate` would use for these arguments
/// ([`RunOptions::for_system`]).
fn options(
    sys: &System,
    times: Times,
    algorithm: &str,
    tolerance: Option<f64>,
    max_steps: Option<u64>,
) -> cosim::Result<RunOptions> {
    let algorithm = Algorithm::from_str(algorithm).map_err(|_| {
        Error::invalid(format!(
            "unknown algorithm \"{algorithm}\" (algorithms: gauss-seidel, jacobi)"
        ))
    })?;
    Ok(RunOptions {
        algorithm,
        tolerance,
        max_steps,
        ..RunOptions::for_system(sys, times)
    })
}

/// What a finished run hands back besides its rows.
fn summary<'py>(
    py: Python<'py>,
    s: &algorithm::RunSummary,
    raw: Bound<'py, PyDict>,
) -> PyResult<Bound<'py, PyDict>> {
    raw.set_item("end_time", s.end_time)?;
    raw.set_item("terminated_by", s.terminated_by.clone())?;
    raw.set_item("stepping_seconds", s.stepping.as_secs_f64())?;
    let _ = py;
    Ok(raw)
}

impl Loaded {
    fn instance_names(&self) -> Vec<String> {
        self.sys.instances.iter().map(|d| d.name.clone()).collect()
    }

    fn fail(&self, py: Python<'_>, e: &Error) -> PyErr {
        results::error(py, e, &self.instance_names(), None, None)
    }

    /// The variable a Python name means: `instance.variable`, or `variable` for one FMU.
    fn endpoint(&self, name: &str, context: &str) -> cosim::Result<Endpoint> {
        if self.single {
            let inst = &self.sys.instances[0].name;
            self.sys.endpoint(inst, name, context)
        } else {
            match name.split_once('.') {
                Some((inst, var)) if !inst.is_empty() && !var.is_empty() => {
                    self.sys.endpoint(inst, var, context)
                }
                _ => Err(Error::invalid(format!(
                    "{context}: \"{name}\" is not INSTANCE.VARIABLE"
                ))),
            }
        }
    }
}

#[pymethods]
impl Loaded {
    /// Load an SSP system (.ssp, .ssd or a directory), its FMUs included.
    #[staticmethod]
    fn system(py: Python<'_>, path: PathBuf) -> PyResult<Loaded> {
        let loaded = py.allow_threads(|| -> cosim::Result<Loaded> {
            let pkg = cosim::ssp::SspPackage::open(&path)?;
            Ok(Loaded {
                sys: System::from_ssp(&pkg, true)?,
                single: false,
                stepping: Mutex::new(None),
            })
        });
        loaded.map_err(|e| results::error(py, &e, &[], None, None))
    }

    /// Load one FMU, as `cosim simulate` does (the instance named after the model).
    #[staticmethod]
    fn fmu(py: Python<'_>, path: PathBuf) -> PyResult<Loaded> {
        let label = path.display().to_string();
        let loaded = py.allow_threads(|| -> cosim::Result<Loaded> {
            Ok(Loaded {
                sys: System::single(cosim::fmi::open(&path, &label, true)?),
                single: true,
                stepping: Mutex::new(None),
            })
        });
        loaded.map_err(|e| results::error(py, &e, &[], None, None))
    }

    #[getter]
    fn name(&self) -> String {
        self.sys.name.clone()
    }

    #[getter]
    fn single(&self) -> bool {
        self.single
    }

    #[getter]
    fn instances(&self) -> Vec<String> {
        self.instance_names()
    }

    /// What a run records by default (the system's results annotation; empty: every output).
    #[getter]
    fn default_record(&self) -> Vec<String> {
        self.sys.results.record.clone()
    }

    /// The time of a step-wise run (None when none is initialized).
    #[getter]
    fn time(&self) -> Option<f64> {
        self.stepping
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .as_ref()
            .map(|s| s.time)
    }

    /// Give `name` the value `text` (as `--set NAME=TEXT` / `--start-value NAME=TEXT` would):
    /// a start value for the next run, or, in a step-wise run, the value set on the instance
    /// now.
    fn set(&mut self, py: Python<'_>, name: &str, text: &str) -> PyResult<()> {
        let assignment = format!("{name}={text}");
        let time = slot(&mut self.stepping).as_ref().map(|s| s.time);
        let done = if let Some(stepping) = slot(&mut self.stepping).as_mut() {
            let ctx = format!("set {name}");
            let e = match self.single {
                true => self.sys.endpoint(&self.sys.instances[0].name, name, &ctx),
                false => match split_assignment(&assignment, true) {
                    Ok((inst, var, _)) => self.sys.endpoint(inst.unwrap_or_default(), var, &ctx),
                    Err(e) => Err(e),
                },
            };
            e.and_then(|e| {
                let var = self.sys.variable(e);
                let v = parse_value(var, text)
                    .map_err(|err| Error::invalid(format!("{ctx}: {err}")))?;
                v.apply(stepping.run.instances[e.inst].as_mut(), var.value_reference)
            })
        } else if self.single {
            // as `cosim simulate --start-value NAME=VALUE`
            let ctx = format!("--start-value {assignment}");
            split_assignment(&assignment, false).and_then(|(_, var, value)| {
                let inst = self.sys.instances[0].name.clone();
                let e = self.sys.endpoint(&inst, var, &ctx)?;
                let v = parse_value(self.sys.variable(e), value)
                    .map_err(|err| Error::invalid(format!("{ctx}: {err}")))?;
                self.sys.set_value(e, v);
                Ok(())
            })
        } else {
            // as `cosim run --set INSTANCE.VAR=VALUE`
            self.sys.set(&assignment)
        };
        done.map_err(|e| results::error(py, &e, &self.instance_names(), time, None))
    }

    /// Take back every value given with `set`: the next run is the system as loaded.
    fn reset(&mut self) {
        self.sys.reset();
    }

    /// The recorded columns for `record` (None: the system's choice; empty: every output).
    #[pyo3(signature = (record=None))]
    fn columns(&self, py: Python<'_>, record: Option<Vec<String>>) -> PyResult<Vec<String>> {
        let record = record.unwrap_or_else(|| self.sys.results.record.clone());
        let cols = cosim::observer::columns(&self.sys, &record, !self.single)
            .map_err(|e| self.fail(py, &e))?;
        Ok(cols.into_iter().map(|c| c.name).collect())
    }

    /// A whole run, as `cosim run`/`simulate`: the rows in memory (a dict of raw columns,
    /// see results.rs), the GIL released while it runs. `input`: (times, [(name, values)]),
    /// one FMU's inputs as `--input-file` gives them.
    #[pyo3(signature = (start=None, stop=None, step=None, output_interval=None,
        algorithm="gauss-seidel", record=None, tolerance=None, max_steps=None, input=None))]
    #[allow(clippy::too_many_arguments)]
    fn run<'py>(
        &mut self,
        py: Python<'py>,
        start: Option<f64>,
        stop: Option<f64>,
        step: Option<f64>,
        output_interval: Option<f64>,
        algorithm: &str,
        record: Option<Vec<String>>,
        tolerance: Option<f64>,
        max_steps: Option<u64>,
        input: Option<InputColumns>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let fail = |e: &Error| results::error(py, e, &self.instance_names(), None, None);
        let times = Times {
            start,
            stop,
            step,
            output_interval,
        };
        let opts =
            options(&self.sys, times, algorithm, tolerance, max_steps).map_err(|e| fail(&e))?;
        let record = record.unwrap_or_else(|| self.sys.results.record.clone());
        // what `cosim` checks before it writes a file
        let columns = algorithm::grid(&opts)
            .and_then(|_| algorithm::check(&self.sys, &opts))
            .and_then(|_| cosim::observer::columns(&self.sys, &record, !self.single))
            .map_err(|e| fail(&e))?;
        let mut table = match input {
            None => None,
            Some((times, cols)) => Some(
                InputTable::from_columns("input", times, cols, self.sys.md(0))
                    .map_err(|e| fail(&e))?,
            ),
        };
        let sys = &self.sys;
        let mut memory = MemoryObserver::new();
        let (result, time, interrupt) = py.allow_threads(|| {
            let mut hook = Hook::new(table.as_mut());
            let mut observers: Vec<&mut dyn Observer> = vec![&mut memory];
            let result = algorithm::run(sys, &opts, &columns, &mut observers, Some(&mut hook));
            if hook.interrupt.is_some() {
                // this run asked for the stop: the next one must not see it
                cosim::crash::request_stop(0);
            }
            (result, hook.time, hook.interrupt)
        });
        let raw = results::raw(py, &columns, &memory)?;
        match result {
            Ok(s) => summary(py, &s, raw),
            Err(e) => {
                if let Some(interrupt) = interrupt {
                    if matches!(e, Error::Interrupted { .. }) {
                        interrupt.value(py).setattr("_raw", raw)?;
                        return Err(interrupt);
                    }
                }
                Err(results::error(
                    py,
                    &e,
                    &self.instance_names(),
                    time,
                    Some(raw),
                ))
            }
        }
    }

    /// Begin a step-wise run at `start` (instantiate, apply the start values, initialize);
    /// returns the start time. A run in progress is terminated first.
    #[pyo3(signature = (start=None, stop=None, algorithm="gauss-seidel", tolerance=None))]
    fn initialize(
        &mut self,
        py: Python<'_>,
        start: Option<f64>,
        stop: Option<f64>,
        algorithm: &str,
        tolerance: Option<f64>,
    ) -> PyResult<f64> {
        self.terminate(py)?;
        let opts = options(
            &self.sys,
            Times {
                start,
                stop,
                ..Times::default()
            },
            algorithm,
            tolerance,
            None,
        )
        .map_err(|e| self.fail(py, &e))?;
        let sys = &self.sys;
        let run = py
            .allow_threads(|| Run::initialize(sys, &opts, None))
            .map_err(|e| results::error(py, &e, &self.instance_names(), Some(opts.start), None))?;
        *slot(&mut self.stepping) = Some(Stepping {
            run,
            time: opts.start,
        });
        Ok(opts.start)
    }

    /// One macro step of `h` from the current time; returns the new time (or the time an FMU
    /// ended the simulation at, after which no more steps are taken).
    fn step(&mut self, py: Python<'_>, h: f64) -> PyResult<f64> {
        let names = self.instance_names();
        let Some(s) = slot(&mut self.stepping).as_mut() else {
            return Err(results::error(
                py,
                &Error::invalid("step: no run in progress (call initialize() first)"),
                &names,
                None,
                None,
            ));
        };
        if let Some((i, at)) = s.run.ended {
            let e = Error::invalid(format!(
                "step: {} ended the simulation at t = {at}",
                names[i]
            ));
            return Err(results::error(py, &e, &names, Some(s.time), None));
        }
        if !(h.is_finite() && h > 0.0 && s.time + h > s.time) {
            let e = Error::invalid(format!("step: the step size must be > 0 (got {h})"));
            return Err(results::error(py, &e, &names, Some(s.time), None));
        }
        let t = s.time;
        let run = &mut s.run;
        py.allow_threads(|| run.step(t, h))
            .map_err(|e| results::error(py, &e, &names, Some(t), None))?;
        s.time = match s.run.ended {
            Some((_, at)) => at.min(t + h),
            None => t + h,
        };
        Ok(s.time)
    }

    /// The current value of `name` in a step-wise run.
    fn get(&mut self, py: Python<'_>, name: &str) -> PyResult<PyObject> {
        let ctx = format!("get {name}");
        let e = self.endpoint(name, &ctx).map_err(|e| self.fail(py, &e))?;
        let names = self.instance_names();
        let var = self.sys.variable(e).clone();
        let Some(s) = slot(&mut self.stepping).as_mut() else {
            let e = Error::invalid(format!(
                "{ctx}: no run in progress (call initialize() first)"
            ));
            return Err(results::error(py, &e, &names, None, None));
        };
        let inst = s.run.instances[e.inst].as_mut();
        let vr = [var.value_reference];
        use cosim::fmi::model_description::VarType;
        let value = match var.ty {
            VarType::Real => {
                let mut v = [0.0];
                inst.get_real(&vr, &mut v).map(|()| Value::Real(v[0]))
            }
            VarType::Integer | VarType::Enumeration => {
                let mut v = [0];
                inst.get_integer(&vr, &mut v).map(|()| Value::Integer(v[0]))
            }
            VarType::Boolean => {
                let mut v = [false];
                inst.get_boolean(&vr, &mut v).map(|()| Value::Boolean(v[0]))
            }
            VarType::String => {
                let mut v = [String::new()];
                inst.get_string(&vr, &mut v)
                    .map(|()| Value::String(std::mem::take(&mut v[0])))
            }
        };
        let time = Some(s.time);
        let value = value.map_err(|e| results::error(py, &e, &names, time, None))?;
        Ok(match value {
            Value::Real(x) => x.into_pyobject(py)?.into_any().unbind(),
            Value::Integer(x) => x.into_pyobject(py)?.into_any().unbind(),
            Value::Boolean(x) => x.into_pyobject(py)?.to_owned().into_any().unbind(),
            Value::String(x) => x.into_pyobject(py)?.into_any().unbind(),
        })
    }

    /// End a step-wise run (fmi2Terminate, then the instances are freed); nothing when none
    /// is in progress.
    fn terminate(&mut self, py: Python<'_>) -> PyResult<()> {
        if let Some(mut s) = slot(&mut self.stepping).take() {
            let names = self.instance_names();
            let time = Some(s.time);
            py.allow_threads(|| s.run.terminate())
                .map_err(|e| results::error(py, &e, &names, time, None))?;
        }
        Ok(())
    }
}
