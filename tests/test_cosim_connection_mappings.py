"""SSP 1.0 mapping transformations on connections (ssc:BooleanMappingTransformation,
ssc:IntegerMappingTransformation, ssc:EnumerationMappingTransformation in ssd:Connection).

The source is a pythonfmu FMU (tests/third_party_fmus/Selector.py) whose Integer output
`level` cycles 1, 2, 3 (1 + steps mod 3) and whose Boolean `odd` toggles at every step; the
destination, another instance, echoes its inputs (`code_out = code`, `on_out = on`) when
read, so each row shows the mapped value it was given. The reference is the table applied
in Python to the source's own column (Gauss-Seidel: the destination steps after the source
and takes its newest output; Jacobi: the output of the previous communication point).
For Enumerations the model description is rewritten to declare `level` of type Gear
(P=1, R=2, N=3, D=4) and `code`/`code_out` of type Mode (Park=10, Reverse=20, Drive=30):
the table maps item names, the FMU sees the items' values.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from conftest import fmu_path
from cosim_helpers import (NAMESPACES, Result, assert_clean_error, build_third_party_fmus, check_ok, describe,
                           repack_fmu, run_cosim)


@pytest.fixture(scope="module")
def selector(tmp_path_factory):
    d = tmp_path_factory.mktemp("selector")
    fmu = build_third_party_fmus(d, ("Selector",))["Selector"]
    enum = repack_fmu(fmu, d / "SelectorEnum.fmu", replace={"modelDescription.xml": as_enumerations})
    return {"Integer": fmu, "Enumeration": enum}


def as_enumerations(xml: bytes) -> bytes:
    text = xml.decode()
    types = ('<TypeDefinitions>'
             '<SimpleType name="Gear"><Enumeration><Item name="P" value="1"/><Item name="R" value="2"/>'
             '<Item name="N" value="3"/><Item name="D" value="4"/></Enumeration></SimpleType>'
             '<SimpleType name="Mode"><Enumeration><Item name="Park" value="10"/>'
             '<Item name="Reverse" value="20"/><Item name="Drive" value="30"/></Enumeration></SimpleType>'
             '</TypeDefinitions>\n\t<LogCategories>')
    text = text.replace("<LogCategories>", types, 1)
    for name, declared, start in (("level", "Gear", ""), ("code", "Mode", ' start="10"'), ("code_out", "Mode", "")):
        text, n = re.subn(rf'(<ScalarVariable name="{name}"[^>]*>\s*)<Integer[^/]*/>',
                          rf'\1<Enumeration declaredType="{declared}"{start}/>', text)
        assert n == 1, name
    return text.encode()


def write_system(d, fmu, transformations: dict, kind="Integer"):
    """sel.level -> dst.code and sel.odd -> dst.on, each with transformations[end] (XML)."""
    (d / "resources").mkdir(parents=True, exist_ok=True)
    (d / "resources" / "Selector.fmu").write_bytes(fmu.read_bytes())

    def comp(name):
        conns = "".join(f'<ssd:Connector name="{n}" kind="{k}"><ssc:{t}/></ssd:Connector>' for n, k, t in (
            ("level", "output", kind), ("odd", "output", "Boolean"), ("code", "input", kind),
            ("on", "input", "Boolean"), ("code_out", "output", kind), ("on_out", "output", "Boolean")))
        return (f'<ssd:Component name="{name}" source="resources/Selector.fmu">'
                f'<ssd:Connectors>{conns}</ssd:Connectors></ssd:Component>')

    def conn(a, b):
        t = transformations.get(b, "")
        return (f'<ssd:Connection startElement="sel" startConnector="{a}" endElement="dst" endConnector="{b}">'
                f'{t}</ssd:Connection>')

    (d / "SystemStructure.ssd").write_text(
        f'<?xml version="1.0" encoding="UTF-8"?>\n<ssd:SystemStructureDescription {NAMESPACES} version="1.0" name="m">'
        f'<ssd:System name="m"><ssd:Elements>{comp("sel")}{comp("dst")}</ssd:Elements><ssd:Connections>'
        f'{conn("level", "code")}{conn("odd", "on")}</ssd:Connections></ssd:System>'
        '<ssd:DefaultExperiment startTime="0" stopTime="0.01"/></ssd:SystemStructureDescription>\n')
    return d


def table(kind, pairs) -> str:
    entries = "".join(f'<ssc:MapEntry source="{s}" target="{t}"/>' for s, t in pairs)
    return f"<ssc:{kind}MappingTransformation>{entries}</ssc:{kind}MappingTransformation>"


def run(d, *args):
    out = d / "out.csv"
    return run_cosim(["run", d, "--step-size", "0.001", "--output", out, *args]), out


def expected(source: np.ndarray, algorithm: str) -> np.ndarray:
    """What the destination was given at each row: the source at the same row (Gauss-Seidel)
    or at the row before (Jacobi; the first row from initialization)."""
    if algorithm == "jacobi":
        return np.concatenate([source[:1], source[:-1]])
    return source


INTEGER = table("Integer", [(1, 10), (2, 20), (3, 30)])
BOOLEAN = table("Boolean", [("true", "false"), ("false", "true")])


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_integer_and_boolean_mappings_give_the_mapped_values(tmp_path, selector, algorithm):
    d = write_system(tmp_path, selector["Integer"], {"code": INTEGER, "on": BOOLEAN})
    proc, out = run(d, "--algorithm", algorithm)
    check_ok(proc)
    r = Result(out)
    assert len(r) == 11
    level = r["sel.level"]
    assert set(level) == {1, 2, 3}, level  # every entry of the table is used
    np.testing.assert_array_equal(r["dst.code_out"], expected(10 * level, algorithm))
    np.testing.assert_array_equal(r["dst.on_out"], expected(1 - r["sel.odd"], algorithm))
    # the source's own inputs are not touched: only the connection maps
    np.testing.assert_array_equal(r["sel.code_out"], 0)


def test_enumeration_mapping_maps_item_names(tmp_path, selector):
    pairs = [("P", "Reverse"), ("R", "Drive"), ("N", "Park")]
    d = write_system(tmp_path, selector["Enumeration"], {"code": table("Enumeration", pairs)}, kind="Enumeration")
    proc, out = run(d)
    check_ok(proc)
    r = Result(out)
    by_value = {1: 20, 2: 30, 3: 10}  # P -> Reverse (20), R -> Drive (30), N -> Park (10)
    np.testing.assert_array_equal(r["dst.code_out"], [by_value[int(v)] for v in r["sel.level"]])
    info = run_cosim(["info", d])
    check_ok(info)
    assert "sel.level -> dst.code  (mapped: 1->20, 2->30, 3->10)" in info.stdout, describe(info)


def test_a_value_the_table_does_not_list_is_one_error_line_at_run_time(tmp_path, selector):
    """level reaches 3 after the second step (t = 0.002), which Gauss-Seidel hands to dst for its step from t = 0.001: the table lists 1 and 2 only."""
    d = write_system(tmp_path, selector["Integer"], {"code": table("Integer", [(1, 10), (2, 20)])})
    proc, out = run(d)
    line = assert_clean_error(proc, "IntegerMappingTransformation", "does not map the value 3",
                              "sel.level -> dst.code", "step from t = 0.001")
    assert proc.returncode == 1, line
    assert "results up to the failure are in" in line, line
    r = Result(out)  # the rows before the failure are kept
    np.testing.assert_array_equal(r["sel.level"], [1, 2])
    np.testing.assert_array_equal(r["dst.code_out"], [10, 20])


@pytest.mark.parametrize("case", ["boolean table on an Integer", "integer table on a Boolean",
                                  "enumeration table on an Integer", "linear on an Integer",
                                  "unknown item", "target not an item"])
def test_a_table_of_the_wrong_type_is_one_error_line(tmp_path, selector, case):
    fmu, kind = selector["Integer"], "Integer"
    if case == "boolean table on an Integer":
        t, must = {"code": BOOLEAN}, ("BooleanMappingTransformation", "does not apply to Integer")
    elif case == "integer table on a Boolean":
        t, must = {"on": INTEGER}, ("IntegerMappingTransformation", "does not apply to Boolean")
    elif case == "enumeration table on an Integer":
        t, must = {"code": table("Enumeration", [("P", "Park")])}, ("EnumerationMappingTransformation",
                                                                     "does not apply to Integer")
    elif case == "linear on an Integer":
        t, must = {"code": '<ssc:LinearTransformation factor="2"/>'}, ("LinearTransformation", "Real")
    elif case == "unknown item":
        fmu, kind = selector["Enumeration"], "Enumeration"
        t, must = {"code": table("Enumeration", [("X", "Park")])}, ('"X"', "no item", "P=1")
    else:
        fmu, kind = selector["Enumeration"], "Enumeration"
        t, must = {"code": table("Integer", [(1, 11)])}, ("11", "no item", "Park=10")
    d = write_system(tmp_path, fmu, t, kind=kind)
    proc, out = run(d)
    line = assert_clean_error(proc, *must)
    assert proc.returncode == 1 and "SystemStructure.ssd" in line, line
    assert not out.exists()


def test_a_mapping_table_on_a_real_connection_is_refused(tmp_path):
    (tmp_path / "resources").mkdir()
    for f in ("Ramp", "Gain"):
        (tmp_path / "resources" / f"{f}.fmu").write_bytes(fmu_path(f).read_bytes())
    (tmp_path / "SystemStructure.ssd").write_text(
        f'<?xml version="1.0" encoding="UTF-8"?>\n<ssd:SystemStructureDescription {NAMESPACES} version="1.0" name="m">'
        '<ssd:System name="m"><ssd:Elements>'
        '<ssd:Component name="r" source="resources/Ramp.fmu"><ssd:Connectors>'
        '<ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector></ssd:Connectors></ssd:Component>'
        '<ssd:Component name="g" source="resources/Gain.fmu"><ssd:Connectors>'
        '<ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector></ssd:Connectors></ssd:Component>'
        '</ssd:Elements><ssd:Connections>'
        f'<ssd:Connection startElement="r" startConnector="y" endElement="g" endConnector="u">{INTEGER}</ssd:Connection>'
        '</ssd:Connections></ssd:System></ssd:SystemStructureDescription>\n')
    proc, out = run(tmp_path)
    line = assert_clean_error(proc, "IntegerMappingTransformation", "does not apply to Real")
    assert proc.returncode == 1 and "r.y -> g.u" in line, line


def nested_system(d, fmu, inner_table="", outer_table=INTEGER, n_table=table("Integer", [(2, 5)])):
    """root { sel; sub { dst } } as OMSimulator nests it: sel.level reaches dst.code through the
    sub-system's connector `code` (the table on the outer hop, or the inner one), and the root's
    Integer parameter N = 2 reaches dst.n (a parameter) through a table 2 -> 5."""
    (d / "resources").mkdir(parents=True, exist_ok=True)
    (d / "resources" / "Selector.fmu").write_bytes(fmu.read_bytes())
    ports = "".join(f'<ssd:Connector name="{n}" kind="{k}"><ssc:{t}/></ssd:Connector>' for n, k, t in (
        ("n", "parameter", "Integer"), ("level", "output", "Integer"), ("code", "input", "Integer"),
        ("code_out", "output", "Integer")))
    comp = lambda name: (f'<ssd:Component name="{name}" source="resources/Selector.fmu">'  # noqa: E731
                         f'<ssd:Connectors>{ports}</ssd:Connectors></ssd:Component>')
    sub = ('<ssd:System name="sub"><ssd:Connectors>'
           '<ssd:Connector name="code" kind="input"><ssc:Integer/></ssd:Connector>'
           '<ssd:Connector name="n" kind="parameter"><ssc:Integer/></ssd:Connector></ssd:Connectors>'
           f'<ssd:Elements>{comp("dst")}</ssd:Elements><ssd:Connections>'
           f'<ssd:Connection startConnector="code" endElement="dst" endConnector="code">{inner_table}</ssd:Connection>'
           '<ssd:Connection startConnector="n" endElement="dst" endConnector="n"/>'
           '</ssd:Connections></ssd:System>')
    (d / "SystemStructure.ssd").write_text(
        f'<?xml version="1.0" encoding="UTF-8"?>\n<ssd:SystemStructureDescription {NAMESPACES} version="1.0" name="m">'
        '<ssd:System name="root"><ssd:Connectors><ssd:Connector name="N" kind="parameter"><ssc:Integer/>'
        '</ssd:Connector></ssd:Connectors><ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>'
        '<ssv:ParameterSet version="1.0" name="p"><ssv:Parameters><ssv:Parameter name="N"><ssv:Integer value="2"/>'
        '</ssv:Parameter></ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding>'
        f'</ssd:ParameterBindings><ssd:Elements>{comp("sel")}{sub}</ssd:Elements><ssd:Connections>'
        f'<ssd:Connection startElement="sel" startConnector="level" endElement="sub" endConnector="code">'
        f'{outer_table}</ssd:Connection>'
        f'<ssd:Connection startConnector="N" endElement="sub" endConnector="n">{n_table}</ssd:Connection>'
        '</ssd:Connections></ssd:System>'
        '<ssd:DefaultExperiment startTime="0" stopTime="0.01"/></ssd:SystemStructureDescription>\n')
    return d


@pytest.mark.parametrize("where", ["outer", "inner"])
def test_a_mapping_through_a_system_connector_and_a_mapped_parameter(tmp_path, selector, where):
    tables = {"outer_table": INTEGER, "inner_table": ""} if where == "outer" else \
        {"outer_table": "", "inner_table": INTEGER}
    d = nested_system(tmp_path, selector["Integer"], **tables)
    proc, out = run(d, "--record", "*.level", "--record", "*.code_out", "--record", "sub.dst.n")
    check_ok(proc)
    r = Result(out)
    np.testing.assert_array_equal(r["sub.dst.code_out"], 10 * r["sel.level"])
    # N = 2 through the table 2 -> 5: dst cycles through 1..5, sel (n = 3) through 1..3
    np.testing.assert_array_equal(r["sub.dst.n"], 5)
    np.testing.assert_array_equal(r["sub.dst.level"], 1 + np.arange(len(r)) % 5)


def test_two_tables_on_the_way_and_an_unmapped_parameter_are_errors(tmp_path, selector):
    d = nested_system(tmp_path / "two", selector["Integer"], inner_table=INTEGER, outer_table=INTEGER)
    proc, out = run(d)
    line = assert_clean_error(proc, "second mapping transformation", "sel.level", "sub.dst.code")
    assert proc.returncode == 1, line
    d = nested_system(tmp_path / "param", selector["Integer"], n_table=table("Integer", [(3, 5)]))
    proc, out = run(d)
    line = assert_clean_error(proc, "IntegerMappingTransformation", "does not map an Integer 2")
    assert proc.returncode == 1 and not out.exists(), line
