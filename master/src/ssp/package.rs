//! Opening an SSP: a `.ssp` archive, a bare `.ssd` or a directory, with its `.ssv` files.

use std::fs;
use std::path::{Path, PathBuf};

use super::load::read_text;
use super::uri::resolve_reference;
use super::*;
use crate::error::{Error, Result};

/// An SSP opened from disk.
#[derive(Debug)]
pub struct SspPackage {
    pub structure: SystemStructure,
    /// absolute directory the SSD's relative references resolve against (for an archive: the
    /// private directory it was extracted to, removed when the package is dropped)
    pub root: PathBuf,
    /// set for a `.ssp` archive: its references must stay inside it (no absolute paths, no
    /// `..` out of it, no symbolic link leading out), so an archive reaches no other file
    confined: bool,
    /// the SSD and the `.ssv` files read (absolute)
    read: Vec<PathBuf>,
    _temp: Option<tempfile::TempDir>,
}

impl SspPackage {
    /// Opens a `.ssp` archive (extracted to a private temporary directory), a bare `.ssd` file
    /// (by its extension), or a directory containing `SystemStructure.ssd`. External `.ssv`
    /// parameter bindings are loaded into their `values`, and every component's source is
    /// checked to exist (see [`SspPackage::source_path`]).
    pub fn open(path: &Path) -> Result<SspPackage> {
        let meta = fs::metadata(path).map_err(|e| Error::io(path, e))?;
        // `label` joins a path inside the package to what errors call it
        let (ssd_path, root, temp, label_base) = if meta.is_dir() {
            let ssd = path.join(SYSTEM_STRUCTURE);
            if !ssd.is_file() {
                return Err(Error::invalid(format!(
                    "{} has no {SYSTEM_STRUCTURE} (a directory SSP needs it at the top level)",
                    path.display()
                )));
            }
            (ssd, path.to_path_buf(), None, path.to_path_buf())
        } else if path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("ssd"))
        {
            let dir = match path.parent() {
                Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
                _ => PathBuf::from("."),
            };
            (path.to_path_buf(), dir.clone(), None, dir)
        } else {
            let temp = tempfile::Builder::new()
                .prefix("cosim-ssp-")
                .tempdir()
                .map_err(|e| Error::io(std::env::temp_dir(), e))?;
            crate::archive::extract_zip(
                path,
                &path.display().to_string(),
                temp.path(),
                "an SSP archive",
                // all of it: the SSD, the .ssv files and the FMUs are most of an archive
                &|_| true,
            )?;
            let ssd = temp.path().join(SYSTEM_STRUCTURE);
            if !ssd.is_file() {
                return Err(Error::invalid(format!(
                    "{} has no {SYSTEM_STRUCTURE} (an SSP archive needs it at the top level)",
                    path.display()
                )));
            }
            (
                ssd,
                temp.path().to_path_buf(),
                Some(temp),
                path.to_path_buf(),
            )
        };
        let root = root.canonicalize().map_err(|e| Error::io(&root, e))?;
        let confined = temp.is_some();
        let label = |p: &Path| -> String {
            match p.strip_prefix(&root) {
                Ok(rel) => label_base.join(rel).display().to_string(),
                Err(_) => p.display().to_string(),
            }
        };
        let ssd_path = root.join(ssd_path.file_name().expect("a file name"));
        let mut structure = parse_ssd(&read_text(&ssd_path)?, &label(&ssd_path))?;

        let ssd_label = label(&ssd_path);
        let mut read = vec![ssd_path.clone()];
        super::load::Loader {
            root: &root,
            confined,
            label: &label,
            ssd_label: &ssd_label,
            read: &mut read,
        }
        .load_system(&mut structure.system)?;

        let package = SspPackage {
            structure,
            root,
            confined,
            read,
            _temp: temp,
        };
        for component in package.structure.system.all_components() {
            package.source_path(component)?;
        }
        Ok(package)
    }

    /// The files this package reads from: the SSD, the `.ssv` files and the components'
    /// sources (for an archive, the extracted copies: the archive itself is not among them).
    /// A run must not write its results over any of them.
    pub fn input_files(&self) -> Vec<PathBuf> {
        let sources = self
            .structure
            .system
            .all_components()
            .filter_map(|c| self.source_path(c).ok());
        let nested = self
            .structure
            .system
            .all_components()
            .filter_map(|c| c.package.as_ref())
            .flat_map(|p| p.input_files());
        self.read
            .iter()
            .cloned()
            .chain(sources)
            .chain(nested)
            .collect()
    }

    /// The absolute path of a component's source: a reference relative to [`SspPackage::root`]
    /// (`resources/X.fmu`, `./resources/X.fmu`, percent-encoded or not), an absolute path, or a
    /// `file:` URI. Errors when it names another scheme or no existing file.
    pub fn source_path(&self, component: &Component) -> Result<PathBuf> {
        let source = &component.source;
        let path = resolve_reference(&self.root, source, self.confined).map_err(|why| {
            Error::invalid(format!(
                "component \"{}\" (line {}): source \"{source}\": {why}",
                component.name, component.line
            ))
        })?;
        if let Some(meta) = fs::metadata(&path).ok().filter(|m| !m.is_file()) {
            return Err(Error::invalid(format!(
                "component \"{}\" (line {}): source \"{source}\" is {}, not an FMU ({})",
                component.name,
                component.line,
                crate::archive::file_kind(&meta),
                path.display()
            )));
        }
        if !path.is_file() {
            return Err(Error::invalid(format!(
                "component \"{}\" (line {}): source \"{source}\" not found (looked for {})",
                component.name,
                component.line,
                path.display()
            )));
        }
        Ok(path)
    }
}

#[cfg(test)]
mod tests;
