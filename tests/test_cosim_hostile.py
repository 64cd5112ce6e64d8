"""Hostile FMUs and archives (issue "Reliability and security"): what an FMU or an SSP names
must never make cosim load or read a file outside it.

The hostile shared library is real C compiled here: its constructor writes a marker file, so
a test sees whether cosim ever loaded it (a constructor runs at dlopen, before any FMI call).
"""

from __future__ import annotations

import pathlib
import shutil
import subprocess
import sys

import pytest

from conftest import QC, fmu_path
from cosim_helpers import Comp, assert_clean_error, repack_fmu, run_cosim, ssd_xml, write_zip

RUN = ["--stop-time", "0.01", "--step-size", "0.001"]

EVIL_C = r"""
#include <stdio.h>
#include <stdlib.h>
__attribute__((constructor)) static void gotcha(void) {
    const char *marker = getenv("COSIM_TEST_MARKER");
    FILE *f = marker ? fopen(marker, "w") : NULL;
    if (f) { fputs("loaded\n", f); fclose(f); }
}
"""


@pytest.fixture(scope="module")
def evil_library(tmp_path_factory) -> pathlib.Path:
    """A shared library outside every FMU; returns its path without the .so suffix."""
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.fail("a C compiler (cc or gcc) is needed to build the hostile library")
    d = tmp_path_factory.mktemp("evil")
    (d / "evil.c").write_text(EVIL_C)
    subprocess.run([cc, "-shared", "-fPIC", "-o", d / "evil.so", d / "evil.c"], check=True)
    return d / "evil"


def with_identifier(tmp_path, identifier: str) -> pathlib.Path:
    """The QuarterCar FMU with its CoSimulation modelIdentifier replaced."""
    def patch(xml: bytes) -> bytes:
        out = xml.replace(b'modelIdentifier="QuarterCar"', f'modelIdentifier="{identifier}"'.encode())
        assert out != xml
        return out
    return repack_fmu(fmu_path(QC), tmp_path / "Hostile.fmu", replace={"modelDescription.xml": patch})


@pytest.mark.parametrize("kind", ["traversing", "absolute"])
def test_model_identifier_cannot_name_a_library_outside_the_fmu(cosim, tmp_path, evil_library, kind):
    # the unpacked FMU lives in a temporary directory: enough ../ reach / from any depth
    identifier = str(evil_library) if kind == "absolute" else "../" * 40 + str(evil_library).lstrip("/")
    fmu = with_identifier(tmp_path, identifier)
    marker = tmp_path / "loaded.txt"
    env = {"COSIM_TEST_MARKER": str(marker)}
    for args in (["simulate", fmu, *RUN, "--output-file", tmp_path / "out.csv"], ["info", fmu]):
        proc = run_cosim(args, cwd=tmp_path, env_extra=env)
        assert_clean_error(proc, "modelIdentifier", "is not a C identifier")
        assert not marker.exists(), f"cosim {args[0]} loaded a library outside the FMU"

    # the same FMU as a system component
    ssd = ssd_xml("hostile", [Comp("q", fmu, [("zr", "input", "Real")])])
    ssp = write_zip(tmp_path / "hostile.ssp", {"SystemStructure.ssd": ssd, "resources/Hostile.fmu": fmu})
    proc = run_cosim(["run", ssp, *RUN, "--output", tmp_path / "out.csv"], cwd=tmp_path, env_extra=env)
    assert_clean_error(proc, "is not a C identifier")
    assert not marker.exists()
    # a control: the library really would run if loaded
    subprocess.run([sys.executable, "-c", f"import ctypes; ctypes.CDLL({str(evil_library) + '.so'!r})"],
                   check=True, env={"COSIM_TEST_MARKER": str(marker)})
    assert marker.exists()


@pytest.mark.parametrize("kind", ["absolute", "file-uri", "traversing"])
def test_an_ssp_cannot_reach_an_fmu_outside_itself(cosim, tmp_path, kind):
    real = fmu_path(QC).resolve()
    source = {
        "absolute": str(real),
        "file-uri": f"file://{real}",
        "traversing": "../" * 40 + str(real).lstrip("/"),
    }[kind]
    ssd = ssd_xml("reach", [Comp("q", real, [("zr", "input", "Real")], source=source)])
    ssp = write_zip(tmp_path / "reach.ssp", {"SystemStructure.ssd": ssd})
    proc = run_cosim(["run", ssp, *RUN, "--output", tmp_path / "out.csv"], cwd=tmp_path)
    assert_clean_error(proc, "points outside the SSP archive")
    assert not (tmp_path / "out.csv").exists()
    # the same SSD beside the FMU, as a bare .ssd, is the user's own tree and runs
    (tmp_path / "dir").mkdir()
    (tmp_path / "dir" / "SystemStructure.ssd").write_text(ssd)
    proc = run_cosim(["run", tmp_path / "dir", *RUN, "--output", tmp_path / "out.csv"], cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
