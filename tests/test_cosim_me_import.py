"""Model Exchange import in `cosim simulate`: a small ME-only C FMU (tests/me_fmus_import/
sawtooth.c: der(x) = -k x, a state event resetting x to 1 when it falls to 0.5, a time event
every 0.25 s) against its closed form and against fmpy's ME simulation with CVODE, with each
of the solvers; the interface choice and its errors. (The C ME test FMUs of tests/me_fmus/
and tests/test_cosim_me.py cover bouncing ball, staircase, a stiff system and termination.)
"""

from __future__ import annotations

import math
import pathlib
import shutil
import subprocess
import zipfile

import fmpy
import numpy as np
import pandas as pd
import pytest

from conftest import fmu_path
from cosim_helpers import assert_clean_error, check_ok, run_cosim

SOURCE = pathlib.Path(__file__).resolve().parent / "me_fmus_import" / "sawtooth.c"
HEADERS = pathlib.Path(fmpy.__file__).resolve().parent / "c-code"
K = 2.0
PERIOD = 0.25

MODEL_DESCRIPTION = """<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Sawtooth" guid="{{sawtooth-0001}}"
    generationTool="vdcosim tests" variableNamingConvention="flat" numberOfEventIndicators="1">
  <ModelExchange modelIdentifier="Sawtooth" providesDirectionalDerivative="{directional}"/>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output" variability="continuous" initial="exact"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="1" causality="local" variability="continuous"><Real derivative="1"/></ScalarVariable>
    <ScalarVariable name="k" valueReference="2" causality="parameter" variability="fixed" initial="exact"><Real start="2"/></ScalarVariable>
    <ScalarVariable name="level" valueReference="3" causality="output" variability="discrete"><Real/></ScalarVariable>
    <ScalarVariable name="resets" valueReference="4" causality="output" variability="discrete"><Real/></ScalarVariable>
    <ScalarVariable name="u" valueReference="5" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="period" valueReference="6" causality="parameter" variability="fixed" initial="exact"><Real start="0.25"/></ScalarVariable>
    <ScalarVariable name="stop_after" valueReference="7" causality="parameter" variability="fixed" initial="exact"><Real start="1e9"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="1" dependencies=""/><Unknown index="4" dependencies=""/><Unknown index="5" dependencies=""/></Outputs>
    <Derivatives><Unknown index="2" dependencies="1 6"/></Derivatives>
    <InitialUnknowns><Unknown index="2"/><Unknown index="4"/><Unknown index="5"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"""


def build_sawtooth(dest_dir, directional: bool) -> pathlib.Path:
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.fail("a C compiler (cc or gcc) is needed to build the Sawtooth FMU")
    dest_dir = pathlib.Path(dest_dir)
    name = "SawtoothJ" if directional else "Sawtooth"
    so = dest_dir / f"{name}.so"
    flags = ["-DSAWTOOTH_DIRECTIONAL"] if directional else []
    subprocess.run([cc, "-shared", "-fPIC", "-O1", "-Wall", "-Werror", *flags, f"-I{HEADERS}", "-o", so,
                    SOURCE, "-lm"], check=True)
    fmu = dest_dir / f"{name}.fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("modelDescription.xml",
                   MODEL_DESCRIPTION.format(directional="true" if directional else "false"))
        z.write(so, "binaries/linux64/Sawtooth.so")
    return fmu


@pytest.fixture(scope="module")
def sawtooth(tmp_path_factory):
    return build_sawtooth(tmp_path_factory.mktemp("sawtooth"), directional=False)


@pytest.fixture(scope="module")
def sawtooth_j(tmp_path_factory):
    return build_sawtooth(tmp_path_factory.mktemp("sawtooth_j"), directional=True)


def closed_form(t):
    """x, resets and level of the sawtooth at times t (u = 0): resets at n ln2 / k."""
    t = np.asarray(t, dtype=float)
    period = math.log(2.0) / K
    n = np.floor(t / period + 1e-9)
    x = np.exp(-K * (t - n * period))
    level = np.floor(t / PERIOD + 1e-9)
    return x, n, level


def simulate(fmu, tmp_path, *extra, stop=2.0, step=0.01):
    out = tmp_path / "out.csv"
    check_ok(run_cosim(["simulate", fmu, "--stop-time", stop, "--step-size", step, *extra,
                        "--output-file", out]))
    return pd.read_csv(out)


@pytest.mark.parametrize("solver,tol,err", [("bdf", 1e-8, 1e-6), ("rk45", 1e-8, 1e-6), ("euler", None, 5e-2)])
def test_sawtooth_matches_its_closed_form(sawtooth, tmp_path, solver, tol, err):
    extra = ["--solver", solver] + (["--tolerance", tol] if tol else [])
    r = simulate(sawtooth, tmp_path, *extra)
    assert list(r.columns) == ["time", "x", "level", "resets"]
    t = r["time"].to_numpy()
    assert t[0] == 0 and abs(t[-1] - 2.0) < 1e-12 and len(t) == 201
    x, n, level = closed_form(t)
    resets = r["resets"].to_numpy()
    # time events land on the grid: the row at the event time shows the value after it
    np.testing.assert_array_equal(r["level"].to_numpy(), level)
    assert resets[-1] == 5
    if solver == "euler":
        # forward Euler's first-order error moves each reset by up to a step
        assert np.max(np.abs(resets - n)) <= 1
        same = resets == n
        assert same.sum() > 190
        # before the first reset the rows are exactly Euler's x_n = (1 - k h)^n
        first = int(np.flatnonzero(resets > 0)[0])
        euler = (1 - K * 0.01) ** np.arange(first)
        np.testing.assert_allclose(r["x"].to_numpy()[:first], euler, rtol=1e-12)
        assert np.max(np.abs(r["x"].to_numpy()[same] - x[same])) < err
    else:
        # the 5 resets up to t = 2 (at 0.3466, 0.6931, ...) are all counted at the right rows
        np.testing.assert_array_equal(resets, n)
        assert np.max(np.abs(r["x"].to_numpy() - x)) < err


def test_directional_derivatives_give_the_same_result(sawtooth, sawtooth_j, tmp_path):
    a = simulate(sawtooth, tmp_path, "--tolerance", 1e-8)
    b = simulate(sawtooth_j, tmp_path, "--tolerance", 1e-8)
    np.testing.assert_allclose(a["x"], b["x"], atol=1e-6)
    np.testing.assert_array_equal(a["resets"], b["resets"])


def test_sawtooth_matches_fmpy_cvode(sawtooth, tmp_path):
    r = simulate(sawtooth, tmp_path, "--tolerance", 1e-8)
    ref = fmpy.simulate_fmu(str(sawtooth), fmi_type="ModelExchange", solver="CVode", stop_time=2.0,
                            output_interval=0.01, relative_tolerance=1e-8, output=["x", "resets", "level"])
    # fmpy adds rows at events; compare at the communication points
    ref_t = ref["time"]
    grid = r["time"].to_numpy()
    idx = [int(np.flatnonzero(np.isclose(ref_t, tt, atol=1e-12, rtol=0))[-1]) for tt in grid]
    np.testing.assert_allclose(r["x"].to_numpy(), ref["x"][idx], atol=1e-5)
    np.testing.assert_array_equal(r["resets"].to_numpy(), ref["resets"][idx])


def test_terminate_simulation_ends_the_run_cleanly(sawtooth, tmp_path):
    out = tmp_path / "out.csv"
    proc = check_ok(run_cosim(["simulate", sawtooth, "--stop-time", 2, "--step-size", 0.01,
                               "--start-value", "stop_after=2", "--output-file", out]))
    r = pd.read_csv(out)
    # the second reset at 2 ln2 / k = 0.6931 s ends it: the rows stop there
    assert r["time"].iloc[-1] < 0.7 + 1e-9 and r["time"].iloc[-1] > 0.68, proc.stdout
    assert r["resets"].iloc[-2] == 1


def test_an_unknown_solver_is_one_error_line(sawtooth, tmp_path):
    proc = run_cosim(["simulate", sawtooth, "--solver", "radau", "--output-file", tmp_path / "o.csv"])
    assert proc.returncode != 0 and "radau" in proc.stderr


def test_interface_me_on_a_cs_only_fmu_is_one_error_line(tmp_path):
    # (MassSpringDamper and QuarterCar export Model Exchange too; the Vehicle cannot)
    proc = run_cosim(["simulate", fmu_path("Vehicle"), "--interface", "me",
                      "--output-file", tmp_path / "o.csv"])
    line = assert_clean_error(proc, "Model Exchange")
    assert proc.returncode == 1, line
    assert not (tmp_path / "o.csv").exists()


def test_info_shows_both_interfaces(sawtooth_j):
    proc = check_ok(run_cosim(["info", sawtooth_j]))
    assert "co-simulation: not offered" in proc.stdout
    assert "model exchange modelIdentifier Sawtooth; 1 continuous states, 1 event indicators; directional derivatives" in proc.stdout, proc.stdout
