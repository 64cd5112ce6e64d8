//! Loading an FMU's binary and resolving its functions, one loader for FMI 2.0 and FMI 3.0:
//! the unpacked binary must stay inside the FMU and be a whole shared object before it is
//! mapped ([`open_library`]), the required functions are resolved at once into a struct of
//! plain function pointers, a missing one named ([`fmi_functions!`]), and the binary must
//! implement the version its description claims ([`check_version`]).

use crate::error::{Error, Result};
use crate::fmi::platform;
use libloading::Library;
use std::ffi::{c_char, CStr};
use std::path::Path;

/// A struct of required FMI functions (plain function pointers: nothing is looked up or
/// checked when they are called) and its `load`, which resolves every one and names a
/// missing one. Used for each version's function sets (FMI 2.0 common, CS, ME; FMI 3.0).
macro_rules! fmi_functions {
    ($(#[$doc:meta])* $name:ident { $($field:ident : $sym:literal : $ty:ty;)* }) => {
        $(#[$doc])*
        pub(crate) struct $name {
            $(pub(crate) $field: $ty,)*
        }
        impl $name {
            /// Resolve every function; a missing one is named in the error.
            pub(crate) fn load(lib: &libloading::Library, file: &str) -> $crate::error::Result<$name> {
                use $crate::error::Error;
                // SAFETY: the symbols are FMI functions with exactly these signatures (the
                // standard's fmi2FunctionTypes.h / fmi3FunctionTypes.h, as the types spell
                // them); the library outlives the pointers (each version's `Api` owns both).
                unsafe {
                    Ok($name {
                        $($field: *lib.get::<$ty>($sym)
                            .map_err(|_| Error::Fmu(format!(
                                "{}: the binary does not export {}",
                                file,
                                std::str::from_utf8(&$sym[..$sym.len() - 1]).unwrap_or("?")
                            )))?,)*
                    })
                }
            }
        }
    };
}
pub(crate) use fmi_functions;

/// Load the unpacked binary `so` (`binary` inside the FMU's directory `dir`, named so in
/// messages) of model identifier `id`: refused when it resolves outside `dir` (symbolic
/// links) or is not a whole shared object for this machine.
pub(crate) fn open_library(
    dir: &Path,
    so: &Path,
    binary: &str,
    label: &str,
    id: &str,
) -> Result<Library> {
    // The identifier is a C identifier (checked when the description was read); the binary
    // must still be a file inside the unpacked FMU once symbolic links are resolved.
    let so = so
        .canonicalize()
        .ok()
        .zip(dir.canonicalize().ok())
        .filter(|(so, dir)| so.starts_with(dir))
        .map(|(so, _)| so)
        .ok_or_else(|| {
            Error::invalid(format!(
                "{label}: {binary} resolves outside the FMU; refusing to load it"
            ))
        })?;
    // A truncated or foreign file would be mapped past its end (SIGBUS) or not at all.
    #[cfg(target_os = "linux")]
    crate::fmi::elf::check(&so, &format!("{label}: {binary}")).map_err(Error::Fmu)?;
    // SAFETY: loading runs the library's initializers; that is what importing an FMU means.
    unsafe { Library::new(&so) }.map_err(|e| {
        let e = e.to_string();
        // pythonfmu binaries expect to live in a Python process (as in fmpy)
        let hint = if e.contains("undefined symbol: _Py") || e.contains("undefined symbol: Py") {
            " (it needs libpython loaded, e.g. LD_PRELOAD=/path/to/libpython3.x.so)"
        } else {
            ""
        };
        Error::Fmu(format!(
            "{label}: cannot load {id}{}: {e}{hint}",
            platform::LIBRARY_SUFFIX
        ))
    })
}

/// Check that the binary implements FMI `major`.x: `get_version` is its `fmi2GetVersion` or
/// `fmi3GetVersion` (named `call` in messages).
pub(crate) fn check_version(
    get_version: unsafe extern "C" fn() -> *const c_char,
    call: &str,
    major: u32,
    label: &str,
) -> Result<()> {
    // SAFETY: an FMI function without arguments.
    let version = unsafe { get_version() };
    if version.is_null() {
        return Err(Error::invalid(format!(
            "{label}: {call} returned NULL, not a version"
        )));
    }
    // SAFETY: checked non-null; fmi2GetVersion/fmi3GetVersion return a static NUL-terminated
    // string.
    let version = unsafe { CStr::from_ptr(version) }.to_string_lossy();
    if !version.starts_with(&format!("{major}.")) {
        return Err(Error::invalid(format!(
            "{label}: the binary implements FMI {version}, not {major}.0"
        )));
    }
    Ok(())
}
