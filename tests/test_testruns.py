"""The CarMaker-style TestRuns (lab experiments 7-9 and two handling tests): the Vehicle FMU
driven by the Driver FMU round a route, run by `cosim run systems/<name>.ssp`.

Every expected value comes from physics written out here, with the vehicle data read from
the Vehicle FMU's modelDescription (the Custom data set's start values are the BMW_5 preset;
checked) and the tyre's Magic Formula coefficients from the Tyre FMU's (the Vehicle uses the
same tyre library and dry-tarmac coefficients):

* braking: the mean deceleration cannot exceed the friction limit mu g (mu = D), the
  stopping distance of a roughly constant deceleration is v0^2 / (2 a_mean), Newton's law for
  the tyre forces, the total vertical load m g;
* lateral: on a circle of radius R at speed v, ay = v^2 / R;
* rollover: the quasi-steady roll gradient m h' / (K_phi - m g h') and lateral load transfer
  (Gillespie ch. 7, Milliken ch. 18), the lift threshold W_a / 2 = Delta F_a, and the friction
  limit |ay| <= mu g (which the BMW 5 reaches first: it slides, it does not lift a wheel);
* steady circle: the understeer gradient of the linear single-track model
  K = (t0 / (B C D g)) (1/lf + 1/lr) + (eps_f + eps_r) m h' / (K_phi - m g h'), from the
  tyres' pneumatic trail (cornering stiffness proportional to load: no other tyre term) and
  roll steer;
* step steer: the linear single-track model with roll (states vy, r, phi, phi'), solved by
  scipy.
"""

from __future__ import annotations

import math
import re

import fmpy
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from conftest import fmu_path
from cosim_helpers import check_ok, lab_system, Result, run_cosim

G = 9.81  # the lab manual's (and the Vehicle's) gravity
SYSTEMS = ["exp7_braking_oval", "exp8_lateral_figure8", "exp9_rollover_figure8",
           "handling_steady_circle", "handling_step_steer"]
WHEELS = ["fl", "fr", "rl", "rr"]


class Run:
    """A finished TestRun: the columns as numpy arrays, the cosim summary line."""

    def __init__(self, result: Result, stdout: str):
        self.columns = {c: result[c] for c in result.header}
        self.stdout = stdout

    def __getitem__(self, name):
        return self.columns[name]

    @property
    def t(self):
        return self.columns["time"]


_cache: dict = {}


def run_testrun(name: str, tmp_path_factory, *extra, interval=0.01) -> Run:
    key = (name, extra, interval)
    if key not in _cache:
        out = tmp_path_factory.mktemp(name) / f"{name}.csv"
        # every output (by default a TestRun records only its experiment's quantities)
        proc = check_ok(run_cosim(["run", lab_system(name), "--output", out, "--quiet",
                                   "--output-interval", interval, "--every-output", *extra]))
        _cache[key] = Run(Result(out), proc.stdout + proc.stderr)
    return _cache[key]


def start_values(fmu: str) -> dict:
    md = fmpy.read_model_description(fmu)
    return {v.name: v for v in md.modelVariables}


@pytest.fixture(scope="module")
def bmw():
    """The BMW_5 data set: the start values of the Vehicle's Custom data-set parameters."""
    v = start_values(str(fmu_path("Vehicle")))
    assert "start = BMW_5" in v["mass"].description, "the Custom start values are no longer the BMW_5 data"
    return {n: float(x.start) for n, x in v.items()
            if x.causality == "parameter" and x.type == "Real" and x.start is not None}


@pytest.fixture(scope="module")
def dry():
    """Dry tarmac Magic Formula (B, C, D, E) and the pneumatic trail t0 of the tyre library."""
    v = start_values(str(fmu_path("Tyre")))
    return {n: float(v[n].start) for n in ("B", "C", "D", "E", "t0")}


def roll_arm(p):
    L = p["lf"] + p["lr"]
    return p["h_cg"] - (p["h_rc_f"] * p["lr"] + p["h_rc_r"] * p["lf"]) / L


def roll_gradient(p):
    """Steady roll angle per lateral acceleration, rad/(m/s2): m h' / (K_phi - m g h')."""
    mh = p["mass"] * roll_arm(p)
    return mh / (p["k_roll_f"] + p["k_roll_r"] - mh * G)


def lift_ay(p):
    """Quasi-steady ay (m/s2) at which the first inner wheel lifts: per axle, geometric
    transfer through the roll centre plus elastic transfer through the roll stiffness,
    Delta F_a = (m ay l_other/L h_rc,a + K_phi,a phi) / t_a, equal to the static W_a / 2."""
    m, L = p["mass"], p["lf"] + p["lr"]
    g = roll_gradient(p)
    df = (m * p["lr"] / L * p["h_rc_f"] + p["k_roll_f"] * g) / p["track_f"]
    dr = (m * p["lf"] / L * p["h_rc_r"] + p["k_roll_r"] * g) / p["track_r"]
    return min(0.5 * m * G * p["lr"] / L / df, 0.5 * m * G * p["lf"] / L / dr), df, dr


def understeer_gradient(p, tyre):
    """K in rad/(m/s2) of the linear single-track model (see the module docstring)."""
    bcd = tyre["B"] * tyre["C"] * tyre["D"]
    k_tyre = tyre["t0"] / (bcd * G) * (1 / p["lf"] + 1 / p["lr"])
    k_roll = (p["roll_steer_f"] + p["roll_steer_r"]) * roll_gradient(p)
    return k_tyre + k_roll


# ------------------------------------------------------------------ every TestRun

@pytest.mark.parametrize("name", SYSTEMS)
def test_every_testrun_completes_with_its_maneuver(name, tmp_path_factory):
    run = run_testrun(name, tmp_path_factory)
    # the Driver ends each run when its maneuver is done (before the SSD's stop time)
    assert "ended early by driver" in run.stdout, run.stdout
    step = run["driver.DM.Step"]
    assert step[0] == 1 and step[-1] == 0
    assert np.all(np.diff(step[:-1]) >= 0), "steps only advance"
    # throttle and brake are never pressed together
    both = (run["driver.throttle"] > 0) & (run["driver.brake"] > 0)
    assert not both.any(), f"both pedals at t = {run.t[both][:5]}"
    assert np.all(np.isfinite(run["car.Car.x"]))
    # the car starts at the route's start: the origin, heading +x
    for name_ in ("car.Car.x", "car.Car.y", "car.Car.Yaw", "driver.DM.s", "driver.DM.LatErr"):
        assert run[name_][0] == 0.0, name_


@pytest.mark.parametrize("name", SYSTEMS)
def test_testrun_ssd_with_its_results_annotation_is_valid_ssp(name):
    from fmpy.ssp.ssd import read_ssd
    read_ssd(str(lab_system(name)), validate=True)  # fmpy's SSP 1.0 schema check; raises


def test_a_testrun_records_its_experiments_quantities_by_default(tmp_path):
    """exp7's SSD names what it records (org.vdcosim.results): brake torques, tyre forces,
    speed, ax and position at 100 Hz; the command line overrides it."""
    out = tmp_path / "exp7.csv"
    proc = check_ok(run_cosim(["run", lab_system("exp7_braking_oval"), "--output", out, "--quiet"]))
    r = Result(out)
    t = r["time"]
    wheels = ("fl", "fr", "rl", "rr")
    expected = ({f"car.Car.F{a}{w}" for a in "xyz" for w in wheels}
                | {f"car.Brake.Trq_{w.upper()}_Tot" for w in wheels}
                | {"car.Car.v", "car.Car.ax", "car.Car.x", "car.Car.y"}
                # the columns its summary quantities read (org.vdcosim.summary)
                | {"car.Car.ay", "driver.brake"})
    assert set(r.columns) == expected, sorted(set(r.columns) ^ expected)
    assert np.allclose(np.diff(t[:-1]), 0.01)
    # the summary ends with the real-time factor of the stepping
    assert re.search(r"stepping took [0-9.]+ ms, [0-9]+x real time", proc.stdout), proc.stdout
    # --record and --output-interval win
    check_ok(run_cosim(["run", lab_system("exp7_braking_oval"), "--output", out, "--quiet",
                        "--record", "car.Car.v", "--output-interval", "0.5", "--stop-time", "2"]))
    r = Result(out)
    assert r.columns == ["car.Car.v"] and np.allclose(r["time"], np.arange(0.0, 2.01, 0.5))


# ------------------------------------------------------------------ exp 7: braking on the oval

@pytest.fixture(scope="module")
def braking(tmp_path_factory):
    return run_testrun("exp7_braking_oval", tmp_path_factory, interval=0.001)


def test_braking_accelerates_to_25_and_brakes_on_the_top_straight(braking):
    r = braking
    t, v, step = r.t, r["car.Car.v"], r["driver.DM.Step"]
    i_brake = int(np.argmax(step == 2))
    assert abs(v[i_brake] - 25.0) < 0.1, v[i_brake]
    # on the top straight (y = 2 R = 200 m, heading -x), not in a bend
    assert abs(r["car.Car.y"][i_brake] - 200.0) < 0.1
    assert 0.0 < r["car.Car.x"][i_brake] < 300.0
    assert r["driver.DM.s"][i_brake] >= 750.0


def test_braking_deceleration_and_stopping_distance(braking, dry):
    r = braking
    t, v, step = r.t, r["car.Car.v"], r["driver.DM.Step"]
    i0 = int(np.argmax(step == 2))
    i1 = int(np.argmax(step == 3))  # v <= 0.01
    v0 = v[i0]
    t_stop = t[i1] - t[i0]
    a_mean = (v0 - v[i1]) / t_stop
    mu = dry["D"]
    assert a_mean <= mu * G, f"mean deceleration {a_mean} > mu g = {mu * G}"
    assert a_mean > 0.6 * mu * G, f"hard braking should come near the limit: {a_mean}"
    # the distance driven while braking against v0^2 / (2 a_mean)
    dist = r["car.Car.Distance"][i1] - r["car.Car.Distance"][i0]
    expect = v0**2 / (2 * a_mean)
    err = abs(dist - expect) / expect
    assert err < 0.10, f"stopping distance {dist:.2f} m vs v0^2/(2 a_mean) = {expect:.2f} m ({err:.1%})"
    print(f"\nexp7: v0 = {v0:.3f} m/s, a_mean = {a_mean:.3f} m/s2 ({a_mean / G:.3f} g), "
          f"stopping distance {dist:.2f} m, v0^2/(2 a_mean) = {expect:.2f} m, error {err:.2%}")


def test_braking_car_stops_and_stays_stopped(braking):
    r = braking
    step, v = r["driver.DM.Step"], r["car.Car.v"]
    hold = step[:-1] == 3
    hold = np.append(hold, True)  # the last row is the end of the hold
    assert r.t[hold][-1] - r.t[hold][0] >= 2.99
    assert np.all(v[hold] < 0.02), v[hold].max()
    x, y = r["car.Car.x"][hold], r["car.Car.y"][hold]
    assert np.hypot(x - x[0], y - y[0]).max() < 0.01
    for w in ("FL", "FR", "RL", "RR"):
        spd = r[f"car.Car.WheelSpd_{w}"]
        assert spd.min() >= -1e-9, f"wheel {w} spins backwards: {spd.min()}"


def test_braking_torques_and_ground_forces(braking):
    r = braking
    step, brake = r["driver.DM.Step"], r["driver.brake"]
    trq = {w: r[f"car.Brake.Trq_{w}_Tot"] for w in ("FL", "FR", "RL", "RR")}
    before = step == 1
    for w in trq:
        assert np.all(trq[w][before & (brake == 0)] == 0.0)
    # (a torque output shows the pedal the Vehicle was stepped with: one row after the Driver's)
    full = (step == 2) & (brake == 1.0) & (np.roll(brake, 1) == 1.0)
    assert full.sum() > 100
    # full pedal: constant torques, equal left/right, more on the front axle
    for w in trq:
        assert np.ptp(trq[w][full]) < 1e-9 and trq[w][full][0] > 0
    assert np.all(trq["FL"] == trq["FR"]) and np.all(trq["RL"] == trq["RR"])
    assert trq["FL"][full][0] > trq["RL"][full][0]
    # vertical loads: sum m g always; load moves to the front under braking
    fz = {w: r[f"car.Car.Fz{w}"] for w in WHEELS}
    total = sum(fz.values())
    m = total[0] / G
    assert np.ptp(total) < 1e-6 * total[0]
    i0 = int(np.argmax(step == 2))
    settle = full & (r.t > r.t[i0] + 0.5) & (r["car.Car.v"] > 2.0)
    static_front = fz["fl"][0] + fz["fr"][0]
    assert np.all(fz["fl"][settle] + fz["fr"][settle] > static_front * 1.1)
    # Newton: the tyres' longitudinal forces decelerate the car (drag adds < 3 %)
    fx = sum(r[f"car.Car.Fx{w}"] for w in WHEELS)
    ax = r["car.Car.ax"]
    rel = np.abs(fx[settle] / m - ax[settle]) / np.abs(ax[settle])
    assert rel.max() < 0.03, rel.max()
    assert np.all(fx[settle] < 0)


# ------------------------------------------------------------------ exp 8: lateral, figure eight

R8 = 30.0


def on_circle_settled(run, radius, margin_in=40.0, margin_out=10.0):
    """Samples on a figure-eight circle at least margin_in past the crossing and margin_out
    before the next one: the car has settled after the curvature jump."""
    circle = 2 * math.pi * radius
    ls = np.mod(run["driver.DM.s"], circle)
    return (ls > margin_in) & (ls < circle - margin_out)


def test_lateral_ay_is_v2_over_r_on_the_circles(tmp_path_factory):
    r = run_testrun("exp8_lateral_figure8", tmp_path_factory)
    settled = on_circle_settled(r, R8) & (r["driver.DM.Step"] == 1)
    assert settled.sum() > 2000
    v, ay = r["car.Car.v"][settled], r["car.Car.ay"][settled]
    lat = r["driver.DM.LatErr"][settled]
    assert np.abs(lat).max() < 0.5, "the driver keeps the car near the route"
    err = np.abs(np.abs(ay) - v**2 / R8) / (v**2 / R8)
    assert err.max() < 0.03, f"ay vs v^2/R: worst {err.max():.2%}"
    # left circle (y > 0): left turn, ay > 0; right circle: ay < 0
    y = r["car.Car.y"][settled]
    assert np.all(np.sign(ay) == np.sign(y))
    print(f"\nexp8: |ay| vs v^2/R = {np.mean(v**2) / R8:.3f} m/s2: mean error {err.mean():.2%}, "
          f"worst {err.max():.2%}; |lateral deviation| <= {np.abs(lat).max():.3f} m")


def test_lateral_tyre_forces_balance_and_load_the_outer_wheels(tmp_path_factory):
    r = run_testrun("exp8_lateral_figure8", tmp_path_factory)
    settled = on_circle_settled(r, R8) & (r["driver.DM.Step"] == 1)
    fy = {w: r[f"car.Car.Fy{w}"][settled] for w in WHEELS}
    fz = {w: r[f"car.Car.Fz{w}"][settled] for w in WHEELS}
    m = sum(r[f"car.Car.Fz{w}"][0] for w in WHEELS) / G
    ay = r["car.Car.ay"][settled]
    delta = r["driver.steer"][settled]
    # quasi-steady lateral balance in the body frame (front forces turned by the steer angle)
    side = (fy["fl"] + fy["fr"]) * np.cos(delta) + fy["rl"] + fy["rr"]
    rel = np.abs(side - m * ay) / np.abs(m * ay)
    assert rel.max() < 0.02, rel.max()
    left = ay > 0
    for a in ("f", "r"):
        outer_fy = np.where(left, fy[f"{a}r"], fy[f"{a}l"])
        inner_fy = np.where(left, fy[f"{a}l"], fy[f"{a}r"])
        outer_fz = np.where(left, fz[f"{a}r"], fz[f"{a}l"])
        inner_fz = np.where(left, fz[f"{a}l"], fz[f"{a}r"])
        assert np.all(outer_fz > inner_fz) and np.all(np.abs(outer_fy) > np.abs(inner_fy))
        assert np.all(np.sign(outer_fy) == np.sign(ay))


# ------------------------------------------------------------------ exp 9: rollover, figure eight

def time_since_sign_change(t, x):
    """Per sample, the time since x last changed sign (since the start if it never did)."""
    s = np.sign(x)
    changed = np.concatenate([[True], s[1:] != s[:-1]])
    last = np.maximum.accumulate(np.where(changed, np.arange(len(x)), 0))
    return t - t[last]


def test_rollover_roll_follows_ay_and_loads_the_outer_wheels(tmp_path_factory, bmw):
    r = run_testrun("exp9_rollover_figure8", tmp_path_factory)
    ay, roll = r["car.Car.ay"], r["car.Car.roll"]
    # the body rolls (about 2 Hz, well damped) after ay: wherever ay has kept its sign for
    # 0.5 s and |ay| > 1 m/s2, roll has the sign of ay
    turning = (np.abs(ay) > 1.0) & (time_since_sign_change(r.t, ay) > 0.5)
    assert turning.sum() > 0.8 * len(ay)
    assert np.all(np.sign(roll[turning]) == np.sign(ay[turning])), "roll has the sign of ay"
    fz = {w: r[f"car.Car.Fz{w}"] for w in WHEELS}
    left = turning & (ay > 0)
    right = turning & (ay < 0)
    for a in ("f", "r"):
        assert np.all(fz[f"{a}r"][left] > fz[f"{a}l"][left])
        assert np.all(fz[f"{a}l"][right] > fz[f"{a}r"][right])
    # quasi-steady (settled on a circle, slowly rising speed, below the limit): roll = gradient ay
    quasi = on_circle_settled(r, R8) & (np.abs(r["car.Car.rollvel"]) < 0.002) & (np.abs(ay) > 2.0) \
        & (np.abs(ay) < 7.0) & (np.abs(r["driver.DM.LatErr"]) < 1.0)
    assert quasi.sum() > 500
    k = roll_gradient(bmw)
    rel = np.abs(roll[quasi] - k * ay[quasi]) / np.abs(k * ay[quasi])
    assert rel.max() < 0.03, f"roll vs {k:.5f} rad/(m/s2) * ay: {rel.max():.2%}"
    # quasi-steady lateral load transfer of the front axle
    _, df, _ = lift_ay(bmw)
    transfer = np.abs(fz["fl"] - fz["fr"])[quasi] / 2
    rel = np.abs(transfer - df * np.abs(ay[quasi])) / (df * np.abs(ay[quasi]))
    assert rel.max() < 0.05, rel.max()


def test_rollover_bmw_slides_before_it_lifts_a_wheel(tmp_path_factory, bmw, dry):
    """The physics of the lab's BMW 5 on dry tarmac: the first inner wheel would lift only at
    ay_lift (about 12.6 m/s2, 1.29 g) but the tyres saturate at mu g = 9.81 m/s2, so as the speed
    rises the car reaches the friction limit, cannot hold the 30 m circles and slides wide;
    no wheel ever lifts."""
    r = run_testrun("exp9_rollover_figure8", tmp_path_factory)
    ay_lift, _, _ = lift_ay(bmw)
    mu_g = dry["D"] * G
    assert ay_lift > 1.2 * mu_g
    ay = np.abs(r["car.Car.ay"])
    assert ay.max() <= 1.02 * mu_g, ay.max()
    assert ay.max() > 0.85 * mu_g, "the speed sweep reaches the friction limit"
    assert r["car.Car.WheelLiftMax"][-1] == 0 and np.all(r["car.Car.WheelLift"] == 0)
    assert min(r[f"car.Car.Fz{w}"].min() for w in WHEELS) > 0
    # at the limit the car leaves the route: the target speed keeps rising, ay does not
    target = r["driver.DM.vTarget"]
    late = target > 1.1 * math.sqrt(mu_g * R8)
    assert np.abs(r["driver.DM.LatErr"][late]).max() > 2.0
    print(f"\nexp9: max |ay| = {ay.max():.2f} m/s2 (mu g = {mu_g:.2f}, lift needs {ay_lift:.2f}); "
          f"no wheel lift; max |roll| = {np.abs(r['car.Car.roll']).max():.4f} rad")


def test_rollover_high_cog_variant_lifts_the_inner_front_wheel(tmp_path_factory, bmw):
    """The same TestRun with the CoG raised to 0.9 m (Custom data set = BMW 5 otherwise): now
    ay_lift (about 6.8 m/s2) is below mu g and the inner front wheel lifts before the car slides."""
    h = 0.9
    r = run_testrun("exp9_rollover_figure8", tmp_path_factory, "--set", "car.preset=Custom",
                "--set", f"car.h_cg={h}")
    p = dict(bmw, h_cg=h)
    ay_lift, df, dr = lift_ay(p)
    assert df / (0.5 * p["mass"] * G * p["lr"] / (p["lf"] + p["lr"])) > \
        dr / (0.5 * p["mass"] * G * p["lf"] / (p["lf"] + p["lr"])), "front lifts first"
    assert ay_lift < 0.75 * G
    lift = r["car.Car.WheelLift"]
    assert lift.max() >= 1 and r["car.Car.WheelLiftMax"][-1] >= 1
    ay = r["car.Car.ay"]
    fz = {w: r[f"car.Car.Fz{w}"] for w in WHEELS}
    # a lifted wheel is always on the inside of the turn
    for w in WHEELS:
        up = fz[w] == 0
        inner = (ay < 0) if w[1] == "r" else (ay > 0)
        assert np.all(inner[up]), f"{w} lifted on the outside"
    # quasi-steady on a circle: no lift below ay_lift, the inner front wheel up above it
    quasi = on_circle_settled(r, R8) & (np.abs(r["car.Car.rollvel"]) < 0.005) \
        & (np.abs(r["driver.DM.LatErr"]) < 1.0)
    below = quasi & (np.abs(ay) < 0.95 * ay_lift)
    above = quasi & (np.abs(ay) > 1.05 * ay_lift)
    assert below.sum() > 500 and above.sum() > 50
    assert np.all(lift[below] == 0)
    inner_front = np.where(ay > 0, fz["fl"], fz["fr"])
    assert np.all(inner_front[above] == 0)
    # not even transiently far below the quasi-steady threshold
    first = int(np.argmax(lift > 0))
    assert abs(ay[first]) > 0.85 * ay_lift, (r.t[first], ay[first])
    print(f"\nexp9 (h_cg = {h} m): ay_lift = {ay_lift:.2f} m/s2; first lift at t = {r.t[first]:.2f} s, "
          f"ay = {ay[first]:.2f} m/s2; max lifted wheels {int(lift.max())}")


# ------------------------------------------------------------------ steady-state circle

def test_steady_circle_understeer_gradient(tmp_path_factory, bmw, dry):
    r = run_testrun("handling_steady_circle", tmp_path_factory)
    R, L = 40.0, bmw["lf"] + bmw["lr"]
    x, y = r["car.Car.x"], r["car.Car.y"]
    rho = np.hypot(x, y - R)  # radius of the CoG's path about the circle's centre (0, R)
    ay, delta = r["car.Car.ay"], r["driver.steer"]
    quasi = (r.t > 12.0) & (r["driver.DM.Step"] == 2) & (ay > 0.5) & (ay < 3.0)
    assert quasi.sum() > 1000
    assert np.abs(r["driver.DM.LatErr"][quasi]).max() < 0.3
    # steer = atan(L / rho) + K ay  (ISO 4138 constant radius; the linear range up to 0.3 g)
    K, offset = np.polyfit(ay[quasi], delta[quasi] - np.arctan(L / rho[quasi]), 1)
    K_ref = understeer_gradient(bmw, dry)
    assert K > 0, "the BMW understeers"
    assert abs(K - K_ref) / K_ref < 0.10, f"understeer gradient {K:.6f} vs {K_ref:.6f} rad/(m/s2)"
    # the Vehicle's own calculated parameter agrees with the formula
    res = fmpy.simulate_fmu(str(fmu_path("Vehicle")), stop_time=1e-3, step_size=1e-3,
                            start_values={"preset": 2}, output=["understeer_per_g"])
    assert res["understeer_per_g"][-1] / G == pytest.approx(K_ref, rel=0.02)
    # beyond the linear range the gradient grows (the tyres saturate)
    hi = (r["driver.DM.Step"] == 2) & (ay > 6.0) & (ay < 8.0)
    K_hi = np.polyfit(ay[hi], delta[hi] - np.arctan(L / rho[hi]), 1)[0]
    assert K_hi > 1.3 * K
    print(f"\nsteady circle: K = {K:.6f} rad/(m/s2) = {K * G:.5f} rad/g ({math.degrees(K * G):.3f} deg/g) "
          f"vs linear single-track {K_ref:.6f} ({(K - K_ref) / K_ref:+.1%}); at 6-8 m/s2 {K_hi:.6f}")


# ------------------------------------------------------------------ step steer

def single_track_with_roll(p, tyre, v, delta):
    """Linear single-track model with roll: states vy, r, phi, phi' after a steer step delta at
    t = 0 from straight running; axle cornering stiffnesses B C D W_a, trail t0, roll steer."""
    m, L = p["mass"], p["lf"] + p["lr"]
    lf, lr = p["lf"], p["lr"]
    bcd = tyre["B"] * tyre["C"] * tyre["D"]
    cf, cr = bcd * m * G * lr / L, bcd * m * G * lf / L
    t0 = tyre["t0"]
    hp = roll_arm(p)
    kphi, cphi = p["k_roll_f"] + p["k_roll_r"], p["c_roll_f"] + p["c_roll_r"]
    ef, er = p["roll_steer_f"], p["roll_steer_r"]

    def f(_t, s):
        vy, r, phi, dphi = s
        af = delta - ef * phi - (vy + lf * r) / v
        ar = er * phi - (vy - lr * r) / v
        fyf, fyr = cf * af, cr * ar
        ay = (fyf + fyr) / m
        return [ay - v * r, ((lf - t0) * fyf - (lr + t0) * fyr) / p["Izz"], dphi,
                (m * ay * hp + (m * G * hp - kphi) * phi - cphi * dphi) / p["Ixx"]]

    return f


def test_step_steer_yaw_rate_response(tmp_path_factory, bmw, dry):
    r = run_testrun("handling_step_steer", tmp_path_factory, interval=0.001)
    step = r["driver.DM.Step"]
    i0 = int(np.argmax(step == 2))
    t0, delta = r.t[i0], r["driver.steer"][i0]
    assert delta == 0.03
    yaw_rate = r["car.Car.YawRate"]
    assert np.abs(yaw_rate[:i0]).max() < 1e-6, "straight before the step"
    after = (r.t >= t0) & (step == 2)
    v = r["car.Car.v"][after].mean()
    assert np.ptp(r["car.Car.v"][after]) < 0.1, "the driver holds the speed"
    L = bmw["lf"] + bmw["lr"]
    K = understeer_gradient(bmw, dry)
    r_ss = v * delta / (L + K * v**2)  # steady-state yaw-rate gain of the single-track model
    final = after & (r.t > t0 + 4.0)
    rel = np.abs(yaw_rate[final] - r_ss) / r_ss
    assert rel.max() < 0.02, f"steady yaw rate {yaw_rate[final].mean():.5f} vs {r_ss:.5f} rad/s"
    # the response: the linear single-track model with roll, solved by scipy
    f = single_track_with_roll(bmw, dry, v, delta)
    tt = r.t[after] - t0
    sol = solve_ivp(f, (0, tt[-1]), [0, 0, 0, 0], t_eval=tt, rtol=1e-9, atol=1e-12, method="LSODA")
    dev = np.abs(yaw_rate[after] - sol.y[1]) / r_ss
    assert dev.max() < 0.08, f"yaw rate vs the linear model: {dev.max():.1%} of the steady value"
    # well damped, fast: 90 % within 0.3 s, overshoot < 5 %
    rise = tt[int(np.argmax(yaw_rate[after] >= 0.9 * r_ss))]
    assert rise < 0.3 and yaw_rate[after].max() < 1.05 * r_ss
    print(f"\nstep steer {delta} rad at {v:.2f} m/s: yaw rate {yaw_rate[final].mean():.5f} rad/s vs "
          f"v delta/(L + K v^2) = {r_ss:.5f} ({(yaw_rate[final].mean() - r_ss) / r_ss:+.2%}); "
          f"90 % rise {rise:.3f} s; max deviation from the linear model {dev.max():.1%}")
