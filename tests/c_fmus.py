"""Compiling and packing the tests' C FMUs (tests/hostile_fmus/, tests/me_fmus/).

Real C, compiled with the system's C compiler against the FMI 2.0 headers fmpy ships
(fmpy/c-code), packed with the modelDescription.xml the caller gives: a linux64 binary only.
"""

from __future__ import annotations

import pathlib
import shutil
import subprocess
import zipfile
from typing import Sequence

import fmpy
import pytest

HEADERS = pathlib.Path(fmpy.__file__).resolve().parent / "c-code"


def c_compiler() -> str:
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.fail("a C compiler (cc or gcc) is needed to build the tests' C FMUs", pytrace=False)
    return cc


def build_c_fmu(dest_dir, model_identifier: str, sources: Sequence[pathlib.Path], model_description: str,
                flags: Sequence[str] = (), include_dirs: Sequence[pathlib.Path] = ()) -> pathlib.Path:
    """Compile `sources` into binaries/linux64/<model_identifier>.so and pack it with
    `model_description` (the XML text) as dest_dir/<model_identifier>.fmu."""
    dest_dir = pathlib.Path(dest_dir)
    so = dest_dir / f"{model_identifier}.so"
    includes = [f"-I{d}" for d in (HEADERS, *include_dirs)]
    proc = subprocess.run([c_compiler(), "-shared", "-fPIC", "-O1", "-Wall", "-Werror", *flags, *includes,
                           "-o", str(so), *map(str, sources), "-lm"], capture_output=True, text=True)
    if proc.returncode != 0:
        pytest.fail(f"compiling {model_identifier} failed:\n{proc.stderr}", pytrace=False)
    fmu = dest_dir / f"{model_identifier}.fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("modelDescription.xml", model_description)
        z.write(so, f"binaries/linux64/{model_identifier}.so")
    return fmu
