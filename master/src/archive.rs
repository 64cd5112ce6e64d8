//! Unpacking zip archives (.fmu, .ssp) into private directories, zip-slip safe, streamed and
//! limited against zip bombs.
//!
//! Entries are streamed to disk (never held in memory whole), only the entries a caller asks
//! for are extracted, and every extraction is bounded by [`Limits`]: the total size unpacked
//! from one archive and, for entries above [`RATIO_FLOOR`] unpacked, the ratio of unpacked to
//! compressed size. Both are checked against the sizes the archive declares before anything is
//! written and again against the bytes actually inflated (a header can lie). The limits are
//! process-wide ([`set_limits`]); the command line sets them from `--max-unpacked-size` and
//! `--max-compression-ratio`, whose names the messages give.

use crate::error::{Error, Result};
use std::fs;
use std::io::{self, Read, Write};
use std::path::Path;
use std::sync::RwLock;

/// Entries at most this large (unpacked) are not subject to the compression-ratio limit: small
/// files of zeros or repeated text compress far better than 200:1 and are harmless.
pub const RATIO_FLOOR: u64 = 1 << 20;

/// How much an archive may unpack to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Bytes unpacked from one archive, in all (`--max-unpacked-size`).
    pub max_unpacked_size: u64,
    /// Unpacked over compressed size of one entry above [`RATIO_FLOOR`] unpacked
    /// (`--max-compression-ratio`).
    pub max_compression_ratio: f64,
}

impl Limits {
    /// 1 GiB in all per archive; a compression ratio of 200.
    pub const DEFAULT: Limits = Limits {
        max_unpacked_size: 1 << 30,
        max_compression_ratio: 200.0,
    };
}

impl Default for Limits {
    fn default() -> Self {
        Limits::DEFAULT
    }
}

static LIMITS: RwLock<Limits> = RwLock::new(Limits::DEFAULT);

/// Set the limits of every extraction from now on (process-wide).
pub fn set_limits(limits: Limits) {
    *LIMITS.write().unwrap_or_else(|e| e.into_inner()) = limits;
}

/// The limits in force.
pub fn limits() -> Limits {
    *LIMITS.read().unwrap_or_else(|e| e.into_inner())
}

/// Parse a size: a number of bytes with an optional binary suffix K, M, G or T (also spelled
/// KiB, MB, ...: all binary), e.g. `16M`, `1G`, `1.5GiB`, `4096`.
pub fn parse_size(text: &str) -> std::result::Result<u64, String> {
    let t = text.trim();
    let digits = t
        .find(|c: char| !(c.is_ascii_digit() || c == '.'))
        .unwrap_or(t.len());
    let (number, suffix) = t.split_at(digits);
    let unit: u64 = match suffix.trim().to_ascii_uppercase().as_str() {
        "" | "B" => 1,
        "K" | "KB" | "KIB" => 1 << 10,
        "M" | "MB" | "MIB" => 1 << 20,
        "G" | "GB" | "GIB" => 1 << 30,
        "T" | "TB" | "TIB" => 1 << 40,
        _ => {
            return Err(format!(
                "\"{text}\" is not a size (a number with an optional K, M, G or T suffix)"
            ))
        }
    };
    let n: f64 = number.parse().map_err(|_| {
        format!("\"{text}\" is not a size (a number with an optional K, M, G or T suffix)")
    })?;
    let bytes = n * unit as f64;
    if !(bytes.is_finite() && bytes >= 1.0 && bytes < u64::MAX as f64) {
        return Err(format!("\"{text}\" is not a size of at least one byte"));
    }
    Ok(bytes as u64)
}

/// A size for people: `16 MiB`, `1.5 GiB`, `300 bytes`.
pub fn human_size(bytes: u64) -> String {
    for (unit, name) in [
        (1u64 << 40, "TiB"),
        (1 << 30, "GiB"),
        (1 << 20, "MiB"),
        (1 << 10, "KiB"),
    ] {
        if bytes >= unit {
            return if bytes.is_multiple_of(unit) {
                format!("{} {name}", bytes / unit)
            } else {
                format!("{:.1} {name}", bytes as f64 / unit as f64)
            };
        }
    }
    format!("{bytes} bytes")
}

/// A ratio for people: `200`, `1023.9`.
fn human_ratio(r: f64) -> String {
    if r.fract() == 0.0 {
        format!("{r:.0}")
    } else {
        format!("{r:.1}")
    }
}

/// Counts what one archive unpacks, against the limits.
struct Budget<'a> {
    limits: Limits,
    used: u64,
    shown: &'a str,
}

impl Budget<'_> {
    fn too_large(&self, name: &str, size: u64) -> Error {
        Error::invalid(format!(
            "{}: entry \"{name}\" would bring the unpacked size to {}, over the limit of {} (raise it with --max-unpacked-size)",
            self.shown,
            human_size(size),
            human_size(self.limits.max_unpacked_size)
        ))
    }

    fn too_compressed(&self, name: &str, ratio: f64) -> Error {
        Error::invalid(format!(
            "{}: entry \"{name}\" has a compression ratio of {}, over the limit of {} (raise it with --max-compression-ratio)",
            self.shown,
            human_ratio(ratio),
            human_ratio(self.limits.max_compression_ratio)
        ))
    }

    /// Check an entry of `size` bytes unpacked from `compressed` bytes (declared or so far).
    fn check(&self, name: &str, size: u64, compressed: u64) -> Result<()> {
        let total = self.used.saturating_add(size);
        if total > self.limits.max_unpacked_size {
            return Err(self.too_large(name, total));
        }
        if size > RATIO_FLOOR {
            let ratio = size as f64 / compressed.max(1) as f64;
            if ratio > self.limits.max_compression_ratio {
                return Err(self.too_compressed(name, ratio));
            }
        }
        Ok(())
    }
}

/// Is `name` (a zip entry name) one that would land outside the destination?
fn escapes(name: &str) -> bool {
    // enclosed_name() plus what it lets through on other platforms' path rules
    name.starts_with(['/', '\\'])
        || name.split(['/', '\\']).any(|part| part == "..")
        || name.as_bytes().get(1) == Some(&b':')
}

/// What a path that is not a regular file is, for messages: "a directory", "a character
/// device", ...
pub fn file_kind(meta: &fs::Metadata) -> &'static str {
    let t = meta.file_type();
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_char_device() {
            return "a character device";
        } else if t.is_block_device() {
            return "a block device";
        } else if t.is_fifo() {
            return "a named pipe";
        } else if t.is_socket() {
            return "a socket";
        }
    }
    if t.is_dir() {
        "a directory"
    } else if t.is_file() {
        "a file"
    } else {
        "not a regular file"
    }
}

/// Open the zip `archive` (buffered, not read whole); a directory or a device is named as such.
fn open(
    archive: &Path,
    shown: &str,
    what: &str,
) -> Result<zip::ZipArchive<io::BufReader<fs::File>>> {
    let meta = fs::metadata(archive).map_err(|e| Error::io(archive, e))?;
    if meta.is_dir() {
        return Err(Error::invalid(format!(
            "{shown} is a directory, not {what}"
        )));
    } else if !meta.is_file() {
        return Err(Error::invalid(format!(
            "{shown} is not a regular file ({}), not {what}",
            file_kind(&meta)
        )));
    }
    let file = fs::File::open(archive).map_err(|e| Error::io(archive, e))?;
    zip::ZipArchive::new(io::BufReader::with_capacity(1 << 18, file))
        .map_err(|_| Error::invalid(format!("{shown} is not {what} (not a zip file)")))
}

/// Extract from the zip `archive` into `dest` the entries `wanted` accepts (by entry name),
/// refusing entries that would land outside it (any entry, wanted or not) and stopping at the
/// [`limits`]. Messages name the archive as `shown` and call it `what` ("an FMU", "an SSP
/// archive"). Returns the names of all entries, extracted or not.
pub fn extract_zip(
    archive: &Path,
    shown: &str,
    dest: &Path,
    what: &str,
    wanted: &dyn Fn(&str) -> bool,
) -> Result<Vec<String>> {
    extract_zip_with(archive, shown, dest, what, wanted, limits())
}

/// [`extract_zip`] with the given limits.
pub fn extract_zip_with(
    archive: &Path,
    shown: &str,
    dest: &Path,
    what: &str,
    wanted: &dyn Fn(&str) -> bool,
    limits: Limits,
) -> Result<Vec<String>> {
    let mut zip = open(archive, shown, what)?;
    let bad = |m: String| Error::invalid(format!("{shown}: {m}"));
    let names: Vec<String> = zip.file_names().map(str::to_string).collect();
    if let Some(name) = names.iter().find(|n| escapes(n)) {
        return Err(bad(format!(
            "entry \"{name}\" points outside the archive; refusing to extract it"
        )));
    }
    let mut budget = Budget {
        limits,
        used: 0,
        shown,
    };
    let mut buf = vec![0u8; 1 << 16];
    for i in 0..zip.len() {
        let mut entry = zip
            .by_index(i)
            .map_err(|e| bad(format!("cannot read entry {i}: {e}")))?;
        let name = entry.name().to_string();
        if !wanted(&name) {
            continue;
        }
        let relative = match entry.enclosed_name() {
            Some(p) => p,
            None => {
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
        // what the archive declares, before anything is written
        let compressed = entry.compressed_size();
        budget.check(&name, entry.size(), compressed)?;
        if let Some(parent) = target.parent() {
            fs::create_dir_all(parent).map_err(|e| Error::io(parent, e))?;
        }
        let mut out = fs::File::create(&target).map_err(|e| Error::io(&target, e))?;
        // and what it really inflates to
        let mut size: u64 = 0;
        loop {
            let n = match entry.read(&mut buf) {
                Ok(0) => break,
                Ok(n) => n,
                Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
                Err(e) => return Err(bad(format!("entry \"{name}\": {e}"))),
            };
            size += n as u64;
            budget.check(&name, size, compressed)?;
            out.write_all(&buf[..n])
                .map_err(|e| Error::io(&target, e))?;
        }
        budget.used += size;
    }
    Ok(names)
}

/// Read the entry `name` of the zip `archive` as UTF-8 text, within the [`limits`]. `Ok(None)`
/// when the archive has no such entry.
pub fn read_entry_text(
    archive: &Path,
    shown: &str,
    what: &str,
    name: &str,
) -> Result<Option<String>> {
    let limits = limits();
    let mut zip = open(archive, shown, what)?;
    let mut entry = match zip.by_name(name) {
        Ok(e) => e,
        Err(zip::result::ZipError::FileNotFound) => return Ok(None),
        Err(e) => return Err(Error::invalid(format!("{shown}: entry \"{name}\": {e}"))),
    };
    let budget = Budget {
        limits,
        used: 0,
        shown,
    };
    let compressed = entry.compressed_size();
    budget.check(name, entry.size(), compressed)?;
    let mut data = Vec::new();
    let mut buf = vec![0u8; 1 << 16];
    loop {
        let n = match entry.read(&mut buf) {
            Ok(0) => break,
            Ok(n) => n,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(Error::invalid(format!("{shown}: entry \"{name}\": {e}"))),
        };
        budget.check(name, (data.len() + n) as u64, compressed)?;
        data.extend_from_slice(&buf[..n]);
    }
    String::from_utf8(data)
        .map(Some)
        .map_err(|_| Error::invalid(format!("{shown}: entry \"{name}\" is not UTF-8 text")))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;
    use zip::write::SimpleFileOptions;

    const MIB: u64 = 1 << 20;

    /// A zip at `path` with (name, bytes of zeros) entries, deflated.
    fn zip_of(path: &Path, entries: &[(&str, u64)]) {
        let mut w = zip::ZipWriter::new(fs::File::create(path).unwrap());
        let opts = SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .large_file(true);
        let block = vec![0u8; 1 << 16];
        for (name, size) in entries {
            w.start_file(*name, opts).unwrap();
            let mut left = *size;
            while left > 0 {
                let n = left.min(block.len() as u64) as usize;
                w.write_all(&block[..n]).unwrap();
                left -= n as u64;
            }
        }
        w.finish().unwrap();
    }

    fn limits(size: u64, ratio: f64) -> Limits {
        Limits {
            max_unpacked_size: size,
            max_compression_ratio: ratio,
        }
    }

    fn all(_: &str) -> bool {
        true
    }

    #[test]
    fn sizes_parse_with_binary_suffixes() {
        assert_eq!(parse_size("16M"), Ok(16 * MIB));
        assert_eq!(parse_size("1G"), Ok(1 << 30));
        assert_eq!(parse_size("1.5GiB"), Ok(3 << 29));
        assert_eq!(parse_size("512k"), Ok(512 << 10));
        assert_eq!(parse_size("4096"), Ok(4096));
        assert!(parse_size("lots").is_err());
        assert!(parse_size("0").is_err());
        assert!(parse_size("-1G").is_err());
        assert_eq!(human_size(16 * MIB), "16 MiB");
        assert_eq!(human_size(3 << 29), "1.5 GiB");
        assert_eq!(human_size(300), "300 bytes");
    }

    #[test]
    fn a_bomb_is_refused_by_its_ratio_before_anything_is_written() {
        let dir = tempfile::tempdir().unwrap();
        let zip = dir.path().join("bomb.zip");
        zip_of(&zip, &[("a.txt", 10), ("zeros.bin", 64 * MIB)]);
        let dest = dir.path().join("out");
        fs::create_dir(&dest).unwrap();
        let err = extract_zip_with(&zip, "bomb.zip", &dest, "a zip", &all, Limits::DEFAULT)
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("bomb.zip: entry \"zeros.bin\" has a compression ratio of"),
            "{err}"
        );
        assert!(
            err.contains("limit of 200") && err.contains("--max-compression-ratio"),
            "{err}"
        );
        assert!(!dest.join("zeros.bin").exists());
        assert!(dest.join("a.txt").exists());
    }

    #[test]
    fn the_total_size_is_limited() {
        let dir = tempfile::tempdir().unwrap();
        let zip = dir.path().join("big.zip");
        zip_of(&zip, &[("one.bin", 10 * MIB), ("two.bin", 10 * MIB)]);
        let err = extract_zip_with(
            &zip,
            "big.zip",
            dir.path(),
            "a zip",
            &all,
            limits(16 * MIB, 1e9),
        )
        .unwrap_err()
        .to_string();
        assert!(
            err.contains("entry \"two.bin\" would bring the unpacked size to 20 MiB, over the limit of 16 MiB (raise it with --max-unpacked-size)"),
            "{err}"
        );
        // raised, both come out
        extract_zip_with(
            &zip,
            "big.zip",
            dir.path(),
            "a zip",
            &all,
            limits(20 * MIB, 1e9),
        )
        .unwrap();
        assert_eq!(
            fs::metadata(dir.path().join("two.bin")).unwrap().len(),
            10 * MIB
        );
    }

    #[test]
    fn small_entries_may_compress_well() {
        let dir = tempfile::tempdir().unwrap();
        let zip = dir.path().join("small.zip");
        zip_of(&zip, &[("zeros.bin", MIB)]);
        extract_zip_with(
            &zip,
            "small.zip",
            dir.path(),
            "a zip",
            &all,
            limits(MIB, 2.0),
        )
        .unwrap();
    }

    #[test]
    fn unwanted_entries_are_not_extracted_nor_counted() {
        let dir = tempfile::tempdir().unwrap();
        let zip = dir.path().join("fmu.zip");
        zip_of(
            &zip,
            &[
                ("modelDescription.xml", 100),
                ("documentation/zeros.bin", 64 * MIB),
            ],
        );
        let dest = dir.path().join("out");
        let wanted = |n: &str| !n.starts_with("documentation/");
        let names =
            extract_zip_with(&zip, "fmu.zip", &dest, "an FMU", &wanted, limits(MIB, 2.0)).unwrap();
        assert_eq!(names, ["modelDescription.xml", "documentation/zeros.bin"]);
        assert!(dest.join("modelDescription.xml").is_file());
        assert!(!dest.join("documentation").exists());
    }

    #[test]
    fn a_lying_header_is_caught_while_inflating() {
        // a stored entry declaring 10 bytes that inflates (deflate data) to 4 MiB: build it by
        // writing a deflated entry and patching both size fields of its headers
        let dir = tempfile::tempdir().unwrap();
        let zip = dir.path().join("liar.zip");
        zip_of(&zip, &[("zeros.bin", 4 * MIB)]);
        let mut bytes = fs::read(&zip).unwrap();
        let size = (4 * MIB as u32).to_le_bytes();
        let mut patched = 0;
        let mut i = 0;
        while i + 4 <= bytes.len() {
            if bytes[i..i + 4] == size {
                bytes[i..i + 4].copy_from_slice(&10u32.to_le_bytes());
                patched += 1;
            }
            i += 1;
        }
        assert!(patched >= 2, "sizes not found");
        fs::write(&zip, &bytes).unwrap();
        let err = extract_zip_with(
            &zip,
            "liar.zip",
            dir.path(),
            "a zip",
            &all,
            limits(2 * MIB, 1e9),
        );
        let err = err.unwrap_err().to_string();
        assert!(
            err.contains("liar.zip") && err.contains("zeros.bin"),
            "{err}"
        );
        assert!(fs::metadata(dir.path().join("zeros.bin")).map_or(0, |m| m.len()) <= 2 * MIB);
    }

    #[test]
    fn entries_out_of_the_archive_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let zip = dir.path().join("slip.zip");
        zip_of(&zip, &[("../evil", 1)]);
        let err = extract_zip_with(
            &zip,
            "slip.zip",
            dir.path(),
            "a zip",
            &|_| false,
            Limits::DEFAULT,
        )
        .unwrap_err()
        .to_string();
        assert!(err.contains("points outside the archive"), "{err}");
    }

    #[test]
    fn a_text_entry_is_read_within_the_limits() {
        let dir = tempfile::tempdir().unwrap();
        let zip = dir.path().join("md.zip");
        zip_of(&zip, &[("modelDescription.xml", 8 * MIB)]);
        let err = read_entry_text(&zip, "md.zip", "an FMU", "modelDescription.xml")
            .unwrap_err()
            .to_string();
        assert!(err.contains("compression ratio"), "{err}");
        assert!(read_entry_text(&zip, "md.zip", "an FMU", "nothing")
            .unwrap()
            .is_none());
    }
}
