#!/usr/bin/env bash
# Build everything a user runs: the FMUs (target/fmus/), the cosim master
# (target/release/cosim), the lab systems (systems/*.ssp) and the Python package vdcosim
# (target/wheels/vdcosim-*.whl, with the lab FMUs and systems inside, installed into .venv).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build-fmus.sh
cargo build --release --locked --quiet -p cosim-cli
echo "target/release/cosim"
python3 scripts/build-systems.py
bash scripts/build-python.sh
