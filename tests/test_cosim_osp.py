"""OSP configurations (`OspSystemStructure.xml`, as libcosim reads it) and SSP variants.

The OSP systems are written as libcosim's examples write them: simulators with `source`,
`stepSize` and InitialValues, `VariableConnection`s, `VariableGroupConnection`s over the
groups of `<modelName>_OspModelDescription.xml` files (beside the FMU or the configuration),
a LinearTransformation function with its SignalConnections. Each is checked bit for bit
against the equivalent SSD (the lab's own exp10 system for the bond of a plant and its
controller) and against a closed form.
"""

from __future__ import annotations

import pathlib
import shutil

import numpy as np
import pytest

from conftest import MSD, fmu_path
from cosim_helpers import (
    Comp, Conn, Result, assert_clean_error, assert_close, check_ok, lab_system, make_system_dir,
    run_cosim, ssd_xml, write_zip,
)
from reference_models import MSD_LAB, msd_step

NS_OSP = "http://opensimulationplatform.com/MSMI/OSPSystemStructure"
NS_OSP_MD = "http://opensimulationplatform.com/MSMI/OSPModelDescription"


def osp_xml(simulators: str, connections: str = "", functions: str = "", head: str | None = None) -> str:
    if head is None:
        head = ("<StartTime>0.0</StartTime>\n  <EndTime>1.5</EndTime>\n"
                "  <BaseStepSize>1e-3</BaseStepSize>\n  <Algorithm>fixedStep</Algorithm>")
    fn = f"  <Functions>\n{functions}\n  </Functions>\n" if functions else ""
    cn = f"  <Connections>\n{connections}\n  </Connections>\n" if connections else ""
    return (f'<?xml version="1.0" encoding="utf-8" ?>\n'
            f'<OspSystemStructure xmlns="{NS_OSP}" version="0.1">\n  {head}\n'
            f"  <Simulators>\n{simulators}\n  </Simulators>\n{fn}{cn}</OspSystemStructure>\n")


def simulator(name, source, initial: dict | None = None, step=None) -> str:
    st = f' stepSize="{step}"' if step is not None else ""
    if not initial:
        return f'    <Simulator name="{name}" source="{source}"{st}/>'
    rows = []
    for var, value in initial.items():
        kind = "Integer" if isinstance(value, int) else "Real"
        rows.append(f'        <InitialValue variable="{var}"><{kind} value="{value!r}"/></InitialValue>')
    body = "\n".join(rows)
    return (f'    <Simulator name="{name}" source="{source}"{st}>\n      <InitialValues>\n{body}\n'
            f"      </InitialValues>\n    </Simulator>")


def variable_connection(a, va, b, vb) -> str:
    return (f'    <VariableConnection>\n      <Variable simulator="{a}" name="{va}"/>\n'
            f'      <Variable simulator="{b}" name="{vb}"/>\n    </VariableConnection>')


def group_connection(a, ga, b, gb) -> str:
    return (f'    <VariableGroupConnection>\n      <VariableGroup simulator="{a}" name="{ga}"/>\n'
            f'      <VariableGroup simulator="{b}" name="{gb}"/>\n    </VariableGroupConnection>')


def osp_model_description(groups: str) -> str:
    return (f'<?xml version="1.0" encoding="utf-8" ?>\n<OspModelDescription xmlns="{NS_OSP_MD}" version="0.1">\n'
            f"  <VariableGroups>\n{groups}\n  </VariableGroups>\n</OspModelDescription>\n")


MSD_GROUPS = osp_model_description("""\
    <Generic name="base">
      <LinearDisplacement name="base position"><Variable ref="x_base"/></LinearDisplacement>
      <LinearVelocity name="base velocity"><Variable ref="v_base"/></LinearVelocity>
    </Generic>
    <Generic name="mass">
      <LinearDisplacement name="position"><Variable ref="x"/></LinearDisplacement>
      <LinearVelocity name="velocity"><Variable ref="v"/></LinearVelocity>
    </Generic>""")

# a pulse (a step at 0.2 s) through a LinearTransformation into m1's base; m1's position and
# velocity drive m2's base through a group connection (written m2 first: the direction comes
# from the causalities, as in libcosim)
PULSE = {"amplitude": 0.05, "period": 10.0, "startTime": 0.2}
FACTOR, OFFSET = 2.0, 0.01
CHAIN = osp_xml(
    "\n".join([
        simulator("m2", "fmus/MassSpringDamper.fmu"),
        simulator("m1", "fmus/MassSpringDamper.fmu", {"x0": OFFSET}, step="1e-3"),
        simulator("pulse", "fmus/Pulse.fmu", PULSE),
    ]),
    functions=f'    <LinearTransformation name="scale" factor="{FACTOR}" offset="{OFFSET}"/>',
    connections="\n".join([
        '    <SignalConnection>\n      <Variable simulator="pulse" name="y"/>\n'
        '      <Signal function="scale" name="in"/>\n    </SignalConnection>',
        '    <SignalConnection>\n      <Signal function="scale" name="out"/>\n'
        '      <Variable simulator="m1" name="x_base"/>\n    </SignalConnection>',
        group_connection("m2", "base", "m1", "mass"),
    ]),
)


@pytest.fixture()
def chain_dir(tmp_path):
    d = tmp_path / "msd-chain"
    (d / "fmus").mkdir(parents=True)
    for name in (MSD, "Pulse"):
        shutil.copy(fmu_path(name), d / "fmus")
    (d / "OspSystemStructure.xml").write_text(CHAIN)
    # beside the configuration (libcosim looks beside the FMU first, then there)
    (d / f"{MSD}_OspModelDescription.xml").write_text(MSD_GROUPS)
    return d


def chain_ssd(d: pathlib.Path) -> pathlib.Path:
    """The same system as an SSD, by hand."""
    msd, pulse = d / "fmus" / f"{MSD}.fmu", d / "fmus" / "Pulse.fmu"
    out = [("x", "output", "Real"), ("v", "output", "Real"), ("a", "output", "Real")]
    base = [("x_base", "input", "Real"), ("v_base", "input", "Real")]
    comps = [Comp("m2", msd, base + out, source="fmus/MassSpringDamper.fmu"),
             Comp("m1", msd, base + out, params={"x0": OFFSET}, source="fmus/MassSpringDamper.fmu"),
             Comp("pulse", pulse, [("y", "output", "Real")], params=PULSE, source="fmus/Pulse.fmu")]
    conns = [Conn("pulse", "y", "m1", "x_base", factor=FACTOR, offset=OFFSET),
             Conn("m1", "x", "m2", "x_base"), Conn("m1", "v", "m2", "v_base")]
    ssd = d / "by_hand.ssd"
    ssd.write_text(ssd_xml("by_hand", comps, conns, start_time=0.0, stop_time=1.5))
    return ssd


def assert_same_csv(a: Result, b: Result):
    assert sorted(a.columns) == sorted(b.columns)
    for c in ["time", *a.columns]:
        assert a.raw(c) == b.raw(c), f"{c} differs"


def test_osp_chain_equals_its_ssd_bit_for_bit_and_the_closed_form(chain_dir, tmp_path):
    out = tmp_path / "osp.csv"
    proc = check_ok(run_cosim(["run", chain_dir, "--output", out]))
    assert proc.stderr.strip() == "", proc.stderr  # no warnings: connectors are declared
    osp = Result(out)
    # the defaults come from the configuration: 0 .. 1.5 s at BaseStepSize 1e-3
    assert len(osp) == 1501 and osp.time[-1] == 1.5 and osp.time[1] == 1e-3
    ssd_out = tmp_path / "ssd.csv"
    check_ok(run_cosim(["run", chain_ssd(chain_dir), "--output", ssd_out, "--step-size", "1e-3"]))
    assert_same_csv(osp, Result(ssd_out))
    # m1 rests at its base (0.01) until the pulse: its base then steps by 2 * 0.05. Gauss-Seidel
    # hands m1 the pulse at the end of each step, so the step is seen one step early.
    t = osp.time
    ts = 0.2 - 1e-3
    x, v, _ = msd_step(t - ts, FACTOR * PULSE["amplitude"], **MSD_LAB)
    x = np.where(t >= ts, x, 0.0) + OFFSET
    assert_close(osp["m1.x"], x, 1e-7, "m1.x", t)
    assert_close(osp["m1.v"], np.where(t >= ts, v, 0.0), 1e-6, "m1.v", t)
    # the group connection: m2's base follows m1 (its x_base is m1.x of the same step)
    assert osp["m2.x"][0] == 0.0 and osp["m2.x"][-1] != 0.0


def test_osp_configuration_file_by_path_and_info(chain_dir, tmp_path):
    out = tmp_path / "f.csv"
    check_ok(run_cosim(["run", chain_dir / "OspSystemStructure.xml", "--output", out,
                        "--record", "m1.x", "--stop-time", "0.5"]))
    r = Result(out)
    assert r.columns == ["m1.x"] and r.time[-1] == 0.5
    info = check_ok(run_cosim(["info", chain_dir])).stdout
    assert "system msd-chain" in info, info  # named after its directory
    assert "default experiment: start 0, stop 1.5, base step 0.001" in info, info
    for line in ("m1.x -> m2.x_base", "m1.v -> m2.v_base", "pulse.y -> m1.x_base", "m1.x0 = 0.01"):
        assert line in info, info
    # the default result file is named after the system
    check_ok(run_cosim(["run", chain_dir, "--stop-time", "0.01"], cwd=tmp_path))
    assert (tmp_path / "msd-chain.csv").is_file()


# ------------------------------------------------------------------ a bond: plant <-> controller

PLANT_GROUPS = osp_model_description("""\
    <LinearMechanicalPort name="actuator port">
      <Force name="actuator force"><Variable ref="Fc"/></Force>
      <Generic name="state"><Variable ref="x1"/><Variable ref="x2"/><Variable ref="x3"/><Variable ref="x4"/></Generic>
    </LinearMechanicalPort>
    <Generic name="road contact"><Variable ref="zr"/><Variable ref="zr_dot"/></Generic>""")
CONTROLLER_GROUPS = osp_model_description("""\
    <LinearMechanicalPort name="suspension port">
      <Force name="force"><Variable ref="Fc"/></Force>
      <Generic name="measured state"><Variable ref="x1"/><Variable ref="x2"/><Variable ref="x3"/><Variable ref="x4"/></Generic>
    </LinearMechanicalPort>""")
ROAD_GROUPS = osp_model_description("""\
    <Generic name="surface"><Variable ref="zr"/><Variable ref="zr_dot"/></Generic>""")


def test_osp_bond_equals_the_lab_ssd_bit_for_bit(tmp_path):
    """Lab experiment 10 (the plant's actuator port bonded to the controller's: force one way,
    the four states the other) written as an OSP configuration equals systems/exp10's SSD."""
    d = tmp_path / "exp10"
    (d / "fmus").mkdir(parents=True)
    for name, groups in (("ActiveSuspension", PLANT_GROUPS), ("SuspensionController", CONTROLLER_GROUPS),
                         ("Road", ROAD_GROUPS), ("Constant", None)):
        shutil.copy(fmu_path(name), d / "fmus")
        if groups:  # beside the FMU
            (d / "fmus" / f"{name}_OspModelDescription.xml").write_text(groups)
    sims = "\n".join([
        simulator("speed", "fmus/Constant.fmu", {"k": 3.0}),
        simulator("road", "fmus/Road.fmu", {"profile": 4, "h0": 0.02, "L": 1.0, "s_start": 0.5}),
        simulator("passive", "fmus/ActiveSuspension.fmu"),
        simulator("active", "fmus/ActiveSuspension.fmu", step="0.001"),
        simulator("controller", "fmus/SuspensionController.fmu",
                  {"mode": 4, "q1": 100.0, "q2": 100.0, "q3": 100.0, "q4": 1.0, "R": 0.01}),
    ])
    conns = "\n".join([
        variable_connection("road", "v", "speed", "y"),  # input first: directed by causality
        group_connection("road", "surface", "passive", "road contact"),
        group_connection("active", "road contact", "road", "surface"),
        group_connection("controller", "suspension port", "active", "actuator port"),
    ])
    head = "<StartTime>0</StartTime>\n  <EndTime>2</EndTime>\n  <BaseStepSize>0.001</BaseStepSize>"
    (d / "OspSystemStructure.xml").write_text(osp_xml(sims, conns, head=head))
    osp_out, ssd_out = tmp_path / "osp.csv", tmp_path / "ssd.csv"
    check_ok(run_cosim(["run", d, "--output", osp_out]))
    check_ok(run_cosim(["run", lab_system("exp10_active_suspension"), "--output", ssd_out,
                        "--stop-time", "2", "--step-size", "0.001"]))
    osp, ssd = Result(osp_out), Result(ssd_out)
    assert len(osp) == 2001
    assert_same_csv(osp, ssd)
    # the controller acts: Fc = -K x with the LQR gains, and the active body moves less
    assert np.abs(osp["controller.Fc"]).max() > 0.1
    rms = lambda c: float(np.sqrt(np.mean(osp[c][500:] ** 2)))
    assert rms("active.acc_s") < 0.5 * rms("passive.acc_s")


# ------------------------------------------------------------------ bad OSP input

def bad_osp(tmp_path, text: str, groups: bool = True) -> pathlib.Path:
    d = tmp_path / "bad"
    (d / "fmus").mkdir(parents=True, exist_ok=True)
    for name in (MSD, "Pulse"):
        shutil.copy(fmu_path(name), d / "fmus")
    if groups:
        (d / f"{MSD}_OspModelDescription.xml").write_text(MSD_GROUPS)
    (d / "OspSystemStructure.xml").write_text(text)
    return d


TWO = "\n".join([simulator("m1", "fmus/MassSpringDamper.fmu"), simulator("m2", "fmus/MassSpringDamper.fmu")])


@pytest.mark.parametrize("text, groups, expected", [
    (osp_xml(TWO, variable_connection("m1", "x", "m3", "x_base")), True,
     ['OspSystemStructure.xml:', 'there is no simulator "m3"', "simulators: m1, m2"]),
    (osp_xml('    <Simulator name="m1"/>'), True,
     ['<Simulator name="m1">', 'missing the required attribute "source"']),
    (osp_xml(simulator("m1", "fmus/Missing.fmu")), True, ['source "fmus/Missing.fmu" not found']),
    (osp_xml(TWO, variable_connection("m1", "xx", "m2", "x_base")), True,
     ['simulator "m1" (MassSpringDamper) has no variable "xx"']),
    (osp_xml(TWO, variable_connection("m1", "x", "m2", "v")), True,
     ["m1.x (output) and m2.v (output)", "needs an output and an input"]),
    (osp_xml(TWO, group_connection("m1", "mass", "m2", "nothing")), True,
     ['simulator "m2" has no variable group "nothing"', "groups: base, base position"]),
    (osp_xml(TWO, group_connection("m1", "mass", "m2", "base position")), True,
     ["cannot connect the variable groups m1:mass and m2:base position: 2 nested groups against 0"]),
    (osp_xml(TWO, group_connection("m1", "mass", "m2", "base")), False,
     ['simulator "m1" has no variable groups', "MassSpringDamper_OspModelDescription.xml"]),
    (osp_xml(simulator("m1", "fmus/MassSpringDamper.fmu", {"nope": 1.0})), True,
     ['<InitialValue variable="nope">', 'has no variable "nope"']),
    (osp_xml(TWO, functions='    <Sum name="s" inputCount="2"/>'), True,
     ['<Sum> function "s" is not supported']),
    (osp_xml(TWO, head="<BaseStepSize>0</BaseStepSize>"), True, ["must be > 0"]),
    (osp_xml(TWO, head="<Algorithm>ecco</Algorithm>"), True, ["<Algorithm>ecco</Algorithm> is not supported"]),
    (osp_xml(TWO).replace("</Simulators>", "</Simulator>"), True, ["OspSystemStructure.xml:"]),
])
def test_bad_osp_configuration(tmp_path, text, groups, expected):
    d = bad_osp(tmp_path, text, groups)
    for args in (["run", d, "--output", tmp_path / "x.csv"], ["info", d]):
        proc = run_cosim(args)
        assert proc.returncode == 1
        assert_clean_error(proc, *expected)
    assert not (tmp_path / "x.csv").exists()


def test_bad_osp_error_names_the_line(tmp_path):
    d = bad_osp(tmp_path, osp_xml(TWO, variable_connection("m1", "x", "m3", "x_base")))
    line = assert_clean_error(run_cosim(["info", d / "OspSystemStructure.xml"]))
    text = (d / "OspSystemStructure.xml").read_text().splitlines()
    lineno = next(i for i, s in enumerate(text, 1) if 'simulator="m3"' in s)
    col = text[lineno - 1].index("<") + 1
    assert f"OspSystemStructure.xml:{lineno}:{col}:" in line, line


# ------------------------------------------------------------------ SSP variants

def variant_ssp(tmp_path) -> pathlib.Path:
    """An .ssp with two descriptions of a gain: SystemStructure.ssd (k = 2, system "base") and
    fast.ssd (k = 5, system "tuned")."""
    gain, const = fmu_path("Gain"), fmu_path("Constant")
    def system(name, k):
        comps = [Comp("c", const, [("y", "output", "Real")], params={"k": 3.0}),
                 Comp("g", gain, [("u", "input", "Real"), ("y", "output", "Real")], params={"k": k})]
        return ssd_xml(name, comps, [Conn("c", "y", "g", "u")], stop_time=0.1)
    return write_zip(tmp_path / "variants.ssp", {
        "SystemStructure.ssd": system("base", 2.0),
        "fast.ssd": system("tuned", 5.0),
        "resources/Gain.fmu": gain,
        "resources/Constant.fmu": const,
    })


@pytest.mark.parametrize("variant, k", [(None, 2.0), ("fast", 5.0), ("fast.ssd", 5.0), ("tuned", 5.0),
                                        ("SystemStructure", 2.0), ("base", 2.0)])
def test_variant_runs(tmp_path, variant, k):
    ssp = variant_ssp(tmp_path)
    out = tmp_path / "v.csv"
    extra = [] if variant is None else ["--variant", variant]
    check_ok(run_cosim(["run", ssp, "--output", out, *extra]))
    r = Result(out)
    assert r.time[-1] == pytest.approx(0.1)
    assert set(r["g.y"]) == {3.0 * k}  # y = k u, u = 3


def test_info_lists_variants(tmp_path):
    ssp = variant_ssp(tmp_path)
    info = check_ok(run_cosim(["info", ssp])).stdout
    assert "variants (2; choose with --variant NAME):" in info, info
    assert 'SystemStructure.ssd (system "base")  (this one)' in info, info
    assert 'fast.ssd (system "tuned")' in info, info
    info = check_ok(run_cosim(["info", ssp, "--variant", "tuned"])).stdout
    assert info.startswith("system tuned"), info
    assert 'fast.ssd (system "tuned")  (this one)' in info, info
    assert "g.k = 5" in info, info


def test_variants_of_a_directory(tmp_path):
    gain, const = fmu_path("Gain"), fmu_path("Constant")
    comps = [Comp("c", const, [("y", "output", "Real")]),
             Comp("g", gain, [("u", "input", "Real"), ("y", "output", "Real")], params={"k": 7.0})]
    make_system_dir(tmp_path / "sys", comps, [Conn("c", "y", "g", "u")])
    make_system_dir(tmp_path / "sys", comps[:1], ssd_name="only_c.ssd")
    out = tmp_path / "d.csv"
    check_ok(run_cosim(["run", tmp_path / "sys", "--variant", "only_c", "--output", out]))
    assert Result(out).columns == ["c.y"]


def test_unknown_variant(tmp_path):
    ssp = variant_ssp(tmp_path)
    for cmd in ("run", "info"):
        proc = run_cosim([cmd, ssp, "--variant", "slow"])
        assert proc.returncode == 1
        assert_clean_error(proc, 'has no variant "slow"',
                           'variants: SystemStructure.ssd (system "base"), fast.ssd (system "tuned")')


def test_variant_of_a_bare_ssd_is_refused(tmp_path):
    ssd = make_system_dir(tmp_path, [Comp("c", fmu_path("Constant"), [("y", "output", "Real")])],
                          ssd_name="one.ssd")
    proc = run_cosim(["run", ssd, "--variant", "x"])
    assert proc.returncode == 1
    assert_clean_error(proc, "is a single system description")


def test_archive_without_default_names_its_variants(tmp_path):
    comps = [Comp("c", fmu_path("Constant"), [("y", "output", "Real")])]
    ssp = write_zip(tmp_path / "nodefault.ssp", {"a.ssd": ssd_xml("a", comps),
                                                  "resources/Constant.fmu": fmu_path("Constant")})
    proc = run_cosim(["run", ssp])
    assert proc.returncode == 1
    assert_clean_error(proc, "has no SystemStructure.ssd", 'a.ssd (system "a")', "--variant")
    check_ok(run_cosim(["run", ssp, "--variant", "a", "--output", tmp_path / "a.csv"]))


def test_osp_demo_case_layout(tmp_path):
    """As OSP's demo cases lay it out: config/OspSystemStructure.xml with the model descriptions
    beside it, the FMUs in ../fmus/."""
    (tmp_path / "case" / "fmus").mkdir(parents=True)
    config = tmp_path / "case" / "config"
    config.mkdir()
    for name in (MSD, "Pulse"):
        shutil.copy(fmu_path(name), tmp_path / "case" / "fmus")
    (config / "OspSystemStructure.xml").write_text(CHAIN.replace('source="fmus/', 'source="../fmus/'))
    (config / f"{MSD}_OspModelDescription.xml").write_text(MSD_GROUPS)
    out = tmp_path / "case.csv"
    check_ok(run_cosim(["run", config, "--output", out]))
    r = Result(out)
    assert len(r) == 1501 and "m2.x" in r.columns and r["m2.x"][-1] != 0.0
