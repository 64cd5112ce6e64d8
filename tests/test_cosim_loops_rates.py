"""Algebraic loops solved by iteration, and multi-rate components (issue 10, items 1 and 4).

- A true algebraic loop of this project's Add FMUs (which declare their dependencies):
  y1 = 0.5 u1 + 1 and y2 = 0.5 u2 + 1 crosswise, whose fixed point is 2; the same with a
  ramp moving the fixed point; gains of 2 (a loop the iteration cannot converge) fail with
  one `error:` line, the rows before kept.
- A power bond of pythonfmu FMUs that declare no `dependencies` (as libcosim's examples):
  a mass and a damper bonded by force and velocity, against the closed form of each
  algorithm (Gauss-Seidel: v_k = v0 (1 - c h / m)^k; Jacobi: the force one step late) and
  against the continuous solution v0 exp(-c t / m).
- Multi-rate components given their step size by the OSP annotation
  (`<osp:StepSizeHint value=".."/>`, as libcosim reads it): held values against the closed
  form of a ramp; a step size that is not a multiple of the base step is refused.
"""

from __future__ import annotations

import pathlib

import numpy as np
import pytest

from cosim_helpers import (ROOT, Result, assert_clean_error, build_third_party_fmus, check_ok, describe,
                           run_cosim, stderr_lines)

NS = ('xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" '
      'xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
      'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"')
OSP_NS = "http://opensimulationplatform.com/SSP/OSPAnnotations"


def fmu(name) -> pathlib.Path:
    p = ROOT / "target" / "fmus" / f"{name}.fmu"
    if not p.is_file():
        pytest.fail(f"{p} missing: build it with `bash scripts/build.sh`", pytrace=False)
    return p


@pytest.fixture(scope="module")
def bond_fmus(tmp_path_factory) -> dict:
    return build_third_party_fmus(tmp_path_factory.mktemp("bond"), ("Mass", "Damper"))


def component(name, source, connectors=(), params=None, step_size_hint=None) -> str:
    """An ssd:Component: connectors (name, kind), inline Real parameters, the OSP step size."""
    out = [f'<ssd:Component name="{name}" source="{source}">']
    if connectors:
        out.append("<ssd:Connectors>")
        out += [f'<ssd:Connector name="{c}" kind="{k}"><ssc:Real/></ssd:Connector>' for c, k in connectors]
        out.append("</ssd:Connectors>")
    if params:
        out.append('<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>'
                   '<ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>')
        out += [f'<ssv:Parameter name="{k}"><ssv:Real value="{v!r}"/></ssv:Parameter>' for k, v in params.items()]
        out.append('</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding>'
                   '</ssd:ParameterBindings>')
    if step_size_hint is not None:
        out.append(f'<ssd:Annotations><ssc:Annotation type="com.opensimulationplatform">'
                   f'<osp:StepSizeHint xmlns:osp="{OSP_NS}" value="{step_size_hint!r}"/>'
                   f'</ssc:Annotation></ssd:Annotations>')
    out.append("</ssd:Component>")
    return "\n".join(out)


def system(directory: pathlib.Path, components, connections, fmus, experiment="") -> pathlib.Path:
    """A system directory: SystemStructure.ssd and resources/<fmu> for each of `fmus`;
    `experiment`: an ssd:DefaultExperiment element."""
    (directory / "resources").mkdir(parents=True, exist_ok=True)
    for f in fmus:
        (directory / "resources" / f.name).write_bytes(f.read_bytes())
    conns = "\n".join(
        f'<ssd:Connection startElement="{a.split(".")[0]}" startConnector="{a.split(".")[1]}" '
        f'endElement="{b.split(".")[0]}" endConnector="{b.split(".")[1]}"/>' for a, b in connections)
    (directory / "SystemStructure.ssd").write_text(
        f'<?xml version="1.0" encoding="UTF-8"?>\n<ssd:SystemStructureDescription {NS} version="1.0" name="t">\n'
        f'<ssd:System name="t"><ssd:Elements>\n' + "\n".join(components) +
        f'\n</ssd:Elements><ssd:Connections>\n{conns}\n</ssd:Connections></ssd:System>\n'
        f'{experiment}</ssd:SystemStructureDescription>\n')
    return directory


def run(directory, *args):
    out = directory / "out.csv"
    proc = run_cosim(["run", directory, "--output", out, *args])
    return proc, out


def notices(proc) -> list[str]:
    return [line for line in stderr_lines(proc) if line.startswith("algebraic loop")]


# ------------------------------------------------------------------ a true algebraic loop

ADD = [("u1", "input"), ("u2", "input"), ("y", "output")]


def add_loop(tmp_path, k, ramp_into_a1=False, hint=None, a2_u2=1.0):
    """a1.y -> a2.u1, a2.y -> a1.u1; y_i = k u1_i + u2_i with u2 = 1 (a2: `a2_u2`), or a
    ramp y = t into a1.u2."""
    comps = [component("a1", "resources/Add.fmu", ADD, {"k1": k, "u2": 0.0 if ramp_into_a1 else 1.0},
                       step_size_hint=hint),
             component("a2", "resources/Add.fmu", ADD, {"k1": k, "u2": a2_u2})]
    conns = [("a1.y", "a2.u1"), ("a2.y", "a1.u1")]
    fmus = [fmu("Add")]
    if ramp_into_a1:
        comps.append(component("r", "resources/Ramp.fmu", [("y", "output")],
                               {"height": 1.0, "duration": 1.0}))
        conns.append(("r.y", "a1.u2"))
        fmus.append(fmu("Ramp"))
    return system(tmp_path, comps, conns, fmus)


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_a_true_algebraic_loop_converges_to_its_fixed_point_at_every_step(tmp_path, algorithm):
    d = add_loop(tmp_path, 0.5)
    proc, out = run(d, "--stop-time", "0.05", "--step-size", "0.01", "--algorithm", algorithm)
    check_ok(proc)
    res = Result(out)
    assert len(res) == 6
    for col in ("a1.y", "a2.y"):
        # y = 0.5 y + 1: 2, from initialization on (row 0) to the end
        np.testing.assert_allclose(res[col], 2.0, rtol=0, atol=1e-9, err_msg=col)
    # the loop is named once
    named = notices(proc)
    assert len(named) == 1 and "a1.y -> a2.u1" in named[0] and "a2.y -> a1.u1" in named[0], describe(proc)


def test_a_moving_fixed_point_is_followed_at_every_communication_point(tmp_path):
    """y1 = 0.5 y2 + t, y2 = 0.5 y1 + 1: y1 = (t + 0.5) / 0.75 at every row (Gauss-Seidel
    steps the ramp first and iterates the loop at each new time)."""
    d = add_loop(tmp_path, 0.5, ramp_into_a1=True)
    proc, out = run(d, "--stop-time", "0.5", "--step-size", "0.01")
    check_ok(proc)
    res = Result(out)
    t = res.time
    y1 = (t + 0.5) / 0.75
    np.testing.assert_allclose(res["a1.y"], y1, rtol=1e-9, atol=1e-11)
    np.testing.assert_allclose(res["a2.y"], 0.5 * y1 + 1.0, rtol=1e-9, atol=1e-11)


def test_a_divergent_loop_fails_with_the_loop_time_and_residual(tmp_path):
    """Gains of 2: the loop is solved at t = 0 (the ramp is 0: every value 0), then the
    iteration cannot converge (it diverges by a factor of 2 per evaluation): one error line
    naming the loop, the time and the residual; the row before it kept."""
    d = add_loop(tmp_path, 2.0, ramp_into_a1=True, a2_u2=0.0)
    proc, out = run(d, "--stop-time", "0.05", "--step-size", "0.01")
    assert proc.returncode == 1, describe(proc)
    errors = [line for line in stderr_lines(proc) if line.startswith("error:")]
    assert len(errors) == 1, describe(proc)
    assert len(stderr_lines(proc)) == 2 and len(notices(proc)) == 1, describe(proc)
    e = errors[0]
    for s in ("a1.y -> a2.u1", "a2.y -> a1.u1", "did not converge", "t = 0.01", "residual", "100 iterations",
              str(out)):
        assert s in e, e
    res = Result(out)
    assert list(res.time) == [0.0]
    assert res["a1.y"][0] == 0.0 and res["a2.y"][0] == 0.0
    # more iterations do not help; the limit is the user's
    proc, _ = run(d, "--stop-time", "0.05", "--step-size", "0.01", "--loop-max-iterations", "7")
    assert "after 7 iterations" in proc.stderr, describe(proc)


def test_jacobi_runs_a_loop_that_initialization_cannot_solve(tmp_path):
    """Jacobi runs any system, as libcosim does: gains of 2 (y = 2 u + 1 crosswise) do not
    converge at initialization: a warning, and the run goes on with every input from the
    previous communication point (y1_k+1 = 2 y2_k + 1 and the other way round)."""
    d = add_loop(tmp_path, 2.0)
    proc, out = run(d, "--stop-time", "0.005", "--step-size", "0.001", "--algorithm", "jacobi",
                    "--loop-max-iterations", "3")
    check_ok(proc)
    warnings = [line for line in stderr_lines(proc) if line.startswith("warning:")]
    assert len(warnings) == 1 and "did not converge at t = 0.0 (initialization)" in warnings[0], describe(proc)
    res = Result(out)
    y1, y2 = res["a1.y"], res["a2.y"]
    np.testing.assert_allclose(y1[1:], 2 * y2[:-1] + 1, rtol=1e-12)
    np.testing.assert_allclose(y2[1:], 2 * y1[:-1] + 1, rtol=1e-12)


def test_bad_loop_limits_are_one_error_line(tmp_path):
    d = add_loop(tmp_path, 0.5)
    for args, says in ((["--loop-tolerance", "0"], "loop tolerance"),
                       (["--loop-tolerance", "nan"], "loop tolerance"),
                       (["--loop-max-iterations", "0"], "at least 1")):
        proc, out = run(d, *args)
        assert_clean_error(proc, says)
        assert not out.exists()


# ------------------------------------------------------------------ a power bond without dependencies

M, C, V0 = 2.0, 3.0, 1.0


def bond(tmp_path, bond_fmus):
    comps = [component("mass", "resources/Mass.fmu", [("F", "input"), ("v", "output"), ("x", "output")],
                       {"m": M}),
             component("damper", "resources/Damper.fmu", [("v", "input"), ("F", "output")], {"c": C})]
    return system(tmp_path, comps, [("mass.v", "damper.v"), ("damper.F", "mass.F")],
                  [bond_fmus["Mass"], bond_fmus["Damper"]])


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_a_force_velocity_bond_of_fmus_without_dependencies_runs(tmp_path, bond_fmus, algorithm):
    h, n = 0.01, 100
    d = bond(tmp_path, bond_fmus)
    proc, out = run(d, "--stop-time", str(n * h), "--step-size", str(h), "--algorithm", algorithm)
    check_ok(proc)
    named = notices(proc)
    assert len(named) == 1 and "mass.v -> damper.v" in named[0] and "damper.F -> mass.F" in named[0], \
        describe(proc)
    res = Result(out)
    assert len(res) == n + 1
    a = C * h / M
    v = np.empty(n + 1)
    v[0] = V0
    if algorithm == "gauss-seidel":
        # the loop is solved at every communication point: the mass steps with F = -c v(t_k)
        v = V0 * (1 - a) ** np.arange(n + 1)
        force = -C * v
    else:
        # every input from the previous communication point: the damper's force (of its
        # velocity input at t_k) reaches the mass one step late
        v[1] = V0 * (1 - a)
        for k in range(1, n):
            v[k + 1] = v[k] - a * v[k - 1]
        force = -C * np.concatenate([[V0], v[:-1]])
    np.testing.assert_allclose(res["mass.v"], v, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(res["damper.F"], force, rtol=1e-12, atol=1e-14)
    # and both near the continuous solution (first order in h)
    exact = V0 * np.exp(-C * res.time / M)
    assert np.max(np.abs(res["mass.v"] - exact)) < 2 * a * V0


# ------------------------------------------------------------------ multi-rate

def rates_system(tmp_path, slow_ramp=0.01, slow_gain=0.005, experiment=""):
    """r_s (a ramp y = t at its own step) -> g_f (base step, k = 2); r_f (a ramp at the base
    step) -> g_s (its own step, k = 3). Declared consumers first: the order is the master's."""
    ramp = {"height": 1.0, "duration": 10.0}
    comps = [component("g_f", "resources/Gain.fmu", [("u", "input"), ("y", "output")], {"k": 2.0}),
             component("g_s", "resources/Gain.fmu", [("u", "input"), ("y", "output")], {"k": 3.0},
                       step_size_hint=slow_gain),
             component("r_s", "resources/Ramp.fmu", [("y", "output")], ramp, step_size_hint=slow_ramp),
             component("r_f", "resources/Ramp.fmu", [("y", "output")], ramp)]
    return system(tmp_path, comps, [("r_s.y", "g_f.u"), ("r_f.y", "g_s.u")], [fmu("Gain"), fmu("Ramp")],
                  experiment)


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_multi_rate_components_hold_their_values_between_their_steps(tmp_path, algorithm):
    h, n = 0.001, 95  # the last window of r_s (10 base steps) is cut short at the stop time
    d = rates_system(tmp_path)
    proc, out = run(d, "--stop-time", repr(n * h), "--step-size", repr(h), "--algorithm", algorithm,
                    "--output-interval", repr(h))
    check_ok(proc)
    res = Result(out)
    assert len(res) == n + 1
    t = h * np.arange(n + 1)
    t[-1] = n * h
    j = np.arange(n + 1)
    ramp = t / 10.0
    # r_s steps every 10 base steps: between its steps it holds the ramp at its last step
    held = ramp[(j // 10) * 10]
    held[-1] = ramp[-1]
    np.testing.assert_allclose(res["r_s.y"], held, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(res["r_f.y"], ramp, rtol=1e-12, atol=1e-15)
    if algorithm == "gauss-seidel":
        # g_f sees r_s's newest (held) value
        g_f = 2.0 * held
    else:
        # every input from the previous communication point
        g_f = 2.0 * np.concatenate([[0.0], held[:-1]])
    # g_s takes its input at its own communication points (every 5 base steps, from r_f at
    # that time) and holds it: its output changes only there
    g_s = 3.0 * ramp[(j // 5) * 5]
    np.testing.assert_allclose(res["g_f.y"], g_f, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(res["g_s.y"], g_s, rtol=1e-12, atol=1e-15)


def test_the_osp_base_step_annotation_gives_the_step_size(tmp_path):
    """`osp:FixedStepAlgorithm baseStepSize` on the default experiment, as libcosim reads it:
    the base step when the command line gives none; the components' own steps count in it."""
    experiment = (f'<ssd:DefaultExperiment startTime="0" stopTime="0.1"><ssd:Annotations>'
                  f'<ssc:Annotation type="com.opensimulationplatform"><osp:Algorithm xmlns:osp="{OSP_NS}">'
                  f'<osp:FixedStepAlgorithm baseStepSize="0.002"/></osp:Algorithm></ssc:Annotation>'
                  f'</ssd:Annotations></ssd:DefaultExperiment>\n')
    d = rates_system(tmp_path, slow_ramp=0.01, slow_gain=0.004, experiment=experiment)
    proc, out = run(d)
    check_ok(proc)
    res = Result(out)
    np.testing.assert_allclose(res.time, 0.002 * np.arange(51), rtol=0, atol=1e-15)
    j = np.arange(51)
    ramp = res.time / 10.0
    np.testing.assert_allclose(res["r_s.y"], ramp[(j // 5) * 5], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(res["g_s.y"], 3.0 * ramp[(j // 2) * 2], rtol=1e-12, atol=1e-15)
    # 0.01 s is not a multiple of 0.004 s
    proc, out = run(d, "--step-size", "0.004")
    assert_clean_error(proc, "non-integer rate", '"r_s"')


@pytest.mark.parametrize("hint", [0.0015, 0.0005])
def test_a_step_size_not_a_multiple_of_the_base_step_is_refused(tmp_path, hint):
    d = rates_system(tmp_path, slow_gain=hint)
    proc, out = run(d, "--stop-time", "0.01", "--step-size", "0.001")
    line = assert_clean_error(proc, "non-integer rate", '"g_s"', repr(hint))
    assert proc.returncode == 1, line
    assert not out.exists()


def test_a_loop_through_a_multi_rate_component_holds_it_between_its_steps(tmp_path):
    """a1 (its own step 2 ms, over a base step of 1 ms) and a2 in a loop, a ramp r(t) = t into
    a1: y1 = 0.5 y2 + r, y2 = 0.5 y1 + 1. Gauss-Seidel iterates the whole loop where a1 steps
    (every other base step): y1 = (0.5 + r) / 0.75 there. In between a1 keeps the inputs of
    its last communication point, so its output is held (also while the ramp moves) and the
    loop is solved for a2 alone: y2 = 0.5 y1 + 1 at every row."""
    d = add_loop(tmp_path, 0.5, ramp_into_a1=True, hint=0.002)
    proc, out = run(d, "--stop-time", "0.02", "--step-size", "0.001")
    check_ok(proc)
    assert "own communication points" in " ".join(notices(proc)), describe(proc)
    res = Result(out)
    t = res.time
    assert len(t) == 21
    held_t = np.floor(np.round(t / 0.002, 9)) * 0.002  # a1's last communication point
    np.testing.assert_allclose(res["a1.y"], (0.5 + held_t) / 0.75, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(res["a2.y"], 0.5 * res["a1.y"] + 1.0, rtol=1e-9, atol=1e-12)
    assert res["a1.y"][1] == res["a1.y"][0] and res["r.y"][1] != res["r.y"][0]  # held while r moves
    # jacobi runs it too: the loop's inputs come from the previous communication point anyway
    d2 = add_loop(tmp_path / "jacobi", 0.5, hint=0.002)
    proc, out = run(d2, "--stop-time", "0.01", "--step-size", "0.001", "--algorithm", "jacobi")
    check_ok(proc)
    np.testing.assert_allclose(Result(out)["a2.y"], 2.0, atol=1e-9)


def test_info_shows_the_loops_and_the_components_rates(tmp_path):
    d = add_loop(tmp_path, 0.5, ramp_into_a1=True, hint=0.002)
    proc = run_cosim(["info", d])
    check_ok(proc)
    out = proc.stdout
    assert "a1: Add (resources/Add.fmu), step 0.002 s (every 2 base steps of 0.001 s by default)" in out, out
    assert "    a2: Add (resources/Add.fmu)\n" in out, out  # no step of its own: nothing said
    assert "algebraic loops (1; iterated, see --loop-tolerance):\n    a1.y -> a2.u1, a2.y -> a1.u1\n" in out, out
    # a step size that is no multiple of the default base step is shown with the reason
    bad = add_loop(tmp_path / "bad", 0.5, hint=0.0015)
    proc = run_cosim(["info", bad])
    check_ok(proc)
    assert "step 0.0015 s (" in proc.stdout and "non-integer rate" in proc.stdout, proc.stdout
    # a system without loops says nothing about them
    proc = run_cosim(["info", rates_system(tmp_path / "rates")])
    check_ok(proc)
    assert "algebraic loops" not in proc.stdout, proc.stdout
    assert "g_s: Gain (resources/Gain.fmu), step 0.005 s (every 5 base steps" in proc.stdout, proc.stdout
    assert "r_s: Ramp (resources/Ramp.fmu), step 0.01 s (every 10 base steps" in proc.stdout, proc.stdout


# ------------------------------------------------------------------ the lab case

def test_the_lab_driver_at_100_hz_over_the_vehicle_at_1_khz(tmp_path):
    """exp7 (Vehicle + Driver, 1 kHz) with the Driver given 10 ms by the OSP annotation, on a
    short maneuver (10 m/s, then full braking): its pedals and steering change only at its own
    communication points, and the vehicle drives as with a 1 kHz driver."""
    import zipfile
    with zipfile.ZipFile(ROOT / "systems" / "exp7_braking_oval.ssp") as z:
        z.extractall(tmp_path / "sys")
    ssd = tmp_path / "sys" / "SystemStructure.ssd"
    text = ssd.read_text()
    at = text.index('<ssd:Component name="driver"')
    end = text.index("</ssd:Component>", at)
    hint = (f'<ssd:Annotations><ssc:Annotation type="com.opensimulationplatform">'
            f'<osp:StepSizeHint xmlns:osp="{OSP_NS}" value="0.01"/></ssc:Annotation></ssd:Annotations>\n')
    args = ["--stop-time", "8", "--step-size", "0.001", "--output-interval", "0.001",
            "--set", "driver.maneuver=v=10 until s>=30; brake=1 until v<=0.01; brake=1 for 1 s",
            "--record", "driver.steer", "--record", "driver.throttle", "--record", "driver.brake",
            "--record", "car.Car.v", "-q"]
    check_ok(run_cosim(["run", tmp_path / "sys", "--output", tmp_path / "one.csv", *args]))
    ssd.write_text(text[:end] + hint + text[end:])
    check_ok(run_cosim(["run", tmp_path / "sys", "--output", tmp_path / "multi.csv", *args]))
    one, multi = Result(tmp_path / "one.csv"), Result(tmp_path / "multi.csv")
    # the maneuver ends the run (the Driver ends the simulation when it is done)
    assert 6 < multi.time[-1] < 8 and 6 < one.time[-1] < 8
    j = np.arange(len(multi))
    for col in ("driver.steer", "driver.throttle", "driver.brake"):
        v = multi[col]
        np.testing.assert_array_equal(v, v[(j // 10) * 10], err_msg=f"{col} is not held over 10 ms")
    for col in ("driver.throttle", "driver.brake"):
        assert np.ptp(multi[col]) == 1.0, f"the driver should work {col}"
    # a 100 Hz driver drives about as a 1 kHz one: its pedals act up to 10 ms late, at a
    # deceleration of about 1 g (0.1 m/s per 10 ms)
    k = min(len(one), len(multi))
    assert np.max(np.abs(multi["car.Car.v"][:k] - one["car.Car.v"][:k])) < 0.3
    assert 9.5 < np.max(one["car.Car.v"]) < 10.5
