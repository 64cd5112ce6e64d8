"""FMI 2.0 Model Exchange (issue 13): the C test FMUs of tests/me_fmus/ (built once per
session by tests/me_fmus.py) through fmpy's ME simulation with CVode and through
`cosim simulate --interface me`, and an ME component inside an SSP with CS components.

References, all independent of cosim:
- the bouncing ball's closed form: first impact t1 = sqrt(2 h0/g) at speed v1 = g t1, the k-th
  rebound leaves at e^k v1, so t_k = t1 + (2 v1/g) e (1 - e^(k-1)) / (1 - e); the ball comes to
  rest at the first impact whose rebound speed e^k v1 is below v_min;
- the staircase: count = floor(t), x = n(n-1)/2 + n(t - n) with n = floor(t);
- Van der Pol, mu = 1000: scipy's Radau at rtol 1e-10 (it agrees with rtol 1e-12 to 1e-10);
- x' = -a x: exp(-a t); x' = x^2: 1/(1 - t); the lag: its exact zero-order-hold step,
  y += (u - y)(1 - exp(-h/T)).

The fmpy-side tests check the FMUs and the closed forms; the `cosim` tests check the master.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from fmpy import extract, simulate_fmu
from fmpy.fmi2 import FMU2Model
from fmpy.model_description import read_model_description
from fmpy.ssp.ssd import read_ssd
from fmpy.validation import validate_fmu
from scipy.integrate import solve_ivp

from conftest import fmu_path
from cosim_helpers import (
    Comp, Conn, Result, assert_clean_error, assert_close, check_ok, describe, grid, repack_fmu, run_cosim, ssd_xml,
    write_zip,
)
from hostile_fmus import build_hostile_fmu
from me_fmus import MODELS, build_me_fmus

H0, G, E, V_MIN = 1.0, 9.81, 0.7, 0.1  # the BouncingBall's start values
MU = 1000.0


@pytest.fixture(scope="session")
def me(tmp_path_factory):
    return build_me_fmus(tmp_path_factory.mktemp("me_fmus"))


def cvode(fmu, **kw):
    """fmpy's Model Exchange simulation with CVode."""
    return simulate_fmu(str(fmu), fmi_type="ModelExchange", solver="CVode", **kw)


def simulate(fmu, tmp_path, *args, name="out.csv", interface=True):
    """`cosim simulate FMU -q [--interface me] ARGS --output-file tmp_path/name`."""
    out = tmp_path / name
    flag = ["--interface", "me"] if interface else []
    proc = run_cosim(["simulate", fmu, "-q", *flag, *args, "--output-file", out])
    return proc, out


# ------------------------------------------------------------------ closed forms

def bounce_times() -> tuple[np.ndarray, int]:
    """The impact times t_1..t_n, n the impact after which the ball rests."""
    v1 = math.sqrt(2 * G * H0)
    n = 1
    while E ** n * v1 >= V_MIN:
        n += 1
    k = np.arange(1, n + 1)
    return math.sqrt(2 * H0 / G) + 2 * v1 / G * E * (1 - E ** (k - 1)) / (1 - E), n


def ball(t):
    """h(t), v(t) of the closed form (at rest after the last impact)."""
    tk, n = bounce_times()
    v1 = math.sqrt(2 * G * H0)
    h, v = np.empty_like(t), np.empty_like(t)
    for i, ti in enumerate(t):
        k = int(np.searchsorted(tk, ti, side="right"))  # impacts at or before ti
        if k == 0:
            h[i], v[i] = H0 - G * ti ** 2 / 2, -G * ti
        elif k >= n:
            h[i], v[i] = 0.0, 0.0
        else:
            s, u = ti - tk[k - 1], E ** k * v1
            h[i], v[i] = u * s - G * s ** 2 / 2, u - G * s
    return h, v


def impacts(time, v):
    """Times of the event row pairs where v jumps from falling to rising (or rest)."""
    return np.array([time[i] for i in range(1, len(time)) if time[i] == time[i - 1] and v[i - 1] < 0 <= v[i]])


def staircase(t):
    n = np.floor(t + 1e-12)
    return n, n * (n - 1) / 2 + n * (t - n)


@pytest.fixture(scope="session")
def van_der_pol():
    """scipy's Radau solution on [0, 1500] s (the first relaxation jump is at t = 807 s)."""
    def f(_, x):
        return [x[1], MU * (1 - x[0] ** 2) * x[1] - x[0]]

    def jac(_, x):
        return [[0, 1], [-2 * MU * x[0] * x[1] - 1, MU * (1 - x[0] ** 2)]]
    sol = solve_ivp(f, (0, 1500), [2.0, 0.0], method="Radau", rtol=1e-10, atol=1e-12, jac=jac, dense_output=True)
    assert sol.success
    return sol.sol


def assert_relative(actual, expected, rtol, label, times):
    actual, expected = np.asarray(actual), np.asarray(expected)
    assert actual.shape == expected.shape, f"{label}: {actual.shape} vs {expected.shape}"
    rel = np.abs(actual - expected) / np.abs(expected)
    i = int(np.argmax(rel))
    assert rel[i] <= rtol, (f"{label}: relative error {rel[i]:.3e} > {rtol:g} at t={times[i]} "
                            f"({actual[i]!r} vs {expected[i]!r})")


# ------------------------------------------------------------------ the FMUs themselves (fmpy)

def test_model_descriptions_validate_and_declare_model_exchange(me):
    for name, fmu in me.items():
        assert validate_fmu(str(fmu)) == [], name
        md = read_model_description(str(fmu), validate=True)
        assert md.modelExchange is not None, name
        assert (md.coSimulation is not None) == (name == "Lag"), name
        assert md.numberOfEventIndicators == MODELS[name].event_indicators, name
    md = read_model_description(str(me["VanDerPol"]))
    assert md.modelExchange.providesDirectionalDerivative
    assert md.modelExchange.needsCompletedIntegratorStep  # so that `steps` counts the master's steps
    assert [d.variable.name for d in md.derivatives] == ["der(x1)", "der(x2)"]


def test_bouncing_ball_fmpy(me):
    res = cvode(me["BouncingBall"], relative_tolerance=1e-10, stop_time=3, output_interval=0.01, record_events=True)
    tk, n = bounce_times()
    assert n == 11  # impacts with rebound speed >= v_min, the 11th leaves the ball at rest
    got = impacts(res["time"], res["v"])
    assert len(got) == n, got
    assert_close(got, tk, 1e-6, "impact times", tk)
    assert res["bounces"][-1] == n
    # the run ends cleanly at the stop time, the ball resting on the floor
    assert res["time"][-1] == 3.0
    rest = res["time"] > tk[-1] + 1e-6
    assert np.all(res["v"][rest] == 0) and np.all(np.abs(res["h"][rest]) < 1e-300)
    regular = np.r_[True, np.diff(res["time"]) > 0] & np.r_[np.diff(res["time"]) > 0, True]
    h, v = ball(res["time"][regular])
    assert_close(res["h"][regular], h, 1e-6, "h", res["time"][regular])
    assert_close(res["v"][regular], v, 1e-6, "v", res["time"][regular])


def test_staircase_fmpy(me):
    res = cvode(me["Staircase"], relative_tolerance=1e-10, stop_time=5, output_interval=0.1, record_events=True)
    t = res["time"]
    # an event row pair at each whole second: before it the old count, after it the new one
    for k in range(1, 5):
        rows = np.flatnonzero(t == k)
        assert len(rows) >= 2, (k, t[max(rows[0] - 2, 0):rows[-1] + 2] if len(rows) else None)
        assert res["count"][rows[0]] == k - 1 and res["count"][rows[-1]] == k
    after = np.r_[np.diff(t) > 0, True]  # the last row of each time: after any event
    n, x = staircase(t[after])
    assert np.array_equal(res["count"][after], n) and np.array_equal(res["y"][after], n)
    assert_close(res["x"][after], x, 1e-8, "x", t[after])


def test_van_der_pol_fmpy_matches_radau(me, van_der_pol):
    # fmpy's CVode (at most 500 steps per output interval, not settable) cannot cross the
    # relaxation jump at 807 s at this tolerance, so the fmpy check covers the slow phase
    res = cvode(me["VanDerPol"], relative_tolerance=1e-10, stop_time=800, output_interval=10)
    t = res["time"]
    assert np.allclose(t, grid(0, 800, 10))
    ref = van_der_pol(t)
    assert_relative(res["x1"][1:], ref[0][1:], 1e-6, "x1", t[1:])
    assert res["nfev"][-1] > 0 and res["steps"][-1] == len(t) - 1  # fmpy: one call per output step


def test_van_der_pol_directional_derivatives(me, tmp_path):
    """fmi2GetDirectionalDerivative against the analytic Jacobian and central differences."""
    fmu = str(me["VanDerPol"])
    md = read_model_description(fmu)
    model = FMU2Model(guid=md.guid, unzipDirectory=extract(fmu, str(tmp_path / "vdp")), modelIdentifier="VanDerPol",
                      instanceName="vdp")
    model.instantiate()
    try:
        model.setupExperiment(startTime=0)
        model.enterInitializationMode()
        model.exitInitializationMode()
        model.newDiscreteStates()
        model.enterContinuousTimeMode()
        x1, x2 = 1.3, -0.02
        exact = np.array([[0, 1], [-2 * MU * x1 * x2 - 1, MU * (1 - x1 ** 2)]])
        for j, known in enumerate((0, 2)):
            seed = 0.5
            model.setContinuousStates(np.array([x1, x2]).ctypes.data_as(_double_p()), 2)
            col = model.getDirectionalDerivative([1, 3], [known], [seed])
            assert_close(col, exact[:, j] * seed, 1e-12, f"column {j}")
            d, fd = 1e-6, []
            for sign in (1, -1):
                x = np.array([x1, x2])
                x[j] += sign * d
                model.setContinuousStates(x.ctypes.data_as(_double_p()), 2)
                fd.append(np.array(model.getReal([1, 3])))
            assert_close(col, (fd[0] - fd[1]) / (2 * d) * seed, 1e-5, f"column {j} vs differences")
        model.terminate()
    finally:
        model.freeInstance()


def _double_p():
    import ctypes
    return ctypes.POINTER(ctypes.c_double)


def test_terminator_fmpy(me):
    res = cvode(me["Terminator"], relative_tolerance=1e-10, stop_time=3, output_interval=0.1, record_events=True)
    t = res["time"]
    assert t[-1] == pytest.approx(1.55, abs=1e-12) and np.all(t <= 1.55 + 1e-12)
    assert np.allclose(t[t < 1.5 + 1e-9], grid(0, 1.5, 0.1))
    assert_close(res["x"], np.exp(-t), 1e-8, "x", t)


def test_never_settling_event_iteration_is_real(me, tmp_path):
    """The FMU itself: the initial event iteration settles, the one at t_event never does."""
    fmu = str(me["NeverSettles"])
    md = read_model_description(fmu)
    model = FMU2Model(guid=md.guid, unzipDirectory=extract(fmu, str(tmp_path / "n")), modelIdentifier="NeverSettles",
                      instanceName="n")
    model.instantiate()
    try:
        model.setupExperiment(startTime=0)
        model.enterInitializationMode()
        model.exitInitializationMode()
        needed, terminate, _, _, defined, next_time = model.newDiscreteStates()
        assert not needed and not terminate and defined and next_time == 0.5
        model.enterContinuousTimeMode()
        model.setTime(0.5)
        model.enterEventMode()
        for _ in range(1000):
            assert model.newDiscreteStates()[0]
        assert model.getReal([3]) == [1000.0]
    finally:
        model.freeInstance()


def test_blow_up_fmpy(me):
    res = cvode(me["BlowUp"], relative_tolerance=1e-10, stop_time=0.9, output_interval=0.01)
    assert_relative(res["x"], 1 / (1 - res["time"]), 1e-6, "x", res["time"])
    with pytest.raises(Exception):  # CVode cannot pass t = 1
        cvode(me["BlowUp"], relative_tolerance=1e-10, stop_time=2, output_interval=0.01)


def lag_reference(t, u, T=0.5):
    return u * (1 - np.exp(-t / T))


def test_lag_fmpy_model_exchange_and_co_simulation(me):
    kw = dict(stop_time=2, output_interval=0.01, start_values={"u": 1.0})
    as_me = cvode(me["Lag"], relative_tolerance=1e-10, **kw)
    as_cs = simulate_fmu(str(me["Lag"]), fmi_type="CoSimulation", **kw)
    for res, tol, interface in ((as_me, 1e-8, 0), (as_cs, 1e-14, 1)):
        assert_close(res["y"], lag_reference(res["time"], 1.0), tol, "y", res["time"])
        assert np.all(res["interface"] == interface)


# ------------------------------------------------------------------ cosim simulate --interface me
# (these need Model Exchange import in cosim: issue 13, item 1)

@pytest.mark.parametrize("solver", ["bdf", "rk45"])
def test_bouncing_ball_cosim_event_rows(me, tmp_path, solver):
    proc, out = simulate(me["BouncingBall"], tmp_path, "--stop-time", 3, "--step-size", 0.01, "--solver", solver,
                         "--tolerance", 1e-10, "--event-rows")
    check_ok(proc)
    res = Result(out)
    assert {"h", "v", "bounces"} <= set(res.columns), res.header
    tk, n = bounce_times()
    got = impacts(res.time, res["v"])
    assert len(got) == n, f"{len(got)} impacts, expected {n}: {got}"
    assert_close(got, tk, 1e-6, "impact times", tk)
    assert res["bounces"][-1] == n
    assert res.time[-1] == pytest.approx(3.0, abs=1e-12), "the run must reach the stop time"
    rest = res.time > tk[-1] + 1e-6
    assert np.all(res["v"][rest] == 0) and np.all(np.abs(res["h"][rest]) < 1e-12)


@pytest.mark.parametrize("solver", ["bdf", "rk45"])
def test_bouncing_ball_cosim(me, tmp_path, solver):
    """The communication points only, on the closed form (an impact located late or early
    by dt leaves an error of about v dt in h after it), the ball at rest at the end."""
    proc, out = simulate(me["BouncingBall"], tmp_path, "--stop-time", 3, "--step-size", 0.01, "--solver", solver,
                         "--tolerance", 1e-10, name="grid.csv")
    check_ok(proc)
    res = Result(out)
    assert_close(res.time, grid(0, 3, 0.01), 1e-12, "time")
    h, v = ball(res.time)
    assert_close(res["h"], h, 1e-6, "h", res.time)
    assert_close(res["v"], v, 1e-6, "v", res.time)
    tk, n = bounce_times()
    assert res["bounces"][-1] == n
    counted = np.searchsorted(tk, res.time, side="right")
    away = np.min(np.abs(res.time[:, None] - tk[None, :]), axis=1) > 1e-6
    assert np.array_equal(res["bounces"][away], counted[away])


def test_staircase_cosim_grid(me, tmp_path):
    # an FMU offering Model Exchange only is integrated without being asked (no --interface)
    proc, out = simulate(me["Staircase"], tmp_path, "--stop-time", 5, "--step-size", 0.1, interface=False)
    check_ok(proc)
    res = Result(out)
    t = res.time
    assert_close(t, grid(0, 5, 0.1), 1e-12, "time")
    n, x = staircase(t)
    assert np.array_equal(res["count"], n) and np.array_equal(res["y"], n)
    assert_close(res["x"], x, 1e-6, "x", t)


def test_staircase_cosim(me, tmp_path):
    # an FMU offering Model Exchange only is integrated without being asked (no --interface)
    proc, out = simulate(me["Staircase"], tmp_path, "--stop-time", 5, "--step-size", 0.1, "--event-rows",
                         interface=False)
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


def test_van_der_pol_cosim_bdf_matches_radau_in_few_steps(me, tmp_path, van_der_pol):
    """[0, 1500] s holds the slow phase, the relaxation jump at 807 s and the slow phase after
    it; the 10 s communication points all lie on slow phases, where |x1| >= 1, so a relative
    comparison of x1 is meaningful (one in a jump would compare a steep edge's timing). x2
    (~1e-3 on the slow manifold) is compared relative to its largest value on the grid."""
    proc, out = simulate(me["VanDerPol"], tmp_path, "--stop-time", 1500, "--step-size", 10, "--solver", "bdf",
                         "--tolerance", 1e-10)
    check_ok(proc)
    res = Result(out)
    t = res.time
    assert_close(t, grid(0, 1500, 10), 1e-9, "time")
    ref = van_der_pol(t)
    assert_relative(res["x1"], ref[0], 1e-6, "x1", t)
    assert_close(res["x2"], ref[1], 1e-5 * np.abs(ref[1]).max(), "x2", t)
    steps = res["steps"][-1]
    assert 0 < steps < 10_000, f"{steps} integrator steps (fmi2CompletedIntegratorStep calls), nfev {res['nfev'][-1]}"
    # the FMU provides directional derivatives: the BDF's Jacobian comes from them
    assert res["njac"][-1] > 0, "fmi2GetDirectionalDerivative was never called"


def test_the_solver_steps_past_communication_points(me, tmp_path, van_der_pol):
    """With its inputs held the BDF steps past the communication points and interpolates
    there: 100 times the points cost hardly more derivative evaluations (fmi2GetDerivatives
    calls, counted by the FMU itself), and the states at the common points agree with the
    coarse run's and with Radau's."""
    res = {}
    for h in (100, 1):
        proc, out = simulate(me["VanDerPol"], tmp_path, "--stop-time", 1500, "--step-size", h, "--solver", "bdf",
                             "--tolerance", 1e-10, name=f"h{h}.csv")
        check_ok(proc)
        res[h] = Result(out)
    coarse, fine = res[100], res[1]
    assert_close(fine.time, grid(0, 1500, 1), 1e-9, "time")
    nfev = coarse["nfev"][-1], fine["nfev"][-1]
    assert nfev[1] < 1.25 * nfev[0], f"derivative evaluations with 15 and 1500 points: {nfev}"
    # the common points (every 100 s: all on slow phases, see above)
    at = fine.time[::100]
    assert_close(at, coarse.time, 1e-9, "common times")
    assert_relative(fine["x1"][::100], coarse["x1"], 1e-6, "x1 (1 s vs 100 s points)", at)
    assert_relative(fine["x1"][::100], van_der_pol(at)[0], 1e-6, "x1 (1 s points vs Radau)", at)


@pytest.mark.parametrize("solver", ["bdf", "rk45", "euler"])
def test_solvers_on_the_lag(me, tmp_path, solver):
    h = 0.01
    proc, out = simulate(me["Lag"], tmp_path, "--stop-time", 2, "--step-size", h, "--solver", solver,
                         "--tolerance", 1e-9, "--start-value", "u=1")
    check_ok(proc)
    res = Result(out)
    assert_close(res.time, grid(0, 2, h), 1e-12, "time")
    if solver == "euler":
        # forward Euler at the step size: y_n = 1 - (1 - h/T)^n exactly (3.7e-3 off the ODE)
        n = np.arange(len(res))
        assert_close(res["y"], 1 - (1 - h / 0.5) ** n, 1e-12, "y (euler)", res.time)
    else:
        assert_close(res["y"], lag_reference(res.time, 1.0), 1e-6, f"y ({solver})", res.time)
    assert np.all(res["interface"] == 0), "--interface me must instantiate the Model Exchange interface"


def test_terminate_simulation_ends_the_run_cleanly(me, tmp_path):
    proc, out = simulate(me["Terminator"], tmp_path, "--stop-time", 3, "--step-size", 0.1, "--tolerance", 1e-10)
    check_ok(proc)
    res = Result(out)
    t = res.time
    assert t[-1] <= 1.55 + 1e-9, f"rows after the model's terminateSimulation at 1.55: {t[-5:]}"
    assert np.allclose(t[t < 1.5 + 1e-9], grid(0, 1.5, 0.1)), t
    assert_close(res["x"], np.exp(-t), 1e-6, "x", t)


def test_cosim_info_shows_the_model_exchange_capabilities(me):
    """`cosim info`: the ME line gives the states, event indicators and optional capabilities
    (wording as me-import's info.rs draft: "model exchange ...; N continuous states, M event
    indicators; directional derivatives")."""
    for name, states, indicators, directional in (("VanDerPol", 2, 0, True), ("BouncingBall", 2, 1, False),
                                                  ("Lag", 1, 0, False)):
        proc = check_ok(run_cosim(["info", me[name]]))
        line = next((ln for ln in proc.stdout.splitlines() if re.search(r"(?i)model exchange.*continuous state", ln)),
                    None)
        assert line, f"no Model Exchange line in cosim info {name}:\n{proc.stdout}"
        m = re.search(r"(\d+) continuous states?, (\d+) event indicators?", line)
        assert m and (int(m.group(1)), int(m.group(2))) == (states, indicators), line
        assert ("directional derivative" in line.lower()) == directional, line


# ------------------------------------------------------------------ bad input

def test_interface_me_on_a_co_simulation_only_fmu(tmp_path):
    # the hostile C FMU offers Co-Simulation only (the lab FMUs gain Model Exchange in issue 13)
    fmu = build_hostile_fmu(tmp_path)
    proc, out = simulate(fmu, tmp_path, "--stop-time", 1, "--step-size", 0.1)
    assert proc.returncode == 1, describe(proc)
    assert_clean_error(proc, "model exchange")


def test_never_settling_event_iteration_is_an_error(me, tmp_path):
    proc, out = simulate(me["NeverSettles"], tmp_path, "--stop-time", 1, "--step-size", 0.1)
    assert proc.returncode == 1, describe(proc)
    assert_clean_error(proc, "event iteration")
    res = Result(out)  # the rows before the event stay
    assert np.all(res.time <= 0.5 + 1e-9) and res.time[-1] >= 0.4 - 1e-9, res.time
    assert_close(res["x"], np.exp(-res.time), 1e-6, "x", res.time)


@pytest.mark.parametrize("solver", ["bdf", "rk45"])
def test_solver_failure_names_the_time_and_the_reason(me, tmp_path, solver):
    """x' = x^2 escapes to infinity at t = 1: the adaptive solvers' steps shrink there until
    they give up (or the state stops being finite). The error names a time in [0.9, 1.0]
    and the solver; the rows before it stay, on the closed form 1/(1 - t)."""
    proc, out = simulate(me["BlowUp"], tmp_path, "--stop-time", 2, "--step-size", 0.01, "--solver", solver,
                         "--tolerance", 1e-8)
    assert proc.returncode == 1, describe(proc)
    line = assert_clean_error(proc)
    m = re.search(r"\bt\s*=\s*([0-9.eE+-]+)", line)
    assert m, f"the error must name the time (t = ...): {line}"
    assert 0.9 <= float(m.group(1).rstrip(".")) <= 1.0 + 1e-6, line
    assert re.search(r"solver|step|converge|finite", line, re.I), f"the error must say why: {line}"
    res = Result(out)
    # an explicit solver may land on the communication point t = 1 itself (the singularity:
    # no finite value is right there) and fail just after it; the rows before it are checked
    assert len(res) >= 90 and res.time[-1] <= 1.0
    before = res.time < 1.0 - 1e-9
    # the ODE amplifies errors: e' = 2 x e, so a relative error grows like 1 / (1 - t), and
    # the solver's own steps (it steps past the points) carry 1e-7 at t = 0.5 to 2e-5 at 0.99
    t = res.time[before]
    rel = np.abs(res["x"][before] - 1 / (1 - t)) * (1 - t)
    i = int(np.argmax(rel * (1 - t)))
    assert rel[i] * (1 - t[i]) <= 1e-6, f"x: relative error {rel[i]:.3e} > 1e-6 / (1 - t) at t = {t[i]}"


# ------------------------------------------------------------------ an ME component in an SSP

# Placeholder: the component annotation that asks for Model Exchange is me-import's to define.
ME_ANNOTATION = ('        <ssd:Annotations>\n'
                 '          <ssc:Annotation type="org.vdcosim.modelexchange"/>\n'
                 '        </ssd:Annotations>\n')


def lag_system(tmp_path, lag_fmu, as_me: bool, case: str):
    """Sine (CS) -> Lag (ME or CS) -> Gain (CS, k = 2)."""
    sine, gain = fmu_path("Sine"), fmu_path("Gain")
    comps = [Comp("sine", sine, [("y", "output", "Real")]),
             Comp("lag", lag_fmu, [("u", "input", "Real"), ("y", "output", "Real")]),
             Comp("gain", gain, [("u", "input", "Real"), ("y", "output", "Real")], params={"k": 2.0})]
    conns = [Conn("sine", "y", "lag", "u"), Conn("lag", "y", "gain", "u")]
    text = ssd_xml("lagged", comps, conns)
    if as_me:
        head, tail = text.split('<ssd:Component name="lag"', 1)
        body, rest = tail.split("</ssd:Component>", 1)
        text = head + '<ssd:Component name="lag"' + body.rstrip(" ") + ME_ANNOTATION + "      </ssd:Component>" + rest
    ssp = tmp_path / f"lagged_{case}.ssp"
    write_zip(ssp, {"SystemStructure.ssd": text, "resources/Sine.fmu": sine, "resources/Gain.fmu": gain,
                    f"resources/{lag_fmu.name}": lag_fmu})
    read_ssd(str(ssp), validate=True)  # SSP 1.0 schema, the annotation included
    return ssp


def me_only(fmu, dest_dir):
    """The same FMU with the <CoSimulation> element taken out of its model description."""
    dest_dir.mkdir(exist_ok=True)
    def drop_cs(xml: bytes) -> bytes:
        text = xml.decode()
        start = text.index("<CoSimulation")
        return (text[:start] + text[text.index("/>", start) + 3:]).encode()
    return repack_fmu(fmu, dest_dir / fmu.name, replace={"modelDescription.xml": drop_cs})


def test_model_exchange_component_in_a_system_matches_co_simulation(me, tmp_path):
    """The ME lag integrates from communication point to communication point with its input
    held, the CS lag steps exactly for the held input: the same piecewise-constant-input ODE,
    so the systems differ only by the ME solver's error. At --tolerance 1e-10 over 200 steps
    of a contracting ODE (|y| <= 1) that stays below 1e-8; 1e-6 leaves room for a solver
    that controls its error less tightly than asked. Three runs: the lag as CS (the default
    for an FMU offering both), as ME by the component annotation, and an ME-only lag."""
    lag_me_only = me_only(me["Lag"], tmp_path / "me_only")
    assert validate_fmu(str(lag_me_only)) == []
    assert read_model_description(str(lag_me_only)).coSimulation is None
    runs = {}
    for case, fmu, annotate in (("cs", me["Lag"], False), ("annotated", me["Lag"], True),
                                ("me_only", lag_me_only, False)):
        ssp = lag_system(tmp_path, fmu, annotate, case)
        out = tmp_path / f"{case}.csv"
        check_ok(run_cosim(["run", ssp, "-q", "--stop-time", 2, "--step-size", 0.01, "--tolerance", 1e-10,
                            "--output", out]))
        runs[case] = Result(out)
    cs = runs["cs"]
    # the lag reports the interface it was instantiated with (0 ME, 1 CS)
    assert np.all(cs["lag.interface"] == 1), "an FMU offering both interfaces runs as Co-Simulation by default"
    # the CS run is the lag's exact ZOH response to the sine it was given (whichever ordering)
    y, u = cs["lag.y"], None
    for candidate in (np.sin(2 * np.pi * cs.time), np.sin(2 * np.pi * (cs.time + 0.01))):
        zoh = np.zeros_like(y)
        for k in range(1, len(y)):
            zoh[k] = zoh[k - 1] + (candidate[k - 1] - zoh[k - 1]) * (1 - math.exp(-0.01 / 0.5))
        if np.max(np.abs(zoh - y)) < 1e-12:
            u = candidate
    assert u is not None, "the CS lag is not the exact ZOH response of the sine"
    assert np.max(np.abs(y)) > 0.1  # the signal is not trivially zero
    for case in ("me_only", "annotated"):
        res = runs[case]
        assert np.all(res["lag.interface"] == 0), f"{case}: the lag must run as Model Exchange"
        assert res.header == cs.header and np.array_equal(res.time, cs.time), case
        for col in ("lag.y", "gain.y"):
            assert_close(res[col], cs[col], 1e-6, f"{case}: {col}", cs.time)


def test_a_held_input_in_a_system_does_not_restart_the_solver(me, tmp_path):
    """Constant (CS, k = 1) -> Lag (ME): the system sets the lag's input at every point, to
    the value it has; that changes nothing, so the BDF steps past the points as in `cosim
    simulate`. 200 points cost less than 1.5 times the derivative evaluations of 20 (cosim's
    own count, COSIM_LOG=debug), and y is the lag's closed form."""
    const = fmu_path("Constant")
    comps = [Comp("c", const, [("y", "output", "Real")], params={"k": 1.0}),
             Comp("lag", me["Lag"], [("u", "input", "Real"), ("y", "output", "Real")])]
    text = ssd_xml("held", comps, [Conn("c", "y", "lag", "u")])
    head, tail = text.split('<ssd:Component name="lag"', 1)
    body, rest = tail.split("</ssd:Component>", 1)
    text = head + '<ssd:Component name="lag"' + body.rstrip(" ") + ME_ANNOTATION + "      </ssd:Component>" + rest
    ssp = tmp_path / "held.ssp"
    write_zip(ssp, {"SystemStructure.ssd": text, "resources/Constant.fmu": const,
                    f"resources/{me['Lag'].name}": me["Lag"]})
    evals = {}
    for h in (0.1, 0.01):
        out = tmp_path / f"held_{h}.csv"
        proc = check_ok(run_cosim(["run", ssp, "-q", "--stop-time", 2, "--step-size", h, "--tolerance", 1e-9,
                                   "--output", out], env_extra={"COSIM_LOG": "debug"}))
        m = re.search(r"(\d+) derivative evaluations", proc.stderr)
        assert m, f"no statistics in the debug log:\n{proc.stderr[-2000:]}"
        evals[h] = int(m.group(1))
        res = Result(out)
    # u = 1 from t = 0 (the first step's input, set before it): the lag's step response
    assert_close(res["lag.y"][1:], lag_reference(res.time[1:], 1.0), 1e-6, "lag.y", res.time[1:])
    print(f"\nderivative evaluations with 20 and 200 points: {evals}")
    assert evals[0.01] < 1.5 * evals[0.1], f"derivative evaluations with 20 and 200 points: {evals}"
