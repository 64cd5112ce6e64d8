"""Messages print values and kinds as a user writes them (`road.amplitude = 0.05`, "is an
input"), never Rust's Debug formatting (`Real(0.05)`, `Some(..)`, `Real { unit: .. }`):
every `cosim info` output (each FMU in target/fmus, each systems/*.ssp) and the error
messages of the mistakes whose wording carries a value, a type or a causality."""

from __future__ import annotations

import pytest

from conftest import QC, all_fmus, fmu_path
from cosim_helpers import ROOT, Comp, Conn, assert_clean_error, check_ok, make_ssp, run_cosim, write_input_csv

DEBUG_MARKS = ("{", "}", "Some(", "Real(", "Integer(", "Boolean(", "String(")
RUN = ["--stop-time", "0.01", "--step-size", "0.001"]
PULSE = "Pulse"


def debug_free(text: str, what: str):
    """No Debug formatting in `text`; a GUID (`{...}` by convention) is the FMU's own text."""
    for line in text.splitlines():
        if line.strip().startswith("guid"):
            continue
        for mark in DEBUG_MARKS:
            assert mark not in line, f"{what}: {mark!r} in {line!r}"


SYSTEMS = sorted((ROOT / "systems").glob("*.ssp"))


@pytest.mark.parametrize("path", all_fmus() + SYSTEMS, ids=lambda p: p.name)
def test_info_prints_no_debug_formatting(cosim, tmp_path, path):
    out = check_ok(run_cosim(["info", path], cwd=tmp_path)).stdout
    debug_free(out, f"cosim info {path.name}")


def test_info_prints_parameter_values_as_written(cosim, tmp_path):
    out = check_ok(run_cosim(["info", ROOT / "systems" / "exp3_quarter_car.ssp"], cwd=tmp_path)).stdout
    assert "road.amplitude = 0.05" in out, out


def pulse(name="road", connectors=(), params=None):
    return Comp(name, fmu_path(PULSE), list(connectors), params=params)


def car(name="q", connectors=(("zr", "input", "Real"), ("zs", "output", "Real"))):
    return Comp(name, fmu_path(QC), list(connectors))


def error_of(tmp_path, comps, conns=(), args=(), validate=True):
    ssp = make_ssp(tmp_path / "s.ssp", comps, conns, validate=validate)
    proc = run_cosim(["run", ssp, *RUN, "--output", tmp_path / "out.csv", *args], cwd=tmp_path)
    return proc


CASES = {
    # an output driving an output
    "end is an output": (lambda: ([pulse(connectors=[("y", "output", "Real")]), car()],
                                  [Conn("road", "y", "q", "zs")], []),
                         ["q.zs is an output, not an input"]),
    # an input as a source
    "start is an input": (lambda: ([car(), car("p")], [Conn("q", "zr", "p", "zr")], []),
                          ["q.zr is an input, not an output"]),
    "types differ": (lambda: ([pulse(connectors=[("nperiod", "parameter", "Integer")]), car()],
                              [Conn("road", "nperiod", "q", "zr")], []),
                     ["types differ", "road.nperiod is Integer", "q.zr is Real"]),
    "connector declared with another type": (lambda: ([pulse(connectors=[("nperiod", "parameter", "Real")])], [], []),
                                             ["declared Real but the FMU variable is an Integer"]),
    "binding of another type": (lambda: ([pulse(params={"nperiod": 1.5})], [], []),
                                ["road.nperiod is an Integer variable, the binding gives a Real 1.5"]),
    "--set on an output": (lambda: ([car()], [], ["--set", "q.zs=1"]),
                           ["q.zs (output, continuous) cannot be given a value"]),
    "--set with a bad number": (lambda: ([car()], [], ["--set", "q.ms=heavy"]),
                                ["is not a number (the value of ms, a Real variable)"]),
}


@pytest.mark.parametrize("case", CASES)
def test_error_messages_print_no_debug_formatting(cosim, tmp_path, case):
    build, expected = CASES[case]
    comps, conns, args = build()
    line = assert_clean_error(error_of(tmp_path, comps, conns, args, validate=False), *expected)
    debug_free(line, case)


def test_input_file_column_not_an_input(cosim, tmp_path):
    inputs = write_input_csv(tmp_path / "in.csv", ["zs"], [(0.0, 0.0), (1.0, 0.0)])
    proc = run_cosim(["simulate", fmu_path(QC), *RUN, "--input-file", inputs,
                      "--output-file", tmp_path / "out.csv"], cwd=tmp_path)
    line = assert_clean_error(proc, "is not an input of QuarterCar (it is an output)")
    debug_free(line, "input file")
