"""Lab experiment 10: the active suspension rig, passive against LQR control over the same
road bump (lab system exp10_active_suspension: one road, two ActiveSuspension plants, the
SuspensionController in LQR mode acting on one of them).

usage: python examples/exp10_passive_vs_lqr.py [OUTPUT_DIR]   (draws OUTPUT_DIR/exp10_lqr.png)
"""

import pathlib
import sys

import numpy as np

import vdcosim

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out")
out.mkdir(parents=True, exist_ok=True)
rows = vdcosim.run(vdcosim.lab.system("exp10_active_suspension"))


def rms(x):
    return float(np.sqrt(np.mean(np.square(x))))


print(f"{'':<8} {'RMS body acc m/s2':>18} {'body travel m':>14}")
for name in ("passive", "active"):
    print(f"{name:<8} {rms(rows[f'{name}.acc_s']):>18.3f} {np.ptp(rows[f'{name}.zs']):>14.4f}")
print(f"peak actuator force {np.max(np.abs(rows['controller.Fc'])):.1f} N")

# what the LQR weights ask for: a much quieter body than the passive suspension gives
assert rms(rows["active.acc_s"]) < 0.5 * rms(rows["passive.acc_s"])
assert np.ptp(rows["active.zs"]) < np.ptp(rows["passive.zs"])

vdcosim.plot(rows, panels=["road.zr", "*.zs", "*.acc_s", "controller.Fc"], title="exp10: passive vs LQR",
             filename=out / "exp10_lqr.png")
print(f"wrote {out / 'exp10_lqr.png'}")
