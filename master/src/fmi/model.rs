//! The imported-model abstraction: what the system holds for each FMU file, and what makes
//! its instances. One implementation per FMI version and interface (today [`Fmu`], FMI 2.0
//! Co-Simulation loaded in process); [`open`] chooses it.

use crate::error::Result;
use crate::fmi::isolated::{IsolateOptions, IsolatedModel};
use crate::fmi::model_description::ModelDescription;
use crate::fmi::{Fmu, Instance};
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
    if let (true, Some(options)) = (load, isolate) {
        return Ok(Arc::new(IsolatedModel::open(path, label, options)?));
    }
    if is_fmi3(path, label)? {
        let mut fmu = crate::fmi::fmi3::Fmi3Fmu::open_unloaded_as(path, label)?;
        if load {
            fmu.load()?;
        }
        return Ok(Arc::new(fmu));
    }
    let mut fmu = Fmu::open_unloaded_as(path, label)?;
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
