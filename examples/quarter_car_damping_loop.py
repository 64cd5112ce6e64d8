"""A parameter study as a Python loop: the lab quarter car (exp3_quarter_car) over a range
of suspension damping c_s, loaded once (vdcosim.System) and re-run with reset()/set() --
no FMU is reloaded or unpacked per case. Ride comfort (RMS body acceleration) against
suspension travel: the trade-off every suspension design starts from.

usage: python examples/quarter_car_damping_loop.py [OUTPUT_DIR]   (draws OUTPUT_DIR/qc_damping.png)
"""

import pathlib
import sys
import time

import numpy as np

import vdcosim

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out")
out.mkdir(parents=True, exist_ok=True)
system = vdcosim.System(vdcosim.lab.system("exp3_quarter_car"))
damping = np.linspace(300.0, 6000.0, 40)
comfort, travel = [], []
t0 = time.perf_counter()
for cs in damping:
    system.reset()
    system.set("car.cs", cs)
    rows = system.run(record=["car.acc_s", "car.susp_travel"])
    comfort.append(float(np.sqrt(np.mean(rows["car.acc_s"] ** 2))))
    travel.append(float(np.max(np.abs(rows["car.susp_travel"]))))
took = time.perf_counter() - t0
best = int(np.argmin(comfort))
print(f"{len(damping)} runs in {took:.2f} s; best comfort at c_s = {damping[best]:.0f} N s/m "
      f"(RMS {comfort[best]:.3f} m/s2, travel {travel[best] * 1e3:.1f} mm)")

# more damping always means less suspension travel; comfort has an optimum inside the range
assert all(a > b for a, b in zip(travel, travel[1:])), travel
assert 0 < best < len(damping) - 1, comfort

import matplotlib  # noqa: E402  (only for the figure)

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

fig, ax = plt.subplots(figsize=(7, 4))
ax.plot(np.array(travel) * 1e3, comfort, "o-")
ax.set_xlabel("peak suspension travel [mm]")
ax.set_ylabel("RMS body acceleration [m/s2]")
ax.set_title("quarter car: comfort vs travel over c_s")
ax.grid(True)
fig.tight_layout()
fig.savefig(out / "qc_damping.png")
print(f"wrote {out / 'qc_damping.png'}")
