//! FMU states that are not this instance's: another model's, a pointer that never was a
//! state, a freed one, another FMU's serialized bytes, bytes holding NaN or an invalid
//! parameter, truncated bytes. Each is refused with fmi2Error and a logged message, and
//! nothing of the instance changes.

use fmi2_export::abi;
use fmi2_export::ffi::*;
use fmi2_export::testing::Harness;
use fmi2_export::{Context, DefaultExperiment, Model, ModelVariables, StepOutcome};
use serde::{Deserialize, Serialize};
use std::os::raw::c_char;

/// x' = -x / tau, solved exactly.
#[derive(ModelVariables, Clone, Serialize, Deserialize)]
struct Decay {
    #[fmi(parameter, fixed, unit = "s", start = 0.5)]
    tau: f64,
    #[fmi(output, depends_on = "")]
    x: f64,
}

impl Model for Decay {
    const MODEL_IDENTIFIER: &'static str = "Decay";
    const DESCRIPTION: &'static str = "Exponential decay";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(1.0);
    const DOCUMENTATION: &'static str = "<p>test</p>";

    fn validate(&self) -> Result<(), String> {
        fmi2_export::checks::positive("tau", self.tau, "s")
    }
    fn initialize(&mut self, _ctx: &Context) -> Result<(), String> {
        self.x = 1.0;
        Ok(())
    }
    fn update_outputs(&mut self, _time: f64) {}
    fn do_step(&mut self, _ctx: &Context, _t: f64, h: f64) -> Result<StepOutcome, String> {
        self.x *= (-h / self.tau).exp();
        Ok(StepOutcome::Completed)
    }
}

/// The same shape under another identifier: a state of it must not pass for a Decay's.
#[derive(ModelVariables, Clone, Serialize, Deserialize)]
struct Other {
    #[fmi(parameter, fixed, unit = "s", start = 0.5)]
    tau: f64,
    #[fmi(output, depends_on = "")]
    x: f64,
}

impl Model for Other {
    const MODEL_IDENTIFIER: &'static str = "Other";
    const DESCRIPTION: &'static str = "Another model";
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment::until(1.0);
    const DOCUMENTATION: &'static str = "<p>test</p>";
    fn update_outputs(&mut self, _time: f64) {}
}

fn running<M: Model>(name: &str, steps: usize) -> Harness<M> {
    let f = Harness::<M>::new(name);
    f.init();
    for i in 0..steps {
        assert_eq!(f.step(i as f64 * 0.1, 0.1), Status::Ok);
    }
    f
}

fn get_state<M: Model>(f: &Harness<M>) -> fmi2FMUstate {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { abi::get_fmu_state::<M>(f.c, &mut s) }, Status::Ok);
    assert!(!s.is_null());
    s
}

fn serialize<M: Model>(f: &Harness<M>, s: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0usize;
    assert_eq!(
        unsafe { abi::serialized_fmu_state_size::<M>(f.c, s, &mut size) },
        Status::Ok
    );
    let mut bytes = vec![0 as c_char; size];
    assert_eq!(
        unsafe { abi::serialize_fmu_state::<M>(f.c, s, bytes.as_mut_ptr(), size) },
        Status::Ok
    );
    bytes.into_iter().map(|b| b as u8).collect()
}

fn deserialize<M: Model>(f: &Harness<M>, bytes: &[u8]) -> (Status, fmi2FMUstate) {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let st = unsafe {
        abi::deserialize_fmu_state::<M>(f.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut s)
    };
    (st, s)
}

/// Every call that takes a state refuses `s` with a message containing `what`; the
/// instance keeps its values.
fn all_refuse(f: &Harness<Decay>, s: fmi2FMUstate, what: &str) {
    let x = f.real("x");
    assert_eq!(
        unsafe { abi::set_fmu_state::<Decay>(f.c, s) },
        Status::Error
    );
    assert!(f.last_error().contains(what), "{}", f.last_error());
    let mut size = 0usize;
    assert_eq!(
        unsafe { abi::serialized_fmu_state_size::<Decay>(f.c, s, &mut size) },
        Status::Error
    );
    assert!(f.last_error().contains(what), "{}", f.last_error());
    let mut buf = [0 as c_char; 1024];
    assert_eq!(
        unsafe { abi::serialize_fmu_state::<Decay>(f.c, s, buf.as_mut_ptr(), buf.len()) },
        Status::Error
    );
    assert!(f.last_error().contains(what), "{}", f.last_error());
    let mut s2 = s;
    assert_eq!(
        unsafe { abi::get_fmu_state::<Decay>(f.c, &mut s2) },
        Status::Error
    );
    assert!(f.last_error().contains(what), "{}", f.last_error());
    assert_eq!(
        unsafe { abi::free_fmu_state::<Decay>(f.c, &mut s2) },
        Status::Error
    );
    assert!(f.last_error().contains(what), "{}", f.last_error());
    assert_eq!(s2, s, "a refused free leaves the pointer alone");
    // nothing changed, and the instance still works
    assert_eq!(f.real("x"), x);
    let mut mine = get_state(f);
    assert_eq!(
        unsafe { abi::set_fmu_state::<Decay>(f.c, mine) },
        Status::Ok
    );
    assert_eq!(
        unsafe { abi::free_fmu_state::<Decay>(f.c, &mut mine) },
        Status::Ok
    );
}

#[test]
fn a_state_of_another_model_type_is_refused() {
    let f = running::<Decay>("decay", 3);
    let g = running::<Other>("other", 3);
    let foreign = get_state(&g);
    all_refuse(&f, foreign, "is not a live state of this instance");
    // the other model's state still works where it belongs
    assert_eq!(
        unsafe { abi::set_fmu_state::<Other>(g.c, foreign) },
        Status::Ok
    );
}

#[test]
fn a_state_of_another_instance_is_refused() {
    let f = running::<Decay>("a", 3);
    let g = running::<Decay>("b", 5);
    let theirs = get_state(&g);
    all_refuse(&f, theirs, "is not a live state of this instance");
}

#[test]
fn a_pointer_that_never_was_a_state_is_refused_without_touching_it() {
    let f = running::<Decay>("random", 3);
    // never dereferenced: any access would crash the test
    for p in [0xdead_beef_usize, 8, usize::MAX - 7, 0x7fff_0000_0000] {
        all_refuse(
            &f,
            p as fmi2FMUstate,
            "is not a live state of this instance",
        );
    }
    // a real object that is not a state
    let mut not_a_state = [0u64; 64];
    all_refuse(
        &f,
        not_a_state.as_mut_ptr() as fmi2FMUstate,
        "is not a live state of this instance",
    );
}

#[test]
fn a_freed_state_is_refused() {
    let f = running::<Decay>("freed", 3);
    let mut s = get_state(&f);
    let stale = s;
    assert_eq!(
        unsafe { abi::free_fmu_state::<Decay>(f.c, &mut s) },
        Status::Ok
    );
    assert!(s.is_null());
    all_refuse(&f, stale, "already freed");
    // freeing NULL is fine (nothing to do)
    assert_eq!(
        unsafe { abi::free_fmu_state::<Decay>(f.c, &mut s) },
        Status::Ok
    );
}

#[test]
fn states_left_at_free_instance_are_freed_with_it() {
    let f = running::<Decay>("leak", 1);
    for _ in 0..3 {
        get_state(&f);
    }
    drop(f); // must not crash or leak (run under miri/valgrind to see the latter)
}

#[test]
fn serialized_bytes_of_another_fmu_are_refused() {
    let f = running::<Decay>("decay", 3);
    let g = running::<Other>("other", 3);
    let s = get_state(&g);
    let bytes = serialize(&g, s);
    let (st, out) = deserialize(&f, &bytes);
    assert_eq!(st, Status::Error);
    assert!(out.is_null());
    let e = f.last_error();
    assert!(
        e.contains("not a serialized state of Decay") && e.contains("of model Other"),
        "{e}"
    );
    // junk, and a wrong format version
    let (st, _) = deserialize(&f, &[1u8; 64]);
    assert_eq!(st, Status::Error);
    assert!(f.last_error().contains("no FMI2RS header"));
    let mine = serialize(&f, get_state(&f));
    let mut old = mine.clone();
    old[6] = 1;
    old[7] = 0;
    let (st, _) = deserialize(&f, &old);
    assert_eq!(st, Status::Error);
    assert!(
        f.last_error().contains("format version 1"),
        "{}",
        f.last_error()
    );
    // trailing bytes
    let mut long = mine.clone();
    long.push(0);
    let (st, _) = deserialize(&f, &long);
    assert_eq!(st, Status::Error);
    assert!(
        f.last_error().contains("after its end"),
        "{}",
        f.last_error()
    );
    // the good ones still work
    let (st, back) = deserialize(&f, &mine);
    assert_eq!(st, Status::Ok, "{:?}", f.messages());
    assert_eq!(
        unsafe { abi::set_fmu_state::<Decay>(f.c, back) },
        Status::Ok
    );
}

/// `bytes` with the f64 `old` (which must occur once) replaced by `new`.
fn patched(bytes: &[u8], old: f64, new: f64) -> Vec<u8> {
    let pat = old.to_le_bytes();
    let at: Vec<usize> = (0..=bytes.len() - 8)
        .filter(|&i| bytes[i..i + 8] == pat)
        .collect();
    assert_eq!(at.len(), 1, "{old} occurs {} times", at.len());
    let mut out = bytes.to_vec();
    out[at[0]..at[0] + 8].copy_from_slice(&new.to_le_bytes());
    out
}

#[test]
fn serialized_bytes_holding_nan_or_an_invalid_parameter_are_refused() {
    let f = running::<Decay>("nan", 3);
    let x = f.real("x");
    let bytes = serialize(&f, get_state(&f));
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let (st, s) = deserialize(&f, &patched(&bytes, x, bad));
        assert_eq!(st, Status::Error);
        assert!(s.is_null());
        let e = f.last_error();
        assert!(
            e.contains("\"x\" = ") && e.contains("values must be finite"),
            "{e}"
        );
    }
    // a parameter past its model's check
    let (st, _) = deserialize(&f, &patched(&bytes, 0.5, -1.0));
    assert_eq!(st, Status::Error);
    let e = f.last_error();
    assert!(e.contains("tau = -1 s is invalid: must be > 0"), "{e}");
    let (st, _) = deserialize(&f, &patched(&bytes, 0.5, f64::NAN));
    assert_eq!(st, Status::Error);
    assert!(
        f.last_error().contains("must be finite"),
        "{}",
        f.last_error()
    );
    assert_eq!(f.real("x"), x);
}

#[test]
fn truncated_bytes_are_refused() {
    let f = running::<Decay>("short", 3);
    let bytes = serialize(&f, get_state(&f));
    for n in 0..bytes.len() {
        let (st, s) = deserialize(&f, &bytes[..n]);
        assert_eq!(st, Status::Error, "{n} of {} bytes accepted", bytes.len());
        assert!(s.is_null());
        let e = f.last_error();
        assert!(e.starts_with("fmi2DeSerializeFMUstate: "), "{e}");
    }
}

#[test]
fn deserializing_into_an_existing_state_checks_it_is_ours() {
    let f = running::<Decay>("into", 3);
    let bytes = serialize(&f, get_state(&f));
    let mut s = 0x1234_5678_usize as fmi2FMUstate;
    let st = unsafe {
        abi::deserialize_fmu_state::<Decay>(
            f.c,
            bytes.as_ptr() as *const c_char,
            bytes.len(),
            &mut s,
        )
    };
    assert_eq!(st, Status::Error);
    assert!(f
        .last_error()
        .contains("is not a live state of this instance"));
    let mut mine = get_state(&f);
    let before = mine;
    let st = unsafe {
        abi::deserialize_fmu_state::<Decay>(
            f.c,
            bytes.as_ptr() as *const c_char,
            bytes.len(),
            &mut mine,
        )
    };
    assert_eq!(st, Status::Ok);
    assert_eq!(mine, before, "overwritten in place");
}
