"""vdcosim: the project's co-simulation master (the Rust ``cosim`` library) for Python.

Runs FMI 2.0 Co-Simulation systems described in SSP 1.0 (and single FMUs) exactly as
``cosim run`` / ``cosim simulate`` do, with the results in memory as NumPy structured arrays
(``time`` plus one field per recorded variable, named as the CSV columns: ``instance.variable``
for a system, ``variable`` for one FMU)::

    import vdcosim
    r = vdcosim.run("systems/exp3_quarter_car.ssp", stop_time=5, set={"car.cs": 1500})
    r["car.zs"]                              # a column
    s = vdcosim.System("systems/exp3_quarter_car.ssp")   # load once ...
    for c in (500, 1000, 2000):
        s.reset(); s.set("car.cs", c); rows = s.run()    # ... run many times

Errors raise :class:`SimulationError` with the message ``cosim`` prints, plus where it
happened and the rows up to it.
"""

from __future__ import annotations

import os
from typing import Any, Iterable, Mapping, Optional, Sequence, Union

import numpy as np

from ._vdcosim import ALGORITHMS, SimulationError
from ._vdcosim import Loaded as _Loaded
from ._vdcosim import glob_match
from ._vdcosim import info as _info
from . import lab
from .plot import plot

__all__ = [
    "ALGORITHMS",
    "Result",
    "SimulationError",
    "System",
    "glob_match",
    "info",
    "lab",
    "plot",
    "run",
    "simulate",
    "to_dataframe",
]

PathLike = Union[str, "os.PathLike[str]"]

# numpy dtypes of the FMI types, as fmpy's simulate_fmu gives them
_DTYPES = {
    "Real": np.float64,
    "Integer": np.int32,
    "Enumeration": np.int32,
    "Boolean": np.bool_,
    "String": object,
}


class Result(np.ndarray):
    """The rows of a run: a NumPy structured array (``time`` and the recorded columns), as
    fmpy's ``simulate_fmu`` returns, with what else the run reported:

    - ``end_time``: the time of the last row;
    - ``terminated_by``: ``(instance, time)`` when an FMU ended the simulation early, else None;
    - ``stepping_seconds``: wall-clock time of the stepping.
    """

    end_time: Optional[float]
    terminated_by: Optional[tuple]
    stepping_seconds: Optional[float]

    def __array_finalize__(self, obj: Any) -> None:
        for k in ("end_time", "terminated_by", "stepping_seconds"):
            setattr(self, k, getattr(obj, k, None))

    def __getitem__(self, key):
        out = super().__getitem__(key)
        # a column is a plain array (np.max(rows["x"]) a number, not a 0-d Result)
        if isinstance(out, np.ndarray) and out.dtype.names is None:
            return out.view(np.ndarray)
        return out

    def to_dataframe(self):
        """The rows as a pandas DataFrame (the columns as here; needs pandas)."""
        return to_dataframe(self)


def to_dataframe(result: np.ndarray):
    """A structured array of rows (a :class:`Result`, or fmpy's) as a pandas DataFrame."""
    import pandas as pd

    return pd.DataFrame({name: np.asarray(result[name]) for name in result.dtype.names})


def _result(raw: Mapping[str, Any]) -> Result:
    time = np.frombuffer(raw["time"], dtype=np.float64)
    names = list(raw["names"])
    dtype = [("time", np.float64)] + [(n, _DTYPES[t]) for n, t in zip(names, raw["types"])]
    out = np.empty(len(time), dtype=dtype).view(Result)
    out["time"] = time
    for name, ty, numbers, texts in zip(names, raw["types"], raw["numbers"], raw["texts"]):
        if ty == "String":
            out[name] = texts
        else:
            # Integer and Boolean travel as exact float64 values
            out[name] = np.frombuffer(numbers, dtype=np.float64)
    out.end_time = raw.get("end_time")
    out.terminated_by = raw.get("terminated_by")
    out.stepping_seconds = raw.get("stepping_seconds")
    return out


def _with_rows(f, *args, **kwargs):
    """Call into the extension; the raw rows an error carries become ``rows``."""
    try:
        return f(*args, **kwargs)
    except (SimulationError, KeyboardInterrupt) as e:
        raw = getattr(e, "_raw", None)
        if raw is not None or isinstance(e, SimulationError):
            e.rows = _result(raw) if raw is not None else None
        raise


def _text(value: Any) -> str:
    """A Python value as ``--set`` would spell it (floats in full precision)."""
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    if isinstance(value, str):
        return value
    raise TypeError(f"a start value must be a number, a bool or a str, not {type(value).__name__}")


def _patterns(record: Union[None, str, Iterable[str]]) -> Optional[list]:
    if record is None:
        return None
    if isinstance(record, str):
        return [record]
    return list(record)


def _input(signals: Optional[np.ndarray]):
    """fmpy's input convention: a structured array, ``time`` first, then one field per input."""
    if signals is None:
        return None
    names = getattr(getattr(signals, "dtype", None), "names", None)
    if not names or names[0] != "time":
        raise TypeError("input must be a structured array whose first field is 'time' (as for fmpy)")
    times = np.asarray(signals["time"], dtype=np.float64).tolist()
    columns = [(n, np.asarray(signals[n], dtype=np.float64).tolist()) for n in names[1:]]
    return times, columns


class System:
    """A system (``.ssp``, ``.ssd``, a directory) or one FMU (``.fmu``), loaded once.

    Whole runs: :meth:`set` values, :meth:`run`, :meth:`reset` -- without reloading or
    unpacking the FMUs. Step-wise: :meth:`initialize`, then :meth:`step`, :meth:`get` and
    :meth:`set` between steps, :meth:`terminate` (or use the System as a context manager).
    """

    def __init__(self, path: PathLike):
        p = os.fspath(path)
        self.path = p
        if p.lower().endswith(".fmu"):
            self._s = _with_rows(_Loaded.fmu, p)
        else:
            self._s = _with_rows(_Loaded.system, p)

    def __repr__(self) -> str:
        return f"vdcosim.System({self.path!r})"

    def __enter__(self) -> "System":
        return self

    def __exit__(self, *exc) -> None:
        self.terminate()

    @property
    def name(self) -> str:
        """The system's (or the FMU's model) name."""
        return self._s.name

    @property
    def instances(self) -> list:
        """The instance names."""
        return self._s.instances

    @property
    def time(self) -> Optional[float]:
        """The time of the step-wise run (None when none is initialized)."""
        return self._s.time

    def columns(self, record: Union[None, str, Iterable[str]] = None) -> list:
        """The column names a run with ``record`` gives (besides ``time``)."""
        return _with_rows(self._s.columns, _patterns(record))

    def set(self, name: Union[str, Mapping[str, Any], None] = None, value: Any = None, **values: Any) -> "System":
        """Give values: ``set("car.cs", 1500)``, ``set({"car.cs": 1500, "car.ms": 250})``.

        Before :meth:`initialize` (or between whole runs) they are start values / parameters,
        as ``cosim run --set`` (one FMU: ``cosim simulate --start-value``), kept until
        :meth:`reset`. During a step-wise run the value is set on the instance at once.
        """
        items: list = []
        if isinstance(name, Mapping):
            items.extend(name.items())
        elif name is not None:
            items.append((name, value))
        items.extend(values.items())
        for n, v in items:
            _with_rows(self._s.set, n, _text(v))
        return self

    def reset(self) -> "System":
        """Take back every value given with :meth:`set`: the system as loaded."""
        self._s.reset()
        return self

    def run(
        self,
        stop_time: Optional[float] = None,
        step_size: Optional[float] = None,
        start_time: Optional[float] = None,
        set: Optional[Mapping[str, Any]] = None,
        record: Union[None, str, Iterable[str]] = None,
        output_interval: Optional[float] = None,
        algorithm: str = "gauss-seidel",
        tolerance: Optional[float] = None,
        max_steps: Optional[int] = None,
        input: Optional[np.ndarray] = None,
        as_dataframe: bool = False,
    ):
        """One whole run, as ``cosim run`` makes it; returns a :class:`Result` (a DataFrame
        with ``as_dataframe=True``).

        Unset times come from the system's DefaultExperiment (else start 0, stop start + 1);
        the step size from it, else the smallest FMU stepSize, else 1e-3; rows every
        ``output_interval`` (a multiple of the step; default the system's results annotation,
        else every step). ``record``: globs on the column names; None records what the
        system's results annotation names, ``[]`` every output. ``set`` is :meth:`set` before
        the run (the values stay). ``input`` (one FMU only): fmpy's input array.
        """
        if set:
            self.set(set)
        rows = _result(
            _with_rows(
                self._s.run,
                start=_float(start_time),
                stop=_float(stop_time),
                step=_float(step_size),
                output_interval=_float(output_interval),
                algorithm=algorithm,
                record=_patterns(record),
                tolerance=_float(tolerance),
                max_steps=max_steps,
                input=_input(input),
            )
        )
        return rows.to_dataframe() if as_dataframe else rows

    def initialize(
        self,
        start_time: Optional[float] = None,
        stop_time: Optional[float] = None,
        algorithm: str = "gauss-seidel",
        tolerance: Optional[float] = None,
    ) -> float:
        """Begin a step-wise run (instantiate, start values, initialization); returns the start
        time. ``stop_time`` is what the FMUs are told (fmi2SetupExperiment)."""
        return _with_rows(
            self._s.initialize,
            start=_float(start_time),
            stop=_float(stop_time),
            algorithm=algorithm,
            tolerance=_float(tolerance),
        )

    def step(self, h: float) -> float:
        """One communication step of ``h`` seconds; returns the new time."""
        return _with_rows(self._s.step, float(h))

    def get(self, name: str):
        """The current value of ``name`` (``instance.variable``; one FMU: ``variable``)."""
        return _with_rows(self._s.get, name)

    def terminate(self) -> None:
        """End the step-wise run (fmi2Terminate; the instances are freed)."""
        _with_rows(self._s.terminate)


def _float(v: Optional[float]) -> Optional[float]:
    return None if v is None else float(v)


def run(
    system: Union[PathLike, System],
    stop_time: Optional[float] = None,
    step_size: Optional[float] = None,
    start_time: Optional[float] = None,
    set: Optional[Mapping[str, Any]] = None,
    record: Union[None, str, Iterable[str]] = None,
    output_interval: Optional[float] = None,
    algorithm: str = "gauss-seidel",
    tolerance: Optional[float] = None,
    max_steps: Optional[int] = None,
    as_dataframe: bool = False,
):
    """Run an SSP system (``.ssp``, ``.ssd`` or a directory) as ``cosim run`` does; see
    :meth:`System.run`. Returns a :class:`Result` (the same columns and values as the CSV
    ``cosim run`` writes), or a DataFrame with ``as_dataframe=True``."""
    s = system if isinstance(system, System) else System(system)
    return s.run(
        stop_time=stop_time,
        step_size=step_size,
        start_time=start_time,
        set=set,
        record=record,
        output_interval=output_interval,
        algorithm=algorithm,
        tolerance=tolerance,
        max_steps=max_steps,
        as_dataframe=as_dataframe,
    )


def simulate(
    fmu: PathLike,
    start_time: Optional[float] = None,
    stop_time: Optional[float] = None,
    step_size: Optional[float] = None,
    output_interval: Optional[float] = None,
    start_values: Optional[Mapping[str, Any]] = None,
    input: Optional[np.ndarray] = None,
    output: Union[None, str, Sequence[str]] = None,
    relative_tolerance: Optional[float] = None,
    max_steps: Optional[int] = None,
    as_dataframe: bool = False,
):
    """Simulate one FMU as ``cosim simulate`` does, with fmpy's ``simulate_fmu`` argument
    names: ``start_values`` by variable name, ``input`` a structured array (``time``, then
    input names; continuous inputs interpolated linearly, discrete ones held), ``output`` the
    variables (globs) to record (default: every output). Unlike fmpy, the default output
    interval is the step size (as for ``cosim simulate``), not a 500th of the run."""
    s = System(fmu)
    if start_values:
        s.set(start_values)
    return s.run(
        stop_time=stop_time,
        step_size=step_size,
        start_time=start_time,
        record=[] if output is None else _patterns(output),
        output_interval=output_interval,
        tolerance=relative_tolerance,
        max_steps=max_steps,
        input=input,
        as_dataframe=as_dataframe,
    )


def info(path: PathLike) -> dict:
    """What ``cosim info`` shows, as a dict. An FMU: ``model_name``, ``fmi_version``,
    ``co_simulation`` (capabilities), ``default_experiment``, ``variables`` (a list of dicts:
    name, value_reference, causality, variability, type, unit, start, description,
    ``alias_of``: for an FMI 3.0 ``<Alias>``, the name of the variable it is another name
    of, else None). A system:

    - ``name``, ``default_experiment``, ``results`` (the SSD's results annotation);
    - ``instances``: name -> the FMU's description, plus ``source``, ``step_size`` (its own
      communication step, None: the base step) and ``base_steps`` (it steps every that many
      base steps; None when a step size is no multiple of the base step, see
      ``rate_error``);
    - ``base_step``: the step a run takes by default; ``rate_error``: why the step sizes do
      not fit it (the message ``cosim run`` would give), else None;
    - ``connections``: dicts from, to, type, factor, offset and ``map`` (a mapping
      transformation's table, source value -> target value, else None);
    - ``loops``: the algebraic loops (iterated by a run), each a list of its connections as
      ``(from, to)`` pairs, in the order ``cosim info`` prints them;
    - ``connectors``: the system connectors of nested systems, recordable as columns: dicts
      name (``sub.out``), source (the variable driving it), factor and offset (its value is
      ``factor * source + offset``);
    - ``parameters``: ``instance.variable`` -> value.

    ::

        d = vdcosim.info("loop.ssp")
        d["loops"]          # [[("a1.y", "a2.u1"), ("a2.y", "a1.u1")]]
        d["instances"]["a1"]["base_steps"], d["base_step"]   # 2, 0.001
    """
    return _with_rows(_info, os.fspath(path))
