//! The imported-model abstraction: what the system holds for each FMU file, and what makes
//! its instances. One implementation per FMI version ([`Fmu`], FMI 2.0 Co-Simulation or Model
//! Exchange loaded in process; [`crate::fmi::fmi3::Fmi3Fmu`], FMI 3.0 Co-Simulation or Model
//! Exchange; [`IsolatedModel`] in a server process);
//! [`open`] chooses it.

use crate::error::{Error, Result};
use crate::fmi::isolated::{IsolateOptions, IsolatedModel};
use crate::fmi::model_description::ModelDescription;
use crate::fmi::{Fmu, Instance, MeOptions};
use std::path::Path;
use std::sync::Arc;

/// An imported model, ready to instantiate as often as a system uses it. Shared between
/// clones of a system, so it never changes once opened.
pub trait Model: Send + Sync {
    /// Its model description.
    fn description(&self) -> &ModelDescription;
    /// The file it came from.
    fn path(&self) -> &Path;
    /// How messages name it (its place in a system rather than a temporary file).
    fn label(&self) -> &str;
    /// A new instance named `name` (as in the system).
    fn instantiate(&self, name: &str, logging_on: bool) -> Result<Box<dyn Instance>>;
}

impl Model for Fmu {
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
        Fmu::instantiate(self, name, logging_on)
    }
}

/// The FMI interface a model is run with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Interface {
    CoSimulation,
    /// integrated by the master ([`crate::fmi::me`])
    ModelExchange,
}

impl std::str::FromStr for Interface {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s.to_ascii_lowercase().as_str() {
            "cs" | "cosimulation" | "co-simulation" => Ok(Interface::CoSimulation),
            "me" | "modelexchange" | "model-exchange" => Ok(Interface::ModelExchange),
            _ => Err(format!("unknown interface \"{s}\" (cs or me)")),
        }
    }
}

/// Open the FMU at `path`, named `label` in messages, with the implementation its
/// description calls for. `load: false` unpacks and reads it without loading the binary
/// (enough to describe it: `cosim info`); such a model cannot be instantiated.
pub fn open(path: &Path, label: &str, load: bool) -> Result<Arc<dyn Model>> {
    open_with(path, label, load, None)
}

/// [`open`], its instances isolated in server processes when `isolate` says how to start
/// one (the binary is then loaded by each server, not here).
pub fn open_with(
    path: &Path,
    label: &str,
    load: bool,
    isolate: Option<&IsolateOptions>,
) -> Result<Arc<dyn Model>> {
    open_as(path, label, load, isolate, None, MeOptions::default())
}

/// [`open_with`] with the interface `want`ed (None: Co-Simulation when the FMU offers it,
/// else Model Exchange), Model Exchange integrated as `me` says.
pub fn open_as(
    path: &Path,
    label: &str,
    load: bool,
    isolate: Option<&IsolateOptions>,
    want: Option<Interface>,
    me: MeOptions,
) -> Result<Arc<dyn Model>> {
    if let (true, Some(options)) = (load, isolate) {
        // the server opens the FMU with the default choice (an ME-only FMU runs as ME, with
        // the default solver)
        if want.is_some() || me != MeOptions::default() {
            return Err(Error::invalid(format!(
                "{label}: an isolated FMU runs with its default interface and solver (--interface, --solver and --event-rows cannot be combined with isolation)"
            )));
        }
        return Ok(Arc::new(IsolatedModel::open(path, label, options)?));
    }
    if is_fmi3(path, label)? {
        let mut fmu = crate::fmi::fmi3::Fmi3Fmu::open_unloaded_with(path, label, want, me)?;
        if load {
            fmu.load()?;
        }
        return Ok(Arc::new(fmu));
    }
    let mut fmu = Fmu::open_unloaded_with(path, label, want, me)?;
    if load {
        fmu.load()?;
    }
    Ok(Arc::new(fmu))
}

/// Whether the FMU at `path` says `fmiVersion="3.x"` (read from its description alone, so
/// that each version's importer unpacks what it needs). A file that cannot be read is left to
/// the FMI 2.0 importer, whose messages say what is wrong with it.
fn is_fmi3(path: &Path, label: &str) -> Result<bool> {
    if !path.is_file() {
        return Ok(false);
    }
    let xml = crate::archive::read_entry_text(path, label, "an FMU", "modelDescription.xml");
    Ok(matches!(xml, Ok(Some(x)) if crate::fmi::model_description::fmi3::declares_fmi3(&x)))
}
