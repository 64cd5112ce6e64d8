#!/usr/bin/env bash
# Benchmarks (not tests: the machines are noisy; read the ratios, measured side by side):
#  1. cosim's per-FMU-step overhead against a hand-written loop over the same FMUs;
#  2. cosim run against fmpy on the lab quarter-car system, 10 s at 1e-4 s;
#  3. the braking TestRun (Vehicle + Driver, 1 kHz): real-time factors;
#  4. loading a system of 1000-4000 components, one element per line against all on one line;
#  5. the Python package vdcosim against fmpy: one run, a 1,000-case loop, memory;
#  6. the braking TestRun with undeclared dependencies (an iterated loop) and with a 100 Hz Driver.
#  7. cosim sweep: a 1000-case quarter-car study on 1 and 2 workers against a shell loop of
#     cosim run --set and an fmpy loop.
#  8. with valgrind installed: 1.'s two loops in instructions per step (scripts/bench_callgrind.sh),
#     repeatable where the wall times of a loaded machine are not.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >/dev/null
cargo run --release --locked --quiet -p cosim --example bench_overhead
echo
if command -v valgrind >/dev/null; then
    bash scripts/bench_callgrind.sh
    echo
fi
PY="$(bash scripts/python-env.sh)"
"$PY" scripts/bench.py
echo
"$PY" scripts/bench_testrun.py
echo
"$PY" scripts/bench_load.py
echo
"$PY" scripts/bench_python.py
echo
"$PY" scripts/bench_loops.py
echo
"$PY" scripts/bench_sweep.py
echo
"$PY" scripts/bench_me.py
echo
"$PY" scripts/bench_fmi3.py
