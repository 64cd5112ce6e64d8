//! References of an SSD (component sources, `.ssv` files): relative paths and `file:` URIs,
//! confined to the package for an archive.

use std::path::{Path, PathBuf};

/// Decodes `%XX` escapes (a malformed escape stays as written); `None` when the result is
/// not UTF-8.
fn percent_decode(s: &str) -> Option<String> {
    percent_encoding::percent_decode_str(s)
        .decode_utf8()
        .ok()
        .map(|d| d.into_owned())
}

/// A URI scheme (`http:`, `file:`), not a Windows drive letter.
fn scheme(reference: &str) -> Option<&str> {
    let colon = reference.find(':')?;
    let scheme = &reference[..colon];
    let valid = scheme.len() > 1
        && scheme.starts_with(|c: char| c.is_ascii_alphabetic())
        && scheme
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '+' | '-' | '.'));
    valid.then_some(scheme)
}

/// Resolves a URI reference of the SSD against `root`; the error says why it cannot be a file.
/// With `confined` (an archive) the file must lie inside `root` (see [`confine`]).
pub(super) fn resolve_reference(
    root: &Path,
    reference: &str,
    confined: bool,
) -> std::result::Result<PathBuf, String> {
    let path = resolve_unconfined(root, reference)?;
    if confined {
        confine(root, &path)?;
    }
    Ok(path)
}

/// Refuses a path that leaves the archive extracted at `root` (canonical): lexically, by
/// `..` past the top, or, once it exists, by a symbolic link.
fn confine(root: &Path, path: &Path) -> std::result::Result<(), String> {
    let outside = || {
        Err(
            "it points outside the SSP archive; an archive's references must stay inside it"
                .to_string(),
        )
    };
    let Ok(relative) = path.strip_prefix(root) else {
        return outside();
    };
    let mut depth = 0usize;
    for part in relative.components() {
        match part {
            std::path::Component::Normal(_) => depth += 1,
            std::path::Component::ParentDir if depth == 0 => return outside(),
            std::path::Component::ParentDir => depth -= 1,
            _ => {}
        }
    }
    match path.canonicalize() {
        Ok(real) if !real.starts_with(root) => outside(),
        _ => Ok(()),
    }
}

fn resolve_unconfined(root: &Path, reference: &str) -> std::result::Result<PathBuf, String> {
    let reference = reference.trim();
    if reference.is_empty() {
        return Err("empty reference".into());
    }
    let (path, encoded) = match scheme(reference) {
        Some(s) if s.eq_ignore_ascii_case("file") => {
            let rest = &reference[s.len() + 1..];
            let path = match rest.strip_prefix("//") {
                Some(after) => {
                    let slash = after.find('/').unwrap_or(after.len());
                    let host = &after[..slash];
                    if !host.is_empty() && !host.eq_ignore_ascii_case("localhost") {
                        return Err(format!(
                            "file URI on host \"{host}\" (only local files are supported)"
                        ));
                    }
                    &after[slash..]
                }
                None => rest,
            };
            // file:///C:/x on Windows
            #[cfg(windows)]
            let path = match path.as_bytes() {
                [b'/', d, b':', ..] if d.is_ascii_alphabetic() => &path[1..],
                _ => path,
            };
            let decoded = percent_decode(path)
                .ok_or_else(|| format!("bad percent-encoding in \"{path}\""))?;
            (root.join(decoded), None)
        }
        Some(s) => {
            return Err(format!(
            "the scheme \"{s}:\" is not supported (use a path relative to the SSD or a file: URI)"
        ))
        }
        None => (root.join(reference), percent_decode(reference)),
    };
    // A relative reference is a URI too: fall back to its percent-decoded form.
    if !path.exists() {
        if let Some(decoded) = encoded.filter(|d| d != reference) {
            let alt = root.join(decoded);
            if alt.exists() {
                return Ok(normalize(&alt));
            }
        }
    }
    Ok(normalize(&path))
}

/// Drops `.` components (keeps `..`: the path may go through symbolic links).
fn normalize(path: &Path) -> PathBuf {
    path.components()
        .filter(|c| !matches!(c, std::path::Component::CurDir))
        .collect()
}
