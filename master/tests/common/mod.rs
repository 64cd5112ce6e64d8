//! The FMUs the integration tests run: those of `scripts/build.sh` (`target/fmus`) when they
//! are there, else built once by `scripts/build-fmus.sh` into a target directory of their
//! own (`target/test-fmus`; the `cargo test` running us holds the lock on `target/`), so a
//! plain `cargo test` passes on a fresh checkout.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// The FMUs every test here uses.
const NEEDED: [&str; 3] = ["MassSpringDamper.fmu", "QuarterCar.fmu", "Pulse.fmu"];

fn has_all(dir: &Path) -> bool {
    NEEDED.iter().all(|f| dir.join(f).is_file())
}

/// The directory holding the project's FMUs (`<ModelIdentifier>.fmu`).
pub fn fmus() -> PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let target = std::env::var_os("CARGO_TARGET_DIR")
            .map(PathBuf::from)
            .unwrap_or_else(|| root.join("target"));
        let built = target.join("fmus");
        if has_all(&built) {
            return built;
        }
        let own = root.join("target/test-fmus");
        if !has_all(&own.join("fmus")) {
            eprintln!(
                "{} has no FMUs: building them into {} (scripts/build-fmus.sh)",
                built.display(),
                own.display()
            );
            let status = Command::new("bash")
                .arg("scripts/build-fmus.sh")
                .current_dir(&root)
                .env("CARGO_TARGET_DIR", &own)
                .status()
                .expect("bash runs scripts/build-fmus.sh");
            assert!(status.success(), "scripts/build-fmus.sh failed");
        }
        assert!(has_all(&own.join("fmus")), "no FMUs in {}", own.display());
        own.join("fmus")
    })
    .clone()
}
