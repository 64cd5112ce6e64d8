#!/usr/bin/env bash
# Instruction counts (valgrind callgrind) per macro step of cosim against the hand-written
# loop of master/examples/bench_overhead.rs, same FMUs, same system, side by side. Counts
# are repeatable on a loaded machine where wall times are not; the wall-time ratios of
# scripts/bench.sh stay the headline figure (instructions are not time: cache misses and
# branch mispredictions are not counted).
#
# Each case runs twice, at STEPS and 3*STEPS steps; the difference divided by 2*STEPS is the
# cost of one step without the set-up (unpacking, loading, initialization).
# usage: scripts/bench_callgrind.sh [STEPS] [--functions]
#   --functions: also the functions whose per-step count differs between the two sides
# (needs valgrind and target/fmus/*.fmu, systems/*.ssp: bash scripts/build.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
steps=10000
functions=0
for a in "$@"; do
    case "$a" in
        --functions) functions=1 ;;
        *) steps="$a" ;;
    esac
done
command -v valgrind >/dev/null || { echo "error: valgrind is not installed" >&2; exit 1; }
cargo build --release --locked --quiet -p cosim --example bench_overhead
bin=target/release/examples/bench_overhead
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for c in hand-rare cosim-rare hand-rec cosim-rec hand-trivial cosim-trivial; do
    for n in "$steps" $((3 * steps)); do
        valgrind --tool=callgrind --callgrind-out-file="$out/$c.$n" "$bin" "$n" --case "$c" \
            >/dev/null 2>&1
    done
done
python3 - "$out" "$steps" "$functions" <<'PY'
import collections, re, subprocess, sys

out, n1, functions = sys.argv[1], int(sys.argv[2]), sys.argv[3] == "1"
n2 = 3 * n1


def costs(f):
    """Self cost per function (the FMU binaries' temporary paths dropped)."""
    text = subprocess.run(
        ["callgrind_annotate", "--threshold=100", f], capture_output=True, text=True, check=True
    ).stdout
    d = collections.Counter()
    for line in text.splitlines():
        m = re.match(r"\s*([\d,]+)\s+\([^)]*\)\s+(.*)$", line)
        if m and "PROGRAM TOTALS" not in line:
            d[re.sub(r" \[.*\]$", "", m.group(2))] += int(m.group(1).replace(",", ""))
    return d


def per_step(case):
    a, b = costs(f"{out}/{case}.{n1}"), costs(f"{out}/{case}.{n2}")
    return {k: (b[k] - a.get(k, 0)) / (n2 - n1) for k in set(a) | set(b)}


print(f"instructions per macro step (callgrind, steps {n1} to {n2}), cosim against the hand loop")
print(f"{'case':<44} {'hand':>10} {'cosim':>10} {'ratio':>7}")
names = {
    "rare": "road -> quarter car, recorded rarely",
    "rec": "road -> quarter car, all outputs every step",
    "trivial": "trivial FMU (Pulse) alone",
}
details = []
for case, name in names.items():
    h, c = per_step(f"hand-{case}"), per_step(f"cosim-{case}")
    th, tc = sum(h.values()), sum(c.values())
    print(f"{name:<44} {th:>10.0f} {tc:>10.0f} {tc / th:>7.3f}")
    details.append((name, h, c))
if functions:
    for name, h, c in details:
        print(f"\n{name}: functions whose count per step differs (hand, cosim, difference)")
        for k in sorted(set(h) | set(c), key=lambda k: -abs(c.get(k, 0) - h.get(k, 0)))[:15]:
            hv, cv = h.get(k, 0.0), c.get(k, 0.0)
            if abs(cv - hv) >= 0.5:
                print(f"{hv:9.1f} {cv:9.1f} {cv - hv:+9.1f}  {k[:110]}")
PY
