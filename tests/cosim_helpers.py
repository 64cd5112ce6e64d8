"""Helpers for the tests of the `cosim` co-simulation master (tests/test_cosim_*.py).

- locating and running the binary (`cosim_path`, `run_cosim`, `assert_clean_error`),
- building the third-party test FMUs with pythonfmu (`build_third_party_fmus`),
- writing SSP 1.0 systems (`Comp`, `Conn`, `ssd_xml`, `make_ssp`, `ssv_xml`),
- reading result CSVs (`Result`) and writing input CSVs (`write_input_csv`),
- comparisons against the references (`assert_close`).

Every expected value in the tests comes from an independent reference: fmpy (`simulate_fmu`,
`fmpy.ssp.simulation.simulate_ssp`), a closed form or a hand computation.
"""

from __future__ import annotations

import csv
import os
import pathlib
import re
import shutil
import subprocess
import sys
import sysconfig
import zipfile
from dataclasses import dataclass, field
from typing import Iterable, Sequence

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
THIRD_PARTY_DIR = pathlib.Path(__file__).resolve().parent / "third_party_fmus"
THIRD_PARTY_MODELS = ("Gain", "Counter", "Ramp", "Failing", "Stopper")

NS_SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
NS_SSC = "http://ssp-standard.org/SSP1/SystemStructureCommon"
NS_SSV = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
NAMESPACES = f'xmlns:ssd="{NS_SSD}" xmlns:ssc="{NS_SSC}" xmlns:ssv="{NS_SSV}"'

COSIM_HINT = (
    "build it with `cargo build --release -p cosim-cli` (or scripts/build.sh / scripts/test.sh), "
    "or point the environment variable COSIM at the binary"
)
TIMEOUT = 120  # seconds per cosim invocation (runs are short; this only catches hangs)


# ------------------------------------------------------------------ the binary

def cosim_path() -> pathlib.Path:
    """The cosim binary: $COSIM, else target/release/cosim. A missing binary is a test failure."""
    env = os.environ.get("COSIM")
    path = pathlib.Path(env).expanduser() if env else ROOT / "target" / "release" / "cosim"
    if not path.is_file() or not os.access(path, os.X_OK):
        pytest.fail(f"cosim binary not found (or not executable): {path}\n{COSIM_HINT}", pytrace=False)
    return path.resolve()


def python_shared_lib() -> str | None:
    """The libpython of the interpreter running the tests (pythonfmu FMUs need its symbols)."""
    libdir = sysconfig.get_config_var("LIBDIR")
    for name in (sysconfig.get_config_var("INSTSONAME"), sysconfig.get_config_var("LDLIBRARY")):
        if libdir and name:
            p = pathlib.Path(libdir) / name
            if p.is_file() and p.suffix != ".a":
                return str(p)
    return None


def cosim_env(preload_python: bool = True) -> dict:
    """Environment for cosim runs.

    pythonfmu 0.7.0's binary (libpythonfmu-export.so) leaves the CPython C-API symbols
    undefined and has no DT_NEEDED entry for libpython, so it can only be dlopen'ed into a
    process that already has libpython loaded globally (fmpy's Python process has). A
    non-Python host such as cosim therefore needs libpython preloaded; this is a property of
    pythonfmu FMUs, not of the master. RUST_BACKTRACE is removed so a panic would show
    Rust's "note: run with `RUST_BACKTRACE=1`" hint, which the error tests look for.
    """
    env = dict(os.environ)
    env.pop("RUST_BACKTRACE", None)
    env.pop("RUST_LIB_BACKTRACE", None)
    if preload_python:
        lib = python_shared_lib()
        if lib:
            env["LD_PRELOAD"] = (lib + " " + env.get("LD_PRELOAD", "")).strip()
    return env


def run_cosim(args: Sequence, cwd=None, preload_python=True, timeout=TIMEOUT, env_extra=None
              ) -> subprocess.CompletedProcess:
    cmd = [str(cosim_path())] + [str(a) for a in args]
    env = {**cosim_env(preload_python), **(env_extra or {})}
    try:
        return subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        pytest.fail(f"cosim timed out after {timeout} s: {' '.join(cmd)}", pytrace=False)


def describe(proc: subprocess.CompletedProcess) -> str:
    return (f"command: {' '.join(map(str, proc.args))}\nexit code: {proc.returncode}\n"
            f"--- stdout ---\n{proc.stdout}\n--- stderr ---\n{proc.stderr}")


def check_ok(proc: subprocess.CompletedProcess) -> subprocess.CompletedProcess:
    assert proc.returncode == 0, "cosim failed\n" + describe(proc)
    assert "panicked" not in proc.stderr, describe(proc)
    return proc


def stderr_lines(proc) -> list[str]:
    return [line for line in proc.stderr.splitlines() if line.strip()]


def assert_no_panic(proc):
    assert "panicked" not in proc.stderr, "cosim panicked\n" + describe(proc)
    assert "RUST_BACKTRACE" not in proc.stderr, "cosim panicked (backtrace hint)\n" + describe(proc)
    assert proc.returncode >= 0, f"cosim killed by signal {-proc.returncode}\n" + describe(proc)


def assert_clean_error(proc, *must_contain: str, pattern: str | None = None) -> str:
    """Non-zero exit, no panic, exactly one non-empty stderr line starting with `error:`.
    Each string in must_contain must appear in that line (case-insensitive); `pattern` is a
    regex the line must match. Returns the line."""
    assert_no_panic(proc)
    assert proc.returncode != 0, "expected a non-zero exit code\n" + describe(proc)
    lines = stderr_lines(proc)
    assert len(lines) == 1, f"expected exactly one non-empty stderr line, got {len(lines)}\n" + describe(proc)
    line = lines[0]
    assert line.startswith("error:"), "stderr line must start with 'error:'\n" + describe(proc)
    for s in must_contain:
        assert s.lower() in line.lower(), f"error message should mention {s!r}\n" + describe(proc)
    if pattern is not None:
        assert re.search(pattern, line), f"error message should match /{pattern}/\n" + describe(proc)
    return line


# ------------------------------------------------------------------ the lab systems

def lab_system(name: str) -> str:
    """systems/<name>.ssp, built by scripts/build.sh."""
    path = ROOT / "systems" / f"{name}.ssp"
    if not path.is_file():
        pytest.fail(f"{path} missing: build it with `bash scripts/build.sh`", pytrace=False)
    return str(path)


def run_lab(ssp, tmp_path, *args) -> "Result":
    """`cosim run SSP ARGS` into a new CSV in tmp_path; the result, after checking the exit."""
    out = tmp_path / f"result{len(list(tmp_path.glob('result*.csv')))}.csv"
    check_ok(run_cosim(["run", ssp, "--output", out, *args]))
    return Result(out)


# ------------------------------------------------------------------ pythonfmu FMUs

def build_third_party_fmus(dest: pathlib.Path, models: Sequence[str] = THIRD_PARTY_MODELS
                           ) -> dict[str, pathlib.Path]:
    """Build tests/third_party_fmus/<Model>.py (every one in THIRD_PARTY_MODELS, or `models`)
    into dest/<Model>.fmu with pythonfmu (in a subprocess, so the model modules never enter
    this interpreter's module cache)."""
    out = {}
    for model in models:
        script = THIRD_PARTY_DIR / f"{model}.py"
        proc = subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f", str(script), "--dest", str(dest)],
                              capture_output=True, text=True, timeout=120,
                              env={**os.environ, "PYTHONDONTWRITEBYTECODE": "1"})
        fmu = dest / f"{model}.fmu"
        if proc.returncode != 0 or not fmu.is_file():
            pytest.fail(f"pythonfmu build of {script} failed:\n{proc.stdout}\n{proc.stderr}", pytrace=False)
        out[model] = fmu
    shutil.rmtree(THIRD_PARTY_DIR / "__pycache__", ignore_errors=True)
    return out


def repack_fmu(src, dest, drop_prefix: str | None = None, replace: dict | None = None) -> pathlib.Path:
    """Copy an FMU, leaving out members under drop_prefix and replacing members
    (arcname -> bytes, or a callable old_bytes -> new_bytes)."""
    replace = replace or {}
    dest = pathlib.Path(dest)
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dest, "w", zipfile.ZIP_DEFLATED) as zout:
        for info in zin.infolist():
            if drop_prefix and info.filename.startswith(drop_prefix):
                continue
            data = zin.read(info.filename)
            if info.filename in replace:
                r = replace[info.filename]
                data = r(data) if callable(r) else r
            zout.writestr(info.filename, data)
    return dest


# ------------------------------------------------------------------ SSP writing

@dataclass
class Comp:
    """A component of a system. connectors: (name, kind[, type[, unit]]); params: inline
    ssv:ParameterSet values (Python float/int/bool/str -> ssv:Real/Integer/Boolean/String);
    ssv: `source` of an external parameter-set binding (a file in the archive)."""

    name: str
    fmu: pathlib.Path
    connectors: list = field(default_factory=list)
    params: dict | None = None
    ssv: str | None = None
    source: str | None = None  # default: resources/<fmu file name>


@dataclass
class Conn:
    start_element: str
    start_connector: str
    end_element: str
    end_connector: str
    factor: float | None = None
    offset: float | None = None


def xml_escape(s) -> str:
    return (str(s).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
            .replace('"', "&quot;"))


def _num(v) -> str:
    return repr(float(v))


def ssv_parameters(params: dict, indent: str) -> str:
    lines = [f"{indent}<ssv:Parameters>"]
    for name, value in params.items():
        if isinstance(value, bool):
            typed = f'<ssv:Boolean value="{str(value).lower()}"/>'
        elif isinstance(value, int):
            typed = f'<ssv:Integer value="{value}"/>'
        elif isinstance(value, float):
            typed = f'<ssv:Real value="{_num(value)}"/>'
        else:
            typed = f'<ssv:String value="{xml_escape(value)}"/>'
        lines.append(f'{indent}  <ssv:Parameter name="{xml_escape(name)}">{typed}</ssv:Parameter>')
    lines.append(f"{indent}</ssv:Parameters>")
    return "\n".join(lines)


def ssv_xml(params: dict, name="parameters") -> str:
    """A standalone .ssv file (ssv:ParameterSet, SSP 1.0)."""
    return (f'<?xml version="1.0" encoding="UTF-8"?>\n'
            f'<ssv:ParameterSet {NAMESPACES} version="1.0" name="{xml_escape(name)}">\n'
            f'{ssv_parameters(params, "  ")}\n'
            f'</ssv:ParameterSet>\n')


def _binding_element(params: dict, indent: str, name="inline") -> str:
    """An ssd:ParameterBinding with an inline ssv:ParameterSet."""
    return (f"{indent}<ssd:ParameterBinding>\n"
            f"{indent}  <ssd:ParameterValues>\n"
            f'{indent}    <ssv:ParameterSet version="1.0" name="{xml_escape(name)}">\n'
            f"{ssv_parameters(params, indent + '      ')}\n"
            f"{indent}    </ssv:ParameterSet>\n"
            f"{indent}  </ssd:ParameterValues>\n"
            f"{indent}</ssd:ParameterBinding>")


def _connector(c, indent: str) -> str:
    name, kind = c[0], c[1]
    typ = c[2] if len(c) > 2 else None
    unit = c[3] if len(c) > 3 else None
    if typ is None:
        return f'{indent}<ssd:Connector name="{xml_escape(name)}" kind="{kind}"/>'
    unit_attr = f' unit="{xml_escape(unit)}"' if unit else ""
    return (f'{indent}<ssd:Connector name="{xml_escape(name)}" kind="{kind}">'
            f"<ssc:{typ}{unit_attr}/></ssd:Connector>")


def ssd_xml(name: str, comps: Iterable[Comp], conns: Iterable[Conn] = (), units: dict | None = None,
            start_time: float | None = None, stop_time: float | None = None,
            system_params: dict | None = None) -> str:
    """SystemStructure.ssd text (SSP 1.0). units: name -> dict of BaseUnit attributes
    (e.g. {"mm": {"m": 1, "factor": 0.001}})."""
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           f'<ssd:SystemStructureDescription {NAMESPACES} version="1.0" name="{xml_escape(name)}">',
           f'  <ssd:System name="{xml_escape(name)}">']
    if system_params:
        out += ["    <ssd:ParameterBindings>", _binding_element(system_params, "      ", name="system"),
                "    </ssd:ParameterBindings>"]
    out.append("    <ssd:Elements>")
    for c in comps:
        source = c.source if c.source is not None else f"resources/{pathlib.Path(c.fmu).name}"
        out.append(f'      <ssd:Component name="{xml_escape(c.name)}" type="application/x-fmu-sharedlibrary" '
                   f'source="{xml_escape(source)}">')
        if c.connectors:
            out.append("        <ssd:Connectors>")
            out += [_connector(k, "          ") for k in c.connectors]
            out.append("        </ssd:Connectors>")
        if c.params or c.ssv:
            out.append("        <ssd:ParameterBindings>")
            if c.ssv:
                out.append(f'          <ssd:ParameterBinding type="application/x-ssp-parameter-set" '
                           f'source="{xml_escape(c.ssv)}"/>')
            if c.params:
                out.append(_binding_element(c.params, "          "))
            out.append("        </ssd:ParameterBindings>")
        out.append("      </ssd:Component>")
    out.append("    </ssd:Elements>")
    conns = list(conns)
    if conns:
        out.append("    <ssd:Connections>")
        for k in conns:
            attrs = (f'startElement="{xml_escape(k.start_element)}" startConnector="{xml_escape(k.start_connector)}" '
                     f'endElement="{xml_escape(k.end_element)}" endConnector="{xml_escape(k.end_connector)}"')
            if k.factor is None and k.offset is None:
                out.append(f"      <ssd:Connection {attrs}/>")
            else:
                f = "" if k.factor is None else f' factor="{_num(k.factor)}"'
                o = "" if k.offset is None else f' offset="{_num(k.offset)}"'
                out.append(f"      <ssd:Connection {attrs}><ssc:LinearTransformation{f}{o}/></ssd:Connection>")
        out.append("    </ssd:Connections>")
    out.append("  </ssd:System>")
    if units:
        out.append("  <ssd:Units>")
        for uname, base in units.items():
            battrs = " ".join(f'{k}="{v}"' for k, v in base.items())
            out.append(f'    <ssc:Unit name="{xml_escape(uname)}"><ssc:BaseUnit {battrs}/></ssc:Unit>')
        out.append("  </ssd:Units>")
    if start_time is not None or stop_time is not None:
        st = "" if start_time is None else f' startTime="{_num(start_time)}"'
        sp = "" if stop_time is None else f' stopTime="{_num(stop_time)}"'
        out.append(f"  <ssd:DefaultExperiment{st}{sp}/>")
    out.append("</ssd:SystemStructureDescription>")
    return "\n".join(out) + "\n"


def write_zip(path, members: dict) -> pathlib.Path:
    """members: arcname -> bytes | str | pathlib.Path (a file to copy)."""
    path = pathlib.Path(path)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        for arcname, content in members.items():
            if isinstance(content, pathlib.Path):
                z.write(content, arcname)
            else:
                z.writestr(arcname, content)
    return path


def make_ssp(path, comps: Sequence[Comp], conns: Sequence[Conn] = (), extra: dict | None = None,
             validate=True, **ssd_kwargs) -> pathlib.Path:
    """Write an .ssp archive: SystemStructure.ssd + resources/<fmu> for every component FMU
    + extra members. validate: check the SSD with fmpy's SSP 1.0 schema validation."""
    path = pathlib.Path(path)
    members = {"SystemStructure.ssd": ssd_xml(path.stem, comps, conns, **ssd_kwargs)}
    for c in comps:
        if c.source is None:
            members[f"resources/{pathlib.Path(c.fmu).name}"] = pathlib.Path(c.fmu)
    members.update(extra or {})
    write_zip(path, members)
    if validate:
        from fmpy.ssp.ssd import read_ssd
        read_ssd(str(path), validate=True)  # raises on a schema violation
    return path


def make_system_dir(directory, comps: Sequence[Comp], conns: Sequence[Conn] = (), ssd_name="SystemStructure.ssd",
                    **ssd_kwargs) -> pathlib.Path:
    """A system as a directory (or a bare .ssd when ssd_name is not SystemStructure.ssd):
    the SSD file and resources/<fmu> next to it. Returns the SSD path."""
    directory = pathlib.Path(directory)
    (directory / "resources").mkdir(parents=True, exist_ok=True)
    for c in comps:
        shutil.copy(c.fmu, directory / "resources" / pathlib.Path(c.fmu).name)
    ssd = directory / ssd_name
    ssd.write_text(ssd_xml(pathlib.Path(ssd_name).stem, comps, conns, **ssd_kwargs))
    return ssd


# ------------------------------------------------------------------ CSV

class Result:
    """A cosim result CSV: header, raw string fields per column, numeric access."""

    def __init__(self, path):
        self.path = pathlib.Path(path)
        assert self.path.is_file(), f"result CSV not written: {self.path}"
        with open(self.path, newline="") as f:
            rows = list(csv.reader(f))
        assert rows, f"empty CSV {self.path}"
        self.header = rows[0]
        self.rows = rows[1:]
        for i, r in enumerate(self.rows):
            assert len(r) == len(self.header), (
                f"{self.path}: row {i + 1} has {len(r)} fields, header has {len(self.header)}")
        assert self.header[0] == "time", f"first column must be 'time': {self.header}"
        assert len(set(self.header)) == len(self.header), f"duplicate columns: {self.header}"

    def __len__(self):
        return len(self.rows)

    @property
    def columns(self) -> list[str]:
        return self.header[1:]

    def raw(self, name) -> list[str]:
        assert name in self.header, f"column {name!r} missing in {self.path.name}; header: {self.header}"
        i = self.header.index(name)
        return [r[i] for r in self.rows]

    def __getitem__(self, name) -> np.ndarray:
        return np.array([float(v) for v in self.raw(name)])

    @property
    def time(self) -> np.ndarray:
        return self["time"]


def write_input_csv(path, names: Sequence[str], rows: Iterable[Sequence]) -> pathlib.Path:
    """An input CSV `time,<names>`; floats in round-trip precision, bools as 0/1."""
    def fmt(v):
        if isinstance(v, (bool, np.bool_)):
            return "1" if v else "0"
        if isinstance(v, (int, np.integer)):
            return str(int(v))
        return repr(float(v))

    path = pathlib.Path(path)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time", *names])
        for r in rows:
            w.writerow([fmt(v) for v in r])
    return path


def structured(names: Sequence[str], rows: Sequence[Sequence], dtypes: Sequence | None = None) -> np.ndarray:
    """The same table as a structured array for fmpy's `input=`."""
    dtypes = dtypes or [np.float64] * len(names)
    dtype = [("time", np.float64)] + list(zip(names, dtypes))
    return np.array([tuple(r) for r in rows], dtype=dtype)


# ------------------------------------------------------------------ comparisons

def assert_close(actual, expected, tol: float, label: str, times=None):
    actual = np.asarray(actual, dtype=float)
    expected = np.asarray(expected, dtype=float)
    assert actual.shape == expected.shape, f"{label}: {actual.shape[0]} values vs {expected.shape[0]} expected"
    if actual.size == 0:
        return
    err = np.abs(actual - expected)
    i = int(np.argmax(err))
    where = f" at t={times[i]!r}" if times is not None else f" at index {i}"
    assert err[i] <= tol, (f"{label}: max |diff| {err[i]:.3e} > {tol:g}{where} "
                           f"(got {actual[i]!r}, expected {expected[i]!r})")


def assert_equal(actual, expected, label: str, times=None):
    actual, expected = list(actual), list(expected)
    assert len(actual) == len(expected), f"{label}: {len(actual)} values vs {len(expected)} expected"
    for i, (a, e) in enumerate(zip(actual, expected)):
        if a != e:
            where = f"t={times[i]!r}" if times is not None else f"index {i}"
            raise AssertionError(f"{label}: first difference at {where}: got {a!r}, expected {e!r}")


def grid(start: float, stop: float, h: float) -> np.ndarray:
    n = int(round((stop - start) / h))
    return start + h * np.arange(n + 1)
