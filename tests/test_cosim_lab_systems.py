"""The lab systems (systems/*.ssp, built by scripts/build.sh) run by `cosim run`, against
fmpy's own SSP simulation and against closed-form / exact solutions."""

from __future__ import annotations

import types

import numpy as np
import pytest
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssd

import reference_models as ref
from cosim_helpers import assert_close, check_ok, lab_system, Result, run_cosim, run_lab

M, K = 450.0, 26519.0
DAMPING = {"under": 1000.0, "critical": 2.0 * np.sqrt(K * M), "over": 15000.0}
PULSE = dict(height=0.05, t_on=0.5, t_off=1.0)


def fmpy_parameter_set(ssp: str):
    """The SSD's parameter bindings, read by fmpy's SSD reader, in the form simulate_ssp takes
    (it does not apply bindings itself)."""
    ssd = read_ssd(ssp)
    params = []
    for comp in ssd.system.elements:
        for binding in comp.parameterBindings:
            for pset in binding.parameterValues:
                for p in pset.parameters:
                    params.append(types.SimpleNamespace(name=f"{comp.name}.{p.name}", value=p.value))
    return types.SimpleNamespace(parameters=params)


@pytest.mark.parametrize("name,stop", [("exp2_vibration", 2.0), ("exp3_quarter_car", 2.0)])
def test_jacobi_matches_fmpy_simulate_ssp(cosim, tmp_path, name, stop):
    """fmpy's simulate_ssp is a Jacobi master whose row at `time` holds the values after the
    step from `time`; the sources start at 0 (the pulses begin at 0.5 s), so both masters are
    defined identically here."""
    h = 1e-3
    ssp = lab_system(name)
    theirs = simulate_ssp(ssp, stop_time=stop, step_size=h, parameter_set=fmpy_parameter_set(ssp))
    ours = run_lab(ssp, tmp_path, "--algorithm", "jacobi", "--stop-time", stop, "--step-size", h)
    n = min(len(theirs), len(ours) - 1)
    assert n >= int(stop / h) - 1
    compared = 0
    for column in theirs.dtype.names[1:]:
        if column not in ours.columns:
            continue  # fmpy also lists inputs; cosim records outputs
        assert_close(ours[column][1 : n + 1], theirs[column][:n], 1e-9, column, ours.time[1 : n + 1])
        compared += 1
    assert compared >= 3


def base_pulse_response(t, c, delay):
    """Closed form: base steps of +height at t_on - delay and -height at t_off - delay."""
    up = ref.msd_step(t - (PULSE["t_on"] - delay), PULSE["height"], M, K, c)
    down = ref.msd_step(t - (PULSE["t_off"] - delay), PULSE["height"], M, K, c)
    return tuple(a - b for a, b in zip(up, down))


@pytest.mark.parametrize("algorithm,delay", [("jacobi", 0.0), ("gauss-seidel", 1.0)])
def test_exp2_three_damping_regimes_against_closed_form(cosim, tmp_path, algorithm, delay):
    """Jacobi holds the pulse sampled at the step's start (ZOH); Gauss-Seidel steps the source
    first and hands its end-of-step value on, so the base moves one step earlier."""
    h = 1e-3
    res = run_lab(lab_system("exp2_vibration"), tmp_path, "--algorithm", algorithm, "--step-size", h)
    t = res.time
    assert t[-1] == pytest.approx(5.0)
    for name, c in DAMPING.items():
        x, v, a = base_pulse_response(t, c, delay * h)
        assert_close(res[f"{name}.x"], x, 1e-6, f"{name}.x", t)
        assert_close(res[f"{name}.v"], v, 1e-6, f"{name}.v", t)
    # the three regimes really differ: overshoot only when under-damped
    assert res["under.x"].max() > 0.05 > res["critical.x"].max() > res["over.x"].max()


def test_exp3_quarter_car_against_exact_discretization(cosim, tmp_path):
    """Jacobi: the road pulse held per step; the exact ZOH solution of the linear model."""
    h = 1e-3
    res = run_lab(lab_system("exp3_quarter_car"), tmp_path, "--algorithm", "jacobi", "--step-size", h)
    t = res.time
    n = len(t) - 1
    zr = np.where((t[:n] >= 0.5 - 1e-9) & (t[:n] < 1.0 - 1e-9), 0.05, 0.0)
    u = np.column_stack([zr, np.zeros(n)])
    exact = ref.qc_piecewise_constant(h, u, **ref.QC_LAB)
    for out in ["zs", "zu", "vs", "vu", "acc_s", "susp_travel"]:
        assert_close(res[f"car.{out}"], exact[out], 1e-6, out, t)
    assert_close(res["car.F_tyre"], exact["F_tyre"], 1e-6 * 2315.16, "F_tyre", t)


def test_main_job_writes_the_quarter_car_csv(cosim, tmp_path):
    """`cosim run systems/exp3_quarter_car.ssp` with its defaults: 0..3 s, every output."""
    proc = check_ok(run_cosim(["run", lab_system("exp3_quarter_car")], cwd=tmp_path))
    assert "exp3_quarter_car.csv" in proc.stdout
    res = Result(tmp_path / "exp3_quarter_car.csv")
    assert res.time[-1] == pytest.approx(3.0)
    assert len(res) == 3001
    assert {"road.y", "car.zs", "car.zu", "car.F_tyre"} <= set(res.columns)
