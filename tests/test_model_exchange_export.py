"""The Model Exchange interface of the continuous lab FMUs (MassSpringDamper, QuarterCar,
ActiveSuspension, Derivative), integrated by fmpy's CVODE: equal to the closed forms and to
the same FMU run as Co-Simulation within 1e-6, as FMI 2.0 and as FMI 3.0 FMUs. The other FMUs stay Co-Simulation only and
refuse fmi2ModelExchange.

The closed forms: tests/reference_models.py (MSD, quarter car) and, for the active
suspension, the exact solution of Newton's equations for constant inputs (matrix
exponential), for the Derivative block the first-order lag's exponential."""

from __future__ import annotations

import ctypes

import fmpy
import numpy as np
import pytest
import scipy.linalg as sla

import fmi2_ctypes as fmi2
import reference_models as ref
from conftest import BUILD_HINT, FMU_DIR, all_fmus, fmu_path

ME_MODELS = ["MassSpringDamper", "QuarterCar", "ActiveSuspension", "Derivative"]
TOL = 1e-6
RTOL = 1e-10  # CVODE's relative tolerance (fmpy sets atol = rtol * nominal)


@pytest.fixture(params=["2.0", "3.0"])
def version(request):
    """Each closed-form case through the FMI 2.0 FMU and through the FMI 3.0 one (the same
    declaration exports both)."""
    return request.param


def path_of(name, version):
    if version == "2.0":
        return fmu_path(name)
    path = FMU_DIR / "fmi3" / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(f"FMU not found: {path}\n{BUILD_HINT}", pytrace=False)
    return path


def simulate(name, fmi_type, stop, dt, start_values, output, version="2.0"):
    res = fmpy.simulate_fmu(str(path_of(name, version)), fmi_type=fmi_type, start_time=0.0, stop_time=stop,
                            output_interval=dt, start_values=dict(start_values), output=list(output),
                            solver="CVode", relative_tolerance=RTOL)
    n = int(round(stop / dt))
    assert len(res) == n + 1, f"{name} {fmi_type}: expected {n + 1} rows, got {len(res)}"
    assert np.allclose(res["time"], np.arange(n + 1) * dt, rtol=0, atol=1e-9 * stop)
    return res


def max_err(res, want):
    return {k: float(np.max(np.abs(res[k] - v))) for k, v in want.items()}


def check_me_against(name, stop, dt, start, want, scale=None, version="2.0"):
    """ME by CVODE against the closed form `want` (name -> array) and against CS, both of
    FMI `version`."""
    scale = scale or {}
    me = simulate(name, "ModelExchange", stop, dt, start, want, version)
    cs = simulate(name, "CoSimulation", stop, dt, start, want, version)
    name = f"{name} FMI {version}"  # in the messages
    errors = []
    for label, res in (("ME", me), ("CS", cs)):
        for k, e in max_err(res, {k: np.asarray(v) for k, v in want.items()}).items():
            tol = TOL * scale.get(k, 1.0)
            print(f"[{name} {label}] {k}: max |err| vs closed form {e:.2e} (tol {tol:.0e})")
            if not e < tol:
                errors.append(f"{label} {k}: {e:.3e} vs closed form")
    for k in want:
        e = float(np.max(np.abs(me[k] - cs[k])))
        tol = TOL * scale.get(k, 1.0)
        print(f"[{name}] {k}: max |ME - CS| {e:.2e}")
        if not e < tol:
            errors.append(f"ME vs CS {k}: {e:.3e}")
    assert not errors, f"{name}:\n" + "\n".join(errors)


@pytest.mark.parametrize("c", [1000.0, 15000.0])
def test_mass_spring_damper_me_base_step(c, version):
    t = np.arange(2001) * 1e-3
    x, v, a = ref.msd_step(t, 0.05, ref.MSD_LAB["m"], ref.MSD_LAB["k"], c)
    check_me_against("MassSpringDamper", 2.0, 1e-3, {"x_base": 0.05, "c": c},
                     {"x": x, "v": v, "a": a}, scale={"a": 100.0}, version=version)


def test_mass_spring_damper_me_initial_deviation(version):
    t = np.arange(2001) * 1e-3
    p = ref.MSD_LAB
    x, v, a = ref.msd_response(t, p["m"], p["k"], p["c"], x0=0.02, v0=-0.3)
    check_me_against("MassSpringDamper", 2.0, 1e-3, {"x0": 0.02, "v0": -0.3},
                     {"x": x, "v": v, "a": a}, scale={"a": 100.0}, version=version)


@pytest.mark.parametrize("u,x0", [((0.05, 0.0), (0.0, 0.0, 0.0, 0.0)),
                                  ((0.02, -0.3), (0.01, -0.1, 0.005, 0.3))])
def test_quarter_car_me_constant_road(u, x0, version):
    t = np.arange(2001) * 1e-3
    want = ref.qc_constant_input(t, u, x0=x0, **ref.QC_LAB)
    start = {"zr": u[0], "zr_dot": u[1], "zs0": x0[0], "vs0": x0[1], "zu0": x0[2], "vu0": x0[3]}
    outs = ["zs", "zu", "vs", "vu", "acc_s", "acc_u", "susp_travel"]
    check_me_against("QuarterCar", 2.0, 1e-3, start, {k: want[k] for k in outs},
                     scale={"acc_s": 100.0, "acc_u": 1000.0}, version=version)


def ase_closed_form(t, zr, fc, Ms=2.45, Mus=1.0, Ks=900.0, Kus=2500.0, Bs=7.5, Bus=5.0):
    """y = [zs, zs', zus, zus'] from rest at static equilibrium, zr and Fc constant from t = 0
    (zr' = 0): Newton on each mass, solved by the augmented matrix exponential."""
    A = np.array([[0, 1, 0, 0],
                  [-Ks / Ms, -Bs / Ms, Ks / Ms, Bs / Ms],
                  [0, 0, 0, 1],
                  [Ks / Mus, Bs / Mus, -(Ks + Kus) / Mus, -(Bs + Bus) / Mus]])
    b = np.array([0, fc / Ms, 0, (Kus * zr - fc) / Mus])
    M = np.zeros((5, 5))
    M[:4, :4] = A
    M[:4, 4] = b
    # the initial state: zus = zr + x3_0 = zr, zs = zus + x1_0 = zr (x*_0 = 0)
    y0 = np.array([zr, 0.0, zr, 0.0, 1.0])
    ys = np.array([(sla.expm(M * ti) @ y0)[:4] for ti in t])
    return ys


def test_active_suspension_me_road_step_and_force(version):
    t = np.arange(1001) * 2e-3
    zr, fc = 0.01, 2.0
    y = ase_closed_form(t, zr, fc)
    want = {"zs": y[:, 0], "x2": y[:, 1], "zus": y[:, 2], "x4": y[:, 3],
            "x1": y[:, 0] - y[:, 2], "x3": y[:, 2] - zr}
    check_me_against("ActiveSuspension", 2.0, 2e-3, {"zr": zr, "Fc": fc}, want, version=version)


def test_derivative_me_lag_from_an_initial_state(version):
    k, T, U = 2.0, 0.05, 0.7
    t = np.arange(501) * 1e-3
    # initType InitialState (3), x_start = 0, u = U held: x = U (1 - e^(-t/T)), y = k U/T e^(-t/T)
    want = {"x": U * (1 - np.exp(-t / T)), "y": k * U / T * np.exp(-t / T)}
    start = {"k": k, "T": T, "initType": 3, "x_start": 0.0, "u": U}
    check_me_against("Derivative", 0.5, 1e-3, start, want, scale={"y": 10.0}, version=version)


def test_only_the_continuous_models_declare_model_exchange():
    names = {p.stem for p in all_fmus()}
    assert set(ME_MODELS) <= names
    for path in all_fmus():
        md = fmpy.read_model_description(str(path), validate=True)
        if path.stem in ME_MODELS:
            me = md.modelExchange
            assert me is not None, f"{path.stem}: no <ModelExchange>"
            assert me.modelIdentifier == md.coSimulation.modelIdentifier
            # each state and its derivative are ScalarVariables; derivative= names the state
            assert md.derivatives, f"{path.stem}: no ModelStructure/Derivatives"
            for d in md.derivatives:
                state = d.variable.derivative
                assert state is not None and state.variability == "continuous"
            assert md.numberOfEventIndicators == 0
        else:
            assert md.modelExchange is None, f"{path.stem} declares ModelExchange"


def _instantiate(raw, kind):
    cb = fmi2.Callbacks()
    c = raw.lib.fmi2Instantiate(b"me", kind, raw.guid.encode(), raw.resource_uri.encode(),
                                ctypes.byref(cb.struct), 0, 0)
    return c, cb


@pytest.mark.parametrize("name", ["Vehicle", "Driver", "Pulse", "Tyre"])
def test_co_simulation_only_fmus_refuse_model_exchange(name, raw_factory):
    raw = raw_factory(name)
    c, cb = _instantiate(raw, fmi2.MODEL_EXCHANGE)
    assert not c, f"{name}: fmi2Instantiate(fmi2ModelExchange) returned an instance"
    assert "Co-Simulation FMU only" in cb.messages(), cb.messages()


ERROR = 3


def test_me_state_machine_and_argument_checks_through_the_c_abi(raw_factory):
    """The ME functions as an importer calls them: wrong state, wrong nx, NULL -> fmi2Error
    with a logged message; at rest the derivatives are 0."""
    raw = raw_factory("QuarterCar")
    lib = raw.lib
    c, cb = _instantiate(raw, fmi2.MODEL_EXCHANGE)
    assert c, cb.messages()
    x = (ctypes.c_double * 4)()
    assert lib.fmi2SetTime(c, 0.0) == ERROR
    assert "fmi2SetTime: not allowed in state Instantiated" in cb.log[-1].message
    assert lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == 0
    assert lib.fmi2EnterInitializationMode(c) == 0
    assert lib.fmi2ExitInitializationMode(c) == 0
    # Event Mode after initialization: no continuous states set there, no fmi2DoStep
    assert lib.fmi2SetContinuousStates(c, x, 4) == ERROR
    assert "not allowed in state EventMode" in cb.log[-1].message
    assert lib.fmi2DoStep(c, 0.0, 0.1, 1) == ERROR
    info = fmi2.fmi2EventInfo()
    assert lib.fmi2NewDiscreteStates(c, None) == ERROR
    assert lib.fmi2NewDiscreteStates(c, ctypes.byref(info)) == 0
    assert (info.newDiscreteStatesNeeded, info.terminateSimulation, info.nextEventTimeDefined) == (0, 0, 0)
    assert lib.fmi2EnterContinuousTimeMode(c) == 0
    assert lib.fmi2GetDerivatives(c, x, 3) == ERROR
    assert "nx = 3, but QuarterCar has 4 continuous states" in cb.log[-1].message
    assert lib.fmi2GetDerivatives(c, None, 4) == ERROR
    assert "NULL" in cb.log[-1].message
    assert lib.fmi2GetEventIndicators(c, None, 0) == 0
    assert lib.fmi2GetDerivatives(c, x, 4) == 0
    assert list(x) == [0.0, 0.0, 0.0, 0.0]  # at rest at static equilibrium
    # a state: zs = 0.01 m alone -> acc_s = -ks zs / ms, acc_u = ks zs / mu (vs = vu = 0)
    x0 = (ctypes.c_double * 4)(0.01, 0.0, 0.0, 0.0)  # order of Derivatives: zs, zu, vs, vu
    assert lib.fmi2SetContinuousStates(c, x0, 4) == 0
    assert lib.fmi2GetDerivatives(c, x, 4) == 0
    p = ref.QC_LAB
    want = [0.0, 0.0, -p["ks"] * 0.01 / p["ms"], p["ks"] * 0.01 / p["mu"]]
    assert np.allclose(list(x), want, rtol=1e-14, atol=0), (list(x), want)
    enter, term = fmi2.fmi2Boolean(1), fmi2.fmi2Boolean(1)
    assert lib.fmi2CompletedIntegratorStep(c, 1, ctypes.byref(enter), ctypes.byref(term)) == 0
    assert (enter.value, term.value) == (0, 0)
    assert lib.fmi2Terminate(c) == 0
    lib.fmi2FreeInstance(c)
