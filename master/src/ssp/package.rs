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
    /// the system descriptions the package holds at its top level (for an archive or a
    /// directory; empty for a bare `.ssd` or OSP file), in file name order
    pub variants: Vec<Variant>,
    /// the file name of the description read (`SystemStructure.ssd` unless a variant was
    /// chosen)
    pub variant: String,
    /// set for a `.ssp` archive: its references must stay inside it (no absolute paths, no
    /// `..` out of it, no symbolic link leading out), so an archive reaches no other file
    confined: bool,
    /// the SSD and the `.ssv` files read (absolute)
    read: Vec<PathBuf>,
    _temp: Option<tempfile::TempDir>,
}

/// One system description of a package: an `.ssd` at its top level (SSP 1.0: the variants
/// of a system, `SystemStructure.ssd` the default one), or an `OspSystemStructure.xml`.
#[derive(Debug, Clone, PartialEq)]
pub struct Variant {
    /// the file name, e.g. `SystemStructure.ssd`
    pub file: String,
    /// the names inside: the SSD's and its system's (`None` when the file does not read)
    pub names: Vec<String>,
}

impl Variant {
    /// `name` picks this variant: the file name, with or without `.ssd` (`.xml`), or a name
    /// inside.
    fn is_named(&self, name: &str) -> bool {
        let stem = self
            .file
            .strip_suffix(".ssd")
            .or_else(|| self.file.strip_suffix(".xml"))
            .unwrap_or(&self.file);
        self.file == name || stem == name || self.names.iter().any(|n| n == name)
    }

    /// As `cosim info` and messages list it: `fast.ssd (system "fast")`.
    pub fn describe(&self) -> String {
        let mut names: Vec<&str> = Vec::new();
        for n in &self.names {
            if !names.contains(&n.as_str()) {
                names.push(n);
            }
        }
        match names.as_slice() {
            [] => self.file.clone(),
            _ => format!(
                "{} (system {})",
                self.file,
                names
                    .iter()
                    .map(|n| format!("\"{n}\""))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        }
    }
}

/// The system descriptions at the top of `dir`: every `.ssd`, and `OspSystemStructure.xml`.
fn variants_in(dir: &Path) -> Result<Vec<Variant>> {
    let mut variants = Vec::new();
    for entry in fs::read_dir(dir).map_err(|e| Error::io(dir, e))? {
        let entry = entry.map_err(|e| Error::io(dir, e))?;
        let Ok(file) = entry.file_name().into_string() else {
            continue;
        };
        let is_ssd = Path::new(&file)
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("ssd"));
        if !(is_ssd || file == OSP_SYSTEM_STRUCTURE) || !entry.path().is_file() {
            continue;
        }
        // the names inside, for --variant by system name; a file that does not read is
        // listed by its name only (its errors come when it is chosen)
        let names = fs::read_to_string(entry.path())
            .ok()
            .and_then(|text| crate::xml::parse(&text, &file).ok())
            .map(|root| {
                let system = root.child("System").and_then(|s| s.attr("name"));
                root.attr("name")
                    .into_iter()
                    .chain(system)
                    .map(str::to_string)
                    .collect()
            })
            .unwrap_or_default();
        variants.push(Variant { file, names });
    }
    variants.sort_by(|a, b| a.file.cmp(&b.file));
    Ok(variants)
}

/// The variant `wanted` names (else the default: `SystemStructure.ssd`, or for a directory
/// without one `OspSystemStructure.xml`); `what` names the package in messages, `kind` says
/// what it is ("an SSP archive", "a directory SSP").
fn choose_variant(
    variants: &[Variant],
    wanted: Option<&str>,
    what: &str,
    kind: &str,
) -> Result<String> {
    let list = || {
        if variants.is_empty() {
            "none".to_string()
        } else {
            variants
                .iter()
                .map(Variant::describe)
                .collect::<Vec<_>>()
                .join(", ")
        }
    };
    let Some(wanted) = wanted else {
        for default in [SYSTEM_STRUCTURE, OSP_SYSTEM_STRUCTURE] {
            if variants.iter().any(|v| v.file == default) {
                return Ok(default.to_string());
            }
        }
        let mut message =
            format!("{what} has no {SYSTEM_STRUCTURE} ({kind} needs it at the top level)");
        if kind.starts_with("a directory") {
            message.push_str(&format!(" and no {OSP_SYSTEM_STRUCTURE}"));
        }
        if !variants.is_empty() {
            message.push_str(&format!(
                "; its variants: {}; choose one with --variant",
                list()
            ));
        }
        return Err(Error::invalid(message));
    };
    // a file name first, then the names inside
    if let Some(v) = variants.iter().find(|v| v.file == wanted) {
        return Ok(v.file.clone());
    }
    let matching: Vec<&Variant> = variants.iter().filter(|v| v.is_named(wanted)).collect();
    match matching.as_slice() {
        [v] => Ok(v.file.clone()),
        [] => Err(Error::invalid(format!(
            "{what} has no variant \"{wanted}\" (variants: {})",
            list()
        ))),
        several => Err(Error::invalid(format!(
            "--variant \"{wanted}\" names several variants of {what}: {}; give the file name",
            several
                .iter()
                .map(|v| v.file.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        ))),
    }
}

impl SspPackage {
    /// Opens a `.ssp` archive (extracted to a private temporary directory), a bare `.ssd` file
    /// (by its extension), an OSP `OspSystemStructure.xml` (any `.xml`), or a directory
    /// containing `SystemStructure.ssd` (else `OspSystemStructure.xml`). External `.ssv`
    /// parameter bindings are loaded into their `values`, and every component's source is
    /// checked to exist (see [`SspPackage::source_path`]).
    pub fn open(path: &Path) -> Result<SspPackage> {
        SspPackage::open_variant(path, None)
    }

    /// [`SspPackage::open`], reading the variant `variant` names (see [`Variant`]) instead of
    /// the default `SystemStructure.ssd`: for an archive or a directory.
    pub fn open_variant(path: &Path, variant: Option<&str>) -> Result<SspPackage> {
        let meta = fs::metadata(path).map_err(|e| Error::io(path, e))?;
        let has_ext = |ext: &str| {
            path.extension()
                .is_some_and(|e| e.eq_ignore_ascii_case(ext))
        };
        // `label` joins a path inside the package to what errors call it
        let (dir, temp, label_base) = if meta.is_dir() {
            (path.to_path_buf(), None, path.to_path_buf())
        } else if has_ext("ssd") || has_ext("xml") {
            if let Some(v) = variant {
                return Err(Error::invalid(format!(
                    "--variant {v}: {} is a single system description; variants are the .ssd files of an .ssp archive or a directory",
                    path.display()
                )));
            }
            let dir = match path.parent() {
                Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
                _ => PathBuf::from("."),
            };
            (dir.clone(), None, dir)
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
            (temp.path().to_path_buf(), Some(temp), path.to_path_buf())
        };
        let root = dir.canonicalize().map_err(|e| Error::io(&dir, e))?;
        let confined = temp.is_some();
        let label = |p: &Path| -> String {
            match p.strip_prefix(&root) {
                Ok(rel) => label_base.join(rel).display().to_string(),
                Err(_) => p.display().to_string(),
            }
        };
        let (variants, file) = if meta.is_file() && temp.is_none() {
            let file = path.file_name().expect("a file name");
            (Vec::new(), file.to_string_lossy().into_owned())
        } else {
            let variants = variants_in(&root)?;
            let kind = if confined {
                "an SSP archive"
            } else {
                "a directory SSP"
            };
            let file = choose_variant(&variants, variant, &path.display().to_string(), kind)?;
            (variants, file)
        };
        let ssd_path = match meta.is_file() && temp.is_none() {
            true => root.join(path.file_name().expect("a file name")),
            false => root.join(&file),
        };
        let is_osp = ssd_path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("xml"));
        let mut read = vec![ssd_path.clone()];
        let mut structure = if is_osp {
            let osp_label = label(&ssd_path);
            let stem = ssd_path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            // a configuration is named by its directory, as OSP's examples are
            // (quarter-truck/OspSystemStructure.xml), unless the file has a name of its own
            let name = match (stem.as_str(), root.file_name()) {
                ("OspSystemStructure", Some(dir)) => dir.to_string_lossy().into_owned(),
                _ => stem,
            };
            let mut model = |source: &str, line: usize| {
                osp_model(&root, confined, &osp_label, source, line, &mut read)
            };
            parse_osp(&read_text(&ssd_path)?, &osp_label, &name, &mut model)?
        } else {
            parse_ssd(&read_text(&ssd_path)?, &label(&ssd_path))?
        };

        let ssd_label = label(&ssd_path);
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
            variants,
            variant: file,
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

/// What the OSP reader needs of the FMU of a simulator: its model description and the
/// variable groups of `<modelName>_OspModelDescription.xml`, found as libcosim finds it:
/// beside the FMU, else beside the configuration (`root`). The files read join `read`.
fn osp_model(
    root: &Path,
    confined: bool,
    osp_label: &str,
    source: &str,
    line: usize,
    read: &mut Vec<PathBuf>,
) -> Result<SimulatorModel> {
    let fmu = resolve_reference(root, source, confined)
        .map_err(|why| Error::invalid(format!("{osp_label}:{line}: source \"{source}\": {why}")))?;
    if !fmu.is_file() {
        return Err(Error::invalid(format!(
            "{osp_label}:{line}: source \"{source}\" not found (looked for {})",
            fmu.display()
        )));
    }
    let description = crate::fmi::Fmu::read_model_description(&fmu)?;
    let file_name = format!("{}_OspModelDescription.xml", description.model_name);
    let beside_fmu = fmu.parent().map(|d| d.join(&file_name));
    let candidates: Vec<PathBuf> = beside_fmu
        .into_iter()
        .chain(std::iter::once(root.join(&file_name)))
        .collect();
    let mut groups = None;
    if let Some(found) = candidates.iter().find(|p| p.is_file()) {
        let shown = found.display().to_string();
        groups = Some(parse_osp_model_description(&read_text(found)?, &shown)?);
        read.push(found.clone());
    }
    let mut looked: Vec<String> = Vec::new();
    for c in &candidates {
        let shown = c.display().to_string();
        if !looked.contains(&shown) {
            looked.push(shown);
        }
    }
    Ok(SimulatorModel {
        description,
        groups,
        groups_looked_for: looked.join(" and "),
    })
}

#[cfg(test)]
mod tests;
