"""Minimal, independent ctypes binding of the FMI 2.0 Co-Simulation C API.

Every call returns the raw ``fmi2Status`` (no exceptions), so tests can check
the exact return code of illegal calls. A Python logger callback records every
message the FMU sends through ``fmi2CallbackFunctions.logger``.
"""

from __future__ import annotations

import ctypes
import pathlib
from ctypes import (
    CFUNCTYPE,
    POINTER,
    Structure,
    byref,
    c_char,
    c_char_p,
    c_double,
    c_int,
    c_size_t,
    c_uint,
    c_void_p,
)
from dataclasses import dataclass

# fmi2Status
OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)
STATUS_NAMES = {0: "fmi2OK", 1: "fmi2Warning", 2: "fmi2Discard", 3: "fmi2Error", 4: "fmi2Fatal", 5: "fmi2Pending"}

# fmi2Type
MODEL_EXCHANGE, CO_SIMULATION = 0, 1

fmi2Component = c_void_p
fmi2FMUstate = c_void_p
fmi2ValueReference = c_uint
fmi2Real = c_double
fmi2Integer = c_int
fmi2Boolean = c_int
fmi2String = c_char_p
fmi2Status = c_int

# void logger(fmi2ComponentEnvironment, fmi2String instanceName, fmi2Status,
#             fmi2String category, fmi2String message, ...)
# (variadic in C; the fixed arguments are passed identically on x86-64/aarch64 SysV)
fmi2CallbackLogger = CFUNCTYPE(None, c_void_p, c_char_p, c_int, c_char_p, c_char_p)


class fmi2EventInfo(Structure):
    _fields_ = [
        ("newDiscreteStatesNeeded", fmi2Boolean),
        ("terminateSimulation", fmi2Boolean),
        ("nominalsOfContinuousStatesChanged", fmi2Boolean),
        ("valuesOfContinuousStatesChanged", fmi2Boolean),
        ("nextEventTimeDefined", fmi2Boolean),
        ("nextEventTime", fmi2Real),
    ]


class fmi2CallbackFunctions(Structure):
    _fields_ = [
        ("logger", fmi2CallbackLogger),
        ("allocateMemory", c_void_p),  # void* (*)(size_t, size_t)  -> libc calloc
        ("freeMemory", c_void_p),  # void  (*)(void*)           -> libc free
        ("stepFinished", c_void_p),  # NULL: synchronous doStep
        ("componentEnvironment", c_void_p),
    ]


_libc = ctypes.CDLL(None)
CALLOC = ctypes.cast(_libc.calloc, c_void_p).value
FREE = ctypes.cast(_libc.free, c_void_p).value

_C = fmi2Component
_VR = POINTER(fmi2ValueReference)

# name -> (restype, argtypes): all functions an FMI 2.0 CS FMU must export
SIGNATURES = {
    # common
    "fmi2GetTypesPlatform": (c_char_p, []),
    "fmi2GetVersion": (c_char_p, []),
    "fmi2SetDebugLogging": (fmi2Status, [_C, fmi2Boolean, c_size_t, POINTER(c_char_p)]),
    "fmi2Instantiate": (
        fmi2Component,
        [c_char_p, c_int, c_char_p, c_char_p, POINTER(fmi2CallbackFunctions), fmi2Boolean, fmi2Boolean],
    ),
    "fmi2FreeInstance": (None, [_C]),
    "fmi2SetupExperiment": (fmi2Status, [_C, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real]),
    "fmi2EnterInitializationMode": (fmi2Status, [_C]),
    "fmi2ExitInitializationMode": (fmi2Status, [_C]),
    "fmi2Terminate": (fmi2Status, [_C]),
    "fmi2Reset": (fmi2Status, [_C]),
    "fmi2GetReal": (fmi2Status, [_C, _VR, c_size_t, POINTER(fmi2Real)]),
    "fmi2GetInteger": (fmi2Status, [_C, _VR, c_size_t, POINTER(fmi2Integer)]),
    "fmi2GetBoolean": (fmi2Status, [_C, _VR, c_size_t, POINTER(fmi2Boolean)]),
    "fmi2GetString": (fmi2Status, [_C, _VR, c_size_t, POINTER(c_char_p)]),
    "fmi2SetReal": (fmi2Status, [_C, _VR, c_size_t, POINTER(fmi2Real)]),
    "fmi2SetInteger": (fmi2Status, [_C, _VR, c_size_t, POINTER(fmi2Integer)]),
    "fmi2SetBoolean": (fmi2Status, [_C, _VR, c_size_t, POINTER(fmi2Boolean)]),
    "fmi2SetString": (fmi2Status, [_C, _VR, c_size_t, POINTER(c_char_p)]),
    "fmi2GetFMUstate": (fmi2Status, [_C, POINTER(fmi2FMUstate)]),
    "fmi2SetFMUstate": (fmi2Status, [_C, fmi2FMUstate]),
    "fmi2FreeFMUstate": (fmi2Status, [_C, POINTER(fmi2FMUstate)]),
    "fmi2SerializedFMUstateSize": (fmi2Status, [_C, fmi2FMUstate, POINTER(c_size_t)]),
    "fmi2SerializeFMUstate": (fmi2Status, [_C, fmi2FMUstate, POINTER(c_char), c_size_t]),
    "fmi2DeSerializeFMUstate": (fmi2Status, [_C, POINTER(c_char), c_size_t, POINTER(fmi2FMUstate)]),
    "fmi2GetDirectionalDerivative": (
        fmi2Status,
        [_C, _VR, c_size_t, _VR, c_size_t, POINTER(fmi2Real), POINTER(fmi2Real)],
    ),
    # co-simulation
    "fmi2SetRealInputDerivatives": (fmi2Status, [_C, _VR, c_size_t, POINTER(fmi2Integer), POINTER(fmi2Real)]),
    "fmi2GetRealOutputDerivatives": (fmi2Status, [_C, _VR, c_size_t, POINTER(fmi2Integer), POINTER(fmi2Real)]),
    "fmi2DoStep": (fmi2Status, [_C, fmi2Real, fmi2Real, fmi2Boolean]),
    "fmi2CancelStep": (fmi2Status, [_C]),
    "fmi2GetStatus": (fmi2Status, [_C, c_int, POINTER(fmi2Status)]),
    "fmi2GetRealStatus": (fmi2Status, [_C, c_int, POINTER(fmi2Real)]),
    "fmi2GetIntegerStatus": (fmi2Status, [_C, c_int, POINTER(fmi2Integer)]),
    "fmi2GetBooleanStatus": (fmi2Status, [_C, c_int, POINTER(fmi2Boolean)]),
    "fmi2GetStringStatus": (fmi2Status, [_C, c_int, POINTER(c_char_p)]),
    # model exchange (exported by every FMU of the project; refused unless it declares ME)
    "fmi2EnterEventMode": (fmi2Status, [_C]),
    "fmi2NewDiscreteStates": (fmi2Status, [_C, POINTER(fmi2EventInfo)]),
    "fmi2EnterContinuousTimeMode": (fmi2Status, [_C]),
    "fmi2CompletedIntegratorStep": (fmi2Status, [_C, fmi2Boolean, POINTER(fmi2Boolean), POINTER(fmi2Boolean)]),
    "fmi2SetTime": (fmi2Status, [_C, fmi2Real]),
    "fmi2SetContinuousStates": (fmi2Status, [_C, POINTER(fmi2Real), c_size_t]),
    "fmi2GetDerivatives": (fmi2Status, [_C, POINTER(fmi2Real), c_size_t]),
    "fmi2GetEventIndicators": (fmi2Status, [_C, POINTER(fmi2Real), c_size_t]),
    "fmi2GetContinuousStates": (fmi2Status, [_C, POINTER(fmi2Real), c_size_t]),
    "fmi2GetNominalsOfContinuousStates": (fmi2Status, [_C, POINTER(fmi2Real), c_size_t]),
}


class Library:
    """The FMU's shared library with typed entry points (missing ones are recorded)."""

    def __init__(self, so_path: pathlib.Path | str):
        self.path = str(so_path)
        self.dll = ctypes.CDLL(self.path)
        self.missing: list[str] = []
        for name, (restype, argtypes) in SIGNATURES.items():
            try:
                f = getattr(self.dll, name)
            except AttributeError:
                self.missing.append(name)
                continue
            f.restype = restype
            f.argtypes = argtypes
            setattr(self, name, f)


@dataclass
class LogRecord:
    instance_name: str | None
    status: int
    category: str | None
    message: str

    def __str__(self):
        return f"[{STATUS_NAMES.get(self.status, self.status)}] {self.instance_name}/{self.category}: {self.message}"


def _dec(b):
    return None if b is None else b.decode("utf-8", "replace")


class Callbacks:
    """An fmi2CallbackFunctions struct whose logger appends to ``self.log``.

    Must be kept alive for the lifetime of every instance it was passed to.
    """

    def __init__(self):
        self.log: list[LogRecord] = []

        def _logger(env, instance_name, status, category, message):
            self.log.append(LogRecord(_dec(instance_name), status, _dec(category), _dec(message) or ""))

        self._logger = fmi2CallbackLogger(_logger)
        self.struct = fmi2CallbackFunctions(self._logger, CALLOC, FREE, None, None)

    def messages(self) -> str:
        return "\n".join(str(r) for r in self.log)


def real_array(values):
    values = list(values)
    return (fmi2Real * len(values))(*values)


def vr_array(vrs):
    vrs = list(vrs)
    return (fmi2ValueReference * len(vrs))(*vrs)


class Instance:
    """One FMU instance driven through raw calls. Methods return fmi2Status codes."""

    def __init__(self, lib: Library, vr: dict[str, int], guid: str, resource_uri: str,
                 name: str = "instance", logging_on: bool = False):
        self.lib = lib
        self.vr = vr
        self.callbacks = Callbacks()
        self.c = lib.fmi2Instantiate(name.encode(), CO_SIMULATION, guid.encode(), resource_uri.encode(),
                                     byref(self.callbacks.struct), 0, int(logging_on))
        self.freed = False
        self.time = 0.0

    @property
    def log(self):
        return self.callbacks.log

    def messages(self) -> str:
        return self.callbacks.messages()

    def _vrs(self, names):
        return vr_array(self.vr[n] if isinstance(n, str) else n for n in names)

    # --- life cycle ---
    def setup(self, tolerance=None, start=0.0, stop=None):
        return self.lib.fmi2SetupExperiment(self.c, int(tolerance is not None), tolerance or 0.0, start,
                                            int(stop is not None), stop or 0.0)

    def enter_init(self):
        return self.lib.fmi2EnterInitializationMode(self.c)

    def exit_init(self):
        return self.lib.fmi2ExitInitializationMode(self.c)

    def initialize(self, start=0.0, stop=None, tolerance=None, **values):
        """setup + (set values) + enter + exit; returns the list of statuses."""
        st = [self.setup(tolerance, start, stop)]
        if values:
            st.append(self.set(**values))
        st += [self.enter_init(), self.exit_init()]
        self.time = start
        return st

    def do_step(self, h, t=None, no_prior=True):
        t = self.time if t is None else t
        status = self.lib.fmi2DoStep(self.c, t, h, int(no_prior))
        if status in (OK, WARNING):
            self.time = t + h
        return status

    def terminate(self):
        return self.lib.fmi2Terminate(self.c)

    def reset(self):
        self.time = 0.0
        return self.lib.fmi2Reset(self.c)

    def free(self):
        if not self.freed and self.c:
            self.lib.fmi2FreeInstance(self.c)
        self.freed = True

    # --- values ---
    def set(self, **values):
        names = list(values)
        return self.lib.fmi2SetReal(self.c, self._vrs(names), len(names), real_array(values.values()))

    def get(self, *names):
        """Returns (status, list of values)."""
        buf = (fmi2Real * len(names))()
        status = self.lib.fmi2GetReal(self.c, self._vrs(names), len(names), buf)
        return status, list(buf)

    def values(self, *names):
        status, v = self.get(*names)
        assert status == OK, f"fmi2GetReal({names}) returned {status}\n{self.messages()}"
        return v

    # --- FMU state ---
    def get_state(self, state=None):
        s = fmi2FMUstate(state) if state is not None else fmi2FMUstate()
        status = self.lib.fmi2GetFMUstate(self.c, byref(s))
        return status, s

    def set_state(self, state):
        return self.lib.fmi2SetFMUstate(self.c, state)

    def free_state(self, state):
        return self.lib.fmi2FreeFMUstate(self.c, byref(state))

    def serialize(self, state):
        size = c_size_t()
        status = self.lib.fmi2SerializedFMUstateSize(self.c, state, byref(size))
        if status != OK:
            return status, None
        buf = ctypes.create_string_buffer(size.value)
        status = self.lib.fmi2SerializeFMUstate(self.c, state, buf, size.value)
        return status, buf.raw[: size.value]

    def deserialize(self, data: bytes):
        buf = ctypes.create_string_buffer(data, len(data))
        s = fmi2FMUstate()
        status = self.lib.fmi2DeSerializeFMUstate(self.c, buf, len(data), byref(s))
        return status, s
