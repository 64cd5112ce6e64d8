//! Loading what an SSD refers to, at every level of its hierarchy: the `.ssv` files of the
//! parameter bindings, the `.ssm` files of their mappings, and the SSPs that components of
//! type [`SSP_TYPE`] name (opened as packages of their own).

use std::cell::Cell;
use std::fs;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::uri::resolve_reference;
use super::*;
use crate::error::{Error, Result};

/// SSPs inside SSPs deeper than this are refused (a `.ssd` naming itself would never end).
const MAX_PACKAGE_DEPTH: usize = 16;

thread_local! {
    static PACKAGE_DEPTH: Cell<usize> = const { Cell::new(0) };
}

/// Where references resolve and how messages name files.
pub(super) struct Loader<'a> {
    pub root: &'a Path,
    pub confined: bool,
    pub label: &'a dyn Fn(&Path) -> String,
    pub ssd_label: &'a str,
    /// every file read (absolute)
    pub read: &'a mut Vec<PathBuf>,
}

impl Loader<'_> {
    /// Load the references of `system` and of every system and component in it.
    pub fn load_system(&mut self, system: &mut System) -> Result<()> {
        for b in &mut system.parameter_bindings {
            self.load_binding(b)?;
        }
        for c in &mut system.components {
            for b in &mut c.parameter_bindings {
                self.load_binding(b)?;
            }
            if c.component_type.as_deref().map(str::trim) == Some(SSP_TYPE) {
                c.package = Some(self.open_nested(c)?);
            }
        }
        for s in &mut system.systems {
            self.load_system(s)?;
        }
        Ok(())
    }

    /// The file a reference names, which must exist and be a regular file.
    fn file(&self, line: usize, what: &str, source: &str, kind: &str) -> Result<PathBuf> {
        let ssd = self.ssd_label;
        let file = resolve_reference(self.root, source, self.confined)
            .map_err(|why| Error::invalid(format!("{ssd}:{line}: {what} \"{source}\": {why}")))?;
        if let Some(meta) = fs::metadata(&file).ok().filter(|m| !m.is_file()) {
            return Err(Error::invalid(format!(
                "{ssd}:{line}: {what} \"{source}\" is {}, not {kind} ({})",
                crate::archive::file_kind(&meta),
                file.display()
            )));
        }
        if !file.is_file() {
            return Err(Error::invalid(format!(
                "{ssd}:{line}: {what} \"{source}\" not found (looked for {})",
                file.display()
            )));
        }
        Ok(file)
    }

    fn load_binding(&mut self, binding: &mut ParameterBinding) -> Result<()> {
        if let (Some(source), None) = (&binding.source, &binding.values) {
            let file = self.file(
                binding.line,
                "parameter binding source",
                source,
                "an .ssv file",
            )?;
            binding.values = Some(parse_ssv(&read_text(&file)?, &(self.label)(&file))?);
            self.read.push(file);
        }
        if let Some(mapping) = &mut binding.mapping {
            match (&mapping.source, &mapping.entries) {
                (Some(source), None) => {
                    let file = self.file(
                        mapping.line,
                        "parameter mapping source",
                        source,
                        "an .ssm file",
                    )?;
                    let label = (self.label)(&file);
                    mapping.entries = Some(parse_ssm(&read_text(&file)?, &label)?);
                    mapping.file = Some(label);
                    self.read.push(file);
                }
                _ => {
                    mapping
                        .file
                        .get_or_insert_with(|| self.ssd_label.to_string());
                }
            }
        }
        Ok(())
    }

    fn open_nested(&mut self, c: &Component) -> Result<Arc<SspPackage>> {
        let what = format!("component \"{}\" ({SSP_TYPE}) source", c.name);
        let path = self.file(c.line, &what, &c.source, "an SSP")?;
        let depth = PACKAGE_DEPTH.with(|d| d.get());
        if depth >= MAX_PACKAGE_DEPTH {
            return Err(Error::invalid(format!(
                "{}:{}: component \"{}\": SSPs nested more than {MAX_PACKAGE_DEPTH} deep",
                self.ssd_label, c.line, c.name
            )));
        }
        PACKAGE_DEPTH.with(|d| d.set(depth + 1));
        let opened = SspPackage::open(&path);
        PACKAGE_DEPTH.with(|d| d.set(depth));
        let pkg = opened.map_err(|e| match e {
            Error::Invalid(m) => Error::Invalid(format!("component \"{}\": {m}", c.name)),
            other => other,
        })?;
        self.read.push(path);
        Ok(Arc::new(pkg))
    }
}

pub(super) fn read_text(path: &Path) -> Result<String> {
    let bytes = fs::read(path).map_err(|e| Error::io(path, e))?;
    String::from_utf8(bytes).map_err(|_| {
        Error::io(
            path,
            std::io::Error::new(std::io::ErrorKind::InvalidData, "not UTF-8 text"),
        )
    })
}
