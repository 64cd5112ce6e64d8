//! The committed modelDescription of each FMU (FMI 2.0 in `modeldescriptions/`, FMI 3.0 in
//! `modeldescriptions/fmi3/`), and the tests that they match the code.
//! (The `.fmu` archive is written by `fmus/fmu-package` from the built library, which hands
//! over its generated files through [`crate::metadata`].)

use crate::model::Model;
use crate::xml;
use std::path::{Path, PathBuf};

/// The committed copy of a model's description: `<workspace>/modeldescriptions/<id>.xml`.
pub fn committed_path<M: Model>(crate_dir: &Path) -> PathBuf {
    crate_dir
        .join("../../modeldescriptions")
        .join(format!("{}.xml", M::MODEL_IDENTIFIER))
}

/// The committed copy of a model's FMI 3.0 description: `<workspace>/modeldescriptions/fmi3/<id>.xml`.
pub fn committed_path_fmi3<M: Model>(crate_dir: &Path) -> PathBuf {
    crate_dir
        .join("../../modeldescriptions/fmi3")
        .join(format!("{}.xml", M::MODEL_IDENTIFIER))
}

/// Compare the generated description with the committed one (the test `export_fmu!` adds).
/// With `FMI2_UPDATE_MODELDESCRIPTIONS=1` the committed file is rewritten instead.
pub fn check_committed<M: Model>(crate_dir: &Path) -> Result<(), String> {
    compare(
        committed_path::<M>(crate_dir),
        xml::model_description::<M>(),
    )
}

/// [`check_committed`] for the FMI 3.0 description.
pub fn check_committed_fmi3<M: Model>(crate_dir: &Path) -> Result<(), String> {
    compare(
        committed_path_fmi3::<M>(crate_dir),
        crate::fmi3::xml::model_description::<M>(),
    )
}

fn compare(path: PathBuf, generated: String) -> Result<(), String> {
    if std::env::var_os("FMI2_UPDATE_MODELDESCRIPTIONS").is_some() {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        return std::fs::write(&path, generated).map_err(|e| format!("{}: {e}", path.display()));
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    if committed == generated {
        Ok(())
    } else {
        Err(format!(
            "{} differs from what the code generates; if the change is intended, run \
             FMI2_UPDATE_MODELDESCRIPTIONS=1 cargo test -p <fmu crate> and commit it",
            path.display()
        ))
    }
}
