"""Bad input to cosim: a one-line message on stderr starting with `error:`, a non-zero exit
code, never a Rust panic or backtrace. One test per kind of mistake."""

from __future__ import annotations

import re

import pytest

from conftest import MSD, QC, fmu_path
from cosim_helpers import (
    Comp, Conn, assert_clean_error, assert_no_panic, describe, make_ssp, repack_fmu, run_cosim, ssd_xml,
    write_zip,
)

RUN = ["--stop-time", "0.01", "--step-size", "0.001"]


def q_comp(name="q", extra_connectors=()):
    return Comp(name, fmu_path(QC), [("zr", "input", "Real"), ("zs", "output", "Real"), *extra_connectors])


def ramp_comp(tp_fmus, name="ramp"):
    return Comp(name, tp_fmus["Ramp"], [("ramp", "output", "Real")])


def run_err(tmp_path, system, *args, preload_python=True):
    return run_cosim(["run", system, *RUN, "--output", tmp_path / "out.csv", *args], cwd=tmp_path,
                     preload_python=preload_python)


def good_system(tmp_path, tp_fmus):
    return make_ssp(tmp_path / "good.ssp", [q_comp(), ramp_comp(tp_fmus)], [Conn("ramp", "ramp", "q", "zr")])


# ------------------------------------------------------------------ the system file

def test_missing_file(cosim, tmp_path):
    assert_clean_error(run_err(tmp_path, tmp_path / "nonexistent.ssp"), "nonexistent.ssp")


def test_missing_fmu_for_simulate(cosim, tmp_path):
    proc = run_cosim(["simulate", tmp_path / "Nope.fmu", "--stop-time", "0.1", "--step-size", "0.01"], cwd=tmp_path)
    assert_clean_error(proc, "Nope.fmu")


def test_text_file_named_ssp(cosim, tmp_path):
    bad = tmp_path / "x.ssp"
    bad.write_text("this is not a zip archive\n")
    assert_clean_error(run_err(tmp_path, bad), "x.ssp")


def test_zip_without_system_structure(cosim, tmp_path):
    bad = write_zip(tmp_path / "empty.ssp", {"resources/QuarterCar.fmu": fmu_path(QC), "README.txt": "hi"})
    assert_clean_error(run_err(tmp_path, bad), "SystemStructure.ssd")


def _malformed_ssd(tp_fmus):
    """A valid SSD with the first </ssd:Component> misspelt; returns (text, 1-based line)."""
    text = ssd_xml("broken", [q_comp(), ramp_comp(tp_fmus)], [Conn("ramp", "ramp", "q", "zr")])
    lines = text.split("\n")
    i = next(n for n, line in enumerate(lines) if "</ssd:Component>" in line)
    lines[i] = lines[i].replace("</ssd:Component>", "</ssd:Componet>")
    return "\n".join(lines), i + 1


@pytest.mark.parametrize("form", ["bare-ssd", "ssp"])
def test_malformed_ssd_xml_names_line_and_column(cosim, tp_fmus, tmp_path, form):
    text, line = _malformed_ssd(tp_fmus)
    if form == "bare-ssd":
        (tmp_path / "resources").mkdir()
        for c in (q_comp(), ramp_comp(tp_fmus)):
            (tmp_path / "resources" / c.fmu.name).write_bytes(c.fmu.read_bytes())
        system = tmp_path / "broken.ssd"
        system.write_text(text)
    else:
        system = write_zip(tmp_path / "broken.ssp", {"SystemStructure.ssd": text})
    msg = assert_clean_error(run_err(tmp_path, system), pattern=r"\d+:\d+")
    assert re.search(rf"\b{line}:\d+", msg), f"expected the position {line}:<column> in: {msg}"


def test_component_source_missing_from_archive(cosim, tp_fmus, tmp_path):
    comps = [q_comp(), Comp("ramp", tp_fmus["Ramp"], [("ramp", "output", "Real")], source="resources/Missing.fmu")]
    ssp = make_ssp(tmp_path / "nosrc.ssp", comps, [Conn("ramp", "ramp", "q", "zr")], validate=False)
    assert_clean_error(run_err(tmp_path, ssp), "Missing.fmu")


# ------------------------------------------------------------------ connections

def test_connection_to_unknown_component(cosim, tp_fmus, tmp_path):
    ssp = make_ssp(tmp_path / "s.ssp", [q_comp(), ramp_comp(tp_fmus)], [Conn("nosuch", "ramp", "q", "zr")])
    assert_clean_error(run_err(tmp_path, ssp), "nosuch")


def test_connection_to_unknown_connector(cosim, tp_fmus, tmp_path):
    """The connector is declared nowhere and the FMU has no such variable."""
    ssp = make_ssp(tmp_path / "s.ssp", [q_comp(), ramp_comp(tp_fmus)], [Conn("ramp", "ramp", "q", "nope")])
    assert_clean_error(run_err(tmp_path, ssp), "nope")


def test_connector_without_fmu_variable(cosim, tp_fmus, tmp_path):
    """The connector is declared in the SSD, but the FMU has no variable of that name."""
    comps = [q_comp(extra_connectors=[("nope", "input", "Real")]), ramp_comp(tp_fmus)]
    ssp = make_ssp(tmp_path / "s.ssp", comps, [Conn("ramp", "ramp", "q", "nope")])
    assert_clean_error(run_err(tmp_path, ssp), "nope")


def test_output_to_output_connection(cosim, tp_fmus, tmp_path):
    ssp = make_ssp(tmp_path / "s.ssp", [q_comp(), ramp_comp(tp_fmus)], [Conn("ramp", "ramp", "q", "zs")])
    assert_clean_error(run_err(tmp_path, ssp), "zs")


@pytest.mark.parametrize("target,typ", [("bump", "Integer"), ("enable", "Boolean")])
def test_type_mismatched_connection(cosim, tp_fmus, tmp_path, target, typ):
    comps = [Comp("counter", tp_fmus["Counter"], [(target, "input", typ)]), ramp_comp(tp_fmus)]
    ssp = make_ssp(tmp_path / "s.ssp", comps, [Conn("ramp", "ramp", "counter", target)])
    assert_clean_error(run_err(tmp_path, ssp), target)


def test_input_connected_twice(cosim, tp_fmus, tmp_path):
    comps = [q_comp(), ramp_comp(tp_fmus, "r1"), ramp_comp(tp_fmus, "r2")]
    ssp = make_ssp(tmp_path / "s.ssp", comps, [Conn("r1", "ramp", "q", "zr"), Conn("r2", "ramp", "q", "zr")])
    assert_clean_error(run_err(tmp_path, ssp), "zr")


def test_duplicate_component_names(cosim, tp_fmus, tmp_path):
    comps = [q_comp("dup"), Comp("dup", tp_fmus["Ramp"], [("ramp", "output", "Real")])]
    ssp = make_ssp(tmp_path / "s.ssp", comps, [], validate=False)
    assert_clean_error(run_err(tmp_path, ssp), "dup")


# ------------------------------------------------------------------ --set and options

def test_set_unknown_variable(cosim, tp_fmus, tmp_path):
    assert_clean_error(run_err(tmp_path, good_system(tmp_path, tp_fmus), "--set", "q.nope=1"), "nope")


def test_set_unknown_instance(cosim, tp_fmus, tmp_path):
    assert_clean_error(run_err(tmp_path, good_system(tmp_path, tp_fmus), "--set", "nosuch.ms=1"), "nosuch")


def test_set_unparsable_value(cosim, tp_fmus, tmp_path):
    assert_clean_error(run_err(tmp_path, good_system(tmp_path, tp_fmus), "--set", "q.ms=abc"), "abc")


def test_set_without_equals(cosim, tp_fmus, tmp_path):
    assert_clean_error(run_err(tmp_path, good_system(tmp_path, tp_fmus), "--set", "q.ms"), "q.ms")


@pytest.mark.parametrize("times", [["--stop-time", "0.1", "--step-size", "0"],
                                   ["--stop-time", "0.1", "--step-size=-0.001"],
                                   ["--start-time", "0.5", "--stop-time", "0.1", "--step-size", "0.001"],
                                   ["--stop-time", "0.1", "--step-size", "0.001", "--output-interval", "0"]],
                         ids=["step=0", "step<0", "stop<start", "interval=0"])
def test_invalid_times(cosim, tp_fmus, tmp_path, times):
    proc = run_cosim(["run", good_system(tmp_path, tp_fmus), *times, "--output", tmp_path / "o.csv"], cwd=tmp_path)
    assert_clean_error(proc)


def test_unknown_algorithm(cosim, tp_fmus, tmp_path):
    """A command-line usage error: argument parsers print usage hints, so only the first line
    is held to the `error:` rule here."""
    proc = run_err(tmp_path, good_system(tmp_path, tp_fmus), "--algorithm", "newton")
    assert_no_panic(proc)
    assert proc.returncode != 0, describe(proc)
    assert proc.stderr.lstrip().startswith("error:"), describe(proc)
    assert "newton" in proc.stderr


# ------------------------------------------------------------------ unusable FMUs

def _without_linux64(tmp_path):
    return repack_fmu(fmu_path(QC), tmp_path / "QuarterCar.fmu", drop_prefix="binaries/linux64/")


def _no_interface(tmp_path):
    # (an ME-only FMU runs: cosim integrates it; one offering neither interface cannot)
    def edit(xml: bytes) -> bytes:
        text = xml.decode()
        # QuarterCar declares both interfaces: drop both
        new, n = re.subn(r"<CoSimulation\b.*?/>", '', text, flags=re.S)
        text_me = re.sub(r"<ModelExchange\b[^>]*/>|<ModelExchange\b.*?</ModelExchange>", '', new, flags=re.S)
        assert text_me != new
        new = text_me
        assert n == 1
        return new.encode()
    return repack_fmu(fmu_path(QC), tmp_path / "QuarterCar.fmu", replace={"modelDescription.xml": edit})


def _garbage_binary(tmp_path):
    return repack_fmu(fmu_path(QC), tmp_path / "QuarterCar.fmu",
                      replace={"binaries/linux64/QuarterCar.so": b"not an ELF shared object\n"})


BROKEN = {"no-linux64-binary": (_without_linux64, "linux64"),
          "no-interface": (_no_interface, None),
          "unloadable-binary": (_garbage_binary, "QuarterCar")}


def _check_broken(proc, kind):
    must = BROKEN[kind][1]
    msg = assert_clean_error(proc, *([must] if must else []))
    if kind == "no-interface":
        assert re.search(r"neither co-?\s?simulation nor model exchange", msg, re.I), f"should say both are missing: {msg}"


@pytest.mark.parametrize("kind", list(BROKEN))
def test_unusable_fmu_in_system(cosim, tp_fmus, tmp_path, kind):
    sub = tmp_path / "fmu"
    sub.mkdir()
    fmu = BROKEN[kind][0](sub)
    ssp = make_ssp(tmp_path / "s.ssp", [Comp("q", fmu, [("zr", "input", "Real")]), ramp_comp(tp_fmus)],
                   [Conn("ramp", "ramp", "q", "zr")])
    _check_broken(run_err(tmp_path, ssp), kind)


@pytest.mark.parametrize("kind", list(BROKEN))
def test_unusable_fmu_simulate(cosim, tmp_path, kind):
    fmu = BROKEN[kind][0](tmp_path)
    proc = run_cosim(["simulate", fmu, "--stop-time", "0.1", "--step-size", "0.01",
                      "--output-file", tmp_path / "o.csv"], cwd=tmp_path)
    _check_broken(proc, kind)


def test_pythonfmu_without_libpython_is_a_clean_error(cosim, tp_fmus, tmp_path):
    """pythonfmu binaries need libpython's symbols in the process; without the preload the
    dlopen fails - that must be a one-line error, not a crash (or, if cosim provides libpython
    itself, a successful run)."""
    proc = run_cosim(["simulate", tp_fmus["Gain"], "--stop-time", "0.1", "--step-size", "0.01",
                      "--output-file", tmp_path / "o.csv"], cwd=tmp_path, preload_python=False)
    if proc.returncode == 0:
        assert (tmp_path / "o.csv").is_file()
        return
    assert_clean_error(proc, "Gain")


# ------------------------------------------------------------------ simulate inputs

def test_simulate_missing_input_file(cosim, tmp_path):
    proc = run_cosim(["simulate", fmu_path(MSD), "--stop-time", "0.1", "--step-size", "0.01",
                      "--input-file", tmp_path / "no_such_input.csv", "--output-file", tmp_path / "o.csv"],
                     cwd=tmp_path)
    assert_clean_error(proc, "no_such_input.csv")


def test_simulate_unparsable_input_file(cosim, tmp_path):
    bad = tmp_path / "bad_input.csv"
    bad.write_text("time,x_base\n0,0\n0.05,oops\n0.1,0.01\n")
    proc = run_cosim(["simulate", fmu_path(MSD), "--stop-time", "0.1", "--step-size", "0.01",
                      "--input-file", bad, "--output-file", tmp_path / "o.csv"], cwd=tmp_path)
    assert_clean_error(proc, "oops")


def test_simulate_unknown_start_value(cosim, tmp_path):
    proc = run_cosim(["simulate", fmu_path(MSD), "--stop-time", "0.1", "--step-size", "0.01",
                      "--start-value", "nope=1", "--output-file", tmp_path / "o.csv"], cwd=tmp_path)
    assert_clean_error(proc, "nope")
