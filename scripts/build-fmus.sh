#!/usr/bin/env bash
# Build every FMU crate (workspace members whose library is a cdylib) in release mode and
# package each into target/fmus/<ModelIdentifier>.fmu (FMI 2.0) and
# target/fmus/fmi3/<ModelIdentifier>.fmu (FMI 3.0) with fmu-package, which reads the
# modelIdentifier, modelDescription.xml and documentation from the built library itself.
# Prints the paths of the FMUs.
set -euo pipefail
cd "$(dirname "$0")/.."

# The FMU crates: workspace members under fmus/ with a cdylib target (python/ is a cdylib
# too: the Python extension, built by scripts/build-python.sh).
mapfile -t fmus < <(cargo metadata --no-deps --format-version 1 --locked | python3 -c '
import json, os, sys
meta = json.load(sys.stdin)
fmus_dir = os.path.join(meta["workspace_root"], "fmus") + os.sep
for p in meta["packages"]:
    if p["manifest_path"].startswith(fmus_dir) and any("cdylib" in t["crate_types"] for t in p["targets"]):
        print(p["name"])
')
[ ${#fmus[@]} -gt 0 ] || { echo "error: no FMU crates found" >&2; exit 1; }

args=(-p fmu-package)
for crate in "${fmus[@]}"; do args+=(-p "$crate"); done
cargo build --release --locked --quiet "${args[@]}"

target=${CARGO_TARGET_DIR:-target}
libs=()
for crate in "${fmus[@]}"; do libs+=("$target/release/lib${crate//-/_}.so"); done
mkdir -p "$target/fmus"
"$target/release/fmu-package" package "${libs[@]}" "$target/fmus"
