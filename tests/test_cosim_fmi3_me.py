"""FMI 3.0 Model Exchange import (issue 14): the C test FMUs of tests/me_fmus/ behind the FMI 3.0
layer tests/fmi3_fmus/me3.c (built by tests/fmi3_me_fmus.py) through fmpy's FMI 3.0 ME
simulation and `cosim simulate`, an FMI 3.0 ME component inside an SSP between FMI 2.0 CS
components, and bad input.

References, all independent of cosim: the closed forms and scipy's Radau solution of
tests/test_cosim_me.py (the same equations), and fmpy's FMI 3.0 Model Exchange run of each FMU.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.model_description import read_model_description
from fmpy.validation import validate_fmu

from cosim_helpers import (
    Comp, Conn, Result, assert_clean_error, assert_close, check_ok, describe, grid, run_cosim, ssd_xml, write_zip,
)
from fmi3_me_fmus import build_fmi3_me_fmus
from me_fmus import build_me_fmus
from test_cosim_me import assert_relative, ball, bounce_times, impacts, simulate, staircase, van_der_pol  # noqa: F401


@pytest.fixture(scope="session")
def me3(tmp_path_factory):
    return build_fmi3_me_fmus(tmp_path_factory.mktemp("fmi3_me_fmus"))


@pytest.fixture(scope="session")
def me2(tmp_path_factory):
    return build_me_fmus(tmp_path_factory.mktemp("me_fmus_for_fmi3"))


def fmpy_me(fmu, **kw):
    """fmpy's FMI 3.0 Model Exchange simulation (CVode)."""
    return simulate_fmu(str(fmu), fmi_type="ModelExchange", solver="CVode", **kw)


def test_descriptions_validate_and_declare_fmi3_model_exchange(me3):
    for name in ("BouncingBall", "Staircase", "VanDerPol", "NeverSettles", "Lag"):
        assert validate_fmu(str(me3[name])) == [], name
        md = read_model_description(str(me3[name]))
        assert md.fmiVersion == "3.0" and md.modelExchange is not None and md.coSimulation is None, name


def test_bouncing_ball_fmpy(me3):
    res = fmpy_me(me3["BouncingBall"], relative_tolerance=1e-10, stop_time=3, output_interval=0.01,
                  record_events=True)
    tk, n = bounce_times()
    got = impacts(res["time"], res["v"])
    assert len(got) == n, got
    assert_close(got, tk, 1e-6, "fmpy impact times", tk)


@pytest.mark.parametrize("solver", ["bdf", "rk45"])
def test_bouncing_ball_impacts_on_the_closed_form(me3, tmp_path, solver):
    proc, out = simulate(me3["BouncingBall"], tmp_path, "--stop-time", 3, "--step-size", 0.01, "--solver", solver,
                         "--tolerance", 1e-10, "--event-rows")
    check_ok(proc)
    res = Result(out)
    tk, n = bounce_times()
    got = impacts(res.time, res["v"])
    assert len(got) == n, f"{len(got)} impacts, expected {n}: {got}"
    assert_close(got, tk, 1e-6, "impact times", tk)
    assert res["bounces"][-1] == n
    assert res.time[-1] == pytest.approx(3.0, abs=1e-12)
    rest = res.time > tk[-1] + 1e-6
    assert np.all(res["v"][rest] == 0) and np.all(np.abs(res["h"][rest]) < 1e-12)


def test_bouncing_ball_grid_against_fmpy_and_the_closed_form(me3, tmp_path):
    proc, out = simulate(me3["BouncingBall"], tmp_path, "--stop-time", 3, "--step-size", 0.01, "--tolerance", 1e-10,
                         interface=False)  # an ME-only FMI 3.0 FMU runs as ME unasked
    check_ok(proc)
    res = Result(out)
    assert_close(res.time, grid(0, 3, 0.01), 1e-12, "time")
    h, v = ball(res.time)
    assert_close(res["h"], h, 1e-6, "h", res.time)
    assert_close(res["v"], v, 1e-6, "v", res.time)
    ref = fmpy_me(me3["BouncingBall"], relative_tolerance=1e-10, stop_time=3, output_interval=0.01,
                  record_events=False)
    assert_close(res["h"], ref["h"], 1e-6, "h vs fmpy", res.time)
    assert_close(res["v"], ref["v"], 1e-6, "v vs fmpy", res.time)
    assert np.array_equal(res["bounces"], ref["bounces"]) or np.sum(res["bounces"] != ref["bounces"]) <= 1


def test_staircase_time_events(me3, tmp_path):
    proc, out = simulate(me3["Staircase"], tmp_path, "--stop-time", 5, "--step-size", 0.1, "--event-rows")
    check_ok(proc)
    res = Result(out)
    t = res.time
    for k in range(1, 5):
        rows = np.flatnonzero(np.abs(t - k) < 1e-12)
        assert len(rows) >= 2, f"no event rows at t = {k}:\n{describe(proc)}"
        assert res["count"][rows[0]] == k - 1 and res["count"][rows[-1]] == k
    after = np.r_[np.diff(t) > 0, True]
    n, x = staircase(t[after])
    assert np.array_equal(res["count"][after], n) and np.array_equal(res["y"][after], n)
    assert_close(res["x"][after], x, 1e-6, "x", t[after])
    ref = fmpy_me(me3["Staircase"], relative_tolerance=1e-10, stop_time=5, output_interval=0.1, record_events=False)
    assert_close(res["x"][after], np.interp(t[after], ref["time"], ref["x"]), 1e-6, "x vs fmpy", t[after])


def test_van_der_pol_directional_derivatives_bdf(me3, tmp_path, van_der_pol):
    """The stiff Van der Pol (mu = 1000) through [0, 1500] s with BDF, its Jacobian from
    fmi3GetDirectionalDerivative (njac counts the calls), against scipy's Radau and, on the
    slow phase fmpy's CVode can cross, against fmpy's FMI 3.0 run."""
    proc, out = simulate(me3["VanDerPol"], tmp_path, "--stop-time", 1500, "--step-size", 10, "--solver", "bdf",
                         "--tolerance", 1e-10)
    check_ok(proc)
    res = Result(out)
    t = res.time
    ref = van_der_pol(t)
    assert_relative(res["x1"], ref[0], 1e-6, "x1", t)
    assert_close(res["x2"], ref[1], 1e-5 * np.abs(ref[1]).max(), "x2", t)
    assert 0 < res["steps"][-1] < 10_000
    assert res["njac"][-1] > 0, "fmi3GetDirectionalDerivative was never called"
    fm = fmpy_me(me3["VanDerPol"], relative_tolerance=1e-10, stop_time=800, output_interval=10, record_events=False)
    slow = t <= 800
    assert_relative(res["x1"][slow][1:], fm["x1"][1:], 1e-6, "x1 vs fmpy", t[slow][1:])


def test_never_settling_event_iteration_is_one_error(me3, tmp_path):
    proc, out = simulate(me3["NeverSettles"], tmp_path, "--stop-time", 1, "--step-size", 0.1)
    assert proc.returncode == 1, describe(proc)
    line = assert_clean_error(proc, "event iteration", "fmi3UpdateDiscreteStates")
    assert "t = 0.5" in line, line


def test_a_wrong_number_of_states_is_one_error(me3, tmp_path):
    proc, out = simulate(me3["WrongStates"], tmp_path, "--stop-time", 1, "--step-size", 0.1)
    assert proc.returncode == 1, describe(proc)
    line = assert_clean_error(proc, "continuous states")
    assert "2" in line and "3" in line, line


def test_co_simulation_asked_of_a_model_exchange_only_fmu(me3, tmp_path):
    proc = run_cosim(["simulate", me3["Lag"], "-q", "--interface", "cs", "--stop-time", 1,
                      "--output-file", tmp_path / "x.csv"])
    assert_clean_error(proc, "Co-Simulation")


def test_cosim_info_shows_the_fmi3_model_exchange_capabilities(me3):
    proc = check_ok(run_cosim(["info", me3["VanDerPol"]]))
    out = proc.stdout
    assert "model exchange modelIdentifier VanDerPol; 2 continuous states, 0 event indicators" in out, out
    assert "directional derivatives" in out and "FMI 3.0 model exchange" in out, out
    proc = check_ok(run_cosim(["info", me3["BouncingBall"]]))
    assert "2 continuous states, 1 event indicators" in proc.stdout, proc.stdout


def test_fmi3_model_exchange_component_between_fmi2_co_simulation_components(me3, me2, tmp_path):
    """FMI 2.0 CS lag (u = 1) -> FMI 3.0 ME lag -> FMI 2.0 CS lag. The middle lag as an FMI 2.0
    CS FMU steps exactly for its held input (zero-order hold); as FMI 3.0 ME it is integrated
    by cosim with the input held: the two systems differ only by the solver's error (1e-6)."""
    lag2, lag3 = me2["Lag"], me3["Lag"]
    lag3_named = tmp_path / "Lag3.fmu"
    lag3_named.write_bytes(lag3.read_bytes())
    runs = {}
    for case, middle, impl in (("fmi2", lag2, None), ("fmi3", lag3_named, "ModelExchange")):
        conn = [("u", "input", "Real"), ("y", "output", "Real")]
        comps = [Comp("first", lag2, conn), Comp("middle", middle, conn),
                 Comp("last", lag2, conn)]
        text = ssd_xml("chain", comps, [Conn("first", "y", "middle", "u"), Conn("middle", "y", "last", "u")])
        if impl:
            text = text.replace('<ssd:Component name="middle"', f'<ssd:Component name="middle" implementation="{impl}"')
        members = {"SystemStructure.ssd": text, f"resources/{lag2.name}": lag2}
        if middle is not lag2:
            members[f"resources/{middle.name}"] = middle
        ssp = write_zip(tmp_path / f"chain_{case}.ssp", members)
        out = tmp_path / f"{case}.csv"
        check_ok(run_cosim(["run", ssp, "-q", "--stop-time", 2, "--step-size", 0.01, "--tolerance", 1e-10,
                            "--set", "first.u=1", "--output", out]))
        runs[case] = Result(out)
    a, b = runs["fmi2"], runs["fmi3"]
    assert np.array_equal(a.time, b.time)
    assert np.all(a["middle.interface"] == 1)
    y1 = a["first.y"]
    # the first lag's exact step response, sampled: 1 - exp(-t/T)
    assert_close(y1, 1 - np.exp(-a.time / 0.5), 1e-12, "first.y", a.time)
    assert np.max(np.abs(a["last.y"])) > 0.1
    for col in ("middle.y", "last.y"):
        assert_close(b[col], a[col], 1e-6, col, a.time)
    assert not math.isnan(b["middle.y"][-1])
