"""Benchmark: the braking TestRun (systems/exp7_braking_oval.ssp: Vehicle + Driver at 1 kHz,
38.5 s simulated) run by `cosim run`, RUNS times per recording setup, the setups
interleaved; prints the best (the machine is shared: other load only ever slows a run down)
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
SETUPS = {
    # the TestRun as its SSD defines it: brake torques, tyre forces, speed, ax and position
    "the TestRun's own results (20 columns at 100 Hz)": [],
    "the same at 1 kHz": ["--output-interval", "0.001"],
    "speed only at 1 kHz": ["--record", "car.Car.v", "--output-interval", "0.001"],
    "every output (52 columns) at 1 kHz": ["--every-output", "--output-interval", "0.001"],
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
    run(SETUPS[next(iter(SETUPS))], out)  # warm the page cache
    runs = {name: [] for name in SETUPS}
    for _ in range(RUNS):
        for name, extra in SETUPS.items():
            runs[name].append(run(extra, out))
    print(f"exp7_braking_oval, 1 kHz, best of {RUNS} interleaved runs each (one core; "
          f"median in brackets)")
    print("| recorded | stepping ms | stepping x real time | whole command ms | whole x real time |")
    print("|---|---|---|---|---|")
    for name, rs in runs.items():
        simulated = rs[0][0]
        stepping = [r[1] for r in rs]
        whole = [r[2] for r in rs]
        s_best, s_med = min(stepping), statistics.median(stepping)
        w_best, w_med = min(whole), statistics.median(whole)
        print(f"| {name} | {s_best * 1e3:.1f} ({s_med * 1e3:.1f}) | {simulated / s_best:.0f} "
              f"({simulated / s_med:.0f}) | {w_best * 1e3:.1f} ({w_med * 1e3:.1f}) | "
              f"{simulated / w_best:.0f} ({simulated / w_med:.0f}) |")


if __name__ == "__main__":
    main()
