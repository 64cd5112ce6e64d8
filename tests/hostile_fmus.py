"""Builds the hostile C FMU of tests/hostile_fmus/hostile.c: real C, compiled against the FMI
2.0 headers fmpy ships, packed with a modelDescription written here.

Its variables: `y = t + u` (output), `u` (input), `trigger` (Real parameter: from the step
starting at or after it on, `behaviour` applies), `behaviour` (Integer parameter, see the C
file: 1 segfault, 2 abort, 3 exit(3), 4 hang, 5 log flood, 6 fmi2Error, 7 fmi2Fatal) and
`flood` (how many 100 KB error messages behaviour 5 logs).
"""

from __future__ import annotations

import pathlib

from c_fmus import build_c_fmu

SOURCE = pathlib.Path(__file__).resolve().parent / "hostile_fmus" / "hostile.c"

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
