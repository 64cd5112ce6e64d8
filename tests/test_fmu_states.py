"""FMU states that are not the instance's own, on every built FMU (target/fmus/*.fmu):
another FMU's state, a pointer that never was a state, a freed state, another FMU's
serialized bytes, bytes holding NaN, truncated bytes. Each is refused with fmi2Error and a
logged message, the instance unchanged and still usable. A good state round-trips."""

from __future__ import annotations

import ctypes
import math
import struct

import pytest

import fmi2_ctypes as fmi2
from conftest import all_fmus
from fmi2_ctypes import ERROR, OK

NAMES = [p.stem for p in all_fmus()]
H = 1e-3


@pytest.fixture
def fmus(raw_factory):
    """conftest's raw_factory under a shorter name: fmus(name) -> RawFMU, freed afterwards."""
    return raw_factory


def test_every_lab_fmu_is_here():
    for name in ("Vehicle", "Driver", "MassSpringDamper", "QuarterCar", "Tyre", "Road"):
        assert name in NAMES, f"{name}.fmu not built"


def started(raw, name="inst", steps=10):
    inst = raw.instance(name)
    st = inst.initialize()
    assert st == [OK] * len(st), inst.messages()
    for _ in range(steps):
        assert inst.do_step(H) == OK, inst.messages()
    return inst


def snapshot_values(inst):
    names = list(inst.vr)
    return inst.values(*names)


def other_name(name):
    return "Driver" if name != "Driver" else "Vehicle"


def refused(inst, status, what, must):
    errors = [r.message for r in inst.log if r.status >= ERROR]
    assert status == ERROR, f"{what}: returned {fmi2.STATUS_NAMES.get(status, status)}\n{inst.messages()}"
    assert errors and any(must in m for m in errors), f"{what}: no error message with {must!r}:\n{inst.messages()}"
    inst.callbacks.log.clear()


def all_calls_refuse(inst, pointer, what, must="is not a live state of this instance"):
    before = snapshot_values(inst)
    refused(inst, inst.set_state(pointer), f"fmi2SetFMUstate({what})", must)
    size = ctypes.c_size_t()
    refused(inst, inst.lib.fmi2SerializedFMUstateSize(inst.c, pointer, ctypes.byref(size)),
            f"fmi2SerializedFMUstateSize({what})", must)
    s = fmi2.fmi2FMUstate(pointer)
    refused(inst, inst.lib.fmi2GetFMUstate(inst.c, ctypes.byref(s)), f"fmi2GetFMUstate(into {what})", must)
    refused(inst, inst.lib.fmi2FreeFMUstate(inst.c, ctypes.byref(s)), f"fmi2FreeFMUstate({what})", must)
    assert s.value == pointer, "a refused fmi2FreeFMUstate must leave the pointer alone"
    assert snapshot_values(inst) == before, "a refused call changed the instance"
    assert inst.do_step(H) == OK, inst.messages()


@pytest.mark.parametrize("name", NAMES)
def test_good_states_round_trip(fmus, name):
    raw = fmus(name)
    fresh = raw.instance("fresh")
    st, s0 = fresh.get_state()
    assert st == OK, fresh.messages()
    st, blob0 = fresh.serialize(s0)
    assert st == OK, fresh.messages()
    inst = started(raw)
    st, s = inst.get_state()
    assert st == OK, inst.messages()
    st, blob = inst.serialize(s)
    assert st == OK, inst.messages()
    for data in (blob0, blob):
        st, back = inst.deserialize(data)
        assert st == OK, inst.messages()
        assert inst.set_state(back) == OK, inst.messages()
        assert inst.free_state(back) == OK
    assert inst.set_state(s) == OK
    assert inst.do_step(H, t=10 * H) == OK, inst.messages()
    assert inst.free_state(s) == OK
    assert fresh.free_state(s0) == OK


@pytest.mark.parametrize("name", NAMES)
def test_a_state_of_another_fmu_is_refused(fmus, name):
    inst = started(fmus(name), "inst")
    other = started(fmus(other_name(name)), "other")
    st, foreign = other.get_state()
    assert st == OK, other.messages()
    all_calls_refuse(inst, foreign.value, f"a {other_name(name)} state")
    assert other.set_state(foreign) == OK, "the state still works in its own instance"
    assert other.free_state(foreign) == OK


@pytest.mark.parametrize("name", NAMES)
def test_a_state_of_another_instance_is_refused(fmus, name):
    raw = fmus(name)
    a, b = started(raw, "a"), started(raw, "b")
    st, theirs = b.get_state()
    assert st == OK
    all_calls_refuse(a, theirs.value, "another instance's state")
    assert b.free_state(theirs) == OK


@pytest.mark.parametrize("name", NAMES)
def test_pointers_that_never_were_states_are_refused(fmus, name):
    inst = started(fmus(name))
    junk = ctypes.create_string_buffer(b"\xff" * 4096)
    for p in (0xDEADBEEF, 8, ctypes.addressof(junk), inst.c):
        all_calls_refuse(inst, p, hex(p))


@pytest.mark.parametrize("name", NAMES)
def test_a_freed_state_is_refused(fmus, name):
    inst = started(fmus(name))
    st, s = inst.get_state()
    assert st == OK
    stale = s.value
    assert inst.free_state(s) == OK and not s.value
    all_calls_refuse(inst, stale, "a freed state", must="already freed")


def deserialize_refused(inst, data, what, must):
    before = snapshot_values(inst)
    st, s = inst.deserialize(data)
    refused(inst, st, f"fmi2DeSerializeFMUstate({what})", must)
    assert not s.value
    assert snapshot_values(inst) == before


@pytest.mark.parametrize("name", NAMES)
def test_serialized_bytes_of_another_fmu_are_refused(fmus, name):
    inst = started(fmus(name), "inst")
    other = started(fmus(other_name(name)), "other")
    st, s = other.get_state()
    st, blob = other.serialize(s)
    assert st == OK
    other.free_state(s)
    deserialize_refused(inst, blob, f"{other_name(name)}'s bytes", f"not a serialized state of {name}")


@pytest.mark.parametrize("name", NAMES)
def test_truncated_bytes_are_refused(fmus, name):
    inst = started(fmus(name))
    st, s = inst.get_state()
    st, blob = inst.serialize(s)
    inst.free_state(s)
    for n in sorted({0, 1, 7, len(blob) // 2, len(blob) - 1}):
        deserialize_refused(inst, blob[:n], f"{n} of {len(blob)} bytes", "fmi2DeSerializeFMUstate: ")


def unique_value(inst, blob):
    """A Real variable whose 8-byte value occurs exactly once in the serialized bytes (else
    one whose value occurs at all, e.g. Constant's k = y: every occurrence is patched)."""
    values = list(zip(inst.vr, snapshot_values(inst)))
    for var, v in values:
        packed = struct.pack("<d", v)
        if blob.count(packed) == 1:
            return var, packed
    for var, v in values:
        packed = struct.pack("<d", v)
        if v != 0 and packed in blob:
            return var, packed
    return None, None


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_bytes_holding_a_non_finite_real_are_refused(fmus, name, bad):
    raw = fmus(name)
    inst = raw.instance("nan")
    assert inst.setup() == OK
    # nudge the Real parameters and inputs off round values, so one of them is unique in the bytes
    for i, v in enumerate(raw.md.modelVariables):
        if v.type == "Real" and v.causality in ("parameter", "input") and v.start is not None:
            x = float(v.start)
            x = x * (1 + (i + 1) * 3e-9) if x != 0 else (i + 1) * 1.234567e-6
            if inst.set(**{v.name: x}) != OK:
                inst.callbacks.log.clear()  # at a bound: leave it
    assert inst.enter_init() == OK and inst.exit_init() == OK, inst.messages()
    for _ in range(25):
        assert inst.do_step(H) == OK, inst.messages()
    st, s = inst.get_state()
    st, blob = inst.serialize(s)
    inst.free_state(s)
    var, packed = unique_value(inst, blob)
    assert var is not None, f"{name}: no Real variable with a unique value to patch"
    patched = blob.replace(packed, struct.pack("<d", bad))
    deserialize_refused(inst, patched, f"{var} = {bad}", "must be finite")
