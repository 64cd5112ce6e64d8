//! The FMI 3.0 Co-Simulation functions against a small test model, through the same generic
//! C functions the `fmi3*` symbols call: the shared state machine under FMI 3.0 names,
//! the type mapping (Enumeration as Int64, `time` at value reference 0), the terminate flag,
//! the panic barrier, FMU state, and the generated FMI 3.0 modelDescription.

use fmi2_export::fmi3::{abi, access, ffi::*, xml};
use fmi2_export::ModelVariables;
use std::ffi::{c_void, CStr, CString};
use std::sync::Mutex;

mod common;
use common::Lag;

type Log = Mutex<Vec<(i32, String)>>;

unsafe extern "C" fn record(env: *mut c_void, status: i32, _cat: fmi3String, msg: fmi3String) {
    // SAFETY: env is the Log box of the Fmu that owns this instance; msg is NUL-terminated.
    let log = unsafe { &*(env as *const Log) };
    let text = unsafe { CStr::from_ptr(msg) }
        .to_string_lossy()
        .into_owned();
    log.lock().unwrap().push((status, text));
}

fn vr(name: &str) -> u32 {
    Lag::index_of(name).unwrap() as u32 + 1
}

struct Fmu {
    c: fmi3Instance,
    log: Box<Log>,
}

impl Fmu {
    fn instantiate(event_mode: bool, early_return: bool, token: &str) -> Fmu {
        let log: Box<Log> = Box::default();
        let name = CString::new("lag3").unwrap();
        let token = CString::new(token).unwrap();
        let c = unsafe {
            abi::instantiate_co_simulation::<Lag>(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                false,
                event_mode,
                early_return,
                std::ptr::null(),
                0,
                &*log as *const Log as *mut c_void,
                Some(record),
                None,
            )
        };
        Fmu { c, log }
    }
    fn new() -> Fmu {
        let f = Fmu::instantiate(false, false, &xml::instantiation_token::<Lag>());
        assert!(!f.c.is_null(), "{:?}", f.log.lock().unwrap());
        f
    }
    fn last(&self) -> String {
        self.log
            .lock()
            .unwrap()
            .last()
            .map(|m| m.1.clone())
            .unwrap_or_default()
    }
    fn init(&self, stop: Option<f64>) -> Status {
        let s = unsafe {
            abi::enter_initialization_mode::<Lag>(
                self.c,
                false,
                0.0,
                0.0,
                stop.is_some(),
                stop.unwrap_or(0.0),
            )
        };
        if s != Status::Ok {
            return s;
        }
        unsafe { abi::exit_initialization_mode::<Lag>(self.c) }
    }
    fn get(&self, vrs: &[u32]) -> (Status, Vec<f64>) {
        let mut out = vec![0.0; vrs.len()];
        let s = unsafe {
            access::get_float64::<Lag>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), vrs.len())
        };
        (s, out)
    }
    fn set(&self, vrs: &[u32], v: &[f64]) -> Status {
        unsafe { access::set_float64::<Lag>(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len()) }
    }
    /// (status, terminateSimulation, lastSuccessfulTime)
    fn step(&self, t: f64, h: f64) -> (Status, bool, f64) {
        let (mut event, mut term, mut early, mut last) = (true, false, true, f64::NAN);
        let s = unsafe {
            abi::do_step::<Lag>(
                self.c, t, h, true, &mut event, &mut term, &mut early, &mut last,
            )
        };
        // never an event or an early return (the flags are undefined after an error)
        assert!(s != Status::Ok || (!event && !early));
        (s, term, last)
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { abi::free_instance::<Lag>(self.c) }
    }
}

#[test]
fn a_run_matches_the_exact_solution_and_reads_time_at_vr_0() {
    let f = Fmu::new();
    assert_eq!(f.set(&[vr("u")], &[1.5]), Status::Ok);
    assert_eq!(f.init(Some(2.0)), Status::Ok);
    let h = 0.01;
    for i in 0..100 {
        assert_eq!(
            f.step(i as f64 * h, h),
            (Status::Ok, false, i as f64 * h + h)
        );
    }
    let (s, v) = f.get(&[vr("y"), abi::TIME_VR, vr("e")]);
    assert_eq!(s, Status::Ok);
    let exact = 2.0 * 1.5 * (1.0 - (-1.0f64 / 0.5).exp());
    assert!((v[0] - exact).abs() < 1e-12, "{} vs {exact}", v[0]);
    assert_eq!(v[1], 99.0 * h + h);
    assert_eq!(v[2], 3.0 - v[0]);
}

#[test]
fn the_model_ends_the_run_with_terminate_simulation_not_a_status() {
    let f = Fmu::new();
    let stop = vr("stop_after");
    assert_eq!(
        unsafe { access::set_int32::<Lag>(f.c, &stop, 1, &3, 1) },
        Status::Ok
    );
    assert_eq!(f.init(None), Status::Ok);
    assert_eq!(f.step(0.0, 0.1), (Status::Ok, false, 0.1));
    assert!(!f.step(0.1, 0.1).1);
    let (s, term, last) = f.step(0.2, 0.1);
    assert_eq!((s, term), (Status::Ok, true));
    assert!((last - 0.3).abs() < 1e-15);
    // fmi3Terminate is what comes next; another step is refused
    assert_eq!(f.step(last, 0.1).0, Status::Error);
    assert!(
        f.last()
            .starts_with("fmi3DoStep: not allowed in state StepMode after terminateSimulation"),
        "{}",
        f.last()
    );
    assert_eq!(unsafe { abi::terminate::<Lag>(f.c) }, Status::Ok);
}

#[test]
fn enumerations_are_int64_strings_and_booleans_round_trip() {
    let f = Fmu::new();
    let shape = vr("shape");
    assert_eq!(
        unsafe { access::set_int64::<Lag>(f.c, &shape, 1, &3, 1) },
        Status::Error
    );
    assert_eq!(f.last(), "fmi3SetInt64: \"shape\" = 3 is out of range");
    assert_eq!(
        unsafe { access::set_int64::<Lag>(f.c, &shape, 1, &2, 1) },
        Status::Ok
    );
    // Int32 is for Integers only
    assert_eq!(
        unsafe { access::set_int32::<Lag>(f.c, &shape, 1, &2, 1) },
        Status::Error
    );
    assert!(
        f.last()
            .contains("a Int64 (Enumeration) variable, not Int32"),
        "{}",
        f.last()
    );
    let label = vr("label");
    let text = CString::new("new label").unwrap();
    let p = text.as_ptr();
    assert_eq!(
        unsafe { access::set_string::<Lag>(f.c, &label, 1, &p, 1) },
        Status::Ok
    );
    let flag = vr("panic_on_step");
    assert_eq!(
        unsafe { access::set_boolean::<Lag>(f.c, &flag, 1, &0u8, 1) },
        Status::Ok
    );
    assert_eq!(f.set(&[vr("u")], &[3.0]), Status::Ok);
    assert_eq!(f.init(None), Status::Ok);
    let mut e = 0i64;
    assert_eq!(
        unsafe { access::get_int64::<Lag>(f.c, &shape, 1, &mut e, 1) },
        Status::Ok
    );
    assert_eq!(e, 2);
    let mut s: fmi3String = std::ptr::null();
    assert_eq!(
        unsafe { access::get_string::<Lag>(f.c, &label, 1, &mut s, 1) },
        Status::Ok
    );
    assert_eq!(unsafe { CStr::from_ptr(s) }.to_str().unwrap(), "new label");
    let mut b = true;
    assert_eq!(
        unsafe { access::get_boolean::<Lag>(f.c, &flag, 1, &mut b, 1) },
        Status::Ok
    );
    assert!(!b);
    // Quadratic: e = gain u^2 at the start
    assert_eq!(f.get(&[vr("e")]).1[0], 18.0);
}

#[test]
fn argument_and_state_checks_name_the_fmi3_function() {
    let f = Fmu::new();
    assert_eq!(f.step(0.0, 0.1).0, Status::Error);
    assert!(
        f.last()
            .starts_with("fmi3DoStep: not allowed in state Instantiated"),
        "{}",
        f.last()
    );
    assert_eq!(f.set(&[abi::TIME_VR], &[1.0]), Status::Error);
    assert!(f.last().contains("independent variable"));
    assert_eq!(f.set(&[99], &[1.0]), Status::Error);
    assert_eq!(
        f.last(),
        "fmi3SetFloat64: unknown value reference 99 (this FMU has 0..=11)"
    );
    let u = vr("u");
    assert_eq!(
        unsafe { access::set_float64::<Lag>(f.c, &u, 1, std::ptr::null(), 1) },
        Status::Error
    );
    assert_eq!(f.set(&[vr("tau")], &[f64::INFINITY]), Status::Error);
    assert_eq!(
        f.last(),
        "fmi3SetFloat64: \"tau\" = inf refused: values must be finite"
    );
    // the experiment is checked as fmi2SetupExperiment checks it
    let s = unsafe { abi::enter_initialization_mode::<Lag>(f.c, false, 0.0, 1.0, true, 0.5) };
    assert_eq!(s, Status::Error);
    assert!(
        f.last()
            .starts_with("fmi3EnterInitializationMode: stopTime = 0.5 must be"),
        "{}",
        f.last()
    );
    // invalid parameters surface at initialization, under the FMI 3.0 name
    assert_eq!(f.set(&[vr("tau")], &[-1.0]), Status::Ok);
    assert_eq!(f.init(None), Status::Error);
    assert_eq!(
        f.last(),
        "fmi3ExitInitializationMode: tau = -1 s is invalid: must be > 0"
    );
    let s = unsafe { abi::unsupported::<Lag>(f.c, "fmi3EnterEventMode", abi::reason::EVENT_MODE) };
    assert_eq!(s, Status::Error);
    assert!(f
        .last()
        .starts_with("fmi3EnterEventMode: not supported: no event mode"));
    let s = unsafe { access::get_float64::<Lag>(std::ptr::null_mut(), &u, 1, &mut 0.0, 1) };
    assert_eq!(s, Status::Error);
}

#[test]
fn unsupported_instantiations_return_null_and_say_why() {
    let token = xml::instantiation_token::<Lag>();
    let f = Fmu::instantiate(true, false, &token);
    assert!(f.c.is_null());
    assert!(f
        .last()
        .starts_with("fmi3InstantiateCoSimulation: eventModeUsed = true is not supported"));
    let f = Fmu::instantiate(false, true, &token);
    assert!(f.c.is_null());
    assert!(f
        .last()
        .contains("earlyReturnAllowed = true is not supported"));
    let f = Fmu::instantiate(false, false, "{nope}");
    assert!(f.c.is_null());
    assert!(f
        .last()
        .contains("instantiationToken \"{nope}\" does not match"));
}

#[test]
fn a_panic_becomes_an_error_not_a_crash() {
    let f = Fmu::new();
    let flag = vr("panic_on_step");
    assert_eq!(
        unsafe { access::set_boolean::<Lag>(f.c, &flag, 1, &1u8, 1) },
        Status::Ok
    );
    assert_eq!(f.init(None), Status::Ok);
    assert_eq!(f.step(0.0, 0.1).0, Status::Error);
    assert!(f.last().contains("deliberate test panic"), "{}", f.last());
    assert_eq!(f.get(&[vr("y")]).0, Status::Ok);
    assert_eq!(unsafe { abi::reset::<Lag>(f.c) }, Status::Ok);
}

#[test]
fn fmu_state_and_serialization_resume_the_run_exactly() {
    let f = Fmu::new();
    assert_eq!(f.set(&[vr("u")], &[1.0]), Status::Ok);
    f.init(None);
    for i in 0..10 {
        f.step(i as f64 * 0.1, 0.1);
    }
    let mut s: fmi3FMUState = std::ptr::null_mut();
    assert_eq!(
        unsafe { abi::get_fmu_state::<Lag>(f.c, &mut s) },
        Status::Ok
    );
    let mut size = 0usize;
    assert_eq!(
        unsafe { abi::serialized_fmu_state_size::<Lag>(f.c, s, &mut size) },
        Status::Ok
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        unsafe { abi::serialize_fmu_state::<Lag>(f.c, s, bytes.as_mut_ptr(), size) },
        Status::Ok
    );
    let run = |f: &Fmu| {
        for i in 10..20 {
            assert_eq!(f.step(i as f64 * 0.1, 0.1).0, Status::Ok);
        }
        f.get(&[abi::TIME_VR, vr("y")]).1
    };
    let first = run(&f);
    assert_eq!(unsafe { abi::set_fmu_state::<Lag>(f.c, s) }, Status::Ok);
    assert_eq!(run(&f), first);
    let g = Fmu::new();
    let mut t: fmi3FMUState = std::ptr::null_mut();
    assert_eq!(
        unsafe { abi::deserialize_fmu_state::<Lag>(g.c, bytes.as_ptr(), size, &mut t) },
        Status::Ok
    );
    assert_eq!(unsafe { abi::set_fmu_state::<Lag>(g.c, t) }, Status::Ok);
    assert_eq!(run(&g), first);
    // another instance's state is refused before it is touched
    assert_eq!(unsafe { abi::set_fmu_state::<Lag>(g.c, s) }, Status::Error);
    assert!(
        g.last().contains("not a live state of this instance"),
        "{}",
        g.last()
    );
    assert_eq!(
        unsafe { abi::free_fmu_state::<Lag>(f.c, &mut s) },
        Status::Ok
    );
    assert!(s.is_null());
}

#[test]
fn the_model_description_is_fmi3() {
    let x = xml::model_description::<Lag>();
    let token = xml::instantiation_token::<Lag>();
    assert!(x.contains("fmiVersion=\"3.0\""));
    assert!(x.contains(&format!("instantiationToken=\"{token}\"")));
    assert!(x.contains("<Float64 name=\"time\" valueReference=\"0\""));
    assert!(x.contains("<EnumerationType name=\"Shape\""));
    assert!(x.contains(&format!(
        "<Enumeration name=\"shape\" valueReference=\"{}\"",
        vr("shape")
    )));
    assert!(x.contains("<Start value=\"lag &amp; &lt;co&gt;\"/>"));
    assert!(x.contains(&format!(
        "<Int32 name=\"steps\" valueReference=\"{}\"",
        vr("steps")
    )));
    assert!(x.contains(&format!(
        "<Output valueReference=\"{}\" dependencies=\"{}\"/>",
        vr("e"),
        vr("u")
    )));
    assert!(x.contains("hasEventMode=\"false\""));
    assert!(!x.contains("ScalarVariable"));
    // the token is the description's hash: it differs from the FMI 2.0 GUID
    assert_ne!(token, fmi2_export::xml::guid::<Lag>());
}
