"""Benchmark: the braking TestRun (systems/exp7_braking_oval.ssp: Vehicle + Driver at 1 kHz,
38.5 s simulated) run by `cosim run`, RUNS times per recording setup; prints the median
real-time factor of the stepping (simulated time over the stepping's wall-clock time, which
cosim reports, as CarMaker does) and of the whole command (process start, unpacking and
loading the FMUs, initialization, stepping, writing the CSV, clean-up).

usage: python scripts/bench_testrun.py   (after scripts/build.sh; run via scripts/bench.sh)
"""

import pathlib
import re
import statistics
import subprocess
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
COSIM = ROOT / "target" / "release" / "cosim"
SSP = ROOT / "systems" / "exp7_braking_oval.ssp"
RUNS = 9
EXPERIMENT = ["--record", "car.Brake.*", "--record", "car.Car.F*"]  # what experiment 7 records
SETUPS = {
    "brake torques + tyre forces (16 columns) at 100 Hz": EXPERIMENT + ["--output-interval", "0.01"],
    "brake torques + tyre forces at 1 kHz": EXPERIMENT,
    "speed only at 1 kHz": ["--record", "car.Car.v"],
    "every output (52 columns) at 1 kHz": [],
}
SUMMARY = re.compile(r"t = ([0-9.]+).*stepping took ([0-9.]+) (ms|s)")


def run(extra, out):
    t0 = time.perf_counter()
    p = subprocess.run([COSIM, "run", SSP, "--output", out, "--quiet", *extra], check=True,
                       capture_output=True, text=True)
    whole = time.perf_counter() - t0
    m = SUMMARY.search(p.stdout)
    if not m:
        raise SystemExit(f"unexpected cosim output: {p.stdout!r}")
    simulated = float(m.group(1))
    stepping = float(m.group(2)) * (1e-3 if m.group(3) == "ms" else 1.0)
    return simulated, stepping, whole


def main():
    out = pathlib.Path(tempfile.mkdtemp()) / "exp7.csv"
    print(f"exp7_braking_oval, 1 kHz, median of {RUNS} runs each (one core)")
    print(f"| recorded | stepping ms | stepping x real time | whole command ms | whole x real time |")
    print(f"|---|---|---|---|---|")
    for name, extra in SETUPS.items():
        runs = [run(extra, out) for _ in range(RUNS)]
        simulated = runs[0][0]
        stepping = statistics.median(r[1] for r in runs)
        whole = statistics.median(r[2] for r in runs)
        print(f"| {name} | {stepping * 1e3:.1f} | {simulated / stepping:.0f} | "
              f"{whole * 1e3:.1f} | {simulated / whole:.0f} |")


if __name__ == "__main__":
    main()
