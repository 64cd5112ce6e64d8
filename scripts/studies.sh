#!/usr/bin/env bash
# scripts/studies.sh -- run the lab's parameter studies (systems/studies/*.toml) with
# `cosim sweep` into out/studies/NAME/ and draw their figures into docs/studies/ (the
# README shows them). Builds nothing: run scripts/build.sh first.
set -euo pipefail
cd "$(dirname "$0")/.."
C=target/release/cosim
out=out/studies
figs=docs/studies
mkdir -p "$out" "$figs"
run() { rm -rf "$out/$1"; "$C" sweep --spec "systems/studies/$1.toml" --output-dir "$out/$1" --quiet 2>/dev/null; }
run exp2_damping
"$C" plot "$out/exp2_damping/summary.csv" --x under.c --y peak_x -o "$figs/exp2_peak.png" \
    --title "Exp. 2: peak displacement [m] against damping c [N.s/m]"
"$C" plot "$out/exp2_damping/summary.csv" --x under.c --y settling_time -o "$figs/exp2_settling.png" \
    --title "Exp. 2: settling time (2 %) [s] against damping c [N.s/m]"
run exp4_mass_surface
"$C" plot "$out/exp4_mass_surface/summary.csv" --x mass.k --y peak_Fx --group dry.surface \
    -o "$figs/exp4_peak_fx.png" --title "Exp. 4: peak Fx [N] against vehicle mass [kg], per surface"
run exp5_iso_seeds
"$C" plot "$out/exp5_iso_seeds/summary.csv" --hist rms_acc_s --bins 20 -o "$figs/exp5_rms_acc.png" \
    --title "Exp. 5: RMS body acceleration [m/s2] over 200 ISO 8608 class C roads"
run exp10_lqr
"$C" plot "$out/exp10_lqr/summary.csv" --x rms_tyre_defl --y rms_acc_s --pareto -o "$figs/exp10_pareto.png" \
    --title "Exp. 10: RMS acc_s [m/s2] against RMS tyre deflection [m]"
run exp9_rollover
"$C" plot "$out/exp9_rollover/summary.csv" --x car.h_cg --y v_wheel_lift -o "$figs/exp9_wheel_lift.png" \
    --title "Exp. 9: speed [m/s] at the first wheel lift against CoG height [m]"
