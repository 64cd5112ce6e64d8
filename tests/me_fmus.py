"""The FMI 2.0 Model Exchange test FMUs of tests/me_fmus/: real C (the shared FMI layer
fmu.c + one <Model>.c each), compiled by tests/c_fmus.py, with the modelDescription.xml
written here from the variable lists below (so that value references, indices and the
ModelStructure cannot drift apart).

- BouncingBall: h, v (states, outputs), indicator h, parameters g, e, v_min; `bounces`.
- Staircase: `count` (Integer) and `y` step up by one every `period` s (time events);
  x' = count.
- VanDerPol: x1' = x2, x2' = mu (1 - x1^2) x2 - x1, mu = 1000 (stiff); directional
  derivatives; `steps` counts fmi2CompletedIntegratorStep, `nfev` fmi2GetDerivatives,
  `njac` fmi2GetDirectionalDerivative.
- Terminator: x' = -a x, x(0) = 1; terminateSimulation at the time event t_stop = 1.55.
- NeverSettles: x' = -x; at t_event = 0.5 the event iteration never settles.
- BlowUp: x' = x^2, x(0) = 1, escapes to infinity at t = 1 (the solver must fail).
- Lag: y' = (u - y)/T, Model Exchange AND Co-Simulation (an exact exponential do_step);
  `interface` says which one runs.
"""

from __future__ import annotations

import pathlib
from dataclasses import dataclass

from c_fmus import build_c_fmu

SOURCE_DIR = pathlib.Path(__file__).resolve().parent / "me_fmus"


@dataclass
class Var:
    name: str
    vr: int
    causality: str = "local"
    variability: str = "continuous"
    initial: str | None = None
    start: float | int | None = None
    derivative: str | None = None  # the state this is the derivative of
    type: str = "Real"
    description: str = ""


def param(name, vr, start, description=""):
    return Var(name, vr, "parameter", "fixed", "exact", start, description=description)


def state(name, vr, start, causality="output", description=""):
    return Var(name, vr, causality, "continuous", "exact", start, description=description)


def der(state_name, vr):
    return Var(f"der({state_name})", vr, derivative=state_name)


@dataclass
class Model:
    name: str
    variables: list
    event_indicators: int = 0
    directional: bool = False
    cosimulation: bool = False
    stop_time: float = 1.0
    step_size: float = 0.01


MODELS = {m.name: m for m in [
    Model("BouncingBall", [
        state("h", 0, 1.0, description="height [m]"), der("h", 1),
        state("v", 2, 0.0, description="velocity [m/s]"), der("v", 3),
        param("g", 4, 9.81, "gravity [m/s2]"), param("e", 5, 0.7, "coefficient of restitution"),
        param("v_min", 6, 0.1, "below this rebound speed [m/s] the ball stays at rest"),
        Var("bounces", 100, "output", "discrete", type="Integer", description="impacts so far"),
    ], event_indicators=1, stop_time=3.0),
    Model("Staircase", [
        state("x", 0, 0.0, description="integral of count"), der("x", 1),
        Var("y", 2, "output", "discrete", description="count as a Real"),
        param("period", 3, 1.0, "time between steps [s]"),
        Var("count", 100, "output", "discrete", type="Integer", description="steps so far"),
    ], stop_time=5.0, step_size=0.1),
    Model("VanDerPol", [
        state("x1", 0, 2.0), der("x1", 1), state("x2", 2, 0.0), der("x2", 3),
        param("mu", 4, 1000.0, "stiffness"),
        Var("steps", 5, "output", description="calls of fmi2CompletedIntegratorStep so far"),
        Var("nfev", 6, "output", description="calls of fmi2GetDerivatives so far"),
        Var("njac", 7, "output", description="calls of fmi2GetDirectionalDerivative so far"),
    ], directional=True, stop_time=3000.0, step_size=10.0),
    Model("Terminator", [
        state("x", 0, 1.0), der("x", 1), param("a", 2, 1.0, "decay rate [1/s]"),
        param("t_stop", 3, 1.55, "time at which the model requests terminateSimulation [s]"),
    ], stop_time=3.0, step_size=0.1),
    Model("NeverSettles", [
        state("x", 0, 1.0), der("x", 1),
        param("t_event", 2, 0.5, "time of the event whose iteration never settles [s]"),
        Var("iterations", 3, "output", "discrete", description="rounds of the event iteration at t_event"),
    ], stop_time=1.0, step_size=0.1),
    Model("BlowUp", [state("x", 0, 1.0), der("x", 1)], stop_time=2.0, step_size=0.01),
    Model("Lag", [
        state("y", 0, 0.0), der("y", 1),
        Var("u", 2, "input", "continuous", start=0.0),
        param("T", 3, 0.5, "time constant [s]"),
        Var("interface", 100, "output", "discrete", type="Integer",
            description="the interface instantiated: 0 Model Exchange, 1 Co-Simulation"),
    ], cosimulation=True, stop_time=2.0, step_size=0.01),
]}


def model_description(m: Model) -> str:
    index = {v.name: i + 1 for i, v in enumerate(m.variables)}
    rows = []
    for v in m.variables:
        attrs = f'name="{v.name}" valueReference="{v.vr}"'
        if v.description:
            attrs += f' description="{v.description}"'
        attrs += f' causality="{v.causality}" variability="{v.variability}"'
        if v.initial:
            attrs += f' initial="{v.initial}"'
        inner = []
        if v.start is not None:
            inner.append(f'start="{v.start!r}"')
        if v.derivative:
            inner.append(f'derivative="{index[v.derivative]}"')
        rows.append(f'    <ScalarVariable {attrs}><{v.type} {" ".join(inner)}/></ScalarVariable>')
    outputs = [index[v.name] for v in m.variables if v.causality == "output"]
    derivatives = [index[v.name] for v in m.variables if v.derivative]
    # InitialUnknowns: outputs and derivatives not fixed by an exact start (FMI 2.0 section 2.2.8)
    initial = sorted(index[v.name] for v in m.variables
                     if (v.causality == "output" or v.derivative) and v.initial != "exact")

    def unknowns(tag, ids):
        if not ids:
            return ""
        return f"    <{tag}>\n" + "".join(f'      <Unknown index="{i}"/>\n' for i in ids) + f"    </{tag}>\n"

    me = (f'  <ModelExchange modelIdentifier="{m.name}"'
          + (' providesDirectionalDerivative="true"' if m.directional else "") + "/>\n")
    cs = (f'  <CoSimulation modelIdentifier="{m.name}" canHandleVariableCommunicationStepSize="true"/>\n'
          if m.cosimulation else "")
    return ('<?xml version="1.0" encoding="UTF-8"?>\n'
            f'<fmiModelDescription fmiVersion="2.0" modelName="{m.name}" guid="{{me-test-{m.name.lower()}}}"\n'
            f'    generationTool="vdcosim tests" variableNamingConvention="structured" '
            f'numberOfEventIndicators="{m.event_indicators}">\n'
            f"{me}{cs}"
            f'  <DefaultExperiment startTime="0" stopTime="{m.stop_time!r}" stepSize="{m.step_size!r}"/>\n'
            "  <ModelVariables>\n" + "\n".join(rows) + "\n  </ModelVariables>\n"
            "  <ModelStructure>\n"
            + unknowns("Outputs", outputs) + unknowns("Derivatives", derivatives)
            + unknowns("InitialUnknowns", initial)
            + "  </ModelStructure>\n</fmiModelDescription>\n")


def build_me_fmus(dest_dir) -> dict[str, pathlib.Path]:
    """Every model of MODELS as dest_dir/<Model>.fmu."""
    return {name: build_c_fmu(dest_dir, name, [SOURCE_DIR / "fmu.c", SOURCE_DIR / f"{name}.c"],
                              model_description(m), include_dirs=[SOURCE_DIR])
            for name, m in MODELS.items()}
