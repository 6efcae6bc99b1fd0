#!/usr/bin/env bash
# Regenerates figures/push/: every A8 push scenario (examples/push) with the momentum and the posture-hold
# controllers (CoM/momentum, torques, VZMP/support polygon, stick figures; the JSON result next to them), a
# 10 % push that posture hold survives, and the push-capacity polar figure of the level double stance.
# Env (set by ./build.sh figures): POISE = path of the poise binary.
set -euo pipefail
cd "$(dirname "$0")/../.."
: "${POISE:?set POISE to the poise binary}"
out=figures/push
mkdir -p "$out"
for spec in examples/push/*.json; do
  name=$(basename "$spec" .json)
  for c in momentum posture_hold; do
    # exit status 1 = fell: a result, not an error
    "$POISE" push "$spec" --controller "$c" --json --plot "$out" > "$out/${name}_${c}.json" 2>/dev/null || [[ $? -eq 1 ]]
  done
done
# the same level double stance with the push scaled to 10 % (0.106 N s)
# (written next to the examples so that the relative model path resolves the same way)
small=examples/push/.double_level_forward_10pct.json
sed -e 's/"name": "double_level_forward"/"name": "double_level_forward_10pct"/' \
    -e 's/"force": \[/"force_a8": [/' examples/push/double_level_forward.json > "$small"
python3 - "$small" <<'PY'
import json, sys
p = sys.argv[1]; d = json.load(open(p))
d["push"]["force"] = [round(0.1 * f, 6) for f in d["push"].pop("force_a8")]
json.dump(d, open(p, "w"), indent=2)
PY
for c in momentum posture_hold; do
  "$POISE" push "$small" --controller "$c" --json --plot "$out" > "$out/double_level_forward_10pct_${c}.json" 2>/dev/null \
    || [[ $? -eq 1 ]]
done
rm -f "$small"
"$POISE" push examples/push/double_level_forward.json --capacity --directions 16 --json --plot "$out" \
  > "$out/double_level_forward_capacity.json"
echo "push.sh: wrote $out" >&2
