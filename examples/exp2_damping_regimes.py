"""Lab experiment 2: a mass-spring-damper on a moving base, three damping regimes side by
side (the lab system exp2_vibration: one base pulse, three instances of MassSpringDamper
with c below, at and above critical damping c_crit = 2 sqrt(k m)).

usage: python examples/exp2_damping_regimes.py [OUTPUT_DIR]   (draws OUTPUT_DIR/exp2_damping.png)
"""

import math
import pathlib
import sys

import numpy as np

import vdcosim

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out")
out.mkdir(parents=True, exist_ok=True)
ssp = vdcosim.lab.system("exp2_vibration")
info = vdcosim.info(ssp)
rows = vdcosim.run(ssp)

step = info["parameters"]["base.amplitude"]  # the base moves up by this much
print(f"{'regime':<10} {'c N s/m':>10} {'zeta':>6} {'peak x m':>9} {'overshoot %':>11}")
peaks = {}
for name in ("under", "critical", "over"):
    inst = info["instances"][name]
    start = {v["name"]: v["start"] for v in inst["variables"]}
    m, k = start["m"], start["k"]
    c = info["parameters"].get(f"{name}.c", start["c"])
    zeta = c / (2 * math.sqrt(k * m))
    peaks[name] = float(np.max(rows[f"{name}.x"]))
    print(f"{name:<10} {c:>10.1f} {zeta:>6.3f} {peaks[name]:>9.4f} {100 * (peaks[name] / step - 1):>11.1f}")

# the physics the experiment teaches: only the underdamped mass overshoots the base step,
# and the overshoot of zeta = 0.147 is about exp(-pi zeta / sqrt(1 - zeta^2)) ~ 63 %
assert peaks["under"] > 1.3 * step, peaks
assert peaks["critical"] < 1.1 * step and peaks["over"] < peaks["critical"], peaks

vdcosim.plot(rows, panels=["base.y", "*.x"], y=[], title="exp2: three damping regimes",
             filename=out / "exp2_damping.png")
print(f"wrote {out / 'exp2_damping.png'}")
