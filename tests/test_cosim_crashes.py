"""Reliability: crashes inside an FMU, signals sent to a running `cosim`, and unbounded work and
memory lose no finished row, destroy no earlier result and end with one clear line.

The hostile FMU is real C (tests/hostile_fmus/hostile.c, built by tests/hostile_fmus.py): it
gives y = t and, from the step at or after `trigger` on, does what `behaviour` says (segfault,
abort, exit(3), hang, log flood). Signals are real signals sent to a running `cosim`; the tests
wait for files to grow rather than for fixed times, with generous timeouts.
"""

from __future__ import annotations

import csv
import pathlib
import signal
import subprocess
import time

import pytest

from cosim_helpers import assert_clean_error, assert_no_panic, cosim_env, cosim_path, describe, run_cosim
from hostile_fmus import BEHAVIOUR, build_hostile_fmu


@pytest.fixture(scope="module")
def hostile(tmp_path_factory) -> pathlib.Path:
    return build_hostile_fmu(tmp_path_factory.mktemp("hostile"))


def hostile_args(behaviour: str, trigger: float, **extra) -> list:
    args = ["--start-value", f"behaviour={BEHAVIOUR[behaviour]}", "--start-value", f"trigger={trigger}"]
    for k, v in extra.items():
        args += ["--start-value", f"{k}={v}"]
    return args


def whole_rows(path: pathlib.Path, columns: int) -> list[list[float]]:
    """The CSV's data rows; fails unless the file ends on a whole row and every cell parses."""
    text = path.read_text()
    assert text.endswith("\n"), f"{path} ends mid-row: {text[-40:]!r}"
    rows = list(csv.reader(text.splitlines()))
    assert rows[0] == ["time", "y"], rows[0]
    out = []
    for row in rows[1:]:
        assert len(row) == columns, row
        out.append([float(x) for x in row])
    return out


def assert_rows_are_the_model(rows, step):
    """y = t in every row, and the times are the grid without a gap."""
    for i, (t, y) in enumerate(rows):
        assert y == t, (i, t, y)
        assert t == pytest.approx(i * step, rel=1e-9, abs=1e-12), (i, t)


def partial_files(directory: pathlib.Path) -> list[pathlib.Path]:
    return list(directory.glob(".*.partial-*"))


# ------------------------------------------------------------------ crashes inside the FMU

@pytest.mark.parametrize("behaviour,what", [
    ("segfault", ["crashed", "signal 11 SIGSEGV"]),
    ("abort", ["crashed", "signal 6 SIGABRT"]),
    ("exit", ["called exit(3)"]),
])
def test_a_crash_in_the_fmu_keeps_the_rows(cosim, tmp_path, hostile, behaviour, what):
    out = tmp_path / "out.csv"
    out.write_text("an earlier result\n")
    # 1000 steps before the crash: they are all kept, whole
    # (a crash leaves the unpacked FMU in $TMPDIR: a private one here)
    (tmp_path / "tmp").mkdir()
    proc = run_cosim(["simulate", hostile, "--stop-time", "20", "--step-size", "0.01", "--output-file", out,
                      *hostile_args(behaviour, 10.0)], cwd=tmp_path, env_extra={"TMPDIR": str(tmp_path / "tmp")})
    line = assert_clean_error(proc, "Hostile", *what, "fmi2DoStep", "t = 10")
    assert proc.returncode == 1, describe(proc)
    assert f"results up to it are in {out}" in line, line
    rows = whole_rows(out, 2)
    assert len(rows) == 1001 and rows[-1][0] == 10.0, (len(rows), rows[-1])
    assert_rows_are_the_model(rows, 0.01)
    assert partial_files(tmp_path) == [], "the partial file is renamed to the target"


def test_an_existing_result_survives_until_the_run_writes_its_own(cosim, tmp_path, hostile):
    out = tmp_path / "out.csv"
    out.write_text("an earlier result\n")
    # refused before the run: the earlier result stays, and nothing is left beside it
    proc = run_cosim(["simulate", hostile, "--stop-time", "1", "--start-value", "nope=1", "--output-file", out],
                     cwd=tmp_path)
    assert_clean_error(proc, "nope")
    assert out.read_text() == "an earlier result\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.csv"], "no temporary file left beside it"
    # while a run is going, the earlier result is untouched (the rows go to a partial file)
    (tmp_path / "tmp").mkdir()
    proc = subprocess.Popen([str(cosim_path()), "simulate", str(hostile), "--stop-time", "10", "--step-size", "0.01",
                             "--output-file", str(out), "--quiet", *hostile_args("hang", 5.0)],
                            cwd=tmp_path, env={**cosim_env(), "TMPDIR": str(tmp_path / "tmp")}, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 60
        while not partial_files(tmp_path) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert partial_files(tmp_path), "a partial file beside the target"
        assert out.read_text() == "an earlier result\n"
    finally:
        proc.kill()
        proc.communicate(timeout=60)


# ------------------------------------------------------------------ signals

def start_long_run(tmp_path, hostile, out, *extra, stop="1e6", step="0.01"):
    """A run (by default of 1e8 steps: far longer than a test waits), its temporary files in
    tmp_path/tmp."""
    (tmp_path / "tmp").mkdir(exist_ok=True)
    env = {**cosim_env(), "TMPDIR": str(tmp_path / "tmp")}
    cmd = [str(cosim_path()), "simulate", str(hostile), "--stop-time", stop, "--step-size", step,
           "--output-file", str(out), "--quiet", *map(str, extra)]
    return subprocess.Popen(cmd, cwd=tmp_path, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def wait_for_partial(directory: pathlib.Path, size: int, timeout=120.0) -> pathlib.Path:
    """Wait until the run's partial file holds at least `size` bytes."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        parts = partial_files(directory)
        if parts and parts[0].stat().st_size >= size:
            return parts[0]
        time.sleep(0.05)
    pytest.fail(f"no partial file of {size} bytes in {directory} after {timeout} s: {list(directory.iterdir())}")


@pytest.mark.parametrize("sig,code", [(signal.SIGINT, 130), (signal.SIGTERM, 143), (signal.SIGHUP, 129)])
def test_a_signal_finishes_the_step_and_cleans_up(cosim, tmp_path, hostile, sig, code):
    out = tmp_path / "out.csv"
    proc = start_long_run(tmp_path, hostile, out)
    try:
        wait_for_partial(tmp_path, 3 << 20)  # past a few 1 MiB buffers
        proc.send_signal(sig)
        stdout, stderr = proc.communicate(timeout=120)
    finally:
        proc.kill()
    assert proc.returncode == code, f"exit {proc.returncode}\n{stderr}"
    lines = [x for x in stderr.splitlines() if x.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: interrupted by"), stderr
    assert signal.Signals(sig).name in lines[0] and f"results up to it are in {out}" in lines[0], lines[0]
    rows = whole_rows(out, 2)
    assert len(rows) > 100_000
    assert_rows_are_the_model(rows, 0.01)
    assert list((tmp_path / "tmp").iterdir()) == [], "temporary directories left behind"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.csv", "tmp"]


def test_a_second_ctrl_c_exits_at_once_on_a_whole_row(cosim, tmp_path, hostile):
    out = tmp_path / "out.csv"
    # the FMU hangs in fmi2DoStep at t = 2: the first SIGINT cannot finish the step
    proc = start_long_run(tmp_path, hostile, out, *hostile_args("hang", 2.0), stop="10", step="0.001")
    try:
        wait_for_partial(tmp_path, 1)  # the header and the first row are written at once
        time.sleep(1.0)  # the 2000 steps to the hang take microseconds
        proc.send_signal(signal.SIGINT)
        time.sleep(0.5)
        assert proc.poll() is None, "the first Ctrl-C waits for the step"
        proc.send_signal(signal.SIGINT)
        stdout, stderr = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == 130, stderr
    lines = [x for x in stderr.splitlines() if x.strip()]
    assert len(lines) == 1 and "SIGINT again" in lines[0] and str(out) in lines[0], stderr
    rows = whole_rows(out, 2)
    assert len(rows) == 2001 and rows[-1][0] == pytest.approx(2.0)
    assert_rows_are_the_model(rows, 0.001)


# ------------------------------------------------------------------ unbounded work and memory

def test_a_run_of_too_many_steps_is_refused_up_front(cosim, tmp_path, hostile):
    o = tmp_path / "o.csv"
    proc = run_cosim(["simulate", hostile, "--stop-time", "1e12", "--step-size", "1e-9", "--output-file", o],
                     cwd=tmp_path)
    assert_clean_error(proc, "1e21 steps", "limit of 100000000", "--max-steps")
    assert not o.exists()
    proc = run_cosim(["simulate", hostile, "--stop-time", "1", "--step-size", "1e-300", "--output-file", o],
                     cwd=tmp_path)
    assert_clean_error(proc, "1e300 steps", "--max-steps")
    # raised, it runs
    proc = run_cosim(["simulate", hostile, "--stop-time", "1", "--step-size", "1e-3", "--max-steps", "1000",
                      "--output-file", o], cwd=tmp_path)
    assert proc.returncode == 0, describe(proc)
    assert len(whole_rows(o, 2)) == 1001
    proc = run_cosim(["simulate", hostile, "--stop-time", "1", "--step-size", "1e-4", "--max-steps", "1000",
                      "--output-file", o], cwd=tmp_path)
    assert_clean_error(proc, "10000 steps", "limit of 1000;", "--max-steps")


def test_a_step_lost_in_rounding_is_refused_up_front(cosim, tmp_path, hostile):
    proc = run_cosim(["simulate", hostile, "--start-time", "1e16", "--stop-time", "1.00000000001e16",
                      "--step-size", "1", "--output-file", tmp_path / "o.csv"], cwd=tmp_path)
    assert_clean_error(proc, "step size 1.0 is lost in rounding", "t = 1e16")
    assert not (tmp_path / "o.csv").exists()


def test_a_log_flood_is_capped(cosim, tmp_path, hostile):
    # 500 error messages of 100 KB each: 50 MB
    proc = run_cosim(["simulate", hostile, "--stop-time", "0.1", "--step-size", "0.01",
                      "--output-file", tmp_path / "o.csv", *hostile_args("flood", 0.05, flood=500)], cwd=tmp_path)
    line = assert_clean_error(proc, "fmi2DoStep returned fmi2Error", "bytes cut",
                              pattern=r"\[49\d more messages of \d+ bytes dropped\]")
    assert len(line) < 20_000, len(line)


def test_plot_of_an_overflowing_range_is_refused(cosim, tmp_path):
    csv_path = tmp_path / "big.csv"
    csv_path.write_text("time,x\n0,-1e308\n1,1e308\n2,0\n")
    proc = run_cosim(["plot", csv_path, "-o", tmp_path / "big.png"], cwd=tmp_path, timeout=60)
    assert_no_panic(proc)
    assert_clean_error(proc, "values of x span -1e308 to 1e308")
