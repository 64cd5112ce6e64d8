"""Benchmark of the Python package vdcosim against fmpy, side by side in one run (best of
REPEAT where it says so):

1. the lab quarter-car system, 10 s at 1e-4 s (100 000 steps): vdcosim.run on the .ssp,
   vdcosim.simulate on the QuarterCar FMU with the road as an input array, fmpy's
   simulate_fmu on the same FMU and input, fmpy's simulate_ssp on the same .ssp;
2. a 1,000-case damping loop (QuarterCar, 1 s at 1e-3 s, the same road input, c_s from
   500 to 5000 N s/m): one vdcosim.System with reset()/set()/run() per case against a
   loop of fmpy.simulate_fmu; with the per-run overhead of the System loop beyond the
   stepping itself (wall time per run minus the stepping time the run reports);
3. memory over 10,000 load/run/free cycles of one FMU (resident set size before/after).

usage: python scripts/bench_python.py [--quick]   (after scripts/build.sh; via scripts/bench.sh)
"""

import os
import pathlib
import sys
import time
import types

import numpy as np
from fmpy import simulate_fmu
from fmpy.ssp.simulation import simulate_ssp

import vdcosim

ROOT = pathlib.Path(__file__).resolve().parent.parent
SSP = ROOT / "systems" / "exp3_quarter_car.ssp"
FMU = ROOT / "target" / "fmus" / "QuarterCar.fmu"
QUICK = "--quick" in sys.argv
STOP, STEP = 10.0, 1e-4
REPEAT = 3
CASES = 100 if QUICK else 1000
CYCLES = 1000 if QUICK else 10_000


def best(f, repeat=REPEAT):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


def road(stop):
    return np.array([(0.0, 0.0, 0.0), (0.5, 0.0, 0.0), (0.5, 0.05, 0.0), (1.0, 0.05, 0.0),
                     (1.0, 0.0, 0.0), (stop, 0.0, 0.0)],
                    dtype=[("time", float), ("zr", float), ("zr_dot", float)])


def table(title, results, base_name, unit_count, unit):
    base = results[base_name]
    print(title)
    print(f"{'case':<52} {'time s':>9} {unit:>10} {'x vdcosim':>10}")
    for name, secs in results.items():
        print(f"{name:<52} {secs:>9.3f} {secs / unit_count * 1e6:>10.2f} {secs / base:>10.1f}")
    print()


def rss_mb():
    return int(pathlib.Path("/proc/self/statm").read_text().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 1e6


def main():
    steps = int(round(STOP / STEP))
    params = types.SimpleNamespace(parameters=[types.SimpleNamespace(name=f"road.{n}", value=v) for n, v in
                                               [("amplitude", 0.05), ("width", 50.0), ("period", 1.0),
                                                ("nperiod", 1), ("startTime", 0.5)]])
    one = {
        "vdcosim.run (exp3 .ssp)": best(lambda: vdcosim.run(str(SSP), stop_time=STOP, step_size=STEP)),
        "vdcosim.simulate (QuarterCar, input array)": best(
            lambda: vdcosim.simulate(str(FMU), stop_time=STOP, step_size=STEP, input=road(STOP))),
        "fmpy simulate_fmu (QuarterCar, input array)": best(
            lambda: simulate_fmu(str(FMU), stop_time=STOP, output_interval=STEP, input=road(STOP))),
        "fmpy simulate_ssp (same .ssp)": best(
            lambda: simulate_ssp(str(SSP), stop_time=STOP, step_size=STEP, parameter_set=params)),
    }
    table(f"1. quarter car, {STOP:g} s at {STEP:g} s = {steps} steps, best of {REPEAT}, every output every step",
          one, "vdcosim.run (exp3 .ssp)", steps, "us/step")

    damping = np.linspace(500.0, 5000.0, CASES)
    signals = road(1.0)
    overhead = []

    def vd_loop():
        s = vdcosim.System(str(FMU))
        overhead.clear()
        for c in damping:
            s.reset()
            s.set("cs", c)
            t0 = time.perf_counter()
            r = s.run(stop_time=1.0, step_size=1e-3, input=signals)
            overhead.append(time.perf_counter() - t0 - r.stepping_seconds)

    def fmpy_loop():
        for c in damping:
            simulate_fmu(str(FMU), stop_time=1.0, output_interval=1e-3, start_values={"cs": c}, input=signals)

    loop = {
        f"vdcosim.System reset/set/run x {CASES} (one load)": best(vd_loop, 1),
        f"fmpy simulate_fmu x {CASES}": best(fmpy_loop, 1),
    }
    table(f"2. damping loop: {CASES} cases of 1 s at 1e-3 s (QuarterCar + road input)", loop,
          f"vdcosim.System reset/set/run x {CASES} (one load)", CASES, "us/case")
    print(f"   System loop: per-run overhead beyond the stepping {np.median(overhead) * 1e3:.3f} ms median, "
          f"{np.max(overhead) * 1e3:.3f} ms max\n")

    msd = str(ROOT / "target" / "fmus" / "MassSpringDamper.fmu")
    for _ in range(100):
        vdcosim.System(msd).run(stop_time=0.01)
    before = rss_mb()
    t0 = time.perf_counter()
    for _ in range(CYCLES):
        vdcosim.System(msd).run(stop_time=0.01)
    secs = time.perf_counter() - t0
    print(f"3. memory: {CYCLES} load/run/free cycles of MassSpringDamper.fmu in {secs:.1f} s: "
          f"resident {before:.1f} MB -> {rss_mb():.1f} MB")


if __name__ == "__main__":
    sys.exit(main())
