"""Every lab model as FMI 2.0 and as FMI 3.0 (target/fmus/fmi3/, the same declaration) run by
`cosim`: bit for bit the same results, alone and mixed in one system (issue 14). The FMI 3.0
twins' agreement with fmpy is tests/test_fmi3_export.py's; here the importer is `cosim`."""

from __future__ import annotations

import zipfile

import pytest

from conftest import FMU_DIR, ROOT, all_fmus
from cosim_helpers import Result, check_ok, run_cosim

NAMES = [p.stem for p in all_fmus()]


def simulate(fmu, out, *args) -> Result:
    check_ok(run_cosim(["simulate", fmu, "-q", "--stop-time", 2, "--output-file", out, *args]))
    return Result(out)


@pytest.mark.parametrize("name", NAMES)
def test_fmi3_twin_equals_fmi2_in_cosim_bit_for_bit(name, tmp_path):
    """The same rows, every column as written (17 significant digits), over 2 s of each
    model's default experiment; the FMI 3.0 twin adds no column (its `time` variable is the
    independent one)."""
    two = simulate(FMU_DIR / f"{name}.fmu", tmp_path / "fmi2.csv")
    three = simulate(FMU_DIR / "fmi3" / f"{name}.fmu", tmp_path / "fmi3.csv")
    assert three.header == two.header
    assert len(two.rows) > 1
    assert three.rows == two.rows


def test_fmi3_twins_info_says_fmi3(tmp_path):
    proc = run_cosim(["info", FMU_DIR / "fmi3" / "QuarterCar.fmu"])
    check_ok(proc)
    assert "3.0" in proc.stdout
    proc = run_cosim(["info", FMU_DIR / "QuarterCar.fmu"])
    check_ok(proc)
    assert "2.0" in proc.stdout


def test_fmi2_road_drives_fmi3_quarter_car_like_the_all_fmi2_system(tmp_path):
    """Experiment 3's system (a Pulse road under the QuarterCar) with the car's FMU replaced by
    its FMI 3.0 twin: the road stays FMI 2.0, the connection road.y -> car.zr crosses versions
    (ssc:Real to Float64), and the results equal the all-FMI-2.0 system's bit for bit."""
    original = ROOT / "systems" / "exp3_quarter_car.ssp"
    mixed = tmp_path / "mixed.ssp"
    with zipfile.ZipFile(original) as src, zipfile.ZipFile(mixed, "w") as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "resources/QuarterCar.fmu":
                data = (FMU_DIR / "fmi3" / "QuarterCar.fmu").read_bytes()
            dst.writestr(item.filename, data)
    with zipfile.ZipFile(mixed) as z:
        with z.open("resources/QuarterCar.fmu") as car, zipfile.ZipFile(car) as fmu:
            assert b'fmiVersion="3.0"' in fmu.read("modelDescription.xml")
    runs = {}
    for label, ssp in (("fmi2", original), ("mixed", mixed)):
        out = tmp_path / f"{label}.csv"
        check_ok(run_cosim(["run", ssp, "-q", "--output", out]))
        runs[label] = Result(out)
    two, mixed_run = runs["fmi2"], runs["mixed"]
    assert mixed_run.header == two.header
    assert len(two.rows) > 100
    moving = [c for c in two.header if c.startswith("car.") and len(set(two.raw(c))) > 1]
    assert moving, "the car must move"
    assert mixed_run.rows == two.rows
