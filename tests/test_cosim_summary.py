"""Summary quantities (`org.vdcosim.summary` in a TestRun's SSD): `cosim run` prints them and
writes <output>.summary.csv. Each value is recomputed here with numpy from the same result
CSV, following the README's definitions; a bad annotation gets one `error:` line, exit 1."""

from __future__ import annotations

import csv
import math
import zipfile

import numpy as np
import pytest

from cosim_helpers import Result, assert_clean_error, check_ok, lab_system, run_cosim


def summary(path) -> dict:
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {r["quantity"]: r for r in rows}


def run(name, tmp_path):
    out = tmp_path / f"{name}.csv"
    proc = check_ok(run_cosim(["run", lab_system(name), "--output", out, "--quiet"]))
    return Result(out), summary(tmp_path / f"{name}.summary.csv"), proc.stdout


def braking_rows(t, v, brake, level=0.01, standstill=0.01):
    i0 = int(np.argmax(brake > level))
    assert brake[i0] > level
    i1 = i0 + int(np.argmax(np.abs(v[i0:]) <= standstill))
    assert abs(v[i1]) <= standstill
    return i0, i1


@pytest.mark.parametrize("name", ["exp7_braking_oval", "exp6_split_mu_braking"])
def test_braking_quantities_equal_numpy_from_the_csv(name, tmp_path):
    r, s, stdout = run(name, tmp_path)
    t, v, brake = r.time, r["car.Car.v"], r["driver.brake"]
    i0, i1 = braking_rows(t, v, brake)
    distance = np.trapezoid(v[i0:i1 + 1], t[i0:i1 + 1])
    decel = (v[i0] - v[i1]) / (t[i1] - t[i0])
    assert float(s["stopping_distance"]["value"]) == pytest.approx(distance, rel=1e-12)
    assert float(s["mean_deceleration"]["value"]) == pytest.approx(decel, rel=1e-12)
    assert s["stopping_distance"]["unit"] == "m"
    # the printed line carries the same value
    assert f"stopping_distance" in stdout and f"{distance:.4f} m" in stdout
    # physics: from v0 at a constant deceleration the distance would be v0^2 / (2 a)
    assert distance == pytest.approx(v[i0] ** 2 / (2 * decel), rel=0.05)


def test_split_mu_stops_between_dry_and_ice(tmp_path):
    """The quantities serve comparisons: split-mu's stopping distance lies between all-dry and
    all-ice (the same pedal)."""
    ssp = lab_system("exp6_split_mu_braking")
    got = {}
    for label, patches in [("dry", ""), ("split", None), ("ice", "ice 150..600")]:
        out = tmp_path / f"{label}.csv"
        args = ["run", ssp, "--output", out, "--quiet"]
        if patches is not None:
            args += ["--set", f"road.patches={patches}"]
        check_ok(run_cosim(args))
        got[label] = float(summary(tmp_path / f"{label}.summary.csv")["stopping_distance"]["value"])
    assert got["dry"] < got["split"] < got["ice"], got


def test_maxima_and_lap_time_equal_numpy(tmp_path):
    r, s, _ = run("exp8_lateral_figure8", tmp_path)
    assert float(s["max_ay"]["value"]) == np.max(np.abs(r["car.Car.ay"]))
    assert float(s["max_lateral_deviation"]["value"]) == np.max(np.abs(r["driver.DM.LatErr"]))
    t, d = r.time, r["driver.DM.s"]
    a = np.interp(377.0, d, t)  # DM.s grows monotonically while the car drives
    b = np.interp(377.0 + 376.99, d, t)
    assert np.all(np.diff(d) >= 0)
    assert float(s["lap_time_2"]["value"]) == pytest.approx(b - a, abs=1e-9)
    # a lap of 4 pi R at about the target speed 12 m/s
    assert float(s["lap_time_2"]["value"]) == pytest.approx(4 * math.pi * 30 / 12, rel=0.02)


def with_summary(tmp_path, quantities: str):
    """exp7 with its summary annotation replaced."""
    src = zipfile.ZipFile(lab_system("exp7_braking_oval"))
    out = tmp_path / "bad.ssp"
    with zipfile.ZipFile(out, "w") as z:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "SystemStructure.ssd":
                text = data.decode()
                a = text.index("<Summary>") + len("<Summary>")
                b = text.index("</Summary>")
                data = (text[:a] + quantities + text[b:]).encode()
            z.writestr(item, data)
    return out


@pytest.mark.parametrize("quantity,message", [
    ('<Quantity kind="top_speed" column="car.Car.v"/>', 'kind="top_speed" is not a summary quantity'),
    ('<Quantity kind="stopping_distance" speed="car.Car.v"/>', "brake"),
    ('<Quantity kind="lap_time" distance="driver.DM.s" length="-5"/>', 'length="-5"'),
    ('<Quantity kind="max_ay" column="car.Car.ay"/><Quantity kind="max_ay" column="car.Car.ax"/>',
     'a second quantity named "max_ay"'),
    ('<Quantity kind="max_ay" column="car.Car.nope"/>', "car.Car.nope"),
])
def test_bad_annotation_is_one_error_line(tmp_path, quantity, message):
    out = tmp_path / "out.csv"
    proc = run_cosim(["run", with_summary(tmp_path, quantity), "--output", out, "--quiet"])
    assert proc.returncode == 1
    assert_clean_error(proc, message)
    assert not (tmp_path / "out.summary.csv").exists()


def test_record_on_the_command_line_reports_what_it_lacks(tmp_path):
    """--record records what it says; a quantity whose column is left out is reported as not
    available (empty value in the CSV is "nan", the note names the column)."""
    out = tmp_path / "few.csv"
    proc = check_ok(run_cosim(["run", lab_system("exp7_braking_oval"), "--output", out, "--quiet",
                               "--record", "car.Car.v", "--record", "car.Car.ay"]))
    s = summary(tmp_path / "few.summary.csv")
    assert math.isnan(float(s["stopping_distance"]["value"]))
    assert s["stopping_distance"]["note"] == "driver.brake is not recorded"
    assert "driver.brake is not recorded" in proc.stdout
    assert float(s["max_ay"]["value"]) == np.max(np.abs(Result(out)["car.Car.ay"]))
