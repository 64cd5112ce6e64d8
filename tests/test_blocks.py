"""The signal blocks of lab experiment 1 (Constant, Add, Gain, Sine, Ramp, Square, Derivative)
through fmpy, against their definitions (Modelica.Blocks semantics) written out here, and the
experiment-1 systems (systems/exp1_*.ssp) through `cosim run`.

Conventions of the references:
- fmpy (like any FMI CS master) holds an input over each communication step at its value at the
  step's start, and records the outputs after the step, before the next input is set: the row at
  t_(n+1) shows y computed with u(t_n). `held()` builds that sequence from the input samples.
- A grid time within 1e-9 of an edge (startTime, a ramp's end, a half period) counts as past
  it: the FMUs' documented edge rule (1e-10 relative), so that k*h grids hit their edges.
- Derivative: the exact zero-order-hold discretization of k s/(T s + 1), computed here with
  scipy.signal.cont2discrete (independent of the FMU's closed form).
"""

from __future__ import annotations

import numpy as np
import pytest
from fmpy import simulate_fmu
from scipy.signal import cont2discrete

from conftest import fmu_path
from cosim_helpers import assert_close, lab_system, run_lab

EDGE = 1e-9
TOL = 1e-9


def sim(name, start_values=None, inputs=None, stop=2.0, h=1e-3, output=None):
    """simulate_fmu with a communication step (= output interval) h; inputs: dict name -> samples
    on the grid start..stop (an input table without repeated times: no input events, so fmpy
    keeps the fixed step)."""
    t = np.arange(int(round(stop / h)) + 1) * h
    table = None
    if inputs:
        table = np.array(list(zip(t, *inputs.values())),
                         dtype=[("time", np.float64)] + [(n, np.float64) for n in inputs])
    res = simulate_fmu(str(fmu_path(name)), start_values=start_values or {}, input=table,
                       stop_time=stop, output_interval=h, output=output or ["y"])
    assert len(res) == len(t), f"{name}: {len(res)} rows, expected {len(t)}"
    np.testing.assert_allclose(res["time"], t, rtol=0, atol=1e-12)
    return res


def held(u):
    """The input seen by the output recorded at each row: u(t_0) at t_0, then u(t_n) at t_(n+1)."""
    u = np.asarray(u, dtype=float)
    return np.concatenate([u[:1], u[:-1]])


def grid(stop, h):
    return np.arange(int(round(stop / h)) + 1) * h


# ------------------------------------------------------------------ definitions

def modelica_sine(t, amplitude, f, phase, offset, startTime):
    started = t - startTime >= -EDGE
    return offset + np.where(started, amplitude * np.sin(2 * np.pi * f * (t - startTime) + phase), 0.0)


def modelica_ramp(t, height, duration, offset, startTime):
    since = t - startTime
    y = np.full_like(t, offset)
    if duration == 0:
        y[since >= -EDGE] += height
        return y
    on_line = (since >= 0) & (since < duration)
    y[on_line] += height * since[on_line] / duration
    y[since >= duration] += height
    return y


def square_wave(t, amplitude, period, offset, startTime):
    """offset before startTime; offset + amplitude in the first half of each period, offset -
    amplitude in the second (the documented choice for the Square FMU)."""
    since = t - startTime
    count = np.floor(since / period + EDGE)
    phase = since - count * period
    y = np.where(phase < period / 2 - EDGE, offset + amplitude, offset - amplitude)
    return np.where(since >= -EDGE, y, offset)


def derivative_zoh(u_held, h, k, T, x0):
    """Exact response of k s/(T s + 1) (der(x) = (u - x)/T, y = k/T (u - x)) to an input held at
    u_held[n] over [t_n, t_n+1]: the states x_n and the outputs after each step,
    y_(n+1) = k/T (u_held[n] - x_(n+1)). Discretized with scipy (method zoh)."""
    ad, bd, _, _, _ = cont2discrete((np.array([[-1.0 / T]]), np.array([[1.0 / T]]),
                                     np.array([[1.0]]), np.array([[0.0]])), h, method="zoh")
    ad, bd = ad[0, 0], bd[0, 0]
    x = np.empty(len(u_held) + 1)
    x[0] = x0
    for n, u in enumerate(u_held):
        x[n + 1] = ad * x[n] + bd * u
    y = k / T * (np.asarray(u_held) - x[1:])
    return x, y


# ------------------------------------------------------------------ sources

@pytest.mark.parametrize("k", [1.0, 10.0, -2.5, 0.0])
def test_constant(k):
    start = {} if k == 1.0 else {"k": k}
    res = sim("Constant", start, stop=1.0, h=0.01)
    assert np.all(res["y"] == k)


SINES = [
    dict(amplitude=1.0, f=1.0, phase=0.0, offset=0.0, startTime=0.0),
    dict(amplitude=2.0, f=1.5, phase=0.4, offset=0.5, startTime=0.25),
    dict(amplitude=0.3, f=5.0, phase=-1.0, offset=-2.0, startTime=1.0),
]


@pytest.mark.parametrize("p", SINES)
def test_sine(p):
    res = sim("Sine", p, stop=2.0, h=1e-3)
    assert_close(res["y"], modelica_sine(res["time"], **p), TOL, "Sine.y", res["time"])
    if p["phase"] != 0:  # the jump at startTime is on the grid and taken there
        i = int(round(p["startTime"] / 1e-3))
        assert res["y"][i - 1] == p["offset"]
        assert res["y"][i] == pytest.approx(p["offset"] + p["amplitude"] * np.sin(p["phase"]), abs=TOL)


RAMPS = [
    dict(height=1.0, duration=2.0, offset=0.0, startTime=0.0),  # the defaults
    dict(height=2.5, duration=0.75, offset=-1.0, startTime=0.5),
    dict(height=-3.0, duration=0.0, offset=1.0, startTime=0.3),  # duration 0: a step
]


@pytest.mark.parametrize("p", RAMPS)
def test_ramp(p):
    res = sim("Ramp", p, stop=3.0, h=0.01)
    t, y = res["time"], res["y"]
    assert_close(y, modelica_ramp(t, **p), TOL, "Ramp.y", t)
    # the edges: offset up to startTime, offset + height from the end of the ramp on
    i0 = int(round(p["startTime"] / 0.01))
    i1 = int(round((p["startTime"] + p["duration"]) / 0.01))
    assert y[i0 - 1 if i0 else 0] == p["offset"]
    assert y[i1] == pytest.approx(p["offset"] + p["height"], abs=TOL)
    assert np.all(np.abs(y[i1:] - (p["offset"] + p["height"])) <= TOL)


SQUARES = [
    dict(amplitude=1.0, period=1.0, offset=0.0, startTime=0.0),  # the defaults
    dict(amplitude=2.0, period=0.4, offset=0.5, startTime=0.3),
    dict(amplitude=0.5, period=0.3, offset=-1.0, startTime=1.1),
]


@pytest.mark.parametrize("p", SQUARES)
def test_square(p):
    h = 0.01
    res = sim("Square", p, stop=3.0, h=h)
    t, y = res["time"], res["y"]
    expect = square_wave(t, **p)
    assert np.array_equal(y, expect), np.flatnonzero(y != expect)[:5]
    # two levels only, spending equal time at each over whole periods
    after = t >= p["startTime"] - EDGE
    n = int(round(p["period"] / h))
    whole = y[after][: (after.sum() // n) * n]
    assert set(np.unique(whole)) == {p["offset"] + p["amplitude"], p["offset"] - p["amplitude"]}
    assert np.mean(whole) == pytest.approx(p["offset"], abs=1e-12)


# ------------------------------------------------------------------ blocks with inputs

def test_gain():
    h, stop, k = 1e-3, 1.0, -3.5
    t = grid(stop, h)
    u = np.sin(3 * t) + t
    res = sim("Gain", {"k": k}, {"u": u}, stop=stop, h=h)
    assert_close(res["y"], k * held(u), TOL, "Gain.y", res["time"])


def test_add():
    h, stop, k1, k2 = 1e-3, 1.0, 2.0, -0.5
    t = grid(stop, h)
    u1, u2 = np.cos(5 * t), 3 * t**2 - 1
    res = sim("Add", {"k1": k1, "k2": k2}, {"u1": u1, "u2": u2}, stop=stop, h=h)
    assert_close(res["y"], k1 * held(u1) + k2 * held(u2), TOL, "Add.y", res["time"])


def test_add_default_gains_add_the_lab_numbers():
    t = grid(1.0, 0.1)
    res = sim("Add", None, {"u1": np.full_like(t, 10.0), "u2": np.full_like(t, 15.0)}, stop=1.0, h=0.1)
    assert np.all(res["y"] == 25.0)


DERIVATIVE_INPUTS = {
    "sine": lambda t: np.sin(2 * np.pi * t),
    "ramp": lambda t: 0.5 + 3.0 * t,
    "kinked": lambda t: np.interp(t, [0, 0.2, 0.25, 0.6, 1.0], [0.2, 0.2, 1.0, -0.5, -0.5]),
}


@pytest.mark.parametrize("shape", DERIVATIVE_INPUTS)
@pytest.mark.parametrize("k,T,h", [(1.0, 0.01, 1e-3), (2.0, 0.05, 1e-2), (-0.5, 0.002, 1e-2)])
def test_derivative_is_the_exact_zoh_response(shape, k, T, h):
    stop = 1.0
    t = grid(stop, h)
    u = DERIVATIVE_INPUTS[shape](t)
    res = sim("Derivative", {"k": k, "T": T}, {"u": u}, stop=stop, h=h, output=["y", "x"])
    # SteadyState initialization: x = u(0), y(0) = 0; then u(t_n) held over [t_n, t_n+1]
    x, y = derivative_zoh(u[:-1], h, k, T, x0=u[0])
    assert res["y"][0] == 0.0
    scale = max(1.0, abs(k) / T * np.ptp(u) * h)
    assert_close(res["y"][1:], y, TOL * scale, f"Derivative.y ({shape})", res["time"][1:])
    assert_close(res["x"], x, TOL, f"Derivative.x ({shape})", res["time"])


def test_derivative_of_a_ramp_tends_to_k_times_the_slope():
    """For u = r t the continuous block gives y = k r (1 - exp(-t/T)); sampled and held, the
    steady state is (k/T) r h a/(1 - a), a = exp(-h/T), i.e. k r (1 - h/(2T) + ...)."""
    k, T, h, r = 2.0, 0.05, 1e-3, 3.0
    t = grid(2.0, h)  # 40 T: the transient exp(-t/T) is gone
    res = sim("Derivative", {"k": k, "T": T}, {"u": r * t}, stop=2.0, h=h)
    a = np.exp(-h / T)
    assert res["y"][-1] == pytest.approx(k / T * r * h * a / (1 - a), abs=1e-9)
    assert res["y"][-1] == pytest.approx(k * r, rel=h / (2 * T) * 1.01)


@pytest.mark.parametrize("init,params,x0", [
    (3, {"x_start": 0.5}, 0.5),                       # InitialState
    (1, {"x_start": -0.25}, -0.25),                    # NoInit: x starts at x_start
    (4, {"y_start": 4.0, "k": 2.0}, 1.0 - 4.0 * 0.01 / 2.0),  # InitialOutput: y(0) = y_start
])
def test_derivative_initialization_types(init, params, x0):
    h = 1e-3
    t = grid(0.2, h)
    u = np.ones_like(t)
    res = sim("Derivative", {"initType": init, **params}, {"u": u}, stop=0.2, h=h, output=["y", "x"])
    k = params.get("k", 1.0)
    x, y = derivative_zoh(u[:-1], h, k, 0.01, x0=x0)
    assert res["x"][0] == pytest.approx(x0, abs=1e-15)
    assert res["y"][0] == pytest.approx(k / 0.01 * (1.0 - x0), abs=1e-12)
    assert_close(res["y"][1:], y, 1e-9, "Derivative.y", res["time"][1:])


# ------------------------------------------------------------------ invalid parameters

@pytest.mark.parametrize("name,params,message", [
    ("Derivative", {"T": 0.0}, "T = 0 s is invalid: must be > 0"),
    ("Derivative", {"T": -0.01}, "T = -0.01 s is invalid: must be > 0"),
    ("Ramp", {"duration": -1.0}, "duration = -1 s is invalid: must be >= 0"),
    ("Square", {"period": 0.0}, "period = 0 s is invalid: must be > 0"),
    ("Square", {"period": -2.0}, "period = -2 s is invalid: must be > 0"),
])
def test_invalid_parameters_are_named(capsys, name, params, message):
    with pytest.raises(Exception, match="fmi2ExitInitializationMode"):
        simulate_fmu(str(fmu_path(name)), start_values=params, stop_time=0.1)
    logged = capsys.readouterr().out  # fmpy's default logger prints the FMU's messages
    assert message in logged, logged


# ------------------------------------------------------------------ the experiment-1 systems

@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_exp1_addition_is_exactly_25(tmp_path, algorithm):
    res = run_lab(lab_system("exp1_addition"), tmp_path, "--algorithm", algorithm)
    assert res.time[0] == 0.0 and res.time[-1] == pytest.approx(1.0)
    assert len(res) == 1001  # DefaultExperiment 0..1 s, the FMUs' step of 1 ms
    assert set(res.raw("sum.y")) == {"25.0"}
    assert set(res.raw("number1.y")) == {"10.0"} and set(res.raw("number2.y")) == {"15.0"}


F, A, K, T_FILTER, H = 1.0, 1.0, 1.0, 0.01, 1e-3  # the SSD's parameters, the FMUs' step
W = 2 * np.pi * F


def sampled_response(h, T, k, w, end_of_step: bool):
    """The documented steady-state gain of the sampled block for u = sin(w t):
    y(t_n) = Im(G e^(j w t_n)); G = (k/T) a (1 - e^(-jwh)) / (1 - a e^(-jwh)) when the input held
    over a step is the source's value at the step's end (Gauss-Seidel, the sine steps first),
    G e^(-jwh) when it is the value at the step's start (Jacobi)."""
    a = np.exp(-h / T)
    z = np.exp(1j * w * h)
    g = k / T * a * (1 - 1 / z) / (1 - a / z)
    return g if end_of_step else g / z


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_exp1_sine_derivative_is_the_exact_zoh_solution(tmp_path, algorithm):
    res = run_lab(lab_system("exp1_sine_derivative"), tmp_path, "--algorithm", algorithm)
    t = res.time
    assert t[-1] == pytest.approx(2.0) and len(t) == 2001
    np.testing.assert_allclose(np.diff(t), H, rtol=0, atol=1e-12)
    u = A * np.sin(W * t)
    assert_close(res["sine.y"], u, 1e-12, "sine.y", t)
    # Gauss-Seidel steps the sine first: over [t_n, t_n+1] the derivative holds u(t_n+1);
    # Jacobi hands on the values at t_n.
    u_held = u[1:] if algorithm == "gauss-seidel" else u[:-1]
    _, y = derivative_zoh(u_held, H, K, T_FILTER, x0=u[0])
    assert res["derivative.y"][0] == 0.0
    assert_close(res["derivative.y"][1:], y, TOL, "derivative.y vs exact ZOH", t[1:])


def test_exp1_sine_derivative_within_the_documented_filter_error(tmp_path):
    res = run_lab(lab_system("exp1_sine_derivative"), tmp_path)
    t, y = res.time, res["derivative.y"]
    ideal = A * K * W * np.cos(W * t)
    after = t > 30 * T_FILTER  # the transient exp(-t/T) is below 1e-12 of the amplitude
    # 1. the steady state is the documented sampled response, to rounding
    g = sampled_response(H, T_FILTER, K, W, end_of_step=True)
    steady = A * np.imag(g * np.exp(1j * W * t))
    assert_close(y[after], steady[after], TOL, "derivative.y vs steady state", t[after])
    # 2. its magnitude and phase, from T (and h): the filter's 1/sqrt(1 + (wT)^2) and lag
    # atan(wT), times the sampling factor (h/T) a/(1 - a) ~ 1 - h/(2T) of a held input
    a = np.exp(-H / T_FILTER)
    filter_gain = 1 / np.sqrt(1 + (W * T_FILTER) ** 2)
    sampling = (H / T_FILTER) * a / (1 - a)
    basis = np.column_stack([np.cos(W * t[after]), np.sin(W * t[after])])
    (c, s), *_ = np.linalg.lstsq(basis, y[after], rcond=None)
    magnitude, lag = np.hypot(c, s) / (A * K * W), np.arctan2(s, c)
    assert magnitude == pytest.approx(filter_gain * sampling, rel=1e-4)
    assert magnitude == pytest.approx(abs(g) / (K * W), rel=1e-9)
    assert lag == pytest.approx(np.arctan(W * T_FILTER), abs=W * H / 10)
    assert filter_gain == pytest.approx(0.99803, abs=1e-5) and sampling == pytest.approx(0.95083, abs=1e-5)
    # 3. hence y stays within A |G - j k w| of the ideal derivative 2 pi f cos(2 pi f t), and
    # that bound is reached (the error is the documented one, not smaller)
    bound = A * abs(g - 1j * K * W)
    err = np.abs(y[after] - ideal[after])
    assert err.max() <= bound + TOL
    assert err.max() >= bound * (1 - 1e-4)
    assert bound == pytest.approx(0.5005, abs=1e-4)
    # of which the continuous filter alone accounts for A k w (wT)/sqrt(1 + (wT)^2)
    assert A * K * W * W * T_FILTER * filter_gain == pytest.approx(0.394, abs=1e-3)
