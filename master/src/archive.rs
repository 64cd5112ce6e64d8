//! Unpacking zip archives (.fmu, .ssp) into private directories, zip-slip safe.

use crate::error::{Error, Result};
use std::fs;
use std::io;
use std::path::Path;

/// Extract the zip `archive` into `dest`, refusing entries that would land outside it.
/// Messages name the archive as `shown` and call it `what` ("an FMU", "an SSP archive").
pub fn extract_zip(archive: &Path, shown: &str, dest: &Path, what: &str) -> Result<()> {
    // read whole (FMUs and SSPs are at most some MB): one read instead of thousands of
    // 8 KB ones
    let bytes = fs::read(archive).map_err(|e| Error::io(archive, e))?;
    let mut zip = zip::ZipArchive::new(io::Cursor::new(bytes))
        .map_err(|_| Error::invalid(format!("{shown} is not {what} (not a zip file)")))?;
    let bad = |m: String| Error::invalid(format!("{shown}: {m}"));
    for i in 0..zip.len() {
        let mut entry = zip
            .by_index(i)
            .map_err(|e| bad(format!("cannot read entry {i}: {e}")))?;
        let name = entry.name().to_string();
        // enclosed_name() plus what it lets through on other platforms' path rules
        let escapes = name.starts_with(['/', '\\'])
            || name.split(['/', '\\']).any(|part| part == "..")
            || name.as_bytes().get(1) == Some(&b':');
        let relative = match entry.enclosed_name() {
            Some(p) if !escapes => p,
            _ => {
                return Err(bad(format!(
                    "entry \"{name}\" points outside the archive; refusing to extract it"
                )))
            }
        };
        let target = dest.join(&relative);
        if entry.is_dir() {
            fs::create_dir_all(&target).map_err(|e| Error::io(&target, e))?;
            continue;
        }
        if let Some(parent) = target.parent() {
            fs::create_dir_all(parent).map_err(|e| Error::io(parent, e))?;
        }
        let mut data = Vec::with_capacity(entry.size().min(1 << 30) as usize);
        io::Read::read_to_end(&mut entry, &mut data)
            .map_err(|e| bad(format!("entry \"{name}\": {e}")))?;
        fs::write(&target, data).map_err(|e| Error::io(&target, e))?;
    }
    Ok(())
}
