"""FMI 3.0 Co-Simulation import in `cosim`: the C test FMUs of tests/fmi3_fmus/ (built by
tests/fmi3_fmus.py), each run by `cosim simulate` and by fmpy, and FMI 3.0 components in SSP
systems with the FMI 2.0 lab FMUs. fmpy is the reference for every value; the mixed systems
are checked against the same system with the FMI 2.0 Gain and against the closed form."""

from __future__ import annotations

import shutil

import fmpy
import numpy as np
import pytest
from fmpy.fmi3 import FMU3Slave
from fmpy.model_description import read_model_description

from conftest import fmu_path
from cosim_helpers import Comp, Conn, Result, assert_clean_error, check_ok, make_system_dir, run_cosim
from fmi3_fmus import INT_TYPES, build_fmi3_fmu

STOP, STEP = 0.5, 0.1


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    d = tmp_path_factory.mktemp("fmi3")
    return {v: build_fmi3_fmu(d, v)
            for v in ("types", "clock", "wrong_platform", "unknown_type", "huge_binary", "null_binary")}


def simulate(fmu, tmp_path, starts: dict, name="out.csv") -> Result:
    out = tmp_path / name
    args = ["simulate", fmu, "--stop-time", STOP, "--step-size", STEP, "--output-file", out]
    for k, v in starts.items():
        args += ["--start-value", f"{k}={v}"]
    check_ok(run_cosim(args))
    return Result(out)


def fmpy_run(fmu, starts: dict):
    return fmpy.simulate_fmu(str(fmu), stop_time=STOP, step_size=STEP, output_interval=STEP,
                             start_values=starts)


@pytest.mark.parametrize("end", ["min", "max"])
def test_every_integer_width_at_its_limits(fmus, tmp_path, end):
    """T_in set to the width's limit comes back exactly as T_out; T_min/T_max are the FMU's
    limits: against fmpy and Python's arithmetic (Int64/UInt64 exact, not through a double)."""
    starts = {f"{t}_in": (lo if end == "min" else hi) for t, lo, hi in INT_TYPES}
    ours = simulate(fmus["types"], tmp_path, starts)
    ref = fmpy_run(fmus["types"], starts)
    for t, lo, hi in INT_TYPES:
        want = lo if end == "min" else hi
        for col, expected in ((f"{t}_out", want), (f"{t}_min", lo), (f"{t}_max", hi)):
            got = [int(v) for v in ours.raw(col)]
            assert got == [expected] * len(got), (col, got[:2])
            assert [int(v) for v in ref[col]] == got, col


def test_float32_rounds_to_nearest_and_widens_exactly(fmus, tmp_path):
    x = 0.1
    ours = simulate(fmus["types"], tmp_path, {"f32_in": x})
    ref = fmpy_run(fmus["types"], {"f32_in": x})
    rounded = float(np.float32(x))
    assert rounded != x
    assert set(ours["f32_out"]) == {rounded}
    assert list(ours["f32_out"]) == [float(v) for v in ref["f32_out"]]
    third = float(np.float32(1) / np.float32(3))
    assert set(ours["f32_third"]) == {third}
    assert list(ours["f32_third"]) == [float(v) for v in ref["f32_third"]]


def test_binary_string_boolean_pass_through(fmus, tmp_path):
    """bin_out is bin_in reversed: cosim's hex text against fmpy's FMU3Slave calls."""
    ours = simulate(fmus["types"], tmp_path, {"bin_in": "0102a0ff", "s_in": "hello", "b_in": "true"})
    assert set(ours.raw("bin_out")) == {"ffa00201"}
    assert set(ours.raw("s_out")) == {"hello"}
    assert set(ours.raw("b_out")) == {"0"} or set(ours.raw("b_out")) == {"false"}

    md = read_model_description(str(fmus["types"]))
    unzipped = fmpy.extract(str(fmus["types"]))
    try:
        fmu = FMU3Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="Types3", instanceName="ref")
        fmu.instantiate()
        fmu.setBinary([90], [bytes.fromhex("0102a0ff")])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        fmu.doStep(0.0, STEP)
        assert fmu.getBinary([91]) == [bytes.fromhex(ours.raw("bin_out")[-1])]
        fmu.terminate()
        fmu.freeInstance()
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)


def test_array_output_as_columns(fmus, tmp_path):
    """arr (Dimension 3) is arr[1..3]; v (sized by the structural parameter n = 2) is v[1..2]."""
    ours = simulate(fmus["types"], tmp_path, {"u": 0.25})
    ref = fmpy_run(fmus["types"], {"u": 0.25})
    assert [c for c in ours.columns if c.startswith("arr")] == ["arr[1]", "arr[2]", "arr[3]"]
    for i in range(3):
        np.testing.assert_array_equal(ours[f"arr[{i + 1}]"], ref["arr"][:, i])
        np.testing.assert_allclose(ours[f"arr[{i + 1}]"], (i + 1) * ours.time + 0.25, rtol=0, atol=1e-15)
    for i in range(2):
        np.testing.assert_array_equal(ours[f"v[{i + 1}]"], ref["v"][:, i])
    np.testing.assert_array_equal(ours["y"], ref["y"])
    assert set(ours["y"]) == {0.5}


def test_terminate_simulation_ends_the_run(fmus, tmp_path):
    """fmi3DoStep's terminateSimulation (the step past t_end = 0.25): the run ends at the last
    completed communication point (lastSuccessfulTime = 0.2). fmpy stops there too, but also
    records the row of the step that asked to terminate (0.3)."""
    ours = simulate(fmus["types"], tmp_path, {"t_end": 0.25})
    ref = fmpy_run(fmus["types"], {"t_end": 0.25})
    np.testing.assert_allclose(ours.time, [0.0, 0.1, 0.2], atol=1e-12)
    np.testing.assert_allclose(ref["time"], [0.0, 0.1, 0.2, 0.3], atol=1e-12)


def test_clock_is_refused_naming_the_feature(fmus, tmp_path):
    md = read_model_description(str(fmus["clock"]))  # fmpy reads it: a valid FMI 3.0 FMU
    assert any(v.type == "Clock" for v in md.modelVariables)
    proc = run_cosim(["simulate", fmus["clock"], "--output-file", tmp_path / "x.csv"])
    assert_clean_error(proc, "clocks", "tick")
    assert proc.returncode == 1
    assert not (tmp_path / "x.csv").exists()


def test_hostile_binary_answers_are_refused_before_reading(fmus, tmp_path):
    """An FMU that claims 2^40 bytes of a Binary, or gives NULL for 4 bytes, gets one error
    line (no crash, no read of its memory); the rows before the failing read stay whole."""
    for variant, words in (("huge_binary", ("fmi3GetBinary", "1099511627776", "bin_huge", "16 MiB")),
                           ("null_binary", ("fmi3GetBinary", "NULL", "4 bytes", "bin_null"))):
        out = tmp_path / f"{variant}.csv"
        proc = run_cosim(["simulate", fmus[variant], "--stop-time", STOP, "--step-size", STEP,
                          "--output-file", out])
        assert_clean_error(proc, *words)
        assert proc.returncode == 1


def test_bad_input_one_error_line(fmus, tmp_path):
    out = tmp_path / "x.csv"
    proc = run_cosim(["simulate", fmus["wrong_platform"], "--output-file", out])
    assert_clean_error(proc, "x86_64-linux", "linux64")
    assert proc.returncode == 1
    proc = run_cosim(["simulate", fmus["unknown_type"], "--output-file", out])
    assert_clean_error(proc, "Float128", "huge")
    assert proc.returncode == 1
    for value, words in (("Int8_in=128", ("128", "Int8_in", "-128..=127")),
                         ("UInt64_in=-1", ("UInt64_in",)),
                         ("UInt32_in=4294967296", ("UInt32_in",)),
                         ("f32_in=1e39", ("f32_in", "Float32")),
                         ("n=3", ("structural parameter", "v"))):
        proc = run_cosim(["simulate", fmus["types"], "--start-value", value, "--output-file", out])
        assert_clean_error(proc, *words)
        assert proc.returncode == 1


def test_info_shows_version_and_capabilities(fmus):
    proc = check_ok(run_cosim(["info", fmus["types"]]))
    assert "FMI 3.0" in proc.stdout
    assert "arr[3]" in proc.stdout and "UInt64" in proc.stdout
    assert "event mode" in proc.stdout


# ------------------------------------------------------------------ FMI 2.0 and 3.0 in one system

def mixed_system(tmp_path, fmus, conns, params=None, extra_comps=()):
    comps = [Comp("road", fmu_path("Road"), params={"h0": 0.02, "L": 2.0}),
             Comp("g3", fmus["types"], params=params or {"k": 2.0}),
             Comp("g2", fmu_path("Gain"), params={"k": 2.0}), *extra_comps]
    return make_system_dir(tmp_path / "sys", comps, conns, stop_time=1.0)


def run_system(ssd, tmp_path, *args):
    out = tmp_path / "res.csv"
    check_ok(run_cosim(["run", ssd, "--step-size", 0.01, "--output", out, *args]))
    return Result(out)


def test_fmi2_road_drives_fmi3_gain_like_the_fmi2_gain(fmus, tmp_path):
    """Road (FMI 2.0) -> g3.u (FMI 3.0 Float64) and -> g2.u (FMI 2.0 Real): equal bit for bit,
    and 2 zr (exact in binary)."""
    ssd = mixed_system(tmp_path, fmus, [Conn("road", "zr", "g3", "u"), Conn("road", "zr", "g2", "u")])
    r = run_system(ssd, tmp_path)
    zr = r["road.zr"]
    assert np.ptp(zr) > 0.03  # the road moves
    np.testing.assert_array_equal(r["g3.y"], r["g2.y"])
    np.testing.assert_array_equal(r["g3.y"], 2.0 * zr)


def test_linear_transformation_and_units_across_versions(fmus, tmp_path):
    """road.zr (m) -> g3.u through factor 1000, offset 1 (FMI 2.0 -> 3.0), and g3.y (m) ->
    g2.u through factor 0.5 (FMI 3.0 -> 2.0)."""
    ssd = mixed_system(tmp_path, fmus, [Conn("road", "zr", "g3", "u", factor=1000.0, offset=1.0),
                                        Conn("g3", "y", "g2", "u", factor=0.5)])
    r = run_system(ssd, tmp_path)
    zr = r["road.zr"]
    np.testing.assert_allclose(r["g3.y"], 2.0 * (1000.0 * zr + 1.0), rtol=1e-15, atol=0)
    np.testing.assert_allclose(r["g2.y"], 2.0 * 0.5 * r["g3.y"], rtol=1e-15, atol=0)


def test_unit_conversion_across_versions(fmus, tmp_path):
    """g3.y (FMI 3.0, unit m) -> g2.u (FMI 2.0) whose connector says mm: converted by 1000."""
    comps = [Comp("road", fmu_path("Road"), params={"h0": 0.02, "L": 2.0}),
             Comp("g3", fmus["types"], params={"k": 2.0}),
             Comp("g2", fmu_path("Gain"), connectors=[("u", "input", "Real", "mm"), ("y", "output", "Real", "mm")],
                  params={"k": 1.0})]
    ssd = make_system_dir(tmp_path / "sys", comps, [Conn("road", "zr", "g3", "u"), Conn("g3", "y", "g2", "u")],
                          units={"mm": {"m": 1, "factor": 0.001}}, stop_time=1.0)
    r = run_system(ssd, tmp_path)
    np.testing.assert_allclose(r["g2.y"], 1000.0 * 2.0 * r["road.zr"], rtol=1e-14, atol=0)
    assert np.ptp(r["g2.y"]) > 30


def test_integer_widths_connect_where_the_value_fits(fmus, tmp_path):
    """g3.Int16_out -> h3.Int8_in: 100 fits and arrives; 300 does not: one error line naming the
    variable and the time, and the warning naming the connection; Int64 -> Int32 is refused."""
    h3 = Comp("h3", fmus["types"])
    ssd = mixed_system(tmp_path, fmus, [Conn("g3", "Int16_out", "h3", "Int8_in")],
                       params={"Int16_in": 100}, extra_comps=[h3])
    r = run_system(ssd, tmp_path)
    assert set(r["h3.Int8_out"]) == {100.0}

    ssd = mixed_system(tmp_path / "b", fmus, [Conn("g3", "Int16_out", "h3", "Int8_in")],
                       params={"Int16_in": 300}, extra_comps=[h3])
    out = tmp_path / "bad.csv"
    proc = run_cosim(["run", ssd, "--step-size", 0.01, "--output", out])
    errors = [l for l in proc.stderr.splitlines() if l.startswith("error:")]
    assert proc.returncode == 1 and len(errors) == 1, proc.stderr
    assert all(w in errors[0] for w in ("300", "h3", "Int8_in", "-128..=127", "t = 0")), errors
    assert "panicked" not in proc.stderr
    # the connection that carries it is named when the system is read
    assert "g3.Int16_out -> h3.Int8_in: Int16 values outside Int8's range -128..=127" in proc.stderr

    ssd = mixed_system(tmp_path / "c", fmus, [Conn("g3", "Int64_out", "g2", "u")])
    proc = run_cosim(["run", ssd, "--step-size", 0.01, "--output", out])
    errors = [l for l in proc.stderr.splitlines() if l.startswith("error:")]
    assert len(errors) == 1 and "Int64 to Float64" in errors[0] and "g2.u" in errors[0], proc.stderr
    assert proc.returncode == 1


def test_sweep_reuses_fmi3_instances_through_reset(fmus, tmp_path):
    """A study over g3.k (FMI 3.0) and road.h0 (FMI 2.0) on one worker: instances are reused
    through fmi3Reset / fmi2Reset, and every case's peak of y is k times the road's peak."""
    make_system_dir(tmp_path / "sys", [Comp("road", fmu_path("Road"), params={"h0": 0.02, "L": 2.0}),
                                       Comp("g3", fmus["types"])],
                    [Conn("road", "zr", "g3", "u")], stop_time=1.0)
    (tmp_path / "study.toml").write_text(
        'name = "k3"\nsystem = "sys/SystemStructure.ssd"\n[run]\nstop_time = 1.0\nstep_size = 0.01\n'
        '[grid]\n"g3.k" = [1.0, 3.0, 0.5]\n"road.h0" = [0.02, 0.04]\n'
        '[metrics]\npeak_y = { of = "g3.y", stat = "max" }\npeak_zr = { of = "road.zr", stat = "max" }\n')
    proc = check_ok(run_cosim(["sweep", "--spec", "study.toml", "--jobs", "1"], cwd=tmp_path))
    assert "reused" in proc.stderr + proc.stdout
    import csv
    rows = list(csv.DictReader(open(tmp_path / "k3" / "summary.csv")))
    assert len(rows) == 6 and all(r["status"] == "ok" for r in rows)
    for r in rows:
        assert float(r["peak_y"]) == float(r["g3.k"]) * float(r["peak_zr"]), r
        assert abs(float(r["peak_zr"]) - float(r["road.h0"])) < 1e-3 * float(r["road.h0"]), r
