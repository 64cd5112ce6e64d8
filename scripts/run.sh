#!/usr/bin/env bash
# The main job: build the FMUs, the cosim master and the lab systems, then run every lab
# experiment with `cosim run` and draw the manual's figures with `cosim plot`:
# out/<system>.csv and out/<figure>.png; the top view of every TestRun into docs/testruns/
# (committed: the README shows them) and the split-mu animation into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
mkdir -p out
cosim=target/release/cosim

run() { $cosim run "systems/$1.ssp" --output "out/$1.csv" --quiet; }
plot() { local s=$1 png=$2; shift 2; $cosim plot "out/$s.csv" --units-from "systems/$s.ssp" -o "out/$png.png" "$@"; }
top() { local s=$1; shift; $cosim plot "out/$s.csv" --track --system "systems/$s.ssp" -o "docs/testruns/$s.png" "$@"; }
mkdir -p docs/testruns

run exp1_addition
plot exp1_addition exp1_addition --y sum.y --title "Experiment 1: 10 + 15"
run exp1_sine_derivative
plot exp1_sine_derivative exp1_sine_derivative --y sine.y --y derivative.y \
  --title "Experiment 1: derivative of a sine wave"
run exp2_vibration
plot exp2_vibration exp2_vibration --panel base.y --panel '*.x' --panel '*.a' \
  --title "Experiment 2: one base pulse, three damping regimes"
run exp3_quarter_car
plot exp3_quarter_car exp3_quarter_car --panel road.y --panel 'car.z?' --panel 'car.acc_*' \
  --panel car.F_tyre --title "Experiment 3: quarter car over a 0.05 m road pulse"
run exp4_tyre_slip
plot exp4_tyre_slip exp4_fx_vs_slip --x slip.y --y '*.Fx' --title "Longitudinal force vs longitudinal slip"
run exp4_tyre_slip_angle
plot exp4_tyre_slip_angle exp4_fy_vs_slip_angle --x slip_angle.y --y '*.Fy' \
  --title "Lateral force vs slip angle"
for r in sine harmonics iso8608; do
  run "exp5_road_$r"
  plot "exp5_road_$r" "exp5_road_$r" --panel road.zr --panel 'car.z?' --panel car.acc_s \
    --title "Experiment 5: $r road into the quarter car"
done
run exp10_active_suspension
plot exp10_active_suspension exp10_active_suspension --panel '*.acc_s' --panel '*.x3' --panel '*.x1' \
  --title "Experiment 10: uncontrolled vs LQR active suspension"
run exp7_braking_oval
plot exp7_braking_oval exp7_braking_oval --panel 'car.Brake.Trq_*' --panel 'car.Car.Fx*' \
  --panel 'car.Car.Fz*' --panel car.Car.v --title "Experiment 7: Audi R8 braking on the oval"
run exp8_lateral_figure8
plot exp8_lateral_figure8 exp8_lateral_figure8 --panel 'car.Car.Fy*' --panel car.Car.ay \
  --title "Experiment 8: BMW 5 lateral dynamics on the figure-eight"
run exp9_rollover_figure8
plot exp9_rollover_figure8 exp9_rollover_figure8 --panel car.Car.roll --panel car.Car.rollvel \
  --panel 'car.Car.Fz*' --panel car.Car.ay --title "Experiment 9: BMW 5 with increasing speed on the figure-eight"
run exp6_split_mu_braking
plot exp6_split_mu_braking exp6_split_mu_braking --panel 'road.mu_*' --panel car.Car.YawRate \
  --panel driver.steer --panel 'car.Car.Fx*' --panel car.Car.v --title "Experiment 6: braking on split-mu"
run exp6_wet_bend
plot exp6_wet_bend exp6_wet_bend --panel road.mu_fl --panel 'car.Car.SlipAngle*' \
  --panel driver.DM.LatErr --title "Experiment 6: a wet patch in a bend of the oval"
run exp6_bump
plot exp6_bump exp6_bump --panel 'road.zr_*' --panel 'car.Car.Fz*' --title "Experiment 6: a bump at 20 m/s"
run exp6_crosswind
plot exp6_crosswind exp6_crosswind --panel car.wind_speed --panel driver.DM.LatErr --panel driver.steer \
  --panel car.Car.YawRate --title "Experiment 6: a crosswind gust at 30 m/s"
run handling_steady_circle
plot handling_steady_circle handling_steady_circle --x car.Car.ay --y car.Car.SideSlip \
  --title "Steady-state circle, R = 40 m"
run handling_step_steer
plot handling_step_steer handling_step_steer --panel car.Car.YawRate --panel car.Car.ay \
  --title "Step steer at 20 m/s"

# the top views (route, friction patches, path coloured by the speed, a marker every 5 s)
for s in exp6_split_mu_braking exp6_wet_bend exp6_bump exp6_crosswind exp7_braking_oval \
  exp8_lateral_figure8 exp9_rollover_figure8 handling_steady_circle handling_step_steer; do
  top "$s" --title "$s: top view"
done
$cosim plot out/exp6_split_mu_braking.csv --animate out/exp6_split_mu_braking.gif \
  --system systems/exp6_split_mu_braking.ssp --fps 10 --duration 8 --view 30 --title "split-mu braking"
