"""Model Exchange benchmark (issue 13), side by side in one run: the QuarterCar under a road
step of 5 cm held from t = 0, 10 s with rows every 1 ms,

1. as Model Exchange integrated by `cosim` (its BDF, and its RK45), rtol 1e-8;
2. as Model Exchange integrated by fmpy with CVODE, rtol 1e-8;
3. as Co-Simulation in `cosim` (the FMU's own Dormand-Prince, rtol 1e-8).

Prints the wall time (best of REPEAT), the derivative evaluations (cosim: its own count,
COSIM_LOG=debug; fmpy: fmi2GetDerivatives calls counted by wrapping fmpy's FMU2Model) and the
largest error of the sprung-mass position zs against the closed form (the exact response of
the linear model to a held input).

usage: python scripts/bench_me.py   (after scripts/build.sh; run by scripts/bench.sh)
"""

import os
import pathlib
import re
import subprocess
import sys
import tempfile
import time

import numpy as np
from fmpy import simulate_fmu
from fmpy.fmi2 import FMU2Model

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))
import reference_models as ref  # noqa: E402

FMU = ROOT / "target" / "fmus" / "QuarterCar.fmu"
COSIM = ROOT / "target" / "release" / "cosim"
STOP, DT, ZR, RTOL, REPEAT = 10.0, 1e-3, 0.05, 1e-8, 3


def closed_form(t):
    return ref.qc_constant_input(t, [ZR, 0.0], **ref.QC_LAB)["zs"]


def read(csv):
    data = np.genfromtxt(csv, delimiter=",", names=True)
    return data["time"], data["zs"]


def run_cosim(tmp, *extra):
    out = pathlib.Path(tmp) / "out.csv"
    cmd = [COSIM, "simulate", FMU, "-q", "--stop-time", STOP, "--step-size", DT, "--tolerance", RTOL,
           "--start-value", f"zr={ZR}", "--record", "zs", "--output-file", out, *extra]
    best, evals = float("inf"), None
    for _ in range(REPEAT):
        t0 = time.perf_counter()
        p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True,
                           env={**os.environ, "COSIM_LOG": "debug"})
        best = min(best, time.perf_counter() - t0)
        if p.returncode != 0:
            sys.exit(f"cosim failed: {p.stderr.strip()}")
        m = re.search(r"(\d+) derivative evaluations", p.stderr)
        evals = int(m.group(1)) if m else None
    t, zs = read(out)
    return best, evals, float(np.max(np.abs(zs - closed_form(t))))


def run_fmpy():
    calls = {"n": 0}
    original = FMU2Model.getDerivatives

    def counted(self, *a, **k):
        calls["n"] += 1
        return original(self, *a, **k)

    FMU2Model.getDerivatives = counted
    try:
        best = float("inf")
        for _ in range(REPEAT):
            calls["n"] = 0
            t0 = time.perf_counter()
            res = simulate_fmu(str(FMU), fmi_type="ModelExchange", solver="CVode", relative_tolerance=RTOL,
                               stop_time=STOP, output_interval=DT, start_values={"zr": ZR}, output=["zs"])
            best = min(best, time.perf_counter() - t0)
    finally:
        FMU2Model.getDerivatives = original
    return best, calls["n"], float(np.max(np.abs(res["zs"] - closed_form(res["time"]))))


def main():
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        rows.append(("cosim ME, BDF (diffsol)",) + run_cosim(tmp, "--interface", "me", "--solver", "bdf"))
        rows.append(("cosim ME, RK45 (diffsol)",) + run_cosim(tmp, "--interface", "me", "--solver", "rk45"))
        rows.append(("fmpy ME, CVODE",) + run_fmpy())
        rows.append(("cosim CS (the FMU's Dormand-Prince)",) + run_cosim(tmp))
    base = rows[2][1]
    print(f"QuarterCar, road step {ZR} m, {STOP:g} s, rows every {DT:g} s, rtol {RTOL:g}, best of {REPEAT}")
    print(f"{'':38} {'wall s':>8} {'vs fmpy':>8} {'derivative evals':>17} {'max |zs err| m':>15}")
    for name, wall, evals, err in rows:
        ev = "-" if evals is None else str(evals)
        print(f"{name:38} {wall:8.3f} {wall / base:8.2f} {ev:>17} {err:15.2e}")


if __name__ == "__main__":
    main()
