#!/usr/bin/env bash
# Build the Python package vdcosim (python/) with maturin into target/wheels/ and install it
# into the project's .venv (scripts/python-env.sh). The lab FMUs (target/fmus/*.fmu) and
# systems (systems/*.ssp) go inside it (python/vdcosim/data/, not in git): build those first
# (scripts/build.sh does). The extension is a workspace member: maturin builds it in the
# workspace's target/ with the cosim library already compiled there by `cargo build --release`.
set -euo pipefail
cd "$(dirname "$0")/.."
PY="$(bash scripts/python-env.sh)"
data=python/vdcosim/data
rm -rf "$data"
mkdir -p "$data/fmus" "$data/systems"
cp target/fmus/*.fmu "$data/fmus/"
cp systems/*.ssp "$data/systems/"
rm -f target/wheels/vdcosim-*.whl
"$PY" -m maturin build --release --locked --quiet -m python/Cargo.toml --out target/wheels >&2
wheel="$(ls target/wheels/vdcosim-*.whl)"
"$PY" -m pip install --quiet --disable-pip-version-check --no-input --no-deps --force-reinstall "$wheel" >&2
echo "$wheel"
