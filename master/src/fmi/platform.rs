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

/// The `binaries/` folder of this platform in FMI 3.0 (section 2.5.1.1: `<arch>-<os>`,
/// `x86_64-linux`, `aarch64-darwin`, `x86_64-windows`, ...).
pub const PLATFORM3: &str = if cfg!(target_os = "windows") {
    "x86_64-windows"
} else if cfg!(target_os = "macos") {
    if cfg!(target_arch = "aarch64") {
        "aarch64-darwin"
    } else {
        "x86_64-darwin"
    }
} else if cfg!(target_arch = "aarch64") {
    "aarch64-linux"
} else if cfg!(target_pointer_width = "64") {
    "x86_64-linux"
} else {
    "x86-linux"
};

/// The suffix of a shared library on this platform (`.so`, `.dll`, `.dylib`).
pub const LIBRARY_SUFFIX: &str = std::env::consts::DLL_SUFFIX;

/// The binary of `model_identifier` inside an unpacked FMU: `binaries/<platform>/<id><suffix>`.
pub fn binary_path(model_identifier: &str) -> String {
    format!("binaries/{PLATFORM}/{model_identifier}{LIBRARY_SUFFIX}")
}

/// The FMI 3.0 binary of `model_identifier`: `binaries/<arch>-<os>/<id><suffix>`.
pub fn binary_path3(model_identifier: &str) -> String {
    format!("binaries/{PLATFORM3}/{model_identifier}{LIBRARY_SUFFIX}")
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
        #[cfg(target_arch = "x86_64")]
        assert_eq!(
            super::binary_path3("QuarterCar"),
            "binaries/x86_64-linux/QuarterCar.so"
        );
    }
}
