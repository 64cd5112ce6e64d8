#!/usr/bin/env bash
# Instructions per step (valgrind callgrind), FMI 3.0 against FMI 2.0 of the same lab FMU:
#  1. the export side alone: fmi3DoStep against fmi2DoStep of the same library, called by a
#     minimal C driver that does nothing else per step (no importer, no master);
#  2. the whole step in `cosim simulate` (master, import and export: what
#     scripts/bench_fmi3.py times), recorded rarely.
# Each case runs at STEPS and 3*STEPS steps; the difference divided by 2*STEPS is one step
# without the set-up. Instructions are not time, but they are repeatable on a loaded machine
# (scripts/bench_fmi3.py gives the wall times).
# usage: scripts/bench_fmi3_callgrind.sh [STEPS] [FMU_DIR]
#   (needs bash scripts/build-fmus.sh and target/release/cosim)
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${1:-20000}
fmus=${2:-target/fmus}
command -v valgrind >/dev/null || { echo "error: valgrind is not installed" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cat > "$out/drive.c" <<'C'
#include <dlfcn.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
typedef void *(*inst2_t)(const char *, int, const char *, const char *, const void *, int, int);
typedef int (*setup2_t)(void *, int, double, double, int, double);
typedef int (*c2_t)(void *);
typedef int (*step2_t)(void *, double, double, int);
typedef void *(*inst3_t)(const char *, const char *, const char *, bool, bool, bool, bool,
                         const unsigned *, size_t, void *, void *, void *);
typedef int (*init3_t)(void *, bool, double, double, bool, double);
typedef int (*step3_t)(void *, double, double, bool, bool *, bool *, bool *, double *);
struct cb2 { void *logger, *alloc, *free, *step_finished, *env; };
int main(int argc, char **argv) {
    /* drive LIB VERSION(2|3) TOKEN STEPS H */
    void *lib = dlopen(argv[1], RTLD_NOW);
    if (!lib) { fprintf(stderr, "error: %s\n", dlerror()); return 1; }
    int version = atoi(argv[2]);
    long n = atol(argv[4]);
    double h = atof(argv[5]), t = 0.0;
    if (version == 2) {
        struct cb2 cb = {0};
        void *c = ((inst2_t)dlsym(lib, "fmi2Instantiate"))("b", 1, argv[3], "", &cb, 0, 0);
        if (!c) { fprintf(stderr, "error: fmi2Instantiate\n"); return 1; }
        ((setup2_t)dlsym(lib, "fmi2SetupExperiment"))(c, 0, 0.0, 0.0, 0, 0.0);
        ((c2_t)dlsym(lib, "fmi2EnterInitializationMode"))(c);
        ((c2_t)dlsym(lib, "fmi2ExitInitializationMode"))(c);
        step2_t step = (step2_t)dlsym(lib, "fmi2DoStep");
        for (long i = 0; i < n; i++, t = i * h)
            if (step(c, t, h, 1) != 0) { fprintf(stderr, "error: fmi2DoStep\n"); return 1; }
    } else {
        void *c = ((inst3_t)dlsym(lib, "fmi3InstantiateCoSimulation"))(
            "b", argv[3], "", false, false, false, false, NULL, 0, NULL, NULL, NULL);
        if (!c) { fprintf(stderr, "error: fmi3InstantiateCoSimulation\n"); return 1; }
        ((init3_t)dlsym(lib, "fmi3EnterInitializationMode"))(c, false, 0.0, 0.0, false, 0.0);
        ((c2_t)dlsym(lib, "fmi3ExitInitializationMode"))(c);
        step3_t step = (step3_t)dlsym(lib, "fmi3DoStep");
        bool ev, term, early;
        double last;
        for (long i = 0; i < n; i++, t = i * h)
            if (step(c, t, h, true, &ev, &term, &early, &last) != 0) {
                fprintf(stderr, "error: fmi3DoStep\n");
                return 1;
            }
    }
    return 0;
}
C
cc -O2 -o "$out/drive" "$out/drive.c" -ldl
total() { # callgrind's total Ir of one run
    valgrind --tool=callgrind --callgrind-out-file="$out/cg" "$out/drive" "$@" >/dev/null 2>"$out/err" \
        || { cat "$out/err" >&2; exit 1; }
    callgrind_annotate "$out/cg" | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}'
}
printf "instructions per step (callgrind, %d to %d steps): the export side's DoStep alone\n" "$steps" $((3 * steps))
printf "%-18s %10s %10s %8s\n" model fmi2DoStep fmi3DoStep ratio
for name in Pulse MassSpringDamper QuarterCar Vehicle; do
    so=$(python3 - "$fmus" "$name" "$out" <<'PY'
import sys, zipfile, re, pathlib
fmus, name, out = sys.argv[1:]
for v, sub in (("2", ""), ("3", "fmi3/")):
    z = zipfile.ZipFile(f"{fmus}/{sub}{name}.fmu")
    md = z.read("modelDescription.xml").decode()
    token = re.search(r'(?:guid|instantiationToken)="([^"]+)"', md).group(1)
    h = re.search(r'stepSize="([^"]+)"', md).group(1)
    so = [n for n in z.namelist() if n.endswith(".so")][0]
    p = pathlib.Path(out) / f"{name}{v}.so"
    p.write_bytes(z.read(so))
    print(p, token, h)
PY
)
    read -r so2 guid h2 so3 token h3 <<<"$(echo $so)"
    r=()
    for v in 2 3; do
        if [ $v = 2 ]; then lib=$so2; tok=$guid; else lib=$so3; tok=$token; fi
        a=$(total "$lib" $v "$tok" "$steps" "$h2")
        b=$(total "$lib" $v "$tok" $((3 * steps)) "$h2")
        r+=("$(python3 -c "print(($b - $a) / (2 * $steps))")")
    done
    python3 -c "import sys; a, b = float(sys.argv[2]), float(sys.argv[3]); print(f'{sys.argv[1]:<18} {a:10.1f} {b:10.1f} {b / a:8.3f}')" "$name" "${r[0]}" "${r[1]}"
done

echo
printf "instructions per step (callgrind, %d to %d steps): cosim simulate, 1e-4 s steps, a row a second\n" "$steps" $((3 * steps))
printf "%-18s %10s %10s %8s\n" model "FMI 2.0" "FMI 3.0" ratio
cosim=${CARGO_TARGET_DIR:-target}/release/cosim
simulate_total() { # FMU STEPS
    valgrind --tool=callgrind --callgrind-out-file="$out/cg" "$cosim" simulate "$1" -q \
        --stop-time "$(python3 -c "print($2 * 1e-4)")" --step-size 1e-4 --output-interval 1 \
        --output-file "$out/out.csv" >/dev/null 2>"$out/err" || { cat "$out/err" >&2; exit 1; }
    callgrind_annotate "$out/cg" | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}'
}
for name in Pulse MassSpringDamper QuarterCar Vehicle; do
    r=()
    for fmu in "$fmus/$name.fmu" "$fmus/fmi3/$name.fmu"; do
        a=$(simulate_total "$fmu" "$steps")
        b=$(simulate_total "$fmu" $((3 * steps)))
        r+=("$(python3 -c "print(($b - $a) / (2 * $steps))")")
    done
    python3 -c "import sys; a, b = float(sys.argv[2]), float(sys.argv[3]); print(f'{sys.argv[1]:<18} {a:10.1f} {b:10.1f} {b / a:8.3f}')" "$name" "${r[0]}" "${r[1]}"
done
