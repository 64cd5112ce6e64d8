"""The Road FMU (lab experiment 5) through fmpy, and the exp5 lab systems through cosim.

References are written out here: the sine and harmonic formulas of the lab manual, the
ISO 8608 displacement PSD G_d(n) = G_d(n0) (n / n0)^-2 (n0 = 0.1 cycles/m,
G_d(n0) = 16e-6 * 4^(class - 1) m^3) against scipy.signal.welch, and the quarter car's exact
zero-order-hold solution (tests/reference_models.py).
"""

from __future__ import annotations

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from scipy.signal import welch

import reference_models as ref
from conftest import fmu_path
from cosim_helpers import assert_close, lab_system, Result, run_lab

SINE, HARMONICS, ISO8608, SQUARE, PULSE, FLAT = 1, 2, 3, 4, 5, 6
CLASS = {"A": 1, "B": 2, "C": 3, "D": 4, "E": 5}
N0, N_MIN, N_MAX = 0.1, 0.011, 2.83


def road():
    return str(fmu_path("Road"))


def simulate(start_values, stop, h, output=("zr", "zr_dot", "s"), **kw):
    return simulate_fmu(road(), start_values=start_values, stop_time=stop, step_size=h,
                        output_interval=h, output=list(output), **kw)


def gd(cls: str, n):
    """ISO 8608 displacement PSD of a class [m^3] at spatial frequency n [cycles/m]."""
    return 16e-6 * 4.0 ** (CLASS[cls] - 1) * (np.asarray(n) / N0) ** -2


def band_rms(cls: str) -> float:
    """sqrt of the integral of G_d over the generated band."""
    return float(np.sqrt(16e-6 * 4.0 ** (CLASS[cls] - 1) * N0**2 * (1 / N_MIN - 1 / N_MAX)))


# ------------------------------------------------------------------ deterministic profiles

@pytest.mark.parametrize("h0,L,phase,v", [(0.015, 1.5, 0.0, 10.0), (0.035, 0.225, 0.7, 4.0),
                                          (0.02, 12.5, -1.2, 33.0)])
def test_sine_is_h0_sin_omega_t_plus_eps(h0, L, phase, v):
    res = simulate(dict(profile=SINE, h0=h0, L=L, phase=phase, v=v), stop=3.0, h=1e-3)
    t = res["time"]
    omega = 2 * np.pi * v / L
    assert_close(res["s"], v * t, 1e-9, "s", t)
    assert_close(res["zr"], h0 * np.sin(omega * t + phase), 1e-9, "zr", t)
    assert_close(res["zr_dot"], h0 * omega * np.cos(omega * t + phase), 1e-9, "zr_dot", t)


@pytest.mark.parametrize("road_type,h0,L", [(2, 0.015, 12.5), (3, 0.015, 1.5), (4, 0.035, 0.225),
                                            (5, 0.060, 0.125)])
def test_road_type_presets_are_the_midpoints_of_the_manuals_table(road_type, h0, L):
    res = simulate(dict(profile=SINE, road_type=road_type, v=10.0), stop=1.0, h=1e-3,
                   output=("zr", "h0_used", "L_used"))
    t = res["time"]
    assert res["h0_used"][-1] == pytest.approx(h0, abs=1e-15)
    assert res["L_used"][-1] == pytest.approx(L, abs=1e-15)
    assert_close(res["zr"], h0 * np.sin(2 * np.pi * 10.0 * t / L), 1e-9, "zr", t)


def manual_harmonics(t, b0, b, eps, omega):
    """The manual's h(t) = b0 + sum_k b_k sin(k omega t + eps_k), k = 1..6, and dh/dt."""
    h = np.full_like(t, b0)
    dh = np.zeros_like(t)
    for k in range(1, 7):
        h += b[k - 1] * np.sin(k * omega * t + eps[k - 1])
        dh += b[k - 1] * k * omega * np.cos(k * omega * t + eps[k - 1])
    return h, dh


@pytest.mark.parametrize("case", ["manual", "general"])
def test_harmonics_are_the_manuals_formula(case):
    b = [0.012, 0.008, 0.006, 0.004, 0.003, 0.001]
    if case == "manual":  # b0 = 0, all eps = 0, omega = 1 rad/s, order 6
        b0, eps, omega = 0.0, [0.0] * 6, 1.0
    else:
        b0, eps, omega = 0.005, [0.3, -1.0, 2.0, 0.1, -2.5, 1.5], 3.7
    start = dict(profile=HARMONICS, b0=b0, omega=omega, v=12.0)
    start.update({f"b{k}": b[k - 1] for k in range(1, 7)})
    start.update({f"eps{k}": eps[k - 1] for k in range(1, 7)})
    res = simulate(start, stop=20.0, h=1e-2)
    t = res["time"]
    h, dh = manual_harmonics(t, b0, b, eps, omega)
    assert_close(res["zr"], h, 1e-9, "zr", t)
    assert_close(res["zr_dot"], dh, 1e-9, "zr_dot", t)


def test_speed_changes_keep_the_road_in_space(tmp_path):
    """fmpy's FMU2Slave driven step by step with a piecewise-constant speed (accelerating,
    braking, standing, reversing): s integrates the held speed exactly (piecewise linear),
    zr = h(s), zr_dot = v h'(s); a second speed history reaches the same distances with the
    same road heights."""
    h, L, h0 = 1e-3, 2.0, 0.02
    md = read_model_description(road())
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = extract(road(), unzipdir=str(tmp_path / "road"))

    def drive(speeds):
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                        modelIdentifier=md.coSimulation.modelIdentifier, instanceName="road")
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.setReal([vr["h0"], vr["L"], vr["s0"]], [h0, L, 1.0])
        fmu.exitInitializationMode()
        rows, k = [], 0
        for v, n in speeds:
            fmu.setReal([vr["v"]], [v])
            for _ in range(n):
                fmu.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
                k += 1
                rows.append([v] + fmu.getReal([vr["s"], vr["zr"], vr["zr_dot"]]))
        fmu.terminate()
        fmu.freeInstance()
        return np.array(rows)

    speeds = [(10.0, 500), (25.0, 300), (0.0, 200), (-5.0, 400), (30.0, 100)]
    got = drive(speeds)
    v = got[:, 0]
    s = 1.0 + np.cumsum(v * h)  # s0 = 1 m
    assert_close(got[:, 1], s, 1e-9, "s")
    assert_close(got[:, 2], h0 * np.sin(2 * np.pi * s / L), 1e-9, "zr")
    assert_close(got[:, 3], v * h0 * 2 * np.pi / L * np.cos(2 * np.pi * s / L), 1e-9, "zr_dot")
    # another history (20 m/s) passes s = 1 + 20 k h: where both runs are at the same s
    # the road is the same
    other = drive([(20.0, 800)])
    for i, j in [(499, 249), (799, 624), (1199, 574)]:  # s = 6, 13.5, 12.5 m (reversing)
        assert other[j, 1] == pytest.approx(got[i, 1], abs=1e-9)
        assert other[j, 2] == pytest.approx(got[i, 2], abs=1e-9)


def test_pulse_and_square_in_space():
    res = simulate(dict(profile=PULSE, h0=0.05, L=2.0, s_start=5.0, v=10.0), stop=1.0, h=1e-3)
    s = res["s"]
    on = (s >= 5.0 - 1e-9) & (s < 7.0 - 1e-9)
    assert np.array_equal(res["zr"], np.where(on, 0.05, 0.0))
    assert np.all(res["zr_dot"] == 0.0)
    res = simulate(dict(profile=SQUARE, h0=0.03, L=1.0, s_start=2.0, v=10.0), stop=1.0, h=1e-3)
    x = res["s"] - 2.0
    on = (x >= -1e-9) & (np.mod(x + 1e-9, 1.0) < 0.5)
    assert np.array_equal(res["zr"], np.where(on, 0.03, 0.0))
    res = simulate(dict(profile=FLAT), stop=0.1, h=1e-2)
    assert np.all(res["zr"] == 0.0) and np.all(res["zr_dot"] == 0.0)


@pytest.mark.parametrize("start", [dict(L=0.0), dict(profile=HARMONICS, omega=-1.0),
                                   dict(profile=ISO8608, road_type=3)])
def test_invalid_parameters_are_an_error(start):
    with pytest.raises(Exception):  # the logged reason is checked by the Rust tests
        simulate(start, stop=0.1, h=1e-2)


# ------------------------------------------------------------------ ISO 8608

def iso_profile(cls: str, seed: int, length=5000.0, v=10.0, ds=0.05):
    """The road sampled every ds over `length` metres, driving at constant v."""
    h = ds / v
    res = simulate(dict(profile=ISO8608, iso_class=CLASS[cls], seed=seed, v=v), stop=length / v, h=h)
    return res, h


def spatial_psd(zr, h, v, nperseg=4096):
    """Welch estimate in time, converted to space: n = f / v, G(n) = v S(f)."""
    f, s_t = welch(zr, fs=1.0 / h, nperseg=nperseg)
    return f / v, s_t * v


@pytest.mark.parametrize("cls,seed", [("A", 1), ("C", 2), ("E", 3)])
def test_iso8608_psd_within_25_percent_of_the_class(cls, seed):
    v = 10.0
    res, h = iso_profile(cls, seed, v=v)
    assert res["s"][-1] == pytest.approx(5000.0, abs=1e-6)
    n, g = spatial_psd(res["zr"], h, v)
    band = (n >= 0.02) & (n <= 2.0)
    ratio = g[band] / gd(cls, n[band])
    worst = float(np.max(np.abs(ratio - 1.0)))
    print(f"class {cls}: Welch / G_d - 1 in [{ratio.min() - 1:+.3f}, {ratio.max() - 1:+.3f}] "
          f"over {band.sum()} bins, 0.02..2 cycles/m")
    assert worst < 0.25, f"class {cls}: worst deviation {worst:.3f} at n = {n[band][np.argmax(np.abs(ratio - 1))]}"
    # the variance is the PSD's integral over the generated band
    rms = float(np.sqrt(np.mean(res["zr"] ** 2)))
    assert rms == pytest.approx(band_rms(cls), rel=0.1)
    # zr_dot = v dh/ds: its spatial PSD is (2 pi n v)^2 G_d(n)
    n_d, g_d = spatial_psd(res["zr_dot"], h, v)
    band = (n_d >= 0.02) & (n_d <= 2.0)
    ratio = g_d[band] / ((2 * np.pi * n_d[band] * v) ** 2 * gd(cls, n_d[band]))
    assert np.max(np.abs(ratio - 1.0)) < 0.25


def test_iso8608_class_ordering():
    """G_d grows 4 times per class, so the RMS height doubles: A < B < C < D < E."""
    rms = {}
    for i, cls in enumerate(["A", "B", "C", "D", "E"]):
        res, _ = iso_profile(cls, seed=10 + i, length=4000.0, v=20.0, ds=0.1)
        rms[cls] = float(np.sqrt(np.mean(res["zr"] ** 2)))
        assert rms[cls] == pytest.approx(band_rms(cls), rel=0.1), cls
    for lo, hi in zip("ABCD", "BCDE"):
        assert rms[hi] / rms[lo] == pytest.approx(2.0, rel=0.15), (lo, hi, rms)


def test_iso8608_same_seed_same_road_other_seed_other_road():
    def run_lab(seed, cls="C"):
        return simulate(dict(profile=ISO8608, iso_class=CLASS[cls], seed=seed, v=15.0), stop=4.0, h=1e-3)
    a, b, c = run_lab(123), run_lab(123), run_lab(124)
    assert np.array_equal(a["zr"], b["zr"]) and np.array_equal(a["zr_dot"], b["zr_dot"])
    rms = np.sqrt(np.mean(a["zr"] ** 2))
    assert np.sqrt(np.mean((a["zr"] - c["zr"]) ** 2)) > 0.5 * rms
    # negative seeds are seeds too
    d, e = run_lab(-123), run_lab(-123)
    assert np.array_equal(d["zr"], e["zr"]) and not np.array_equal(d["zr"], a["zr"])
    # the same seed in another class: the same road shape, twice as high per class
    up = run_lab(123, "D")
    assert_close(up["zr"], 2.0 * a["zr"], 1e-12, "class D = 2 x class C")


# ------------------------------------------------------------------ the exp5 systems

def compare_car(res: Result, u0, u_seq, x0=(0.0, 0.0, 0.0, 0.0)):
    """The car against the exact ZOH solution: u0 = (zr, zr_dot) at t = 0 (initialization),
    u_seq[k] held over [t_k, t_k+1)."""
    h = res.time[1] - res.time[0]
    exact = ref.qc_piecewise_constant(h, u_seq, x0=x0, **ref.QC_LAB)
    first = ref.qc_outputs(np.array(x0), np.array(u0), **ref.QC_LAB)
    for out in ["zs", "zu", "vs", "vu", "acc_s", "susp_travel", "tyre_defl", "F_tyre"]:
        expect = np.concatenate([first[out], exact[out][1:]])
        tol = 1e-6 * 2315.16 if out == "F_tyre" else 1e-6
        assert_close(res[f"car.{out}"], expect, tol, out, res.time)


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_exp5_sine_road_under_the_quarter_car(cosim, tmp_path, algorithm):
    """Urban preset (h0 = 15 mm, L = 1.5 m) at 10 m/s. Gauss-Seidel steps speed and road
    first: the car holds the road at the end of each step; Jacobi holds it at the start."""
    res = run_lab(lab_system("exp5_road_sine"), tmp_path, "--algorithm", algorithm)
    t = res.time
    assert t[-1] == pytest.approx(3.0) and len(t) == 3001
    omega = 2 * np.pi * 10.0 / 1.5
    zr, zr_dot = 0.015 * np.sin(omega * t), 0.015 * omega * np.cos(omega * t)
    assert_close(res["road.s"], 10.0 * t, 1e-9, "road.s", t)
    assert_close(res["road.zr"], zr, 1e-9, "road.zr", t)
    assert_close(res["road.zr_dot"], zr_dot, 1e-9, "road.zr_dot", t)
    held = slice(1, None) if algorithm == "gauss-seidel" else slice(0, -1)
    compare_car(res, (zr[0], zr_dot[0]), np.column_stack([zr[held], zr_dot[held]]))


def test_exp5_harmonics_road_under_the_quarter_car(cosim, tmp_path):
    """The manual's case: b0 = 0, eps = 0, omega = 1 rad/s, b_k = 0.01 m, order 6."""
    res = run_lab(lab_system("exp5_road_harmonics"), tmp_path)
    t = res.time
    assert t[-1] == pytest.approx(20.0)
    zr, zr_dot = manual_harmonics(t, 0.0, [0.01] * 6, [0.0] * 6, 1.0)
    assert_close(res["road.zr"], zr, 1e-9, "road.zr", t)
    assert_close(res["road.zr_dot"], zr_dot, 1e-9, "road.zr_dot", t)
    compare_car(res, (zr[0], zr_dot[0]), np.column_stack([zr[1:], zr_dot[1:]]))


def test_exp5_iso8608_road_under_the_quarter_car(cosim, tmp_path):
    """Class C at 20 m/s for 10 s; the car starts at rest on the road (zs0 = zu0 = zr(0))."""
    res = run_lab(lab_system("exp5_road_iso8608"), tmp_path)
    t = res.time
    assert t[-1] == pytest.approx(10.0) and len(t) == 10001
    assert_close(res["road.s"], 20.0 * t, 1e-9, "road.s", t)
    zr, zr_dot = res["road.zr"], res["road.zr_dot"]
    # the SSD's initial car position is the road height at the start
    assert res["car.tyre_defl"][0] == 0.0 and res["car.susp_travel"][0] == 0.0
    assert abs(res["car.F_tyre"][0] - 236.0 * 9.81) < 20.0  # static load (+ ct zr_dot)
    # zr_dot is the derivative of zr along the road: compare with a central difference
    dz = (zr[2:] - zr[:-2]) / (2 * (t[1] - t[0]))
    assert np.sqrt(np.mean((dz - zr_dot[1:-1]) ** 2)) < 0.05 * np.sqrt(np.mean(zr_dot**2))
    assert 0.5 * band_rms("C") < np.sqrt(np.mean(zr**2)) < 1.5 * band_rms("C")
    # the car driven by the road the Road FMU produced (Gauss-Seidel: end-of-step values)
    x0 = (zr[0], 0.0, zr[0], 0.0)
    compare_car(res, (zr[0], zr_dot[0]), np.column_stack([zr[1:], zr_dot[1:]]), x0=x0)
