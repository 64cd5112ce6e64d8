//! Where an FMU keeps the binary for this machine: the platform folder under `binaries/` and
//! the shared-library suffix (FMI 2.0 section 2.3), decided in this one place.

/// The `binaries/` folder of this platform (`linux64`, `win64`, `darwin64`, ...).
pub const PLATFORM: &str = if cfg!(target_os = "windows") {
    if cfg!(target_pointer_width = "64") {
        "win64"
    } else {
        "win32"
    }
} else if cfg!(target_os = "macos") {
    if cfg!(target_pointer_width = "64") {
        "darwin64"
    } else {
        "darwin32"
    }
} else if cfg!(target_pointer_width = "64") {
    "linux64"
} else {
    "linux32"
};

/// The suffix of a shared library on this platform (`.so`, `.dll`, `.dylib`).
pub const LIBRARY_SUFFIX: &str = std::env::consts::DLL_SUFFIX;

/// The binary of `model_identifier` inside an unpacked FMU: `binaries/<platform>/<id><suffix>`.
pub fn binary_path(model_identifier: &str) -> String {
    format!("binaries/{PLATFORM}/{model_identifier}{LIBRARY_SUFFIX}")
}

#[cfg(test)]
mod tests {
    #[test]
    #[cfg(all(target_os = "linux", target_pointer_width = "64"))]
    fn linux64_shared_objects() {
        assert_eq!(super::PLATFORM, "linux64");
        assert_eq!(
            super::binary_path("QuarterCar"),
            "binaries/linux64/QuarterCar.so"
        );
    }
}
