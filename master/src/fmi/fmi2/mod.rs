//! FMI 2.0 import: unpack a `.fmu`, read its modelDescription, load the binary for this
//! platform, and drive instances through the C API ([`Fmi2Instance`], a [`crate::fmi::Instance`]).
//! Co-Simulation is driven here; a Model Exchange instance is the same [`Fmi2Instance`] (the
//! functions common to both interfaces) that [`crate::fmi::me`] integrates. This folder,
//! `me/functions.rs`, `fmi/symbols.rs` and `logger_shim.c` are the only places in the master
//! that touch raw pointers.
//!
//! By concern: the archive and its description (here; unpacked, the interface chosen and the
//! binary found by `fmi/unpack.rs`, shared with FMI 3.0), the binary and its functions
//! (`load.rs`), an instance's life from instantiation to free (`instance.rs`) and the messages
//! of its FMU (`messages.rs`), its values (`values.rs`) and its step (`step.rs`).

mod instance;
mod load;
mod messages;
mod step;
mod values;

pub use instance::Fmi2Instance;
pub(crate) use load::Api;
pub use messages::{MAX_HELD, MAX_MESSAGE};

use crate::error::{Error, Result};
use crate::fmi::me::MeOptions;
use crate::fmi::model::Interface;
use crate::fmi::model_description::ModelDescription;
use crate::fmi::unpack;
use fmi_standard::fmi2::ffi;
use fmi_standard::fmi2::Status;
use std::ffi::c_int;
use std::path::{Path, PathBuf};
use std::sync::Arc;

pub(crate) use ffi::fmi2Component as Component;

/// The loader of a set of required FMI 2.0 functions (the common, the CS and the ME ones).
pub(crate) use crate::fmi::symbols::fmi_functions as fmi2_api;

pub(crate) const OK: c_int = Status::Ok as c_int;
const WARNING: c_int = Status::Warning as c_int;
const DISCARD: c_int = Status::Discard as c_int;
const FATAL: c_int = Status::Fatal as c_int;

/// Where the messages of FMUs go (the `log` target): a front end prints them as they are.
pub const LOG_TARGET: &str = "fmu";

/// An imported FMU: unpacked and described, and (once [`Fmu::load`]ed) its binary loaded,
/// ready to instantiate (several times).
pub struct Fmu {
    pub md: ModelDescription,
    /// The `.fmu` it came from.
    pub path: PathBuf,
    /// How messages name it.
    pub label: String,
    model_identifier: String,
    /// The interface this FMU is run with.
    pub interface: Interface,
    /// How a Model Exchange FMU is integrated.
    pub me_options: MeOptions,
    resources_uri: String,
    /// The platforms the FMU has binaries for (`binaries/<platform>/` in the archive).
    platforms: Vec<String>,
    /// The unpacked files until the binary is loaded (then `Api` owns them).
    dir: Option<tempfile::TempDir>,
    api: Option<Arc<Api>>,
}

/// `file://` URI of a directory (the FMU's resources), as `fmi2Instantiate` takes it.
fn file_uri(path: &Path) -> Result<String> {
    url::Url::from_directory_path(path)
        .map(String::from)
        .map_err(|()| Error::invalid(format!("{}: not an absolute directory", path.display())))
}

impl Fmu {
    /// Read only the modelDescription of a `.fmu` (for `cosim info`), without loading it.
    pub fn read_model_description(path: &Path) -> Result<ModelDescription> {
        let shown = path.display().to_string();
        let xml = crate::archive::read_entry_text(path, &shown, "an FMU", "modelDescription.xml")?
            .ok_or_else(|| {
                Error::invalid(format!(
                    "{shown} is not an FMU: it has no modelDescription.xml"
                ))
            })?;
        ModelDescription::parse(&xml, &format!("{shown}/modelDescription.xml"))
    }

    /// Unpack a Co-Simulation FMU and read its description, without loading the binary
    /// ([`Fmu::load`] does), naming the FMU `label` in messages (e.g. its place in an SSP
    /// rather than the temporary file it was unpacked to). [`crate::fmi::open`] is the way in.
    pub fn open_unloaded_as(path: &Path, label: &str) -> Result<Fmu> {
        Fmu::open_unloaded_with(path, label, None, MeOptions::default())
    }

    /// [`Fmu::open_unloaded_as`] with the interface `want`ed (None: Co-Simulation when the FMU
    /// offers it, else Model Exchange), a Model Exchange FMU integrated as `me_options` say.
    pub fn open_unloaded_with(
        path: &Path,
        label: &str,
        want: Option<Interface>,
        me_options: MeOptions,
    ) -> Result<Fmu> {
        let unpacked = unpack::unpack(path, label, want, &unpack::FMI2)?;
        let resources_uri = file_uri(&unpacked.dir.path().join("resources"))?;
        Ok(Fmu {
            md: unpacked.md,
            path: path.to_path_buf(),
            label: label.to_string(),
            model_identifier: unpacked.model_identifier,
            interface: unpacked.interface,
            me_options,
            resources_uri,
            platforms: unpacked.platforms,
            dir: Some(unpacked.dir),
            api: None,
        })
    }
}
