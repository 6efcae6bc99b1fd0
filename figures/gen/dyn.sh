#!/usr/bin/env bash
# Regenerates figures/dyn/: the nine-link biped joint torques and JARF over the LIPM gait (like thesis
# Figs. 3.8-3.9, drawn with Cairo by poise_dyn_gait_figures) and the RR-A case record from `poise dynamics`.
# Env (set by ./build.sh figures): POISE = path of the poise binary, POISE_BUILD_DIR = the build directory.
set -euo pipefail
cd "$(dirname "$0")/../.."
: "${POISE:?set POISE to the poise binary}"
: "${POISE_BUILD_DIR:?set POISE_BUILD_DIR to the build directory}"
out=figures/dyn
mkdir -p "$out"
"$POISE_BUILD_DIR/examples/poise_dyn_gait_figures" examples/models/biped9.json "$out" > "$out/biped9_maxima.txt"
cat "$out/biped9_maxima.txt" >&2
# theory §4.1 case RR-A through the CLI (torques, JARF and every matrix), as a reproducible record
"$POISE" dynamics examples/models/rr_a.json --q 0.5,-0.8 --qd 0.7,-1.1 --qdd 0.4,1.3 --matrices --json \
  > "$out/rr_a_case.json"
echo "dyn.sh: wrote $out/biped9_joint_torques.svg $out/biped9_jarf.svg $out/biped9_gait.csv $out/rr_a_case.json" >&2
