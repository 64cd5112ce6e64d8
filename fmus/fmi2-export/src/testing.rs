//! A safe driver for tests: one instance of a model behind the same C functions the exported
//! symbols call, with a logger that keeps every message. Used by the core's tests and by the
//! FMU crates' tests.

use crate::abi;
use crate::ffi::*;
use crate::instance::Instance;
use crate::{xml, Model, OdeModel};
use std::ffi::{c_void, CStr, CString};
use std::marker::PhantomData;
use std::os::raw::{c_char, c_int};
use std::sync::Mutex;

/// (status, category, message) of each logged message.
type Messages = Mutex<Vec<(i32, String, String)>>;

unsafe extern "C" fn record(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is the Messages box of the Harness that owns this instance.
    let log = unsafe { &*(env as *const Messages) };
    let text = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    log.lock()
        .unwrap()
        .push((status, text(category), text(message)));
}

pub struct Harness<M: Model> {
    pub c: fmi2Component,
    log: Box<Messages>,
    _functions: Box<fmi2CallbackFunctions>,
    _model: PhantomData<M>,
}

/// The value reference of the variable `name` (panics if there is none).
pub fn vr<M: Model>(name: &str) -> u32 {
    M::index_of(name).unwrap_or_else(|| panic!("no variable {name}")) as u32 + 1
}

impl<M: Model> Harness<M> {
    pub fn new(name: &str) -> Self {
        Self::try_new(name, &xml::guid::<M>(), fmi2CoSimulation).expect("fmi2Instantiate")
    }

    /// Instantiate; on NULL, the messages logged.
    pub fn try_new(name: &str, guid: &str, kind: c_int) -> Result<Self, Vec<String>> {
        let log: Box<Messages> = Box::new(Mutex::new(Vec::new()));
        // Loggers are C-variadic; one taking exactly the fixed arguments is called the same
        // way on this platform's ABI (Python's ctypes loggers rely on it too).
        let logger: fmi2CallbackLogger = unsafe {
            std::mem::transmute::<
                unsafe extern "C" fn(
                    *mut c_void,
                    *const c_char,
                    c_int,
                    *const c_char,
                    *const c_char,
                ),
                fmi2CallbackLogger,
            >(record)
        };
        let functions = Box::new(fmi2CallbackFunctions {
            logger: Some(logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*log as *const Messages as *mut c_void,
        });
        let name = CString::new(name).unwrap();
        let guid = CString::new(guid).unwrap();
        let c = unsafe {
            abi::instantiate::<M>(
                name.as_ptr(),
                kind,
                guid.as_ptr(),
                std::ptr::null(),
                &*functions,
                0,
                0,
            )
        };
        if c.is_null() {
            return Err(log.lock().unwrap().iter().map(|m| m.2.clone()).collect());
        }
        Ok(Harness {
            c,
            log,
            _functions: functions,
            _model: PhantomData,
        })
    }

    pub fn messages(&self) -> Vec<String> {
        self.log
            .lock()
            .unwrap()
            .iter()
            .map(|m| m.2.clone())
            .collect()
    }

    /// The last message, which must be an error; panics otherwise.
    pub fn last_error(&self) -> String {
        let log = self.log.lock().unwrap();
        let (status, cat, msg) = log.last().expect("a logged message").clone();
        assert_eq!(status, Status::Error as i32, "{msg}");
        assert_eq!(cat, "logStatusError");
        msg
    }

    pub fn setup(&self, tolerance: Option<f64>, start: f64) -> Status {
        unsafe {
            abi::setup_experiment::<M>(
                self.c,
                tolerance.is_some() as i32,
                tolerance.unwrap_or(0.0),
                start,
                0,
                0.0,
            )
        }
    }
    pub fn enter(&self) -> Status {
        unsafe { abi::enter_initialization_mode::<M>(self.c) }
    }
    pub fn exit(&self) -> Status {
        unsafe { abi::exit_initialization_mode::<M>(self.c) }
    }
    /// setup (no tolerance, t = 0), enter and exit initialization; panics on failure.
    pub fn init(&self) {
        assert_eq!(self.setup(None, 0.0), Status::Ok, "{:?}", self.messages());
        assert_eq!(self.enter(), Status::Ok, "{:?}", self.messages());
        assert_eq!(self.exit(), Status::Ok, "{:?}", self.messages());
    }
    pub fn set_real(&self, name: &str, v: f64) -> Status {
        let r = vr::<M>(name);
        unsafe { abi::set_real::<M>(self.c, &r, 1, &v) }
    }
    pub fn get_real(&self, name: &str) -> (Status, f64) {
        let r = vr::<M>(name);
        let mut v = f64::NAN;
        let s = unsafe { abi::get_real::<M>(self.c, &r, 1, &mut v) };
        (s, v)
    }
    /// The value of a Real variable; panics unless fmi2OK.
    pub fn real(&self, name: &str) -> f64 {
        let (s, v) = self.get_real(name);
        assert_eq!(s, Status::Ok, "{:?}", self.messages());
        v
    }
    pub fn step(&self, t: f64, h: f64) -> Status {
        unsafe { abi::do_step::<M>(self.c, t, h, 0) }
    }

    /// An instance made as `fmi2ModelExchange`.
    pub fn new_me(name: &str) -> Self {
        Self::try_new(name, &xml::guid::<M>(), fmi2ModelExchange).expect("fmi2Instantiate")
    }
    /// Model Exchange: the event iteration after initialization, then Continuous-Time Mode.
    pub fn enter_continuous_time(&self) {
        let mut info = fmi2EventInfo::default();
        let s = unsafe { abi::me::new_discrete_states::<M>(self.c, &mut info) };
        assert_eq!(s, Status::Ok, "{:?}", self.messages());
        assert_eq!(info.newDiscreteStatesNeeded, fmi2False);
        let s = unsafe { abi::me::enter_continuous_time_mode::<M>(self.c) };
        assert_eq!(s, Status::Ok, "{:?}", self.messages());
    }
    pub fn set_time(&self, t: f64) -> Status {
        unsafe { abi::me::set_time::<M>(self.c, t) }
    }
    pub fn set_states(&self, x: &[f64]) -> Status {
        unsafe { abi::me::set_continuous_states::<M>(self.c, x.as_ptr(), x.len()) }
    }
    /// `fmi2GetContinuousStates` with `nx` elements.
    pub fn states(&self, nx: usize) -> (Status, Vec<f64>) {
        let mut x = vec![f64::NAN; nx];
        let s = unsafe { abi::me::get_continuous_states::<M>(self.c, x.as_mut_ptr(), nx) };
        (s, x)
    }
    /// `fmi2GetDerivatives` with `nx` elements.
    pub fn derivatives(&self, nx: usize) -> (Status, Vec<f64>) {
        let mut dx = vec![f64::NAN; nx];
        let s = unsafe { abi::me::get_derivatives::<M>(self.c, dx.as_mut_ptr(), nx) };
        (s, dx)
    }
    /// The instance behind the C handle (for checks against the model's own equations).
    pub fn instance(&self) -> &Instance<M> {
        // SAFETY: `c` is this harness's live instance, made by abi::instantiate.
        unsafe { &*(self.c as *const Instance<M>) }
    }
}

/// Check that the Model Exchange interface of `M` (the states and derivatives its
/// declaration names) is the ODE that `M`'s `OdeModel` integrates in `fmi2DoStep`: for
/// states set through `fmi2SetContinuousStates` (distinct values) and the `inputs` given,
/// each `fmi2GetDerivatives` element equals `OdeModel::derivatives` of the same state.
pub fn check_model_exchange<M: OdeModel<N>, const N: usize>(inputs: &[(&str, f64)]) {
    let f = Harness::<M>::new_me("me-check");
    for (name, v) in inputs {
        assert_eq!(f.set_real(name, *v), Status::Ok, "{:?}", f.messages());
    }
    f.init();
    f.enter_continuous_time();
    assert_eq!(f.set_time(0.25), Status::Ok);
    let x: Vec<f64> = (0..N).map(|k| 0.01 * (k as f64 + 1.0) - 0.013).collect();
    assert_eq!(f.set_states(&x), Status::Ok, "{:?}", f.messages());
    let (s, got_x) = f.states(N);
    assert_eq!(s, Status::Ok);
    assert_eq!(got_x, x, "fmi2GetContinuousStates returns what was set");
    let (s, dx) = f.derivatives(N);
    assert_eq!(s, Status::Ok, "{:?}", f.messages());
    let model = f.instance().model();
    let ode_x = model.states();
    let ode_dx = model.derivatives(0.25, &ode_x);
    for (k, (xk, dk)) in ode_x.iter().zip(ode_dx).enumerate() {
        let j = x
            .iter()
            .position(|v| v == xk)
            .unwrap_or_else(|| panic!("OdeModel state {k} = {xk} is not a declared state"));
        let scale = dk.abs().max(1.0);
        assert!(
            (dx[j] - dk).abs() <= 1e-12 * scale,
            "state {k}: fmi2GetDerivatives {} vs OdeModel {dk}",
            dx[j]
        );
    }
}

impl<M: Model> Drop for Harness<M> {
    fn drop(&mut self) {
        unsafe { abi::free_instance::<M>(self.c) }
    }
}
