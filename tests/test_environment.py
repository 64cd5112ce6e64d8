"""The Environment module of the TestRun (lab experiment 6): a crosswind gust on the
Vehicle, with the air density from temperature and pressure, run by
`cosim run systems/exp6_crosswind.ssp`.

Expected values: at the gust's onset the lateral acceleration jumps by the side force over
the mass, -0.5 rho CyA V v_r / m with rho = p / (R T) (dry air, R = 287.05 J/(kg K)),
V = sqrt(v^2 + w^2), v_r = w, the coefficients read from the Vehicle's modelDescription;
the wind pushes the car to the right, and the driver brings the deviation back: within
5 cm at most 2 s after the gust ends, within 1 cm after 5 s.
"""

from __future__ import annotations

import math

import fmpy
import numpy as np

from conftest import fmu_path
from cosim_helpers import lab_system, run_lab


def test_a_crosswind_gust_pushes_the_car_and_the_driver_brings_it_back(tmp_path):
    res = run_lab(lab_system("exp6_crosswind"), tmp_path, "--quiet")
    t, dev, wind = res["time"], res["driver.DM.LatErr"], res["car.wind_speed"]
    on = np.flatnonzero(wind > 0)
    start, end = t[on[0]], t[on[-1]] + 0.01
    assert abs(start - 15.0) < 1e-9 and abs(end - 18.0) < 0.011, (start, end)
    md = fmpy.read_model_description(str(fmu_path("Vehicle")))
    start_value = {v.name: float(v.start) for v in md.modelVariables
                   if v.name in ("CyA", "mass") and v.start is not None}
    rho = 101325.0 / (287.05 * 293.15)
    v, w = res["car.Car.v"][on[0] - 1], 15.0
    side = -0.5 * rho * start_value["CyA"] * math.hypot(v, w) * w
    jump = res["car.Car.ay"][on[0]] - res["car.Car.ay"][on[0] - 1]
    print(f"\nay jump {jump:.4f} m/s2, side force / m {side / start_value['mass']:.4f} m/s2")
    assert abs(jump - side / start_value["mass"]) < 0.05 * abs(side / start_value["mass"])
    # pushed to the right (ISO 8855: negative lateral offset), by a few decimetres
    peak = dev.min()
    print(f"deviation peak {peak:.3f} m at t = {t[dev.argmin()]:.2f} s")
    assert -0.5 < peak < -0.1 and abs(dev[t < start]).max() < 1e-6
    # brought back after the gust
    assert np.abs(dev[t >= end + 2.0]).max() < 0.05
    assert np.abs(dev[t >= end + 5.0]).max() < 0.01
