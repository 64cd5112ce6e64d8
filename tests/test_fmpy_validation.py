"""Standard conformance of every FMU in target/fmus/ as judged by fmpy, plus
checks of the declared interface (names, causality, variability, units, start
values, capabilities, model structure) against the specification of the models."""

from __future__ import annotations

import math
import zipfile

import fmpy
import pytest
from fmpy.validation import validate_fmu

from conftest import BUILD_HINT, FMU_DIR, MSD, QC, all_fmus

# SI dimension (kg, m, s) per physical unit used below
DIM = {
    "kg": (1, 0, 0),
    "m": (0, 1, 0),
    "m/s": (0, 1, -1),
    "m/s2": (0, 1, -2),
    "N": (1, 1, -2),
    "N/m": (1, 0, -2),
    "N.s/m": (1, 0, -1),
    "1": (0, 0, 0),
}

# name: (causality, variability, unit, start or None)
MSD_VARS = {
    "m": ("parameter", "fixed", "kg", 450.0),
    "k": ("parameter", "fixed", "N/m", 26519.0),
    "c": ("parameter", "fixed", "N.s/m", 1000.0),
    "x0": ("parameter", "fixed", "m", 0.0),
    "v0": ("parameter", "fixed", "m/s", 0.0),
    "x_base": ("input", "continuous", "m", 0.0),
    "v_base": ("input", "continuous", "m/s", 0.0),
    "x": ("output", "continuous", "m", None),
    "v": ("output", "continuous", "m/s", None),
    "a": ("output", "continuous", "m/s2", None),
    "c_critical": ("calculatedParameter", "fixed", "N.s/m", None),
    "zeta": ("calculatedParameter", "fixed", "1", None),
}
MSD_FEEDTHROUGH = {"x": set(), "v": set(), "a": {"x_base", "v_base"}}

QC_VARS = {
    "ms": ("parameter", "fixed", "kg", 208.0),
    "mu": ("parameter", "fixed", "kg", 28.0),
    "ks": ("parameter", "fixed", "N/m", 18709.0),
    "cs": ("parameter", "fixed", "N.s/m", 1300.0),
    "kt": ("parameter", "fixed", "N/m", 127200.0),
    "ct": ("parameter", "fixed", "N.s/m", 10.0),
    "g": ("parameter", "fixed", "m/s2", 9.81),
    "zs0": ("parameter", "fixed", "m", 0.0),
    "vs0": ("parameter", "fixed", "m/s", 0.0),
    "zu0": ("parameter", "fixed", "m", 0.0),
    "vu0": ("parameter", "fixed", "m/s", 0.0),
    "zr": ("input", "continuous", "m", 0.0),
    "zr_dot": ("input", "continuous", "m/s", 0.0),
    "zs": ("output", "continuous", "m", None),
    "zu": ("output", "continuous", "m", None),
    "vs": ("output", "continuous", "m/s", None),
    "vu": ("output", "continuous", "m/s", None),
    "acc_s": ("output", "continuous", "m/s2", None),
    "acc_u": ("output", "continuous", "m/s2", None),
    "susp_travel": ("output", "continuous", "m", None),
    "tyre_defl": ("output", "continuous", "m", None),
    "F_tyre": ("output", "continuous", "N", None),
}
# which inputs each output depends on *directly* (algebraically) in the equations
QC_FEEDTHROUGH = {
    "zs": set(), "zu": set(), "vs": set(), "vu": set(), "acc_s": set(), "susp_travel": set(),
    "acc_u": {"zr", "zr_dot"}, "tyre_defl": {"zr"}, "F_tyre": {"zr", "zr_dot"},
}

SPEC = {MSD: (MSD_VARS, MSD_FEEDTHROUGH), QC: (QC_VARS, QC_FEEDTHROUGH)}

_FMUS = all_fmus()


def test_fmu_directory_not_empty():
    assert _FMUS, f"no *.fmu in {FMU_DIR}: {BUILD_HINT}"
    names = {p.stem for p in _FMUS}
    missing = {MSD, QC} - names
    assert not missing, f"missing {sorted(missing)} in {FMU_DIR}: {BUILD_HINT}"


@pytest.fixture(params=_FMUS or [None], ids=[p.name for p in _FMUS] or ["no-fmus"])
def any_fmu(request):
    if request.param is None:
        pytest.fail(f"no *.fmu in {FMU_DIR}: {BUILD_HINT}", pytrace=False)
    return str(request.param)


def test_validate_fmu(any_fmu):
    problems = validate_fmu(any_fmu)
    assert problems == [], "fmpy.validation.validate_fmu problems:\n" + "\n".join(problems)


def test_read_model_description_validates(any_fmu):
    md = fmpy.read_model_description(any_fmu, validate=True, validate_variable_names=True,
                                     validate_model_structure=True)
    assert md.fmiVersion == "2.0"


def test_generic_structure(any_fmu):
    md = fmpy.read_model_description(any_fmu, validate=True)
    assert md.fmiVersion == "2.0"
    assert md.guid, "empty guid"
    cs = md.coSimulation
    assert cs is not None, "no <CoSimulation> element"
    # the continuous models export Model Exchange too (tests/test_model_exchange_export.py)
    if md.modelExchange is not None:
        assert md.modelExchange.modelIdentifier == cs.modelIdentifier
        assert md.derivatives, "declares ModelExchange without ModelStructure/Derivatives"
    assert cs.canHandleVariableCommunicationStepSize
    assert cs.canGetAndSetFMUstate
    assert cs.canSerializeFMUstate
    assert not cs.canInterpolateInputs
    assert not cs.needsExecutionTool
    assert not cs.canBeInstantiatedOnlyOncePerProcess
    declared = [v for v in md.modelVariables
                if v.unit or (v.declaredType is not None and v.declaredType.unit)]
    if declared:
        assert md.unitDefinitions, "variables declare units but there is no <UnitDefinitions>"

    units = {u.name: u for u in md.unitDefinitions}
    for v in md.modelVariables:
        unit = v.unit or (v.declaredType.unit if v.declaredType else None)
        if unit is not None:
            assert unit in units, f"{v.name}: unit {unit!r} not in UnitDefinitions"

    # the binary for this platform is where FMI 2.0 says it must be
    with zipfile.ZipFile(any_fmu) as z:
        names = set(z.namelist())
    assert "modelDescription.xml" in names
    assert f"binaries/linux64/{cs.modelIdentifier}.so" in names, sorted(names)
    assert "linux64" in fmpy.supported_platforms(any_fmu)

    # FMI 2.0: every input, and every parameter with initial=exact, has a start value
    for v in md.modelVariables:
        if v.causality == "input" or (v.causality == "parameter" and v.initial in (None, "exact")):
            assert v.start is not None, f"{v.name} has no start value"


def _dims(md, var):
    unit = var.unit or (var.declaredType.unit if var.declaredType else None)
    if unit is None:
        return None, None
    u = {u.name: u for u in md.unitDefinitions}[unit]
    bu = u.baseUnit
    if bu is None:
        return unit, None
    return unit, bu


@pytest.mark.parametrize("name", [MSD, QC])
def test_declared_variables(name, request):
    md = request.getfixturevalue("msd_md" if name == MSD else "qc_md")
    expected, _ = SPEC[name]
    variables = {v.name: v for v in md.modelVariables}
    missing = set(expected) - set(variables)
    assert not missing, f"{name}: variables missing: {sorted(missing)}"
    errors = []
    for vname, (causality, variability, unit, start) in expected.items():
        v = variables[vname]
        if v.type != "Real":
            errors.append(f"{vname}: type {v.type}, expected Real")
        if v.causality != causality:
            errors.append(f"{vname}: causality {v.causality}, expected {causality}")
        if v.variability != variability:
            errors.append(f"{vname}: variability {v.variability}, expected {variability}")
        if start is not None and (v.start is None or float(v.start) != start):
            errors.append(f"{vname}: start {v.start}, expected {start}")
        uname, bu = _dims(md, v)
        if unit == "1":
            if bu is not None and (bu.kg, bu.m, bu.s, bu.A, bu.K, bu.mol, bu.cd) != (0,) * 7:
                errors.append(f"{vname}: unit {uname} is not dimensionless")
        else:
            if uname is None:
                errors.append(f"{vname}: no unit, expected {unit}")
            elif bu is None:
                errors.append(f"{vname}: unit {uname} has no BaseUnit")
            else:
                got = (bu.kg, bu.m, bu.s)
                if got != DIM[unit] or (bu.A, bu.K, bu.mol, bu.cd, bu.rad) != (0,) * 5:
                    errors.append(f"{vname}: unit {uname} has base dimensions kg,m,s={got}, expected {unit}={DIM[unit]}")
                if bu.factor != 1.0 or bu.offset != 0.0:
                    errors.append(f"{vname}: unit {uname} is not SI (factor {bu.factor}, offset {bu.offset})")
    assert not errors, f"{name}:\n" + "\n".join(errors)

    # nothing else is exposed as input or output
    inputs = {v.name for v in md.modelVariables if v.causality == "input"}
    outputs = {v.name for v in md.modelVariables if v.causality == "output"}
    assert inputs == {n for n, s in expected.items() if s[0] == "input"}
    assert outputs == {n for n, s in expected.items() if s[0] == "output"}


@pytest.mark.parametrize("name", [MSD, QC])
def test_model_structure_direct_feedthrough(name, request):
    md = request.getfixturevalue("msd_md" if name == MSD else "qc_md")
    _, feedthrough = SPEC[name]
    unknowns = {u.variable.name: u for u in md.outputs}
    assert set(unknowns) == set(feedthrough), "ModelStructure/Outputs must list exactly the outputs"
    inputs = {v.name for v in md.modelVariables if v.causality == "input"}
    errors = []
    for out, needed in feedthrough.items():
        deps = unknowns[out].dependencies
        if deps is None:
            declared = inputs  # attribute absent: depends on everything
        else:
            declared = {d.name for d in deps} & inputs
        if declared != needed:
            errors.append(f"{out}: declared input dependencies {sorted(declared)}, expected {sorted(needed)}")
    assert not errors, "\n".join(errors)


def test_calculated_parameters_declared_with_initial_calculated(msd_md):
    variables = {v.name: v for v in msd_md.modelVariables}
    for n in ("c_critical", "zeta"):
        assert variables[n].initial in (None, "calculated"), (n, variables[n].initial)
        assert variables[n].start is None


def test_default_experiment_sane(any_fmu):
    md = fmpy.read_model_description(any_fmu)
    de = md.defaultExperiment
    if de is not None:
        start = float(de.startTime or 0.0)
        if de.stopTime is not None:
            assert float(de.stopTime) > start
        if de.stepSize is not None:
            assert float(de.stepSize) > 0
        if de.tolerance is not None:
            assert 0 < float(de.tolerance) < 1


def test_simulate_default_experiment(any_fmu):
    """fmpy's defaults (DefaultExperiment) run to stopTime with finite outputs; setting every
    start value explicitly (apply_default_start_values) changes nothing."""
    md = fmpy.read_model_description(any_fmu)
    res = fmpy.simulate_fmu(any_fmu, fmi_type="CoSimulation")
    stop = float(md.defaultExperiment.stopTime) if md.defaultExperiment and md.defaultExperiment.stopTime else 1.0
    assert res["time"][-1] == pytest.approx(stop)
    names = [n for n in res.dtype.names if n != "time"]
    assert names
    for n in names:
        assert all(map(math.isfinite, res[n])), f"{n} not finite"
    res2 = fmpy.simulate_fmu(any_fmu, fmi_type="CoSimulation", apply_default_start_values=True)
    for n in names:
        assert list(res2[n]) == list(res[n]), f"{n}: explicit start values changed the result"
