"""The manual's figures, as listed in the README (and drawn by scripts/run.sh): each lab
system runs with `cosim run` and each figure's `cosim plot` command writes a non-empty PNG
and SVG with the expected series."""

import re

import pytest

from cosim_helpers import ROOT, assert_clean_error, check_ok, run_cosim

FIGURES = [
    ("exp1_addition", ["--y", "sum.y"], ["sum.y"]),
    ("exp1_sine_derivative", ["--y", "sine.y", "--y", "derivative.y"], ["sine.y", "derivative.y"]),
    ("exp2_vibration", ["--panel", "base.y", "--panel", "*.x", "--panel", "*.a"],
     ["under.x", "critical.x", "over.x"]),
    ("exp3_quarter_car", ["--panel", "road.y", "--panel", "car.z?", "--panel", "car.acc_*",
                          "--panel", "car.F_tyre"], ["car.zs", "car.zu", "car.F_tyre"]),
    ("exp4_tyre_slip", ["--x", "slip.y", "--y", "*.Fx"], ["dry.Fx", "wet.Fx", "snow.Fx", "ice.Fx"]),
    ("exp4_tyre_slip_angle", ["--x", "slip_angle.y", "--y", "*.Fy"], ["dry.Fy", "ice.Fy"]),
    ("exp5_road_sine", ["--panel", "road.zr", "--panel", "car.z?", "--panel", "car.acc_s"], ["road.zr"]),
    ("exp5_road_harmonics", ["--panel", "road.zr", "--panel", "car.z?", "--panel", "car.acc_s"], ["road.zr"]),
    ("exp5_road_iso8608", ["--panel", "road.zr", "--panel", "car.z?", "--panel", "car.acc_s"], ["road.zr"]),
    ("exp7_braking_oval", ["--panel", "car.Brake.Trq_*", "--panel", "car.Car.Fx*", "--panel", "car.Car.Fz*",
                           "--panel", "car.Car.v"], ["car.Brake.Trq_FL_Tot", "car.Car.Fzrr"]),
    ("exp8_lateral_figure8", ["--panel", "car.Car.Fy*", "--panel", "car.Car.ay"], ["car.Car.Fyfl", "car.Car.ay"]),
    ("exp9_rollover_figure8", ["--panel", "car.Car.roll", "--panel", "car.Car.rollvel", "--panel", "car.Car.Fz*",
                               "--panel", "car.Car.ay"], ["car.Car.roll", "car.Car.Fzfl"]),
    ("exp6_split_mu_braking", ["--panel", "road.mu_*", "--panel", "car.Car.YawRate", "--panel", "driver.steer",
                               "--panel", "car.Car.Fx*", "--panel", "car.Car.v"], ["road.mu_fl", "driver.steer"]),
    ("exp6_wet_bend", ["--panel", "road.mu_fl", "--panel", "car.Car.SlipAngle*", "--panel", "driver.DM.LatErr"],
     ["road.mu_fl", "car.Car.SlipAngleFL"]),
    ("exp6_bump", ["--panel", "road.zr_*", "--panel", "car.Car.Fz*"], ["road.zr_fl", "car.Car.Fzfl"]),
    ("exp6_crosswind", ["--panel", "car.wind_speed", "--panel", "driver.DM.LatErr", "--panel", "driver.steer",
                        "--panel", "car.Car.YawRate"], ["car.wind_speed", "driver.DM.LatErr"]),
    ("handling_steady_circle", ["--x", "car.Car.ay", "--y", "car.Car.SideSlip"], ["car.Car.SideSlip"]),
    ("handling_step_steer", ["--panel", "car.Car.YawRate", "--panel", "car.Car.ay"], ["car.Car.YawRate"]),
    ("exp10_active_suspension", ["--panel", "*.acc_s", "--panel", "*.x3", "--panel", "*.x1"],
     ["passive.acc_s", "active.acc_s", "passive.x3", "active.x1"]),
]


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    out = tmp_path_factory.mktemp("lab")
    csvs = {}
    for system, _, _ in FIGURES:
        if system not in csvs:
            ssp = ROOT / "systems" / f"{system}.ssp"
            assert ssp.is_file(), f"{ssp} missing: run scripts/build.sh"
            csv = out / f"{system}.csv"
            check_ok(run_cosim(["run", ssp, "--output", csv, "--quiet"]))
            csvs[system] = csv
    return csvs


@pytest.mark.parametrize("system,args,series", FIGURES, ids=[f[0] + "-" + f[1][1] for f in FIGURES])
def test_figure_png_and_svg(results, tmp_path, system, args, series):
    csv = results[system]
    units = ["--units-from", ROOT / "systems" / f"{system}.ssp"]
    png, svg = tmp_path / "f.png", tmp_path / "f.svg"
    check_ok(run_cosim(["plot", csv, *args, *units, "-o", png]))
    check_ok(run_cosim(["plot", csv, *args, *units, "-o", svg]))
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    text = svg.read_text()
    assert text.startswith("<svg") and "<polyline" in text
    labels = set(re.findall(r">\s*([^<>]+?)\s*</text>", text))
    for s in series:
        assert any(label.startswith(s) for label in labels), f"{s} not drawn; labels: {sorted(labels)}"


def test_unknown_column_is_a_clear_error(results):
    csv = results["exp4_tyre_slip"]
    assert_clean_error(run_cosim(["plot", csv, "--x", "slip.y", "--y", "*.Fq"]), "--y *.Fq", "matches no column")
