"""Cross-tool check with rust-fmi: every lab FMU run by `fmi-sim` (rust-fmi's simulator,
installed from crates.io into .tools/ by scripts/fmi-sim-env.sh) equals `cosim simulate`
within 1e-9, as Co-Simulation; the Model Exchange FMUs also as Model Exchange.

fmi-sim integrates Model Exchange with explicit Euler at its output interval (its only
fmi2 ME solver), so its ME results are checked against the explicit-Euler recursion of the
same physics written out here (Newton's equations, independent of the FMUs' code) within
1e-9; with a 100x smaller step they approach the closed form (first order)."""

from __future__ import annotations

import csv
import os
import pathlib
import subprocess

import numpy as np
import pytest

import reference_models as ref
from conftest import ROOT, all_fmus, fmu_path
from cosim_helpers import check_ok, run_cosim

TOL = 1e-9
TIMEOUT = 300


@pytest.fixture(scope="session")
def fmi_sim() -> str:
    """$FMI_SIM, else the binary scripts/fmi-sim-env.sh installs (once) into .tools/."""
    path = os.environ.get("FMI_SIM")
    if not path:
        proc = subprocess.run(["bash", str(ROOT / "scripts" / "fmi-sim-env.sh")], capture_output=True,
                              text=True, timeout=3600)
        assert proc.returncode == 0, f"installing fmi-sim failed:\n{proc.stderr[-4000:]}"
        path = proc.stdout.strip().splitlines()[-1]
    assert pathlib.Path(path).is_file(), f"fmi-sim not found at {path}"
    return path


def read_csv(path) -> dict[str, np.ndarray]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = [h.strip().strip('"') for h in rows[0]]
    data = {}
    for j, name in enumerate(header):
        try:
            data[name] = np.array([float(r[j]) for r in rows[1:]])
        except ValueError:
            pass  # strings, enumerations shown as names
    return data


def run_fmi_sim(fmi_sim, fmu, interface, stop, h, out, start=None):
    # -f: stop time; --step: the communication step (CS) or Euler step (ME); -n 0: a row
    # at every step
    args = [fmi_sim, "-q", "--model", str(fmu), "--output-file", str(out), interface,
            "-f", repr(stop), "--step", repr(h), "--output-interval", repr(h), "-n", "0"]
    for k, v in (start or {}).items():
        args += ["--init-values", f"{k}={v!r}"]
    proc = subprocess.run(args, capture_output=True, text=True, timeout=TIMEOUT)
    assert proc.returncode == 0, f"{' '.join(args)}\n{proc.stdout[-2000:]}\n{proc.stderr[-4000:]}"
    return read_csv(out)


def run_cosim_simulate(fmu, stop, h, out, start=None):
    args = ["simulate", str(fmu), "--stop-time", repr(stop), "--step-size", repr(h), "--output-file", str(out)]
    for k, v in (start or {}).items():
        args += ["--start-value", f"{k}={v!r}"]
    check_ok(run_cosim(args))
    return read_csv(out)


def compare(a, b, label, scale_floor=1.0):
    """Every column both results have, within TOL (relative to the column's scale, at least 1)."""
    common = [k for k in a if k in b and k != "time"]
    assert common, f"{label}: no common columns ({sorted(a)} vs {sorted(b)})"
    n = min(len(a["time"]), len(b["time"]))
    assert abs(len(a["time"]) - len(b["time"])) <= 1, f"{label}: {len(a['time'])} vs {len(b['time'])} rows"
    assert np.allclose(a["time"][:n], b["time"][:n], rtol=0, atol=1e-9)
    worst = 0.0
    errors = []
    for k in common:
        scale = max(scale_floor, float(np.max(np.abs(b[k][:n]))))
        e = float(np.max(np.abs(a[k][:n] - b[k][:n]))) / scale
        worst = max(worst, e)
        if not e <= TOL:
            errors.append(f"{k}: max |diff| / scale = {e:.3e}")
    print(f"\n[{label}] {len(common)} columns, {n} rows, worst relative difference {worst:.2e}")
    assert not errors, f"{label}:\n" + "\n".join(errors)
    return worst


# The Vehicle's communication step is 2^-10 s, a binary fraction. fmi-sim calls
# fmi2DoStep(n h, h), while cosim (as fmpy) calls fmi2DoStep(t_n, t_(n+1) - t_n) with
# t_n = n h: at h = 1e-3 the two differ in the last bit for most n (n h + h != (n + 1) h),
# so the FMU's own adaptive integrator (rtol 1e-6, atol 1e-6) ends its communication steps an
# ulp apart, its step-size decisions then part, and the results differ at its tolerance:
# accelerating from rest, 1.5e-5 rad/s of front wheel speed, which the tyres' slip
# stiffness at 2 m/s turns into 0.15 N of a 70 N force (2e-3 relative; measured by driving
# the FMU both ways with fmpy's FMU2Slave, fmi-sim's way equal to the fmi-sim binary to the
# last bit). Either convention is FMI; with h = 2^-10 both give the same points and step
# sizes, and the results are the same to the last bit.
VEHICLE_H = 2.0 ** -10

# The experiment of each FMU: its default step, at most 2 s (Vehicle and Driver: 3 s of the
# default maneuver), and start values that make it move.
CASES = {
    "MassSpringDamper": (2.0, 1e-3, {"x_base": 0.05}),
    "QuarterCar": (2.0, 1e-3, {"zr": 0.05}),
    "ActiveSuspension": (2.0, 1e-3, {"zr": 0.01, "Fc": 2.0}),
    "Derivative": (0.5, 1e-3, {"u": 0.7, "initType": 3}),
    # coasting while steering (accelerating from rest: the test after the next)
    "Vehicle": (2.0, VEHICLE_H, {"v0": 20.0, "steer": 0.03}),
    "Gain": (2.0, 1e-3, {"u": 1.5}),
    "Add": (2.0, 1e-3, {"u1": 1.5, "u2": -0.25}),
    "SuspensionController": (2.0, 1e-3, {"x1": 0.01, "x2": -0.1}),
    "Tyre": (2.0, 1e-3, {"kappa": 0.05, "alpha": 0.02, "Fz": 4000.0}),
}


def fmu_names():
    return [p.stem for p in all_fmus()]


@pytest.mark.parametrize("name", fmu_names())
def test_fmi_sim_co_simulation_equals_cosim(fmi_sim, name, tmp_path):
    stop, h, start = CASES.get(name, (2.0, 1e-3, {}))
    fmu = fmu_path(name)
    a = run_fmi_sim(fmi_sim, fmu, "co-simulation", stop, h, tmp_path / "fmi_sim.csv", start)
    b = run_cosim_simulate(fmu, stop, h, tmp_path / "cosim.csv", start)
    compare(a, b, f"{name} CS fmi-sim vs cosim")
    # the comparison is of something: some output is not zero throughout
    assert any(np.any(b[k] != 0.0) for k in a if k in b and k != "time"), f"{name}: every output is 0"


def test_fmi_sim_vehicle_accelerating_from_rest_equals_cosim(fmi_sim, tmp_path):
    """The Vehicle from rest at throttle 0.4 (static friction, tyre slip at low speed): fmi-sim
    and cosim on the binary step (VEHICLE_H) within 1e-9."""
    stop, h, start = 2.0, VEHICLE_H, {"throttle": 0.4}
    fmu = fmu_path("Vehicle")
    a = run_fmi_sim(fmi_sim, fmu, "co-simulation", stop, h, tmp_path / "fmi_sim.csv", start)
    b = run_cosim_simulate(fmu, stop, h, tmp_path / "cosim.csv", start)
    compare(a, b, "Vehicle accelerating CS fmi-sim vs cosim")
    # it does accelerate from rest
    assert b["Car.v"][0] == 0.0 and b["Car.v"][-1] > 3.0, b["Car.v"][[0, -1]]


def euler(f, x0, h, n):
    xs = np.empty((n + 1, len(x0)))
    xs[0] = x0
    for i in range(n):
        xs[i + 1] = xs[i] + h * f(xs[i])
    return xs


def msd_euler(h, n, x_base):
    m, k, c = ref.MSD_LAB["m"], ref.MSD_LAB["k"], ref.MSD_LAB["c"]
    xs = euler(lambda y: np.array([y[1], (-k * (y[0] - x_base) - c * y[1]) / m]), [0.0, 0.0], h, n)
    return {"x": xs[:, 0], "v": xs[:, 1], "a": (-k * (xs[:, 0] - x_base) - c * xs[:, 1]) / m}


def qc_euler(h, n, zr):
    A, B = ref.qc_matrices(**ref.QC_LAB)
    u = np.array([zr, 0.0])
    xs = euler(lambda y: A @ y + B @ u, [0.0] * 4, h, n)
    return {k: v for k, v in ref.qc_outputs(xs, np.tile(u, (n + 1, 1)), **ref.QC_LAB).items()
            if k in ("zs", "zu", "vs", "vu", "acc_s", "acc_u", "susp_travel", "tyre_defl")}


def ase_euler(h, n, zr, fc, Ms=2.45, Mus=1.0, Ks=900.0, Kus=2500.0, Bs=7.5, Bus=5.0):
    # absolute states [zs, zs', zus, zus'], Newton on each mass; starts at rest on the road zr
    def f(y):
        f_susp = Ks * (y[0] - y[2]) + Bs * (y[1] - y[3])
        f_tyre = Kus * (y[2] - zr) + Bus * y[3]
        return np.array([y[1], (-f_susp + fc) / Ms, y[3], (f_susp - f_tyre - fc) / Mus])
    ys = euler(f, [zr, 0.0, zr, 0.0], h, n)
    return {"zs": ys[:, 0], "x2": ys[:, 1], "zus": ys[:, 2], "x4": ys[:, 3],
            "x1": ys[:, 0] - ys[:, 2], "x3": ys[:, 2] - zr}


def derivative_euler(h, n, u, k=1.0, T=0.01):
    xs = euler(lambda y: np.array([(u - y[0]) / T]), [0.0], h, n)
    return {"y": k * (u - xs[:, 0]) / T}


EULER = {
    "MassSpringDamper": lambda h, n: msd_euler(h, n, 0.05),
    "QuarterCar": lambda h, n: qc_euler(h, n, 0.05),
    "ActiveSuspension": lambda h, n: ase_euler(h, n, 0.01, 2.0),
    # T = 0.01 s: Euler is stable for h < 2 T
    "Derivative": lambda h, n: derivative_euler(h, n, 0.7),
}


@pytest.mark.parametrize("name", list(EULER))
def test_fmi_sim_model_exchange_is_the_euler_solution_of_the_physics(fmi_sim, name, tmp_path):
    stop, h, start = CASES[name]
    n = int(round(stop / h))
    a = run_fmi_sim(fmi_sim, fmu_path(name), "model-exchange", stop, h, tmp_path / "me.csv", start)
    want = EULER[name](h, n)
    want["time"] = np.arange(n + 1) * h
    compare(a, want, f"{name} ME fmi-sim (Euler) vs Euler of the equations")


@pytest.mark.parametrize("name", list(EULER))
def test_fmi_sim_model_exchange_equals_cosim_with_the_same_method(fmi_sim, name, tmp_path):
    """fmi-sim's Model Exchange (explicit Euler at the step) against `cosim simulate
    --interface me --solver euler` at the same step: two importers, one method, within 1e-9;
    and cosim's Euler is the Euler recursion of the equations too."""
    stop, h, start = CASES[name]
    n = int(round(stop / h))
    a = run_fmi_sim(fmi_sim, fmu_path(name), "model-exchange", stop, h, tmp_path / "me.csv", start)
    args = ["simulate", str(fmu_path(name)), "--interface", "me", "--solver", "euler",
            "--stop-time", repr(stop), "--step-size", repr(h), "--output-file", str(tmp_path / "cosim.csv")]
    for k, v in start.items():
        args += ["--start-value", f"{k}={v!r}"]
    check_ok(run_cosim(args))
    b = read_csv(tmp_path / "cosim.csv")
    compare(a, b, f"{name} ME fmi-sim vs cosim (both Euler)")
    want = EULER[name](h, n)
    want["time"] = np.arange(n + 1) * h
    compare(b, want, f"{name} ME cosim (Euler) vs Euler of the equations")
