"""The FMI 3.0 Co-Simulation FMUs (target/fmus/fmi3/, built from the same declarations as the
FMI 2.0 ones): fmpy's validation, the same interface as the FMI 2.0 twin, the same results
bit for bit through fmpy, and the FMI 3.0 C API's argument and state checks through ctypes."""

from __future__ import annotations

import ctypes
import math
import pathlib
import xml.etree.ElementTree as ET
import zipfile
from ctypes import byref, c_bool, c_double, c_int32, c_int64, c_size_t, c_uint8, c_void_p

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

import fmi3_ctypes as fmi3
from conftest import BUILD_HINT, FMU_DIR

FMI3_DIR = FMU_DIR / "fmi3"
FMI2_NAMES = sorted(p.stem for p in FMU_DIR.glob("*.fmu"))
FMI3_NAMES = sorted(p.stem for p in FMI3_DIR.glob("*.fmu"))
TYPE = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "String": "String",
        "Enumeration": "Enumeration"}


def test_every_fmu_has_an_fmi3_twin():
    assert FMI2_NAMES, f"no FMUs in {FMU_DIR}: {BUILD_HINT}"
    assert FMI3_NAMES == FMI2_NAMES, f"{FMI3_DIR} vs {FMU_DIR}: {BUILD_HINT}"


def fmi3_path(name):
    path = FMI3_DIR / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(f"FMU not found: {path}\n{BUILD_HINT}", pytrace=False)
    return str(path)


@pytest.fixture(params=FMI2_NAMES or ["none"])
def name(request):
    return request.param


def test_validate(name):
    path = fmi3_path(name)
    problems = validate_fmu(path)
    assert problems == [], "fmpy.validation.validate_fmu problems:\n" + "\n".join(problems)
    md = fmpy.read_model_description(path, validate=True, validate_variable_names=True,
                                     validate_model_structure=True)
    assert md.fmiVersion == "3.0"
    with zipfile.ZipFile(path) as z:
        names = set(z.namelist())
    assert f"binaries/x86_64-linux/{name}.so" in names, sorted(names)
    assert "documentation/index.html" in names
    assert "linux64" in fmpy.supported_platforms(path)  # fmpy's name for x86_64-linux


def test_same_interface_as_fmi2(name):
    """Every declared variable with the same value reference, causality, variability,
    initial, start, unit and range; enumerations by name with the same items; the same
    outputs, dependencies and initial unknowns; plus `time`. Capabilities say what is not
    supported."""
    md2 = fmpy.read_model_description(str(FMU_DIR / f"{name}.fmu"))
    md3 = fmpy.read_model_description(fmi3_path(name))
    v3 = {v.name: v for v in md3.modelVariables}
    time = v3.pop("time")
    assert (time.causality, time.valueReference, time.type) == ("independent", 0, "Float64")
    assert list(v3) == [v.name for v in md2.modelVariables]
    for a in md2.modelVariables:
        b = v3[a.name]
        assert b.type == TYPE[a.type], a.name
        for attr in ("valueReference", "causality", "variability", "initial", "description", "unit",
                     "displayUnit", "min", "max"):
            assert getattr(b, attr) == getattr(a, attr), (a.name, attr)
        if a.type in ("Real", "Integer", "Enumeration") and a.start is not None:
            assert float(b.start) == float(a.start), a.name
        elif a.start is not None:
            assert str(b.start).lower() == str(a.start).lower(), a.name
        else:
            assert b.start is None, a.name
        if a.type == "Enumeration":
            t2, t3 = a.declaredType, b.declaredType
            assert t3.name == t2.name
            assert [(i.name, int(i.value)) for i in t3.items] == [(i.name, int(i.value)) for i in t2.items]

    # the same ModelStructure: outputs with their dependencies (on inputs and, for a model
    # that exports Model Exchange, on the continuous states), the same state derivatives
    # (FMI 3.0's ContinuousStateDerivative for FMI 2.0's Derivatives), the same initial
    # unknowns; each derivative names the same state
    def deps(unknowns):
        return {u.variable.name: None if u.dependencies is None else sorted(d.name for d in u.dependencies)
                for u in unknowns}

    assert deps(md3.outputs) == deps(md2.outputs)
    assert deps(md3.derivatives) == deps(md2.derivatives)
    assert sorted(u.variable.name for u in md3.initialUnknowns) == \
        sorted(u.variable.name for u in md2.initialUnknowns)
    for a in md2.modelVariables:
        want = None if a.derivative is None else a.derivative.name
        got = v3[a.name].derivative
        assert (None if got is None else got.name) == want, a.name
    with zipfile.ZipFile(fmi3_path(name)) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    cs = root.find("CoSimulation").attrib
    assert cs["modelIdentifier"] == name
    for yes in ("canGetAndSetFMUState", "canSerializeFMUState", "canHandleVariableCommunicationStepSize"):
        assert cs[yes] == "true", yes
    for no in ("hasEventMode", "mightReturnEarlyFromDoStep", "providesIntermediateUpdate",
               "canReturnEarlyAfterIntermediateUpdate", "providesDirectionalDerivatives"):
        assert cs[no] == "false", no
    # Model Exchange exactly for the models that export it in FMI 2.0
    me = root.find("ModelExchange")
    assert (me is not None) == (md2.modelExchange is not None)
    if me is not None:
        assert me.attrib["modelIdentifier"] == name
        for yes in ("canGetAndSetFMUState", "canSerializeFMUState"):
            assert me.attrib[yes] == "true", yes
        for no in ("needsCompletedIntegratorStep", "providesDirectionalDerivatives",
                   "providesEvaluateDiscreteStates"):
            assert me.attrib[no] == "false", no
    assert root.find("ScheduledExecution") is None
    assert not any(v.type == "Clock" for v in md3.modelVariables)


# Start values that take each model off its defaults through every FMI 3.0 setter the
# interface has: Float64, Int32, Int64 (Enumeration), Boolean, String.
START_VALUES = {
    "Road": {"profile": 3, "iso_class": 5, "seed": 7, "v": 15.0},
    "Driver": {"maneuver": "v=10 for 1 s", "stop_at_end": False},
    "SuspensionController": {"mode": 2},
    "QuarterCar": {"ks": 20000.0},
    "Derivative": {"initType": 2},
}


def _same(r2, r3):
    assert r3.dtype.names == r2.dtype.names
    assert len(r3) == len(r2)
    for n in r2.dtype.names:
        a, b = r2[n], r3[n]
        assert np.array_equal(a.astype(np.float64), b.astype(np.float64)), \
            f"{n}: max |FMI 3.0 - FMI 2.0| = {np.max(np.abs(a.astype(float) - b.astype(float)))}"


def test_fmpy_results_equal_fmi2_bit_for_bit(name):
    r2 = fmpy.simulate_fmu(str(FMU_DIR / f"{name}.fmu"), fmi_type="CoSimulation")
    r3 = fmpy.simulate_fmu(fmi3_path(name), fmi_type="CoSimulation")
    assert len(r3) > 1 and all(math.isfinite(x) for x in r3["time"])
    _same(r2, r3)
    if name in START_VALUES:
        sv = START_VALUES[name]
        r2 = fmpy.simulate_fmu(str(FMU_DIR / f"{name}.fmu"), start_values=sv, stop_time=2.0)
        r3 = fmpy.simulate_fmu(fmi3_path(name), start_values=sv, stop_time=2.0)
        _same(r2, r3)


# ----------------------------------------------------------------- the C API through ctypes

@pytest.fixture(scope="module")
def qc(tmp_path_factory):
    """QuarterCar's FMI 3.0 library, its model description and its value references."""
    path = fmi3_path("QuarterCar")
    md = fmpy.read_model_description(path)
    unzip = pathlib.Path(fmpy.extract(path, unzipdir=str(tmp_path_factory.mktemp("qc3"))))
    lib = fmi3.Library(unzip / "binaries" / "x86_64-linux" / "QuarterCar.so")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return lib, md.instantiationToken, vr


@pytest.fixture
def inst(qc):
    lib, token, _ = qc
    made = []

    def make(**kw):
        i = fmi3.Instance(lib, token, **kw)
        made.append(i)
        return i

    yield make
    for i in made:
        i.free()


def test_exports_every_function_of_the_fmi3_header(qc):
    lib, _, _ = qc
    names = fmi3.header_functions()
    assert len(names) > 70
    missing = [n for n in names if not hasattr(lib.dll, n)]
    assert missing == []
    assert lib.fmi3GetVersion() == b"3.0"


@pytest.mark.parametrize("flag", ["event_mode", "early_return", "n_required"])
def test_unsupported_instantiation_options_return_null_and_say_so(inst, flag):
    i = inst(**{flag: 2 if flag == "n_required" else True})
    assert not i.c
    expected = {"event_mode": "eventModeUsed = true is not supported",
                "early_return": "earlyReturnAllowed = true is not supported",
                "n_required": "requiredIntermediateVariables are not supported"}[flag]
    assert expected in i.messages()
    assert i.log[0][0] == fmi3.ERROR and i.messages().startswith("fmi3InstantiateCoSimulation: ")


def test_wrong_token_or_no_name_returns_null(qc):
    lib, token, _ = qc
    i = fmi3.Instance(lib, "{00000000-0000-0000-0000-000000000000}")
    assert not i.c and "does not match this binary's" in i.messages()
    i = fmi3.Instance(lib, token, name=None)
    assert not i.c and "instanceName must be a non-empty string" in i.messages()


@pytest.mark.parametrize("model", ["Pulse", "Vehicle", "Driver"])
def test_co_simulation_only_fmus_refuse_model_exchange(model, tmp_path):
    path = fmi3_path(model)
    token = fmpy.read_model_description(path).instantiationToken
    unzip = pathlib.Path(fmpy.extract(path, unzipdir=str(tmp_path)))
    lib = fmi3.Library(unzip / "binaries" / "x86_64-linux" / f"{model}.so")
    log = []
    cb = fmi3.fmi3LogMessageCallback(lambda e, s, c, m: log.append(m.decode()))
    assert not lib.fmi3InstantiateModelExchange(b"me", token.encode(), b"", False, False, None, cb)
    assert log == [f"fmi3InstantiateModelExchange: {model} is a Co-Simulation FMU only: it has no "
                   "<ModelExchange> interface (use fmi3InstantiateCoSimulation)"]


def test_wrong_state_and_bad_arguments_are_refused_with_a_message(inst, qc):
    _, _, vr = qc
    i = inst()
    assert i.c, i.messages()
    # a step before initialization: wrong state
    assert i.do_step(0.0, 1e-3)[0] == fmi3.ERROR
    assert "fmi3DoStep: not allowed in state Instantiated" in i.log[-1][2]
    # NULL values with n > 0
    vrs = (fmi3.fmi3ValueReference * 1)(vr["ks"])
    assert i.lib.fmi3SetFloat64(i.c, vrs, 1, None, 1) == fmi3.ERROR
    assert i.log[-1][2].startswith("fmi3SetFloat64: valueReferences or values is NULL")
    # nValues != nValueReferences
    v = (c_double * 2)(1.0, 2.0)
    assert i.lib.fmi3SetFloat64(i.c, vrs, 1, v, 2) == fmi3.ERROR
    assert "nValues = 2 but nValueReferences = 1" in i.log[-1][2]
    # not finite (the shared state machine's check, in FMI 3.0 names)
    assert i.set_float64([vr["ks"]], [math.nan]) == fmi3.ERROR
    assert i.log[-1][2] == "fmi3SetFloat64: \"ks\" = NaN refused: values must be finite"
    # time is read-only, a Float64 is not an Int32
    assert i.set_float64([0], [1.0]) == fmi3.ERROR and "independent variable" in i.log[-1][2]
    out = (c_int32 * 1)()
    assert i.lib.fmi3GetInt32(i.c, vrs, 1, out, 1) == fmi3.ERROR
    # event mode and clocks are not supported
    assert i.lib.fmi3EnterEventMode(i.c) == fmi3.ERROR and "no event mode" in i.log[-1][2]
    assert i.lib.fmi3GetClock(i.c, vrs, 1, (c_bool * 1)()) == fmi3.ERROR and "no clocks" in i.log[-1][2]
    # a refused call changed nothing: the run goes on as a fresh one
    assert i.init(0.0, 1.0) == (fmi3.OK, fmi3.OK)
    assert i.do_step(0.0, 1e-3)[0] == fmi3.OK
    assert i.do_step(0.5, 1e-3)[0] == fmi3.ERROR and "this instance is at t = 0.001" in i.log[-1][2]
    assert i.lib.fmi3DoStep(i.c, 0.001, 1e-3, True, None, None, None, None) == fmi3.ERROR
    # any one of the four flags NULL: refused with the message, the step not taken
    for k in range(4):
        flags = [byref(c_bool()), byref(c_bool()), byref(c_bool()), byref(c_double())]
        flags[k] = None
        assert i.lib.fmi3DoStep(i.c, 0.001, 1e-3, True, *flags) == fmi3.ERROR
        assert i.log[-1][2] == (
            "fmi3DoStep: eventHandlingNeeded, terminateSimulation, earlyReturn or "
            "lastSuccessfulTime is NULL"
        ), i.log[-1]
    assert i.do_step(0.001, 1e-3)[0] == fmi3.OK
    assert i.lib.fmi3Terminate(i.c) == fmi3.OK
    # NULL instance: an error, no crash
    assert i.lib.fmi3DoStep(None, 0.0, 1e-3, True, None, None, None, None) == fmi3.ERROR


def test_time_and_outputs_through_the_c_api_match_fmpy(inst, qc):
    """fmi3GetFloat64 with `time` among the value references; the run equals fmpy's FMI 2.0 run."""
    _, _, vr = qc
    i = inst()
    assert i.init(0.0, 0.5) == (fmi3.OK, fmi3.OK)
    ref = fmpy.simulate_fmu(str(FMU_DIR / "QuarterCar.fmu"), stop_time=0.5, output_interval=1e-3,
                            output=["zs", "zu"])
    t, h = 0.0, 1e-3
    for k in range(1, len(ref)):
        # fmpy's communication points: start + k h
        status, term, last = i.do_step(t, k * h - t)
        assert (status, term, last) == (fmi3.OK, False, k * h)
        t = k * h
        status, (zs, time, zu) = i.get_float64([vr["zs"], 0, vr["zu"]])
        assert status == fmi3.OK
        assert (time, zs, zu) == (ref["time"][k], ref["zs"][k], ref["zu"][k])


def test_fmu_state_get_set_and_serialization(inst, qc):
    lib, _, vr = qc
    a = inst()
    a.init(0.0, 1.0)
    t = 0.0
    for _ in range(100):
        t = a.do_step(t, 1e-3)[2]
    state = c_void_p()
    assert lib.fmi3GetFMUState(a.c, byref(state)) == fmi3.OK
    size = c_size_t()
    assert lib.fmi3SerializedFMUStateSize(a.c, state, byref(size)) == fmi3.OK
    buf = (c_uint8 * size.value)()
    assert lib.fmi3SerializeFMUState(a.c, state, buf, size.value) == fmi3.OK

    def run(x, t0):
        t = t0
        for _ in range(50):
            t = x.do_step(t, 1e-3)[2]
        return x.get_float64([0, vr["zs"], vr["acc_s"]])[1]

    first = run(a, t)
    assert lib.fmi3SetFMUState(a.c, state) == fmi3.OK
    assert run(a, t) == first
    b = inst(name="other")
    restored = c_void_p()
    assert lib.fmi3DeserializeFMUState(b.c, buf, size.value, byref(restored)) == fmi3.OK
    assert lib.fmi3SetFMUState(b.c, restored) == fmi3.OK
    assert run(b, t) == first
    # a state belongs to the instance that made it; bytes of another length are refused
    assert lib.fmi3SetFMUState(b.c, state) == fmi3.ERROR and "not a live state" in b.log[-1][2]
    assert lib.fmi3DeserializeFMUState(b.c, buf, size.value - 1, byref(c_void_p())) == fmi3.ERROR
    for inst_, s in ((a, state), (b, restored)):
        assert lib.fmi3FreeFMUState(inst_.c, byref(s)) == fmi3.OK and not s.value


def test_enumeration_is_int64_and_checked(tmp_path):
    path = fmi3_path("Road")
    md = fmpy.read_model_description(path)
    unzip = pathlib.Path(fmpy.extract(path, unzipdir=str(tmp_path)))
    lib = fmi3.Library(unzip / "binaries" / "x86_64-linux" / "Road.so")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    i = fmi3.Instance(lib, md.instantiationToken)
    try:
        vrs = (fmi3.fmi3ValueReference * 1)(vr["profile"])
        assert lib.fmi3SetInt64(i.c, vrs, 1, (c_int64 * 1)(99), 1) == fmi3.ERROR
        assert i.log[-1][2] == "fmi3SetInt64: \"profile\" = 99 is out of range"
        assert lib.fmi3SetInt64(i.c, vrs, 1, (c_int64 * 1)(2**40), 1) == fmi3.ERROR
        assert lib.fmi3SetInt64(i.c, vrs, 1, (c_int64 * 1)(6), 1) == fmi3.OK
        assert i.init(0.0, 1.0) == (fmi3.OK, fmi3.OK)
        out = (c_int64 * 1)()
        assert lib.fmi3GetInt64(i.c, vrs, 1, out, 1) == fmi3.OK and out[0] == 6
        # an Enumeration is not read as Int32
        assert lib.fmi3GetInt32(i.c, vrs, 1, (c_int32 * 1)(), 1) == fmi3.ERROR
        assert "a Int64 (Enumeration) variable, not Int32" in i.log[-1][2]
    finally:
        i.free()
