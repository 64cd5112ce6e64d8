#!/usr/bin/env bash
# Fuzz the readers of untrusted text (fuzz/: cargo-fuzz, libFuzzer), one target at a time
# (one job: the machine is shared).
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]          the long run: SECONDS per target (default
#                                                  600), new inputs kept in fuzz/corpus/<target>,
#                                                  which is minimized (cargo fuzz cmin) after
#   scripts/fuzz.sh --smoke [SECONDS] [TARGET...]  what CI runs (default 5 s per target): the
#                                                  committed corpora are read, not changed
#
# Any crash, panic or input taking over 1 s (-timeout=1) fails the run; libFuzzer leaves the
# input in fuzz/artifacts/<target>/ (reproduce: cargo fuzz run -s none TARGET FILE). The
# statistics of each run (executions, coverage) go to fuzz/logs/<target>.log.
set -euo pipefail
cd "$(dirname "$0")/.."

smoke=0
if [ "${1:-}" = "--smoke" ]; then
    smoke=1
    shift
fi
secs=${1:-$([ "$smoke" = 1 ] && echo 5 || echo 600)}
[ $# -gt 0 ] && shift

# cargo-fuzz uses nightly-only flags (-Z, sanitizer coverage); the stable toolchain accepts
# them with RUSTC_BOOTSTRAP=1.
export RUSTC_BOOTSTRAP=1
if ! cargo fuzz --version >/dev/null 2>&1; then
    echo "== installing cargo-fuzz (once)"
    cargo install --locked --quiet cargo-fuzz
fi

cd fuzz
if [ $# -gt 0 ]; then targets=("$@"); else mapfile -t targets < <(cargo fuzz list); fi
# No sanitizer: the targets are safe Rust (panics and hangs are what we look for); debug
# assertions stay on (cargo fuzz's default), so arithmetic overflow panics too.
flags=(--sanitizer none)
echo "== building the fuzz targets"
cargo fuzz build "${flags[@]}"

mkdir -p logs
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
status=0
for t in "${targets[@]}"; do
    mkdir -p "corpus/$t" "artifacts/$t"
    if [ "$smoke" = 1 ]; then
        dirs=("$scratch/$t" "corpus/$t")
        mkdir -p "$scratch/$t"
    else
        dirs=("corpus/$t")
    fi
    if cargo fuzz run "${flags[@]}" "$t" "${dirs[@]}" -- \
        -max_total_time="$secs" -timeout=1 -rss_limit_mb=2048 -print_final_stats=1 \
        >"logs/$t.log" 2>&1; then
        runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "logs/$t.log" | grep -o '[0-9]*$')
        cov=$(grep -o 'cov: [0-9]*' "logs/$t.log" | tail -1)
        echo "fuzz $t: ${runs:-?} executions in $secs s, $cov, no crash"
    else
        echo "fuzz $t: FAILED (see fuzz/logs/$t.log and fuzz/artifacts/$t/)" >&2
        tail -30 "logs/$t.log" >&2
        status=1
    fi
    if [ "$smoke" = 0 ] && [ "$status" = 0 ]; then
        cargo fuzz cmin "${flags[@]}" "$t" "corpus/$t" >"logs/$t.cmin.log" 2>&1
    fi
done
exit $status
