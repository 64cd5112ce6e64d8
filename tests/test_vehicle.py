"""Vehicle.fmu (lab experiments 6-9, the CarMaker-style virtual vehicle) through fmpy.

Expected values are closed formulas written here from the parameters the test sets: the
coast-down deceleration (aerodynamic drag plus rolling resistance, the spinning wheels adding
4 J / r^2 to the mass), the linear single-track model (axle cornering stiffness B C D Fz of the
lab's dry-tarmac Magic Formula, static axle loads, the tyre's pneumatic trail t0 = 0.03 m),
the steady-state lateral load transfer (roll centres, roll stiffness split) and the stopping
distance of a constant deceleration.
"""

from __future__ import annotations

import math

import fmpy
import fmpy.fmi1
import numpy as np
import pytest
from fmpy.validation import validate_fmu

from conftest import fmu_path

G = 9.81
B, C, D = 10.0, 1.9, 1.0  # the lab manual's dry tarmac
T0 = 0.03  # pneumatic trail at zero slip, m
PRESET = {"Audi_R8": 1, "BMW_5": 2, "Custom": 3}
WHEELS = ("fl", "fr", "rl", "rr")
WHEELS_UP = ("FL", "FR", "RL", "RR")

CARMAKER_OUTPUTS = (
    ["Car.x", "Car.y", "Car.Yaw", "Car.v", "Car.vx", "Car.vy", "Car.ax", "Car.ay",
     "Car.YawRate", "Car.SideSlip", "Car.roll", "Car.rollvel", "Car.pitch", "Car.Distance",
     "Car.WheelLift", "Car.WheelLiftMax"]
    + [f"Car.{q}{w}" for q in ("Fx", "Fy", "Fz") for w in WHEELS]
    + [f"Car.WheelSpd_{w}" for w in WHEELS_UP]
    + [f"Car.LongSlip{w}" for w in WHEELS_UP]
    + [f"Car.SlipAngle{w}" for w in WHEELS_UP]
    + [f"Brake.Trq_{w}_Tot" for w in WHEELS_UP]
)

# a custom car, every number set by the test
CAR = dict(mass=1500.0, Izz=2400.0, Ixx=500.0, Iyy=2200.0, lf=1.2, lr=1.5, track_f=1.55,
           track_r=1.55, h_cg=0.55, h_rc_f=0.05, h_rc_r=0.10, k_roll_f=60000.0,
           k_roll_r=40000.0, c_roll_f=3000.0, c_roll_r=2000.0, k_pitch=200000.0,
           c_pitch=15000.0, r_wheel=0.31, J_wheel=1.0, CdA=0.7, rho_air=1.2, f_roll=0.015,
           roll_steer_f=0.0, roll_steer_r=0.0)


@pytest.fixture(scope="module")
def vehicle_fmu() -> str:
    return str(fmu_path("Vehicle"))


@pytest.fixture(scope="module")
def md(vehicle_fmu):
    return fmpy.read_model_description(vehicle_fmu)


def simulate(fmu, start_values, stop, output, inputs=None, h=1e-3, interval=1e-2):
    return fmpy.simulate_fmu(fmu, fmi_type="CoSimulation", start_values=start_values,
                             stop_time=stop, step_size=h, output_interval=interval,
                             output=list(output), input=inputs)


def input_table(rows, names=("steer", "throttle", "brake")):
    dtype = [("time", np.float64)] + [(n, np.float64) for n in names]
    return np.array([tuple(r) for r in rows], dtype=dtype)


def custom(**extra):
    return dict(CAR, preset=PRESET["Custom"], **extra)


def test_validates_cleanly(vehicle_fmu):
    assert validate_fmu(vehicle_fmu) == []


def test_carmaker_names_and_units(md):
    var = {v.name: v for v in md.modelVariables}
    for name in CARMAKER_OUTPUTS:
        assert name in var, name
        assert var[name].causality == "output", name
    for name, unit in [("steer", "rad"), ("throttle", "1"), ("brake", "1")]:
        assert var[name].causality == "input" and var[name].unit == unit
    assert var["Car.ay"].unit == "m/s2" and var["Car.YawRate"].unit == "rad/s"
    assert var["Car.roll"].unit == "rad" and var["Brake.Trq_FL_Tot"].unit == "N.m"
    assert var["Car.WheelLift"].type == "Integer"
    preset = var["preset"]
    assert preset.causality == "parameter" and preset.type == "Enumeration"
    items = {i.name: int(i.value) for i in preset.declaredType.items}
    assert items == PRESET
    assert {i.name for i in var["surface"].declaredType.items} >= {
        "DryTarmac", "WetTarmac", "Snow", "Ice"}
    assert {i.name for i in var["drive"].declaredType.items} >= {"RWD", "AWD"}
    # outputs that are states have no direct feedthrough
    deps = {u.variable.name: u.dependencies for u in md.outputs}
    assert deps["Car.x"] == [] and deps["Car.roll"] == []
    assert [v.name for v in deps["Brake.Trq_FL_Tot"]] == ["brake"]


def test_coast_down_deceleration_is_drag_plus_rolling_resistance(vehicle_fmu):
    v0 = 30.0
    res = simulate(vehicle_fmu, custom(v0=v0), 1.0, ["Car.vx", "Car.ax", "Car.pitch"])
    t, v, ax = res["time"], res["Car.vx"], res["Car.ax"]
    m, cda, rho, f = CAR["mass"], CAR["CdA"], CAR["rho_air"], CAR["f_roll"]
    m_eff = m + 4 * CAR["J_wheel"] / CAR["r_wheel"] ** 2  # the spinning wheels
    sel = (t >= 0.2) & (t <= 0.8)  # after the tyres' rolling-resistance slip has built up
    resist = 0.5 * rho * cda * v[sel] ** 2 + f * m * G
    np.testing.assert_allclose(-ax[sel], resist / m_eff, rtol=0.01)
    # the plain (0.5 rho CdA v^2 + f_r m g) / m within a few per cent
    np.testing.assert_allclose(-ax[sel], resist / m, rtol=0.04)
    # the speed follows
    assert abs(v[-1] - (v0 - resist.mean() / m_eff * t[-1])) < 0.02
    assert res["Car.pitch"][-1] > 0  # decelerating: nose down


def linear_yaw_rate(steer, v):
    """Steady yaw rate of the linear single-track model: steer = L/R + K ay, ay = v r."""
    m, lf, lr = CAR["mass"], CAR["lf"], CAR["lr"]
    L = lf + lr
    c_f = B * C * D * m * G * lr / L  # axle cornering stiffness, static axle load
    c_r = B * C * D * m * G * lf / L
    K = m / L * ((lr + T0) / c_f - (lf - T0) / c_r)  # tyre trail shifts the force points back
    return steer * v / (L + K * v * v)


def steady_lateral_transfer(ay):
    """Per-axle load transfer (N, inner to outer wheel) in a steady turn (Milliken)."""
    m, lf, lr = CAR["mass"], CAR["lf"], CAR["lr"]
    L = lf + lr
    h_rc = (CAR["h_rc_f"] * lr + CAR["h_rc_r"] * lf) / L
    hp = CAR["h_cg"] - h_rc
    k = CAR["k_roll_f"] + CAR["k_roll_r"]
    roll = m * ay * hp / (k - m * G * hp)
    front = (m * ay * lr / L * CAR["h_rc_f"] + CAR["k_roll_f"] * roll) / CAR["track_f"]
    rear = (m * ay * lf / L * CAR["h_rc_r"] + CAR["k_roll_r"] * roll) / CAR["track_r"]
    return roll, front, rear


def test_step_steer_settles_on_the_linear_single_track_model(vehicle_fmu):
    steer, v0 = 0.03, 20.0
    inputs = input_table([(0, 0, 0, 0), (0.5, 0, 0, 0), (0.5, steer, 0, 0), (6, steer, 0, 0)])
    out = ["Car.v", "Car.YawRate", "Car.ay", "Car.roll", "Car.WheelLift", "Car.y"] + [
        f"Car.Fz{w}" for w in WHEELS]
    res = simulate(vehicle_fmu, custom(v0=v0), 6.0, out, inputs=inputs)
    t = res["time"]
    fz = np.stack([res[f"Car.Fz{w}"] for w in WHEELS])
    np.testing.assert_allclose(fz.sum(axis=0), CAR["mass"] * G, rtol=1e-9)
    before = t < 0.5
    assert np.all(res["Car.YawRate"][before] == 0)
    late = t >= 4.0  # settled (the speed falls slowly while coasting: quasi-steady)
    v, r, ay = res["Car.v"][late], res["Car.YawRate"][late], res["Car.ay"][late]
    np.testing.assert_allclose(r, linear_yaw_rate(steer, v), rtol=0.03)
    np.testing.assert_allclose(ay, v * r, rtol=0.03)  # ay = v^2 / R
    assert 1.0 < ay.min() and ay.max() < 0.4 * G
    # roll and load transfer: left turn, the right (outer) wheels carry more
    roll, front, rear = steady_lateral_transfer(ay)
    np.testing.assert_allclose(res["Car.roll"][late], roll, rtol=0.05)
    np.testing.assert_allclose((fz[1] - fz[0])[late] / 2, front, rtol=0.05)
    np.testing.assert_allclose((fz[3] - fz[2])[late] / 2, rear, rtol=0.05)
    assert np.all(res["Car.WheelLift"] == 0)
    assert res["Car.y"][-1] > 0


def test_r8_full_braking_stops_and_stays_stopped(vehicle_fmu):
    v0 = 30.0
    inputs = input_table([(0, 0, 0, 1), (8, 0, 0, 1)])
    out = ["Car.v", "Car.x", "Car.ax"] + [f"Car.WheelSpd_{w}" for w in WHEELS_UP] + [
        f"Brake.Trq_{w}_Tot" for w in WHEELS_UP]
    res = simulate(vehicle_fmu, dict(preset=PRESET["Audi_R8"], v0=v0), 8.0, out,
                   inputs=inputs, interval=1e-3)
    t, v, x = res["time"], res["Car.v"], res["Car.x"]
    stopped = np.nonzero(v == 0)[0]
    assert stopped.size, "the car stops"
    i = stopped[0]
    assert np.all(v[i:] == 0) and np.all(x[i:] == x[i]), "stays stopped"
    for w in WHEELS_UP:
        assert res[f"Car.WheelSpd_{w}"].min() >= 0.0
    a_mean = v0 / t[i]
    assert a_mean <= D * G
    assert abs(x[i] - v0**2 / (2 * a_mean)) < 0.1 * v0**2 / (2 * a_mean)
    # the documented R8 data set: 7900 N m at full pedal, 62 % on the front axle
    trq = {w: res[f"Brake.Trq_{w}_Tot"][0] for w in WHEELS_UP}
    assert math.isclose(sum(trq.values()), 7900.0, rel_tol=1e-12)
    assert math.isclose(trq["FL"] + trq["FR"], 0.62 * 7900.0, rel_tol=1e-12)


@pytest.mark.parametrize("name,value", [("mass", -1500.0), ("h_rc_f", 0.9), ("J_wheel", 0.0)])
def test_invalid_parameters_are_refused(vehicle_fmu, name, value, capsys):
    # fmpy's default logger prints the FMU's messages. (Not a custom logger: fmpy keeps one
    # process-wide pointer to the last logger given to it, and a later FMU's message would
    # call this test's logger after it is gone.)
    with pytest.raises(fmpy.fmi1.FMICallException):
        fmpy.simulate_fmu(vehicle_fmu, start_values=custom(**{name: value}), stop_time=0.1)
    logged = capsys.readouterr().out
    assert f"fmi2ExitInitializationMode: {name} = " in logged, logged
