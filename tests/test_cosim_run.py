"""`cosim run SYSTEM` on small SSP 1.0 systems built in the tests, against independent
references:

- Jacobi vs `fmpy.ssp.simulation.simulate_ssp` (fmpy's master is a Jacobi scheme: connector
  values start at 0.0, its row labelled t holds the values after the step t -> t+h, so fmpy
  row i <-> cosim row i+1; it ignores parameter bindings and transformations, so those
  systems use defaults and sources whose initial outputs are 0),
- Gauss-Seidel vs the consumer FMU simulated alone by `fmpy.simulate_fmu` with an input
  table holding the source's values at t+h (the source steps first in the macro step),
- closed forms (the Ramp source y = a*t, the Gain y = k*u, Counter sums).

Third-party FMUs (pythonfmu, tests/third_party_fmus/): Ramp (outputs ramp = a*t,
sine = amp*sin(omega*t), ramp_mm = 1000*a*t; a=0.05, amp=0.01, omega=10; all 0 after
initialization), Gain (y = k*u, k=2, direct feedthrough), Counter, Failing, Stopper.
"""

from __future__ import annotations

import math
import pathlib
import re
import tempfile

import fmpy
import numpy as np
import pytest
from fmpy.ssp.simulation import simulate_ssp

from conftest import MSD, QC, SYSTEM_TMPDIR, fmu_path
from cosim_helpers import (
    Comp, Conn, Result, assert_close, assert_equal, assert_no_panic, check_ok, describe, grid,
    make_ssp, make_system_dir, repack_fmu, run_cosim, ssv_xml, stderr_lines, structured,
)

TOL = 1e-9
A, AMP, OMEGA, K = 0.05, 0.01, 10.0, 2.0  # Ramp and Gain defaults
QC_OUT = ["zs", "zu", "vs", "vu", "acc_s", "acc_u", "susp_travel", "tyre_defl", "F_tyre"]
QC_FEEDTHROUGH = ["acc_u", "tyre_defl", "F_tyre"]  # depend on zr / zr_dot (ModelStructure)
QC_STATE = [n for n in QC_OUT if n not in QC_FEEDTHROUGH]
QC_STATIC_LOAD = (208.0 + 28.0) * 9.81


def zero(t):
    return 0.0


def run_system(tmp_path, system, *extra, stop=1.0, h=1e-3, interval=None, algorithm=None, name="out"):
    out = tmp_path / f"{name}.csv"
    args = ["run", system, "--stop-time", repr(stop), "--step-size", repr(h), "--output", out]
    if interval is not None:
        args += ["--output-interval", repr(interval)]
    if algorithm is not None:
        args += ["--algorithm", algorithm]
    args += list(extra)
    check_ok(run_cosim(args, cwd=tmp_path))
    return Result(out)


def gs_reference(fmu, stop, h, inputs: dict, start_values=None):
    """The consumer alone in fmpy; inputs: name -> f(t) giving the value it must see over the
    step [t, t+h] (for Gauss-Seidel: the source's output at t+h)."""
    t = grid(0.0, stop, h)
    names = list(inputs)
    rows = [(ti, *[inputs[n](ti) for n in names]) for ti in t]
    return fmpy.simulate_fmu(str(fmu), stop_time=stop, output_interval=h, input=structured(names, rows),
                             start_values=start_values or {})


NO_FEEDTHROUGH = set(QC_STATE) | {"x", "v"}  # QuarterCar / MassSpringDamper outputs independent of inputs


def check_against(res: Result, instance: str, ref, names, tol=TOL):
    """All rows from row 1 on; row 0 (after initialization) only for outputs without direct
    feedthrough: the reference's input table cannot hold both the initially propagated value
    and the value of the first step at t=0."""
    assert len(res) == len(ref), f"cosim wrote {len(res)} rows, the reference has {len(ref)}"
    t = ref["time"]
    assert_close(res.time, t, 1e-12, "time")
    for n in names:
        rows = slice(0, None) if n in NO_FEEDTHROUGH else slice(1, None)
        assert_close(res[f"{instance}.{n}"][rows], ref[n][rows], tol, f"{instance}.{n}", t[rows])


def qc_initial_row(res: Result, instance="q"):
    """Row 0 = state after initialization: everything at equilibrium, road at 0."""
    for n in QC_OUT:
        expected = QC_STATIC_LOAD if n == "F_tyre" else 0.0
        assert abs(res[f"{instance}.{n}"][0] - expected) <= 1e-9, f"{instance}.{n} at t=0: {res[f'{instance}.{n}'][0]}"


def q_comp(fmu, name="q", outputs=QC_OUT, **kw):
    return Comp(name, fmu, [("zr", "input", "Real")] + [(n, "output", "Real") for n in outputs], **kw)


def ramp_comp(fmu, name="ramp", outputs=("ramp",), **kw):
    return Comp(name, fmu, [(n, "output", "Real") for n in outputs], **kw)


def gain_comp(fmu, name="gain", **kw):
    return Comp(name, fmu, [("u", "input", "Real"), ("y", "output", "Real")], **kw)


def chain_system(tmp_path, tp_fmus, name="chain", gain_params=None, q_params=None, q_ssv=None, extra=None, **kw):
    """ramp.ramp -> gain.u, gain.y -> q.zr; listed in reverse dependency order on purpose."""
    comps = [q_comp(fmu_path(QC), params=q_params, ssv=q_ssv), gain_comp(tp_fmus["Gain"], params=gain_params),
             ramp_comp(tp_fmus["Ramp"])]
    conns = [Conn("ramp", "ramp", "gain", "u"), Conn("gain", "y", "q", "zr")]
    return make_ssp(tmp_path / f"{name}.ssp", comps, conns, extra=extra, **kw)


# ------------------------------------------------------------------ Gauss-Seidel vs references

@pytest.mark.parametrize("algorithm", [None, "gauss-seidel"], ids=["default", "gauss-seidel"])
def test_gauss_seidel_chain(cosim, tp_fmus, tmp_path, algorithm):
    h, stop = 1e-3, 1.0
    res = run_system(tmp_path, chain_system(tmp_path, tp_fmus), stop=stop, h=h, algorithm=algorithm)
    t = grid(0.0, stop, h)
    assert_close(res["ramp.ramp"], A * t, 1e-12, "ramp.ramp = a*t", t)
    # the Gain steps after the Ramp: its input is the ramp's value at t+h already
    assert_close(res["gain.y"], K * A * t, 1e-12, "gain.y = k*a*t", t)
    ref = gs_reference(fmu_path(QC), stop, h, {"zr_dot": zero, "zr": lambda ti: K * A * (ti + h)})
    check_against(res, "q", ref, QC_OUT)
    qc_initial_row(res)


def test_gauss_seidel_three_instances_of_one_fmu(cosim, tp_fmus, tmp_path):
    """Three MassSpringDampers with different c (two inline bindings, one external .ssv) on one
    sine source: each matches its own fmpy run."""
    h, stop = 1 / 512, 1.0
    cs = {"m1": 500.0, "m2": 2000.0, "m3": 6908.99}
    msd = fmu_path(MSD)
    conn = [("x_base", "input", "Real"), ("x", "output", "Real"), ("v", "output", "Real"), ("a", "output", "Real")]
    comps = [Comp("m1", msd, conn, params={"c": cs["m1"]}), Comp("m2", msd, conn, params={"c": cs["m2"]}),
             Comp("m3", msd, conn, ssv="resources/m3.ssv"), ramp_comp(tp_fmus["Ramp"], outputs=("sine",))]
    conns = [Conn("ramp", "sine", m, "x_base") for m in cs]
    ssp = make_ssp(tmp_path / "three.ssp", comps, conns, extra={"resources/m3.ssv": ssv_xml({"c": cs["m3"]})})
    res = run_system(tmp_path, ssp, stop=stop, h=h)
    for m, c in cs.items():
        x_base = {"v_base": zero, "x_base": lambda ti: AMP * math.sin(OMEGA * (ti + h))}
        ref = gs_reference(msd, stop, h, x_base, {"c": c})
        check_against(res, m, ref, ["x", "v", "a"])
        for n in ("x", "v", "a"):
            assert res[f"{m}.{n}"][0] == 0.0
    # the three really differ (the bindings took effect)
    assert np.max(np.abs(res["m1.x"] - res["m3.x"])) > 1e-4


def feedback_reference(fmu, h, n, k, zs0):
    """QuarterCar stepped by hand through fmpy's FMU2Slave with the road fed back from the
    body, sample-and-hold: zr over [t, t+h] = k * zs(t); zr = k * zs0 before initialization ends."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipdir = extract(str(fmu))
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="q")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.setReal([vr["zs0"]], [zs0])
    s.enterInitializationMode()
    s.setReal([vr["zr"]], [k * zs0])
    s.exitInitializationMode()
    out = [vr[n_] for n_ in QC_OUT]
    rows = [s.getReal(out)]
    for i in range(n):
        s.setReal([vr["zr"]], [k * s.getReal([vr["zs"]])[0]])
        s.doStep(currentCommunicationPoint=i * h, communicationStepSize=h)
        rows.append(s.getReal(out))
    s.terminate()
    s.freeInstance()
    return {name: np.array([r[j] for r in rows]) for j, name in enumerate(QC_OUT)}


def test_feedback_loop_through_non_feedthrough_output(cosim, tp_fmus, tmp_path):
    """q.zs -> gain.u, gain.y -> q.zr: a cycle of instances, but no algebraic loop (zs has no
    feedthrough from zr). Whatever order breaks the cycle, q sees zr = k*zs(t) over each step."""
    h, n, k, zs0 = 1e-3, 500, -1.5, 0.05
    comps = [Comp("q", fmu_path(QC), [("zr", "input", "Real")] + [(m, "output", "Real") for m in QC_OUT],
                  params={"zs0": zs0}),
             Comp("gain", tp_fmus["Gain"], [("u", "input", "Real"), ("y", "output", "Real")], params={"k": k})]
    conns = [Conn("q", "zs", "gain", "u"), Conn("gain", "y", "q", "zr")]
    ssp = make_ssp(tmp_path / "loop.ssp", comps, conns)
    res = run_system(tmp_path, ssp, stop=n * h, h=h)
    ref = feedback_reference(fmu_path(QC), h, n, k, zs0)
    t = grid(0.0, n * h, h)
    for m in QC_OUT:
        assert_close(res[f"q.{m}"], ref[m], TOL, f"q.{m}", t)
    assert abs(res["q.zs"][-1] - zs0) > 1e-3, "the loop should move the body"
    # gain.y is k*zs at t+h (q stepped first) or at t (gain first): one of the two throughout
    y, zs = res["gain.y"], res["q.zs"]
    after, before = np.allclose(y[1:], k * zs[1:], atol=1e-12), np.allclose(y[1:], k * zs[:-1], atol=1e-12)
    assert after or before, "gain.y is neither k*zs(t+h) nor k*zs(t)"
    assert y[0] == pytest.approx(k * zs0, abs=1e-15), "initialization: gain.u = zs0 propagated"


def test_algebraic_loop_does_not_hang_or_panic(cosim, tp_fmus, tmp_path):
    """g1.y -> g2.u, g2.y -> g1.u, both direct feedthrough: an algebraic loop. Not specified
    beyond this: cosim must end by itself, either with a clean one-line error or a result."""
    comps = [gain_comp(tp_fmus["Gain"], "g1"), gain_comp(tp_fmus["Gain"], "g2")]
    ssp = make_ssp(tmp_path / "alg.ssp", comps, [Conn("g1", "y", "g2", "u"), Conn("g2", "y", "g1", "u")])
    proc = run_cosim(["run", ssp, "--stop-time", "0.01", "--step-size", "0.001", "--output", tmp_path / "o.csv"],
                     cwd=tmp_path, timeout=60)
    assert_no_panic(proc)
    if proc.returncode != 0:
        lines = stderr_lines(proc)
        assert len(lines) == 1 and lines[0].startswith("error:"), describe(proc)


# ------------------------------------------------------------------ Jacobi vs fmpy's simulate_ssp

def jacobi_system(tmp_path, tp_fmus):
    comps = [ramp_comp(tp_fmus["Ramp"], outputs=("ramp", "sine")), gain_comp(tp_fmus["Gain"]),
             q_comp(fmu_path(QC)),
             Comp("m", fmu_path(MSD), [("x_base", "input", "Real"), ("x", "output", "Real"),
                                        ("v", "output", "Real"), ("a", "output", "Real")])]
    conns = [Conn("ramp", "ramp", "gain", "u"), Conn("gain", "y", "q", "zr"), Conn("ramp", "sine", "m", "x_base")]
    return make_ssp(tmp_path / "jacobi.ssp", comps, conns)


JACOBI_STATE = ["ramp.ramp", "ramp.sine"] + [f"q.{n}" for n in QC_STATE] + ["m.x", "m.v"]
JACOBI_FEEDTHROUGH = ["gain.y"] + [f"q.{n}" for n in QC_FEEDTHROUGH] + ["m.a"]


@pytest.fixture
def jacobi_pair(cosim, tp_fmus, tmp_path):
    h, stop = 1 / 512, 1.0  # binary step: fmpy's accumulated time hits stop exactly
    ssp = jacobi_system(tmp_path, tp_fmus)
    res = run_system(tmp_path, ssp, stop=stop, h=h, algorithm="jacobi")
    ref = simulate_ssp(str(ssp), stop_time=stop, step_size=h)
    assert len(ref) == 512
    assert len(res) == len(ref) + 1, f"cosim wrote {len(res)} rows, expected {len(ref) + 1}"
    return res, ref


@pytest.mark.parametrize("columns", [JACOBI_STATE, JACOBI_FEEDTHROUGH], ids=["states", "feedthrough-outputs"])
def test_jacobi_matches_fmpy_simulate_ssp(jacobi_pair, columns):
    res, ref = jacobi_pair
    t_after = ref["time"] + 1 / 512  # fmpy's row "t" holds the values at t+h
    assert_close(res.time[1:], t_after, 1e-12, "time")
    for col in columns:
        assert_close(res[col][1:], ref[col], TOL, col, t_after)


def test_jacobi_initial_row(jacobi_pair):
    res, _ = jacobi_pair
    qc_initial_row(res)
    for col in ("ramp.ramp", "ramp.sine", "gain.y", "m.x", "m.v", "m.a"):
        assert res[col][0] == 0.0, f"{col} at t=0: {res[col][0]}"


def test_jacobi_integer_boolean_connections_match_fmpy(cosim, tp_fmus, tmp_path):
    """c1.count -> c2.bump (Integer), c1.flag -> c2.enable (Boolean); plus the String output."""
    h, stop = 1 / 64, 1.0
    counter = tp_fmus["Counter"]
    comps = [Comp("c1", counter, [("count", "output", "Integer"), ("flag", "output", "Boolean")]),
             Comp("c2", counter, [("bump", "input", "Integer"), ("enable", "input", "Boolean"),
                                  ("count", "output", "Integer"), ("flag", "output", "Boolean")])]
    conns = [Conn("c1", "count", "c2", "bump"), Conn("c1", "flag", "c2", "enable")]
    ssp = make_ssp(tmp_path / "counters.ssp", comps, conns)
    res = run_system(tmp_path, ssp, stop=stop, h=h, algorithm="jacobi")
    ref = simulate_ssp(str(ssp), stop_time=stop, step_size=h)
    t = ref["time"] + h
    for col in ("c1.count", "c2.count"):
        assert_equal([int(v) for v in res.raw(col)[1:]], ref[col].tolist(), col, t)
    for col in ("c1.flag", "c2.flag"):
        raw = res.raw(col)
        assert set(raw) <= {"0", "1"}, f"{col}: Booleans must be written 0/1"
        assert_equal([v == "1" for v in raw[1:]], ref[col].tolist(), col, t)
    assert_equal(res.raw("c1.message"), ['hello, "world"'] * len(res), "c1.message")


def test_gauss_seidel_integer_boolean_connections(cosim, tp_fmus, tmp_path):
    h, stop = 1 / 64, 1.0
    counter = tp_fmus["Counter"]
    comps = [Comp("c2", counter, [("bump", "input", "Integer"), ("enable", "input", "Boolean"),
                                  ("count", "output", "Integer")]),
             Comp("c1", counter, [("count", "output", "Integer"), ("flag", "output", "Boolean")])]
    conns = [Conn("c1", "count", "c2", "bump"), Conn("c1", "flag", "c2", "enable")]
    res = run_system(tmp_path, make_ssp(tmp_path / "counters.ssp", comps, conns), stop=stop, h=h)
    # hand computation: c1 steps first (count1 += 1, flag1 toggles), c2 sees the new values
    c1, f1, c2 = [0], [False], [0]
    for _ in range(int(stop / h)):
        c1.append(c1[-1] + 1)
        f1.append(not f1[-1])
        c2.append(c2[-1] + (1 + c1[-1] if f1[-1] else 0))
    assert_equal([int(v) for v in res.raw("c1.count")], c1, "c1.count")
    assert_equal([int(v) for v in res.raw("c2.count")], c2, "c2.count")
    assert_equal([v == "1" for v in res.raw("c1.flag")], f1, "c1.flag")


# ------------------------------------------------------------------ transformations, units, initialization

@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_linear_transformation(cosim, tp_fmus, tmp_path, algorithm):
    h, stop, f, o = 1e-3, 0.5, 2.5, 0.1
    comps = [gain_comp(tp_fmus["Gain"]), ramp_comp(tp_fmus["Ramp"])]
    ssp = make_ssp(tmp_path / "lt.ssp", comps, [Conn("ramp", "ramp", "gain", "u", factor=f, offset=o)])
    res = run_system(tmp_path, ssp, stop=stop, h=h, algorithm=algorithm)
    t = grid(0.0, stop, h)
    seen = t if algorithm == "gauss-seidel" else np.concatenate([[0.0], t[:-1]])  # Jacobi: source at t
    assert_close(res["gain.y"], K * (f * A * seen + o), 1e-12, "gain.y = k*(f*ramp + o)", t)
    assert res["gain.y"][0] == pytest.approx(K * o, abs=1e-15), "row 0: initialization propagated f*0 + o"


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_initialization_propagates_through_feedthrough_chain(cosim, tp_fmus, tmp_path, algorithm):
    """ramp -(f=2.5, o=0.1)-> g1 -> g2, listed as g2, g1, ramp: the initial outputs must be
    propagated in dependency order (g2.u = g1.y(init) = k*o) before initialization ends."""
    h, stop, f, o = 1e-3, 0.2, 2.5, 0.1
    comps = [gain_comp(tp_fmus["Gain"], "g2"), gain_comp(tp_fmus["Gain"], "g1"), ramp_comp(tp_fmus["Ramp"])]
    conns = [Conn("ramp", "ramp", "g1", "u", factor=f, offset=o), Conn("g1", "y", "g2", "u")]
    res = run_system(tmp_path, make_ssp(tmp_path / "init.ssp", comps, conns), stop=stop, h=h, algorithm=algorithm)
    t = grid(0.0, stop, h)
    if algorithm == "gauss-seidel":
        g1 = K * (f * A * t + o)
        g2 = K * g1
    else:
        g1 = K * (f * A * np.concatenate([[0.0], t[:-1]]) + o)
        g2 = K * np.concatenate([[g1[0]], g1[:-1]])
    assert res["g1.y"][0] == pytest.approx(K * o, abs=1e-15)
    assert res["g2.y"][0] == pytest.approx(K * K * o, abs=1e-15), "g2 did not see g1's initial output"
    assert_close(res["g1.y"], g1, 1e-12, "g1.y", t)
    assert_close(res["g2.y"], g2, 1e-12, "g2.y", t)


def test_unit_conversion_mm_to_m(cosim, tp_fmus, tmp_path):
    h, stop = 1e-3, 0.5
    comps = [Comp("gain", tp_fmus["Gain"], [("u", "input", "Real", "m"), ("y", "output", "Real")]),
             Comp("ramp", tp_fmus["Ramp"], [("ramp_mm", "output", "Real", "mm")])]
    units = {"mm": {"m": 1, "factor": 0.001}, "m": {"m": 1}}
    ssp = make_ssp(tmp_path / "units.ssp", comps, [Conn("ramp", "ramp_mm", "gain", "u")], units=units)
    res = run_system(tmp_path, ssp, stop=stop, h=h)
    t = grid(0.0, stop, h)
    assert_close(res["ramp.ramp_mm"], 1000 * A * t, 1e-9, "ramp.ramp_mm (mm)", t)
    assert_close(res["gain.y"], K * A * t, 1e-12, "gain.y = k * ramp_mm / 1000", t)


def test_unit_conversion_into_quarter_car(cosim, tp_fmus, tmp_path):
    h, stop = 1e-3, 1.0
    comps = [Comp("q", fmu_path(QC), [("zr", "input", "Real", "m")] + [(n, "output", "Real") for n in QC_OUT]),
             Comp("ramp", tp_fmus["Ramp"], [("ramp_mm", "output", "Real", "mm")])]
    units = {"mm": {"m": 1, "factor": 0.001}, "m": {"m": 1}}
    ssp = make_ssp(tmp_path / "units_q.ssp", comps, [Conn("ramp", "ramp_mm", "q", "zr")], units=units)
    res = run_system(tmp_path, ssp, stop=stop, h=h)
    ref = gs_reference(fmu_path(QC), stop, h, {"zr_dot": zero, "zr": lambda ti: A * (ti + h)})
    check_against(res, "q", ref, QC_OUT)


def ramp_with_mm_unit(tp_fmus, dest):
    """The Ramp FMU with its modelDescription declaring ramp_mm in mm (UnitDefinitions)."""
    def edit(xml: bytes) -> bytes:
        text = xml.decode()
        text, n1 = re.subn(r"(<CoSimulation\b[^>]*/>)",
                           r'\1<UnitDefinitions><Unit name="mm"><BaseUnit m="1" factor="0.001"/></Unit>'
                           r"</UnitDefinitions>", text, count=1)
        text, n2 = re.subn(r'(<ScalarVariable name="ramp_mm"[^>]*>\s*<Real)', r'\1 unit="mm"', text, count=1)
        assert n1 == n2 == 1
        return text.encode()
    fmu = repack_fmu(tp_fmus["Ramp"], dest, replace={"modelDescription.xml": edit})
    md = fmpy.read_model_description(str(fmu))  # still valid FMI 2.0
    assert next(v for v in md.modelVariables if v.name == "ramp_mm").unit == "mm"
    return fmu


def test_unit_conversion_from_model_descriptions(cosim, tp_fmus, tmp_path):
    """No units in the SSD: the source's unit (mm) and the input's (m) come from the FMUs'
    UnitDefinitions, and the value is converted on the connection."""
    h, stop = 1e-3, 1.0
    (tmp_path / "fmu").mkdir()
    ramp = ramp_with_mm_unit(tp_fmus, tmp_path / "fmu" / "Ramp.fmu")
    comps = [Comp("q", fmu_path(QC), [("zr", "input")] + [(n, "output") for n in QC_OUT]),
             Comp("ramp", ramp, [("ramp_mm", "output")])]
    ssp = make_ssp(tmp_path / "md_units.ssp", comps, [Conn("ramp", "ramp_mm", "q", "zr")])
    res = run_system(tmp_path, ssp, stop=stop, h=h)
    ref = gs_reference(fmu_path(QC), stop, h, {"zr_dot": zero, "zr": lambda ti: A * (ti + h)})
    check_against(res, "q", ref, QC_OUT)


# ------------------------------------------------------------------ parameters

def test_parameter_bindings_inline_and_external(cosim, tp_fmus, tmp_path):
    h, stop, k, ms = 1e-3, 1.0, 4.0, 300.0
    ssp = chain_system(tmp_path, tp_fmus, gain_params={"k": k}, q_ssv="resources/q.ssv",
                       extra={"resources/q.ssv": ssv_xml({"ms": ms}, name="q")})
    res = run_system(tmp_path, ssp, stop=stop, h=h)
    t = grid(0.0, stop, h)
    assert_close(res["gain.y"], k * A * t, 1e-12, "gain.y with k bound inline", t)
    ref = gs_reference(fmu_path(QC), stop, h, {"zr_dot": zero, "zr": lambda ti: k * A * (ti + h)}, {"ms": ms})
    check_against(res, "q", ref, QC_OUT)
    default = gs_reference(fmu_path(QC), stop, h, {"zr_dot": zero, "zr": lambda ti: k * A * (ti + h)})
    assert np.max(np.abs(res["q.zs"] - default["zs"])) > 1e-5, "ms binding had no effect"


def test_parameter_binding_on_the_system(cosim, tp_fmus, tmp_path):
    """A system-level binding names parameters hierarchically: <component>.<variable>."""
    h, stop, k, ms = 1e-3, 1.0, 3.0, 260.0
    ssp = chain_system(tmp_path, tp_fmus, system_params={"gain.k": k, "q.ms": ms})
    res = run_system(tmp_path, ssp, stop=stop, h=h)
    t = grid(0.0, stop, h)
    assert_close(res["gain.y"], k * A * t, 1e-12, "gain.y with k bound on the system", t)
    ref = gs_reference(fmu_path(QC), stop, h, {"zr_dot": zero, "zr": lambda ti: k * A * (ti + h)}, {"ms": ms})
    check_against(res, "q", ref, QC_OUT)


def test_set_overrides_bindings_and_defaults(cosim, tp_fmus, tmp_path):
    h, stop = 1e-3, 1.0
    ssp = chain_system(tmp_path, tp_fmus, gain_params={"k": 4.0}, q_ssv="resources/q.ssv",
                       extra={"resources/q.ssv": ssv_xml({"ms": 300.0})})
    res = run_system(tmp_path, ssp, "--set", "gain.k=5", "--set", "q.ms=350", "--set", "ramp.a=0.08",
                     stop=stop, h=h)
    t = grid(0.0, stop, h)
    assert_close(res["ramp.ramp"], 0.08 * t, 1e-12, "ramp.ramp with a=0.08", t)
    assert_close(res["gain.y"], 5 * 0.08 * t, 1e-12, "gain.y with k=5", t)
    ref = gs_reference(fmu_path(QC), stop, h, {"zr_dot": zero, "zr": lambda ti: 5 * 0.08 * (ti + h)}, {"ms": 350.0})
    check_against(res, "q", ref, QC_OUT)


def gain_ramp_system(tmp_path, tp_fmus, name="gr", gain_params=None, gain_ssv=None, extra=None, **kw):
    comps = [gain_comp(tp_fmus["Gain"], params=gain_params, ssv=gain_ssv), ramp_comp(tp_fmus["Ramp"])]
    return make_ssp(tmp_path / f"{name}.ssp", comps, [Conn("ramp", "ramp", "gain", "u")], extra=extra, **kw)


@pytest.mark.parametrize("case", ["system-over-component", "later-over-earlier"])
def test_parameter_binding_precedence(cosim, tp_fmus, tmp_path, case):
    """SSP 1.0 (ParameterBinding): bindings at a higher hierarchy level take precedence;
    on one level, a binding later in the element order takes priority over an earlier one."""
    if case == "system-over-component":
        ssp = gain_ramp_system(tmp_path, tp_fmus, gain_params={"k": 4.0}, system_params={"gain.k": 3.0})
        k = 3.0
    else:  # the .ssv binding is written before the inline one
        ssp = gain_ramp_system(tmp_path, tp_fmus, gain_ssv="resources/g.ssv", gain_params={"k": 6.0},
                               extra={"resources/g.ssv": ssv_xml({"k": 4.0})})
        k = 6.0
    res = run_system(tmp_path, ssp, stop=0.1, h=1e-3)
    t = grid(0.0, 0.1, 1e-3)
    assert_close(res["gain.y"], k * A * t, 1e-12, f"gain.y with k={k}", t)


def test_parameter_binding_unknown_name_is_ignored(cosim, tp_fmus, tmp_path):
    """SSP 1.0: names in a parameter source that match no variable 'are ignored'."""
    ssp = gain_ramp_system(tmp_path, tp_fmus, gain_params={"k": 4.0, "no_such_parameter": 1.0})
    res = run_system(tmp_path, ssp, stop=0.1, h=1e-3)
    t = grid(0.0, 0.1, 1e-3)
    assert_close(res["gain.y"], 4.0 * A * t, 1e-12, "gain.y with k=4", t)


def test_typed_parameter_bindings_and_set(cosim, tp_fmus, tmp_path):
    """Integer / Boolean / String values from a binding and from --set."""
    h, n = 1 / 64, 16
    counter = tp_fmus["Counter"]
    comps = [Comp("c", counter, [("count", "output", "Integer")],
                  params={"increment": 2, "count0": 7, "label": "bound, \"quoted\""}),
             Comp("d", counter, [("count", "output", "Integer")], params={"enable": False, "count0": 3})]
    ssp = make_ssp(tmp_path / "typed.ssp", comps)
    res = run_system(tmp_path, ssp, stop=n * h, h=h)
    assert_equal([int(v) for v in res.raw("c.count")], [7 + 2 * i for i in range(n + 1)], "c.count")
    assert_equal([int(v) for v in res.raw("d.count")], [3] * (n + 1), "d.count (enable=false)")
    assert_equal(res.raw("c.message"), ['bound, "quoted"'] * (n + 1), "c.message")
    res = run_system(tmp_path, ssp, "--set", "c.increment=5", "--set", "c.label=set by cli", "--set", "d.enable=true",
                     stop=n * h, h=h, name="typed_set")
    assert_equal([int(v) for v in res.raw("c.count")], [7 + 5 * i for i in range(n + 1)], "c.count (--set)")
    assert_equal([int(v) for v in res.raw("d.count")], [3 + i for i in range(n + 1)], "d.count (--set enable)")
    assert_equal(res.raw("c.message"), ["set by cli"] * (n + 1), "c.message (--set)")


# ------------------------------------------------------------------ CLI options of run

def test_record_patterns(cosim, tp_fmus, tmp_path):
    h, stop = 1e-3, 0.5
    res = run_system(tmp_path, chain_system(tmp_path, tp_fmus), "--record", "q.acc_*", "--record", "ramp.r*",
                     stop=stop, h=h)
    assert res.header[0] == "time"
    assert set(res.columns) == {"q.acc_s", "q.acc_u", "ramp.ramp", "ramp.ramp_mm"}, res.header
    t = grid(0.0, stop, h)
    assert_close(res["ramp.ramp_mm"], 1000 * A * t, 1e-9, "ramp.ramp_mm", t)
    ref = gs_reference(fmu_path(QC), stop, h, {"zr_dot": zero, "zr": lambda ti: K * A * (ti + h)})
    check_against(res, "q", ref, ["acc_s", "acc_u"])


def test_records_all_outputs_by_default(cosim, tp_fmus, tmp_path):
    res = run_system(tmp_path, chain_system(tmp_path, tp_fmus), stop=0.01, h=1e-3)
    expected = {f"q.{n}" for n in QC_OUT} | {"gain.y"} | {f"ramp.{n}" for n in ("ramp", "sine", "ramp_mm")}
    assert set(res.columns) == expected, res.header


def test_output_interval_every_10th_step(cosim, tp_fmus, tmp_path):
    h, stop = 1e-3, 0.5
    res = run_system(tmp_path, chain_system(tmp_path, tp_fmus), stop=stop, h=h, interval=10 * h)
    ref = gs_reference(fmu_path(QC), stop, h, {"zr_dot": zero, "zr": lambda ti: K * A * (ti + h)})[::10]
    assert len(ref) == 51
    check_against(res, "q", ref, QC_OUT)
    assert_close(res["ramp.ramp"], A * ref["time"], 1e-12, "ramp.ramp", ref["time"])


def test_step_size_and_stop_time(cosim, tp_fmus, tmp_path):
    h, stop = 0.004, 0.6
    res = run_system(tmp_path, chain_system(tmp_path, tp_fmus), stop=stop, h=h)
    ref = gs_reference(fmu_path(QC), stop, h, {"zr_dot": zero, "zr": lambda ti: K * A * (ti + h)})
    assert len(ref) == 151
    check_against(res, "q", ref, QC_OUT)


def test_default_experiment_from_ssd(cosim, tp_fmus, tmp_path):
    """No --start/--stop/--step: start and stop from ssd:DefaultExperiment, step 1e-3,
    output interval = step. (Ramp's clock starts at 0 whatever the start time.)"""
    comps = [gain_comp(tp_fmus["Gain"]), ramp_comp(tp_fmus["Ramp"])]
    ssp = make_ssp(tmp_path / "dflt.ssp", comps, [Conn("ramp", "ramp", "gain", "u")], start_time=0.1, stop_time=0.3)
    out = tmp_path / "dflt_out.csv"
    check_ok(run_cosim(["run", ssp, "--output", out], cwd=tmp_path))
    res = Result(out)
    t = grid(0.1, 0.3, 1e-3)
    assert len(res) == len(t) == 201, f"{len(res)} rows"
    assert_close(res.time, t, 1e-12, "time")
    assert_close(res["ramp.ramp"], A * (t - 0.1), 1e-12, "ramp.ramp", t)
    assert_close(res["gain.y"], K * A * (t - 0.1), 1e-12, "gain.y", t)


def test_command_line_times_override_default_experiment(cosim, tp_fmus, tmp_path):
    comps = [gain_comp(tp_fmus["Gain"]), ramp_comp(tp_fmus["Ramp"])]
    ssp = make_ssp(tmp_path / "dflt.ssp", comps, [Conn("ramp", "ramp", "gain", "u")], start_time=0.1, stop_time=0.3)
    out = tmp_path / "o.csv"
    check_ok(run_cosim(["run", ssp, "--start-time", "0.2", "--stop-time", "0.25", "--step-size", "0.005",
                        "--output", out], cwd=tmp_path))
    res = Result(out)
    t = grid(0.2, 0.25, 0.005)
    assert_close(res.time, t, 1e-12, "time")
    assert_close(res["gain.y"], K * A * (t - 0.2), 1e-12, "gain.y", t)


def test_negative_start_time(cosim, tp_fmus, tmp_path):
    comps = [gain_comp(tp_fmus["Gain"]), ramp_comp(tp_fmus["Ramp"])]
    ssp = make_ssp(tmp_path / "neg.ssp", comps, [Conn("ramp", "ramp", "gain", "u")])
    out = tmp_path / "o.csv"
    check_ok(run_cosim(["run", ssp, "--start-time", "-0.5", "--stop-time", "0", "--step-size", "0.01",
                        "--output", out], cwd=tmp_path))
    res = Result(out)
    t = grid(-0.5, 0.0, 0.01)
    assert_close(res.time, t, 1e-12, "time")
    assert_close(res["gain.y"], K * A * (t + 0.5), 1e-12, "gain.y", t)


def test_default_step_size_is_the_fmus_default_experiment(cosim, tp_fmus, tmp_path):
    """Without --step-size: the smallest DefaultExperiment stepSize among the FMUs (as
    documented in `cosim run --help`; here a copy of QuarterCar with stepSize 0.01 next to a
    Ramp without one), 1e-3 only when no FMU suggests one."""
    (tmp_path / "fmu").mkdir()
    q = repack_fmu(fmu_path(QC), tmp_path / "fmu" / "QuarterCar.fmu", replace={
        "modelDescription.xml": lambda b: b.replace(b'stepSize="0.001"', b'stepSize="0.01"')})
    assert fmpy.read_model_description(str(q)).defaultExperiment.stepSize == "0.01"
    ssp = make_ssp(tmp_path / "s.ssp", [q_comp(q), ramp_comp(tp_fmus["Ramp"])], [Conn("ramp", "ramp", "q", "zr")])
    out = tmp_path / "o.csv"
    check_ok(run_cosim(["run", ssp, "--stop-time", "0.05", "--output", out], cwd=tmp_path))
    res = Result(out)
    assert_close(res.time, grid(0.0, 0.05, 0.01), 1e-12, "time (step 0.01)")


def test_output_path_and_stdout_line(cosim, tp_fmus, tmp_path):
    comps = [gain_comp(tp_fmus["Gain"]), ramp_comp(tp_fmus["Ramp"])]
    ssp = make_ssp(tmp_path / "small.ssp", comps, [Conn("ramp", "ramp", "gain", "u")])
    (tmp_path / "results").mkdir()
    out = tmp_path / "results" / "my result.csv"
    proc = check_ok(run_cosim(["run", ssp, "--stop-time", "0.1", "--step-size", "0.01", "--output", out],
                              cwd=tmp_path))
    lines = [line for line in proc.stdout.splitlines() if line.strip()]
    assert len(lines) == 1 and "my result.csv" in lines[0], "one stdout line naming the CSV\n" + describe(proc)
    res = Result(out)
    assert len(res) == 11
    assert not (tmp_path / "small.csv").exists(), "--output ignored: default file written too"


def test_default_output_file_in_cwd(cosim, tp_fmus, tmp_path):
    comps = [gain_comp(tp_fmus["Gain"]), ramp_comp(tp_fmus["Ramp"])]
    (tmp_path / "sys").mkdir()
    ssp = make_ssp(tmp_path / "sys" / "small.ssp", comps, [Conn("ramp", "ramp", "gain", "u")])
    cwd = tmp_path / "work"
    cwd.mkdir()
    proc = check_ok(run_cosim(["run", ssp, "--stop-time", "0.1", "--step-size", "0.01"], cwd=cwd))
    assert (cwd / "small.csv").is_file(), "default output <system stem>.csv not in the cwd\n" + describe(proc)
    assert "small.csv" in proc.stdout
    t = grid(0.0, 0.1, 0.01)
    assert_close(Result(cwd / "small.csv")["gain.y"], K * A * t, 1e-12, "gain.y", t)


def test_quiet(cosim, tp_fmus, tmp_path):
    comps = [gain_comp(tp_fmus["Gain"]), ramp_comp(tp_fmus["Ramp"])]
    ssp = make_ssp(tmp_path / "small.ssp", comps, [Conn("ramp", "ramp", "gain", "u")])
    out = tmp_path / "q.csv"
    check_ok(run_cosim(["run", ssp, "--stop-time", "0.1", "--step-size", "0.01", "--output", out, "--quiet"],
                       cwd=tmp_path))
    assert len(Result(out)) == 11


@pytest.mark.parametrize("form", ["directory", "bare-ssd"])
def test_system_as_directory_or_bare_ssd(cosim, tp_fmus, tmp_path, form):
    comps = [gain_comp(tp_fmus["Gain"]), ramp_comp(tp_fmus["Ramp"])]
    conns = [Conn("ramp", "ramp", "gain", "u")]
    d = tmp_path / "mysystem"
    ssd = make_system_dir(d, comps, conns, ssd_name="SystemStructure.ssd" if form == "directory" else "custom.ssd")
    system = d if form == "directory" else ssd
    res = run_system(tmp_path, system, stop=0.2, h=1e-3)
    t = grid(0.0, 0.2, 1e-3)
    assert_close(res["gain.y"], K * A * t, 1e-12, "gain.y", t)


# ------------------------------------------------------------------ FMU status

def test_error_mid_run_keeps_rows_up_to_the_failure(cosim, tp_fmus, tmp_path):
    """Failing raises in fmi2DoStep for the step 0.5 -> 0.515625 (pythonfmu: fmi2Fatal)."""
    h = 1 / 64
    comps = [Comp("failer", tp_fmus["Failing"], [("u", "input", "Real"), ("y", "output", "Real")]),
             ramp_comp(tp_fmus["Ramp"])]
    ssp = make_ssp(tmp_path / "fail.ssp", comps, [Conn("ramp", "ramp", "failer", "u")])
    out = tmp_path / "fail.csv"
    proc = run_cosim(["run", ssp, "--stop-time", "1", "--step-size", repr(h), "--output", out], cwd=tmp_path)
    assert_no_panic(proc)
    assert proc.returncode != 0, "fmi2Fatal/fmi2Error must give a non-zero exit\n" + describe(proc)
    lines = stderr_lines(proc)
    assert len(lines) == 1, "expected a one-line message on stderr\n" + describe(proc)
    assert "failer" in lines[0] and "fmi2DoStep" in lines[0], "must name the instance and the call\n" + describe(proc)
    res = Result(out)  # complete rows (checked by Result) up to the failure
    assert res.time[-1] == 0.5, f"last row at t={res.time[-1]}, expected 0.5 (just before the failing step's end)"
    t = grid(0.0, 0.5, h)
    assert_close(res.time, t, 0.0, "time")
    assert_close(res["ramp.ramp"], A * t, 1e-15, "ramp.ramp", t)
    assert_close(res["failer.y"], t, 0.0, "failer.y", t)


def test_discard_ends_the_run_cleanly(cosim, tp_fmus, tmp_path):
    comps = [Comp("stopper", tp_fmus["Stopper"], [("y", "output", "Real")]), ramp_comp(tp_fmus["Ramp"])]
    ssp = make_ssp(tmp_path / "stop.ssp", comps)
    out = tmp_path / "stop.csv"
    proc = run_cosim(["run", ssp, "--stop-time", "1", "--step-size", "0.125", "--output", out], cwd=tmp_path)
    check_ok(proc)
    res = Result(out)
    assert sorted(set(res.time.tolist())) == [0.0, 0.125, 0.25, 0.375, 0.5], res.time
    rows = np.unique(res.time, return_index=True)[1]
    assert_close(res["stopper.y"][rows], [0.0, 0.125, 0.25, 0.375, 0.5], 0.0, "stopper.y")
    assert_close(res["ramp.ramp"][rows], A * np.array([0.0, 0.125, 0.25, 0.375, 0.5]), 1e-15, "ramp.ramp")


@pytest.mark.parametrize("case", ["success", "setup-error", "mid-run-error"])
def test_temporary_files_are_removed(cosim, tp_fmus, tmp_path, case):
    """Extracted SSPs / FMUs do not pile up in the temp directory, whatever the outcome."""
    if case == "mid-run-error":
        comps = [Comp("failer", tp_fmus["Failing"], [("u", "input", "Real")]), ramp_comp(tp_fmus["Ramp"])]
        conns = [Conn("ramp", "ramp", "failer", "u")]
    else:
        comps = [gain_comp(tp_fmus["Gain"]), ramp_comp(tp_fmus["Ramp"])]
        conns = [Conn("ramp", "ramp", "gain", "u")]
    ssp = make_ssp(tmp_path / "s.ssp", comps, conns)
    extra = ["--set", "gain.nope=1"] if case == "setup-error" else []
    private = tmp_path / "tmpdir"
    private.mkdir()
    # the temporary directory cosim would use without $TMPDIR: the worker's own under
    # pytest-xdist (conftest.py), and the one the suite started with
    shared = {pathlib.Path(tempfile.gettempdir()), SYSTEM_TMPDIR}
    before = {p for d in shared for p in d.glob("cosim*")}
    proc = run_cosim(["run", ssp, "--stop-time", "1", "--step-size", repr(1 / 64), "--output", tmp_path / "o.csv",
                      *extra], cwd=tmp_path, env_extra={"TMPDIR": str(private)})
    assert_no_panic(proc)
    assert (proc.returncode == 0) == (case == "success"), describe(proc)
    assert sorted(p.name for p in private.iterdir()) == [], "left in $TMPDIR"
    assert sorted(str(p) for p in {p for d in shared for p in d.glob("cosim*")} - before) == [], "left behind"
