"""Shared fixtures for the FMU validation suite.

Run from the repository root:  .venv/bin/python -m pytest tests -q
The FMUs are built by scripts/build-fmus.sh into target/fmus/. A missing FMU
is a test *failure* (never a skip), so CI cannot pass without them.
"""

from __future__ import annotations

import os
import pathlib
from dataclasses import dataclass, field

import fmpy
import pytest

import fmi2_ctypes as fmi2

ROOT = pathlib.Path(__file__).resolve().parent.parent
# FMU_DIR may point the suite at another directory of built FMUs (default target/fmus)
FMU_DIR = pathlib.Path(os.environ.get("FMU_DIR", ROOT / "target" / "fmus")).resolve()
BUILD_HINT = "build them first with `bash scripts/build-fmus.sh` (from the repository root)"

MSD = "MassSpringDamper"
QC = "QuarterCar"


def fmu_path(name: str) -> pathlib.Path:
    path = FMU_DIR / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(f"FMU not found: {path}\n{BUILD_HINT}", pytrace=False)
    return path


def all_fmus() -> list[pathlib.Path]:
    return sorted(FMU_DIR.glob("*.fmu"))


def pytest_report_header(config):
    found = ", ".join(p.name for p in all_fmus()) or "NONE (run scripts/build-fmus.sh)"
    return f"FMUs in {FMU_DIR}: {found}"


# The temporary directory the suite started with ($TMPDIR, else /tmp): tests that check that
# nothing is left behind look there as well as in the worker's own (see pytest_configure).
SYSTEM_TMPDIR = pathlib.Path(os.environ.get("PYTEST_SYSTEM_TMPDIR") or os.environ.get("TMPDIR") or "/tmp")


def pytest_configure(config):
    # Under pytest-xdist (scripts/test.sh runs `-n 2`) each worker gets a temporary directory of
    # its own, for itself and every process it starts (cosim extracts FMUs there), so a test
    # that checks that no temporary file is left behind sees only its own worker's files, not
    # those of a run the other worker has in flight.
    worker = os.environ.get("PYTEST_XDIST_WORKER")
    if worker:
        import tempfile

        os.environ.setdefault("PYTEST_SYSTEM_TMPDIR", str(SYSTEM_TMPDIR))
        mine = pathlib.Path(tempfile.mkdtemp(prefix=f"pytest-{worker}-tmp-", dir=SYSTEM_TMPDIR))
        # open like /tmp (mkdtemp makes it 0700): the local Slurm cluster's daemons, run as other
        # users, reach the directories tests/test_sweep_slurm.py makes in it
        mine.chmod(0o1777)
        os.environ["TMPDIR"] = str(mine)
        tempfile.tempdir = None  # gettempdir() reads $TMPDIR again
        config._worker_tmpdir = mine


def pytest_unconfigure(config):
    mine = getattr(config, "_worker_tmpdir", None)
    if mine is not None:
        import shutil

        shutil.rmtree(mine, ignore_errors=True)


@pytest.fixture(scope="session")
def msd_fmu() -> str:
    return str(fmu_path(MSD))


@pytest.fixture(scope="session")
def qc_fmu() -> str:
    return str(fmu_path(QC))


@pytest.fixture(scope="session")
def msd_md(msd_fmu):
    return fmpy.read_model_description(msd_fmu)


@pytest.fixture(scope="session")
def qc_md(qc_fmu):
    return fmpy.read_model_description(qc_fmu)


# ----------------------------------------------------------------- raw ABI access

@dataclass
class RawFMU:
    """An extracted FMU with its shared library loaded through our own ctypes binding."""

    name: str
    fmu: str
    md: object
    unzipdir: pathlib.Path
    lib: fmi2.Library
    vr: dict
    guid: str
    resource_uri: str
    instances: list = field(default_factory=list)

    def instance(self, name="instance", logging_on=False) -> fmi2.Instance:
        """A new CS instance (asserted non-NULL); freed at test teardown."""
        inst = fmi2.Instance(self.lib, self.vr, self.guid, self.resource_uri, name=name, logging_on=logging_on)
        assert inst.c, f"fmi2Instantiate returned NULL\n{inst.messages()}"
        self.instances.append(inst)
        return inst

    def free_all(self):
        for inst in self.instances:
            inst.free()
        self.instances.clear()


_raw_cache: dict = {}


def load_raw(name: str, tmp_path_factory) -> RawFMU:
    if name not in _raw_cache:
        path = str(fmu_path(name))
        md = fmpy.read_model_description(path)
        unzipdir = pathlib.Path(fmpy.extract(path, unzipdir=str(tmp_path_factory.mktemp(f"{name}-raw"))))
        ident = md.coSimulation.modelIdentifier
        so = unzipdir / "binaries" / "linux64" / f"{ident}.so"
        assert so.is_file(), f"{so.relative_to(unzipdir)} missing in {path}"
        lib = fmi2.Library(so)
        vr = {v.name: v.valueReference for v in md.modelVariables if v.type == "Real"}
        uri = (unzipdir / "resources").as_uri()
        _raw_cache[name] = RawFMU(name, path, md, unzipdir, lib, vr, md.guid, uri)
    return _raw_cache[name]


@pytest.fixture(params=[MSD, QC])
def raw(request, tmp_path_factory):
    """Each FMU, loaded raw; instances created via raw.instance() are freed afterwards."""
    r = load_raw(request.param, tmp_path_factory)
    yield r
    r.free_all()


@pytest.fixture
def raw_factory(tmp_path_factory):
    """raw_factory(name) -> RawFMU; its instances are freed afterwards."""
    used = []

    def get(name):
        r = load_raw(name, tmp_path_factory)
        used.append(r)
        return r

    yield get
    for r in used:
        r.free_all()


# ----------------------------------------------------------------- cosim master (tests/test_cosim_*.py)

import cosim_helpers  # noqa: E402  (kept after the existing fixtures on purpose: append-only section)


@pytest.fixture(scope="session")
def cosim() -> pathlib.Path:
    """The cosim binary ($COSIM, else target/release/cosim); missing -> test failure, never a skip."""
    return cosim_helpers.cosim_path()


@pytest.fixture(scope="session")
def tp_fmus(tmp_path_factory) -> dict:
    """The third-party test FMUs (tests/third_party_fmus/*.py), built once per session with
    pythonfmu: name -> path of <name>.fmu (Gain, Counter, Ramp, Failing, Stopper)."""
    return cosim_helpers.build_third_party_fmus(tmp_path_factory.mktemp("pythonfmu"))
