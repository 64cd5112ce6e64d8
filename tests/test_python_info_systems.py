"""`vdcosim.info` of a system against `cosim info` on the same system: the base step and each
instance's multiple of it (multi-rate), the algebraic loops, the system connectors of nested
systems and the mapping tables of connections, as data. The systems are the ones the CLI's own
tests build (tests/test_cosim_loops_rates.py, test_cosim_hierarchy.py,
test_cosim_connection_mappings.py); the CLI's text is parsed here, independently of the
package, and each of its lines must be found in the dict. An FMI 3.0 alias names its variable
in `variables` (against fmpy)."""

from __future__ import annotations

import re

import pytest
from fmpy.model_description import read_model_description

from cosim_helpers import check_ok, run_cosim
from fmi3_fmus import build_fmi3_fmu
from test_cosim_connection_mappings import BOOLEAN, INTEGER, selector, table, write_system  # noqa: F401
from test_cosim_hierarchy import FMUS, make_ssp, nested_ssd
from test_cosim_loops_rates import add_loop, rates_system

try:
    import vdcosim
except ImportError as e:  # pragma: no cover - the message is the point
    pytest.fail(f"the vdcosim package is not installed in this Python ({e}); "
                "build it with `bash scripts/build.sh`", pytrace=False)


def cli_info(path) -> dict:
    """The system part of `cosim info` (up to the FMUs' descriptions), section by section."""
    text = check_ok(run_cosim(["info", path])).stdout.split("\n\n", 1)[0]
    sections, current = {}, None
    for line in text.splitlines():
        m = re.match(r"^  (\w[\w ]*?) \((\d+)[;)]", line)
        if m:
            current = sections.setdefault(m.group(1), {"count": int(m.group(2)), "lines": []})
        elif line.startswith("    ") and current is not None:
            current["lines"].append(line[4:])
    return sections


def rates(sections) -> dict:
    """instance -> (step, base steps, base step) or (step, message); absent: no step of its own."""
    out = {}
    for line in sections["instances"]["lines"]:
        m = re.match(r"^(\S+): .*?\), step (\S+) s \(every (\d+) base steps of (\S+) s by default\)$", line)
        if m:
            out[m.group(1)] = (float(m.group(2)), int(m.group(3)), float(m.group(4)))
            continue
        m = re.match(r"^(\S+): .*?\), step (\S+) s \((.*)\)$", line)
        if m:
            out[m.group(1)] = (float(m.group(2)), m.group(3))
    return out


def assert_same_rates(d, sections):
    cli = rates(sections)
    assert len(d["instances"]) == sections["instances"]["count"]
    for name, inst in d["instances"].items():
        if name not in cli:
            assert inst["step_size"] is None and inst["base_steps"] in (1, None), inst
            continue
        if len(cli[name]) == 3:
            step, k, base = cli[name]
            assert (inst["step_size"], inst["base_steps"], d["base_step"]) == (step, k, base), name
            assert d["rate_error"] is None
        else:
            step, message = cli[name]
            assert inst["step_size"] == step and inst["base_steps"] is None
            assert d["rate_error"] == message


def loops_of(sections) -> list:
    lines = sections.get("algebraic loops", {"lines": []})["lines"]
    return [[tuple(c.split(" -> ")) for c in line.split(", ")] for line in lines]


def test_loops_and_rates_equal_cosim_info(tmp_path):
    d_sys = add_loop(tmp_path / "loop", 0.5, ramp_into_a1=True, hint=0.002)
    d, cli = vdcosim.info(d_sys), cli_info(d_sys)
    assert d["loops"] == loops_of(cli) == [[("a1.y", "a2.u1"), ("a2.y", "a1.u1")]]
    assert_same_rates(d, cli)
    assert d["instances"]["a1"]["base_steps"] == 2 and d["base_step"] == 0.001
    # each loop's connections are connections of the system
    pairs = {(c["from"], c["to"]) for c in d["connections"]}
    assert all(set(lp) <= pairs for lp in d["loops"])
    # no loops, two rates
    r_sys = rates_system(tmp_path / "rates")
    d, cli = vdcosim.info(r_sys), cli_info(r_sys)
    assert d["loops"] == loops_of(cli) == []
    assert_same_rates(d, cli)
    assert {n: i["base_steps"] for n, i in d["instances"].items()} == {"g_f": 1, "g_s": 5, "r_s": 10, "r_f": 1}
    # a step size that is no multiple of the base step: the reason, as the CLI gives it
    bad = add_loop(tmp_path / "bad", 0.5, hint=0.0015)
    d, cli = vdcosim.info(bad), cli_info(bad)
    assert_same_rates(d, cli)
    assert "non-integer rate" in d["rate_error"]


def test_system_connectors_equal_cosim_info(tmp_path):
    text = nested_ssd()
    plain = '<ssd:Connection startElement="gain" startConnector="y" endConnector="y" />'
    text = text.replace(plain, '<ssd:Connection startElement="gain" startConnector="y" endConnector="y">'
                               '<ssc:LinearTransformation factor="3" offset="0.5" /></ssd:Connection>')
    ssp = make_ssp(tmp_path / "nested.ssp", text, FMUS)
    d, cli = vdcosim.info(ssp), cli_info(ssp)
    want = dict(line.split(" = ") for line in cli["system connectors"]["lines"])
    assert len(want) == cli["system connectors"]["count"] > 0
    assert {c["name"]: c["source"] for c in d["connectors"]} == want
    by_name = {c["name"]: c for c in d["connectors"]}
    # through the LinearTransformation: 3 gain.y + 0.5; plant.u is the ramp's value as it is
    assert (by_name["plant.meas.y"]["factor"], by_name["plant.meas.y"]["offset"]) == (3.0, 0.5)
    assert (by_name["plant.u"]["factor"], by_name["plant.u"]["offset"]) == (1.0, 0.0)
    assert d["loops"] == loops_of(cli) == []
    # a flat system has none
    assert vdcosim.info(rates_system(tmp_path / "flat"))["connectors"] == []


def test_mapped_connections_equal_cosim_info(tmp_path, selector):  # noqa: F811
    sys_dir = write_system(tmp_path, selector["Integer"], {"code": INTEGER, "on": BOOLEAN})
    d, cli = vdcosim.info(sys_dir), cli_info(sys_dir)
    shown = {}
    for line in cli["connections"]["lines"]:
        m = re.match(r"^(\S+) -> (\S+)(?:  \(mapped: (.*)\))?$", line)
        assert m, line
        shown[(m.group(1), m.group(2))] = m.group(3)
    assert len(d["connections"]) == cli["connections"]["count"] == 2
    for c in d["connections"]:
        text = shown[(c["from"], c["to"])]
        assert text is not None
        # the CLI prints Booleans as true/false, Integers as numbers
        cell = lambda v: str(v).lower() if isinstance(v, bool) else str(v)  # noqa: E731
        assert ", ".join(f"{cell(a)}->{cell(b)}" for a, b in c["map"].items()) == text
    by_to = {c["to"]: c["map"] for c in d["connections"]}
    assert by_to["dst.code"] == {1: 10, 2: 20, 3: 30}
    assert by_to["dst.on"] == {True: False, False: True}
    # an unmapped connection has none
    plain = write_system(tmp_path / "plain", selector["Integer"], {})
    assert [c["map"] for c in vdcosim.info(plain)["connections"]] == [None, None]


def test_an_fmi3_alias_names_its_variable(tmp_path):
    fmu = build_fmi3_fmu(tmp_path, "alias")
    d = vdcosim.info(fmu)
    md = read_model_description(str(fmu))
    ref = {v.name: v.alias.name for v in md.modelVariables if v.alias is not None}
    mine = {v["name"]: v["alias_of"] for v in d["variables"] if v["alias_of"] is not None}
    strip = lambda n: re.sub(r"\[\d+\]$", "", n)  # noqa: E731 - fmpy: one alias per array
    assert {strip(a): strip(v) for a, v in mine.items()} == ref
    by_name = {v["name"]: v for v in d["variables"]}
    assert by_name["y_mm"]["description"] == "y shown in mm" and by_name["y"]["alias_of"] is None
    assert (by_name["y_mm"]["causality"], by_name["y_mm"]["type"]) == ("output", "Real")
