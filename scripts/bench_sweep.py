"""Benchmark: `cosim sweep` on a 1000-case quarter-car study (exp3_quarter_car.ssp, the
suspension damping car.cs over 1000 values, 10 s at 1 ms each), on 1 and 2 workers, against
a shell loop of `cosim run --set` and a Python loop of fmpy's simulate_fmu (the QuarterCar
FMU with the same road pulse as an input table), side by side in one run. The loops are
timed on a sample of the cases and given per case (they would take minutes for all 1000).
A second study of 1000 short cases (one 1 ms step each) shows the per-case overhead.

usage: python scripts/bench_sweep.py   (after scripts/build.sh; part of scripts/bench.sh)
       python scripts/bench_sweep.py --scaling [--against OTHER_COSIM] [--repeat N] [--instructions]
  --scaling: only the 1 -> 2 worker scaling of the 10 s study, wall time and CPU time per case
  (the CPU time a case costs does not depend on how busy the machine is, the wall time does);
  --against: the same, interleaved, for another cosim binary (e.g. a build of main);
  --instructions: the instructions per case on 1 and on 2 workers, counted by valgrind's
  callgrind on a 20-case study (for machines whose perf has no instruction counter).
"""

import argparse
import re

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


def sweep(tmp, stop, jobs, cosim=COSIM, cases=CASES, cpu=False):
    """The wall time of the study (and, with `cpu`, the CPU time, user + system, it took)."""
    spec = tmp / f"bench-{stop}-{cases}.toml"
    spec.write_text(SPEC.format(stop=stop, n=cases))
    out = tmp / f"out-{stop}-{jobs}"
    shutil.rmtree(out, ignore_errors=True)
    before = os.times()
    t0 = time.perf_counter()
    subprocess.run([cosim, "sweep", SSP, "--spec", spec, "--output-dir", out, "--jobs", str(jobs), "--quiet"],
                   check=True, capture_output=True)
    wall = time.perf_counter() - t0
    after = os.times()
    used = (after.children_user - before.children_user) + (after.children_system - before.children_system)
    return (wall, used) if cpu else wall


def instructions(tmp, jobs, cosim=COSIM, cases=20):
    """Instructions per case counted by callgrind (a 20-case study of 10 s cases)."""
    spec = tmp / f"bench-ir-{cases}.toml"
    spec.write_text(SPEC.format(stop=10.0, n=cases))
    out = tmp / f"out-ir-{jobs}"
    shutil.rmtree(out, ignore_errors=True)
    cg = tmp / f"callgrind-{jobs}.out"
    p = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={cg}", cosim, "sweep", SSP,
                        "--spec", spec, "--output-dir", out, "--jobs", str(jobs), "--quiet"],
                       check=True, capture_output=True, text=True)
    m = re.search(r"Collected : (\d+)", p.stderr)
    return int(m.group(1)) / cases


def scaling(args):
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="cosim-bench-sweep-"))
    binaries = [("this build", COSIM)] + ([("against", pathlib.Path(args.against))] if args.against else [])
    try:
        print(f"{CASES} quarter-car cases of 10 s at 1 ms, {os.cpu_count()} cores, load average "
              f"{os.getloadavg()[0]:.1f}; runs interleaved, {args.repeat} of each")
        got = {(b, j): [] for b, _ in binaries for j in (1, 2)}
        for _ in range(args.repeat):
            for b, path in binaries:
                for j in (1, 2):
                    got[(b, j)].append(sweep(tmp, 10.0, j, cosim=path, cpu=True))
        print("| binary | workers | wall ms/case (best, median) | CPU ms/case (median) | speed-up 1 -> 2 (best walls) |")
        print("|---|---|---|---|---|")
        for b, _ in binaries:
            best1 = min(w for w, _ in got[(b, 1)])
            for j in (1, 2):
                walls = sorted(w for w, _ in got[(b, j)])
                cpus = sorted(c for _, c in got[(b, j)])
                up = f"{best1 / walls[0]:.2f}x" if j == 2 else ""
                print(f"| {b} | {j} | {walls[0] / CASES * 1e3:.2f}, {walls[len(walls) // 2] / CASES * 1e3:.2f} "
                      f"| {cpus[len(cpus) // 2] / CASES * 1e3:.2f} | {up} |")
        print(f"load average after: {os.getloadavg()[0]:.1f}")
        if args.instructions:
            print("instructions per case (callgrind, 20 cases of 10 s):")
            for b, path in binaries:
                one, two = instructions(tmp, 1, cosim=path), instructions(tmp, 2, cosim=path)
                print(f"  {b}: 1 worker {one / 1e6:.2f} M, 2 workers {two / 1e6:.2f} M ({two / one:.4f})")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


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
    ap = argparse.ArgumentParser()
    ap.add_argument("--scaling", action="store_true")
    ap.add_argument("--against")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--instructions", action="store_true")
    a = ap.parse_args()
    scaling(a) if a.scaling else main()
