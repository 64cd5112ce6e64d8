"""A crash inside an FMI 3.0 FMU is reported as one inside an FMI 2.0 one (tests/test_cosim_crashes.py):
one `error:` line naming the instance, the FMI 3.0 function it crashed in, the signal (or the exit
status) and the time, exit code 1, and every row completed before it on disk, whole.

The FMU is real C (tests/hostile_fmus/hostile3.c, built by tests/hostile_fmus.py): y = t + u and,
once the FMU's time reaches `trigger`, the call `where` names segfaults, aborts, calls exit(3) or hangs.
The rows before a crash are far fewer than the CSV writer's buffer (1 MiB) and written in far less
than its one second: they reach the file only if the crash handler writes the buffered rows, which
it does only when it sees an FMI call in progress.

Isolated (`--isolate`, tests/test_cosim_isolate.py for FMI 2.0), the FMU runs in a server process of
its own: its end is reported by the parent, naming the call in FMI 3.0's terms too (fmi3DoStep, not
fmi2DoStep), the signal or the exit code, and the time; a batched step (set, step and get in one
round trip, the server cannot say which of them it was in) is named by its fmi3DoStep, and a call
that hangs is killed after `--call-timeout`, named the same way.
"""

from __future__ import annotations

import csv
import pathlib
import re

import pytest

from cosim_helpers import Comp, Conn, assert_clean_error, describe, run_cosim, ssd_xml, write_zip
from hostile_fmus import BEHAVIOUR, WHERE3, build_hostile3_fmu

STEP = 0.01


@pytest.fixture(scope="module")
def hostile3(tmp_path_factory) -> dict[str, pathlib.Path]:
    d = tmp_path_factory.mktemp("hostile3")
    return {"cs": build_hostile3_fmu(d), "me": build_hostile3_fmu(d, model_exchange=True)}


def crash_run(fmu, tmp_path, behaviour: str, where: str, trigger: float, *extra):
    """`cosim simulate` of `fmu` misbehaving from `trigger` on, over an earlier result; its
    temporary files in a private TMPDIR (a crash leaves the unpacked FMU there)."""
    out = tmp_path / "out.csv"
    out.write_text("an earlier result\n")
    (tmp_path / "tmp").mkdir()
    args = ["--start-value", f"behaviour={BEHAVIOUR[behaviour]}", "--start-value", f"where={WHERE3[where]}",
            "--start-value", f"trigger={trigger}", *extra]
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


# ------------------------------------------------------------------ isolated

def assert_an_isolated_end(line: str, out: pathlib.Path, what: str):
    """The parent's one line: the instance, `what` (the call, the signal or exit code), the time
    and the rows kept; returns the time."""
    prefix = "error: Hostile3: " + what + " at t = "
    assert line.startswith(prefix), line
    assert line.endswith(f"; results up to the failure are in {out}"), line
    assert "fmi2" not in line, line
    return float(line[len(prefix):].split(";")[0])


@pytest.mark.parametrize("behaviour,what", [
    ("segfault", "the FMU crashed in fmi3DoStep (signal 11 SIGSEGV)"),
    ("abort", "the FMU crashed in fmi3DoStep (signal 6 SIGABRT)"),
    ("exit", "the FMU process exited with code 3 in fmi3DoStep"),
])
def test_an_isolated_crash_in_fmi3_do_step_names_it_and_keeps_the_rows(cosim, tmp_path, hostile3, behaviour, what):
    proc, out = crash_run(hostile3["cs"], tmp_path, behaviour, "fmi3DoStep", 10.0, "--isolate")
    line = assert_clean_error(proc)
    assert proc.returncode == 1, describe(proc)
    t = assert_an_isolated_end(line, out, what)
    # the step from the trigger on crashes; the server's Rust runtime returns from the first
    # raised SIGSEGV once (its handler resets the signal), the next step's one ends it. The
    # time is that step's start, and every row up to it is kept.
    assert t == 10.0 or (behaviour == "segfault" and t == pytest.approx(10.0 + STEP)), line
    assert_the_grid_up_to(whole_rows(out), t)
    assert list(tmp_path.glob(".*.partial-*")) == [], "the partial file is renamed to the target"
    assert list((tmp_path / "tmp").iterdir()) == [], "the server's unpacked FMU is removed"


@pytest.mark.parametrize("behaviour,what", [
    ("segfault", "the FMU crashed in fmi3GetFloat64 (signal 11 SIGSEGV)"),
    ("exit", "the FMU process exited with code 3 in fmi3GetFloat64"),
])
def test_an_isolated_crash_in_fmi3_get_float64_names_it(cosim, tmp_path, hostile3, behaviour, what):
    # one FMU without inputs: its outputs are read by a call of their own, not batched
    proc, out = crash_run(hostile3["cs"], tmp_path, behaviour, "fmi3GetFloat64", 10.0, "--isolate")
    line = assert_clean_error(proc)
    assert proc.returncode == 1, describe(proc)
    t = assert_an_isolated_end(line, out, what)
    # reading the outputs of the step from 9.99 (to 10) crashed; a getter reports its last
    # step's start, as in process (a raised SIGSEGV: one step later, see above)
    assert t == 9.99 or (behaviour == "segfault" and t == pytest.approx(9.99 + STEP)), line
    assert_the_grid_up_to(whole_rows(out), t)


@pytest.mark.parametrize("where,started", [("fmi3DoStep", 10.0), ("fmi3GetFloat64", 9.99)])
def test_an_isolated_fmi3_hang_ends_after_the_call_timeout_naming_the_call(cosim, tmp_path, hostile3, where, started):
    # the call that never returns is killed with its server after --call-timeout, and named
    # in FMI 3.0's terms; the time is the step's start (a getter: the step it reads after)
    proc, out = crash_run(hostile3["cs"], tmp_path, "hang", where, 10.0, "--isolate", "--call-timeout", "2")
    line = assert_clean_error(proc)
    assert proc.returncode == 1, describe(proc)
    t = assert_an_isolated_end(line, out, f"{where} did not return within 2 s (call timeout)")
    assert "; the FMU process was killed;" in line, line
    assert t == pytest.approx(started, abs=1e-12), line
    assert_the_grid_up_to(whole_rows(out), t)
    assert list((tmp_path / "tmp").iterdir()) == [], "the killed server's unpacked FMU is removed"


def test_an_isolated_crash_in_a_batched_step_is_named_by_its_fmi3_do_step(cosim, tmp_path, hostile3):
    # src.y -> dst.u: only Reals cross, so each instance's set, step and get go in one round
    # trip, and src crashing in its fmi3GetFloat64 inside it is reported as in fmi3DoStep
    fmu = hostile3["cs"]
    comps = [Comp("src", fmu, [("y", "output", "Real")],
                  params={"trigger": 10.0, "behaviour": BEHAVIOUR["exit"], "where": WHERE3["fmi3GetFloat64"]}),
             Comp("dst", fmu, [("u", "input", "Real"), ("y", "output", "Real")])]
    ssp = tmp_path / "two.ssp"
    write_zip(ssp, {"SystemStructure.ssd": ssd_xml("two", comps, [Conn("src", "y", "dst", "u")]),
                    f"resources/{fmu.name}": fmu})
    out = tmp_path / "two.csv"
    proc = run_cosim(["run", ssp, "--isolate", "--stop-time", "20", "--step-size", STEP, "--output", out])
    line = assert_clean_error(proc)
    assert proc.returncode == 1, describe(proc)
    prefix = "error: src: the FMU process exited with code 3 in fmi3DoStep at t = "
    assert line.startswith(prefix) and line.endswith(f"; results up to the failure are in {out}"), line
    # the step from 9.99 reached t = 10 (where the getter exits): its start is the time
    t = float(line[len(prefix):].split(";")[0])
    assert t == 9.99, line
    text = out.read_text()
    assert text.endswith("\n"), text[-40:]
    rows = list(csv.reader(text.splitlines()))
    assert rows[0] == ["time", "src.y", "dst.y"], rows[0]
    times = [float(r[0]) for r in rows[1:]]
    assert len(times) == round(t / STEP) + 1 and times[-1] == pytest.approx(t), (len(times), times[-1:])
    for tr, src_y, dst_y in ((float(a), float(b), float(c)) for a, b, c in rows[1:]):
        # src.y = t; dst steps after src (Gauss-Seidel) with u = src.y at t + h: dst.y = 2 t
        assert src_y == pytest.approx(tr, rel=1e-9, abs=1e-12), (tr, src_y)
        if tr > 0:
            assert dst_y == pytest.approx(2 * tr, rel=1e-9, abs=1e-12), (tr, dst_y)


def test_an_isolated_fmi3_model_exchange_crash_names_the_step(cosim, tmp_path, hostile3):
    # the integrator's calls run in the server, which cannot say which of them it was in
    proc, out = crash_run(hostile3["me"], tmp_path, "abort", "fmi3GetContinuousStateDerivatives", 10.0,
                          "--isolate")
    line = assert_clean_error(proc)
    assert proc.returncode == 1, describe(proc)
    prefix = ("error: Hostile3ME: the FMU crashed in a Model Exchange step (fmi3SetTime .. "
              "fmi3CompletedIntegratorStep) (signal 6 SIGABRT) at t = ")
    assert line.startswith(prefix), line
    t = float(line[len(prefix):].split(";")[0])
    rows = whole_rows(out)
    assert 5.0 < t < 10.0 and rows[-1][0] == pytest.approx(t), (t, rows[-1])
    assert_the_grid_up_to(rows, t)
