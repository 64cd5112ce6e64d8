"""FMI 3.0 Model Exchange of the continuous lab FMUs (MassSpringDamper, QuarterCar,
ActiveSuspension, Derivative; target/fmus/fmi3/, the same declarations as FMI 2.0):
fmpy's validation, the FMI 3.0 ME state machine and argument checks through ctypes (each
wrong call fmi3Error with a logged message), and the derivatives of the FMI 2.0 and FMI 3.0
ME interfaces equal bit for bit at the same states. The CVODE runs against the closed forms
and against Co-Simulation are in test_model_exchange_export.py, for both versions."""

from __future__ import annotations

import ctypes
import pathlib
from ctypes import byref, c_bool, c_double, c_size_t

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

import fmi2_ctypes as fmi2
import fmi3_ctypes as fmi3
import reference_models as ref
from conftest import BUILD_HINT, FMU_DIR

ME_MODELS = ["MassSpringDamper", "QuarterCar", "ActiveSuspension", "Derivative"]


def fmi3_path(name):
    path = FMU_DIR / "fmi3" / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(f"FMU not found: {path}\n{BUILD_HINT}", pytrace=False)
    return str(path)


def load3(name, tmp_path_factory):
    """(library, model description, value references) of the FMI 3.0 FMU `name`."""
    path = fmi3_path(name)
    md = fmpy.read_model_description(path)
    unzip = pathlib.Path(fmpy.extract(path, unzipdir=str(tmp_path_factory.mktemp(f"{name}-me3"))))
    lib = fmi3.Library(unzip / "binaries" / "x86_64-linux" / f"{name}.so")
    return lib, md, {v.name: v.valueReference for v in md.modelVariables}


@pytest.mark.parametrize("name", ME_MODELS)
def test_validate(name):
    path = fmi3_path(name)
    problems = validate_fmu(path)
    assert problems == [], "fmpy.validation.validate_fmu problems:\n" + "\n".join(problems)
    md = fmpy.read_model_description(path, validate=True, validate_variable_names=True,
                                     validate_model_structure=True)
    assert md.fmiVersion == "3.0"
    assert md.modelExchange is not None and md.modelExchange.modelIdentifier == name
    assert md.coSimulation.modelIdentifier == name
    assert md.derivatives, "no ModelStructure/ContinuousStateDerivative"
    for d in md.derivatives:
        state = d.variable.derivative
        assert state is not None and state.variability == "continuous", d.variable.name
        assert state.type == d.variable.type == "Float64"
    assert md.eventIndicators == []


@pytest.fixture
def qc(tmp_path_factory):
    return load3("QuarterCar", tmp_path_factory)


def test_me_state_machine_and_argument_checks(qc):
    """The FMI 3.0 ME functions as an importer calls them: each in a wrong state, with a wrong
    size or a NULL pointer gets fmi3Error and a logged message naming the fmi3 function."""
    lib, md, vr = qc
    i = fmi3.Instance(lib, md.instantiationToken, name="me3", model_exchange=True)
    assert i.c, i.messages()
    OK, ERROR = fmi3.OK, fmi3.ERROR

    def refused(status, text):
        assert status == ERROR, (status, text)
        assert i.log and i.log[-1][0] == ERROR and text in i.log[-1][2], (text, i.log[-1:])

    n = c_size_t()
    assert lib.fmi3GetNumberOfContinuousStates(i.c, byref(n)) == OK and n.value == 4
    assert lib.fmi3GetNumberOfEventIndicators(i.c, byref(n)) == OK and n.value == 0
    refused(lib.fmi3GetNumberOfContinuousStates(i.c, None), "fmi3GetNumberOfContinuousStates: ")
    # before initialization
    refused(lib.fmi3SetTime(i.c, 0.0), "fmi3SetTime: not allowed in state Instantiated")
    refused(lib.fmi3EnterContinuousTimeMode(i.c),
            "fmi3EnterContinuousTimeMode: not allowed in state Instantiated")
    refused(i.derivatives(4)[0], "fmi3GetContinuousStateDerivatives: not allowed in state Instantiated")
    refused(lib.fmi3EnterEventMode(i.c), "fmi3EnterEventMode: not allowed in state Instantiated")
    # the nominals are known at once: the declared nominal, else 1
    status, nominals = i.states(4, "fmi3GetNominalsOfContinuousStates")
    states = [d.variable.derivative for d in md.derivatives]
    assert status == OK and nominals == [float(s.nominal or 1.0) for s in states]
    assert i.init(0.0, 2.0) == (OK, OK)
    # Event Mode after initialization: no states set there, no fmi3DoStep, no integrator step
    refused(i.set_states([0.0] * 4), "fmi3SetContinuousStates: not allowed in state EventMode")
    refused(i.do_step(0.0, 1e-3)[0], "fmi3DoStep: not allowed in state EventMode")
    b = [c_bool(True) for _ in range(5)]
    refused(lib.fmi3CompletedIntegratorStep(i.c, True, byref(b[0]), byref(b[1])),
            "fmi3CompletedIntegratorStep: not allowed in state EventMode")
    t_next = c_double(-1.0)
    refused(lib.fmi3UpdateDiscreteStates(i.c, None, None, None, None, None, None),
            "fmi3UpdateDiscreteStates: discreteStatesNeedUpdate")
    assert lib.fmi3UpdateDiscreteStates(i.c, *(byref(x) for x in b), byref(t_next)) == OK
    assert [x.value for x in b] == [False] * 5 and t_next.value == 0.0
    assert lib.fmi3EnterContinuousTimeMode(i.c) == OK
    refused(lib.fmi3UpdateDiscreteStates(i.c, *(byref(x) for x in b), byref(t_next)),
            "fmi3UpdateDiscreteStates: not allowed in state ContinuousTimeMode")
    # sizes, NULL, non-finite values
    refused(i.derivatives(3)[0], "fmi3GetContinuousStateDerivatives: nx = 3, but QuarterCar has 4 continuous states")
    refused(lib.fmi3GetContinuousStateDerivatives(i.c, None, 4), "NULL")
    refused(i.set_states([0.0] * 5), "fmi3SetContinuousStates: nx = 5")
    refused(i.set_states([float("nan"), 0.0, 0.0, 0.0]), "states must be finite")
    refused(lib.fmi3SetTime(i.c, float("inf")), "fmi3SetTime: time = inf is not finite")
    assert lib.fmi3GetEventIndicators(i.c, None, 0) == OK
    refused(i.states(1, "fmi3GetEventIndicators")[0], "QuarterCar has no event indicators")
    # at rest at static equilibrium the derivatives are 0
    status, dx = i.derivatives(4)
    assert status == OK and dx == [0.0] * 4
    # zs = 0.01 m alone -> acc_s = -ks zs / ms, acc_u = ks zs / mu (vs = vu = 0)
    assert i.set_states([0.01, 0.0, 0.0, 0.0]) == OK  # the order of the derivatives: zs, zu, vs, vu
    assert i.states(4)[1] == [0.01, 0.0, 0.0, 0.0]
    p = ref.QC_LAB
    want = [0.0, 0.0, -p["ks"] * 0.01 / p["ms"], p["ks"] * 0.01 / p["mu"]]
    status, dx = i.derivatives(4)
    assert status == OK and np.allclose(dx, want, rtol=1e-14, atol=0), (dx, want)
    # in Continuous-Time Mode only continuous inputs change
    refused(i.set_float64([vr["ks"]], [1.0]), 'fmi3SetFloat64: "ks" (Parameter, Fixed) cannot be set in state ContinuousTimeMode')
    assert i.set_float64([vr["zr"]], [0.0]) == OK
    assert lib.fmi3SetTime(i.c, 0.1) == OK
    assert i.get_float64([0]) == (OK, [0.1])  # time at value reference 0
    refused(lib.fmi3CompletedIntegratorStep(i.c, True, None, None), "enterEventMode or terminateSimulation is NULL")
    assert lib.fmi3CompletedIntegratorStep(i.c, True, byref(b[0]), byref(b[1])) == OK
    assert (b[0].value, b[1].value) == (False, False)
    assert lib.fmi3EnterEventMode(i.c) == OK
    assert lib.fmi3EnterContinuousTimeMode(i.c) == OK
    assert lib.fmi3Terminate(i.c) == OK
    refused(lib.fmi3SetTime(i.c, 0.2), "fmi3SetTime: not allowed in state Terminated")
    i.free()


def test_a_co_simulation_instance_refuses_the_me_functions(qc):
    lib, md, _ = qc
    i = fmi3.Instance(lib, md.instantiationToken)
    assert i.c, i.messages()
    assert i.init(0.0, 1.0) == (fmi3.OK, fmi3.OK)
    for call, function in [(lambda: lib.fmi3SetTime(i.c, 0.0), "fmi3SetTime"),
                           (lambda: i.derivatives(4)[0], "fmi3GetContinuousStateDerivatives"),
                           (lambda: lib.fmi3GetNumberOfContinuousStates(i.c, byref(c_size_t())),
                            "fmi3GetNumberOfContinuousStates")]:
        assert call() == fmi3.ERROR
        assert i.log[-1][2] == (f"{function}: a Model Exchange function, but this instance was "
                                "instantiated with fmi3InstantiateCoSimulation")
    assert lib.fmi3EnterEventMode(i.c) == fmi3.ERROR and "no event mode" in i.log[-1][2]
    i.free()
    bad = fmi3.Instance(lib, "{00000000-0000-0000-0000-000000000000}", model_exchange=True)
    assert not bad.c and "fmi3InstantiateModelExchange: instantiationToken" in bad.messages()
    noname = fmi3.Instance(lib, md.instantiationToken, name="", model_exchange=True)
    assert not noname.c and "instanceName must be a non-empty string" in noname.messages()


@pytest.mark.parametrize("name", ME_MODELS)
def test_fmi2_and_fmi3_derivatives_are_equal_bit_for_bit(name, raw_factory, tmp_path_factory):
    """The FMI 2.0 FMU's fmi2GetDerivatives and the FMI 3.0 FMU's
    fmi3GetContinuousStateDerivatives at the same random states, times and inputs."""
    raw = raw_factory(name)
    lib3, md3, vr3 = load3(name, tmp_path_factory)
    nx = len(md3.derivatives)
    assert [d.variable.name for d in md3.derivatives] == [d.variable.name for d in raw.md.derivatives]
    inputs = [v.name for v in md3.modelVariables if v.causality == "input" and v.type == "Float64"]

    cb = fmi2.Callbacks()
    c2 = raw.lib.fmi2Instantiate(b"me2", fmi2.MODEL_EXCHANGE, raw.guid.encode(), raw.resource_uri.encode(),
                                 ctypes.byref(cb.struct), 0, 0)
    assert c2, cb.messages()
    i3 = fmi3.Instance(lib3, md3.instantiationToken, model_exchange=True)
    assert i3.c, i3.messages()
    try:
        assert raw.lib.fmi2SetupExperiment(c2, 0, 0.0, 0.0, 0, 0.0) == 0
        assert raw.lib.fmi2EnterInitializationMode(c2) == 0
        assert raw.lib.fmi2ExitInitializationMode(c2) == 0
        info = fmi2.fmi2EventInfo()
        assert raw.lib.fmi2NewDiscreteStates(c2, ctypes.byref(info)) == 0
        assert raw.lib.fmi2EnterContinuousTimeMode(c2) == 0
        assert i3.init(0.0, None) == (fmi3.OK, fmi3.OK)
        flags = [c_bool() for _ in range(5)]
        assert lib3.fmi3UpdateDiscreteStates(i3.c, *(byref(f) for f in flags), byref(c_double())) == 0
        assert lib3.fmi3EnterContinuousTimeMode(i3.c) == fmi3.OK
        rng = np.random.default_rng(14)
        x2, dx2 = (fmi2.fmi2Real * nx)(), (fmi2.fmi2Real * nx)()
        for k in range(50):
            t = float(k) * 0.01
            x = list(rng.normal(0.0, 0.05, nx))
            u = list(rng.normal(0.0, 0.02, len(inputs)))
            assert raw.lib.fmi2SetTime(c2, t) == 0 and lib3.fmi3SetTime(i3.c, t) == fmi3.OK
            for n, v in zip(inputs, u):
                assert raw.lib.fmi2SetReal(c2, (fmi2.fmi2ValueReference * 1)(raw.vr[n]), 1,
                                           (fmi2.fmi2Real * 1)(v)) == 0, cb.messages()
            assert i3.set_float64([vr3[n] for n in inputs], u) == fmi3.OK, i3.messages()
            x2[:] = x
            assert raw.lib.fmi2SetContinuousStates(c2, x2, nx) == 0
            assert i3.set_states(x) == fmi3.OK
            assert raw.lib.fmi2GetDerivatives(c2, dx2, nx) == 0, cb.messages()
            status, dx3 = i3.derivatives(nx)
            assert status == fmi3.OK, i3.messages()
            a, b = np.array(list(dx2)), np.array(dx3)
            assert a.tobytes() == b.tobytes(), (k, list(a), list(b))
            assert np.any(a != 0.0)
    finally:
        raw.lib.fmi2FreeInstance(c2)
        i3.free()
