"""The road as a module of the TestRun (lab experiment 6): the RoadSurface FMU feeding the
Vehicle's road inputs, run by `cosim run systems/exp6_*.ssp`; and, with the road at its
defaults, today's results of experiments 7-9 bit for bit.

Expected values: the stopping distance on split-mu lies between the all-dry and the
all-ice ones, and the dry right wheels braking harder yaw the car to the right (ISO 8855:
negative yaw rate) before the driver steers against it; a bump of height h under a wheel
raises its load by the corner rate k_s k_t / (k_s + k_t) times the height (the Vehicle's
documented compliance, k_s and k_t read from its modelDescription); a wet patch in a bend
raises the slip angles.
"""

from __future__ import annotations

import csv
import pathlib

import fmpy
import numpy as np
import pytest

from conftest import fmu_path
from cosim_helpers import lab_system, run_lab

REFERENCE = pathlib.Path(__file__).parent / "reference_rows"


@pytest.mark.parametrize("system", ["exp7_braking_oval", "exp8_lateral_figure8",
                                    "exp9_rollover_figure8"])
def test_the_road_inputs_at_their_defaults_leave_todays_results(system, tmp_path):
    """Rows of the results before the road module existed (every 400th, and the last, of
    `cosim run --every-output`), field for field: the same numbers to the last bit."""
    with open(REFERENCE / f"{system}.csv", newline="") as f:
        ref = list(csv.reader(f))
    res = run_lab(lab_system(system), tmp_path, "--every-output", "--quiet")
    assert len(res) == len(res.rows)
    picked = [row for i, row in enumerate(res.rows) if i % 400 == 0] + [res.rows[-1]]
    columns = {name: i for i, name in enumerate(res.header)}
    for name in ref[0]:
        assert name in columns, f"{name} missing"
    assert len(picked) == len(ref) - 1, (len(picked), len(ref) - 1)
    for k, (want, got) in enumerate(zip(ref[1:], picked)):
        for j, name in enumerate(ref[0]):
            assert got[columns[name]] == want[j], f"{system} row {k}: {name} {got[columns[name]]} != {want[j]}"


def braking(tmp_path, patches):
    res = run_lab(lab_system("exp6_split_mu_braking"), tmp_path, "--set", f"road.patches={patches}",
                  "--quiet")
    braking = res["car.Brake.Trq_FL_Tot"] > 0
    x = res["car.Car.x"]
    return res, x[-1] - x[braking][0]


def test_split_mu_stops_between_dry_and_ice_and_yaws_towards_the_grip(tmp_path):
    _, dry = braking(tmp_path, "")
    _, ice = braking(tmp_path, "ice 150..600")
    res, split = braking(tmp_path, "ice left 150..600")
    print(f"\nstopping distance: dry {dry:.1f} m, split-mu {split:.1f} m, ice {ice:.1f} m")
    assert dry < split < ice
    mu = np.array([res[f"road.mu_{w}"] for w in ("fl", "fr", "rl", "rr")])
    on = res["car.Car.x"] > 155.0
    assert np.all(mu[:, on][[0, 2]] == 0.1) and np.all(mu[:, on][[1, 3]] == 1.0)
    r, steer, t = res["car.Car.YawRate"], res["driver.steer"], res["time"]
    braking_ = res["car.Brake.Trq_FL_Tot"] > 0
    first = np.argmax(braking_)
    # the dry right wheels brake harder: the first yaw is to the right (negative), over the
    # first 0.15 s (100 Hz rows)
    window = slice(first, first + 15)
    assert r[window].min() < -0.01 and r[window].max() <= 1e-9, r[window]
    # the driver steers left against it (and the yaw rate turns back), holding the car in
    # its lane
    assert steer[first:].max() > 0.01 and r[first:].max() > 0.0
    print(f"yaw rate down to {r.min():.3f} rad/s, steer up to {steer.max():.3f} rad")
    assert np.abs(res["driver.DM.LatErr"]).max() < 1.0
    assert abs(res["car.Car.Yaw"][-1]) < 0.1


def test_a_wet_patch_in_the_bend_raises_the_slip_angles(tmp_path):
    res = run_lab(lab_system("exp6_wet_bend"), tmp_path, "--quiet")
    s = res["driver.DM.s"]
    before, on, after = (s > 320) & (s < 375), (s > 400) & (s < 515), (s > 540) & (s < 600)
    assert np.all(res["road.mu_fl"][on] == 0.82) and np.all(res["road.mu_fl"][before] == 1.0)
    alpha = np.abs(res["car.Car.SlipAngleFL"])
    # the same bend at the same speed: on the wet patch the tyre works nearer its (lower) peak
    assert alpha[on].mean() > 1.05 * alpha[before].mean()
    assert alpha[after].mean() < alpha[on].mean()
    assert np.abs(res["driver.DM.LatErr"]).max() < 2.0


def corner_rates():
    md = fmpy.read_model_description(str(fmu_path("Vehicle")))
    start = {v.name: float(v.start) for v in md.modelVariables if v.name in
             ("k_susp_f", "k_susp_r", "k_tyre")}
    kt = start["k_tyre"]
    return {a: start[f"k_susp_{a}"] * kt / (start[f"k_susp_{a}"] + kt) for a in ("f", "r")}


def test_a_bump_raises_the_wheel_load_by_what_the_compliance_predicts(tmp_path):
    system = lab_system("exp6_bump")
    bump = run_lab(system, tmp_path, "--quiet")
    flat = run_lab(system, tmp_path, "--set", "road.bumps=", "--quiet")
    k = corner_rates()
    for wheel, axle in (("fl", "f"), ("rl", "r")):
        zr = bump[f"car.zr_{wheel}"]  # the height the car was given (the road's, a step on)
        i = int(np.argmax(zr))
        assert abs(zr[i] - 0.03) < 1e-3, zr[i]
        rise = bump[f"car.Car.Fz{wheel}"][i] - flat[f"car.Car.Fz{wheel}"][i]
        expected = k[axle] * zr[i]
        print(f"\n{wheel}: zr {zr[i] * 1000:.2f} mm, load +{rise:.1f} N, compliance +{expected:.1f} N")
        assert abs(rise - expected) < 0.01 * expected
        # the right wheels see no bump
        assert np.all(bump[f"road.zr_{wheel[0]}r"] == 0.0)
        assert bump[f"road.zr_{wheel}"].max() == zr.max()
