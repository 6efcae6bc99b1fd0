#!/usr/bin/env bash
# Regenerates the gait figures (issue 6) into figures/gait/: stick diagrams, phase planes, step length,
# swing clearance and hip velocity of the kneed walker (thesis Figs 4.6–4.33), the gains maps (Table 4.3)
# and the classic walkers. Run by `./build.sh figures` with POISE=<path of the poise binary>.
set -euo pipefail
cd "$(dirname "$0")/../.."
: "${POISE:?set POISE to the poise binary}"
out=figures/gait
ex=examples/walkers
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# walk SPEC FIGNUMS PHASE_STEP TITLE [poise walk options...]: the six figures of one walk; FIGNUMS are the
# thesis numbers of stick, phase, step length, clearance, hip velocity ("-" for figures without one)
walk_set() {
  local spec=$1 nums=$2 phase=$3 title=$4 name
  shift 4
  name=$(basename "$spec" .json)
  rm -f "$tmp"/*.svg
  "$POISE" walk "$spec" --svg "$tmp" --prefix w --phase-step "$phase" --title "$title" "$@" >/dev/null
  read -r f_stick f_phase f_len f_clr f_hip <<<"$nums"
  mv "$tmp/w_stick.svg" "$out/${f_stick}_${name}_stick.svg"
  mv "$tmp/w_phase_stance.svg" "$out/${f_phase}_${name}_phase_stance.svg"
  mv "$tmp/w_phase_swing.svg" "$out/${f_phase}_${name}_phase_swing.svg"
  mv "$tmp/w_step_length.svg" "$out/${f_len}_${name}_step_length.svg"
  mv "$tmp/w_clearance.svg" "$out/${f_clr}_${name}_clearance.svg"
  mv "$tmp/w_hip_velocity.svg" "$out/${f_hip}_${name}_hip_velocity.svg"
}

# stick SPEC FIGNUM HIP_RATE TITLE [options...]: one stick diagram with another initial hip joint rate
stick() {
  local spec=$1 num=$2 rate=$3 title=$4 name
  shift 4
  name=$(basename "$spec" .json)
  rm -f "$tmp"/*.svg
  "$POISE" walk "$spec" --svg "$tmp" --prefix w --hip-rate "$rate" --title "$title" "$@" >/dev/null
  mv "$tmp/w_stick.svg" "$out/${num}_${name}_hip${rate}_stick.svg"
}

# thesis Figs 4.6–4.25 (phase planes: 9th half cycle on level and 2°, the last on 4°, the 2nd on the circle)
walk_set $ex/level.json "fig4-06 fig4-07 fig4-08 fig4-09 fig4-10" 9 "level ground, kp=6, kd=0"
walk_set $ex/incline2.json "fig4-11 fig4-12 fig4-13 fig4-14 fig4-15" 9 "2° descending incline, kp=5, kd=0.28"
walk_set $ex/incline4.json "fig4-16 fig4-17 fig4-18 fig4-19 fig4-20" 10 "4° descending incline, kp=5.8, kd=0.36"
walk_set $ex/circle_thesis.json "fig4-21 fig4-22 fig4-23 fig4-24 fig4-25" 2 \
  "circle R=8 m, thesis event, kp=5.5, kd=0.55"
# the same circle with the correct hill contact (the thesis' expression mirrors the support after step 1)
walk_set $ex/circle_hill.json "extra extra extra extra extra" 2 "circle R=8 m hill (correct), kp=5.5, kd=0.55"

# thesis Figs 4.26–4.33: other initial hip joint rates (gains from `poise gains` where the spec's fall)
stick $ex/level.json fig4-26 0.85 "level ground, dθ1/dt(0)=0.85 rad/s, kp=6, kd=0"
stick $ex/level.json fig4-27 1.2 "level ground, dθ1/dt(0)=1.2 rad/s, kp=6, kd=0"
stick $ex/incline2.json fig4-28 0.9 "2° incline, dθ1/dt(0)=0.9 rad/s, kp=6, kd=0.3" --kp 6 --kd 0.3
stick $ex/incline2.json fig4-29 1.15 "2° incline, dθ1/dt(0)=1.15 rad/s, kp=5.5, kd=0.3" --kp 5.5 --kd 0.3
stick $ex/incline4.json fig4-30 1.04 "4° incline, dθ1/dt(0)=1.04 rad/s, kp=5.8, kd=0.36"
stick $ex/incline4.json fig4-31 1.13 "4° incline, dθ1/dt(0)=1.13 rad/s, kp=6.5, kd=0.7" --kp 6.5 --kd 0.7
stick $ex/circle_thesis.json fig4-32 0.95 "circle R=8 m (thesis event), dθ1/dt(0)=0.95 rad/s, kp=6, kd=0.5" \
  --kp 6 --kd 0.5
stick $ex/circle_thesis.json fig4-33 1.15 "circle R=8 m (thesis event), dθ1/dt(0)=1.15 rad/s, kp=5.5, kd=0.55"

# Table 4.3 as maps: which (kp, kd) walk 10 steps (6 on the circle) from dθ1/dt(0) = 1.0542 rad/s
for s in level incline2 incline4 circle_thesis; do
  steps=10
  [[ $s == circle_thesis ]] && steps=6
  "$POISE" gains $ex/$s.json --kp 3:8:20 --kd 0:1:20 --steps $steps --threads 2 -q --svg "$out/table4-3_${s}_gains.svg" \
    >/dev/null
done

# classic walkers (validation models, no thesis figure)
walk_set $ex/compass.json "extra extra extra extra extra" 10 "compass gait, 3° slope"
walk_set $ex/simplest.json "extra extra extra extra extra" 10 "simplest walker, γ=0.009"
echo "gait.sh: $(ls "$out"/*.svg | wc -l) figures in $out" >&2
