"""FMI 3.0 against FMI 2.0 (issue 14), side by side in one run: the per-FMU-step cost of the
same lab models exported both ways from one declaration (target/fmus/*.fmu and
target/fmus/fmi3/*.fmu), stepped by `cosim simulate` for 1 000 000 steps of 1e-4 s (the CLI prints the time to 0.1 ms: 0.1 ns a step). The time is
the stepping time `cosim` reports (loading and unpacking excluded), best of REPEAT
interleaved runs. Target: FMI 3.0 within 5 % of FMI 2.0.

usage: python scripts/bench_fmi3.py   (after scripts/build.sh; run by scripts/bench.sh)
"""

import pathlib
import re
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
FMUS = ROOT / "target" / "fmus"
COSIM = ROOT / "target" / "release" / "cosim"
MODELS = ["QuarterCar", "MassSpringDamper", "Pulse", "Vehicle"]
STEPS, STEP, REPEAT = 1_000_000, 1e-4, 5


def stepping_ms(fmu, out):
    cmd = [COSIM, "simulate", fmu, "-q", "--stop-time", STEPS * STEP, "--step-size", STEP,
           "--output-interval", STEP * 1000, "--output-file", out]
    p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"cosim failed on {fmu}: {p.stderr.strip()}")
    m = re.search(r"stepping took ([0-9.]+) (ms|s)", p.stdout)
    if not m:
        sys.exit(f"no stepping time in: {p.stdout!r}")
    return float(m.group(1)) * (1000.0 if m.group(2) == "s" else 1.0)


def main():
    print(f"{STEPS} steps of {STEP:g} s, best of {REPEAT} interleaved runs, ns per FMU-step")
    print(f"{'model':18} {'FMI 2.0':>9} {'FMI 3.0':>9} {'3.0 / 2.0':>10}")
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp) / "out.csv"
        for name in MODELS:
            best = {2: float("inf"), 3: float("inf")}
            for _ in range(REPEAT):
                for v, fmu in ((2, FMUS / f"{name}.fmu"), (3, FMUS / "fmi3" / f"{name}.fmu")):
                    best[v] = min(best[v], stepping_ms(fmu, out))
            ns2, ns3 = (best[v] * 1e6 / STEPS for v in (2, 3))
            print(f"{name:18} {ns2:9.1f} {ns3:9.1f} {ns3 / ns2:10.3f}")


if __name__ == "__main__":
    main()
