#!/usr/bin/env bash
# Regenerates every statics figure of issue 4 (figures/statics/*.svg and *.png) from the scenes in examples/
# with the poise CLI; run by `./build.sh figures` with POISE=<path of the poise binary>. The table that maps
# each figure to the thesis figure is figures/README.md.
set -euo pipefail
cd "$(dirname "$0")/../.."
POISE=${POISE:-build/tools/poise/poise}
out=figures/statics
mkdir -p "$out"

# fig NAME SCENE [plot options...]: one stance figure, SVG + PNG
fig() {
  local name=$1 scene=$2
  shift 2
  "$POISE" plot "examples/$scene.json" -o "$out/$name.svg" --png "$out/$name.png" "$@" >/dev/null
  echo "$out/$name.svg"
}
# map NAME SCENE XSPEC YSPEC [sweep options...]: a CG map (sweep) under the stance, SVG + PNG + CSV
map() {
  local name=$1 scene=$2 xs=$3 ys=$4
  shift 4
  "$POISE" sweep "examples/$scene.json" --x "$xs" --y "$ys" -o "$out/$name.svg" --png "$out/$name.png" \
    --csv "$out/$name.csv" -q "$@" >/dev/null
  echo "$out/$name.svg"
}

# 5.2 Equilibrium region: the chapter's elementary cases
fig fig5_02_single_friction_applied_force single_applied
fig fig5_03_single_friction single_friction
fig fig5_04_single_frictionless_applied_force single_frictionless_applied
fig fig5_05_single_frictionless disc_frictionless
fig fig5_06_double_friction two_point_feet
fig fig5_07_double_frictionless_line v_groove
fig fig5_08_double_frictionless_no_line no_equilibrium_line
fig fig5_09_unidirectional_normals curve_b
fig fig5_10_bidirectional_normals floor_ceiling
# 5.3-5.4 stability: stable and unstable CG of one scene, single contacts, different geometries
fig fig5_13a_disc_stable disc_on_floor --cg 0,0.625
fig fig5_13b_disc_unstable disc_on_floor --cg 0,1.2
fig fig5_14a_rocking_stone_stable rocking_stone --cg 0,0.5
fig fig5_14b_rocking_stone_unstable rocking_stone --cg 0,0.75
fig fig5_15_single_friction_rolling eccentric_wheel
fig fig5_16_single_friction_inflection_circle tilted_discs
fig fig5_17_single_frictionless disc_in_bowl
fig fig5_19a_convex_on_convex rocking_stone_frictionless
fig fig5_19b_concave_on_convex ring_on_peg
fig fig5_19c_convex_in_concave disc_in_bowl --cg 0,1.1
fig fig5_20_double_friction_steep_stairs stairs_steep
fig fig5_21_double_frictionless_curved generic_curved
fig fig5_23_four_bar_v_groove v_groove
map fig5_24_stable_unstable_map_v_groove v_groove -0.5:3.5:81 -1:6:141
# 5.5 numerical examples: stairs, incline, curve; cases (a) frictionless, (b) friction, (c) friction + force
fig fig5_25_stairs_a stairs_a
fig fig5_26_stairs_b stairs_b
fig fig5_27_stairs_c stairs --cg 0.5,0.8
fig fig5_28_incline_a incline_a
fig fig5_29_incline_b incline_b
fig fig5_30_incline_c incline --cg 0.5,1
fig fig5_31_curve_a curve_a
fig fig5_32_curve_b curve_b
fig fig5_33_curve_c curve_c
# appendix C
fig figC_1_wedge_on_pegs wedge_on_pegs
fig figC_2_gripper gripper
# beyond the thesis figures: the issue's extra scenes and maps
fig extra_feet_in_valley valley
fig extra_flat_feet flat_feet
fig extra_incline_3_4 incline_3_4
fig extra_rod_in_v rod_in_v
map extra_map_stairs_c stairs -0.3:1.5:91 -0.3:1.5:91 --cg 0.5,0.8
map extra_map_curve_c curve_c -0.2:1.2:71 -0.2:1.2:71
map extra_map_steep_stairs stairs_steep -1:2:61 -0.5:2:51
