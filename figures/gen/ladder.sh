#!/usr/bin/env bash
# Regenerates the kinematic-versus-dynamic criterion figures (figures/ladder/*.svg, *.png, *.csv) from the
# scenes in examples/ladder/ with the poise CLI; run by `./build.sh figures` with POISE=<path of the binary>.
set -euo pipefail
cd "$(dirname "$0")/../.."
POISE=${POISE:-build/tools/poise/poise}
out=figures/ladder
mkdir -p "$out"

# map NAME SCENE CRITERION XSPEC YSPEC: a CG map under the stance, SVG + PNG + CSV
map() {
  local name=$1 scene=$2 criterion=$3 xs=$4 ys=$5
  "$POISE" sweep "examples/ladder/$scene.json" --criterion "$criterion" --x "$xs" --y "$ys" \
    -o "$out/$name.svg" --png "$out/$name.png" --csv "$out/$name.csv" -q -j 2 >/dev/null
  echo "$out/$name.svg"
}

# the ladder: unstable everywhere kinematically, stable in the strip interior dynamically
map ladder_kinematic ladder kinematic -0.2:1.4:33 -0.5:2.5:31
map ladder_dynamic ladder dynamic -0.2:1.4:33 -0.5:2.5:31
# the rod between parallel walls: the free slide makes it dynamically unstable at every CG
map rod_between_walls_kinematic rod_between_walls kinematic -1:2:31 -1:2:31
map rod_between_walls_dynamic rod_between_walls dynamic -1:2:31 -1:2:31
# the ladder's certified dynamic region (quadtree of exact box certificates, depth 5, default window)
"$POISE" plot examples/ladder/ladder.json --criterion dynamic -o "$out/ladder_dynamic_region.svg" \
  --png "$out/ladder_dynamic_region.png" >/dev/null 2>&1
echo "$out/ladder_dynamic_region.svg"
