"""The FMI 3.0 Model Exchange test FMUs: the models of tests/me_fmus/ (their C equations and
variable lists in tests/me_fmus.py) behind the FMI 3.0 layer tests/fmi3_fmus/me3.c, compiled
against the FMI 3.0 headers fmpy ships, with an FMI 3.0 modelDescription.xml written here from
the same variable lists (Real -> Float64, Integer -> Int32; `time` is value reference 999).

`build_fmi3_me_fmus(dest)` gives dest/<Model>.fmu for every model of me_fmus.MODELS (without
their Co-Simulation interface) and two variants:
  "WrongStates"  the BouncingBall binary, its description declaring a third state
  "Lag" etc.     as in tests/me_fmus.py
"""

from __future__ import annotations

import pathlib
import subprocess
import zipfile
from dataclasses import replace

import fmpy
import pytest

from c_fmus import c_compiler
from me_fmus import MODELS, Model, der, state

HEADERS = pathlib.Path(fmpy.__file__).resolve().parent / "c-code"
ROOT = pathlib.Path(__file__).resolve().parent
LAYER = ROOT / "fmi3_fmus" / "me3.c"
MODELS_DIR = ROOT / "me_fmus"
TIME_VR = 999


def model_description(m: Model, source: str) -> str:
    vr = {v.name: v.vr for v in m.variables}
    rows = [f'    <Float64 name="time" valueReference="{TIME_VR}" causality="independent" variability="continuous"/>']
    for v in m.variables:
        tag = "Float64" if v.type == "Real" else "Int32"
        attrs = f'name="{v.name}" valueReference="{v.vr}"'
        if v.description:
            attrs += f' description="{v.description}"'
        attrs += f' causality="{v.causality}" variability="{v.variability}"'
        if v.initial:
            attrs += f' initial="{v.initial}"'
        if v.start is not None:
            attrs += f' start="{v.start!r}"'
        if v.derivative:
            attrs += f' derivative="{vr[v.derivative]}"'
        rows.append(f"    <{tag} {attrs}/>")
    outputs = [v.vr for v in m.variables if v.causality == "output"]
    derivatives = [v.vr for v in m.variables if v.derivative]
    initial = sorted(v.vr for v in m.variables
                     if (v.causality == "output" or v.derivative) and v.initial != "exact")
    # the models' event indicator is their first state (the ball's height)
    indicators = [m.variables[0].vr] * m.event_indicators
    structure = ([f'    <Output valueReference="{r}"/>' for r in outputs]
                 + [f'    <ContinuousStateDerivative valueReference="{r}"/>' for r in derivatives]
                 + [f'    <InitialUnknown valueReference="{r}"/>' for r in initial]
                 + [f'    <EventIndicator valueReference="{r}"/>' for r in indicators])
    me = (f'  <ModelExchange modelIdentifier="{source}" needsCompletedIntegratorStep="true"'
          + (' providesDirectionalDerivatives="true"' if m.directional else "") + "/>\n")
    return ('<?xml version="1.0" encoding="UTF-8"?>\n'
            f'<fmiModelDescription fmiVersion="3.0" modelName="{m.name}" '
            f'instantiationToken="{{me-test-{source.lower()}}}"\n'
            '    generationTool="vdcosim tests" variableNamingConvention="structured">\n'
            f"{me}"
            f'  <DefaultExperiment startTime="0" stopTime="{m.stop_time!r}" stepSize="{m.step_size!r}"/>\n'
            "  <ModelVariables>\n" + "\n".join(rows) + "\n  </ModelVariables>\n"
            "  <ModelStructure>\n" + "\n".join(structure) + "\n  </ModelStructure>\n</fmiModelDescription>\n")


def _compile(dest_dir: pathlib.Path, source: str) -> pathlib.Path:
    so = dest_dir / f"{source}.so"
    if so.exists():
        return so
    proc = subprocess.run([c_compiler(), "-shared", "-fPIC", "-O1", "-Wall", "-Werror", f"-I{HEADERS}",
                           f"-I{MODELS_DIR}", "-o", str(so), str(LAYER), str(MODELS_DIR / f"{source}.c"), "-lm"],
                          capture_output=True, text=True)
    if proc.returncode != 0:
        pytest.fail(f"compiling the FMI 3.0 {source} failed:\n{proc.stderr}", pytrace=False)
    return so


def build_fmi3_me_fmu(dest_dir, m: Model, source: str) -> pathlib.Path:
    """The model `m`'s description packed with the binary of tests/me_fmus/<source>.c."""
    dest_dir = pathlib.Path(dest_dir)
    dest_dir.mkdir(parents=True, exist_ok=True)
    so = _compile(dest_dir, source)
    fmu = dest_dir / f"{m.name}.fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("modelDescription.xml", model_description(m, source))
        z.write(so, f"binaries/x86_64-linux/{source}.so")
    return fmu


def build_fmi3_me_fmus(dest_dir) -> dict[str, pathlib.Path]:
    fmus = {name: build_fmi3_me_fmu(dest_dir, replace(m, cosimulation=False), name) for name, m in MODELS.items()}
    ball = MODELS["BouncingBall"]
    wrong = replace(ball, name="WrongStates", variables=[*ball.variables, state("extra", 7, 0.0), der("extra", 8)])
    fmus["WrongStates"] = build_fmi3_me_fmu(dest_dir, wrong, "BouncingBall")
    return fmus
