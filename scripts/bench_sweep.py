"""Benchmark: `cosim sweep` on a 1000-case quarter-car study (exp3_quarter_car.ssp, the
suspension damping car.cs over 1000 values, 10 s at 1 ms each), on 1 and 2 workers, against
a shell loop of `cosim run --set` and a Python loop of fmpy's simulate_fmu (the QuarterCar
FMU with the same road pulse as an input table), side by side in one run. The loops are
timed on a sample of the cases and given per case (they would take minutes for all 1000).
A second study of 1000 short cases (one 1 ms step each) shows the per-case overhead.

usage: python scripts/bench_sweep.py   (after scripts/build.sh; part of scripts/bench.sh)
"""

import os
import pathlib
import shutil
import subprocess
import tempfile
import time

import numpy as np
from fmpy import simulate_fmu

ROOT = pathlib.Path(__file__).resolve().parent.parent
COSIM = ROOT / "target" / "release" / "cosim"
SSP = ROOT / "systems" / "exp3_quarter_car.ssp"
FMU = ROOT / "target" / "fmus" / "QuarterCar.fmu"
CASES = 1000
SHELL_SAMPLE = 100
FMPY_SAMPLE = 20

SPEC = """
name = "bench"
[run]
stop_time = {stop}
step_size = 0.001
[grid]
"car.cs" = "500:5000:{n}"
[metrics]
rms_acc_s = {{ of = "car.acc_s", stat = "rms" }}
peak_zs = {{ of = "car.zs", stat = "max" }}
"""


def sweep(tmp, stop, jobs):
    spec = tmp / f"bench-{stop}.toml"
    spec.write_text(SPEC.format(stop=stop, n=CASES))
    out = tmp / f"out-{stop}-{jobs}"
    shutil.rmtree(out, ignore_errors=True)
    t0 = time.perf_counter()
    subprocess.run([COSIM, "sweep", SSP, "--spec", spec, "--output-dir", out, "--jobs", str(jobs), "--quiet"],
                   check=True, capture_output=True)
    return time.perf_counter() - t0


def shell_loop(tmp, stop, n):
    values = np.linspace(500, 5000, CASES)[:n]
    script = "\n".join(
        f'"{COSIM}" run "{SSP}" --stop-time {stop} --step-size 0.001 --set car.cs={float(v)!r} '
        f'--record car.acc_s --record car.zs --output "{tmp}/loop.csv" --quiet > /dev/null'
        for v in values
    )
    t0 = time.perf_counter()
    subprocess.run(["bash", "-e", "-c", script], check=True)
    return (time.perf_counter() - t0) / n


def fmpy_loop(stop, n):
    road = np.array([(0.0, 0.0, 0.0), (0.5, 0.0, 0.0), (0.5, 0.05, 0.0), (1.0, 0.05, 0.0),
                     (1.0, 0.0, 0.0), (stop, 0.0, 0.0)],
                    dtype=[("time", float), ("zr", float), ("zr_dot", float)])
    values = np.linspace(500, 5000, CASES)[:n]
    t0 = time.perf_counter()
    for v in values:
        r = simulate_fmu(str(FMU), stop_time=stop, step_size=1e-3, output_interval=1e-3, input=road,
                         start_values={"cs": float(v)}, output=["acc_s", "zs"])
        np.sqrt(np.mean(r["acc_s"] ** 2)), r["zs"].max()
    return (time.perf_counter() - t0) / n


def main():
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="cosim-bench-sweep-"))
    try:
        print(f"`cosim sweep`, {CASES} quarter-car cases of 10 s at 1 ms (10 000 steps each), "
              f"{os.cpu_count()} cores")
        one = sweep(tmp, 10.0, 1)
        two = sweep(tmp, 10.0, 2)
        shell = shell_loop(tmp, 10.0, SHELL_SAMPLE)
        fm = fmpy_loop(10.0, FMPY_SAMPLE)
        rows = [
            ("cosim sweep --jobs 1", one / CASES, CASES),
            ("cosim sweep --jobs 2", two / CASES, CASES),
            (f"shell loop of cosim run --set ({SHELL_SAMPLE} cases)", shell, SHELL_SAMPLE),
            (f"fmpy simulate_fmu loop ({FMPY_SAMPLE} cases)", fm, FMPY_SAMPLE),
        ]
        print("| how | ms/case | cases/s | x sweep --jobs 2 |")
        print("|---|---|---|---|")
        for name, per, _ in rows:
            print(f"| {name} | {per * 1e3:.2f} | {1 / per:.0f} | {per / (two / CASES):.1f} |")
        print(f"speed-up 1 -> 2 workers: {one / two:.2f}x")
        print()
        print(f"short cases: {CASES} cases of one 1 ms step")
        one_s = sweep(tmp, 0.001, 1)
        two_s = sweep(tmp, 0.001, 2)
        shell_s = shell_loop(tmp, 0.001, SHELL_SAMPLE)
        print("| how | ms/case | cases/s | x sweep --jobs 2 |")
        print("|---|---|---|---|")
        for name, per in [("cosim sweep --jobs 1", one_s / CASES), ("cosim sweep --jobs 2", two_s / CASES),
                          (f"shell loop of cosim run --set ({SHELL_SAMPLE} cases)", shell_s)]:
            print(f"| {name} | {per * 1e3:.3f} | {1 / per:.0f} | {per / (two_s / CASES):.1f} |")
        print(f"per-case overhead on one worker (the whole sweep command / cases, one step "
              f"each): {one_s / CASES * 1e3:.3f} ms")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
