"""A crash inside an FMI 3.0 FMU is reported as one inside an FMI 2.0 one (tests/test_cosim_crashes.py):
one `error:` line naming the instance, the FMI 3.0 function it crashed in, the signal (or the exit
status) and the time, exit code 1, and every row completed before it on disk, whole.

The FMU is real C (tests/hostile_fmus/hostile3.c, built by tests/hostile_fmus.py): y = t + u and,
once the FMU's time reaches `trigger`, the call `where` names segfaults, aborts or calls exit(3).
The rows before a crash are far fewer than the CSV writer's buffer (1 MiB) and written in far less
than its one second: they reach the file only if the crash handler writes the buffered rows, which
it does only when it sees an FMI call in progress.
"""

from __future__ import annotations

import csv
import pathlib
import re

import pytest

from cosim_helpers import assert_clean_error, describe, run_cosim
from hostile_fmus import BEHAVIOUR, WHERE3, build_hostile3_fmu

STEP = 0.01


@pytest.fixture(scope="module")
def hostile3(tmp_path_factory) -> dict[str, pathlib.Path]:
    d = tmp_path_factory.mktemp("hostile3")
    return {"cs": build_hostile3_fmu(d), "me": build_hostile3_fmu(d, model_exchange=True)}


def crash_run(fmu, tmp_path, behaviour: str, where: str, trigger: float):
    """`cosim simulate` of `fmu` misbehaving from `trigger` on, over an earlier result; its
    temporary files in a private TMPDIR (a crash leaves the unpacked FMU there)."""
    out = tmp_path / "out.csv"
    out.write_text("an earlier result\n")
    (tmp_path / "tmp").mkdir()
    args = ["--start-value", f"behaviour={BEHAVIOUR[behaviour]}", "--start-value", f"where={WHERE3[where]}",
            "--start-value", f"trigger={trigger}"]
    proc = run_cosim(["simulate", fmu, "--stop-time", "20", "--step-size", STEP, "--output-file", out, *args],
                     cwd=tmp_path, env_extra={"TMPDIR": str(tmp_path / "tmp")})
    return proc, out


def whole_rows(path: pathlib.Path) -> list[tuple[float, float]]:
    """The CSV's data rows; fails unless the file ends on a whole row and every cell parses."""
    text = path.read_text()
    assert text.endswith("\n"), f"{path} ends mid-row: {text[-40:]!r}"
    rows = list(csv.reader(text.splitlines()))
    assert rows[0] == ["time", "y"], rows[0]
    assert all(len(r) == 2 for r in rows[1:]), [r for r in rows[1:] if len(r) != 2]
    return [(float(t), float(y)) for t, y in rows[1:]]


def assert_the_grid_up_to(rows, last: float):
    """Rows at 0, STEP, 2 STEP, ... up to `last`, without a gap, each y = t (u = 0)."""
    assert len(rows) == round(last / STEP) + 1 and rows[-1][0] == pytest.approx(last), (len(rows), rows[-1])
    for i, (t, y) in enumerate(rows):
        assert t == pytest.approx(i * STEP, rel=1e-9, abs=1e-12), (i, t)
        assert y == pytest.approx(t, rel=1e-9, abs=1e-12), (i, t, y)


def reported_time(line: str) -> float:
    m = re.search(r" at t = ([0-9.e+-]+);", line)
    assert m, line
    return float(m.group(1))


@pytest.mark.parametrize("behaviour,what", [
    ("segfault", ["crashed in fmi3DoStep (signal 11 SIGSEGV)"]),
    ("abort", ["crashed in fmi3DoStep (signal 6 SIGABRT)"]),
    ("exit", ["called exit(3) in fmi3DoStep"]),
])
def test_a_crash_in_fmi3_do_step_names_it_and_keeps_the_rows(cosim, tmp_path, hostile3, behaviour, what):
    proc, out = crash_run(hostile3["cs"], tmp_path, behaviour, "fmi3DoStep", 10.0)
    line = assert_clean_error(proc, *what)
    assert proc.returncode == 1, describe(proc)
    assert line.startswith("error: Hostile3: the FMU "), line
    # the step from t = 10 crashed: its start is the time reported
    assert reported_time(line) == 10.0, line
    assert line.endswith(f"; results up to it are in {out}"), line
    assert_the_grid_up_to(whole_rows(out), 10.0)
    assert list(tmp_path.glob(".*.partial-*")) == [], "the partial file is renamed to the target"


@pytest.mark.parametrize("behaviour,what", [
    ("segfault", "crashed in fmi3GetFloat64 (signal 11 SIGSEGV)"),
    ("exit", "called exit(3) in fmi3GetFloat64"),
])
def test_a_crash_in_fmi3_get_float64_names_it(cosim, tmp_path, hostile3, behaviour, what):
    proc, out = crash_run(hostile3["cs"], tmp_path, behaviour, "fmi3GetFloat64", 10.0)
    line = assert_clean_error(proc, "error: Hostile3: the FMU " + what)
    assert proc.returncode == 1, describe(proc)
    # the step from 9.99 to 10 completed; reading its outputs for the row at t = 10 crashed. A
    # getter reports the time of the instance's last fmi3DoStep, as fmi2GetReal does.
    assert reported_time(line) == 9.99, line
    assert line.endswith(f"; results up to it are in {out}"), line
    assert_the_grid_up_to(whole_rows(out), 9.99)


def test_a_crash_in_an_fmi3_model_exchange_call_names_it_and_the_fmus_time(cosim, tmp_path, hostile3):
    proc, out = crash_run(hostile3["me"], tmp_path, "segfault", "fmi3GetContinuousStateDerivatives", 10.0)
    line = assert_clean_error(proc, "error: Hostile3ME: the FMU crashed in fmi3GetContinuousStateDerivatives "
                                    "(signal 11 SIGSEGV)")
    assert proc.returncode == 1, describe(proc)
    # the time is the FMU's own (its last fmi3SetTime): at or past the trigger, where the FMU
    # crashed, and past every row written
    t = reported_time(line)
    assert 10.0 <= t < 20.0, line
    assert line.endswith(f"; results up to it are in {out}"), line
    rows = whole_rows(out)
    assert rows[-1][0] < 10.0 and rows[-1][0] <= t, (rows[-1], t)
    assert rows[-1][0] > 5.0, "the rows before the crash are kept"
    assert_the_grid_up_to(rows, round(rows[-1][0] / STEP) * STEP)
