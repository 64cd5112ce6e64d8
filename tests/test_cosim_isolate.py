"""Isolation (issue "Reliability", item 5): `--isolate` and the component annotation
`org.vdcosim.isolate` run an FMU in a process of its own. A crash of it (signal, exit) or a
hang (with --call-timeout) ends the run with one line naming the call and the time, the rows
so far kept; an isolated run gives the same results, byte for byte, as an in-process one.

The crashing FMU is the hostile C FMU (tests/hostile_fmus.py): y = t + u until `trigger`,
then `behaviour` (1 segfault, 2 abort, 3 exit(3), 4 hang, 6 fmi2Error).
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from cosim_helpers import (ROOT, Comp, Conn, Result, assert_clean_error, assert_close, check_ok, lab_system, run_cosim,
                           ssd_xml, write_zip)
from hostile_fmus import BEHAVIOUR, build_hostile_fmu

H = 0.01
TRIGGER = 0.3


@pytest.fixture(scope="module")
def hostile(tmp_path_factory):
    return build_hostile_fmu(tmp_path_factory.mktemp("hostile"))


def simulate_hostile(hostile, tmp_path, behaviour, *extra, trigger=TRIGGER):
    out = tmp_path / f"{behaviour}.csv"
    proc = run_cosim(["simulate", hostile, "--isolate", "--stop-time", "1", "--step-size", H, "-q",
                      "--start-value", f"trigger={trigger}", "--start-value", f"behaviour={BEHAVIOUR[behaviour]}",
                      "--output-file", out, *extra])
    return proc, out


def assert_rows_before(out, t_crash):
    """The rows written before the failure are there and right: y = t (u = 0), up to t_crash."""
    res = Result(out)
    assert len(res) >= 2, f"no rows kept in {out}"
    assert_close(res["y"], res.time, 0.0, "y == t", res.time)
    assert res.time[-1] == pytest.approx(t_crash, abs=1e-12)
    steps = np.round(res.time / H)
    assert steps.tolist() == list(range(len(res))), "rows every step from t = 0"


@pytest.mark.parametrize("behaviour,what", [
    ("segfault", r"the FMU crashed in fmi2DoStep \(signal 11 SIGSEGV\)"),
    ("abort", r"the FMU crashed in fmi2DoStep \(signal 6 SIGABRT\)"),
    ("exit", r"the FMU process exited with code 3 in fmi2DoStep"),
])
def test_a_crash_is_one_line_naming_the_call_and_the_rows_are_kept(cosim, hostile, tmp_path, behaviour, what):
    proc, out = simulate_hostile(hostile, tmp_path, behaviour)
    assert proc.returncode == 1
    line = assert_clean_error(proc, pattern=rf"^error: Hostile: {what} at t = ")
    t_crash = float(re.search(r"at t = ([0-9.e+-]+)", line).group(1))
    # the step starting at the trigger is the one that crashes (a raised SIGSEGV may be
    # caught once by the Rust runtime's handler, which resets it; the next step's one kills)
    assert TRIGGER - 1e-9 <= t_crash <= TRIGGER + 2 * H
    assert_rows_before(out, t_crash)


def test_a_hang_ends_after_the_call_timeout_naming_the_call(cosim, hostile, tmp_path):
    proc, out = simulate_hostile(hostile, tmp_path, "hang", "--call-timeout", "2")
    assert proc.returncode == 1
    assert_clean_error(proc, pattern=r"^error: Hostile: fmi2DoStep did not return within 2 s .*at t = 0\.3")
    assert_rows_before(out, TRIGGER)


def test_fmi2error_is_reported_as_in_process(cosim, hostile, tmp_path):
    isolated, out_i = simulate_hostile(hostile, tmp_path, "error")
    args = [a for a in isolated.args[1:] if a != "--isolate"]
    out_p = tmp_path / "inprocess.csv"
    args[args.index(str(out_i))] = str(out_p)
    in_process = run_cosim(args)
    assert isolated.returncode == in_process.returncode == 1
    assert isolated.stderr.replace(str(out_i), "OUT") == in_process.stderr.replace(str(out_p), "OUT")
    assert "asked to fail" in isolated.stderr
    assert out_i.read_bytes() == out_p.read_bytes()


def test_a_call_timeout_must_be_positive(cosim, hostile, tmp_path):
    proc, _ = simulate_hostile(hostile, tmp_path, "none", "--call-timeout", "0")
    assert_clean_error(proc, "--call-timeout")


# ------------------------------------------------------------------ same results

# every lab system (their .ssd sources; the .ssp are built from them)
LAB = sorted(p.stem for p in (ROOT / "systems").glob("*.ssd"))


@pytest.mark.parametrize("name", LAB)
def test_a_lab_system_isolated_gives_the_same_csv_byte_for_byte(cosim, tmp_path, name):
    """The same CSV, byte for byte, and the same messages (the FMUs' logs forwarded)."""
    ssp = lab_system(name)
    ours = tmp_path / "in_process.csv"
    theirs = tmp_path / "isolated.csv"
    p = check_ok(run_cosim(["run", ssp, "-q", "--output", ours]))
    i = check_ok(run_cosim(["run", ssp, "-q", "--isolate", "--output", theirs]))
    a, b = ours.read_bytes(), theirs.read_bytes()
    assert len(a) > 100
    assert a == b, f"{name}: the isolated CSV differs from the in-process one"
    assert i.stderr == p.stderr


def test_pythonfmu_fmus_isolated_behave_as_in_process(cosim, tp_fmus, tmp_path):
    """pythonfmu FMUs (needing libpython, preloaded: the server process inherits LD_PRELOAD):
    a source, a feedthrough, an FMU that ends the run (fmi2Discard + terminated) and one that
    fails (its exception's message)."""
    ramp = Comp("ramp", tp_fmus["Ramp"], [("ramp", "output", "Real")])
    gain = Comp("gain", tp_fmus["Gain"], [("u", "input", "Real"), ("y", "output", "Real")], params={"k": 3.0})
    stopper = Comp("stopper", tp_fmus["Stopper"], [("y", "output", "Real")])
    failer = Comp("failer", tp_fmus["Failing"], [("u", "input", "Real"), ("y", "output", "Real")])
    cases = {
        "chain": ([ramp, gain], [Conn("ramp", "ramp", "gain", "u")]),
        "stops": ([ramp, gain, stopper], [Conn("ramp", "ramp", "gain", "u")]),
        "fails": ([ramp, failer], [Conn("ramp", "ramp", "failer", "u")]),
    }
    for case, (comps, conns) in cases.items():
        members = {"SystemStructure.ssd": ssd_xml(case, comps, conns)}
        for c in comps:
            members[f"resources/{c.fmu.name}"] = c.fmu
        ssp = write_zip(tmp_path / f"{case}.ssp", members)
        runs = {}
        for mode in ("in_process", "isolated"):
            out = tmp_path / f"{case}_{mode}.csv"
            extra = ["--isolate"] if mode == "isolated" else []
            proc = run_cosim(["run", ssp, "-q", "--stop-time", "1", "--step-size", 1 / 64, "--output", out, *extra])
            runs[mode] = (proc.returncode, proc.stderr.replace(str(out), "OUT"), out.read_bytes(),
                          proc.stdout.split(";")[0].replace(str(out), "OUT"))
        assert runs["in_process"] == runs["isolated"], case
        if case == "fails":
            assert runs["isolated"][0] == 1 and "failer: fmi2DoStep returned fmi2Fatal" in runs["isolated"][1]
        else:
            assert runs["isolated"][0] == 0
            if case == "stops":
                assert "ended early by stopper" in runs["isolated"][3]


# ------------------------------------------------------------------ the annotation

ANNOTATION = ('        <ssd:Annotations>\n'
              '          <ssc:Annotation type="org.vdcosim.isolate"/>\n'
              '        </ssd:Annotations>\n')


def annotated_ssd(name, comps, conns, isolated):
    """ssd_xml with the isolation annotation on the components named in `isolated`."""
    text = ssd_xml(name, comps, conns)
    out, current = [], None
    for line in text.splitlines(keepends=True):
        m = re.search(r'<ssd:Component name="([^"]+)"', line)
        if m:
            current = m.group(1)
        if "</ssd:Component>" in line and current in isolated:
            out.append(ANNOTATION)
        out.append(line)
    return "".join(out)


def two_hostiles(tmp_path, hostile, iso_trigger, inproc_trigger, behaviour="segfault"):
    """`iso` (annotated) and `inproc` (not), both Hostile, segfaulting at their triggers."""
    b = BEHAVIOUR[behaviour]
    comps = [Comp("iso", hostile, [("y", "output", "Real")], params={"trigger": iso_trigger, "behaviour": b}),
             Comp("inproc", hostile, [("u", "input", "Real"), ("y", "output", "Real")],
                  params={"trigger": inproc_trigger, "behaviour": b})]
    conns = [Conn("iso", "y", "inproc", "u")]
    ssp = tmp_path / f"two_{iso_trigger}_{inproc_trigger}.ssp"
    write_zip(ssp, {"SystemStructure.ssd": annotated_ssd("two", comps, conns, {"iso"}),
                    f"resources/{hostile.name}": hostile})
    return ssp


def test_the_annotation_isolates_that_component_only(cosim, hostile, tmp_path):
    # the annotated component crashes: a clean error naming it, rows kept (iso.y = t, inproc.y = 2t)
    ssp = two_hostiles(tmp_path, hostile, 0.3, 10.0)
    out = tmp_path / "a.csv"
    proc = run_cosim(["run", ssp, "-q", "--stop-time", "1", "--step-size", H, "--output", out])
    assert proc.returncode == 1
    line = assert_clean_error(proc, pattern=r"^error: iso: the FMU crashed in fmi2DoStep \(signal 11 SIGSEGV\)")
    res = Result(out)
    t_crash = float(re.search(r"at t = ([0-9.e+-]+)", line).group(1))
    assert res.time[-1] == pytest.approx(t_crash, abs=1e-12)
    assert_close(res["iso.y"], res.time, 0.0, "iso.y == t", res.time)
    # Gauss-Seidel: inproc steps after iso and gets its value at t + h: inproc.y = 2t
    assert_close(res["inproc.y"][1:], 2 * res.time[1:], 1e-15, "inproc.y", res.time[1:])

    # the other one runs in cosim's own process: its crash is caught by cosim's own crash
    # handler ("results up to it"), not reported by an isolated server ("up to the failure");
    # an in-process crash leaves the unpacked FMU behind, so in a private TMPDIR
    ssp = two_hostiles(tmp_path, hostile, 10.0, 0.3)
    (tmp_path / "tmp").mkdir()
    proc = run_cosim(["run", ssp, "-q", "--stop-time", "1", "--step-size", H, "--output", tmp_path / "b.csv"],
                     env_extra={"TMPDIR": str(tmp_path / "tmp")})
    assert proc.returncode == 1
    assert_clean_error(proc, pattern=r"^error: inproc: the FMU crashed in fmi2DoStep \(signal 11 SIGSEGV\) "
                                     r"at t = [0-9.]+; results up to it are in ")

    # ... unless --isolate isolates every component
    proc = run_cosim(["run", ssp, "-q", "--isolate", "--stop-time", "1", "--step-size", H,
                      "--output", tmp_path / "c.csv"])
    assert proc.returncode == 1
    assert_clean_error(proc, pattern=r"^error: inproc: the FMU crashed in fmi2DoStep \(signal 11 SIGSEGV\) "
                                     r"at t = [0-9.]+; results up to the failure are in ")


def test_an_annotated_system_without_crash_gives_the_in_process_results(cosim, hostile, tmp_path):
    ssp = two_hostiles(tmp_path, hostile, 10.0, 10.0)
    runs = []
    for k, extra in enumerate(([], ["--isolate"])):
        out = tmp_path / f"r{k}.csv"
        check_ok(run_cosim(["run", ssp, "-q", "--stop-time", "1", "--step-size", H, "--output", out, *extra]))
        runs.append(out.read_bytes())
    assert runs[0] == runs[1]
