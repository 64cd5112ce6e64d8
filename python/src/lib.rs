//! `vdcosim._vdcosim`: the `cosim` library for Python, the thin compiled layer under
//! `python/vdcosim/__init__.py` (which shapes results into NumPy/pandas and holds the
//! keyword-argument API). Everything a run does is the library's, driven as `cosim run` and
//! `cosim simulate` drive it (master/cli/src/cli.rs): the same defaults, the same messages.
//!
//! - [`loaded::Loaded`]: a system (an SSP, or one FMU) loaded once; whole runs with the GIL
//!   released, and step-wise control.
//! - [`info`]: `vdcosim.info(path)` as a dict.
//! - The library's log messages go to Python's `logging` (logger `vdcosim`).

mod info;
mod loaded;
mod results;

use pyo3::prelude::*;

pyo3::create_exception!(
    vdcosim,
    SimulationError,
    pyo3::exceptions::PyException,
    "A run failed: bad input, an FMU error, an interrupted run. `str(e)` is the one-line \
     message `cosim` prints after `error: `; `instance`, `call` and `time` say where (None \
     when not known), `rows` holds the results up to the failure."
);

/// The library's messages to `logging.getLogger("vdcosim")`: what FMUs say at INFO (WARNING
/// for their warnings and errors, which Python shows without configuration), the master's
/// warnings at WARNING.
struct PyLogger;

impl log::Log for PyLogger {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        cosim::log_shown(metadata)
    }

    fn log(&self, record: &log::Record) {
        if !self.enabled(record.metadata()) {
            return;
        }
        let level = match record.level() {
            log::Level::Error => 40,
            log::Level::Warn => 30,
            _ => 20,
        };
        let text = record.args().to_string();
        Python::with_gil(|py| {
            let logged = py
                .import("logging")
                .and_then(|l| l.call_method1("getLogger", ("vdcosim",)))
                .and_then(|l| l.call_method1("log", (level, text)));
            if let Err(e) = logged {
                e.print(py);
            }
        });
    }

    fn flush(&self) {}
}

static LOGGER: PyLogger = PyLogger;

/// Does the glob `pattern` match `text`, as `--record`/`--panel` patterns do (`*`, `?`;
/// brackets and braces literal)?
#[pyfunction]
fn glob_match(pattern: &str, text: &str) -> bool {
    cosim::observer::select::glob_match(pattern, text)
}

#[pymodule]
fn _vdcosim(m: &Bound<'_, PyModule>) -> PyResult<()> {
    if log::set_logger(&LOGGER).is_ok() {
        log::set_max_level(log::LevelFilter::Info);
    }
    m.add("SimulationError", m.py().get_type::<SimulationError>())?;
    m.add_class::<loaded::Loaded>()?;
    m.add_function(wrap_pyfunction!(info::info, m)?)?;
    m.add_function(wrap_pyfunction!(glob_match, m)?)?;
    m.add("ALGORITHMS", vec!["gauss-seidel", "jacobi"])?;
    Ok(())
}
