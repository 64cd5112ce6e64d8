"""Builds the hostile C FMUs of tests/hostile_fmus/: hostile.c (FMI 2.0) and hostile3.c (FMI 3.0,
`build_hostile3_fmu`): real C, compiled against the FMI headers fmpy ships, packed with a
modelDescription written here.

Its variables: `y = t + u` (output), `u` (input), `trigger` (Real parameter: from the step
starting at or after it on, `behaviour` applies), `behaviour` (Integer parameter, see the C
file: 1 segfault, 2 abort, 3 exit(3), 4 hang, 5 log flood, 6 fmi2Error, 7 fmi2Fatal) and
`flood` (how many 100 KB error messages behaviour 5 logs).
"""

from __future__ import annotations

import pathlib

import subprocess
import zipfile

import pytest

from c_fmus import HEADERS, build_c_fmu, c_compiler

SOURCE = pathlib.Path(__file__).resolve().parent / "hostile_fmus" / "hostile.c"
SOURCE3 = pathlib.Path(__file__).resolve().parent / "hostile_fmus" / "hostile3.c"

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
    flags = ["-DHOSTILE_NULL_VERSION"] if null_version else []
    return build_c_fmu(dest_dir, model_identifier, [SOURCE], MODEL_DESCRIPTION.format(id=model_identifier), flags)


# hostile3.c: `where` the FMU misbehaves (its `behaviour` codes are BEHAVIOUR's 0-3)
WHERE3 = {"fmi3DoStep": 0, "fmi3GetFloat64": 1, "fmi3GetContinuousStateDerivatives": 2}

MODEL_DESCRIPTION3 = """<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="{id}" instantiationToken="{{hostile3-0001}}"
    generationTool="vdcosim tests">
  {interface}
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="y" valueReference="1" causality="output" variability="continuous"/>
    <Float64 name="u" valueReference="2" causality="input" variability="continuous" start="0"/>
    <Float64 name="trigger" valueReference="3" causality="parameter" variability="fixed" start="1e300"/>
    <Int32 name="behaviour" valueReference="4" causality="parameter" variability="fixed" start="0"/>
    <Int32 name="where" valueReference="5" causality="parameter" variability="fixed" start="0"/>{states}
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1"/>{structure}
  </ModelStructure>
</fmiModelDescription>
"""


def build_hostile3_fmu(dest_dir, model_exchange: bool = False) -> pathlib.Path:
    """Compile hostile3.c and pack it as dest_dir/Hostile3.fmu (Co-Simulation) or
    dest_dir/Hostile3ME.fmu (Model Exchange: y = x + u, der(x) = 1, x(0) = 0)."""
    dest_dir = pathlib.Path(dest_dir)
    dest_dir.mkdir(parents=True, exist_ok=True)
    so = dest_dir / "Hostile3.so"
    if not so.exists():
        proc = subprocess.run([c_compiler(), "-shared", "-fPIC", "-O1", "-Wall", "-Werror", f"-I{HEADERS}",
                               "-o", str(so), str(SOURCE3)], capture_output=True, text=True)
        if proc.returncode != 0:
            pytest.fail(f"compiling Hostile3 failed:\n{proc.stderr}", pytrace=False)
    if model_exchange:
        name = "Hostile3ME"
        interface = '<ModelExchange modelIdentifier="Hostile3" needsCompletedIntegratorStep="true"/>'
        states = ('\n    <Float64 name="x" valueReference="6" causality="local" variability="continuous"'
                  ' initial="exact" start="0"/>'
                  '\n    <Float64 name="der(x)" valueReference="7" causality="local" variability="continuous"'
                  ' derivative="6"/>')
        structure = ('\n    <ContinuousStateDerivative valueReference="7"/>'
                     '\n    <InitialUnknown valueReference="1"/>\n    <InitialUnknown valueReference="7"/>')
    else:
        name = "Hostile3"
        interface = '<CoSimulation modelIdentifier="Hostile3" canHandleVariableCommunicationStepSize="true"/>'
        states, structure = "", ""
    fmu = dest_dir / f"{name}.fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("modelDescription.xml",
                   MODEL_DESCRIPTION3.format(id=name, interface=interface, states=states, structure=structure))
        z.write(so, "binaries/x86_64-linux/Hostile3.so")
    return fmu
