#!/usr/bin/env bash
# scripts/fmi-sim-env.sh -- install rust-fmi's simulator `fmi-sim` into the project-local
# .tools/ (once per clean clone) and print the path of the binary on stdout.
#
#     FMI_SIM="$(bash scripts/fmi-sim-env.sh)"
#
# fmi-sim is the independent importer of the cross-tool checks (tests/test_fmi_sim.py).
# It comes from crates.io (`cargo install fmi-sim --locked`); its build runs bindgen, which
# needs Debian's libclang-dev: installed with apt-get when missing (as root, or via sudo).
# The install is slow (minutes on 2 cores), so it is kept: a binary already in .tools/ of
# the pinned version is used as it is. FMI_SIM_VERSION overrides the pinned version.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
TOOLS="${FMI_SIM_ROOT:-$ROOT/.tools}"
VERSION="${FMI_SIM_VERSION:-0.7.0}"
BIN="$TOOLS/bin/fmi-sim"
STAMP="$TOOLS/.fmi-sim-version"

log() { printf 'fmi-sim-env: %s\n' "$*" >&2; }

if [[ -x "$BIN" && "$(cat "$STAMP" 2>/dev/null || true)" == "$VERSION" ]]; then
    printf '%s\n' "$BIN"
    exit 0
fi

as_root() {
    if [[ "$(id -u)" -eq 0 ]]; then
        "$@"
    elif command -v sudo >/dev/null 2>&1; then
        sudo "$@"
    else
        log "need root privileges to run: $*"
        return 1
    fi
}

# bindgen loads libclang.so at build time; Debian ships it in libclang-dev
if ! dpkg -s libclang-dev >/dev/null 2>&1; then
    command -v apt-get >/dev/null 2>&1 || { log "libclang-dev is missing and apt-get is unavailable"; exit 1; }
    log "installing libclang-dev (bindgen, for fmi-sim's build)"
    export DEBIAN_FRONTEND=noninteractive
    as_root apt-get update -qq >&2
    as_root apt-get install -y -qq --no-install-recommends libclang-dev >&2
fi

log "cargo install fmi-sim $VERSION into $TOOLS (slow: once per clean clone)"
start=$(date +%s)
# its own target dir, so the workspace's build cache is untouched. Built without optimization
# (opt-level 0; release's other settings stay: no debug assertions, no overflow checks, so the
# same behaviour and, Rust not reordering floating point, the same numbers): the tests run it
# for a few thousand steps per FMU, where start-up dominates, while opt-level 3 took about 3.6
# times the CPU to build (arrow, clap, bindgen; 513 against 142 CPU-s, 2026-12-24).
# FMI_SIM_OPT_LEVEL overrides it.
CARGO_PROFILE_RELEASE_OPT_LEVEL="${FMI_SIM_OPT_LEVEL:-0}" CARGO_TARGET_DIR="$TOOLS/build" \
    cargo install fmi-sim --version "=$VERSION" --locked --root "$TOOLS" >&2
rm -rf "$TOOLS/build"
printf '%s\n' "$VERSION" > "$STAMP"
log "installed in $(( $(date +%s) - start )) s"
printf '%s\n' "$BIN"
