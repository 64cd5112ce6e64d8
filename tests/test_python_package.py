"""The Python package `vdcosim` (python/) against its references: the `cosim` CLI's CSVs and
messages (bit for bit: the package drives the same library), fmpy's `simulate_fmu`, the
systems' SSD files, and physical expectations. Built and installed into the .venv by
scripts/build.sh (scripts/build-python.sh)."""

from __future__ import annotations

import os
import pathlib
import signal
import subprocess
import sys
import textwrap
import threading
import time
import xml.etree.ElementTree as ET

import fmpy
import numpy as np
import pytest

from conftest import MSD, QC, fmu_path
from cosim_helpers import (
    ROOT, Result, assert_clean_error, check_ok, lab_system, run_cosim, structured, write_input_csv,
)
from hostile_fmus import BEHAVIOUR, build_hostile_fmu

try:
    import vdcosim
except ImportError as e:  # pragma: no cover - the message is the point
    pytest.fail(f"the vdcosim package is not installed in this Python ({e}); "
                "build it with `bash scripts/build.sh`", pytrace=False)

LAB = sorted(p.stem for p in (ROOT / "systems").glob("*.ssd"))
MSD_INPUT = (["x_base", "v_base"], [(0.0, 0.0, 0.0), (0.1, 0.0, 0.0), (0.15, 0.05, 1.0), (0.5, 0.05, 0.0),
                                    (0.55, -0.02, -1.4), (1.0, 0.0, 0.0)])


def cli_csv(tmp_path, args, name="cli") -> Result:
    out = tmp_path / f"{name}.csv"
    check_ok(run_cosim([*args, "--output" if args[0] == "run" else "--output-file", out, "-q"]))
    return Result(out)


def assert_bitwise(rows: np.ndarray, csv: Result, label: str):
    """The same columns in the same order, every value the same f64 (Booleans 0/1)."""
    assert list(rows.dtype.names) == csv.header, f"{label}: columns {rows.dtype.names} vs {csv.header}"
    assert len(rows) == len(csv), f"{label}: {len(rows)} rows vs {len(csv)} in the CSV"
    assert len(rows) > 1, f"{label}: a comparison of fewer than two rows is vacuous"
    for name in csv.header:
        mine = np.asarray(rows[name], dtype=np.float64)
        theirs = csv[name]
        same = (mine.view(np.uint64) == theirs.view(np.uint64)) | (np.isnan(mine) & np.isnan(theirs))
        if not same.all():
            i = int(np.argmin(same))
            raise AssertionError(f"{label}: {name} differs first at t = {rows['time'][i]!r}: "
                                 f"{mine[i]!r} vs {theirs[i]!r} in the CSV")


def cli_error(args) -> str:
    """The one line `cosim` prints for a bad run, without its `error: `."""
    return assert_clean_error(run_cosim(args)).removeprefix("error: ")


# ------------------------------------------------------------------ run: bit for bit with cosim run

@pytest.mark.parametrize("name", LAB)
def test_run_equals_cosim_run_on_every_lab_system(tmp_path, name):
    ssp = lab_system(name)
    rows = vdcosim.run(ssp)
    assert_bitwise(rows, cli_csv(tmp_path, ["run", ssp]), name)
    assert rows.end_time == rows["time"][-1]


def test_run_options_equal_the_cli_flags(tmp_path):
    ssp = lab_system("exp3_quarter_car")
    rows = vdcosim.run(ssp, stop_time=1.5, step_size=5e-4, start_time=0.25, output_interval=2e-3,
                       set={"car.cs": 1234.5, "car.ms": 250}, record=["car.z?", "*.F_tyre"], algorithm="jacobi")
    csv = cli_csv(tmp_path, ["run", ssp, "--stop-time", "1.5", "--step-size", "5e-4", "--start-time", "0.25",
                             "--output-interval", "2e-3", "--set", "car.cs=1234.5", "--set", "car.ms=250",
                             "--record", "car.z?", "--record", "*.F_tyre", "--algorithm", "jacobi"])
    assert_bitwise(rows, csv, "exp3 with options")
    assert set(rows.dtype.names) == {"time", "car.zr", "car.zs", "car.zu", "car.F_tyre"}
    # every output, whatever the results annotation names (cosim run --every-output)
    every = vdcosim.run(ssp, stop_time=0.2, record=[])
    assert_bitwise(every, cli_csv(tmp_path, ["run", ssp, "--stop-time", "0.2", "--every-output"], "every"), "every")


def test_run_as_dataframe():
    pd = pytest.importorskip("pandas")
    ssp = lab_system("exp2_vibration")
    rows = vdcosim.run(ssp, stop_time=0.5)
    df = vdcosim.run(ssp, stop_time=0.5, as_dataframe=True)
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == list(rows.dtype.names)
    for n in rows.dtype.names:
        np.testing.assert_array_equal(df[n].to_numpy(), rows[n])
    pd.testing.assert_frame_equal(rows.to_dataframe(), df)


def test_ended_early_by_an_fmu_is_reported(tmp_path):
    ssp = lab_system("handling_step_steer")
    rows = vdcosim.run(ssp)
    assert rows.terminated_by is not None and rows.terminated_by[0] == "driver"
    assert rows.terminated_by[1] == pytest.approx(rows["time"][-1])


# ------------------------------------------------------------------ simulate: fmpy's convention

@pytest.mark.parametrize("start_values", [{}, {"c": 6908.99, "x0": 0.01}], ids=["defaults", "c,x0"])
def test_simulate_equals_cosim_simulate_and_fmpy(tmp_path, start_values):
    fmu = str(fmu_path(MSD))
    h, stop = 1e-3, 1.0
    signals = structured(*MSD_INPUT)
    rows = vdcosim.simulate(fmu, stop_time=stop, step_size=h, start_values=start_values, input=signals)
    args = ["simulate", fmu, "--stop-time", "1.0", "--step-size", "1e-3",
            "--input-file", write_input_csv(tmp_path / "in.csv", *MSD_INPUT)]
    for k, v in start_values.items():
        args += ["--start-value", f"{k}={v!r}"]
    assert_bitwise(rows, cli_csv(tmp_path, args), "MSD")
    ref = fmpy.simulate_fmu(fmu, start_time=0.0, stop_time=stop, output_interval=h, start_values=start_values,
                            input=signals)
    assert len(ref) == len(rows)
    np.testing.assert_allclose(rows["time"], ref["time"], rtol=0, atol=1e-12)
    for n in ("x", "v", "a"):
        np.testing.assert_allclose(rows[n], ref[n], rtol=0, atol=1e-9, err_msg=n)
    # the input moved the mass: not a comparison of two resting systems
    assert np.ptp(rows["x"]) > 1e-3


def test_simulate_output_selection_and_quarter_car_against_fmpy():
    fmu = str(fmu_path(QC))
    rows = vdcosim.simulate(fmu, stop_time=0.5, step_size=1e-3, start_values={"zs0": 0.02}, output=["zs", "zu"])
    assert rows.dtype.names == ("time", "zs", "zu")
    ref = fmpy.simulate_fmu(fmu, stop_time=0.5, output_interval=1e-3, start_values={"zs0": 0.02}, output=["zs", "zu"])
    for n in ("zs", "zu"):
        np.testing.assert_allclose(rows[n], ref[n], rtol=0, atol=1e-9, err_msg=n)
    assert abs(rows["zs"][0] - 0.02) < 1e-12


# ------------------------------------------------------------------ info

def test_info_of_an_fmu_matches_its_model_description():
    fmu = str(fmu_path(QC))
    d = vdcosim.info(fmu)
    md = fmpy.read_model_description(fmu)
    assert d["kind"] == "fmu" and d["model_name"] == md.modelName and d["guid"] == md.guid
    assert d["co_simulation"]["model_identifier"] == md.coSimulation.modelIdentifier
    assert [v["name"] for v in d["variables"]] == [v.name for v in md.modelVariables]
    for mine, ref in zip(d["variables"], md.modelVariables):
        assert (mine["causality"], mine["variability"], mine["type"], mine["value_reference"]) == \
            (ref.causality, ref.variability, ref.type, ref.valueReference)
        if ref.start is not None and ref.type == "Real":
            assert mine["start"] == float(ref.start)
    assert d["default_experiment"]["step_size"] == float(md.defaultExperiment.stepSize)


@pytest.mark.parametrize("name", ["exp3_quarter_car", "exp10_active_suspension"])
def test_info_of_a_system_matches_its_ssd(name):
    d = vdcosim.info(lab_system(name))
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}
    root = ET.parse(ROOT / "systems" / f"{name}.ssd").getroot()
    comps = [c.get("name") for c in root.iter(f"{{{ns['ssd']}}}Component")]
    conns = [(f"{c.get('startElement')}.{c.get('startConnector')}", f"{c.get('endElement')}.{c.get('endConnector')}")
             for c in root.iter(f"{{{ns['ssd']}}}Connection")]
    assert d["kind"] == "system"
    assert list(d["instances"]) == comps
    assert sorted((c["from"], c["to"]) for c in d["connections"]) == sorted(conns)
    for inst in d["instances"].values():
        assert inst["variables"], inst["name"]


# ------------------------------------------------------------------ errors: the CLI's messages

def hostile_fmu(tmp_path):
    return str(build_hostile_fmu(tmp_path))


@pytest.mark.parametrize("case", [
    "missing file", "unknown variable", "unknown instance", "bad value", "negative step", "stop before start",
    "record matches nothing", "output interval", "too many steps",
])
def test_bad_input_raises_the_cli_message(tmp_path, case):
    ssp = lab_system("exp3_quarter_car")
    kwargs, flags = {
        "missing file": ({}, []),
        "unknown variable": ({"set": {"car.nope": 1}}, ["--set", "car.nope=1"]),
        "unknown instance": ({"set": {"bus.ms": 1}}, ["--set", "bus.ms=1"]),
        "bad value": ({"set": {"car.ms": "heavy"}}, ["--set", "car.ms=heavy"]),
        "negative step": ({"step_size": -1e-3}, ["--step-size", "-0.001"]),
        "stop before start": ({"start_time": 2.0, "stop_time": 1.0}, ["--start-time", "2.0", "--stop-time", "1.0"]),
        "record matches nothing": ({"record": ["zzz*"]}, ["--record", "zzz*"]),
        "output interval": ({"output_interval": 1.5e-3}, ["--output-interval", "0.0015"]),
        "too many steps": ({"max_steps": 10}, ["--max-steps", "10"]),
    }[case]
    path = str(tmp_path / "nope.ssp") if case == "missing file" else ssp
    expected = cli_error(["run", path, "--output", tmp_path / "x.csv", *flags])
    with pytest.raises(vdcosim.SimulationError) as info:
        vdcosim.run(path, **kwargs)
    e = info.value
    assert str(e) == expected
    assert e.message == expected
    assert e.kind in {"io", "invalid", "parse"}
    assert e.instance is None and e.call is None


def test_malformed_system_raises_the_cli_parse_message(tmp_path):
    bad = tmp_path / "bad.ssd"
    bad.write_text('<?xml version="1.0"?>\n<ssd:SystemStructureDescription version="1.0">\n  <ssd:System\n')
    expected = cli_error(["run", bad, "--output", tmp_path / "x.csv"])
    with pytest.raises(vdcosim.SimulationError) as info:
        vdcosim.run(bad)
    assert str(info.value) == expected
    assert info.value.kind == "parse"
    with pytest.raises(vdcosim.SimulationError) as info:
        vdcosim.info(bad)
    assert str(info.value) == expected


def test_simulate_bad_input_raises_the_cli_message(tmp_path):
    fmu = str(fmu_path(MSD))
    expected = cli_error(["simulate", fmu, "--start-value", "nope=1", "--output-file", tmp_path / "x.csv"])
    with pytest.raises(vdcosim.SimulationError, match="^" + expected.replace("(", r"\(").replace(")", r"\)") + "$"):
        vdcosim.simulate(fmu, start_values={"nope": 1})
    # an input that is no input: the CLI names the file, the package its "input" array
    csv_in = write_input_csv(tmp_path / "in.csv", ["x"], [(0.0, 1.0), (1.0, 2.0)])
    expected = cli_error(["simulate", fmu, "--input-file", csv_in, "--output-file", tmp_path / "x.csv"])
    with pytest.raises(vdcosim.SimulationError) as info:
        vdcosim.simulate(fmu, input=structured(["x"], [(0.0, 1.0), (1.0, 2.0)]))
    assert str(info.value) == "input" + expected.removeprefix(str(csv_in))
    with pytest.raises(vdcosim.SimulationError, match="goes backwards"):
        vdcosim.simulate(fmu, input=structured(["x_base"], [(0.5, 1.0), (0.1, 2.0)]))


def test_fmu_error_names_instance_call_time_and_keeps_the_rows(tmp_path):
    fmu = hostile_fmu(tmp_path)
    values = {"behaviour": BEHAVIOUR["error"], "trigger": 0.25}
    out = tmp_path / "cli.csv"
    proc = run_cosim(["simulate", fmu, "--stop-time", "1", "--step-size", "0.01", "--output-file", out,
                      *[a for k, v in values.items() for a in ("--start-value", f"{k}={v}")]])
    line = assert_clean_error(proc).removeprefix("error: ")
    with pytest.raises(vdcosim.SimulationError) as info:
        vdcosim.simulate(fmu, stop_time=1, step_size=0.01, start_values=values)
    e = info.value
    assert line == f"{e}; results up to the failure are in {out}"
    assert e.kind == "fmu" and e.instance == "Hostile" and e.call == "fmi2DoStep"
    assert e.time == pytest.approx(0.25)
    # the rows up to the failure, as the CLI kept them in its CSV
    assert_bitwise(e.rows, Result(out), "rows so far")
    assert e.rows["time"][-1] < 0.25 + 1e-12


def test_a_loop_that_does_not_converge_raises_the_cli_message_with_the_rows(tmp_path):
    """Gains of 2 crosswise (tests/test_cosim_loops_rates.py): the CLI's one line, the time,
    and the rows before it on the exception."""
    from test_cosim_loops_rates import add_loop, run as run_cli
    d = add_loop(tmp_path, 2.0, ramp_into_a1=True, a2_u2=0.0)
    proc, out = run_cli(d, "--stop-time", "0.05", "--step-size", "0.01")
    errors = [line for line in proc.stderr.splitlines() if line.startswith("error:")]
    assert proc.returncode == 1 and len(errors) == 1, proc.stderr
    with pytest.raises(vdcosim.SimulationError) as info:
        vdcosim.run(d, stop_time=0.05, step_size=0.01)
    e = info.value
    assert "did not converge" in str(e) and "t = 0.01" in str(e)
    assert errors[0].removeprefix("error: ") == f"{e}; results up to the failure are in {out}"
    # the one row before the failure (t = 0, the loop solved at 0), as the CLI kept it
    csv = Result(out)
    assert list(e.rows.dtype.names) == csv.header and len(e.rows) == len(csv) == 1
    for name in csv.header:
        assert e.rows[name][0] == csv[name][0] == 0.0, name


def test_unknown_algorithm():
    with pytest.raises(vdcosim.SimulationError, match='unknown algorithm "newton"'):
        vdcosim.run(lab_system("exp2_vibration"), algorithm="newton")


# ------------------------------------------------------------------ System: load once

def test_system_loop_over_parameters_without_reloading(tmp_path):
    src = lab_system("exp3_quarter_car")
    ssp = tmp_path / "qc.ssp"
    ssp.write_bytes(pathlib.Path(src).read_bytes())
    s = vdcosim.System(ssp)
    ssp.unlink()  # whatever runs next cannot have been read from the file again
    peaks = {}
    for cs in (300.0, 1500.0, 6000.0):
        s.reset()
        s.set("car.cs", cs)
        rows = s.run(stop_time=2.0, record=["car.zs", "car.acc_s"])
        peaks[cs] = np.max(np.abs(rows["car.acc_s"]))
        if cs == 1500.0:
            csv = cli_csv(tmp_path, ["run", src, "--stop-time", "2.0", "--set", "car.cs=1500.0",
                                     "--record", "car.zs", "--record", "car.acc_s"])
            assert_bitwise(rows, csv, "cs=1500 in the loop")
    assert len(set(peaks.values())) == 3, "the damping set in the loop must change the runs"
    # reset takes the values back: the run is the system as loaded
    s.reset()
    assert_bitwise(s.run(stop_time=2.0, record=["car.zs", "car.acc_s"]),
                   cli_csv(tmp_path, ["run", src, "--stop-time", "2.0", "--record", "car.zs", "--record", "car.acc_s"],
                           "plain"), "after reset")


def test_a_thousand_runs_over_one_loaded_system():
    s = vdcosim.System(lab_system("exp2_vibration"))
    finals = []
    for k in range(1000):
        s.reset()
        rows = s.run(stop_time=0.01)
        finals.append(rows[-1])
    assert all(f == finals[0] for f in finals), "the same run 1000 times must give the same rows"
    assert finals[0] == vdcosim.run(lab_system("exp2_vibration"), stop_time=0.01)[-1]


def test_step_wise_equals_the_whole_run():
    ssp = lab_system("exp3_quarter_car")
    s = vdcosim.System(ssp)
    whole = s.run(stop_time=0.5, step_size=1e-3, record=["car.zs", "car.F_tyre"])
    t = s.initialize(stop_time=0.5)
    assert t == 0.0 and s.time == 0.0
    got = [(t, s.get("car.zs"), s.get("car.F_tyre"))]
    for k in range(500):
        # the same grid as the whole run: start + (k + 1) * h, the last step landing on stop
        t_next = 0.5 if k == 499 else (k + 1) * 1e-3
        t = s.step(t_next - t)
        got.append((t, s.get("car.zs"), s.get("car.F_tyre")))
    s.terminate()
    assert s.time is None
    mine = np.array(got)
    for i, n in enumerate(("time", "car.zs", "car.F_tyre")):
        np.testing.assert_array_equal(mine[:, i], whole[n], err_msg=n)


def test_step_wise_python_controller_sets_inputs_between_steps(tmp_path):
    """A controller in Python: the base motion set before every step, as the input array
    would give it (held: discrete steps of the same values), is the same run."""
    fmu = str(fmu_path(MSD))
    h = 1e-3
    times = np.round(np.arange(0, 1000) * h, 12)
    base = np.where(times >= 0.2, 0.01, 0.0)
    signals = np.array(list(zip(np.append(times, 1.0), np.append(base, 0.01))),
                       dtype=[("time", "f8"), ("x_base", "f8")])
    ref = vdcosim.simulate(fmu, stop_time=1.0, step_size=h, input=signals)
    s = vdcosim.System(fmu)
    with s:
        s.initialize(stop_time=1.0)
        xs = [s.get("x")]
        for k in range(1000):
            s.set("x_base", float(np.interp(k * h, signals["time"], signals["x_base"])))
            s.step(h)
            xs.append(s.get("x"))
    np.testing.assert_allclose(xs, ref["x"], rtol=0, atol=1e-12)
    assert max(xs) > 0.005, "the base motion must have moved the mass"


def test_step_wise_errors():
    s = vdcosim.System(lab_system("exp2_vibration"))
    with pytest.raises(vdcosim.SimulationError, match="initialize"):
        s.step(1e-3)
    with pytest.raises(vdcosim.SimulationError, match="no component"):
        s.get("nope.x")
    s.initialize()
    with pytest.raises(vdcosim.SimulationError, match="step size must be > 0"):
        s.step(0.0)
    s.terminate()
    # a fixed parameter cannot change during the run: the FMU's own error, where and when
    q = vdcosim.System(fmu_path(QC))
    q.initialize(stop_time=1.0)
    q.step(0.25)
    with pytest.raises(vdcosim.SimulationError) as info:
        q.set("cs", 3000.0)
    e = info.value
    assert (e.kind, e.instance, e.call, e.time) == ("fmu", "QuarterCar", "fmi2SetReal", 0.25)
    assert "cannot be set" in str(e)
    q.terminate()


# ------------------------------------------------------------------ the GIL, Ctrl-C, memory

def test_gil_released_two_threads_give_the_sequential_results():
    a, b = lab_system("exp5_road_iso8608"), lab_system("exp10_active_suspension")
    seq = [vdcosim.run(a), vdcosim.run(b)]
    out = [None, None]
    ticks = [0]
    threads = [threading.Thread(target=lambda i=i, p=p: out.__setitem__(i, vdcosim.run(p)))
               for i, p in enumerate((a, b))]
    for th in threads:
        th.start()
    while any(th.is_alive() for th in threads):
        ticks[0] += 1  # the main thread runs while both simulate: the GIL is free
        time.sleep(0.001)
    for th in threads:
        th.join()
    for mine, ref in zip(out, seq):
        assert mine.tobytes() == ref.tobytes()
    assert ticks[0] > 20, f"the main thread ran only {ticks[0]} times while the runs held the GIL"


CTRL_C_SCRIPT = textwrap.dedent("""
    import os, sys, threading, vdcosim
    tmp = os.environ["TMPDIR"]
    def report():
        print("running", len(os.listdir(tmp)), flush=True)
    threading.Timer(0.5, report).start()
    try:
        vdcosim.run(sys.argv[1], stop_time=1e4, output_interval=0.01, record=["car.zs"])
        print("finished", flush=True)
    except KeyboardInterrupt as e:
        print("interrupted", len(e.rows), e.rows["time"][-1], flush=True)
    print("left", len(os.listdir(tmp)), flush=True)
    # a second run after the interrupt is not stopped by it
    r = vdcosim.run(sys.argv[1], stop_time=0.1)
    print("again", len(r), flush=True)
""")


def test_ctrl_c_interrupts_cleanly(tmp_path):
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    proc = subprocess.Popen([sys.executable, "-c", CTRL_C_SCRIPT, lab_system("exp3_quarter_car")],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "TMPDIR": str(tmp)})
    first = proc.stdout.readline().split()
    assert first[:1] == ["running"] and int(first[1]) > 0, (first, proc.stderr.read() if proc.poll() else "")
    proc.send_signal(signal.SIGINT)
    try:
        out, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        pytest.fail("vdcosim.run did not stop on SIGINT")
    lines = [l.split() for l in out.splitlines()]
    assert proc.returncode == 0, out + err
    assert lines[0][0] == "interrupted", out + err
    rows, last = int(lines[0][1]), float(lines[0][2])
    assert rows > 10 and 0 < last < 1e4
    assert lines[1] == ["left", "0"], "temporary directories left behind: " + out
    assert lines[2] == ["again", "101"], out + err
    assert list(tmp.iterdir()) == []


def rss_mb() -> float:
    return int(pathlib.Path("/proc/self/statm").read_text().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 1e6


def test_load_free_cycles_do_not_grow_memory():
    """10,000 load/run/free cycles (about 50 s): memory settles after warm-up."""
    fmu = str(fmu_path(MSD))
    for _ in range(50):
        vdcosim.System(fmu).run(stop_time=0.01)
    before = rss_mb()
    for _ in range(10_000):
        vdcosim.System(fmu).run(stop_time=0.01)
    grown = rss_mb() - before
    assert grown < 4.0, f"10,000 load/free cycles grew the process by {grown:.1f} MB"


# ------------------------------------------------------------------ lab, plot

def test_lab_files_ship_inside_the_package():
    for name in ("exp7_braking_oval", "exp3_quarter_car"):
        p = pathlib.Path(vdcosim.lab.system(name))
        assert p.is_file() and pathlib.Path(vdcosim.__file__).parent in p.parents
        assert p.read_bytes() == pathlib.Path(lab_system(name)).read_bytes()
    q = pathlib.Path(vdcosim.lab.fmu("QuarterCar"))
    assert q.read_bytes() == fmu_path(QC).read_bytes()
    assert set(vdcosim.lab.systems()) == set(LAB)
    with pytest.raises(FileNotFoundError, match="exp3_quarter_car"):
        vdcosim.lab.system("exp99")


def test_plot_panels_follow_cosim_plot(tmp_path):
    pytest.importorskip("matplotlib")
    rows = vdcosim.run(lab_system("exp3_quarter_car"), stop_time=0.5)
    fig = vdcosim.plot(rows, panels=["car.z?", "car.F_tyre"], title="qc", filename=tmp_path / "qc.png")
    axes = fig.axes
    assert len(axes) == 2
    assert sorted(l.get_label() for l in axes[0].lines) == ["car.zs", "car.zu"]
    np.testing.assert_array_equal(axes[1].lines[0].get_ydata(), rows["car.F_tyre"])
    assert (tmp_path / "qc.png").stat().st_size > 1000
    with pytest.raises(vdcosim.SimulationError, match="--panel nope: matches no column"):
        vdcosim.plot(rows, panels=["nope"])


# ------------------------------------------------------------------ the examples (examples/*.py)

@pytest.mark.parametrize("script", sorted(p.name for p in (ROOT / "examples").glob("*.py")))
def test_example_runs(tmp_path, script):
    """Each example asserts the physics it shows (damping regimes, grip order, LQR vs
    passive, the comfort/travel trade-off) and draws its figure."""
    proc = subprocess.run([sys.executable, ROOT / "examples" / script, tmp_path], capture_output=True, text=True,
                          timeout=120, env={**os.environ, "MPLBACKEND": "Agg"})
    assert proc.returncode == 0, proc.stdout + proc.stderr
    pngs = list(tmp_path.glob("*.png"))
    assert len(pngs) == 1 and pngs[0].stat().st_size > 10_000, proc.stdout
