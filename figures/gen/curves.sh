#!/usr/bin/env bash
# Regenerates the generic-curve figures (figures/curves/*.svg and *.png) from the scenes in examples/curves/
# with the poise CLI; run by `./build.sh figures` with POISE=<path of the poise binary>. The curves are drawn
# as they are (sampled), not as their osculating circles; README.md, section "Generic curves".
set -euo pipefail
cd "$(dirname "$0")/../.."
POISE=${POISE:-build/tools/poise/poise}
out=figures/curves
mkdir -p "$out"

# fig NAME [plot options...]: the stance figure of examples/curves/NAME.json, SVG + PNG
fig() {
  local name=$1
  shift
  "$POISE" plot "examples/curves/$name.json" -o "$out/$name.svg" --png "$out/$name.png" "$@" >/dev/null 2>&1
  echo "$out/$name.svg"
}

fig ellipse_soles_sinusoid
fig rock_profile_biped
fig elliptic_wheel_parabolic_valley
fig thesis_curved_ground_ellipse
fig filleted_curb_biped
fig flat_soles_incline_half
fig filleted_irrational_legs
fig groove_algebraic_normals
