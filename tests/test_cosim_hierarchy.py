"""SSP 1.0 hierarchies as OMSimulator writes them, run by `cosim run`.

The systems mirror OMSimulator's test-suite SSPs (e.g. import_hierarchical_ssv_sources,
importParameterMapping): a root `ssd:System` holding sub-systems, `ssd:Connectors` with
`ssc:Real` types on the systems, connections that pass between levels through them,
`ssd:ParameterBinding`s with `.ssv` sources and `ssd:ParameterMapping`s with `.ssm` sources,
and the `org.openmodelica` annotations OMSimulator adds. FMUs are the lab's (target/fmus/).

References (independent of cosim):
- closed forms of the blocks (Ramp, Gain, Add, Constant, Pulse) and the lab manual's Magic
  Formula for the Tyre;
- the same system flattened by hand (must agree bit for bit: flattening is internal);
- fmpy's SSP runner (`fmpy.ssp.simulation.simulate_ssp`, a Jacobi master) on the flat system.
"""

from __future__ import annotations

import pathlib

import numpy as np
import pytest
from fmpy.ssp.simulation import simulate_ssp

from conftest import fmu_path
from cosim_helpers import (
    NS_SSC, NS_SSD, NS_SSV, Result, assert_clean_error, assert_close, assert_equal, check_ok,
    describe, run_cosim, stderr_lines, write_zip,
)

NS_SSM = "http://ssp-standard.org/SSP1/SystemStructureParameterMapping"
OMS = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"
# as OMSimulator writes the root element
NAMESPACES = (f'xmlns:ssc="{NS_SSC}" xmlns:ssd="{NS_SSD}" xmlns:ssv="{NS_SSV}" '
              f'xmlns:ssm="{NS_SSM}" xmlns:oms="{OMS}"')
ICE = (4.0, 2.0, 0.1, 1.0)  # the lab manual's B, C, D, E for ice


# ------------------------------------------------------------------ writing SSPs OMSimulator's way

def connectors(items) -> str:
    """items: (name, kind[, type]) with type Real (default), Integer, Boolean or None (untyped)."""
    if not items:
        return ""
    out = ["<ssd:Connectors>"]
    for item in items:
        name, kind = item[0], item[1]
        typ = item[2] if len(item) > 2 else "Real"
        body = f"<ssc:{typ} />" if typ else ""
        out.append(f'<ssd:Connector name="{name}" kind="{kind}">{body}</ssd:Connector>')
    out.append("</ssd:Connectors>")
    return "\n".join(out)


def connections(items) -> str:
    """items: (startElement, startConnector, endElement, endConnector); "" is the system."""
    if not items:
        return ""
    def end(attr, element):  # the system itself: no element attribute (SSP 1.0)
        return f'{attr}="{element}" ' if element else ""
    rows = [f'<ssd:Connection {end("startElement", a)}startConnector="{b}" {end("endElement", c)}endConnector="{d}" />'
            for a, b, c, d in items]
    return "<ssd:Connections>\n" + "\n".join(rows) + "\n</ssd:Connections>"


def typed(value) -> str:
    if isinstance(value, bool):
        return f'<ssv:Boolean value="{str(value).lower()}" />'
    if isinstance(value, int):
        return f'<ssv:Integer value="{value}" />'
    if isinstance(value, float):
        return f'<ssv:Real value="{value!r}" />'
    return f'<ssv:Enumeration value="{value}" />'


def parameter_set(params: dict, root=False) -> str:
    ns = f" {NAMESPACES}" if root else ""
    rows = "\n".join(f'<ssv:Parameter name="{k}">{typed(v)}</ssv:Parameter>' for k, v in params.items())
    head = '<?xml version="1.0" encoding="UTF-8"?>\n' if root else ""
    return (f'{head}<ssv:ParameterSet{ns} version="1.0" name="parameters">\n<ssv:Parameters>\n{rows}\n'
            f"</ssv:Parameters>\n</ssv:ParameterSet>")


def bindings(*items) -> str:
    """items: dict (inline values), ("file.ssv",), ("file.ssv", "file.ssm"), or
    ("file.ssv", None, prefix)."""
    if not items:
        return ""
    out = ["<ssd:ParameterBindings>"]
    for b in items:
        if isinstance(b, dict):
            out.append(f"<ssd:ParameterBinding>\n<ssd:ParameterValues>\n{parameter_set(b)}\n"
                       f"</ssd:ParameterValues>\n</ssd:ParameterBinding>")
            continue
        source, ssm, prefix = (list(b) + [None, None])[:3]
        pre = f' prefix="{prefix}"' if prefix else ""
        inner = f'\n<ssd:ParameterMapping source="{ssm}" />\n' if ssm else ""
        out.append(f'<ssd:ParameterBinding source="{source}"{pre}>{inner}</ssd:ParameterBinding>')
    out.append("</ssd:ParameterBindings>")
    return "\n".join(out)


def component(name, fmu, conns=(), binds="") -> str:
    return (f'<ssd:Component name="{name}" type="application/x-fmu-sharedlibrary" '
            f'source="resources/{fmu}.fmu">\n{connectors(conns)}\n{binds}\n</ssd:Component>')


def system(name, conns=(), elements=(), links=(), binds="") -> str:
    return (f'<ssd:System name="{name}">\n{connectors(conns)}\n{binds}\n<ssd:Elements>\n'
            + "\n".join(elements) + f"\n</ssd:Elements>\n{connections(links)}\n"
            '<ssd:Annotations><ssc:Annotation type="org.openmodelica"><oms:Annotations><oms:SimulationInformation>'
            '<oms:FixedStepMaster description="oms-ma" stepSize="0.001" absoluteTolerance="0.0001" relativeTolerance="0.0001" />'
            "</oms:SimulationInformation></oms:Annotations></ssc:Annotation></ssd:Annotations>\n</ssd:System>")


def ssd(name, root_system, stop=1.0) -> str:
    return (f'<?xml version="1.0" encoding="UTF-8"?>\n<ssd:SystemStructureDescription {NAMESPACES} '
            f'name="{name}" version="1.0">\n{root_system}\n'
            f'<ssd:DefaultExperiment startTime="0.000000" stopTime="{stop:f}" />\n'
            "</ssd:SystemStructureDescription>\n")


def ssm(entries) -> str:
    """entries: (source, target[, transformation XML])."""
    rows = []
    for e in entries:
        t = e[2] if len(e) > 2 else ""
        rows.append(f'<ssm:MappingEntry source="{e[0]}" target="{e[1]}">{t}</ssm:MappingEntry>')
    return (f'<?xml version="1.0" encoding="UTF-8"?>\n<ssm:ParameterMapping xmlns:ssc="{NS_SSC}" '
            f'xmlns:ssm="{NS_SSM}" version="1.0">\n' + "\n".join(rows) + "\n</ssm:ParameterMapping>\n")


def make_ssp(path, ssd_text, fmus, extra=None, validate=True) -> pathlib.Path:
    members = {"SystemStructure.ssd": ssd_text}
    members.update({f"resources/{f}.fmu": fmu_path(f) for f in fmus})
    members.update(extra or {})
    write_zip(path, members)
    if validate:
        from fmpy.ssp.ssd import read_ssd
        read_ssd(str(path), validate=True)  # SSP 1.0 schema
    return pathlib.Path(path)


def run(tmp_path, ssp, *extra, stop=1.0, h=1 / 512, name="out", algorithm=None) -> Result:
    out = tmp_path / f"{name}.csv"
    args = ["run", ssp, "--stop-time", repr(stop), "--step-size", repr(h), "--output", out, *extra]
    if algorithm:
        args += ["--algorithm", algorithm]
    check_ok(run_cosim(args, cwd=tmp_path))
    return Result(out)


def ramp(t, height=1.0, duration=2.0):
    return height * np.clip(t / duration, 0.0, 1.0)


def magic(coef, s, fz):
    b, c, d, e = coef
    return fz * d * np.sin(c * np.arctan(b * s - e * (b * s - np.arctan(b * s))))


# ------------------------------------------------------------------ nested two levels deep

RAMP = ("y", "output")
MSD = [("x_base", "input"), ("x", "output"), ("v", "output"), ("a", "output")]
GAIN = [("u", "input"), ("y", "output")]
ADD = [("u1", "input"), ("u2", "input"), ("y", "output")]


def nested_ssd(sum_binding="") -> str:
    """root { ramp; plant { msd; meas { gain } }; sum }: the ramp drives the mass-spring-damper's
    base through plant.u; meas measures its position through the gain; plant.x and plant.a
    leave the plant and are added at the root."""
    meas = system("meas", [("u", "input"), ("y", "output")], [component("gain", "Gain", GAIN)],
                  [("", "u", "gain", "u"), ("gain", "y", "", "y")])
    plant = system("plant", [("u", "input"), ("x", "output"), ("a", "output")],
                   [component("msd", "MassSpringDamper", MSD), meas],
                   [("", "u", "msd", "x_base"), ("msd", "x", "meas", "u"), ("meas", "y", "", "x"),
                    ("msd", "a", "", "a")])
    root = system("root", (), [component("ramp", "Ramp", [RAMP]), plant,
                               component("sum", "Add", ADD, sum_binding)],
                  [("ramp", "y", "plant", "u"), ("plant", "x", "sum", "u1"), ("plant", "a", "sum", "u2")])
    return ssd("nested", root, stop=1.0)


def flat_ssd(sum_binding="") -> str:
    """The same system flattened by hand (component names without the paths)."""
    root = system("root", (), [component("ramp", "Ramp", [RAMP]), component("msd", "MassSpringDamper", MSD),
                               component("gain", "Gain", GAIN), component("sum", "Add", ADD, sum_binding)],
                  [("ramp", "y", "msd", "x_base"), ("msd", "x", "gain", "u"), ("gain", "y", "sum", "u1"),
                   ("msd", "a", "sum", "u2")])
    return ssd("flat", root, stop=1.0)


FMUS = ("Ramp", "MassSpringDamper", "Gain", "Add")
# nested column -> flat column
PATHS = {"ramp.y": "ramp.y", "plant.msd.x": "msd.x", "plant.msd.v": "msd.v", "plant.msd.a": "msd.a",
         "plant.meas.gain.y": "gain.y", "sum.y": "sum.y"}


@pytest.fixture
def nested_pair(cosim, tmp_path):
    nested = make_ssp(tmp_path / "nested.ssp", nested_ssd(), FMUS)
    flat = make_ssp(tmp_path / "flat.ssp", flat_ssd(), FMUS)
    return nested, flat


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_nested_equals_hand_flattened_bit_for_bit(nested_pair, tmp_path, algorithm):
    nested, flat = nested_pair
    a = run(tmp_path, nested, name="nested", algorithm=algorithm)
    b = run(tmp_path, flat, name="flat", algorithm=algorithm)
    assert sorted(a.columns) == sorted(PATHS), a.columns
    assert len(a) == len(b) == 513
    assert_equal(a.raw("time"), b.raw("time"), "time")
    for n, f in PATHS.items():
        assert_equal(a.raw(n), b.raw(f), f"{n} vs flat {f}", a.time)


def test_nested_closed_forms(nested_pair, tmp_path):
    """Gauss-Seidel in document order: ramp, plant.msd, plant.meas.gain, sum; each reads its
    producer's value of the same communication point."""
    nested, _ = nested_pair
    r = run(tmp_path, nested)
    t = r.time
    assert_close(r["ramp.y"], ramp(t), 1e-12, "ramp.y", t)
    assert_close(r["plant.meas.gain.y"], r["plant.msd.x"], 0.0, "gain.y = k x (k = 1)", t)
    assert_close(r["sum.y"], r["plant.msd.x"] + r["plant.msd.a"], 1e-15, "sum.y = x + a", t)
    # m x'' = -k (x - x_base) - c v with x_base = 0.5 t, x(0) = v(0) = 0 (the FMU holds x_base
    # over each step of 1/512 s: a lag of about 0.5 h / 2 = 5e-4 m)
    m, k, c = 450.0, 26519.0, 1000.0
    sigma = c / (2 * m)
    wd = np.sqrt(k / m - sigma**2)
    a0 = 0.5 * c / k
    b0 = (sigma * a0 - 0.5) / wd
    x = 0.5 * t - a0 + np.exp(-sigma * t) * (a0 * np.cos(wd * t) + b0 * np.sin(wd * t))
    assert_close(r["plant.msd.x"], x, 1e-3, "plant.msd.x (closed form)", t)


def test_nested_matches_fmpy_simulate_ssp_on_the_flat_system(nested_pair, tmp_path):
    """fmpy's SSP runner is a Jacobi master whose row t holds the values after the step
    t -> t+h; cosim --algorithm jacobi on the nested system must agree with it on the flat one."""
    nested, flat = nested_pair
    h = 1 / 512
    res = run(tmp_path, nested, algorithm="jacobi")
    ref = simulate_ssp(str(flat), stop_time=1.0, step_size=h)
    assert len(ref) == 512 and len(res) == 513
    for n, f in PATHS.items():
        if f == "msd.v":
            continue  # not a connector of the flat system: fmpy records connectors only
        assert_close(res[n][1:], ref[f], 1e-9, n, ref["time"] + h)
    # fmpy runs the nested system too (it follows connections through system connectors)
    ref_nested = simulate_ssp(str(nested), stop_time=1.0, step_size=h)
    assert_close(res["plant.meas.gain.y"][1:], ref_nested["plant.meas.gain.y"], 1e-9, "gain.y (fmpy nested)")


def test_record_and_set_use_paths(nested_pair, tmp_path):
    nested, _ = nested_pair
    r = run(tmp_path, nested, "--record", "plant.meas.*", "--set", "plant.meas.gain.k=3", "--set", "sum.k2=0")
    # the sub-system's connectors are columns too (as OMSimulator records them), after the variables
    assert r.columns[:3] == ["plant.meas.gain.k", "plant.meas.gain.u", "plant.meas.gain.y"]
    assert sorted(r.columns[3:]) == ["plant.meas.u", "plant.meas.y"]
    # each the value of the variable driving it: meas.u <- msd.x (which gain.u is given), meas.y <- gain.y
    assert_equal(r.raw("plant.meas.y"), r.raw("plant.meas.gain.y"), "plant.meas.y = gain.y", r.time)
    assert_equal(r.raw("plant.meas.u"), r.raw("plant.meas.gain.u"), "plant.meas.u = msd.x = gain.u", r.time)
    assert_close(r["plant.meas.gain.k"], [3.0] * len(r), 0.0, "gain.k (--set)")
    r2 = run(tmp_path, nested, "--set", "plant.meas.gain.k=3", "--set", "sum.k2=0", name="all")
    assert_close(r2["plant.meas.gain.y"], 3 * r2["plant.msd.x"], 1e-15, "gain.y = 3 x")
    assert_close(r2["sum.y"], r2["plant.meas.gain.y"], 0.0, "sum.y = plant.x = 3 x (k2 = 0)")
    proc = run_cosim(["run", nested, "--set", "plant.meas.nope.k=1", "--output", tmp_path / "x.csv"])
    assert_clean_error(proc, "plant.meas", "nope")


def test_system_connectors_are_columns_with_their_transformations(cosim, tmp_path):
    """plant.meas.y is driven by gain.y through a LinearTransformation (3 y + 0.5): the
    connector's column is the transformed value, as sum.u1 (fed through plant.x) receives it.
    Not recorded unless asked for: the default columns are the variables'."""
    plain = '<ssd:Connection startElement="gain" startConnector="y" endConnector="y" />'
    text = nested_ssd()
    assert text.count(plain) == 1
    text = text.replace(plain, '<ssd:Connection startElement="gain" startConnector="y" endConnector="y">'
                               '<ssc:LinearTransformation factor="3" offset="0.5" /></ssd:Connection>')
    ssp = make_ssp(tmp_path / "scaled.ssp", text, FMUS)
    r = run(tmp_path, ssp, "--record", "plant.*", "--record", "sum.u1")
    # the connectors come after the variables
    assert sorted(r.columns[-5:]) == ["plant.a", "plant.meas.u", "plant.meas.y", "plant.u", "plant.x"], r.columns
    y = r["plant.meas.gain.y"]
    assert_close(r["plant.meas.y"], 3 * y + 0.5, 0.0, "plant.meas.y = 3 gain.y + 0.5", r.time)
    assert_equal(r.raw("plant.x"), r.raw("plant.meas.y"), "plant.x = plant.meas.y", r.time)
    assert_equal(r.raw("sum.u1"), r.raw("plant.x"), "sum.u1 is given plant.x", r.time)
    assert_equal(r.raw("plant.u"), r.raw("plant.msd.x_base"), "plant.u = ramp.y = msd.x_base", r.time)
    assert_equal(r.raw("plant.a"), r.raw("plant.msd.a"), "plant.a = msd.a", r.time)
    default = run(tmp_path, ssp, name="default")
    assert sorted(default.columns) == sorted(PATHS), default.columns
    info = run_cosim(["info", ssp])
    check_ok(info)
    assert "plant.meas.y = plant.meas.gain.y" in info.stdout and "plant.u = ramp.y" in info.stdout, describe(info)


# ------------------------------------------------------------------ parameters at every level

TYRE = [("kappa", "input"), ("alpha", "input"), ("Fz", "input"), ("Fx", "output"), ("Fy", "output"),
        ("surface", "parameter", None), ("combined_slip", "parameter", "Boolean")]


def parameter_ssp(tmp_path, root_ssm=None, extra_root=None) -> pathlib.Path:
    """OMSimulator's import_parameter_mapping shape: the root's parameter set (a .ssv) goes
    through a parameter mapping (.ssm) to the root's connectors, the sub-system's connectors and
    components deep down; the sub-system has a .ssv of its own, which the root's values
    override (higher in the hierarchy wins)."""
    sub = system(
        "sub",
        [("u", "input"), ("y", "output"), ("k", "parameter"), ("surface", "parameter", None),
         ("combined", "parameter", "Boolean"), ("n", "parameter", "Integer")],
        [component("g", "Gain", GAIN + [("k", "parameter")]),
         component("c", "Constant", [("k", "parameter"), ("y", "output")]),
         component("tyre", "Tyre", TYRE),
         component("pulse", "Pulse", [("nperiod", "parameter", "Integer"), ("y", "output")])],
        [("", "u", "g", "u"), ("g", "y", "", "y"), ("", "k", "g", "k"), ("", "surface", "tyre", "surface"),
         ("", "combined", "tyre", "combined_slip"), ("", "n", "pulse", "nperiod")],
        bindings(("resources/sub.ssv",)))
    root = system(
        "root", [("K", "parameter"), ("Y", "output")],
        [component("ramp", "Ramp", [RAMP], bindings(("resources/ramp.ssv", None, "ramp_"))), sub],
        [("ramp", "y", "sub", "u"), ("", "K", "sub", "k"), ("sub", "y", "", "Y")],
        bindings(("resources/root.ssv", "resources/root.ssm")))
    root_ssv = {"gain_value": 1.5, "road": "DryTarmac", "comb": True, "periods": 1,
                "sub.c.k": 7.0, "sub.tyre.alpha": 0.05, "sub.tyre.kappa": 0.1, "sub.tyre.Fz": 4000.0}
    root_ssv.update(extra_root or {})
    mapping = root_ssm if root_ssm is not None else [
        ("gain_value", "K", '<ssc:LinearTransformation factor="2" offset="0.5" />'),
        ("road", "sub.surface",
         '<ssc:EnumerationMappingTransformation><ssc:MapEntry source="DryTarmac" target="Ice" />'
         '<ssc:MapEntry source="Ice" target="DryTarmac" /></ssc:EnumerationMappingTransformation>'),
        ("comb", "sub.combined",
         '<ssc:BooleanMappingTransformation><ssc:MapEntry source="true" target="false" />'
         '<ssc:MapEntry source="false" target="true" /></ssc:BooleanMappingTransformation>'),
        ("periods", "sub.n",
         '<ssc:IntegerMappingTransformation><ssc:MapEntry source="1" target="2" />'
         '</ssc:IntegerMappingTransformation>'),
    ]
    extra = {
        "resources/root.ssv": parameter_set(root_ssv, root=True),
        "resources/root.ssm": ssm(mapping),
        # lower in the hierarchy: k and c.k are overridden by the root, pulse.amplitude is not
        "resources/sub.ssv": parameter_set({"k": 10.0, "c.k": 1.0, "pulse.amplitude": 3.0}, root=True),
        "resources/ramp.ssv": parameter_set({"ramp_height": 2.0, "ramp_duration": 0.5}, root=True),
    }
    return make_ssp(tmp_path / "params.ssp", ssd("params", root, stop=3.0),
                    ("Ramp", "Gain", "Constant", "Tyre", "Pulse"), extra)


def test_parameters_at_every_level_with_mappings(cosim, tmp_path):
    ssp = parameter_ssp(tmp_path)
    proc = run_cosim(["run", ssp, "--stop-time", "3", "--step-size", "0.125", "--output", tmp_path / "p.csv"],
                     cwd=tmp_path)
    check_ok(proc)
    assert "ignored" not in proc.stderr, describe(proc)  # every parameter reached its target
    r = Result(tmp_path / "p.csv")
    t = r.time
    # prefix "ramp_" stripped: height 2, duration 0.5
    assert_close(r["ramp.y"], ramp(t, 2.0, 0.5), 1e-12, "ramp.y", t)
    # K = 2 * 1.5 + 0.5 (LinearTransformation), through the root connector K -> sub.k -> g.k,
    # over the sub-system's own k = 10
    assert_close(r["sub.g.y"], 3.5 * r["ramp.y"], 1e-15, "sub.g.y = 3.5 ramp", t)
    # the root's hierarchical name sub.c.k over the sub-system's c.k
    assert_close(r["sub.c.y"], np.full_like(t, 7.0), 0.0, "sub.c.y", t)
    # surface DryTarmac -> Ice (EnumerationMapping); combined_slip true -> false (BooleanMapping):
    # Fx from kappa alone, Fy from alpha alone
    assert_close(r["sub.tyre.Fx"], np.full_like(t, magic(ICE, 0.1, 4000.0)), 1e-9, "Fx (ice, pure)", t)
    assert_close(r["sub.tyre.Fy"], np.full_like(t, magic(ICE, 0.05, 4000.0)), 1e-9, "Fy (ice, pure)", t)
    # nperiod 1 -> 2 (IntegerMapping), amplitude 3 from the sub-system's .ssv, period 1 s, width 50 %
    expected = np.where(((t % 1.0) < 0.5) & (t < 2.0), 3.0, 0.0)
    assert_close(r["sub.pulse.y"], expected, 0.0, "pulse.y", t)


def test_a_source_without_mapping_entry_applies_under_its_own_name(cosim, tmp_path):
    """As OMSimulator does with the parameters its .ssm does not list."""
    ssp = parameter_ssp(tmp_path, root_ssm=[("gain_value", "K")], extra_root={"sub.g.u": 0.0})
    r = run(tmp_path, ssp, stop=1.0, h=0.25)
    assert_close(r["sub.g.y"], 1.5 * r["ramp.y"], 1e-15, "sub.g.y = 1.5 ramp")
    # road/comb/periods match no name: the Tyre keeps DryTarmac with combined slip (its defaults)
    assert r["sub.tyre.Fy"][0] != pytest.approx(magic(ICE, 0.05, 4000.0))


def test_top_level_parameter_drives_component_parameter(cosim, tmp_path):
    """A root parameter connector bound inline and connected to a component parameter (the
    OMSimulator files where cosim used to drop it with "names no component.variable")."""
    root = system("root", [("gain_k", "parameter")],
                  [component("src", "Constant", [("y", "output")]), component("g", "Gain", GAIN)],
                  [("src", "y", "g", "u"), ("", "gain_k", "g", "k")],
                  bindings({"gain_k": 4.0, "src.k": 0.25}))
    ssp = make_ssp(tmp_path / "top.ssp", ssd("top", root), ("Constant", "Gain"))
    proc = run_cosim(["run", ssp, "--stop-time", "0.1", "--step-size", "0.05", "--output", tmp_path / "t.csv"])
    check_ok(proc)
    assert "ignored" not in proc.stderr, describe(proc)
    assert_close(Result(tmp_path / "t.csv")["g.y"], [1.0] * 3, 0.0, "g.y = 4 * 0.25")


# ------------------------------------------------------------------ an SSP inside an SSP

def test_ssp_component_runs_as_nested_system(cosim, tmp_path):
    """plant.ssp (the meas/plant system above as an SSP of its own) is a component of type
    application/x-ssp-package; the result equals the system with plant nested inline."""
    meas = system("meas", [("u", "input"), ("y", "output")], [component("gain", "Gain", GAIN)],
                  [("", "u", "gain", "u"), ("gain", "y", "", "y")])
    plant_root = system("plant", [("u", "input"), ("x", "output"), ("a", "output")],
                        [component("msd", "MassSpringDamper", MSD), meas],
                        [("", "u", "msd", "x_base"), ("msd", "x", "meas", "u"), ("meas", "y", "", "x"),
                         ("msd", "a", "", "a")],
                        bindings({"meas.gain.k": 2.0}))
    inner = make_ssp(tmp_path / "plant.ssp", ssd("plant", plant_root), ("MassSpringDamper", "Gain"))
    plant = ('<ssd:Component name="plant" type="application/x-ssp-package" source="resources/plant.ssp">\n'
             + connectors([("u", "input"), ("x", "output"), ("a", "output")]) + "\n"
             + bindings({"msd.k": 20000.0}) + "\n</ssd:Component>")
    root = system("root", (), [component("ramp", "Ramp", [RAMP]), plant, component("sum", "Add", ADD)],
                  [("ramp", "y", "plant", "u"), ("plant", "x", "sum", "u1"), ("plant", "a", "sum", "u2")])
    outer = make_ssp(tmp_path / "outer.ssp", ssd("outer", root), ("Ramp", "Add"),
                     {"resources/plant.ssp": inner})
    a = run(tmp_path, outer, name="outer")
    # the reference: the plant nested inline, with the same values bound at the plant level
    inline = make_ssp(tmp_path / "inline.ssp", nested_ssd(), FMUS)
    b = run(tmp_path, inline, "--set", "plant.meas.gain.k=2", "--set", "plant.msd.k=20000", name="inline")
    for n in PATHS:
        assert_equal(a.raw(n), b.raw(n), n, a.time)
    assert_close(a["plant.meas.gain.y"], 2 * a["plant.msd.x"], 0.0, "gain.y = 2 x")


# ------------------------------------------------------------------ bad input

def one_error(tmp_path, ssp, *must):
    out = tmp_path / "bad.csv"
    proc = run_cosim(["run", ssp, "--stop-time", "0.1", "--output", out], cwd=tmp_path)
    line = assert_clean_error(proc, *must)
    assert proc.returncode == 1, describe(proc)
    return line


def test_dangling_system_connector_is_an_error(cosim, tmp_path):
    """plant.u feeds the mass-spring-damper, but nothing at the root drives it."""
    text = nested_ssd().replace('<ssd:Connection startElement="ramp" startConnector="y" endElement="plant" '
                                'endConnector="u" />', "")
    ssp = make_ssp(tmp_path / "dangling.ssp", text, FMUS)
    one_error(tmp_path, ssp, "dangling system connector", "plant.u", "plant.msd.x_base")


def test_unknown_system_connector_is_an_error(cosim, tmp_path):
    text = nested_ssd().replace('startElement="ramp" startConnector="y" endElement="plant" endConnector="u"',
                                'startElement="ramp" startConnector="y" endElement="plant" endConnector="w"')
    ssp = make_ssp(tmp_path / "unknown.ssp", text, FMUS)
    one_error(tmp_path, ssp, 'system "plant" has no connector "w"')


def test_mapping_to_unknown_parameter_is_an_error(cosim, tmp_path):
    ssp = parameter_ssp(tmp_path, root_ssm=[("gain_value", "sub.nothing")])
    one_error(tmp_path, ssp, "root.ssm", "sub.nothing", "names no parameter")


def test_unused_nested_output_is_only_a_warning(cosim, tmp_path):
    """plant.a is driven inside but nothing reads it outside: a dead end loses nothing."""
    text = nested_ssd().replace('<ssd:Connection startElement="plant" startConnector="a" endElement="sum" '
                                'endConnector="u2" />', "")
    ssp = make_ssp(tmp_path / "deadend.ssp", text, FMUS)
    proc = check_ok(run_cosim(["run", ssp, "--stop-time", "0.1", "--output", tmp_path / "d.csv"], cwd=tmp_path))
    lines = stderr_lines(proc)
    assert any("plant" in ln and "leads nowhere" in ln for ln in lines), describe(proc)
