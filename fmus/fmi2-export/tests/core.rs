//! The export core against a small test model, through the same generic C functions the
//! `export_fmu!` symbols call: state machine, argument checks, logging, FMU state, threads.

use fmi2_export::abi;
use fmi2_export::ffi::*;
use fmi2_export::testing::{self, Harness};
use std::ffi::{CStr, CString};
use std::os::raw::c_char;

mod common;
use common::Lag;

type Fmu = Harness<Lag>;

fn vr(name: &str) -> u32 {
    testing::vr::<Lag>(name)
}

#[test]
fn a_full_run_matches_the_exact_solution() {
    let f = Fmu::new("lag");
    assert_eq!(f.set_real("u", 1.5), Status::Ok);
    f.init();
    assert_eq!(f.real("settling"), 2.0);
    let h = 0.01;
    for i in 0..100 {
        assert_eq!(f.step(i as f64 * h, h), Status::Ok);
    }
    let exact = 2.0 * 1.5 * (1.0 - (-1.0f64 / 0.5).exp());
    assert!((f.real("y") - exact).abs() < 1e-12);
    assert_eq!(unsafe { abi::terminate::<Lag>(f.c) }, Status::Ok);
    assert!(f.messages().is_empty(), "{:?}", f.messages());
}

#[test]
fn calls_out_of_order_are_refused_with_a_message() {
    let f = Fmu::new("order");
    assert_eq!(f.step(0.0, 0.1), Status::Error);
    assert!(f
        .last_error()
        .contains("fmi2DoStep: not allowed in state Instantiated"));
    assert_eq!(f.exit(), Status::Error);
    assert!(f.last_error().contains("fmi2ExitInitializationMode"));
    assert_eq!(f.get_real("y").0, Status::Error);
    f.init();
    assert_eq!(f.setup(None, 0.0), Status::Error);
    assert!(f.last_error().contains("fmi2SetupExperiment"));
    assert_eq!(f.set_real("tau", 1.0), Status::Error);
    assert!(f.last_error().contains("\"tau\""));
    // a refused call leaves the instance usable
    assert_eq!(f.step(0.0, 0.1), Status::Ok);
    // the FMU cannot jump in time
    assert_eq!(f.step(0.5, 0.1), Status::Error);
    assert!(f.last_error().contains("currentCommunicationPoint = 0.5"));
    assert_eq!(f.step(0.1, 0.0), Status::Error);
    assert_eq!(f.step(0.1, f64::NAN), Status::Error);
    assert_eq!(f.step(0.1, 0.1), Status::Ok);
}

#[test]
fn bad_arguments_are_refused() {
    let f = Fmu::new("args");
    let mut v = 0.0;
    let unknown = 999u32;
    f.init();
    assert_eq!(
        unsafe { abi::get_real::<Lag>(f.c, &unknown, 1, &mut v) },
        Status::Error
    );
    assert!(f.last_error().contains("unknown value reference 999"));
    assert_eq!(
        unsafe { abi::get_real::<Lag>(f.c, std::ptr::null(), 1, &mut v) },
        Status::Error
    );
    assert!(f.last_error().contains("NULL"));
    // empty requests with NULL arrays are fine
    assert_eq!(
        unsafe { abi::get_real::<Lag>(f.c, std::ptr::null(), 0, std::ptr::null_mut()) },
        Status::Ok
    );
    // type mismatch
    let steps = vr("steps");
    assert_eq!(
        unsafe { abi::get_real::<Lag>(f.c, &steps, 1, &mut v) },
        Status::Error
    );
    assert!(f.last_error().contains("\"steps\", a Integer variable"));
    // non-finite and out-of-range values, naming the variable; nothing is changed
    assert_eq!(f.set_real("u", f64::NAN), Status::Error);
    assert!(f.last_error().contains("\"u\" = NaN"));
    assert_eq!(f.set_real("u", f64::INFINITY), Status::Error);
    assert_eq!(f.set_real("gain", 11.0), Status::Error);
    assert!(f.last_error().contains("\"gain\" = 11 is outside"));
    assert_eq!(f.real("gain"), 2.0);
    // a NULL instance is refused without crashing
    assert_eq!(
        unsafe { abi::do_step::<Lag>(std::ptr::null_mut(), 0.0, 1.0, 0) },
        Status::Error
    );
}

#[test]
fn invalid_parameters_fail_initialization_with_the_name() {
    let f = Fmu::new("params");
    assert_eq!(f.set_real("tau", -1.0), Status::Ok);
    f.setup(None, 0.0);
    f.enter();
    assert_eq!(f.get_real("settling").0, Status::Error);
    assert!(f.last_error().contains("tau = -1 s is invalid"));
    assert_eq!(f.exit(), Status::Error);
    assert!(f.last_error().contains("tau = -1 s is invalid"));
    // fixing it in initialization mode is allowed
    assert_eq!(f.set_real("tau", 1.0), Status::Ok);
    assert_eq!(f.exit(), Status::Ok);
}

#[test]
fn tunable_parameters_can_change_between_steps_and_are_validated() {
    let f = Fmu::new("tunable");
    f.init();
    assert_eq!(f.set_real("gain", 3.0), Status::Ok);
    assert_eq!(f.set_real("u", 2.0), Status::Ok);
    // direct feedthrough output reflects the new input before the next step
    assert_eq!(f.real("e"), 6.0);
}

#[test]
fn instantiate_checks_guid_type_and_name() {
    let guid = fmi2_export::xml::guid::<Lag>();
    let e = Fmu::try_new("x", "{wrong}", fmi2CoSimulation)
        .err()
        .unwrap();
    assert!(e[0].contains("fmuGUID \"{wrong}\" does not match"), "{e:?}");
    let e = Fmu::try_new("x", &guid, fmi2ModelExchange).err().unwrap();
    assert!(e[0].contains("Co-Simulation FMU only"), "{e:?}");
    let e = Fmu::try_new("  ", &guid, fmi2CoSimulation).err().unwrap();
    assert!(e[0].contains("instanceName"), "{e:?}");
}

#[test]
fn all_types_get_and_set() {
    let f = Fmu::new("types");
    let (shape, stop, label, flag) = (
        vr("shape"),
        vr("stop_after"),
        vr("label"),
        vr("panic_on_step"),
    );
    unsafe {
        assert_eq!(abi::set_integer::<Lag>(f.c, &shape, 1, &2), Status::Ok);
        assert_eq!(abi::set_integer::<Lag>(f.c, &shape, 1, &3), Status::Error);
        assert!(f.last_error().contains("\"shape\" = 3 is out of range"));
        assert_eq!(abi::set_integer::<Lag>(f.c, &stop, 1, &7), Status::Ok);
        let s = CString::new("renamed").unwrap();
        assert_eq!(
            abi::set_string::<Lag>(f.c, &label, 1, &s.as_ptr()),
            Status::Ok
        );
        assert_eq!(abi::set_boolean::<Lag>(f.c, &flag, 1, &0), Status::Ok);
    }
    f.set_real("u", 3.0);
    f.init();
    let mut i = [0; 2];
    let mut b = 1;
    let mut p: fmi2String = std::ptr::null();
    unsafe {
        assert_eq!(
            abi::get_integer::<Lag>(f.c, [shape, stop].as_ptr(), 2, i.as_mut_ptr()),
            Status::Ok
        );
        assert_eq!(abi::get_boolean::<Lag>(f.c, &flag, 1, &mut b), Status::Ok);
        assert_eq!(abi::get_string::<Lag>(f.c, &label, 1, &mut p), Status::Ok);
        assert_eq!(CStr::from_ptr(p).to_str().unwrap(), "renamed");
    }
    assert_eq!(i, [2, 7]);
    assert_eq!(b, 0);
    assert_eq!(f.real("e"), 18.0); // quadratic: 2 * 3^2
}

#[test]
fn the_model_can_end_the_simulation() {
    let f = Fmu::new("ends");
    let stop = vr("stop_after");
    unsafe { abi::set_integer::<Lag>(f.c, &stop, 1, &3) };
    f.init();
    assert_eq!(f.step(0.0, 0.1), Status::Ok);
    assert_eq!(f.step(0.1, 0.1), Status::Ok);
    assert_eq!(f.step(0.2, 0.1), Status::Discard);
    let (mut terminated, mut last) = (0, 0.0);
    unsafe {
        assert_eq!(
            abi::get_boolean_status::<Lag>(f.c, fmi2Terminated, &mut terminated),
            Status::Ok
        );
        assert_eq!(
            abi::get_real_status::<Lag>(f.c, fmi2LastSuccessfulTime, &mut last),
            Status::Ok
        );
    }
    assert_eq!(terminated, 1);
    assert!((last - 0.3).abs() < 1e-15);
    assert_eq!(f.step(0.3, 0.1), Status::Error);
    assert_eq!(unsafe { abi::terminate::<Lag>(f.c) }, Status::Ok);
}

#[test]
fn a_panic_becomes_an_error_not_a_crash() {
    let f = Fmu::new("panics");
    let flag = vr("panic_on_step");
    unsafe { abi::set_boolean::<Lag>(f.c, &flag, 1, &1) };
    f.init();
    assert_eq!(f.step(0.0, 0.1), Status::Error);
    assert!(f.last_error().contains("deliberate test panic"));
    // Error state: stepping is over, reading and resetting still work
    assert_eq!(f.step(0.0, 0.1), Status::Error);
    assert_eq!(f.get_real("y").0, Status::Ok);
    assert_eq!(unsafe { abi::reset::<Lag>(f.c) }, Status::Ok);
    f.init();
}

#[test]
fn fmu_state_roundtrips_in_memory_and_serialized() {
    let f = Fmu::new("state");
    f.set_real("u", 1.0);
    f.init();
    for i in 0..10 {
        f.step(i as f64 * 0.1, 0.1);
    }
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { abi::get_fmu_state::<Lag>(f.c, &mut s) },
        Status::Ok
    );
    let y1 = f.real("y");
    for i in 10..20 {
        f.step(i as f64 * 0.1, 0.1);
    }
    let y2 = f.real("y");
    assert_ne!(y1, y2);
    assert_eq!(unsafe { abi::set_fmu_state::<Lag>(f.c, s) }, Status::Ok);
    assert_eq!(f.real("y"), y1);
    for i in 10..20 {
        f.step(i as f64 * 0.1, 0.1);
    }
    assert_eq!(f.real("y"), y2);

    let mut size = 0usize;
    assert_eq!(
        unsafe { abi::serialized_fmu_state_size::<Lag>(f.c, s, &mut size) },
        Status::Ok
    );
    let mut bytes = vec![0 as c_char; size];
    assert_eq!(
        unsafe { abi::serialize_fmu_state::<Lag>(f.c, s, bytes.as_mut_ptr(), size) },
        Status::Ok
    );
    // restore into a different, fresh instance
    let g = Fmu::new("other");
    let mut s2: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { abi::deserialize_fmu_state::<Lag>(g.c, bytes.as_ptr(), size, &mut s2) },
        Status::Ok
    );
    assert_eq!(unsafe { abi::set_fmu_state::<Lag>(g.c, s2) }, Status::Ok);
    assert_eq!(g.real("y"), y1);
    // foreign bytes are refused
    let junk = [1 as c_char; 64];
    let mut s3: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { abi::deserialize_fmu_state::<Lag>(g.c, junk.as_ptr(), 64, &mut s3) },
        Status::Error
    );
    assert!(g.last_error().contains("not a serialized state of Lag"));
    unsafe {
        assert_eq!(abi::free_fmu_state::<Lag>(f.c, &mut s), Status::Ok);
        assert_eq!(abi::free_fmu_state::<Lag>(g.c, &mut s2), Status::Ok);
    }
    assert!(s.is_null());
}

#[test]
fn instances_are_independent_across_threads() {
    let run = |u: f64| {
        let f = Fmu::new("thread");
        f.set_real("u", u);
        f.init();
        for i in 0..1000 {
            assert_eq!(f.step(i as f64 * 1e-3, 1e-3), Status::Ok);
        }
        f.real("y")
    };
    let sequential: Vec<f64> = (1..=4).map(|u| run(u as f64)).collect();
    let parallel: Vec<f64> = std::thread::scope(|s| {
        let handles: Vec<_> = (1..=4).map(|u| s.spawn(move || run(u as f64))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(sequential, parallel);
    assert!(sequential.windows(2).all(|w| w[0] != w[1]));
}

#[test]
fn debug_logging_categories() {
    let f = Fmu::new("log");
    let cats = [CString::new("logCalls").unwrap()];
    let ptrs: Vec<fmi2String> = cats.iter().map(|c| c.as_ptr()).collect();
    assert_eq!(
        unsafe { abi::set_debug_logging::<Lag>(f.c, 1, 1, ptrs.as_ptr()) },
        Status::Ok
    );
    f.init();
    assert!(f
        .messages()
        .iter()
        .any(|m| m.starts_with("fmi2SetupExperiment(")));
    let bad = [CString::new("logNothing").unwrap()];
    let ptrs: Vec<fmi2String> = bad.iter().map(|c| c.as_ptr()).collect();
    assert_eq!(
        unsafe { abi::set_debug_logging::<Lag>(f.c, 1, 1, ptrs.as_ptr()) },
        Status::Error
    );
    assert!(f
        .last_error()
        .contains("unknown log category \"logNothing\""));
}

#[test]
fn model_description_follows_the_declaration() {
    let xml = fmi2_export::xml::model_description::<Lag>();
    let guid = fmi2_export::xml::guid::<Lag>();
    assert!(xml.contains(&format!("guid=\"{guid}\"")));
    assert!(xml.contains("description=\"First-order lag &lt;test&gt; &amp; &quot;quotes&quot;\""));
    // value references in declaration order from 1, descriptions from doc comments
    assert!(xml.contains(
        "<ScalarVariable name=\"tau\" valueReference=\"1\" description=\"Time constant\" causality=\"parameter\" variability=\"fixed\" initial=\"exact\">"
    ));
    assert!(xml.contains("<Real unit=\"1\" min=\"-10\" max=\"10\" start=\"2\"/>"));
    assert!(xml.contains("<Enumeration declaredType=\"Shape\" start=\"1\"/>"));
    assert!(xml.contains("<Item name=\"Quadratic\" value=\"2\" description=\"u^2\"/>"));
    assert!(xml.contains("<String start=\"lag &amp; &lt;co&gt;\"/>"));
    assert!(xml.contains("<Boolean start=\"false\"/>"));
    // inputs carry no initial; calculated values carry no start
    assert!(xml.contains(
        "name=\"u\" valueReference=\"7\" causality=\"input\" variability=\"continuous\">"
    ));
    assert!(xml.contains("name=\"settling\" valueReference=\"11\" causality=\"calculatedParameter\" variability=\"fixed\" initial=\"calculated\">\n      <Real unit=\"s\"/>"));
    // outputs with their direct dependencies; initial unknowns = outputs + calculated parameters
    assert!(xml.contains(
        "<Outputs>\n      <Unknown index=\"8\" dependencies=\"\"/>\n      <Unknown index=\"9\" dependencies=\"7\"/>\n      <Unknown index=\"10\" dependencies=\"\"/>\n    </Outputs>"
    ));
    assert!(xml.contains(
        "<InitialUnknowns>\n      <Unknown index=\"8\"/>\n      <Unknown index=\"9\"/>\n      <Unknown index=\"10\"/>\n      <Unknown index=\"11\"/>\n    </InitialUnknowns>"
    ));
    assert!(xml.contains("<Unit name=\"s\">\n      <BaseUnit s=\"1\"/>"));
    assert!(xml.contains("<DefaultExperiment startTime=\"0\" stopTime=\"2\" stepSize=\"0.01\"/>"));
}
