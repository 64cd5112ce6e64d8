"""Builds the hostile C FMU of tests/hostile_fmus/hostile.c: real C, compiled against the FMI
2.0 headers fmpy ships, packed with a modelDescription written here.

Its variables: `y = t + u` (output), `u` (input), `trigger` (Real parameter: from the step
starting at or after it on, `behaviour` applies), `behaviour` (Integer parameter, see the C
file: 1 segfault, 2 abort, 3 exit(3), 4 hang, 5 log flood, 6 fmi2Error, 7 fmi2Fatal) and
`flood` (how many 100 KB error messages behaviour 5 logs).
"""

from __future__ import annotations

import pathlib
import shutil
import subprocess
import zipfile

import fmpy
import pytest

SOURCE = pathlib.Path(__file__).resolve().parent / "hostile_fmus" / "hostile.c"
HEADERS = pathlib.Path(fmpy.__file__).resolve().parent / "c-code"

BEHAVIOUR = {"none": 0, "segfault": 1, "abort": 2, "exit": 3, "hang": 4, "flood": 5, "error": 6, "fatal": 7}

MODEL_DESCRIPTION = """<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="{id}" guid="{{hostile-0001}}"
    generationTool="vdcosim tests" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="{id}" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="y" valueReference="0" causality="output" variability="continuous"><Real/></ScalarVariable>
    <ScalarVariable name="u" valueReference="1" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="trigger" valueReference="2" causality="parameter" variability="fixed" initial="exact"><Real start="1e300"/></ScalarVariable>
    <ScalarVariable name="behaviour" valueReference="3" causality="parameter" variability="fixed" initial="exact"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="flood" valueReference="4" causality="parameter" variability="fixed" initial="exact"><Integer start="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="1" dependencies="2"/></Outputs>
    <InitialUnknowns><Unknown index="1" dependencies="2"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"""


def build_hostile_fmu(dest_dir, model_identifier: str = "Hostile", null_version: bool = False) -> pathlib.Path:
    """Compile hostile.c and pack it as dest_dir/<model_identifier>.fmu."""
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.fail("a C compiler (cc or gcc) is needed to build the hostile FMU")
    dest_dir = pathlib.Path(dest_dir)
    so = dest_dir / f"{model_identifier}.so"
    flags = ["-DHOSTILE_NULL_VERSION"] if null_version else []
    subprocess.run([cc, "-shared", "-fPIC", "-O1", "-Wall", "-Werror", *flags, f"-I{HEADERS}", "-o", so, SOURCE],
                   check=True)
    fmu = dest_dir / f"{model_identifier}.fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("modelDescription.xml", MODEL_DESCRIPTION.format(id=model_identifier))
        z.write(so, f"binaries/linux64/{model_identifier}.so")
    return fmu
