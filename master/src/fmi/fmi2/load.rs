//! An FMI 2.0 binary: loaded for this platform, its functions resolved once (the required
//! ones as plain function pointers, the optional ones when present), the library kept while
//! any instance lives.

use super::{fmi2_api, Component, Fmu};
use crate::error::Result;
use crate::fmi::me::functions::MeFunctions;
use crate::fmi::model::Interface;
use crate::fmi::{symbols, unpack};
use fmi_standard::fmi2::ffi;
use fmi_standard::fmi2::Status;
use libloading::Library;
use std::ffi::c_int;
use std::sync::Arc;

fmi2_api! {
    /// The FMI 2.0 functions common to Co-Simulation and Model Exchange.
    Functions {
    get_version: b"fmi2GetVersion\0": ffi::fmi2GetVersionTYPE;
    instantiate: b"fmi2Instantiate\0": ffi::fmi2InstantiateTYPE;
    free_instance: b"fmi2FreeInstance\0": ffi::fmi2FreeInstanceTYPE;
    setup_experiment: b"fmi2SetupExperiment\0": ffi::fmi2SetupExperimentTYPE;
    enter_initialization_mode: b"fmi2EnterInitializationMode\0": ffi::fmi2EnterInitializationModeTYPE;
    exit_initialization_mode: b"fmi2ExitInitializationMode\0": ffi::fmi2ExitInitializationModeTYPE;
    terminate: b"fmi2Terminate\0": ffi::fmi2TerminateTYPE;
    get_real: b"fmi2GetReal\0": ffi::fmi2GetRealTYPE;
    get_integer: b"fmi2GetInteger\0": ffi::fmi2GetIntegerTYPE;
    get_boolean: b"fmi2GetBoolean\0": ffi::fmi2GetBooleanTYPE;
    get_string: b"fmi2GetString\0": ffi::fmi2GetStringTYPE;
    set_real: b"fmi2SetReal\0": ffi::fmi2SetRealTYPE;
    set_integer: b"fmi2SetInteger\0": ffi::fmi2SetIntegerTYPE;
    set_boolean: b"fmi2SetBoolean\0": ffi::fmi2SetBooleanTYPE;
    set_string: b"fmi2SetString\0": ffi::fmi2SetStringTYPE;
    }
}

fmi2_api! {
    /// The FMI 2.0 Co-Simulation functions used (besides the common ones).
    CsFunctions {
    do_step: b"fmi2DoStep\0": ffi::fmi2DoStepTYPE;
    }
}

/// fmi2DoStep of a Model Exchange FMU, which has none: an error status, which the step's
/// out-of-line path reports as such ([`Fmi2Instance`] calls fmi2DoStep without looking).
///
/// [`Fmi2Instance`]: super::Fmi2Instance
unsafe extern "C" fn no_do_step(_: Component, _: f64, _: f64, _: c_int) -> c_int {
    Status::Error as c_int
}

/// Optional functions: only used when present.
pub(crate) struct Optional {
    pub(super) get_boolean_status: Option<ffi::fmi2GetBooleanStatusTYPE>,
    pub(super) get_real_status: Option<ffi::fmi2GetRealStatusTYPE>,
    /// fmi2Reset (required by the standard, but some exporters leave it out)
    pub(super) reset: Option<ffi::fmi2ResetTYPE>,
    /// fmi2GetDirectionalDerivative, when the FMU says it provides it
    pub(crate) directional_derivative: Option<ffi::fmi2GetDirectionalDerivativeTYPE>,
}

/// A loaded binary. Field order matters: the library is unloaded before the unpacked
/// directory is removed.
pub(crate) struct Api {
    pub(super) f: Functions,
    /// fmi2DoStep, resolved at load: a Co-Simulation FMU's, else [`no_do_step`]
    pub(super) do_step: ffi::fmi2DoStepTYPE,
    /// set for a Model Exchange FMU
    pub(crate) me: Option<MeFunctions>,
    pub(crate) opt: Optional,
    /// Set when any instance returned fmi2Fatal: FMI 2.0 then forbids every further call to
    /// every instance of this FMU, fmi2FreeInstance included, so nothing is freed or unloaded.
    pub(super) fatal: std::sync::atomic::AtomicBool,
    lib: std::mem::ManuallyDrop<Library>,
    _dir: tempfile::TempDir,
}

impl Drop for Api {
    fn drop(&mut self) {
        if !self.fatal.load(std::sync::atomic::Ordering::Relaxed) {
            // SAFETY: dropped once, after every instance (they hold the Arc).
            unsafe { std::mem::ManuallyDrop::drop(&mut self.lib) };
        }
    }
}

impl Fmu {
    /// Load the binary for this platform (once).
    pub fn load(&mut self) -> Result<()> {
        if self.api.is_some() {
            return Ok(());
        }
        let (label, id) = (&self.label, &self.model_identifier);
        let lib =
            unpack::open_binary(self.dir.as_ref(), label, id, &self.platforms, &unpack::FMI2)?;
        let f = Functions::load(&lib, label)?;
        let (do_step, me) = match self.interface {
            Interface::CoSimulation => (CsFunctions::load(&lib, label)?.do_step, None),
            Interface::ModelExchange => (
                no_do_step as ffi::fmi2DoStepTYPE,
                Some(MeFunctions::load(&lib, label)?),
            ),
        };
        let provides_directional =
            unpack::declares_directional_derivative(&self.md, self.interface);
        // SAFETY: optional symbols with their FMI 2.0 signatures.
        let opt = unsafe {
            Optional {
                get_boolean_status: lib.get(b"fmi2GetBooleanStatus\0").ok().map(|s| *s),
                get_real_status: lib.get(b"fmi2GetRealStatus\0").ok().map(|s| *s),
                reset: lib.get(b"fmi2Reset\0").ok().map(|s| *s),
                directional_derivative: if provides_directional {
                    lib.get(b"fmi2GetDirectionalDerivative\0").ok().map(|s| *s)
                } else {
                    None
                },
            }
        };
        symbols::check_version(f.get_version, "fmi2GetVersion", 2, label)?;
        self.api = Some(Arc::new(Api {
            f,
            do_step,
            me,
            opt,
            fatal: std::sync::atomic::AtomicBool::new(false),
            lib: std::mem::ManuallyDrop::new(lib),
            _dir: self.dir.take().expect("checked above"),
        }));
        Ok(())
    }
}
