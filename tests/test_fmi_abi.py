"""The FMUs' shared libraries driven directly through the FMI 2.0 C ABI (our own
ctypes binding in tests/fmi2_ctypes.py, no fmpy wrapper hiding return codes):
instantiation checks, the FMI state machine, argument checks, error logging,
FMU state get/set/serialize, multiple instances, threads and reset."""

from __future__ import annotations

import json
import math
import subprocess
import sys
import threading
from ctypes import byref, c_double, c_size_t

import numpy as np
import pytest

import fmi2_ctypes as fmi2
import reference_models as ref
from conftest import MSD, QC
from fmi2_ctypes import ERROR, OK

H = 1e-3  # communication step for raw runs

CFG = {
    MSD: dict(
        input="x_base",
        inputs={"x_base": 0.05, "v_base": 0.0},
        outputs=["x", "v", "a"],
        fixed="m",
        good_params={"m": 600.0, "k": 30000.0, "c": 800.0},
        bad_params=[("m", -1.0), ("m", 0.0), ("k", 0.0), ("k", -5.0), ("c", -1.0), ("m", math.nan), ("k", math.inf)],
        alt_params={"m": 900.0, "c": 2500.0},
        calculated="c_critical",
    ),
    QC: dict(
        input="zr",
        inputs={"zr": 0.05, "zr_dot": 0.1},
        outputs=ref.QC_OUTPUTS,
        fixed="ms",
        good_params={"ms": 250.0, "mu": 30.0, "kt": 150000.0},
        bad_params=[("ms", -1.0), ("mu", 0.0), ("ms", math.nan), ("ks", math.inf)],
        alt_params={"ms": 300.0, "cs": 2500.0},
        calculated=None,
    ),
}


def cfg(raw):
    return CFG[raw.name]


def started(raw, name="inst", params=None, inputs=None):
    """An instance set up, initialized (statuses asserted OK) and in step mode."""
    inst = raw.instance(name)
    values = {**(params or {}), **(inputs or {})}
    st = inst.initialize(**values)
    assert st == [OK] * len(st), f"initialization statuses {st}\n{inst.messages()}"
    return inst


def run(inst, outputs, n, h=H):
    """n doSteps of size h; returns the outputs after each step, shape (n, len(outputs))."""
    rows = []
    for _ in range(n):
        st = inst.do_step(h)
        assert st == OK, f"fmi2DoStep at t={inst.time} returned {st}\n{inst.messages()}"
        rows.append(inst.values(*outputs))
    return np.array(rows)


def assert_error_logged(inst_or_cb, status, what, must_name=None):
    log = inst_or_cb.log
    text = "\n".join(str(r) for r in log)
    assert status == ERROR, f"{what}: returned {fmi2.STATUS_NAMES.get(status, status)}, expected fmi2Error\n{text}"
    errors = [r for r in log if r.status >= ERROR]
    assert errors, f"{what}: returned fmi2Error but logged no error message (log: {text or 'empty'})"
    assert all(r.message.strip() for r in errors), f"{what}: empty log message"
    if must_name is not None:
        assert any(must_name in r.message for r in errors), f"{what}: no error message names {must_name!r}:\n{text}"


# ------------------------------------------------------------------ library level

def test_exports_all_fmi2_cs_functions(raw):
    assert raw.lib.missing == [], f"{raw.name}: missing exports {raw.lib.missing}"


def test_version_and_types_platform(raw):
    assert raw.lib.fmi2GetVersion() == b"2.0"
    assert raw.lib.fmi2GetTypesPlatform() == b"default"


# ------------------------------------------------------------------ instantiation

def _instantiate(raw, name=b"inst", fmu_type=fmi2.CO_SIMULATION, guid="default"):
    cb = fmi2.Callbacks()
    guid = raw.guid.encode() if guid == "default" else guid
    c = raw.lib.fmi2Instantiate(name, fmu_type, guid, raw.resource_uri.encode(), byref(cb.struct), 0, 0)
    if c:
        raw.lib.fmi2FreeInstance(c)
    return c, cb


def test_instantiate_ok(raw):
    c, cb = _instantiate(raw)
    assert c, f"fmi2Instantiate failed:\n{cb.messages()}"


def test_instantiate_wrong_guid_returns_null_and_logs(raw):
    c, cb = _instantiate(raw, guid=b"{00000000-0000-0000-0000-000000000000}")
    assert not c, "fmi2Instantiate accepted a wrong GUID"
    assert any(r.status >= ERROR for r in cb.log), f"wrong GUID: nothing logged ({cb.messages()})"


def test_instantiate_model_exchange_where_declared(raw, raw_factory):
    # MSD and QC declare <ModelExchange>; a CS-only FMU (Tyre) refuses it with a message
    assert raw.md.modelExchange is not None
    c, cb = _instantiate(raw, fmu_type=fmi2.MODEL_EXCHANGE)
    assert c, f"fmi2Instantiate(fmi2ModelExchange) failed:\n{cb.messages()}"
    c, cb = _instantiate(raw_factory("Tyre"), fmu_type=fmi2.MODEL_EXCHANGE)
    assert not c, "fmi2Instantiate(fmi2ModelExchange) returned an instance of a CS-only FMU"
    assert any(r.status >= ERROR for r in cb.log), f"ModelExchange request: nothing logged ({cb.messages()})"


def test_instantiate_null_instance_name_returns_null(raw):
    c, _ = _instantiate(raw, name=None)
    assert not c


def test_instantiate_null_guid_returns_null(raw):
    c, _ = _instantiate(raw, guid=None)
    assert not c


# ------------------------------------------------------------------ illegal call sequences

def _illegal_calls(raw):
    c = cfg(raw)
    out = c["outputs"][0]

    def instantiated(i):
        return i

    def init_mode(i):
        assert i.setup() == OK and i.enter_init() == OK
        return i

    def step_mode(i):
        assert i.initialize() == [OK] * 3
        return i

    out_vr = fmi2.vr_array([raw.vr[out]])
    vals = (c_double * 1)()
    return {
        "doStep before initialization": (instantiated, lambda i: i.do_step(H)),
        "doStep in initialization mode": (init_mode, lambda i: i.do_step(H)),
        "exitInitializationMode without enter": (instantiated, lambda i: i.exit_init()),
        "enterInitializationMode twice": (init_mode, lambda i: i.enter_init()),
        "setupExperiment after initialization": (step_mode, lambda i: i.setup()),
        "enterInitializationMode after initialization": (step_mode, lambda i: i.enter_init()),
        "setReal fixed parameter after initialization": (step_mode, lambda i: i.set(**{c["fixed"]: 500.0})),
        "setReal output": (step_mode, lambda i: i.set(**{out: 0.1})),
        "getReal unknown value reference 99999": (step_mode, lambda i: i.get(99999)[0]),
        "setReal unknown value reference 99999": (step_mode, lambda i: i.lib.fmi2SetReal(
            i.c, fmi2.vr_array([99999]), 1, fmi2.real_array([1.0]))),
        "getReal NULL vr, nvr=1": (step_mode, lambda i: i.lib.fmi2GetReal(i.c, None, 1, vals)),
        "getReal NULL value, nvr=1": (step_mode, lambda i: i.lib.fmi2GetReal(i.c, out_vr, 1, None)),
        "setReal NULL vr, nvr=1": (step_mode, lambda i: i.lib.fmi2SetReal(i.c, None, 1, vals)),
        "setReal NULL value, nvr=1": (step_mode, lambda i: i.lib.fmi2SetReal(
            i.c, fmi2.vr_array([raw.vr[c["input"]]]), 1, None)),
        "doStep negative step size": (step_mode, lambda i: i.do_step(-H)),
        "doStep NaN step size": (step_mode, lambda i: i.do_step(math.nan)),
        "getFMUstate NULL pointer": (step_mode, lambda i: i.lib.fmi2GetFMUstate(i.c, None)),
    }


ILLEGAL_NAMES = [
    "doStep before initialization",
    "doStep in initialization mode",
    "exitInitializationMode without enter",
    "enterInitializationMode twice",
    "setupExperiment after initialization",
    "enterInitializationMode after initialization",
    "setReal fixed parameter after initialization",
    "setReal output",
    "getReal unknown value reference 99999",
    "setReal unknown value reference 99999",
    "getReal NULL vr, nvr=1",
    "getReal NULL value, nvr=1",
    "setReal NULL vr, nvr=1",
    "setReal NULL value, nvr=1",
    "doStep negative step size",
    "doStep NaN step size",
    "getFMUstate NULL pointer",
]


@pytest.mark.parametrize("what", ILLEGAL_NAMES)
def test_illegal_call_returns_error_and_logs(raw, what):
    calls = _illegal_calls(raw)
    assert set(calls) == set(ILLEGAL_NAMES)
    prepare, call = calls[what]
    key = what
    inst = prepare(raw.instance("illegal"))
    n_before = len(inst.log)
    status = call(inst)
    log_after = inst.log[n_before:]

    class _L:  # only the messages caused by the illegal call
        log = log_after

    assert_error_logged(_L, status, f"{raw.name}: {key}")
    assert all(r.instance_name == "illegal" for r in log_after), "logger got a wrong instance name"


@pytest.mark.parametrize("mode", ["instantiated", "initialization", "step"])
def test_set_calculated_parameter_rejected(raw_factory, mode):
    raw = raw_factory(MSD)
    inst = raw.instance("calcpar")
    if mode != "instantiated":
        assert inst.setup() == OK and inst.enter_init() == OK
    if mode == "step":
        assert inst.exit_init() == OK
    status = inst.set(c_critical=1.0)
    assert_error_logged(inst, status, f"fmi2SetReal(c_critical) in {mode} mode", must_name="c_critical")


# ------------------------------------------------------------------ bad values

@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf], ids=["nan", "inf", "-inf"])
@pytest.mark.parametrize("mode", ["instantiated", "step"])
def test_non_finite_input_rejected(raw, value, mode):
    name = cfg(raw)["input"]
    inst = raw.instance("nonfinite")
    if mode == "step":
        assert inst.initialize() == [OK] * 3
    status = inst.set(**{name: value})
    assert_error_logged(inst, status, f"{raw.name}: fmi2SetReal({name}={value}) in {mode} mode", must_name=name)


def _first_failure(inst, name, value):
    """setReal in Instantiated; then setup/enter/exit. Returns (call, status) of the first non-OK."""
    for what, call in [
        (f"fmi2SetReal({name}={value})", lambda: inst.set(**{name: value})),
        ("fmi2SetupExperiment", lambda: inst.setup()),
        ("fmi2EnterInitializationMode", lambda: inst.enter_init()),
        ("fmi2ExitInitializationMode", lambda: inst.exit_init()),
    ]:
        status = call()
        if status != OK:
            return what, status
    return None, OK


BAD_PARAMS = [(fmu, name, value) for fmu, c in CFG.items() for name, value in c["bad_params"]]


@pytest.mark.parametrize("fmu,name,value", BAD_PARAMS, ids=[f"{f}-{n}={v}" for f, n, v in BAD_PARAMS])
def test_invalid_parameter_rejected(raw_factory, fmu, name, value):
    raw = raw_factory(fmu)
    inst = raw.instance("badparam")
    what, status = _first_failure(inst, name, value)
    assert what is not None, (f"{raw.name}: {name}={value} accepted through fmi2ExitInitializationMode "
                              f"(log: {inst.messages() or 'empty'})")
    assert_error_logged(inst, status, f"{raw.name}: {name}={value} -> {what}", must_name=name)


def test_valid_parameters_accepted(raw):
    """Control for the test above: plausible non-default parameters are accepted."""
    inst = raw.instance("goodparam")
    what, status = _first_failure(inst, *next(iter(cfg(raw)["good_params"].items())))
    assert what is None, f"{what} returned {status}\n{inst.messages()}"
    inst2 = raw.instance("goodparams")
    st = inst2.initialize(**cfg(raw)["good_params"])
    assert st == [OK] * len(st), inst2.messages()
    assert inst2.do_step(H) == OK


# ------------------------------------------------------------------ valid runs

def test_full_valid_run_all_ok(raw):
    c = cfg(raw)
    inst = raw.instance("fullrun", logging_on=True)
    assert inst.lib.fmi2SetDebugLogging(inst.c, 1, 0, None) == OK
    assert inst.setup(tolerance=None, start=0.0, stop=1.0) == OK
    assert inst.set(**c["inputs"]) == OK
    assert inst.enter_init() == OK
    assert inst.exit_init() == OK
    n = 500
    out = run(inst, c["outputs"], n)
    assert np.all(np.isfinite(out))
    t = (np.arange(n) + 1) * H
    if raw.name == MSD:
        p = ref.MSD_LAB
        x, v, a = ref.msd_response(t, p["m"], p["k"], p["c"], x_base=c["inputs"]["x_base"],
                                   v_base=c["inputs"]["v_base"])
        err = np.max(np.abs(out[:, :2] - np.column_stack([x, v])))
        assert err < 1e-6, f"raw run differs from closed form by {err:.3e}"
    else:
        u = (c["inputs"]["zr"], c["inputs"]["zr_dot"])
        refout = ref.qc_constant_input(t, u, **ref.QC_LAB)
        for j, name in enumerate(c["outputs"][:4]):
            err = np.max(np.abs(out[:, j] - refout[name]))
            assert err < 1e-6, f"raw run {name} differs from ZOH reference by {err:.3e}"
    assert inst.terminate() == OK
    status, after = inst.get(*c["outputs"])
    assert status == OK, "fmi2GetReal after fmi2Terminate must be allowed"
    assert after == list(out[-1])
    inst.free()
    assert not [r for r in inst.log if r.status >= ERROR], inst.messages()


def test_direct_feedthrough_visible_without_step(raw):
    """Outputs that depend on inputs update as soon as the input is set (no doStep)."""
    inst = started(raw, "feedthrough")
    if raw.name == MSD:
        p = ref.MSD_LAB
        assert inst.values("a") == [0.0]
        assert inst.set(x_base=0.05, v_base=0.1) == OK
        (a,) = inst.values("a")
        assert a == pytest.approx((p["k"] * 0.05 + p["c"] * 0.1) / p["m"], rel=1e-12)
        assert inst.values("x", "v") == [0.0, 0.0]
    else:
        p = ref.QC_LAB
        assert inst.set(zr=0.05, zr_dot=0.1) == OK
        tyre_defl, F, acc_u, zu = inst.values("tyre_defl", "F_tyre", "acc_u", "zu")
        assert zu == 0.0
        assert tyre_defl == pytest.approx(-0.05, rel=1e-12)
        assert F == pytest.approx((p["ms"] + p["mu"]) * p["g"] + p["kt"] * 0.05 + p["ct"] * 0.1, rel=1e-12)
        assert acc_u == pytest.approx((p["kt"] * 0.05 + p["ct"] * 0.1) / p["mu"], rel=1e-12)


def test_set_values_are_read_back(raw):
    c = cfg(raw)
    inst = raw.instance("readback")
    assert inst.set(**c["good_params"], **c["inputs"]) == OK
    assert inst.setup() == OK and inst.enter_init() == OK
    names = list(c["good_params"]) + list(c["inputs"])
    assert inst.values(*names) == [*c["good_params"].values(), *c["inputs"].values()]
    if c["calculated"]:
        p = {**ref.MSD_LAB, **c["good_params"]}
        assert inst.values("c_critical")[0] == pytest.approx(2 * math.sqrt(p["k"] * p["m"]), rel=1e-14)
    assert inst.exit_init() == OK
    assert inst.values(*names) == [*c["good_params"].values(), *c["inputs"].values()]


# ------------------------------------------------------------------ FMU state

def test_get_set_fmu_state_roundtrip(raw):
    c = cfg(raw)
    inst = started(raw, "state", inputs=c["inputs"])
    run(inst, c["outputs"], 100)
    t_saved = inst.time
    status, state = inst.get_state()
    assert status == OK and state, inst.messages()
    first = run(inst, c["outputs"], 200)
    assert inst.set_state(state) == OK, inst.messages()
    inst.time = t_saved
    assert inst.values(*c["outputs"]) != list(first[-1])
    second = run(inst, c["outputs"], 200)
    assert np.array_equal(first, second), "outputs after fmi2SetFMUstate differ"
    # overwrite an existing state object in place, then restore it again
    status, state2 = inst.get_state(state.value)
    assert status == OK
    third = run(inst, c["outputs"], 50)
    assert inst.set_state(state2) == OK
    inst.time = t_saved + 200 * H
    assert np.array_equal(third, run(inst, c["outputs"], 50))
    assert inst.free_state(state2) == OK
    assert not state2.value, "fmi2FreeFMUstate must set *FMUstate to NULL"


def test_serialize_deserialize_roundtrip(raw):
    c = cfg(raw)
    a = started(raw, "serA", params=c["alt_params"], inputs=c["inputs"])
    run(a, c["outputs"], 100)
    t_saved = a.time
    status, state = a.get_state()
    assert status == OK
    status, blob = a.serialize(state)
    assert status == OK and blob, a.messages()
    assert a.free_state(state) == OK
    reference = run(a, c["outputs"], 200)

    # restore into the same instance from bytes
    status, restored = a.deserialize(blob)
    assert status == OK and restored, a.messages()
    assert a.set_state(restored) == OK
    a.time = t_saved
    assert np.array_equal(reference, run(a, c["outputs"], 200))
    assert a.free_state(restored) == OK

    # restore into a *different* instance with default parameters and inputs:
    # the state carries parameters, inputs and time
    b = started(raw, "serB")
    status, sb = b.deserialize(blob)
    assert status == OK, b.messages()
    assert b.set_state(sb) == OK, b.messages()
    b.time = t_saved
    assert np.array_equal(reference, run(b, c["outputs"], 200)), "deserialized state in another instance differs"
    assert b.free_state(sb) == OK

    # the size query is consistent and serialization is deterministic
    status, s2 = a.get_state()
    size = c_size_t()
    assert raw.lib.fmi2SerializedFMUstateSize(a.c, s2, byref(size)) == OK
    status, blob2 = a.serialize(s2)
    assert status == OK and len(blob2) == size.value
    status, blob3 = a.serialize(s2)
    assert blob2 == blob3
    a.free_state(s2)


@pytest.mark.parametrize("kind", ["empty", "truncated", "too small buffer"])
def test_bad_serialized_state_rejected(raw, kind):
    inst = started(raw, "badblob")
    status, state = inst.get_state()
    status, blob = inst.serialize(state)
    assert status == OK
    if kind == "too small buffer":
        buf = (fmi2.c_char * (len(blob) - 1))()
        status = raw.lib.fmi2SerializeFMUstate(inst.c, state, buf, len(blob) - 1)
        inst.free_state(state)
        assert_error_logged(inst, status, f"{raw.name}: fmi2SerializeFMUstate with a too small buffer")
        return
    inst.free_state(state)
    data = b"" if kind == "empty" else blob[: len(blob) // 2]
    status, s = inst.deserialize(data)
    assert_error_logged(inst, status, f"{raw.name}: fmi2DeSerializeFMUstate({kind} data)")


# ------------------------------------------------------------------ instances

def test_two_instances_are_independent(raw):
    c = cfg(raw)
    outs, n = c["outputs"], 300
    # sequential references
    ref_a = run(started(raw, "seqA", inputs=c["inputs"]), outs, n)
    ref_b = run(started(raw, "seqB", params=c["alt_params"], inputs=c["inputs"]), outs, n)
    assert not np.allclose(ref_a, ref_b), "different parameters should give different results"
    # interleaved
    a = started(raw, "A", inputs=c["inputs"])
    b = started(raw, "B", params=c["alt_params"], inputs=c["inputs"])
    ra, rb = [], []
    for _ in range(n):
        assert a.do_step(H) == OK
        assert b.do_step(H) == OK
        rb.append(b.values(*outs))
        ra.append(a.values(*outs))
    assert np.array_equal(np.array(ra), ref_a)
    assert np.array_equal(np.array(rb), ref_b)


def test_parallel_threads_match_sequential(raw):
    c = cfg(raw)
    outs, n, n_threads = c["outputs"], 2000, 4
    scale = [1.0, 1.1, 0.9, 1.3]
    params = [{c["fixed"]: ref.MSD_LAB["m"] * s if raw.name == MSD else ref.QC_LAB["ms"] * s} for s in scale]

    def one(i, results):
        inst = fmi2.Instance(raw.lib, raw.vr, raw.guid, raw.resource_uri, name=f"thread{i}")
        try:
            assert inst.c
            barrier.wait()
            st = inst.initialize(**params[i], **c["inputs"])
            assert st == [OK] * len(st)
            results[i] = run(inst, outs, n)
        finally:
            inst.free()

    barrier = threading.Barrier(1, timeout=30)
    sequential = {}
    for i in range(n_threads):
        one(i, sequential)

    barrier = threading.Barrier(n_threads, timeout=30)
    parallel, errors = {}, []

    def target(i):
        try:
            one(i, parallel)
        except BaseException as e:  # noqa: BLE001 - reported below
            errors.append(repr(e))

    threads = [threading.Thread(target=target, args=(i,)) for i in range(n_threads)]
    for th in threads:
        th.start()
    for th in threads:
        th.join(timeout=60)
    assert not errors, errors
    for i in range(n_threads):
        assert np.array_equal(parallel[i], sequential[i]), f"thread {i} differs from its sequential run"
    assert not np.array_equal(sequential[0], sequential[1])


def test_reset_returns_to_instantiated_state(raw):
    c = cfg(raw)
    outs = c["outputs"]
    fresh = run(started(raw, "fresh", inputs=c["inputs"]), outs, 200)

    inst = raw.instance("reset")
    st = inst.initialize(**c["alt_params"], **c["inputs"])
    assert st == [OK] * len(st)
    run(inst, outs, 150)
    assert inst.reset() == OK, inst.messages()
    # after reset all variables have their start values again: re-setting only the inputs
    # must reproduce a fresh instance with default parameters
    st = inst.initialize(**c["inputs"])
    assert st == [OK] * len(st), inst.messages()
    assert np.array_equal(run(inst, outs, 200), fresh), "results after fmi2Reset differ from a fresh instance"
    # reset is also allowed after terminate
    assert inst.terminate() == OK
    assert inst.reset() == OK
    st = inst.initialize(**c["inputs"])
    assert st == [OK] * len(st)
    assert np.array_equal(run(inst, outs, 200), fresh)


_NULL_SCRIPT = r"""
import json, sys
sys.path.insert(0, sys.argv[2])
import fmi2_ctypes as fmi2
from ctypes import c_double
lib = fmi2.Library(sys.argv[1])
v = (c_double * 1)()
vr = fmi2.vr_array([0])
res = {
    "fmi2SetupExperiment": lib.fmi2SetupExperiment(None, 0, 0.0, 0.0, 0, 0.0),
    "fmi2EnterInitializationMode": lib.fmi2EnterInitializationMode(None),
    "fmi2DoStep": lib.fmi2DoStep(None, 0.0, 1e-3, 1),
    "fmi2GetReal": lib.fmi2GetReal(None, vr, 1, v),
    "fmi2SetReal": lib.fmi2SetReal(None, vr, 1, v),
    "fmi2Terminate": lib.fmi2Terminate(None),
    "fmi2Reset": lib.fmi2Reset(None),
}
lib.fmi2FreeInstance(None)
print(json.dumps(res))
"""


def test_null_component_does_not_crash(raw):
    """Calls with a NULL fmi2Component return fmi2Error instead of crashing (isolated process)."""
    import pathlib

    proc = subprocess.run([sys.executable, "-c", _NULL_SCRIPT, raw.lib.path, str(pathlib.Path(__file__).parent)],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, f"process died (rc={proc.returncode}): {proc.stderr[-2000:]}"
    res = json.loads(proc.stdout.strip().splitlines()[-1])
    bad = {k: v for k, v in res.items() if v != ERROR}
    assert not bad, f"NULL component: expected fmi2Error from all calls, got {bad}"
