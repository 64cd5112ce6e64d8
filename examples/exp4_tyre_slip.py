"""Lab experiment 4: longitudinal tyre force Fx against slip for the four surfaces (dry,
wet, snow, ice), Magic Formula tyres under the same vertical load (lab system
exp4_tyre_slip: a slip ramp from -1 to 1 drives four Tyre instances).

usage: python examples/exp4_tyre_slip.py [OUTPUT_DIR]   (draws OUTPUT_DIR/exp4_fx_slip.png)
"""

import pathlib
import sys

import numpy as np

import vdcosim

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out")
out.mkdir(parents=True, exist_ok=True)
rows = vdcosim.run(vdcosim.lab.system("exp4_tyre_slip"))
fz = rows["fz.y"][0]
surfaces = ("dry", "wet", "snow", "ice")
print(f"Fz = {fz:.0f} N")
print(f"{'surface':<8} {'peak Fx N':>10} {'mu peak':>8} {'at slip':>8}")
peak = {}
for s in surfaces:
    fx = rows[f"{s}.Fx"]
    i = int(np.argmax(fx))
    peak[s] = fx[i]
    print(f"{s:<8} {fx[i]:>10.0f} {fx[i] / fz:>8.2f} {rows['slip.y'][i]:>8.3f}")

# grip falls from dry to ice; the force is odd in the slip (the ramp is symmetric)
assert peak["dry"] > peak["wet"] > peak["snow"] > peak["ice"] > 0, peak
for s in surfaces:
    np.testing.assert_allclose(np.max(rows[f"{s}.Fx"]), -np.min(rows[f"{s}.Fx"]), rtol=1e-3)

vdcosim.plot(rows, x="slip.y", y=["*.Fx"], title="exp4: Fx vs slip", filename=out / "exp4_fx_slip.png")
print(f"wrote {out / 'exp4_fx_slip.png'}")
