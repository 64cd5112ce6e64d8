"""FMI 3.0 `<Alias>`: another name of the same variable (same value reference). The test FMU is
Types3 (tests/fmi3_fmus/types3.c, y = k u with k = 2, arr[i] = i t + u, Int8_out = Int8_in,
s_out = s_in) with aliases in its description (fmi3_fmus.ALIASES). Setting an alias sets its
variable, recording it gives the variable's values, and systems connect to alias names:
against fmpy (which reads FMI 3.0 aliases as variables of their own) and the closed form."""

from __future__ import annotations

import re

import fmpy
import numpy as np
import pytest
from fmpy.model_description import read_model_description

from conftest import fmu_path
from cosim_helpers import Comp, Conn, Result, assert_clean_error, check_ok, make_system_dir, run_cosim
from fmi3_fmus import build_fmi3_fmu

STOP, STEP = 0.5, 0.1
STARTS = {"u_alias": 0.25, "i8": -5, "text": "hello"}


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    d = tmp_path_factory.mktemp("fmi3_alias")
    return {v: build_fmi3_fmu(d, v) for v in ("alias", "alias_clash")}


def test_setting_and_recording_aliases_equals_fmpy_and_the_closed_form(fmus, tmp_path):
    out = tmp_path / "out.csv"
    args = ["simulate", fmus["alias"], "--stop-time", STOP, "--step-size", STEP, "--output-file", out]
    for k, v in STARTS.items():
        args += ["--start-value", f"{k}={v}"]
    check_ok(run_cosim(args))
    ours = Result(out)
    ref = fmpy.simulate_fmu(str(fmus["alias"]), stop_time=STOP, step_size=STEP, output_interval=STEP,
                            start_values=STARTS)
    # every output is recorded, the aliases of outputs too (as fmpy does)
    for col in ("y", "y_mm", "y2", "i8_out", "arr_alias[1]", "arr_alias[3]"):
        assert col in ours.columns, (col, ours.columns)
    # u_alias = 0.25 set u: y = 2 u, and y's aliases are y
    assert set(ours["y"]) == {0.5}
    np.testing.assert_array_equal(ours["y_mm"], ours["y"])
    np.testing.assert_array_equal(ours["y2"], ours["y"])
    for name in ("y", "y_mm", "y2"):
        np.testing.assert_array_equal(ours[name], ref[name])
    for i in range(3):
        np.testing.assert_array_equal(ours[f"arr_alias[{i + 1}]"], ours[f"arr[{i + 1}]"])
        np.testing.assert_array_equal(ours[f"arr_alias[{i + 1}]"], ref["arr_alias"][:, i])
        np.testing.assert_allclose(ours[f"arr_alias[{i + 1}]"], (i + 1) * ours.time + 0.25, rtol=0, atol=1e-15)
    # i8 = -5 set Int8_in; text = "hello" set s_in
    assert [int(v) for v in ours.raw("i8_out")] == [-5] * len(ours.time)
    assert [int(v) for v in ours.raw("Int8_out")] == [-5] * len(ours.time)
    assert [int(v) for v in ref["i8_out"]] == [-5] * len(ref)
    assert set(ours.raw("s_out")) == {"hello"}


def test_a_system_connects_and_records_by_alias_names(fmus, tmp_path):
    """road.zr -> g3.u_alias, g3.y_mm -> g2.u (the FMI 2.0 Gain, k = 2): g3.y = 2 zr and
    g2.y = 2 g3.y, exactly (powers of two); g3.u_alias is recorded as the value u got."""
    comps = [Comp("road", fmu_path("Road"), params={"h0": 0.02, "L": 2.0}),
             Comp("g3", fmus["alias"], params={"k": 2.0}),
             Comp("g2", fmu_path("Gain"), params={"k": 2.0})]
    ssd = make_system_dir(tmp_path / "sys", comps, [Conn("road", "zr", "g3", "u_alias"),
                                                    Conn("g3", "y_mm", "g2", "u")], stop_time=1.0)
    out = tmp_path / "res.csv"
    check_ok(run_cosim(["run", ssd, "--step-size", 0.01, "--output", out, "--record", "road.zr",
                        "--record", "g3.u*", "--record", "g3.y*", "--record", "g2.y"]))
    r = Result(out)
    zr = r["road.zr"]
    assert np.ptp(zr) > 0.03  # the road moves
    np.testing.assert_array_equal(r["g3.u_alias"], zr)
    np.testing.assert_array_equal(r["g3.u"], zr)
    np.testing.assert_array_equal(r["g3.y"], 2.0 * zr)
    np.testing.assert_array_equal(r["g3.y_mm"], r["g3.y"])
    np.testing.assert_array_equal(r["g2.y"], 2.0 * r["g3.y"])
    # --set by alias name
    check_ok(run_cosim(["run", ssd, "--step-size", 0.01, "--output", out, "--record", "g3.y",
                        "--set", "g3.k=4", "--set", "g3.i8=7", "--record", "g3.Int8_out"]))
    r = Result(out)
    np.testing.assert_array_equal(r["g3.y"], 4.0 * zr)
    assert {int(v) for v in r.raw("g3.Int8_out")} == {7}


def test_info_lists_each_alias_with_its_variable_like_fmpy(fmus):
    proc = check_ok(run_cosim(["info", fmus["alias"]]))
    text = proc.stdout
    section = text.split("  aliases (", 1)[1]
    pairs = dict(re.findall(r"^    (\S+) = (\S+)$", section, re.M))
    md = read_model_description(str(fmus["alias"]))
    ref = {v.name: v.alias.name for v in md.modelVariables if v.alias is not None}
    # arrays: one alias per element here (arr_alias[i] = arr[i]), one array alias in fmpy
    assert {re.sub(r"\[\d+\]$", "", a): re.sub(r"\[\d+\]$", "", v) for a, v in pairs.items()} == ref
    assert pairs["arr_alias[2]"] == "arr[2]"
    assert section.startswith(f"{len(pairs)};")
    # the alias's own row: its variable's causality and type, its own description
    row = next(line for line in text.splitlines() if line.split()[:1] == ["y_mm"])
    assert row.split()[1:4] == ["output", "continuous", "Float64"], row
    assert row.rstrip().endswith("y shown in mm"), row
    row = next(line for line in text.splitlines() if line.split()[:1] == ["i8"])
    assert row.split()[1:4] == ["input", "discrete", "Int8"], row


def test_an_alias_with_another_variables_name_is_one_error_line(fmus, tmp_path):
    for args in (["simulate", fmus["alias_clash"], "--output-file", tmp_path / "x.csv"],
                 ["info", fmus["alias_clash"]]):
        proc = run_cosim(args)
        assert_clean_error(proc, "<Alias> of variable \"u\"", "\"y\" is taken")
        assert proc.returncode == 1
    assert not (tmp_path / "x.csv").exists()


def test_driving_a_variable_and_its_alias_is_one_error_line(fmus, tmp_path):
    """Two connections into u, one by its alias name: which would win? Refused, naming both."""
    comps = [Comp("road", fmu_path("Road"), connectors=[("zr", "output")]),
             Comp("g3", fmus["alias"], connectors=[("u", "input"), ("u_alias", "input")]),
             Comp("g2", fmu_path("Gain"), connectors=[("y", "output")])]
    ssd = make_system_dir(tmp_path / "sys", comps, [Conn("road", "zr", "g3", "u"),
                                                    Conn("g2", "y", "g3", "u_alias")], stop_time=1.0)
    proc = run_cosim(["run", ssd, "--output", tmp_path / "x.csv"])
    assert_clean_error(proc, "g3.u_alias is already driven by road.zr", "through g3.u")
    assert proc.returncode == 1
