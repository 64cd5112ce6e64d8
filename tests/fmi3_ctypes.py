"""Minimal, independent ctypes binding of the FMI 3.0 Co-Simulation and Model Exchange C API
(signatures from fmpy's copy of fmi3FunctionTypes.h). Every call returns the raw ``fmi3Status``, so tests can
check the exact return code of illegal calls; a Python log callback records every message."""

from __future__ import annotations

import ctypes
import pathlib
import re
from ctypes import CFUNCTYPE, POINTER, byref, c_bool, c_char_p, c_double, c_int, c_int32, c_int64
from ctypes import c_size_t, c_uint32, c_uint8, c_void_p

import fmpy

OK, WARNING, DISCARD, ERROR, FATAL = range(5)

fmi3Instance = c_void_p
fmi3ValueReference = c_uint32
fmi3Status = c_int
# void logMessage(fmi3InstanceEnvironment, fmi3Status, fmi3String category, fmi3String message)
fmi3LogMessageCallback = CFUNCTYPE(None, c_void_p, c_int, c_char_p, c_char_p)

_I = fmi3Instance
_VR = POINTER(fmi3ValueReference)

SIGNATURES = {
    "fmi3GetVersion": (c_char_p, []),
    "fmi3InstantiateCoSimulation": (
        fmi3Instance,
        [c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_bool, c_bool, _VR, c_size_t, c_void_p,
         fmi3LogMessageCallback, c_void_p],
    ),
    "fmi3InstantiateModelExchange": (
        fmi3Instance, [c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_void_p, fmi3LogMessageCallback]),
    "fmi3FreeInstance": (None, [_I]),
    "fmi3EnterInitializationMode": (fmi3Status, [_I, c_bool, c_double, c_double, c_bool, c_double]),
    "fmi3ExitInitializationMode": (fmi3Status, [_I]),
    "fmi3EnterEventMode": (fmi3Status, [_I]),
    "fmi3UpdateDiscreteStates": (fmi3Status, [_I] + [POINTER(c_bool)] * 5 + [POINTER(c_double)]),
    "fmi3Terminate": (fmi3Status, [_I]),
    "fmi3Reset": (fmi3Status, [_I]),
    "fmi3GetFloat64": (fmi3Status, [_I, _VR, c_size_t, POINTER(c_double), c_size_t]),
    "fmi3SetFloat64": (fmi3Status, [_I, _VR, c_size_t, POINTER(c_double), c_size_t]),
    "fmi3GetInt32": (fmi3Status, [_I, _VR, c_size_t, POINTER(c_int32), c_size_t]),
    "fmi3GetInt64": (fmi3Status, [_I, _VR, c_size_t, POINTER(c_int64), c_size_t]),
    "fmi3SetInt64": (fmi3Status, [_I, _VR, c_size_t, POINTER(c_int64), c_size_t]),
    "fmi3GetClock": (fmi3Status, [_I, _VR, c_size_t, POINTER(c_bool)]),
    "fmi3GetFMUState": (fmi3Status, [_I, POINTER(c_void_p)]),
    "fmi3SetFMUState": (fmi3Status, [_I, c_void_p]),
    "fmi3FreeFMUState": (fmi3Status, [_I, POINTER(c_void_p)]),
    "fmi3SerializedFMUStateSize": (fmi3Status, [_I, c_void_p, POINTER(c_size_t)]),
    "fmi3SerializeFMUState": (fmi3Status, [_I, c_void_p, POINTER(c_uint8), c_size_t]),
    "fmi3DeserializeFMUState": (fmi3Status, [_I, POINTER(c_uint8), c_size_t, POINTER(c_void_p)]),
    # Model Exchange
    "fmi3EnterContinuousTimeMode": (fmi3Status, [_I]),
    "fmi3CompletedIntegratorStep": (fmi3Status, [_I, c_bool, POINTER(c_bool), POINTER(c_bool)]),
    "fmi3SetTime": (fmi3Status, [_I, c_double]),
    "fmi3SetContinuousStates": (fmi3Status, [_I, POINTER(c_double), c_size_t]),
    "fmi3GetContinuousStates": (fmi3Status, [_I, POINTER(c_double), c_size_t]),
    "fmi3GetContinuousStateDerivatives": (fmi3Status, [_I, POINTER(c_double), c_size_t]),
    "fmi3GetEventIndicators": (fmi3Status, [_I, POINTER(c_double), c_size_t]),
    "fmi3GetNominalsOfContinuousStates": (fmi3Status, [_I, POINTER(c_double), c_size_t]),
    "fmi3GetNumberOfContinuousStates": (fmi3Status, [_I, POINTER(c_size_t)]),
    "fmi3GetNumberOfEventIndicators": (fmi3Status, [_I, POINTER(c_size_t)]),
    "fmi3DoStep": (
        fmi3Status,
        [_I, c_double, c_double, c_bool, POINTER(c_bool), POINTER(c_bool), POINTER(c_bool), POINTER(c_double)],
    ),
}


def header_functions() -> list[str]:
    """Every function fmi3Functions.h declares (fmpy ships the standard's headers)."""
    header = pathlib.Path(fmpy.__file__).parent / "c-code" / "fmi3Functions.h"
    return re.findall(r"^FMI3_Export\s+\w+\s+(fmi3\w+);", header.read_text(), re.M)


class Library:
    def __init__(self, path):
        self.dll = ctypes.CDLL(str(path))
        for name, (res, args) in SIGNATURES.items():
            f = getattr(self.dll, name)
            f.restype, f.argtypes = res, args

    def __getattr__(self, name):
        return getattr(self.dll, name)


class Instance:
    """One CS instance (ME with ``model_exchange=True``); ``log`` holds (status, category,
    message) of each logged line."""

    def __init__(self, lib, token, name="inst", event_mode=False, early_return=False, n_required=0,
                 model_exchange=False):
        self.lib = lib
        self.log = []
        self._cb = fmi3LogMessageCallback(
            lambda env, status, cat, msg: self.log.append((status, cat.decode(), msg.decode())))
        if model_exchange:
            self.c = lib.fmi3InstantiateModelExchange(
                name.encode() if name is not None else None, token.encode(), b"", False, False, None,
                self._cb)
            return
        required = (fmi3ValueReference * max(n_required, 1))(*range(1, n_required + 1))
        self.c = lib.fmi3InstantiateCoSimulation(
            name.encode() if name is not None else None, token.encode(), b"", False, False,
            event_mode, early_return, required, n_required, None, self._cb, None)

    def messages(self) -> str:
        return "\n".join(m for _, _, m in self.log)

    def init(self, start=0.0, stop=None):
        return (self.lib.fmi3EnterInitializationMode(self.c, False, 0.0, start, stop is not None, stop or 0.0),
                self.lib.fmi3ExitInitializationMode(self.c))

    def get_float64(self, vrs):
        vr = (fmi3ValueReference * len(vrs))(*vrs)
        out = (c_double * len(vrs))()
        status = self.lib.fmi3GetFloat64(self.c, vr, len(vrs), out, len(vrs))
        return status, list(out)

    def set_float64(self, vrs, values):
        vr = (fmi3ValueReference * len(vrs))(*vrs)
        v = (c_double * len(vrs))(*values)
        return self.lib.fmi3SetFloat64(self.c, vr, len(vrs), v, len(vrs))

    def states(self, n, function="fmi3GetContinuousStates"):
        """(status, values) of an ME array getter with n elements."""
        out = (c_double * max(n, 1))()
        status = getattr(self.lib, function)(self.c, out, n)
        return status, list(out)[:n]

    def derivatives(self, n):
        return self.states(n, "fmi3GetContinuousStateDerivatives")

    def set_states(self, x):
        v = (c_double * max(len(x), 1))(*x)
        return self.lib.fmi3SetContinuousStates(self.c, v, len(x))

    def do_step(self, t, h):
        event, term, early, last = c_bool(), c_bool(), c_bool(), c_double()
        status = self.lib.fmi3DoStep(self.c, t, h, True, byref(event), byref(term), byref(early), byref(last))
        return status, term.value, last.value

    def free(self):
        if self.c:
            self.lib.fmi3FreeInstance(self.c)
            self.c = None
