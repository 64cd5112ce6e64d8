#!/usr/bin/env bash
# The whole test suite: formatting and lints, a release build of everything (FMUs, cosim,
# lab systems) shared by the tests, the Rust tests, then the cross-tool pytest suite
# (fmpy, pythonfmu) against the built artefacts. After the Rust tests, a smoke run of
# the fuzz targets (fuzz/, scripts/fuzz.sh --smoke). Before pytest, rust-fmi's fmi-sim is
# installed from crates.io into .tools/ when missing (scripts/fmi-sim-env.sh, once per clone).
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== cargo fmt --check"
cargo fmt --all --check
echo "== cargo clippy"
cargo clippy --workspace --all-targets --locked --quiet -- -D warnings
echo "== the Python extension's build shares cosim's (scripts/check-shared-build.py)"
python3 scripts/check-shared-build.py
echo "== build (release): FMUs, cosim, systems"
bash scripts/build.sh
echo "== cargo test"
cargo test --workspace --locked --quiet
echo "== smoke fuzz (a few seconds per reader; scripts/fuzz.sh runs the long one)"
bash scripts/fuzz.sh --smoke "${FUZZ_SMOKE_SECONDS:-5}"
echo "== python environment"
PY="$(bash scripts/python-env.sh)"
echo "== fmi-sim (rust-fmi's simulator for tests/test_fmi_sim.py; installed once into .tools/)"
FMI_SIM="$(bash scripts/fmi-sim-env.sh)"
export FMI_SIM
echo "== pytest"
# on 2 worker processes (pytest-xdist), one per core of CI's machine: the suite is mostly
# single-threaded runs of cosim, fmpy and ctypes calls. PYTEST_WORKERS=0 runs it in one process.
"$PY" -m pytest tests -q -p no:cacheprovider -n "${PYTEST_WORKERS:-2}"
