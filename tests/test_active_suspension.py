"""Lab experiment 10, active suspension: ActiveSuspension.fmu (the plant) and
SuspensionController.fmu (full-state feedback), alone in fmpy and together in the
systems/exp10_active_suspension*.ssp runs of cosim.

Independent references: the state-space matrices written out below from the equations of
motion, scipy.linalg.expm (plant responses), scipy.linalg.solve_continuous_are and
python-control's lqr (LQR gains), numpy eigenvalues, scipy.signal.place_poles and
python-control's acker (pole placement)."""

from __future__ import annotations

import math

import control
import fmpy
import numpy as np
import pytest
import scipy.linalg as sla
import scipy.signal as ss
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from conftest import fmu_path
from cosim_helpers import check_ok, lab_system, run_cosim, run_lab

PLANT = "ActiveSuspension"
CTRL = "SuspensionController"
# defaults: the Quanser ASE's order of magnitude quoted in issue 6
QUANSER = dict(Ms=2.45, Mus=1.0, Ks=900.0, Kus=2500.0, Bs=7.5, Bus=5.0)
OTHER_PLANTS = [
    dict(Ms=3.0, Mus=0.8, Ks=1200.0, Kus=3000.0, Bs=0.0, Bus=0.0),  # undamped
    dict(Ms=250.0, Mus=35.0, Ks=20000.0, Kus=150000.0, Bs=1500.0, Bus=10.0),  # a car's corner
    dict(Ms=2.0, Mus=0.7, Ks=800.0, Kus=3000.0, Bs=6.0, Bus=4.0),
]
MODE = {"Off": 1, "ManualGain": 2, "PolePlacement": 3, "LQR": 4}
LQR_DEFAULT = dict(q=(100.0, 100.0, 100.0, 1.0), R=0.01)
POLES_DEFAULT = [-10 + 55j, -10 - 55j, -15 + 15j, -15 - 15j]
MANUAL_DEFAULT = (5.5, 93.0, -44.0, 3.7)
STATES = ["x1", "x2", "x3", "x4"]
GAINS = ["K1", "K2", "K3", "K4"]
POLE_VARS = [f"pole{i}_{part}" for i in range(1, 5) for part in ("re", "im")]


def state_space(Ms, Mus, Ks, Kus, Bs, Bus):
    """x = [zs - zus, zs', zus - zr, zus'], u = [zr', Fc], from
    Ms zs'' = -Ks (zs - zus) - Bs (zs' - zus') + Fc,
    Mus zus'' = Ks (zs - zus) + Bs (zs' - zus') - Kus (zus - zr) - Bus (zus' - zr') - Fc."""
    A = np.array([
        [0.0, 1.0, 0.0, -1.0],
        [-Ks / Ms, -Bs / Ms, 0.0, Bs / Ms],
        [0.0, 0.0, 0.0, 1.0],
        [Ks / Mus, Bs / Mus, -Kus / Mus, -(Bs + Bus) / Mus],
    ])
    B = np.array([[0.0, 0.0], [0.0, 1.0 / Ms], [-1.0, 0.0], [Bus / Mus, -1.0 / Mus]])
    return A, B


# ------------------------------------------------------------------ FMU access

class Slave:
    """An FMU extracted once; `init(start)` gives an initialized FMU2Slave."""

    def __init__(self, name, tmp_path_factory):
        self.path = str(fmu_path(name))
        self.md = fmpy.read_model_description(self.path)
        self.dir = fmpy.extract(self.path, unzipdir=str(tmp_path_factory.mktemp(name)))
        self.var = {v.name: v for v in self.md.modelVariables}
        self.live = []

    def instantiate(self):
        fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                        modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName="t")
        fmu.instantiate()
        self.live.append(fmu)
        return fmu

    def set(self, fmu, values: dict):
        for name, value in values.items():
            v = self.var[name]
            if v.type in ("Integer", "Enumeration"):
                fmu.setInteger([v.valueReference], [int(value)])
            else:
                fmu.setReal([v.valueReference], [float(value)])

    def init(self, start: dict):
        fmu = self.instantiate()
        fmu.setupExperiment(startTime=0.0)
        self.set(fmu, start)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        return fmu

    def get(self, fmu, names):
        return np.array(fmu.getReal([self.var[n].valueReference for n in names]))

    def close(self):
        for fmu in self.live:
            try:
                fmu.freeInstance()
            except Exception:  # noqa: BLE001 - an instance in the error state is still freed
                pass
        self.live.clear()


@pytest.fixture(scope="module")
def plant(tmp_path_factory):
    s = Slave(PLANT, tmp_path_factory)
    yield s
    s.close()


@pytest.fixture(scope="module")
def ctrl(tmp_path_factory):
    s = Slave(CTRL, tmp_path_factory)
    yield s
    s.close()


def controller_start(plant_params=None, mode="LQR", q=None, R=None, poles=None, manual=None, **extra):
    start = {"mode": MODE[mode], **(plant_params or {}), **extra}
    if q is not None:
        start.update({f"q{i + 1}": v for i, v in enumerate(q)})
    if R is not None:
        start["R"] = R
    if poles is not None:
        for i, p in enumerate(poles):
            start[f"p{i + 1}_re"] = complex(p).real
            start[f"p{i + 1}_im"] = complex(p).imag
    if manual is not None:
        start.update({f"K{i + 1}_manual": v for i, v in enumerate(manual)})
    return start


def design(ctrl, **kw):
    """K and the closed-loop poles the controller FMU reports."""
    fmu = ctrl.init(controller_start(**kw))
    k = ctrl.get(fmu, GAINS)
    p = ctrl.get(fmu, POLE_VARS)
    return k, p[0::2] + 1j * p[1::2]


def rel_err(got, want) -> float:
    return float(np.max(np.abs(np.asarray(got) - np.asarray(want))) / np.max(np.abs(want)))


def assert_same_poles(got, want, tol, label):
    """Each wanted pole has a distinct computed pole within tol * |pole|."""
    got = list(got)
    for w in want:
        j = int(np.argmin([abs(g - w) for g in got]))
        assert abs(got[j] - w) <= tol * abs(w), f"{label}: pole {w} not placed (closest {got[j]}); all {got}"
        got.pop(j)


# ------------------------------------------------------------------ standard conformance

@pytest.mark.parametrize("name", [PLANT, CTRL])
def test_fmpy_validate(name):
    problems = validate_fmu(str(fmu_path(name)))
    assert not problems, "\n".join(problems)


def test_interface():
    md = fmpy.read_model_description(str(fmu_path(PLANT)))
    var = {v.name: v for v in md.modelVariables}
    for n in ["zr", "zr_dot", "Fc"]:
        assert var[n].causality == "input"
    # direct feedthrough: the input dependencies (the continuous states are listed too, for ME)
    outputs = {o.variable.name: {d.name for d in o.dependencies if d.causality == "input"} for o in md.outputs}
    assert outputs == {"x1": set(), "x2": set(), "x3": {"zr"}, "x4": set(), "zs": set(), "zus": set(),
                       "acc_s": {"Fc"}}
    states = {d.variable.derivative.name for d in md.derivatives}
    assert states == {"zs", "zus", "x2", "x4"}
    for n, v in QUANSER.items():
        assert var[n].causality == "parameter" and float(var[n].start) == v
    names = [f"A{i}{j}" for i in range(1, 5) for j in range(1, 5)] + [f"B{i}{j}" for i in range(1, 5) for j in (1, 2)]
    assert all(var[n].causality == "calculatedParameter" for n in names)

    md = fmpy.read_model_description(str(fmu_path(CTRL)))
    var = {v.name: v for v in md.modelVariables}
    outputs = {o.variable.name: {d.name for d in o.dependencies} for o in md.outputs}
    assert outputs == {"Fc": set(STATES)}
    assert var["mode"].type == "Enumeration" and int(var["mode"].start) == MODE["LQR"]
    items = {i.name: int(i.value) for i in var["mode"].declaredType.items}
    assert items == MODE
    for n in GAINS + POLE_VARS:
        assert var[n].causality == "calculatedParameter", n
    for n in ["K1_manual", "q1", "R", "p1_re", "p1_im", "Fc_max", "actuator_gain", *QUANSER]:
        assert var[n].causality == "parameter", n


# ------------------------------------------------------------------ the plant

@pytest.mark.parametrize("params", [QUANSER] + OTHER_PLANTS)
def test_plant_matrices_are_the_calculated_parameters(plant, params):
    fmu = plant.init(params)
    A, B = state_space(**params)
    got_a = plant.get(fmu, [f"A{i}{j}" for i in range(1, 5) for j in range(1, 5)]).reshape(4, 4)
    got_b = plant.get(fmu, [f"B{i}{j}" for i in range(1, 5) for j in (1, 2)]).reshape(4, 2)
    assert np.allclose(got_a, A, rtol=1e-15, atol=0), got_a
    assert np.allclose(got_b, B, rtol=1e-15, atol=0), got_b


def plant_run(params, start, stop=3.0, dt=1e-3, input=None):
    res = fmpy.simulate_fmu(str(fmu_path(PLANT)), fmi_type="CoSimulation", stop_time=stop, output_interval=dt,
                            start_values={**params, **start}, input=input,
                            output=STATES + ["zs", "zus", "acc_s"])
    n = int(round(stop / dt))
    assert len(res) == n + 1
    return res


FREE_CASES = {
    "travel": (QUANSER, (0.01, 0.0, 0.0, 0.0)),
    "body_velocity": (QUANSER, (0.0, 0.2, 0.0, 0.0)),
    "mixed": (QUANSER, (0.004, -0.05, 0.002, 0.3)),
    "undamped": (OTHER_PLANTS[0], (0.01, 0.0, -0.003, 0.0)),
    "car": (OTHER_PLANTS[1], (0.02, 0.1, 0.005, -0.2)),
}


@pytest.mark.parametrize("case", list(FREE_CASES))
def test_free_response_is_the_matrix_exponential_solution(plant, case):
    params, x0 = FREE_CASES[case]
    res = plant_run(params, {f"x{i + 1}_0": v for i, v in enumerate(x0)})
    A, _ = state_space(**params)
    t = res["time"]
    ref = np.array([sla.expm(A * ti) @ np.array(x0) for ti in t])
    got = np.column_stack([res[n] for n in STATES])
    err = float(np.max(np.abs(got - ref)))
    print(f"\n[{case}] free response: max |x - expm(A t) x0| = {err:.2e}")
    assert err < 1e-6
    assert np.allclose(res["x1"], res["zs"] - res["zus"], rtol=0, atol=1e-15)
    assert np.allclose(res["x3"], res["zus"], rtol=0, atol=0)  # zr = 0
    # acc_s is the second row of A x (Fc = 0)
    assert np.allclose(res["acc_s"], got @ A[1], rtol=0, atol=1e-9)


@pytest.mark.parametrize("fc", [2.0, -7.5])
def test_constant_force_response_is_exact(fc):
    res = plant_run(QUANSER, {"Fc": fc})
    A, B = state_space(**QUANSER)
    M = np.zeros((5, 5))
    M[:4, :4] = A
    M[:4, 4] = B[:, 1] * fc
    ref = np.array([sla.expm(M * ti)[:4, 4] for ti in res["time"]])
    got = np.column_stack([res[n] for n in STATES])
    err = float(np.max(np.abs(got - ref)))
    print(f"\n[Fc = {fc}] forced response error {err:.2e}")
    assert err < 1e-6
    # positive Fc pushes body and tyre apart: the body starts to rise, the suspension extends
    assert res["acc_s"][0] == pytest.approx(fc / QUANSER["Ms"], rel=1e-12)
    assert np.sign(res["x1"][10]) == np.sign(fc)


# ------------------------------------------------------------------ LQR

LQR_CASES = [
    ("defaults", QUANSER, LQR_DEFAULT["q"], LQR_DEFAULT["R"], 1.0),
    ("unit_weights", QUANSER, (1.0, 1.0, 1.0, 1.0), 1.0, 1.0),
    ("skyhook", QUANSER, (0.0, 1e4, 0.0, 0.0), 0.1, 1.0),
    ("travel_and_tyre", QUANSER, (1e6, 0.0, 1e5, 0.0), 1e-3, 1.0),
    ("quanser_like", QUANSER, (450.0, 30.0, 5.0, 0.01), 0.01, 1.0),
    ("half_actuator", QUANSER, LQR_DEFAULT["q"], LQR_DEFAULT["R"], 0.5),
    ("undamped_plant", OTHER_PLANTS[0], LQR_DEFAULT["q"], LQR_DEFAULT["R"], 1.0),
    ("car_corner", OTHER_PLANTS[1], (1e4, 1e3, 1e5, 10.0), 1e-4, 1.0),
    ("other_plant", OTHER_PLANTS[2], (10.0, 100.0, 100.0, 1.0), 0.005, 1.0),
]


@pytest.mark.parametrize("case", LQR_CASES, ids=[c[0] for c in LQR_CASES])
def test_lqr_gain_matches_scipy_and_python_control(ctrl, case):
    label, params, q, R, gain = case
    k, poles = design(ctrl, plant_params=params, mode="LQR", q=q, R=R, actuator_gain=gain)
    A, B = state_space(**params)
    b = B[:, [1]] * gain
    X = sla.solve_continuous_are(A, b, np.diag(q), np.array([[R]]))
    k_scipy = (b.T @ X / R).ravel()
    k_pc, _, _ = control.lqr(A, b, np.diag(q), R)
    e_scipy = rel_err(k, k_scipy)
    e_pc = rel_err(k, np.asarray(k_pc).ravel())
    print(f"\n[{label}] K = {k}; relative difference to scipy {e_scipy:.1e}, to python-control {e_pc:.1e}")
    assert e_scipy < 1e-6 and e_pc < 1e-6
    # the reported poles are those of A - bK, all stable
    ev = np.linalg.eigvals(A - b @ k[None, :])
    assert_same_poles(poles, ev, 1e-9, label)
    assert np.all(poles.real < 0)


def test_default_lqr_figures(ctrl):
    """The figures the documentation states for the defaults."""
    k, poles = design(ctrl)
    assert np.allclose(k, [5.539, 93.30, -43.74, 3.723], rtol=6e-4, atol=0), k
    assert_same_poles(poles, [-9.20 + 55.38j, -9.20 - 55.38j, -15.76 + 6.70j, -15.76 - 6.70j], 1e-3, "defaults")
    # sorted: real part descending, positive imaginary part first
    assert poles[0].imag > 0 and poles[1] == np.conj(poles[0]) and poles[0].real >= poles[2].real


# ------------------------------------------------------------------ pole placement

PLACE_CASES = [
    ("defaults", QUANSER, None),
    ("real", QUANSER, [-5, -20, -40, -80]),
    ("mixed", QUANSER, [-30, -2 + 17j, -2 - 17j, -12]),
    ("fast", QUANSER, [-50 + 80j, -50 - 80j, -60 + 20j, -60 - 20j]),
    ("car_corner", OTHER_PLANTS[1], [-3 + 6j, -3 - 6j, -20 + 60j, -20 - 60j]),
    ("undamped_plant", OTHER_PLANTS[0], [-8 + 19j, -8 - 19j, -12 + 60j, -12 - 60j]),
]


@pytest.mark.parametrize("case", PLACE_CASES, ids=[c[0] for c in PLACE_CASES])
def test_pole_placement_puts_the_eigenvalues_where_asked(ctrl, case):
    label, params, want = case
    k, poles = design(ctrl, plant_params=params, mode="PolePlacement", poles=want)
    want = POLES_DEFAULT if want is None else [complex(p) for p in want]
    A, B = state_space(**params)
    b = B[:, [1]]
    ev = np.linalg.eigvals(A - b @ k[None, :])
    err = max(min(abs(e - w) for e in ev) / abs(w) for w in want)
    print(f"\n[{label}] K = {k}; largest relative pole error {err:.1e}")
    assert_same_poles(ev, want, 1e-6, label)
    assert_same_poles(poles, want, 1e-6, label + " (reported)")
    k_scipy = ss.place_poles(A, b, want).gain_matrix.ravel()
    k_acker = np.asarray(control.acker(A, b, want)).ravel()
    print(f"[{label}] relative difference of K to scipy place_poles {rel_err(k, k_scipy):.1e}, "
          f"to python-control acker {rel_err(k, k_acker):.1e}")
    assert rel_err(k, k_scipy) < 1e-6
    assert rel_err(k, k_acker) < 1e-6


def test_repeated_poles_are_placed(ctrl):
    want = [-20, -20, -30 + 5j, -30 - 5j]
    k, _ = design(ctrl, mode="PolePlacement", poles=want)
    A, B = state_space(**QUANSER)
    k_acker = np.asarray(control.acker(A, B[:, [1]], want)).ravel()
    assert rel_err(k, k_acker) < 1e-6, (k, k_acker)
    # (A - bK + 20 I)^2 (A - bK - p)(A - bK - conj p) = 0 (Cayley-Hamilton)
    Acl = A - B[:, [1]] @ k[None, :]
    I = np.eye(4)
    Z = (Acl + 20 * I) @ (Acl + 20 * I) @ (Acl @ Acl + 60 * Acl + 925 * I)
    assert np.max(np.abs(Z)) < 1e-6 * 20 ** 2 * 925


# ------------------------------------------------------------------ manual and off

def test_manual_gain_and_off(ctrl):
    k, poles = design(ctrl, mode="ManualGain", manual=(4.0, 80.0, -30.0, 2.0))
    assert list(k) == [4.0, 80.0, -30.0, 2.0]
    A, B = state_space(**QUANSER)
    assert_same_poles(poles, np.linalg.eigvals(A - B[:, [1]] @ k[None, :]), 1e-9, "manual")
    k, poles = design(ctrl, mode="Off")
    assert list(k) == [0.0] * 4
    assert_same_poles(poles, np.linalg.eigvals(A), 1e-9, "open loop")


def test_controller_simulates_in_fmpy():
    """Fc = -K x for an input table of states, with the force limit."""
    t = np.linspace(0.0, 1.0, 101)
    x = np.column_stack([0.01 * np.sin(7 * t), 0.3 * np.cos(5 * t), 0.005 * np.sin(11 * t), -0.4 * t])
    signals = np.array([tuple([ti, *xi]) for ti, xi in zip(t, x)],
                       dtype=[("time", float)] + [(n, float) for n in STATES])
    res = fmpy.simulate_fmu(str(fmu_path(CTRL)), fmi_type="CoSimulation", stop_time=1.0, output_interval=1e-2,
                            start_values={"mode": MODE["ManualGain"], "Fc_max": 20.0}, input=signals,
                            output=STATES + ["Fc"])
    got_x = np.column_stack([res[n] for n in STATES])
    want = np.clip(-(got_x @ np.array(MANUAL_DEFAULT)), -20.0, 20.0)
    assert np.allclose(res["Fc"], want, rtol=0, atol=1e-12)
    assert np.any(np.abs(res["Fc"]) == 20.0), "the limit was never reached"


# ------------------------------------------------------------------ refused designs

def init_error(slave, capsys, start) -> str:
    fmu = slave.instantiate()
    fmu.setupExperiment(startTime=0.0)
    slave.set(fmu, start)
    capsys.readouterr()
    with pytest.raises(FMICallException):
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
    return capsys.readouterr().out  # fmpy's default logger prints the FMU's messages


@pytest.mark.parametrize("mode", ["LQR", "PolePlacement"])
def test_actuator_without_authority_is_uncontrollable(ctrl, capsys, mode):
    """B = 0 through actuator_gain = 0: fmi2Error with the reason."""
    logged = init_error(ctrl, capsys, controller_start(mode=mode, actuator_gain=0.0))
    assert f"{mode} design: uncontrollable:" in logged, logged
    assert "actuator_gain = 0" in logged, logged


@pytest.mark.parametrize("start,message", [
    (dict(mode="LQR", R=0.0), "R = 0 is invalid"),
    (dict(mode="LQR", R=-1.0), "R = -1 is invalid"),
    (dict(mode="LQR", q=(1.0, -1.0, 1.0, 1.0)), "q2 = -1 is invalid: Q = diag(q1..q4) must be positive semidefinite"),
    (dict(mode="PolePlacement", poles=[-10 + 55j, -10 + 55j, -15 + 15j, -15 - 15j]), "conjugate pairs"),
    (dict(mode="PolePlacement", poles=[-10 + 55j, -10 - 55j, 2, -15]), "unstable design"),
    (dict(mode="ManualGain", manual=(-2000.0, 93.0, -44.0, 3.7)), "ManualGain design: unstable design"),
    (dict(mode="LQR", plant_params=dict(Ms=0.0)), "Ms = 0 kg is invalid"),
], ids=["R0", "Rneg", "Qneg", "not_conjugate", "unstable_pole", "unstable_manual", "bad_mass"])
def test_bad_designs_are_refused_by_name(ctrl, capsys, start, message):
    logged = init_error(ctrl, capsys, controller_start(**start))
    assert message in logged, logged


def test_invalid_plant_parameter_is_refused_by_name(plant, capsys):
    logged = init_error(plant, capsys, {"Kus": 0.0})
    assert "Kus = 0 N/m is invalid" in logged, logged


# ------------------------------------------------------------------ the lab systems (cosim)

def rms(v) -> float:
    return float(np.sqrt(np.mean(np.square(v))))


@pytest.mark.parametrize("name,max_ratio", [
    ("exp10_active_suspension", 0.35),         # LQR defaults: 10.53 -> 3.22 m/s2
    ("exp10_active_suspension_manual", 0.35),  # about the same gain
    ("exp10_active_suspension_poles", 0.40),   # poles -10 +- 55j, -15 +- 15j: 10.53 -> 3.55 m/s2
])
def test_active_suspension_improves_ride(cosim, tmp_path, name, max_ratio):
    r = run_lab(lab_system(name), tmp_path)
    t = r.time
    assert t[-1] == pytest.approx(5.0) and len(t) == 5001
    # the road: a 3 Hz square between 0 and 0.02 m (the manual's +-0.01 m, offset), flat before 1/6 s
    zr = r["road.zr"]
    assert set(np.unique(zr)) == {0.0, 0.02}
    edges = t[1:][np.diff(zr) != 0]
    assert edges[0] == pytest.approx(1 / 6, abs=1.5e-3)
    assert np.allclose(np.diff(edges), 1 / 6, atol=1.5e-3)
    passive, active = rms(r["passive.acc_s"]), rms(r["active.acc_s"])
    t3p, t3a = rms(r["passive.x3"]), rms(r["active.x3"])
    t1p, t1a = rms(r["passive.x1"]), rms(r["active.x1"])
    print(f"\n[{name}] RMS acc_s passive {passive:.3f} m/s2, active {active:.3f} m/s2 "
          f"({100 * (1 - active / passive):.0f} % less); RMS tyre deflection {1e3 * t3p:.2f} -> {1e3 * t3a:.2f} mm; "
          f"RMS suspension travel {1e3 * t1p:.2f} -> {1e3 * t1a:.2f} mm; max |Fc| {np.max(np.abs(r['controller.Fc'])):.2f} N")
    assert active < max_ratio * passive
    assert t3a < 1.05 * t3p, "the tyre deflection got worse"
    assert t1a < t1p
    # both plants see the same road and start at rest
    assert np.all(r["passive.x1"][t < 1 / 6 - 1e-3] == 0.0)


def test_closed_loop_is_stable_in_the_co_simulation(cosim, tmp_path):
    """Flat road, both plants released from a deflected suspension: the LQR loop (sampled at the
    1 ms communication step) decays much faster than the passive plant."""
    r = run_lab(lab_system("exp10_active_suspension"), tmp_path, "--set", "road.profile=6",
                   "--set", "passive.x1_0=0.01", "--set", "active.x1_0=0.01",
                   "--record", "*.x1", "--record", "*.x3", "--record", "controller.pole*", "--record", "controller.K*")
    t = r.time
    late = t > 2.5
    env_p = np.max(np.abs(r["passive.x1"][late]))
    env_a = np.max(np.abs(r["active.x1"][late]))
    print(f"\nafter 2.5 s: max |x1| passive {env_p:.2e} m, active {env_a:.2e} m")
    assert env_a < 1e-8 and env_a < 1e-3 * env_p
    assert all(r[f"controller.pole{i}_re"][0] < 0 for i in range(1, 5))
    # the decay rate is the slowest closed-loop pole's: |x1| ~ exp(re t)
    slowest = max(r[f"controller.pole{i}_re"][0] for i in range(1, 5))
    assert env_a < 0.05 * math.exp(slowest * 2.5)


def test_off_mode_gives_exactly_the_uncontrolled_response(cosim, tmp_path):
    r = run_lab(lab_system("exp10_active_suspension"), tmp_path, "--set", "controller.mode=1")
    for v in ["x1", "x2", "x3", "x4", "zs", "zus", "acc_s"]:
        assert r.raw(f"active.{v}") == r.raw(f"passive.{v}"), v
    assert set(r.raw("controller.Fc")) == {"0.0"} or set(r["controller.Fc"]) == {0.0}
    assert np.max(np.abs(r["passive.acc_s"])) > 1.0  # the road does excite it


def test_plot_command_pairs_uncontrolled_and_active(cosim, tmp_path):
    r = run_lab(lab_system("exp10_active_suspension"), tmp_path)
    for glob, pair in [("acc_s", "acc_s"), ("x3", "x3"), ("x1", "x1")]:
        matching = [c for c in r.columns if c.split(".", 1)[1] == pair]
        assert sorted(matching) == [f"active.{pair}", f"passive.{pair}"], (glob, matching)
    png = tmp_path / "exp10.png"
    check_ok(run_cosim(["plot", r.path, "--panel", "*.acc_s", "--panel", "*.x3", "--panel", "*.x1", "-o", png]))
    assert png.is_file() and png.stat().st_size > 10_000
