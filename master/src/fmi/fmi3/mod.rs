//! FMI 3.0 import: unpack a `.fmu`, read its FMI 3.0 description
//! ([`crate::fmi::model_description::fmi3`]), load the binary from `binaries/<arch>-<os>/` and
//! drive instances through the `fmi3*` C API ([`Fmi3Instance`]).
//!
//! Co-Simulation instances are made with `fmi3InstantiateCoSimulation(eventModeUsed = false,
//! earlyReturnAllowed = false, intermediateUpdate = NULL)`: the FMU steps from communication
//! point to communication point, as an FMI 2.0 one does. Model Exchange instances
//! (`fmi3InstantiateModelExchange`, [`me`]) are integrated by the master's
//! [`crate::fmi::me::MeInstance`], as FMI 2.0 ones are. Clocks, Scheduled Execution and event
//! mode in Co-Simulation are refused where the description is read.

mod ffi;
mod instance;
mod log;
mod me;
mod values;

pub use instance::{Fmi3Direct, Fmi3Instance};

use crate::error::{Error, Result};
use crate::fmi::model::Interface;
use crate::fmi::model_description::ModelDescription;
use crate::fmi::symbols::{self, fmi_functions};
use crate::fmi::{unpack, Instance, MeOptions, Model};
use libloading::Library;
use std::ffi::CString;
use std::path::{Path, PathBuf};
use std::sync::Arc;

fmi_functions! {
    /// The FMI 3.0 functions of both interfaces, of one loaded binary.
    Functions {
    get_version: b"fmi3GetVersion\0": ffi::GetVersion;
    free_instance: b"fmi3FreeInstance\0": ffi::FreeInstance;
    enter_initialization_mode: b"fmi3EnterInitializationMode\0": ffi::EnterInitializationMode;
    exit_initialization_mode: b"fmi3ExitInitializationMode\0": ffi::Plain;
    terminate: b"fmi3Terminate\0": ffi::Plain;
    reset: b"fmi3Reset\0": ffi::Plain;
    get_float32: b"fmi3GetFloat32\0": ffi::Get<f32>;
    get_float64: b"fmi3GetFloat64\0": ffi::Get<f64>;
    get_int8: b"fmi3GetInt8\0": ffi::Get<i8>;
    get_uint8: b"fmi3GetUInt8\0": ffi::Get<u8>;
    get_int16: b"fmi3GetInt16\0": ffi::Get<i16>;
    get_uint16: b"fmi3GetUInt16\0": ffi::Get<u16>;
    get_int32: b"fmi3GetInt32\0": ffi::Get<i32>;
    get_uint32: b"fmi3GetUInt32\0": ffi::Get<u32>;
    get_int64: b"fmi3GetInt64\0": ffi::Get<i64>;
    get_uint64: b"fmi3GetUInt64\0": ffi::Get<u64>;
    get_boolean: b"fmi3GetBoolean\0": ffi::Get<u8>;
    get_string: b"fmi3GetString\0": ffi::Get<*const std::ffi::c_char>;
    get_binary: b"fmi3GetBinary\0": ffi::GetBinary;
    set_float32: b"fmi3SetFloat32\0": ffi::Set<f32>;
    set_float64: b"fmi3SetFloat64\0": ffi::Set<f64>;
    set_int8: b"fmi3SetInt8\0": ffi::Set<i8>;
    set_uint8: b"fmi3SetUInt8\0": ffi::Set<u8>;
    set_int16: b"fmi3SetInt16\0": ffi::Set<i16>;
    set_uint16: b"fmi3SetUInt16\0": ffi::Set<u16>;
    set_int32: b"fmi3SetInt32\0": ffi::Set<i32>;
    set_uint32: b"fmi3SetUInt32\0": ffi::Set<u32>;
    set_int64: b"fmi3SetInt64\0": ffi::Set<i64>;
    set_uint64: b"fmi3SetUInt64\0": ffi::Set<u64>;
    set_boolean: b"fmi3SetBoolean\0": ffi::Set<u8>;
    set_string: b"fmi3SetString\0": ffi::Set<*const std::ffi::c_char>;
    set_binary: b"fmi3SetBinary\0": ffi::SetBinary;
    }
}

fmi_functions! {
    /// The FMI 3.0 Co-Simulation functions.
    CsFunctions {
    instantiate: b"fmi3InstantiateCoSimulation\0": ffi::InstantiateCoSimulation;
    do_step: b"fmi3DoStep\0": ffi::DoStep;
    }
}

fmi_functions! {
    /// The FMI 3.0 Model Exchange functions (fmi3GetDirectionalDerivative is loaded apart,
    /// when the FMU declares it).
    MeFunctions {
    instantiate: b"fmi3InstantiateModelExchange\0": ffi::InstantiateModelExchange;
    enter_event_mode: b"fmi3EnterEventMode\0": ffi::Plain;
    update_discrete_states: b"fmi3UpdateDiscreteStates\0": ffi::UpdateDiscreteStates;
    enter_continuous_time_mode: b"fmi3EnterContinuousTimeMode\0": ffi::Plain;
    completed_integrator_step: b"fmi3CompletedIntegratorStep\0": ffi::CompletedIntegratorStep;
    set_time: b"fmi3SetTime\0": ffi::SetTime;
    set_continuous_states: b"fmi3SetContinuousStates\0": ffi::SetArray;
    get_derivatives: b"fmi3GetContinuousStateDerivatives\0": ffi::GetArray;
    get_event_indicators: b"fmi3GetEventIndicators\0": ffi::GetArray;
    get_continuous_states: b"fmi3GetContinuousStates\0": ffi::GetArray;
    get_nominals: b"fmi3GetNominalsOfContinuousStates\0": ffi::GetArray;
    get_number_of_event_indicators: b"fmi3GetNumberOfEventIndicators\0": ffi::GetNumber;
    get_number_of_continuous_states: b"fmi3GetNumberOfContinuousStates\0": ffi::GetNumber;
    }
}

/// A loaded binary. Field order matters: the library is unloaded before the unpacked
/// directory is removed.
pub(crate) struct Api {
    pub(crate) f: Functions,
    /// The functions of the interface the FMU runs with.
    pub(crate) cs: Option<CsFunctions>,
    pub(crate) me: Option<MeFunctions>,
    /// fmi3GetDirectionalDerivative, when the interface's element declares
    /// providesDirectionalDerivatives and the binary exports it.
    pub(crate) directional: Option<ffi::GetDirectionalDerivative>,
    /// Set when an instance returned fmi3Fatal: nothing of this FMU is called again.
    pub(crate) fatal: std::sync::atomic::AtomicBool,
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

/// An imported FMI 3.0 FMU, Co-Simulation or Model Exchange.
pub struct Fmi3Fmu {
    md: Arc<ModelDescription>,
    path: PathBuf,
    label: String,
    model_identifier: String,
    /// The interface this FMU is run with.
    pub interface: Interface,
    me_options: MeOptions,
    /// The resources folder as FMI 3.0 passes it: an absolute path ending in `/`.
    resource_path: String,
    platforms: Vec<String>,
    dir: Option<tempfile::TempDir>,
    api: Option<Arc<Api>>,
}

impl Fmi3Fmu {
    /// Unpack an FMI 3.0 FMU and read its description, without loading the binary.
    pub fn open_unloaded_as(path: &Path, label: &str) -> Result<Fmi3Fmu> {
        Fmi3Fmu::open_unloaded_with(path, label, None, MeOptions::default())
    }

    /// [`Fmi3Fmu::open_unloaded_as`] with the interface `want`ed (None: Co-Simulation when
    /// the FMU offers it, else Model Exchange), Model Exchange integrated as `me_options` say.
    pub fn open_unloaded_with(
        path: &Path,
        label: &str,
        want: Option<Interface>,
        me_options: MeOptions,
    ) -> Result<Fmi3Fmu> {
        let unpacked = unpack::unpack(path, label, want, &unpack::FMI3)?;
        let resources = unpacked.dir.path().join("resources");
        let resource_path = format!("{}/", resources.display());
        Ok(Fmi3Fmu {
            md: Arc::new(unpacked.md),
            path: path.to_path_buf(),
            label: label.to_string(),
            model_identifier: unpacked.model_identifier,
            interface: unpacked.interface,
            me_options,
            resource_path,
            platforms: unpacked.platforms,
            dir: Some(unpacked.dir),
            api: None,
        })
    }

    /// Load the binary for this platform (once).
    pub fn load(&mut self) -> Result<()> {
        if self.api.is_some() {
            return Ok(());
        }
        let (label, id) = (&self.label, &self.model_identifier);
        let lib =
            unpack::open_binary(self.dir.as_ref(), label, id, &self.platforms, &unpack::FMI3)?;
        let f = Functions::load(&lib, label)?;
        symbols::check_version(f.get_version, "fmi3GetVersion", 3, label)?;
        let (cs, me) = match self.interface {
            Interface::CoSimulation => (Some(CsFunctions::load(&lib, label)?), None),
            Interface::ModelExchange => (None, Some(MeFunctions::load(&lib, label)?)),
        };
        let declared = unpack::declares_directional_derivative(&self.md, self.interface);
        // SAFETY: the symbol is fmi3GetDirectionalDerivative with this signature; the library
        // outlives the pointer (see `Api`).
        let directional = declared
            .then(|| unsafe {
                lib.get::<ffi::GetDirectionalDerivative>(b"fmi3GetDirectionalDerivative\0")
                    .ok()
                    .map(|s| *s)
            })
            .flatten();
        self.api = Some(Arc::new(Api {
            f,
            cs,
            me,
            directional,
            fatal: std::sync::atomic::AtomicBool::new(false),
            lib: std::mem::ManuallyDrop::new(lib),
            _dir: self.dir.take().expect("checked above"),
        }));
        Ok(())
    }
}

impl Model for Fmi3Fmu {
    fn description(&self) -> &ModelDescription {
        &self.md
    }
    fn path(&self) -> &Path {
        &self.path
    }
    fn label(&self) -> &str {
        &self.label
    }
    fn instantiate(&self, name: &str, logging_on: bool) -> Result<Box<dyn Instance>> {
        let Some(api) = &self.api else {
            return Err(Error::invalid(format!(
                "{}: the binary is not loaded",
                self.path.display()
            )));
        };
        let c_name = CString::new(name)
            .map_err(|_| Error::invalid(format!("instance name {name:?} contains NUL")))?;
        let token = CString::new(self.md.guid.as_str()).unwrap_or_default();
        let resources = CString::new(self.resource_path.as_str()).unwrap_or_default();
        let inner = Fmi3Instance::new(
            api.clone(),
            self.md.clone(),
            c_name,
            &token,
            &resources,
            logging_on,
        )?;
        Ok(match self.interface {
            Interface::CoSimulation => Box::new(inner),
            Interface::ModelExchange => Box::new(crate::fmi::me::MeInstance::new(
                Box::new(inner),
                &self.md,
                &self.me_options,
            )?),
        })
    }
}
