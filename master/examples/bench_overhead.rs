//! Benchmark: cosim's cost per FMU-step against a hand-written loop calling the same FMUs'
//! fmi2SetReal / fmi2DoStep / fmi2GetReal directly, measured side by side in one run.
//!
//! System: road (Pulse) -> car (QuarterCar), as systems/exp3_quarter_car.ssp, and the
//! trivial Pulse FMU alone. Each case runs `REPEAT` times interleaved; the best time counts.
//!
//! Then the same two systems with every FMU isolated (`fmi::isolated`: one server process
//! per instance, this executable serving), against in process: the cost of a call round
//! trip (an isolated Real-only step is one round trip: set inputs, step, get outputs).
//!
//! usage: cargo run --release -p cosim --example bench_overhead -- [STEPS] [--case NAME]
//! (`--case`: one case, once, no comparison: hand-rare, cosim-rare, hand-rec, cosim-rec,
//! hand-trivial, cosim-trivial; what scripts/bench_callgrind.sh counts instructions of)
//! (needs target/fmus/*.fmu and systems/*.ssp: bash scripts/build.sh)

use cosim::algorithm::{self, Algorithm, RunOptions};
use cosim::archive::extract_zip;
use cosim::observer::{CsvWriter, Observer};
use cosim::ssp::SspPackage;
use cosim::system::System;
use fmi_standard::fmi2::ffi::*;
use fmi_standard::fmi2::Status;
use libloading::Library;
use std::ffi::{c_char, c_int, c_uint, c_void, CString};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

const REPEAT: usize = 5;
const H: f64 = 1e-4;

type Component = fmi2Component;
const OK: fmi2Status = Status::Ok as fmi2Status;

extern "C" {
    /// cosim's C logger (logger_shim.c); with a NULL environment it prints nothing.
    fn cosim_fmi2_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        message: *const c_char,
        ...
    );
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

/// The hand-written side: raw function pointers of one loaded FMU.
struct Raw {
    _lib: Library,
    _dir: tempfile::TempDir,
    instantiate: fmi2InstantiateTYPE,
    setup: fmi2SetupExperimentTYPE,
    enter: fmi2EnterInitializationModeTYPE,
    exit: fmi2ExitInitializationModeTYPE,
    set_real: fmi2SetRealTYPE,
    get_real: fmi2GetRealTYPE,
    set_integer: fmi2SetIntegerTYPE,
    do_step: fmi2DoStepTYPE,
    free_instance: fmi2FreeInstanceTYPE,
    guid: CString,
    md: cosim::model_description::ModelDescription,
}

impl Raw {
    fn load(fmu: &Path) -> Raw {
        let dir = tempfile::tempdir().unwrap();
        extract_zip(fmu, "bench", dir.path(), "an FMU", &|_| true).unwrap();
        let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml")).unwrap();
        let md = cosim::model_description::ModelDescription::parse(&xml, "md").unwrap();
        let id = md.co_simulation.as_ref().unwrap().model_identifier.clone();
        let lib =
            unsafe { Library::new(dir.path().join(format!("binaries/linux64/{id}.so"))) }.unwrap();
        unsafe {
            Raw {
                instantiate: *lib.get(b"fmi2Instantiate\0").unwrap(),
                setup: *lib.get(b"fmi2SetupExperiment\0").unwrap(),
                enter: *lib.get(b"fmi2EnterInitializationMode\0").unwrap(),
                exit: *lib.get(b"fmi2ExitInitializationMode\0").unwrap(),
                set_real: *lib.get(b"fmi2SetReal\0").unwrap(),
                get_real: *lib.get(b"fmi2GetReal\0").unwrap(),
                set_integer: *lib.get(b"fmi2SetInteger\0").unwrap(),
                do_step: *lib.get(b"fmi2DoStep\0").unwrap(),
                free_instance: *lib.get(b"fmi2FreeInstance\0").unwrap(),
                guid: CString::new(md.guid.clone()).unwrap(),
                md,
                _lib: lib,
                _dir: dir,
            }
        }
    }

    fn vr(&self, name: &str) -> c_uint {
        self.md.variable(name).unwrap().value_reference
    }

    fn outputs(&self) -> Vec<c_uint> {
        self.md
            .variables
            .iter()
            .filter(|v| v.causality == cosim::model_description::Causality::Output)
            .map(|v| v.value_reference)
            .collect()
    }

    /// Instantiate and set up the experiment as cosim does (start 0, stop time defined).
    fn new_instance(&self, cb: &fmi2CallbackFunctions, stop: f64) -> Component {
        let name = CString::new("bench").unwrap();
        let c = unsafe {
            (self.instantiate)(
                name.as_ptr(),
                fmi2CoSimulation,
                self.guid.as_ptr(),
                std::ptr::null(),
                cb,
                0,
                0,
            )
        };
        assert!(!c.is_null());
        unsafe { assert_eq!((self.setup)(c, fmi2False, 0.0, 0.0, fmi2True, stop), OK) };
        c
    }
}

fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(cosim_fmi2_logger),
        allocateMemory: Some(calloc),
        freeMemory: Some(free),
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

/// The hand-written master for road -> car: the same calls cosim makes, nothing else.
/// With `record`, every output is read each step and written as CSV with ryu.
fn hand_loop(road: &Raw, car: &Raw, steps: usize, record: Option<&Path>) -> f64 {
    let cb = callbacks();
    let stop = steps as f64 * H;
    let (r, c) = (road.new_instance(&cb, stop), car.new_instance(&cb, stop));
    let set = |raw: &Raw, inst, name: &str, v: f64| unsafe {
        assert_eq!((raw.set_real)(inst, &raw.vr(name), 1, &v), OK)
    };
    set(road, r, "amplitude", 0.05);
    set(road, r, "startTime", 0.5);
    unsafe { assert_eq!((road.set_integer)(r, &road.vr("nperiod"), 1, &1), OK) };
    let (y, zr) = (road.vr("y"), car.vr("zr"));
    let (road_out, car_out) = (road.outputs(), car.outputs());
    let mut rv = vec![0.0; road_out.len()];
    let mut cv = vec![0.0; car_out.len()];
    let mut out = record
        .map(|p| std::io::BufWriter::with_capacity(1 << 20, std::fs::File::create(p).unwrap()));
    let mut fmt = ryu::Buffer::new();
    let mut line = Vec::with_capacity(256);
    let started = Instant::now();
    unsafe {
        assert_eq!((road.enter)(r), OK);
        assert_eq!((car.enter)(c), OK);
        let mut v = 0.0;
        (road.get_real)(r, &y, 1, &mut v);
        (car.set_real)(c, &zr, 1, &v);
        assert_eq!((road.exit)(r), OK);
        assert_eq!((car.exit)(c), OK);
        for k in 0..steps {
            let t = k as f64 * H;
            if (road.do_step)(r, t, H, fmi2True) != OK {
                panic!("road step failed");
            }
            (road.get_real)(r, &y, 1, &mut v);
            (car.set_real)(c, &zr, 1, &v);
            if (car.do_step)(c, t, H, fmi2True) != OK {
                panic!("car step failed");
            }
            if let Some(w) = out.as_mut() {
                (road.get_real)(r, road_out.as_ptr(), road_out.len(), rv.as_mut_ptr());
                (car.get_real)(c, car_out.as_ptr(), car_out.len(), cv.as_mut_ptr());
                line.clear();
                line.extend_from_slice(fmt.format((k + 1) as f64 * H).as_bytes());
                for x in rv.iter().chain(&cv) {
                    line.push(b',');
                    line.extend_from_slice(fmt.format(*x).as_bytes());
                }
                line.push(b'\n');
                w.write_all(&line).unwrap();
            }
        }
    }
    if let Some(mut w) = out {
        w.flush().unwrap();
    }
    let secs = started.elapsed().as_secs_f64();
    unsafe {
        (road.free_instance)(r);
        (car.free_instance)(c);
    }
    secs
}

/// The trivial Pulse FMU alone, unconnected and recorded rarely: doStep only (what cosim
/// calls too).
fn hand_loop_trivial(road: &Raw, steps: usize) -> f64 {
    let cb = callbacks();
    let r = road.new_instance(&cb, steps as f64 * H);
    let started = Instant::now();
    unsafe {
        (road.enter)(r);
        (road.exit)(r);
        for k in 0..steps {
            if (road.do_step)(r, k as f64 * H, H, fmi2True) != OK {
                panic!("step failed");
            }
        }
    }
    let secs = started.elapsed().as_secs_f64();
    unsafe { (road.free_instance)(r) };
    secs
}

fn cosim_run(
    sys: &System,
    steps: usize,
    record_every_step: bool,
    out: &Path,
    only: &[String],
) -> f64 {
    let stop = steps as f64 * H;
    let opts = RunOptions {
        start: 0.0,
        stop,
        step: H,
        output_interval: if record_every_step { H } else { stop },
        algorithm: Algorithm::GaussSeidel,
        tolerance: None,
        max_steps: None,
        loop_tolerance: None,
        loop_max_iterations: None,
    };
    let cols = algorithm::columns(sys, only, true).unwrap();
    // the previous case's file is deleted here, untimed, as File::create's truncation was: the
    // writer replaces the target only when it finishes (a rename, which would free the old
    // file's blocks inside the timed part)
    let _ = std::fs::remove_file(out);
    let mut csv = CsvWriter::create(out, &cols).unwrap();
    let started = Instant::now();
    let observers: &mut [&mut dyn Observer] = &mut [&mut csv];
    algorithm::run(sys, &opts, &cols, observers, None).unwrap();
    started.elapsed().as_secs_f64()
}

fn isolated(pkg: &SspPackage) -> System {
    let isolation = cosim::system::Isolation {
        server: Some(cosim::fmi::IsolateOptions {
            program: std::env::current_exe().unwrap(),
            args: vec!["__fmu-server".into()],
            call_timeout: None,
        }),
        all: true,
    };
    System::from_ssp_with(pkg, true, &isolation).unwrap()
}

fn main() {
    // this executable is also the FMU server of the isolated cases
    if std::env::args().nth(1).as_deref() == Some("__fmu-server") {
        cosim::fmi::isolated::server::serve().unwrap();
        return;
    }
    let mut steps = 100_000;
    let mut case = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        if a == "--case" {
            case = Some(args.next().expect("--case NAME"));
        } else {
            steps = a.parse().expect("STEPS: a number of steps");
        }
    }
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let road = Raw::load(&root.join("target/fmus/Pulse.fmu"));
    let car = Raw::load(&root.join("target/fmus/QuarterCar.fmu"));
    let pkg = SspPackage::open(&root.join("systems/exp3_quarter_car.ssp")).unwrap();
    let sys = System::from_ssp(&pkg, true).unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let csv = tmp.path().join("out.csv");

    // a Pulse-only system for the trivial-FMU case
    let pulse_dir = tempfile::tempdir().unwrap();
    std::fs::create_dir_all(pulse_dir.path().join("resources")).unwrap();
    std::fs::copy(
        root.join("target/fmus/Pulse.fmu"),
        pulse_dir.path().join("resources/Pulse.fmu"),
    )
    .unwrap();
    std::fs::write(
        pulse_dir.path().join("SystemStructure.ssd"),
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="pulse" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription">
  <ssd:System name="pulse"><ssd:Elements>
    <ssd:Component name="p" source="resources/Pulse.fmu"/>
  </ssd:Elements></ssd:System>
</ssd:SystemStructureDescription>"#,
    )
    .unwrap();
    let pulse_pkg = SspPackage::open(pulse_dir.path()).unwrap();
    let pulse_sys = System::from_ssp(&pulse_pkg, true).unwrap();
    let ns = |secs: f64, n: f64| secs / n * 1e9;
    if let Some(case) = case {
        // one case once, for an instruction count (scripts/bench_callgrind.sh)
        let t = match case.as_str() {
            "hand-rare" => hand_loop(&road, &car, steps, None),
            "cosim-rare" => cosim_run(&sys, steps, false, &csv, &[]),
            "hand-rec" => hand_loop(&road, &car, steps, Some(&csv)),
            "cosim-rec" => cosim_run(&sys, steps, true, &csv, &[]),
            "hand-trivial" => hand_loop_trivial(&road, steps),
            "cosim-trivial" => cosim_run(&pulse_sys, steps, false, &csv, &["p.y".to_string()]),
            other => panic!("unknown case {other:?} (hand-rare, cosim-rare, hand-rec, cosim-rec, hand-trivial, cosim-trivial)"),
        };
        println!("{case}: {steps} steps, {:.1} ns/step", ns(t, steps as f64));
        return;
    }
    let sys_iso = isolated(&pkg);
    let pulse_iso = isolated(&pulse_pkg);

    let fmu_steps = (steps * 2) as f64;
    let (mut h_rare, mut c_rare, mut h_rec, mut c_rec, mut h_triv, mut c_triv) = (
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
    );
    for _ in 0..REPEAT {
        // interleaved so that machine noise hits both sides alike
        h_rare = h_rare.min(hand_loop(&road, &car, steps, None));
        c_rare = c_rare.min(cosim_run(&sys, steps, false, &csv, &[]));
        h_rec = h_rec.min(hand_loop(&road, &car, steps, Some(&csv)));
        c_rec = c_rec.min(cosim_run(&sys, steps, true, &csv, &[]));
        h_triv = h_triv.min(hand_loop_trivial(&road, steps));
        c_triv = c_triv.min(cosim_run(
            &pulse_sys,
            steps,
            false,
            &csv,
            &["p.y".to_string()],
        ));
    }
    println!(
        "cosim per-step overhead vs a hand-written loop ({steps} steps of {H} s, best of {REPEAT})"
    );
    println!(
        "{:<44} {:>12} {:>12} {:>7}",
        "case", "hand ns/FMU-step", "cosim", "ratio"
    );
    let row = |name: &str, h: f64, c: f64, n: f64| {
        println!(
            "{:<44} {:>12.1} {:>12.1} {:>7.3}",
            name,
            ns(h, n),
            ns(c, n),
            c / h
        );
    };
    row(
        "road -> quarter car, recorded rarely",
        h_rare,
        c_rare,
        fmu_steps,
    );
    row(
        "road -> quarter car, all outputs every step",
        h_rec,
        c_rec,
        fmu_steps,
    );
    row("trivial FMU (Pulse) alone", h_triv, c_triv, steps as f64);

    let (mut i_rare, mut i_triv) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..REPEAT {
        i_rare = i_rare.min(cosim_run(&sys_iso, steps, false, &csv, &[]));
        i_triv = i_triv.min(cosim_run(
            &pulse_iso,
            steps,
            false,
            &csv,
            &["p.y".to_string()],
        ));
    }
    println!();
    println!(
        "isolated FMUs (one server process each) vs in process, cosim both (best of {REPEAT})"
    );
    println!(
        "{:<44} {:>12} {:>12} {:>12}",
        "case", "in-process", "isolated", "difference"
    );
    let row = |name: &str, p: f64, i: f64, n: f64| {
        println!(
            "{:<44} {:>12.1} {:>12.1} {:>12.1}",
            name,
            ns(p, n),
            ns(i, n),
            ns(i - p, n)
        );
    };
    println!("(ns per FMU-step; each isolated FMU-step is one call round trip)");
    row(
        "road -> quarter car, recorded rarely",
        c_rare,
        i_rare,
        fmu_steps,
    );
    row("trivial FMU (Pulse) alone", c_triv, i_triv, steps as f64);
}
