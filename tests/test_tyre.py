"""Tyre.fmu (lab experiment 4, Magic Formula tyre) through fmpy, and the lab systems
systems/exp4_tyre_slip.ssp and exp4_tyre_slip_angle.ssp through `cosim run`, against the
lab manual's formula Fz D sin(C atan(B s - E (B s - atan(B s)))) written here with numpy
(and the documented combined-slip and trail formulas, written out independently)."""

from __future__ import annotations

import math

import fmpy
import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu
from scipy.optimize import brentq

from conftest import fmu_path
from cosim_helpers import assert_close, lab_system, run_lab

# the lab manual's table: surface -> (B, C, D, E); enumeration items 1..4 in this order
TABLE = {
    "DryTarmac": (10.0, 1.9, 1.0, 0.97),
    "WetTarmac": (12.0, 2.3, 0.82, 1.0),
    "Snow": (5.0, 2.0, 0.3, 1.0),
    "Ice": (4.0, 2.0, 0.1, 1.0),
}
ITEM = {name: i + 1 for i, name in enumerate(TABLE)}
ITEM["DataSet"] = 6
INSTANCE = {"DryTarmac": "dry", "WetTarmac": "wet", "Snow": "snow", "Ice": "ice"}
MV, G = 2000.0, 9.81  # the manual's vehicle mass and gravity
FZ_LAB = MV * G / 4.0  # 4905 N
LOADS = (1.0, 1000.0, FZ_LAB, 8000.0)
T0 = 0.03  # default pneumatic trail, m
TOL = 1e-9  # N (forces up to ~8000 N)
OUTPUTS = ("Fx", "Fy", "Mz", "mu_x", "mu_y")


def magic(coef, s, fz):
    """The lab manual's Magic Formula."""
    b, c, d, e = coef
    s = np.asarray(s, dtype=float)
    return fz * d * np.sin(c * np.arctan(b * s - e * (b * s - np.arctan(b * s))))


def combined(coef, kappa, alpha, fz):
    """Normalized-slip friction ellipse (FMU documentation), same curve in x and y:
    kn = B C kappa, an = B C alpha, rho = |(kn, an)|,
    Fx = (kn/rho) magic(rho/(B C)), Fy = (an/rho) magic(rho/(B C))."""
    b, c, _, _ = coef
    kn, an = b * c * np.asarray(kappa, float), b * c * np.asarray(alpha, float)
    rho = np.sqrt(kn**2 + an**2)
    with np.errstate(invalid="ignore", divide="ignore"):
        f = magic(coef, rho / (b * c), fz)
        fx = np.where(rho > 0, kn / rho * f, 0.0)
        fy = np.where(rho > 0, an / rho * f, 0.0)
    return fx, fy


def trail(coef, kappa, alpha):
    """Brush-model trail t0 (1 - psi)^3 / (1 - psi + psi^2/3), psi = rho/3, 0 for psi >= 1."""
    b, c, _, _ = coef
    psi = np.hypot(b * c * np.asarray(kappa, float), b * c * np.asarray(alpha, float)) / 3.0
    return np.where(psi < 1.0, T0 * (1 - psi) ** 3 / (1 - psi + psi**2 / 3), 0.0)


def peak_slip(coef):
    """kappa* where C atan(B k - E (B k - atan(B k))) = pi/2 (scipy root finding)."""
    b, c, _, e = coef
    return brentq(lambda k: c * math.atan(b * k - e * (b * k - math.atan(b * k))) - math.pi / 2,
                  1e-6, 1.0, xtol=1e-15, rtol=1e-15)


# ------------------------------------------------------------------ the FMU through fmpy

@pytest.fixture(scope="module")
def tyre_fmu() -> str:
    return str(fmu_path("Tyre"))


@pytest.fixture(scope="module")
def tyre_md(tyre_fmu):
    return fmpy.read_model_description(tyre_fmu)


@pytest.fixture(scope="module")
def unzipdir(tyre_fmu, tmp_path_factory):
    return fmpy.extract(tyre_fmu, unzipdir=str(tmp_path_factory.mktemp("tyre")))


class Slave:
    """One initialized Tyre instance (fmpy's FMU2Slave): set inputs, read outputs."""

    def __init__(self, md, unzipdir, surface="DryTarmac", reals=None, booleans=None):
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName="tyre")
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.setInteger([self.vr["surface"]], [ITEM.get(surface, 5)])
        for name, v in (reals or {}).items():
            self.fmu.setReal([self.vr[name]], [v])
        for name, v in (booleans or {}).items():
            self.fmu.setBoolean([self.vr[name]], [v])
        self.fmu.exitInitializationMode()
        self.inputs = [self.vr[n] for n in ("kappa", "alpha", "Fz")]
        self.outputs = [self.vr[n] for n in OUTPUTS]
        self.time = 0.0

    def eval(self, kappa, alpha, fz, step=False):
        """Outputs (Fx, Fy, Mz, mu_x, mu_y) after setting the inputs (direct feedthrough),
        or after a communication step with them held when step=True."""
        self.fmu.setReal(self.inputs, [float(kappa), float(alpha), float(fz)])
        if step:
            self.fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=1e-3)
            self.time += 1e-3
        return np.array(self.fmu.getReal(self.outputs))

    def sweep(self, points, step=False):
        return np.array([self.eval(*p, step=step) for p in points])

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


@pytest.fixture
def slave(tyre_md, unzipdir):
    made = []

    def make(*args, **kwargs):
        s = Slave(tyre_md, unzipdir, *args, **kwargs)
        made.append(s)
        return s

    yield make
    for s in made:
        s.close()


def test_fmpy_validation_and_interface(tyre_fmu, tyre_md):
    assert validate_fmu(tyre_fmu) == []
    assert tyre_md.coSimulation.modelIdentifier == "Tyre"
    v = {x.name: x for x in tyre_md.modelVariables}
    assert [v[n].causality for n in ("kappa", "alpha", "Fz")] == ["input"] * 3
    assert (v["kappa"].unit, v["alpha"].unit, v["Fz"].unit) == ("1", "rad", "N")
    assert all(v[n].causality == "output" for n in OUTPUTS)
    assert (v["Fx"].unit, v["Mz"].unit) == ("N", "N.m")
    assert v["surface"].type == "Enumeration" and v["surface"].start == "1"
    items = [(i.name, int(i.value)) for i in v["surface"].declaredType.items]
    assert items == [("DryTarmac", 1), ("WetTarmac", 2), ("Snow", 3), ("Ice", 4), ("Custom", 5),
                     ("DataSet", 6)]
    assert [float(v[n].start) for n in "BCDE"] == list(TABLE["DryTarmac"])
    # every output depends directly on exactly the three inputs
    inputs = sorted([v["kappa"], v["alpha"], v["Fz"]], key=lambda x: x.valueReference)
    for out in tyre_md.outputs:
        assert sorted(out.dependencies, key=lambda x: x.valueReference) == inputs, out.variable.name
    de = tyre_md.defaultExperiment
    assert (float(de.startTime), float(de.stopTime), float(de.stepSize)) == (0.0, 1.0, 1e-3)


@pytest.mark.parametrize("surface", list(TABLE))
def test_pure_slip_equals_the_manuals_formula(slave, surface):
    """Fx(kappa) at alpha = 0 and Fy(alpha) at kappa = 0, on a grid of slips and loads."""
    coef = TABLE[surface]
    s = slave(surface)
    kappas = np.linspace(-1.0, 1.0, 201)
    alphas = np.linspace(-2.0, 2.0, 201)
    worst = 0.0
    for fz in LOADS:
        out = s.sweep([(k, 0.0, fz) for k in kappas])
        assert_close(out[:, 0], magic(coef, kappas, fz), TOL, f"{surface} Fx, Fz={fz}")
        assert np.all(out[:, 1] == 0.0) and np.all(out[:, 2] == 0.0)
        assert_close(out[:, 3], magic(coef, kappas, 1.0), 1e-12, f"{surface} mu_x")
        worst = max(worst, float(np.max(np.abs(out[:, 0] - magic(coef, kappas, fz)))))
        out = s.sweep([(0.0, a, fz) for a in alphas], step=True)  # also through doStep
        assert_close(out[:, 1], magic(coef, alphas, fz), TOL, f"{surface} Fy, Fz={fz}")
        assert np.all(out[:, 0] == 0.0)
        assert_close(out[:, 4], magic(coef, alphas, 1.0), 1e-12, f"{surface} mu_y")
        worst = max(worst, float(np.max(np.abs(out[:, 1] - magic(coef, alphas, fz)))))
    print(f"\n[{surface}] pure slip: max |F - formula| = {worst:.2e} N")


@pytest.mark.parametrize("surface", list(TABLE))
def test_combined_slip_formula_and_friction_ellipse(slave, surface):
    coef = TABLE[surface]
    d = coef[2]
    s = slave(surface)
    kk, aa = np.meshgrid(np.linspace(-1.0, 1.0, 41), np.linspace(-2.0, 2.0, 41))
    kk, aa = kk.ravel(), aa.ravel()
    worst_u = 0.0
    for fz in (1000.0, FZ_LAB):
        out = s.sweep(list(zip(kk, aa, [fz] * kk.size)))
        fx, fy = combined(coef, kk, aa, fz)
        assert_close(out[:, 0], fx, TOL, f"{surface} combined Fx")
        assert_close(out[:, 1], fy, TOL, f"{surface} combined Fy")
        assert_close(out[:, 2], -trail(coef, kk, aa) * fy, TOL, f"{surface} Mz")
        u = np.hypot(out[:, 0] / (d * fz), out[:, 1] / (d * fz))
        assert np.all(u <= 1.0 + 1e-12), f"outside the friction ellipse: {u.max()}"
        worst_u = max(worst_u, float(u.max()))
        # combined slip only takes friction away from the pure-slip forces
        assert np.all(np.abs(out[:, 0]) <= np.abs(magic(coef, kk, fz)) * (1 + 1e-12))
        assert np.all(np.abs(out[:, 1]) <= np.abs(magic(coef, aa, fz)) * (1 + 1e-12))
    print(f"\n[{surface}] combined slip: max sqrt((Fx/DFz)^2 + (Fy/DFz)^2) = {worst_u!r}")


def test_independent_slips_when_combined_slip_is_off(slave):
    coef = TABLE["Snow"]
    s = slave("Snow", booleans={"combined_slip": False})
    pts = [(k, a, FZ_LAB) for k in np.linspace(-1, 1, 11) for a in np.linspace(-2, 2, 11)]
    out = s.sweep(pts)
    k, a = np.array(pts)[:, 0], np.array(pts)[:, 1]
    assert_close(out[:, 0], magic(coef, k, FZ_LAB), TOL, "Fx(kappa) alone")
    assert_close(out[:, 1], magic(coef, a, FZ_LAB), TOL, "Fy(alpha) alone")


def test_no_load_gives_zeros(slave):
    s = slave("DryTarmac")
    for fz in (0.0, -1.0, -5000.0, -1e9):
        for k, a in [(0.1, 0.0), (0.0, 0.1), (-1.0, 2.0), (0.3, -0.2)]:
            for step in (False, True):
                out = s.eval(k, a, fz, step=step)
                assert np.all(out == 0.0), f"Fz={fz}, kappa={k}, alpha={a}: {out}"
    assert s.eval(0.1, 0.0, 1.0)[0] > 0.0  # and back on the ground


def test_custom_coefficients(slave):
    coef = (7.0, 1.5, 0.9, 0.5)
    s = slave("Custom", reals=dict(zip("BCDE", coef)))
    k = np.linspace(-1, 1, 51)
    out = s.sweep([(x, 0.0, 3000.0) for x in k])
    assert_close(out[:, 0], magic(coef, k, 3000.0), TOL, "custom Fx")
    # B..E are ignored unless surface = Custom
    s = slave("Ice", reals=dict(zip("BCDE", coef)))
    out = s.sweep([(x, 0.0, 3000.0) for x in k])
    assert_close(out[:, 0], magic(TABLE["Ice"], k, 3000.0), TOL, "Ice ignores B..E")


@pytest.mark.parametrize("name", ["kappa", "alpha", "Fz"])
def test_nan_input_is_refused_naming_it(slave, capsys, name):
    s = slave("DryTarmac")
    before = s.eval(0.1, 0.05, FZ_LAB)
    capsys.readouterr()
    with pytest.raises(FMICallException):
        s.fmu.setReal([s.vr[name]], [float("nan")])
    logged = capsys.readouterr().out  # fmpy's default logger prints the FMU's messages
    assert f'"{name}" = NaN refused' in logged, logged
    assert np.array_equal(np.array(s.fmu.getReal(s.outputs)), before)


@pytest.mark.parametrize("surface", list(TABLE))
def test_simulate_fmu_with_an_input_table(tyre_fmu, surface):
    """fmpy.simulate_fmu with kappa, alpha, Fz as an input table (the surface as a start value):
    each recorded row holds the inputs the FMU was stepped with and the forces for them."""
    coef = TABLE[surface]
    t = np.linspace(0.0, 1.0, 101)
    signals = np.array(list(zip(t, -1 + 2 * t, 0.3 * np.sin(7 * t), 2000 + 4000 * t)),
                       dtype=[("time", float), ("kappa", float), ("alpha", float), ("Fz", float)])
    res = fmpy.simulate_fmu(tyre_fmu, fmi_type="CoSimulation", stop_time=1.0, output_interval=1e-3,
                            start_values={"surface": ITEM[surface]}, input=signals,
                            output=["kappa", "alpha", "Fz", *OUTPUTS])
    assert len(res) == 1001
    assert np.ptp(res["kappa"]) > 1.9 and np.ptp(res["alpha"]) > 0.5
    fx, fy = combined(coef, res["kappa"], res["alpha"], res["Fz"])
    assert_close(res["Fx"], fx, TOL, "Fx", res["time"])
    assert_close(res["Fy"], fy, TOL, "Fy", res["time"])
    assert_close(res["Mz"], -trail(coef, res["kappa"], res["alpha"]) * fy, TOL, "Mz", res["time"])
    assert_close(res["mu_x"], fx / res["Fz"], 1e-13, "mu_x", res["time"])


# ------------------------------------------------------------------ the lab systems

def test_exp4_slip_sweep_is_the_manuals_formula(cosim, tmp_path):
    res = run_lab(lab_system("exp4_tyre_slip"), tmp_path)
    t = res.time
    assert len(res) == 1001 and t[0] == 0.0 and t[-1] == 1.0
    kappa = res["slip.y"]
    # Gauss-Seidel: the ramp steps first, row t holds kappa(t) = -1 + 2 t
    assert_close(kappa, -1.0 + 2.0 * t, 1e-12, "slip.y", t)
    assert np.all(res["mass.y"] == MV)
    assert np.all(res["fz.y"] == FZ_LAB)
    print()
    for surface, coef in TABLE.items():
        inst = INSTANCE[surface]
        fx = res[f"{inst}.Fx"]
        assert_close(fx, magic(coef, kappa, FZ_LAB), TOL, f"{inst}.Fx", t)
        assert_close(res[f"{inst}.mu_x"], magic(coef, kappa, 1.0), 1e-12, f"{inst}.mu_x", t)
        assert np.all(res[f"{inst}.Fy"] == 0.0)
        # peak = D Fz (on the 0.002 slip grid: within 1e-4), at the analytic peak slip
        d = coef[2]
        i = int(np.argmax(fx))
        ks = peak_slip(coef)
        assert fx[i] <= d * FZ_LAB * (1 + 1e-15)
        assert fx[i] == pytest.approx(d * FZ_LAB, rel=1e-4)
        assert abs(kappa[i] - ks) <= 0.002
        assert -fx.min() == pytest.approx(d * FZ_LAB, rel=1e-4)  # odd: the braking peak
        print(f"[exp4 {inst}] peak Fx {fx[i]:.3f} N at kappa {kappa[i]:.3f} (D Fz = {d * FZ_LAB:.3f} N, "
              f"kappa* = {ks:.4f}); max |Fx - formula| {np.max(np.abs(fx - magic(coef, kappa, FZ_LAB))):.1e} N")


def test_exp4_vehicle_mass_scales_the_forces(cosim, tmp_path):
    ssp = lab_system("exp4_tyre_slip")
    base = run_lab(ssp, tmp_path)
    light = run_lab(ssp, tmp_path, "--set", "mass.k=1500")
    assert np.all(light["fz.y"] == 1500.0 * G / 4.0)
    for surface, coef in TABLE.items():
        inst = INSTANCE[surface]
        col = f"{inst}.Fx"
        assert_close(light[col], 0.75 * base[col], 1e-12 * FZ_LAB, col, light.time)
        assert_close(light[col], magic(coef, light["slip.y"], 1500.0 * G / 4.0), TOL, col, light.time)
        assert np.max(light[col]) == pytest.approx(0.75 * coef[2] * FZ_LAB, rel=1e-4)


def test_exp4_slip_angle_sweep(cosim, tmp_path):
    res = run_lab(lab_system("exp4_tyre_slip_angle"), tmp_path)
    t = res.time
    assert len(res) == 1001
    alpha = res["slip_angle.y"]
    assert_close(alpha, -2.0 + 4.0 * t, 1e-12, "slip_angle.y", t)
    assert alpha[0] == -2.0 and alpha[-1] == 2.0
    for surface, coef in TABLE.items():
        inst = INSTANCE[surface]
        fy = res[f"{inst}.Fy"]
        assert_close(fy, magic(coef, alpha, FZ_LAB), TOL, f"{inst}.Fy", t)
        assert np.all(res[f"{inst}.Fx"] == 0.0)
        assert_close(res[f"{inst}.Mz"], -trail(coef, 0.0, alpha) * fy, TOL, f"{inst}.Mz", t)
        # positive alpha, positive Fy, restoring (negative) Mz
        pos = (alpha > 0) & (alpha < 3 / (coef[0] * coef[1]))
        assert np.all(fy[alpha > 0] > 0) and np.all(res[f"{inst}.Mz"][pos] < 0)
        assert np.max(fy) == pytest.approx(coef[2] * FZ_LAB, rel=1e-4)


def test_data_set_load_dependence_follows_the_documented_formula(slave):
    """surface = DataSet: separate curves and the degressive load dependence, written out:
    dfz = (Fz - Fz0)/Fz0, lam(d) = 1 + d dfz below the vertex Fz0 (d - 1)/(2 d), the force
    held at its maximum above; D(Fz) = D lam(dD), B(Fz) = B lam(dK)/lam(dD)."""
    fz0, ddx, ddy, dkx, dky = 3500.0, -0.15, -0.25, -0.1, -0.6
    lon, lat = (11.0, 1.7, 1.1, 0.5), (8.0, 1.4, 0.95, -0.3)
    reals = {"Fz0": fz0, "dDx": ddx, "dDy": ddy, "dKx": dkx, "dKy": dky}
    for axis, coef in (("x", lon), ("y", lat)):
        reals.update({f"{n}{axis}": v for n, v in zip("BCDE", coef)})
    s = slave("DataSet", reals=reals, booleans={"combined_slip": False})

    def lam(d, fz):
        vertex = fz0 * (d - 1) / (2 * d)
        f = min(fz, vertex)
        return (1 + d * (f - fz0) / fz0) * f / fz

    for fz in (500.0, fz0, 6000.0, 12000.0):
        for kappa, alpha in ((0.03, 0.0), (0.2, 0.0), (0.0, 0.02), (0.0, 0.3), (-0.5, -0.1)):
            out = s.eval(kappa, alpha, fz)
            for i, (coef, dd, dk, slip) in enumerate(((lon, ddx, dkx, kappa), (lat, ddy, dky, alpha))):
                b, c, d, e = coef
                scaled = (b * lam(dk, fz) / lam(dd, fz), c, d * lam(dd, fz), e)
                want = float(magic(scaled, slip, fz))
                assert abs(out[i] - want) <= TOL, f"F{'xy'[i]} at {fz} N: {out[i]} vs {want}"
    # the cornering stiffness at Fz: By Cy Dy Fz lam(dKy) (above the vertex: held)
    for fz in (2000.0, 5000.0):
        h = 1e-7
        k = (s.eval(0.0, h, fz)[1] - s.eval(0.0, -h, fz)[1]) / (2 * h)
        b, c, d, _ = lat
        assert abs(k - b * c * d * fz * lam(dky, fz)) < 1e-6 * k
