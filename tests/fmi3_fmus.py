"""Builds the FMI 3.0 Co-Simulation test FMUs of tests/fmi3_fmus/: real C (types3.c), compiled
against the FMI 3.0 headers fmpy ships, packed with a modelDescription written here.

`build_fmi3_fmu(dest, variant)` gives dest/<id>.fmu for the variants:
  "types"          Types3: every FMI 3.0 type (see types3.c), binaries/x86_64-linux
  "clock"          Clocked3: the same binary, its description adds an input clock
  "wrong_platform" Types3 with its binary under binaries/linux64 (the FMI 2.0 folder name)
  "unknown_type"   Types3 whose description declares a <Float128> variable
  "huge_binary"    Types3 with an output whose fmi3GetBinary claims 2^40 bytes
  "null_binary"    Types3 with an output whose fmi3GetBinary gives NULL for 4 bytes
  "alias"          Alias3: Types3 whose description gives variables <Alias> names (ALIASES)
  "alias_clash"    AliasClash3: Types3 with an alias of u named "y", another variable's name
"""

from __future__ import annotations

import pathlib
import shutil
import subprocess
import zipfile

import fmpy
import pytest

SOURCE = pathlib.Path(__file__).resolve().parent / "fmi3_fmus" / "types3.c"
HEADERS = pathlib.Path(fmpy.__file__).resolve().parent / "c-code"

# (FMI 3.0 type, Python limits): value references 10 + 4k (in), 11 + 4k (out), 12 + 4k (min), 13 + 4k (max)
INT_TYPES = [
    ("Int8", -2**7, 2**7 - 1), ("UInt8", 0, 2**8 - 1),
    ("Int16", -2**15, 2**15 - 1), ("UInt16", 0, 2**16 - 1),
    ("Int32", -2**31, 2**31 - 1), ("UInt32", 0, 2**32 - 1),
    ("Int64", -2**63, 2**63 - 1), ("UInt64", 0, 2**64 - 1),
]


def _variables(extra: str = "") -> str:
    v = ['<Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>']
    for k, (t, _, _) in enumerate(INT_TYPES):
        base = 10 + 4 * k
        v.append(f'<{t} name="{t}_in" valueReference="{base}" causality="input" start="0"/>')
        v.append(f'<{t} name="{t}_out" valueReference="{base + 1}" causality="output"/>')
        v.append(f'<{t} name="{t}_min" valueReference="{base + 2}" causality="output"/>')
        v.append(f'<{t} name="{t}_max" valueReference="{base + 3}" causality="output"/>')
    v += [
        '<Float32 name="f32_in" valueReference="50" causality="input" start="0.1"/>',
        '<Float32 name="f32_out" valueReference="51" causality="output"/>',
        '<Float32 name="f32_third" valueReference="52" causality="output"/>',
        '<Float64 name="u" valueReference="60" causality="input" start="0" unit="m"/>',
        '<Float64 name="k" valueReference="61" causality="parameter" variability="fixed" start="2"/>',
        '<Float64 name="y" valueReference="62" causality="output" unit="m"/>',
        '<Float64 name="t_end" valueReference="63" causality="parameter" variability="fixed" start="1e300"/>',
        '<Boolean name="b_in" valueReference="70" causality="input" start="false"/>',
        '<Boolean name="b_out" valueReference="71" causality="output"/>',
        '<String name="s_in" valueReference="80" causality="input"><Start value="abc"/></String>',
        '<String name="s_out" valueReference="81" causality="output"/>',
        '<Binary name="bin_in" valueReference="90" causality="input"><Start value="00ff10"/></Binary>',
        '<Binary name="bin_out" valueReference="91" causality="output"/>',
        '<Float64 name="arr" valueReference="100" causality="output"><Dimension start="3"/></Float64>',
        '<UInt64 name="n" valueReference="110" causality="structuralParameter" variability="fixed" start="2"/>',
        '<Float64 name="v" valueReference="111" causality="output" variability="discrete" initial="exact" start="10 20"><Dimension valueReference="110"/></Float64>',
    ]
    return "\n    ".join(v) + extra


# FMI 3.0 <Alias> children (variable -> its aliases), for the "alias" variant
ALIASES = {
    "u": '<Alias name="u_alias" description="u by another name"/>',
    "y": '<Alias name="y_mm" description="y shown in mm" displayUnit="mm"/><Alias name="y2"/>',
    "arr": '<Alias name="arr_alias"/>',
    "Int8_in": '<Alias name="i8"/>',
    "Int8_out": '<Alias name="i8_out"/>',
    "s_in": '<Alias name="text"/>',
}


def _with_aliases(variables: str, aliases: dict) -> str:
    """The variable elements of `variables` (one a line) with the aliases' XML inside them."""
    lines = []
    for line in variables.split("\n"):
        tag = line.strip()[1:].split(" ", 1)[0]
        for name, xml in aliases.items():
            if f' name="{name}" ' in line:
                line = (line[:-2] + f">{xml}</{tag}>" if line.endswith("/>")
                        else line.replace(f"</{tag}>", f"{xml}</{tag}>"))
        lines.append(line)
    return "\n".join(lines)


def _outputs(extra: tuple = ()) -> str:
    vrs = [11 + 4 * k + d for k in range(len(INT_TYPES)) for d in (0, 1, 2)]
    vrs += [51, 52, 62, 71, 81, 91, 100, 111, *extra]
    return "\n    ".join(f'<Output valueReference="{vr}"/>' for vr in sorted(vrs))


MODEL_DESCRIPTION = """<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="{id}" instantiationToken="{{types3-0001}}"
    generationTool="vdcosim tests" description="every FMI 3.0 type">
  <CoSimulation modelIdentifier="{so}" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions><Unit name="m"><BaseUnit m="1"/><DisplayUnit name="mm" factor="0.001"/></Unit></UnitDefinitions>
  {types}
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    {variables}
  </ModelVariables>
  <ModelStructure>
    {outputs}
  </ModelStructure>
</fmiModelDescription>
"""


def model_description(model_name: str, so: str, variant: str) -> str:
    extra, types, extra_outputs = "", "", ()
    if variant == "clock":
        extra = '\n    <Clock name="tick" valueReference="200" causality="input" intervalVariability="triggered"/>'
    if variant == "unknown_type":
        extra = '\n    <Float128 name="huge" valueReference="201" causality="output"/>'
    if variant == "huge_binary":
        extra = '\n    <Binary name="bin_huge" valueReference="92" causality="output"/>'
        extra_outputs = (92,)
    if variant == "null_binary":
        extra = '\n    <Binary name="bin_null" valueReference="93" causality="output"/>'
        extra_outputs = (93,)
    variables = _variables(extra)
    if variant == "alias":
        variables = _with_aliases(variables, ALIASES)
    if variant == "alias_clash":
        variables = _with_aliases(variables, {"u": '<Alias name="y"/>'})
    return MODEL_DESCRIPTION.format(id=model_name, so=so, types=types, variables=variables, outputs=_outputs(extra_outputs))


def build_fmi3_fmu(dest_dir, variant: str = "types") -> pathlib.Path:
    """Compile types3.c and pack the FMU of `variant` into dest_dir."""
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.fail("a C compiler (cc or gcc) is needed to build the FMI 3.0 test FMUs")
    dest_dir = pathlib.Path(dest_dir)
    dest_dir.mkdir(parents=True, exist_ok=True)
    so_name = "Types3"
    so = dest_dir / f"{so_name}.so"
    if not so.exists():
        subprocess.run([cc, "-shared", "-fPIC", "-O1", "-Wall", "-Werror", f"-I{HEADERS}", "-o", so, SOURCE],
                       check=True)
    name = {"types": "Types3", "clock": "Clocked3", "wrong_platform": "Types3Linux64",
            "unknown_type": "Unknown3", "huge_binary": "HugeBinary3",
            "null_binary": "NullBinary3", "alias": "Alias3", "alias_clash": "AliasClash3"}[variant]
    folder = "linux64" if variant == "wrong_platform" else "x86_64-linux"
    fmu = dest_dir / f"{name}.fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("modelDescription.xml", model_description(name, so_name, variant))
        z.write(so, f"binaries/{folder}/{so_name}.so")
    return fmu
