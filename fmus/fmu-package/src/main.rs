//! `fmu-package`: writes `<OUT_DIR>/<modelIdentifier>.fmu` (FMI 2.0) and
//! `<OUT_DIR>/fmi3/<modelIdentifier>.fmu` (FMI 3.0) for built FMU libraries
//! (`scripts/build-fmus.sh` runs it on every FMU crate's `.so`).
//!
//! The library itself says what goes into its `.fmu`s: `export_fmu!` exports
//! `vdcosim_fmu_metadata` (see `fmi2_export::metadata`), which hands over the
//! modelIdentifier, the FMI 2.0 and FMI 3.0 `modelDescription.xml` and
//! `documentation/index.html` generated from the model's declaration. Each archive holds its
//! description, the documentation and the same library (it exports both the `fmi2*` and the
//! `fmi3*` functions) in the version's platform folder: `binaries/linux64/<id>.so` for
//! FMI 2.0, `binaries/x86_64-linux/<id>.so` for FMI 3.0.

use fmi2_export::metadata::{self, MetadataFn};
use std::ffi::c_void;
use std::io::Write;
use std::os::raw::c_int;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const USAGE: &str = "usage:
  fmu-package package LIBRARY.so... OUT_DIR    write OUT_DIR/<modelIdentifier>.fmu (FMI 2.0) and
                                               OUT_DIR/fmi3/<modelIdentifier>.fmu (FMI 3.0) for each
  fmu-package model-description LIBRARY.so     print its FMI 2.0 modelDescription.xml
  fmu-package model-description-fmi3 LIBRARY.so  print its FMI 3.0 modelDescription.xml
  fmu-package documentation LIBRARY.so         print its documentation/index.html";

/// What a built FMU library says about itself.
struct Metadata {
    model_identifier: String,
    model_description: String,
    documentation: String,
    model_description_fmi3: String,
}

/// The documents handed to [`collect`], by kind.
#[derive(Default)]
struct Collected([Option<String>; 4]);

/// The sink given to the library's metadata function.
///
/// # Safety
/// `ctx` is the `&mut Collected` of [`read_metadata`]; `data` points to `len` bytes.
unsafe extern "C" fn collect(ctx: *mut c_void, kind: c_int, data: *const u8, len: usize) {
    // A panic must not unwind into the library's frames: it is dropped here, and the
    // document it was handling stays missing (reported as incomplete metadata).
    let _ = std::panic::catch_unwind(|| {
        // SAFETY: `ctx` is the `Collected` that `read_metadata` passed, alive and not
        // otherwise borrowed during the call; the library hands `len` valid bytes at `data`
        // (its contract).
        let (collected, bytes) = unsafe {
            (
                &mut *(ctx as *mut Collected),
                std::slice::from_raw_parts(data, len),
            )
        };
        if let Some(slot) = usize::try_from(kind)
            .ok()
            .and_then(|k| collected.0.get_mut(k))
        {
            *slot = Some(String::from_utf8_lossy(bytes).into_owned());
        }
    });
}

fn read_metadata(library: &Path) -> Result<Metadata, String> {
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", library.display());
    // SAFETY: loading runs the library's initializers; it is one of this workspace's FMU
    // libraries (Rust cdylibs built by export_fmu!, which have none of their own).
    let lib = unsafe { libloading::Library::new(library) }.map_err(|e| err(&e))?;
    // SAFETY: export_fmu! defines the symbol with exactly the `MetadataFn` signature.
    let function = unsafe { lib.get::<MetadataFn>(metadata::SYMBOL.as_bytes()) }
        .map_err(|e| err(&format!("not an FMU of this workspace (export_fmu!): {e}")))?;
    let mut collected = Collected::default();
    // SAFETY: `collect` has the `Sink` signature and `ctx` is the `Collected` it expects;
    // the library is still loaded (`lib` lives to the end of this function).
    let status = unsafe { function(collect, &mut collected as *mut Collected as *mut c_void) };
    if status != 0 {
        return Err(err(&"generating its modelDescription failed"));
    }
    let [Some(model_identifier), Some(model_description), Some(documentation), Some(model_description_fmi3)] =
        collected.0
    else {
        return Err(err(&"its metadata is incomplete"));
    };
    Ok(Metadata {
        model_identifier,
        model_description,
        documentation,
        model_description_fmi3,
    })
}

/// Where each FMI version's archive goes and what differs in it.
struct Version {
    /// Under the output directory.
    subdir: &'static str,
    /// The platform folder under `binaries/`.
    platform: &'static str,
}

const FMI2: Version = Version {
    subdir: "",
    platform: "linux64",
};
const FMI3: Version = Version {
    subdir: "fmi3",
    platform: "x86_64-linux",
};

/// Write `<out_dir>/<id>.fmu` (FMI 2.0) and `<out_dir>/fmi3/<id>.fmu` (FMI 3.0).
fn write_fmus(library: &Path, out_dir: &Path) -> Result<[PathBuf; 2], String> {
    let m = read_metadata(library)?;
    let so = std::fs::read(library).map_err(|e| format!("{}: {e}", library.display()))?;
    Ok([
        write_fmu(
            &m,
            &m.model_description,
            &so,
            &out_dir.join(FMI2.subdir),
            FMI2.platform,
        )?,
        write_fmu(
            &m,
            &m.model_description_fmi3,
            &so,
            &out_dir.join(FMI3.subdir),
            FMI3.platform,
        )?,
    ])
}

/// Write `<out_dir>/<id>.fmu` with `model_description`, the binary in
/// `binaries/<platform>/` and the documentation.
fn write_fmu(
    m: &Metadata,
    model_description: &str,
    so: &[u8],
    out_dir: &Path,
    platform: &str,
) -> Result<PathBuf, String> {
    let id = &m.model_identifier;
    std::fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let path = out_dir.join(format!("{id}.fmu"));
    // unique per process: two packaging runs at once must not share a half-written file
    let tmp = out_dir.join(format!(".{id}.fmu.{}.tmp", std::process::id()));
    let file = std::fs::File::create(&tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let entries: [(String, &[u8]); 3] = [
        ("modelDescription.xml".into(), model_description.as_bytes()),
        (format!("binaries/{platform}/{id}.so"), so),
        (
            "documentation/index.html".into(),
            m.documentation.as_bytes(),
        ),
    ];
    for (name, data) in entries {
        zip.start_file(name.as_str(), opts)
            .and_then(|_| zip.write_all(data).map_err(Into::into))
            .map_err(|e| format!("{}: {e}", tmp.display()))?;
    }
    zip.finish()
        .map_err(|e| format!("{}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, &path).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

fn run(args: &[&str]) -> Result<(), String> {
    match args {
        ["model-description", library] => {
            print!("{}", read_metadata(Path::new(library))?.model_description);
            Ok(())
        }
        ["model-description-fmi3", library] => {
            print!(
                "{}",
                read_metadata(Path::new(library))?.model_description_fmi3
            );
            Ok(())
        }
        ["documentation", library] => {
            print!("{}", read_metadata(Path::new(library))?.documentation);
            Ok(())
        }
        ["package", libraries @ .., out] if !libraries.is_empty() => {
            for library in libraries {
                for path in write_fmus(Path::new(library), Path::new(out))? {
                    println!("{}", path.display());
                }
            }
            Ok(())
        }
        _ => Err(USAGE.to_string()),
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_command_lines_get_the_usage() {
        for args in [
            &[][..],
            &["package", "out"],
            &["documentation"],
            &["frobnicate", "x"],
        ] {
            assert_eq!(run(args), Err(USAGE.to_string()), "{args:?}");
        }
    }

    #[test]
    fn a_missing_library_is_named() {
        let e = run(&["model-description", "/nonexistent/libx.so"]).unwrap_err();
        assert!(e.starts_with("/nonexistent/libx.so: "), "{e}");
    }

    #[test]
    fn the_sink_keeps_each_kind_and_ignores_unknown_ones() {
        let mut c = Collected::default();
        let ctx = &mut c as *mut Collected as *mut c_void;
        for (kind, text) in [(metadata::DOCUMENTATION, "doc"), (7, "x"), (-1, "y")] {
            // SAFETY: `ctx` is a live `Collected`; `text` is `len` valid bytes.
            unsafe { collect(ctx, kind, text.as_ptr(), text.len()) };
        }
        assert_eq!(c.0, [None, None, Some("doc".to_string()), None]);
    }
}
